//! The one-step capture point (§5.5, Fig 6): the step that brings the walker to rest upright
//! over its new foot, without push-off.

use std::f64::consts::FRAC_PI_4;

use super::family::shortest_step;
use super::numeric::{brent, brent_with};
use super::step::{Angle, half_step_time_at, limit_violation, margin, rise, too_steep};
use super::terrain::{Ground, Tilt};
use super::{
    Attempt, Energy, GaitError, GroundForce, Limits, Reason, half_step_time, positive, tol,
};

/// The capture step: P = 0 and wᵢ₊₁ = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Capture {
    /// wᵢ, the mid-stance speed to be captured.
    pub measured_speed: f64,
    /// θ of the capture step.
    pub half_angle: f64,
    /// D = 2 sin θ (on terrain the horizontal 2 sin θ cos δ).
    pub step_length: f64,
    /// How much higher the new foot is (0 on level ground).
    pub step_height: f64,
    /// The rise of the step, 2 sin θ sin δ (the step height).
    pub rise: f64,
    /// v⁻ just before heel-strike.
    pub before_heel_strike_speed: f64,
    /// v⁺ = 2 sin(θ/2) just after (on terrain 2 sin((θ + δ)/2)): exactly enough to rise to
    /// mid-stance and stop there.
    pub after_heel_strike_speed: f64,
    /// Time from mid-stance to heel-strike (the rise to rest takes unbounded time).
    pub first_half_time: f64,
    /// The energy books (no push-off work: all of the excess is lost at heel-strike).
    pub energy: Energy,
    /// The three margins.
    pub ground_force: GroundForce,
}

impl Capture {
    /// 2θ.
    #[must_use]
    pub fn interleg_angle(&self) -> f64 {
        2.0 * self.half_angle
    }
}

/// The one-step capture point from mid-stance speed `speed`.
///
/// # Formula
/// P = 0, wᵢ₊₁ = 0 in Eqn 9: θ solves `√(wᵢ² + 4 sin²(θ/2)) cos 2θ = 2 sin(θ/2)`, solved in
/// the equivalent form `wᵢ cos 2θ = 2 sin(θ/2) sin 2θ` (square both sides; cos 2θ > 0), whose
/// two sides differ by a function decreasing on (0, π/4) from wᵢ to −2 sin(π/8): one root.
///
/// # Errors
/// [`GaitError::InvalidInput`] for a speed outside (0, 1e6]; [`Reason::TakeoffBeforeHeelStrike`]
/// when the root breaks Eqn 3 (above a speed of about 0.79 no capture step exists);
/// [`Reason::OutsideLimits`] when it breaks the caller's limits.
///
/// # Examples
/// ```
/// use compass_gait::gait::{capture, Limits};
/// let c = capture(0.3702, &Limits::NONE).unwrap();
/// // Landing speed is exactly what rises to mid-stance and stops there.
/// assert!((c.after_heel_strike_speed - 2.0 * (c.half_angle / 2.0).sin()).abs() < 1e-15);
/// assert!(capture(0.9, &Limits::NONE).is_err());
/// ```
pub fn capture(speed: f64, limits: &Limits) -> Result<Capture, GaitError> {
    let wi = positive("speed", speed)?;
    // √(w² + 4s²) cos 2θ = 2s, squared and rearranged (cos 2θ > 0 on the bracket):
    // w cos 2θ = 2s sin 2θ, the same root without the cancellation of the first form.
    let g = |t: f64| {
        let a = Angle::new(t);
        let (sin2, cos2) = a.double();
        wi * cos2 - 2.0 * a.s * sin2
    };
    if wi < 2.0 * tol::MIN_HALF_ANGLE * tol::MIN_HALF_ANGLE {
        // The root is below √(wᵢ/2) < 1e-12: shorter than the shortest step.
        return Err(at_rest(wi));
    }
    // For small wᵢ the root is near √(wᵢ/2) (wᵢ ≈ 2θ² there); bracket it tightly when that
    // bracket holds, which spares the search hundreds of halvings for a slow walker.
    let guess = (0.5 * wi).sqrt().min(FRAC_PI_4 / 2.0);
    let (lo, hi) = (0.5 * guess, (2.0 * guess).min(FRAC_PI_4));
    let (lo, hi) = if g(lo) > 0.0 && g(hi) < 0.0 {
        (lo, hi)
    } else {
        (0.0, FRAC_PI_4)
    };
    let theta = brent(g, lo, hi)
        .map_err(|_| GaitError::no_solution(format!("no capture step found from {wi}")))?;
    if theta < tol::MIN_HALF_ANGLE {
        return Err(at_rest(wi));
    }
    let v_minus = (wi * wi + rise(theta)).sqrt();
    let v_plus = 2.0 * (0.5 * theta).sin();
    let ground_force = GroundForce {
        midstance: 1.0 - wi * wi,
        before_heel_strike: margin(wi, theta),
        after_heel_strike: margin(0.0, theta),
    };
    let attempt = |required| Attempt {
        half_angle: theta,
        push_off: 0.0,
        ground_force,
        failed_margins: ground_force.below(required),
    };
    if ground_force.min() < tol::FORCE_FLOOR {
        return Err(GaitError::physical(
            Reason::TakeoffBeforeHeelStrike,
            format!(
                "from mid-stance speed {wi} the capture step (half-angle {theta:.6}) leaves the ground before heel-strike (margin {:.6}, Eqn 3)",
                ground_force.before_heel_strike
            ),
            Some(attempt(tol::FORCE_FLOOR)),
        ));
    }
    if let Some(detail) = limit_violation(theta, 0.0, &ground_force, limits) {
        return Err(GaitError::physical(
            Reason::OutsideLimits,
            detail,
            Some(attempt(limits.required_margin())),
        ));
    }
    let first_half_time = half_step_time(wi, theta).ok_or_else(|| {
        GaitError::physical(
            Reason::AtRest,
            format!("from {wi:e} the walker is already at rest"),
            None,
        )
    })?;
    let step_length = 2.0 * theta.sin();
    Ok(Capture {
        measured_speed: wi,
        half_angle: theta,
        step_length,
        step_height: 0.0,
        rise: 0.0,
        before_heel_strike_speed: v_minus,
        after_heel_strike_speed: v_plus,
        first_half_time,
        energy: Energy::of(0.0, v_minus, v_plus, step_length),
        ground_force,
    })
}

/// The capture step onto `ground`: P = 0 and wᵢ₊₁ = 0 on a step up or down (or a slope). On
/// level ground [`capture`] itself.
///
/// # Formula
/// `√(wᵢ² + 4 sin²((θ − δ)/2)) cos 2θ = 2 sin((θ + δ)/2)`, squared and rearranged (cos 2θ > 0)
/// with 4 sin²((θ+δ)/2) − 4 sin²((θ−δ)/2) = 2h:
/// `g(θ) = wᵢ² cos² 2θ − 4 sin²((θ − δ)/2) sin² 2θ − 2h = 0` on (θ_min, π/4), θ_min the shortest
/// step the ground allows. For a step height g decreases (each term does), so there is one
/// root when g(θ_min) > 0; on a slope its first sign change on a scan is refined.
///
/// # Errors
/// As [`capture`]; [`Reason::FallsBack`] when even the shortest admissible passive step
/// cannot bring the walker up to mid-stance (too slow to climb h without push-off);
/// [`Reason::StepTooSteep`] when every step short enough to stop (θ < π/4) is too steep.
///
/// # Examples
/// ```
/// use compass_gait::gait::{capture, capture_on, Ground, Limits};
/// let level = capture(0.37, &Limits::NONE).unwrap();
/// let up = capture_on(0.37, &Ground::step(0.02).unwrap(), &Limits::NONE).unwrap();
/// let down = capture_on(0.37, &Ground::step(-0.02).unwrap(), &Limits::NONE).unwrap();
/// // Stopping on a step up takes a shorter step, on a step down a longer one.
/// assert!(up.half_angle < level.half_angle && level.half_angle < down.half_angle);
/// // It comes to rest: v⁺ rises exactly to mid-stance.
/// assert_eq!(up.rise, 0.02);
/// assert!(capture_on(0.05, &Ground::step(0.05).unwrap(), &Limits::NONE).is_err());
/// ```
pub fn capture_on(speed: f64, ground: &Ground, limits: &Limits) -> Result<Capture, GaitError> {
    if ground.is_level() {
        return capture(speed, limits);
    }
    let wi = positive("speed", speed)?;
    let tilted = |t: f64| {
        let a = Angle::new(t);
        match Tilt::new(ground, a) {
            Some(tilt) => {
                let (sin2, cos2) = a.double();
                let sb = 2.0 * tilt.before.s * sin2;
                wi * wi * cos2 * cos2 - sb * sb - 2.0 * tilt.rise
            }
            None => f64::NAN,
        }
    };
    // For a step height, g times S (S + r) > 0 (S = 2 sin θ, r = S cos δ; see `Rises`), the
    // same root with no division; the half-angle form next to the steep limit and on a slope.
    let height = ground.step_height().filter(|_| ground.is_step());
    let g = |t: f64| {
        let Some(h) = height else {
            return tilted(t);
        };
        let a = Angle::new(t);
        let big_s = 2.0 * a.sin();
        if !(h.abs() < 0.5 * big_s * big_s) {
            return f64::NAN;
        }
        let r = ((big_s - h) * (big_s + h)).sqrt();
        let k = big_s * (big_s + r);
        // 4 sin²((θ ∓ δ)/2) · k = (4 sin²(θ/2) ∓ h) k + 2 cos θ h².
        let base_k = a.rise() * k + 2.0 * a.cos() * h * h;
        let (before_k, after_k) = (base_k - h * k, base_k + h * k);
        if !(before_k.min(after_k) > tol::RISE_CONDITIONED * h.abs() * k) {
            return tilted(t) * k;
        }
        let (sin2, cos2) = a.double();
        (wi * wi * cos2 * cos2 - 2.0 * h) * k - before_k * sin2 * sin2
    };
    let hi = FRAC_PI_4;
    // For a step height, as on level ground, first a tight bracket about the small-angle
    // root: with sin δ ≈ h/(2θ), 4 sin²((θ − δ)/2) sin² 2θ ≈ (2θ² − h)² and cos 2θ ≈ 1, so
    // wᵢ² ≈ (2θ² − h)² + 2h and θ ≈ √((h + √(wᵢ² − 2h))/2) (level ground's √(wᵢ/2)). g falls
    // on the whole range, so a sign change in the bracket is the root; where the bracket does
    // not hold (an end too steep for the step gives NaN) the wide one from the shortest step.
    let tight = height
        .map(|h| (0.5 * (h + (wi * wi - 2.0 * h).sqrt())).sqrt())
        .filter(|t| t.is_finite() && *t > 0.0)
        .and_then(|t| {
            let (a, b) = ((0.5 * t).max(tol::MIN_HALF_ANGLE), (2.0 * t).min(hi));
            if !(a < b) {
                return None;
            }
            let (ga, gb) = (g(a), g(b));
            (ga > 0.0 && gb < 0.0).then_some((a, ga, b, gb))
        });
    let (a, ga, b, gb) = match tight {
        Some(bracket) => bracket,
        None => wide_bracket(&g, wi, ground)?,
    };
    let theta = brent_with(g, a, ga, b, gb)
        .map_err(|_| GaitError::no_solution(format!("no capture step found from {wi}")))?;
    let angle = Angle::new(theta);
    let tilt = Tilt::new(ground, angle).ok_or_else(|| too_steep(theta, ground))?;
    let two_s_before = 2.0 * tilt.before.s;
    let v_minus = (wi * wi + two_s_before * two_s_before).sqrt();
    let v_plus = 2.0 * tilt.after.s;
    let ground_force = GroundForce {
        midstance: 1.0 - wi * wi,
        before_heel_strike: tilt.before.margin(wi),
        after_heel_strike: tilt.after.margin(0.0),
    };
    let attempt = |required| Attempt {
        half_angle: theta,
        push_off: 0.0,
        ground_force,
        failed_margins: ground_force.below(required),
    };
    if ground_force.min() < tol::FORCE_FLOOR {
        let reason =
            if ground_force.midstance.min(ground_force.before_heel_strike) < tol::FORCE_FLOOR {
                Reason::TakeoffBeforeHeelStrike
            } else {
                Reason::TakeoffAfterHeelStrike
            };
        return Err(GaitError::physical(
            reason,
            format!(
                "from mid-stance speed {wi} the capture step (half-angle {theta:.6}) leaves the ground (margins {:.6} before and {:.6} after heel-strike)",
                ground_force.before_heel_strike, ground_force.after_heel_strike
            ),
            Some(attempt(tol::FORCE_FLOOR)),
        ));
    }
    if let Some(detail) = limit_violation(theta, 0.0, &ground_force, limits) {
        return Err(GaitError::physical(
            Reason::OutsideLimits,
            detail,
            Some(attempt(limits.required_margin())),
        ));
    }
    let first_half_time = half_step_time_at(wi, tilt.before).ok_or_else(|| {
        GaitError::physical(
            Reason::AtRest,
            format!("from {wi:e} the walker is already at rest"),
            None,
        )
    })?;
    let step_length = 2.0 * angle.sin() * tilt.cos_delta;
    Ok(Capture {
        measured_speed: wi,
        half_angle: theta,
        step_length,
        step_height: tilt.rise,
        rise: tilt.rise,
        before_heel_strike_speed: v_minus,
        after_heel_strike_speed: v_plus,
        first_half_time,
        energy: Energy::on_terrain(0.0, v_minus, v_plus, step_length, tilt.rise),
        ground_force,
    })
}

/// The capture root's bracket on (θ_min, π/4), θ_min the shortest step `ground` allows: the
/// whole range for a step height (g falls on it: one root when g(θ_min) > 0); on a slope the
/// first change of sign from + to − on a log-spaced scan from the shortest step.
fn wide_bracket(
    g: &impl Fn(f64) -> f64,
    wi: f64,
    ground: &Ground,
) -> Result<(f64, f64, f64, f64), GaitError> {
    let (lo, hi) = (shortest_step(ground), FRAC_PI_4);
    if !(lo < hi) {
        return Err(too_steep(lo, ground));
    }
    let (g_lo, g_hi) = (g(lo), g(hi));
    let bracket = if g_lo > 0.0 {
        Some((lo, g_lo, hi, g_hi))
    } else if ground.is_step() {
        None
    } else {
        let n = tol::TERRAIN_SCAN_POINTS;
        let at = |k: usize| lo + (hi - lo) * 10f64.powf(-7.0 * (1.0 - k as f64 / n as f64));
        let mut prev = (lo, g_lo);
        let mut found = None;
        for k in 0..=n {
            let t = if k == n { hi } else { at(k) };
            let cur = (t, g(t));
            if prev.1 <= 0.0 && cur.1 > 0.0 {
                // g rises through 0 here: the capture root is where it falls again.
                prev = cur;
                continue;
            }
            if prev.1 > 0.0 && cur.1 <= 0.0 {
                found = Some((prev.0, prev.1, cur.0, cur.1));
                break;
            }
            prev = cur;
        }
        found
    };
    bracket.ok_or_else(|| {
        GaitError::physical(
            Reason::FallsBack,
            format!(
                "from mid-stance speed {wi} no passive step onto this ground reaches the next mid-stance: even the shortest step the ground allows (θ = {lo:.6}) falls back; stopping needs a push-off"
            ),
            None,
        )
    })
}

fn at_rest(wi: f64) -> GaitError {
    GaitError::physical(
        Reason::AtRest,
        format!(
            "at mid-stance speed {wi:e} the walker is at rest already: the capture step would be shorter than 2e-12"
        ),
        None,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The capture root by bisection on the condition as MODEL.md writes it,
    /// v⁻(θ) cos 2θ = 2 sin((θ + δ)/2), over the whole range from the shortest step: `None`
    /// when even the shortest step falls back.
    fn reference_root(wi: f64, ground: &Ground) -> Option<f64> {
        let f = |t: f64| {
            let tilt = Tilt::new(ground, Angle::new(t)).expect("not too steep");
            let v_minus = (wi * wi + 4.0 * tilt.before.s * tilt.before.s).sqrt();
            v_minus * (2.0 * t).cos() - 2.0 * tilt.after.s
        };
        let (mut lo, mut hi) = (shortest_step(ground), FRAC_PI_4);
        if !(f(lo) > 0.0) {
            return None;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }

    /// The tight bracket about the small-angle root and the wide one from the shortest step
    /// must find the same root: each capture step onto a step up or down against bisection
    /// over the whole range, and each "falls back" where bisection finds no root either.
    #[test]
    fn the_capture_step_onto_a_step_is_the_root_of_its_condition_over_the_whole_range() {
        let mut found = 0;
        for h in [-0.1, -0.05, -0.02, -0.005, 0.001, 0.005, 0.02, 0.05, 0.1] {
            let ground = Ground::step(h).unwrap();
            for k in 1..=40 {
                let wi = 0.0225 * f64::from(k);
                let reference = reference_root(wi, &ground);
                match capture_on(wi, &ground, &Limits::NONE) {
                    Ok(c) => {
                        let t = reference.expect("a capture step where bisection finds none");
                        assert!(
                            (c.half_angle - t).abs() < 1e-12,
                            "h {h}, w {wi}: {} against {t}",
                            c.half_angle
                        );
                        found += 1;
                    }
                    Err(e) if e.reason() == Some(Reason::FallsBack) => {
                        assert_eq!(reference, None, "h {h}, w {wi}: {e}");
                    }
                    // The root leaves the ground: a margin broken there, not a root missed.
                    Err(e) => assert!(
                        matches!(
                            e.reason(),
                            Some(Reason::TakeoffBeforeHeelStrike | Reason::TakeoffAfterHeelStrike)
                        ) && reference.is_some(),
                        "h {h}, w {wi}: {e}"
                    ),
                }
            }
        }
        assert!(found > 200, "only {found} capture steps");
    }
}
