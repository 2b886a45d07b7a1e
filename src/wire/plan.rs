//! `POST /control/plan`: the fewest feasible steps to a target speed (multi-step recovery).

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{Extras, GaitIn, LimitsIn, StepOut, TotalsOut, UnitsIn, is_default};
use super::si::{Dimension, Dimensional, Si, Sink};
use crate::gait::plan::Plan;
use crate::gait::simulate::Totals;
use crate::gait::{GaitError, Objective, Reason};

/// `POST /control/plan` body.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PlanRequest {
    /// The nominal gait (its w₀ is the default target).
    pub nominal: GaitIn,
    /// wᵢ, the mid-stance speed now.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.9)]
    pub measured_speed: f64,
    /// The speed to reach (default: the nominal w₀); at least 1e-6.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1e-6, maximum = 1e6)]
    pub target_speed: Option<f64>,
    /// The step heights of the coming steps, per ℓ (step k lands `terrain[k]` above its stance
    /// foot; level past the list).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(max_items = 1000)]
    pub terrain: Option<Vec<f64>>,
    /// The step heights in m (with `units`), instead of `terrain`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(max_items = 1000)]
    pub terrain_m: Option<Vec<f64>>,
    /// The most steps the plan may take (default 10).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1, maximum = 1000, example = 10)]
    pub max_steps: Option<u32>,
    /// How each step is chosen among those that land where the plan needs (default
    /// `nearest_nominal`).
    #[serde(default, skip_serializing_if = "is_default")]
    pub objective: Objective,
    /// Limits on every step.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsIn>,
    /// Units for the nominal `human_speed_mps` and the `si` objects.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub units: Option<UnitsIn>,
}

/// A multi-step recovery plan.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct PlanOut {
    /// Whether the last step lands on the target.
    pub reached: bool,
    /// The target speed.
    pub target_speed: f64,
    /// The speed after the last step: the target when reached, else the closest approach.
    pub final_speed: f64,
    /// The steps, in order (the fewest that reach the target; each feasible).
    pub steps: Vec<StepOut>,
    /// Sums over the steps.
    pub totals: TotalsOut,
    /// Why the target is not reached, when it is not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<Reason>,
    /// Why, in words.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
    /// SI values, when `units` were given (the steps and totals carry their own).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<PlanOut>)]
    pub si: Option<Si>,
}

impl PlanOut {
    /// The answer for plan `p` from `start` to `target`.
    #[must_use]
    pub fn new(p: &Plan, start: f64, target: f64, extras: Extras) -> Self {
        let mut out = PlanOut {
            reached: p.reached,
            target_speed: target,
            final_speed: p.final_speed(start),
            steps: p.steps.iter().map(|s| StepOut::new(s, extras)).collect(),
            totals: TotalsOut::new(&Totals::of(p.steps.iter()), extras),
            reason: p.shortfall.as_ref().and_then(GaitError::reason),
            detail: p.shortfall.as_ref().map(ToString::to_string),
            si: None,
        };
        out.si = extras.si(&out);
        out
    }
}

impl Dimensional for PlanOut {
    fn quantities(&self, si: &mut impl Sink) {
        si.number("target_speed_mps", Dimension::Speed, self.target_speed);
        si.number("final_speed_mps", Dimension::Speed, self.final_speed);
    }
}
