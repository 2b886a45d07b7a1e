//! The one error type of the HTTP layer, its problem+json answer, and the error answers each
//! kind of endpoint documents in the spec (defined once here, referenced by every operation).

use std::collections::BTreeMap;

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use utoipa::IntoResponses;
use utoipa::openapi::{Ref, RefOr};

use super::accept::Format;
use crate::gait::GaitError;
use crate::wire::{FieldError, Problem};

/// The media type of every error body.
pub const PROBLEM_JSON: &str = "application/problem+json";

/// Everything a handler can fail with. Each variant documents its status.
#[derive(Debug)]
pub enum ApiError {
    /// 400: the body is not well-formed JSON.
    Malformed(FieldError),
    /// 422: the body or query is well-formed but invalid (wrong type, unknown key, out of range).
    Invalid(Vec<FieldError>),
    /// 422: a solver error, its input located under the prefix (a JSON pointer): no physical
    /// answer (`reason`), or an input the solver refuses.
    Solver(GaitError, String),
    /// 413: the body is larger than the configured limit.
    PayloadTooLarge(usize),
    /// 415: the body is not `application/json`.
    UnsupportedMediaType,
    /// 415: the body is sent with a `Content-Encoding` other than `identity` (the service
    /// decodes none); the answer says `Accept-Encoding: identity` (RFC 9110 §15.5.16).
    UnsupportedEncoding,
    /// 414: the request target (path and query) is longer than this many bytes; the
    /// connection is closed after the answer.
    UriTooLong(usize),
    /// 431: the request's header fields together are larger than this many bytes; the
    /// connection is closed after the answer.
    HeadersTooLarge(usize),
    /// 404: no such route.
    NotFound(String),
    /// 405: the route exists but not with this method.
    MethodNotAllowed,
    /// 406: the `Accept` header allows none of the formats this route answers in.
    NotAcceptable(&'static [Format]),
    /// 503: too many heavy requests in flight; retry after the given seconds.
    Overloaded(u64),
    /// 503: the handler took longer than the configured timeout.
    Timeout,
    /// 408: the client had not sent its whole body when the request's time ran out (the
    /// fault is the client's; the answer closes the connection).
    RequestTimeout,
    /// 500: a bug. The body says nothing more; the log has the details.
    Internal,
}

impl From<GaitError> for ApiError {
    /// A solver error at the body's root; a cancelled computation is the request's time limit
    /// (503; nobody else sees it: cancelled work is work whose request is gone or answered).
    fn from(e: GaitError) -> Self {
        match e {
            GaitError::Cancelled => ApiError::Timeout,
            e => ApiError::Solver(e, String::new()),
        }
    }
}

impl ApiError {
    /// The problem document of this error.
    #[must_use]
    pub fn problem(&self) -> Problem {
        match self {
            ApiError::Malformed(e) => {
                let mut p = Problem::new(400, "malformed-request", "Malformed request", &e.detail);
                p.errors.push(e.clone());
                p
            }
            ApiError::Invalid(errors) => {
                let detail = match errors.as_slice() {
                    [one] if one.pointer.is_empty() => format!("body: {}", one.detail),
                    [one] => format!("{}: {}", one.pointer, one.detail),
                    many => format!("{} invalid values", many.len()),
                };
                let mut p = Problem::new(422, "invalid-request", "Invalid request", detail);
                p.errors.clone_from(errors);
                p
            }
            ApiError::Solver(e, prefix) => Problem::from_gait(e, prefix),
            ApiError::PayloadTooLarge(limit) => Problem::new(
                413,
                "payload-too-large",
                "Payload too large",
                format!("the body exceeds the limit of {limit} bytes"),
            ),
            ApiError::UnsupportedMediaType => Problem::new(
                415,
                "unsupported-media-type",
                "Unsupported media type",
                "the body must be JSON, sent with Content-Type: application/json",
            ),
            ApiError::UnsupportedEncoding => Problem::new(
                415,
                "unsupported-content-encoding",
                "Unsupported content encoding",
                "the body must be sent as it is (Content-Encoding: identity, or none); no content coding is decoded",
            ),
            ApiError::UriTooLong(limit) => Problem::new(
                414,
                "uri-too-long",
                "URI too long",
                format!("the request target is longer than {limit} bytes"),
            ),
            ApiError::HeadersTooLarge(limit) => Problem::new(
                431,
                "headers-too-large",
                "Request header fields too large",
                format!("the header fields are larger than {limit} bytes"),
            ),
            ApiError::NotFound(path) => Problem::new(
                404,
                "not-found",
                "Not found",
                format!("no resource at {path}"),
            ),
            ApiError::MethodNotAllowed => Problem::new(
                405,
                "method-not-allowed",
                "Method not allowed",
                "this path does not accept that method",
            ),
            ApiError::NotAcceptable(offered) => {
                let types: Vec<&str> = offered
                    .iter()
                    .map(|f| f.content_type().split(';').next().unwrap_or_default())
                    .collect();
                Problem::new(
                    406,
                    "not-acceptable",
                    "Not acceptable",
                    format!("this resource is available as {}", types.join(" or ")),
                )
            }
            ApiError::Overloaded(_) => Problem::new(
                503,
                "overloaded",
                "Service overloaded",
                "too many heavy requests are in flight; retry later",
            ),
            ApiError::Timeout => Problem::new(
                503,
                "timeout",
                "Request timed out",
                "the request took longer than the server's time limit",
            ),
            ApiError::RequestTimeout => Problem::new(
                408,
                "request-timeout",
                "Request timeout",
                "the request body did not arrive within the server's time limit",
            ),
            ApiError::Internal => Problem::new(
                500,
                "internal",
                "Internal server error",
                "the server failed to answer; the failure has been logged",
            ),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        if let ApiError::Solver(e, _) = &self {
            count_failure(e);
        }
        let mut response = problem_response(&self.problem());
        let headers = response.headers_mut();
        match self {
            ApiError::Overloaded(secs) => {
                headers.insert(header::RETRY_AFTER, HeaderValue::from(secs));
            }
            ApiError::Timeout => {
                headers.insert(header::RETRY_AFTER, HeaderValue::from_static("1"));
            }
            ApiError::UnsupportedEncoding => {
                headers.insert(
                    header::ACCEPT_ENCODING,
                    HeaderValue::from_static("identity"),
                );
            }
            // RFC 9110 §15.5.9: the server closes the connection; hyper does so once it has
            // sent an answer that says `close`. A head over a limit is not read on either:
            // what follows it cannot be trusted to be the next request.
            ApiError::RequestTimeout | ApiError::UriTooLong(_) | ApiError::HeadersTooLarge(_) => {
                headers.insert(header::CONNECTION, HeaderValue::from_static("close"));
            }
            _ => {}
        }
        response
    }
}

/// Counts a solver failure in `compass_gait_solver_failures_total{reason}` (invalid input is
/// not a solver failure and is not counted). The error answers and each failed entry of a
/// batch call this; a table's failed rows, a plan's shortfall and a simulation's fall are
/// answers, not failures of the request, and are not counted.
pub fn count_failure(error: &GaitError) {
    if let Some(reason) = error.reason() {
        metrics::counter!("compass_gait_solver_failures_total", "reason" => reason.code())
            .increment(1);
    }
}

/// A problem as an answer with its status and `application/problem+json`.
#[must_use]
pub fn problem_response(problem: &Problem) -> Response {
    let status = StatusCode::from_u16(problem.status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
    let body = serde_json::to_vec(problem).unwrap_or_default();
    (
        status,
        [(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON))],
        body,
    )
        .into_response()
}

/// The error answers of the spec, by name (its `components/responses`): status and description.
pub const RESPONSES: [(&str, &str, &str); 9] = [
    (
        "BadRequest",
        "400",
        "Malformed JSON (bad syntax, trailing data): the `errors` list points at where it broke.",
    ),
    (
        "NotAcceptable",
        "406",
        "The `Accept` header asks for a media type this resource does not offer.",
    ),
    (
        "RequestTimeout",
        "408",
        "The client did not send the whole body within the request time limit; the server closes the connection (`Connection: close`).",
    ),
    (
        "PayloadTooLarge",
        "413",
        "The body is larger than the configured limit.",
    ),
    (
        "UriTooLong",
        "414",
        "The request target (path and query) is longer than 8 KiB; the server closes the connection.",
    ),
    (
        "UnsupportedMediaType",
        "415",
        "The body is not JSON (send `Content-Type: application/json`), or it is sent with a `Content-Encoding` other than `identity` (`/problems/unsupported-content-encoding`, with `Accept-Encoding: identity`): no content coding is decoded.",
    ),
    (
        "Unprocessable",
        "422",
        "Invalid input (`errors` lists each offending value by JSON pointer), or a valid request with no physical answer (`reason`, with the margins of the step tried).",
    ),
    (
        "HeaderFieldsTooLarge",
        "431",
        "The request's header fields are larger than 32 KiB together; the server closes the connection.",
    ),
    (
        "Overloaded",
        "503",
        "Too many heavy requests in flight, or the request timed out: retry after `Retry-After` s.",
    ),
];

/// Defines a set of error answers for operations to list, each a reference to one of
/// [`RESPONSES`].
macro_rules! error_set {
    ($($(#[$meta:meta])* $name:ident: [$($response:literal),*];)*) => {$(
        $(#[$meta])*
        pub struct $name;

        impl IntoResponses for $name {
            fn responses() -> BTreeMap<String, RefOr<utoipa::openapi::response::Response>> {
                [$($response),*]
                    .into_iter()
                    .filter_map(|name| RESPONSES.iter().find(|r| r.0 == name))
                    .map(|(name, status, _)| (status.to_string(), Ref::from_response_name(*name).into()))
                    .collect()
            }
        }
    )*};
}

error_set! {
    /// The errors of any request's head: a target or header fields over the limits.
    HeadErrors: ["UriTooLong", "HeaderFieldsTooLarge"];
    /// The errors of a light endpoint with a JSON body.
    BodyErrors: ["BadRequest", "NotAcceptable", "RequestTimeout", "PayloadTooLarge", "UriTooLong", "UnsupportedMediaType", "HeaderFieldsTooLarge", "Unprocessable"];
    /// The errors of a heavy endpoint with a JSON body: those of a light one, and shedding.
    HeavyBodyErrors: ["BadRequest", "NotAcceptable", "RequestTimeout", "PayloadTooLarge", "UriTooLong", "UnsupportedMediaType", "HeaderFieldsTooLarge", "Unprocessable", "Overloaded"];
}
