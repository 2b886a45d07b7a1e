//! `POST /control`: one-step control, one speed or a batch.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{GaitIn, LimitsIn, Problem, StepOut, UnitsIn, is_default};
use crate::gait::{Objective, Strategy};

/// `POST /control` body: exactly one of `measured_speed` and `measured_speeds`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ControlRequest {
    /// The nominal gait the controller works around (its w₀ is the default target).
    pub nominal: GaitIn,
    /// wᵢ, the mid-stance speed measured now.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.3)]
    pub measured_speed: Option<f64>,
    /// A batch of measured speeds: one answer or one problem each, in order (at most 1024 by
    /// default: `--max-batch`).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(min_items = 1, max_items = 1024)]
    pub measured_speeds: Option<Vec<f64>>,
    /// How much higher the landing foot is than the stance foot for the step asked about, per
    /// ℓ (default 0: level; negative a step down): a curb ahead.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = -2.0, exclusive_maximum = 2.0, example = 0.075)]
    pub step_height: Option<f64>,
    /// The step height in m (with `units`), instead of `step_height`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_height_m: Option<f64>,
    /// w*, the speed to reach at the next mid-stance (default: the nominal w₀); at least 1e-6.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1e-6, maximum = 1e6)]
    pub target_speed: Option<f64>,
    /// The controller (default `switching`).
    #[serde(default, skip_serializing_if = "is_default")]
    pub strategy: Strategy,
    /// For `optimal`: what to minimise (default `nearest_nominal`); the other strategies have
    /// nothing to choose and take no notice of it.
    #[serde(default, skip_serializing_if = "is_default")]
    pub objective: Objective,
    /// Actuator and safety limits, for every strategy.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsIn>,
    /// Units for the nominal `human_speed_mps` and the `si` objects.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub units: Option<UnitsIn>,
}

/// One entry of a batch: the step, or the problem.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct BatchEntry {
    /// The step, when the controller has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<StepOut>,
    /// Why not, when it has none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub problem: Option<Problem>,
}

/// The answers to a batch, in the order of `measured_speeds`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct BatchOut {
    /// One entry per measured speed.
    pub results: Vec<BatchEntry>,
}

/// A `POST /control` answer: one step, or a batch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(untagged)]
pub enum ControlOut {
    /// For `measured_speed`.
    Step(Box<StepOut>),
    /// For `measured_speeds`.
    Batch(BatchOut),
}
