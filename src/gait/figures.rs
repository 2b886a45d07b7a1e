//! The data of the paper's figures: Fig 4 (feasible steady gaits), Fig 3 (the one-step
//! controllers around a nominal gait), Fig 5 (the one-step basin) and Fig 6 (the capture step).
//!
//! Every edge is computed from the model, not read off a scan: in closed form where one exists
//! (the corrected Eqn 14, the basin's right edge, the capture edge), else as a bracketed root
//! of the continuous function whose sign decides success (a scan only finds the brackets).
//! Curves are sampled at `resolution` points of a [`SpeedRange`]; grids are computed in
//! parallel with rayon.
//!
//! On terrain: [`feasible_region_on_slope`] (Fig 4 on a slope γ, its edges in closed form or
//! from the steady family's P = 0) and [`controllers_on`] (Fig 3 with every step onto a step
//! height, or along a slope around a slope's nominal gait, its edges roots of the terrain
//! family's slacks). On level ground each is its level figure.

use rayon::prelude::*;

use super::cancel::Cancel;
use super::family::{self, Family};
use super::numeric::brent;
use super::terrain::{Ground, Tilt};
use super::{
    Capture, GaitError, Limits, MAX_FEASIBLE_HALF_ANGLE, Reason, SteadyGait, Strategy, capture,
    control, control_on, tol,
};
use crate::gait::Objective;

/// The fewest samples a curve or grid axis may have.
pub const MIN_RESOLUTION: usize = 2;
/// The most samples a curve may have.
pub const MAX_CURVE_RESOLUTION: usize = 10_001;
/// The most samples per axis of a basin grid (a grid has `resolution²` cells).
pub const MAX_GRID_RESOLUTION: usize = 1_000;
/// The default samples of a curve.
pub const DEFAULT_RESOLUTION: usize = 201;
/// Sub-intervals scanned for sign changes before each edge is refined by Brent's method.
pub const EDGE_SCAN_POINTS: usize = 512;

/// The §5.1 human walking speed of the paper's figures, m/s.
pub const PAPER_HUMAN_SPEED_MPS: f64 = 1.3;
/// The gravity of the paper's §5.1 numbers, m/s².
pub const PAPER_GRAVITY_MPS2: f64 = 10.0;
/// The leg length of the paper's §5.1 numbers, m.
pub const PAPER_LEG_LENGTH_M: f64 = 1.0;

/// The paper's figures, by their API names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Figure {
    /// Fig 4: the feasible steady gaits.
    FeasibleRegion,
    /// Fig 3: push-off, step-length and switching control.
    Controllers,
    /// Fig 5: the one-step basin of attraction.
    Basin,
    /// Fig 6: the one-step capture point.
    Capture,
}

impl Figure {
    /// Every figure, in the paper's order of first mention.
    pub const ALL: [Figure; 4] = [
        Figure::FeasibleRegion,
        Figure::Controllers,
        Figure::Basin,
        Figure::Capture,
    ];

    /// The name in the API's paths (`/figures/{name}`) and in file names.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Figure::FeasibleRegion => "feasible-region",
            Figure::Controllers => "controllers",
            Figure::Basin => "basin",
            Figure::Capture => "capture",
        }
    }
}

/// The nominal gait of the paper's figures: the §5.1 human gait at 1.3 m/s with g = 10 m/s²,
/// ℓ = 1 m (2θ₀ = 0.7508, w₀ = 0.3702, P₀ = 0.2072, T₀ = 1.78).
///
/// # Errors
/// None in practice: the paper's gait exists. The type is the solver's.
///
/// # Examples
/// ```
/// let g = compass_gait::gait::figures::paper_nominal().unwrap();
/// assert_eq!(format!("{:.4}", g.midstance_speed), "0.3702");
/// ```
pub fn paper_nominal() -> Result<SteadyGait, GaitError> {
    let units = super::Units::new(PAPER_LEG_LENGTH_M, PAPER_GRAVITY_MPS2, 1.0)?;
    super::GaitSpec::human(PAPER_HUMAN_SPEED_MPS, &units)?.solve()
}

/// `Ok(n)` when `n` is in [[`MIN_RESOLUTION`], `max`], else the error for `resolution`.
///
/// # Errors
/// [`GaitError::InvalidInput`] naming `resolution`.
pub fn resolution(n: usize, max: usize) -> Result<usize, GaitError> {
    if (MIN_RESOLUTION..=max).contains(&n) {
        Ok(n)
    } else if max == MAX_GRID_RESOLUTION {
        Err(GaitError::InvalidInput {
            quantity: "resolution",
            detail: "must be an integer in [2, 1000] for a grid (resolution² cells)",
        })
    } else {
        Err(GaitError::InvalidInput {
            quantity: "resolution",
            detail: "must be an integer in [2, 10001]",
        })
    }
}

/// A range of mid-stance speeds on an axis, `0 ≤ min < max ≤ 1` (no walking speed is outside
/// [0, 1): at w = 1 the ground force vanishes at mid-stance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedRange {
    min: f64,
    max: f64,
}

impl SpeedRange {
    /// The whole axis, [0, 1].
    pub const FULL: SpeedRange = SpeedRange { min: 0.0, max: 1.0 };

    /// A validated range; `names` are the quantities' names for the error.
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] naming the bound out of [0, 1], or the minimum when it is not
    /// below the maximum.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::figures::SpeedRange;
    /// assert!(SpeedRange::new(0.2, 0.8, ("min_speed", "max_speed")).is_ok());
    /// assert!(SpeedRange::new(0.8, 0.2, ("min_speed", "max_speed")).is_err());
    /// assert!(SpeedRange::new(0.0, f64::NAN, ("min_speed", "max_speed")).is_err());
    /// ```
    pub fn new(min: f64, max: f64, names: (&'static str, &'static str)) -> Result<Self, GaitError> {
        let bad = |quantity, detail| Err(GaitError::InvalidInput { quantity, detail });
        if !(0.0..=1.0).contains(&min) {
            return bad(names.0, "must be a speed in [0, 1]");
        }
        if !(0.0..=1.0).contains(&max) {
            return bad(names.1, "must be a speed in [0, 1]");
        }
        if !(min < max) {
            return bad(names.0, "must be below the maximum of its axis");
        }
        Ok(SpeedRange { min, max })
    }

    /// The smallest speed.
    #[must_use]
    pub fn min(&self) -> f64 {
        self.min
    }

    /// The largest speed.
    #[must_use]
    pub fn max(&self) -> f64 {
        self.max
    }

    /// `n ≥ 2` evenly spaced speeds from `min` to `max`, both included.
    #[must_use]
    pub fn samples(&self, n: usize) -> Vec<f64> {
        let n = n.max(MIN_RESOLUTION);
        let last = (n - 1) as f64;
        (0..n)
            .map(|k| {
                if k == n - 1 {
                    self.max
                } else {
                    self.min + (self.max - self.min) * (k as f64 / last)
                }
            })
            .collect()
    }
}

/// The largest steady half-angle at mid-stance speed `w` (the corrected Eqn 14):
/// `θ₀ = arccos((w² + 2)/3)` for `0 ≤ w ≤ 1`, 0 beyond.
///
/// # Formula
/// `cos θ = (w² + 2)/3 ⇔ sin²(θ/2) = (1 − w²)/6`, so `θ = 2 asin(√((1 − w²)/6))`, accurate
/// near w = 1 where the arccos form loses digits.
///
/// # Examples
/// ```
/// use compass_gait::gait::figures::feasible_half_angle_bound;
/// let w: f64 = 0.3702;
/// assert!((feasible_half_angle_bound(w) - ((w * w + 2.0) / 3.0).acos()).abs() < 1e-15);
/// assert_eq!(feasible_half_angle_bound(1.0), 0.0);
/// ```
#[must_use]
pub fn feasible_half_angle_bound(w: f64) -> f64 {
    let s_sq = (1.0 - w * w) / 6.0;
    if s_sq > 0.0 {
        2.0 * s_sq.sqrt().asin()
    } else {
        0.0
    }
}

// ---------------------------------------------------------------------------------------------
// Fig 4

/// A point of the feasible region's boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitPoint {
    /// w₀.
    pub midstance_speed: f64,
    /// θ₀.
    pub half_angle: f64,
}

/// Fig 4: the feasible steady gaits in the (w₀, θ₀) plane, `0 < θ₀ < arccos((w₀² + 2)/3)`,
/// `0 < w₀ < 1`, and a nominal gait in it.
#[derive(Debug, Clone, PartialEq)]
pub struct FeasibleRegion {
    /// The w₀ axis.
    pub speeds: SpeedRange,
    /// The boundary θ₀ = arccos((w₀² + 2)/3) at each sampled w₀ (on a slope the upper one,
    /// [`feasible_half_angle_bound_on_slope`]).
    pub boundary: Vec<GaitPoint>,
    /// The gait marked in the figure.
    pub nominal: SteadyGait,
    /// The slope γ of the gaits (0 on level ground).
    pub slope: f64,
    /// On a slope, the lower boundary at each sampled w₀: θ₀ = |γ| (shorter steps are too
    /// steep) or, downhill, the passive gaits (P₀ = 0; shorter steps would have to brake).
    /// Empty on level ground, where it is the axis θ₀ = 0.
    pub lower: Vec<GaitPoint>,
}

/// Fig 4 over `speeds` with `resolution` samples.
///
/// # Errors
/// [`GaitError::InvalidInput`] for a resolution outside [2, 10001].
pub fn feasible_region(
    nominal: &SteadyGait,
    speeds: SpeedRange,
    resolution: usize,
) -> Result<FeasibleRegion, GaitError> {
    let n = self::resolution(resolution, MAX_CURVE_RESOLUTION)?;
    let boundary = speeds
        .samples(n)
        .into_iter()
        .map(|w| GaitPoint {
            midstance_speed: w,
            half_angle: feasible_half_angle_bound(w),
        })
        .collect();
    Ok(FeasibleRegion {
        speeds,
        boundary,
        nominal: *nominal,
        slope: 0.0,
        lower: Vec::new(),
    })
}

/// The largest steady half-angle at mid-stance speed `w` on a slope γ: both margins,
/// `1 − 6 sin²((θ₀ ∓ γ)/2) − w₀² > 0`, hold below `θ₀ = 2 asin(√((1 − w₀²)/6)) − |γ|`
/// (the level bound less |γ|; 0 where none).
///
/// # Examples
/// ```
/// use compass_gait::gait::figures::{feasible_half_angle_bound, feasible_half_angle_bound_on_slope};
/// assert_eq!(feasible_half_angle_bound_on_slope(0.37, 0.0), feasible_half_angle_bound(0.37));
/// assert!((feasible_half_angle_bound_on_slope(0.37, -0.1) - (feasible_half_angle_bound(0.37) - 0.1)).abs() < 1e-16);
/// ```
#[must_use]
pub fn feasible_half_angle_bound_on_slope(w: f64, slope: f64) -> f64 {
    (feasible_half_angle_bound(w) - slope.abs()).max(0.0)
}

/// Fig 4 on a slope γ: the feasible steady gaits between the lower boundary (|γ|, or downhill
/// the passive gaits P₀ = 0) and [`feasible_half_angle_bound_on_slope`]. On level ground
/// (γ = 0) it is [`feasible_region`].
///
/// # Formula
/// The lower boundary at w₀ is the start of the band `P₀(θ) ≥ 0` of the steady family
/// (wᵢ = wᵢ₊₁ = w₀ on the slope) that reaches the upper bound: one bracketed root of P₀ = 0.
///
/// # Errors
/// [`GaitError::InvalidInput`] for a resolution outside [2, 10001] or a slope not in
/// (−arccos(2/3), arccos(2/3)).
///
/// # Examples
/// ```
/// use compass_gait::gait::figures::{feasible_region_on_slope, paper_nominal, SpeedRange};
/// let f = feasible_region_on_slope(&paper_nominal().unwrap(), SpeedRange::FULL, 11, -0.05).unwrap();
/// // Downhill, slow gaits need long steps (else they brake); none is shorter than |γ|
/// // (where the bounds meet, at w₀ = 1, there is no gait).
/// let pairs = f.lower.iter().zip(&f.boundary);
/// assert!(pairs.clone().all(|(l, u)| l.half_angle >= 0.05 || l.half_angle == u.half_angle));
/// assert!(f.lower[1].half_angle > f.lower[8].half_angle);
/// ```
pub fn feasible_region_on_slope(
    nominal: &SteadyGait,
    speeds: SpeedRange,
    resolution: usize,
    slope: f64,
) -> Result<FeasibleRegion, GaitError> {
    let ground = Ground::slope(slope)?;
    if ground.is_level() {
        return feasible_region(nominal, speeds, resolution);
    }
    let n = self::resolution(resolution, MAX_CURVE_RESOLUTION)?;
    let (boundary, lower): (Vec<GaitPoint>, Vec<GaitPoint>) = speeds
        .samples(n)
        .into_par_iter()
        .map(|w| {
            let upper = feasible_half_angle_bound_on_slope(w, slope);
            let point = |half_angle| GaitPoint {
                midstance_speed: w,
                half_angle,
            };
            let family = Family::on(w, w, &ground);
            let low = if w > 0.0 && upper > family.lo() {
                family
                    .band_intervals(family.lo(), upper, None)
                    .last()
                    .filter(|i| i.max_half_angle >= upper * (1.0 - 1e-12))
                    .map_or(upper, |i| i.min_half_angle)
            } else {
                upper
            };
            (point(upper), point(low.min(upper)))
        })
        .unzip();
    Ok(FeasibleRegion {
        speeds,
        boundary,
        nominal: *nominal,
        slope,
        lower,
    })
}

// ---------------------------------------------------------------------------------------------
// Fig 3

/// A range of measured speeds `[min_speed, max_speed]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedInterval {
    /// Its smallest speed.
    pub min_speed: f64,
    /// Its largest speed.
    pub max_speed: f64,
}

/// A speed where a controller starts or stops answering, and why it has no answer on the
/// other side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    /// The measured speed wᵢ at the edge.
    pub speed: f64,
    /// What `POST /control` says just beyond it (on the side without an answer).
    pub reason: Reason,
    /// The controller's output at the edge, approached from the side with an answer (P for
    /// push-off control, θ for step-length control).
    pub value: Option<f64>,
}

/// Where one controller answers on an axis, and its edges.
#[derive(Debug, Clone, PartialEq)]
pub struct Coverage {
    /// The speeds where it answers.
    pub answers: Vec<SpeedInterval>,
    /// The speeds where it has no answer.
    pub no_answer: Vec<SpeedInterval>,
    /// The edges between the two, in increasing speed.
    pub edges: Vec<Edge>,
}

/// One measured speed of Fig 3 and each controller's answer there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerSample {
    /// wᵢ.
    pub measured_speed: f64,
    /// Push-off control's P (θ = θ₀), when it has an answer.
    pub push_off: Option<f64>,
    /// Step-length control's θ (P = P₀), when it has an answer.
    pub half_angle: Option<f64>,
    /// The controller the switching controller uses here, when it has an answer.
    pub switching: Option<Strategy>,
}

/// Fig 3: push-off control's P and step-length control's θ against the measured speed, and
/// where each controller, and the switching one, answers.
#[derive(Debug, Clone, PartialEq)]
pub struct Controllers {
    /// The gait controlled around.
    pub nominal: SteadyGait,
    /// The speed each step aims at (the nominal w₀).
    pub target_speed: f64,
    /// The wᵢ axis.
    pub speeds: SpeedRange,
    /// Each sampled wᵢ.
    pub samples: Vec<ControllerSample>,
    /// Push-off control (§5.3.1).
    pub push_off: Coverage,
    /// Step-length control (§5.3.2).
    pub step_length: Coverage,
    /// The switching controller (§5.3.3).
    pub switching: Coverage,
    /// The ground of every step: level, a step height ahead, or a slope.
    pub ground: Ground,
}

/// Fig 3 for `nominal` over `speeds`, with `resolution` samples.
///
/// # Formula
/// The edges are roots, in wᵢ, of the function whose sign decides whether a controller
/// answers (the target is w* = w₀):
/// - push-off control: `P(wᵢ) = (√(w*² + 4 sin²(θ₀/2)) − v⁻(wᵢ) cos 2θ₀) / sin 2θ₀` (negative
///   push-off) and the Eqn 3 margin `3 cos θ₀ − 2 − wᵢ²`;
/// - step-length control: above w*, `P(θ_F(wᵢ)) − P₀` where θ_F is the take-off bound of
///   Eqn 3 (P is increasing in θ there, so a root below θ_F exists exactly when this is ≥ 0);
///   below w*, `P₀ − min P(θ)` over θ up to the Eqn 7 bound (no root: the walker falls back).
///
/// Each is scanned for sign changes and refined by Brent's method; between consecutive edges
/// whether a controller answers is decided by the solver itself
/// ([`control`](mod@super::control)) at the middle, so the ranges are exactly those where
/// `POST /control` answers.
///
/// # Errors
/// [`GaitError::InvalidInput`] for a resolution outside [2, 10001].
pub fn controllers(
    nominal: &SteadyGait,
    speeds: SpeedRange,
    resolution: usize,
) -> Result<Controllers, GaitError> {
    let n = self::resolution(resolution, MAX_CURVE_RESOLUTION)?;
    let target = nominal.midstance_speed;
    let run = |w: f64, strategy: Strategy| {
        control(
            nominal,
            w,
            target,
            strategy,
            Objective::default(),
            &Limits::NONE,
        )
    };
    let samples: Vec<ControllerSample> = speeds
        .samples(n)
        .into_par_iter()
        .map(|w| {
            let ok = |s| run(w, s).ok();
            ControllerSample {
                measured_speed: w,
                push_off: ok(Strategy::PushOff).map(|c| c.step.push_off),
                half_angle: ok(Strategy::StepLength).map(|c| c.step.half_angle),
                switching: ok(Strategy::Switching).map(|c| c.strategy_used),
            }
        })
        .collect();

    let (theta0, p0) = (nominal.half_angle, nominal.push_off);
    let push_off_slacks: [&(dyn Fn(f64) -> f64 + Sync); 2] =
        [&|w| super::required_push_off(w, target, theta0), &|w| {
            super::step::margin(w, theta0) - tol::FORCE_FLOOR
        }];
    let step_length_slack = |w: f64| step_length_slack(w, target, p0);
    let mut push_off_edges = Vec::new();
    for f in push_off_slacks {
        push_off_edges.extend(roots(f, speeds));
    }
    let step_length_edges = roots(&step_length_slack, speeds);
    let mut switching_edges: Vec<f64> = push_off_edges
        .iter()
        .chain(&step_length_edges)
        .copied()
        .collect();
    switching_edges.push(target);

    let coverage = |candidates: Vec<f64>, strategy| {
        cover(speeds, candidates, |w| {
            run(w, strategy)
                .map(|c| match c.strategy_used {
                    Strategy::PushOff => c.step.push_off,
                    _ => c.step.half_angle,
                })
                .map_err(|e| reason_of(&e))
        })
    };
    Ok(Controllers {
        nominal: *nominal,
        target_speed: target,
        speeds,
        samples,
        push_off: coverage(push_off_edges, Strategy::PushOff),
        step_length: coverage(step_length_edges, Strategy::StepLength),
        switching: coverage(switching_edges, Strategy::Switching),
        ground: Ground::LEVEL,
    })
}

/// Fig 3 with every step on `ground`: the controllers of `nominal` facing a step up or down
/// (a curb ahead at every measured speed), or walking on a slope (give the slope's nominal
/// gait, [`super::GaitSpec::on_slope`]). On level ground it is [`controllers`].
///
/// # Formula
/// The edges are roots in wᵢ of continuous slacks of the terrain family (target w* = w₀):
/// push-off control `P(wᵢ; θ₀)` ([`super::required_push_off_on`]) and the Eqn 3 margin
/// `cos(θ₀ − δ) − v⁻²`; step-length control `max P − P₀` and `P₀ − min P` over the half-angles
/// the ground and the margins allow (P is continuous there, so P = P₀ has a root exactly when
/// both are ≥ 0; the extremes are at the ends or the family's turning points). Between edges
/// the solver itself ([`control_on`]) decides, as in [`controllers`].
///
/// # Errors
/// [`GaitError::InvalidInput`] for a resolution outside [2, 10001].
///
/// # Examples
/// ```
/// use compass_gait::gait::figures::{controllers, controllers_on, paper_nominal, SpeedRange};
/// use compass_gait::gait::Ground;
/// let g = paper_nominal().unwrap();
/// let level = controllers(&g, SpeedRange::FULL, 21).unwrap();
/// let up = controllers_on(&g, SpeedRange::FULL, 21, &Ground::step(0.05).unwrap()).unwrap();
/// // A curb ahead: push-off control needs a pull only from a higher speed on.
/// let edge = |c: &compass_gait::gait::figures::Controllers| c.push_off.answers[0].max_speed;
/// assert!(edge(&up) > edge(&level));
/// ```
pub fn controllers_on(
    nominal: &SteadyGait,
    speeds: SpeedRange,
    resolution: usize,
    ground: &Ground,
) -> Result<Controllers, GaitError> {
    if ground.is_level() {
        return controllers(nominal, speeds, resolution);
    }
    let n = self::resolution(resolution, MAX_CURVE_RESOLUTION)?;
    let target = nominal.midstance_speed;
    let run = |w: f64, strategy: Strategy| {
        control_on(
            nominal,
            w,
            target,
            ground,
            strategy,
            Objective::default(),
            &Limits::NONE,
        )
    };
    let samples: Vec<ControllerSample> = speeds
        .samples(n)
        .into_par_iter()
        .map(|w| {
            let ok = |s| run(w, s).ok();
            ControllerSample {
                measured_speed: w,
                push_off: ok(Strategy::PushOff).map(|c| c.step.push_off),
                half_angle: ok(Strategy::StepLength).map(|c| c.step.half_angle),
                switching: ok(Strategy::Switching).map(|c| c.strategy_used),
            }
        })
        .collect();
    let (theta0, p0) = (nominal.half_angle, nominal.push_off);
    let tilt0 = super::half_angle("half_angle", theta0)
        .ok()
        .and_then(|t| Tilt::new(ground, super::step::Angle::new(t)));
    let push_off_slacks: [&(dyn Fn(f64) -> f64 + Sync); 2] = [
        &|w| super::required_push_off_on(w, target, theta0, ground).unwrap_or(-1.0),
        &|w| tilt0.map_or(-1.0, |t| t.before.margin(w) - tol::FORCE_FLOOR),
    ];
    let step_length_slacks: [&(dyn Fn(f64) -> f64 + Sync); 2] = [
        &|w| push_off_range(w, target, ground).map_or(-1.0, |(_, hi)| hi - p0),
        &|w| push_off_range(w, target, ground).map_or(-1.0, |(lo, _)| p0 - lo),
    ];
    let mut push_off_edges = Vec::new();
    for f in push_off_slacks {
        push_off_edges.extend(roots(f, speeds));
    }
    let mut step_length_edges = Vec::new();
    for f in step_length_slacks {
        step_length_edges.extend(roots(f, speeds));
    }
    let mut switching_edges: Vec<f64> = push_off_edges
        .iter()
        .chain(&step_length_edges)
        .copied()
        .collect();
    switching_edges.push(target);
    let coverage = |candidates: Vec<f64>, strategy| {
        cover(speeds, candidates, |w| {
            run(w, strategy)
                .map(|c| match c.strategy_used {
                    Strategy::PushOff => c.step.push_off,
                    _ => c.step.half_angle,
                })
                .map_err(|e| reason_of(&e))
        })
    };
    Ok(Controllers {
        nominal: *nominal,
        target_speed: target,
        speeds,
        samples,
        push_off: coverage(push_off_edges, Strategy::PushOff),
        step_length: coverage(step_length_edges, Strategy::StepLength),
        switching: coverage(switching_edges, Strategy::Switching),
        ground: *ground,
    })
}

/// The least and largest push-off of the terrain family from `w` to `target` over the
/// half-angles that `ground` and the force margins allow (the ends and the turning points).
fn push_off_range(w: f64, target: f64, ground: &Ground) -> Option<(f64, f64)> {
    if !(w > 0.0) {
        return None;
    }
    let family = Family::on(w, target, ground);
    let bound = family.force_bound(tol::FORCE_FLOOR)?;
    let ps: Vec<f64> = family
        .monotone_pieces(family.lo(), bound)
        .into_iter()
        .flat_map(|(a, b)| [family.p(a), family.p(b)])
        .filter(|p| p.is_finite())
        .collect();
    let lo = ps.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ps.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo <= hi).then_some((lo, hi))
}

/// Positive where step-length control (P = P₀) has a feasible root taking `w` to `target`,
/// negative where it has none (see [`controllers`]).
fn step_length_slack(w: f64, target: f64, p0: f64) -> f64 {
    if !(w > 0.0) {
        return -1.0;
    }
    let family = Family::new(w, target);
    if w >= target {
        // P rises from −∞ (or 0) on (0, θ_F]: a root exists below the bound iff P(θ_F) ≥ P₀.
        return match family.force_bound(tol::FORCE_FLOOR) {
            Some(bound) => family.p(bound) - p0,
            None => -1.0,
        };
    }
    // P falls from +∞ to its minimum, then rises; the roots must keep Eqn 7 (θ ≤ θ_F(w*)).
    let Some(bound) = family.force_bound(tol::FORCE_FLOOR) else {
        return -1.0;
    };
    let least = match family.critical(0.0, bound) {
        Some(c) => family.p(c),
        None => family.p(bound),
    };
    p0 - least
}

/// The roots in `range` of a function continuous between its roots: sign changes on a scan of
/// [`EDGE_SCAN_POINTS`] intervals, each refined by Brent's method.
fn roots(f: &(dyn Fn(f64) -> f64 + Sync), range: SpeedRange) -> Vec<f64> {
    // wᵢ = 0 is never an answer (the walker would take unbounded time): start just above it.
    let lo = range.min().max(range.max() * 1e-9);
    let xs: Vec<f64> = SpeedRange {
        min: lo,
        max: range.max(),
    }
    .samples(EDGE_SCAN_POINTS + 1);
    let ys: Vec<f64> = xs.par_iter().map(|&x| f(x)).collect();
    let mut out = Vec::new();
    for k in 0..EDGE_SCAN_POINTS {
        let (a, b, fa, fb) = (xs[k], xs[k + 1], ys[k], ys[k + 1]);
        if fa.is_nan() || fb.is_nan() || fa.signum() == fb.signum() {
            continue;
        }
        if let Ok(r) = super::numeric::brent_with(f, a, fa, b, fb) {
            out.push(r);
        }
    }
    out
}

/// The reason of a solver error, `no_solution` for invalid input (never reached on an axis).
fn reason_of(e: &GaitError) -> Reason {
    e.reason().unwrap_or(Reason::NoSolution)
}

/// Splits `range` at the candidate edges and asks `answers` at the middle of each piece; merges
/// neighbours with the same outcome. wᵢ = 0 itself is never an answer and is not an edge. An
/// edge's value is the answer a hair (1e-10 relative) inside the side that answers.
fn cover(
    range: SpeedRange,
    mut candidates: Vec<f64>,
    answers: impl Fn(f64) -> Result<f64, Reason>,
) -> Coverage {
    candidates.retain(|&x| x > range.min() && x < range.max());
    candidates.sort_by(f64::total_cmp);
    candidates.dedup_by(|a, b| (*a - *b).abs() <= 1e-13);
    let mut cuts = vec![range.min()];
    cuts.extend(candidates);
    cuts.push(range.max());
    // (interval, Ok or the reason) per piece, merged.
    let mut pieces: Vec<(SpeedInterval, Result<f64, Reason>)> = Vec::new();
    for pair in cuts.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if !(b > a) {
            continue;
        }
        let outcome = answers(0.5 * (a + b));
        match pieces.last_mut() {
            Some((last, prev)) if prev.is_ok() == outcome.is_ok() => last.max_speed = b,
            _ => pieces.push((
                SpeedInterval {
                    min_speed: a,
                    max_speed: b,
                },
                outcome,
            )),
        }
    }
    let mut coverage = Coverage {
        answers: Vec::new(),
        no_answer: Vec::new(),
        edges: Vec::new(),
    };
    for (k, (interval, outcome)) in pieces.iter().enumerate() {
        match outcome {
            Ok(_) => coverage.answers.push(*interval),
            Err(_) => coverage.no_answer.push(*interval),
        }
        if k > 0 {
            let speed = interval.min_speed;
            let (reason, inside) = match (&pieces[k - 1].1, outcome) {
                (Err(r), _) => (*r, speed * (1.0 + 1e-10)),
                (_, Err(r)) => (*r, speed * (1.0 - 1e-10)),
                _ => (Reason::NoSolution, speed),
            };
            coverage.edges.push(Edge {
                speed,
                reason,
                value: answers(inside).ok(),
            });
        }
    }
    coverage
}

// ---------------------------------------------------------------------------------------------
// Fig 5

/// The mid-stance speed above which no passive step can stop the walker (Fig 6's edge, and
/// the corner of Fig 5's basin where its right edge meets wᵢ₊₁ = 0): about 0.7916.
///
/// # Formula
/// At the edge the capture step (P = 0, wᵢ₊₁ = 0) sits on the take-off bound of Eqn 3, where
/// `v⁻² = cos θ`. With `c = cos θ`, v⁺ = v⁻ cos 2θ = 2 sin(θ/2) becomes
/// `c (2c² − 1)² = 2(1 − c)`, i.e. `4c⁵ − 4c³ + 3c − 2 = 0` (one root in (1/√2, 1), where its
/// left side increases), and `w = √(3c − 2)`.
///
/// # Examples
/// ```
/// use compass_gait::gait::{capture, figures::capture_edge_speed, Limits};
/// let w = capture_edge_speed();
/// assert!((w - 0.7916).abs() < 1e-4);
/// assert!(capture(w - 1e-6, &Limits::NONE).is_ok());
/// assert!(capture(w + 1e-6, &Limits::NONE).is_err());
/// ```
#[must_use]
pub fn capture_edge_speed() -> f64 {
    let quintic = |c: f64| c * (4.0 * c * c * (c * c - 1.0) + 3.0) - 2.0;
    let c = brent(quintic, std::f64::consts::FRAC_1_SQRT_2, 1.0).unwrap_or(0.875_540_3);
    (3.0 * c - 2.0).sqrt()
}

/// The lowest speed one step can bring `from_speed` to, for `from_speed` above
/// [`capture_edge_speed`] (below it, any speed down to 0 is reachable): the passive step on the
/// take-off bound of Eqn 3. `None` outside (capture edge, 1).
///
/// # Formula
/// With `c = cos θ_F = (wᵢ² + 2)/3`: v⁻² = c, v⁺ = √c (2c² − 1), and
/// `wᵢ₊₁² = c (2c² − 1)² − 2(1 − c)` (Eqns 3, 5, 9 with P = 0).
///
/// # Examples
/// ```
/// use compass_gait::gait::{reachability, figures::basin_right_edge, Limits};
/// let (wi, wt) = (0.9, basin_right_edge(0.9).unwrap());
/// assert!(reachability(wi, wt + 1e-6, &Limits::NONE).unwrap().reachable());
/// assert!(!reachability(wi, wt - 1e-6, &Limits::NONE).unwrap().reachable());
/// ```
#[must_use]
pub fn basin_right_edge(from_speed: f64) -> Option<f64> {
    let w = from_speed;
    if !(w > 0.0 && w < 1.0) {
        return None;
    }
    // 1 − c = (1 − w²)/3 is exact for w near 1, where c − 1 would cancel.
    let one_minus_c = (1.0 - w) * (1.0 + w) / 3.0;
    let c = 1.0 - one_minus_c;
    let cos2 = 2.0 * c * c - 1.0;
    let sq = c * cos2 * cos2 - 2.0 * one_minus_c;
    // At the capture edge the square is 0 up to rounding.
    (sq > -4.0 * f64::EPSILON && cos2 > 0.0).then(|| sq.max(0.0).sqrt())
}

/// Whether one step (some θ, P ≥ 0, no limits) takes `from_speed` to `to_speed`: the
/// predicate of [`super::reachability`], in closed form.
///
/// # Formula
/// Both margins hold for θ up to θ_F, the take-off bound of `max(wᵢ, wᵢ₊₁)` (none when it is
/// ≥ 1). For wᵢ₊₁ ≥ wᵢ the push-off P(θ) is positive on (0, θ_F]; for wᵢ₊₁ < wᵢ it increases
/// from −∞, so the pair is reachable iff `P(θ_F) ≥ 0`.
///
/// # Examples
/// ```
/// use compass_gait::gait::figures::reachable;
/// assert!(reachable(0.2, 0.8));
/// assert!(!reachable(0.95, 0.05));
/// assert!(!reachable(0.0, 0.5));
/// ```
#[must_use]
pub fn reachable(from_speed: f64, to_speed: f64) -> bool {
    let (wi, wt) = (from_speed, to_speed);
    if !(wi > 0.0 && wt > 0.0 && wi < 1.0 && wt < 1.0) {
        return false;
    }
    // Only P and the force bound: no search for the family's minimum.
    match family::force_bound(wi.max(wt), tol::FORCE_FLOOR) {
        None => false,
        Some(_) if wt >= wi => true,
        Some(bound) => super::required_push_off(wi, wt, bound) >= 0.0,
    }
}

/// A point (wᵢ, wᵢ₊₁) of Fig 5.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedPair {
    /// wᵢ.
    pub from_speed: f64,
    /// wᵢ₊₁.
    pub to_speed: f64,
}

/// Which edge of the basin a boundary piece is (§5.4's four edges).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BasinEdge {
    /// wᵢ₊₁ = 0, from wᵢ = 0 to the capture edge: excluded (the walker would stop).
    Bottom,
    /// The passive step on the take-off bound of Eqn 3, from (capture edge, 0) to (1, 1).
    Right,
    /// wᵢ₊₁ = 1: the ground force would vanish at the next mid-stance (Eqn 7).
    Top,
    /// wᵢ = 0: excluded (the walker would take unbounded time to start).
    Left,
}

impl BasinEdge {
    /// Every edge, counter-clockwise from the bottom.
    pub const ALL: [BasinEdge; 4] = [
        BasinEdge::Bottom,
        BasinEdge::Right,
        BasinEdge::Top,
        BasinEdge::Left,
    ];

    /// The `snake_case` name.
    #[must_use]
    pub const fn code(self) -> &'static str {
        match self {
            BasinEdge::Bottom => "bottom",
            BasinEdge::Right => "right",
            BasinEdge::Top => "top",
            BasinEdge::Left => "left",
        }
    }
}

/// The reachable (`true`) and unreachable cells of Fig 5 on a grid.
#[derive(Debug, Clone, PartialEq)]
pub struct BasinGrid {
    /// The wᵢ of each column.
    pub from_speeds: Vec<f64>,
    /// The wᵢ₊₁ of each row.
    pub to_speeds: Vec<f64>,
    /// `reachable[j][i]`: whether one step takes `from_speeds[i]` to `to_speeds[j]`.
    pub reachable: Vec<Vec<bool>>,
}

impl BasinGrid {
    /// The grid of `resolution` × `resolution` speeds over the two ranges, computed in
    /// parallel (rayon, one row a task).
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] for a resolution outside [2, 1000].
    pub fn compute(from: SpeedRange, to: SpeedRange, resolution: usize) -> Result<Self, GaitError> {
        Self::build(from, to, resolution, true, &Cancel::never())
    }

    /// [`Self::compute`], stopped with [`GaitError::Cancelled`] once `cancel` is cancelled
    /// (each row looks at the token first: a row of 1000 cells is a fraction of a millisecond).
    ///
    /// # Errors
    /// As [`Self::compute`], and [`GaitError::Cancelled`].
    pub fn compute_until(
        from: SpeedRange,
        to: SpeedRange,
        resolution: usize,
        cancel: &Cancel,
    ) -> Result<Self, GaitError> {
        Self::build(from, to, resolution, true, cancel)
    }

    /// [`Self::compute`] on the calling thread alone (for comparison in benchmarks).
    ///
    /// # Errors
    /// As [`Self::compute`].
    pub fn compute_serial(
        from: SpeedRange,
        to: SpeedRange,
        resolution: usize,
    ) -> Result<Self, GaitError> {
        Self::build(from, to, resolution, false, &Cancel::never())
    }

    fn build(
        from: SpeedRange,
        to: SpeedRange,
        resolution: usize,
        parallel: bool,
        cancel: &Cancel,
    ) -> Result<Self, GaitError> {
        let n = self::resolution(resolution, MAX_GRID_RESOLUTION)?;
        let (xs, ys) = (from.samples(n), to.samples(n));
        let row = |wt: f64| {
            cancel.check()?;
            Ok(xs.iter().map(|&wi| reachable(wi, wt)).collect::<Vec<_>>())
        };
        let reachable = if parallel {
            ys.par_iter()
                .map(|&wt| row(wt))
                .collect::<Result<_, GaitError>>()?
        } else {
            ys.iter()
                .map(|&wt| row(wt))
                .collect::<Result<_, GaitError>>()?
        };
        Ok(BasinGrid {
            from_speeds: xs,
            to_speeds: ys,
            reachable,
        })
    }
}

/// Fig 5: the one-step basin of attraction in the (wᵢ, wᵢ₊₁) plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Basin {
    /// The gait marked on the diagonal of steady gaits.
    pub nominal: SteadyGait,
    /// The wᵢ axis.
    pub from_speeds: SpeedRange,
    /// The wᵢ₊₁ axis.
    pub to_speeds: SpeedRange,
    /// Where the right edge meets wᵢ₊₁ = 0 ([`capture_edge_speed`]).
    pub capture_speed: f64,
    /// The four edges (bottom, right, top, left: counter-clockwise, a closed boundary).
    pub edges: Vec<(BasinEdge, Vec<SpeedPair>)>,
    /// The grid, when asked for.
    pub grid: Option<BasinGrid>,
}

/// Fig 5, its right edge sampled at `resolution` points, and with `grid` a
/// `resolution` × `resolution` grid over the axes.
///
/// # Errors
/// [`GaitError::InvalidInput`] for a resolution outside [2, 10001], or [2, 1000] with a grid.
pub fn basin(
    nominal: &SteadyGait,
    from: SpeedRange,
    to: SpeedRange,
    resolution: usize,
    grid: bool,
) -> Result<Basin, GaitError> {
    basin_until(nominal, from, to, resolution, grid, &Cancel::never())
}

/// [`basin`], its grid stopped with [`GaitError::Cancelled`] once `cancel` is cancelled
/// ([`BasinGrid::compute_until`]).
///
/// # Errors
/// As [`basin`], and [`GaitError::Cancelled`].
pub fn basin_until(
    nominal: &SteadyGait,
    from: SpeedRange,
    to: SpeedRange,
    resolution: usize,
    grid: bool,
    cancel: &Cancel,
) -> Result<Basin, GaitError> {
    let max = if grid {
        MAX_GRID_RESOLUTION
    } else {
        MAX_CURVE_RESOLUTION
    };
    let n = self::resolution(resolution, max)?;
    let wc = capture_edge_speed();
    let pair = |from_speed, to_speed| SpeedPair {
        from_speed,
        to_speed,
    };
    // The right edge leaves the wᵢ axis vertically (wᵢ₊₁ ~ √(wᵢ − w_c)): sampling wᵢ − w_c
    // quadratically spaces the points evenly along it.
    let right = (0..n)
        .map(|k| {
            let u = k as f64 / (n - 1) as f64;
            if k == 0 {
                pair(wc, 0.0)
            } else if k == n - 1 {
                pair(1.0, 1.0)
            } else {
                let wi = wc + (1.0 - wc) * u * u;
                pair(wi, basin_right_edge(wi).unwrap_or(0.0))
            }
        })
        .collect();
    let edges = vec![
        (BasinEdge::Bottom, vec![pair(0.0, 0.0), pair(wc, 0.0)]),
        (BasinEdge::Right, right),
        (BasinEdge::Top, vec![pair(1.0, 1.0), pair(0.0, 1.0)]),
        (BasinEdge::Left, vec![pair(0.0, 1.0), pair(0.0, 0.0)]),
    ];
    let grid = if grid {
        Some(BasinGrid::compute_until(from, to, n, cancel)?)
    } else {
        None
    };
    Ok(Basin {
        nominal: *nominal,
        from_speeds: from,
        to_speeds: to,
        capture_speed: wc,
        edges,
        grid,
    })
}

// ---------------------------------------------------------------------------------------------
// Fig 6

/// One sampled speed of Fig 6.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaptureSample {
    /// wᵢ.
    pub measured_speed: f64,
    /// The capture step, when one exists.
    pub capture: Option<Capture>,
}

/// Fig 6: the capture step length against the mid-stance speed, and the speed where it stops
/// existing.
#[derive(Debug, Clone, PartialEq)]
pub struct CaptureCurve {
    /// The gait marked on the axis.
    pub nominal: SteadyGait,
    /// The wᵢ axis.
    pub speeds: SpeedRange,
    /// Each sampled speed.
    pub samples: Vec<CaptureSample>,
    /// [`capture_edge_speed`]: above it the capture step would leave the ground (Eqn 3).
    pub edge_speed: f64,
    /// θ of the capture step at the edge, on the take-off bound.
    pub edge_half_angle: f64,
    /// D = 2 sin θ of that last capture step.
    pub edge_step_length: f64,
}

/// Fig 6 over `speeds` with `resolution` samples.
///
/// # Errors
/// [`GaitError::InvalidInput`] for a resolution outside [2, 10001].
pub fn capture_curve(
    nominal: &SteadyGait,
    speeds: SpeedRange,
    resolution: usize,
) -> Result<CaptureCurve, GaitError> {
    let n = self::resolution(resolution, MAX_CURVE_RESOLUTION)?;
    let samples = speeds
        .samples(n)
        .into_par_iter()
        .map(|w| CaptureSample {
            measured_speed: w,
            capture: capture(w, &Limits::NONE).ok(),
        })
        .collect();
    let edge_speed = capture_edge_speed();
    let edge_half_angle = feasible_half_angle_bound(edge_speed).min(MAX_FEASIBLE_HALF_ANGLE);
    Ok(CaptureCurve {
        nominal: *nominal,
        speeds,
        samples,
        edge_speed,
        edge_half_angle,
        edge_step_length: 2.0 * edge_half_angle.sin(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::reachability;

    /// The paper's human gait (1.3 m/s, ℓ = 1 m, g = 10 m/s²).
    fn human() -> SteadyGait {
        paper_nominal().unwrap()
    }

    #[test]
    fn the_closed_form_predicate_is_the_solvers_reachability() {
        let n = 61;
        let axis = SpeedRange::FULL.samples(n);
        for &wi in &axis[1..n - 1] {
            for &wt in &axis[1..n - 1] {
                let solver = reachability(wi, wt, &Limits::NONE).unwrap().reachable();
                assert_eq!(reachable(wi, wt), solver, "({wi}, {wt})");
            }
        }
    }

    #[test]
    fn the_right_edge_starts_at_the_capture_edge_and_ends_at_one() {
        let wc = capture_edge_speed();
        assert!(basin_right_edge(wc).unwrap() < 1e-6);
        assert!(basin_right_edge(wc - 1e-6).is_none());
        assert!((basin_right_edge(1.0 - 1e-12).unwrap() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn switching_has_no_answer_at_high_speed_for_the_human_gait() {
        let c = controllers(&human(), SpeedRange::FULL, 11).unwrap();
        let none = c.switching.no_answer.last().unwrap();
        // The paper reads 0.78–1 off its Fig 3; the model puts the edge at 0.7699.
        assert!((none.min_speed - 0.78).abs() < 0.015, "{none:?}");
        assert_eq!(none.max_speed, 1.0);
        assert_eq!(c.switching.answers.len(), 1);
    }

    #[test]
    fn resolution_bounds_are_enforced() {
        assert!(resolution(1, MAX_CURVE_RESOLUTION).is_err());
        assert!(resolution(10_002, MAX_CURVE_RESOLUTION).is_err());
        assert!(resolution(1001, MAX_GRID_RESOLUTION).is_err());
        assert!(resolution(1000, MAX_GRID_RESOLUTION).is_ok());
    }
}
