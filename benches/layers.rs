//! What each layer of the service costs, in process: a bare axum router with `GET /healthz`
//! ("ok") and `POST /echo` (a JSON body parsed into a `serde_json::Value` and answered back),
//! driven with `oneshot` (no socket), with the service's own layers added one at a time, in
//! the order `api::middleware::wrap` stacks them (innermost first). Each row's cost over the
//! row before is that layer's. The layers are the production constructors
//! (`compass_gait::api::middleware::*`), not copies, composed as `wrap` composes them: each
//! row's layers one `tower::ServiceBuilder` under one `Router::layer`. Row 7b is the whole stack
//! with one `Router::layer` per layer, as `wrap` had it up to `13dc57f` (each call one more
//! boxed route per request).
//!
//! - `stack/…`: the layers added one at a time, without a log subscriber, then the whole stack
//!   with the service's own subscriber (`telemetry::log_subscriber`, writing through
//!   `telemetry::log_writer` to a sink) at `--log warn`, `info` text and `info` JSON (and row
//!   9b: the `info` text line by tracing-subscriber's own formatter, as the service wrote it
//!   up to `8abcc37`, beside row 9's `telemetry::TextLine`, the same bytes), then
//!   with CORS configured, for requests without and with `Origin`; and load shedding (the
//!   heavy routes' admission: the body read into memory, a slot taken) alone on the bare
//!   routes (row 13, against row 1).
//! - `json/…`: what the JSON costs: `POST` of the same body to a handler that takes it as bytes
//!   and answers "ok", against the echo.
//! - `replaced/…`: the off-the-shelf layers the service used before (tower-http's trace,
//!   request-id and catch-panic layers, `axum::middleware::from_fn` for metrics and the
//!   timeout, axum's `DefaultBodyLimit` and an `Extension`), each alone on the bare router,
//!   against ours alone: why each was rewritten.
//!
//! - `cold/…`: rows 1, 7, 8 and 9 of `stack` again, each hot and cold, with one timing loop
//!   for both: the request is built, then (cold only) 2 MiB are written over, one byte a cache
//!   line, and only the request's answer is timed. Cold, what the request needs comes back
//!   from the shared L3 or memory: its data, and its code as far as the per-core caches are
//!   emptied with the data (on this machine's AMD EPYC, Zen 3, the L2 probably holds what the
//!   L1s hold; not checked here). Under 64 connections the code stays shared and hot, so the
//!   cold rows are an upper bound for code misses, and near the truth for each connection's
//!   own data.
//!
//! The writer thread's own time (formatting happens on the request's thread, writing on the
//! log thread) is not in these figures; under load it is (bench/load.sh).
//!
//! `cargo bench --bench layers`, then `bench/criterion_summary.py stack json replaced cold`.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use axum::body::{Body, Bytes, HttpBody};
use axum::extract::{DefaultBodyLimit, MatchedPath, Request, State};
use axum::http::HeaderValue;
use axum::middleware::{Next, from_fn, from_fn_with_state};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use compass_gait::api::AppState;
use compass_gait::api::error::ApiError;
use compass_gait::api::extract::BodyLimit;
use compass_gait::api::middleware::{self as mw, REQUEST_ID};
use compass_gait::config::{Config, LogFormat};
use compass_gait::telemetry;
use criterion::{
    BenchmarkGroup, Criterion, criterion_group, criterion_main, measurement::WallTime,
};
use serde_json::Value;
use tower::{ServiceBuilder, ServiceExt};
use tracing_subscriber::EnvFilter;

const BODY: &str = r#"{"step_length": 0.73, "speed": 0.41}"#;
const LIMIT: usize = 256 * 1024;
const TIMEOUT: Duration = Duration::from_secs(10);

/// The bare routes.
fn routes() -> Router {
    routes_in()
}

/// The bare routes, under any state (the heavy group's admission needs the service's).
fn routes_in<S: Clone + Send + Sync + 'static>() -> Router<S> {
    mw::fallbacks(
        Router::new()
            .route("/healthz", get(|| async { "ok" }))
            .route("/echo", post(|Json(v): Json<Value>| async { Json(v) }))
            .route("/sink", post(|_body: Bytes| async { "ok" })),
    )
}

fn healthz() -> Request {
    Request::get("/healthz").body(Body::empty()).unwrap()
}

fn post_to(path: &str) -> Request {
    Request::post(path)
        .header("content-type", "application/json")
        .body(Body::from(BODY))
        .unwrap()
}

fn with_origin(mut req: Request) -> Request {
    req.headers_mut().insert(
        "origin",
        HeaderValue::from_static("https://allowed.example"),
    );
    req
}

/// Times `router` answering `make()` requests.
fn run(
    group: &mut BenchmarkGroup<'_, WallTime>,
    rt: &tokio::runtime::Runtime,
    name: &str,
    router: &Router,
    make: fn() -> Request,
) {
    // As the service does (`api::router` ends in `with_state`, and `into_make_service` does
    // it too): the handlers turned into routes, each wrapped in its layers, once. A `Router`
    // called without it turns them into routes, layers and all, on every request.
    let router = router.clone().with_state(());
    group.bench_function(name, |b| {
        b.iter(|| {
            let response = rt.block_on(router.clone().oneshot(make())).unwrap();
            assert!(
                response.status().is_success(),
                "{name}: {}",
                response.status()
            );
            response
        })
    });
}

/// The service's log subscriber at `filter`, writing through the service's queue to a sink.
fn subscriber(format: LogFormat, filter: &str) -> Box<dyn tracing::Subscriber + Send + Sync> {
    let (writer, guard) = telemetry::log_writer(std::io::sink(), 8192);
    // The writer thread must outlive the benchmark.
    std::mem::forget(guard);
    telemetry::log_subscriber(format, EnvFilter::new(filter), writer, false)
}

/// The service's text subscriber at `info` as it was up to `8abcc37`: tracing-subscriber's own
/// formatter for the line, which `telemetry::TextLine` now writes byte for byte.
fn stock_text_subscriber() -> Box<dyn tracing::Subscriber + Send + Sync> {
    let (writer, guard) = telemetry::log_writer(std::io::sink(), 8192);
    std::mem::forget(guard);
    Box::new(
        tracing_subscriber::fmt()
            .with_env_filter(EnvFilter::new("info"))
            .with_target(false)
            .with_ansi(false)
            .log_internal_errors(false)
            .with_writer(writer)
            .finish(),
    )
}

/// The runtime every group drives its requests on, with the process's metrics registry
/// installed first (the metrics layer records into it).
fn runtime() -> tokio::runtime::Runtime {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let _ = telemetry::metrics();
    rt
}

fn stack(c: &mut Criterion) {
    let rt = runtime();

    // Innermost first, as `wrap` stacks them; each row adds one layer. As in `wrap`, each
    // row's layers are one `ServiceBuilder` put on the routes with one `Router::layer` (each
    // `Router::layer` call wraps every route in one more boxed `Route`).
    let bare = routes();
    let timeout = bare
        .clone()
        .layer(ServiceBuilder::new().layer(mw::request_timeout(TIMEOUT)));
    let admission = bare.clone().layer(
        ServiceBuilder::new()
            .layer(mw::admission(LIMIT))
            .layer(mw::request_timeout(TIMEOUT)),
    );
    let panic = bare.clone().layer(
        ServiceBuilder::new()
            .layer(mw::catch_panic())
            .layer(mw::admission(LIMIT))
            .layer(mw::request_timeout(TIMEOUT)),
    );
    let metrics = bare.clone().layer(
        ServiceBuilder::new()
            .layer(mw::record_metrics())
            .layer(mw::catch_panic())
            .layer(mw::admission(LIMIT))
            .layer(mw::request_timeout(TIMEOUT)),
    );
    let log = bare.clone().layer(
        ServiceBuilder::new()
            .layer(mw::access_log())
            .layer(mw::record_metrics())
            .layer(mw::catch_panic())
            .layer(mw::admission(LIMIT))
            .layer(mw::request_timeout(TIMEOUT)),
    );
    // The whole stack: what `wrap` puts on the service's routes.
    let full = bare.clone().layer(mw::layers(LIMIT, TIMEOUT, None));
    let cors = bare.clone().layer(mw::layers(
        LIMIT,
        TIMEOUT,
        Some(mw::cors(&["https://allowed.example"]).unwrap()),
    ));
    // The whole stack as `wrap` put it on up to 13dc57f: one `Router::layer` per layer.
    let nested = bare
        .clone()
        .layer(mw::request_timeout(TIMEOUT))
        .layer(mw::admission(LIMIT))
        .layer(mw::catch_panic())
        .layer(mw::record_metrics())
        .layer(mw::access_log())
        .layer(mw::request_ids());
    let steps: [(&str, &Router); 8] = [
        ("1 bare", &bare),
        ("2 +request timeout", &timeout),
        ("3 +admission (head, body limits)", &admission),
        ("4 +catch-panic", &panic),
        ("5 +metrics", &metrics),
        ("6 +span and access log, no subscriber", &log),
        ("7 +request id (the whole stack)", &full),
        ("7b the whole stack, one Router::layer per layer", &nested),
    ];

    let mut group = c.benchmark_group("stack");
    group
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    for (name, router) in steps {
        run(&mut group, &rt, &format!("healthz/{name}"), router, healthz);
        run(&mut group, &rt, &format!("echo/{name}"), router, || {
            post_to("/echo")
        });
    }
    for (name, subscriber) in [
        (
            "8 whole stack, --log warn",
            subscriber(LogFormat::Text, "warn"),
        ),
        (
            "9 whole stack, info text",
            subscriber(LogFormat::Text, "info"),
        ),
        (
            "9b whole stack, info text by tracing-subscriber's formatter",
            stock_text_subscriber(),
        ),
        (
            "10 whole stack, info json",
            subscriber(LogFormat::Json, "info"),
        ),
    ] {
        tracing::subscriber::with_default(subscriber, || {
            run(&mut group, &rt, &format!("healthz/{name}"), &full, healthz);
            run(&mut group, &rt, &format!("echo/{name}"), &full, || {
                post_to("/echo")
            });
        });
    }
    // Load shedding (the heavy routes' admission: the body read into memory, a slot taken
    // and held until the answer is written), alone on the bare routes, as the heavy routes
    // have it; its own row 1 to compare with.
    let config = Config::from_args::<&str>(&[]).unwrap();
    let state = AppState::new(
        config,
        Arc::new(AtomicBool::new(false)),
        telemetry::metrics(),
    );
    let shed: Router = mw::shed_load(routes_in(), &state).with_state(state);
    run(
        &mut group,
        &rt,
        "healthz/13 bare +load shedding",
        &shed,
        healthz,
    );
    run(
        &mut group,
        &rt,
        "echo/13 bare +load shedding",
        &shed,
        || post_to("/echo"),
    );
    run(
        &mut group,
        &rt,
        "healthz/11 +CORS, no Origin",
        &cors,
        healthz,
    );
    run(
        &mut group,
        &rt,
        "healthz/12 +CORS, with Origin",
        &cors,
        || with_origin(healthz()),
    );
    group.finish();

    let mut group = c.benchmark_group("json");
    group
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    run(&mut group, &rt, "POST body as bytes", &bare, || {
        post_to("/sink")
    });
    run(
        &mut group,
        &rt,
        "POST body parsed and echoed",
        &bare,
        || post_to("/echo"),
    );
    group.finish();
}

/// Times `router` answering `make()` requests, the request built outside the time and, when
/// `cold`, the per-core caches emptied of what the last request left there before each one
/// ([`COLD_BYTES`] written over, also outside the time). The answer is dropped inside it, as
/// `b.iter` does in [`run`].
fn run_timed(
    group: &mut BenchmarkGroup<'_, WallTime>,
    rt: &tokio::runtime::Runtime,
    name: &str,
    router: &Router,
    make: fn() -> Request,
    cold: bool,
) {
    let router = router.clone().with_state(());
    let mut scratch = vec![0u8; if cold { COLD_BYTES } else { 0 }];
    group.bench_function(name, |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                let request = make();
                for line in scratch.iter_mut().step_by(64) {
                    *line = line.wrapping_add(1);
                }
                std::hint::black_box(&mut scratch);
                let started = Instant::now();
                let status = rt
                    .block_on(router.clone().oneshot(request))
                    .unwrap()
                    .status();
                total += started.elapsed();
                assert!(status.is_success(), "{name}: {status}");
            }
            total
        })
    });
}

/// Four times this machine's per-core L2 (512 KiB).
const COLD_BYTES: usize = 2 << 20;

/// Rows 1, 7, 8 and 9 of `stack`, hot and cold ([`run_timed`]), side by side.
fn cold(c: &mut Criterion) {
    let rt = runtime();
    let bare = routes();
    let full = bare.clone().layer(mw::layers(LIMIT, TIMEOUT, None));
    let mut group = c.benchmark_group("cold");
    // Each cold iteration spends tens of microseconds emptying the caches outside its time: a
    // short measurement (the same for the hot rows), so that the samples' iterations take
    // seconds, not minutes.
    group
        .measurement_time(Duration::from_millis(500))
        .warm_up_time(Duration::from_millis(200));
    // Each row: its name, its router, and the log subscriber it runs under (none: no subscriber).
    let rows: [(&str, &Router, Option<Logs>); 4] = [
        ("1 bare", &bare, None),
        ("7 the whole stack, no subscriber", &full, None),
        (
            "8 whole stack, --log warn",
            &full,
            Some((LogFormat::Text, "warn")),
        ),
        (
            "9 whole stack, info text",
            &full,
            Some((LogFormat::Text, "info")),
        ),
    ];
    for (name, router, logs) in rows {
        let mut measure = || {
            for (how, cold) in [("hot", false), ("cold", true)] {
                run_timed(
                    &mut group,
                    &rt,
                    &format!("healthz/{name}, {how}"),
                    router,
                    healthz,
                    cold,
                );
                run_timed(
                    &mut group,
                    &rt,
                    &format!("echo/{name}, {how}"),
                    router,
                    || post_to("/echo"),
                    cold,
                );
            }
        };
        match logs {
            Some((format, filter)) => {
                tracing::subscriber::with_default(subscriber(format, filter), measure);
            }
            None => measure(),
        }
    }
    group.finish();
}

/// A log subscriber's format and filter.
type Logs = (LogFormat, &'static str);

fn replaced(c: &mut Criterion) {
    let rt = runtime();
    let bare = routes();
    let pairs: [(&str, Router, Router); 6] = [
        (
            "request id",
            bare.clone().layer(mw::request_ids()),
            old::request_ids(bare.clone()),
        ),
        (
            "span and access log",
            bare.clone().layer(mw::access_log()),
            old::trace(bare.clone()),
        ),
        (
            "metrics",
            bare.clone().layer(mw::record_metrics()),
            bare.clone().layer(from_fn(old::record_metrics)),
        ),
        (
            "catch-panic",
            bare.clone().layer(mw::catch_panic()),
            bare.clone()
                .layer(tower_http::catch_panic::CatchPanicLayer::new()),
        ),
        (
            "body limit",
            bare.clone().layer(mw::admission(LIMIT)),
            bare.clone()
                .layer(DefaultBodyLimit::max(LIMIT))
                .layer(axum::Extension(BodyLimit(LIMIT))),
        ),
        (
            "request timeout",
            bare.clone().layer(mw::request_timeout(TIMEOUT)),
            bare.clone()
                .layer(from_fn_with_state(TIMEOUT, old::timeout)),
        ),
    ];
    let mut group = c.benchmark_group("replaced");
    group
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    run(&mut group, &rt, "healthz/bare", &bare, healthz);
    for (name, ours, theirs) in &pairs {
        run(
            &mut group,
            &rt,
            &format!("healthz/{name}, ours"),
            ours,
            healthz,
        );
        run(
            &mut group,
            &rt,
            &format!("healthz/{name}, replaced"),
            theirs,
            healthz,
        );
    }
    // With an info subscriber the trace layers do their real work.
    tracing::subscriber::with_default(subscriber(LogFormat::Text, "info"), || {
        let (_, ours, theirs) = &pairs[1];
        run(
            &mut group,
            &rt,
            "healthz/span and access log, info, ours",
            ours,
            healthz,
        );
        run(
            &mut group,
            &rt,
            "healthz/span and access log, info, replaced",
            theirs,
            healthz,
        );
    });
    let cors_ours = bare
        .clone()
        .layer(mw::cors(&["https://allowed.example"]).unwrap());
    let cors_theirs = bare.clone().layer(
        tower_http::cors::CorsLayer::new()
            .allow_origin([HeaderValue::from_static("https://allowed.example")])
            .allow_methods([axum::http::Method::GET, axum::http::Method::POST]),
    );
    run(
        &mut group,
        &rt,
        "healthz/CORS no Origin, ours",
        &cors_ours,
        healthz,
    );
    run(
        &mut group,
        &rt,
        "healthz/CORS no Origin, replaced",
        &cors_theirs,
        healthz,
    );
    group.finish();
}

/// The layers the service used before this round, as they were (for `replaced/…` only).
mod old {
    use super::*;
    use tower_http::request_id::{
        MakeRequestId, PropagateRequestIdLayer, RequestId, SetRequestIdLayer,
    };
    use tower_http::trace::{DefaultOnResponse, TraceLayer};

    #[derive(Clone, Default)]
    struct Counted(Arc<std::sync::atomic::AtomicU64>);

    impl MakeRequestId for Counted {
        fn make_request_id<B>(&mut self, _: &axum::http::Request<B>) -> Option<RequestId> {
            let n = self.0.fetch_add(1, Ordering::Relaxed);
            let p = 0x1234_5678_9abc_def0_u64;
            let id = format!(
                "{:08x}-{:04x}-{:04x}-{:04x}-{:012x}",
                p >> 32,
                (p >> 16) & 0xffff,
                p & 0xffff,
                (n >> 48) & 0xffff,
                n & 0xffff_ffff_ffff
            );
            HeaderValue::from_str(&id).ok().map(RequestId::new)
        }
    }

    pub fn request_ids(routes: Router) -> Router {
        routes
            .layer(PropagateRequestIdLayer::new(REQUEST_ID))
            .layer(SetRequestIdLayer::new(REQUEST_ID, Counted::default()))
            .layer(tower::util::MapRequestLayer::new(|mut req: Request| {
                let keep = req
                    .headers()
                    .get(&REQUEST_ID)
                    .is_none_or(|v| v.len() <= 128);
                if !keep {
                    req.headers_mut().remove(&REQUEST_ID);
                }
                req
            }))
    }

    pub fn trace(routes: Router) -> Router {
        routes.layer(
            TraceLayer::new_for_http()
                .make_span_with(|req: &Request| {
                    let id = req
                        .extensions()
                        .get::<RequestId>()
                        .and_then(|id| id.header_value().to_str().ok());
                    tracing::info_span!(
                        "request",
                        method = %req.method(),
                        uri = %req.uri(),
                        request_id = id.unwrap_or("-"),
                    )
                })
                .on_response(
                    DefaultOnResponse::new()
                        .level(tracing::Level::INFO)
                        .latency_unit(tower_http::LatencyUnit::Micros),
                ),
        )
    }

    pub async fn record_metrics(req: Request, next: Next) -> Response {
        let start = Instant::now();
        let route = req
            .extensions()
            .get::<MatchedPath>()
            .map_or("unmatched", MatchedPath::as_str)
            .to_owned();
        let method = match *req.method() {
            axum::http::Method::GET => "GET",
            axum::http::Method::POST => "POST",
            _ => "other",
        };
        let response = next.run(req).await;
        let status = match response.status().as_u16() {
            200 => "200",
            404 => "404",
            _ => "other",
        };
        let labels = vec![
            metrics::Label::from_static_parts("method", method),
            metrics::Label::new("route", route),
            metrics::Label::new("status", metrics::SharedString::from(status)),
        ];
        metrics::counter!("compass_gait_http_requests_total", labels.clone()).increment(1);
        metrics::histogram!("compass_gait_http_request_duration_seconds", labels)
            .record(start.elapsed().as_secs_f64());
        response
    }

    struct Watched {
        inner: Body,
        waiting: Arc<AtomicBool>,
    }

    impl HttpBody for Watched {
        type Data = Bytes;
        type Error = axum::Error;
        fn poll_frame(
            mut self: std::pin::Pin<&mut Self>,
            cx: &mut std::task::Context<'_>,
        ) -> std::task::Poll<Option<Result<http_body::Frame<Bytes>, axum::Error>>> {
            let poll = std::pin::Pin::new(&mut self.inner).poll_frame(cx);
            self.waiting.store(poll.is_pending(), Ordering::Relaxed);
            poll
        }
        fn is_end_stream(&self) -> bool {
            self.inner.is_end_stream()
        }
    }

    pub async fn timeout(State(limit): State<Duration>, req: Request, next: Next) -> Response {
        let (req, waiting) = if req.body().is_end_stream() {
            (req, None)
        } else {
            let waiting = Arc::new(AtomicBool::new(false));
            let watched = waiting.clone();
            let req = req.map(|inner| {
                Body::new(Watched {
                    inner,
                    waiting: watched,
                })
            });
            (req, Some(waiting))
        };
        match tokio::time::timeout(limit, next.run(req)).await {
            Ok(response) => response,
            Err(_) if waiting.is_some_and(|w| w.load(Ordering::Relaxed)) => {
                ApiError::RequestTimeout.into_response()
            }
            Err(_) => ApiError::Timeout.into_response(),
        }
    }
}

criterion_group!(benches, stack, replaced, cold);
criterion_main!(benches);
