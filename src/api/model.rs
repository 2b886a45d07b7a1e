//! Request and response bodies shared by the endpoints, and their conversions to and from the
//! solver's types. Validation happens here, once, at the border: a request either becomes
//! solver inputs or a list of field errors with JSON pointers.

// utoipa's schema bounds take literals only, so π/2 and π are written out.
#![allow(clippy::approx_constant)]

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::error::{ApiError, FieldError};
use crate::gait::{
    Capture, Control, Energy, GaitError, GaitSpec, GroundForce, Limits, OtherRoot, Quantity,
    SteadyGait, Step, Strategy, Units,
};

// ---------------------------------------------------------------------------------------------
// Inputs

/// Physical units. Give them to get an `si` object with SI values beside the
/// non-dimensional ones; the human gait (`human_speed_mps`) also uses them.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct UnitsIn {
    /// Leg length ℓ in m (default 1).
    #[schema(minimum = 1e-12, maximum = 1e12, example = 1.0)]
    pub leg_length_m: Option<f64>,
    /// Gravity g in m/s² (default 9.80665).
    #[schema(minimum = 1e-12, maximum = 1e12, example = 9.80665)]
    pub gravity_mps2: Option<f64>,
    /// Mass M in kg (default 1).
    #[schema(minimum = 1e-12, maximum = 1e12, example = 70.0)]
    pub mass_kg: Option<f64>,
}

/// Actuator and safety limits; each optional. They apply to every controller.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct LimitsIn {
    /// The largest push-off impulse P the ankle can give.
    #[schema(minimum = 0.0, example = 0.4)]
    pub max_push_off: Option<f64>,
    /// The smallest half-angle θ of a step, rad.
    #[schema(minimum = 0.0, exclusive_maximum = 1.5707963267948966, example = 0.1)]
    pub min_half_angle: Option<f64>,
    /// The largest half-angle θ of a step, rad.
    #[schema(
        exclusive_minimum = 0.0,
        exclusive_maximum = 1.5707963267948966,
        example = 0.6
    )]
    pub max_half_angle: Option<f64>,
    /// The least ground-force margin (per M g) every step must keep: a reserve against take-off.
    /// Without it the optimal controller's step may keep a margin of only 1e-9 (the model's
    /// floor), where its optimum lies.
    #[schema(minimum = 0.0, exclusive_maximum = 1.0, example = 0.05)]
    pub min_ground_force: Option<f64>,
}

macro_rules! gait_input {
    ($(#[$meta:meta])* $name:ident { $($(#[$fmeta:meta])* $field:ident : $ty:ty,)* }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Default, PartialEq, Deserialize, ToSchema)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            /// θ₀, half the inter-leg angle at heel-strike, rad.
            #[schema(exclusive_minimum = 0.0, exclusive_maximum = 1.5707963267948966)]
            pub half_angle: Option<f64>,
            /// 2θ₀, the inter-leg angle at heel-strike, rad.
            #[schema(exclusive_minimum = 0.0, exclusive_maximum = 3.141592653589793)]
            pub interleg_angle: Option<f64>,
            /// D₀ = 2 sin θ₀, the step length (leg lengths).
            #[schema(exclusive_minimum = 0.0, exclusive_maximum = 2.0, example = 0.73)]
            pub step_length: Option<f64>,
            /// w₀, the stance-leg angular speed at mid-stance.
            #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
            pub midstance_speed: Option<f64>,
            /// P₀, the push-off impulse.
            #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
            pub push_off: Option<f64>,
            /// V₀ = D₀/T₀, the average forward speed.
            #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.41)]
            pub speed: Option<f64>,
            /// T₀, the step time.
            #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
            pub step_time: Option<f64>,
            /// A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.
            #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
            pub human_speed_mps: Option<f64>,
            $($(#[$fmeta])* pub $field: $ty,)*
        }

    };
}

gait_input!(
    /// A steady gait, named by exactly two independent quantities: at most one of
    /// `half_angle`, `interleg_angle`, `step_length`, and any of `midstance_speed`, `push_off`,
    /// `speed`, `step_time`. Or `human_speed_mps` alone.
    GaitIn {}
);

impl GaitIn {
    /// The gait quantities given, with their names.
    fn given(&self) -> Vec<(&'static str, f64)> {
        [
            ("half_angle", self.half_angle),
            ("interleg_angle", self.interleg_angle),
            ("step_length", self.step_length),
            ("midstance_speed", self.midstance_speed),
            ("push_off", self.push_off),
            ("speed", self.speed),
            ("step_time", self.step_time),
            ("human_speed_mps", self.human_speed_mps),
        ]
        .into_iter()
        .filter_map(|(n, v)| v.map(|v| (n, v)))
        .collect()
    }
}

gait_input!(
    /// A steady gait (as `GaitIn`), with optional units.
    GaitRequest {
        /// Units for `human_speed_mps` and for the `si` object of the answer.
        units: Option<UnitsIn>,
    }
);

impl GaitRequest {
    /// The gait part alone.
    #[must_use]
    pub fn gait(&self) -> GaitIn {
        GaitIn {
            half_angle: self.half_angle,
            interleg_angle: self.interleg_angle,
            step_length: self.step_length,
            midstance_speed: self.midstance_speed,
            push_off: self.push_off,
            speed: self.speed,
            step_time: self.step_time,
            human_speed_mps: self.human_speed_mps,
        }
    }
}

/// Collects what is wrong with a request while it is converted: field errors, and the first
/// physical failure found on the way (a human gait too fast to exist, say).
#[derive(Debug, Default)]
pub struct Errors {
    fields: Vec<FieldError>,
    physical: Option<(GaitError, String)>,
}

impl Errors {
    /// Records a solver error under `prefix` (a JSON pointer), returning `None`.
    pub fn solver<T>(&mut self, prefix: &str, r: Result<T, GaitError>) -> Option<T> {
        match r {
            Ok(v) => Some(v),
            Err(GaitError::InvalidInput { quantity, detail }) => {
                self.fields
                    .push(FieldError::new(format!("{prefix}/{quantity}"), detail));
                None
            }
            Err(other) => {
                self.physical.get_or_insert((other, prefix.to_owned()));
                None
            }
        }
    }

    /// Records a solver's verdict on one value at exactly `pointer`, returning the value.
    pub fn at<T>(&mut self, pointer: &str, r: Result<T, GaitError>) -> Option<T> {
        match r {
            Ok(v) => Some(v),
            Err(GaitError::InvalidInput { detail, .. }) => {
                self.fields.push(FieldError::new(pointer, detail));
                None
            }
            Err(other) => self.solver(pointer, Err(other)),
        }
    }

    /// Records a field error.
    pub fn push(&mut self, pointer: impl Into<String>, detail: impl Into<String>) {
        self.fields.push(FieldError::new(pointer, detail));
    }

    /// `Ok(v())` when nothing was recorded.
    ///
    /// # Errors
    /// [`ApiError::Invalid`] with every field error, else [`ApiError::Solver`] with the
    /// physical failure.
    pub fn finish<T>(self, v: impl FnOnce() -> T) -> Result<T, ApiError> {
        match (self.fields.is_empty(), self.physical) {
            (false, _) => Err(ApiError::Invalid(self.fields)),
            (true, Some((e, prefix))) => Err(ApiError::Solver(e, prefix)),
            (true, None) => Ok(v()),
        }
    }
}

/// Units from the request (defaults for missing fields); `None` when none were given.
pub fn units(input: Option<&UnitsIn>, errors: &mut Errors) -> (Units, bool) {
    let Some(u) = input else {
        return (Units::default(), false);
    };
    let d = Units::default();
    let units = Units::new(
        u.leg_length_m.unwrap_or(d.leg_length_m()),
        u.gravity_mps2.unwrap_or(d.gravity_mps2()),
        u.mass_kg.unwrap_or(d.mass_kg()),
    );
    (errors.solver("/units", units).unwrap_or(d), true)
}

/// Limits from the request.
pub fn limits(input: Option<&LimitsIn>, errors: &mut Errors) -> Limits {
    let Some(l) = input else { return Limits::NONE };
    let limits = Limits::new(
        l.max_push_off,
        l.min_half_angle,
        l.max_half_angle,
        l.min_ground_force,
    );
    errors.solver("/limits", limits).unwrap_or(Limits::NONE)
}

/// The gait spec named by `gait` (at pointer `at`).
pub fn gait_spec(gait: &GaitIn, units: &Units, at: &str, errors: &mut Errors) -> Option<GaitSpec> {
    let given = gait.given();
    if let Some(human) = gait.human_speed_mps {
        if given.len() > 1 {
            errors.push(
                format!("{at}/human_speed_mps"),
                "human_speed_mps names a whole gait: give it alone",
            );
            return None;
        }
        return errors.solver(at, GaitSpec::human(human, units));
    }
    let angles = given
        .iter()
        .filter(|(n, _)| matches!(*n, "half_angle" | "interleg_angle" | "step_length"))
        .count();
    if angles > 1 {
        errors.push(
            at,
            "half_angle, interleg_angle and step_length name the same quantity: give at most one",
        );
        return None;
    }
    let [(a, x), (b, y)] = given.as_slice() else {
        errors.push(
            at,
            format!(
                "a gait is fixed by exactly two quantities (or human_speed_mps alone); got {}",
                if given.is_empty() {
                    "none".to_owned()
                } else {
                    given.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
                }
            ),
        );
        return None;
    };
    let quantity = |name: &str, v: f64| match name {
        "half_angle" => Quantity::HalfAngle(v),
        "interleg_angle" => Quantity::InterlegAngle(v),
        "step_length" => Quantity::StepLength(v),
        "midstance_speed" => Quantity::MidstanceSpeed(v),
        "push_off" => Quantity::PushOff(v),
        "speed" => Quantity::Speed(v),
        _ => Quantity::StepTime(v),
    };
    let (qa, qb) = (quantity(a, *x), quantity(b, *y));
    // Validate each on its own first, so that both bad values are reported.
    let va = errors.solver(at, qa.validate());
    let vb = errors.solver(at, qb.validate());
    errors.solver(at, GaitSpec::new(va?, vb?))
}

/// The nominal gait of a controller request, remembered per worker thread: a walking robot
/// sends the same nominal with every step, and its solve (a root search, ~1 µs) need not be
/// repeated. The memo holds answers only (never errors); the solver is deterministic, so an
/// answer from the memo is the answer the solver would give.
///
/// # Errors
/// The solver's, for a nominal gait with no feasible solution.
pub fn nominal_gait(spec: &GaitSpec) -> Result<SteadyGait, GaitError> {
    use std::cell::RefCell;
    const SLOTS: usize = 8;
    /// A ring of the last solves: the next slot to fill, and the slots.
    type Memo = (usize, [Option<(GaitSpec, SteadyGait)>; SLOTS]);
    thread_local! {
        static MEMO: RefCell<Memo> = const { RefCell::new((0, [None; SLOTS])) };
    }
    let hit = MEMO.with_borrow(|(_, slots)| {
        slots
            .iter()
            .flatten()
            .find(|(s, _)| s == spec)
            .map(|(_, g)| *g)
    });
    if let Some(g) = hit {
        return Ok(g);
    }
    let gait = spec.solve()?;
    MEMO.with_borrow_mut(|(next, slots)| {
        slots[*next] = Some((*spec, gait));
        *next = (*next + 1) % SLOTS;
    });
    Ok(gait)
}

/// `Some(x)` when `x` is in (0, 1e6], else records an error at `pointer`.
pub fn speed(x: f64, pointer: &str, errors: &mut Errors) -> Option<f64> {
    errors.at(pointer, crate::gait::positive("speed", x))
}

/// `Some(w)` when `w` is a speed a step may aim at (in [1e-6, 1e6]), else records an error
/// at `pointer`.
pub fn target_speed(w: f64, pointer: &str, errors: &mut Errors) -> Option<f64> {
    errors.at(pointer, crate::gait::target("target_speed", w))
}

// ---------------------------------------------------------------------------------------------
// Outputs

/// The energy books of a step, per M g ℓ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct EnergyOut {
    /// Wₚ = P²/2, the push-off work.
    pub push_off_work: f64,
    /// C = ½(v⁻² + P² − v⁺²), lost at heel-strike.
    pub collision_loss: f64,
    /// Wₚ / D: positive work per weight per distance.
    pub cost_of_transport: f64,
}

impl From<&Energy> for EnergyOut {
    fn from(e: &Energy) -> Self {
        EnergyOut {
            push_off_work: e.push_off_work,
            collision_loss: e.collision_loss,
            cost_of_transport: e.cost_of_transport,
        }
    }
}

/// The ground-force margins F = cos φ − φ̇² (per M g), each where it is smallest on its arc.
/// A step is feasible when all three are positive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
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

/// The ground-force margins as leg forces in N.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct GroundForceSi {
    /// At mid-stance, N.
    pub midstance_n: f64,
    /// Just before heel-strike, N.
    pub before_heel_strike_n: f64,
    /// Just after heel-strike, N.
    pub after_heel_strike_n: f64,
}

impl GroundForceSi {
    fn new(g: &GroundForce, u: &Units) -> Self {
        Self::of(&g.into(), u)
    }

    /// The margins of an answer as forces.
    pub(super) fn of(g: &GroundForceOut, u: &Units) -> Self {
        GroundForceSi {
            midstance_n: u.force_n(g.midstance),
            before_heel_strike_n: u.force_n(g.before_heel_strike),
            after_heel_strike_n: u.force_n(g.after_heel_strike),
        }
    }
}

/// A steady gait in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct GaitSi {
    /// ℓ used, m.
    pub leg_length_m: f64,
    /// g used, m/s².
    pub gravity_mps2: f64,
    /// M used, kg.
    pub mass_kg: f64,
    /// D₀, m.
    pub step_length_m: f64,
    /// Hip speed at mid-stance, w₀√(gℓ), m/s.
    pub midstance_speed_mps: f64,
    /// P₀, N·s.
    pub push_off_ns: f64,
    /// V₀, m/s.
    pub speed_mps: f64,
    /// T₀, s.
    pub step_time_s: f64,
    /// Wₚ, J.
    pub push_off_work_j: f64,
    /// C, J.
    pub collision_loss_j: f64,
    /// The margins as leg forces.
    pub ground_force_n: GroundForceSi,
}

/// A steady gait: all its quantities, energy and margins.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct GaitOut {
    /// θ₀, rad.
    pub half_angle: f64,
    /// 2θ₀, rad.
    pub interleg_angle: f64,
    /// D₀ = 2 sin θ₀.
    pub step_length: f64,
    /// w₀.
    pub midstance_speed: f64,
    /// P₀ = tan θ₀ √(w₀² + 4 sin²(θ₀/2)) (Eqn 13).
    pub push_off: f64,
    /// V₀ = D₀/T₀.
    pub speed: f64,
    /// T₀ = 2 T½(w₀, θ₀).
    pub step_time: f64,
    /// The energy per step (collision loss = push-off work).
    pub energy: EnergyOut,
    /// The margins (before and after heel-strike are equal in a steady gait).
    pub ground_force: GroundForceOut,
    /// SI values, when `units` were given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<GaitSi>,
}

impl GaitOut {
    /// The answer for `g`, with SI values when `units` is given.
    #[must_use]
    pub fn new(g: &SteadyGait, units: Option<&Units>) -> Self {
        GaitOut {
            half_angle: g.half_angle,
            interleg_angle: g.interleg_angle(),
            step_length: g.step_length,
            midstance_speed: g.midstance_speed,
            push_off: g.push_off,
            speed: g.speed,
            step_time: g.step_time,
            energy: (&g.energy).into(),
            ground_force: (&g.ground_force).into(),
            si: units.map(|u| GaitSi {
                leg_length_m: u.leg_length_m(),
                gravity_mps2: u.gravity_mps2(),
                mass_kg: u.mass_kg(),
                step_length_m: u.length_m(g.step_length),
                midstance_speed_mps: u.speed_mps(g.midstance_speed),
                push_off_ns: u.impulse_ns(g.push_off),
                speed_mps: u.speed_mps(g.speed),
                step_time_s: u.time_s(g.step_time),
                push_off_work_j: u.energy_j(g.energy.push_off_work),
                collision_loss_j: u.energy_j(g.energy.collision_loss),
                ground_force_n: GroundForceSi::new(&g.ground_force, u),
            }),
        }
    }
}

/// The controller that chose a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum StrategyUsed {
    /// θ = θ₀, P solved.
    PushOff,
    /// P = P₀, θ solved.
    StepLength,
    /// Both free, by the objective.
    Optimal,
}

impl StrategyUsed {
    /// The name as in JSON (CSV cells use it too).
    #[must_use]
    pub fn code(self) -> &'static str {
        match self {
            StrategyUsed::PushOff => "push_off",
            StrategyUsed::StepLength => "step_length",
            StrategyUsed::Optimal => "optimal",
        }
    }
}

impl From<Strategy> for StrategyUsed {
    fn from(s: Strategy) -> Self {
        match s {
            Strategy::PushOff => StrategyUsed::PushOff,
            Strategy::StepLength => StrategyUsed::StepLength,
            _ => StrategyUsed::Optimal,
        }
    }
}

/// Another root of step-length control, not chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct OtherRootOut {
    /// Its half-angle θ, rad.
    pub half_angle: f64,
    /// Its inter-leg angle 2θ, rad.
    pub interleg_angle: f64,
    /// Whether that step is feasible within the limits.
    pub feasible: bool,
    /// Why not, when it is not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<super::error::ReasonCode>,
}

impl From<&OtherRoot> for OtherRootOut {
    fn from(r: &OtherRoot) -> Self {
        OtherRootOut {
            half_angle: r.half_angle,
            interleg_angle: 2.0 * r.half_angle,
            feasible: r.feasible,
            reason: r.reason.map(Into::into),
        }
    }
}

/// A step in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct StepSi {
    /// Hip speed at the measured mid-stance, m/s.
    pub measured_speed_mps: f64,
    /// Hip speed the step aims at, at the next mid-stance, m/s.
    pub target_speed_mps: f64,
    /// Hip speed at the next mid-stance, m/s.
    pub next_speed_mps: f64,
    /// D, m.
    pub step_length_m: f64,
    /// P, N·s.
    pub push_off_ns: f64,
    /// T, s.
    pub step_time_s: f64,
    /// Mid-stance to heel-strike, s.
    pub first_half_time_s: f64,
    /// Heel-strike to the next mid-stance, s.
    pub second_half_time_s: f64,
    /// V, m/s.
    pub speed_mps: f64,
    /// Wₚ, J.
    pub push_off_work_j: f64,
    /// C, J.
    pub collision_loss_j: f64,
    /// The margins as leg forces.
    pub ground_force_n: GroundForceSi,
    /// A simulated step: the push at its mid-stance, m/s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta_speed_mps: Option<f64>,
}

/// One step: its controls, where it lands, its length, time, speed, energy and margins.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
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
    /// D = 2 sin θ.
    pub step_length: f64,
    /// T = T½(wᵢ, θ) + T½(wᵢ₊₁, θ).
    pub step_time: f64,
    /// T½(wᵢ, θ): mid-stance to heel-strike, when to push off.
    pub first_half_time: f64,
    /// T½(wᵢ₊₁, θ): heel-strike to the next mid-stance.
    pub second_half_time: f64,
    /// V = D/T.
    pub speed: f64,
    /// The energy books.
    pub energy: EnergyOut,
    /// The margins.
    pub ground_force: GroundForceOut,
    /// Which controller chose the step.
    pub strategy_used: StrategyUsed,
    /// Step-length control: the other roots, when there were more than one.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub other_roots: Vec<OtherRootOut>,
    /// SI values, when `units` were given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<StepSi>,
}

impl StepOut {
    /// The answer for `step`, aimed at `target`, chosen by `strategy`.
    #[must_use]
    pub fn new(step: &Step, target: f64, strategy: Strategy, units: Option<&Units>) -> Self {
        StepOut {
            measured_speed: step.measured_speed,
            target_speed: target,
            half_angle: step.half_angle,
            interleg_angle: step.interleg_angle(),
            push_off: step.push_off,
            next_speed: step.next_speed,
            step_length: step.step_length,
            step_time: step.step_time,
            first_half_time: step.first_half_time,
            second_half_time: step.second_half_time,
            speed: step.speed,
            energy: (&step.energy).into(),
            ground_force: (&step.ground_force).into(),
            strategy_used: strategy.into(),
            other_roots: Vec::new(),
            si: units.map(|u| StepSi {
                measured_speed_mps: u.speed_mps(step.measured_speed),
                target_speed_mps: u.speed_mps(target),
                next_speed_mps: u.speed_mps(step.next_speed),
                step_length_m: u.length_m(step.step_length),
                push_off_ns: u.impulse_ns(step.push_off),
                step_time_s: u.time_s(step.step_time),
                first_half_time_s: u.time_s(step.first_half_time),
                second_half_time_s: u.time_s(step.second_half_time),
                speed_mps: u.speed_mps(step.speed),
                push_off_work_j: u.energy_j(step.energy.push_off_work),
                collision_loss_j: u.energy_j(step.energy.collision_loss),
                ground_force_n: GroundForceSi::new(&step.ground_force, u),
                delta_speed_mps: None,
            }),
        }
    }

    /// The answer for a controller's choice.
    #[must_use]
    pub fn from_control(c: &Control, units: Option<&Units>) -> Self {
        let mut out = StepOut::new(&c.step, c.target_speed, c.strategy_used, units);
        out.other_roots = c.other_roots.iter().map(Into::into).collect();
        out
    }
}

/// The capture step in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ToSchema)]
pub struct CaptureSi {
    /// Hip speed at mid-stance, m/s.
    pub measured_speed_mps: f64,
    /// D, m.
    pub step_length_m: f64,
    /// P = 0, N·s.
    pub push_off_ns: f64,
    /// wᵢ₊₁ = 0, m/s.
    pub next_speed_mps: f64,
    /// Mid-stance to heel-strike, s.
    pub first_half_time_s: f64,
    /// Wₚ = 0, J.
    pub push_off_work_j: f64,
    /// C, J: all the kinetic energy the step removes.
    pub collision_loss_j: f64,
    /// The margins as leg forces.
    pub ground_force_n: GroundForceSi,
}

/// The one-step capture point: the step, without push-off, that brings the walker to rest
/// upright over its new foot.
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
pub struct CaptureOut {
    /// wᵢ, the mid-stance speed to be captured.
    pub measured_speed: f64,
    /// θ, rad.
    pub half_angle: f64,
    /// 2θ, rad.
    pub interleg_angle: f64,
    /// D = 2 sin θ: where to step, ahead of the stance foot.
    pub step_length: f64,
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
    #[serde(skip_serializing_if = "Option::is_none")]
    pub si: Option<CaptureSi>,
}

impl CaptureOut {
    /// The answer for `c`.
    #[must_use]
    pub fn new(c: &Capture, units: Option<&Units>) -> Self {
        CaptureOut {
            measured_speed: c.measured_speed,
            half_angle: c.half_angle,
            interleg_angle: c.interleg_angle(),
            step_length: c.step_length,
            push_off: 0.0,
            next_speed: 0.0,
            first_half_time: c.first_half_time,
            energy: (&c.energy).into(),
            ground_force: (&c.ground_force).into(),
            si: units.map(|u| CaptureSi {
                measured_speed_mps: u.speed_mps(c.measured_speed),
                step_length_m: u.length_m(c.step_length),
                push_off_ns: 0.0,
                next_speed_mps: 0.0,
                first_half_time_s: u.time_s(c.first_half_time),
                push_off_work_j: 0.0,
                collision_loss_j: u.energy_j(c.energy.collision_loss),
                ground_force_n: GroundForceSi::new(&c.ground_force, u),
            }),
        }
    }
}

/// The nominal gait, limits and units that every controller endpoint takes.
pub(super) struct Common {
    pub(super) nominal: GaitSpec,
    pub(super) limits: Limits,
    pub(super) units: Option<Units>,
}

/// Validates a request's nominal gait, limits and units; `None` (with the errors recorded)
/// when the nominal gait is invalid.
pub(super) fn common(
    nominal: &GaitIn,
    limits: Option<&LimitsIn>,
    units: Option<&UnitsIn>,
    errors: &mut Errors,
) -> Option<Common> {
    let (u, given) = self::units(units, errors);
    let limits = self::limits(limits, errors);
    let nominal = gait_spec(nominal, &u, "/nominal", errors)?;
    Some(Common {
        nominal,
        limits,
        units: given.then_some(u),
    })
}

/// The nominal gait solved (remembered per worker), its failure located at `/nominal`.
pub(super) fn solve_nominal(spec: &GaitSpec) -> Result<SteadyGait, ApiError> {
    nominal_gait(spec).map_err(|e| ApiError::Solver(e, "/nominal".to_owned()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_the_json_names() {
        for s in [
            StrategyUsed::PushOff,
            StrategyUsed::StepLength,
            StrategyUsed::Optimal,
        ] {
            assert_eq!(serde_json::to_value(s).unwrap(), s.code());
        }
        use super::super::error::ReasonCode as R;
        for r in [
            R::NegativePushOff,
            R::FallsBack,
            R::TakeoffBeforeHeelStrike,
            R::TakeoffAfterHeelStrike,
            R::AtRest,
            R::OutsideLimits,
            R::NoSolution,
        ] {
            assert_eq!(serde_json::to_value(r).unwrap(), r.code());
        }
    }

    #[test]
    fn the_nominal_memo_gives_each_spec_its_own_gait_through_evictions() {
        let spec = |d: f64| GaitSpec::new(Quantity::StepLength(d), Quantity::Speed(0.4)).unwrap();
        // More specs than slots, twice over, interleaved: every answer is the solver's.
        for round in 0..2 {
            for k in 0..20 {
                let s = spec(0.5 + 0.01 * f64::from(k));
                assert_eq!(
                    nominal_gait(&s).unwrap(),
                    s.solve().unwrap(),
                    "round {round}, spec {k}"
                );
                let first = spec(0.5);
                assert_eq!(nominal_gait(&first).unwrap(), first.solve().unwrap());
            }
        }
        let bad = GaitSpec::new(Quantity::HalfAngle(0.8), Quantity::MidstanceSpeed(0.9)).unwrap();
        assert_eq!(nominal_gait(&bad).unwrap_err(), bad.solve().unwrap_err());
    }
}
