//! The one error type of the HTTP layer and its RFC 9457 problem-details body.

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use utoipa::ToSchema;

use super::model::GroundForceOut;
use crate::gait::{GaitError, Reason};

/// The media type of every error body.
pub const PROBLEM_JSON: &str = "application/problem+json";

/// One invalid part of a request: where (a JSON pointer into the body, or a query parameter
/// as `/name`) and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, ToSchema)]
pub struct FieldError {
    /// JSON pointer (RFC 6901) to the offending value; `""` for the whole body.
    pub pointer: String,
    /// What is wrong and what is expected.
    pub detail: String,
}

impl FieldError {
    /// A field error at `pointer`.
    pub fn new(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        FieldError {
            pointer: pointer.into(),
            detail: detail.into(),
        }
    }
}

/// Why a well-formed request has no physical answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ReasonCode {
    /// The step needs a negative push-off (a pull on the trailing leg).
    NegativePushOff,
    /// The walker falls back before the next mid-stance.
    FallsBack,
    /// The ground force vanishes before heel-strike (Eqn 3) or at mid-stance.
    TakeoffBeforeHeelStrike,
    /// The ground force vanishes just after heel-strike (Eqn 7).
    TakeoffAfterHeelStrike,
    /// The walker comes to rest.
    AtRest,
    /// An answer exists, but not within the limits.
    OutsideLimits,
    /// Nothing has the requested values.
    NoSolution,
    /// The step is too steep for its half-angle (|δ| ≥ θ).
    StepTooSteep,
}

impl ReasonCode {
    /// The name as in JSON (CSV cells use it too).
    #[must_use]
    pub fn code(self) -> &'static str {
        match self {
            ReasonCode::NegativePushOff => "negative_push_off",
            ReasonCode::FallsBack => "falls_back",
            ReasonCode::TakeoffBeforeHeelStrike => "takeoff_before_heel_strike",
            ReasonCode::TakeoffAfterHeelStrike => "takeoff_after_heel_strike",
            ReasonCode::AtRest => "at_rest",
            ReasonCode::OutsideLimits => "outside_limits",
            ReasonCode::NoSolution => "no_solution",
            ReasonCode::StepTooSteep => "step_too_steep",
        }
    }
}

impl From<Reason> for ReasonCode {
    fn from(r: Reason) -> Self {
        match r {
            Reason::NegativePushOff => ReasonCode::NegativePushOff,
            Reason::FallsBack => ReasonCode::FallsBack,
            Reason::TakeoffBeforeHeelStrike => ReasonCode::TakeoffBeforeHeelStrike,
            Reason::TakeoffAfterHeelStrike => ReasonCode::TakeoffAfterHeelStrike,
            Reason::AtRest => ReasonCode::AtRest,
            Reason::OutsideLimits => ReasonCode::OutsideLimits,
            Reason::StepTooSteep => ReasonCode::StepTooSteep,
            _ => ReasonCode::NoSolution,
        }
    }
}

/// The ground-force margin names, as in a `ground_force` object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum MarginName {
    /// `1 − wᵢ²`.
    Midstance,
    /// `cos θ − v⁻²`.
    BeforeHeelStrike,
    /// `cos θ − v⁺²`.
    AfterHeelStrike,
}

impl From<crate::gait::Margin> for MarginName {
    fn from(m: crate::gait::Margin) -> Self {
        match m {
            crate::gait::Margin::Midstance => MarginName::Midstance,
            crate::gait::Margin::BeforeHeelStrike => MarginName::BeforeHeelStrike,
            crate::gait::Margin::AfterHeelStrike => MarginName::AfterHeelStrike,
        }
    }
}

/// The controls of the step that was tried and failed.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct AttemptOut {
    /// θ tried.
    pub half_angle: f64,
    /// P tried.
    pub push_off: f64,
}

/// An RFC 9457 problem-details body.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct Problem {
    /// A URI reference naming the kind of problem; `/problems/{name}` documents it.
    #[serde(rename = "type")]
    pub type_: String,
    /// A short summary of the kind of problem.
    pub title: String,
    /// The HTTP status code.
    pub status: u16,
    /// What went wrong in this request.
    pub detail: String,
    /// Invalid input: each offending value (400 and 422 for invalid requests).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub errors: Vec<FieldError>,
    /// A physical failure: why no answer exists.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<ReasonCode>,
    /// A physical failure: the margins of the step tried, when one was.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ground_force: Option<GroundForceOut>,
    /// A physical failure: the margins that were too small; empty when the failure is not
    /// about a margin (no step could be tried: an unreachable speed, a walker at rest).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failed_margins: Option<Vec<MarginName>>,
    /// A physical failure: the controls of the step tried, when one was.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub attempt: Option<AttemptOut>,
}

impl Problem {
    fn plain(status: StatusCode, slug: &str, title: &str, detail: impl Into<String>) -> Self {
        Problem {
            type_: format!("/problems/{slug}"),
            title: title.to_owned(),
            status: status.as_u16(),
            detail: detail.into(),
            errors: Vec::new(),
            reason: None,
            ground_force: None,
            failed_margins: None,
            attempt: None,
        }
    }

    /// The problem for a solver error: 422 with the reason and the failed margins, or 422
    /// with a field error for invalid input found by the solver (`prefix` locates it).
    #[must_use]
    pub fn from_gait(error: &GaitError, prefix: &str) -> Self {
        match error {
            GaitError::InvalidInput { quantity, detail } => {
                let mut p = Problem::plain(
                    StatusCode::UNPROCESSABLE_ENTITY,
                    "invalid-request",
                    "Invalid request",
                    format!("{quantity} {detail}"),
                );
                p.errors
                    .push(FieldError::new(format!("{prefix}/{quantity}"), *detail));
                p
            }
            other => {
                let reason = other.reason().unwrap_or(Reason::NoSolution);
                let failure = other.failure();
                let detail = failure.map_or_else(|| other.to_string(), |f| f.detail.clone());
                let detail = if prefix.is_empty() {
                    detail
                } else {
                    format!("{prefix}: {detail}")
                };
                let slug = reason.code().replace('_', "-");
                let mut p = Problem::plain(
                    StatusCode::UNPROCESSABLE_ENTITY,
                    &slug,
                    reason.title(),
                    detail,
                );
                p.reason = Some(reason.into());
                p.failed_margins = Some(Vec::new());
                if let Some(a) = failure.and_then(|f| f.attempt.as_ref()) {
                    p.ground_force = Some(GroundForceOut::from(&a.ground_force));
                    p.failed_margins = Some(a.failed_margins.iter().map(|&m| m.into()).collect());
                    p.attempt = Some(AttemptOut {
                        half_angle: a.half_angle,
                        push_off: a.push_off,
                    });
                }
                p
            }
        }
    }
}

/// Everything a handler can fail with. Each variant documents its status.
#[derive(Debug)]
pub enum ApiError {
    /// 400: the body is not well-formed JSON.
    Malformed(FieldError),
    /// 422: the body or query is well-formed but invalid (wrong type, unknown key, out of range).
    Invalid(Vec<FieldError>),
    /// 422: the request is valid but has no physical answer.
    Physical(GaitError),
    /// 422: a solver error about an input under `prefix` (a JSON pointer).
    Solver(GaitError, String),
    /// 413: the body is larger than the configured limit.
    PayloadTooLarge(usize),
    /// 415: the body is not `application/json`.
    UnsupportedMediaType,
    /// 404: no such route.
    NotFound(String),
    /// 405: the route exists but not with this method.
    MethodNotAllowed,
    /// 406: the `Accept` header asks for a type this route cannot produce.
    NotAcceptable(&'static str),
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
    fn from(e: GaitError) -> Self {
        match e {
            e @ GaitError::InvalidInput { .. } => ApiError::Solver(e, String::new()),
            e => ApiError::Physical(e),
        }
    }
}

impl ApiError {
    /// The problem body and status of this error.
    #[must_use]
    pub fn problem(&self) -> Problem {
        use StatusCode as S;
        match self {
            ApiError::Malformed(e) => {
                let mut p = Problem::plain(
                    S::BAD_REQUEST,
                    "malformed-request",
                    "Malformed request",
                    e.detail.clone(),
                );
                p.errors.push(e.clone());
                p
            }
            ApiError::Invalid(errors) => {
                let detail = match errors.as_slice() {
                    [one] => format!(
                        "{}: {}",
                        if one.pointer.is_empty() {
                            "body"
                        } else {
                            &one.pointer
                        },
                        one.detail
                    ),
                    many => format!("{} invalid values", many.len()),
                };
                let mut p = Problem::plain(
                    S::UNPROCESSABLE_ENTITY,
                    "invalid-request",
                    "Invalid request",
                    detail,
                );
                p.errors.clone_from(errors);
                p
            }
            ApiError::Physical(e) => Problem::from_gait(e, ""),
            ApiError::Solver(e, prefix) => Problem::from_gait(e, prefix),
            ApiError::PayloadTooLarge(limit) => Problem::plain(
                S::PAYLOAD_TOO_LARGE,
                "payload-too-large",
                "Payload too large",
                format!("the body exceeds the limit of {limit} bytes"),
            ),
            ApiError::UnsupportedMediaType => Problem::plain(
                S::UNSUPPORTED_MEDIA_TYPE,
                "unsupported-media-type",
                "Unsupported media type",
                "the body must be JSON, sent with Content-Type: application/json",
            ),
            ApiError::NotFound(path) => Problem::plain(
                S::NOT_FOUND,
                "not-found",
                "Not found",
                format!("no resource at {path}"),
            ),
            ApiError::MethodNotAllowed => Problem::plain(
                S::METHOD_NOT_ALLOWED,
                "method-not-allowed",
                "Method not allowed",
                "this path does not accept that method",
            ),
            ApiError::NotAcceptable(offered) => Problem::plain(
                S::NOT_ACCEPTABLE,
                "not-acceptable",
                "Not acceptable",
                format!("this resource is available as {offered}"),
            ),
            ApiError::Overloaded(_) => Problem::plain(
                S::SERVICE_UNAVAILABLE,
                "overloaded",
                "Service overloaded",
                "too many heavy requests are in flight; retry later",
            ),
            ApiError::Timeout => Problem::plain(
                S::SERVICE_UNAVAILABLE,
                "timeout",
                "Request timed out",
                "the request took longer than the server's time limit",
            ),
            ApiError::RequestTimeout => Problem::plain(
                S::REQUEST_TIMEOUT,
                "request-timeout",
                "Request timeout",
                "the request body did not arrive within the server's time limit",
            ),
            ApiError::Internal => Problem::plain(
                S::INTERNAL_SERVER_ERROR,
                "internal",
                "Internal server error",
                "the server failed to answer; the failure has been logged",
            ),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        if let ApiError::Physical(e) | ApiError::Solver(e, _) = &self {
            count_failure(e);
        }
        let problem = self.problem();
        let mut response = problem_response(&problem);
        if let ApiError::Overloaded(secs) = self {
            response
                .headers_mut()
                .insert(header::RETRY_AFTER, HeaderValue::from(secs));
        }
        if matches!(self, ApiError::Timeout) {
            response
                .headers_mut()
                .insert(header::RETRY_AFTER, HeaderValue::from_static("1"));
        }
        if matches!(self, ApiError::RequestTimeout) {
            // RFC 9110 §15.5.9: the server closes the connection; hyper does so once it has
            // sent an answer that says `close`.
            response
                .headers_mut()
                .insert(header::CONNECTION, HeaderValue::from_static("close"));
        }
        response
    }
}

/// Counts a solver failure in `compass_gait_solver_failures_total{reason}` (invalid input is
/// not a solver failure and is not counted). The error responses and each failed entry of a
/// batch call this; a table's failed rows, a plan's shortfall and a simulation's fall are
/// answers, not failures of the request, and are not counted.
pub fn count_failure(error: &GaitError) {
    if let Some(reason) = error.reason() {
        metrics::counter!("compass_gait_solver_failures_total", "reason" => reason.code())
            .increment(1);
    }
}

/// A problem as a response with its status and `application/problem+json`.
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
