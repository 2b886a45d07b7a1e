//! Logs (tracing, text or JSON) and the Prometheus metrics registry.
//!
//! A text line is tracing-subscriber's default line (without colour: [`TextLine`], the same
//! bytes without its general formatter), a JSON line its JSON line ([`JsonLine`]).
//!
//! Logging never blocks a request, whatever standard output does. A request's thread formats
//! its line and appends it to a bounded in-memory queue under a lock held for the copy only
//! ([`LogWriter`]); it makes no system call, but for the one line that fills half the queue
//! (in lines or in bytes), which wakes the writer. One writer thread looks at the queue every
//! [`LOG_FLUSH_EVERY`] while lines come ([`LOG_IDLE_EVERY`] after a look that found none; at
//! once when woken), takes everything queued and writes it to standard output
//! in one `write` loop. A line so waits at most a few milliseconds (tens when the service was
//! idle): with a writer woken per line (`tracing-appender`'s non-blocking writer, used before)
//! the wake-up was most of an access-log line's cost. The queue holds at most
//! `--log-buffer-lines` lines and [`LOG_QUEUE_MAX_BYTES`] bytes (a line carries a URI the
//! client chose). When standard output is slow or stuck (a pipe nobody drains) the writer
//! thread waits, the queue fills, and further lines are dropped and counted in
//! `compass_gait_log_lines_dropped_total{reason="buffer_full"}`; lines the writer thread cannot
//! write (`EPIPE`, `ENOSPC`, a closed descriptor) are counted with `reason="write_failed"`, and
//! lines logged once the writer has stopped (at shutdown) with `reason="closed"`. Nothing in
//! logging panics or prints on its own failures.

use std::io::{self, IsTerminal, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock, PoisonError};
use std::thread::JoinHandle;
use std::time::Duration;

use metrics_exporter_prometheus::{Matcher, PrometheusBuilder, PrometheusHandle};
use tracing_subscriber::EnvFilter;
use tracing_subscriber::fmt::MakeWriter;

use crate::config::LogFormat;

mod text;
pub use text::{TextFields, TextLine};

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

/// The writer thread's buffer is kept at most this large between looks (a burst may grow it).
const KEPT_BUFFER_BYTES: usize = 64 * 1024;

/// How often the writer thread looks at the log queue while lines come.
pub const LOG_FLUSH_EVERY: Duration = Duration::from_millis(2);

/// How long it sleeps after a look that found the queue empty (an idle service wakes it 50
/// times a second, not 500): the longest the first line after a quiet spell waits.
pub const LOG_IDLE_EVERY: Duration = Duration::from_millis(20);

/// The most bytes the log queue holds (besides its line limit): 8 MiB.
pub const LOG_QUEUE_MAX_BYTES: usize = 8 << 20;

/// How long dropping a [`LogGuard`] waits for the writer thread to write out the queue.
const LOG_GUARD_WAIT: Duration = Duration::from_secs(1);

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
        // Colour on: tracing-subscriber's own line. Off: the same line by [`TextLine`].
        LogFormat::Text if ansi => Box::new(builder.finish()),
        LogFormat::Text => Box::new(
            builder
                .fmt_fields(TextFields)
                .event_format(TextLine::new())
                .finish(),
        ),
        // The request's span once, under `span` (`span.request_id`): not again in `spans`, the
        // list of every span the event is in, which here is the same one. [`JsonLine`] writes
        // tracing-subscriber's `json().flatten_event(true).with_current_span(true)
        // .with_span_list(false)` line without parsing the span's fields back per line.
        LogFormat::Json => Box::new(
            builder
                .fmt_fields(tracing_subscriber::fmt::format::JsonFields::new())
                .event_format(JsonLine)
                .finish(),
        ),
    }
}

/// The JSON log line: `{"timestamp", "level", the event's fields, "span": {its fields,
/// "name"}}`, the layout of tracing-subscriber's JSON format with a flattened event and the
/// current span only. The span's fields are stored by [`JsonFields`] as a JSON object when the
/// span is made; they are copied into each line as they are, where tracing-subscriber's own
/// formatter parses them back into a `serde_json::Value` for every line.
///
/// [`JsonFields`]: tracing_subscriber::fmt::format::JsonFields
pub struct JsonLine;

impl<S, N> tracing_subscriber::fmt::FormatEvent<S, N> for JsonLine
where
    S: tracing::Subscriber + for<'a> tracing_subscriber::registry::LookupSpan<'a>,
    N: for<'a> tracing_subscriber::fmt::FormatFields<'a> + 'static,
{
    fn format_event(
        &self,
        ctx: &tracing_subscriber::fmt::FmtContext<'_, S, N>,
        mut writer: tracing_subscriber::fmt::format::Writer<'_>,
        event: &tracing::Event<'_>,
    ) -> std::fmt::Result {
        use tracing_subscriber::fmt::time::{FormatTime, SystemTime};
        let mut timestamp = String::new();
        SystemTime.format_time(&mut tracing_subscriber::fmt::format::Writer::new(
            &mut timestamp,
        ))?;
        let mut line = Vec::with_capacity(384);
        line.extend_from_slice(b"{\"timestamp\":");
        json_string(&mut line, &timestamp);
        line.extend_from_slice(b",\"level\":\"");
        line.extend_from_slice(event.metadata().level().as_str().as_bytes());
        line.push(b'"');
        event.record(&mut JsonFieldsOf(&mut line));
        let span = event
            .parent()
            .and_then(|id| ctx.span(id))
            .or_else(|| ctx.lookup_current());
        if let Some(span) = span {
            line.extend_from_slice(b",\"span\":{");
            let extensions = span.extensions();
            let stored = extensions
                .get::<tracing_subscriber::fmt::FormattedFields<N>>()
                .map(|f| f.fields.trim());
            if let Some(body) = stored
                .and_then(|f| f.strip_prefix('{'))
                .and_then(|f| f.strip_suffix('}'))
                .filter(|b| !b.trim().is_empty())
            {
                line.extend_from_slice(body.as_bytes());
                line.push(b',');
            }
            line.extend_from_slice(b"\"name\":");
            json_string(&mut line, span.metadata().name());
            line.push(b'}');
        }
        line.extend_from_slice(b"}\n");
        // Only JSON text and UTF-8 strings went in.
        writer.write_str(std::str::from_utf8(&line).map_err(|_| std::fmt::Error)?)
    }
}

/// `s` as a JSON string.
fn json_string(out: &mut Vec<u8>, s: &str) {
    // Writing to a Vec cannot fail.
    let _ = serde_json::to_writer(&mut *out, s);
}

/// An event's fields as `,"name":value` pairs.
struct JsonFieldsOf<'a>(&'a mut Vec<u8>);

impl JsonFieldsOf<'_> {
    fn key(&mut self, field: &tracing::field::Field) {
        self.0.push(b',');
        json_string(self.0, field.name());
        self.0.push(b':');
    }
}

impl tracing::field::Visit for JsonFieldsOf<'_> {
    fn record_debug(&mut self, field: &tracing::field::Field, value: &dyn std::fmt::Debug) {
        self.key(field);
        json_string(self.0, &format!("{value:?}"));
    }

    fn record_str(&mut self, field: &tracing::field::Field, value: &str) {
        self.key(field);
        json_string(self.0, value);
    }

    fn record_i64(&mut self, field: &tracing::field::Field, value: i64) {
        self.key(field);
        let _ = serde_json::to_writer(&mut *self.0, &value);
    }

    fn record_u64(&mut self, field: &tracing::field::Field, value: u64) {
        self.key(field);
        let _ = serde_json::to_writer(&mut *self.0, &value);
    }

    fn record_f64(&mut self, field: &tracing::field::Field, value: f64) {
        self.key(field);
        // serde_json writes a non-finite number as null, as tracing-subscriber's line does.
        let _ = serde_json::to_writer(&mut *self.0, &value);
    }

    fn record_bool(&mut self, field: &tracing::field::Field, value: bool) {
        self.key(field);
        let _ = serde_json::to_writer(&mut *self.0, &value);
    }
}

/// Writes out the queued log lines and stops the writer thread, waiting at most `within`
/// (the writer may be stuck on a standard output nobody reads: then the lines are lost, and
/// the caller goes on). Returns whether everything was written in time. Lines logged after
/// this are dropped (and counted, `reason="closed"`).
pub fn flush_logs(within: Duration) -> bool {
    let Some(guard) = LOG_GUARD
        .get()
        .and_then(|g| g.lock().ok().and_then(|mut g| g.take()))
    else {
        return true;
    };
    guard.close(within)
}

/// A log writer for the subscriber (lines go through a bounded queue of `buffer_lines` lines
/// and [`LOG_QUEUE_MAX_BYTES`] bytes to a thread that writes them to `output`) and the guard of
/// that thread (closed or dropped, it writes out what is queued and stops). Lines that find the
/// queue full are dropped and counted in [`LOG_LINES_DROPPED`].
pub fn log_writer<T: Write + Send + 'static>(
    output: T,
    buffer_lines: usize,
) -> (LogWriter, LogGuard) {
    // The counters live in the Prometheus registry: install it first.
    let _ = metrics();
    let queue = Arc::new(Queue {
        lines: Mutex::new(Lines::default()),
        limit: buffer_lines.max(1),
        closing: AtomicBool::new(false),
        full: metrics::counter!(LOG_LINES_DROPPED, "reason" => "buffer_full"),
        closed: metrics::counter!(LOG_LINES_DROPPED, "reason" => "closed"),
    });
    let (done, finished) = std::sync::mpsc::channel();
    let thread = {
        let queue = Arc::clone(&queue);
        std::thread::Builder::new()
            .name("compass-gait-log".to_owned())
            .spawn(move || {
                write_out(&queue, output);
                let _ = done.send(());
            })
            .ok()
    };
    if thread.is_none() {
        // Without its thread nothing would empty the queue: every line is refused (counted).
        queue.lock().closed = true;
    }
    let writer = LogWriter {
        queue: Arc::clone(&queue),
        thread: thread.as_ref().map(|t| t.thread().clone()),
    };
    (
        writer,
        LogGuard {
            queue,
            thread,
            finished,
        },
    )
}

/// The queued lines, as one byte buffer; `closed` once the writer has taken its last batch.
#[derive(Default)]
struct Lines {
    bytes: Vec<u8>,
    count: usize,
    closed: bool,
}

/// The queue between the requests' threads and the writer thread.
struct Queue {
    lines: Mutex<Lines>,
    /// The most lines queued at once.
    limit: usize,
    /// Set by the guard: write out what is queued and stop.
    closing: AtomicBool,
    full: metrics::Counter,
    closed: metrics::Counter,
}

impl Queue {
    fn lock(&self) -> std::sync::MutexGuard<'_, Lines> {
        // A panic while holding this lock is a panic in `extend_from_slice`: the bytes are
        // still bytes.
        self.lines.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

/// The writer thread: looks at the queue, writes out everything queued, sleeps; at the guard's
/// word, one last look (which closes the queue under its lock: no line can slip in after it).
fn write_out<T: Write>(queue: &Queue, mut output: T) {
    let mut batch = Vec::new();
    loop {
        let closing = queue.closing.load(Ordering::Acquire);
        {
            let mut lines = queue.lock();
            std::mem::swap(&mut lines.bytes, &mut batch);
            lines.count = 0;
            lines.closed = closing;
        }
        let idle = batch.is_empty();
        if !idle {
            // `Output` counts what it cannot write.
            let _ = output.write_all(&batch);
            let _ = output.flush();
            batch.clear();
            // A burst may have left a large buffer behind: keep at most 64 KiB of it.
            batch.shrink_to(KEPT_BUFFER_BYTES);
        }
        if closing {
            return;
        }
        std::thread::park_timeout(if idle {
            LOG_IDLE_EVERY
        } else {
            LOG_FLUSH_EVERY
        });
    }
}

/// The writer thread's guard: closed (or dropped, waiting at most a second), the thread writes
/// out what is queued and stops.
pub struct LogGuard {
    queue: Arc<Queue>,
    thread: Option<JoinHandle<()>>,
    finished: std::sync::mpsc::Receiver<()>,
}

impl LogGuard {
    /// Tells the writer thread to write out what is queued and stop, and waits for it at most
    /// `within` (it may be stuck writing to a standard output nobody reads: then it is left to
    /// finish on its own). Returns whether it finished in time.
    pub fn close(mut self, within: Duration) -> bool {
        self.stop(within)
    }

    fn stop(&mut self, within: Duration) -> bool {
        let Some(thread) = self.thread.take() else {
            return true;
        };
        self.queue.closing.store(true, Ordering::Release);
        thread.thread().unpark();
        let finished = self.finished.recv_timeout(within).is_ok();
        if finished {
            let _ = thread.join();
        }
        finished
    }
}

impl Drop for LogGuard {
    fn drop(&mut self) {
        self.stop(LOG_GUARD_WAIT);
    }
}

/// The subscriber's writer: each line onto the log queue, never waiting (beyond the copy).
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

/// Why a line was not queued.
enum Refused {
    Full,
    Closed,
}

impl Write for LogLine<'_> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        // Lossy: never blocks (beyond the copy under the lock), never fails; a full or closed
        // queue drops the line and counts it. Whether it is closed is decided under the lock,
        // with the writer's last look.
        let w = self.writer;
        let queue = &w.queue;
        let queued =
            {
                let mut lines = queue.lock();
                if lines.closed {
                    Err(Refused::Closed)
                } else if lines.count >= queue.limit
                    || lines.bytes.len() + buf.len() > LOG_QUEUE_MAX_BYTES
                {
                    Err(Refused::Full)
                } else {
                    let half_bytes = LOG_QUEUE_MAX_BYTES / 2;
                    let below = lines.bytes.len() < half_bytes;
                    lines.bytes.extend_from_slice(buf);
                    lines.count += 1;
                    // This line made the queue half full, in lines or in bytes.
                    Ok(lines.count == queue.limit / 2 + 1
                        || (below && lines.bytes.len() >= half_bytes))
                }
            };
        match queued {
            // Half full: wake the writer now rather than at its next look.
            Ok(true) => {
                if let Some(t) = &w.thread {
                    t.unpark();
                }
            }
            Ok(false) => {}
            Err(Refused::Full) => queue.full.increment(1),
            Err(Refused::Closed) => queue.closed.increment(1),
        }
        Ok(buf.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

/// Where the writer thread puts lines: standard output (its own descriptor, a duplicate of
/// fd 1, so that nothing waits on `std::io::stdout()`'s lock while this thread is stuck in a
/// write). Never returns an error: lines it cannot write are counted.
pub struct Output {
    file: Option<std::fs::File>,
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
            failed: metrics::counter!(LOG_LINES_DROPPED, "reason" => "write_failed"),
        }
    }
}

impl Write for Output {
    /// Writes all of `lines` (the writer thread's batch); what cannot be written is counted
    /// and discarded.
    fn write(&mut self, lines: &[u8]) -> io::Result<usize> {
        let mut rest = lines;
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
            let lost = rest.iter().filter(|&&b| b == b'\n').count().max(1);
            self.failed.increment(lost as u64);
        }
        Ok(lines.len())
    }

    fn flush(&mut self) -> io::Result<()> {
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
            for reason in ["buffer_full", "write_failed", "closed"] {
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::mpsc;

    /// An output that keeps what it is given, and blocks every write until told to go on.
    struct Held {
        kept: Arc<Mutex<Vec<u8>>>,
        go: Option<mpsc::Receiver<()>>,
    }

    impl Write for Held {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            if let Some(go) = &self.go {
                let _ = go.recv();
            }
            self.kept.lock().unwrap().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    /// A writer into a shared buffer, for a subscriber.
    #[derive(Clone, Default)]
    struct Captured(Arc<Mutex<Vec<u8>>>);

    impl<'a> MakeWriter<'a> for Captured {
        type Writer = CapturedLine;
        fn make_writer(&'a self) -> CapturedLine {
            CapturedLine(Arc::clone(&self.0))
        }
    }

    struct CapturedLine(Arc<Mutex<Vec<u8>>>);

    impl Write for CapturedLine {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    /// The same events, inside and outside a span with fields of every kind, as JSON lines.
    fn lines_of(
        subscriber: impl tracing::Subscriber + Send + Sync,
        out: &Captured,
    ) -> Vec<serde_json::Value> {
        tracing::subscriber::with_default(subscriber, || {
            tracing::info!(plain = 1u64, "outside any span");
            let span = tracing::info_span!(
                "request",
                method = "POST",
                uri = %"/gait?x=\"quoted\"\n",
                id = 7i64,
                ratio = 0.25f64,
                ok = true,
            );
            let _entered = span.enter();
            tracing::info!(
                status = 200u64,
                latency = %"12µs",
                fraction = -1.5f64,
                flag = false,
                debug = ?Some("x"),
                "finished processing request"
            );
            tracing::warn!(nan = f64::NAN, "a \"quoted\" message\twith a tab");
            let empty = tracing::info_span!("bare");
            let _inner = empty.enter();
            tracing::info!("in a span without fields");
        });
        let text = String::from_utf8(out.0.lock().unwrap().clone()).unwrap();
        text.lines()
            .map(|l| {
                let mut v: serde_json::Value = serde_json::from_str(l).expect(l);
                v.as_object_mut().unwrap().remove("timestamp");
                v
            })
            .collect()
    }

    #[test]
    fn the_json_line_is_tracing_subscribers_json_line() {
        let theirs = Captured::default();
        let ours = Captured::default();
        let them = tracing_subscriber::fmt()
            .with_target(false)
            .with_writer(theirs.clone())
            .json()
            .flatten_event(true)
            .with_current_span(true)
            .with_span_list(false)
            .finish();
        let us = tracing_subscriber::fmt()
            .with_target(false)
            .with_writer(ours.clone())
            .fmt_fields(tracing_subscriber::fmt::format::JsonFields::new())
            .event_format(JsonLine)
            .finish();
        let (want, got) = (lines_of(them, &theirs), lines_of(us, &ours));
        assert_eq!(want.len(), 4);
        assert_eq!(got, want);
        // The keys in the same order too: timestamp, level, the event's fields, the span.
        let text = String::from_utf8(ours.0.lock().unwrap().clone()).unwrap();
        let second = text.lines().nth(1).unwrap();
        assert!(second.starts_with("{\"timestamp\":\""), "{second}");
        assert!(
            second.contains(
                "\"level\":\"INFO\",\"message\":\"finished processing request\",\"status\":200"
            ),
            "{second}"
        );
        assert!(second.ends_with("\"name\":\"request\"}}"), "{second}");
    }

    fn line(writer: &LogWriter, text: &str) {
        writer.make_writer().write_all(text.as_bytes()).unwrap();
    }

    #[test]
    fn every_line_before_close_is_written_and_none_after() {
        let kept = Arc::new(Mutex::new(Vec::new()));
        let output = Held {
            kept: Arc::clone(&kept),
            go: None,
        };
        let (writer, guard) = log_writer(output, 1000);
        for i in 0..500 {
            line(&writer, &format!("line {i}\n"));
        }
        assert!(guard.close(Duration::from_secs(10)), "the writer finished");
        line(&writer, "after close\n");
        let text = String::from_utf8(kept.lock().unwrap().clone()).unwrap();
        assert_eq!(text.lines().count(), 500);
        assert!(
            text.lines()
                .enumerate()
                .all(|(i, l)| l == format!("line {i}"))
        );
        assert!(!text.contains("after close"));
    }

    #[test]
    fn a_stuck_output_costs_lines_never_unbounded_memory_or_a_wait() {
        let kept = Arc::new(Mutex::new(Vec::new()));
        let (go, held) = mpsc::channel();
        let output = Held {
            kept: Arc::clone(&kept),
            go: Some(held),
        };
        let (writer, guard) = log_writer(output, 1_000_000);
        // The writer takes the first line and blocks writing it; then 16 MiB of 64 KiB lines
        // (a long URI each) arrive: the queue keeps at most 8 MiB of them.
        line(&writer, "first\n");
        std::thread::sleep(Duration::from_millis(100));
        let long = format!("{}\n", "x".repeat(64 * 1024 - 1));
        let started = std::time::Instant::now();
        for _ in 0..256 {
            line(&writer, &long);
        }
        assert!(started.elapsed() < Duration::from_secs(5), "a line waited");
        let queued = writer.queue.lock().bytes.len();
        assert!(queued <= LOG_QUEUE_MAX_BYTES, "{queued} bytes queued");
        assert!(
            queued >= LOG_QUEUE_MAX_BYTES - long.len(),
            "{queued} bytes queued"
        );
        // Unblocked, it writes out what it kept.
        drop(go);
        assert!(guard.close(Duration::from_secs(10)));
        let written = kept.lock().unwrap().len();
        assert_eq!(written, "first\n".len() + queued);
    }
}
