//! `POST /control`: one speed or a batch.

use axum::Json;
use axum::extract::State;

use super::error::{ApiError, BodyErrors, count_failure};
use super::extract::{ApiJson, JsonOnly};
use super::input::{ControlInput, Measured};
use super::state::AppState;
use crate::gait;
use crate::wire::{BatchEntry, BatchOut, ControlOut, ControlRequest, Extras, Problem, StepOut};

/// One-step (dead-beat) control: the foot placement and push-off that take the walker from
/// the measured mid-stance speed to the target at the next mid-stance.
#[utoipa::path(
    post,
    path = "/control",
    tag = "control",
    description = "Given the measured mid-stance speed and a nominal gait, the step (θ, P) that makes the next mid-stance speed equal `target_speed` (default the nominal w₀), chosen by `strategy`, within `limits`. `measured_speeds` instead of `measured_speed` asks for a batch: one answer or one problem per entry, in order.",
    request_body(content = ControlRequest, examples(
        ("switching, after a push" = (value = json!({"nominal": {"step_length": 0.73, "speed": 0.41}, "measured_speed": 0.45}))),
        ("optimal within limits" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.8, "strategy": "optimal", "limits": {"max_push_off": 0.5, "min_ground_force": 0.02}}))),
        ("a batch" = (value = json!({"nominal": {"step_length": 0.73, "speed": 0.41}, "measured_speeds": [0.2, 0.3, 0.4, 0.9], "strategy": "push_off"}))),
    )),
    responses((status = 200, description = "The step (or, for a batch, one entry per speed)", body = ControlOut), BodyErrors)
)]
pub async fn post_control(
    _: JsonOnly,
    State(state): State<AppState>,
    ApiJson(req): ApiJson<ControlRequest>,
) -> Result<Json<ControlOut>, ApiError> {
    let input = ControlInput::try_from((req, &state.config))?;
    let c = &input.controller;
    let extras = c.extras;
    let solve = |w: f64| {
        let (ground, strategy, objective) = (&input.ground, input.strategy, input.objective);
        gait::control_on(
            &c.nominal,
            w,
            input.target,
            ground,
            strategy,
            objective,
            &c.limits,
        )
    };
    Ok(Json(match &input.measured {
        Measured::One(w) => ControlOut::Step(Box::new(StepOut::new(&solve(*w)?, extras))),
        Measured::Many(ws) => ControlOut::Batch(BatchOut {
            results: ws
                .iter()
                .enumerate()
                .map(|(i, &w)| batch_entry(solve(w), i, extras))
                .collect(),
        }),
    }))
}

/// A batch entry: the step, or the problem (counted as a failure), an invalid speed located at
/// its entry.
fn batch_entry(
    answer: Result<gait::Control, gait::GaitError>,
    index: usize,
    extras: Extras,
) -> BatchEntry {
    match answer {
        Ok(c) => BatchEntry {
            step: Some(StepOut::new(&c, extras)),
            problem: None,
        },
        Err(e) => {
            count_failure(&e);
            let mut p = Problem::from_gait(&e, "");
            if e.reason().is_none() {
                // The solver names the quantity; the batch entry is the pointer.
                let pointer = format!("/measured_speeds/{index}");
                p.errors
                    .iter_mut()
                    .for_each(|f| f.pointer.clone_from(&pointer));
            }
            BatchEntry {
                step: None,
                problem: Some(p),
            }
        }
    }
}
