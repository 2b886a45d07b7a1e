//! `POST /control/plan`.

use axum::Json;
use axum::http::header;
use axum::response::{IntoResponse, Response};

use super::accept::Format;
use super::error::{ApiError, HeavyBodyErrors};
use super::extract::{ApiJson, JsonOrSvg};
use super::input::{PlanInput, PlanKind};
use super::state::blocking_with;
use crate::gait::horizon::{plan_horizon, plan_reactive};
use crate::gait::plan::plan_on_until;
use crate::wire::{HorizonOut, PlanAnswer};
use crate::wire::{PlanOut, PlanRequest};

/// The fewest feasible steps (up to `max_steps`) that bring the walker to the target within the
/// limits; or, with `horizon`, exactly N steps of least energy over the terrain, on time.
#[utoipa::path(
    post,
    path = "/control/plan",
    tag = "control",
    description = "Without `horizon`, multi-step recovery: the fewest feasible steps, at most `max_steps` (default 10, at most 1000), each chosen by the optimal controller with `objective`, that take the walker from `measured_speed` to `target_speed` within `limits`. A plan that falls short is an answer (`reached: false`, with the closest approach and the reason).\n\nWith `horizon: N` (at most 200), an N-step plan of least energy: the speeds, half-angles and push-offs of N chained steps over `terrain` (at most N heights; level past the list) from `measured_speed` to `target_speed` (default the nominal w₀), arriving after `arrival_time` and covering `distance` when asked, that minimise `objective` (`least_work`: Σ P²/2; `energy_time`: Σ P²/2 + `time_cost` · Σ T) with every step within `limits` (`min_half_angle` = `max_half_angle` fixes the step length; with it free, give a `distance` or a `min_half_angle` above 0). The global optimum to the grid's resolution (dynamic programming over the intermediate speeds), refined by Newton to a KKT residual of at most 1e-12 (1e-9 where rounding stops it first): `optimality` gives the residual and the tolerance met, `residuals` how far each constraint is. A plan no steps can make is a 422 whose `reason` says which constraint fails (`arrival_time_unreachable`, `distance_unreachable`, `target_unreachable`, `step_too_steep`). `compare: reactive` adds the plan of a walker that keeps its nominal controls until it has taken the first step that is not level, then plans the rest.",
    request_body(content = PlanRequest, examples(
        ("recover from a hard push" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.9}))),
        ("within actuator limits" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.1, "limits": {"max_push_off": 0.3}, "max_steps": 20}))),
        ("a curb in 15 steps, on time, step length fixed" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.374_286_160_141_104_3, "horizon": 15, "terrain": [0, 0, 0, 0, 0, 0, 0, 0.075], "arrival_time": 26.651_893_320_920_83, "limits": {"min_half_angle": 0.377_716_692_572_061_7, "max_half_angle": 0.377_716_692_572_061_7}, "compare": "reactive"}))),
        ("a curb in 15 steps, both inputs free" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.374_286_160_141_104_3, "horizon": 15, "terrain": [0, 0, 0, 0, 0, 0, 0, 0.075], "arrival_time": 26.651_893_320_920_83, "distance": 11.063_972_324_993_95}))),
    )),
    responses(
        (status = 200, description = "The plan: without `horizon` the fewest steps (reached or not), with it the N-step plan; with `horizon` and `Accept: image/svg+xml`, the plan drawn (speed, push-off and step length by step, the ground beneath, the reactive plan beside it with `compare`)", content(
            (PlanAnswer = "application/json"),
            (String = "image/svg+xml")
        )),
        HeavyBodyErrors,
    )
)]
pub async fn post_plan(
    JsonOrSvg(format): JsonOrSvg,
    ApiJson(req): ApiJson<PlanRequest>,
) -> Result<Response, ApiError> {
    let i = PlanInput::try_from(req)?;
    if format == Format::Svg && matches!(i.kind, PlanKind::Fewest { .. }) {
        // Only an N-step plan is drawn.
        return Err(ApiError::NotAcceptable(&[Format::Json]));
    }
    // Up to 1000 steps of bisection on reachability, or a 200-step optimisation: milliseconds,
    // off the async runtime.
    blocking_with(move |cancel| {
        let c = &i.controller;
        let (start, target) = (i.start, i.target);
        match &i.kind {
            PlanKind::Fewest {
                max_steps,
                objective,
            } => {
                let p = plan_on_until(
                    &c.nominal, start, target, *max_steps, *objective, &c.limits, &i.terrain,
                    cancel,
                )?;
                Ok(Json(PlanOut::new(&p, start, target, c.extras)).into_response())
            }
            PlanKind::Horizon {
                spec,
                reactive,
                asked,
            } => {
                let plan = plan_horizon(spec)?;
                let reactive = if *reactive {
                    let nominal_steps = spec
                        .terrain()
                        .iter()
                        .position(|g| !g.is_level())
                        .map_or(0, |k| k + 1);
                    Some((plan_reactive(spec, &c.nominal)?, nominal_steps))
                } else {
                    None
                };
                if format == Format::Svg {
                    let svg = crate::plot::horizon_plan(&plan, reactive.as_ref().map(|r| &r.0))
                        .map_err(|e| {
                            tracing::error!(error = %e, "drawing a plan failed");
                            ApiError::Internal
                        })?;
                    return Ok(
                        ([(header::CONTENT_TYPE, Format::Svg.content_type())], svg).into_response()
                    );
                }
                let reactive = reactive.as_ref().map(|(p, n)| (p, *n));
                let out = HorizonOut::new(&plan, reactive, target, *asked, c.extras);
                Ok(Json(out).into_response())
            }
        }
    })
    .await
}
