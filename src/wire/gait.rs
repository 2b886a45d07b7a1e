//! `POST /gait`: a steady gait from two of its quantities.

// The gait quantities' schema bounds (utoipa takes literals only) write π/2 and π out.
#![allow(clippy::approx_constant)]

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{EnergyOut, Extras, GroundForceOut, UnitsIn, gait_quantities};
use super::si::{Dimension, Dimensional, Si, Sink};
use crate::gait::SteadyGait;

gait_quantities!(
    /// A steady gait (as `GaitIn`), with optional units.
    GaitRequest {
        /// Units for `human_speed_mps` and for the `si` object of the answer.
        #[serde(skip_serializing_if = "Option::is_none")]
        pub units: Option<UnitsIn>,
    }
);

/// A steady gait: all its quantities, energy and margins.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct GaitOut {
    /// θ₀, rad.
    pub half_angle: f64,
    /// 2θ₀, rad.
    pub interleg_angle: f64,
    /// D₀ = 2 sin θ₀ cos γ: the horizontal distance a step covers.
    pub step_length: f64,
    /// w₀.
    pub midstance_speed: f64,
    /// P₀ = tan θ₀ √(w₀² + 4 sin²(θ₀/2)) (Eqn 13).
    pub push_off: f64,
    /// V₀ = D₀/T₀.
    pub speed: f64,
    /// T₀ = T½(w₀, θ₀ − γ) + T½(w₀, θ₀ + γ) (2 T½(w₀, θ₀) on level ground).
    pub step_time: f64,
    /// On a slope (when `slope` was given): γ, rad, uphill positive.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slope: Option<f64>,
    /// On a slope: the rise of each step, 2 sin θ₀ sin γ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rise: Option<f64>,
    /// The energy per step (collision loss = push-off work on level ground; on a slope
    /// push-off work = collision loss + height gain).
    pub energy: EnergyOut,
    /// The margins (before and after heel-strike are equal in a steady gait).
    pub ground_force: GroundForceOut,
    /// SI values, when `units` were given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<GaitOut>)]
    pub si: Option<Si>,
}

impl GaitOut {
    /// The answer for `g`.
    #[must_use]
    pub fn new(g: &SteadyGait, extras: Extras) -> Self {
        let mut out = GaitOut {
            half_angle: g.half_angle,
            interleg_angle: g.interleg_angle(),
            step_length: g.step_length,
            midstance_speed: g.midstance_speed,
            push_off: g.push_off,
            speed: g.speed,
            step_time: g.step_time,
            slope: extras.terrain(g.slope),
            rise: extras.terrain(g.rise),
            energy: EnergyOut::new(&g.energy, extras),
            ground_force: (&g.ground_force).into(),
            si: None,
        };
        out.si = extras.si(&out);
        out
    }
}

impl Dimensional for GaitOut {
    fn quantities(&self, si: &mut impl Sink) {
        use Dimension::{Energy, Impulse, Length, Speed, Time};
        si.units();
        si.number("step_length_m", Length, self.step_length);
        si.number("midstance_speed_mps", Speed, self.midstance_speed);
        si.number("push_off_ns", Impulse, self.push_off);
        si.number("speed_mps", Speed, self.speed);
        si.number("step_time_s", Time, self.step_time);
        si.optional("rise_m", Length, self.rise);
        si.number("push_off_work_j", Energy, self.energy.push_off_work);
        si.number("collision_loss_j", Energy, self.energy.collision_loss);
        si.optional("height_gain_j", Energy, self.energy.height_gain);
        si.nested("ground_force_n", Some(&self.ground_force));
    }
}
