//! `POST /simulate`.

use axum::Json;
use axum::extract::State;
use axum::response::{IntoResponse, Response};

use super::error::{ApiError, HeavyBodyErrors};
use super::extract::{ApiJson, JsonOnly};
use super::input::SimulateInput;
use super::state::AppState;
use super::state::blocking_with;
use crate::gait::GaitError;
use crate::gait::simulate::{simulate_until, trajectory_until};
use crate::wire::{SimulateOut, SimulateRequest};

/// Walks `step_count` steps from `initial_speed` under a controller, with pushes at mid-stance
/// and target changes; records every step, where it fell and why, and on request the hip path.
#[utoipa::path(
    post,
    path = "/simulate",
    tag = "control",
    description = "A walk of `step_count` steps (at most 10000 by default) under `strategy`: at most one push (`disturbances`) and one target change (`target_changes`) a step, each at a step the walk takes. With `recovery: plan` a walker whose controller has no one-step answer re-plans (the fewest steps) and takes the plan's first step. With `strategy: plan` and a `horizon` the walker uses no one-step controller: at every step it plans the least-energy `horizon` steps over the terrain ahead from the speed it measures (pushes included), as `/control/plan` does, and takes the first (receding horizon); `arrival_time` and `distance` are then the walk's, and each plan gets what is left. Without pushes such a walk is its first plan, step by step. `trajectory` asks for the hip's path, sampled every `dt`.",
    request_body(content = SimulateRequest, examples(
        ("a push, recovered in one step" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37428616014110433, "step_count": 6, "disturbances": [{"step": 2, "delta_speed": 0.15}]}))),
        ("a gait switch" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37428616014110433, "step_count": 4, "strategy": "optimal", "target_changes": [{"step": 2, "target_speed": 0.5}]}))),
        ("receding horizon over a curb, on time, pushed back at step 3" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37428616014110433, "step_count": 15, "strategy": "plan", "horizon": 15, "arrival_time": 26.651893320920827, "terrain": [0, 0, 0, 0, 0, 0, 0, 0.075], "limits": {"min_half_angle": 0.3777166925720617, "max_half_angle": 0.3777166925720617}, "disturbances": [{"step": 3, "delta_speed": -0.05}]}))),
        ("a hard push, recovered by a plan, with the hip path" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37428616014110433, "step_count": 6, "strategy": "optimal", "recovery": "plan", "disturbances": [{"step": 1, "delta_speed": 0.55}], "trajectory": {"dt": 0.1}}))),
    )),
    responses((status = 200, description = "The walk", body = SimulateOut), HeavyBodyErrors)
)]
pub async fn post_simulate(
    _: JsonOnly,
    State(state): State<AppState>,
    ApiJson(req): ApiJson<SimulateRequest>,
) -> Result<Response, ApiError> {
    let i = SimulateInput::try_from((req, &state.config))?;
    // Checked for cancellation at every step (and every step of a recovery plan): abandoned,
    // it stops within a millisecond and gives its slot back.
    blocking_with(move |cancel| {
        let walk = simulate_until(&i.simulation, cancel)?;
        let path = match i.dt {
            Some(dt) => Some((
                trajectory_until(&walk.steps, dt, i.max_samples, cancel).map_err(|e| match e {
                    GaitError::Cancelled => ApiError::Timeout,
                    e => ApiError::Solver(e, "/trajectory".to_owned()),
                })?,
                dt,
            )),
            None => None,
        };
        // Encoded off the runtime too: 10,000 steps are megabytes of JSON.
        Ok(Json(SimulateOut::new(&walk, path, i.extras)).into_response())
    })
    .await
}
