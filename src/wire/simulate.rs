//! `POST /simulate`: many steps under a controller, with pushes and gait switches, and the
//! hip's path.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{
    Extras, GaitIn, GroundForceOut, LimitsIn, Problem, StepOut, TotalsOut, UnitsIn, is_default,
};
use super::plan::PlanObjective;
use super::si::{Dimension, Dimensional, Si, Sink};
use crate::gait::simulate::{Fall, Recovery, SimStep, Trajectory, Walk};
use crate::gait::{Margin, Reason, Strategy};

/// How a simulated walker chooses its steps: one of the one-step controllers (the solver's
/// [`Strategy`], by its own codes), or `plan`, receding-horizon plans (`gait::simulate`,
/// "Receding horizon"). The one request word that names either.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WalkStrategy {
    /// A one-step controller at every step.
    Control(Strategy),
    /// At every step the first step of a new `horizon`-step plan.
    Plan,
}

impl WalkStrategy {
    /// Every walk strategy: each controller (the default first), then `plan`.
    pub const ALL: [WalkStrategy; Strategy::ALL.len() + 1] = {
        let mut all = [WalkStrategy::Plan; Strategy::ALL.len() + 1];
        let mut i = 0;
        while i < Strategy::ALL.len() {
            all[i] = WalkStrategy::Control(Strategy::ALL[i]);
            i += 1;
        }
        all
    };

    /// The API name.
    #[must_use]
    pub const fn code(self) -> &'static str {
        match self {
            WalkStrategy::Control(s) => s.code(),
            WalkStrategy::Plan => "plan",
        }
    }
}

impl Default for WalkStrategy {
    fn default() -> Self {
        WalkStrategy::Control(Strategy::default())
    }
}

impl From<Strategy> for WalkStrategy {
    fn from(s: Strategy) -> Self {
        WalkStrategy::Control(s)
    }
}

/// A push at mid-stance.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct DisturbanceIn {
    /// The step at whose mid-stance it acts (from 0; below `step_count`; one push a step).
    #[schema(maximum = 9999)]
    pub step: u32,
    /// The change of the mid-stance speed, in [-1e6, 1e6].
    #[schema(minimum = -1e6, maximum = 1e6, example = 0.15)]
    pub delta_speed: f64,
}

/// A new target speed from a step on (a gait switch, §5.4).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TargetChangeIn {
    /// The first step that aims at the new target (below `step_count`; one change a step).
    #[schema(maximum = 9999)]
    pub step: u32,
    /// The new target speed (at least 1e-6).
    #[schema(minimum = 1e-6, maximum = 1e6, example = 0.5)]
    pub target_speed: f64,
}

/// Whether to sample the hip's path, and how finely.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryIn {
    /// The sampling interval (non-dimensional time).
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.05)]
    pub dt: f64,
}

/// `POST /simulate` body.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SimulateRequest {
    /// The nominal gait; its w₀ is the target until a target change.
    pub nominal: GaitIn,
    /// The mid-stance speed of step 0.
    #[schema(exclusive_minimum = 0.0, maximum = 1e6, example = 0.37)]
    pub initial_speed: f64,
    /// How many steps to walk (at most 10000 by default).
    #[schema(minimum = 0, maximum = 10000, example = 10)]
    pub step_count: u32,
    /// The controller (default `switching`), or `plan`: at every step the first step of a new
    /// least-energy plan of `horizon` steps over the terrain ahead (receding horizon).
    #[serde(default, skip_serializing_if = "is_default")]
    pub strategy: WalkStrategy,
    /// With `strategy: plan`, how many steps each plan looks ahead (1 to 200; fewer near the
    /// walk's end). Σ over the steps of min(`horizon`, steps left) is at most 20000.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1, maximum = 200, example = 15)]
    pub horizon: Option<u32>,
    /// With `strategy: plan`: the walk's Σ T over all its steps (each plan gets the time left;
    /// `horizon` must then be at least `step_count`).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 1e6)]
    pub arrival_time: Option<f64>,
    /// With `strategy: plan`: the walk's Σ D (horizontal) over all its steps, as
    /// `arrival_time`. Required when the step length is free and `min_half_angle` is not above
    /// 0.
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
    /// For `optimal` and for recovery plans, `nearest_nominal` (the default) or `least_work`;
    /// with `strategy: plan`, what every plan minimises: `least_work` (the default) or
    /// `energy_time` with `time_cost`, as in `/control/plan`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub objective: Option<PlanObjective>,
    /// With `objective: energy_time`: the cost of a unit of time (required there, nowhere
    /// else).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 1e6)]
    pub time_cost: Option<f64>,
    /// Limits on every step.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsIn>,
    /// Pushes at mid-stance, at most one a step.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(max_items = 10000)]
    pub disturbances: Option<Vec<DisturbanceIn>>,
    /// Target changes (gait switches), at most one a step.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(max_items = 10000)]
    pub target_changes: Option<Vec<TargetChangeIn>>,
    /// The step heights of the walk's first steps, per ℓ (step k lands `terrain[k]` above its
    /// stance foot; level past the list; at most `step_count` entries). Each step's controller
    /// sees its own step's height.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(max_items = 10000)]
    pub terrain: Option<Vec<f64>>,
    /// The step heights in m (with `units`), instead of `terrain`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(max_items = 10000)]
    pub terrain_m: Option<Vec<f64>>,
    /// What to do when the controller has no one-step answer (default `none`; not with
    /// `strategy: plan`, which plans every step).
    #[serde(default, skip_serializing_if = "is_default")]
    pub recovery: Recovery,
    /// Sample the hip's path every `dt`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trajectory: Option<TrajectoryIn>,
    /// Units for the nominal `human_speed_mps` and the `si` objects.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub units: Option<UnitsIn>,
}

/// One simulated step: a full step answer, its index and the push at its mid-stance.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct SimStepOut {
    /// The step's index, from 0.
    pub step: usize,
    /// The disturbance applied at its mid-stance (0 when none); `measured_speed` includes it.
    pub delta_speed: f64,
    /// Whether the step came from a plan: a recovery plan, or every step with `strategy: plan`
    /// (its `strategy_used` is then `optimal`, and its `target_speed` the speed the plan's
    /// first step reaches).
    pub planned: bool,
    /// The step (its `si` has this step's quantities and `delta_speed_mps`).
    #[serde(flatten)]
    pub answer: StepOut,
}

impl SimStepOut {
    /// The answer for simulated step `s`.
    #[must_use]
    pub fn new(s: &SimStep, extras: Extras) -> Self {
        let without_si = Extras {
            units: None,
            ..extras
        };
        let mut out = SimStepOut {
            step: s.index,
            delta_speed: s.delta_speed,
            planned: s.planned,
            answer: StepOut::new(&s.control, without_si),
        };
        out.answer.si = extras.si(&out);
        out
    }
}

impl Dimensional for SimStepOut {
    fn quantities(&self, si: &mut impl Sink) {
        self.answer.quantities(si);
        si.number("delta_speed_mps", Dimension::Speed, self.delta_speed);
    }
}

/// Where and why a simulated walker fell.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct FallOut {
    /// The step at whose mid-stance no feasible step existed.
    pub step: usize,
    /// The disturbance applied at that mid-stance (0 when none).
    pub delta_speed: f64,
    /// The mid-stance speed the controller faced there, the disturbance included.
    pub measured_speed: f64,
    /// On terrain: the height of the step it could not take.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_height: Option<f64>,
    /// Why.
    pub reason: Reason,
    /// Why, in words.
    pub detail: String,
    /// The margins of the step tried, when one was.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ground_force: Option<GroundForceOut>,
    /// The margins that were too small (empty when the fall is not about a margin).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failed_margins: Option<Vec<Margin>>,
    /// SI values, when `units` were given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<FallOut>)]
    pub si: Option<Si>,
}

impl FallOut {
    /// The answer for fall `f`.
    #[must_use]
    pub fn new(f: &Fall, extras: Extras) -> Self {
        let problem = Problem::from_gait(&f.error, "");
        let mut out = FallOut {
            step: f.step,
            delta_speed: f.delta_speed,
            measured_speed: f.measured_speed,
            step_height: extras.terrain(f.step_height),
            reason: problem.reason.unwrap_or(Reason::NoSolution),
            detail: problem.detail,
            ground_force: problem.ground_force,
            failed_margins: problem.failed_margins,
            si: None,
        };
        out.si = extras.si(&out);
        out
    }
}

impl Dimensional for FallOut {
    fn quantities(&self, si: &mut impl Sink) {
        si.number("delta_speed_mps", Dimension::Speed, self.delta_speed);
        si.number("measured_speed_mps", Dimension::Speed, self.measured_speed);
        si.optional("step_height_m", Dimension::Length, self.step_height);
        si.nested("ground_force_n", self.ground_force.as_ref());
    }
}

/// The hip's path, sampled in time across the steps.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct TrajectoryOut {
    /// The sampling interval.
    pub dt: f64,
    /// Time since the first mid-stance (the last sample is the walk's last mid-stance).
    pub t: Vec<f64>,
    /// Hip position, forward (the first stance foot at 0).
    pub x: Vec<f64>,
    /// Hip height (on a unit circle about the stance foot).
    pub y: Vec<f64>,
    /// The step of each sample.
    pub step: Vec<usize>,
    /// Where each stance foot stood, and the foot after the last heel-strike.
    pub feet: Vec<f64>,
    /// On terrain: the height of each foot of `feet` (the first at 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub foot_heights: Option<Vec<f64>>,
    /// The path in SI units, when `units` were given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = super::si::schema::<TrajectoryOut>)]
    pub si: Option<Si>,
}

impl TrajectoryOut {
    /// The answer for path `t` sampled every `dt`.
    #[must_use]
    pub fn new(t: Trajectory, dt: f64, extras: Extras) -> Self {
        let mut out = TrajectoryOut {
            dt,
            t: t.t,
            x: t.x,
            y: t.y,
            step: t.step,
            feet: t.feet,
            foot_heights: extras.terrain.then_some(t.foot_heights),
            si: None,
        };
        out.si = extras.si(&out);
        out
    }
}

impl Dimensional for TrajectoryOut {
    fn quantities(&self, si: &mut impl Sink) {
        si.number("dt_s", Dimension::Time, self.dt);
        si.list("t_s", Dimension::Time, &self.t);
        si.list("x_m", Dimension::Length, &self.x);
        si.list("y_m", Dimension::Length, &self.y);
        si.list("feet_m", Dimension::Length, &self.feet);
        if let Some(heights) = &self.foot_heights {
            si.list("foot_heights_m", Dimension::Length, heights);
        }
    }
}

/// A simulated walk.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct SimulateOut {
    /// The steps taken.
    pub steps: Vec<SimStepOut>,
    /// Null when every step was taken; else where and why the walker fell.
    pub fell: Option<FallOut>,
    /// Sums over the steps.
    pub totals: TotalsOut,
    /// The hip's path, when asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trajectory: Option<TrajectoryOut>,
}

impl SimulateOut {
    /// The answer for `walk` and its hip path.
    #[must_use]
    pub fn new(walk: &Walk, path: Option<(Trajectory, f64)>, extras: Extras) -> Self {
        SimulateOut {
            steps: walk
                .steps
                .iter()
                .map(|s| SimStepOut::new(s, extras))
                .collect(),
            fell: walk.fell.as_ref().map(|f| FallOut::new(f, extras)),
            totals: TotalsOut::new(&walk.totals(), extras),
            trajectory: path.map(|(t, dt)| TrajectoryOut::new(t, dt, extras)),
        }
    }
}
