//! The solver: gait computations of a point-mass compass-gait walker with ankle push-off and
//! foot placement (Bhounsule, *Control of a compass gait walker based on energy regulation
//! using ankle push-off and foot placement*; `MODEL.md` restates it and corrects Eqn 14).
//!
//! Everything here is non-dimensional (length / ℓ, time / √(ℓ/g), speed / √(gℓ), impulse /
//! (M√(gℓ)), energy / (Mgℓ), force / (Mg)) except [`units`], which converts. The module knows
//! nothing of HTTP: plain functions and types, typed errors, no panics, no NaN out.
//!
//! # Layout
//! - [`numeric`]: Carlson's R_F, Brent's root finder, golden-section minimum; [`trig`]: sin and
//!   cos of small angles in one evaluation.
//! - [`terrain`]: the ground a step lands on ([`Ground`]: level, a step up or down, a uniform
//!   slope) and the two stance angles θ − δ, θ + δ it gives a step of half-angle θ.
//! - [`step`]: the step map (Eqns 1–12), ground-force margins, energy, [`step::take_step`];
//!   on terrain [`step::take_step_on`].
//! - [`steady`]: steady (periodic) gaits from any two quantities (§5.1, §5.2, Eqn 13).
//! - [`family`]: the push-off family P(θ) that takes wᵢ to wᵢ₊₁, its monotone pieces and the
//!   feasible half-angle intervals (§5.4).
//! - [`control`](mod@control): push-off, step-length, switching and optimal one-step control
//!   (§5.3).
//! - [`reach`]: one-step reachability (§5.4, Fig 5) and [`capture`](mod@capture): the capture
//!   point (§5.5).
//! - [`horizon`]: N-step plans of least energy over terrain, on time and over a distance
//!   (dynamic programming over speeds, then Newton on the KKT conditions).
//! - [`plan`]: the fewest-step recovery within limits; [`simulate`]: many steps with pushes and
//!   target changes, and the hip's path; [`table`]: a controller over a grid of speeds.
//! - [`figures`]: the data of Figs 3–6, their edges from the closed forms, the basin grid.
//! - [`cancel`]: a token the long loops (a walk's and a plan's steps, a table's rows, the basin
//!   grid's rows, the hip path's samples) look at, so that abandoned work stops: the `*_until`
//!   twins of [`simulate::simulate`], [`plan::plan`], [`table::control_table_on`] and
//!   [`figures::basin`]; the plain functions use one that is never cancelled.
//!
//! # Terrain
//! MODEL.md, "Terrain": a step whose landing foot is h above the stance foot inclines the chord
//! between the feet by δ = asin(h / (2 sin θ)); the impact is unchanged, only the two stance
//! angles become θ − δ (before heel-strike) and θ + δ (after). Every one-step computation has
//! a terrain entry point beside its level one (`take_step_on`, `required_push_off_on`,
//! `control_on`, `reachability_on`, `capture_on`, `control_table_on`, `plan_on`), taking a
//! validated [`Ground`]; steady gaits take a slope through [`GaitSpec::on_slope`], simulations
//! per-step heights through [`simulate::Schedule`]. On level ground (h = 0, γ = 0) each terrain
//! entry point calls the level one: the same code, the same bits, the same cost. The terrain
//! code is `terrain::Tilt` (the stance angles from θ and the ground, without an `asin`) and the
//! `*_tilted` twins of the level kernels in [`step`] and [`family`].

pub mod cancel;
pub mod capture;
pub mod control;
pub mod family;
pub mod figures;
pub mod horizon;
pub mod numeric;
pub mod plan;
pub mod reach;
pub mod simulate;
pub mod steady;
pub mod step;
pub mod table;
pub mod terrain;
pub mod trig;
pub mod units;

use std::fmt;

pub use cancel::Cancel;
pub use capture::{Capture, capture, capture_on};
pub use control::{Control, Objective, OtherRoot, Strategy, control, control_on};
pub use family::{HalfAngleInterval, required_push_off, required_push_off_on};
pub use horizon::{
    HorizonInput, HorizonObjective, HorizonPlan, HorizonSpec, MAX_HORIZON, plan_horizon,
    plan_reactive,
};
pub use reach::{Reachability, reachability, reachability_on};
pub use steady::{GaitSpec, Quantity, SteadyGait};
pub use step::{Energy, GroundForce, Step, half_step_time, take_step, take_step_on};
pub use terrain::Ground;
pub use units::Units;

/// Tolerances and iteration limits, in one place.
pub mod tol {
    /// Carlson's stopping factor `(3ε)^(-1/8)` for the seventh-order R_F series.
    pub const RF_SERIES_FACTOR: f64 = 78.895_969_078_640_8;
    /// Carlson's stopping factor `(ε/4)^(-1/6) = 2⁹` for the fifth-order R_D series.
    pub const RD_SERIES_FACTOR: f64 = 512.0;
    /// R_F never needs more than about 12 duplications for arguments within 1e±300 of each
    /// other; this bound only stops a runaway loop.
    pub const RF_MAX_ITERATIONS: usize = 64;
    /// Absolute tolerance of bracketed root finding (added to 4ε relative).
    pub const ROOT_ABS_TOL: f64 = 1e-300;
    /// Iteration limit of Brent's method and golden-section search.
    pub const ROOT_MAX_ITERATIONS: usize = 200;
    /// Relative tolerance in the argument of a one-dimensional minimisation. A minimum is flat,
    /// so the objective there is accurate to about the square of this.
    pub const MIN_REL_TOL: f64 = 1e-10;
    /// A ground-force margin counts as positive only from this value up: it keeps answers
    /// off the take-off boundary, where rounding would decide the sign.
    pub const FORCE_FLOOR: f64 = 1e-9;
    /// Half-angle bounds found in closed form are placed where the margin is this much above
    /// the required one, so that a step on the bound passes its own margin check despite the
    /// rounding of its margins (about 1e-16).
    pub const MARGIN_SLACK: f64 = 1e-13;
    /// A push-off computed as within this of 0 (or of `max_push_off`, relative to it, on
    /// either side) is taken as on the bound: it is the rounding of a root there, not a real push-off
    /// or violation. It moves v⁺ by less than 1e-15 (the next speed w by about 1e-15·v⁺/w).
    pub const PUSH_OFF_SNAP: f64 = 1e-15;
    /// The smallest half-angle of a step, rad: a step of 2e-12 leg lengths is no step, and
    /// below it the step's trigonometry runs into subnormal numbers.
    pub const MIN_HALF_ANGLE: f64 = 1e-12;
    /// A solved steady gait must reproduce the two values it was asked for to this relative
    /// accuracy (it does to ~1e-15; this only catches a root search that met the end of the
    /// double range).
    pub const SOLVE_CHECK: f64 = 1e-6;
    /// The slowest speed a step may aim at. The step map resolves a next mid-stance speed
    /// w only to about 1e-17/w absolute (√ of a difference of squares near 4 sin²(θ/2)), so
    /// below this a target is at rest in all but name: stop with the capture point instead.
    pub const MIN_TARGET_SPEED: f64 = 1e-6;
    /// The largest magnitude of a non-dimensional input (speed, time, impulse): far beyond any
    /// walking (every feasible speed is below 1), small enough that squares cannot overflow.
    pub const INPUT_CEILING: f64 = 1e6;
    /// Sample points per monotone piece when scanning a smooth objective for its stationary
    /// points (nearest-nominal control).
    pub const OBJECTIVE_SCAN_POINTS: usize = 24;
    /// Sample points when scanning a terrain family's slope for its critical points (on an
    /// uphill slope P(θ) can rise, fall and rise again: more than the one minimum of level
    /// ground). Log-spaced from the shortest admissible step, where the extra maximum sits.
    pub const TERRAIN_SCAN_POINTS: usize = 48;
    /// On a step height the drops 4 sin²((θ ∓ δ)/2) are computed as a difference
    /// `4 sin²(θ/2) + 2 cos θ (1 − cos δ) ∓ h`, whose rounding is about ε|h|: it is used where
    /// both drops are at least this many times |h| (so within an ulp or two of the half-angle
    /// form), and the half-angles of the step's tilt elsewhere (near the steep limit).
    pub const RISE_CONDITIONED: f64 = 2.0;
    /// Energy books on terrain balance to this, relative to the scale of their terms
    /// (v⁻², v⁺², P², wᵢ², wᵢ₊₁², |h|): the tests' bound.
    pub const ENERGY_BALANCE: f64 = 1e-12;
    /// The largest step height, per ℓ, a caller may give: two unit legs cannot put one foot 2
    /// or more above the other. Whether a smaller one is too steep depends on θ
    /// ([`super::Reason::StepTooSteep`]); no step at all exists beyond 2 sin²(arccos(2/3)) = 10/9.
    pub const MAX_STEP_HEIGHT: f64 = 2.0;
    /// The steepest slope, rad, a caller may give: a step needs |γ| < θ < arccos(2/3), so
    /// no step at all exists on a steeper one.
    pub const MAX_SLOPE: f64 = super::MAX_FEASIBLE_HALF_ANGLE;
}

/// The largest half-angle any step can have: at θ ≥ arccos(2/3) even a walker at rest at
/// mid-stance would leave the ground before heel-strike (Eqn 3 with wᵢ = 0).
pub const MAX_FEASIBLE_HALF_ANGLE: f64 = 0.841_068_670_567_930_3;

/// The machine-readable reason a well-formed request has no physical answer.
#[non_exhaustive]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub enum Reason {
    /// The step would need a negative push-off (a tensional leg force).
    NegativePushOff,
    /// The walker does not reach the next mid-stance: it stops short or rolls back.
    FallsBack,
    /// The ground force vanishes before heel-strike (Eqn 3) or at mid-stance: take-off.
    TakeoffBeforeHeelStrike,
    /// The ground force vanishes just after heel-strike (Eqn 7): take-off.
    TakeoffAfterHeelStrike,
    /// The walker comes to rest (a speed of zero: the step would take unbounded time).
    AtRest,
    /// A physical answer exists but not within the caller's limits.
    OutsideLimits,
    /// No step or gait has the requested values at all (and the reason of a failure that
    /// has no more specific one).
    #[default]
    NoSolution,
    /// The ground is too steep for the step's half-angle: |δ| ≥ θ (or |h| ≥ 2 sin θ), one leg
    /// would be on the other's side of the vertical at heel-strike (MODEL.md, "Terrain").
    StepTooSteep,
    /// An N-step plan cannot arrive on time: the arrival time is shorter than the fastest or
    /// longer than the slowest feasible chain of steps over the terrain within the limits.
    ArrivalTimeUnreachable,
    /// An N-step plan cannot cover the distance within the half-angle limits (or a fixed step
    /// length covers another).
    DistanceUnreachable,
    /// No chain of N feasible steps within the limits reaches the target speed.
    TargetUnreachable,
}

impl Reason {
    /// Every reason, in declaration order.
    pub const ALL: [Reason; 11] = [
        Reason::NegativePushOff,
        Reason::FallsBack,
        Reason::TakeoffBeforeHeelStrike,
        Reason::TakeoffAfterHeelStrike,
        Reason::AtRest,
        Reason::OutsideLimits,
        Reason::NoSolution,
        Reason::StepTooSteep,
        Reason::ArrivalTimeUnreachable,
        Reason::DistanceUnreachable,
        Reason::TargetUnreachable,
    ];

    /// The `snake_case` code callers match on.
    #[must_use]
    pub const fn code(self) -> &'static str {
        match self {
            Reason::NegativePushOff => "negative_push_off",
            Reason::FallsBack => "falls_back",
            Reason::TakeoffBeforeHeelStrike => "takeoff_before_heel_strike",
            Reason::TakeoffAfterHeelStrike => "takeoff_after_heel_strike",
            Reason::AtRest => "at_rest",
            Reason::OutsideLimits => "outside_limits",
            Reason::NoSolution => "no_solution",
            Reason::StepTooSteep => "step_too_steep",
            Reason::ArrivalTimeUnreachable => "arrival_time_unreachable",
            Reason::DistanceUnreachable => "distance_unreachable",
            Reason::TargetUnreachable => "target_unreachable",
        }
    }

    /// A one-line human description.
    #[must_use]
    pub const fn title(self) -> &'static str {
        match self {
            Reason::NegativePushOff => "The step needs a negative push-off",
            Reason::FallsBack => "The walker falls back before the next mid-stance",
            Reason::TakeoffBeforeHeelStrike => "The walker leaves the ground before heel-strike",
            Reason::TakeoffAfterHeelStrike => "The walker leaves the ground after heel-strike",
            Reason::AtRest => "The walker comes to rest",
            Reason::OutsideLimits => "No answer within the limits",
            Reason::NoSolution => "No solution",
            Reason::StepTooSteep => "The step is too steep for its half-angle",
            Reason::ArrivalTimeUnreachable => "The plan cannot arrive at the time asked",
            Reason::DistanceUnreachable => "The plan cannot cover the distance asked",
            Reason::TargetUnreachable => "No plan of that many steps reaches the target",
        }
    }
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.code())
    }
}

/// One of the three ground-force margins of a step (MODEL.md, "Ground-reaction constraints").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Margin {
    /// `1 − wᵢ²`, at mid-stance.
    Midstance,
    /// `cos θ − v⁻²`, just before heel-strike (Eqn 3).
    BeforeHeelStrike,
    /// `cos θ − v⁺²`, just after heel-strike (Eqn 7).
    AfterHeelStrike,
}

impl Margin {
    /// Every margin, in the order of a `ground_force` object.
    pub const ALL: [Margin; 3] = [
        Margin::Midstance,
        Margin::BeforeHeelStrike,
        Margin::AfterHeelStrike,
    ];

    /// The `snake_case` name, as in a `ground_force` object.
    #[must_use]
    pub const fn code(self) -> &'static str {
        match self {
            Margin::Midstance => "midstance",
            Margin::BeforeHeelStrike => "before_heel_strike",
            Margin::AfterHeelStrike => "after_heel_strike",
        }
    }
}

/// The step that was tried when no feasible one was found: its controls and margins, and
/// which margins fell short of what was required.
#[derive(Debug, Clone, PartialEq)]
pub struct Attempt {
    /// θ of the step tried.
    pub half_angle: f64,
    /// P of the step tried.
    pub push_off: f64,
    /// Its three ground-force margins.
    pub ground_force: GroundForce,
    /// The margins below the required minimum.
    pub failed_margins: Vec<Margin>,
}

/// What went wrong, for a human, and the step tried, for a program.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// One sentence, with the numbers that matter.
    pub detail: String,
    /// The step tried, when there was one.
    pub attempt: Option<Attempt>,
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.detail)
    }
}

/// Every way a solver call can fail. Nothing here panics; every function returns one of these.
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GaitError {
    /// An argument is outside its domain (NaN, infinite, negative, out of range).
    #[error("invalid {quantity}: {detail}")]
    InvalidInput {
        /// The argument's name, as in the API (`measured_speed`, `half_angle`, ...).
        quantity: &'static str,
        /// What it must be.
        detail: &'static str,
    },
    /// See [`Reason::NegativePushOff`].
    #[error("{0}")]
    NegativePushOff(Failure),
    /// See [`Reason::FallsBack`].
    #[error("{0}")]
    FallsBack(Failure),
    /// See [`Reason::TakeoffBeforeHeelStrike`].
    #[error("{0}")]
    TakeoffBeforeHeelStrike(Failure),
    /// See [`Reason::TakeoffAfterHeelStrike`].
    #[error("{0}")]
    TakeoffAfterHeelStrike(Failure),
    /// See [`Reason::AtRest`].
    #[error("{0}")]
    AtRest(Failure),
    /// See [`Reason::OutsideLimits`].
    #[error("{0}")]
    OutsideLimits(Failure),
    /// See [`Reason::NoSolution`].
    #[error("{0}")]
    NoSolution(Failure),
    /// See [`Reason::StepTooSteep`].
    #[error("{0}")]
    StepTooSteep(Failure),
    /// The computation was stopped before it finished: its [`Cancel`] token was cancelled or
    /// its deadline passed. Not a property of the input.
    #[error("the computation was cancelled")]
    Cancelled,
    /// See [`Reason::ArrivalTimeUnreachable`].
    #[error("{0}")]
    ArrivalTimeUnreachable(Failure),
    /// See [`Reason::DistanceUnreachable`].
    #[error("{0}")]
    DistanceUnreachable(Failure),
    /// See [`Reason::TargetUnreachable`].
    #[error("{0}")]
    TargetUnreachable(Failure),
}

impl GaitError {
    /// The error for `reason`, with a detail sentence and the step tried.
    #[must_use]
    pub fn physical(reason: Reason, detail: String, attempt: Option<Attempt>) -> Self {
        let failure = Failure { detail, attempt };
        match reason {
            Reason::NegativePushOff => GaitError::NegativePushOff(failure),
            Reason::FallsBack => GaitError::FallsBack(failure),
            Reason::TakeoffBeforeHeelStrike => GaitError::TakeoffBeforeHeelStrike(failure),
            Reason::TakeoffAfterHeelStrike => GaitError::TakeoffAfterHeelStrike(failure),
            Reason::AtRest => GaitError::AtRest(failure),
            Reason::OutsideLimits => GaitError::OutsideLimits(failure),
            Reason::NoSolution => GaitError::NoSolution(failure),
            Reason::StepTooSteep => GaitError::StepTooSteep(failure),
            Reason::ArrivalTimeUnreachable => GaitError::ArrivalTimeUnreachable(failure),
            Reason::DistanceUnreachable => GaitError::DistanceUnreachable(failure),
            Reason::TargetUnreachable => GaitError::TargetUnreachable(failure),
        }
    }

    /// A [`Reason::NoSolution`] error with no step tried.
    #[must_use]
    pub fn no_solution(detail: String) -> Self {
        Self::physical(Reason::NoSolution, detail, None)
    }

    /// The reason, for a physical failure; `None` for invalid input.
    #[must_use]
    pub fn reason(&self) -> Option<Reason> {
        Some(match self {
            GaitError::InvalidInput { .. } | GaitError::Cancelled => return None,
            GaitError::NegativePushOff(_) => Reason::NegativePushOff,
            GaitError::FallsBack(_) => Reason::FallsBack,
            GaitError::TakeoffBeforeHeelStrike(_) => Reason::TakeoffBeforeHeelStrike,
            GaitError::TakeoffAfterHeelStrike(_) => Reason::TakeoffAfterHeelStrike,
            GaitError::AtRest(_) => Reason::AtRest,
            GaitError::OutsideLimits(_) => Reason::OutsideLimits,
            GaitError::NoSolution(_) => Reason::NoSolution,
            GaitError::StepTooSteep(_) => Reason::StepTooSteep,
            GaitError::ArrivalTimeUnreachable(_) => Reason::ArrivalTimeUnreachable,
            GaitError::DistanceUnreachable(_) => Reason::DistanceUnreachable,
            GaitError::TargetUnreachable(_) => Reason::TargetUnreachable,
        })
    }

    /// The failure, for a physical failure; `None` for invalid input.
    #[must_use]
    pub fn failure(&self) -> Option<&Failure> {
        match self {
            GaitError::InvalidInput { .. } | GaitError::Cancelled => None,
            GaitError::NegativePushOff(f)
            | GaitError::FallsBack(f)
            | GaitError::TakeoffBeforeHeelStrike(f)
            | GaitError::TakeoffAfterHeelStrike(f)
            | GaitError::AtRest(f)
            | GaitError::OutsideLimits(f)
            | GaitError::NoSolution(f)
            | GaitError::StepTooSteep(f)
            | GaitError::ArrivalTimeUnreachable(f)
            | GaitError::DistanceUnreachable(f)
            | GaitError::TargetUnreachable(f) => Some(f),
        }
    }
}

/// `Ok(x)` when `x` is in (0, [`tol::INPUT_CEILING`]], else the error for `quantity`: the
/// domain of every speed, time and impulse a caller gives.
///
/// # Errors
/// [`GaitError::InvalidInput`] naming `quantity`.
pub fn positive(quantity: &'static str, x: f64) -> Result<f64, GaitError> {
    if x > 0.0 && x <= tol::INPUT_CEILING {
        Ok(x)
    } else {
        Err(GaitError::InvalidInput {
            quantity,
            detail: "must be a number in (0, 1e6]",
        })
    }
}

/// `Ok(θ)` when θ is a half-angle in [[`tol::MIN_HALF_ANGLE`], π/2), else the error for `quantity`.
///
/// # Errors
/// [`GaitError::InvalidInput`] naming `quantity`.
pub(crate) fn half_angle(quantity: &'static str, theta: f64) -> Result<f64, GaitError> {
    if (tol::MIN_HALF_ANGLE..std::f64::consts::FRAC_PI_2).contains(&theta) {
        Ok(theta)
    } else {
        Err(GaitError::InvalidInput {
            quantity,
            detail: "must be a half-angle in [1e-12, π/2) rad",
        })
    }
}

/// `Ok(w)` when w is a speed a step may aim at, in [[`tol::MIN_TARGET_SPEED`], 1e6].
///
/// # Errors
/// [`GaitError::InvalidInput`] naming `quantity`.
pub fn target(quantity: &'static str, w: f64) -> Result<f64, GaitError> {
    if (tol::MIN_TARGET_SPEED..=tol::INPUT_CEILING).contains(&w) {
        Ok(w)
    } else {
        Err(GaitError::InvalidInput {
            quantity,
            detail: "must be a number in [1e-6, 1e6] (below 1e-6 the walker is at rest: use the capture point)",
        })
    }
}

/// Actuator and safety limits on a step (MODEL.md, "Beyond one step"). Every field is optional.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Limits {
    max_push_off: Option<f64>,
    min_half_angle: Option<f64>,
    max_half_angle: Option<f64>,
    min_ground_force: Option<f64>,
}

impl Limits {
    /// No limits beyond the physics.
    pub const NONE: Limits = Limits {
        max_push_off: None,
        min_half_angle: None,
        max_half_angle: None,
        min_ground_force: None,
    };

    /// Validated limits: `max_push_off ≥ 0`; half-angles in [0, π/2) with min ≤ max;
    /// `min_ground_force` in [0, 1) (a margin never exceeds 1).
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] naming the first field out of its domain.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Limits;
    /// assert!(Limits::new(Some(0.3), Some(0.1), Some(0.5), Some(0.05)).is_ok());
    /// assert!(Limits::new(None, Some(0.5), Some(0.1), None).is_err());
    /// assert!(Limits::new(Some(-1.0), None, None, None).is_err());
    /// ```
    pub fn new(
        max_push_off: Option<f64>,
        min_half_angle: Option<f64>,
        max_half_angle: Option<f64>,
        min_ground_force: Option<f64>,
    ) -> Result<Self, GaitError> {
        let bad = |quantity, detail| Err(GaitError::InvalidInput { quantity, detail });
        if let Some(p) = max_push_off
            && !(p.is_finite() && p >= 0.0)
        {
            return bad("max_push_off", "must be a finite number of at least 0");
        }
        let angle_ok = |t: f64| t.is_finite() && (0.0..std::f64::consts::FRAC_PI_2).contains(&t);
        if let Some(t) = min_half_angle
            && !angle_ok(t)
        {
            return bad("min_half_angle", "must be a half-angle in [0, π/2) rad");
        }
        if let Some(t) = max_half_angle
            && !(angle_ok(t) && t > 0.0)
        {
            return bad("max_half_angle", "must be a half-angle in (0, π/2) rad");
        }
        if let (Some(lo), Some(hi)) = (min_half_angle, max_half_angle)
            && lo > hi
        {
            return bad("min_half_angle", "must not exceed max_half_angle");
        }
        if let Some(f) = min_ground_force
            && !(f.is_finite() && (0.0..1.0).contains(&f))
        {
            return bad("min_ground_force", "must be a finite number in [0, 1)");
        }
        Ok(Limits {
            max_push_off,
            min_half_angle,
            max_half_angle,
            min_ground_force,
        })
    }

    /// The largest push-off allowed, if limited.
    #[must_use]
    pub fn max_push_off(&self) -> Option<f64> {
        self.max_push_off
    }
    /// The smallest half-angle allowed, if limited.
    #[must_use]
    pub fn min_half_angle(&self) -> Option<f64> {
        self.min_half_angle
    }
    /// The largest half-angle allowed, if limited.
    #[must_use]
    pub fn max_half_angle(&self) -> Option<f64> {
        self.max_half_angle
    }
    /// The caller's minimum ground-force margin, if any.
    #[must_use]
    pub fn min_ground_force(&self) -> Option<f64> {
        self.min_ground_force
    }
    /// The margin every force check requires: the caller's minimum, and never less than
    /// [`tol::FORCE_FLOOR`].
    #[must_use]
    pub fn required_margin(&self) -> f64 {
        self.min_ground_force.unwrap_or(0.0).max(tol::FORCE_FLOOR)
    }
    /// The half-angle range the limits allow, `[min, max]` (defaults 0 and π/2).
    #[must_use]
    pub fn half_angle_range(&self) -> (f64, f64) {
        (
            self.min_half_angle.unwrap_or(0.0),
            self.max_half_angle.unwrap_or(std::f64::consts::FRAC_PI_2),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn max_feasible_half_angle_is_arccos_two_thirds() {
        assert_eq!(MAX_FEASIBLE_HALF_ANGLE, (2.0f64 / 3.0).acos());
    }

    #[test]
    fn rf_series_factor_is_carlsons_bound() {
        let want = (3.0 * f64::EPSILON).powf(-1.0 / 8.0);
        assert!((tol::RF_SERIES_FACTOR - want).abs() < 1e-9 * want);
    }

    #[test]
    fn every_reason_has_a_distinct_code() {
        let codes: std::collections::HashSet<_> = Reason::ALL.iter().map(|r| r.code()).collect();
        assert_eq!(codes.len(), Reason::ALL.len());
    }
}
