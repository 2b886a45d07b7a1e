//! The one-step capture point (§5.5, Fig 6): the step that brings the walker to rest upright
//! over its new foot, without push-off.

use std::f64::consts::FRAC_PI_4;

use super::numeric::brent;
use super::step::{Angle, limit_violation, margin, rise};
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
    /// D = 2 sin θ.
    pub step_length: f64,
    /// v⁻ just before heel-strike.
    pub before_heel_strike_speed: f64,
    /// v⁺ = 2 sin(θ/2) just after: exactly enough to rise to mid-stance and stop there.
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
        before_heel_strike_speed: v_minus,
        after_heel_strike_speed: v_plus,
        first_half_time,
        energy: Energy::of(0.0, v_minus, v_plus, step_length),
        ground_force,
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
