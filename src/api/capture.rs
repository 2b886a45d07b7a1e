//! `POST /capture`.

use axum::Json;

use super::error::{ApiError, BodyErrors};
use super::extract::{ApiJson, JsonOnly};
use super::input::CaptureInput;
use crate::gait;
use crate::wire::{CaptureOut, CaptureRequest};

/// The one-step capture point (Fig 6): where to step, without push-off, to stop upright.
#[utoipa::path(
    post,
    path = "/capture",
    tag = "control",
    description = "The step of zero push-off that brings the walker from mid-stance speed `speed` to rest upright over its new foot (§5.5). Above about 0.79 no such step exists (422, `takeoff_before_heel_strike`).",
    request_body(content = CaptureRequest, examples(
        ("a push" = (value = json!({"speed": 0.5}))),
        ("in metres" = (value = json!({"speed": 0.5, "units": {"leg_length_m": 0.9}}))),
    )),
    responses((status = 200, description = "The capture step", body = CaptureOut), BodyErrors)
)]
pub async fn post_capture(
    _: JsonOnly,
    ApiJson(req): ApiJson<CaptureRequest>,
) -> Result<Json<CaptureOut>, ApiError> {
    let input = CaptureInput::try_from(req)?;
    let c = gait::capture_on(input.speed, &input.ground, &input.limits)?;
    Ok(Json(CaptureOut::new(&c, input.extras)))
}
