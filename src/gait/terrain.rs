//! The ground a step lands on: level, a step up or down, or a uniform slope (MODEL.md,
//! "Terrain").
//!
//! A step of half-angle θ whose landing foot is h above the stance foot has its feet 2 sin θ
//! apart along a chord inclined at δ = asin(h / (2 sin θ)); on a slope γ the chord is the
//! slope, δ = γ, and h = 2 sin θ sin γ. The impact does not change; the stance leg leans
//! forward θ − δ at heel-strike and the new one back θ + δ. Each leg must stay on its own side
//! of the vertical, |δ| < θ, which for a step height is |h| < 2 sin²θ (so also |h| < 2 sin θ).
//!
//! [`Ground`] is validated once, where it is made; `Tilt` holds the two stance angles of one
//! step as the sines and cosines of their halves, from which the step map needs no `asin`.

use super::step::Angle;
use super::{GaitError, tol};

/// The ground under one step (a step height) or under every step (a slope). Made by
/// [`Ground::step`] or [`Ground::slope`], which validate; zero height or slope is
/// [`Ground::LEVEL`], so level ground always takes the level code.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Ground {
    kind: Kind,
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
enum Kind {
    #[default]
    Level,
    /// The landing foot `height` above the stance foot.
    Step { height: f64 },
    /// A uniform slope `angle`, with sin and cos of its half.
    Slope { angle: f64, s: f64, c: f64 },
}

impl Ground {
    /// Level ground.
    pub const LEVEL: Ground = Ground { kind: Kind::Level };

    /// The ground of a step whose landing foot is `height` (per ℓ, negative down) above the
    /// stance foot.
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] naming `step_height` unless it is a number in (−2, 2)
    /// ([`tol::MAX_STEP_HEIGHT`]: two unit legs cannot reach further). Whether a step of a
    /// given half-angle can take it is [`super::Reason::StepTooSteep`], decided by the step.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Ground;
    /// let curb = Ground::step(0.075).unwrap();
    /// assert_eq!(curb.step_height(), Some(0.075));
    /// assert_eq!(Ground::step(0.0).unwrap(), Ground::LEVEL);
    /// assert!(Ground::step(f64::NAN).is_err() && Ground::step(2.0).is_err());
    /// ```
    pub fn step(height: f64) -> Result<Ground, GaitError> {
        if !(height.abs() < tol::MAX_STEP_HEIGHT) {
            return Err(GaitError::InvalidInput {
                quantity: "step_height",
                detail: "must be a number in (-2, 2) leg lengths",
            });
        }
        Ok(if height == 0.0 {
            Ground::LEVEL
        } else {
            Ground {
                kind: Kind::Step { height },
            }
        })
    }

    /// A uniform slope of `angle` rad, uphill positive: δ = γ on every step.
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] naming `slope` unless |γ| < arccos(2/3) ≈ 0.841
    /// ([`tol::MAX_SLOPE`]): a step needs |γ| < θ, and no step is longer than arccos(2/3).
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Ground;
    /// let hill = Ground::slope(-0.05).unwrap();
    /// assert_eq!(hill.slope_angle(), Some(-0.05));
    /// // On a slope the step's height follows its length: h = 2 sin θ sin γ.
    /// let h = hill.rise(0.3).unwrap();
    /// assert!((h - 2.0 * 0.3f64.sin() * (-0.05f64).sin()).abs() < 1e-16);
    /// assert!(Ground::slope(0.9).is_err());
    /// ```
    pub fn slope(angle: f64) -> Result<Ground, GaitError> {
        if !(angle.abs() < tol::MAX_SLOPE) {
            return Err(GaitError::InvalidInput {
                quantity: "slope",
                detail: "must be an angle in (-0.8411, 0.8411) rad: no step exists on a steeper slope (|γ| < θ < arccos(2/3))",
            });
        }
        if angle == 0.0 {
            return Ok(Ground::LEVEL);
        }
        let (s, c) = super::trig::sin_cos(0.5 * angle);
        Ok(Ground {
            kind: Kind::Slope { angle, s, c },
        })
    }

    /// Whether the ground is level (every step height 0).
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Ground;
    /// assert!(Ground::LEVEL.is_level() && Ground::slope(0.0).unwrap().is_level());
    /// assert!(!Ground::step(-0.01).unwrap().is_level());
    /// ```
    #[must_use]
    pub fn is_level(&self) -> bool {
        matches!(self.kind, Kind::Level)
    }

    /// The step height, for the ground of one step (`Some(0.0)` on level ground; `None` on a
    /// slope, where it depends on the step: see [`Self::rise`]).
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Ground;
    /// assert_eq!(Ground::step(-0.1).unwrap().step_height(), Some(-0.1));
    /// assert_eq!(Ground::slope(0.1).unwrap().step_height(), None);
    /// ```
    #[must_use]
    pub fn step_height(&self) -> Option<f64> {
        match self.kind {
            Kind::Level => Some(0.0),
            Kind::Step { height } => Some(height),
            Kind::Slope { .. } => None,
        }
    }

    /// The slope, rad (`Some(0.0)` on level ground; `None` for a step height).
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Ground;
    /// assert_eq!(Ground::slope(0.1).unwrap().slope_angle(), Some(0.1));
    /// assert_eq!(Ground::step(0.1).unwrap().slope_angle(), None);
    /// ```
    #[must_use]
    pub fn slope_angle(&self) -> Option<f64> {
        match self.kind {
            Kind::Level => Some(0.0),
            Kind::Slope { angle, .. } => Some(angle),
            Kind::Step { .. } => None,
        }
    }

    /// How much higher a step of half-angle `theta` lands: h for a step height,
    /// 2 sin θ sin γ on a slope; `None` when the step is too steep for θ (or θ is not in
    /// [1e-12, π/2)).
    ///
    /// # Formula
    /// `h = 2 sin θ sin δ = cos(θ − δ) − cos(θ + δ)`.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Ground;
    /// assert_eq!(Ground::step(0.05).unwrap().rise(0.3), Some(0.05));
    /// assert_eq!(Ground::step(0.05).unwrap().rise(0.1), None);
    /// assert_eq!(Ground::LEVEL.rise(0.3), Some(0.0));
    /// ```
    #[must_use]
    pub fn rise(&self, theta: f64) -> Option<f64> {
        self.tilt_at(theta).map(|t| t.rise)
    }

    /// The chord angle δ between the feet of a step of half-angle `theta` (0 on level ground);
    /// `None` when |δ| ≥ θ (too steep) or θ is not in [1e-12, π/2).
    ///
    /// # Formula
    /// `δ = asin(h / (2 sin θ))` for a step height, `δ = γ` on a slope.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Ground;
    /// let up = Ground::step(0.05).unwrap();
    /// let d = up.chord_angle(0.3).unwrap();
    /// assert!((2.0 * 0.3f64.sin() * d.sin() - 0.05).abs() < 1e-16);
    /// // A short step cannot take it: 2 sin²θ ≤ h.
    /// assert!(up.chord_angle(0.15).is_none());
    /// ```
    #[must_use]
    pub fn chord_angle(&self, theta: f64) -> Option<f64> {
        self.tilt_at(theta).map(|t| t.sin_delta.atan2(t.cos_delta))
    }

    /// The shortest half-angle the ground allows, below which a step is too steep:
    /// `asin(√(|h|/2))` for a step height, |γ| on a slope, 0 on level ground.
    ///
    /// # Formula
    /// |δ| < θ ⇔ |h| < 2 sin²θ for a step height; |γ| < θ on a slope.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Ground;
    /// let t = Ground::step(-0.1).unwrap().min_half_angle();
    /// assert!((2.0 * t.sin().powi(2) - 0.1).abs() < 1e-16);
    /// assert_eq!(Ground::LEVEL.min_half_angle(), 0.0);
    /// ```
    #[must_use]
    pub fn min_half_angle(&self) -> f64 {
        match self.kind {
            Kind::Level => 0.0,
            Kind::Step { height } => (0.5 * height.abs()).sqrt().asin(),
            Kind::Slope { angle, .. } => angle.abs(),
        }
    }

    /// sin(γ/2) and cos(γ/2) on a slope, as the ground keeps them; `None` elsewhere.
    pub(crate) fn slope_half_angle(&self) -> Option<(f64, f64)> {
        match self.kind {
            Kind::Slope { s, c, .. } => Some((s, c)),
            _ => None,
        }
    }

    /// Whether this is a step height (not level, not a slope): δ then depends on θ.
    pub(crate) fn is_step(&self) -> bool {
        matches!(self.kind, Kind::Step { .. })
    }

    fn tilt_at(&self, theta: f64) -> Option<Tilt> {
        if !(tol::MIN_HALF_ANGLE..std::f64::consts::FRAC_PI_2).contains(&theta) {
            return None;
        }
        Tilt::new(self, Angle::new(theta))
    }
}

/// The ground a computation runs on, as a type, so that level ground can be known when the
/// code is compiled: with [`Level`] every `is_level` check is a constant and the terrain
/// branches are dead code, so level ground pays no check per evaluation; a [`Ground`] decides
/// at run time (and on level ground takes the same level branches, to the bit).
pub(crate) trait Surface: Copy + std::fmt::Debug {
    /// The ground itself.
    fn ground(&self) -> &Ground;

    /// Whether the ground is level.
    #[inline]
    fn is_level(&self) -> bool {
        self.ground().is_level()
    }
}

/// Level ground known as such when compiled (see [`Surface`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Level;

impl Surface for Level {
    #[inline(always)]
    fn ground(&self) -> &Ground {
        &Ground::LEVEL
    }

    #[inline(always)]
    fn is_level(&self) -> bool {
        true
    }
}

impl Surface for Ground {
    #[inline(always)]
    fn ground(&self) -> &Ground {
        self
    }
}

/// The two stance angles of one step, θ − δ before heel-strike and θ + δ after, as [`Angle`]s
/// (sines and cosines of their halves), with the step's rise h and sin δ, cos δ.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tilt {
    /// θ − δ: how far the stance leg leans forward at heel-strike.
    pub before: Angle,
    /// θ + δ: how far the new stance leg leans back just after.
    pub after: Angle,
    /// h = 2 sin θ sin δ (exactly the caller's h for a step height).
    pub rise: f64,
    /// sin δ.
    pub sin_delta: f64,
    /// cos δ.
    pub cos_delta: f64,
}

impl Tilt {
    /// cos δ on a slope, exactly as [`Tilt::new`] computes it (1 − 2 sin²(γ/2)); 1 elsewhere.
    pub(crate) fn cos_slope(ground: &Ground) -> f64 {
        ground
            .slope_half_angle()
            .map_or(1.0, |(s, _)| 1.0 - 2.0 * s * s)
    }

    /// The tilt of a step of half-angle θ (given by its [`Angle`]) on `ground`; `None` when the
    /// step is too steep: |δ| ≥ θ, to rounding (the computed sin((θ ∓ δ)/2) is not positive).
    ///
    /// sin((θ ∓ δ)/2) = sin(θ/2) cos(δ/2) ∓ cos(θ/2) sin(δ/2), for a step height with
    /// cos(δ/2) = (√(1 + sin δ) + √(1 − sin δ))/2 and sin(δ/2) = sin δ / (2 cos(δ/2)) (two
    /// square roots side by side, not one under the other), on a slope from the slope's own
    /// half-angle: algebraic, accurate for small δ, no `asin`.
    #[inline]
    pub(crate) fn new(ground: &Ground, a: Angle) -> Option<Tilt> {
        let (sd2, cd2, sin_delta, cos_delta, rise) = match ground.kind {
            Kind::Level => (0.0, 1.0, 0.0, 1.0, 0.0),
            Kind::Step { height } => {
                let sin_t = a.sin();
                // |δ| < θ ⇔ |h| < 2 sin²θ.
                if !(height.abs() < 2.0 * sin_t * sin_t) {
                    return None;
                }
                let sigma = height / (2.0 * sin_t);
                // With p = √(1 + σ), m = √(1 − σ) (side by side, not in series):
                // cos(δ/2) = (p + m)/2, sin(δ/2) = σ/(p + m), cos δ = p m.
                let (p, m) = ((1.0 + sigma).sqrt(), (1.0 - sigma).sqrt());
                let sum = p + m;
                (sigma / sum, 0.5 * sum, sigma, p * m, height)
            }
            Kind::Slope { s, c, .. } => {
                let sin_delta = 2.0 * s * c;
                (
                    s,
                    c,
                    sin_delta,
                    1.0 - 2.0 * s * s,
                    2.0 * a.sin() * sin_delta,
                )
            }
        };
        let before = Angle {
            s: a.s * cd2 - a.c * sd2,
            c: a.c * cd2 + a.s * sd2,
        };
        let after = Angle {
            s: a.s * cd2 + a.c * sd2,
            c: a.c * cd2 - a.s * sd2,
        };
        (before.s > 0.0 && after.s > 0.0).then_some(Tilt {
            before,
            after,
            rise,
            sin_delta,
            cos_delta,
        })
    }
}

/// What P(θ) and the capture condition need of a step's two stance angles: the drops
/// 4 sin²((θ ∓ δ)/2) of v² from mid-stance to heel-strike and after it, and the rise h,
/// without the half-angles of [`Tilt`] (one `sqrt` and one division for a step height, where
/// `Tilt` needs two of each).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rises {
    /// 4 sin²((θ − δ)/2) = 2(1 − cos(θ − δ)).
    pub before: f64,
    /// 4 sin²((θ + δ)/2).
    pub after: f64,
    /// h = cos(θ − δ) − cos(θ + δ), so `after − before = 2h`.
    pub rise: f64,
}

impl Rises {
    /// The rises of a step of half-angle θ (its [`Angle`]) on `ground`; `None` exactly when
    /// [`Tilt::new`] is `None` (too steep).
    ///
    /// For a step height, with S = 2 sin θ and r = S cos δ = √(S² − h²):
    /// `1 − cos δ = h² / (S (S + r))` and `4 sin²((θ ∓ δ)/2) = 4 sin²(θ/2) + 2 cos θ (1 − cos δ) ∓ h`.
    /// The difference loses digits only next to the steep limit (θ − δ → 0); there, and on a
    /// slope, the rises come from [`Tilt`].
    #[inline]
    pub(crate) fn new(ground: &Ground, a: Angle) -> Option<Rises> {
        match ground.kind {
            Kind::Level => {
                let r = a.rise();
                Some(Rises {
                    before: r,
                    after: r,
                    rise: 0.0,
                })
            }
            Kind::Step { height } => {
                let big_s = 2.0 * a.sin();
                // |δ| < θ ⇔ |h| < 2 sin²θ, as in `Tilt::new`.
                if !(height.abs() < 0.5 * big_s * big_s) {
                    return None;
                }
                let r = ((big_s - height) * (big_s + height)).sqrt();
                let one_minus_cos = height * height / (big_s * (big_s + r));
                let base = a.rise() + 2.0 * a.cos() * one_minus_cos;
                let (before, after) = (base - height, base + height);
                if before.min(after) > tol::RISE_CONDITIONED * height.abs() {
                    Some(Rises {
                        before,
                        after,
                        rise: height,
                    })
                } else {
                    Tilt::new(ground, a).map(|t| Rises::of(&t))
                }
            }
            Kind::Slope { .. } => Tilt::new(ground, a).map(|t| Rises::of(&t)),
        }
    }

    /// The rises of a known [`Tilt`].
    #[inline]
    pub(crate) fn of(t: &Tilt) -> Rises {
        Rises {
            before: t.before.rise(),
            after: t.after.rise(),
            rise: t.rise,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stance_angles_are_theta_minus_and_plus_delta() {
        for (ground, theta) in [
            (Ground::step(0.05).unwrap(), 0.3),
            (Ground::step(-0.2).unwrap(), 0.5),
            (Ground::slope(0.1).unwrap(), 0.25),
            (Ground::slope(-0.3).unwrap(), 0.31),
        ] {
            let t = Tilt::new(&ground, Angle::new(theta)).unwrap();
            let delta = t.sin_delta.asin();
            let close = |x: f64, y: f64| (x - y).abs() < 1e-15;
            assert!(close(t.before.s, (0.5 * (theta - delta)).sin()));
            assert!(close(t.before.c, (0.5 * (theta - delta)).cos()));
            assert!(close(t.after.s, (0.5 * (theta + delta)).sin()));
            assert!(close(t.after.c, (0.5 * (theta + delta)).cos()));
            // The rise is the drop in cos of the stance angle: h = cos(θ − δ) − cos(θ + δ).
            let h = (theta - delta).cos() - (theta + delta).cos();
            assert!(close(t.rise, h), "{} vs {h}", t.rise);
        }
    }

    #[test]
    fn a_step_is_too_steep_exactly_when_a_leg_crosses_the_vertical() {
        let h = 0.1;
        let edge = Ground::step(h).unwrap().min_half_angle();
        let ground = Ground::step(h).unwrap();
        assert!(Tilt::new(&ground, Angle::new(edge * (1.0 + 1e-12))).is_some());
        assert!(Tilt::new(&ground, Angle::new(edge * (1.0 - 1e-12))).is_none());
        let hill = Ground::slope(-0.2).unwrap();
        assert!(Tilt::new(&hill, Angle::new(0.2 * (1.0 + 1e-12))).is_some());
        assert!(Tilt::new(&hill, Angle::new(0.2 * (1.0 - 1e-12))).is_none());
    }
}
