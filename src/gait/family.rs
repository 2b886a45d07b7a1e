//! The push-off family: for a start speed wᵢ and a target wᵢ₊₁, the push-off P(θ) that makes
//! a step of half-angle θ land exactly on the target (Eqns 5 and 9 solved for P).
//!
//! Every one-step question reduces to this one function of θ: push-off control evaluates it
//! at θ₀, step-length control solves P(θ) = P₀, reachability asks where 0 ≤ P(θ) ≤ P_max
//! with the force margins held, and the optimal controller minimises over that set.
//!
//! # Shape
//! On (0, arccos(2/3)), P(θ) increases when wᵢ₊₁ ≤ wᵢ (from −∞, or from 0 when equal) and,
//! when wᵢ₊₁ > wᵢ, falls from +∞ to a single minimum and rises after it. (A dense scan of
//! 0 < wᵢ, wᵢ₊₁ < 1 shows no other shape; the property tests check it.) So the set where P
//! lies in a band is at most two intervals, each found by one bracketed root per end.
//!
//! # On terrain
//! With a step height or slope ([`Ground`]) the stance angles are θ − δ and θ + δ, and
//! `P(θ) = (B − v⁻ cos 2θ) / sin 2θ` with v⁻, B using them; B² − v⁻² = wᵢ₊₁² − wᵢ² + 2h
//! exactly (4 sin²((θ+δ)/2) − 4 sin²((θ−δ)/2) = 4 sin θ sin δ = 2h). The family starts at the
//! shortest step the ground allows ([`Ground::min_half_angle`]), where P is finite. For a
//! step height P is increasing, or falls to one minimum and rises (as on level ground, the
//! minimum found by one bracketed root of the slope, its bracket first narrowed about the
//! small-angle estimate: `Family::step_minimum`). On a slope it can also rise to a maximum
//! first (seen uphill), so where P rises from the shortest step the slope's sign is scanned
//! ([`tol::TERRAIN_SCAN_POINTS`]) and every sign change refined, unless a lower bound of dP/dθ
//! over a few intervals proves P increasing (`Family::rises_on_slope`, for wᵢ₊₁ ≤ wᵢ: the
//! steady family among them). The property tests scan both shapes densely. The force bound is
//! closed form again: cos φ − h = cos ψ links the two stance angles, so the θ where one of them
//! reaches its Eqn 3 or Eqn 7 bound is `asin(sin(φ/2)) + asin(√(sin²(φ/2) ± h/2))`.
//!
//! # Level ground when compiled
//! `Family<S>` is generic over its `Surface`. `Family::new` makes a `Family<Level>`: every
//! `is_level` check is then a constant, the terrain branches and terrain's fields (the
//! shortest step, the maximum, the deferred search) are not read, and the level solver
//! (optimal control, reachability, the plans, step-length control) runs without a check per
//! evaluation of P. What level ground still costs over the build before terrain (the answers
//! carry terrain's fields, the family is larger) is counted in BENCHMARKS.md, "Level ground at
//! the cost before terrain". `Family::on` makes a `Family<Ground>`, which decides at run
//! time; on level ground its answers are those of `Family::new` to the bit (its level branches
//! are the same code; a unit test holds them equal). The entry points with a [`Ground`] send
//! level ground to the level functions first.

use std::f64::consts::FRAC_PI_2;

use super::numeric::brent_with;
use super::step::Angle;
use super::terrain::{Ground, Level, Rises, Surface, Tilt};
use super::{GaitError, Limits, MAX_FEASIBLE_HALF_ANGLE, half_angle, tol};

/// The push-off that takes a walker from mid-stance speed `wi` to `wt` in one step of
/// half-angle `theta`.
///
/// # Formula
/// With A = √(wᵢ² + 4 sin²(θ/2)) = v⁻ and B = √(wᵢ₊₁² + 4 sin²(θ/2)) the required v⁺,
/// `P(θ) = (B − A cos 2θ) / sin 2θ` (Eqn 5), written
/// `((wᵢ₊₁² − wᵢ²)/(A + B) + 2A sin²θ) / sin 2θ` so that it stays accurate when wᵢ ≈ wᵢ₊₁.
///
/// # Examples
/// ```
/// use compass_gait::gait::required_push_off;
/// // On the steady gait P(θ₀) = P₀ = tan θ₀ · v (Eqn 13).
/// let (w, th): (f64, f64) = (0.37, 0.375);
/// let p0 = th.tan() * (w * w + 4.0 * (th / 2.0).sin().powi(2)).sqrt();
/// assert!((required_push_off(w, w, th) - p0).abs() < 1e-15);
/// ```
#[must_use]
pub fn required_push_off(wi: f64, wt: f64, theta: f64) -> f64 {
    push_off_at(wi, wt, theta)
}

/// The push-off that takes a walker from `wi` to `wt` in one step of half-angle `theta` on
/// `ground`; on level ground `Ok` of [`required_push_off`] (the same bits).
///
/// # Formula
/// With A = √(wᵢ² + 4 sin²((θ − δ)/2)) = v⁻ and B = √(wᵢ₊₁² + 4 sin²((θ + δ)/2)),
/// `P(θ) = (B − A cos 2θ) / sin 2θ = ((wᵢ₊₁² − wᵢ² + 2h)/(A + B) + 2A sin²θ) / sin 2θ`.
///
/// # Errors
/// Off level ground: [`GaitError::InvalidInput`] for θ outside [1e-12, π/2);
/// [`super::Reason::StepTooSteep`] when |δ| ≥ θ.
///
/// # Examples
/// ```
/// use compass_gait::gait::{required_push_off, required_push_off_on, take_step_on, Ground, Limits};
/// let up = Ground::step(0.05).unwrap();
/// let p = required_push_off_on(0.37, 0.37, 0.375, &up).unwrap();
/// // A curb costs push-off; the step lands on the target.
/// assert!(p > required_push_off(0.37, 0.37, 0.375));
/// let s = take_step_on(0.37, 0.375, p, &up, &Limits::NONE).unwrap();
/// assert!((s.next_speed - 0.37).abs() < 1e-15);
/// assert!(required_push_off_on(0.37, 0.37, 0.1, &up).is_err());
/// ```
pub fn required_push_off_on(
    wi: f64,
    wt: f64,
    theta: f64,
    ground: &Ground,
) -> Result<f64, GaitError> {
    if ground.is_level() {
        return Ok(push_off_at(wi, wt, theta));
    }
    let theta = half_angle("half_angle", theta)?;
    let angle = Angle::new(theta);
    let rises = Rises::new(ground, angle).ok_or_else(|| super::step::too_steep(theta, ground))?;
    Ok(push_off_rises(wi, wt, angle, &rises))
}

/// P(θ) on terrain, for θ given by its [`Angle`] and its [`Tilt`].
#[inline]
pub(crate) fn push_off_tilted(wi: f64, wt: f64, angle: Angle, tilt: &Tilt) -> f64 {
    push_off_rises(wi, wt, angle, &Rises::of(tilt))
}

/// P(θ) on terrain from the step's [`Rises`]: `((wᵢ₊₁² − wᵢ² + 2h) + 2A sin²θ (A + B)) /
/// ((A + B) sin 2θ)`, the level form over one division.
#[inline]
pub(crate) fn push_off_rises(wi: f64, wt: f64, angle: Angle, rises: &Rises) -> f64 {
    let a = (wi * wi + rises.before).sqrt();
    let b = (wt * wt + rises.after).sqrt();
    let sin_t = angle.sin();
    let ab = a + b;
    ((wt - wi) * (wt + wi) + 2.0 * rises.rise + 2.0 * a * sin_t * sin_t * ab)
        / (ab * angle.double().0)
}

/// P(θ); at θ = 0 its limit: +∞, −∞ or 0 as wᵢ₊₁ is above, below or equal to wᵢ.
#[inline]
fn push_off_at(wi: f64, wt: f64, theta: f64) -> f64 {
    if theta == 0.0 {
        return if wt > wi {
            f64::INFINITY
        } else if wt < wi {
            f64::NEG_INFINITY
        } else {
            0.0
        };
    }
    push_off_with(wi, wt, Angle::new(theta))
}

/// P(θ) for θ > 0 given by its [`Angle`].
#[inline]
pub(crate) fn push_off_with(wi: f64, wt: f64, angle: Angle) -> f64 {
    let r = angle.rise();
    let a = (wi * wi + r).sqrt();
    let b = (wt * wt + r).sqrt();
    let sin_t = angle.sin();
    let n = (wt - wi) * (wt + wi) / (a + b) + 2.0 * a * sin_t * sin_t;
    n / angle.double().0
}

/// A maximal interval of half-angles over which one step takes wᵢ to wᵢ₊₁ within the limits,
/// and the push-off range needed over it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfAngleInterval {
    /// The smallest θ (at least [`tol::MIN_HALF_ANGLE`], the shortest step the model allows).
    pub min_half_angle: f64,
    /// The largest θ.
    pub max_half_angle: f64,
    /// The least push-off over the interval.
    pub min_push_off: f64,
    /// The largest push-off over the interval (at most 1e6, the model's range: P → ∞ as
    /// θ → 0 when speeding up).
    pub max_push_off: f64,
}

/// P(θ) for one (wᵢ, wᵢ₊₁) on one ground, with the half-angle of its minimum on
/// (0, arccos(2/3)) found once (on level ground there is one only when wᵢ₊₁ > wᵢ), and on
/// terrain the maximum before it, if any, and the shortest step the ground allows.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Family<S> {
    wi: f64,
    wt: f64,
    minimum: Option<f64>,
    /// The ground, as a [`Surface`]: [`Level`] or a run-time [`Ground`].
    surface: S,
    /// Terrain only: a local maximum before the minimum (uphill slopes).
    maximum: Option<f64>,
    /// The shortest half-angle of the family: [`tol::MIN_HALF_ANGLE`] on level ground, else the
    /// shortest step the ground does not make too steep.
    lo: f64,
    /// The turns of a step height's family are not searched yet ([`Self::on_deferred`]).
    deferred: bool,
}

impl Family<Level> {
    /// The family on level ground, every is-level branch compiled away.
    pub(crate) fn new(wi: f64, wt: f64) -> Self {
        Family::on_level(wi, wt, Level)
    }
}

impl Family<Ground> {
    /// The family on `ground`, decided at run time: on level ground the fields of
    /// [`Family::new`], and the same answers (each method's level branch).
    pub(crate) fn on(wi: f64, wt: f64, ground: &Ground) -> Self {
        let mut family = Family::on_deferred(wi, wt, ground);
        family.undefer();
        family
    }

    /// [`Self::on`], but for a step height without searching the minimum yet: enough for
    /// [`Self::levels`] and [`Self::take_step`], which search it only when they need it.
    // Always inlined: out of line, building the family cost the terrain plan about 1 % more
    // instructions than where `on` was one function (`bench/solver_counts.sh`).
    #[inline(always)]
    pub(crate) fn on_deferred(wi: f64, wt: f64, ground: &Ground) -> Self {
        if ground.is_level() {
            return Family::on_level(wi, wt, Ground::LEVEL);
        }
        let mut family = Family {
            wi,
            wt,
            minimum: None,
            surface: *ground,
            maximum: None,
            lo: shortest_step(ground),
            deferred: true,
        };
        if !ground.is_step() {
            family.undefer();
        }
        family
    }
}

impl<S: Surface> Family<S> {
    /// The level family on `surface` (level ground): the minimum found now.
    fn on_level(wi: f64, wt: f64, surface: S) -> Self {
        let mut family = Family {
            wi,
            wt,
            minimum: None,
            surface,
            maximum: None,
            lo: tol::MIN_HALF_ANGLE,
            deferred: false,
        };
        family.minimum = family.find_minimum();
        family
    }

    /// Searches the turns a deferred family has not.
    fn undefer(&mut self) {
        if self.deferred {
            (self.maximum, self.minimum) = self.find_turns();
            self.deferred = false;
        }
    }

    /// The ground the family's steps land on.
    #[inline]
    pub(crate) fn ground(&self) -> &Ground {
        self.surface.ground()
    }

    /// The shortest half-angle of the family (see the field). On level ground the constant
    /// itself, as the turns' fields below: a `Family<Level>` reads none of terrain's fields.
    #[inline]
    pub(crate) fn lo(&self) -> f64 {
        if self.surface.is_level() {
            tol::MIN_HALF_ANGLE
        } else {
            self.lo
        }
    }

    /// Whether the turns are not searched yet (never on level ground: see [`Self::lo`]).
    #[inline]
    fn is_deferred(&self) -> bool {
        !self.surface.is_level() && self.deferred
    }

    /// The step map for a step of this family's start speed and ground.
    pub(crate) fn take_step(
        &self,
        theta: f64,
        p: f64,
        limits: &Limits,
    ) -> Result<super::Step, GaitError> {
        if self.surface.is_level() {
            super::take_step(self.wi, theta, p, limits)
        } else {
            super::take_step_on(self.wi, theta, p, self.ground(), limits)
        }
    }

    /// P(θ); at θ = 0 its limit (level ground), NaN where the ground makes θ too steep.
    pub(crate) fn p(&self, theta: f64) -> f64 {
        if self.surface.is_level() {
            return push_off_at(self.wi, self.wt, theta);
        }
        let angle = Angle::new(theta);
        match Rises::new(self.ground(), angle) {
            Some(rises) => push_off_rises(self.wi, self.wt, angle, &rises),
            None => f64::NAN,
        }
    }

    /// P(θ) and dP/dθ together ([`Self::p`], [`Self::dp`]), off level ground from one tilt.
    pub(crate) fn p_and_dp(&self, theta: f64) -> (f64, f64) {
        if self.surface.is_level() {
            if theta == 0.0 {
                return (self.p(theta), self.dp(theta));
            }
            // One angle for both: the bits of `p` and `dp`, without a second sine and cosine
            // and square roots.
            let (n, dn, sin2, cos2) = self.level_terms(Angle::new(theta));
            return (n / sin2, (dn * sin2 - n * 2.0 * cos2) / (sin2 * sin2));
        }
        let angle = Angle::new(theta);
        let Some(t) = Tilt::new(self.ground(), angle) else {
            return (f64::NAN, f64::NAN);
        };
        let (n, sign) = self.numerator_and_slope_sign(angle, &t);
        let sin2 = angle.double().0;
        (n / sin2, sign / (sin2 * sin2))
    }

    /// A function with the sign of dP/dθ off level ground, for root finding only: the
    /// derivative's numerator `N′S − NS′` ([`Self::slope_sign_tilted`]) times the positive
    /// A B (A + B) (and S² r, S = 2 sin θ, r = S cos δ, for a step height), which clears
    /// every division. Near the steep limit (see [`Rises::new`]) it is the unscaled form.
    fn turn_sign(&self, theta: f64) -> f64 {
        let (wi, wt) = (self.wi, self.wt);
        let angle = Angle::new(theta);
        let (sin2, cos2) = angle.double();
        let (sin_t, cos_t) = (angle.sin(), angle.cos());
        let dw = (wt - wi) * (wt + wi);
        match (self.ground().step_height(), self.ground().is_step()) {
            (Some(h), true) => {
                let big_s = 2.0 * sin_t;
                if !(h.abs() < 0.5 * big_s * big_s) {
                    return f64::NAN;
                }
                let r = ((big_s - h) * (big_s + h)).sqrt();
                let one_minus_cos = h * h / (big_s * (big_s + r));
                let base = angle.rise() + 2.0 * cos_t * one_minus_cos;
                let (before, after) = (base - h, base + h);
                let sr = big_s * r;
                if !(before.min(after) > tol::RISE_CONDITIONED * h.abs()) {
                    // Near the steep limit: the half-angle form, scaled alike (continuous for
                    // the root finder).
                    let Some(t) = Tilt::new(self.ground(), angle) else {
                        return f64::NAN;
                    };
                    let a = (wi * wi + t.before.rise()).sqrt();
                    let b = (wt * wt + t.after.rise()).sqrt();
                    let sign = self.numerator_and_slope_sign(angle, &t).1;
                    return sign * a * b * (a + b) * big_s * sr;
                }
                let a = (wi * wi + before).sqrt();
                let b = (wt * wt + after).sqrt();
                let ab = a + b;
                let hc = h * cos_t;
                // S sin(θ ± δ) = S r/2 ± h cos θ; S r (1 ± δ′) = S r ∓ 2 h cos θ.
                let db = a * (0.5 * sr + hc) * (sr - 2.0 * hc);
                let da = b * (0.5 * sr - hc) * (sr + 2.0 * hc);
                let n_ab = dw + 2.0 * h + 2.0 * a * sin_t * sin_t * ab;
                let dn = db - da * cos2 + 2.0 * a * a * b * sin2 * big_s * sr;
                dn * ab * sin2 - n_ab * a * b * 2.0 * cos2 * big_s * sr
            }
            _ => {
                let Some(t) = Tilt::new(self.ground(), angle) else {
                    return f64::NAN;
                };
                let a = (wi * wi + t.before.rise()).sqrt();
                let b = (wt * wt + t.after.rise()).sqrt();
                let ab = a + b;
                let n_ab = dw + 2.0 * t.rise + 2.0 * a * sin_t * sin_t * ab;
                let dn = a * t.after.sin() - b * t.before.sin() * cos2 + 2.0 * a * a * b * sin2;
                dn * ab * sin2 - n_ab * a * b * 2.0 * cos2
            }
        }
    }

    /// The sign of dP/dθ on terrain (NaN where too steep): `N′S − NS′` for P = N/S, with
    /// dA/dθ = sin(θ − δ)(1 − δ′)/A, dB/dθ = sin(θ + δ)(1 + δ′)/B and δ′ = −tan δ cot θ for a
    /// step height (sin δ = h/(2 sin θ)), 0 on a slope.
    fn slope_sign_tilted(&self, theta: f64) -> f64 {
        let angle = Angle::new(theta);
        let Some(t) = Tilt::new(self.ground(), angle) else {
            return f64::NAN;
        };
        self.numerator_and_slope_sign(angle, &t).1
    }

    /// N = P sin 2θ and the numerator of dP/dθ ([`Self::slope_sign_tilted`]) at a known tilt.
    fn numerator_and_slope_sign(&self, angle: Angle, t: &Tilt) -> (f64, f64) {
        let (wi, wt) = (self.wi, self.wt);
        let a = (wi * wi + t.before.rise()).sqrt();
        let b = (wt * wt + t.after.rise()).sqrt();
        let (sin_t, cos_t) = (angle.sin(), angle.cos());
        let (sin2, cos2) = angle.double();
        let n = ((wt - wi) * (wt + wi) + 2.0 * t.rise) / (a + b) + 2.0 * a * sin_t * sin_t;
        let d_delta = if self.ground().is_step() {
            -t.sin_delta * cos_t / (t.cos_delta * sin_t)
        } else {
            0.0
        };
        let da = t.before.sin() * (1.0 - d_delta) / a;
        let db = t.after.sin() * (1.0 + d_delta) / b;
        let dn = db - da * cos2 + 2.0 * a * sin2;
        (n, dn * sin2 - n * 2.0 * cos2)
    }

    /// The maximum and minimum of P on (lo, arccos(2/3)) off level ground. For a step height
    /// one bracketed root of the slope (P is increasing, or falls to one minimum); on a slope
    /// a scan of the slope's sign, log-spaced from the shortest step, and a root per change.
    fn find_turns(&self) -> (Option<f64>, Option<f64>) {
        let (lo, hi) = (self.lo, MAX_FEASIBLE_HALF_ANGLE);
        if !(lo < hi) {
            return (None, None);
        }
        if self.ground().is_step()
            && let Some(h) = self.ground().step_height()
        {
            return (None, self.step_minimum(|t| self.turn_sign(t), lo, hi, h));
        }
        if self.rises_on_slope(lo, hi) {
            return (None, None);
        }
        self.scan_turns(lo, hi)
    }

    /// The turns of P on (lo, hi) on a slope, from the slope's sign: a bracket when it falls
    /// from the shortest step, else a scan ([`Self::find_turns`]).
    fn scan_turns(&self, lo: f64, hi: f64) -> (Option<f64>, Option<f64>) {
        let g = |t: f64| self.turn_sign(t);
        let (g_lo, g_hi) = (g(lo), g(hi));
        // A slope falling from the shortest step: at most one turn, a minimum (the shapes of
        // the module doc), bracketed by the ends.
        if g_lo < 0.0 {
            if g_hi > 0.0 {
                return (None, brent_with(g, lo, g_lo, hi, g_hi).ok());
            }
            return (None, None);
        }
        // Rising from the shortest step on a slope: a maximum, then maybe a minimum.
        let n = tol::TERRAIN_SCAN_POINTS;
        // lo + (hi − lo) · 10^(−7 (1 − k/n)), a geometric sequence.
        let ratio = 10f64.powf(7.0 / n as f64);
        let mut offset = (hi - lo) * 1e-7;
        let (mut maximum, mut minimum) = (None, None);
        let mut prev = (lo, g_lo);
        for k in 0..=n {
            let t = if k == n { hi } else { lo + offset };
            offset *= ratio;
            let cur = (t, if k == n { g_hi } else { g(t) });
            if prev.1.is_finite()
                && cur.1.is_finite()
                && prev.1.signum() != cur.1.signum()
                && let Ok(r) = brent_with(g, prev.0, prev.1, cur.0, cur.1)
            {
                if prev.1 > 0.0 {
                    maximum.get_or_insert(r);
                } else {
                    minimum = Some(r);
                }
            }
            prev = cur;
        }
        // A maximum after the minimum would make a third piece the shape rules out (the
        // property tests check the shape); keep the pieces consistent if it ever happens.
        if let (Some(mx), Some(mn)) = (maximum, minimum)
            && mx > mn
        {
            maximum = None;
        }
        (maximum, minimum)
    }

    /// Whether P is proved increasing on [lo, hi] on a slope γ, for wᵢ₊₁ ≤ wᵢ (the steady
    /// family, wᵢ₊₁ = wᵢ, among them), so that it has no turn there and the scan is not needed.
    ///
    /// On a slope δ = γ and h = 2 sin θ sin γ, so with Δ₀ = wᵢ₊₁² − wᵢ² and s = 2 sin γ,
    /// `P = Δ₀ / ((A + B) sin 2θ) + s / ((A + B) cos θ) + A tan θ`. For θ in [a, b] with
    /// |γ| ≤ a and b + |γ| < π/2, A and B increase (A′ = sin(θ − γ)/A, B′ = sin(θ + γ)/B are
    /// at least 0, and at most sin(b ∓ γ)/A(a), B(a)), and each term's derivative has a lower
    /// bound from the ends alone:
    /// - (A tan θ)′ = A′ tan θ + A / cos²θ ≥ A(a) / cos²a;
    /// - (s / g)′ = −s g′ / g² with g = (A + B) cos θ and g′ = (A′ + B′) cos θ − (A + B) sin θ:
    ///   uphill g′ is at most G = (sin(b − γ)/A(a) + sin(b + γ)/B(a)) cos a − (A(a) + B(a)) sin a
    ///   and g at least (A(a) + B(a)) cos b, so the term's derivative is at least
    ///   −s max(G, 0) / ((A(a) + B(a)) cos b)²; downhill at least
    ///   −|s| sin b / ((A(a) + B(a)) cos²b);
    /// - (Δ₀ / q)′ = |Δ₀| q′ / q² with q = (A + B) sin 2θ and q′ ≥ 2 (A + B) cos 2θ: at least 0
    ///   where cos 2b ≥ 0, else at least 2 |Δ₀| cos 2b / ((A(a) + B(a)) sin²2b) (q′ is negative
    ///   only past π/4, where cos 2θ ≥ cos 2b and sin 2θ ≥ sin 2b).
    ///
    /// Where their sum ([`SlopeBound::on`]) is positive by more than rounding could move it, P
    /// rises on [a, b]. The range is taken in thirds; an interval where the sum is not positive
    /// is halved, up to [`PROOF_INTERVALS`] bounds in all, and then the proof gives up (false:
    /// the scan decides, as before). Where it succeeds the slope's sign is positive everywhere,
    /// so the scan would have found no change of sign and no turn: the answer is the scan's,
    /// for a few bounds instead of 50 signs.
    fn rises_on_slope(&self, lo: f64, hi: f64) -> bool {
        let Some(gamma) = self.ground().slope_angle() else {
            return false;
        };
        let g = gamma.abs();
        if !(self.wt <= self.wi && gamma != 0.0 && lo >= g && lo < hi && hi + g < FRAC_PI_2) {
            return false;
        }
        let Some(bound) = SlopeBound::new(self) else {
            return false;
        };
        let rises = |a: f64, b: f64| {
            let (sum, size) = bound.on(a, b);
            sum > PROOF_MARGIN * size
        };
        // Three equal thirds to start with: the whole range's bound holds only on gentle
        // slopes, and thirds hold on the bench's gait (3 bounds where halving took 5).
        let mut pending = [(0.0, 0.0); PROOF_INTERVALS];
        let third = (hi - lo) / 3.0;
        pending[..3].copy_from_slice(&[
            (lo + 2.0 * third, hi),
            (lo + third, lo + 2.0 * third),
            (lo, lo + third),
        ]);
        let (mut queued, mut bounds) = (3, 0);
        while queued > 0 {
            queued -= 1;
            let (a, b) = pending[queued];
            bounds += 1;
            if rises(a, b) {
                continue;
            }
            if bounds + queued + 2 > PROOF_INTERVALS {
                return false;
            }
            let mid = 0.5 * (a + b);
            pending[queued] = (mid, b);
            pending[queued + 1] = (a, mid);
            queued += 2;
        }
        true
    }

    /// The minimum of P on (lo, hi) for a step height `h`, when P has one: P is increasing, or
    /// falls from the shortest step to one minimum and rises (the module doc), so a minimum
    /// exists exactly when the slope's sign goes from − at `lo` to + before `hi`.
    ///
    /// With Δ = wᵢ₊₁² − wᵢ² + 2h > 0, for small θ P ≈ Δ / (2θ (wᵢ + wᵢ₊₁)) + wᵢ θ, least at
    /// θ* = √(Δ / (2 wᵢ (wᵢ + wᵢ₊₁))) (with Δ ≤ 0 there is no estimate, and the whole range
    /// is the bracket). The minimum lies near θ*, at moderate speeds mostly between half of it
    /// and θ* (a third of it for slow walkers onto high steps, where A and B are not near wᵢ
    /// and wᵢ₊₁; above θ* for fast ones onto very high steps), so the slope's sign at 0.6 θ*
    /// and at θ* first narrows the bracket, and where a probe misses, the part of the range it
    /// leaves is the bracket. The slope's sign grows by orders of magnitude along θ, so
    /// Brent's first secant steps from the whole range land next to the shortest step; the
    /// narrowed bracket saves a few evaluations where θ* is close, and costs up to two where P
    /// has no minimum and keeps falling (the unit test counts both on a grid). The root can
    /// differ from the whole-range one in its last bits: another bracket about a slope that is
    /// flat to rounding there.
    ///
    /// `g` is the slope's sign ([`Self::turn_sign`]; a test counts its evaluations).
    fn step_minimum(&self, g: impl Fn(f64) -> f64, lo: f64, hi: f64, h: f64) -> Option<f64> {
        let guess = self.step_minimum_estimate(h);
        minimum_from_probes(g, lo, hi, [0.6 * guess, guess])
    }

    /// θ* = √(Δ / (2 wᵢ (wᵢ + wᵢ₊₁))), Δ = wᵢ₊₁² − wᵢ² + 2h: where the small-angle form of P
    /// onto a step of height `h` is least ([`Self::step_minimum`]); NaN when Δ < 0.
    fn step_minimum_estimate(&self, h: f64) -> f64 {
        let (wi, wt) = (self.wi, self.wt);
        (((wt - wi) * (wt + wi) + 2.0 * h) / (2.0 * wi * (wi + wt))).sqrt()
    }

    /// A function with the sign of dP/dθ: `N′S − NS′` for P = N/S.
    fn slope_sign(&self, theta: f64) -> f64 {
        if !self.surface.is_level() {
            return self.slope_sign_tilted(theta);
        }
        let (n, dn, sin2, cos2) = self.level_terms(Angle::new(theta));
        dn * sin2 - n * 2.0 * cos2
    }

    /// On level ground, P's numerator N (P = N / sin 2θ, as [`push_off_with`] writes it), its
    /// derivative N′, and (sin 2θ, cos 2θ).
    #[inline]
    fn level_terms(&self, angle: Angle) -> (f64, f64, f64, f64) {
        let (wi, wt) = (self.wi, self.wt);
        let r = angle.rise();
        let a = (wi * wi + r).sqrt();
        let b = (wt * wt + r).sqrt();
        let sin_t = angle.sin();
        let (sin2, cos2) = angle.double();
        let n = (wt - wi) * (wt + wi) / (a + b) + 2.0 * a * sin_t * sin_t;
        // dA/dθ = sin θ / A, dB/dθ = sin θ / B.
        let dn = sin_t / b - sin_t / a * cos2 + 2.0 * a * sin2;
        (n, dn, sin2, cos2)
    }

    /// dP/dθ.
    pub(crate) fn dp(&self, theta: f64) -> f64 {
        let s = Angle::new(theta).double().0;
        self.slope_sign(theta) / (s * s)
    }

    /// The half-angle of P's minimum on (0, arccos(2/3)), when it has one.
    fn find_minimum(&self) -> Option<f64> {
        if self.wt <= self.wi {
            return None;
        }
        let hi = MAX_FEASIBLE_HALF_ANGLE;
        let g = |t: f64| self.slope_sign(t);
        let mut lo = hi * 1e-9;
        // P falls from +∞ near 0; step down until the slope shows it (the minimum sits at
        // θ ~ √(wᵢ₊₁ − wᵢ), so only a hair's difference needs more than one step).
        while g(lo) >= 0.0 && lo > 1e-290 {
            lo *= 1e-6;
        }
        let (g_lo, g_hi) = (g(lo), g(hi));
        if !(g_lo < 0.0 && g_hi > 0.0) {
            return None;
        }
        brent_with(g, lo, g_lo, hi, g_hi).ok()
    }

    /// The half-angle of P's minimum, when it lies in (lo, hi).
    pub(crate) fn critical(&self, lo: f64, hi: f64) -> Option<f64> {
        debug_assert!(
            !self.is_deferred(),
            "the turns of a deferred family are unknown"
        );
        self.minimum.filter(|&c| lo < c && c < hi)
    }

    /// Splits [lo, hi] at P's minimum (and, on terrain, the maximum before it) into pieces on
    /// which P is monotone.
    pub(crate) fn monotone_pieces(&self, lo: f64, hi: f64) -> Vec<(f64, f64)> {
        debug_assert!(
            !self.is_deferred(),
            "the turns of a deferred family are unknown"
        );
        let top = if self.surface.is_level() {
            None
        } else {
            self.maximum.filter(|&c| lo < c && c < hi)
        };
        match (top, self.critical(lo, hi)) {
            (None, Some(c)) => vec![(lo, c), (c, hi)],
            (None, None) => vec![(lo, hi)],
            (Some(m), Some(c)) => vec![(lo, m), (m, c), (c, hi)],
            (Some(m), None) => vec![(lo, m), (m, hi)],
        }
    }

    /// The θ in the monotone piece [a, b] where P(θ) = level, if any.
    pub(crate) fn level_in(&self, a: f64, b: f64, level: f64) -> Option<f64> {
        let (fa, fb) = (self.p(a) - level, self.p(b) - level);
        self.level_in_with(a, fa, b, fb, level)
    }

    /// [`Self::level_in`] with P − level already known at both ends.
    fn level_in_with(&self, a: f64, fa: f64, b: f64, fb: f64, level: f64) -> Option<f64> {
        let f = |t: f64| self.p(t) - level;
        if fa == 0.0 {
            return Some(a);
        }
        if fb == 0.0 {
            return Some(b);
        }
        if fa.signum() == fb.signum() || fa.is_nan() || fb.is_nan() {
            return None;
        }
        // A large level on the falling branch near θ = 0, where P ≈ (wᵢ₊₁ − wᵢ)/(2θ): a
        // hyperbola over many decades, which costs Brent dozens of halvings on [a, b]. Its
        // approximate root brackets the root within a factor 2 (checked before use).
        let guess = (self.wt - self.wi) / (2.0 * level);
        if level > 0.0 && guess > a && guess < b {
            let (lo, hi) = ((0.5 * guess).max(a), (2.0 * guess).min(b));
            let (f_lo, f_hi) = (f(lo), f(hi));
            if f_lo.signum() == fa.signum() && f_hi.signum() == fb.signum() {
                return brent_with(f, lo, f_lo, hi, f_hi).ok();
            }
        }
        brent_with(f, a, fa, b, fb).ok()
    }

    /// Every θ in [1e-12, hi] (on terrain [shortest step, hi]) with P(θ) = level.
    pub(crate) fn levels(&self, hi: f64, level: f64) -> Vec<f64> {
        if self.is_deferred() {
            // A step height's P is increasing or U-shaped: with the level between its values
            // at the ends it is crossed once, and the minimum is not needed to find where.
            let (fa, fb) = (self.p(self.lo()) - level, self.p(hi) - level);
            if fa * fb < 0.0 {
                return self
                    .level_in_with(self.lo(), fa, hi, fb, level)
                    .into_iter()
                    .filter(|&t| t > 0.0)
                    .collect();
            }
            let mut family = *self;
            family.undefer();
            return family.levels(hi, level);
        }
        self.monotone_pieces(self.lo(), hi)
            .into_iter()
            .filter_map(|(a, b)| self.level_in(a, b, level))
            .filter(|&t| t > 0.0)
            .collect()
    }

    /// The largest θ at which both margins (Eqns 3 and 7) are at least `required`, in closed
    /// form: `3 cos θ − 2 − max(wᵢ, wᵢ₊₁)² = required`. `None` when no θ > 0 satisfies it.
    /// On terrain the smaller of the two bounds of [`Self::force_bounds`].
    pub(crate) fn force_bound(&self, required: f64) -> Option<f64> {
        if self.surface.is_level() {
            return force_bound(self.wi.max(self.wt), required);
        }
        match self.force_bounds(required) {
            (Some(a), Some(b)) => Some(a.min(b)),
            _ => None,
        }
    }

    /// On terrain, the largest θ at which the margin before heel-strike (Eqn 3 at θ − δ, from
    /// wᵢ) and the one after (Eqn 7 at θ + δ, landing on wᵢ₊₁) are at least `required`, each in
    /// closed form and above the shortest step; `None` for a margin no admissible step keeps.
    ///
    /// `cos(θ − δ) − v⁻² = 1 − 6 sin²((θ−δ)/2) − wᵢ² = F` fixes φ = θ − δ; the other stance
    /// angle ψ = θ + δ follows from cos φ − cos ψ = h, i.e. sin²(ψ/2) = sin²(φ/2) + h/2 (on a
    /// slope ψ = φ + 2γ), and θ = (φ + ψ)/2. Likewise from ψ for the margin after.
    pub(crate) fn force_bounds(&self, required: f64) -> (Option<f64>, Option<f64>) {
        let floor = required + tol::MARGIN_SLACK;
        let s_sq = |w: f64| (1.0 - w * w - floor) / 6.0;
        let (before, after) = (s_sq(self.wi), s_sq(self.wt));
        let half = |x: f64| (x.sqrt().min(1.0)).asin();
        let (b, a) = match (self.ground().step_height(), self.ground().slope_angle()) {
            (Some(h), _) => (
                (before > 0.0 && before + 0.5 * h >= 0.0)
                    .then(|| half(before) + half(before + 0.5 * h)),
                (after > 0.0 && after - 0.5 * h >= 0.0)
                    .then(|| half(after - 0.5 * h) + half(after)),
            ),
            (None, Some(g)) => (
                (before > 0.0).then(|| 2.0 * half(before) + g),
                (after > 0.0).then(|| 2.0 * half(after) - g),
            ),
            (None, None) => (None, None),
        };
        let keep = |t: f64| (t > self.lo()).then_some(t.min(MAX_FEASIBLE_HALF_ANGLE));
        (b.and_then(keep), a.and_then(keep))
    }

    /// The half-angle range [lo, hi] that the limits and the force margins allow, before the
    /// push-off bounds are applied; `None` when it is empty.
    pub(crate) fn admissible_range(&self, limits: &Limits) -> Option<(f64, f64)> {
        let bound = self.force_bound(limits.required_margin())?;
        let (lo, hi) = limits.half_angle_range();
        let (lo, hi) = (lo.max(self.lo()), hi.min(bound));
        (hi > lo).then_some((lo, hi))
    }

    /// The maximal intervals of θ in [lo, hi] where `0 ≤ P(θ) ≤ p_max` (and P ≤ 1e6, the
    /// model's range), with the push-off range over each.
    pub(crate) fn band_intervals(
        &self,
        lo: f64,
        hi: f64,
        p_max: Option<f64>,
    ) -> Vec<HalfAngleInterval> {
        // take_step refuses |P| > 1e6: the band never reaches past it.
        let top = p_max.unwrap_or(f64::INFINITY).min(tol::INPUT_CEILING);
        let mut out: Vec<HalfAngleInterval> = Vec::with_capacity(2);
        for (a, b) in self.monotone_pieces(lo, hi) {
            let (pa, pb) = (self.p(a), self.p(b));
            let increasing = pb >= pa;
            let (p_low_end, p_high_end) = if increasing { (pa, pb) } else { (pb, pa) };
            if p_high_end < 0.0 || p_low_end > top {
                continue;
            }
            // The θ where P enters the band [0, top] and where it leaves it. A crossing that
            // must exist but is not found leaves the piece out: never report steps off the band.
            let at_zero = if p_low_end < 0.0 {
                self.level_in(a, b, 0.0)
            } else {
                Some(f64::NAN)
            };
            let at_top = if p_high_end > top {
                self.level_in(a, b, top)
            } else {
                Some(f64::NAN)
            };
            let (Some(at_zero), Some(at_top)) = (at_zero, at_top) else {
                continue;
            };
            let (enter, leave) = if increasing {
                (at_zero, at_top)
            } else {
                (at_top, at_zero)
            };
            let s = if enter.is_nan() { a } else { enter };
            let e = if leave.is_nan() { b } else { leave };
            if !(e >= s && e > 0.0) {
                continue;
            }
            let (ps, pe) = (snap(self.p(s), top), snap(self.p(e), top));
            // Squeezed against θ = 0 (a max_half_angle of 5e-324, say), P(θ) overflows at
            // both ends: no finite push-off works there.
            if !ps.min(pe).is_finite() {
                continue;
            }
            let interval = HalfAngleInterval {
                min_half_angle: s,
                max_half_angle: e,
                min_push_off: ps.min(pe),
                max_push_off: ps.max(pe),
            };
            match out.last_mut() {
                // Two pieces that meet at the minimum form one interval.
                Some(prev) if prev.max_half_angle == s => {
                    prev.max_half_angle = e;
                    prev.min_push_off = prev.min_push_off.min(interval.min_push_off);
                    prev.max_push_off = prev.max_push_off.max(interval.max_push_off);
                }
                _ => out.push(interval),
            }
        }
        out
    }

    /// The feasible intervals for the limits: [`Self::admissible_range`] cut to the push-off band.
    pub(crate) fn feasible_intervals(&self, limits: &Limits) -> Vec<HalfAngleInterval> {
        match self.admissible_range(limits) {
            Some((lo, hi)) => self.band_intervals(lo, hi, limits.max_push_off()),
            None => Vec::new(),
        }
    }
}

/// The root of `g` (the sign of P's slope) on (lo, hi) where it goes from − at `lo` to +, the
/// bracket first narrowed by `g` at the `probes` (increasing; those outside (lo, hi) skipped);
/// `None` when `g` is not negative at `lo` or not positive at `hi` (and no probe is).
fn minimum_from_probes(g: impl Fn(f64) -> f64, lo: f64, hi: f64, probes: [f64; 2]) -> Option<f64> {
    let g_lo = g(lo);
    if !(g_lo < 0.0) {
        return None;
    }
    let (mut a, mut g_a) = (lo, g_lo);
    for probe in probes {
        if !(probe > a && probe < hi) {
            continue;
        }
        let g_p = g(probe);
        if g_p > 0.0 {
            return brent_with(g, a, g_a, probe, g_p).ok();
        }
        if g_p == 0.0 {
            return Some(probe);
        }
        if g_p.is_nan() {
            // Undefined at the probe: the rest of the range, as without one.
            break;
        }
        (a, g_a) = (probe, g_p);
    }
    let g_hi = g(hi);
    if !(g_hi > 0.0) {
        return None;
    }
    brent_with(g, a, g_a, hi, g_hi).ok()
}

/// The shortest half-angle at least [`tol::MIN_HALF_ANGLE`] that `ground` does not make too
/// steep ([`Ground::min_half_angle`] nudged up until the step's own test passes).
pub(crate) fn shortest_step(ground: &Ground) -> f64 {
    let mut t = ground.min_half_angle().max(tol::MIN_HALF_ANGLE);
    for _ in 0..64 {
        if Tilt::new(ground, Angle::new(t)).is_some() {
            return t;
        }
        t = (t * (1.0 + 4.0 * f64::EPSILON)).max(t + f64::MIN_POSITIVE);
    }
    t
}

/// The lower bound of dP/dθ on an interval of a slope's family ([`Family::rises_on_slope`]
/// has its derivation), with what it needs of the family and the slope computed once.
struct SlopeBound {
    wi: f64,
    wt: f64,
    /// Δ₀ = wᵢ₊₁² − wᵢ².
    dw: f64,
    /// 2 sin γ.
    s: f64,
    sin_g: f64,
    cos_g: f64,
    /// sin(γ/2), cos(γ/2): the slope's own.
    sin_hg: f64,
    cos_hg: f64,
}

impl SlopeBound {
    /// `None` off a slope.
    fn new<S: Surface>(family: &Family<S>) -> Option<Self> {
        let (sin_hg, cos_hg) = family.ground().slope_half_angle()?;
        let (wi, wt) = (family.wi, family.wt);
        let sin_g = 2.0 * sin_hg * cos_hg;
        Some(SlopeBound {
            wi,
            wt,
            dw: (wt - wi) * (wt + wi),
            s: 2.0 * sin_g,
            sin_g,
            cos_g: Tilt::cos_slope(family.ground()),
            sin_hg,
            cos_hg,
        })
    }

    /// The lower bound of dP/dθ on [a, b] (the sum of the three terms' bounds), and the sum of
    /// their sizes (for the rounding margin).
    fn on(&self, a: f64, b: f64) -> (f64, f64) {
        let [tan_term, slope_term, speed_term] = self.terms(a, b);
        (
            tan_term + slope_term + speed_term,
            tan_term - slope_term - speed_term,
        )
    }

    /// The lower bounds on [a, b] of the derivatives of A tan θ, s / ((A + B) cos θ) and
    /// Δ₀ / ((A + B) sin 2θ), in that order (the first positive, the others at most 0). Two
    /// `sin_cos`, the other angles from them and the slope's, each to a few ulps.
    fn terms(&self, a: f64, b: f64) -> [f64; 3] {
        let Self {
            wi,
            wt,
            dw,
            s,
            sin_g,
            cos_g,
            sin_hg,
            cos_hg,
        } = *self;
        let (sin_ha, cos_ha) = (0.5 * a).sin_cos();
        let below = sin_ha * cos_hg - cos_ha * sin_hg;
        let above = sin_ha * cos_hg + cos_ha * sin_hg;
        let big_a = (wi * wi + 4.0 * below * below).sqrt();
        let big_b = (wt * wt + 4.0 * above * above).sqrt();
        let ab = big_a + big_b;
        let (sin_a, cos_a) = (2.0 * sin_ha * cos_ha, 1.0 - 2.0 * sin_ha * sin_ha);
        let (sin_b, cos_b) = b.sin_cos();
        let tan_term = big_a / (cos_a * cos_a);
        let slope_term = if s > 0.0 {
            let (sin_bm, sin_bp) = (sin_b * cos_g - cos_b * sin_g, sin_b * cos_g + cos_b * sin_g);
            let rising = (sin_bm / big_a + sin_bp / big_b) * cos_a - ab * sin_a;
            -s * rising.max(0.0) / (ab * ab * cos_b * cos_b)
        } else {
            s * sin_b / (ab * cos_b * cos_b)
        };
        let cos2b = (cos_b - sin_b) * (cos_b + sin_b);
        let speed_term = if dw < 0.0 && cos2b < 0.0 {
            let sin2b = 2.0 * sin_b * cos_b;
            -2.0 * dw * cos2b / (ab * sin2b * sin2b)
        } else {
            0.0
        };
        [tan_term, slope_term, speed_term]
    }
}

/// The most interval bounds [`Family::rises_on_slope`] takes before it leaves the turns to the
/// scan (each costs about what two of the scan's 50 signs do).
const PROOF_INTERVALS: usize = 12;

/// How far above rounding [`Family::rises_on_slope`] wants its lower bound of dP/dθ: relative
/// to the size of its terms, each computed to a few ulps.
const PROOF_MARGIN: f64 = 1e-9;

/// The largest θ at which a step whose faster mid-stance speed is `w` keeps both margins at
/// least `required` (see [`Family::force_bound`]).
pub(crate) fn force_bound(w: f64, required: f64) -> Option<f64> {
    // 1 − 6 sin²(θ/2) − w² = F  ⇔  sin(θ/2) = √((1 − w² − F)/6).
    let s_sq = (1.0 - w * w - (required + tol::MARGIN_SLACK)) / 6.0;
    if !(s_sq > 0.0) {
        return None;
    }
    let theta = 2.0 * s_sq.sqrt().min(1.0).asin();
    (theta >= tol::MIN_HALF_ANGLE).then_some(theta.min(MAX_FEASIBLE_HALF_ANGLE))
}

/// A push-off on a band edge (0 or `top`) up to rounding is put on the edge.
pub(crate) fn snap(p: f64, top: f64) -> f64 {
    if p.abs() < tol::PUSH_OFF_SNAP {
        0.0
    } else if top.is_finite() && (p - top).abs() <= top * tol::PUSH_OFF_SNAP + tol::PUSH_OFF_SNAP {
        top
    } else {
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::step::margin;

    #[test]
    fn on_level_ground_p_and_dp_together_are_p_and_dp_to_the_bit() {
        let speeds = [0.0, 1e-9, 0.05, 0.3, 0.369, 0.37, 0.371, 0.6, 0.95];
        let mut checked = 0;
        for &wi in &speeds {
            for &wt in &speeds {
                let f = Family::new(wi, wt);
                for k in 0..=200 {
                    let theta = MAX_FEASIBLE_HALF_ANGLE * f64::from(k) / 200.0;
                    for t in [theta, theta * 1e-7] {
                        let (p, dp) = f.p_and_dp(t);
                        assert_eq!(p.to_bits(), f.p(t).to_bits(), "P, {wi} {wt} {t}");
                        assert_eq!(dp.to_bits(), f.dp(t).to_bits(), "dP, {wi} {wt} {t}");
                        checked += 1;
                    }
                }
            }
        }
        assert_eq!(checked, 81 * 201 * 2);
    }

    #[test]
    fn a_run_time_level_ground_family_is_the_compiled_level_family_to_the_bit() {
        let speeds = [0.0, 1e-9, 0.05, 0.3, 0.369, 0.37, 0.371, 0.6, 0.95];
        let limits = [
            Limits::NONE,
            Limits {
                max_push_off: Some(0.2),
                min_ground_force: Some(0.1),
                ..Limits::NONE
            },
        ];
        let bits = |x: Option<f64>| x.map(f64::to_bits);
        let interval_bits = |i: &HalfAngleInterval| {
            [
                i.min_half_angle,
                i.max_half_angle,
                i.min_push_off,
                i.max_push_off,
            ]
            .map(f64::to_bits)
        };
        for &wi in &speeds {
            for &wt in &speeds {
                let (level, run_time) = (Family::new(wi, wt), Family::on(wi, wt, &Ground::LEVEL));
                let deferred = Family::on_deferred(wi, wt, &Ground::LEVEL);
                assert!(run_time.ground().is_level() && deferred.ground().is_level());
                assert_eq!(bits(level.minimum), bits(run_time.minimum), "{wi} → {wt}");
                assert_eq!(bits(level.minimum), bits(deferred.minimum), "{wi} → {wt}");
                for f in [&run_time, &deferred] {
                    assert_eq!(level.lo().to_bits(), f.lo().to_bits());
                }
                for required in [0.0, 0.3] {
                    let (a, b) = (level.force_bound(required), run_time.force_bound(required));
                    assert_eq!(bits(a), bits(b), "{wi} → {wt}, F ≥ {required}");
                }
                let whole = (0.0, MAX_FEASIBLE_HALF_ANGLE);
                assert_eq!(
                    format!("{:?}", level.monotone_pieces(whole.0, whole.1)),
                    format!("{:?}", run_time.monotone_pieces(whole.0, whole.1)),
                    "{wi} → {wt}"
                );
                for k in 0..=100 {
                    let theta = MAX_FEASIBLE_HALF_ANGLE * f64::from(k) / 100.0;
                    for t in [theta, theta * 1e-7] {
                        let ((p, dp), (q, dq)) = (level.p_and_dp(t), run_time.p_and_dp(t));
                        assert_eq!(
                            [p, dp, level.p(t), level.dp(t)].map(f64::to_bits),
                            [q, dq, run_time.p(t), run_time.dp(t)].map(f64::to_bits),
                            "θ = {t}"
                        );
                        // Debug prints each f64 so that it reads back to the same bits.
                        assert_eq!(
                            format!("{:?}", level.take_step(t, p, &limits[0])),
                            format!("{:?}", run_time.take_step(t, p, &limits[0])),
                            "θ = {t}, P = {p}"
                        );
                    }
                }
                for level_p in [-0.1, 0.0, 0.05, 0.2] {
                    let a = level.levels(1.0, level_p);
                    for b in [run_time.levels(1.0, level_p), deferred.levels(1.0, level_p)] {
                        assert_eq!(a.len(), b.len(), "{wi} → {wt}, P = {level_p}");
                        for (x, y) in a.iter().zip(&b) {
                            assert_eq!(x.to_bits(), y.to_bits(), "{wi} → {wt}, P = {level_p}");
                        }
                    }
                }
                for l in &limits {
                    let (a, b) = (level.feasible_intervals(l), run_time.feasible_intervals(l));
                    assert_eq!(a.len(), b.len(), "{wi} → {wt}");
                    for (x, y) in a.iter().zip(&b) {
                        assert_eq!(interval_bits(x), interval_bits(y), "{wi} → {wt}");
                    }
                }
            }
        }
    }

    #[test]
    fn p_is_monotone_on_each_piece() {
        for &(wi, wt) in &[
            (0.2, 0.6),
            (0.6, 0.2),
            (0.37, 0.37),
            (0.05, 0.9),
            (0.369, 0.371),
        ] {
            let f = Family::new(wi, wt);
            for (a, b) in f.monotone_pieces(0.0, MAX_FEASIBLE_HALF_ANGLE) {
                let n = 400;
                let ps: Vec<f64> = (1..n)
                    .map(|k| f.p(a + (b - a) * f64::from(k) / f64::from(n)))
                    .collect();
                let up = ps.windows(2).all(|w| w[1] >= w[0] - 1e-12);
                let down = ps.windows(2).all(|w| w[1] <= w[0] + 1e-12);
                assert!(
                    up || down,
                    "P not monotone on ({a}, {b}) for wi={wi}, wt={wt}"
                );
            }
        }
    }

    #[test]
    fn the_band_intervals_hold_exactly_the_band() {
        let f = Family::new(0.3, 0.5);
        let limits = Limits::new(Some(0.6), None, None, None).unwrap();
        let intervals = f.feasible_intervals(&limits);
        assert!(!intervals.is_empty());
        for i in &intervals {
            let mid = 0.5 * (i.min_half_angle + i.max_half_angle);
            let p = f.p(mid);
            assert!((0.0..=0.6).contains(&p));
            assert!(i.max_push_off <= 0.6 + 1e-12);
        }
    }

    #[test]
    fn force_bound_puts_the_margin_on_the_floor() {
        let f = Family::new(0.4, 0.6);
        let t = f.force_bound(0.05).unwrap();
        assert!((margin(0.6, t) - 0.05).abs() < 1e-11);
    }
}

#[cfg(test)]
mod terrain_tests {
    use super::*;

    fn grounds() -> Vec<Ground> {
        [0.02, -0.02, 0.1, -0.3, 0.5]
            .into_iter()
            .map(|h| Ground::step(h).unwrap())
            .chain(
                [0.05, -0.05, 0.3, -0.4]
                    .into_iter()
                    .map(|g| Ground::slope(g).unwrap()),
            )
            .collect()
    }

    #[test]
    fn the_scaled_turn_sign_has_the_sign_of_the_slope() {
        for ground in grounds() {
            for &(wi, wt) in &[
                (0.3, 0.5),
                (0.5, 0.3),
                (0.407, 0.37),
                (0.37, 0.37),
                (0.05, 0.9),
            ] {
                let f = Family::on(wi, wt, &ground);
                let lo = f.lo();
                for k in 0..=400 {
                    let t = lo + (MAX_FEASIBLE_HALF_ANGLE - lo) * (f64::from(k) / 400.0).powi(3);
                    let (scaled, plain) = (f.turn_sign(t), f.slope_sign_tilted(t));
                    // Where the slope is not rounding noise, the signs agree.
                    if plain.abs() > 1e-9 {
                        assert_eq!(
                            scaled.signum(),
                            plain.signum(),
                            "θ = {t} on {ground:?} ({wi} → {wt}): {scaled} vs {plain}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn a_slope_family_proved_rising_rises_everywhere_and_its_scan_finds_no_turn() {
        let speeds = [
            1e-6, 1e-3, 0.02, 0.05, 0.1, 0.2, 0.3, 0.37, 0.45, 0.6, 0.8, 0.95, 0.999,
        ];
        let slopes = [1e-6, 1e-3, 0.01, 0.03, 0.05, 0.1, 0.2, 0.35, 0.6, 0.72];
        let hi = MAX_FEASIBLE_HALF_ANGLE;
        let (mut tried, mut proved, mut turning, mut steady) = (0, 0, 0, [0, 0]);
        for gamma in slopes.iter().flat_map(|&g| [g, -g]) {
            let ground = Ground::slope(gamma).unwrap();
            for &wi in &speeds {
                for &wt in speeds.iter().filter(|&&wt| wt <= wi) {
                    let f = Family::on(wi, wt, &ground);
                    let lo = f.lo();
                    let turns = f.scan_turns(lo, hi);
                    tried += 1;
                    if wi == wt {
                        steady[1] += 1;
                    }
                    if turns != (None, None) {
                        turning += 1;
                    }
                    if !f.rises_on_slope(lo, hi) {
                        continue;
                    }
                    proved += 1;
                    if wi == wt {
                        steady[0] += 1;
                    }
                    let at = format!("{wi} → {wt} on a slope of {gamma}");
                    assert_eq!(turns, (None, None), "{at}: proved rising, but turns");
                    let mut before = f.p(lo);
                    for k in 1..=4000 {
                        let t = lo + (hi - lo) * (f64::from(k) / 4000.0).powi(3);
                        let (p, sign) = (f.p(t), f.slope_sign_tilted(t));
                        assert!(sign > 0.0, "{at}: dP/dθ has the sign of {sign} at θ = {t}");
                        assert!(
                            p >= before - 4.0 * f64::EPSILON * p.abs(),
                            "{at}: P falls at {t}"
                        );
                        before = p;
                    }
                }
            }
        }
        // Counted on this grid when the proof was written: 1820 families, 107 with a turn (none
        // proved, as none can be), 1565 of the other 1713 proved (201 of the 260 steady ones).
        // The bench's steady gait is proved.
        assert_eq!(tried, 1820);
        assert!(
            proved >= 1500,
            "proved {proved} of {tried}; {steady:?} steady; {turning} turn"
        );
        assert!(turning > 0, "the grid holds families with turns");
        let bench = Family::on(0.37, 0.37, &Ground::slope(0.05).unwrap());
        assert!(bench.rises_on_slope(bench.lo(), hi));
    }

    /// The derivatives of P's three terms on a slope ([`SlopeBound::terms`]) at θ, from their
    /// closed forms: (A tan θ)′, (s / g)′ and (Δ₀ / q)′, g = (A + B) cos θ, q = (A + B) sin 2θ.
    fn term_derivatives(wi: f64, wt: f64, gamma: f64, theta: f64) -> [f64; 3] {
        let a = (wi * wi + 4.0 * ((theta - gamma) / 2.0).sin().powi(2)).sqrt();
        let b = (wt * wt + 4.0 * ((theta + gamma) / 2.0).sin().powi(2)).sqrt();
        let (da, db) = ((theta - gamma).sin() / a, (theta + gamma).sin() / b);
        let (s, dw) = (2.0 * gamma.sin(), (wt - wi) * (wt + wi));
        let g = (a + b) * theta.cos();
        let dg = (da + db) * theta.cos() - (a + b) * theta.sin();
        let q = (a + b) * (2.0 * theta).sin();
        let dq = (da + db) * (2.0 * theta).sin() + 2.0 * (a + b) * (2.0 * theta).cos();
        [
            da * theta.tan() + a / theta.cos().powi(2),
            -s * dg / (g * g),
            -dw * dq / (q * q),
        ]
    }

    #[test]
    fn the_slope_bound_lies_below_each_terms_derivative_on_every_interval() {
        // xorshift64: deterministic, no dependency.
        let mut state = 0x9E37_79B9_7F4A_7C15_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let hi = MAX_FEASIBLE_HALF_ANGLE;
        let mut positive = 0;
        for _ in 0..4000 {
            let sign = if next() < 0.5 { -1.0 } else { 1.0 };
            let gamma = sign * 10f64.powf(-8.0 + 8.0 * next()).min(0.72);
            let wi = 10f64.powf(-6.0 + 6.0 * next()).min(0.999);
            let wt = if next() < 0.3 {
                wi
            } else {
                (wi * next()).max(1e-6)
            };
            let f = Family::on(wi, wt, &Ground::slope(gamma).unwrap());
            let lo = f.lo();
            let bound = SlopeBound::new(&f).unwrap();
            // From the shortest step half the time, of any width.
            let a = if next() < 0.5 {
                lo
            } else {
                lo + (hi - lo) * next()
            };
            let b = a + (hi - a) * next().powi(2).max(1e-9);
            let terms = bound.terms(a, b);
            let mut least = [f64::INFINITY; 3];
            for k in 0..=200 {
                let t = a + (b - a) * f64::from(k) / 200.0;
                let d = term_derivatives(wi, wt, gamma, t);
                // The three terms are P's slope, as the solver computes it.
                let (sum, dp) = (d[0] + d[1] + d[2], f.dp(t));
                assert!(
                    (sum - dp).abs() <= 1e-7 * (d[0] + d[1].abs() + d[2].abs()),
                    "{wi} → {wt} on {gamma} at {t}: the terms give {sum}, dP/dθ is {dp}"
                );
                for (l, x) in least.iter_mut().zip(d) {
                    *l = l.min(x);
                }
            }
            for i in 0..3 {
                assert!(
                    least[i] >= terms[i] - 1e-9 * terms[i].abs().max(least[i].abs()),
                    "{wi} → {wt} on {gamma}, [{a}, {b}]: term {i}'s derivative reaches {}, below its bound {}",
                    least[i],
                    terms[i]
                );
            }
            if bound.on(a, b).0 > 0.0 {
                positive += 1;
            }
        }
        // The intervals where the bound proves something test it hardest: many of them.
        assert!(positive > 1000, "{positive} positive bounds of 4000");
    }

    #[test]
    fn the_rises_are_those_of_the_tilt() {
        for ground in grounds() {
            let lo = shortest_step(&ground);
            for k in 0..=400 {
                let t = lo + (MAX_FEASIBLE_HALF_ANGLE - lo) * (f64::from(k) / 400.0).powi(3);
                let a = Angle::new(t);
                let (rises, tilt) = (Rises::new(&ground, a), Tilt::new(&ground, a));
                assert_eq!(rises.is_some(), tilt.is_some(), "θ = {t} on {ground:?}");
                let (Some(r), Some(tilt)) = (rises, tilt) else {
                    continue;
                };
                let close = |x: f64, y: f64| (x - y).abs() <= 16.0 * f64::EPSILON * y;
                assert!(close(r.before, tilt.before.rise()), "θ = {t} on {ground:?}");
                assert!(close(r.after, tilt.after.rise()), "θ = {t} on {ground:?}");
                assert_eq!(r.rise, tilt.rise);
            }
        }
    }

    #[test]
    fn the_probed_minimum_on_a_step_is_the_whole_range_root_and_a_minimum() {
        // `step_minimum` narrows the bracket at two probes about its estimate. Against the
        // search it replaced (one Brent root of the slope's sign on the whole range, when the
        // sign changes between the ends): a minimum exactly when that one finds one, P there
        // the same to a few ulps and θ to 1e-12 (the slope's sign is rounding noise in a gap
        // about the root, and another bracket lands elsewhere in it), and no sample of P on
        // the range below it. The evaluations of the sign are counted for both.
        use std::cell::Cell;
        let (mut with_minimum, mut without, mut narrowed) = (0, 0, 0);
        let (mut probed_evaluations, mut whole_evaluations) = (0, 0);
        let mut no_minimum_evaluations = (0, 0);
        let speeds = [
            1e-6, 0.01, 0.05, 0.1, 0.2, 0.3, 0.37, 0.407, 0.5, 0.6, 0.7, 0.8, 0.95,
        ];
        for wi in speeds {
            for wt in speeds {
                for h in [
                    -1.9, -0.2, -0.05, -0.02, -0.005, -1e-6, 1e-9, 1e-6, 0.005, 0.02, 0.075, 0.2,
                    0.6, 1.9,
                ] {
                    let family = Family::on_deferred(wi, wt, &Ground::step(h).unwrap());
                    let (lo, hi) = (family.lo, MAX_FEASIBLE_HALF_ANGLE);
                    if !(lo < hi) {
                        continue;
                    }
                    let at = format!("{wi} → {wt} onto {h}");
                    let (n_probed, n_whole) = (Cell::new(0), Cell::new(0));
                    let probed = family.step_minimum(
                        |t| {
                            n_probed.set(n_probed.get() + 1);
                            family.turn_sign(t)
                        },
                        lo,
                        hi,
                        h,
                    );
                    let g = |t: f64| {
                        n_whole.set(n_whole.get() + 1);
                        family.turn_sign(t)
                    };
                    let (g_lo, g_hi) = (g(lo), g(hi));
                    let whole = (g_lo < 0.0 && g_hi > 0.0)
                        .then(|| brent_with(g, lo, g_lo, hi, g_hi).ok())
                        .flatten();
                    let (Some(c), Some(w)) = (probed, whole) else {
                        assert_eq!(
                            probed.is_some(),
                            whole.is_some(),
                            "{at}: {probed:?} {whole:?}"
                        );
                        without += 1;
                        no_minimum_evaluations.0 += n_probed.get();
                        no_minimum_evaluations.1 += n_whole.get();
                        continue;
                    };
                    with_minimum += 1;
                    probed_evaluations += n_probed.get();
                    whole_evaluations += n_whole.get();
                    let first_probe = 0.6 * family.step_minimum_estimate(h);
                    if first_probe > lo && first_probe < hi {
                        narrowed += 1;
                    }
                    assert!(c > lo && c < hi, "{at}: {c} outside ({lo}, {hi})");
                    assert!((c - w).abs() <= 1e-12 * w, "{at}: {c} against {w}");
                    let p_min = family.p(c);
                    let p_whole = family.p(w);
                    assert!(
                        (p_min - p_whole).abs() <= 4.0 * f64::EPSILON * p_whole.abs(),
                        "{at}: P {p_min} against {p_whole}"
                    );
                    for k in 0..=2000 {
                        let t = lo + (hi - lo) * f64::from(k) / 2000.0;
                        let p = family.p(t);
                        assert!(
                            p >= p_min - 1e-12 * p_min.abs(),
                            "{at}: P({t}) = {p} below P({c}) = {p_min}"
                        );
                    }
                }
            }
        }
        // Both outcomes occur, the probes narrow many brackets (478 of 1004 here), and the
        // searches cost fewer evaluations in all (13,440 against 15,035 with a minimum, 1,024
        // against 2,048 without).
        assert!(
            with_minimum > 300 && without > 300,
            "{with_minimum} {without}"
        );
        assert!(narrowed * 3 > with_minimum, "{narrowed} of {with_minimum}");
        assert!(
            probed_evaluations < whole_evaluations,
            "{probed_evaluations} against {whole_evaluations}"
        );
        assert!(
            no_minimum_evaluations.0 <= no_minimum_evaluations.1,
            "{no_minimum_evaluations:?}"
        );
    }
}
