//! Slow and idle clients against the real accept loop (`compass_gait::run`), over raw TCP: a
//! client that stalls in its head or sits idle on a kept-alive connection is disconnected after
//! the header-read timeout, one that stalls in its body gets 408, one that stops reading its
//! answer is disconnected after the write timeout, and the connection cap holds new clients
//! back until a connection closes. Every wait here is bounded.

use std::time::{Duration, Instant};

use compass_gait::config::Config;
use serde_json::Value;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;

use crate::helpers::Server;

/// Generous bound on anything the server should do "at once" (a loaded 2-CPU machine).
const SLACK: Duration = Duration::from_secs(3);

/// The `HOST:PORT` of a server.
fn host(s: &Server) -> &str {
    s.base.strip_prefix("http://").expect("http base")
}

async fn connect(s: &Server) -> TcpStream {
    tokio::time::timeout(SLACK, TcpStream::connect(host(s)))
        .await
        .expect("connect timed out")
        .expect("connect")
}

/// Reads until the server closes the connection (EOF or reset), at most `limit`; `None` when
/// it was still open then. Returns what it sent before closing.
async fn read_until_closed(tcp: &mut TcpStream, limit: Duration) -> Option<Vec<u8>> {
    let mut out = Vec::new();
    let read = async {
        let mut buf = [0u8; 4096];
        loop {
            match tcp.read(&mut buf).await {
                Ok(0) | Err(_) => break,
                Ok(n) => out.extend_from_slice(&buf[..n]),
            }
        }
    };
    tokio::time::timeout(limit, read).await.ok().map(|()| out)
}

/// Reads one HTTP/1.1 response with a `Content-Length` body (at most `limit`): head and body.
async fn read_response(tcp: &mut TcpStream, limit: Duration) -> (String, String) {
    let read = async {
        let mut data = Vec::new();
        let mut buf = [0u8; 4096];
        loop {
            if let Some(end) = data.windows(4).position(|w| w == b"\r\n\r\n") {
                let head = String::from_utf8(data[..end].to_vec()).expect("utf-8 head");
                let length: usize = head
                    .lines()
                    .find_map(|l| {
                        let (name, value) = l.split_once(':')?;
                        name.eq_ignore_ascii_case("content-length")
                            .then(|| value.trim().parse().ok())?
                    })
                    .expect("content-length");
                if data.len() >= end + 4 + length {
                    let body = String::from_utf8(data[end + 4..end + 4 + length].to_vec())
                        .expect("utf-8 body");
                    return (head, body);
                }
            }
            let n = tcp.read(&mut buf).await.expect("read");
            assert!(
                n > 0,
                "closed mid-response: {:?}",
                String::from_utf8_lossy(&data)
            );
            data.extend_from_slice(&buf[..n]);
        }
    };
    tokio::time::timeout(limit, read)
        .await
        .expect("no whole response in time")
}

/// Sends `GET /healthz` on `tcp` (kept alive) and asserts a 200.
async fn healthz_on(tcp: &mut TcpStream) {
    tcp.write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
        .await
        .expect("write");
    let (head, body) = read_response(tcp, SLACK).await;
    assert!(head.starts_with("HTTP/1.1 200"), "{head}");
    assert!(body.contains("\"ok\""), "{body}");
}

#[tokio::test]
async fn a_client_that_stalls_in_its_headers_is_disconnected_while_healthz_keeps_answering() {
    let s = Server::with_args(&["--header-read-timeout-ms", "300"]).await;
    let mut stalled = Vec::new();
    for i in 0..20 {
        let mut tcp = connect(&s).await;
        let opened = Instant::now();
        // Half of them send part of a head, half send nothing at all.
        if i % 2 == 0 {
            tcp.write_all(b"POST /gait HTTP/1.1\r\nHost: x\r\n")
                .await
                .expect("write");
        }
        stalled.push((tcp, opened));
    }
    // The stalled sockets take nothing from other clients. Each check on a connection of its
    // own: a pooled keep-alive connection idle past the 300 ms would be closed by the server
    // as the client reused it (the race this test once lost through the client's pool).
    for _ in 0..5 {
        healthz_on(&mut connect(&s).await).await;
    }
    for (mut tcp, opened) in stalled {
        let sent = read_until_closed(&mut tcp, Duration::from_millis(300) + SLACK)
            .await
            .expect("a stalled connection was still open long after the header-read timeout");
        let after = opened.elapsed();
        assert!(
            after >= Duration::from_millis(250),
            "closed after {after:?}, before the header-read timeout"
        );
        // No request was read, so none is answered (at most an error status line).
        let sent = String::from_utf8_lossy(&sent);
        assert!(sent.is_empty() || sent.starts_with("HTTP/1.1 4"), "{sent}");
    }
    healthz_on(&mut connect(&s).await).await;
}

#[tokio::test]
async fn an_idle_kept_alive_connection_is_closed_after_the_header_read_timeout() {
    let s = Server::with_args(&["--header-read-timeout-ms", "1000"]).await;
    let mut tcp = connect(&s).await;
    // Requests well within the timeout of each other keep the connection open for longer
    // than the timeout: it bounds each wait, not the connection.
    healthz_on(&mut tcp).await;
    for _ in 0..4 {
        tokio::time::sleep(Duration::from_millis(400)).await;
        healthz_on(&mut tcp).await;
    }
    let idle_since = Instant::now();
    let sent = read_until_closed(&mut tcp, Duration::from_millis(1000) + SLACK)
        .await
        .expect("an idle kept-alive connection was still open long after the timeout");
    assert!(sent.is_empty(), "{:?}", String::from_utf8_lossy(&sent));
    assert!(
        idle_since.elapsed() >= Duration::from_millis(900),
        "closed after {:?} idle",
        idle_since.elapsed()
    );
}

#[tokio::test]
async fn a_client_that_stalls_in_its_body_gets_408_problem_json_and_the_connection_closes() {
    let s = Server::with_args(&["--request-timeout-ms", "300"]).await;
    let body = r#"{"step_length": 0.73, "speed": 0.41}"#;
    let mut tcp = connect(&s).await;
    let head = format!(
        "POST /gait HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n",
        body.len()
    );
    tcp.write_all(head.as_bytes()).await.expect("write head");
    tcp.write_all(&body.as_bytes()[..body.len() / 2])
        .await
        .expect("write half the body");
    let started = Instant::now();
    let sent = read_until_closed(&mut tcp, Duration::from_millis(300) + SLACK)
        .await
        .expect("no answer, or the connection stayed open");
    assert!(started.elapsed() >= Duration::from_millis(250));
    let sent = String::from_utf8(sent).expect("utf-8");
    let (head, body) = sent.split_once("\r\n\r\n").expect("head and body");
    assert!(head.starts_with("HTTP/1.1 408"), "{sent}");
    let head = head.to_ascii_lowercase();
    assert!(
        head.contains("content-type: application/problem+json"),
        "{head}"
    );
    assert!(head.contains("connection: close"), "{head}");
    assert!(!head.contains("retry-after"), "{head}");
    let problem: Value = serde_json::from_str(body).expect("a JSON body");
    assert_eq!(problem["type"], "/problems/request-timeout", "{problem}");
    assert_eq!(problem["status"], 408);
    assert!(problem["title"].is_string() && problem["detail"].is_string());

    // The whole body sent in time is answered as ever.
    let a = s
        .post(
            "/gait",
            &serde_json::json!({"step_length": 0.73, "speed": 0.41}),
        )
        .await;
    a.ok();
}

#[tokio::test]
async fn at_the_connection_cap_a_new_client_is_served_only_once_a_connection_closes() {
    let s = Server::with_args(&[
        "--max-connections",
        "2",
        "--header-read-timeout-ms",
        "20000",
    ])
    .await;
    // Two clients take the two connections (served, so certainly accepted), then sit idle.
    let mut first = connect(&s).await;
    healthz_on(&mut first).await;
    let mut second = connect(&s).await;
    healthz_on(&mut second).await;

    // A third reaches the listen backlog, but the server does not take it on ...
    let mut third = connect(&s).await;
    third
        .write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
        .await
        .expect("write");
    let mut buf = [0u8; 64];
    let early = tokio::time::timeout(Duration::from_millis(500), third.read(&mut buf)).await;
    assert!(
        early.is_err(),
        "the third connection was served over the cap: {early:?}"
    );
    // ... the two it has go on being served ...
    healthz_on(&mut second).await;

    // ... and once one of them closes, the third is.
    drop(first);
    let (head, body) = read_response(&mut third, SLACK).await;
    assert!(head.starts_with("HTTP/1.1 200"), "{head}");
    assert!(body.contains("\"ok\""), "{body}");
}

#[tokio::test]
async fn on_shutdown_idle_connections_are_closed_without_waiting_for_the_grace_period() {
    let s = Server::with_args(&["--shutdown-grace-ms", "10000"]).await;
    let mut idle = connect(&s).await;
    healthz_on(&mut idle).await;
    let started = Instant::now();
    s.stop().await;
    assert!(
        started.elapsed() < SLACK,
        "run took {:?} to return with only an idle connection open",
        started.elapsed()
    );
    assert!(
        read_until_closed(&mut idle, SLACK).await.is_some(),
        "the idle connection outlived the server"
    );
}

#[test]
fn the_connection_limits_must_be_positive() {
    let parse = |args: &[&str]| Config::from_args(args);
    assert!(parse(&["--max-connections", "0"]).is_err());
    assert!(parse(&["--header-read-timeout-ms", "0"]).is_err());
    let c = parse(&["--max-connections", "1", "--header-read-timeout-ms", "1"]).expect("valid");
    assert_eq!((c.max_connections, c.header_read_timeout_ms), (1, 1));
    let d = parse(&[]).expect("defaults");
    assert_eq!(
        (d.max_connections, d.header_read_timeout_ms),
        (10_000, 5000)
    );
}

/// Sends a request for the 1000 × 1000 basin grid as CSV (about 44 MB) on `tcp`.
async fn ask_for_a_large_answer(tcp: &mut TcpStream) {
    tcp.write_all(
        b"GET /figures/basin?grid=true&resolution=1000 HTTP/1.1\r\nHost: x\r\nAccept: text/csv\r\n\r\n",
    )
    .await
    .expect("write");
}

#[tokio::test]
async fn a_client_that_stops_reading_its_answer_is_disconnected_after_the_write_timeout() {
    let s = Server::with_args(&[
        "--max-connections",
        "1",
        "--write-timeout-ms",
        "300",
        "--header-read-timeout-ms",
        "20000",
    ])
    .await;
    // A client with a small receive window asks for far more than the socket buffers hold,
    // and reads nothing: the server's write stalls.
    let socket = tokio::net::TcpSocket::new_v4().expect("socket");
    socket.set_recv_buffer_size(4096).expect("SO_RCVBUF");
    let mut stuck = tokio::time::timeout(SLACK, socket.connect(host(&s).parse().expect("addr")))
        .await
        .expect("connect timed out")
        .expect("connect");
    ask_for_a_large_answer(&mut stuck).await;

    // It holds the only connection: the next client is served once the server gives up on it,
    // well before the default write timeout (10 s) would have.
    let started = Instant::now();
    let mut next = connect(&s).await;
    next.write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
        .await
        .expect("write");
    let (head, _) = read_response(&mut next, Duration::from_secs(8)).await;
    assert!(head.starts_with("HTTP/1.1 200"), "{head}");
    let waited = started.elapsed();
    assert!(
        waited >= Duration::from_millis(250),
        "served at once: {waited:?}"
    );

    // The stuck connection was closed: what was buffered, then the end.
    let got = read_until_closed(&mut stuck, Duration::from_secs(10))
        .await
        .expect("the stuck connection is still open");
    assert!(got.starts_with(b"HTTP/1.1 200"));
    assert!(
        got.len() < 44_000_000,
        "it got the whole answer: {}",
        got.len()
    );
}

#[tokio::test]
async fn a_client_that_reads_slowly_still_gets_its_whole_answer() {
    let s = Server::with_args(&["--write-timeout-ms", "300"]).await;
    let mut slow = connect(&s).await;
    slow.write_all(
        b"GET /figures/basin?grid=true&resolution=100 HTTP/1.1\r\nHost: x\r\nAccept: text/csv\r\nConnection: close\r\n\r\n",
    )
    .await
    .expect("write");
    // Pauses of 150 ms between reads, each under the write timeout: the server keeps waiting.
    let mut data = Vec::new();
    let mut buf = vec![0u8; 64 * 1024];
    let read = async {
        loop {
            match slow.read(&mut buf).await {
                Ok(0) | Err(_) => break,
                Ok(n) => data.extend_from_slice(&buf[..n]),
            }
            tokio::time::sleep(Duration::from_millis(150)).await;
        }
    };
    tokio::time::timeout(Duration::from_secs(60), read)
        .await
        .expect("the slow read did not finish");
    let text = String::from_utf8(data).expect("utf-8");
    let (head, body) = text.split_once("\r\n\r\n").expect("a head");
    let length: usize = head
        .lines()
        .find_map(|l| {
            let (name, value) = l.split_once(':')?;
            name.eq_ignore_ascii_case("content-length")
                .then(|| value.trim().parse().ok())?
        })
        .expect("content-length");
    assert_eq!(body.len(), length, "the answer was cut short");
}

#[tokio::test]
async fn clients_stalling_in_their_bodies_hold_no_share_of_the_heavy_routes() {
    let s = Server::with_args(&["--heavy-concurrency", "1", "--request-timeout-ms", "5000"]).await;
    let body = r#"{"nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37, "step_count": 3}"#;
    // Two clients start heavy requests and stall half-way through their bodies ...
    let mut stalled = Vec::new();
    for path in ["/simulate", "/control/table"] {
        let mut tcp = connect(&s).await;
        let head = format!(
            "POST {path} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n",
            body.len()
        );
        tcp.write_all(head.as_bytes()).await.expect("write head");
        tcp.write_all(&body.as_bytes()[..10]).await.expect("write");
        stalled.push(tcp);
    }
    tokio::time::sleep(Duration::from_millis(200)).await;
    // ... and the one heavy slot is still free for a client that sends its request whole.
    for _ in 0..3 {
        let a = s
            .post("/simulate", &serde_json::from_str::<Value>(body).unwrap())
            .await;
        a.ok();
    }
    // A body over the limit on a heavy route is still 413.
    let big = Server::with_args(&["--body-limit-bytes", "1024"]).await;
    let mut huge = serde_json::from_str::<Value>(body).unwrap();
    huge["disturbances"] = serde_json::json!(vec![
        serde_json::json!({"step": 0, "delta_speed": 0.0});
        100
    ]);
    big.post("/simulate", &huge).await.problem(413);
    drop(stalled);
}

#[tokio::test]
async fn a_steady_slow_reader_of_a_large_answer_is_not_cut_off_by_the_write_timeout() {
    // The kernel wakes a stalled writer only once about a third of its send buffer (up to
    // 4 MB) has drained. A reader that takes bytes all the time, but less than that third per
    // write timeout, is still making progress and must get its whole answer (6 MB here).
    let s = Server::with_args(&["--write-timeout-ms", "200"]).await;
    let mut slow = connect(&s).await;
    slow.write_all(
        b"GET /figures/basin?grid=true&resolution=370 HTTP/1.1\r\nHost: x\r\nAccept: text/csv\r\nConnection: close\r\n\r\n",
    )
    .await
    .expect("write");
    // 48 KiB every 30 ms: about 1.6 MB/s, a third of a 4 MB buffer in 0.8 s, four write
    // timeouts.
    let mut data = Vec::new();
    let mut buf = vec![0u8; 48 * 1024];
    let read = async {
        loop {
            match slow.read(&mut buf).await {
                Ok(0) | Err(_) => break,
                Ok(n) => data.extend_from_slice(&buf[..n]),
            }
            tokio::time::sleep(Duration::from_millis(30)).await;
        }
    };
    tokio::time::timeout(Duration::from_secs(30), read)
        .await
        .expect("the slow read did not finish in 30 s");
    let end = data
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("a head");
    let head = String::from_utf8_lossy(&data[..end]);
    assert!(head.starts_with("HTTP/1.1 200"), "{head}");
    let length: usize = head
        .lines()
        .find_map(|l| {
            let (name, value) = l.split_once(':')?;
            name.eq_ignore_ascii_case("content-length")
                .then(|| value.trim().parse().ok())?
        })
        .expect("content-length");
    assert!(length > 5_000_000, "a smaller answer than meant: {length}");
    assert_eq!(data.len() - end - 4, length, "the answer was cut short");
}

#[tokio::test]
async fn a_declared_content_length_over_the_body_limit_is_413_problem_json_at_once() {
    let s = Server::with_args(&["--body-limit-bytes", "1024"]).await;
    for path in ["/gait", "/simulate"] {
        let mut tcp = connect(&s).await;
        let head = format!(
            "POST {path} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 10000000\r\n\r\n{{\"step"
        );
        tcp.write_all(head.as_bytes()).await.expect("write head");
        let started = Instant::now();
        // The default request timeout is 10 s: the answer must come well before it.
        let (head, body) = read_response(&mut tcp, SLACK).await;
        assert!(
            started.elapsed() < SLACK,
            "{path} took {:?}",
            started.elapsed()
        );
        assert!(head.starts_with("HTTP/1.1 413"), "{path}: {head}");
        assert!(
            head.to_ascii_lowercase()
                .contains("content-type: application/problem+json"),
            "{head}"
        );
        let problem: Value = serde_json::from_str(&body).expect("a JSON body");
        assert_eq!(problem["type"], "/problems/payload-too-large", "{problem}");
        assert_eq!(problem["status"], 413);
        // The body is not read: the server closes the connection instead.
        assert!(
            read_until_closed(&mut tcp, SLACK).await.is_some(),
            "the connection stayed open"
        );
    }
    // A declared length within the limit is read and answered as ever.
    s.post(
        "/gait",
        &serde_json::json!({"step_length": 0.73, "speed": 0.41}),
    )
    .await
    .ok();
}

#[tokio::test]
async fn a_uri_too_long_is_414_and_headers_too_large_are_431_problem_json() {
    let s = Server::start().await;
    let long_uri = format!("/figures/basin?resolution=10&x={}", "a".repeat(9000));
    let a = s.get(&long_uri).await;
    let p = a.problem(414);
    assert_eq!(p["type"], "/problems/uri-too-long", "{}", a.text);

    let r = s
        .client
        .get(format!("{}/healthz", s.base))
        .header("x-padding", "b".repeat(40 * 1024))
        .send()
        .await
        .expect("request");
    assert_eq!(r.status(), 431);
    assert_eq!(r.headers()["content-type"], "application/problem+json");
    let body: Value = r.json().await.expect("json");
    assert_eq!(body["type"], "/problems/headers-too-large", "{body}");
    assert_eq!(body["status"], 431);

    // Just under both limits, the request is served.
    s.get(&format!("/healthz?x={}", "a".repeat(8000)))
        .await
        .ok();
}

#[tokio::test]
async fn a_malformed_request_line_gets_the_http_librarys_bare_400_and_the_connection_closes() {
    // hyper answers a head it cannot parse itself, before any of the service's code runs: an
    // empty 400 (the README says so). This pins that behaviour.
    let s = Server::start().await;
    let mut tcp = connect(&s).await;
    tcp.write_all(b"GET /healthz HTTP/1.1 extra\r\nHost: x\r\n\r\n")
        .await
        .expect("write");
    let sent = read_until_closed(&mut tcp, SLACK)
        .await
        .expect("the connection stayed open");
    let sent = String::from_utf8_lossy(&sent);
    assert!(sent.starts_with("HTTP/1.1 400"), "{sent}");
    assert!(
        sent.to_ascii_lowercase().contains("content-length: 0"),
        "{sent}"
    );
    s.get("/healthz").await.ok();
}

#[test]
fn a_request_timeout_of_zero_is_refused_like_the_other_timeouts() {
    assert!(Config::from_args(&["--request-timeout-ms", "0"]).is_err());
    let c = Config::from_args(&["--request-timeout-ms", "1"]).expect("valid");
    assert_eq!(c.request_timeout_ms, 1);
}
