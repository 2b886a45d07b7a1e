//! The real `compass-gait` binary: graceful shutdown on SIGTERM and Ctrl-C (SIGINT) with a
//! request in flight, the grace period, and its logs (JSON lines carrying the request id).

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

use serde_json::Value;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;

/// The binary, serving on an ephemeral port; killed if a test leaves it running.
pub(crate) struct Binary {
    pub(crate) child: Child,
    lines: Receiver<String>,
    /// Every stdout line read so far.
    pub(crate) seen: Vec<String>,
    pub(crate) addr: String,
}

impl Binary {
    /// Starts `compass-gait --addr 127.0.0.1:0 ARGS` and waits for its `listening` line.
    pub(crate) fn start(args: &[&str]) -> Self {
        let mut child = Command::new(env!("CARGO_BIN_EXE_compass-gait"))
            .args(["--addr", "127.0.0.1:0", "--log-format", "json"])
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("spawn compass-gait");
        let stdout = child.stdout.take().expect("stdout");
        let (tx, lines) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        let mut binary = Binary {
            child,
            lines,
            seen: Vec::new(),
            addr: String::new(),
        };
        let listening = binary.wait_for_log(|v| v["message"] == "listening");
        binary.addr = listening["addr"].as_str().expect("addr").to_owned();
        binary
    }

    /// Reads log lines until one parses as JSON and satisfies `pred` (at most 10 s).
    pub(crate) fn wait_for_log(&mut self, pred: impl Fn(&Value) -> bool) -> Value {
        let deadline = Instant::now() + Duration::from_secs(10);
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            let line = self
                .lines
                .recv_timeout(left)
                .unwrap_or_else(|_| panic!("no such log line; saw {:#?}", self.seen));
            self.seen.push(line.clone());
            if let Ok(v) = serde_json::from_str::<Value>(&line)
                && pred(&v)
            {
                return v;
            }
        }
    }

    /// Sends `signal` (`TERM`, `INT`) to the process.
    fn signal(&self, signal: &str) {
        let status = Command::new("kill")
            .args([format!("-{signal}"), self.child.id().to_string()])
            .status()
            .expect("kill");
        assert!(status.success());
    }

    /// Waits at most `limit` for the process to exit.
    fn wait(&mut self, limit: Duration) -> Option<ExitStatus> {
        let deadline = Instant::now() + limit;
        while Instant::now() < deadline {
            if let Some(status) = self.child.try_wait().expect("try_wait") {
                return Some(status);
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        None
    }

    /// The rest of stdout, once the process has exited.
    fn drain(&mut self) -> &[String] {
        while let Ok(line) = self.lines.recv_timeout(Duration::from_secs(2)) {
            self.seen.push(line);
        }
        &self.seen
    }
}

impl Drop for Binary {
    fn drop(&mut self) {
        if self.child.try_wait().ok().flatten().is_none() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}

const BODY: &str = r#"{"step_length": 0.73, "speed": 0.41}"#;

/// Opens a `POST /gait` and sends its head and the first half of its body, so that the
/// request is in flight on the server until the rest is sent.
async fn start_request(addr: &str) -> (TcpStream, &'static str) {
    let mut tcp = tokio::time::timeout(Duration::from_secs(5), TcpStream::connect(addr))
        .await
        .expect("connect timed out")
        .expect("connect");
    let head = format!(
        "POST /gait HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nx-request-id: in-flight-1\r\n\r\n",
        BODY.len()
    );
    let (first, rest) = BODY.split_at(BODY.len() / 2);
    tcp.write_all(head.as_bytes()).await.expect("write head");
    tcp.write_all(first.as_bytes()).await.expect("write body");
    tcp.flush().await.expect("flush");
    (tcp, rest)
}

/// Whether a new connection to `addr` is refused, trying for at most 5 s.
async fn refuses_connections(addr: &str) -> bool {
    let deadline = Instant::now() + Duration::from_secs(5);
    while Instant::now() < deadline {
        match tokio::time::timeout(Duration::from_secs(1), TcpStream::connect(addr)).await {
            Ok(Err(_)) => return true,
            Ok(Ok(_)) | Err(_) => tokio::time::sleep(Duration::from_millis(20)).await,
        }
    }
    false
}

async fn an_in_flight_request_completes_after(signal: &str) {
    let mut server = Binary::start(&["--shutdown-grace-ms", "10000"]);
    let addr = server.addr.clone();
    let (mut tcp, rest) = start_request(&addr).await;
    // Let the server read the head and start on the request.
    tokio::time::sleep(Duration::from_millis(300)).await;

    server.signal(signal);
    server.wait_for_log(|v| {
        v["message"]
            .as_str()
            .is_some_and(|m| m.starts_with("shutting down"))
    });
    assert!(
        refuses_connections(&addr).await,
        "new connections were still accepted after SIG{signal}"
    );
    assert!(
        server.child.try_wait().expect("try_wait").is_none(),
        "the process exited with a request in flight"
    );

    tcp.write_all(rest.as_bytes()).await.expect("finish body");
    let mut response = Vec::new();
    tokio::time::timeout(Duration::from_secs(10), tcp.read_to_end(&mut response))
        .await
        .expect("no answer within 10 s")
        .expect("read");
    let response = String::from_utf8(response).expect("utf-8");
    assert!(response.starts_with("HTTP/1.1 200"), "{response}");
    let (head, body) = response.split_once("\r\n\r\n").expect("head and body");
    assert!(
        head.to_ascii_lowercase()
            .contains("x-request-id: in-flight-1")
    );
    let gait: Value = serde_json::from_str(body).expect("a complete JSON body");
    assert_eq!(gait["step_length"], 0.73);
    assert!(gait["ground_force"]["midstance"].is_f64(), "{gait}");

    let status = server
        .wait(Duration::from_secs(10))
        .expect("the process did not exit within 10 s of the request ending");
    assert!(status.success(), "exit status {status}");
    let lines = server.drain();
    assert!(
        lines.iter().any(|l| l.contains("\"stopped\"")),
        "{lines:#?}"
    );
}

#[tokio::test]
async fn on_sigterm_an_in_flight_request_completes_new_connections_are_refused_and_it_exits_0() {
    an_in_flight_request_completes_after("TERM").await;
}

#[tokio::test]
async fn on_ctrl_c_an_in_flight_request_completes_new_connections_are_refused_and_it_exits_0() {
    an_in_flight_request_completes_after("INT").await;
}

#[tokio::test]
async fn a_request_that_outlasts_the_grace_period_does_not_keep_the_process_alive() {
    let mut server = Binary::start(&["--shutdown-grace-ms", "500"]);
    let (_tcp, _never_sent) = start_request(&server.addr.clone()).await;
    tokio::time::sleep(Duration::from_millis(200)).await;
    let started = Instant::now();
    server.signal("TERM");
    let status = server
        .wait(Duration::from_secs(10))
        .expect("the process outlived its grace period by 10 s");
    assert!(status.success(), "exit status {status}");
    assert!(
        started.elapsed() >= Duration::from_millis(400),
        "exited before the grace period: {:?}",
        started.elapsed()
    );
    let lines = server.drain();
    assert!(
        lines.iter().any(|l| l.contains("grace period over")),
        "{lines:#?}"
    );
}

#[tokio::test]
async fn json_logs_are_one_json_object_a_line_and_carry_the_request_id() {
    let mut server = Binary::start(&[]);
    let client = reqwest::Client::builder()
        .timeout(Duration::from_secs(10))
        .build()
        .expect("client");
    let r = client
        .post(format!("http://{}/gait", server.addr))
        .header("x-request-id", "trace-me-5150")
        .json(&serde_json::json!({"step_length": 0.73, "speed": 0.41}))
        .send()
        .await
        .expect("request");
    assert_eq!(r.status(), 200);
    let line = server.wait_for_log(|v| v["span"]["request_id"] == "trace-me-5150");
    assert_eq!(line["span"]["uri"], "/gait");
    assert_eq!(line["status"], 200);
    assert_eq!(line["level"], "INFO");
    server.signal("TERM");
    assert!(server.wait(Duration::from_secs(10)).is_some());
    for l in server.drain() {
        assert!(
            serde_json::from_str::<Value>(l).is_ok_and(|v| v.is_object()),
            "not a JSON object: {l}"
        );
    }
}

#[test]
fn text_logs_are_the_default_are_not_json_and_carry_no_colour_codes_into_a_pipe() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_compass-gait"))
        .args(["--addr", "127.0.0.1:0"])
        .env_remove("COMPASS_GAIT_LOG_FORMAT")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    let stdout = child.stdout.take().expect("stdout");
    let (tx, rx) = channel();
    std::thread::spawn(move || {
        let mut first = String::new();
        let _ = BufReader::new(stdout).read_line(&mut first);
        let _ = tx.send(first);
    });
    let first = rx.recv_timeout(Duration::from_secs(10));
    let _ = child.kill();
    let _ = child.wait();
    let first = first.expect("no log line within 10 s");
    assert!(first.contains("listening"), "{first}");
    assert!(serde_json::from_str::<Value>(&first).is_err(), "{first}");
    // A log collector reading a pipe must not get terminal escape sequences.
    assert!(!first.contains('\u{1b}'), "{first:?}");
}

#[test]
fn every_setting_of_the_binary_is_in_the_readme_with_its_variable_and_default() {
    use clap::CommandFactory;
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let cli = compass_gait::config::Cli::command();
    let mut checked = 0;
    // Each subcommand's settings are looked up in its own table: the serve table comes
    // first, the healthcheck's after its heading.
    let healthcheck_at = readme
        .find("The healthcheck's own settings")
        .expect("README's healthcheck settings");
    for (sub, table) in [
        ("serve", &readme[..healthcheck_at]),
        ("healthcheck", &readme[healthcheck_at..]),
    ] {
        let command = cli.find_subcommand(sub).expect("subcommand");
        for arg in command.get_arguments() {
            let (Some(long), Some(env)) = (arg.get_long(), arg.get_env()) else {
                continue;
            };
            let row = format!("| `--{long}` | `{}` |", env.to_string_lossy());
            let line = table
                .lines()
                .find(|l| l.starts_with(&row))
                .unwrap_or_else(|| panic!("README's {sub} table lacks {row}"));
            let default: Vec<String> = arg
                .get_default_values()
                .iter()
                .map(|v| v.to_string_lossy().into_owned())
                .collect();
            let default = default.join(",");
            if !default.is_empty() {
                assert!(
                    line.contains(&format!("| `{default}`")),
                    "README gives another default than `{default}`: {line}"
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 12, "only {checked} settings found");
}

/// A free port on 127.0.0.1 (bound, then released for the binary to take).
fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .expect("a free port")
        .port()
}

/// `GET path` on `addr` with a fresh connection: the status code, or None (no answer in 5 s).
async fn status_of(addr: &str, path: &str) -> Option<u16> {
    let exchange = async {
        let mut tcp = TcpStream::connect(addr).await.ok()?;
        let request = format!("GET {path} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
        tcp.write_all(request.as_bytes()).await.ok()?;
        let mut head = [0u8; 12];
        tcp.read_exact(&mut head).await.ok()?;
        std::str::from_utf8(&head[9..12]).ok()?.parse().ok()
    };
    tokio::time::timeout(Duration::from_secs(5), exchange)
        .await
        .ok()
        .flatten()
}

/// Waits (at most 10 s) until the server at `addr` answers `/healthz`.
async fn wait_until_up(addr: &str, child: &mut Child) {
    let deadline = Instant::now() + Duration::from_secs(10);
    while Instant::now() < deadline {
        if let Some(status) = child.try_wait().expect("try_wait") {
            panic!("the server exited at start: {status}");
        }
        if status_of(addr, "/healthz").await == Some(200) {
            return;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    panic!("the server at {addr} did not come up within 10 s");
}

/// Waits at most `limit` for `child` to exit.
fn wait_for_exit(child: &mut Child, limit: Duration) -> Option<ExitStatus> {
    let deadline = Instant::now() + limit;
    while Instant::now() < deadline {
        if let Some(status) = child.try_wait().expect("try_wait") {
            return Some(status);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    None
}

#[tokio::test]
async fn with_stdout_a_pipe_nobody_drains_the_server_keeps_answering_and_stops_within_the_grace() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_compass-gait"))
        .args(["--addr", "127.0.0.1:0", "--log-format", "json"])
        .args(["--log-buffer-lines", "64", "--shutdown-grace-ms", "1500"])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn compass-gait");
    // Read up to the `listening` line, then never again: the pipe fills (64 KiB), and every
    // write the server makes to it would block.
    let mut stdout = BufReader::new(child.stdout.take().expect("stdout"));
    let addr = {
        let mut line = String::new();
        loop {
            line.clear();
            assert!(
                stdout.read_line(&mut line).expect("read") > 0,
                "no listening line"
            );
            if let Ok(v) = serde_json::from_str::<Value>(&line)
                && v["message"] == "listening"
            {
                break v["addr"].as_str().expect("addr").to_owned();
            }
        }
    };
    let client = reqwest::Client::builder()
        .timeout(Duration::from_secs(5))
        .build()
        .expect("client");
    // Far more lines than the pipe and the log buffer hold (the old synchronous logging
    // stopped answering after about 370). A gait, whose access line is at INFO (a health
    // check's is at DEBUG).
    for i in 0..1500 {
        let r = client
            .post(format!("http://{addr}/gait"))
            .header("content-type", "application/json")
            .body(r#"{"step_length": 0.73, "speed": 0.41}"#)
            .send()
            .await
            .unwrap_or_else(|e| panic!("request {i} failed with stdout blocked: {e}"));
        assert_eq!(r.status(), 200, "request {i}");
    }
    let metrics = client
        .get(format!("http://{addr}/metrics"))
        .send()
        .await
        .expect("metrics")
        .text()
        .await
        .expect("body");
    let dropped: f64 = metrics
        .lines()
        .find_map(|l| {
            l.strip_prefix("compass_gait_log_lines_dropped_total{reason=\"buffer_full\"} ")
        })
        .unwrap_or_else(|| panic!("no dropped-lines counter in\n{metrics}"))
        .trim()
        .parse()
        .expect("a number");
    assert!(dropped >= 1000.0, "only {dropped} lines counted as dropped");

    let started = Instant::now();
    let kill = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(kill.success());
    let status = wait_for_exit(&mut child, Duration::from_secs(5))
        .expect("the server did not stop on SIGTERM with its stdout blocked");
    assert!(
        started.elapsed() < Duration::from_millis(1500) + Duration::from_secs(1),
        "stopping took {:?}, past the grace",
        started.elapsed()
    );
    assert!(status.success(), "exit status {status}");
    drop(stdout);
}

#[tokio::test]
async fn with_stdout_and_stderr_unwritable_or_closed_the_server_serves_and_exits_0() {
    for case in ["/dev/full", "a closed pipe", "closed descriptors"] {
        let port = free_port();
        let addr = format!("127.0.0.1:{port}");
        let binary = env!("CARGO_BIN_EXE_compass-gait");
        let args = ["--addr", addr.as_str(), "--log-format", "text"];
        let mut command = if case == "closed descriptors" {
            // The shell closes 1 and 2 before the binary starts.
            let mut c = Command::new("sh");
            c.arg("-c")
                .arg(r#"exec "$0" "$@" >&- 2>&-"#)
                .arg(binary)
                .args(args);
            c
        } else {
            let mut c = Command::new(binary);
            c.args(args);
            c
        };
        command.stdin(Stdio::null());
        match case {
            "/dev/full" => {
                let full = || {
                    std::fs::OpenOptions::new()
                        .write(true)
                        .open("/dev/full")
                        .expect("/dev/full")
                };
                command.stdout(full()).stderr(full());
            }
            "a closed pipe" => {
                command.stdout(Stdio::piped()).stderr(Stdio::piped());
            }
            _ => {}
        }
        let mut child = command.spawn().expect("spawn");
        // Nobody will ever read these: every write gets EPIPE.
        drop(child.stdout.take());
        drop(child.stderr.take());
        wait_until_up(&addr, &mut child).await;
        for _ in 0..50 {
            assert_eq!(status_of(&addr, "/healthz").await, Some(200), "{case}");
        }
        assert_eq!(
            status_of(&addr, "/no/such/route").await,
            Some(404),
            "{case}"
        );
        let kill = Command::new("kill")
            .args(["-TERM", &child.id().to_string()])
            .status()
            .expect("kill");
        assert!(kill.success());
        let status = wait_for_exit(&mut child, Duration::from_secs(12))
            .unwrap_or_else(|| panic!("{case}: no exit on SIGTERM"));
        assert!(status.success(), "{case}: exit status {status}");
    }
}

#[test]
fn openapi_into_a_closed_pipe_or_a_full_disk_exits_quietly_without_a_panic() {
    use std::io::Read;
    // `compass-gait openapi | head -c1`: the reader goes away after one byte.
    let mut child = Command::new(env!("CARGO_BIN_EXE_compass-gait"))
        .arg("openapi")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut stdout = child.stdout.take().expect("stdout");
    let mut first = [0u8; 1];
    stdout.read_exact(&mut first).expect("one byte");
    drop(stdout);
    let output = child.wait_with_output().expect("wait");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{}: {stderr}", output.status);
    assert!(!stderr.contains("panicked"), "{stderr}");

    // `compass-gait openapi >/dev/full`: a failure, said in one line, no backtrace.
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let output = Command::new(env!("CARGO_BIN_EXE_compass-gait"))
        .arg("openapi")
        .stdout(full)
        .output()
        .expect("run");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        !stderr.contains("panicked") && !stderr.contains("backtrace"),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
}
