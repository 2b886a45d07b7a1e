//! `POST /reachability`.

use axum::Json;

use super::error::{ApiError, BodyErrors};
use super::extract::{ApiJson, JsonOnly};
use super::input::ReachInput;
use crate::gait;
use crate::wire::{ReachabilityOut, ReachabilityRequest};

/// Whether one step takes wᵢ to wᵢ₊₁ (the one-step basin of Fig 5), which half-angles do it,
/// and a recommended step.
#[utoipa::path(
    post,
    path = "/reachability",
    tag = "control",
    description = "The half-angle intervals over which some push-off within the limits takes `from_speed` to `to_speed` in one step with every margin held (at most two, each with its push-off range), and the step of least push-off work among them. An unreachable pair is an answer, not an error: no intervals, and `reason` says why.",
    request_body(content = ReachabilityRequest, examples(
        ("speed up" = (value = json!({"from_speed": 0.3, "to_speed": 0.5}))),
        ("slow down within limits" = (value = json!({"from_speed": 0.7, "to_speed": 0.3, "limits": {"max_half_angle": 0.6}}))),
    )),
    responses((status = 200, description = "Reachable or not, and how", body = ReachabilityOut), BodyErrors)
)]
pub async fn post_reachability(
    _: JsonOnly,
    ApiJson(req): ApiJson<ReachabilityRequest>,
) -> Result<Json<ReachabilityOut>, ApiError> {
    let input = ReachInput::try_from(req)?;
    let (from, to) = (input.from, input.to);
    let r = gait::reachability_on(from, to, &input.ground, &input.limits)?;
    Ok(Json(ReachabilityOut::new(from, to, &r, input.extras)))
}
