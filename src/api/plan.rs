//! `POST /control/plan`.

use axum::Json;
use axum::response::{IntoResponse, Response};

use super::error::{ApiError, HeavyBodyErrors};
use super::extract::{ApiJson, JsonOnly};
use super::input::PlanInput;
use super::state::blocking_with;
use crate::gait::plan::plan_on_until;
use crate::wire::{PlanOut, PlanRequest};

/// The fewest feasible steps (up to `max_steps`) that bring the walker to the target within the
/// limits: one when one suffices, a short recovery from beyond one-step reach.
#[utoipa::path(
    post,
    path = "/control/plan",
    tag = "control",
    description = "Multi-step recovery: the fewest feasible steps, at most `max_steps` (default 10, at most 1000), each chosen by the optimal controller with `objective`, that take the walker from `measured_speed` to `target_speed` within `limits`. A plan that falls short is an answer (`reached: false`, with the closest approach and the reason).",
    request_body(content = PlanRequest, examples(
        ("recover from a hard push" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.9}))),
        ("within actuator limits" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.1, "limits": {"max_push_off": 0.3}, "max_steps": 20}))),
    )),
    responses((status = 200, description = "The plan (reached or not)", body = PlanOut), HeavyBodyErrors)
)]
pub async fn post_plan(
    _: JsonOnly,
    ApiJson(req): ApiJson<PlanRequest>,
) -> Result<Response, ApiError> {
    let i = PlanInput::try_from(req)?;
    // Up to 1000 steps of bisection on reachability: milliseconds, off the async runtime.
    blocking_with(move |cancel| {
        let c = &i.controller;
        let (start, target, steps, objective) = (i.start, i.target, i.max_steps, i.objective);
        let p = plan_on_until(
            &c.nominal, start, target, steps, objective, &c.limits, &i.terrain, cancel,
        )?;
        Ok(Json(PlanOut::new(&p, start, target, c.extras)).into_response())
    })
    .await
}
