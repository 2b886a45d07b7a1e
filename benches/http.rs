//! The in-process HTTP path: the whole router (middleware included) driven with `oneshot`,
//! without a socket, for `GET /healthz`, `POST /gait` and `POST /control`.

use axum::body::Body;
use axum::http::Request;
use compass_gait::config::Config;
use criterion::{Criterion, criterion_group, criterion_main};
use tower::ServiceExt;

fn http(c: &mut Criterion) {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let app = compass_gait::app(Config::from_args::<&str>(&[]).unwrap());
    let post = |path: &'static str, body: &'static str| {
        Request::post(path)
            .header("content-type", "application/json")
            .body(Body::from(body))
            .unwrap()
    };
    let mut group = c.benchmark_group("http");
    group.bench_function("GET /healthz", |b| {
        b.iter(|| {
            rt.block_on(
                app.clone()
                    .oneshot(Request::get("/healthz").body(Body::empty()).unwrap()),
            )
        })
    });
    group.bench_function("POST /gait", |b| {
        b.iter(|| {
            rt.block_on(
                app.clone()
                    .oneshot(post("/gait", r#"{"step_length": 0.73, "speed": 0.41}"#)),
            )
        })
    });
    group.bench_function("POST /control", |b| {
        b.iter(|| {
            rt.block_on(app.clone().oneshot(post(
                "/control",
                r#"{"nominal": {"step_length": 0.73, "speed": 0.41}, "measured_speed": 0.45}"#,
            )))
        })
    });
    group.finish();
}

criterion_group!(benches, http);
criterion_main!(benches);
