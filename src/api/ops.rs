//! `GET /healthz`, `GET /readyz`, `GET /metrics`, `GET /openapi.yaml`.

use std::sync::atomic::Ordering;

use axum::Json;
use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::IntoResponse;

use super::error::HeadErrors;
use super::state::AppState;
use crate::wire::Health;

/// The media type of the metrics (Prometheus text exposition format 0.0.4).
pub const METRICS_CONTENT_TYPE: &str = "text/plain; version=0.0.4; charset=utf-8";

/// The media type of the spec.
pub const YAML_CONTENT_TYPE: &str = "application/yaml";

/// Liveness: 200 while the process serves requests.
#[utoipa::path(
    get,
    path = "/healthz",
    tag = "operations",
    description = "Liveness: 200 while the process serves requests.",
    responses((status = 200, description = "Alive", body = Health), HeadErrors)
)]
pub async fn healthz() -> Json<Health> {
    Json(Health::of("ok"))
}

/// Readiness: 200 when the server takes new work, 503 once it is shutting down.
#[utoipa::path(
    get,
    path = "/readyz",
    tag = "operations",
    description = "Readiness: 200 when the server takes new work, 503 once it is shutting down (SIGTERM): take it out of the load balancer.",
    responses(
        (status = 200, description = "Ready", body = Health),
        (status = 503, description = "Shutting down", body = Health),
        HeadErrors,
    )
)]
pub async fn readyz(State(state): State<AppState>) -> (StatusCode, Json<Health>) {
    if state.draining.load(Ordering::Relaxed) {
        (
            StatusCode::SERVICE_UNAVAILABLE,
            Json(Health::of("shutting_down")),
        )
    } else {
        (StatusCode::OK, Json(Health::of("ready")))
    }
}

/// Prometheus metrics: request counts and latency histograms per route and status, solver
/// failures by reason.
#[utoipa::path(
    get,
    path = "/metrics",
    tag = "operations",
    description = "Prometheus metrics in the text exposition format: `compass_gait_http_requests_total` and `compass_gait_http_request_duration_seconds` by method, route and status, `compass_gait_solver_failures_total` by reason.",
    responses((status = 200, description = "Prometheus text exposition format", body = String, content_type = "text/plain; version=0.0.4; charset=utf-8"), HeadErrors)
)]
pub async fn metrics(State(state): State<AppState>) -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, METRICS_CONTENT_TYPE)],
        state.metrics.render(),
    )
}

/// The OpenAPI document, byte for byte the repository's `openapi.yaml`.
#[utoipa::path(
    get,
    path = "/openapi.yaml",
    tag = "operations",
    description = "This OpenAPI 3.1 document, as YAML: byte for byte the repository's `openapi.yaml`.",
    responses((status = 200, description = "The OpenAPI 3.1 document, as YAML", body = String, content_type = "application/yaml"), HeadErrors)
)]
pub async fn openapi_yaml() -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, YAML_CONTENT_TYPE)],
        super::openapi::OPENAPI_YAML,
    )
}
