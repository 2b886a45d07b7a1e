//! What several endpoints share: units, limits, a gait named by its quantities, a step and its
//! energy and margins, sums over steps, and the problem document of every error.

// utoipa's schema bounds take literals only, so π/2 and π are written out.
#![allow(clippy::approx_constant)]

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::si::{Dimension, Dimensional, Si, Sink};
use crate::gait::control::Control;
use crate::gait::simulate::Totals;
use crate::gait::{
    Energy, GaitError, GroundForce, Margin, OtherRoot, Quantity, Reason, Step, Strategy, Units,
};

/// What an answer shows beside its numbers: SI values (with `units`), and the terrain's keys
/// (`step_height`, `rise`, `energy.height_gain`, a gait's `slope`), shown when the request
/// speaks of terrain, so that an answer on level ground that asked nothing of it is the same
/// as before terrain existed.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Extras {
    /// The units, when given: the answer has `si` objects.
    pub units: Option<Units>,
    /// Whether the request gave a terrain (a slope, a step height, a list of heights).
    pub terrain: bool,
}

impl Extras {
    /// SI values in `units`, no terrain's keys.
    #[must_use]
    pub fn units(units: Option<Units>) -> Self {
        Extras {
            units,
            terrain: false,
        }
    }

    /// The answer's SI values, when it has them.
    pub(crate) fn si<T: Dimensional>(self, answer: &T) -> Option<Si> {
        self.units.map(|u| Si::of(answer, &u))
    }

    /// `x` when the terrain's keys are shown.
    pub(crate) fn terrain(self, x: f64) -> Option<f64> {
        self.terrain.then_some(x)
    }
}

/// Whether a request's value is its default (and so need not be sent).
pub(crate) fn is_default<T: Default + PartialEq>(value: &T) -> bool {
    *value == T::default()
}

/// Physical units. Give them to get an `si` object with SI values beside the
/// non-dimensional ones; the human gait (`human_speed_mps`) also uses them.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct UnitsIn {
    /// Leg length ℓ in m (default 1).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1e-12, maximum = 1e12, example = 1.0)]
    pub leg_length_m: Option<f64>,
    /// Gravity g in m/s² (default 9.80665).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1e-12, maximum = 1e12, example = 9.80665)]
    pub gravity_mps2: Option<f64>,
    /// Mass M in kg (default 1).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1e-12, maximum = 1e12, example = 70.0)]
    pub mass_kg: Option<f64>,
}

/// Actuator and safety limits; each optional. They apply to every controller.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct LimitsIn {
    /// The largest push-off impulse P the ankle can give.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, example = 0.4)]
    pub max_push_off: Option<f64>,
    /// The smallest half-angle θ of a step, rad.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, exclusive_maximum = 1.5707963267948966, example = 0.1)]
    pub min_half_angle: Option<f64>,
    /// The largest half-angle θ of a step, rad.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(
        exclusive_minimum = 0.0,
        exclusive_maximum = 1.5707963267948966,
        example = 0.6
    )]
    pub max_half_angle: Option<f64>,
    /// The least ground-force margin (per M g) every step must keep: a reserve against take-off.
    /// Without it the optimal controller's step may keep a margin of only 1e-9 (the model's
    /// floor), where its optimum lies.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, exclusive_maximum = 1.0, example = 0.05)]
    pub min_ground_force: Option<f64>,
}

/// Defines a struct that names a steady gait by its quantities, with `extra` fields after them:
/// the one place the quantities are spelled out (a `gait` object, the `/gait` body, the
/// figures' queries).
macro_rules! gait_quantities {
    ($(#[$meta:meta])* $name:ident { $($extra:tt)* }) => {
        $(#[$meta])*
        #[derive(
            Debug, Clone, Default, PartialEq, ::serde::Serialize, ::serde::Deserialize, ::utoipa::ToSchema,
        )]
        #[serde(deny_unknown_fields)]
        #[allow(clippy::approx_constant)] // utoipa's bounds take literals: π/2 and π written out.
        pub struct $name {
            /// θ₀, half the inter-leg angle at heel-strike, rad.
            #[serde(skip_serializing_if = "Option::is_none")]
            #[schema(exclusive_minimum = 0.0, exclusive_maximum = 1.5707963267948966)]
            pub half_angle: Option<f64>,
            /// 2θ₀, the inter-leg angle at heel-strike, rad.
            #[serde(skip_serializing_if = "Option::is_none")]
            #[schema(exclusive_minimum = 0.0, exclusive_maximum = 3.141592653589793)]
            pub interleg_angle: Option<f64>,
            /// D₀ = 2 sin θ₀, the step length (leg lengths).
            #[serde(skip_serializing_if = "Option::is_none")]
            #[schema(exclusive_minimum = 0.0, exclusive_maximum = 2.0, example = 0.73)]
            pub step_length: Option<f64>,
            /// w₀, the stance-leg angular speed at mid-stance.
            #[serde(skip_serializing_if = "Option::is_none")]
            #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
            pub midstance_speed: Option<f64>,
            /// P₀, the push-off impulse (0 only down a slope: a passive gait).
            #[serde(skip_serializing_if = "Option::is_none")]
            #[schema(minimum = 0.0, maximum = 1e6)]
            pub push_off: Option<f64>,
            /// V₀ = D₀/T₀, the average forward speed.
            #[serde(skip_serializing_if = "Option::is_none")]
            #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.41)]
            pub speed: Option<f64>,
            /// T₀, the step time.
            #[serde(skip_serializing_if = "Option::is_none")]
            #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
            pub step_time: Option<f64>,
            /// A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.
            #[serde(skip_serializing_if = "Option::is_none")]
            #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 1.3)]
            pub human_speed_mps: Option<f64>,
            /// The uniform slope the gait walks, rad, uphill positive (default 0: level). With
            /// it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
            #[serde(skip_serializing_if = "Option::is_none")]
            #[schema(exclusive_minimum = -0.8411, exclusive_maximum = 0.8411, example = -0.05)]
            pub slope: Option<f64>,
            $($extra)*
        }

        impl $name {
            /// The gait these quantities name.
            #[must_use]
            pub fn gait(&self) -> $crate::wire::GaitIn {
                $crate::wire::GaitIn {
                    half_angle: self.half_angle,
                    interleg_angle: self.interleg_angle,
                    step_length: self.step_length,
                    midstance_speed: self.midstance_speed,
                    push_off: self.push_off,
                    speed: self.speed,
                    step_time: self.step_time,
                    human_speed_mps: self.human_speed_mps,
                    slope: self.slope,
                }
            }
        }
    };
}
pub(crate) use gait_quantities;

gait_quantities!(
    /// A steady gait, named by exactly two independent quantities: at most one of
    /// `half_angle`, `interleg_angle`, `step_length`, and one or two of `midstance_speed`,
    /// `push_off`, `speed`, `step_time`. Or `human_speed_mps` alone. (A key given as null
    /// counts as absent.) The server checks the rule and answers 422 for any other choice.
    /// `slope` puts the gait on a uniform slope (with either way of naming it).
    GaitIn {}
);

impl GaitIn {
    /// The quantities given, as the solver names them, in field order (without
    /// `human_speed_mps`, which names a whole gait).
    #[must_use]
    pub fn quantities(&self) -> Vec<Quantity> {
        [
            self.half_angle.map(Quantity::HalfAngle),
            self.interleg_angle.map(Quantity::InterlegAngle),
            self.step_length.map(Quantity::StepLength),
            self.midstance_speed.map(Quantity::MidstanceSpeed),
            self.push_off.map(Quantity::PushOff),
            self.speed.map(Quantity::Speed),
            self.step_time.map(Quantity::StepTime),
        ]
        .into_iter()
        .flatten()
        .collect()
    }
}

/// The energy books of a step, per M g ℓ.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EnergyOut {
    /// Wₚ = P²/2, the push-off work.
    pub push_off_work: f64,
    /// C = ½(v⁻² + P² − v⁺²), lost at heel-strike.
    pub collision_loss: f64,
    /// Wₚ / D: positive work per weight per (horizontal) distance.
    pub cost_of_transport: f64,
    /// On terrain: the potential energy gained, cos(θ − δ) − cos(θ + δ) = h, so that
    /// ½(wᵢ₊₁² − wᵢ²) = push_off_work − collision_loss − height_gain.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_gain: Option<f64>,
}

impl EnergyOut {
    /// The books `e`, with the height term when the terrain's keys are shown.
    #[must_use]
    pub fn new(e: &Energy, extras: Extras) -> Self {
        EnergyOut {
            push_off_work: e.push_off_work,
            collision_loss: e.collision_loss,
            cost_of_transport: e.cost_of_transport,
            height_gain: extras.terrain(e.height_gain),
        }
    }
}

/// The ground-force margins F = cos φ − φ̇² (per M g), each where it is smallest on its arc.
/// A step is feasible when all three are positive.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct GroundForceOut {
    /// 1 − wᵢ², at mid-stance.
    pub midstance: f64,
    /// cos θ − v⁻², just before heel-strike (Eqn 3).
    pub before_heel_strike: f64,
    /// cos θ − v⁺², just after heel-strike (Eqn 7).
    pub after_heel_strike: f64,
}

impl From<&GroundForce> for GroundForceOut {
    fn from(g: &GroundForce) -> Self {
        GroundForceOut {
            midstance: g.midstance,
            before_heel_strike: g.before_heel_strike,
            after_heel_strike: g.after_heel_strike,
        }
    }
}

impl Dimensional for GroundForceOut {
    fn quantities(&self, si: &mut impl Sink) {
        si.number("midstance_n", Dimension::Force, self.midstance);
        si.number(
            "before_heel_strike_n",
            Dimension::Force,
            self.before_heel_strike,
        );
        si.number(
            "after_heel_strike_n",
            Dimension::Force,
            self.after_heel_strike,
        );
    }
}

/// Another root of step-length control, not chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct OtherRootOut {
    /// Its half-angle θ, rad.
    pub half_angle: f64,
    /// Its inter-leg angle 2θ, rad.
    pub interleg_angle: f64,
    /// Whether that step is feasible within the limits.
    pub feasible: bool,
    /// Why not, when it is not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<Reason>,
}

impl From<&OtherRoot> for OtherRootOut {
    fn from(r: &OtherRoot) -> Self {
        OtherRootOut {
            half_angle: r.half_angle,
            interleg_angle: 2.0 * r.half_angle,
            feasible: r.feasible,
            reason: r.reason,
        }
    }
}

/// One step: its controls, where it lands, its length, time, speed, energy and margins.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct StepOut {
    /// wᵢ, the mid-stance speed the step starts from.
    pub measured_speed: f64,
    /// w*, the speed the step was chosen to reach.
    pub target_speed: f64,
    /// θ, rad: where to place the swing foot.
    pub half_angle: f64,
    /// 2θ, rad.
    pub interleg_angle: f64,
    /// P, the push-off impulse just before heel-strike.
    pub push_off: f64,
    /// wᵢ₊₁ from the step map (Eqn 9) with these controls.
    pub next_speed: f64,
    /// D = 2 sin θ cos δ: the horizontal distance the step covers (2 sin θ on level ground).
    pub step_length: f64,
    /// On terrain: h, how much higher the landing foot is than the stance foot (per ℓ), as
    /// asked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_height: Option<f64>,
    /// On terrain: the rise the step makes, 2 sin θ sin δ (h itself for a step height).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rise: Option<f64>,
    /// T = T½(wᵢ, θ − δ) + T½(wᵢ₊₁, θ + δ) (δ = 0 on level ground).
    pub step_time: f64,
    /// T½(wᵢ, θ − δ): mid-stance to heel-strike, when to push off.
    pub first_half_time: f64,
    /// T½(wᵢ₊₁, θ + δ): heel-strike to the next mid-stance.
    pub second_half_time: f64,
    /// V = D/T.
    pub speed: f64,
    /// The energy books.
    pub energy: EnergyOut,
    /// The margins.
    pub ground_force: GroundForceOut,
    /// Which controller chose the step (`push_off`, `step_length` or `optimal`: the switching
    /// controller says which of the first two it used).
    pub strategy_used: Strategy,
    /// Step-length control: the other roots, when there were more than one.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub other_roots: Vec<OtherRootOut>,
    /// SI values, when `units` were given (a simulated step's also has `delta_speed_mps`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<StepOut>)]
    pub si: Option<Si>,
}

impl StepOut {
    /// The answer for a controller's choice.
    #[must_use]
    pub fn new(c: &Control, extras: Extras) -> Self {
        let mut out = StepOut::of(&c.step, c.target_speed, c.strategy_used, extras);
        out.other_roots = c.other_roots.iter().map(Into::into).collect();
        out.si = extras.si(&out);
        out
    }

    /// The answer for `step`, aimed at `target`, chosen by `strategy`, without SI values.
    #[must_use]
    pub fn of(step: &Step, target: f64, strategy: Strategy, extras: Extras) -> Self {
        StepOut {
            measured_speed: step.measured_speed,
            target_speed: target,
            half_angle: step.half_angle,
            interleg_angle: step.interleg_angle(),
            push_off: step.push_off,
            next_speed: step.next_speed,
            step_length: step.step_length,
            step_height: extras.terrain(step.step_height),
            rise: extras.terrain(step.rise),
            step_time: step.step_time,
            first_half_time: step.first_half_time,
            second_half_time: step.second_half_time,
            speed: step.speed,
            energy: EnergyOut::new(&step.energy, extras),
            ground_force: (&step.ground_force).into(),
            strategy_used: strategy,
            other_roots: Vec::new(),
            si: None,
        }
    }
}

impl Dimensional for StepOut {
    fn quantities(&self, si: &mut impl Sink) {
        use Dimension::{Energy, Impulse, Length, Speed, Time};
        si.number("measured_speed_mps", Speed, self.measured_speed);
        si.number("target_speed_mps", Speed, self.target_speed);
        si.number("next_speed_mps", Speed, self.next_speed);
        si.number("step_length_m", Length, self.step_length);
        si.optional("step_height_m", Length, self.step_height);
        si.optional("rise_m", Length, self.rise);
        si.number("push_off_ns", Impulse, self.push_off);
        si.number("step_time_s", Time, self.step_time);
        si.number("first_half_time_s", Time, self.first_half_time);
        si.number("second_half_time_s", Time, self.second_half_time);
        si.number("speed_mps", Speed, self.speed);
        si.number("push_off_work_j", Energy, self.energy.push_off_work);
        si.number("collision_loss_j", Energy, self.energy.collision_loss);
        si.optional("height_gain_j", Energy, self.energy.height_gain);
        si.nested("ground_force_n", Some(&self.ground_force));
    }
}

/// Sums over a sequence of steps.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct TotalsOut {
    /// Number of steps.
    pub step_count: usize,
    /// Total time, Σ T.
    pub time: f64,
    /// Distance walked, Σ D.
    pub distance: f64,
    /// Σ Wₚ, the push-off work.
    pub push_off_work: f64,
    /// Σ C, the collision losses.
    pub collision_loss: f64,
    /// Σ Wₚ / Σ D.
    pub cost_of_transport: f64,
    /// On terrain: Σ h, the potential energy gained.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_gain: Option<f64>,
    /// Energy the disturbances added, Σ ½((wᵢ + Δw)² − wᵢ²) (simulations; 0 for plans). The books
    /// balance: ½(w_end² − w_start²) = push_off_work − collision_loss + disturbance_work, with
    /// w_end the last step's next speed, or the speed it fell from (the push there included).
    pub disturbance_work: f64,
    /// SI values, when `units` were given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<TotalsOut>)]
    pub si: Option<Si>,
}

impl TotalsOut {
    /// The answer for `t`.
    #[must_use]
    pub fn new(t: &Totals, extras: Extras) -> Self {
        let mut out = TotalsOut {
            step_count: t.step_count,
            time: t.time,
            distance: t.distance,
            push_off_work: t.push_off_work,
            collision_loss: t.collision_loss,
            cost_of_transport: t.cost_of_transport(),
            height_gain: extras.terrain(t.height_gain),
            disturbance_work: t.disturbance_work,
            si: None,
        };
        out.si = extras.si(&out);
        out
    }
}

impl Dimensional for TotalsOut {
    fn quantities(&self, si: &mut impl Sink) {
        si.number("time_s", Dimension::Time, self.time);
        si.number("distance_m", Dimension::Length, self.distance);
        si.number("push_off_work_j", Dimension::Energy, self.push_off_work);
        si.number("collision_loss_j", Dimension::Energy, self.collision_loss);
        si.number(
            "disturbance_work_j",
            Dimension::Energy,
            self.disturbance_work,
        );
    }
}

/// One invalid part of a request: where (a JSON pointer into the body, or a query parameter
/// as `/name`) and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
pub struct FieldError {
    /// JSON pointer (RFC 6901) to the offending value; `""` for the whole body.
    pub pointer: String,
    /// What is wrong and what is expected.
    pub detail: String,
}

impl FieldError {
    /// A field error at `pointer`.
    pub fn new(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        FieldError {
            pointer: pointer.into(),
            detail: detail.into(),
        }
    }
}

/// The controls of the step that was tried and failed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct AttemptOut {
    /// θ tried.
    pub half_angle: f64,
    /// P tried.
    pub push_off: f64,
}

/// An RFC 9457 problem-details body: the answer of every error.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct Problem {
    /// A URI reference naming the kind of problem; `/problems/{name}` documents it.
    #[serde(rename = "type")]
    pub type_: String,
    /// A short summary of the kind of problem.
    pub title: String,
    /// The HTTP status code.
    pub status: u16,
    /// What went wrong in this request.
    pub detail: String,
    /// Invalid input: each offending value (400 and 422 for invalid requests).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub errors: Vec<FieldError>,
    /// A physical failure: why no answer exists.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<Reason>,
    /// A physical failure: the margins of the step tried, when one was.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ground_force: Option<GroundForceOut>,
    /// A physical failure: the margins that were too small; empty when the failure is not
    /// about a margin (no step could be tried: an unreachable speed, a walker at rest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failed_margins: Option<Vec<Margin>>,
    /// A physical failure: the controls of the step tried, when one was.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attempt: Option<AttemptOut>,
}

impl Problem {
    /// A problem of this status, kind (`/problems/{slug}`), title and detail.
    #[must_use]
    pub fn new(status: u16, slug: &str, title: &str, detail: impl Into<String>) -> Self {
        Problem {
            type_: format!("/problems/{slug}"),
            title: title.to_owned(),
            status,
            detail: detail.into(),
            errors: Vec::new(),
            reason: None,
            ground_force: None,
            failed_margins: None,
            attempt: None,
        }
    }

    /// The problem for a solver error: 422 with the reason and the failed margins, or 422
    /// with a field error for invalid input found by the solver (`prefix`, a JSON pointer,
    /// locates it).
    #[must_use]
    pub fn from_gait(error: &GaitError, prefix: &str) -> Self {
        let Some(reason) = error.reason() else {
            let (quantity, detail) = match error {
                GaitError::InvalidInput { quantity, detail } => (*quantity, *detail),
                _ => ("", "is invalid"),
            };
            let mut p = Problem::new(
                422,
                "invalid-request",
                "Invalid request",
                format!("{quantity} {detail}"),
            );
            p.errors
                .push(FieldError::new(format!("{prefix}/{quantity}"), detail));
            return p;
        };
        let failure = error.failure();
        let detail = failure.map_or_else(|| error.to_string(), |f| f.detail.clone());
        let detail = if prefix.is_empty() {
            detail
        } else {
            format!("{prefix}: {detail}")
        };
        let mut p = Problem::new(
            422,
            &reason.code().replace('_', "-"),
            reason.title(),
            detail,
        );
        p.reason = Some(reason);
        p.failed_margins = Some(Vec::new());
        if let Some(a) = failure.and_then(|f| f.attempt.as_ref()) {
            p.ground_force = Some((&a.ground_force).into());
            p.failed_margins = Some(a.failed_margins.clone());
            p.attempt = Some(AttemptOut {
                half_angle: a.half_angle,
                push_off: a.push_off,
            });
        }
        p
    }
}
