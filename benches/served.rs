//! The stack's cost with hyper in the loop, without the kernel: each router served by hyper's
//! HTTP/1.1 connection (as `server::serve` configures it: its timer, the header-read timeout,
//! keep-alive) over an in-memory pipe (`tokio::io::duplex`), one kept-alive connection per
//! bench, raw request bytes written and the whole answer read back, on one current-thread
//! runtime (as one worker serves a connection under `bench/load.sh`).
//!
//! `oneshot` (`benches/layers.rs`) hands the router a request whose body is all there: every
//! layer's future answers at its first poll. Under hyper the body arrives through hyper's own
//! channel from the connection's task, so a POST's handler waits at least once: every future
//! of the stack is polled twice, and what a layer does only for a request that waits (the
//! request timeout arms its timer) happens on every POST. Rows, each `oneshot` and `served`:
//!
//! - `healthz/…` and `echo/…`: the bare routes of `benches/layers.rs` (`GET /healthz` → "ok",
//!   `POST /echo` parsing the body and answering it back), then with the whole stack
//!   (`api::middleware::layers`), without a log subscriber and with the service's at `--log
//!   warn`;
//! - `gait/…`: `POST /gait`, the service's own handler on a bare router (the work, as
//!   `bench/baseline.rs` serves it), then the service's whole router (`compass_gait::app`, at
//!   `--log warn`);
//! - `echo/5` and `gait/5`: the whole stack with the service's subscriber at `info` (text):
//!   the access line, formatted on the request's thread, queued for the writer thread.
//!
//! `cargo bench --bench served`, then `bench/criterion_summary.py served`.

use std::time::Duration;

use axum::body::{Body, Bytes};
use axum::extract::Request;
use axum::routing::{get, post};
use axum::{Json, Router};
use compass_gait::api::middleware as mw;
use compass_gait::config::{Config, LogFormat};
use compass_gait::telemetry;
use criterion::{
    BenchmarkGroup, Criterion, criterion_group, criterion_main, measurement::WallTime,
};
use hyper::server::conn::http1;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::service::TowerToHyperService;
use serde_json::Value;
use tokio::io::{AsyncReadExt, AsyncWriteExt, DuplexStream};
use tower::ServiceExt;
use tracing_subscriber::EnvFilter;

const BODY: &str = r#"{"step_length": 0.73, "speed": 0.41}"#;
const LIMIT: usize = 256 * 1024;
const TIMEOUT: Duration = Duration::from_secs(10);

fn bare() -> Router {
    mw::fallbacks(
        Router::new()
            .route("/healthz", get(|| async { "ok" }))
            .route("/echo", post(|Json(v): Json<Value>| async { Json(v) }))
            .route("/gait", post(compass_gait::api::gait::post_gait)),
    )
}

/// One request, as `oneshot` gets it and as bytes on the wire.
#[derive(Clone, Copy)]
struct Call {
    path: &'static str,
    body: Option<&'static str>,
}

impl Call {
    fn request(self) -> Request {
        match self.body {
            None => Request::get(self.path).body(Body::empty()).unwrap(),
            Some(body) => Request::post(self.path)
                .header("content-type", "application/json")
                .body(Body::from(body))
                .unwrap(),
        }
    }

    /// What wrk sends (its headers: `Host`, and for a POST the body's type and length).
    fn wire(self) -> Bytes {
        Bytes::from(match self.body {
            None => format!("GET {} HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n", self.path),
            Some(body) => format!(
                "POST {} HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n\
                 Content-Length: {}\r\n\r\n{body}",
                self.path,
                body.len()
            ),
        })
    }
}

/// A kept-alive connection to `router`, served by hyper on `rt` as `server::serve` sets it up.
fn connect(rt: &tokio::runtime::Runtime, router: Router) -> DuplexStream {
    let (client, server) = tokio::io::duplex(64 * 1024);
    let mut http = http1::Builder::new();
    http.timer(TokioTimer::new())
        .header_read_timeout(TIMEOUT)
        .keep_alive(true);
    rt.spawn(async move {
        let _ = http
            .serve_connection(TokioIo::new(server), TowerToHyperService::new(router))
            .await;
    });
    client
}

/// Writes `request` and reads its whole answer (head and `Content-Length` bytes of body);
/// its status.
async fn exchange(client: &mut DuplexStream, request: &[u8], buf: &mut Vec<u8>) -> u16 {
    client.write_all(request).await.unwrap();
    buf.clear();
    loop {
        let mut chunk = [0u8; 4096];
        let n = client.read(&mut chunk).await.unwrap();
        assert!(n > 0, "the connection closed");
        buf.extend_from_slice(&chunk[..n]);
        if let Some(end) = buf.windows(4).position(|w| w == b"\r\n\r\n") {
            let head = std::str::from_utf8(&buf[..end]).unwrap();
            let length: usize = head
                .lines()
                .find_map(|l| {
                    let (name, value) = l.split_once(':')?;
                    name.eq_ignore_ascii_case("content-length")
                        .then(|| value.trim().parse().unwrap())
                })
                .unwrap_or(0);
            if buf.len() >= end + 4 + length {
                return head[9..12].parse().unwrap();
            }
        }
    }
}

fn run(
    group: &mut BenchmarkGroup<'_, WallTime>,
    rt: &tokio::runtime::Runtime,
    name: &str,
    router: &Router,
    call: Call,
) {
    let router = router.clone().with_state(());
    group.bench_function(format!("{name}, oneshot"), |b| {
        b.iter(|| {
            let response = rt.block_on(router.clone().oneshot(call.request())).unwrap();
            assert!(
                response.status().is_success(),
                "{name}: {}",
                response.status()
            );
            response
        })
    });
    let mut client = connect(rt, router);
    let wire = call.wire();
    let mut buf = Vec::with_capacity(4096);
    group.bench_function(format!("{name}, served"), |b| {
        b.iter(|| {
            let status = rt.block_on(exchange(&mut client, &wire, &mut buf));
            assert_eq!(status, 200, "{name}");
        })
    });
}

/// The service's text log subscriber at `filter`, writing through its queue to a sink.
fn subscriber(filter: &str) -> impl tracing::Subscriber + Send + Sync {
    let (writer, guard) = telemetry::log_writer(std::io::sink(), 8192);
    // The writer thread must outlive the benchmark.
    std::mem::forget(guard);
    telemetry::log_subscriber(LogFormat::Text, EnvFilter::new(filter), writer, false)
}

fn served(c: &mut Criterion) {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let _ = telemetry::metrics();
    let bare = bare();
    let full = bare.clone().layer(mw::layers(LIMIT, TIMEOUT, None));
    let healthz = Call {
        path: "/healthz",
        body: None,
    };
    let echo = Call {
        path: "/echo",
        body: Some(BODY),
    };
    let gait = Call {
        path: "/gait",
        body: Some(BODY),
    };
    let mut group = c.benchmark_group("served");
    group
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    for (route, call) in [("healthz", healthz), ("echo", echo), ("gait", gait)] {
        run(&mut group, &rt, &format!("{route}/1 bare"), &bare, call);
        run(
            &mut group,
            &rt,
            &format!("{route}/2 whole stack, no subscriber"),
            &full,
            call,
        );
    }
    tracing::subscriber::with_default(subscriber("warn"), || {
        for (route, call) in [("healthz", healthz), ("echo", echo), ("gait", gait)] {
            run(
                &mut group,
                &rt,
                &format!("{route}/3 whole stack, --log warn"),
                &full,
                call,
            );
        }
        let app = compass_gait::app(Config::from_args::<&str>(&[]).unwrap());
        run(
            &mut group,
            &rt,
            "healthz/4 the service, --log warn",
            &app,
            healthz,
        );
        run(
            &mut group,
            &rt,
            "gait/4 the service, --log warn",
            &app,
            gait,
        );
    });
    // The access line at info (health checks are logged at debug: no line).
    tracing::subscriber::with_default(subscriber("info"), || {
        for (route, call) in [("echo", echo), ("gait", gait)] {
            run(
                &mut group,
                &rt,
                &format!("{route}/5 whole stack, info text"),
                &full,
                call,
            );
        }
    });
    group.finish();
}

criterion_group!(benches, served);
criterion_main!(benches);
