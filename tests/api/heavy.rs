//! Admission by cost, through the real service: a heavy answer keeps its slot (and its bytes
//! count against the answer budget) until it has been written, a long `/control` batch is a
//! heavy request, and `/healthz` stays fast under a flood of batches.

use std::time::{Duration, Instant};

use serde_json::{Value, json};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpSocket, TcpStream};

use crate::helpers::{Answer, Server};

/// A basin grid as CSV: about 11 MB, far more than the kernel buffers of a connection whose
/// client reads nothing.
const BIG_ANSWER: &str = "/figures/basin?grid=true&resolution=500";

/// A client that asks for `path` as CSV and, once its answer has begun (the status line read:
/// the answer is built and holds its slot), reads no more of it: a small receive buffer, so
/// the server's writes stall soon. Dropping it closes the connection. Asked again while
/// another request holds the slot (a 503), for at most 30 s.
async fn non_reader(s: &Server, path: &str) -> TcpStream {
    let addr = s.base.trim_start_matches("http://").parse().expect("addr");
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let socket = TcpSocket::new_v4().expect("socket");
        socket.set_recv_buffer_size(4096).expect("SO_RCVBUF");
        let mut tcp = socket.connect(addr).await.expect("connect");
        let request = format!("GET {path} HTTP/1.1\r\nHost: x\r\nAccept: text/csv\r\n\r\n");
        tcp.write_all(request.as_bytes()).await.expect("write");
        let mut status = [0u8; 12];
        tcp.read_exact(&mut status).await.expect("the status line");
        if &status == b"HTTP/1.1 200" {
            return tcp;
        }
        assert!(Instant::now() < deadline, "never admitted: {status:?}");
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// A `/control` batch of `n` entries.
fn batch(n: usize) -> Value {
    let speeds: Vec<f64> = (0..n).map(|i| 0.2 + 0.5 * i as f64 / n as f64).collect();
    json!({"nominal": {"human_speed_mps": 1.3}, "measured_speeds": speeds, "strategy": "optimal"})
}

/// Asks `ask` every 50 ms until `until` holds of its answer, for at most `limit`.
async fn poll<F, Fut>(limit: Duration, mut ask: F, until: impl Fn(&Answer) -> bool) -> Answer
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = Answer>,
{
    let deadline = Instant::now() + limit;
    loop {
        let a = ask().await;
        if until(&a) || Instant::now() > deadline {
            return a;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

#[track_caller]
fn assert_shed(a: &Answer, retry_after: &str) {
    let p = a.problem(503);
    assert_eq!(p["type"], "/problems/overloaded", "{p}");
    assert_eq!(a.headers["retry-after"], retry_after);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_heavy_answer_its_client_does_not_read_keeps_its_slot_until_the_connection_drops() {
    // Before: the slot was given back as soon as the answer was built, so every client that
    // stopped reading pinned a whole answer while the next request was admitted.
    let s = Server::with_args(&[
        "--heavy-concurrency",
        "1",
        "--retry-after-s",
        "4",
        "--write-timeout-ms",
        "60000",
        // The grid takes seconds in this debug build on a loaded machine: past the default
        // limit it would be cancelled with a 503, and its slot given back early.
        "--request-timeout-ms",
        "120000",
    ])
    .await;
    let reader = non_reader(&s, BIG_ANSWER).await;
    let capture = || s.get("/figures/capture?resolution=5");
    // Once its answer is built, the stalled client still holds the one heavy slot.
    let a = poll(Duration::from_secs(30), capture, |a| a.status == 503).await;
    assert_shed(&a, "4");
    tokio::time::sleep(Duration::from_millis(300)).await;
    assert_shed(&capture().await, "4");
    // A long batch is a heavy request: shed too, with the same Retry-After; a short one and
    // the light routes are served.
    assert_shed(&s.post("/control", &batch(17)).await, "4");
    let short = s.post("/control", &batch(16)).await;
    assert_eq!(short.ok()["results"].as_array().map(Vec::len), Some(16));
    s.get("/healthz").await.ok();

    // The client goes away: its slot is free again, for figures and long batches alike.
    drop(reader);
    let a = poll(Duration::from_secs(10), capture, |a| a.status == 200).await;
    a.ok();
    let long = s.post("/control", &batch(1024)).await;
    assert_eq!(long.ok()["results"].as_array().map(Vec::len), Some(1024));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn heavy_requests_are_shed_while_unwritten_answers_hold_the_answer_budget() {
    let s = Server::with_args(&[
        "--heavy-concurrency",
        "4",
        "--answer-budget-bytes",
        "1000000",
        "--write-timeout-ms",
        "60000",
        // The grid takes seconds in this debug build on a loaded machine: past the default
        // limit it would be cancelled with a 503, and its slot given back early.
        "--request-timeout-ms",
        "120000",
    ])
    .await;
    let reader = non_reader(&s, BIG_ANSWER).await;
    let capture = || s.get("/figures/capture?resolution=5");
    // Slots are free, but the unread answer holds more than the budget.
    let a = poll(Duration::from_secs(30), capture, |a| a.status == 503).await;
    assert_shed(&a, "1");
    let metrics = s.get("/metrics").await.text;
    assert!(
        metrics
            .lines()
            .any(|l| l.starts_with("compass_gait_heavy_shed_total{cause=\"answer_bytes\"}")),
        "{metrics}"
    );
    let in_flight = metrics
        .lines()
        .find_map(|l| l.strip_prefix("compass_gait_answer_bytes_in_flight "))
        .and_then(|v| v.trim().parse::<f64>().ok())
        .expect("the gauge");
    assert!(in_flight > 1e6, "{in_flight}");
    drop(reader);
    let a = poll(Duration::from_secs(10), capture, |a| a.status == 200).await;
    a.ok();
}

/// `/healthz`'s median and slowest latency while `connections` clients send 1024-entry
/// batches as fast as they are answered, for 3 s, to a server with these flags; and how many
/// batches were served and shed.
async fn healthz_under_a_batch_flood(
    args: &[&str],
    connections: usize,
) -> (Duration, Duration, usize, usize) {
    let s = Server::with_args(args).await;
    // The flood runs on a runtime (and thread) of its own, so that what slows /healthz down
    // is the server's work, not the flooding clients'.
    let body = serde_json::to_vec(&batch(1024)).expect("json");
    let url = format!("{}/control", s.base);
    let stop = Instant::now() + Duration::from_secs(3);
    let flood = std::thread::spawn(move || {
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .expect("runtime");
        runtime.block_on(async move {
            let client = reqwest::Client::new();
            let connections: Vec<_> = (0..connections)
                .map(|_| {
                    let (client, url, body) = (client.clone(), url.clone(), body.clone());
                    tokio::spawn(async move {
                        let (mut ok, mut shed) = (0, 0);
                        while Instant::now() < stop {
                            let r = client
                                .post(&url)
                                .header("content-type", "application/json")
                                .body(body.clone())
                                .send()
                                .await
                                .expect("request");
                            match r.status().as_u16() {
                                200 => ok += 1,
                                503 => shed += 1,
                                other => panic!("status {other}"),
                            }
                            let _ = r.bytes().await;
                        }
                        (ok, shed)
                    })
                })
                .collect();
            let (mut ok, mut shed) = (0, 0);
            for c in connections {
                let (o, sh) = c.await.expect("flood task");
                ok += o;
                shed += sh;
            }
            (ok, shed)
        })
    });
    tokio::time::sleep(Duration::from_millis(300)).await;
    // At least one request, however late a loaded machine wakes this task.
    let mut latencies = Vec::new();
    loop {
        let started = Instant::now();
        s.get("/healthz").await.ok();
        latencies.push(started.elapsed());
        if Instant::now() + Duration::from_millis(300) >= stop {
            break;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let (ok, shed) = flood.join().expect("flood thread");
    latencies.sort();
    let median = latencies[latencies.len() / 2];
    let max = latencies[latencies.len() - 1];
    (median, max, ok, shed)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn healthz_stays_fast_under_a_flood_of_long_batches() {
    // Before: a 1024-entry batch was light and computed on the async runtime (13 ms of CPU in
    // release, some 130 ms in this debug build), so a flood of them kept the runtime's
    // workers busy and /healthz waited behind them. `--max-light-batch 1024` is that old
    // behaviour, measured in the same run for comparison.
    let (old_median, old_max, ..) = healthz_under_a_batch_flood(
        &["--heavy-concurrency", "1", "--max-light-batch", "1024"],
        16,
    )
    .await;
    let (median, max, ok, shed) =
        healthz_under_a_batch_flood(&["--heavy-concurrency", "1"], 16).await;
    assert!(ok >= 1 && shed >= 16, "{ok} served, {shed} shed");
    assert!(
        median * 3 < old_median && max < Duration::from_secs(1),
        "/healthz under the flood: median {median:?}, max {max:?}; as light work: median \
         {old_median:?}, max {old_max:?}"
    );
    eprintln!(
        "/healthz under 16 connections of 1024-entry batches: median {median:?}, max {max:?} \
         (as light work: median {old_median:?}, max {old_max:?})"
    );
}

/// The costliest simulation the default limits allow: 10,000 steps, 5,000 target changes
/// between a slow and a fast gait that a push-off of at most 0.1 cannot make in one step, so
/// every other step is re-planned (about 12 CPU-seconds in release).
fn worst_simulation() -> Value {
    let changes: Vec<Value> = (0..10_000)
        .step_by(2)
        .map(|k| json!({"step": k, "target_speed": if (k / 2) % 2 == 1 { 0.12 } else { 0.75 }}))
        .collect();
    json!({
        "nominal": {"human_speed_mps": 1.3},
        "initial_speed": 0.37428616014110433,
        "step_count": 10_000,
        "strategy": "optimal",
        "recovery": "plan",
        "limits": {"max_push_off": 0.1},
        "target_changes": changes,
    })
}

/// `compass_gait_computations_cancelled_total{cause}` in the process's registry.
fn cancelled(cause: &str) -> f64 {
    let text = compass_gait::telemetry::metrics().render();
    let prefix = format!("compass_gait_computations_cancelled_total{{cause=\"{cause}\"}} ");
    text.lines()
        .find_map(|l| l.strip_prefix(&prefix)?.trim().parse().ok())
        .unwrap_or(0.0)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_simulation_its_client_abandons_stops_and_gives_its_slot_back() {
    // Before: the walk ran to its end (12 CPU-seconds in release, minutes here) holding the
    // one heavy slot, so every heavy request was shed meanwhile.
    let s = Server::with_args(&["--heavy-concurrency", "1"]).await;
    let before = cancelled("abandoned");
    let impatient = reqwest::Client::builder()
        .timeout(Duration::from_millis(300))
        .build()
        .expect("client");
    let sent = impatient
        .post(format!("{}/simulate", s.base))
        .json(&worst_simulation())
        .send()
        .await;
    assert!(sent.is_err(), "the walk answered within 0.3 s: {sent:?}");
    let hung_up = Instant::now();
    let capture = || s.get("/figures/capture?resolution=5");
    let a = poll(Duration::from_secs(5), capture, |a| a.status == 200).await;
    a.ok();
    let freed = hung_up.elapsed();
    assert!(
        freed < Duration::from_secs(2),
        "the slot came back after {freed:?}"
    );
    let deadline = Instant::now() + Duration::from_secs(2);
    while cancelled("abandoned") < before + 1.0 && Instant::now() < deadline {
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    assert!(cancelled("abandoned") >= before + 1.0, "not counted");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn work_past_the_time_limit_stops_with_its_503_and_gives_its_slot_back() {
    // Before: the client got its 503 at the time limit, but the work ran on and kept the slot.
    let s = Server::with_args(&["--heavy-concurrency", "1", "--request-timeout-ms", "400"]).await;
    let before = cancelled("abandoned") + cancelled("time_limit");
    let started = Instant::now();
    let a = s.post("/simulate", &worst_simulation()).await;
    let p = a.problem(503);
    assert_eq!(p["type"], "/problems/timeout", "{p}");
    assert!(
        started.elapsed() < Duration::from_secs(3),
        "{:?}",
        started.elapsed()
    );
    // The work stopped with its request: the next heavy request is served, not shed.
    let answered = Instant::now();
    let capture = || s.get("/figures/capture?resolution=5");
    let a = poll(Duration::from_secs(5), capture, |a| a.status == 200).await;
    a.ok();
    assert!(
        answered.elapsed() < Duration::from_secs(1),
        "the slot came back {:?} after the 503",
        answered.elapsed()
    );
    // A table and a basin grid past the limit stop the same way.
    let table = json!({"nominal": {"human_speed_mps": 1.3}, "from_speed": 0.05, "to_speed": 0.95, "count": 10000, "strategy": "optimal"});
    for _ in 0..2 {
        let a = s.post("/control/table", &table).await;
        if a.status == 200 {
            continue; // fast enough here: nothing to cancel
        }
        assert_eq!(a.problem(503)["type"], "/problems/timeout");
        let a = poll(Duration::from_secs(5), capture, |a| a.status == 200).await;
        a.ok();
    }
    // The grid on a server whose limit no machine computes and encodes a million cells within
    // (an idle machine takes up to 400 ms in a debug build; a release build here sometimes
    // did it within the 25 ms this test had, or finished just after its 503 uncancelled).
    let quick = Server::with_args(&["--heavy-concurrency", "1", "--request-timeout-ms", "2"]).await;
    let a = quick.get("/figures/basin?grid=true&resolution=1000").await;
    assert_eq!(a.problem(503)["type"], "/problems/timeout");
    let answered = Instant::now();
    let capture = || quick.get("/figures/capture?resolution=5");
    let a = poll(Duration::from_secs(5), capture, |a| a.status == 200).await;
    a.ok();
    assert!(
        answered.elapsed() < Duration::from_secs(1),
        "{:?}",
        answered.elapsed()
    );
    // The simulation and the grid were both stopped and counted (when the work noticed its
    // cancellation, which may be just after its slot is free): no machine computes the
    // million cells within 2 ms, so the grid is cancelled while it computes.
    let count = || cancelled("abandoned") + cancelled("time_limit");
    let deadline = Instant::now() + Duration::from_secs(2);
    while count() < before + 2.0 && Instant::now() < deadline {
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let after = count();
    assert!(after >= before + 2.0, "{before} → {after}");
}
