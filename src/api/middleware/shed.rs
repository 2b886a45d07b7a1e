//! The heavy routes' global concurrency limit: a request over it is shed with 503.

use std::sync::Arc;

use axum::Router;
use axum::body::{Body, HttpBody};
use axum::extract::{Request, State};
use axum::middleware::{Next, from_fn_with_state};
use axum::response::{IntoResponse, Response};
use tokio::sync::Semaphore;

use crate::api::AppState;
use crate::api::error::ApiError;
use crate::api::extract::BodyLimit;
use crate::api::state::HEAVY_PERMIT;
use crate::config::Config;
use crate::wire::FieldError;

/// Puts `routes` behind one global concurrency limit (one semaphore shared by every clone of
/// the service, unlike `ConcurrencyLimitLayer` under `Router::layer`: axum issue 2582). A
/// request over the limit is not queued: it is shed at once with 503 problem+json and
/// `Retry-After`.
///
/// The permit is held for as long as the request's work runs, not only as long as the request:
/// [`crate::api::blocking`] takes a share of it into the blocking task, so work that goes on after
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

// `from_fn` boxes per request; on the heavy routes that is nothing next to their work.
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
        Err(_) => Err(ApiError::Malformed(FieldError::new(
            "",
            "the body could not be read",
        ))),
    }
}
