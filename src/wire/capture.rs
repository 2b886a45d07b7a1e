//! `POST /capture`: the one-step capture point (Fig 6).

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{EnergyOut, Extras, GroundForceOut, LimitsIn, UnitsIn};
use super::si::{Dimension, Dimensional, Si, Sink};
use crate::gait::Capture;

/// `POST /capture` body.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CaptureRequest {
    /// wᵢ, the mid-stance speed to bring to rest.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.5)]
    pub speed: f64,
    /// How much higher the landing foot is than the stance foot, per ℓ (default 0: level):
    /// stopping on a step up or down.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = -2.0, exclusive_maximum = 2.0, example = 0.05)]
    pub step_height: Option<f64>,
    /// The step height in m (with `units`), instead of `step_height`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_height_m: Option<f64>,
    /// Limits on the capture step (its push-off is 0).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsIn>,
    /// Units for the `si` object.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub units: Option<UnitsIn>,
}

/// The one-step capture point: the step, without push-off, that brings the walker to rest
/// upright over its new foot.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CaptureOut {
    /// wᵢ, the mid-stance speed to be captured.
    pub measured_speed: f64,
    /// θ, rad.
    pub half_angle: f64,
    /// 2θ, rad.
    pub interleg_angle: f64,
    /// D = 2 sin θ cos δ: where to step, ahead of the stance foot (horizontally).
    pub step_length: f64,
    /// On terrain: h, as asked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_height: Option<f64>,
    /// On terrain: the rise of the step, 2 sin θ sin δ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rise: Option<f64>,
    /// P = 0.
    pub push_off: f64,
    /// wᵢ₊₁ = 0.
    pub next_speed: f64,
    /// T½(wᵢ, θ): mid-stance to heel-strike (the rise to rest takes unbounded time).
    pub first_half_time: f64,
    /// The energy books.
    pub energy: EnergyOut,
    /// The margins.
    pub ground_force: GroundForceOut,
    /// SI values, when `units` were given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<CaptureOut>)]
    pub si: Option<Si>,
}

impl CaptureOut {
    /// The answer for `c`.
    #[must_use]
    pub fn new(c: &Capture, extras: Extras) -> Self {
        let mut out = CaptureOut {
            measured_speed: c.measured_speed,
            half_angle: c.half_angle,
            interleg_angle: c.interleg_angle(),
            step_length: c.step_length,
            step_height: extras.terrain(c.step_height),
            rise: extras.terrain(c.rise),
            push_off: 0.0,
            next_speed: 0.0,
            first_half_time: c.first_half_time,
            energy: EnergyOut::new(&c.energy, extras),
            ground_force: (&c.ground_force).into(),
            si: None,
        };
        out.si = extras.si(&out);
        out
    }
}

impl Dimensional for CaptureOut {
    fn quantities(&self, si: &mut impl Sink) {
        use Dimension::{Energy, Impulse, Length, Speed, Time};
        si.number("measured_speed_mps", Speed, self.measured_speed);
        si.number("step_length_m", Length, self.step_length);
        si.optional("step_height_m", Length, self.step_height);
        si.optional("rise_m", Length, self.rise);
        si.number("push_off_ns", Impulse, self.push_off);
        si.number("next_speed_mps", Speed, self.next_speed);
        si.number("first_half_time_s", Time, self.first_half_time);
        si.number("push_off_work_j", Energy, self.energy.push_off_work);
        si.number("collision_loss_j", Energy, self.energy.collision_loss);
        si.optional("height_gain_j", Energy, self.energy.height_gain);
        si.nested("ground_force_n", Some(&self.ground_force));
    }
}
