//! `POST /control`: one speed or a batch.

use axum::Json;
use axum::extract::State;
use axum::response::{IntoResponse, Response};

use super::error::{ApiError, HeavyBodyErrors, count_failure};
use super::extract::{ApiJson, JsonOnly};
use super::input::{ControlInput, Measured};
use super::state::{AppState, HEAVY_SLOT, blocking_with};
use crate::gait::{self, Cancel};
use crate::wire::{BatchEntry, BatchOut, ControlOut, ControlRequest, Extras, Problem, StepOut};

/// One-step (dead-beat) control: the foot placement and push-off that take the walker from
/// the measured mid-stance speed to the target at the next mid-stance.
#[utoipa::path(
    post,
    path = "/control",
    tag = "control",
    description = "Given the measured mid-stance speed and a nominal gait, the step (θ, P) that makes the next mid-stance speed equal `target_speed` (default the nominal w₀), chosen by `strategy`, within `limits`. `measured_speeds` instead of `measured_speed` asks for a batch: one answer or one problem per entry, in order. A batch of more than 16 entries (`--max-light-batch`) is admitted as a heavy request: past the heavy endpoints' limits it is shed with 503 and `Retry-After`.",
    request_body(content = ControlRequest, examples(
        ("switching, after a push" = (value = json!({"nominal": {"step_length": 0.73, "speed": 0.41}, "measured_speed": 0.45}))),
        ("optimal within limits" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.8, "strategy": "optimal", "limits": {"max_push_off": 0.5, "min_ground_force": 0.02}}))),
        ("a batch" = (value = json!({"nominal": {"step_length": 0.73, "speed": 0.41}, "measured_speeds": [0.2, 0.3, 0.4, 0.9], "strategy": "push_off"}))),
    )),
    responses((status = 200, description = "The step (or, for a batch, one entry per speed)", body = ControlOut), HeavyBodyErrors)
)]
pub async fn post_control(
    _: JsonOnly,
    State(state): State<AppState>,
    ApiJson(req): ApiJson<ControlRequest>,
) -> Result<Response, ApiError> {
    let input = ControlInput::try_from((req, &state.config))?;
    match &input.measured {
        // A long batch costs as much as a heavy request (13 µs an entry for `optimal`): it is
        // admitted as one, by a slot of the heavy group, and computed off the async runtime,
        // so that a flood of batches cannot slow the light routes down.
        Measured::Many(ws) if ws.len() > state.config.max_light_batch => {
            let slot = state.heavy.admit()?;
            // Encoded there too: 1024 entries are half a megabyte of JSON.
            let work = blocking_with(move |c| Ok(Json(answer(&input, c)?).into_response()));
            let response = HEAVY_SLOT.scope(slot.clone(), work).await?;
            Ok(slot.hold(response))
        }
        _ => Ok(Json(answer(&input, &Cancel::never())?).into_response()),
    }
}

/// The answer to a validated request: one step, or one entry per measured speed (the token
/// looked at before each).
fn answer(input: &ControlInput, cancel: &Cancel) -> Result<ControlOut, ApiError> {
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
    Ok(match &input.measured {
        Measured::One(w) => ControlOut::Step(Box::new(StepOut::new(&solve(*w)?, extras))),
        Measured::Many(ws) => ControlOut::Batch(BatchOut {
            results: ws
                .iter()
                .enumerate()
                .map(|(i, &w)| {
                    cancel.check()?;
                    Ok(batch_entry(solve(w), i, extras))
                })
                .collect::<Result<_, gait::GaitError>>()?,
        }),
    })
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
