//! The layers around the routes: request ids, tracing, metrics, panic catching, body limit,
//! timeout, CORS, and problem+json fallbacks for unknown routes and methods.
//!
//! [`wrap`] and [`shed_load`] are public so that tests (and anyone embedding the service) can
//! put routes of their own behind exactly the layers the service uses: [`crate::api::router`]
//! is `wrap(light.merge(shed_load(heavy)))`.

use std::any::Any;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::task::{Context, Poll};
use std::time::{Duration, Instant};

use axum::Router;
use axum::body::{Body, Bytes, HttpBody};
use axum::extract::{DefaultBodyLimit, MatchedPath, Request, State};
use axum::http::{HeaderName, HeaderValue, Method, Uri, header};
use axum::middleware::{Next, from_fn, from_fn_with_state};
use axum::response::{IntoResponse, Response};
use http_body::{Frame, SizeHint};
use tokio::sync::{OwnedSemaphorePermit, Semaphore};
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::cors::{AllowOrigin, CorsLayer};
use tower_http::request_id::{
    MakeRequestId, PropagateRequestIdLayer, RequestId, SetRequestIdLayer,
};
use tower_http::trace::{DefaultOnResponse, OnResponse, TraceLayer};
use tracing::{Level, Span};

use super::AppState;
use super::error::ApiError;
use super::json::BodyLimit;
use crate::config::Config;

/// The request-id header, taken from the client when present, else generated.
pub const REQUEST_ID: HeaderName = HeaderName::from_static("x-request-id");

/// Wraps `routes` in every layer of the service: request id (taken from `x-request-id` or
/// generated, and echoed), a `tracing` span per request, per-route metrics, catch-panic (500
/// problem+json, details only in the log), the body limit, the request timeout (503, or 408
/// when it is the client that is slow in sending its body), CORS when configured, and
/// problem+json answers for unknown paths and methods.
pub fn wrap(routes: Router<AppState>, state: &AppState) -> Router<AppState> {
    let config = &state.config;
    let limit = config.body_limit_bytes;
    let mut router = routes
        .fallback(not_found)
        .method_not_allowed_fallback(method_not_allowed)
        .layer(from_fn_with_state(config.request_timeout(), timeout))
        .layer(DefaultBodyLimit::max(limit))
        .layer(axum::Extension(BodyLimit(limit)))
        .layer(CatchPanicLayer::custom(panic_response))
        .layer(from_fn(record_metrics))
        .layer(PropagateRequestIdLayer::new(REQUEST_ID))
        .layer(
            TraceLayer::new_for_http()
                .make_span_with(|req: &Request| {
                    let id = req
                        .extensions()
                        .get::<RequestId>()
                        .and_then(|id| id.header_value().to_str().ok())
                        .unwrap_or("-");
                    let (method, uri) = (req.method(), req.uri());
                    // Health checks come every few seconds from every prober: DEBUG, not INFO.
                    if matches!(uri.path(), "/healthz" | "/readyz") {
                        tracing::debug_span!("request", %method, %uri, request_id = id)
                    } else {
                        tracing::info_span!("request", %method, %uri, request_id = id)
                    }
                })
                .on_response(|res: &Response, latency: Duration, span: &Span| {
                    // The access line at its span's level; DEBUG too when the filter turned
                    // the span off (a health check's, at the default `info`).
                    let level = match span.metadata() {
                        Some(span) if *span.level() == Level::INFO => Level::INFO,
                        _ => Level::DEBUG,
                    };
                    DefaultOnResponse::new()
                        .level(level)
                        .latency_unit(tower_http::LatencyUnit::Micros)
                        .on_response(res, latency, span);
                }),
        )
        .layer(SetRequestIdLayer::new(REQUEST_ID, CountedRequestId::new()))
        // A plain closure wrapper (no boxing, unlike `axum::middleware::map_request`).
        .layer(tower::util::MapRequestLayer::new(drop_unusable_request_id));
    let origins = config.cors_origins();
    if !origins.is_empty() {
        let allow = if origins.contains(&"*") {
            AllowOrigin::any()
        } else {
            AllowOrigin::list(origins.iter().filter_map(|o| HeaderValue::from_str(o).ok()))
        };
        router = router.layer(
            CorsLayer::new()
                .allow_origin(allow)
                .allow_methods([Method::GET, Method::POST])
                .allow_headers([header::CONTENT_TYPE, header::ACCEPT, REQUEST_ID])
                .expose_headers([REQUEST_ID, header::RETRY_AFTER]),
        );
    }
    router
}

/// Puts `routes` behind one global concurrency limit (one semaphore shared by every clone of
/// the service, unlike `ConcurrencyLimitLayer` under `Router::layer`: axum issue 2582). A
/// request over the limit is not queued: it is shed at once with 503 problem+json and
/// `Retry-After`.
///
/// The permit is held for as long as the request's work runs, not only as long as the request:
/// [`super::blocking`] takes a share of it into the blocking task, so work that goes on after
/// its client gave up (a disconnect, the request timeout) still counts against the limit, and
/// hostile clients cannot pile up computations by hanging up.
pub fn shed_load(routes: Router<AppState>, config: &Config) -> Router<AppState> {
    let limit = HeavyLimit {
        semaphore: Arc::new(Semaphore::new(config.heavy_concurrency())),
        retry_after_s: config.retry_after_s,
    };
    routes.layer(from_fn_with_state(limit, limit_heavy))
}

/// The heavy group's semaphore and what to tell a shed client.
#[derive(Clone)]
struct HeavyLimit {
    semaphore: Arc<Semaphore>,
    retry_after_s: u64,
}

tokio::task_local! {
    /// The heavy-group permit of the request being handled, for [`super::blocking`].
    pub(super) static HEAVY_PERMIT: Arc<OwnedSemaphorePermit>;
}

async fn limit_heavy(State(limit): State<HeavyLimit>, req: Request, next: Next) -> Response {
    // The body is read before a permit is taken: a client slow to send it holds a connection
    // (until the request times out, 408), never a share of the heavy routes' work.
    let req = match buffered(req).await {
        Ok(req) => req,
        Err(e) => return e.into_response(),
    };
    let Ok(permit) = limit.semaphore.try_acquire_owned() else {
        return ApiError::Overloaded(limit.retry_after_s).into_response();
    };
    HEAVY_PERMIT.scope(Arc::new(permit), next.run(req)).await
}

/// The request with its whole body read into memory, within the body limit (413 beyond it;
/// 400 when the client breaks off). A request without a body passes as it is.
async fn buffered(req: Request) -> Result<Request, ApiError> {
    use http_body_util::BodyExt;
    if req.body().is_end_stream() {
        return Ok(req);
    }
    let limit = req
        .extensions()
        .get::<BodyLimit>()
        .map_or(usize::MAX, |l| l.0);
    let (parts, body) = req.into_parts();
    match http_body_util::Limited::new(body, limit).collect().await {
        Ok(collected) => Ok(Request::from_parts(parts, Body::from(collected.to_bytes()))),
        Err(e) if e.is::<http_body_util::LengthLimitError>() => {
            Err(ApiError::PayloadTooLarge(limit))
        }
        Err(_) => Err(ApiError::Malformed(super::error::FieldError::new(
            "",
            "the body could not be read",
        ))),
    }
}

/// The method as a static label value (no allocation per request).
fn static_method(m: &Method) -> &'static str {
    match *m {
        Method::GET => "GET",
        Method::POST => "POST",
        Method::HEAD => "HEAD",
        Method::OPTIONS => "OPTIONS",
        Method::PUT => "PUT",
        Method::DELETE => "DELETE",
        Method::PATCH => "PATCH",
        _ => "other",
    }
}

/// The status code as a static string, for the codes the service answers with.
fn static_status(s: axum::http::StatusCode) -> &'static str {
    match s.as_u16() {
        200 => "200",
        204 => "204",
        400 => "400",
        404 => "404",
        405 => "405",
        406 => "406",
        408 => "408",
        413 => "413",
        415 => "415",
        422 => "422",
        500 => "500",
        503 => "503",
        504 => "504",
        // Any other code (rare) is allocated by the caller.
        _ => "other",
    }
}

/// The longest request id taken from a client.
pub const MAX_REQUEST_ID_LEN: usize = 128;

/// A caller's `x-request-id` is taken as it is only when it is a short token (at most
/// [`MAX_REQUEST_ID_LEN`] bytes of letters, digits and `-._:/+=`) and the only one given:
/// anything else goes into no log and no answer, and the request gets a generated id.
fn drop_unusable_request_id(mut req: Request) -> Request {
    let usable = |v: &HeaderValue| {
        let b = v.as_bytes();
        !b.is_empty()
            && b.len() <= MAX_REQUEST_ID_LEN
            && b.iter()
                .all(|c| c.is_ascii_alphanumeric() || b"-._:/+=".contains(c))
    };
    let headers = req.headers_mut();
    let mut values = headers.get_all(&REQUEST_ID).iter();
    let keep = match (values.next(), values.next()) {
        (Some(v), None) => usable(v),
        (None, _) => true,
        _ => false,
    };
    if !keep {
        headers.remove(&REQUEST_ID);
    }
    req
}

/// Request ids without a system call per request: a random 64-bit prefix drawn once per
/// process (so replicas differ) and a counter, shaped like a UUID.
#[derive(Clone)]
struct CountedRequestId {
    prefix: u64,
    next: Arc<std::sync::atomic::AtomicU64>,
}

impl CountedRequestId {
    fn new() -> Self {
        use std::hash::{BuildHasher, Hasher};
        // RandomState is seeded from the OS's randomness: a cheap 64-bit random number.
        let mut h = std::collections::hash_map::RandomState::new().build_hasher();
        h.write_u128(
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos()),
        );
        CountedRequestId {
            prefix: h.finish(),
            next: Arc::new(std::sync::atomic::AtomicU64::new(0)),
        }
    }
}

impl MakeRequestId for CountedRequestId {
    fn make_request_id<B>(&mut self, _request: &axum::http::Request<B>) -> Option<RequestId> {
        let n = self.next.fetch_add(1, Ordering::Relaxed);
        let p = self.prefix;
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

async fn not_found(uri: Uri) -> ApiError {
    ApiError::NotFound(uri.path().chars().take(200).collect())
}

async fn method_not_allowed() -> ApiError {
    ApiError::MethodNotAllowed
}

/// Answers problem+json when the request takes longer than the limit: 408 (and the connection
/// closes) when at that moment the handler was waiting for the client to send more of its body,
/// the client's fault; 503 with `Retry-After` when the server itself was too slow.
async fn timeout(State(limit): State<Duration>, req: Request, next: Next) -> Response {
    // A request without a body (most GETs) cannot stall on it: no wrapper, no allocation.
    let (req, waiting) = if req.body().is_end_stream() {
        (req, None)
    } else {
        let waiting = Arc::new(AtomicBool::new(false));
        let watched = waiting.clone();
        let req = req.map(|inner| {
            Body::new(WatchedBody {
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

/// A request body that records whether its reader is waiting on the client: whether its last
/// poll found no data yet. (The flag outlives the body: the timeout drops the request, body
/// and all, before it reads the flag.)
struct WatchedBody {
    inner: Body,
    waiting: Arc<AtomicBool>,
}

impl HttpBody for WatchedBody {
    type Data = Bytes;
    type Error = axum::Error;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Bytes>, axum::Error>>> {
        let poll = Pin::new(&mut self.inner).poll_frame(cx);
        self.waiting.store(poll.is_pending(), Ordering::Relaxed);
        poll
    }

    fn is_end_stream(&self) -> bool {
        self.inner.is_end_stream()
    }

    fn size_hint(&self) -> SizeHint {
        self.inner.size_hint()
    }
}

/// A panic in a handler: log it, answer 500 with nothing internal.
fn panic_response(err: Box<dyn Any + Send + 'static>) -> Response {
    let message = err
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| err.downcast_ref::<&str>().copied())
        .unwrap_or("non-string panic payload");
    tracing::error!(panic = message, "handler panicked");
    ApiError::Internal.into_response()
}

/// Counts every request and records its latency, by method, route template and status.
async fn record_metrics(req: Request, next: Next) -> Response {
    let start = Instant::now();
    let route = req
        .extensions()
        .get::<MatchedPath>()
        .map_or("unmatched", MatchedPath::as_str)
        .to_owned();
    let method = static_method(req.method());
    let response = next.run(req).await;
    let status = response.status();
    let status = match static_status(status) {
        "other" => metrics::SharedString::from(status.as_str().to_owned()),
        code => metrics::SharedString::from(code),
    };
    let labels = vec![
        metrics::Label::from_static_parts("method", method),
        metrics::Label::new("route", route),
        metrics::Label::new("status", status),
    ];
    metrics::counter!("compass_gait_http_requests_total", labels.clone()).increment(1);
    metrics::histogram!("compass_gait_http_request_duration_seconds", labels)
        .record(start.elapsed().as_secs_f64());
    response
}
