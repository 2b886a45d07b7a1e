//! Multi-step (n-step dead-beat) recovery: the fewest feasible steps that bring the walker to
//! a target speed within the limits, when one step cannot (MODEL.md, "Beyond one step").
//!
//! # Method
//! From a speed w, the speeds one step can reach form an interval around w (a short step with
//! a big push-off speeds up; a long passive step slows down, bounded by Eqn 3). Its end toward
//! the target moves toward the target as w does, so going as far as possible each step is the
//! fewest-step policy: the *greedy* plan. Its length n is the least possible. The plan is then
//! *balanced*: n steps with evenly spaced intermediate speeds, when each of those steps is
//! feasible, so that no step has to sit on a feasibility boundary as the greedy steps do.
//!
//! # Over terrain
//! [`plan_on`] takes the ground of each coming step (`terrain[k]` for step k; past the list,
//! level). Each greedy step goes as near the target as its own ground allows, even when that
//! ground forces it away (a step up that cannot be taken at speed); the plan ends when a step
//! lands on the target (the terrain after it is the next plan's: a simulation re-plans every
//! step); the balanced plan spaces the speeds evenly with each step on its ground. Over level
//! ground it is [`plan`].

use super::cancel::Cancel;
use super::control::{Control, Objective, optimal_control, optimal_control_on};
use super::family::Family;
use super::terrain::Ground;
use super::{GaitError, Limits, Reason, SteadyGait, positive, tol};

/// The largest `max_steps` a plan may ask for.
pub const MAX_PLAN_STEPS: usize = 1000;

/// The `max_steps` of a plan that does not say (and of a simulation's recovery plans).
pub const DEFAULT_MAX_STEPS: usize = 10;

/// Bisection steps when searching the farthest reachable speed (each halves the interval;
/// 64 take any interval in (0, 1) below 1e-19).
const EXTREME_BISECTIONS: usize = 64;

/// A plan: its steps and whether they reach the target.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The steps, in order; each a full controller answer.
    pub steps: Vec<Control>,
    /// Whether the last step lands on the target.
    pub reached: bool,
    /// Why not, when not reached.
    pub shortfall: Option<GaitError>,
}

impl Plan {
    /// The speed after the last step (the start speed when there are none).
    #[must_use]
    pub fn final_speed(&self, start: f64) -> f64 {
        self.steps.last().map_or(start, |c| c.step.next_speed)
    }
}

/// Whether one step takes `wi` to `wt` within `limits`.
fn reachable(wi: f64, wt: f64, limits: &Limits) -> bool {
    !Family::new(wi, wt).feasible_intervals(limits).is_empty()
}

/// The speed nearest `target` that one step from `w` reaches, searched between `w` and the
/// target by bisection on reachability; `None` when not even `w` itself (a steady step) is.
fn farthest_toward(w: f64, target: f64, limits: &Limits) -> Option<f64> {
    if reachable(w, target, limits) {
        return Some(target);
    }
    if !reachable(w, w, limits) {
        return None;
    }
    let (mut near, mut far) = (w, target);
    for _ in 0..EXTREME_BISECTIONS {
        let mid = 0.5 * (near + far);
        if mid == near || mid == far {
            break;
        }
        if reachable(w, mid, limits) {
            near = mid;
        } else {
            far = mid;
        }
    }
    Some(near)
}

/// The fewest steps, at most `max_steps`, that take the walker from `start` to `target`,
/// each feasible within `limits`, each chosen by the optimal controller with `objective`
/// around `nominal`.
///
/// # Errors
/// [`GaitError::InvalidInput`] for a start outside (0, 1e6], a target outside [1e-6, 1e6] or
/// `max_steps` outside
/// 1..=[`MAX_PLAN_STEPS`]. A plan that falls short is not an error: `reached` is false and
/// `shortfall` says why.
///
/// # Examples
/// ```
/// use compass_gait::gait::{GaitSpec, Limits, Objective, Quantity, plan::plan};
/// let nominal = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41)).unwrap().solve().unwrap();
/// let w0 = nominal.midstance_speed;
/// // One step suffices from close by ...
/// let p = plan(&nominal, 0.5, w0, 10, Objective::NearestNominal, &Limits::NONE).unwrap();
/// assert!(p.reached && p.steps.len() == 1);
/// // ... but slowing from 0.9 takes more than one.
/// let p = plan(&nominal, 0.9, w0, 10, Objective::NearestNominal, &Limits::NONE).unwrap();
/// assert!(p.reached && p.steps.len() > 1);
/// assert!((p.final_speed(0.9) - w0).abs() < 1e-12);
/// ```
pub fn plan(
    nominal: &SteadyGait,
    start: f64,
    target: f64,
    max_steps: usize,
    objective: Objective,
    limits: &Limits,
) -> Result<Plan, GaitError> {
    plan_until(
        nominal,
        start,
        target,
        max_steps,
        objective,
        limits,
        &Cancel::never(),
    )
}

/// [`plan`], stopped with [`GaitError::Cancelled`] once `cancel` is cancelled (checked before
/// each step planned).
///
/// # Errors
/// As [`plan`], and [`GaitError::Cancelled`].
pub fn plan_until(
    nominal: &SteadyGait,
    start: f64,
    target: f64,
    max_steps: usize,
    objective: Objective,
    limits: &Limits,
    cancel: &Cancel,
) -> Result<Plan, GaitError> {
    let start = positive("measured_speed", start)?;
    let target = super::target("target_speed", target)?;
    if !(1..=MAX_PLAN_STEPS).contains(&max_steps) {
        return Err(GaitError::InvalidInput {
            quantity: "max_steps",
            detail: "must be an integer in [1, 1000]",
        });
    }
    let reference = Some((nominal.half_angle, nominal.push_off));
    let step_to = |from: f64, to: f64| optimal_control(from, to, objective, reference, limits);

    // The greedy plan: as far toward the target as one step goes, until it is reached.
    let mut greedy: Vec<Control> = Vec::new();
    let mut w = start;
    let mut shortfall = None;
    while greedy.len() < max_steps {
        cancel.check()?;
        // No step toward the target, or none that gets anywhere: stuck here.
        let Some(next) = farthest_toward(w, target, limits)
            .filter(|&next| next == target || (next - w).abs() > tol::FORCE_FLOOR * w.max(1e-300))
        else {
            shortfall = Some(step_to(w, target).err().unwrap_or_else(|| stuck(w, target)));
            break;
        };
        match step_to(w, next) {
            Ok(c) => {
                w = c.step.next_speed;
                let done = next == target;
                greedy.push(c);
                if done {
                    break;
                }
            }
            Err(e) => {
                shortfall = Some(e);
                break;
            }
        }
    }
    let reached = greedy.last().is_some_and(|c| c.target_speed == target);
    if !reached {
        let shortfall = shortfall.unwrap_or_else(|| {
            GaitError::no_solution(format!(
                "{max_steps} steps bring the walker from {start} only to {w}: reaching {target} takes more (raise max_steps)"
            ))
        });
        return Ok(Plan {
            steps: greedy,
            reached: false,
            shortfall: Some(shortfall),
        });
    }
    let balanced = balanced(start, target, greedy.len(), &step_to, cancel);
    cancel.check()?;
    Ok(Plan {
        steps: balanced.unwrap_or(greedy),
        reached: true,
        shortfall: None,
    })
}

/// The `n`-step plan through evenly spaced speeds, when each of its steps is feasible.
fn balanced(
    start: f64,
    target: f64,
    n: usize,
    step_to: &impl Fn(f64, f64) -> Result<Control, GaitError>,
    cancel: &Cancel,
) -> Option<Vec<Control>> {
    if n < 2 {
        return None;
    }
    let mut steps = Vec::with_capacity(n);
    let mut w = start;
    for k in 1..=n {
        if cancel.is_cancelled() {
            return None;
        }
        let aim = if k == n {
            target
        } else {
            start + (target - start) * (k as f64) / (n as f64)
        };
        let c = step_to(w, aim).ok()?;
        w = c.step.next_speed;
        steps.push(c);
    }
    Some(steps)
}

fn stuck(w: f64, target: f64) -> GaitError {
    GaitError::physical(
        Reason::NoSolution,
        format!("from {w} no step within the limits moves the walker toward {target}"),
        None,
    )
}

/// Whether one step on `ground` takes `wi` to `wt` within `limits`.
fn reachable_on(wi: f64, wt: f64, ground: &Ground, limits: &Limits) -> bool {
    if ground.is_level() {
        return reachable(wi, wt, limits);
    }
    !Family::on(wi, wt, ground)
        .feasible_intervals(limits)
        .is_empty()
}

/// Speeds tried as a first reachable speed when a step's ground does not let the walker keep
/// its own (evenly spaced in (0, 1)).
const ANCHOR_SPEEDS: usize = 32;

/// The speed nearest `target` that one step on `ground` from `w` reaches: bisection between
/// a reachable speed (`w` itself, else the reachable one of [`ANCHOR_SPEEDS`] nearest the
/// target) and the target; `None` when no speed is reachable.
fn farthest_toward_on(w: f64, target: f64, ground: &Ground, limits: &Limits) -> Option<f64> {
    if reachable_on(w, target, ground, limits) {
        return Some(target);
    }
    let anchor = if reachable_on(w, w, ground, limits) {
        Some(w)
    } else {
        (1..ANCHOR_SPEEDS)
            .map(|k| k as f64 / ANCHOR_SPEEDS as f64)
            .filter(|&u| reachable_on(w, u, ground, limits))
            .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
    }?;
    let (mut near, mut far) = (anchor, target);
    for _ in 0..EXTREME_BISECTIONS {
        let mid = 0.5 * (near + far);
        if mid == near || mid == far {
            break;
        }
        if reachable_on(w, mid, ground, limits) {
            near = mid;
        } else {
            far = mid;
        }
    }
    Some(near)
}

/// [`plan`] over terrain: step k of the plan lands on `terrain[k]` (level past the list).
/// Over level ground (every entry level, or none) it is [`plan`] itself.
///
/// # Formula
/// Greedy: step k goes from wₖ to the speed nearest the target that one step on `terrain[k]`
/// reaches (bisection on reachability between a reachable speed and the target), until a step
/// lands on the target; then the same number of steps through evenly spaced speeds when each
/// of those is feasible on its ground (see the module's "Over terrain").
///
/// # Errors
/// As [`plan`].
///
/// # Examples
/// ```
/// use compass_gait::gait::{GaitSpec, Ground, Limits, Objective, Quantity, plan::plan_on};
/// let nominal = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41)).unwrap().solve().unwrap();
/// let w0 = nominal.midstance_speed;
/// // Three stairs of 15 cm, then level ground: every step lands on its stair.
/// let stairs = [Ground::step(0.15).unwrap(); 3];
/// let p = plan_on(&nominal, w0, w0, 10, Objective::NearestNominal, &Limits::NONE, &stairs).unwrap();
/// assert!(p.reached);
/// for (k, c) in p.steps.iter().enumerate() {
///     assert_eq!(c.step.rise, if k < 3 { 0.15 } else { 0.0 });
/// }
/// ```
pub fn plan_on(
    nominal: &SteadyGait,
    start: f64,
    target: f64,
    max_steps: usize,
    objective: Objective,
    limits: &Limits,
    terrain: &[Ground],
) -> Result<Plan, GaitError> {
    let never = Cancel::never();
    plan_on_until(
        nominal, start, target, max_steps, objective, limits, terrain, &never,
    )
}

/// [`plan_on`], stopped with [`GaitError::Cancelled`] once `cancel` is cancelled (checked
/// before each step planned).
///
/// # Errors
/// As [`plan_on`], and [`GaitError::Cancelled`].
#[allow(clippy::too_many_arguments)]
pub fn plan_on_until(
    nominal: &SteadyGait,
    start: f64,
    target: f64,
    max_steps: usize,
    objective: Objective,
    limits: &Limits,
    terrain: &[Ground],
    cancel: &Cancel,
) -> Result<Plan, GaitError> {
    if terrain.iter().all(Ground::is_level) {
        return plan_until(nominal, start, target, max_steps, objective, limits, cancel);
    }
    let start = positive("measured_speed", start)?;
    let target = super::target("target_speed", target)?;
    if !(1..=MAX_PLAN_STEPS).contains(&max_steps) {
        return Err(GaitError::InvalidInput {
            quantity: "max_steps",
            detail: "must be an integer in [1, 1000]",
        });
    }
    let ground = |k: usize| terrain.get(k).copied().unwrap_or(Ground::LEVEL);
    let reference = Some((nominal.half_angle, nominal.push_off));
    let step_to = |k: usize, from: f64, to: f64| {
        optimal_control_on(from, to, &ground(k), objective, reference, limits)
    };
    let mut greedy: Vec<Control> = Vec::new();
    let mut w = start;
    let mut shortfall = None;
    while greedy.len() < max_steps {
        cancel.check()?;
        let k = greedy.len();
        let Some(next) = farthest_toward_on(w, target, &ground(k), limits) else {
            shortfall = Some(
                step_to(k, w, target)
                    .err()
                    .unwrap_or_else(|| stuck(w, target)),
            );
            break;
        };
        match step_to(k, w, next) {
            Ok(c) => {
                w = c.step.next_speed;
                greedy.push(c);
                if next == target {
                    break;
                }
            }
            Err(e) => {
                shortfall = Some(e);
                break;
            }
        }
    }
    let reached = greedy.last().is_some_and(|c| c.target_speed == target);
    if !reached {
        let shortfall = shortfall.unwrap_or_else(|| {
            GaitError::no_solution(format!(
                "{max_steps} steps over this terrain bring the walker from {start} only to {w}: reaching {target} takes more (raise max_steps)"
            ))
        });
        return Ok(Plan {
            steps: greedy,
            reached: false,
            shortfall: Some(shortfall),
        });
    }
    let n = greedy.len();
    let balanced = (n >= 2)
        .then(|| {
            let mut steps = Vec::with_capacity(n);
            let mut w = start;
            for k in 1..=n {
                if cancel.is_cancelled() {
                    return None;
                }
                let aim = if k == n {
                    target
                } else {
                    start + (target - start) * (k as f64) / (n as f64)
                };
                let c = step_to(k - 1, w, aim).ok()?;
                w = c.step.next_speed;
                steps.push(c);
            }
            Some(steps)
        })
        .flatten();
    cancel.check()?;
    Ok(Plan {
        steps: balanced.unwrap_or(greedy),
        reached: true,
        shortfall: None,
    })
}
