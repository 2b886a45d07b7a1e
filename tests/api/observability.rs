//! Metrics, logs, CORS, and what error bodies may say: the service's side of observability
//! and security, over a real socket.

use std::time::Duration;

use serde_json::{Value, json};

use crate::binary::Binary;
use crate::helpers::Server;

/// The value of the first sample of `name` whose labels include every one of `labels`
/// (`key="value"` strings), in a Prometheus text exposition.
fn sample(exposition: &str, name: &str, labels: &[&str]) -> Option<f64> {
    exposition.lines().find_map(|line| {
        let rest = line.strip_prefix(name)?.strip_prefix('{')?;
        let (set, value) = rest.split_once("} ")?;
        let set: Vec<&str> = set.split(',').collect();
        labels
            .iter()
            .all(|l| set.contains(l))
            .then(|| value.trim().parse().ok())
            .flatten()
    })
}

#[tokio::test]
async fn metrics_count_requests_and_latencies_per_route_template_and_status() {
    let s = Server::start().await;
    let gait = json!({"step_length": 0.73, "speed": 0.41});
    for _ in 0..3 {
        s.post("/gait", &gait).await.ok();
    }
    s.post("/gait", &json!({"half_angle": 0.8, "midstance_speed": 0.9}))
        .await
        .problem(422);
    s.get("/no/such/path/8d3f").await.problem(404);

    let m = s.get("/metrics").await;
    assert_eq!(m.status, 200);
    assert!(
        m.content_type().starts_with("text/plain"),
        "{}",
        m.content_type()
    );
    let text = &m.text;
    let ok = [r#"method="POST""#, r#"route="/gait""#, r#"status="200""#];
    let count = sample(text, "compass_gait_http_requests_total", &ok);
    assert!(count.is_some_and(|c| c >= 3.0), "{count:?} in\n{text}");
    let failed = [r#"route="/gait""#, r#"status="422""#];
    assert!(sample(text, "compass_gait_http_requests_total", &failed).is_some_and(|c| c >= 1.0));
    // A latency histogram for the same series: buckets, a count and a sum.
    let bucket: Vec<&str> = ok.iter().copied().chain([r#"le="+Inf""#]).collect();
    let in_inf = sample(
        text,
        "compass_gait_http_request_duration_seconds_bucket",
        &bucket,
    );
    assert!(in_inf.is_some_and(|c| c >= 3.0), "{in_inf:?}");
    assert!(
        sample(
            text,
            "compass_gait_http_request_duration_seconds_count",
            &ok
        )
        .is_some()
    );
    let sum = sample(text, "compass_gait_http_request_duration_seconds_sum", &ok);
    assert!(sum.is_some_and(|s| s > 0.0 && s.is_finite()), "{sum:?}");
    // Routes are labelled by template: no raw path becomes a label.
    assert!(!text.contains("8d3f"), "a raw path became a label");
    let unmatched = [r#"route="unmatched""#, r#"status="404""#];
    assert!(sample(text, "compass_gait_http_requests_total", &unmatched).is_some());
}

#[tokio::test]
async fn solver_failures_are_counted_by_reason_in_single_answers_and_batches() {
    let s = Server::start().await;
    let reason = [r#"reason="takeoff_before_heel_strike""#];
    let counter = |text: &str| sample(text, "compass_gait_solver_failures_total", &reason);
    let before = counter(&s.get("/metrics").await.text).unwrap_or(0.0);

    let nominal = json!({"human_speed_mps": 1.3});
    let one = s
        .post(
            "/control",
            &json!({"nominal": nominal, "measured_speed": 0.8}),
        )
        .await;
    assert_eq!(one.problem(422)["reason"], "takeoff_before_heel_strike");
    let batch = s
        .post(
            "/control",
            &json!({"nominal": nominal, "measured_speeds": [0.8, 0.3, 0.8]}),
        )
        .await;
    assert_eq!(
        batch.ok()["results"][0]["problem"]["reason"],
        "takeoff_before_heel_strike"
    );

    let after = counter(&s.get("/metrics").await.text).expect("no failure counter");
    // Other tests share the process-wide registry, so at least, not exactly, three more.
    assert!(after >= before + 3.0, "{before} -> {after}");
}

/// `GET`s each path on the binary and asserts 200; then `POST /gait` with `request_id`.
async fn probe_then_request(server: &Binary, paths: &[&str], request_id: &str) {
    let client = reqwest::Client::builder()
        .timeout(Duration::from_secs(10))
        .build()
        .expect("client");
    for path in paths {
        let r = client
            .get(format!("http://{}{path}", server.addr))
            .send()
            .await
            .expect("request");
        assert_eq!(r.status(), 200, "{path}");
    }
    let r = client
        .post(format!("http://{}/gait", server.addr))
        .header("x-request-id", request_id)
        .json(&json!({"step_length": 0.73, "speed": 0.41}))
        .send()
        .await
        .expect("request");
    assert_eq!(r.status(), 200);
}

#[tokio::test]
async fn health_checks_write_no_access_line_at_the_default_info_level() {
    let mut server = Binary::start(&[]);
    probe_then_request(
        &server,
        &["/healthz", "/readyz", "/healthz"],
        "after-the-probes",
    )
    .await;
    // Each access line is written before its answer is sent, so the probes' lines, were there
    // any, come before this one.
    let line = server.wait_for_log(|v| v["span"]["request_id"] == "after-the-probes");
    assert_eq!(line["level"], "INFO");
    let probes: Vec<&String> = server
        .seen
        .iter()
        .filter(|l| l.contains("/healthz") || l.contains("/readyz"))
        .collect();
    assert!(
        probes.is_empty(),
        "health checks logged at INFO: {probes:#?}"
    );
}

#[tokio::test]
async fn health_checks_are_logged_at_debug() {
    let mut server = Binary::start(&["--log", "debug"]);
    probe_then_request(&server, &["/healthz", "/readyz"], "after-the-debug-probes").await;
    for path in ["/healthz", "/readyz"] {
        let line = server.wait_for_log(|v| v["span"]["uri"] == path && v["status"].is_number());
        assert_eq!(line["level"], "DEBUG", "{line}");
        assert_eq!(line["status"], 200, "{line}");
    }
    let line = server.wait_for_log(|v| {
        v["span"]["request_id"] == "after-the-debug-probes" && v["status"].is_number()
    });
    assert_eq!(line["level"], "INFO", "{line}");
}

#[tokio::test]
async fn a_json_log_line_carries_its_request_span_once_under_span() {
    let mut server = Binary::start(&[]);
    probe_then_request(&server, &[], "one-span-only").await;
    let line = server.wait_for_log(|v| v["span"]["request_id"] == "one-span-only");
    assert_eq!(line["span"]["uri"], "/gait", "{line}");
    assert_eq!(line["span"]["name"], "request", "{line}");
    assert!(line.get("spans").is_none(), "the span twice: {line}");
}

#[tokio::test]
async fn cors_is_off_by_default() {
    let s = Server::start().await;
    let preflight = s
        .client
        .request(reqwest::Method::OPTIONS, format!("{}/gait", s.base))
        .header("origin", "https://example.org")
        .header("access-control-request-method", "POST")
        .send()
        .await
        .expect("request");
    assert!(
        preflight
            .headers()
            .get("access-control-allow-origin")
            .is_none()
    );
    let simple = s
        .client
        .get(format!("{}/healthz", s.base))
        .header("origin", "https://example.org")
        .send()
        .await
        .expect("request");
    assert_eq!(simple.status(), 200);
    assert!(
        simple
            .headers()
            .get("access-control-allow-origin")
            .is_none()
    );
}

#[tokio::test]
async fn configured_cors_allows_exactly_the_listed_origins() {
    let s = Server::with_args(&["--cors-origins", "https://a.example, https://b.example"]).await;
    let preflight = |origin: &'static str| {
        s.client
            .request(reqwest::Method::OPTIONS, format!("{}/gait", s.base))
            .header("origin", origin)
            .header("access-control-request-method", "POST")
            .header("access-control-request-headers", "content-type")
            .send()
    };
    let allowed = preflight("https://b.example").await.expect("request");
    assert_eq!(allowed.status(), 200);
    assert_eq!(
        allowed.headers()["access-control-allow-origin"],
        "https://b.example"
    );
    let methods = allowed.headers()["access-control-allow-methods"]
        .to_str()
        .unwrap()
        .to_owned();
    assert!(methods.contains("POST"), "{methods}");
    let refused = preflight("https://evil.example").await.expect("request");
    assert!(
        refused
            .headers()
            .get("access-control-allow-origin")
            .is_none()
    );

    let any = Server::with_args(&["--cors-origins", "*"]).await;
    let r = any
        .client
        .get(format!("{}/healthz", any.base))
        .header("origin", "https://whoever.example")
        .send()
        .await
        .expect("request");
    assert_eq!(r.headers()["access-control-allow-origin"], "*");
}

#[tokio::test]
async fn an_array_is_no_substitute_for_an_object() {
    let s = Server::start().await;
    let cases = [
        ("/capture", json!([0.5, null, null]), ""),
        (
            "/gait",
            json!([null, null, 0.73, null, null, 0.41, null, null, null]),
            "",
        ),
        (
            "/control",
            json!({"nominal": [null, null, 0.73, null, null, 0.41, null, null], "measured_speed": 0.3}),
            "/nominal",
        ),
        (
            "/reachability",
            json!({"from_speed": 0.3, "to_speed": 0.5, "limits": [0.6, null, null, null]}),
            "/limits",
        ),
    ];
    for (path, body, pointer) in cases {
        let a = s.post(path, &body).await;
        let p = a.problem(422);
        assert_eq!(p["errors"][0]["pointer"], pointer, "{path}: {}", a.text);
        assert!(a.text.contains("expected a JSON object"), "{}", a.text);
    }
}

/// Words that would betray the implementation: Rust type names, crates, source paths.
const INTERNAL: [&str; 14] = [
    "struct ",
    "Request",
    "GaitIn",
    "LimitsIn",
    "UnitsIn",
    "serde",
    "axum",
    "hyper",
    "tokio",
    "src/",
    ".rs",
    "panicked",
    "Error(",
    "backtrace",
];

#[tokio::test]
async fn no_error_body_names_anything_internal() {
    let s = Server::with_args(&["--body-limit-bytes", "512"]).await;
    let mut answers = Vec::new();
    let bodies: [(&str, Value); 9] = [
        ("/capture", json!([0.3])),
        ("/capture", json!("x")),
        ("/control", json!({"nominal": 3, "measured_speed": 0.3})),
        (
            "/control",
            json!({"nominal": {"step_length": 0.7, "speed": 0.4}, "measured_speed": 0.3, "limits": [1]}),
        ),
        (
            "/control",
            json!({"nominal": {"step_length": 0.7, "speed": 0.4}, "measured_speed": 0.3, "strategy": {"a": 1}}),
        ),
        (
            "/gait",
            json!({"units": "metric", "speed": 0.4, "step_length": 0.7}),
        ),
        ("/gait", json!({"speed": 0.4, "step_length": 3.0})),
        (
            "/reachability",
            json!({"from_speed": true, "to_speed": 0.5}),
        ),
        ("/capture", json!({"speed": 0.9})),
    ];
    for (path, body) in &bodies {
        answers.push(s.post(path, body).await);
    }
    answers.push(
        s.post_raw("/gait", "application/json", "{\"speed\": 0.4,")
            .await,
    );
    answers.push(s.post_raw("/gait", "text/plain", "hello").await);
    answers.push(
        s.post_raw("/gait", "application/json", "x".repeat(4096))
            .await,
    );
    answers.push(s.get("/gait").await);
    answers.push(s.get("/%2e%2e/etc/passwd").await);
    for a in &answers {
        assert!(a.status.is_client_error(), "{}: {}", a.status, a.text);
        assert_eq!(a.content_type(), "application/problem+json", "{}", a.text);
        for word in INTERNAL {
            assert!(!a.text.contains(word), "{word:?} in {}", a.text);
        }
    }
}

#[test]
fn a_cors_origin_that_is_not_an_origin_is_refused_at_start() {
    use compass_gait::config::Config;
    for bad in [
        "not a url",
        "https://a.example/",
        "https://a.example/path",
        "a.example",
        "https://",
        "https://user@a.example",
        "https://a.example:99999",
        "https://a.example?x=1",
        "https://a.example, ftp//b",
    ] {
        assert!(
            Config::from_args(&["--cors-origins", bad]).is_err(),
            "{bad:?} was accepted"
        );
    }
    for good in [
        "*",
        "https://a.example",
        "http://127.0.0.1:8080",
        "https://a.example, https://b.example:8443",
        "",
    ] {
        let c = Config::from_args(&["--cors-origins", good])
            .unwrap_or_else(|e| panic!("{good:?} was refused: {e}"));
        assert_eq!(
            c.cors_origins().len(),
            good.split(',').filter(|o| !o.trim().is_empty()).count()
        );
    }
}

#[test]
fn the_metrics_registry_drains_its_histograms_without_a_scrape() {
    // Histogram samples pile up until drained (about 8 bytes a request): with nobody scraping
    // `/metrics`, only the registry's upkeep thread keeps that memory bounded.
    let _ = compass_gait::telemetry::metrics();
    let names: Vec<String> = std::fs::read_dir("/proc/self/task")
        .expect("/proc/self/task")
        .filter_map(|t| std::fs::read_to_string(t.ok()?.path().join("comm")).ok())
        .map(|n| n.trim().to_owned())
        .collect();
    assert!(
        names
            .iter()
            .any(|n| n == compass_gait::telemetry::METRICS_UPKEEP_THREAD),
        "no upkeep thread among {names:?}"
    );
}

#[tokio::test]
async fn with_cors_on_an_answer_without_origin_carries_what_the_cors_layer_always_added() {
    // Requests without `Origin` skip tower-http's CORS layer; their answers must still carry
    // what it put on every answer: `Vary: origin` for a list of origins (caches must not hand
    // a non-CORS answer to a browser), `*` as allowed origin for any, the exposed headers.
    let listed = Server::with_args(&["--cors-origins", "https://a.example"]).await;
    let r = listed
        .client
        .get(format!("{}/healthz", listed.base))
        .send()
        .await
        .expect("request");
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["vary"], "origin");
    let exposed = r.headers()["access-control-expose-headers"]
        .to_str()
        .expect("ascii")
        .to_owned();
    assert!(exposed.contains("x-request-id"), "{exposed}");
    assert!(r.headers().get("access-control-allow-origin").is_none());

    let any = Server::with_args(&["--cors-origins", "*"]).await;
    let r = any
        .client
        .get(format!("{}/healthz", any.base))
        .send()
        .await
        .expect("request");
    assert_eq!(r.headers()["access-control-allow-origin"], "*");
    assert!(r.headers().get("vary").is_none());
}
