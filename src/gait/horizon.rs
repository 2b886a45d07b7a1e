//! N-step plans: the least energy over known terrain, on time and over a given distance
//! (MODEL.md, "N-step plans"; PRODUCT.md, "Terrain and optimal plans").
//!
//! # Problem
//! From a measured mid-stance speed w₀ = wᵢ, take N steps (N ≤ [`MAX_HORIZON`]) over the step
//! heights h₁…h_N (a [`Ground`] per step; level past the list) and end at the target speed w_N.
//! Choose the intermediate speeds w₁…w_{N−1} and, when the step length is free, every half-angle
//! θₖ, to minimise
//!
//! `J = Σ Pₖ²/2` ([`HorizonObjective::LeastWork`]) or `J = Σ Pₖ²/2 + c Σ Tₖ`
//! ([`HorizonObjective::EnergyTime`]),
//!
//! subject to `Σ Tₖ = arrival_time` (optional), `Σ Dₖ = distance` (optional, D = 2 sin θ cos δ),
//! every step within the [`Limits`]: 0 ≤ Pₖ ≤ max_push_off, θ in [min_half_angle,
//! max_half_angle], every ground-force margin at least the required one.
//!
//! # The step length
//! `min_half_angle == max_half_angle` fixes θ on every step (the step length then is what it
//! is: a `distance` must equal Σ 2 sin θ cos δₖ, or the plan is refused). Otherwise θₖ are free.
//! Least work then drifts to ever shorter steps (short steps lose little at heel-strike), so a
//! plan with θ free needs something that stops the drift: a `distance`, or a `min_half_angle`
//! above 0 (a "step-length bound": the default `Limits` have none, their lower half-angle is 0).
//! Without either [`HorizonSpec::new`] refuses the plan.
//!
//! # Method
//! The state is one number, so the plan is a shortest path over the intermediate speeds.
//! For fixed θ the step from wₖ to wₖ₊₁ has a closed-form push-off (MODEL.md):
//!
//! `v⁻ = √(wₖ² + 4 sin²((θ−δ)/2))`, `v⁺ = √(wₖ₊₁² + 4 sin²((θ+δ)/2))`,
//! `P = (v⁺ − v⁻ cos 2θ) / sin 2θ`, `T = T½(wₖ, θ−δ) + T½(wₖ₊₁, θ+δ)`,
//!
//! and with fixed θ every ground-force margin depends on one speed only, so only P's bounds
//! couple neighbours.
//! 1. **Dynamic programming** over [`DP_GRID`] speeds per intermediate node (evenly spaced up
//!    to the node's own force bound) with the step cost `P²/2 + λ T`. The time constraint enters
//!    through the multiplier λ: Σ T of the DP's path does not increase with λ, so a bracketed
//!    search on λ (regula falsi with the Illinois rule, on a coarse grid of [`DP_COARSE_GRID`]
//!    speeds that are every third of the fine grid's and share its tables, then one fine DP at
//!    the λ found) finds the path whose time is nearest `arrival_time`. Each DP step's half-step
//!    times are tabulated per speed (T = T½(wₖ, θ−δ) + T½(wₖ₊₁, θ+δ) separates), so a
//!    transition costs a subtraction and a square. The fastest and slowest
//!    paths (costs ±T alone) bound the arrival times the terrain allows within the limits.
//!    With θ free the DP runs at the uniform step length that covers the distance (or at the
//!    lower half-angle bound without one), and Newton frees θ.
//! 2. **Newton on the optimality (KKT) conditions**. The Lagrangian
//!    `L = J + λ(Σ T − arrival_time) + μ(Σ D − distance) + Σ νᶜ gᶜ` (gᶜ ≥ 0 the active step
//!    constraints) is a sum of terms each coupling (wₖ, θₖ, wₖ₊₁) only, so its Hessian in the
//!    speeds is tridiagonal once each θₖ is eliminated (a scalar Schur complement per step);
//!    the multipliers border it. Each Newton step solves the tridiagonal system (Thomas
//!    algorithm) for the gradient and for each border, then a small dense system for the
//!    multipliers' steps. Second derivatives are exact: forward-mode jets with Hessians, and
//!    for T½ the closed forms `∂T½/∂φ = 1/v`, `∂²T½/∂φ² = −sin φ/v³`, `∂²T½/∂w∂φ = −w/v³`,
//!    `∂T½/∂w = −w J` with `J = (2s/3)(3/(w² c v) − s² R_D(v², w², w²c²))` (s, c = sin, cos of
//!    φ/2; the R_D sum rule), and `∂²T½/∂w² = (sin φ/v³ − T½/4 + (1 + 3w²/4) J)/(1 + w²/4)`
//!    (a recurrence for ∫(w² + 4 sin²(x/2))^{−5/2}). Inequalities are handled by an active set:
//!    a step that would leave the feasible set is cut at the boundary and the blocking
//!    constraint (P = 0, P = max_push_off, a force margin, a half-angle bound) made active; an
//!    active constraint whose multiplier has the wrong sign at convergence is released.
//!    Iteration stops at a KKT residual of [`KKT_TOL`]; where rounding stops it improving
//!    first, a residual up to [`KKT_ACCEPT`] is accepted. The answer reports the residual and
//!    which of the two it met ([`Optimality::kkt_tolerance`]); above that the plan is refused.
//! 3. The answer is built by the library's own step map ([`take_step_on`]): each step's P is
//!    recomputed from the speed the previous step really reached, so the steps chain exactly.
//!
//! # Optimality
//! What is global and what is local, exactly: for a fixed step length the DP is the exact
//! minimum over its grid of speeds of `J + λ Σ T` at the λ the search found, the path whose
//! time is nearest `arrival_time` among the DP's paths; the Newton refinement then meets the
//! constraints exactly and is a local optimum (a KKT point) near that path. So the plan is the
//! global optimum up to the grid's resolution in speed (a basin narrower than the spacing can be
//! missed) wherever the constrained optimum is also a minimiser of the Lagrangian at its λ
//! (true when Σ T(λ) passes the arrival time continuously, as on the benches' curbs; a jump of
//! Σ T across the arrival time would leave a gap the DP's paths do not see). With θ free the
//! DP's grid is over speeds at a uniform step length only, and θ is freed by Newton: global in
//! the speeds, local in the step lengths. [`Optimality`] reports the grid (points and spacing),
//! the final KKT residual and the tolerance met; the tests compare against brute force on small
//! horizons (2 steps with θ free, 3 and 4 with θ fixed, against a push-off limit, and 3 steps
//! with θ free over a curb).
//!
//! # Anticipation and reaction
//! [`plan_reactive`] walks with the nominal controls (θ₀, P₀) until it has taken the first
//! non-level step (it does not see it coming), then plans optimally over the steps left with
//! the time and distance left. The answer has the same shape, so totals compare.

// The kernels index several arrays by the same step or node: the loops mirror the formulas.
#![allow(clippy::needless_range_loop)]

use super::family::snap;
use super::numeric::{brent, rf_rd};
use super::step::too_steep;
use super::terrain::Ground;
use super::{
    GaitError, Limits, MAX_FEASIBLE_HALF_ANGLE, Reason, SteadyGait, Step, positive,
    required_push_off_on, take_step_on, target, tol,
};

/// The longest horizon a plan may ask for: 200 steps (a DP of 200 × 48² transitions per
/// multiplier; the 100-step bench plans in about 2 ms, so 200 steps take milliseconds, far
/// below the heavy routes' time limit).
pub const MAX_HORIZON: usize = 200;

/// Speeds per intermediate node in the dynamic programme.
pub const DP_GRID: usize = 48;

/// The KKT residual (largest of |∂L/∂x| over the free variables and |constraint|) at which
/// Newton stops: machine level for quantities of order 1 summed over a few hundred steps.
pub const KKT_TOL: f64 = 1e-12;

/// A residual Newton may stop at when it no longer improves (rounding); above it the plan is
/// refused as not converged.
pub const KKT_ACCEPT: f64 = 1e-9;

/// Newton iterations (each active-set change counts one).
const NEWTON_MAX_ITERATIONS: usize = 80;

/// Halvings of a Newton step before it is given up as infeasible.
const STEP_HALVINGS: usize = 50;

/// Speeds per intermediate node in the coarse dynamic programme of the search on the time
/// multiplier: every third of the fine grid's (whose tables it shares).
pub const DP_COARSE_GRID: usize = 16;

const _: () = assert!(DP_GRID.is_multiple_of(DP_COARSE_GRID));

/// Evaluations of the DP in each phase (bracketing, regula falsi) of the search on the time
/// multiplier.
const MULTIPLIER_SEARCH_ITERATIONS: usize = 24;

/// The first multiplier tried when bracketing (then ×4 each time).
const MULTIPLIER_START: f64 = 1e-2;

/// The bisection on the multiplier stops at this relative width: the DP's Σ T is piecewise
/// constant in λ and Newton corrects the rest.
const MULTIPLIER_REL_TOL: f64 = 1e-3;

/// A multiplier estimate of an active constraint counts as of the wrong sign only beyond this
/// (rounding of a constraint that is just active).
const MULTIPLIER_SIGN_TOL: f64 = 1e-10;

/// How far inside [0, max_push_off] an active push-off bound is held, so that the push-off
/// the answer's step map recomputes (which differs by rounding, ~1e-15) stays within it.
const PUSH_OFF_CLEARANCE: f64 = 1e-13;

/// How far inside the ground's steepness bound |δ| < θ a free half-angle must stay
/// (relative): at the bound the step degenerates.
const STEEPNESS_CLEARANCE: f64 = 1e-6;

/// What a plan minimises.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum HorizonObjective {
    /// The push-off work Σ Pₖ²/2.
    #[default]
    LeastWork,
    /// Σ Pₖ²/2 + `time_cost` · Σ Tₖ (with a fixed arrival time the second term is a constant).
    EnergyTime {
        /// The cost of a unit of (non-dimensional) time, ≥ 0, in units of M g ℓ.
        time_cost: f64,
    },
}

/// A plan's request as given (not yet validated): see [`HorizonSpec::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct HorizonInput {
    /// wᵢ, the measured mid-stance speed.
    pub start_speed: f64,
    /// N, the number of steps.
    pub horizon: usize,
    /// The ground of each step (at most N entries; level past the list).
    pub terrain: Vec<Ground>,
    /// The speed after the last step (the caller's default: the nominal w₀).
    pub target_speed: f64,
    /// Σ Tₖ, if the plan must arrive on time.
    pub arrival_time: Option<f64>,
    /// Σ Dₖ (horizontal), if the plan must cover a distance.
    pub distance: Option<f64>,
    /// What to minimise.
    pub objective: HorizonObjective,
    /// Actuator and safety limits on every step.
    pub limits: Limits,
}

impl HorizonInput {
    /// A request with level ground, no time or distance, least work and no limits.
    #[must_use]
    pub fn new(start_speed: f64, horizon: usize, target_speed: f64) -> Self {
        HorizonInput {
            start_speed,
            horizon,
            terrain: Vec::new(),
            target_speed,
            arrival_time: None,
            distance: None,
            objective: HorizonObjective::LeastWork,
            limits: Limits::NONE,
        }
    }
}

/// A validated plan request ([`HorizonSpec::new`]).
#[derive(Debug, Clone, PartialEq)]
pub struct HorizonSpec {
    start: f64,
    target: f64,
    terrain: Vec<Ground>,
    arrival_time: Option<f64>,
    distance: Option<f64>,
    time_cost: f64,
    objective: HorizonObjective,
    limits: Limits,
    /// θ of every step when the limits fix it.
    fixed_theta: Option<f64>,
}

impl HorizonSpec {
    /// Validates a request.
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] naming the field: `measured_speed` outside (0, 1e6],
    /// `horizon` outside 1..=[`MAX_HORIZON`], `terrain` longer than the horizon, `target_speed`
    /// outside [1e-6, 1e6], `arrival_time` or `distance` outside (0, 1e6], `time_cost` not in
    /// [0, 1e6]; `min_half_angle` of 0 when it fixes the step length; and `distance` when the
    /// step length is free with neither a distance nor a `min_half_angle` above 0 (see the
    /// module's "The step length").
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::horizon::{HorizonInput, HorizonSpec};
    /// use compass_gait::gait::Limits;
    /// let mut input = HorizonInput::new(0.37, 15, 0.37);
    /// // θ free and nothing to stop least work drifting to ever shorter steps: refused.
    /// assert!(HorizonSpec::new(input.clone()).is_err());
    /// input.limits = Limits::new(None, Some(0.3754), Some(0.3754), None).unwrap();
    /// assert!(HorizonSpec::new(input).is_ok());
    /// ```
    pub fn new(input: HorizonInput) -> Result<Self, GaitError> {
        let bad = |quantity, detail| Err(GaitError::InvalidInput { quantity, detail });
        let start = positive("measured_speed", input.start_speed)?;
        if !(1..=MAX_HORIZON).contains(&input.horizon) {
            return bad("horizon", "must be an integer in [1, 200]");
        }
        if input.terrain.len() > input.horizon {
            return bad("terrain", "must have at most `horizon` entries");
        }
        let target = target("target_speed", input.target_speed)?;
        let arrival_time = input
            .arrival_time
            .map(|t| positive("arrival_time", t))
            .transpose()?;
        let distance = input
            .distance
            .map(|d| positive("distance", d))
            .transpose()?;
        let time_cost = match input.objective {
            HorizonObjective::LeastWork => 0.0,
            HorizonObjective::EnergyTime { time_cost } => {
                if !(0.0..=tol::INPUT_CEILING).contains(&time_cost) {
                    return bad("time_cost", "must be a number in [0, 1e6]");
                }
                time_cost
            }
        };
        let limits = input.limits;
        let fixed_theta = match (limits.min_half_angle(), limits.max_half_angle()) {
            (Some(lo), Some(hi)) if lo == hi => {
                if lo < tol::MIN_HALF_ANGLE {
                    return bad(
                        "min_half_angle",
                        "must be at least 1e-12 rad when it fixes the step length",
                    );
                }
                Some(lo)
            }
            _ => None,
        };
        if fixed_theta.is_none() && distance.is_none() && !(limits.min_half_angle() > Some(0.0)) {
            return bad(
                "distance",
                "is required when the step length is free (or a min_half_angle above 0): least work drifts to ever shorter steps",
            );
        }
        let mut terrain = input.terrain;
        terrain.resize(input.horizon, Ground::LEVEL);
        Ok(HorizonSpec {
            start,
            target,
            terrain,
            arrival_time,
            distance,
            time_cost,
            objective: input.objective,
            limits,
            fixed_theta,
        })
    }

    /// N.
    #[must_use]
    pub fn horizon(&self) -> usize {
        self.terrain.len()
    }

    /// The ground of every step (N entries).
    #[must_use]
    pub fn terrain(&self) -> &[Ground] {
        &self.terrain
    }

    /// θ of every step, when the limits fix the step length.
    #[must_use]
    pub fn fixed_half_angle(&self) -> Option<f64> {
        self.fixed_theta
    }
}

/// The books of a whole plan.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Totals {
    /// Σ Pₖ²/2.
    pub push_off_work: f64,
    /// Σ Cₖ.
    pub collision_loss: f64,
    /// Σ hₖ.
    pub height_gain: f64,
    /// Σ Tₖ.
    pub time: f64,
    /// Σ Dₖ (horizontal).
    pub distance: f64,
}

/// How far the plan's steps are from what was asked (the plan's value minus the request's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Residuals {
    /// Σ Tₖ − arrival_time, when one was asked for.
    pub time: Option<f64>,
    /// Σ Dₖ − distance, when one was asked for.
    pub distance: Option<f64>,
    /// The last step's next speed minus the target.
    pub final_speed: f64,
}

/// How close the plan is to optimal (see the module's "Optimality").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Optimality {
    /// Speeds per intermediate node of the global search.
    pub grid_points: usize,
    /// Their largest spacing: the global search's resolution in speed.
    pub grid_spacing: f64,
    /// The largest KKT residual at the answer (|∂L/∂x| over the free variables, |constraint|).
    pub kkt_residual: f64,
    /// The tolerance it met: [`KKT_TOL`], or [`KKT_ACCEPT`] when Newton stopped improving
    /// (rounding) between the two; a plan above [`KKT_ACCEPT`] is refused, not answered.
    pub kkt_tolerance: f64,
    /// Newton iterations taken.
    pub newton_iterations: usize,
    /// Step constraints active at the answer (P on a bound, a margin at its minimum, θ on a
    /// bound).
    pub active_constraints: usize,
}

/// The Lagrange multipliers of the plan's constraints, with
/// `L = J + λ(Σ T − arrival_time) + μ(Σ D − distance)`: so dJ/d(arrival_time) = −λ and
/// dJ/d(distance) = −μ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Multipliers {
    /// λ, when an arrival time was asked for.
    pub time: Option<f64>,
    /// μ, when a distance was asked for with the step length free.
    pub distance: Option<f64>,
}

/// An N-step plan.
#[derive(Debug, Clone, PartialEq)]
pub struct HorizonPlan {
    /// The steps, chained: each starts at the speed the previous one reached.
    pub steps: Vec<Step>,
    /// The books of the whole plan.
    pub totals: Totals,
    /// How far from what was asked.
    pub residuals: Residuals,
    /// How close to optimal.
    pub optimality: Optimality,
    /// The multipliers.
    pub multipliers: Multipliers,
    /// What the plan minimised.
    pub objective: HorizonObjective,
}

impl HorizonPlan {
    /// The objective's value: Σ P²/2, plus time_cost · Σ T for [`HorizonObjective::EnergyTime`].
    #[must_use]
    pub fn cost(&self) -> f64 {
        match self.objective {
            HorizonObjective::LeastWork => self.totals.push_off_work,
            HorizonObjective::EnergyTime { time_cost } => {
                self.totals.push_off_work + time_cost * self.totals.time
            }
        }
    }
}

/// The least-energy N-step plan (see the module docs for the method).
///
/// # Errors
/// [`Reason::StepTooSteep`] when a step's ground is too steep for a fixed half-angle (or for
/// every allowed one); [`Reason::DistanceUnreachable`] when the distance cannot be covered
/// within the half-angle limits (or differs from what a fixed step length covers);
/// [`Reason::TargetUnreachable`] when no chain of feasible steps reaches the target in N
/// steps; [`Reason::ArrivalTimeUnreachable`] when the arrival time is shorter than the fastest
/// or longer than the slowest such chain; [`Reason::NoSolution`] when the refinement does not
/// converge.
///
/// # Examples
/// ```
/// use compass_gait::gait::horizon::{plan_horizon, HorizonInput, HorizonSpec};
/// use compass_gait::gait::{figures::paper_nominal, Ground, Limits};
/// let g = paper_nominal().unwrap();
/// let mut input = HorizonInput::new(g.midstance_speed, 6, g.midstance_speed);
/// input.terrain = vec![Ground::LEVEL, Ground::LEVEL, Ground::step(0.05).unwrap()];
/// input.arrival_time = Some(6.0 * g.step_time);
/// input.limits = Limits::new(None, Some(g.half_angle), Some(g.half_angle), None).unwrap();
/// let plan = plan_horizon(&HorizonSpec::new(input).unwrap()).unwrap();
/// assert!(plan.residuals.time.unwrap().abs() < 1e-9);
/// // It speeds up before the curb.
/// assert!(plan.steps[2].measured_speed > g.midstance_speed);
/// ```
pub fn plan_horizon(spec: &HorizonSpec) -> Result<HorizonPlan, GaitError> {
    let n = spec.horizon();
    let bounds = theta_bounds(spec)?;
    let (thetas, at_bound) = initial_half_angles(spec, &bounds)?;
    let fine = Tables::new(spec, &thetas, DP_GRID);
    let coarse = fine.every(DP_GRID / DP_COARSE_GRID);
    let (path, lambda, refusal) = global_search(spec, &coarse, &fine)?;
    let mut state = State {
        w: path,
        th: thetas,
        free_th: (0..n)
            .map(|k| spec.fixed_theta.is_none() && !at_bound[k])
            .collect(),
        lower_th: at_bound,
        y_t: spec.arrival_time.map(|_| lambda - spec.time_cost),
        y_d: None,
        active: Vec::new(),
    };
    if !lambda.is_finite() && spec.arrival_time.is_some() {
        state.y_t = Some(estimate_time_multiplier(spec, &state));
    }
    if spec.fixed_theta.is_none() && spec.distance.is_some() {
        state.y_d = Some(estimate_distance_multiplier(spec, &state));
    }
    let refined = refine(spec, &bounds, &mut state).and_then(|r| Ok((r, chain(spec, &state)?)));
    let (report, steps) = match (refined, refusal) {
        (Ok(done), _) => done,
        (Err(_), Some(refusal)) => return Err(refusal),
        (Err(e), None) => return Err(e),
    };
    Ok(assemble(
        spec,
        steps,
        Optimality {
            grid_points: DP_GRID,
            grid_spacing: fine.spacing,
            kkt_residual: report.residual,
            kkt_tolerance: if report.residual <= KKT_TOL {
                KKT_TOL
            } else {
                KKT_ACCEPT
            },
            newton_iterations: report.iterations,
            active_constraints: state.active.len()
                + (0..n)
                    .filter(|&k| spec.fixed_theta.is_none() && !state.free_th[k])
                    .count(),
        },
        Multipliers {
            time: state.y_t,
            distance: state.y_d,
        },
    ))
}

/// The plan of a walker that does not anticipate: nominal controls (θ₀, P₀ of `nominal`) up
/// to and including the first non-level step, then [`plan_horizon`] over the steps left with
/// the time and distance left. Over level ground there is nothing to react to: it is
/// [`plan_horizon`].
///
/// # Errors
/// As [`plan_horizon`]; a nominal step that is infeasible on its ground is its step error;
/// [`Reason::TargetUnreachable`] when the first non-level step is the last (no step is left to
/// reach the target), [`Reason::ArrivalTimeUnreachable`] or [`Reason::DistanceUnreachable`]
/// when the nominal steps already took longer or went further than asked.
pub fn plan_reactive(spec: &HorizonSpec, nominal: &SteadyGait) -> Result<HorizonPlan, GaitError> {
    let Some(first) = spec.terrain.iter().position(|g| !g.is_level()) else {
        return plan_horizon(spec);
    };
    let mut steps = Vec::with_capacity(spec.horizon());
    let mut w = spec.start;
    for ground in &spec.terrain[..=first] {
        let s = take_step_on(
            w,
            nominal.half_angle,
            nominal.push_off,
            ground,
            &spec.limits,
        )?;
        w = s.next_speed;
        steps.push(s);
    }
    let left = spec.horizon() - first - 1;
    if left == 0 {
        return Err(GaitError::physical(
            Reason::TargetUnreachable,
            format!(
                "the first non-level step is the last of the {} steps: none is left to reach the target {}",
                spec.horizon(),
                spec.target
            ),
            None,
        ));
    }
    let spent_time: f64 = steps.iter().map(|s| s.step_time).sum();
    let spent_distance: f64 = steps.iter().map(|s| s.step_length).sum();
    let arrival_time = match spec.arrival_time {
        Some(t) if t - spent_time <= 0.0 => {
            return Err(GaitError::physical(
                Reason::ArrivalTimeUnreachable,
                format!(
                    "the nominal steps up to the first non-level one take {spent_time}, beyond the arrival time {t}"
                ),
                None,
            ));
        }
        other => other.map(|t| t - spent_time),
    };
    let distance = match spec.distance {
        Some(d) if d - spent_distance <= 0.0 => {
            return Err(GaitError::physical(
                Reason::DistanceUnreachable,
                format!(
                    "the nominal steps up to the first non-level one cover {spent_distance}, beyond the distance {d}"
                ),
                None,
            ));
        }
        other => other.map(|d| d - spent_distance),
    };
    let rest = HorizonSpec::new(HorizonInput {
        start_speed: w,
        horizon: left,
        terrain: spec.terrain[first + 1..].to_vec(),
        target_speed: spec.target,
        arrival_time,
        distance,
        objective: spec.objective,
        limits: spec.limits,
    })?;
    let tail = plan_horizon(&rest)?;
    steps.extend(tail.steps);
    Ok(assemble(spec, steps, tail.optimality, tail.multipliers))
}

/// The plan's answer from its chained steps.
fn assemble(
    spec: &HorizonSpec,
    steps: Vec<Step>,
    optimality: Optimality,
    multipliers: Multipliers,
) -> HorizonPlan {
    let mut totals = Totals::default();
    for s in &steps {
        totals.push_off_work += s.energy.push_off_work;
        totals.collision_loss += s.energy.collision_loss;
        totals.height_gain += s.energy.height_gain;
        totals.time += s.step_time;
        totals.distance += s.step_length;
    }
    let last = steps.last().map_or(spec.start, |s| s.next_speed);
    HorizonPlan {
        residuals: Residuals {
            time: spec.arrival_time.map(|t| totals.time - t),
            distance: spec.distance.map(|d| totals.distance - d),
            final_speed: last - spec.target,
        },
        steps,
        totals,
        optimality,
        multipliers,
        objective: spec.objective,
    }
}

// ---------------------------------------------------------------------------------------------
// Jets: values with exact gradients and Hessians in the three variables of a step.

/// A value with its gradient and Hessian in (wₖ, θₖ, wₖ₊₁), forward mode.
#[derive(Debug, Clone, Copy)]
struct Jet {
    v: f64,
    g: [f64; 3],
    h: [[f64; 3]; 3],
}

impl Jet {
    const fn cst(v: f64) -> Jet {
        Jet {
            v,
            g: [0.0; 3],
            h: [[0.0; 3]; 3],
        }
    }

    fn var(v: f64, i: usize) -> Jet {
        let mut j = Jet::cst(v);
        j.g[i] = 1.0;
        j
    }

    /// f(self) from f, f′, f″ at self's value (the chain rule).
    fn map(self, f: f64, d1: f64, d2: f64) -> Jet {
        let mut out = Jet::cst(f);
        for i in 0..3 {
            out.g[i] = d1 * self.g[i];
            for j in 0..3 {
                out.h[i][j] = d1 * self.h[i][j] + d2 * self.g[i] * self.g[j];
            }
        }
        out
    }

    /// f(self, o) from f, its partials (f_a, f_b) and (f_aa, f_ab, f_bb).
    fn map2(self, o: Jet, f: f64, d: [f64; 2], dd: [f64; 3]) -> Jet {
        let mut out = Jet::cst(f);
        for i in 0..3 {
            out.g[i] = d[0] * self.g[i] + d[1] * o.g[i];
            for j in 0..3 {
                out.h[i][j] = d[0] * self.h[i][j]
                    + d[1] * o.h[i][j]
                    + dd[0] * self.g[i] * self.g[j]
                    + dd[1] * (self.g[i] * o.g[j] + o.g[i] * self.g[j])
                    + dd[2] * o.g[i] * o.g[j];
            }
        }
        out
    }

    fn lin(self, a: f64, o: Jet, b: f64) -> Jet {
        let mut out = Jet::cst(a * self.v + b * o.v);
        for i in 0..3 {
            out.g[i] = a * self.g[i] + b * o.g[i];
            for j in 0..3 {
                out.h[i][j] = a * self.h[i][j] + b * o.h[i][j];
            }
        }
        out
    }

    fn add(self, o: Jet) -> Jet {
        self.lin(1.0, o, 1.0)
    }

    fn sub(self, o: Jet) -> Jet {
        self.lin(1.0, o, -1.0)
    }

    fn scale(self, c: f64) -> Jet {
        self.lin(c, Jet::cst(0.0), 0.0)
    }

    fn mul(self, o: Jet) -> Jet {
        self.map2(o, self.v * o.v, [o.v, self.v], [0.0, 1.0, 0.0])
    }

    fn div(self, o: Jet) -> Jet {
        let r = 1.0 / o.v;
        self.map2(
            o,
            self.v * r,
            [r, -self.v * r * r],
            [0.0, -r * r, 2.0 * self.v * r * r * r],
        )
    }

    fn sqrt(self) -> Jet {
        let s = self.v.sqrt();
        self.map(s, 0.5 / s, -0.25 / (s * self.v))
    }

    fn sin(self) -> Jet {
        let (s, c) = self.v.sin_cos();
        self.map(s, c, -s)
    }

    fn cos(self) -> Jet {
        let (s, c) = self.v.sin_cos();
        self.map(c, -s, -c)
    }

    /// 4 sin²(φ/2) = 2(1 − cos φ), accurate for small φ.
    fn rise(self) -> Jet {
        let (s, c) = self.v.sin_cos();
        let h = (0.5 * self.v).sin();
        self.map(4.0 * h * h, 2.0 * s, 2.0 * c)
    }
}

/// T½(w, φ) with its first and second partials in (w, φ) (see the module's "Method").
fn half_step_partials(w: f64, phi: f64) -> Option<(f64, [f64; 2], [f64; 3])> {
    if !(w > 0.0 && phi > 0.0 && w.is_finite() && phi < std::f64::consts::PI) {
        return None;
    }
    let (s, c) = (0.5 * phi).sin_cos();
    let w2 = w * w;
    let v2 = w2 + 4.0 * s * s;
    let v = v2.sqrt();
    let (rf, rd) = rf_rd(v2, w2, w2 * c * c)?;
    let t = 2.0 * s * rf;
    let j = (2.0 * s / 3.0) * (3.0 / (w2 * c * v) - s * s * rd);
    let sin_phi = phi.sin();
    let v3 = v2 * v;
    let t_ww = (sin_phi / v3 - 0.25 * t + (1.0 + 0.75 * w2) * j) / (1.0 + 0.25 * w2);
    let out = (t, [-w * j, 1.0 / v], [t_ww, -w / v3, -sin_phi / v3]);
    (out.0.is_finite() && t_ww.is_finite()).then_some(out)
}

/// One step's quantities as jets in (wₖ, θₖ, wₖ₊₁).
#[derive(Debug, Clone, Copy)]
struct Local {
    /// P.
    p: Jet,
    /// T.
    t: Jet,
    /// D, horizontal.
    d: Jet,
    /// cos(θ − δ) − v⁻².
    before: Jet,
    /// cos(θ + δ) − v⁺².
    after: Jet,
}

/// The step from `w0` to `w1` with half-angle `theta` on `ground`; `None` when it does not
/// exist (too steep, a speed not positive, numbers out of range).
fn local(w0: f64, theta: f64, w1: f64, ground: &Ground) -> Option<Local> {
    if !(w0 > 0.0 && w1 > 0.0 && theta > 0.0 && theta < std::f64::consts::FRAC_PI_2) {
        return None;
    }
    let (a0, th, a1) = (Jet::var(w0, 0), Jet::var(theta, 1), Jet::var(w1, 2));
    let sin_th = th.sin();
    let (delta, cos_delta) = if let Some(h) = ground.step_height().filter(|&h| h != 0.0) {
        let two_sin = sin_th.scale(2.0);
        let sigma = Jet::cst(h).div(two_sin);
        let q = 1.0 - sigma.v * sigma.v;
        if !(q > 0.0) {
            return None;
        }
        let delta = sigma.map(sigma.v.asin(), 1.0 / q.sqrt(), sigma.v / (q * q.sqrt()));
        let cos_delta = Jet::cst(1.0).sub(sigma.mul(sigma)).sqrt();
        (delta, cos_delta)
    } else {
        let g = ground.slope_angle().unwrap_or(0.0);
        (Jet::cst(g), Jet::cst(g.cos()))
    };
    let before_angle = th.sub(delta);
    let after_angle = th.add(delta);
    if !(before_angle.v > 0.0 && after_angle.v > 0.0) {
        return None;
    }
    let v_minus2 = a0.mul(a0).add(before_angle.rise());
    let v_plus2 = a1.mul(a1).add(after_angle.rise());
    let (v_minus, v_plus) = (v_minus2.sqrt(), v_plus2.sqrt());
    let two_th = th.scale(2.0);
    let p = v_plus.sub(v_minus.mul(two_th.cos())).div(two_th.sin());
    let (t0, d0, dd0) = half_step_partials(w0, before_angle.v)?;
    let (t1, d1, dd1) = half_step_partials(w1, after_angle.v)?;
    let t = a0
        .map2(before_angle, t0, d0, dd0)
        .add(a1.map2(after_angle, t1, d1, dd1));
    let d = sin_th.mul(cos_delta).scale(2.0);
    let before = before_angle.cos().sub(v_minus2);
    let after = after_angle.cos().sub(v_plus2);
    [p.v, t.v, d.v, before.v, after.v]
        .iter()
        .all(|x| x.is_finite())
        .then_some(Local {
            p,
            t,
            d,
            before,
            after,
        })
}

// ---------------------------------------------------------------------------------------------
// Half-angles: bounds and the starting point.

/// The half-angle range of each step: the limits', inside the ground's steepness bound and
/// below arccos(2/3).
struct Bounds {
    lo: Vec<f64>,
    hi: f64,
}

fn theta_bounds(spec: &HorizonSpec) -> Result<Bounds, GaitError> {
    if let Some(theta) = spec.fixed_theta {
        for ground in &spec.terrain {
            if ground.chord_angle(theta).is_none() {
                return Err(too_steep(theta, ground));
            }
        }
        return Ok(Bounds {
            lo: vec![theta; spec.horizon()],
            hi: theta,
        });
    }
    let (lo, hi) = spec.limits.half_angle_range();
    let hi = hi.min(MAX_FEASIBLE_HALF_ANGLE * (1.0 - STEEPNESS_CLEARANCE));
    let lo: Vec<f64> = spec
        .terrain
        .iter()
        .map(|g| {
            let steep = if g.is_level() {
                0.0
            } else {
                g.min_half_angle() * (1.0 + STEEPNESS_CLEARANCE)
            };
            lo.max(steep).max(tol::MIN_HALF_ANGLE)
        })
        .collect();
    if let Some((k, &l)) = lo.iter().enumerate().find(|&(_, &l)| l >= hi) {
        return Err(GaitError::physical(
            Reason::StepTooSteep,
            format!(
                "step {} needs a half-angle above {l:.6}, beyond the largest allowed {hi:.6}",
                k + 1
            ),
            None,
        ));
    }
    Ok(Bounds { lo, hi })
}

/// D = 2 sin θ cos δ of a step of half-angle `theta` on `ground` (0 when too steep).
fn horizontal_length(theta: f64, ground: &Ground) -> f64 {
    ground
        .chord_angle(theta)
        .map_or(0.0, |d| 2.0 * theta.sin() * d.cos())
}

/// The starting half-angles, and which sit on their lower bound: fixed; or θₖ = clamp(t) with
/// t covering the distance; or, without a distance, the lower bound.
fn initial_half_angles(
    spec: &HorizonSpec,
    bounds: &Bounds,
) -> Result<(Vec<f64>, Vec<bool>), GaitError> {
    let n = spec.horizon();
    if let Some(theta) = spec.fixed_theta {
        if let Some(want) = spec.distance {
            let covered: f64 = spec
                .terrain
                .iter()
                .map(|g| horizontal_length(theta, g))
                .sum();
            if (covered - want).abs() > 1e-9 * want.max(1.0) {
                return Err(GaitError::physical(
                    Reason::DistanceUnreachable,
                    format!(
                        "with the step length fixed (θ = {theta}) the {n} steps cover {covered}, not the distance {want}"
                    ),
                    None,
                ));
            }
        }
        return Ok((vec![theta; n], vec![false; n]));
    }
    let Some(want) = spec.distance else {
        return Ok((bounds.lo.clone(), vec![true; n]));
    };
    let clamp = |t: f64, k: usize| t.max(bounds.lo[k]).min(bounds.hi);
    let covered = |t: f64| -> f64 {
        spec.terrain
            .iter()
            .enumerate()
            .map(|(k, g)| horizontal_length(clamp(t, k), g))
            .sum()
    };
    let t_lo = bounds.lo.iter().copied().fold(f64::INFINITY, f64::min);
    let (d_lo, d_hi) = (covered(t_lo), covered(bounds.hi));
    if !(d_lo < want && want < d_hi) {
        return Err(GaitError::physical(
            Reason::DistanceUnreachable,
            format!(
                "within the half-angle limits the {n} steps cover between {d_lo:.6} and {d_hi:.6}, not the distance {want}"
            ),
            None,
        ));
    }
    let t = brent(|t| covered(t) - want, t_lo, bounds.hi)
        .map_err(|_| GaitError::no_solution("no uniform step length covers the distance".into()))?;
    let thetas: Vec<f64> = (0..n).map(|k| clamp(t, k)).collect();
    let at_bound = (0..n).map(|k| thetas[k] <= bounds.lo[k]).collect();
    Ok((thetas, at_bound))
}

// ---------------------------------------------------------------------------------------------
// The global search: dynamic programming over speeds at fixed half-angles.

/// The DP's per-node speeds and per-step precomputed quantities (everything but the
/// transition's push-off, which is two multiplications).
struct Tables {
    n: usize,
    /// Speeds per interior node.
    g: usize,
    /// Speeds, node-major, `g` per node (nodes 0 and N use index 0 only).
    speeds: Vec<f64>,
    /// Speeds per node (1 at the ends).
    count: Vec<usize>,
    /// Step k from node k's speed i: v⁻, T½ before heel-strike, feasible.
    v_minus: Vec<f64>,
    t_before: Vec<f64>,
    ok_from: Vec<bool>,
    /// Step k to node k+1's speed j: v⁺, T½ after heel-strike, feasible.
    v_plus: Vec<f64>,
    t_after: Vec<f64>,
    ok_to: Vec<bool>,
    /// cos 2θ and sin 2θ of each step.
    cos2: Vec<f64>,
    sin2: Vec<f64>,
    max_push_off: f64,
    spacing: f64,
}

/// The dynamic programme's working memory, kept between runs.
struct Buffers {
    /// The best predecessor of each speed of each node.
    back: Vec<u16>,
    /// The cost to each speed of the current node.
    value: Vec<f64>,
    /// The current node's usable speeds: (v⁻ cos 2θ, cost so far + λ T½, index).
    from: Vec<(f64, f64, u16)>,
}

impl Tables {
    fn new(spec: &HorizonSpec, thetas: &[f64], g: usize) -> Self {
        let n = spec.horizon();
        let required = spec.limits.required_margin() + tol::MARGIN_SLACK;
        let tilts: Vec<(f64, f64)> = thetas
            .iter()
            .zip(&spec.terrain)
            .map(|(&t, ground)| {
                let d = ground.chord_angle(t).unwrap_or(t);
                (t - d, t + d)
            })
            .collect();
        let rise = |phi: f64| {
            let s = (0.5 * phi).sin();
            4.0 * s * s
        };
        // Each interior node's speed bound: the midstance margin, the next step's margin
        // before heel-strike, the previous step's after it (both are v² < cos φ − margin).
        let mut cap = vec![0.0; n + 1];
        for (k, c) in cap.iter_mut().enumerate().take(n).skip(1) {
            let (before, _) = tilts[k];
            let (_, after) = tilts[k - 1];
            let b =
                (before.cos() - rise(before) - required).min(after.cos() - rise(after) - required);
            *c = (1.0 - required).min(b).max(0.0).sqrt();
        }
        let mut speeds = vec![0.0; (n + 1) * g];
        let mut count = vec![g; n + 1];
        count[0] = 1;
        count[n] = 1;
        speeds[0] = spec.start;
        speeds[n * g] = spec.target;
        let mut spacing: f64 = 0.0;
        for k in 1..n {
            spacing = spacing.max(cap[k] / g as f64);
            for j in 0..g {
                speeds[k * g + j] = cap[k] * (j + 1) as f64 / g as f64;
            }
        }
        let mut t = Tables {
            n,
            g,
            v_minus: vec![0.0; n * g],
            t_before: vec![0.0; n * g],
            ok_from: vec![false; n * g],
            v_plus: vec![0.0; n * g],
            t_after: vec![0.0; n * g],
            ok_to: vec![false; n * g],
            cos2: thetas.iter().map(|t| (2.0 * t).cos()).collect(),
            sin2: thetas.iter().map(|t| (2.0 * t).sin()).collect(),
            speeds,
            count,
            max_push_off: spec.limits.max_push_off().unwrap_or(f64::INFINITY),
            spacing,
        };
        for k in 0..n {
            let (before, after) = tilts[k];
            for i in 0..t.count[k] {
                let w = t.speeds[k * g + i];
                let v2 = w * w + rise(before);
                let half = super::half_step_time(w, before);
                t.v_minus[k * g + i] = v2.sqrt();
                t.ok_from[k * g + i] =
                    before.cos() - v2 >= required && 1.0 - w * w >= required && half.is_some();
                t.t_before[k * g + i] = half.unwrap_or(f64::INFINITY);
            }
            for j in 0..t.count[k + 1] {
                let w = t.speeds[(k + 1) * g + j];
                let v2 = w * w + rise(after);
                let half = super::half_step_time(w, after);
                t.v_plus[k * g + j] = v2.sqrt();
                t.ok_to[k * g + j] = after.cos() - v2 >= required && half.is_some();
                t.t_after[k * g + j] = half.unwrap_or(f64::INFINITY);
            }
        }
        t
    }

    /// The same tables on every `stride`-th speed of each interior node (the `stride`-th, the
    /// 2·`stride`-th, ...: the grid of `g / stride` speeds up to the same bound).
    fn every(&self, stride: usize) -> Self {
        let g = self.g / stride;
        // Row k of a table belongs to the node whose speeds `counts[k]` counts.
        fn pick<T: Copy + Default>(
            v: &[T],
            counts: &[usize],
            (fine, g, stride): (usize, usize, usize),
        ) -> Vec<T> {
            let mut out = vec![T::default(); counts.len() * g];
            for (k, &c) in counts.iter().enumerate() {
                if c > 1 {
                    for j in 0..g {
                        out[k * g + j] = v[k * fine + stride * (j + 1) - 1];
                    }
                } else {
                    out[k * g] = v[k * fine];
                }
            }
            out
        }
        let n = self.n;
        let shape = (self.g, g, stride);
        let (nodes, from, to) = (&self.count[..], &self.count[..n], &self.count[1..]);
        let count: Vec<usize> = self
            .count
            .iter()
            .map(|&c| if c > 1 { g } else { 1 })
            .collect();
        Tables {
            n,
            g,
            speeds: pick(&self.speeds, nodes, shape),
            v_minus: pick(&self.v_minus, from, shape),
            t_before: pick(&self.t_before, from, shape),
            ok_from: pick(&self.ok_from, from, shape),
            v_plus: pick(&self.v_plus, to, shape),
            t_after: pick(&self.t_after, to, shape),
            ok_to: pick(&self.ok_to, to, shape),
            count,
            cos2: self.cos2.clone(),
            sin2: self.sin2.clone(),
            max_push_off: self.max_push_off,
            spacing: self.spacing * stride as f64,
        }
    }

    /// The path of least `work · Σ P²/2 + lambda · Σ T` through the grid, and its Σ T;
    /// `None` when no feasible path exists.
    /// [`Self::run`] with its own buffers.
    fn runner(&self) -> impl FnMut(f64, f64) -> Option<(Vec<f64>, f64)> + '_ {
        let mut buffers = Buffers {
            back: vec![0u16; self.n * self.g],
            value: vec![0.0; self.g],
            from: Vec::with_capacity(self.g),
        };
        move |work, lambda| self.run(work, lambda, &mut buffers)
    }

    fn run(&self, work: f64, lambda: f64, buffers: &mut Buffers) -> Option<(Vec<f64>, f64)> {
        let g = self.g;
        let n = self.n;
        let Buffers { back, value, from } = buffers;
        let cur = value;
        cur[0] = 0.0;
        for k in 0..n {
            let (c2, s2) = (self.cos2[k], self.sin2[k]);
            // The speeds step k may start from, each with its cost so far and the λ T½ before
            // heel-strike (P = (v⁺ − v⁻ cos 2θ)/sin 2θ: `a` = v⁻ cos 2θ).
            from.clear();
            for i in 0..self.count[k] {
                let ii = k * g + i;
                if cur[i] < f64::INFINITY && self.ok_from[ii] {
                    from.push((
                        self.v_minus[ii] * c2,
                        cur[i] + lambda * self.t_before[ii],
                        i as u16,
                    ));
                }
            }
            // 0 ≤ P ≤ max (with the snap below 0) as bounds on a: b − max·s2 ≤ a ≤ b + snap·s2.
            let half_work = 0.5 * work / (s2 * s2);
            for j in 0..self.count[k + 1] {
                let jj = k * g + j;
                cur[j] = f64::INFINITY;
                if !self.ok_to[jj] {
                    continue;
                }
                let b = self.v_plus[jj];
                let (lo, hi) = (b - self.max_push_off * s2, b + tol::PUSH_OFF_SNAP * s2);
                let mut best = f64::INFINITY;
                let mut arg = 0u16;
                for &(a, base, i) in from.iter() {
                    if a > hi || a < lo {
                        continue;
                    }
                    let d = b - a;
                    let c = base + half_work * d * d;
                    if c < best {
                        best = c;
                        arg = i;
                    }
                }
                if best < f64::INFINITY {
                    cur[j] = best + lambda * self.t_after[jj];
                    back[jj] = arg;
                }
            }
        }
        if !(cur[0] < f64::INFINITY) {
            return None;
        }
        let mut idx = vec![0usize; n + 1];
        for k in (0..n).rev() {
            idx[k] = back[k * g + idx[k + 1]] as usize;
        }
        let path: Vec<f64> = (0..=n).map(|k| self.speeds[k * g + idx[k]]).collect();
        let time = (0..n)
            .map(|k| self.t_before[k * g + idx[k]] + self.t_after[k * g + idx[k + 1]])
            .sum();
        Some((path, time))
    }
}

/// The limits that bound how fast or slow a plan can walk, for a refusal's text: "with
/// push-off at most 0.25, every ground-force margin at least 0.05 and the half-angle fixed at
/// 0.3754" (the margins always bound it: the walker's feet must stay on the ground). With the
/// step length free, the fastest and slowest times are the DP's at its starting half-angles.
fn bounds_in_force(spec: &HorizonSpec) -> String {
    let limits = &spec.limits;
    let mut parts = Vec::new();
    if let Some(p) = limits.max_push_off() {
        parts.push(format!("push-off at most {p}"));
    }
    parts.push(format!(
        "every ground-force margin at least {}",
        limits.required_margin()
    ));
    match spec.fixed_theta {
        Some(t) => parts.push(format!("the half-angle fixed at {t}")),
        None => {
            let (lo, hi) = limits.half_angle_range();
            parts.push(format!("half-angles in [{lo}, {hi:.6}]"));
        }
    }
    let last = parts.pop().unwrap_or_default();
    if parts.is_empty() {
        format!("with {last}")
    } else {
        format!("with {} and {last}", parts.join(", "))
    }
}

/// What the global search found: a path, the λ it was found at (the total weight of Σ T; NaN
/// when the arrival time lies beyond the grid's fastest or slowest path, whose path it then
/// is), and in that case the refusal to give if the refinement cannot reach the time either
/// (the grid's extremes are slower and faster than the true ones by up to its resolution).
type Search = (Vec<f64>, f64, Option<GaitError>);

/// The DP's path (and the λ it was found at: the total weight of Σ T) nearest the arrival
/// time, or at λ = time_cost without one. The search on λ runs on the coarse grid; the path
/// is then the fine grid's at the λ found.
fn global_search(spec: &HorizonSpec, coarse: &Tables, fine: &Tables) -> Result<Search, GaitError> {
    let n = spec.horizon();
    let mut run_coarse = coarse.runner();
    let mut run_fine = fine.runner();
    let unreachable = || {
        GaitError::physical(
            Reason::TargetUnreachable,
            format!(
                "no chain of {n} feasible steps within the limits takes the walker from {} to {}",
                spec.start, spec.target
            ),
            None,
        )
    };
    let Some(want) = spec.arrival_time else {
        let (path, _) = run_fine(1.0, spec.time_cost).ok_or_else(unreachable)?;
        return Ok((path, spec.time_cost, None));
    };
    let refuse = |detail: String| GaitError::physical(Reason::ArrivalTimeUnreachable, detail, None);
    // The fastest and slowest chains (costs ±Σ T alone), the fine grid's where the coarse
    // one's do not reach the arrival time.
    let extreme =
        |sign: f64,
         run_coarse: &mut dyn FnMut(f64, f64) -> Option<(Vec<f64>, f64)>,
         run_fine: &mut dyn FnMut(f64, f64) -> Option<(Vec<f64>, f64)>| {
            let c = run_coarse(0.0, sign);
            match &c {
                Some((_, t)) if sign * (want - t) >= 0.0 => c,
                _ => run_fine(0.0, sign).or(c),
            }
        };
    let (fast, t_fast) = extreme(1.0, &mut run_coarse, &mut run_fine).ok_or_else(unreachable)?;
    if want < t_fast {
        return Ok((
            fast,
            f64::NAN,
            Some(refuse(format!(
                "the arrival time {want} is too short: the fastest {n} steps over this terrain {} take about {t_fast:.6} (to the plan's grid)",
                bounds_in_force(spec)
            ))),
        ));
    }
    let (slow, t_slow) = extreme(-1.0, &mut run_coarse, &mut run_fine).ok_or_else(unreachable)?;
    if want > t_slow {
        return Ok((
            slow,
            f64::NAN,
            Some(refuse(format!(
                "the arrival time {want} is too long: the slowest {n} steps over this terrain {} take about {t_slow:.6} (to the plan's grid)",
                bounds_in_force(spec)
            ))),
        ));
    }
    // Σ T(λ) does not increase with λ: bracket the arrival time, then bisect.
    let mut best: Option<(f64, f64)> = None;
    let mut consider = |time: f64, lambda: f64| {
        if best.is_none_or(|b| (time - want).abs() < (b.0 - want).abs()) {
            best = Some((time, lambda));
        }
    };
    let Some((_, t0)) = run_coarse(1.0, 0.0) else {
        return Err(unreachable());
    };
    let slower = t0 > want;
    consider(t0, 0.0);
    // The bracket as (λ, Σ T − want) at each end: lo has Σ T ≥ want, hi has Σ T ≤ want.
    let mut bracket = None;
    let mut previous = (0.0, t0);
    let mut step = MULTIPLIER_START;
    for _ in 0..MULTIPLIER_SEARCH_ITERATIONS {
        let lambda = if slower { step } else { -step };
        if let Some((_, t)) = run_coarse(1.0, lambda) {
            consider(t, lambda);
            if (slower && t <= want) || (!slower && t >= want) {
                let (at, t_at) = previous;
                bracket = Some(if slower {
                    ((at, t_at), (lambda, t))
                } else {
                    ((lambda, t), (at, t_at))
                });
                break;
            }
            previous = (lambda, t);
        }
        step *= 4.0;
    }
    let Some(((mut lo, t_lo), (mut hi, t_hi))) = bracket else {
        return Ok((if slower { fast } else { slow }, f64::NAN, None));
    };
    // Regula falsi with the Illinois rule (the end that stays has its excess halved), down to
    // a relative width of MULTIPLIER_REL_TOL.
    let (mut f_lo, mut f_hi) = (t_lo - want, t_hi - want);
    let mut side = 0i8;
    for _ in 0..MULTIPLIER_SEARCH_ITERATIONS {
        if (hi - lo).abs() <= MULTIPLIER_REL_TOL * hi.abs().max(lo.abs()) || f_lo == f_hi {
            break;
        }
        // Σ T is piecewise constant in λ: keep the guess well inside the bracket.
        let guess = lo + (hi - lo) * f_lo / (f_lo - f_hi);
        let width = hi - lo;
        let mid = guess.clamp(lo + 0.05 * width, hi - 0.05 * width);
        let Some((_, t)) = run_coarse(1.0, mid) else {
            break;
        };
        consider(t, mid);
        let f = t - want;
        if f == 0.0 {
            break;
        }
        if f > 0.0 {
            (lo, f_lo) = (mid, f);
            if side == 1 {
                f_hi *= 0.5;
            }
            side = 1;
        } else {
            (hi, f_hi) = (mid, f);
            if side == -1 {
                f_lo *= 0.5;
            }
            side = -1;
        }
    }
    let (_, lambda) = best.ok_or_else(unreachable)?;
    let (path, _) = run_fine(1.0, lambda)
        .or_else(|| run_coarse(1.0, lambda))
        .ok_or_else(unreachable)?;
    Ok((path, lambda, None))
}

// ---------------------------------------------------------------------------------------------
// Newton on the KKT conditions, with an active set.

/// A constraint of one step, gᶜ ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Con {
    /// P ≥ 0.
    PushOffMin,
    /// max_push_off − P ≥ 0.
    PushOffMax,
    /// cos(θ − δ) − v⁻² − F ≥ 0.
    Before,
    /// cos(θ + δ) − v⁺² − F ≥ 0.
    After,
}

const CONS: [Con; 4] = [Con::PushOffMin, Con::PushOffMax, Con::Before, Con::After];

/// gᶜ as a jet.
fn con_jet(c: Con, l: &Local, max_push_off: f64, required: f64) -> Jet {
    match c {
        Con::PushOffMin => l.p.sub(Jet::cst(PUSH_OFF_CLEARANCE)),
        Con::PushOffMax => Jet::cst(max_push_off - PUSH_OFF_CLEARANCE).sub(l.p),
        Con::Before => l.before.sub(Jet::cst(required)),
        Con::After => l.after.sub(Jet::cst(required)),
    }
}

/// The unknowns and multipliers of the plan.
struct State {
    /// w₀…w_N (the ends fixed).
    w: Vec<f64>,
    /// θ₀…θ_{N−1}.
    th: Vec<f64>,
    /// Whether θₖ is a variable (not fixed by the limits, not on a bound).
    free_th: Vec<bool>,
    /// Whether θₖ sits on its lower bound (else, when not free and θ not fixed, its upper).
    lower_th: Vec<bool>,
    /// λ of Σ T = arrival_time.
    y_t: Option<f64>,
    /// μ of Σ D = distance (θ free).
    y_d: Option<f64>,
    /// Active step constraints (step, which) and their multipliers.
    active: Vec<(usize, Con, f64)>,
}

struct Report {
    residual: f64,
    iterations: usize,
}

/// λ that best makes ∂L/∂wₖ vanish at the starting point (least squares over the nodes).
fn estimate_time_multiplier(spec: &HorizonSpec, s: &State) -> f64 {
    let n = spec.horizon();
    let (mut a, mut b) = (vec![0.0; n + 1], vec![0.0; n + 1]);
    for k in 0..n {
        if let Some(l) = local(s.w[k], s.th[k], s.w[k + 1], &spec.terrain[k]) {
            for (node, i) in [(k, 0), (k + 1, 2)] {
                a[node] += l.p.v * l.p.g[i] + spec.time_cost * l.t.g[i];
                b[node] += l.t.g[i];
            }
        }
    }
    let num: f64 = (1..n).map(|k| a[k] * b[k]).sum();
    let den: f64 = (1..n).map(|k| b[k] * b[k]).sum();
    if den > 0.0 { -num / den } else { 0.0 }
}

/// μ that best makes ∂L/∂θₖ vanish at the starting point (least squares over the steps).
fn estimate_distance_multiplier(spec: &HorizonSpec, s: &State) -> f64 {
    let weight = spec.time_cost + s.y_t.unwrap_or(0.0);
    let (mut num, mut den) = (0.0, 0.0);
    for k in 0..spec.horizon() {
        if let Some(l) = local(s.w[k], s.th[k], s.w[k + 1], &spec.terrain[k]) {
            let a = l.p.v * l.p.g[1] + weight * l.t.g[1];
            num += a * l.d.g[1];
            den += l.d.g[1] * l.d.g[1];
        }
    }
    if den > 0.0 { -num / den } else { 0.0 }
}

/// The flat index of wₖ and θₖ among all (fixed and free) unknowns.
fn wi(k: usize) -> usize {
    k
}

fn ti(n: usize, k: usize) -> usize {
    n + 1 + k
}

/// Everything the Newton step needs at one point.
struct Kkt {
    /// ∇ₓL over all unknowns (fixed ones ignored).
    grad: Vec<f64>,
    /// Local Lagrangian Hessians per step.
    hess: Vec<[[f64; 3]; 3]>,
    /// Border columns (∇ of each equality constraint) and their residuals.
    borders: Vec<Vec<f64>>,
    residuals: Vec<f64>,
    /// The largest KKT residual.
    norm: f64,
}

fn evaluate(spec: &HorizonSpec, s: &State, locals: &[Local]) -> Kkt {
    let n = spec.horizon();
    let nv = 2 * n + 1;
    let max_push_off = spec.limits.max_push_off().unwrap_or(f64::INFINITY);
    let required = spec.limits.required_margin() + tol::MARGIN_SLACK;
    let wt = spec.time_cost + s.y_t.unwrap_or(0.0);
    let wd = s.y_d.unwrap_or(0.0);
    let mut grad = vec![0.0; nv];
    let mut hess = vec![[[0.0; 3]; 3]; n];
    let idx = |k: usize| [wi(k), ti(n, k), wi(k + 1)];
    for (k, l) in locals.iter().enumerate() {
        let mut g = [0.0; 3];
        let mut h = [[0.0; 3]; 3];
        for i in 0..3 {
            g[i] = l.p.v * l.p.g[i] + wt * l.t.g[i] + wd * l.d.g[i];
            for j in 0..3 {
                h[i][j] =
                    l.p.v * l.p.h[i][j] + l.p.g[i] * l.p.g[j] + wt * l.t.h[i][j] + wd * l.d.h[i][j];
            }
        }
        for &(_, c, y) in s.active.iter().filter(|a| a.0 == k) {
            let cj = con_jet(c, l, max_push_off, required);
            for i in 0..3 {
                g[i] += y * cj.g[i];
                for j in 0..3 {
                    h[i][j] += y * cj.h[i][j];
                }
            }
        }
        for (i, &v) in idx(k).iter().enumerate() {
            grad[v] += g[i];
        }
        hess[k] = h;
    }
    let mut borders = Vec::new();
    let mut residuals = Vec::new();
    let spread = |jet_of: &dyn Fn(&Local) -> Jet| {
        let mut col = vec![0.0; nv];
        let mut total = 0.0;
        for (k, l) in locals.iter().enumerate() {
            let j = jet_of(l);
            total += j.v;
            for (i, &v) in idx(k).iter().enumerate() {
                col[v] += j.g[i];
            }
        }
        (col, total)
    };
    if let (Some(_), Some(want)) = (s.y_t, spec.arrival_time) {
        let (col, total) = spread(&|l: &Local| l.t);
        borders.push(col);
        residuals.push(total - want);
    }
    if let (Some(_), Some(want)) = (s.y_d, spec.distance) {
        let (col, total) = spread(&|l: &Local| l.d);
        borders.push(col);
        residuals.push(total - want);
    }
    for &(k, c, _) in &s.active {
        let cj = con_jet(c, &locals[k], max_push_off, required);
        let mut col = vec![0.0; nv];
        for (i, &v) in idx(k).iter().enumerate() {
            col[v] = cj.g[i];
        }
        borders.push(col);
        residuals.push(cj.v);
    }
    let mut norm: f64 = 0.0;
    for k in 1..n {
        norm = norm.max(grad[wi(k)].abs());
    }
    for k in 0..n {
        if s.free_th[k] {
            norm = norm.max(grad[ti(n, k)].abs());
        }
    }
    for r in &residuals {
        norm = norm.max(r.abs());
    }
    Kkt {
        grad,
        hess,
        borders,
        residuals,
        norm,
    }
}

/// Solves H z = r for the Lagrangian Hessian H (tridiagonal in the speeds once each free θ is
/// eliminated), over the free unknowns; fixed ones get 0. `None` when H is singular.
fn solve_structured(
    n: usize,
    hess: &[[[f64; 3]; 3]],
    free_th: &[bool],
    r: &[f64],
) -> Option<Vec<f64>> {
    // Eliminate each free θₖ: H_θθ dθ + H_θw₀ dwₖ + H_θw₁ dwₖ₊₁ = r_θ.
    let m = n.saturating_sub(1);
    let mut diag = vec![0.0; m];
    let mut off = vec![0.0; m.saturating_sub(1)];
    let mut rhs = vec![0.0; m];
    for k in 1..n {
        rhs[k - 1] = r[wi(k)];
    }
    for (k, h) in hess.iter().enumerate() {
        let (mut h00, mut h22, mut h02) = (h[0][0], h[2][2], h[0][2]);
        let mut r0 = 0.0;
        let mut r2 = 0.0;
        if free_th[k] {
            let e = 1.0 / h[1][1];
            if !e.is_finite() {
                return None;
            }
            h00 -= h[0][1] * h[1][0] * e;
            h22 -= h[2][1] * h[1][2] * e;
            h02 -= h[0][1] * h[1][2] * e;
            let rt = r[ti(n, k)];
            r0 = -h[0][1] * e * rt;
            r2 = -h[2][1] * e * rt;
        }
        if k >= 1 {
            diag[k - 1] += h00;
            rhs[k - 1] += r0;
        }
        if k + 1 < n {
            diag[k] += h22;
            rhs[k] += r2;
        }
        if k >= 1 && k + 1 < n {
            off[k - 1] += h02;
        }
    }
    // Thomas algorithm.
    let mut dw = vec![0.0; m];
    if m > 0 {
        let mut c = vec![0.0; m];
        let mut d = vec![0.0; m];
        let mut denom = diag[0];
        if denom == 0.0 || !denom.is_finite() {
            return None;
        }
        c[0] = if m > 1 { off[0] / denom } else { 0.0 };
        d[0] = rhs[0] / denom;
        for i in 1..m {
            denom = diag[i] - off[i - 1] * c[i - 1];
            if denom == 0.0 || !denom.is_finite() {
                return None;
            }
            c[i] = if i + 1 < m { off[i] / denom } else { 0.0 };
            d[i] = (rhs[i] - off[i - 1] * d[i - 1]) / denom;
        }
        dw[m - 1] = d[m - 1];
        for i in (0..m - 1).rev() {
            dw[i] = d[i] - c[i] * dw[i + 1];
        }
    }
    let mut z = vec![0.0; 2 * n + 1];
    for k in 1..n {
        z[wi(k)] = dw[k - 1];
    }
    for (k, h) in hess.iter().enumerate() {
        if free_th[k] {
            let z0 = z[wi(k)];
            let z2 = z[wi(k + 1)];
            z[ti(n, k)] = (r[ti(n, k)] - h[1][0] * z0 - h[1][2] * z2) / h[1][1];
        }
    }
    z.iter().all(|x| x.is_finite()).then_some(z)
}

/// Gaussian elimination with partial pivoting on a small dense system.
fn dense_solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let m = b.len();
    for col in 0..m {
        let piv = (col..m).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col] == 0.0 || !a[piv][col].is_finite() {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        for row in col + 1..m {
            let f = a[row][col] / a[col][col];
            for c in col..m {
                a[row][c] -= f * a[col][c];
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = vec![0.0; m];
    for row in (0..m).rev() {
        let s: f64 = (row + 1..m).map(|c| a[row][c] * x[c]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

fn locals_at(spec: &HorizonSpec, w: &[f64], th: &[f64]) -> Option<Vec<Local>> {
    (0..spec.horizon())
        .map(|k| local(w[k], th[k], w[k + 1], &spec.terrain[k]))
        .collect()
}

/// The first inactive constraint violated at these locals, if any.
fn violated(spec: &HorizonSpec, s: &State, locals: &[Local]) -> Option<(usize, Con)> {
    let max_push_off = spec.limits.max_push_off().unwrap_or(f64::INFINITY);
    let required = spec.limits.required_margin() + tol::MARGIN_SLACK;
    for (k, l) in locals.iter().enumerate() {
        for c in CONS {
            if c == Con::PushOffMax && !max_push_off.is_finite() {
                continue;
            }
            if s.active.iter().any(|a| a.0 == k && a.1 == c) {
                continue;
            }
            let v = con_jet(c, l, max_push_off, required).v;
            let slack = if c == Con::PushOffMin {
                -tol::PUSH_OFF_SNAP
            } else {
                0.0
            };
            if v < slack {
                return Some((k, c));
            }
        }
    }
    None
}

fn refine(spec: &HorizonSpec, bounds: &Bounds, s: &mut State) -> Result<Report, GaitError> {
    let n = spec.horizon();
    let not_converged = |norm: f64| {
        GaitError::no_solution(format!(
            "the plan's refinement did not converge (KKT residual {norm:e})"
        ))
    };
    // One step of fixed length: nothing to choose, the constraints hold or they do not.
    if n == 1 && spec.fixed_theta.is_some() {
        let locals = locals_at(spec, &s.w, &s.th).ok_or_else(|| not_converged(f64::NAN))?;
        if let Some(want) = spec.arrival_time {
            let t = locals[0].t.v;
            if (t - want).abs() > KKT_ACCEPT * want.max(1.0) {
                return Err(GaitError::physical(
                    Reason::ArrivalTimeUnreachable,
                    format!(
                        "a single step of the fixed length from {} to {} takes {t}, not the arrival time {want}",
                        spec.start, spec.target
                    ),
                    None,
                ));
            }
        }
        s.y_t = None;
        return Ok(Report {
            residual: 0.0,
            iterations: 0,
        });
    }
    let mut best_norm = f64::INFINITY;
    let mut stalled = 0;
    let mut last_norm = f64::INFINITY;
    for iteration in 0..NEWTON_MAX_ITERATIONS {
        let locals = locals_at(spec, &s.w, &s.th).ok_or_else(|| not_converged(f64::NAN))?;
        let kkt = evaluate(spec, s, &locals);
        last_norm = kkt.norm;
        if kkt.norm < best_norm * 0.5 {
            stalled = 0;
        } else {
            stalled += 1;
        }
        best_norm = best_norm.min(kkt.norm);
        let converged = kkt.norm <= KKT_TOL || (stalled >= 3 && kkt.norm <= KKT_ACCEPT);
        if converged {
            // Release an active constraint whose multiplier says it pushes the wrong way.
            let worst = s
                .active
                .iter()
                .enumerate()
                .filter(|(_, a)| a.2 > MULTIPLIER_SIGN_TOL)
                .max_by(|a, b| a.1.2.total_cmp(&b.1.2))
                .map(|(i, _)| i);
            if let Some(i) = worst {
                s.active.remove(i);
                stalled = 0;
                best_norm = f64::INFINITY;
                continue;
            }
            let release = (0..n)
                .filter(|&k| spec.fixed_theta.is_none() && !s.free_th[k])
                .find(|&k| {
                    let g = kkt.grad[ti(n, k)];
                    if s.lower_th[k] {
                        g < -MULTIPLIER_SIGN_TOL
                    } else {
                        g > MULTIPLIER_SIGN_TOL
                    }
                });
            if let Some(k) = release {
                s.free_th[k] = true;
                s.lower_th[k] = false;
                stalled = 0;
                best_norm = f64::INFINITY;
                continue;
            }
            return Ok(Report {
                residual: kkt.norm,
                iterations: iteration,
            });
        }
        // The Newton step: H dx + B dy = −g, Bᵀ dx = −c.
        let neg: Vec<f64> = kkt.grad.iter().map(|g| -g).collect();
        let z0 = solve_structured(n, &kkt.hess, &s.free_th, &neg)
            .ok_or_else(|| not_converged(kkt.norm))?;
        let zs: Vec<Vec<f64>> = kkt
            .borders
            .iter()
            .map(|b| solve_structured(n, &kkt.hess, &s.free_th, b))
            .collect::<Option<_>>()
            .ok_or_else(|| not_converged(kkt.norm))?;
        let masked = |v: &[f64], b: &[f64]| -> f64 {
            let mut acc = 0.0;
            for k in 1..n {
                acc += v[wi(k)] * b[wi(k)];
            }
            for k in 0..n {
                if s.free_th[k] {
                    acc += v[ti(n, k)] * b[ti(n, k)];
                }
            }
            acc
        };
        let m = kkt.borders.len();
        let dy = if m > 0 {
            let a: Vec<Vec<f64>> = (0..m)
                .map(|i| (0..m).map(|j| masked(&kkt.borders[i], &zs[j])).collect())
                .collect();
            let b: Vec<f64> = (0..m)
                .map(|i| masked(&kkt.borders[i], &z0) + kkt.residuals[i])
                .collect();
            dense_solve(a, b).ok_or_else(|| not_converged(kkt.norm))?
        } else {
            Vec::new()
        };
        let mut dx = z0;
        for (j, z) in zs.iter().enumerate() {
            for (x, zz) in dx.iter_mut().zip(z) {
                *x -= dy[j] * zz;
            }
        }
        // The step stays within the half-angle bounds: a free θ that would cross one stops
        // on it and is fixed there.
        let mut alpha: f64 = 1.0;
        let mut blocking_theta = None;
        for k in 0..n {
            if !s.free_th[k] {
                continue;
            }
            let d = dx[ti(n, k)];
            let t = s.th[k];
            let a = if d < 0.0 && t + d < bounds.lo[k] {
                (bounds.lo[k] - t) / d
            } else if d > 0.0 && t + d > bounds.hi {
                (bounds.hi - t) / d
            } else {
                continue;
            };
            if a < alpha {
                alpha = a.max(0.0);
                blocking_theta = Some((k, d < 0.0));
            }
        }
        let mut w_new = s.w.clone();
        let mut th_new = s.th.clone();
        let mut blocking_con = None;
        let mut accepted = false;
        for _ in 0..STEP_HALVINGS {
            for k in 1..n {
                w_new[k] = s.w[k] + alpha * dx[wi(k)];
            }
            for k in 0..n {
                if s.free_th[k] {
                    th_new[k] = s.th[k] + alpha * dx[ti(n, k)];
                }
            }
            if let Some(ls) = locals_at(spec, &w_new, &th_new) {
                match violated(spec, s, &ls) {
                    None => {
                        accepted = true;
                        break;
                    }
                    Some(c) => blocking_con = Some(c),
                }
            }
            alpha *= 0.5;
            blocking_theta = None;
        }
        if !accepted {
            return Err(not_converged(kkt.norm));
        }
        s.w = w_new;
        s.th = th_new;
        let lead = usize::from(s.y_t.is_some()) + usize::from(s.y_d.is_some());
        for (i, a) in s.active.iter_mut().enumerate() {
            a.2 += alpha * dy[lead + i];
        }
        let mut j = 0;
        if let Some(y) = s.y_t.as_mut() {
            *y += alpha * dy[j];
            j += 1;
        }
        if let Some(y) = s.y_d.as_mut() {
            *y += alpha * dy[j];
        }
        if let Some((k, lower)) = blocking_theta {
            s.th[k] = if lower { bounds.lo[k] } else { bounds.hi };
            s.free_th[k] = false;
            s.lower_th[k] = lower;
        }
        if alpha < 1.0
            && let Some((k, c)) = blocking_con
        {
            s.active.push((k, c, 0.0));
        }
    }
    Err(not_converged(last_norm))
}

/// The answer's steps: each push-off recomputed from the speed the previous step reached, so
/// that the chain is the step map's own.
fn chain(spec: &HorizonSpec, s: &State) -> Result<Vec<Step>, GaitError> {
    let n = spec.horizon();
    let top = spec.limits.max_push_off().unwrap_or(f64::INFINITY);
    let mut w = spec.start;
    let mut steps = Vec::with_capacity(n);
    for k in 0..n {
        let aim = if k + 1 == n { spec.target } else { s.w[k + 1] };
        let ground = &spec.terrain[k];
        let p = snap(required_push_off_on(w, aim, s.th[k], ground)?, top);
        let step = take_step_on(w, s.th[k], p, ground, &spec.limits)?;
        w = step.next_speed;
        steps.push(step);
    }
    Ok(steps)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::figures::paper_nominal;

    fn fixed(theta: f64) -> Limits {
        Limits::new(None, Some(theta), Some(theta), None).unwrap()
    }

    #[test]
    fn half_step_partials_match_finite_differences() {
        // Central differences with steps hw = 1e-5 w and hp = 1e-5: truncation ~1e-10 relative.
        let tf = |w: f64, p: f64| crate::gait::half_step_time(w, p).unwrap();
        let first = |w: f64, p: f64| half_step_partials(w, p).unwrap().1;
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-7 * b.abs().max(1.0);
        for (w, phi) in [(0.37, 0.3754), (0.2, 0.6), (0.6, 0.1), (0.05, 0.3)] {
            let (t, d, dd) = half_step_partials(w, phi).unwrap();
            assert!((t - tf(w, phi)).abs() < 1e-15 * t);
            let (hw, hp) = (1e-5 * w, 1e-5);
            let dw = (tf(w + hw, phi) - tf(w - hw, phi)) / (2.0 * hw);
            let dp = (tf(w, phi + hp) - tf(w, phi - hp)) / (2.0 * hp);
            assert!(close(d[0], dw), "{} vs {dw}", d[0]);
            assert!(close(d[1], dp), "{} vs {dp}", d[1]);
            let (a, b) = (first(w + hw, phi), first(w - hw, phi));
            let (ww, wp) = ((a[0] - b[0]) / (2.0 * hw), (a[1] - b[1]) / (2.0 * hw));
            let (a, b) = (first(w, phi + hp), first(w, phi - hp));
            let pp = (a[1] - b[1]) / (2.0 * hp);
            assert!(close(dd[0], ww), "{} vs {ww}", dd[0]);
            assert!(close(dd[1], wp), "{} vs {wp}", dd[1]);
            assert!(close(dd[2], pp), "{} vs {pp}", dd[2]);
        }
    }

    #[test]
    fn level_ground_on_the_nominal_time_is_the_nominal_gait() {
        let g = paper_nominal().unwrap();
        let n = 8;
        let mut input = HorizonInput::new(g.midstance_speed, n, g.midstance_speed);
        input.arrival_time = Some(n as f64 * g.step_time);
        input.limits = fixed(g.half_angle);
        let plan = plan_horizon(&HorizonSpec::new(input).unwrap()).unwrap();
        for s in &plan.steps {
            assert!(
                (s.measured_speed - g.midstance_speed).abs() < 1e-9,
                "{}",
                s.measured_speed
            );
            assert!((s.push_off - g.push_off).abs() < 1e-9);
        }
        assert!(plan.residuals.time.unwrap().abs() < 1e-9);
    }

    /// The nominal gait of §5.1 and a spec over `n` steps with `terrain`, arriving in n T₀.
    fn curb_input(n: usize, at: usize, h: f64) -> (SteadyGait, HorizonInput) {
        let g = paper_nominal().unwrap();
        let w0 = g.midstance_speed;
        let mut input = HorizonInput::new(w0, n, w0);
        let mut terrain = vec![Ground::LEVEL; n];
        if h != 0.0 {
            terrain[at] = Ground::step(h).unwrap();
        }
        input.terrain = terrain;
        input.arrival_time = Some(n as f64 * g.step_time);
        input.limits = fixed(g.half_angle);
        (g, input)
    }

    /// Every step chains, lands where the next starts, keeps its margins and limits, and the
    /// plan meets what it claims.
    fn assert_sound(plan: &HorizonPlan, input: &HorizonInput) {
        let limits = input.limits;
        let mut w = input.start_speed;
        for s in &plan.steps {
            assert_eq!(s.measured_speed, w);
            w = s.next_speed;
            assert!(s.ground_force.min() >= limits.required_margin());
            assert!(s.push_off >= 0.0);
            assert!(s.push_off <= limits.max_push_off().unwrap_or(f64::INFINITY));
            let (lo, hi) = limits.half_angle_range();
            assert!((lo..=hi).contains(&s.half_angle));
        }
        assert_eq!(plan.steps.len(), input.horizon);
        assert!((w - input.target_speed).abs() < 1e-12);
        assert!(plan.residuals.final_speed.abs() < 1e-12);
        if let Some(t) = input.arrival_time {
            assert!(
                (plan.totals.time - t).abs() < 1e-9,
                "time {}",
                plan.totals.time - t
            );
        }
        if let Some(d) = input.distance {
            assert!((plan.totals.distance - d).abs() < 1e-9);
        }
        assert!(plan.optimality.kkt_residual < 1e-9);
    }

    #[test]
    fn a_plan_over_a_curb_chains_arrives_on_time_and_keeps_every_margin() {
        let (_, mut input) = curb_input(15, 7, 0.075);
        input.limits = Limits::new(
            None,
            input.limits.min_half_angle(),
            input.limits.max_half_angle(),
            Some(0.05),
        )
        .unwrap();
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        let e = plan.totals;
        let books = e.push_off_work - e.collision_loss - e.height_gain;
        assert!(
            books.abs() < 1e-12,
            "start and end speeds agree: the books balance"
        );
        assert!((e.height_gain - 0.075).abs() < 1e-15);
    }

    #[test]
    fn speeds_rise_before_a_step_up_and_dip_after_it() {
        let (g, input) = curb_input(15, 7, 0.075);
        let w0 = g.midstance_speed;
        let plan = plan_horizon(&HorizonSpec::new(input).unwrap()).unwrap();
        let w: Vec<f64> = plan.steps.iter().map(|s| s.measured_speed).collect();
        // Rising into the curb step, dipping below nominal after it, recovering.
        for k in 3..7 {
            assert!(w[k + 1] > w[k], "speeds rise before the curb: {w:?}");
        }
        assert!(w[7] > w0 && w[8] < w0);
        for k in 8..14 {
            assert!(w[k + 1] > w[k], "speeds recover after the curb: {w:?}");
        }
    }

    #[test]
    fn energy_time_without_an_arrival_time_is_stationary_and_on_target() {
        let (g, mut input) = curb_input(6, 3, 0.05);
        input.arrival_time = None;
        input.objective = HorizonObjective::EnergyTime { time_cost: 0.02 };
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        assert!(plan.multipliers.time.is_none());
        // A dearer time buys a faster walk.
        input.objective = HorizonObjective::EnergyTime { time_cost: 0.05 };
        let faster = plan_horizon(&HorizonSpec::new(input).unwrap()).unwrap();
        assert!(faster.totals.time < plan.totals.time);
        assert!(faster.totals.push_off_work > plan.totals.push_off_work);
        let _ = g;
    }

    /// Brute force over a fixed step length: for each grid point of w₁…w_{N−2}, the last free
    /// speed is the root that meets the arrival time (Σ T falls as w_{N−1} rises).
    fn brute_force_fixed(input: &HorizonInput, points: usize) -> f64 {
        let theta = input.limits.min_half_angle().unwrap();
        let n = input.horizon;
        let ground = |k: usize| input.terrain.get(k).copied().unwrap_or(Ground::LEVEL);
        let cost = |w: &[f64]| -> Option<(f64, f64)> {
            let (mut work, mut time) = (0.0, 0.0);
            for k in 0..n {
                let p = required_push_off_on(w[k], w[k + 1], theta, &ground(k)).ok()?;
                let s = take_step_on(w[k], theta, p.max(0.0), &ground(k), &input.limits).ok()?;
                if p < 0.0 {
                    return None;
                }
                work += s.energy.push_off_work;
                time += s.step_time;
            }
            Some((work, time))
        };
        let want = input.arrival_time.unwrap();
        let mut best = f64::INFINITY;
        let free = n - 2;
        let mut idx = vec![0usize; free];
        'grid: loop {
            let mut w = vec![input.start_speed; n + 1];
            w[n] = input.target_speed;
            for (i, &j) in idx.iter().enumerate() {
                w[i + 1] = 0.9 * (j as f64 + 0.5) / points as f64;
            }
            let time_at = |x: f64| {
                let mut w = w.clone();
                w[n - 1] = x;
                cost(&w).map_or(f64::NAN, |c| c.1 - want)
            };
            // Scan for sign changes, then refine.
            let scan = 64;
            let mut prev: Option<(f64, f64)> = None;
            for i in 0..=scan {
                let x = 0.02 + 0.88 * i as f64 / scan as f64;
                let f = time_at(x);
                if let Some((px, pf)) = prev
                    && pf.is_finite()
                    && f.is_finite()
                    && pf.signum() != f.signum()
                    && let Ok(r) = brent(time_at, px, x)
                {
                    let mut w2 = w.clone();
                    w2[n - 1] = r;
                    if let Some((work, _)) = cost(&w2) {
                        best = best.min(work);
                    }
                }
                prev = Some((x, f));
            }
            for d in 0..free {
                idx[d] += 1;
                if idx[d] < points {
                    continue 'grid;
                }
                idx[d] = 0;
            }
            break;
        }
        best
    }

    #[test]
    fn no_point_of_a_dense_grid_beats_a_three_step_plan_over_a_curb() {
        let (_, input) = curb_input(3, 1, 0.075);
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        let brute = brute_force_fixed(&input, 4000);
        assert!(brute >= plan.cost() - 1e-12, "{brute} < {}", plan.cost());
        assert!(
            brute - plan.cost() < 1e-6,
            "the grid comes close: {brute} vs {}",
            plan.cost()
        );
    }

    #[test]
    fn no_point_of_a_dense_grid_beats_a_four_step_plan_down_a_curb() {
        let (_, input) = curb_input(4, 2, -0.1);
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        let brute = brute_force_fixed(&input, 160);
        assert!(brute >= plan.cost() - 1e-12, "{brute} < {}", plan.cost());
        assert!(
            brute - plan.cost() < 1e-4,
            "the grid comes close: {brute} vs {}",
            plan.cost()
        );
    }

    #[test]
    fn no_point_of_a_dense_grid_beats_a_two_step_plan_with_both_inputs_free() {
        // N = 2 with time and distance: one degree of freedom once the constraints hold.
        // For each w₁ and θ₀, θ₁ covers the distance; the θ₀ meeting the time is refined.
        let (g, mut input) = curb_input(2, 1, 0.05);
        input.limits = Limits::NONE;
        let want_d = 2.0 * g.step_length;
        input.distance = Some(want_d);
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        let ground = input.terrain[1];
        let want_t = input.arrival_time.unwrap();
        let w0 = g.midstance_speed;
        let eval = |w1: f64, th0: f64| -> Option<(f64, f64)> {
            let d0 = 2.0 * th0.sin();
            let th1 = brent(
                |t| horizontal_length(t, &ground) - (want_d - d0),
                ground.min_half_angle() * 1.000_001,
                0.84,
            )
            .ok()?;
            let p0 = required_push_off_on(w0, w1, th0, &Ground::LEVEL).ok()?;
            let p1 = required_push_off_on(w1, w0, th1, &ground).ok()?;
            if p0 < 0.0 || p1 < 0.0 {
                return None;
            }
            let s0 = take_step_on(w0, th0, p0, &Ground::LEVEL, &Limits::NONE).ok()?;
            let s1 = take_step_on(w1, th1, p1, &ground, &Limits::NONE).ok()?;
            Some((
                s0.energy.push_off_work + s1.energy.push_off_work,
                s0.step_time + s1.step_time - want_t,
            ))
        };
        let mut best = f64::INFINITY;
        for i in 0..600 {
            let w1 = 0.05 + 0.8 * (i as f64 + 0.5) / 600.0;
            let mut prev: Option<(f64, f64)> = None;
            for j in 0..=200 {
                let th0 = 0.05 + 0.75 * j as f64 / 200.0;
                let f = eval(w1, th0).map_or(f64::NAN, |e| e.1);
                if let Some((pt, pf)) = prev
                    && pf.is_finite()
                    && f.is_finite()
                    && pf.signum() != f.signum()
                    && let Ok(r) = brent(|t| eval(w1, t).map_or(f64::NAN, |e| e.1), pt, th0)
                    && let Some((work, _)) = eval(w1, r)
                {
                    best = best.min(work);
                }
                prev = Some((th0, f));
            }
        }
        assert!(best >= plan.cost() - 1e-12, "{best} < {}", plan.cost());
        assert!(
            best - plan.cost() < 2e-4,
            "the grid comes close: {best} vs {}",
            plan.cost()
        );
    }

    #[test]
    fn no_point_of_a_grid_beats_a_three_step_plan_with_both_inputs_free_over_a_curb() {
        // N = 3 with time and distance: three degrees of freedom once the constraints hold.
        // On a grid of (w₁, w₂, θ₀), θ₂ covers the distance left for each θ₁, and the θ₁ that
        // meets the time is refined from the sign changes of a scan.
        let (g, mut input) = curb_input(3, 1, 0.05);
        input.limits = Limits::NONE;
        let want_d = 3.0 * g.step_length;
        input.distance = Some(want_d);
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        let terrain = input.terrain.clone();
        let want_t = input.arrival_time.unwrap();
        let w0 = g.midstance_speed;
        let eval = |w: [f64; 2], th0: f64, th1: f64| -> Option<(f64, f64)> {
            let left =
                want_d - horizontal_length(th0, &terrain[0]) - horizontal_length(th1, &terrain[1]);
            let th2 = brent(|t| horizontal_length(t, &terrain[2]) - left, 1e-6, 0.84).ok()?;
            let speeds = [w0, w[0], w[1], w0];
            let mut work = 0.0;
            let mut time = 0.0;
            for (k, th) in [th0, th1, th2].into_iter().enumerate() {
                let p = required_push_off_on(speeds[k], speeds[k + 1], th, &terrain[k]).ok()?;
                if p < 0.0 {
                    return None;
                }
                let s = take_step_on(speeds[k], th, p, &terrain[k], &Limits::NONE).ok()?;
                work += s.energy.push_off_work;
                time += s.step_time;
            }
            Some((work, time - want_t))
        };
        let mut best = f64::INFINITY;
        const W: usize = 24;
        const TH: usize = 16;
        for i in 0..W {
            for j in 0..W {
                // Around the nominal gait (w₀ 0.37, θ₀ 0.375), where every plan of this walk lies.
                let w = [
                    0.28 + 0.2 * (i as f64 + 0.5) / W as f64,
                    0.28 + 0.2 * (j as f64 + 0.5) / W as f64,
                ];
                for l in 0..TH {
                    let th0 = 0.32 + 0.12 * (l as f64 + 0.5) / TH as f64;
                    let mut prev: Option<(f64, f64)> = None;
                    for m in 0..=24 {
                        let th1 = 0.3 + 0.16 * m as f64 / 24.0;
                        let f = eval(w, th0, th1).map_or(f64::NAN, |e| e.1);
                        if let Some((pt, pf)) = prev
                            && pf.is_finite()
                            && f.is_finite()
                            && pf.signum() != f.signum()
                            && let Ok(r) =
                                brent(|t| eval(w, th0, t).map_or(f64::NAN, |e| e.1), pt, th1)
                            && let Some((work, _)) = eval(w, th0, r)
                        {
                            best = best.min(work);
                        }
                        prev = Some((th1, f));
                    }
                }
            }
        }
        assert!(best.is_finite(), "the grid found no feasible plan");
        assert!(best >= plan.cost() - 1e-12, "{best} < {}", plan.cost());
        assert!(
            // A coarse grid in three dimensions: within 1 % (6e-4 here).
            best - plan.cost() < 1e-3,
            "the grid comes close: {best} vs {}",
            plan.cost()
        );
    }

    #[test]
    fn freeing_the_step_length_never_costs_more_at_the_same_time_and_distance() {
        for (n, at, h) in [(15, 7, 0.075), (6, 2, -0.05), (8, 3, 0.1)] {
            let (_, input) = curb_input(n, at, h);
            let fixed_plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
            let mut free = input.clone();
            free.limits = Limits::NONE;
            free.distance = Some(fixed_plan.totals.distance);
            let free_plan = plan_horizon(&HorizonSpec::new(free.clone()).unwrap()).unwrap();
            assert_sound(&free_plan, &free);
            assert!(
                free_plan.cost() <= fixed_plan.cost() + 1e-12,
                "{} > {}",
                free_plan.cost(),
                fixed_plan.cost()
            );
        }
    }

    #[test]
    fn an_arrival_time_too_short_for_the_push_off_limit_is_refused_by_name() {
        let (g, mut input) = curb_input(6, 3, 0.075);
        input.limits =
            Limits::new(Some(0.25), Some(g.half_angle), Some(g.half_angle), None).unwrap();
        input.arrival_time = Some(4.0 * g.step_time);
        let e = plan_horizon(&HorizonSpec::new(input).unwrap()).unwrap_err();
        assert_eq!(e.reason(), Some(Reason::ArrivalTimeUnreachable));
    }

    #[test]
    fn a_distance_out_of_reach_of_the_half_angle_limits_is_refused_by_name() {
        let (g, mut input) = curb_input(6, 3, 0.0);
        input.limits = Limits::new(None, Some(0.3), Some(0.4), None).unwrap();
        input.distance = Some(6.0 * 2.0 * 0.45f64.sin());
        let e = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap_err();
        assert_eq!(e.reason(), Some(Reason::DistanceUnreachable));
        // A fixed step length covers what it covers.
        input.limits = fixed(g.half_angle);
        let e = plan_horizon(&HorizonSpec::new(input).unwrap()).unwrap_err();
        assert_eq!(e.reason(), Some(Reason::DistanceUnreachable));
    }

    #[test]
    fn a_free_step_length_needs_a_distance_or_a_lower_bound() {
        let (_, mut input) = curb_input(4, 1, 0.05);
        input.limits = Limits::NONE;
        let e = HorizonSpec::new(input.clone()).unwrap_err();
        assert!(matches!(
            e,
            GaitError::InvalidInput {
                quantity: "distance",
                ..
            }
        ));
        input.limits = Limits::new(None, Some(0.2), None, None).unwrap();
        assert!(HorizonSpec::new(input).is_ok());
    }

    #[test]
    fn bad_inputs_are_refused_not_panicked_on() {
        for (start, n, target, t) in [
            (f64::NAN, 4, 0.37, 7.0),
            (0.37, 0, 0.37, 7.0),
            (0.37, MAX_HORIZON + 1, 0.37, 7.0),
            (0.37, 4, f64::INFINITY, 7.0),
            (0.37, 4, 0.37, -1.0),
        ] {
            let mut input = HorizonInput::new(start, n, target);
            input.arrival_time = Some(t);
            input.limits = fixed(0.3);
            assert!(HorizonSpec::new(input).is_err());
        }
    }

    #[test]
    fn a_push_off_limit_that_binds_is_met_exactly_and_the_plan_stays_optimal() {
        let (g, mut input) = curb_input(15, 7, 0.075);
        let free = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        let peak = free.steps.iter().map(|s| s.push_off).fold(0.0, f64::max);
        let cap = peak - 0.01;
        input.limits =
            Limits::new(Some(cap), Some(g.half_angle), Some(g.half_angle), None).unwrap();
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        assert!(plan.optimality.active_constraints >= 1);
        assert!(plan.steps.iter().any(|s| (s.push_off - cap).abs() < 1e-12));
        assert!(plan.cost() > free.cost());
    }

    #[test]
    fn reacting_to_a_curb_costs_more_than_anticipating_it() {
        for (h, free_length) in [(0.075, false), (-0.075, false), (0.075, true)] {
            let (g, mut input) = curb_input(15, 7, h);
            if free_length {
                input.limits = Limits::NONE;
                input.distance =
                    Some(14.0 * g.step_length + horizontal_length(g.half_angle, &input.terrain[7]));
            }
            let spec = HorizonSpec::new(input.clone()).unwrap();
            let ahead = plan_horizon(&spec).unwrap();
            let react = plan_reactive(&spec, &g).unwrap();
            assert_sound(&react, &input);
            // The nominal steps up to and onto the curb.
            for s in &react.steps[..8] {
                assert_eq!((s.half_angle, s.push_off), (g.half_angle, g.push_off));
            }
            assert!(
                react.cost() > ahead.cost(),
                "h {h}: {} ≤ {}",
                react.cost(),
                ahead.cost()
            );
        }
    }

    #[test]
    fn reacting_on_level_ground_is_planning() {
        let (g, input) = curb_input(5, 0, 0.0);
        let spec = HorizonSpec::new(input).unwrap();
        assert_eq!(
            plan_reactive(&spec, &g).unwrap(),
            plan_horizon(&spec).unwrap()
        );
    }

    #[test]
    fn a_single_step_of_fixed_length_meets_its_own_time_and_no_other() {
        let g = paper_nominal().unwrap();
        let mut input = HorizonInput::new(0.35, 1, g.midstance_speed);
        input.limits = fixed(g.half_angle);
        let free_time = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&free_time, &input);
        input.arrival_time = Some(free_time.totals.time);
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        input.arrival_time = Some(free_time.totals.time + 0.1);
        let e = plan_horizon(&HorizonSpec::new(input).unwrap()).unwrap_err();
        assert_eq!(e.reason(), Some(Reason::ArrivalTimeUnreachable));
    }

    #[test]
    fn with_only_a_lower_half_angle_bound_least_work_takes_the_shortest_steps_allowed() {
        let (g, mut input) = curb_input(6, 3, 0.05);
        let lo = 0.3;
        input.limits = Limits::new(None, Some(lo), None, None).unwrap();
        input.arrival_time = Some(6.0 * g.step_time);
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        for s in &plan.steps {
            assert!(s.half_angle >= lo);
        }
        // Not worse than walking every step at the bound.
        let mut at_bound = input.clone();
        at_bound.limits = fixed(lo);
        let fixed_plan = plan_horizon(&HorizonSpec::new(at_bound).unwrap()).unwrap();
        assert!(plan.cost() <= fixed_plan.cost() + 1e-12);
    }

    #[test]
    fn no_point_of_a_dense_grid_beats_a_three_step_plan_against_a_push_off_limit() {
        let (g, mut input) = curb_input(3, 1, 0.075);
        let free = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        let peak = free.steps.iter().map(|s| s.push_off).fold(0.0, f64::max);
        input.limits = Limits::new(
            Some(peak - 0.005),
            Some(g.half_angle),
            Some(g.half_angle),
            None,
        )
        .unwrap();
        let plan = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
        assert_sound(&plan, &input);
        assert!(plan.optimality.active_constraints >= 1);
        let brute = brute_force_fixed(&input, 4000);
        assert!(brute >= plan.cost() - 1e-12, "{brute} < {}", plan.cost());
        // On the limit the cost is not flat: the grid (spacing 2e-4 in w₁) comes within
        // about its spacing times the slope.
        assert!(brute - plan.cost() < 1e-4, "{brute} vs {}", plan.cost());
    }
}
