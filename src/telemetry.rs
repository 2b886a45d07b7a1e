//! Logs (tracing, text or JSON) and the Prometheus metrics registry.
//!
//! Logging never blocks a request, whatever standard output does. A request's thread formats
//! its line and appends it to a bounded in-memory queue under a lock held for the copy only
//! ([`LogWriter`]); it never wakes anyone. One writer thread looks at the queue every
//! [`LOG_FLUSH_EVERY`] (sooner when a request's line fills half of it), takes everything
//! queued and writes it to standard output in batches (one `write` per batch, not per line).
//! A line so waits at most a few milliseconds, and a request pays no system call for it: with a
//! writer woken per line (`tracing-appender`'s non-blocking writer, used before) the wake-up
//! was most of an access-log line's cost. When standard output is slow or stuck (a pipe nobody
//! drains) the writer thread waits, the queue fills, and further lines are dropped and counted
//! in `compass_gait_log_lines_dropped_total{reason="buffer_full"}`; lines the writer thread
//! cannot write (`EPIPE`, `ENOSPC`, a closed descriptor) are counted with
//! `reason="write_failed"`. Nothing in logging panics or prints on its own failures.

use std::io::{self, IsTerminal, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock, PoisonError};
use std::thread::JoinHandle;
use std::time::Duration;

use metrics_exporter_prometheus::{Matcher, PrometheusBuilder, PrometheusHandle};
use tracing_subscriber::EnvFilter;
use tracing_subscriber::fmt::MakeWriter;

use crate::config::LogFormat;

/// Latency histogram buckets, seconds: 10 µs to 10 s.
const LATENCY_BUCKETS: [f64; 13] = [
    1e-5, 2.5e-5, 5e-5, 1e-4, 2.5e-4, 5e-4, 1e-3, 2.5e-3, 1e-2, 5e-2, 0.25, 1.0, 10.0,
];

/// The counter of log lines lost, by `reason`: `buffer_full` (the queue was full: standard
/// output too slow or stuck) or `write_failed` (the write to standard output failed).
pub const LOG_LINES_DROPPED: &str = "compass_gait_log_lines_dropped_total";

/// How often the metrics registry drains its histograms' samples when nobody scrapes it.
const METRICS_UPKEEP_EVERY: Duration = Duration::from_secs(5);

/// The name of the thread that does it.
pub const METRICS_UPKEEP_THREAD: &str = "metrics-upkeep";

/// What the writer thread gathers before one `write` to standard output.
const OUTPUT_BATCH_BYTES: usize = 64 * 1024;

/// How often the writer thread looks at the log queue: the longest a line waits.
pub const LOG_FLUSH_EVERY: Duration = Duration::from_millis(2);

/// The guard of the process's log writer thread, once logs are installed.
static LOG_GUARD: OnceLock<Mutex<Option<LogGuard>>> = OnceLock::new();

/// Installs the global log subscriber: `format` lines, filtered by `filter`, to standard
/// output through a queue of at most `buffer_lines` lines. Safe to call more than once (later
/// calls do nothing). The writer thread lives as long as the process; [`flush_logs`] writes out
/// what is queued, within a time bound.
///
/// # Errors
/// When `filter` is not a valid `EnvFilter` directive.
pub fn init_logs(
    format: LogFormat,
    filter: &str,
    buffer_lines: usize,
) -> Result<(), tracing_subscriber::filter::ParseError> {
    let filter = EnvFilter::try_new(filter)?;
    if LOG_GUARD.get().is_some() {
        return Ok(());
    }
    // Colour only for a person at a terminal: a container's log collector, a file or a pipe
    // gets plain text, and a non-empty `NO_COLOR` turns colour off everywhere.
    let ansi =
        io::stdout().is_terminal() && std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty());
    let (writer, guard) = log_writer(Output::stdout(), buffer_lines);
    let guard = Mutex::new(Some(guard));
    if LOG_GUARD.set(guard).is_err() {
        return Ok(()); // another thread won the race; its subscriber stands
    }
    // An error here only means a subscriber is already installed (tests, a second call).
    let _ = tracing::subscriber::set_global_default(log_subscriber(format, filter, writer, ansi));
    Ok(())
}

/// The service's log subscriber: `format` lines filtered by `filter`, written with `writer`
/// (the binary's is [`log_writer`]'s; the layer benchmarks install the same subscriber per
/// thread).
pub fn log_subscriber<W>(
    format: LogFormat,
    filter: EnvFilter,
    writer: W,
    ansi: bool,
) -> Box<dyn tracing::Subscriber + Send + Sync>
where
    W: for<'a> MakeWriter<'a> + Send + Sync + 'static,
{
    let builder = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_target(false)
        .with_ansi(ansi)
        // The fmt layer's own complaint about a failed write goes to stderr with `eprintln!`,
        // which panics when stderr is unwritable too. Lost lines are counted instead.
        .log_internal_errors(false)
        .with_writer(writer);
    match format {
        LogFormat::Text => Box::new(builder.finish()),
        LogFormat::Json => Box::new(
            builder
                .json()
                .flatten_event(true)
                .with_current_span(true)
                // The request's span once, under `span` (`span.request_id`): not again in
                // `spans`, the list of every span the event is in, which here is the same one.
                .with_span_list(false)
                .finish(),
        ),
    }
}

/// Writes out the queued log lines and stops the writer thread, waiting at most `within`
/// (the writer may be stuck on a standard output nobody reads: then the lines are lost, and
/// the caller goes on). Returns whether everything was written in time. Lines logged after
/// this are dropped (and counted).
pub fn flush_logs(within: Duration) -> bool {
    let Some(guard) = LOG_GUARD
        .get()
        .and_then(|g| g.lock().ok().and_then(|mut g| g.take()))
    else {
        return true;
    };
    // Dropping the guard waits for the writer thread (up to 1.1 s, and then it may print to a
    // stuck stdout): on a thread of its own, so that this wait is bounded by `within`.
    let (done, flushed) = std::sync::mpsc::channel();
    let flusher = std::thread::Builder::new()
        .name("compass-gait-log-flush".to_owned())
        .spawn(move || {
            drop(guard);
            let _ = done.send(());
        });
    flusher.is_ok() && flushed.recv_timeout(within).is_ok()
}

/// A log writer for the subscriber (lines go through a bounded queue of `buffer_lines` to a
/// thread that writes them to `output`) and the guard of that thread (dropped, it writes out
/// what is queued and stops). Lines that find the queue full are dropped and counted in
/// [`LOG_LINES_DROPPED`].
pub fn log_writer<T: Write + Send + 'static>(
    output: T,
    buffer_lines: usize,
) -> (LogWriter, LogGuard) {
    // The counters live in the Prometheus registry: install it first.
    let _ = metrics();
    let shared = Arc::new(Queue {
        lines: Mutex::new(Lines::default()),
        limit: buffer_lines.max(1),
        closing: AtomicBool::new(false),
        dropped: metrics::counter!(LOG_LINES_DROPPED, "reason" => "buffer_full"),
    });
    let queue = Arc::clone(&shared);
    let thread = std::thread::Builder::new()
        .name("compass-gait-log".to_owned())
        .spawn(move || write_out(&queue, output))
        .ok();
    let writer = LogWriter {
        queue: Arc::clone(&shared),
        // Without its thread, nothing would ever empty the queue: lines are dropped (counted).
        thread: thread.as_ref().map(|t| t.thread().clone()),
    };
    (
        writer,
        LogGuard {
            queue: shared,
            thread,
        },
    )
}

/// The queued lines, as one byte buffer.
#[derive(Default)]
struct Lines {
    bytes: Vec<u8>,
    count: usize,
}

/// The queue between the requests' threads and the writer thread.
struct Queue {
    lines: Mutex<Lines>,
    /// The most lines queued at once.
    limit: usize,
    /// Set by the guard's drop: write out what is queued and stop.
    closing: AtomicBool,
    dropped: metrics::Counter,
}

impl Queue {
    fn lock(&self) -> std::sync::MutexGuard<'_, Lines> {
        // A panic while holding this lock is a panic in `extend_from_slice`: the bytes are
        // still bytes.
        self.lines.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

/// The writer thread: every [`LOG_FLUSH_EVERY`] (or when woken) everything queued, written out.
fn write_out<T: Write>(queue: &Queue, mut output: T) {
    let mut batch = Vec::new();
    loop {
        let closing = queue.closing.load(Ordering::Acquire);
        {
            let mut lines = queue.lock();
            std::mem::swap(&mut lines.bytes, &mut batch);
            lines.count = 0;
        }
        if !batch.is_empty() {
            // `Output` gathers into 64 KiB writes; a write error is counted there.
            let _ = output.write_all(&batch);
            let _ = output.flush();
            batch.clear();
            // A burst may have left a large buffer behind: keep at most one batch's worth.
            batch.shrink_to(OUTPUT_BATCH_BYTES);
        }
        if closing {
            return;
        }
        std::thread::park_timeout(LOG_FLUSH_EVERY);
    }
}

/// The writer thread's guard: dropped, the thread writes out what is queued and stops (the
/// drop waits for it).
pub struct LogGuard {
    queue: Arc<Queue>,
    thread: Option<JoinHandle<()>>,
}

impl Drop for LogGuard {
    fn drop(&mut self) {
        self.queue.closing.store(true, Ordering::Release);
        if let Some(thread) = self.thread.take() {
            thread.thread().unpark();
            let _ = thread.join();
        }
    }
}

/// The subscriber's writer: each line onto the log queue, never waiting.
#[derive(Clone)]
pub struct LogWriter {
    queue: Arc<Queue>,
    thread: Option<std::thread::Thread>,
}

/// One line's writer (tracing-subscriber writes each formatted line with one `write_all`).
pub struct LogLine<'a> {
    writer: &'a LogWriter,
}

impl<'a> MakeWriter<'a> for LogWriter {
    type Writer = LogLine<'a>;

    fn make_writer(&'a self) -> LogLine<'a> {
        LogLine { writer: self }
    }
}

impl Write for LogLine<'_> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        // Lossy: never blocks (beyond the copy under the lock), never fails; a full queue (or a
        // closed one, or one without its thread) drops the line and counts it.
        let w = self.writer;
        let queue = &w.queue;
        let open = w.thread.is_some() && !queue.closing.load(Ordering::Relaxed);
        let queued = {
            let mut lines = queue.lock();
            if open && lines.count < queue.limit {
                lines.bytes.extend_from_slice(buf);
                lines.count += 1;
                Some(lines.count)
            } else {
                None
            }
        };
        match queued {
            // Half full: wake the writer now rather than at its next look.
            Some(count) if count == queue.limit / 2 + 1 => {
                if let Some(t) = &w.thread {
                    t.unpark();
                }
            }
            Some(_) => {}
            None => queue.dropped.increment(1),
        }
        Ok(buf.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

/// Where the writer thread puts lines: standard output (its own descriptor, a duplicate of
/// fd 1, so that nothing waits on `std::io::stdout()`'s lock while this thread is stuck in a
/// write), in batches. Never returns an error: lines it cannot write are counted.
pub struct Output {
    file: Option<std::fs::File>,
    batch: Vec<u8>,
    failed: metrics::Counter,
}

impl Output {
    /// Standard output (or nothing, counted as failed writes, if it cannot be duplicated).
    #[must_use]
    pub fn stdout() -> Self {
        use std::os::fd::AsFd;
        let file = io::stdout()
            .as_fd()
            .try_clone_to_owned()
            .ok()
            .map(std::fs::File::from);
        let _ = metrics();
        Output {
            file,
            batch: Vec::with_capacity(OUTPUT_BATCH_BYTES),
            failed: metrics::counter!(LOG_LINES_DROPPED, "reason" => "write_failed"),
        }
    }

    /// Writes the batch out; what cannot be written is counted and discarded.
    fn write_batch(&mut self) {
        let mut rest = &self.batch[..];
        if let Some(file) = self.file.as_mut() {
            while !rest.is_empty() {
                match file.write(rest) {
                    Ok(0) => break,
                    Ok(n) => rest = &rest[n..],
                    Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
                    Err(_) => break,
                }
            }
        }
        if !rest.is_empty() {
            let lines = rest.iter().filter(|&&b| b == b'\n').count().max(1);
            self.failed.increment(lines as u64);
        }
        self.batch.clear();
    }
}

impl Write for Output {
    fn write(&mut self, line: &[u8]) -> io::Result<usize> {
        if self.batch.len() + line.len() > OUTPUT_BATCH_BYTES && !self.batch.is_empty() {
            self.write_batch();
        }
        self.batch.extend_from_slice(line);
        Ok(line.len())
    }

    /// The writer thread flushes after each look at the queue.
    fn flush(&mut self) -> io::Result<()> {
        if !self.batch.is_empty() {
            self.write_batch();
        }
        Ok(())
    }
}

/// The process-wide Prometheus registry, installed as the `metrics` recorder on first use.
pub fn metrics() -> PrometheusHandle {
    static HANDLE: OnceLock<PrometheusHandle> = OnceLock::new();
    HANDLE
        .get_or_init(|| {
            let builder = PrometheusBuilder::new()
                .set_buckets_for_metric(
                    Matcher::Full("compass_gait_http_request_duration_seconds".to_owned()),
                    &LATENCY_BUCKETS,
                )
                .unwrap_or_else(|_| PrometheusBuilder::new());
            let recorder = builder.build_recorder();
            let handle = recorder.handle();
            // Fails only if another recorder was installed first; the handle still renders ours.
            let _ = metrics::set_global_recorder(recorder);
            // Present from the start, at 0, so that an alert can watch it.
            for reason in ["buffer_full", "write_failed"] {
                metrics::counter!(LOG_LINES_DROPPED, "reason" => reason).increment(0);
            }
            // A histogram keeps every sample until it is drained into its buckets, which
            // `render` (a scrape) does, and otherwise nothing: with nobody scraping, memory
            // would grow by about 8 bytes a request. The exporter's own `install` runs this
            // upkeep on a timer; `build_recorder` leaves it to us.
            let upkeep = handle.clone();
            let _ = std::thread::Builder::new()
                .name(METRICS_UPKEEP_THREAD.to_owned())
                .spawn(move || {
                    loop {
                        std::thread::sleep(METRICS_UPKEEP_EVERY);
                        upkeep.run_upkeep();
                    }
                });
            handle
        })
        .clone()
}
