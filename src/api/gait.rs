//! `POST /gait`.

use axum::Json;

use super::error::{ApiError, BodyErrors};
use super::extract::{ApiJson, JsonOnly};
use super::input::GaitInput;
use crate::wire::{GaitOut, GaitRequest};

/// The steady gait fixed by two quantities.
#[utoipa::path(
    post,
    path = "/gait",
    tag = "gaits",
    description = "A gait is named by exactly two independent quantities: at most one of `half_angle`, `interleg_angle`, `step_length`, and one or two of `midstance_speed`, `push_off`, `speed`, `step_time`; or `human_speed_mps` alone (the §5.1 gait, D₀ = 1.25 V₀^0.6, with `units`). The answer has every quantity of the gait, its energy and its ground-force margins; 422 with the failed margins when no feasible gait has the two values.",
    request_body(content = GaitRequest, examples(
        ("step length and speed" = (value = json!({"step_length": 0.73, "speed": 0.41}))),
        ("human walking, §5.1" = (value = json!({"human_speed_mps": 1.3, "units": {"gravity_mps2": 10}}))),
        ("half-angle and mid-stance speed" = (value = json!({"half_angle": 0.3754, "midstance_speed": 0.3702}))),
    )),
    responses((status = 200, description = "The gait", body = GaitOut), BodyErrors)
)]
pub async fn post_gait(
    _: JsonOnly,
    ApiJson(req): ApiJson<GaitRequest>,
) -> Result<Json<GaitOut>, ApiError> {
    let input = GaitInput::try_from(req)?;
    let gait = input.spec.solve()?;
    Ok(Json(GaitOut::new(&gait, input.extras)))
}
