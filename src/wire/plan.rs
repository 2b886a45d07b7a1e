//! `POST /control/plan`: without `horizon`, the fewest feasible steps to a target speed
//! (multi-step recovery, [`PlanOut`]); with `horizon: N`, exactly N steps of least energy over
//! the terrain, on time and over a distance when asked ([`HorizonOut`], `gait::horizon`).

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{Extras, GaitIn, LimitsIn, StepOut, TotalsOut, UnitsIn};
use super::si::{Dimension, Dimensional, Si, Sink};
use crate::gait::horizon::{HorizonObjective, HorizonPlan, Multipliers, Optimality, Residuals};
use crate::gait::plan::Plan;
use crate::gait::simulate::Totals;
use crate::gait::{GaitError, Objective, Reason, Step, Strategy};

/// What a plan minimises: one word for both kinds of plan. Without `horizon` each step is
/// chosen by the optimal controller with `nearest_nominal` (the default) or `least_work`
/// ([`Objective`]); with `horizon` the whole plan minimises `least_work` (the default, Σ P²/2)
/// or `energy_time` (Σ P²/2 + `time_cost` · Σ T) ([`HorizonObjective`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PlanObjective {
    /// Fewest-steps plans only: each step the least change from the nominal step.
    NearestNominal,
    /// The least push-off work (Σ P²/2 with `horizon`; P²/2 a step without).
    #[default]
    LeastWork,
    /// With `horizon` only: Σ P²/2 + `time_cost` · Σ T.
    EnergyTime,
}

impl From<Objective> for PlanObjective {
    fn from(o: Objective) -> Self {
        match o {
            Objective::NearestNominal => PlanObjective::NearestNominal,
            Objective::LeastWork => PlanObjective::LeastWork,
        }
    }
}

impl From<HorizonObjective> for PlanObjective {
    fn from(o: HorizonObjective) -> Self {
        match o {
            HorizonObjective::LeastWork => PlanObjective::LeastWork,
            HorizonObjective::EnergyTime { .. } => PlanObjective::EnergyTime,
        }
    }
}

/// A plan to set beside an N-step plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Compare {
    /// A walker that does not anticipate: the nominal controls until it has taken the first
    /// step that is not level, then the optimal plan over the steps, time and distance left.
    Reactive,
}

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
    /// The most steps the plan may take (default 10). Not with `horizon`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1, maximum = 1000, example = 10)]
    pub max_steps: Option<u32>,
    /// Plan exactly this many steps for the least energy (at most 200), instead of the fewest
    /// steps. `terrain` then has at most `horizon` entries.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1, maximum = 200, example = 15)]
    pub horizon: Option<u32>,
    /// With `horizon`: the sum of the N step times, to arrive on time.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
    pub arrival_time: Option<f64>,
    /// With `horizon`: the sum of the N horizontal step lengths. Required when the step length
    /// is free (`min_half_angle` below `max_half_angle`) and `min_half_angle` is not above 0:
    /// least work alone drifts to ever shorter steps.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
    pub distance: Option<f64>,
    /// `arrival_time` in s (with `units`), instead of it.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
    pub arrival_time_s: Option<f64>,
    /// `distance` in m (with `units`), instead of it.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
    pub distance_m: Option<f64>,
    /// What the plan minimises: without `horizon`, how each step is chosen (`nearest_nominal`,
    /// the default, or `least_work`); with it, `least_work` (the default, Σ P²/2) or
    /// `energy_time` (Σ P²/2 + `time_cost` · Σ T).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub objective: Option<PlanObjective>,
    /// With `objective: energy_time`: the cost of a unit of time, in units of M g ℓ per
    /// √(ℓ/g) (required there, nowhere else).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 1e6)]
    pub time_cost: Option<f64>,
    /// With `horizon`: also plan as a walker that reacts instead of anticipating, and answer
    /// both (`reactive`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compare: Option<Compare>,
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

/// What `POST /control/plan` answers: an N-step plan with `horizon`, the fewest steps without.
/// (For the spec; a client knows which it asked for and reads that type.)
#[derive(Debug, Clone, PartialEq, Serialize, ToSchema)]
#[serde(untagged)]
pub enum PlanAnswer {
    /// With `horizon`.
    Horizon(Box<HorizonOut>),
    /// Without.
    Fewest(PlanOut),
}

/// An N-step plan of least energy (`POST /control/plan` with `horizon`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct HorizonOut {
    /// N.
    pub horizon: usize,
    /// What the plan minimises: `least_work` or `energy_time`.
    pub objective: PlanObjective,
    /// The cost of a unit of time (`energy_time`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_cost: Option<f64>,
    /// The speed asked for after the last step.
    pub target_speed: f64,
    /// The speed after the last step.
    pub final_speed: f64,
    /// The arrival time asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arrival_time: Option<f64>,
    /// The distance asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distance: Option<f64>,
    /// The plan: its steps, books, residuals and optimality.
    #[serde(flatten)]
    pub plan: HorizonPlanOut,
    /// With `compare: reactive`: the plan of a walker that reacts to the terrain instead.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reactive: Option<ReactiveOut>,
    /// SI values, when `units` were given (the steps and totals carry their own).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<HorizonOut>)]
    pub si: Option<Si>,
}

/// The steps of an N-step plan and how good it is.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct HorizonPlanOut {
    /// The N steps, chained: each starts at the speed the one before reached. The first is
    /// what to do now (receding horizon: do it, measure, plan again).
    pub steps: Vec<StepOut>,
    /// Sums over the steps (`height_gain` included).
    pub totals: TotalsOut,
    /// The objective's value: Σ P²/2, plus `time_cost` · Σ T for `energy_time`.
    pub cost: f64,
    /// How far the plan is from what was asked.
    pub residuals: ResidualsOut,
    /// How close the plan is to optimal.
    pub optimality: OptimalityOut,
    /// The Lagrange multipliers of the time and distance constraints.
    pub multipliers: MultipliersOut,
}

/// A walker that reacts: the nominal controls through the first step that is not level, then
/// the optimal plan over what is left.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct ReactiveOut {
    /// The steps taken with the nominal controls (through the first step that is not level).
    pub nominal_steps: usize,
    /// Its plan.
    #[serde(flatten)]
    pub plan: HorizonPlanOut,
    /// Its cost minus the anticipating plan's: what not looking ahead costs.
    pub extra_cost: f64,
}

/// The plan's values minus the request's.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct ResidualsOut {
    /// Σ T − `arrival_time`, when one was asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time: Option<f64>,
    /// Σ D − `distance`, when one was asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distance: Option<f64>,
    /// The last step's `next_speed` minus `target_speed`.
    pub final_speed: f64,
}

/// How close a plan is to the optimum (the global search on a grid, then Newton on the
/// optimality conditions).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct OptimalityOut {
    /// Speeds per intermediate step of the global search (dynamic programming).
    pub grid_points: usize,
    /// Their largest spacing: the global search's resolution in speed.
    pub grid_spacing: f64,
    /// The largest residual of the optimality (KKT) conditions at the answer.
    pub kkt_residual: f64,
    /// The tolerance the residual met: 1e-12, or 1e-9 where rounding stopped Newton improving
    /// before 1e-12 (a plan above 1e-9 is refused).
    pub kkt_tolerance: f64,
    /// Newton iterations taken.
    pub newton_iterations: usize,
    /// Step constraints active at the answer (a push-off or half-angle on its bound, a margin at
    /// its minimum).
    pub active_constraints: usize,
}

/// The multipliers of L = J + λ(Σ T − arrival_time) + μ(Σ D − distance): the cost of a unit
/// less time is λ, of a unit more distance −μ.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct MultipliersOut {
    /// λ, with an arrival time.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time: Option<f64>,
    /// μ, with a distance and the step length free.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distance: Option<f64>,
}

impl From<&Residuals> for ResidualsOut {
    fn from(r: &Residuals) -> Self {
        ResidualsOut {
            time: r.time,
            distance: r.distance,
            final_speed: r.final_speed,
        }
    }
}

impl From<&Optimality> for OptimalityOut {
    fn from(o: &Optimality) -> Self {
        OptimalityOut {
            grid_points: o.grid_points,
            grid_spacing: o.grid_spacing,
            kkt_residual: o.kkt_residual,
            kkt_tolerance: o.kkt_tolerance,
            newton_iterations: o.newton_iterations,
            active_constraints: o.active_constraints,
        }
    }
}

impl From<&Multipliers> for MultipliersOut {
    fn from(m: &Multipliers) -> Self {
        MultipliersOut {
            time: m.time,
            distance: m.distance,
        }
    }
}

impl HorizonPlanOut {
    /// The answer for `p`, every step aimed at `target`.
    #[must_use]
    pub fn new(p: &HorizonPlan, target: f64, extras: Extras) -> Self {
        let step = |s: &Step| {
            let mut out = StepOut::of(s, target, Strategy::Optimal, extras);
            out.si = extras.si(&out);
            out
        };
        let t = &p.totals;
        let totals = Totals {
            step_count: p.steps.len(),
            time: t.time,
            distance: t.distance,
            push_off_work: t.push_off_work,
            collision_loss: t.collision_loss,
            height_gain: t.height_gain,
            disturbance_work: 0.0,
        };
        HorizonPlanOut {
            steps: p.steps.iter().map(step).collect(),
            totals: TotalsOut::new(&totals, extras),
            cost: p.cost(),
            residuals: (&p.residuals).into(),
            optimality: (&p.optimality).into(),
            multipliers: (&p.multipliers).into(),
        }
    }
}

impl HorizonOut {
    /// The answer for `plan` (and the reactive plan beside it, with the nominal steps it took),
    /// from the request's `arrival_time` and `distance`. Its steps show the terrain's keys.
    #[must_use]
    pub fn new(
        plan: &HorizonPlan,
        reactive: Option<(&HorizonPlan, usize)>,
        target: f64,
        asked: (Option<f64>, Option<f64>),
        extras: Extras,
    ) -> Self {
        let extras = Extras {
            terrain: true,
            ..extras
        };
        let final_speed = plan.steps.last().map_or(f64::NAN, |s| s.next_speed);
        let time_cost = match plan.objective {
            HorizonObjective::LeastWork => None,
            HorizonObjective::EnergyTime { time_cost } => Some(time_cost),
        };
        let mut out = HorizonOut {
            horizon: plan.steps.len(),
            objective: plan.objective.into(),
            time_cost,
            target_speed: target,
            final_speed,
            arrival_time: asked.0,
            distance: asked.1,
            plan: HorizonPlanOut::new(plan, target, extras),
            reactive: reactive.map(|(r, nominal_steps)| ReactiveOut {
                nominal_steps,
                plan: HorizonPlanOut::new(r, target, extras),
                extra_cost: r.cost() - plan.cost(),
            }),
            si: None,
        };
        out.si = extras.si(&out);
        out
    }
}

impl Dimensional for HorizonOut {
    fn quantities(&self, si: &mut impl Sink) {
        si.number("target_speed_mps", Dimension::Speed, self.target_speed);
        si.number("final_speed_mps", Dimension::Speed, self.final_speed);
        si.optional("arrival_time_s", Dimension::Time, self.arrival_time);
        si.optional("distance_m", Dimension::Length, self.distance);
        si.number("cost_j", Dimension::Energy, self.plan.cost);
    }
}
