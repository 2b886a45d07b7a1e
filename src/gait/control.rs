//! One-step (dead-beat) control toward a target mid-stance speed (§5.3, and "both inputs
//! free" of MODEL.md). Every answer is a [`Step`] computed by the step map from the chosen
//! controls, so its `next_speed` is what the walker would really do.
//!
//! [`control_on`] is the same controllers for a step onto a step height or along a slope
//! (MODEL.md, "Terrain"), with the same semantics: push-off control keeps θ₀, step-length
//! control keeps P₀, switching chooses by wᵢ < w*, the optimal one searches the terrain family.

use super::family::{Family, HalfAngleInterval, push_off_tilted, push_off_with, snap};
use super::numeric::brent_with;
use super::step::{Angle, take_step_at, take_step_with_tilt, too_steep};
use super::terrain::{Ground, Surface, Tilt};
use super::{
    GaitError, Limits, MAX_FEASIBLE_HALF_ANGLE, Reason, SteadyGait, Step, half_angle, positive,
    target, tol,
};

/// Which controller chooses the step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Strategy {
    /// θ = θ₀; P from the closed form (§5.3.1).
    PushOff,
    /// P = P₀; θ the root of the step map nearest θ₀ (§5.3.2).
    StepLength,
    /// Push-off control below the target, step-length control at or above it (§5.3.3): the
    /// paper's controller, and the default.
    #[default]
    Switching,
    /// Both inputs free, chosen by an [`Objective`] within the limits.
    Optimal,
}

impl Strategy {
    /// Every strategy, the default first.
    pub const ALL: [Strategy; 4] = [
        Strategy::Switching,
        Strategy::PushOff,
        Strategy::StepLength,
        Strategy::Optimal,
    ];

    /// The API name.
    #[must_use]
    pub const fn code(self) -> &'static str {
        match self {
            Strategy::PushOff => "push_off",
            Strategy::StepLength => "step_length",
            Strategy::Switching => "switching",
            Strategy::Optimal => "optimal",
        }
    }
}

/// What the optimal controller minimises over the steps that reach the target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Objective {
    /// The push-off work Wₚ = P²/2. In this model short steps lose little at heel-strike, so
    /// the least work often comes from a short step: bound it with `min_half_angle`. When the
    /// target equals the start speed no least exists (Wₚ → 0 as θ → 0) and the step nearest
    /// the nominal is taken instead.
    LeastWork,
    /// The least change from the nominal step, `((θ − θ₀)/θ₀)² + ((P − P₀)/P₀)²`.
    #[default]
    NearestNominal,
}

impl Objective {
    /// Every objective, the default first.
    pub const ALL: [Objective; 2] = [Objective::NearestNominal, Objective::LeastWork];

    /// The API name.
    #[must_use]
    pub const fn code(self) -> &'static str {
        match self {
            Objective::LeastWork => "least_work",
            Objective::NearestNominal => "nearest_nominal",
        }
    }
}

/// Another root of step-length control, besides the one chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OtherRoot {
    /// Its half-angle.
    pub half_angle: f64,
    /// Whether that step is feasible within the limits.
    pub feasible: bool,
    /// Why not, when it is not.
    pub reason: Option<Reason>,
}

/// A controller's answer: the step to take.
#[derive(Debug, Clone, PartialEq)]
pub struct Control {
    /// The step, evaluated by the step map.
    pub step: Step,
    /// The speed the step was chosen to reach.
    pub target_speed: f64,
    /// The controller that chose it (for switching: push-off or step-length).
    pub strategy_used: Strategy,
    /// Step-length control: the other roots of P(θ) = P₀.
    pub other_roots: Vec<OtherRoot>,
}

/// The step that takes the walker from `measured_speed` to `target_speed` in one step, as
/// chosen by `strategy` around the `nominal` gait, within `limits`.
///
/// # Errors
/// [`GaitError::InvalidInput`] for a measured speed outside (0, 1e6] or a target outside
/// [1e-6, 1e6]; otherwise the reason the
/// controller has no feasible step (for push-off control typically
/// [`Reason::NegativePushOff`], for step-length control [`Reason::TakeoffBeforeHeelStrike`] at
/// high speed or [`Reason::NoSolution`] at low speed).
///
/// # Examples
/// ```
/// use compass_gait::gait::{control, GaitSpec, Limits, Objective, Quantity, Strategy};
/// let nominal = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41))
///     .unwrap()
///     .solve()
///     .unwrap();
/// let w0 = nominal.midstance_speed;
/// for strategy in [Strategy::PushOff, Strategy::StepLength, Strategy::Switching, Strategy::Optimal] {
///     let c = control(&nominal, 0.9 * w0, w0, strategy, Objective::default(), &Limits::NONE).unwrap();
///     // Dead-beat: one step lands on the target.
///     assert!((c.step.next_speed - w0).abs() < 1e-12);
/// }
/// ```
pub fn control(
    nominal: &SteadyGait,
    measured_speed: f64,
    target_speed: f64,
    strategy: Strategy,
    objective: Objective,
    limits: &Limits,
) -> Result<Control, GaitError> {
    let wi = positive("measured_speed", measured_speed)?;
    let wt = target("target_speed", target_speed)?;
    match strategy {
        Strategy::PushOff => push_off_control(nominal, wi, wt, limits),
        Strategy::StepLength => step_length_control(nominal, wi, wt, &Family::new(wi, wt), limits),
        Strategy::Switching if wi < wt => push_off_control(nominal, wi, wt, limits),
        Strategy::Switching => step_length_control(nominal, wi, wt, &Family::new(wi, wt), limits),
        Strategy::Optimal => {
            let reference = Some((nominal.half_angle, nominal.push_off));
            optimal_control(wi, wt, objective, reference, limits)
        }
    }
}

/// [`control`] for a step on `ground`: onto a step up or down (a curb ahead), or along a
/// slope (a slope's nominal gait controlled on its slope). On level ground it is [`control`]
/// (the same code and bits).
///
/// # Formula
/// Push-off control: θ = θ₀, `P = (√(w*² + 4 sin²((θ₀ + δ)/2)) − v⁻ cos 2θ₀) / sin 2θ₀` with
/// `v⁻ = √(wᵢ² + 4 sin²((θ₀ − δ)/2))`; step-length control: the roots of P(θ) = P₀ of the
/// terrain family ([`super::required_push_off_on`]); optimal: the objective over that family.
///
/// # Errors
/// As [`control`]; [`Reason::StepTooSteep`] when push-off control's θ₀ is too short for the
/// step (|h| ≥ 2 sin²θ₀), or when no step long enough for it keeps its margins.
///
/// # Examples
/// ```
/// use compass_gait::gait::{control, control_on, Ground, GaitSpec, Limits, Objective, Quantity, Strategy};
/// let nominal = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41))
///     .unwrap()
///     .solve()
///     .unwrap();
/// let w0 = nominal.midstance_speed;
/// let curb = Ground::step(0.05).unwrap();
/// for strategy in [Strategy::PushOff, Strategy::Optimal] {
///     let c = control_on(&nominal, w0, w0, &curb, strategy, Objective::default(), &Limits::NONE).unwrap();
///     // Dead-beat onto the curb: one step lands on the target, 5 cm up.
///     assert!((c.step.next_speed - w0).abs() < 1e-12);
///     assert_eq!(c.step.rise, 0.05);
/// }
/// // With P₀ fixed only a step down keeps the speed: a longer step spends what it gains.
/// let down = Ground::step(-0.05).unwrap();
/// let c = control_on(&nominal, w0, w0, &down, Strategy::StepLength, Objective::default(), &Limits::NONE).unwrap();
/// assert!((c.step.next_speed - w0).abs() < 1e-12 && c.step.half_angle > nominal.half_angle);
/// // Pushing off harder than on level ground.
/// let level = control(&nominal, w0, w0, Strategy::PushOff, Objective::default(), &Limits::NONE).unwrap();
/// let up = control_on(&nominal, w0, w0, &curb, Strategy::PushOff, Objective::default(), &Limits::NONE).unwrap();
/// assert!(up.step.push_off > level.step.push_off);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn control_on(
    nominal: &SteadyGait,
    measured_speed: f64,
    target_speed: f64,
    ground: &Ground,
    strategy: Strategy,
    objective: Objective,
    limits: &Limits,
) -> Result<Control, GaitError> {
    if ground.is_level() {
        return control(
            nominal,
            measured_speed,
            target_speed,
            strategy,
            objective,
            limits,
        );
    }
    let wi = positive("measured_speed", measured_speed)?;
    let wt = target("target_speed", target_speed)?;
    // Step-length control needs only the roots of P(θ) = P₀ (see `Family::levels`).
    let family = || Family::on_deferred(wi, wt, ground);
    match strategy {
        Strategy::PushOff => push_off_control_tilted(nominal, wi, wt, ground, limits),
        Strategy::StepLength => step_length_control(nominal, wi, wt, &family(), limits),
        Strategy::Switching if wi < wt => push_off_control_tilted(nominal, wi, wt, ground, limits),
        Strategy::Switching => step_length_control(nominal, wi, wt, &family(), limits),
        Strategy::Optimal => {
            let reference = Some((nominal.half_angle, nominal.push_off));
            optimal_control_on(wi, wt, ground, objective, reference, limits)
        }
    }
}

/// Push-off control on terrain: θ = θ₀ and the closed-form P of the terrain family.
fn push_off_control_tilted(
    nominal: &SteadyGait,
    wi: f64,
    wt: f64,
    ground: &Ground,
    limits: &Limits,
) -> Result<Control, GaitError> {
    let theta = half_angle("half_angle", nominal.half_angle)?;
    let angle = Angle::new(theta);
    let tilt = Tilt::new(ground, angle).ok_or_else(|| too_steep(theta, ground))?;
    let p = snap(
        push_off_tilted(wi, wt, angle, &tilt),
        limits.max_push_off().unwrap_or(f64::INFINITY),
    );
    let step = take_step_with_tilt(wi, theta, angle, &tilt, p, limits)?;
    Ok(Control {
        step,
        target_speed: wt,
        strategy_used: Strategy::PushOff,
        other_roots: Vec::new(),
    })
}

/// Push-off control: θ = θ₀ and, in closed form,
/// `P = (√(wᵢ₊₁² + 4 sin²(θ₀/2)) − v⁻ cos 2θ₀) / sin 2θ₀`.
fn push_off_control(
    nominal: &SteadyGait,
    wi: f64,
    wt: f64,
    limits: &Limits,
) -> Result<Control, GaitError> {
    let theta = half_angle("half_angle", nominal.half_angle)?;
    let angle = Angle::new(theta);
    let p = snap(
        push_off_with(wi, wt, angle),
        limits.max_push_off().unwrap_or(f64::INFINITY),
    );
    let step = take_step_at(wi, theta, angle, p, limits)?;
    Ok(Control {
        step,
        target_speed: wt,
        strategy_used: Strategy::PushOff,
        other_roots: Vec::new(),
    })
}

/// Step-length control: P = P₀ and θ a root of P(θ) = P₀ (at most two: P is monotone or
/// U-shaped); the feasible root nearest θ₀ is taken.
fn step_length_control(
    nominal: &SteadyGait,
    wi: f64,
    wt: f64,
    family: &Family<impl Surface>,
    limits: &Limits,
) -> Result<Control, GaitError> {
    let (theta0, p0) = (nominal.half_angle, nominal.push_off);
    let mut roots = family.levels(MAX_FEASIBLE_HALF_ANGLE, p0);
    if roots.is_empty() {
        let detail = if wt > wi {
            format!(
                "with the push-off fixed at P₀ = {p0}, no step length takes the walker from {wi} up to {wt}: every step leaves it slower"
            )
        } else {
            format!(
                "with the push-off fixed at P₀ = {p0}, no step length below arccos(2/3) takes the walker from {wi} down to {wt}"
            )
        };
        return Err(GaitError::no_solution(detail));
    }
    roots.sort_by(|a, b| (a - theta0).abs().total_cmp(&(b - theta0).abs()));
    let outcomes: Vec<(f64, Result<Step, GaitError>)> = roots
        .iter()
        .map(|&t| (t, family.take_step(t, p0, limits)))
        .collect();
    let Some(chosen) = outcomes.iter().position(|(_, r)| r.is_ok()) else {
        // None is feasible: report the one nearest θ₀.
        return Err(outcomes
            .into_iter()
            .next()
            .map(|(_, r)| r)
            .and_then(Result::err)
            .unwrap_or_else(|| {
                GaitError::no_solution("step-length control found no root".to_owned())
            }));
    };
    let other_roots = outcomes
        .iter()
        .enumerate()
        .filter(|&(i, _)| i != chosen)
        .map(|(_, (t, r))| OtherRoot {
            half_angle: *t,
            feasible: r.is_ok(),
            reason: r.as_ref().err().and_then(GaitError::reason),
        })
        .collect();
    let (_, Ok(step)) = &outcomes[chosen] else {
        return Err(GaitError::no_solution(
            "step-length control found no root".to_owned(),
        ));
    };
    Ok(Control {
        step: *step,
        target_speed: wt,
        strategy_used: Strategy::StepLength,
        other_roots,
    })
}

/// Both inputs free: the step that minimises `objective` over every (θ, P(θ)) that reaches
/// `wt` within `limits`. `reference` is the nominal (θ₀, P₀) for [`Objective::NearestNominal`]
/// and for tie-breaking; without it the middle of the widest interval serves.
pub(crate) fn optimal_control(
    wi: f64,
    wt: f64,
    objective: Objective,
    reference: Option<(f64, f64)>,
    limits: &Limits,
) -> Result<Control, GaitError> {
    let family = Family::new(wi, wt);
    let intervals = family.feasible_intervals(limits);
    choose(&family, &intervals, wi, wt, objective, reference, limits)
}

/// [`optimal_control`] on `ground` (level ground: [`optimal_control`] itself).
pub(crate) fn optimal_control_on(
    wi: f64,
    wt: f64,
    ground: &Ground,
    objective: Objective,
    reference: Option<(f64, f64)>,
    limits: &Limits,
) -> Result<Control, GaitError> {
    if ground.is_level() {
        return optimal_control(wi, wt, objective, reference, limits);
    }
    let family = Family::on(wi, wt, ground);
    let intervals = family.feasible_intervals(limits);
    choose(&family, &intervals, wi, wt, objective, reference, limits)
}

/// The optimal step over known feasible `intervals` of `family` (see [`optimal_control`]).
pub(crate) fn choose(
    family: &Family<impl Surface>,
    intervals: &[HalfAngleInterval],
    wi: f64,
    wt: f64,
    objective: Objective,
    reference: Option<(f64, f64)>,
    limits: &Limits,
) -> Result<Control, GaitError> {
    let Some(&first_interval) = intervals.first() else {
        return Err(unreachable(family, wi, wt, limits));
    };
    let top = limits.max_push_off().unwrap_or(f64::INFINITY);
    let (theta0, p0) = reference.unwrap_or_else(|| {
        let widest = intervals
            .iter()
            .max_by(|a, b| {
                (a.max_half_angle - a.min_half_angle)
                    .total_cmp(&(b.max_half_angle - b.min_half_angle))
            })
            .copied()
            .unwrap_or(first_interval);
        let mid = 0.5 * (widest.min_half_angle + widest.max_half_angle);
        (mid, snap(family.p(mid), top).max(f64::MIN_POSITIVE))
    });
    let nominal_cost = |t: f64| {
        let (dt, dp) = ((t - theta0) / theta0, (snap(family.p(t), top) - p0) / p0);
        dt * dt + dp * dp
    };
    let by_cost = |candidates: Vec<f64>| {
        let mut scored: Vec<(f64, f64)> = candidates
            .into_iter()
            .map(|t| (t, nominal_cost(t)))
            .collect();
        scored.sort_by(|a, b| a.1.total_cmp(&b.1));
        scored.into_iter().map(|(t, _)| t)
    };
    // The objective's own candidates first; the nearest-nominal ones after them, for ties with
    // no least and for the rare candidate that rounding pushes off the feasible set.
    let first = match objective {
        Objective::LeastWork => least_work_candidates(family, intervals, top),
        Objective::NearestNominal => Vec::new(),
    };
    let mut first_error = None;
    let mut try_all = |candidates: Vec<f64>| {
        for theta in by_cost(candidates) {
            match family.take_step(theta, snap(family.p(theta), top), limits) {
                Ok(step) => return Some(step),
                Err(e) => {
                    first_error.get_or_insert(e);
                }
            }
        }
        None
    };
    // The nearest-nominal candidates only when the objective's own all fail (no least exists,
    // or rounding pushed a boundary candidate off the feasible set).
    let step = match try_all(first) {
        Some(step) => Some(step),
        None => try_all(nearest_nominal_candidates(family, intervals, theta0, p0)),
    };
    match step {
        Some(step) => Ok(Control {
            step,
            target_speed: wt,
            strategy_used: Strategy::Optimal,
            other_roots: Vec::new(),
        }),
        None => Err(first_error.unwrap_or_else(|| unreachable(family, wi, wt, limits))),
    }
}

/// The half-angles of least push-off over the intervals (several when they tie); empty when
/// the least is approached only as θ → 0 and never reached.
fn least_work_candidates(
    family: &Family<impl Surface>,
    intervals: &[HalfAngleInterval],
    top: f64,
) -> Vec<f64> {
    let mut points = Vec::new();
    for i in intervals {
        points.extend(
            [i.min_half_angle, i.max_half_angle]
                .into_iter()
                .filter(|&t| t > 0.0),
        );
        if let Some(c) = family.critical(i.min_half_angle, i.max_half_angle) {
            points.push(c);
        }
    }
    let p_of = |t: f64| snap(family.p(t), top);
    let least = points
        .iter()
        .map(|&t| p_of(t))
        .fold(f64::INFINITY, f64::min);
    // When the least sits on the shortest step the model allows (only when wᵢ₊₁ = wᵢ, where
    // Wₚ → 0 as θ → 0), it is an artefact of that floor, not a choice: there is no least.
    let at_floor = intervals
        .iter()
        .any(|i| i.min_half_angle <= tol::MIN_HALF_ANGLE && p_of(i.min_half_angle) <= least);
    if at_floor || !least.is_finite() {
        return Vec::new();
    }
    points.retain(|&t| p_of(t) <= least + tol::PUSH_OFF_SNAP);
    points
}

/// Candidates for the least change from (θ₀, P₀): the interval ends, θ₀ and the roots of
/// P = P₀ (so it never does worse than push-off or step-length control), and the stationary
/// points of the objective found by scanning its derivative.
fn nearest_nominal_candidates(
    family: &Family<impl Surface>,
    intervals: &[HalfAngleInterval],
    theta0: f64,
    p0: f64,
) -> Vec<f64> {
    let dcost = |t: f64| {
        let (p, dp) = family.p_and_dp(t);
        2.0 * (t - theta0) / (theta0 * theta0) + 2.0 * (p - p0) * dp / (p0 * p0)
    };
    let mut points = Vec::new();
    for i in intervals {
        let (a, b) = (i.min_half_angle, i.max_half_angle);
        points.extend([a, b].into_iter().filter(|&t| t > 0.0));
        if (a..=b).contains(&theta0) {
            points.push(theta0);
        }
        for (pa, pb) in family.monotone_pieces(a, b) {
            if let Some(t) = family.level_in(pa, pb, p0) {
                points.push(t);
            }
        }
        let n = tol::OBJECTIVE_SCAN_POINTS;
        let start = if a > 0.0 { a } else { b * 1e-9 };
        let mut prev = (start, dcost(start));
        for k in 1..=n {
            let t = start + (b - start) * (k as f64) / (n as f64);
            let cur = (t, dcost(t));
            if prev.1 < 0.0
                && cur.1 > 0.0
                && let Ok(r) = brent_with(dcost, prev.0, prev.1, cur.0, cur.1)
            {
                points.push(r);
            }
            prev = cur;
        }
    }
    points.retain(|t| t.is_finite() && *t > 0.0);
    points
}

/// Why no step reaches `wt` from `wi` within `limits`, as the error to report: first what
/// the physics forbids, then which limit excludes what the physics allows.
pub(crate) fn unreachable(
    family: &Family<impl Surface>,
    wi: f64,
    wt: f64,
    limits: &Limits,
) -> GaitError {
    let ground = *family.ground();
    if !ground.is_level() && family.lo() >= MAX_FEASIBLE_HALF_ANGLE {
        return too_steep(family.lo(), &ground);
    }
    let binding = if ground.is_level() {
        if wi >= wt {
            Reason::TakeoffBeforeHeelStrike
        } else {
            Reason::TakeoffAfterHeelStrike
        }
    } else {
        match family.force_bounds(tol::FORCE_FLOOR) {
            (Some(b), Some(a)) if a < b => Reason::TakeoffAfterHeelStrike,
            (Some(_), None) => Reason::TakeoffAfterHeelStrike,
            _ => Reason::TakeoffBeforeHeelStrike,
        }
    };
    let Some(physical) = family.force_bound(tol::FORCE_FLOOR) else {
        if !ground.is_level() {
            return GaitError::physical(
                binding,
                format!(
                    "no step from mid-stance speed {wi} to {wt} long enough for the ground (θ > {:.6}) keeps the ground force positive {} heel-strike",
                    family.lo(),
                    if binding == Reason::TakeoffBeforeHeelStrike {
                        "before"
                    } else {
                        "after"
                    }
                ),
                None,
            );
        }
        let where_ = if wi >= wt { "before" } else { "after" };
        return GaitError::physical(
            binding,
            format!(
                "no step between mid-stance speeds {wi} and {wt} keeps the ground force positive {where_} heel-strike (3 cos θ − 2 > max(wᵢ, wᵢ₊₁)² has no root θ > 0)"
            ),
            None,
        );
    };
    let any_length = family.band_intervals(family.lo(), MAX_FEASIBLE_HALF_ANGLE, None);
    let Some(first) = any_length.first() else {
        return GaitError::physical(
            Reason::NegativePushOff,
            format!("every step from {wi} to {wt} needs a negative push-off"),
            None,
        );
    };
    if family
        .band_intervals(family.lo(), physical, None)
        .is_empty()
    {
        // Steps with P ≥ 0 exist, but only past the take-off bound: report the nearest one.
        let theta = first.min_half_angle.max(physical);
        let p = snap(family.p(theta), f64::INFINITY).max(0.0);
        return match family.take_step(theta, p, &Limits::NONE) {
            Err(e) if e.reason().is_some() => e,
            _ => GaitError::physical(
                binding,
                format!(
                    "every step from {wi} to {wt} with a push-off ≥ 0 is longer than the take-off bound θ = {physical:.6}"
                ),
                None,
            ),
        };
    }
    let required = limits.required_margin();
    let detail = match family.force_bound(required) {
        None => format!(
            "no step from {wi} to {wt} keeps a ground-force margin of min_ground_force = {required}"
        ),
        Some(bound) if family.band_intervals(family.lo(), bound, None).is_empty() => {
            format!(
                "every step from {wi} to {wt} with a push-off ≥ 0 has a ground-force margin below min_ground_force = {required}"
            )
        }
        Some(_) => match family.admissible_range(limits) {
            Some((lo, hi)) if family.band_intervals(lo, hi, None).is_empty() => format!(
                "every step from {wi} to {wt} with a push-off ≥ 0 needs a half-angle outside [{lo:.6}, {hi:.6}]"
            ),
            Some(_) => format!(
                "every step from {wi} to {wt} within the half-angle limits needs a push-off above max_push_off = {}",
                limits.max_push_off().unwrap_or(f64::INFINITY)
            ),
            None => format!(
                "every step from {wi} to {wt} that keeps the ground force needs a half-angle outside [{}, {}]",
                limits.half_angle_range().0,
                limits.half_angle_range().1
            ),
        },
    };
    GaitError::physical(Reason::OutsideLimits, detail, None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::{GaitSpec, Units};

    fn nominal() -> SteadyGait {
        GaitSpec::human(1.3, &Units::new(1.0, 10.0, 1.0).unwrap())
            .unwrap()
            .solve()
            .unwrap()
    }

    #[test]
    fn step_length_control_near_the_target_from_below_reports_the_tiny_root() {
        let g = nominal();
        let c = control(
            &g,
            g.midstance_speed * 0.999,
            g.midstance_speed,
            Strategy::StepLength,
            Objective::default(),
            &Limits::NONE,
        )
        .unwrap();
        assert!((c.step.half_angle - g.half_angle).abs() < 0.05);
        assert_eq!(c.other_roots.len(), 1);
        assert!(c.other_roots[0].half_angle < 0.01);
    }

    #[test]
    fn optimal_control_on_the_nominal_gait_is_the_nominal_step() {
        let g = nominal();
        let w0 = g.midstance_speed;
        let c = control(
            &g,
            w0,
            w0,
            Strategy::Optimal,
            Objective::NearestNominal,
            &Limits::NONE,
        )
        .unwrap();
        assert!((c.step.half_angle - g.half_angle).abs() < 1e-9);
        assert!((c.step.push_off - g.push_off).abs() < 1e-9);
    }

    #[test]
    fn least_work_slows_down_with_a_passive_step() {
        let g = nominal();
        let c = control(
            &g,
            0.5,
            g.midstance_speed,
            Strategy::Optimal,
            Objective::LeastWork,
            &Limits::NONE,
        )
        .unwrap();
        assert_eq!(c.step.push_off, 0.0);
        assert!((c.step.next_speed - g.midstance_speed).abs() < 1e-12);
    }
}
