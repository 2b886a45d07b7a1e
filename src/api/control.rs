//! `POST /control`: one-step control, one speed or a batch.

use axum::Json;
use axum::extract::State;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::AppState;
use super::error::{ApiError, Problem};
use super::json::ApiJson;
use super::model::{self, Errors, GaitIn, LimitsIn, StepOut, UnitsIn};
use super::negotiate::JsonOnly;
use crate::gait::{self, GaitSpec, Limits, Objective, Strategy, Units};

/// Which controller to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum StrategyIn {
    /// Push-off control below the target, step-length control at or above it (§5.3.3).
    #[default]
    Switching,
    /// θ = θ₀, P solved in closed form (§5.3.1).
    PushOff,
    /// P = P₀, θ solved (§5.3.2).
    StepLength,
    /// Both inputs free, chosen by `objective` within `limits`.
    Optimal,
}

impl From<StrategyIn> for Strategy {
    fn from(s: StrategyIn) -> Self {
        match s {
            StrategyIn::Switching => Strategy::Switching,
            StrategyIn::PushOff => Strategy::PushOff,
            StrategyIn::StepLength => Strategy::StepLength,
            StrategyIn::Optimal => Strategy::Optimal,
        }
    }
}

/// What the optimal controller minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ObjectiveIn {
    /// The least change from the nominal step, ((θ − θ₀)/θ₀)² + ((P − P₀)/P₀)².
    #[default]
    NearestNominal,
    /// The least push-off work P²/2 (favours short steps: bound them with `min_half_angle`).
    LeastWork,
}

impl From<ObjectiveIn> for Objective {
    fn from(o: ObjectiveIn) -> Self {
        match o {
            ObjectiveIn::NearestNominal => Objective::NearestNominal,
            ObjectiveIn::LeastWork => Objective::LeastWork,
        }
    }
}

/// `POST /control` body: exactly one of `measured_speed` and `measured_speeds`.
#[derive(Debug, Clone, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ControlRequest {
    /// The nominal gait the controller works around (its w₀ is the default target).
    pub nominal: GaitIn,
    /// wᵢ, the mid-stance speed measured now.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.3)]
    pub measured_speed: Option<f64>,
    /// A batch of measured speeds: one answer or one problem each, in order.
    #[schema(min_items = 1, max_items = 1024)]
    pub measured_speeds: Option<Vec<f64>>,
    /// w*, the speed to reach at the next mid-stance (default: the nominal w₀); at least 1e-6.
    #[schema(minimum = 1e-6, maximum = 1e6)]
    pub target_speed: Option<f64>,
    /// The controller (default `switching`).
    #[serde(default)]
    pub strategy: StrategyIn,
    /// For `optimal`: what to minimise (default `nearest_nominal`); the other strategies have
    /// nothing to choose and take no notice of it.
    #[serde(default)]
    pub objective: ObjectiveIn,
    /// Actuator and safety limits, for every strategy.
    pub limits: Option<LimitsIn>,
    /// Units for the nominal `human_speed_mps` and the `si` objects.
    pub units: Option<UnitsIn>,
}

/// One entry of a batch: the step, or the problem.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct BatchEntry {
    /// The step, when the controller has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step: Option<StepOut>,
    /// Why not, when it has none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub problem: Option<Problem>,
}

/// The answers to a batch, in the order of `measured_speeds`.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct BatchOut {
    /// One entry per measured speed.
    pub results: Vec<BatchEntry>,
}

/// A `POST /control` answer: one step, or a batch.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
#[serde(untagged)]
pub enum ControlOut {
    /// For `measured_speed`.
    Step(Box<StepOut>),
    /// For `measured_speeds`.
    Batch(BatchOut),
}

/// The measured speed(s) of a request.
enum Measured {
    One(f64),
    Many(Vec<f64>),
}

/// A validated `POST /control` request.
struct ControlInput {
    nominal: GaitSpec,
    measured: Measured,
    target: Option<f64>,
    strategy: Strategy,
    objective: Objective,
    limits: Limits,
    units: Option<Units>,
}

impl ControlInput {
    fn new(req: ControlRequest, max_batch: usize) -> Result<Self, ApiError> {
        let mut errors = Errors::default();
        let common = model::common(
            &req.nominal,
            req.limits.as_ref(),
            req.units.as_ref(),
            &mut errors,
        );
        let target = req
            .target_speed
            .and_then(|w| model::target_speed(w, "/target_speed", &mut errors));
        let measured = match (req.measured_speed, req.measured_speeds) {
            (Some(w), None) => model::speed(w, "/measured_speed", &mut errors).map(Measured::One),
            (None, Some(ws)) if ws.is_empty() => {
                errors.push("/measured_speeds", "must hold at least one speed");
                None
            }
            (None, Some(ws)) if ws.len() > max_batch => {
                errors.push(
                    "/measured_speeds",
                    format!("holds {} speeds; at most {max_batch} are allowed", ws.len()),
                );
                None
            }
            // Bad entries of a batch become problems of their own, not a rejection.
            (None, Some(ws)) => Some(Measured::Many(ws)),
            (Some(_), Some(_)) => {
                errors.push(
                    "/measured_speeds",
                    "give measured_speed or measured_speeds, not both",
                );
                None
            }
            (None, None) => {
                errors.push(
                    "/measured_speed",
                    "required (or measured_speeds for a batch)",
                );
                None
            }
        };
        errors.finish(|| ())?;
        let common = common.ok_or(ApiError::Internal)?;
        Ok(ControlInput {
            nominal: common.nominal,
            measured: measured.ok_or(ApiError::Internal)?,
            target,
            strategy: req.strategy.into(),
            objective: req.objective.into(),
            limits: common.limits,
            units: common.units,
        })
    }
}

/// One-step (dead-beat) control: the foot placement and push-off that take the walker from
/// the measured mid-stance speed to the target at the next mid-stance.
#[utoipa::path(
    post,
    path = "/control",
    tag = "control",
    request_body(content = ControlRequest, examples(
        ("switching, after a push" = (value = json!({"nominal": {"step_length": 0.73, "speed": 0.41}, "measured_speed": 0.45}))),
        ("optimal within limits" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.8, "strategy": "optimal", "limits": {"max_push_off": 0.5, "min_ground_force": 0.02}}))),
        ("a batch" = (value = json!({"nominal": {"step_length": 0.73, "speed": 0.41}, "measured_speeds": [0.2, 0.3, 0.4, 0.9], "strategy": "push_off"}))),
    )),
    responses(
        (status = 200, description = "The step (or, for a batch, one entry per speed)", body = ControlOut),
        (status = 400, response = super::docs::BadRequest),
        (status = 406, response = super::docs::NotAcceptable),
        (status = 408, response = super::docs::RequestTimeout),
        (status = 413, response = super::docs::PayloadTooLarge),
        (status = 415, response = super::docs::UnsupportedMediaType),
        (status = 422, response = super::docs::Unprocessable),
    )
)]
pub async fn post_control(
    _accept: JsonOnly,
    State(state): State<AppState>,
    ApiJson(req): ApiJson<ControlRequest>,
) -> Result<Json<ControlOut>, ApiError> {
    let input = ControlInput::new(req, state.config.max_batch)?;
    let nominal = model::solve_nominal(&input.nominal)?;
    let target = input.target.unwrap_or(nominal.midstance_speed);
    let solve = |w: f64| {
        gait::control(
            &nominal,
            w,
            target,
            input.strategy,
            input.objective,
            &input.limits,
        )
    };
    let units = input.units.as_ref();
    match input.measured {
        Measured::One(w) => Ok(Json(ControlOut::Step(Box::new(StepOut::from_control(
            &solve(w)?,
            units,
        ))))),
        Measured::Many(ws) => {
            let results = ws
                .iter()
                .enumerate()
                .map(|(i, &w)| match solve(w) {
                    Ok(c) => BatchEntry {
                        step: Some(StepOut::from_control(&c, units)),
                        problem: None,
                    },
                    Err(e) => {
                        super::error::count_failure(&e);
                        let prefix = if e.reason().is_none() {
                            format!("/measured_speeds/{i}")
                        } else {
                            String::new()
                        };
                        let mut p = Problem::from_gait(&e, "");
                        if e.reason().is_none() {
                            // The solver names the quantity; the batch entry is the pointer.
                            p.errors
                                .iter_mut()
                                .for_each(|f| f.pointer.clone_from(&prefix));
                        }
                        BatchEntry {
                            step: None,
                            problem: Some(p),
                        }
                    }
                })
                .collect();
            Ok(Json(ControlOut::Batch(BatchOut { results })))
        }
    }
}
