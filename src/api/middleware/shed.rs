//! The heavy routes' admission: a request it cannot admit is shed with 503.

use axum::Router;
use axum::body::{Body, HttpBody};
use axum::extract::{Request, State};
use axum::middleware::{Next, from_fn_with_state};
use axum::response::{IntoResponse, Response};

use crate::api::AppState;
use crate::api::error::ApiError;
use crate::api::extract::BodyLimit;
use crate::api::heavy::Heavy;
use crate::api::state::HEAVY_SLOT;
use crate::wire::FieldError;

/// Puts `routes` behind the heavy group's admission ([`Heavy`]: its slots, shared by every
/// clone of the service, unlike `ConcurrencyLimitLayer` under `Router::layer`: axum issue
/// 2582, and its budget of answer bytes in flight). A request it cannot admit is not queued:
/// it is shed at once with 503 problem+json and `Retry-After`.
///
/// `heavy` is the service's own admission (`&AppState`, shared with the long `/control`
/// batches) or one of its own made from a configuration (`&Config`).
///
/// The slot is held for as long as the request's work runs and its answer is being written,
/// not only as long as the request: [`crate::api::blocking`] takes a share of it into the
/// blocking task, so work that goes on after its client gave up still counts against the
/// limit, and the answer holds it (and its bytes count against the budget) until its last
/// chunk is handed to the connection, or the connection drops ([`crate::api::heavy::Slot::hold`]).
pub fn shed_load(routes: Router<AppState>, heavy: impl Into<Heavy>) -> Router<AppState> {
    routes.layer(from_fn_with_state(heavy.into(), limit_heavy))
}

impl From<&AppState> for Heavy {
    fn from(state: &AppState) -> Self {
        state.heavy.clone()
    }
}

// `from_fn` boxes per request; on the heavy routes that is nothing next to their work.
async fn limit_heavy(State(heavy): State<Heavy>, req: Request, next: Next) -> Response {
    // The body is read before a slot is taken: a client slow to send it holds a connection
    // (until the request times out, 408), never a share of the heavy routes' work.
    let req = match buffered(req).await {
        Ok(req) => req,
        Err(e) => return e.into_response(),
    };
    let slot = match heavy.admit() {
        Ok(slot) => slot,
        Err(e) => return e.into_response(),
    };
    let response = HEAVY_SLOT.scope(slot.clone(), next.run(req)).await;
    slot.hold(response)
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
