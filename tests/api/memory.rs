//! The memory bound of issue 15.1, measured on the real binary: clients that keep asking for
//! the largest answers and never read them, the resident set sampled throughout and after.
//! Ignored by default (about a minute); `.ci/run` runs it (`cargo test -- --ignored memory`),
//! and `bench/memory.py` takes the same figures on a release build.

use std::time::{Duration, Instant};

use tokio::io::AsyncWriteExt;
use tokio::net::{TcpSocket, TcpStream};

use crate::binary::Binary;

/// The Deployment's memory limit.
const POD_LIMIT_MIB: f64 = 256.0;

/// The resident set of `pid`, MiB.
fn rss_mib(pid: u32) -> f64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).expect("status");
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        .expect("VmRSS")
        / 1024.0
}

const TABLE: &str = r#"{"nominal": {"human_speed_mps": 1.3}, "from_speed": 0.05, "to_speed": 0.95, "count": 10000, "units": {"leg_length_m": 1.0, "gravity_mps2": 9.81}}"#;

fn request(what: &str) -> String {
    match what {
        "basin" => "GET /figures/basin?grid=true&resolution=1000 HTTP/1.1\r\nHost: x\r\nAccept: text/csv\r\n\r\n".to_owned(),
        _ => format!(
            "POST /control/table HTTP/1.1\r\nHost: x\r\nAccept: text/csv\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{TABLE}",
            TABLE.len()
        ),
    }
}

/// One hostile client until `stop`: asks, waits for the status line; a 503 it closes and asks
/// again after the Retry-After; an answer it leaves unread with its connection open, and asks
/// again at once. Returns (asked, shed).
async fn client(addr: std::net::SocketAddr, what: &str, stop: Instant) -> (usize, usize) {
    let request = request(what);
    let (mut asked, mut shed) = (0, 0);
    let mut held: Vec<TcpStream> = Vec::new();
    while Instant::now() < stop {
        let socket = TcpSocket::new_v4().expect("socket");
        socket.set_recv_buffer_size(4096).expect("SO_RCVBUF");
        let Ok(mut tcp) = socket.connect(addr).await else {
            continue;
        };
        if tcp.write_all(request.as_bytes()).await.is_err() {
            continue;
        }
        asked += 1;
        let mut head = [0u8; 12];
        let left = stop.saturating_duration_since(Instant::now());
        match tokio::time::timeout(left, tcp.peek(&mut head)).await {
            Ok(Ok(12)) if head.starts_with(b"HTTP/1.1 503") => {
                shed += 1;
                drop(tcp);
                tokio::time::sleep(Duration::from_secs(1)).await;
            }
            Ok(Ok(_)) => held.push(tcp),
            _ => {}
        }
    }
    (asked, shed)
}

/// Peak and after-burst resident set (MiB) of a fresh binary under `clients` clients of `what`
/// for `seconds`.
async fn measure(what: &str, clients: usize, seconds: u64) -> (f64, f64, usize, usize) {
    // The default write timeout (10 s): how long a non-reading client pins what it asked for.
    let binary = Binary::start(&["--heavy-concurrency", "2"]);
    let pid = binary.child.id();
    let addr = binary.addr.parse().expect("addr");
    let stop = Instant::now() + Duration::from_secs(seconds);
    let tasks: Vec<_> = (0..clients)
        .map(|_| {
            let what = what.to_owned();
            tokio::spawn(async move { client(addr, &what, stop).await })
        })
        .collect();
    let mut peak: f64 = 0.0;
    while Instant::now() < stop {
        peak = peak.max(rss_mib(pid));
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let (mut asked, mut shed) = (0, 0);
    for t in tasks {
        let (a, s) = t.await.expect("client");
        asked += a;
        shed += s;
    }
    // The clients are gone: their connections closed, the answers freed; the allocator has
    // had a moment to give the memory back.
    tokio::time::sleep(Duration::from_secs(3)).await;
    let after = rss_mib(pid);
    drop(binary);
    (peak, after, asked, shed)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "about a minute of hostile clients: .ci/run runs it"]
async fn memory_stays_bounded_under_clients_that_never_read_large_answers() {
    // Before: 3 such clients of the basin grid drove the resident set to 1.2-1.9 GB, 10 of
    // 10,000-row tables to 831 MB (a release build; this debug build computes more slowly,
    // so it asks less often, but each answer pinned is as large).
    let mut report = Vec::new();
    for (what, clients) in [("basin", 3), ("basin", 10), ("table", 10)] {
        let (peak, after, asked, shed) = measure(what, clients, 12).await;
        report.push(format!(
            "{clients} non-reading clients of {what}: peak {peak:.0} MiB, after {after:.0} MiB ({asked} asked, {shed} shed)"
        ));
        assert!(
            peak < 0.75 * POD_LIMIT_MIB,
            "{what}, {clients} clients: peak resident set {peak:.0} MiB\n{report:#?}"
        );
        assert!(
            after < 80.0,
            "{what}, {clients} clients: {after:.0} MiB resident after the burst\n{report:#?}"
        );
    }
    eprintln!("{}", report.join("\n"));
}
