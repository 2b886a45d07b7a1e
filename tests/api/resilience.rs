//! The limits, proven through the service's own middleware (`api::middleware::wrap` and
//! `shed_load`) around routes made slow or broken on purpose: load shedding on the heavy group
//! while `/healthz` stays fast, the request timeout (503 when the handler is the slow one),
//! and catch-panic.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use axum::Router;
use axum::extract::State;
use axum::routing::get;
use compass_gait::api::error::ApiError;
use compass_gait::api::extract::ApiJson;
use compass_gait::api::{AppState, blocking, middleware, ops};
use compass_gait::config::Config;
use compass_gait::server;
use serde_json::{Value, json};
use tokio::net::TcpListener;
use tokio::sync::oneshot;

/// How many requests of the heavy route are inside its handler now, and the most ever seen.
#[derive(Default)]
struct Gauge {
    now: AtomicUsize,
    peak: AtomicUsize,
}

/// A router built as `api::router` builds the service: light routes (here `/healthz` and
/// routes that hang or panic) merged with a heavy group behind `shed_load`, all inside `wrap`.
fn test_router(args: &[&str], gauge: Arc<Gauge>) -> Router {
    let state = compass_gait::state(Config::from_args(args).expect("config"));
    let heavy: Router<AppState> = Router::new().route("/slow", get(slow)).with_state(gauge);
    let light = Router::new()
        .route("/healthz", get(ops::healthz))
        .route("/hang", get(hang))
        .route("/hang-after-body", axum::routing::post(hang_after_body))
        .route("/boom", get(boom))
        .route("/boom-blocking", get(boom_blocking));
    let heavy = middleware::shed_load(heavy, &state.config);
    middleware::wrap(light.merge(heavy), &state).with_state(state)
}

/// A heavy request: CPU-bound work (a sleep, here) off the runtime, as heavy handlers do. The
/// gauge counts the work itself, which goes on even when its request is abandoned.
async fn slow(State(gauge): State<Arc<Gauge>>) -> Result<&'static str, ApiError> {
    blocking(move || {
        let inside = gauge.now.fetch_add(1, Ordering::SeqCst) + 1;
        gauge.peak.fetch_max(inside, Ordering::SeqCst);
        std::thread::sleep(Duration::from_millis(800));
        gauge.now.fetch_sub(1, Ordering::SeqCst);
        Ok("done")
    })
    .await
}

/// Never answers by itself.
async fn hang() -> &'static str {
    tokio::time::sleep(Duration::from_secs(60)).await;
    "late"
}

/// Reads its whole body, then never answers by itself: the server is the slow one.
async fn hang_after_body(ApiJson(_body): ApiJson<Value>) -> &'static str {
    tokio::time::sleep(Duration::from_secs(60)).await;
    "late"
}

/// Panics with a message that must never reach the client.
async fn boom() -> &'static str {
    panic!("secret internal detail 4711 at /src/solver.rs:12");
}

/// Panics inside blocking work.
async fn boom_blocking() -> Result<&'static str, ApiError> {
    blocking(|| panic!("secret internal detail 4711 in a blocking task")).await
}

/// Serves `router` on 127.0.0.1:<ephemeral> with the service's own accept loop (and its
/// default connection limits) until the returned sender is dropped.
async fn serve(router: Router) -> (String, oneshot::Sender<()>) {
    let listener = TcpListener::bind("127.0.0.1:0").await.expect("bind");
    let addr = listener.local_addr().expect("addr");
    let (tx, rx) = oneshot::channel::<()>();
    let limits = server::Limits::from_config(&Config::from_args::<&str>(&[]).expect("config"));
    tokio::spawn(server::serve(listener, router, limits, async {
        let _ = rx.await;
    }));
    (format!("http://{addr}"), tx)
}

fn client() -> reqwest::Client {
    reqwest::Client::builder()
        .timeout(Duration::from_secs(20))
        .build()
        .expect("client")
}

/// Status, `Retry-After`, content type and JSON body of an answer.
async fn fetch(client: &reqwest::Client, url: &str) -> (u16, Option<String>, String, Value) {
    let r = client.get(url).send().await.expect("request");
    let status = r.status().as_u16();
    let header = |name: &str| {
        r.headers()
            .get(name)
            .and_then(|v| v.to_str().ok())
            .map(str::to_owned)
    };
    let retry_after = header("retry-after");
    let content_type = header("content-type").unwrap_or_default();
    let text = r.text().await.expect("body");
    (
        status,
        retry_after,
        content_type,
        serde_json::from_str(&text).unwrap_or(Value::Null),
    )
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn a_flood_of_heavy_requests_is_shed_with_503_while_healthz_stays_fast() {
    let gauge = Arc::new(Gauge::default());
    let router = test_router(
        &["--heavy-concurrency", "2", "--retry-after-s", "3"],
        gauge.clone(),
    );
    let (base, _stop) = serve(router).await;
    let flood_client = client();

    let flood: Vec<_> = (0..16)
        .map(|_| {
            let c = flood_client.clone();
            let url = format!("{base}/slow");
            tokio::spawn(async move { fetch(&c, &url).await })
        })
        .collect();
    // While the heavy group is saturated, a light route answers at once.
    tokio::time::sleep(Duration::from_millis(150)).await;
    let health_client = client();
    let mut slowest = Duration::ZERO;
    for _ in 0..10 {
        let started = Instant::now();
        let (status, ..) = fetch(&health_client, &format!("{base}/healthz")).await;
        assert_eq!(status, 200);
        slowest = slowest.max(started.elapsed());
    }
    let mut ok = 0;
    let mut shed = 0;
    for task in flood {
        let (status, retry_after, content_type, body) =
            tokio::time::timeout(Duration::from_secs(20), task)
                .await
                .expect("a flood request hung")
                .expect("task");
        match status {
            200 => ok += 1,
            503 => {
                shed += 1;
                assert_eq!(retry_after.as_deref(), Some("3"));
                assert_eq!(content_type, "application/problem+json");
                assert_eq!(body["type"], "/problems/overloaded", "{body}");
                assert_eq!(body["status"], 503);
            }
            other => panic!("unexpected status {other}: {body}"),
        }
    }
    assert!(ok >= 2, "only {ok} heavy requests were served");
    assert!(shed >= 8, "only {shed} of 16 heavy requests were shed");
    assert!(
        gauge.peak.load(Ordering::SeqCst) <= 2,
        "{} heavy requests ran at once, over the limit of 2",
        gauge.peak.load(Ordering::SeqCst)
    );
    assert!(
        slowest < Duration::from_millis(400),
        "/healthz took {slowest:?} while the heavy group was flooded"
    );
}

#[tokio::test]
async fn a_request_over_the_time_limit_is_503_problem_json_in_time() {
    let router = test_router(&["--request-timeout-ms", "200"], Arc::default());
    let (base, _stop) = serve(router).await;
    let started = Instant::now();
    let (status, retry_after, content_type, body) = fetch(&client(), &format!("{base}/hang")).await;
    assert!(
        started.elapsed() < Duration::from_secs(5),
        "{:?}",
        started.elapsed()
    );
    assert_eq!(status, 503);
    assert_eq!(content_type, "application/problem+json");
    assert_eq!(body["type"], "/problems/timeout", "{body}");
    assert!(retry_after.is_some());
}

#[tokio::test]
async fn a_handler_too_slow_after_reading_the_whole_body_is_503_not_408() {
    let router = test_router(&["--request-timeout-ms", "200"], Arc::default());
    let (base, _stop) = serve(router).await;
    let r = client()
        .post(format!("{base}/hang-after-body"))
        .json(&json!({"any": "thing"}))
        .send()
        .await
        .expect("request");
    assert_eq!(r.status(), 503);
    assert!(r.headers().get("retry-after").is_some());
    let body: Value = r.json().await.expect("json");
    assert_eq!(body["type"], "/problems/timeout", "{body}");
}

#[tokio::test]
async fn a_panicking_handler_answers_500_without_details_and_the_server_goes_on() {
    let router = test_router(&[], Arc::default());
    let (base, _stop) = serve(router).await;
    let c = client();
    for path in ["/boom", "/boom-blocking", "/boom"] {
        let r = c
            .get(format!("{base}{path}"))
            .send()
            .await
            .expect("request");
        assert_eq!(r.status(), 500, "{path}");
        assert_eq!(r.headers()["content-type"], "application/problem+json");
        assert!(r.headers().get("x-request-id").is_some());
        let text = r.text().await.expect("body");
        let body: Value = serde_json::from_str(&text).expect("json");
        assert_eq!(body["type"], "/problems/internal");
        assert_eq!(body["status"], 500);
        for leak in ["secret", "4711", "src/", "panic", "thread"] {
            assert!(!text.contains(leak), "{path} leaks {leak:?}: {text}");
        }
        let (status, ..) = fetch(&c, &format!("{base}/healthz")).await;
        assert_eq!(status, 200, "the server stopped answering after {path}");
    }
}

#[tokio::test]
async fn heavy_work_abandoned_by_its_client_still_counts_against_the_limit() {
    let gauge = Arc::new(Gauge::default());
    let router = test_router(
        &["--heavy-concurrency", "1", "--request-timeout-ms", "200"],
        gauge.clone(),
    );
    let (base, _stop) = serve(router).await;
    let c = client();
    let url = format!("{base}/slow");

    // The request times out while its work (800 ms) goes on ...
    let (status, _, _, body) = fetch(&c, &url).await;
    assert_eq!((status, &body["type"]), (503, &json!("/problems/timeout")));
    assert_eq!(
        gauge.now.load(Ordering::SeqCst),
        1,
        "the work should still run"
    );
    // ... so the limit of one is still taken: the next heavy request is shed, not started.
    let (status, retry_after, _, body) = fetch(&c, &url).await;
    assert_eq!(
        (status, &body["type"]),
        (503, &json!("/problems/overloaded")),
        "{body}"
    );
    assert!(retry_after.is_some());

    // Once the work is done, heavy requests are admitted again.
    let deadline = Instant::now() + Duration::from_secs(5);
    while gauge.now.load(Ordering::SeqCst) > 0 && Instant::now() < deadline {
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let (status, _, _, body) = fetch(&c, &url).await;
    assert_eq!(
        (status, &body["type"]),
        (503, &json!("/problems/timeout")),
        "{body}"
    );
    assert_eq!(gauge.peak.load(Ordering::SeqCst), 1);
}

#[tokio::test]
async fn readiness_turns_503_once_shutdown_starts_while_liveness_stays_200() {
    use tower::ServiceExt;
    let state = compass_gait::state(Config::from_args::<&str>(&[]).expect("config"));
    let app = compass_gait::api::router(state.clone());
    let get = |path: &'static str| {
        let app = app.clone();
        async move {
            let request = axum::http::Request::get(path)
                .body(axum::body::Body::empty())
                .expect("request");
            app.oneshot(request).await.expect("infallible").status()
        }
    };
    assert_eq!(get("/readyz").await, 200);
    // What `compass_gait::run` does when its shutdown signal completes.
    state.draining.store(true, Ordering::Relaxed);
    assert_eq!(get("/readyz").await, 503);
    assert_eq!(get("/healthz").await, 200);
}

/// The process's global subscriber in these tests: it enables nothing, and its interest in
/// every callsite is "sometimes", so that no callsite is cached as never enabled.
struct AskEachTime;

impl tracing::Subscriber for AskEachTime {
    fn register_callsite(
        &self,
        _: &'static tracing::Metadata<'static>,
    ) -> tracing::subscriber::Interest {
        tracing::subscriber::Interest::sometimes()
    }
    fn enabled(&self, _: &tracing::Metadata<'_>) -> bool {
        false
    }
    // No higher than the capturing subscribers' level, so that no `debug` or `trace` callsite
    // in the libraries asks at all.
    fn max_level_hint(&self) -> Option<tracing::level_filters::LevelFilter> {
        Some(tracing::level_filters::LevelFilter::INFO)
    }
    fn new_span(&self, _: &tracing::span::Attributes<'_>) -> tracing::span::Id {
        tracing::span::Id::from_u64(1)
    }
    fn record(&self, _: &tracing::span::Id, _: &tracing::span::Record<'_>) {}
    fn record_follows_from(&self, _: &tracing::span::Id, _: &tracing::span::Id) {}
    fn event(&self, _: &tracing::Event<'_>) {}
    fn enter(&self, _: &tracing::span::Id) {}
    fn exit(&self, _: &tracing::span::Id) {}
}

/// A log sink for one test: what the service logs on this thread, as JSON lines.
#[derive(Clone, Default)]
struct Captured(Arc<std::sync::Mutex<Vec<u8>>>);

impl std::io::Write for Captured {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.lock().expect("lock").extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl Captured {
    /// The service's `info` lines on this thread, as JSON, until the guard drops.
    ///
    /// tracing caches each callsite's interest for the whole process, from whichever thread
    /// registers it first: a test thread with no subscriber would cache "never" and silence
    /// the callsite here too (this test then saw no lines at all, once, under a full run). A
    /// global subscriber that enables nothing and asks afresh each time
    /// ([`AskEachTime`]) keeps every interest at "sometimes", so each event asks this
    /// thread's subscriber.
    fn on_this_thread() -> (Self, tracing::subscriber::DefaultGuard) {
        static GLOBAL: std::sync::Once = std::sync::Once::new();
        GLOBAL.call_once(|| {
            // Another global subscriber first would do as well for the tests that capture.
            let _ = tracing::subscriber::set_global_default(AskEachTime);
        });
        let logs = Self::default();
        let writer = logs.clone();
        let subscriber = tracing_subscriber::fmt()
            .json()
            .flatten_event(true)
            .with_max_level(tracing::Level::INFO)
            .with_writer(move || writer.clone())
            .finish();
        (logs, tracing::subscriber::set_default(subscriber))
    }

    fn lines(&self) -> Vec<Value> {
        let bytes = self.0.lock().expect("lock").clone();
        String::from_utf8(bytes)
            .expect("utf-8 logs")
            .lines()
            .map(|l| serde_json::from_str(l).expect("a JSON log line"))
            .collect()
    }
}

// On the test's own thread (a current-thread runtime), so that a thread-local subscriber sees
// every request's span and events.
#[tokio::test(flavor = "current_thread")]
async fn a_shed_request_is_logged_once_and_not_as_an_error() {
    let (logs, _guard) = Captured::on_this_thread();

    let router = test_router(&["--heavy-concurrency", "1"], Arc::default());
    let (base, _stop) = serve(router).await;
    let c = client();
    let url = format!("{base}/slow");
    let (a, b, d, e) = tokio::join!(
        fetch(&c, &url),
        fetch(&c, &url),
        fetch(&c, &url),
        fetch(&c, &url)
    );
    let answers = [a, b, d, e];
    let shed = answers.iter().filter(|a| a.0 == 503).count();
    assert!(shed >= 1, "nothing was shed: {answers:?}");

    let lines = logs.lines();
    let errors: Vec<&Value> = lines.iter().filter(|l| l["level"] == "ERROR").collect();
    assert!(errors.is_empty(), "shedding logged errors: {errors:#?}");
    let logged_503 = lines.iter().filter(|l| l["status"] == 503).count();
    assert_eq!(logged_503, shed, "{lines:#?}");
}

/// `compass_gait_http_requests_abandoned_total` of GET `route`, from the process's registry.
fn abandoned(route: &str) -> f64 {
    let text = compass_gait::telemetry::metrics().render();
    let labels = format!("method=\"GET\",route=\"{route}\"");
    text.lines()
        .find_map(|l| {
            let rest = l.strip_prefix("compass_gait_http_requests_abandoned_total{")?;
            let (set, value) = rest.split_once("} ")?;
            (set == labels).then(|| value.trim().parse().ok())?
        })
        .unwrap_or(0.0)
}

#[tokio::test(flavor = "current_thread")]
async fn a_request_its_client_abandons_is_logged_and_counted_as_abandoned() {
    let (logs, _guard) = Captured::on_this_thread();

    let router = test_router(&[], Arc::default());
    let (base, _stop) = serve(router).await;
    let before = abandoned("/hang");
    let impatient = reqwest::Client::builder()
        .timeout(Duration::from_millis(300))
        .build()
        .expect("client");
    assert!(impatient.get(format!("{base}/hang")).send().await.is_err());

    // The server sees the connection close and drops the request's work.
    let deadline = Instant::now() + Duration::from_secs(5);
    while abandoned("/hang") < before + 1.0 && Instant::now() < deadline {
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    assert!(
        abandoned("/hang") >= before + 1.0,
        "not counted as abandoned"
    );
    // The counter is the process's: another test's abandoned /hang may have moved it first.
    // This request's line comes when the server notices the close.
    let abandoned_line = |lines: &[serde_json::Value]| {
        lines
            .iter()
            .find(|l| l["message"] == "abandoned before its answer")
            .cloned()
    };
    while abandoned_line(&logs.lines()).is_none() && Instant::now() < deadline {
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let lines = logs.lines();
    let line = abandoned_line(&lines).unwrap_or_else(|| panic!("no abandoned line in {lines:#?}"));
    assert_eq!(line["span"]["uri"], "/hang", "{line}");
    assert!(line["latency"].is_string(), "{line}");
    assert!(
        !lines
            .iter()
            .any(|l| l["status"].is_number() && l["span"]["uri"] == "/hang"),
        "an abandoned request was logged as answered: {lines:#?}"
    );
}
