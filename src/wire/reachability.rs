//! `POST /reachability`: whether one step takes one mid-stance speed to another (Fig 5).

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{Extras, LimitsIn, StepOut, UnitsIn};
use super::si::{Dimension, Dimensional, Si, Sink};
use crate::gait::{GaitError, HalfAngleInterval, Reachability, Reason, Strategy};

/// `POST /reachability` body.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ReachabilityRequest {
    /// wᵢ, the mid-stance speed now.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.3)]
    pub from_speed: f64,
    /// wᵢ₊₁, the mid-stance speed wanted at the next step (at least 1e-6).
    #[schema(minimum = 1e-6, maximum = 1e6, example = 0.5)]
    pub to_speed: f64,
    /// How much higher the landing foot is than the stance foot, per ℓ (default 0: level).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = -2.0, exclusive_maximum = 2.0, example = 0.05)]
    pub step_height: Option<f64>,
    /// The step height in m (with `units`), instead of `step_height`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_height_m: Option<f64>,
    /// Actuator and safety limits.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsIn>,
    /// Units for the `si` objects of the answer, its intervals and its recommended step.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub units: Option<UnitsIn>,
}

/// An interval of half-angles that reach the target, with the push-off range over it.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct IntervalOut {
    /// Smallest θ, rad (at least 1e-12, the shortest step the model allows).
    pub min_half_angle: f64,
    /// Largest θ, rad.
    pub max_half_angle: f64,
    /// Least push-off over the interval.
    pub min_push_off: f64,
    /// Largest push-off over the interval (at most 1e6, the model's range: P grows without
    /// bound as θ → 0 when speeding up).
    pub max_push_off: f64,
    /// The push-off range in N·s, when `units` were given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<IntervalOut>)]
    pub si: Option<Si>,
}

impl Dimensional for IntervalOut {
    fn quantities(&self, si: &mut impl Sink) {
        si.number("min_push_off_ns", Dimension::Impulse, self.min_push_off);
        si.number("max_push_off_ns", Dimension::Impulse, self.max_push_off);
    }
}

/// Whether one step takes the walker from one mid-stance speed to another.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct ReachabilityOut {
    /// wᵢ.
    pub from_speed: f64,
    /// wᵢ₊₁.
    pub to_speed: f64,
    /// Whether some step (θ, P) within the limits works.
    pub reachable: bool,
    /// The half-angles that work (at most two intervals), each with its push-off range.
    pub half_angle_intervals: Vec<IntervalOut>,
    /// The recommended step: the least push-off work; null when unreachable.
    pub choice: Option<StepOut>,
    /// Why not, when unreachable.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<Reason>,
    /// Why not, in words, when unreachable.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
    /// SI values, when `units` were given (the intervals and the choice carry their own).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<ReachabilityOut>)]
    pub si: Option<Si>,
}

impl ReachabilityOut {
    /// The answer for `r`, the reachability of `to` from `from`.
    #[must_use]
    pub fn new(from: f64, to: f64, r: &Reachability, extras: Extras) -> Self {
        let interval = |i: &HalfAngleInterval| {
            let mut out = IntervalOut {
                min_half_angle: i.min_half_angle,
                max_half_angle: i.max_half_angle,
                min_push_off: i.min_push_off,
                max_push_off: i.max_push_off,
                si: None,
            };
            out.si = extras.si(&out);
            out
        };
        let choice = |s| {
            let mut out = StepOut::of(s, to, Strategy::Optimal, extras);
            out.si = extras.si(&out);
            out
        };
        let mut out = ReachabilityOut {
            from_speed: from,
            to_speed: to,
            reachable: r.reachable(),
            half_angle_intervals: r.intervals.iter().map(interval).collect(),
            choice: r.choice.as_ref().map(choice),
            reason: r.unreachable.as_ref().and_then(GaitError::reason),
            detail: r.unreachable.as_ref().map(ToString::to_string),
            si: None,
        };
        out.si = extras.si(&out);
        out
    }
}

impl Dimensional for ReachabilityOut {
    fn quantities(&self, si: &mut impl Sink) {
        si.number("from_speed_mps", Dimension::Speed, self.from_speed);
        si.number("to_speed_mps", Dimension::Speed, self.to_speed);
    }
}
