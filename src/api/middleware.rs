//! The layers around the routes: request ids, the request span and access log, metrics,
//! panic catching, the head and body limits, the request timeout, CORS, and problem+json
//! fallbacks for unknown routes and methods.
//!
//! [`wrap`] and [`shed_load`] are public so that tests (and anyone embedding the service) can
//! put routes of their own behind exactly the layers the service uses: [`crate::api::router`]
//! is `wrap(light.merge(shed_load(heavy)))`, and [`layers`] is what `wrap` puts on them. Each
//! layer has its own constructor ([`request_ids`], [`access_log`](fn@access_log),
//! [`record_metrics`], [`catch_panic`](fn@catch_panic), [`admission`](fn@admission),
//! [`request_timeout`], [`cors`](fn@cors)), which `wrap` uses and `benches/layers.rs` adds one
//! at a time, so that what is measured is what runs.
//!
//! What a request costs here, and why (BENCHMARKS.md has the figures): the layers are one
//! `tower::ServiceBuilder`, put on the routes with one `Router::layer` (each `Router::layer`
//! call wraps every route in one more boxed `Route`, and each such level costs a request a
//! clone of its boxed service and a boxed future: six calls cost 0.6–1.1 µs a request more
//! than one, in process); each layer is a plain
//! `tower` service with a named future (no box per request, unlike `axum::middleware::from_fn`);
//! none changes the response body type (so axum does not box the body again); the request id
//! is generated without `format!`; the metric handles of each route, method and status are
//! looked up once and kept; the request span's fields are recorded once, when it is created;
//! the timeout's timer is armed only when a request actually waits; the body limit and its
//! timer's body watcher touch only requests that have a body; CORS runs only for requests that
//! carry an `Origin` (or are preflights).

/// Implements `Layer` for a layer type whose service is `$service { inner, ..fields }`.
macro_rules! simple_layer {
    ($layer:ident => $service:ident { $($field:ident),* }) => {
        impl<S> Layer<S> for $layer {
            type Service = $service<S>;

            fn layer(&self, inner: S) -> $service<S> {
                $service { inner, $($field: self.$field.clone()),* }
            }
        }
    };
}

mod access_log;
mod admission;
mod catch_panic;
mod cors;
mod future;
mod metrics;
mod request_id;
mod shed;
mod timeout;

use axum::Router;
use axum::http::Uri;
use std::time::Duration;

use tower::ServiceBuilder;
use tower::layer::util::{Identity, Stack};
use tower::util::Either;

pub use access_log::{AccessLog, AccessLogFuture, AccessLogService, access_log};
pub use admission::{Admission, AdmissionService, MAX_HEADER_BYTES, MAX_URI_BYTES, admission};
pub use catch_panic::{CatchPanic, CatchPanicFuture, CatchPanicService, catch_panic};
pub use cors::{Cors, CorsFuture, CorsService, cors};
pub use future::OrAnswer;
pub use metrics::{MetricsFuture, MetricsService, RecordMetrics, record_metrics};
pub use request_id::{
    MAX_REQUEST_ID_LEN, REQUEST_ID, RequestIdFuture, RequestIdService, RequestIds, request_ids,
};
pub use shed::shed_load;
pub use timeout::{RequestTimeout, TimeoutFuture, TimeoutService, request_timeout};

use super::error::ApiError;
use super::state::AppState;

/// Wraps `routes` in every layer of the service, outermost first: CORS when configured, the
/// request id (taken from `x-request-id` or generated, and echoed), a `tracing` span per
/// request and its access-log line, per-route metrics, catch-panic (500 problem+json, details
/// only in the log), the head and body limits (414, 431, 413), the request timeout (503, or
/// 408 when it is the client that is slow in sending its body), and problem+json answers for
/// unknown paths and methods.
pub fn wrap(routes: Router<AppState>, state: &AppState) -> Router<AppState> {
    let config = &state.config;
    fallbacks(routes).layer(layers(
        config.body_limit_bytes,
        config.request_timeout(),
        cors(&config.cors_origins()),
    ))
}

/// The type of [`layers`]: every layer of [`wrap`] in one `tower::ServiceBuilder`.
pub type Layers = ServiceBuilder<
    Stack<
        RequestTimeout,
        Stack<
            Admission,
            Stack<
                CatchPanic,
                Stack<
                    RecordMetrics,
                    Stack<AccessLog, Stack<RequestIds, Stack<Either<Cors, Identity>, Identity>>>,
                >,
            >,
        >,
    >,
>;

/// The layers [`wrap`] puts on the routes, with this body limit, request timeout and CORS
/// (`None`: off), for one `Router::layer` (see the module's notes on cost).
#[must_use]
pub fn layers(body_limit: usize, timeout: Duration, cors: Option<Cors>) -> Layers {
    ServiceBuilder::new()
        .option_layer(cors)
        .layer(request_ids())
        .layer(access_log())
        .layer(record_metrics())
        .layer(catch_panic())
        .layer(admission(body_limit))
        .layer(request_timeout(timeout))
}

/// `routes` with problem+json answers for unknown paths (404) and methods (405).
pub fn fallbacks<S: Clone + Send + Sync + 'static>(routes: Router<S>) -> Router<S> {
    routes
        .fallback(not_found)
        .method_not_allowed_fallback(method_not_allowed)
}

async fn not_found(uri: Uri) -> ApiError {
    ApiError::NotFound(uri.path().chars().take(200).collect())
}

async fn method_not_allowed() -> ApiError {
    ApiError::MethodNotAllowed
}
