//! Walking many steps under a controller, with disturbances and target changes, over terrain,
//! and the hip's path in time.
//!
//! Terrain is a list of step heights in the [`Schedule`]: step k lands `height_at(k)` above
//! its stance foot (level past the list). The controller of each step sees that step's
//! height ([`control_on`]); a recovery plan the heights from its step on ([`plan_on`]); a
//! fall reports the height of the step it fell on; the hip's path follows the feet up and
//! down.
//!
//! [`plan_on`]: super::plan::plan_on
//!
//! # Receding horizon
//! With [`Stepper::Plan`] no one-step controller is used: at every step the walker plans the
//! least-energy N steps ahead ([`plan_horizon`]) from the speed it measures there (the push
//! included), over the terrain ahead and toward the target of that step, and takes the plan's
//! first step; then it plans again. Near the walk's end the plan looks only as far as the walk
//! goes (min(N, steps left)). An arrival time or a distance is the walk's own (Σ T, Σ D over
//! all its steps): each plan gets what is left, so N must reach the walk's end. Without
//! pushes the walk is the first plan, step by step (Bellman: the tail of an optimal plan is
//! the optimal plan of the tail). A walker that cannot plan (the time left is too short after
//! a push, a target out of reach) falls, with the planner's reason. With the step length fixed
//! and an arrival time, the last step has no freedom left (its time is what its speeds make
//! it): a push there is a fall, and without one the time left matches to rounding.

use super::cancel::Cancel;
use super::control::{Control, Objective, Strategy, control_on};
use super::horizon::{HorizonInput, HorizonObjective, HorizonSpec, MAX_HORIZON, plan_horizon};
use super::numeric::brent_with;
use super::plan::plan_on_until;
use super::step::Angle;
use super::terrain::Ground;
use std::collections::BTreeMap;

use super::{GaitError, Limits, Reason, SteadyGait, positive, tol};

/// How the simulated walker recovers when its controller has no one-step answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Recovery {
    /// It does not: the walk ends there (`fell`).
    #[default]
    None,
    /// It re-plans every step (the fewest-step plan of [`plan_on`]) and takes the plan's first
    /// step.
    ///
    /// [`plan_on`]: super::plan::plan_on
    Plan {
        /// The longest plan considered ([`super::plan::DEFAULT_MAX_STEPS`] unless said).
        max_steps: usize,
    },
}

impl Recovery {
    /// Every kind of recovery, as the API names them (a plan of the default length).
    pub const ALL: [Recovery; 2] = [
        Recovery::None,
        Recovery::Plan {
            max_steps: super::plan::DEFAULT_MAX_STEPS,
        },
    ];

    /// The API name.
    #[must_use]
    pub const fn code(self) -> &'static str {
        match self {
            Recovery::None => "none",
            Recovery::Plan { .. } => "plan",
        }
    }
}

/// How each step of a walk is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stepper {
    /// A one-step controller toward the target ([`control_on`]), with the simulation's
    /// objective and recovery.
    Control(Strategy),
    /// Receding horizon: every step the first of a new N-step plan (see the module docs).
    Plan(Receding),
}

impl Default for Stepper {
    fn default() -> Self {
        Stepper::Control(Strategy::default())
    }
}

impl From<Strategy> for Stepper {
    fn from(s: Strategy) -> Self {
        Stepper::Control(s)
    }
}

/// The most plan steps a receding-horizon walk may plan in all, Σₖ min(N, step_count − k):
/// about half a second of planning at the ~20 µs a plan step of the horizon benches (15 steps
/// in 0.3 ms, 100 in 2.1 ms), well below the heavy routes' time limit.
pub const MAX_RECEDING_PLAN_STEPS: usize = 20_000;

/// A receding-horizon walker ([`Stepper::Plan`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Receding {
    /// N, how many steps each plan looks ahead (at most [`MAX_HORIZON`]; fewer near the end).
    pub horizon: usize,
    /// The walk's Σ T over all its steps, if it must arrive on time.
    pub arrival_time: Option<f64>,
    /// The walk's Σ D (horizontal) over all its steps, if it must cover a distance.
    pub distance: Option<f64>,
    /// What every plan minimises.
    pub objective: HorizonObjective,
}

impl Receding {
    /// The plan of step `k` of `sim`, from the mid-stance speed `w` toward `target`, with
    /// `spent` = (Σ T, Σ D) of the steps taken so far.
    fn spec(
        &self,
        sim: &Simulation,
        k: usize,
        (w, target): (f64, f64),
        spent: (f64, f64),
    ) -> Result<HorizonSpec, GaitError> {
        let n = self
            .horizon
            .min(sim.schedule.step_count().saturating_sub(k))
            .max(1);
        let ahead = sim.schedule.terrain_from(k);
        let left = |total: Option<f64>, spent: f64, reason, what: &str| match total {
            // Before the first step the value is the request's, for the plan to validate.
            Some(t) if k > 0 && t - spent <= 0.0 => Err(GaitError::physical(
                reason,
                format!(
                    "the {k} steps taken so far need {spent}, the walk's {what} is {t}: nothing is left for the steps to go"
                ),
                None,
            )),
            other => Ok(other.map(|t| t - spent)),
        };
        HorizonSpec::new(HorizonInput {
            start_speed: w,
            horizon: n,
            terrain: ahead[..n.min(ahead.len())].to_vec(),
            target_speed: target,
            arrival_time: left(
                self.arrival_time,
                spent.0,
                Reason::ArrivalTimeUnreachable,
                "arrival time",
            )?,
            distance: left(
                self.distance,
                spent.1,
                Reason::DistanceUnreachable,
                "distance",
            )?,
            objective: self.objective,
            limits: sim.limits,
        })
    }

    /// Whether `sim` can be walked with this planner: the checks of [`HorizonSpec::new`] on
    /// the first step's plan, and the walk's own.
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`]: `horizon` outside 1..=[`MAX_HORIZON`], below the step
    /// count with an arrival time or a distance (each plan must see the walk's end), or more
    /// than [`MAX_RECEDING_PLAN_STEPS`] plan steps in all; whatever [`HorizonSpec::new`]
    /// refuses in the first plan (a free step length with neither a distance nor a
    /// `min_half_angle` above 0, a `time_cost` out of range, ...).
    pub fn check(&self, sim: &Simulation) -> Result<(), GaitError> {
        let bad = |detail| {
            Err(GaitError::InvalidInput {
                quantity: "horizon",
                detail,
            })
        };
        let n = sim.schedule.step_count();
        if !(1..=MAX_HORIZON).contains(&self.horizon) {
            return bad("must be an integer in [1, 200]");
        }
        if (self.arrival_time.is_some() || self.distance.is_some()) && self.horizon < n {
            return bad(
                "must be at least step_count with an arrival_time or a distance: they are the walk's, and each plan must see its end",
            );
        }
        let planned: usize = (0..n).map(|k| self.horizon.min(n - k)).sum();
        if planned > MAX_RECEDING_PLAN_STEPS {
            return bad(
                "plans more than 20000 steps over the walk (the sum over its steps of min(horizon, steps left))",
            );
        }
        // A walk of no steps still has its words checked (as a plan of one step).
        let target = sim
            .schedule
            .target_change_at(0)
            .unwrap_or(sim.nominal.midstance_speed);
        self.spec(sim, 0, (sim.initial_speed, target), (0.0, 0.0))
            .map(drop)
    }
}

/// A mistake in one entry of a list of per-step events (a push, a target change).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EntryError {
    /// The list, as the API names it: `disturbances`, `target_changes` or `terrain`.
    pub list: &'static str,
    /// The entry's index in its list.
    pub index: usize,
    /// The entry's field at fault: `step`, `delta_speed` or `target_speed`; `""` for an entry
    /// of `terrain`, which is a bare number (its pointer is `/terrain/{index}`).
    pub field: &'static str,
    /// What is wrong.
    pub detail: String,
}

/// What happens at the mid-stances of a walk of `step_count` steps: at most one push and
/// one target change a step, each at a step the walk takes. [`Schedule::new`] refuses
/// anything else, so a walk cannot be given two pushes at one step, or a push it never meets.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Schedule {
    step_count: usize,
    pushes: BTreeMap<usize, f64>,
    targets: BTreeMap<usize, f64>,
    terrain: Vec<Ground>,
}

impl Schedule {
    /// The walk of `step_count` steps with pushes `(k, Δw)` (at mid-stance of step k the speed
    /// jumps by Δw, |Δw| ≤ 1e6), target changes `(k, w*)` (from step k on the target is w*,
    /// in [1e-6, 1e6]) and terrain: `terrain[k]` is the height (per ℓ) of step k's landing
    /// foot above its stance foot, level past the list. Heights past `step_count` are kept:
    /// they are the ground ahead, which recovery plans look at.
    ///
    /// # Errors
    /// Every entry at fault, in list order (pushes, target changes, terrain): a step at or past
    /// `step_count`, a step already given earlier in the same list, a push that is not a
    /// number in [-1e6, 1e6], a target outside [1e-6, 1e6], a height that is not a number in
    /// (−2, 2) (list `terrain`, field `""`; whether a step can take a height is the step's).
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::simulate::Schedule;
    /// let s = Schedule::new(10, &[(2, 0.1)], &[(5, 0.5)], &[0.05, -0.05]).unwrap();
    /// assert_eq!((s.push_at(2), s.push_at(3), s.target_change_at(5)), (0.1, 0.0, Some(0.5)));
    /// assert_eq!((s.height_at(1), s.height_at(2)), (-0.05, 0.0));
    /// let errors = Schedule::new(10, &[(2, 0.1), (2, 0.2), (10, 0.1)], &[], &[f64::NAN]).unwrap_err();
    /// assert_eq!(errors.iter().map(|e| (e.list, e.index)).collect::<Vec<_>>(),
    ///            [("disturbances", 1), ("disturbances", 2), ("terrain", 0)]);
    /// ```
    pub fn new(
        step_count: usize,
        disturbances: &[(usize, f64)],
        target_changes: &[(usize, f64)],
        terrain: &[f64],
    ) -> Result<Self, Vec<EntryError>> {
        let mut errors = Vec::new();
        let push = |d: f64| {
            if d.is_finite() && d.abs() <= tol::INPUT_CEILING {
                Ok(())
            } else {
                Err("must be a number in [-1e6, 1e6]")
            }
        };
        let target = |w: f64| match super::target("target_speed", w) {
            Err(GaitError::InvalidInput { detail, .. }) => Err(detail),
            _ => Ok(()),
        };
        let pushes = by_step(
            ("disturbances", "delta_speed"),
            disturbances,
            step_count,
            push,
            &mut errors,
        );
        let targets = by_step(
            ("target_changes", "target_speed"),
            target_changes,
            step_count,
            target,
            &mut errors,
        );
        let mut grounds = Vec::with_capacity(terrain.len());
        for (index, &h) in terrain.iter().enumerate() {
            match Ground::step(h) {
                Ok(g) => grounds.push(g),
                Err(GaitError::InvalidInput { detail, .. }) => errors.push(EntryError {
                    list: "terrain",
                    index,
                    field: "",
                    detail: detail.to_owned(),
                }),
                Err(_) => {}
            }
        }
        if errors.is_empty() {
            Ok(Schedule {
                step_count,
                pushes,
                targets,
                terrain: grounds,
            })
        } else {
            Err(errors)
        }
    }

    /// A walk of `step_count` steps with nothing happening.
    #[must_use]
    pub fn steps(step_count: usize) -> Self {
        Schedule {
            step_count,
            ..Schedule::default()
        }
    }

    /// How many steps the walk takes.
    #[must_use]
    pub fn step_count(&self) -> usize {
        self.step_count
    }

    /// The push at mid-stance of step `k` (0 when none).
    #[must_use]
    pub fn push_at(&self, k: usize) -> f64 {
        self.pushes.get(&k).copied().unwrap_or(0.0)
    }

    /// The new target from step `k` on, when one is given at `k`.
    #[must_use]
    pub fn target_change_at(&self, k: usize) -> Option<f64> {
        self.targets.get(&k).copied()
    }

    /// The height of step `k`'s landing foot above its stance foot (0 past the terrain).
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::simulate::Schedule;
    /// let s = Schedule::new(4, &[], &[], &[0.1, 0.0, -0.1]).unwrap();
    /// assert_eq!([s.height_at(0), s.height_at(2), s.height_at(3)], [0.1, -0.1, 0.0]);
    /// assert!(s.ground_at(1).is_level() && s.terrain_from(2).len() == 1);
    /// ```
    #[must_use]
    pub fn height_at(&self, k: usize) -> f64 {
        self.ground_at(k).step_height().unwrap_or(0.0)
    }

    /// The ground of step `k` (level past the terrain).
    #[must_use]
    pub fn ground_at(&self, k: usize) -> Ground {
        self.terrain.get(k).copied().unwrap_or(Ground::LEVEL)
    }

    /// The ground of every step from `k` on, as far as the terrain goes.
    #[must_use]
    pub fn terrain_from(&self, k: usize) -> &[Ground] {
        self.terrain.get(k..).unwrap_or(&[])
    }
}

/// The entries of one list by step, each error pushed onto `errors`: a step outside the walk,
/// one already given, a value `check` refuses.
fn by_step(
    (list, field): (&'static str, &'static str),
    entries: &[(usize, f64)],
    step_count: usize,
    check: impl Fn(f64) -> Result<(), &'static str>,
    errors: &mut Vec<EntryError>,
) -> BTreeMap<usize, f64> {
    let mut map = BTreeMap::new();
    let mut first_at: BTreeMap<usize, usize> = BTreeMap::new();
    for (index, &(step, value)) in entries.iter().enumerate() {
        let mut fault = |field, detail| {
            errors.push(EntryError {
                list,
                index,
                field,
                detail,
            });
        };
        if step >= step_count {
            fault(
                "step",
                format!("must be a step of the simulation: below step_count ({step_count})"),
            );
        } else if let Some(first) = first_at.get(&step) {
            fault(
                "step",
                format!("step {step} is already given in /{list}/{first}: one entry a step"),
            );
        } else {
            first_at.insert(step, index);
            map.insert(step, value);
        }
        if let Err(detail) = check(value) {
            fault(field, detail.to_owned());
        }
    }
    map
}

/// What to simulate.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// The nominal gait; its w₀ is the target until a target change.
    pub nominal: SteadyGait,
    /// The mid-stance speed of step 0 (before any disturbance at step 0).
    pub initial_speed: f64,
    /// How each step is chosen: a one-step controller, or receding-horizon plans.
    pub strategy: Stepper,
    /// The controller's objective, for [`Strategy::Optimal`] and for recovery plans.
    pub objective: Objective,
    /// Limits on every step.
    pub limits: Limits,
    /// How many steps, and the pushes and target changes on the way.
    pub schedule: Schedule,
    /// What to do when the controller has no answer (not used by [`Stepper::Plan`], which
    /// plans every step).
    pub recovery: Recovery,
}

/// One simulated step.
#[derive(Debug, Clone, PartialEq)]
pub struct SimStep {
    /// Its index, from 0.
    pub index: usize,
    /// The disturbance applied at its mid-stance (0 when none).
    pub delta_speed: f64,
    /// The controller's answer (its step starts from the disturbed speed).
    pub control: Control,
    /// Whether the step came from a recovery plan rather than the one-step controller.
    pub planned: bool,
}

/// Where and why the walk ended early.
#[derive(Debug, Clone, PartialEq)]
pub struct Fall {
    /// The step at whose mid-stance no feasible step was found.
    pub step: usize,
    /// The disturbance applied at that mid-stance (0 when none).
    pub delta_speed: f64,
    /// The mid-stance speed the controller faced there, the disturbance included.
    pub measured_speed: f64,
    /// The height of the step it could not take (0 on level ground).
    pub step_height: f64,
    /// Why.
    pub error: GaitError,
}

/// The outcome of a simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct Walk {
    /// The steps taken.
    pub steps: Vec<SimStep>,
    /// `None` when every step was taken.
    pub fell: Option<Fall>,
}

impl Walk {
    /// The sums over the walk; its disturbances' work is Σ ½((wᵢ + Δw)² − wᵢ²), the push at
    /// the mid-stance where it fell included, so that ½(w_end² − w_start²) = push-off work −
    /// collision loss + disturbance work, with w_end the last step's next speed, or the speed
    /// it fell from.
    #[must_use]
    pub fn totals(&self) -> Totals {
        let mut totals = Totals::of(self.steps.iter().map(|s| &s.control));
        let work = |after: f64, delta: f64| {
            let before = after - delta;
            0.5 * (after - before) * (after + before)
        };
        let steps = self
            .steps
            .iter()
            .map(|s| work(s.control.step.measured_speed, s.delta_speed));
        let fall = self
            .fell
            .iter()
            .map(|f| work(f.measured_speed, f.delta_speed));
        // `+ 0.0`: an empty sum of f64 is −0.0; no push is 0.
        totals.disturbance_work = steps.chain(fall).sum::<f64>() + 0.0;
        totals
    }
}

/// Sums over a sequence of steps: time, distance, energy.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Totals {
    /// How many steps.
    pub step_count: usize,
    /// Σ T.
    pub time: f64,
    /// Σ D.
    pub distance: f64,
    /// Σ Wₚ.
    pub push_off_work: f64,
    /// Σ C.
    pub collision_loss: f64,
    /// Σ h, the potential energy gained over terrain (0 on level ground).
    pub height_gain: f64,
    /// Energy added by disturbances (simulations).
    pub disturbance_work: f64,
}

impl Totals {
    /// The sums over `steps` (no disturbances).
    pub fn of<'a>(steps: impl Iterator<Item = &'a Control>) -> Self {
        steps.fold(Totals::default(), |t, c| Totals {
            step_count: t.step_count + 1,
            time: t.time + c.step.step_time,
            distance: t.distance + c.step.step_length,
            push_off_work: t.push_off_work + c.step.energy.push_off_work,
            collision_loss: t.collision_loss + c.step.energy.collision_loss,
            height_gain: t.height_gain + c.step.energy.height_gain,
            disturbance_work: 0.0,
        })
    }

    /// Σ Wₚ / Σ D (0 for no distance).
    #[must_use]
    pub fn cost_of_transport(&self) -> f64 {
        if self.distance > 0.0 {
            self.push_off_work / self.distance
        } else {
            0.0
        }
    }
}

/// Walks `sim.step_count` steps.
///
/// # Errors
/// [`GaitError::InvalidInput`] for an initial speed outside (0, 1e6] (the [`Schedule`] is
/// valid by construction), or a planner that [`Receding::check`] refuses. Falling is not an
/// error: see [`Walk::fell`].
///
/// # Examples
/// ```
/// use compass_gait::gait::{GaitSpec, Limits, Objective, Quantity, Strategy};
/// use compass_gait::gait::simulate::{Recovery, Schedule, Simulation, simulate};
/// let nominal = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41)).unwrap().solve().unwrap();
/// let w0 = nominal.midstance_speed;
/// let sim = Simulation {
///     nominal, initial_speed: w0, strategy: Strategy::Switching.into(),
///     objective: Objective::default(), limits: Limits::NONE,
///     schedule: Schedule::new(5, &[(2, 0.1)], &[], &[]).unwrap(), recovery: Recovery::None,
/// };
/// let walk = simulate(&sim).unwrap();
/// assert!(walk.fell.is_none());
/// // Dead-beat: the push at step 2 is gone after step 2.
/// assert!((walk.steps[2].control.step.next_speed - w0).abs() < 1e-12);
/// ```
pub fn simulate(sim: &Simulation) -> Result<Walk, GaitError> {
    simulate_until(sim, &Cancel::never())
}

/// [`simulate`], stopped with [`GaitError::Cancelled`] once `cancel` is cancelled (checked
/// before each step, and in each recovery plan before each of its steps).
///
/// # Errors
/// As [`simulate`], and [`GaitError::Cancelled`].
pub fn simulate_until(sim: &Simulation, cancel: &Cancel) -> Result<Walk, GaitError> {
    let mut w = positive("initial_speed", sim.initial_speed)?;
    if let Stepper::Plan(r) = &sim.strategy {
        r.check(sim)?;
    }
    let mut target = sim.nominal.midstance_speed;
    let step_count = sim.schedule.step_count();
    let mut steps: Vec<SimStep> = Vec::with_capacity(step_count);
    // Σ T and Σ D so far, for a receding-horizon walker's time and distance left.
    let mut spent = (0.0, 0.0);
    for k in 0..step_count {
        cancel.check()?;
        let delta = sim.schedule.push_at(k);
        if let Some(t) = sim.schedule.target_change_at(k) {
            target = t;
        }
        let disturbed = w + delta;
        match step_at(sim, k, (delta, disturbed, target), spent, cancel) {
            Ok((control, planned)) => {
                w = control.step.next_speed;
                spent.0 += control.step.step_time;
                spent.1 += control.step.step_length;
                steps.push(SimStep {
                    index: k,
                    delta_speed: delta,
                    control,
                    planned,
                });
            }
            Err(GaitError::Cancelled) => return Err(GaitError::Cancelled),
            Err(error) => {
                return Ok(Walk {
                    steps,
                    fell: Some(Fall {
                        step: k,
                        delta_speed: delta,
                        measured_speed: disturbed,
                        step_height: sim.schedule.height_at(k),
                        error,
                    }),
                });
            }
        }
    }
    Ok(Walk { steps, fell: None })
}

/// Step `k` from the mid-stance speed `disturbed` (after the push `delta`) toward `target`,
/// `spent` = (Σ T, Σ D) so far: the controller's step (and whether a plan gave it), or why
/// there is none.
fn step_at(
    sim: &Simulation,
    k: usize,
    (delta, disturbed, target): (f64, f64, f64),
    spent: (f64, f64),
    cancel: &Cancel,
) -> Result<(Control, bool), GaitError> {
    if disturbed > super::tol::INPUT_CEILING {
        return Err(GaitError::physical(
            Reason::TakeoffBeforeHeelStrike,
            format!(
                "the disturbance Δw = {delta} at step {k} throws the walker off the ground (mid-stance speed {disturbed:e} ≥ 1)"
            ),
            None,
        ));
    }
    if !(disturbed > 0.0) {
        return Err(GaitError::physical(
            if disturbed == 0.0 {
                Reason::AtRest
            } else {
                Reason::FallsBack
            },
            format!(
                "the disturbance Δw = {delta} at step {k} leaves a mid-stance speed of {disturbed}"
            ),
            None,
        ));
    }
    let strategy = match sim.strategy {
        Stepper::Control(strategy) => strategy,
        Stepper::Plan(r) => {
            let plan = plan_horizon(&r.spec(sim, k, (disturbed, target), spent)?)?;
            let first = plan.steps.into_iter().next().ok_or_else(|| {
                GaitError::physical(Reason::NoSolution, "an empty plan".to_owned(), None)
            })?;
            return Ok((
                Control {
                    target_speed: first.next_speed,
                    step: first,
                    strategy_used: Strategy::Optimal,
                    other_roots: Vec::new(),
                },
                true,
            ));
        }
    };
    let one_step = control_on(
        &sim.nominal,
        disturbed,
        target,
        &sim.schedule.ground_at(k),
        strategy,
        sim.objective,
        &sim.limits,
    );
    match (one_step, sim.recovery) {
        (Ok(c), _) => Ok((c, false)),
        (Err(e), Recovery::None) => Err(e),
        (Err(e), Recovery::Plan { max_steps }) => {
            let p = plan_on_until(
                &sim.nominal,
                disturbed,
                target,
                max_steps,
                sim.objective,
                &sim.limits,
                sim.schedule.terrain_from(k),
                cancel,
            )?;
            match p.steps.into_iter().next() {
                Some(first) => Ok((first, true)),
                None => Err(p.shortfall.unwrap_or(e)),
            }
        }
    }
}

/// How many hip-path samples [`trajectory_until`] computes between two looks at its token
/// (each a root search of about a microsecond).
pub const TRAJECTORY_CHECK_EVERY: usize = 256;

/// The largest number of hip-path samples [`trajectory`] produces.
pub const MAX_TRAJECTORY_SAMPLES: usize = 1_000_000;

/// The hip's path: time, position, and the index of the step each sample belongs to.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trajectory {
    /// Time since the first mid-stance.
    pub t: Vec<f64>,
    /// Horizontal hip position (the first stance foot at x = 0).
    pub x: Vec<f64>,
    /// Hip height (leg length 1: always the stance foot's height + √(1 − (x − foot)²)).
    pub y: Vec<f64>,
    /// The step of each sample.
    pub step: Vec<usize>,
    /// x of the stance foot of each step, and of the foot after the last heel-strike.
    pub feet: Vec<f64>,
    /// The height of each foot of `feet` (the first at 0; each next one a step's rise higher).
    pub foot_heights: Vec<f64>,
}

/// The hip's path through the steps, sampled every `dt` (plus the end of the walk).
///
/// # Formula
/// Between mid-stance and heel-strike of a step from wᵢ with half-angle θ, the stance angle
/// φ(t) inverts t = T½(wᵢ, φ) (Eqn 4); after heel-strike it rises from −θ, with
/// t − t_hs = T½(wᵢ₊₁, θ) − T½(wᵢ₊₁, |φ|) (Eqn 8 run backwards from the next mid-stance).
/// The hip is at (foot + sin φ, foot height + cos φ), a unit circle about the stance foot; the
/// next foot lands 2 sin θ ahead. On terrain the stance angles are θ − δ before heel-strike and
/// θ + δ after (tan δ = rise / D), and the next foot lands D ahead and the rise higher.
///
/// # Errors
/// [`GaitError::InvalidInput`] when `dt` is not positive or the walk needs more than
/// `max_samples` samples.
///
/// # Examples
/// ```
/// use compass_gait::gait::{GaitSpec, Limits, Objective, Quantity, Strategy};
/// use compass_gait::gait::simulate::{Recovery, Schedule, Simulation, simulate, trajectory};
/// let nominal = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41)).unwrap().solve().unwrap();
/// let sim = Simulation {
///     initial_speed: nominal.midstance_speed, nominal, strategy: Strategy::Switching.into(),
///     objective: Objective::default(), limits: Limits::NONE,
///     schedule: Schedule::steps(2), recovery: Recovery::None,
/// };
/// let walk = simulate(&sim).unwrap();
/// let path = trajectory(&walk.steps, 0.05, 10_000).unwrap();
/// // The hip stays on a unit circle about the stance foot, and ends over the last foot.
/// for (&x, &y) in path.x.iter().zip(&path.y) {
///     let foot = path.feet.iter().map(|f| (x - f).powi(2) + y * y).fold(f64::INFINITY, f64::min);
///     assert!((foot - 1.0).abs() < 1e-12);
/// }
/// assert!((path.x.last().unwrap() - 2.0 * 0.73).abs() < 1e-12);
/// ```
pub fn trajectory(steps: &[SimStep], dt: f64, max_samples: usize) -> Result<Trajectory, GaitError> {
    trajectory_until(steps, dt, max_samples, &Cancel::never())
}

/// [`trajectory`], stopped with [`GaitError::Cancelled`] once `cancel` is cancelled (checked
/// before each step, and every [`TRAJECTORY_CHECK_EVERY`] samples).
///
/// # Errors
/// As [`trajectory`], and [`GaitError::Cancelled`].
pub fn trajectory_until(
    steps: &[SimStep],
    dt: f64,
    max_samples: usize,
    cancel: &Cancel,
) -> Result<Trajectory, GaitError> {
    let dt = positive("dt", dt)?;
    let total: f64 = steps.iter().map(|s| s.control.step.step_time).sum();
    let count = (total / dt).floor() + 2.0;
    if !(count <= max_samples.min(MAX_TRAJECTORY_SAMPLES) as f64) {
        return Err(GaitError::InvalidInput {
            quantity: "dt",
            detail: "is too small for this walk: the path would need more samples than allowed",
        });
    }
    let mut out = Trajectory::default();
    let (mut t0, mut foot, mut foot_y) = (0.0, 0.0, 0.0);
    let mut next_sample = 0.0_f64;
    for (k, s) in steps.iter().enumerate() {
        cancel.check()?;
        let st = &s.control.step;
        let angle = Angle::new(st.half_angle);
        let (wi, wn, theta) = (st.measured_speed, st.next_speed, st.half_angle);
        // The stance angles θ ∓ δ and the foot's advance (on level ground δ = 0: θ and 2 sin θ).
        let (before, after, advance) = if st.rise == 0.0 {
            (theta, theta, 2.0 * angle.sin())
        } else {
            let delta = st.rise.atan2(st.step_length);
            (theta - delta, theta + delta, st.step_length)
        };
        let t_hs = t0 + st.first_half_time;
        let t_end = t0 + st.step_time;
        out.feet.push(foot);
        out.foot_heights.push(foot_y);
        while next_sample < t_end {
            if out.t.len() % TRAJECTORY_CHECK_EVERY == 0 {
                cancel.check()?;
            }
            let phi = if next_sample <= t_hs {
                stance_angle(wi, before, next_sample - t0)
            } else {
                -stance_angle(wn, after, t_end - next_sample)
            };
            let (f, f_y) = if next_sample <= t_hs {
                (foot, foot_y)
            } else {
                (foot + advance, foot_y + st.rise)
            };
            out.t.push(next_sample);
            out.x.push(f + phi.sin());
            out.y.push(f_y + phi.cos());
            out.step.push(k);
            next_sample = out.t.len() as f64 * dt;
        }
        foot += advance;
        foot_y += st.rise;
        t0 = t_end;
    }
    // The walk's last mid-stance, exactly.
    if !steps.is_empty() {
        out.t.push(t0);
        out.x.push(foot);
        out.y.push(foot_y + 1.0);
        out.step.push(steps.len() - 1);
    }
    out.feet.push(foot);
    out.foot_heights.push(foot_y);
    Ok(out)
}

/// The angle φ ∈ [0, θ] reached `t` after mid-stance at speed w: the root of T½(w, φ) = t,
/// found in ln φ (T½ grows like ln φ once φ ≫ w, so a walker nearly at rest needs it), on the
/// bracket [t·w, θ] (T½(w, φ) ≤ φ/w puts the root above t·w).
fn stance_angle(w: f64, theta: f64, t: f64) -> f64 {
    if t <= 0.0 {
        return 0.0;
    }
    // max then min, not clamp: no panic for a θ below the smallest positive double.
    let lo = (t * w).max(f64::MIN_POSITIVE).min(theta);
    let f = |u: f64| super::half_step_time(w, u.exp()).map_or(f64::INFINITY, |h| h - t);
    let (f_lo, f_hi) = (f(lo.ln()), f(theta.ln()));
    if f_hi <= 0.0 {
        return theta;
    }
    if f_lo >= 0.0 {
        return lo;
    }
    brent_with(f, lo.ln(), f_lo, theta.ln(), f_hi).map_or(theta, f64::exp)
}
