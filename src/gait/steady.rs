//! Steady (periodic) gaits: wᵢ₊₁ = wᵢ = w₀, θ = θ₀, P = P₀ (§5.1, §5.2, Eqn 13).
//!
//! A gait is fixed by two independent quantities; [`GaitSpec::solve`] finds the rest by the
//! closed forms of MODEL.md or by a bracketed root in one variable, on an interval where the
//! function is monotone (so the root is unique).
//!
//! # On a slope
//! [`GaitSpec::on_slope`] (or [`GaitSpec::with_slope`]) puts the gait on a uniform slope γ
//! (MODEL.md, "Terrain"): δ = γ every step, wᵢ₊₁ = wᵢ, so `v⁺² − v⁻² = 4 sin θ sin γ` and
//! `P = (v⁺ − v⁻ cos 2θ) / sin 2θ`, `T₀ = T½(w₀, θ₀ − γ) + T½(w₀, θ₀ + γ)`, the horizontal
//! `D₀ = 2 sin θ₀ cos γ`. The same ten routes solve it, each by a closed form or bracketed
//! roots: where the slope makes a function non-monotone (uphill P(θ) at fixed w₀, V(θ), the
//! push-off branch) the roots of a log-spaced scan are refined and the longest feasible gait
//! among them is the answer (P(θ) at w₀ is scanned only where a lower bound of its slope over a
//! few intervals does not prove it increasing: `Family::rises_on_slope`). The scans of V(θ)
//! and of the push-off branch (`RootScan`; P(θ) is the push-off family's, `Family::levels`)
//! go from the top down and stop at the first root that is a gait, starting at the bound
//! arccos(2/3) − |γ| above which no steady gait keeps both margins (both stance angles must stay
//! below arccos(2/3)); only when no root below it is a gait do they scan above it, for the
//! longest root's error. Before any scan, the (w₀, V₀) route and the push-off branch's routes
//! try one bracket whose ends are those of the range a gait can lie in (for V(θ) at w₀,
//! [shortest step, arccos((w₀² + 2 + floor)/3) − |γ|]; for the branch, [shortest step, the
//! bound or the branch's end]): on those ranges V(θ) has no interior maximum, and along the
//! branch T₀ rises and V₀ falls (sampled by unit tests, not proved), so opposite signs at the
//! ends mean one root, the longest that can be a gait. Where the ends agree or the root is
//! refused, the scan decides. A slope of 0 is level ground: the level code, the same bits.

use std::f64::consts::FRAC_PI_2;

use super::family::{Family, push_off_tilted, shortest_step, snap};
use super::numeric::{brent, brent_with, golden_min};
use super::step::{Angle, half_step_times, margin, rise, too_steep};
use super::terrain::{Ground, Tilt};
use super::units::Units;
use super::{
    Attempt, Energy, GaitError, GroundForce, MAX_FEASIBLE_HALF_ANGLE, Margin, Reason, half_angle,
    positive, tol,
};

/// One quantity of a steady gait, as a caller names it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Quantity {
    /// θ₀, half the inter-leg angle at heel-strike, in [1e-12, π/2).
    HalfAngle(f64),
    /// 2θ₀, in [2e-12, π).
    InterlegAngle(f64),
    /// D₀ = 2 sin θ₀, in [2e-12, 2).
    StepLength(f64),
    /// w₀, the mid-stance speed.
    MidstanceSpeed(f64),
    /// P₀, the push-off impulse.
    PushOff(f64),
    /// V₀ = D₀ / T₀, the average forward speed.
    Speed(f64),
    /// T₀, the step time.
    StepTime(f64),
}

impl Quantity {
    /// The API name of the quantity.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Quantity::HalfAngle(_) => "half_angle",
            Quantity::InterlegAngle(_) => "interleg_angle",
            Quantity::StepLength(_) => "step_length",
            Quantity::MidstanceSpeed(_) => "midstance_speed",
            Quantity::PushOff(_) => "push_off",
            Quantity::Speed(_) => "speed",
            Quantity::StepTime(_) => "step_time",
        }
    }

    /// The value given.
    #[must_use]
    pub const fn value(self) -> f64 {
        match self {
            Quantity::HalfAngle(x)
            | Quantity::InterlegAngle(x)
            | Quantity::StepLength(x)
            | Quantity::MidstanceSpeed(x)
            | Quantity::PushOff(x)
            | Quantity::Speed(x)
            | Quantity::StepTime(x) => x,
        }
    }

    /// This quantity's value in gait `g`.
    #[must_use]
    pub fn of(self, g: &SteadyGait) -> f64 {
        match self {
            Quantity::HalfAngle(_) => g.half_angle,
            Quantity::InterlegAngle(_) => g.interleg_angle(),
            Quantity::StepLength(_) => g.step_length,
            Quantity::MidstanceSpeed(_) => g.midstance_speed,
            Quantity::PushOff(_) => g.push_off,
            Quantity::Speed(_) => g.speed,
            Quantity::StepTime(_) => g.step_time,
        }
    }

    const fn is_angle(self) -> bool {
        matches!(
            self,
            Quantity::HalfAngle(_) | Quantity::InterlegAngle(_) | Quantity::StepLength(_)
        )
    }

    /// The quantity if its value is in its domain.
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] naming it.
    pub fn validate(self) -> Result<Self, GaitError> {
        let name = self.name();
        let bad = |detail| {
            Err(GaitError::InvalidInput {
                quantity: name,
                detail,
            })
        };
        match self {
            Quantity::HalfAngle(x) => half_angle(name, x).map(|_| self),
            Quantity::InterlegAngle(x) => {
                if (2.0 * tol::MIN_HALF_ANGLE..std::f64::consts::PI).contains(&x) {
                    Ok(self)
                } else {
                    bad("must be an angle in [2e-12, π) rad")
                }
            }
            Quantity::StepLength(x) => {
                if (2.0 * tol::MIN_HALF_ANGLE..2.0).contains(&x) {
                    Ok(self)
                } else {
                    bad("must be a number in [2e-12, 2) leg lengths")
                }
            }
            Quantity::MidstanceSpeed(x)
            | Quantity::PushOff(x)
            | Quantity::Speed(x)
            | Quantity::StepTime(x) => positive(name, x).map(|_| self),
        }
    }
}

/// Two independent quantities that fix a steady gait: at most one of θ₀, 2θ₀, D₀, and any of
/// w₀, P₀, V₀, T₀.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitSpec {
    first: Quantity,
    second: Quantity,
    /// γ, rad, uphill positive; 0 on level ground.
    slope: f64,
}

impl GaitSpec {
    /// A validated pair.
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] when a value is out of its domain, when both are angles
    /// (θ₀, 2θ₀ and D₀ are one quantity), or when both are the same quantity.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::{GaitSpec, Quantity};
    /// let spec = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41)).unwrap();
    /// let gait = spec.solve().unwrap();
    /// assert!((gait.step_time - 0.73 / 0.41).abs() < 1e-12);
    /// assert!(GaitSpec::new(Quantity::HalfAngle(0.3), Quantity::StepLength(0.5)).is_err());
    /// ```
    pub fn new(first: Quantity, second: Quantity) -> Result<Self, GaitError> {
        let (first, second) = (first.validate()?, second.validate()?);
        if first.is_angle() && second.is_angle() {
            return Err(GaitError::InvalidInput {
                quantity: second.name(),
                detail: "half_angle, interleg_angle and step_length fix the same quantity: give at most one",
            });
        }
        if std::mem::discriminant(&first) == std::mem::discriminant(&second) {
            return Err(GaitError::InvalidInput {
                quantity: second.name(),
                detail: "a gait needs two different quantities",
            });
        }
        Ok(GaitSpec {
            first,
            second,
            slope: 0.0,
        })
    }

    /// The pair on a uniform slope γ (rad, uphill positive). On a slope `PushOff(0.0)` is
    /// allowed: a passive gait walks down a slope with no push-off at all.
    ///
    /// # Formula
    /// See [`Self::solve`] and the module's "On a slope": δ = γ every step,
    /// `v⁺² − v⁻² = 4 sin θ₀ sin γ`, `P₀ = (v⁺ − v⁻ cos 2θ₀) / sin 2θ₀`; with P₀ = 0 downhill
    /// `v⁺² = cot² 2θ₀ · 4 sin θ₀ sin|γ|`. Where (θ₀, P₀) has two gaits (uphill, when
    /// `P₀ sin 2θ₀ < √(2h)`) the one stable with θ and P fixed is taken:
    /// `v⁻ = (P₀ cos 2θ₀ + √(P₀² − 2h)) / sin 2θ₀`.
    ///
    /// # Errors
    /// As [`Self::new`]; [`GaitError::InvalidInput`] naming `slope` unless |γ| < arccos(2/3)
    /// ([`tol::MAX_SLOPE`]: every step needs |γ| < θ₀ < arccos(2/3)). A slope of 0 is
    /// [`Self::new`] (where a push-off of 0 is invalid: no level gait is passive).
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::{GaitSpec, Quantity};
    /// // The passive (rimless-wheel) gait down a slope of 0.05 rad at θ₀ = 0.3.
    /// let g = GaitSpec::with_slope(Quantity::HalfAngle(0.3), Quantity::PushOff(0.0), -0.05)
    ///     .unwrap()
    ///     .solve()
    ///     .unwrap();
    /// assert_eq!((g.push_off, g.slope), (0.0, -0.05));
    /// // v⁺² = cot² 2θ · 4 sin θ sin|γ| (MODEL.md).
    /// let want = (4.0 * 0.3f64.sin() * 0.05f64.sin()).sqrt() / 0.6f64.tan();
    /// assert!((g.after_heel_strike_speed - want).abs() < 1e-15);
    /// assert!(GaitSpec::with_slope(Quantity::HalfAngle(0.3), Quantity::PushOff(0.0), 0.0).is_err());
    /// ```
    pub fn with_slope(first: Quantity, second: Quantity, slope: f64) -> Result<Self, GaitError> {
        let ground = Ground::slope(slope)?;
        if ground.is_level() {
            return GaitSpec::new(first, second);
        }
        // A passive gait exists only on a slope: P₀ = 0 is valid there.
        let passive = |q: Quantity| match q {
            Quantity::PushOff(0.0) => (Quantity::PushOff(1.0), true),
            _ => (q, false),
        };
        let ((a, a_passive), (b, b_passive)) = (passive(first), passive(second));
        let spec = GaitSpec::new(a, b)?;
        let restore = |q: Quantity, was: bool| if was { Quantity::PushOff(0.0) } else { q };
        Ok(GaitSpec {
            first: restore(spec.first, a_passive),
            second: restore(spec.second, b_passive),
            slope,
        })
    }

    /// This gait on a slope γ: [`Self::with_slope`] of its two quantities.
    ///
    /// # Errors
    /// As [`Self::with_slope`].
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::{GaitSpec, Quantity};
    /// let level = GaitSpec::new(Quantity::StepLength(0.73), Quantity::Speed(0.41)).unwrap();
    /// let up = level.on_slope(0.05).unwrap().solve().unwrap();
    /// let flat = level.solve().unwrap();
    /// // Uphill at the same speed and step length costs more push-off, and climbs each step.
    /// assert!(up.push_off > flat.push_off);
    /// assert!((up.rise - 0.73 * 0.05f64.tan()).abs() < 1e-12);
    /// assert_eq!(level.on_slope(0.0).unwrap(), level);
    /// assert!(level.on_slope(1.0).is_err());
    /// ```
    pub fn on_slope(self, slope: f64) -> Result<Self, GaitError> {
        GaitSpec::with_slope(self.first, self.second, slope)
    }

    /// The slope γ, rad (0 on level ground).
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::{GaitSpec, Quantity};
    /// let spec = GaitSpec::new(Quantity::HalfAngle(0.3), Quantity::MidstanceSpeed(0.3)).unwrap();
    /// assert_eq!((spec.slope(), spec.on_slope(-0.02).unwrap().slope()), (0.0, -0.02));
    /// ```
    #[must_use]
    pub fn slope(&self) -> f64 {
        self.slope
    }

    /// The §5.1 human gait at a walking speed `v` in m/s: V₀ = v/√(gℓ) and, by Alexander and
    /// Maloiy's fit, D₀ = 1.25 V₀^0.6.
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] when `v` is not positive and finite; [`Reason::NoSolution`]
    /// when the fit gives a step of two leg lengths or more.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::{GaitSpec, Units};
    /// let units = Units::new(1.0, 10.0, 1.0).unwrap();
    /// let gait = GaitSpec::human(1.3, &units).unwrap().solve().unwrap();
    /// // §5.1: 2θ₀ = 0.7508, w₀ = 0.3702, P₀ = 0.2072, T₀ = 1.78.
    /// assert_eq!(format!("{:.4}", gait.interleg_angle()), "0.7508");
    /// assert_eq!(format!("{:.4}", gait.midstance_speed), "0.3702");
    /// assert_eq!(format!("{:.4}", gait.push_off), "0.2072");
    /// assert_eq!(format!("{:.2}", gait.step_time), "1.78");
    /// ```
    pub fn human(speed_mps: f64, units: &Units) -> Result<Self, GaitError> {
        let speed_mps = positive("human_speed_mps", speed_mps)?;
        let v0 = positive("human_speed_mps", units.speed_from_mps(speed_mps))?;
        let d0 = 1.25 * v0.powf(0.6);
        if !(2.0 * tol::MIN_HALF_ANGLE..2.0).contains(&d0) {
            return Err(GaitError::no_solution(format!(
                "at {speed_mps} m/s the human step-length fit D₀ = 1.25 V₀^0.6 gives {d0:e} leg lengths, outside [2e-12, 2)"
            )));
        }
        GaitSpec::new(Quantity::StepLength(d0), Quantity::Speed(v0))
    }

    /// The two quantities, as given.
    #[must_use]
    pub fn quantities(&self) -> (Quantity, Quantity) {
        (self.first, self.second)
    }

    /// Solves for the whole gait and checks it is feasible (corrected Eqn 14:
    /// 3 cos θ₀ − 2 > w₀², 0 < w₀ < 1).
    ///
    /// # Errors
    /// [`Reason::TakeoffBeforeHeelStrike`] (with the gait's margins) when the gait exists but
    /// leaves the ground; [`Reason::FallsBack`] when P₀ is too small for θ₀; [`Reason::AtRest`]
    /// when it would take unbounded time; [`Reason::NoSolution`] when no gait has both values.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::{GaitSpec, Quantity, Reason};
    /// // (P₀, T₀) is solved on the push-off branch θ ↦ w₀(θ); it gives back both values.
    /// let g = GaitSpec::new(Quantity::PushOff(0.2), Quantity::StepTime(1.8)).unwrap().solve().unwrap();
    /// assert!((g.push_off - 0.2).abs() < 1e-15 && (g.step_time - 1.8).abs() < 1e-12);
    /// // A long step at high speed leaves the ground (the corrected Eqn 14).
    /// let e = GaitSpec::new(Quantity::HalfAngle(0.6), Quantity::MidstanceSpeed(0.7)).unwrap().solve().unwrap_err();
    /// assert_eq!(e.reason(), Some(Reason::TakeoffBeforeHeelStrike));
    /// ```
    pub fn solve(&self) -> Result<SteadyGait, GaitError> {
        // The result is checked where it lies and returned as it is: unwrapped into a gait and
        // wrapped again, the gait (136 bytes since terrain) was copied twice more, by memcpy.
        let solved = if self.slope == 0.0 {
            self.solve_level()
        } else {
            self.solve_on_slope()
        };
        if let Ok(g) = &solved {
            let got = [self.first.of(g), self.second.of(g)];
            self.check(got, g.midstance_speed)?;
        }
        solved
    }

    /// A root search that ended on the edge of what doubles can hold (a w₀ below ~1e-300)
    /// finds a gait that does not have the given values (`got`, for the first and the second
    /// quantity; `w` its mid-stance speed): say so rather than return it.
    fn check(&self, got: [f64; 2], w: f64) -> Result<(), GaitError> {
        for (q, got) in [self.first, self.second].into_iter().zip(got) {
            let given = q.value();
            if !((got - given).abs() <= tol::SOLVE_CHECK * given) {
                let reason = if w < 1e-100 {
                    Reason::AtRest
                } else {
                    Reason::NoSolution
                };
                return Err(GaitError::physical(
                    reason,
                    format!(
                        "no steady gait with these values can be computed: the closest found has {} = {got:e}, not {given:e} (mid-stance speed {w:e})",
                        q.name(),
                    ),
                    None,
                ));
            }
        }
        Ok(())
    }

    /// The level routes (the code of every release before slopes).
    #[inline]
    fn solve_level(&self) -> Result<SteadyGait, GaitError> {
        let (mut theta, mut w, mut p, mut v, mut t) = (None, None, None, None, None);
        for q in [self.first, self.second] {
            match q {
                Quantity::HalfAngle(x) => theta = Some(x),
                Quantity::InterlegAngle(x) => theta = Some(0.5 * x),
                Quantity::StepLength(d) => theta = Some((0.5 * d).asin()),
                Quantity::MidstanceSpeed(x) => w = Some(x),
                Quantity::PushOff(x) => p = Some(x),
                Quantity::Speed(x) => v = Some(x),
                Quantity::StepTime(x) => t = Some(x),
            }
        }
        match (theta, w, p, v, t) {
            (Some(th), Some(w), ..) => SteadyGait::from_half_angle_and_midstance_speed(th, w),
            (Some(th), None, Some(p), ..) => from_angle_push_off(th, p),
            (Some(th), None, None, Some(v), _) => from_angle_time(th, 2.0 * th.sin() / v),
            (Some(th), None, None, None, Some(t)) => from_angle_time(th, t),
            (None, Some(w), Some(p), ..) => from_speed_push_off(w, p),
            (None, Some(w), None, Some(v), _) => from_speed_speed(w, v),
            (None, Some(w), None, None, Some(t)) => from_speed_time(w, t),
            (None, None, Some(p), Some(v), _) => from_push_off_speed(p, v),
            (None, None, Some(p), None, Some(t)) => from_push_off_time(p, t),
            (None, None, None, Some(v), Some(t)) => from_speed_and_time(v, t),
            _ => Err(GaitError::InvalidInput {
                quantity: self.second.name(),
                detail: "a gait needs two independent quantities",
            }),
        }
    }

    /// The routes on a slope γ ≠ 0 (see the module's "On a slope"). Kept out of line, so
    /// that the level routes in [`Self::solve`] are laid out (and inlined) as before slopes.
    #[inline(never)]
    fn solve_on_slope(&self) -> Result<SteadyGait, GaitError> {
        let slope = Slope::new(self.slope)?;
        let (mut theta, mut w, mut p, mut v, mut t) = (None, None, None, None, None);
        for q in [self.first, self.second] {
            match q {
                Quantity::HalfAngle(x) => theta = Some(x),
                Quantity::InterlegAngle(x) => theta = Some(0.5 * x),
                Quantity::StepLength(d) => theta = Some(slope.half_angle_of_length(d)?),
                Quantity::MidstanceSpeed(x) => w = Some(x),
                Quantity::PushOff(x) => p = Some(x),
                Quantity::Speed(x) => v = Some(x),
                Quantity::StepTime(x) => t = Some(x),
            }
        }
        match (theta, w, p, v, t) {
            (Some(th), Some(w), ..) => slope.assemble(th, w, None),
            (Some(th), None, Some(p), ..) => slope.by_angle_push_off(th, p),
            (Some(th), None, None, Some(v), _) => slope.by_angle_time(th, slope.length(th) / v),
            (Some(th), None, None, None, Some(t)) => slope.by_angle_time(th, t),
            (None, Some(w), Some(p), ..) => slope.by_speed_push_off(w, p),
            (None, Some(w), None, Some(v), _) => slope.by_speed_speed(w, v),
            (None, Some(w), None, None, Some(t)) => slope.by_speed_time(w, t),
            (None, None, Some(p), Some(v), _) => slope.by_push_off_and(p, |_, speed, _| speed - v),
            (None, None, Some(p), None, Some(t)) => slope.by_push_off_and(p, |time, _, _| time - t),
            (None, None, None, Some(v), Some(t)) => {
                let th = slope.half_angle_of_length(v * t)?;
                slope.by_angle_time(th, t)
            }
            _ => Err(GaitError::InvalidInput {
                quantity: self.second.name(),
                detail: "a gait needs two independent quantities",
            }),
        }
    }
}

/// A steady gait: every quantity, its energy and its ground-force margins.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyGait {
    /// θ₀.
    pub half_angle: f64,
    /// w₀.
    pub midstance_speed: f64,
    /// P₀ (Eqn 13).
    pub push_off: f64,
    /// v⁻, the stance-leg speed just before heel-strike (on level ground v₀ = v⁻ = v⁺).
    pub heel_strike_speed: f64,
    /// v⁺, just after heel-strike (on a slope v⁺² = v⁻² + 4 sin θ₀ sin γ).
    pub after_heel_strike_speed: f64,
    /// D₀ = 2 sin θ₀; on a slope the horizontal 2 sin θ₀ cos γ.
    pub step_length: f64,
    /// γ, the slope the gait walks on (rad, uphill positive; 0 on level ground).
    pub slope: f64,
    /// The rise per step, 2 sin θ₀ sin γ (0 on level ground).
    pub rise: f64,
    /// T₀ = 2 T½(w₀, θ₀); on a slope T½(w₀, θ₀ − γ) + T½(w₀, θ₀ + γ).
    pub step_time: f64,
    /// V₀ = D₀ / T₀.
    pub speed: f64,
    /// The energy books: in a steady gait the collision loss equals the push-off work less
    /// the height gained per step (on level ground, equals it).
    pub energy: Energy,
    /// The margins; on level ground before and after heel-strike they are equal (v⁺ = v⁻).
    pub ground_force: GroundForce,
}

impl SteadyGait {
    /// 2θ₀.
    #[must_use]
    pub fn interleg_angle(&self) -> f64 {
        2.0 * self.half_angle
    }

    /// The gait with half-angle θ₀ and mid-stance speed w₀, in closed form.
    ///
    /// # Formula
    /// `P₀ = tan θ₀ · √(w₀² + 4 sin²(θ₀/2))` (Eqn 13), `D₀ = 2 sin θ₀`, `T₀ = 2 T½(w₀, θ₀)`.
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] for values out of domain; [`Reason::TakeoffBeforeHeelStrike`]
    /// when `3 cos θ₀ − 2 ≤ w₀²` (the corrected Eqn 14); [`Reason::AtRest`] when T₀ is unbounded.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::SteadyGait;
    /// let g = SteadyGait::from_half_angle_and_midstance_speed(0.3754, 0.3702).unwrap();
    /// assert!((g.push_off - 0.2072).abs() < 1e-4);
    /// // The paper's printed Eqn 14 is reversed: this gait breaks it and is feasible.
    /// assert!(0.3754f64.cos() > (0.3702f64.powi(2) + 2.0) / 3.0);
    /// assert!(SteadyGait::from_half_angle_and_midstance_speed(0.82, 0.3).is_err());
    /// ```
    pub fn from_half_angle_and_midstance_speed(theta: f64, w: f64) -> Result<Self, GaitError> {
        assemble(
            half_angle("half_angle", theta)?,
            positive("midstance_speed", w)?,
            None,
        )
    }
}

/// Builds the gait from θ₀, w₀ (and P₀ when the caller fixed it) and checks feasibility.
fn assemble(theta: f64, w: f64, push_off: Option<f64>) -> Result<SteadyGait, GaitError> {
    if !(theta >= tol::MIN_HALF_ANGLE) {
        return Err(GaitError::no_solution(format!(
            "the steady gait would need a half-angle of {theta:e} rad, below the shortest step (1e-12)"
        )));
    }
    if !(w <= tol::INPUT_CEILING) {
        return Err(GaitError::physical(
            Reason::TakeoffBeforeHeelStrike,
            format!(
                "the steady gait with θ₀ = {theta:e} would need a mid-stance speed of {w:e}: far past take-off (w₀ < 1)"
            ),
            None,
        ));
    }
    let v = (w * w + rise(theta)).sqrt();
    let p = push_off.unwrap_or_else(|| theta.tan() * v);
    let m = margin(w, theta);
    let ground_force = GroundForce {
        midstance: 1.0 - w * w,
        before_heel_strike: m,
        after_heel_strike: m,
    };
    let failed = ground_force.below(tol::FORCE_FLOOR);
    if !failed.is_empty() {
        let detail = format!(
            "the steady gait with θ₀ = {theta}, w₀ = {w} leaves the ground (margin {m:.6}): feasible gaits need 3 cos θ₀ − 2 > w₀² (Eqn 14, corrected)"
        );
        let attempt = Attempt {
            half_angle: theta,
            push_off: p,
            ground_force,
            failed_margins: failed,
        };
        return Err(GaitError::physical(
            Reason::TakeoffBeforeHeelStrike,
            detail,
            Some(attempt),
        ));
    }
    let Some(half) = super::half_step_time(w, theta) else {
        return Err(GaitError::physical(
            Reason::AtRest,
            format!("a steady gait with mid-stance speed {w:e} never finishes a step"),
            None,
        ));
    };
    let step_length = 2.0 * theta.sin();
    let step_time = 2.0 * half;
    let speed = step_length / step_time;
    // A root search driven by an extreme input (a step time of 5e-324, say) can land on
    // θ₀ = 0: a step of no length in no time, whose speed and cost would be 0/0.
    if !(step_length > 0.0 && step_time > 0.0 && speed.is_finite()) {
        return Err(GaitError::no_solution(format!(
            "no steady gait here: the step would have length {step_length:e} and last {step_time:e}"
        )));
    }
    Ok(SteadyGait {
        half_angle: theta,
        midstance_speed: w,
        push_off: p,
        heel_strike_speed: v,
        after_heel_strike_speed: v,
        step_length,
        slope: 0.0,
        rise: 0.0,
        step_time,
        speed,
        energy: Energy::of(p, v, v, step_length),
        ground_force,
    })
}

/// The root-finder failed where the interval was bracketed by construction; report it as
/// "no solution" rather than panic.
fn numeric_failure(what: &str) -> GaitError {
    GaitError::no_solution(format!("the root search for {what} did not converge"))
}

/// (θ₀, P₀): `w₀ = √((P₀ / tan θ₀)² − 4 sin²(θ₀/2))` when positive.
fn from_angle_push_off(theta: f64, p: f64) -> Result<SteadyGait, GaitError> {
    let v = p / theta.tan();
    let two_s = 2.0 * (0.5 * theta).sin();
    let w_sq = (v - two_s) * (v + two_s);
    if !(w_sq > 0.0) {
        let reason = if w_sq == 0.0 {
            Reason::AtRest
        } else {
            Reason::FallsBack
        };
        return Err(GaitError::physical(
            reason,
            format!(
                "with θ₀ = {theta} a push-off of {p} leaves the walker {} at mid-stance: a steady gait needs P₀ > {}",
                if w_sq == 0.0 { "at rest" } else { "short of" },
                theta.tan() * two_s
            ),
            None,
        ));
    }
    assemble(theta, w_sq.sqrt(), Some(p))
}

/// (θ₀, T₀): w₀ solves `2 T½(w₀, θ₀) = T₀`; T½ decreases in w, bounded by
/// `θ/√(w² + 4 sin²(θ/2)) ≤ T½ ≤ θ/w`. Solved in ln w, where T½ is nearly linear for small w.
fn from_angle_time(theta: f64, t: f64) -> Result<SteadyGait, GaitError> {
    let tau = 0.5 * t;
    if !(tau.is_finite() && tau > 0.0) {
        return Err(GaitError::no_solution(format!(
            "no steady gait has step time {t}"
        )));
    }
    let f = |u: f64| super::half_step_time(u.exp(), theta).map_or(f64::INFINITY, |h| h - tau);
    let w_hi = (theta / tau).min(tol::INPUT_CEILING);
    let w_lo_sq = (theta / tau).powi(2) - rise(theta);
    let f_hi = f(w_hi.ln());
    if f_hi > 0.0 {
        return Err(GaitError::physical(
            Reason::TakeoffBeforeHeelStrike,
            format!(
                "a steady gait with θ₀ = {theta} and T₀ = {t} would need a mid-stance speed above 1e6"
            ),
            None,
        ));
    }
    let mut lo = if w_lo_sq > 0.0 { w_lo_sq.sqrt() } else { w_hi };
    let mut f_lo = f(lo.ln());
    while f_lo <= 0.0 && lo > 0.0 {
        // T½ grows like 2 ln(1/w) as w → 0: a factor 1e-3 adds about 14 to it.
        if lo < 1e-290 {
            return Err(GaitError::physical(
                Reason::AtRest,
                format!(
                    "a step time of {t} with θ₀ = {theta} needs a mid-stance speed below 1e-290: at rest"
                ),
                None,
            ));
        }
        lo *= 1e-3;
        f_lo = f(lo.ln());
    }
    let u = brent_with(f, lo.ln(), f_lo, w_hi.ln(), f_hi).map_err(|_| numeric_failure("w₀"))?;
    assemble(theta, u.exp(), None)
}

/// (w₀, P₀): θ₀ is the one root of `tan θ · √(w₀² + 4 sin²(θ/2)) = P₀` (increasing in θ),
/// bracketed by `atan(P₀/√(w₀² + 2)) ≤ θ₀ ≤ atan(P₀/w₀)`.
fn from_speed_push_off(w: f64, p: f64) -> Result<SteadyGait, GaitError> {
    let f = |th: f64| th.tan() * (w * w + rise(th)).sqrt() - p;
    let (lo, hi) = ((p / (w * w + 2.0).sqrt()).atan(), (p / w).atan());
    let theta = brent(f, lo, hi).map_err(|_| numeric_failure("θ₀"))?;
    assemble(theta, w, Some(p))
}

/// (w₀, T₀): θ₀ solves `2 T½(w₀, θ) = T₀`, increasing in θ, bracketed by
/// `w₀ T₀/2 ≤ θ₀ ≤ (T₀/2) √(w₀² + 2)`.
fn from_speed_time(w: f64, t: f64) -> Result<SteadyGait, GaitError> {
    let tau = 0.5 * t;
    let top = FRAC_PI_2 * (1.0 - f64::EPSILON);
    let f = |th: f64| super::half_step_time(w, th).map_or(f64::INFINITY, |h| h - tau);
    let lo = (w * tau).min(top);
    let hi = (tau * (w * w + 2.0).sqrt()).min(top);
    let (f_lo, f_hi) = (f(lo), f(hi));
    if f_hi < 0.0 {
        return Err(GaitError::no_solution(format!(
            "a steady gait at w₀ = {w} with T₀ = {t} would need legs past horizontal (θ₀ ≥ π/2)"
        )));
    }
    let theta = brent_with(f, lo, f_lo, hi, f_hi).map_err(|_| numeric_failure("θ₀"))?;
    assemble(theta, w, None)
}

/// (w₀, V₀): V(θ) = sin θ / T½(w₀, θ) increases from V(0⁺) = w₀ on the feasible range
/// θ ≤ arccos((w₀² + 2)/3); past it V has one maximum, searched only to report margins.
fn from_speed_speed(w: f64, v: f64) -> Result<SteadyGait, GaitError> {
    let speed_at = |th: f64| {
        if th == 0.0 {
            w
        } else {
            super::half_step_time(w, th).map_or(0.0, |h| th.sin() / h)
        }
    };
    if v <= w {
        return Err(GaitError::no_solution(format!(
            "every steady gait with w₀ = {w} is faster than V₀ = {v} (V₀ → w₀ only as the step length → 0)"
        )));
    }
    let cos_f = (w * w + 2.0 + tol::FORCE_FLOOR + tol::MARGIN_SLACK) / 3.0;
    let theta_f = if cos_f < 1.0 { cos_f.acos() } else { 0.0 };
    let f = |th: f64| speed_at(th) - v;
    let f_f = f(theta_f);
    if theta_f > 0.0 && f_f >= 0.0 {
        let theta = brent_with(f, 0.0, w - v, theta_f, f_f).map_err(|_| numeric_failure("θ₀"))?;
        return assemble(theta, w, None);
    }
    // Past the feasible range: find the gait anyway, to say which margins it breaks.
    let top = FRAC_PI_2 * (1.0 - f64::EPSILON);
    let (th_max, neg_v_max) = golden_min(|th| -speed_at(th), theta_f, top);
    if -neg_v_max >= v {
        let theta = brent(f, theta_f, th_max).map_err(|_| numeric_failure("θ₀"))?;
        return assemble(theta, w, None);
    }
    Err(GaitError::no_solution(format!(
        "no steady gait with w₀ = {w} is as fast as V₀ = {v} (the fastest, at θ₀ = {th_max:.6}, has V₀ = {:.6})",
        -neg_v_max
    )))
}

/// With P₀ fixed, w₀(θ) = √((P₀/tan θ)² − 4 sin²(θ/2)) is real on (0, θ_P), where θ_P solves
/// `P₀ cos θ = 2 sin(θ/2) sin θ`; along it T₀ increases from 0 to ∞ and V₀ falls from ∞ to 0.
fn push_off_branch(p: f64) -> Result<(f64, impl Fn(f64) -> Option<f64>), GaitError> {
    let theta_p = brent(
        |th| p * th.cos() - 2.0 * (0.5 * th).sin() * th.sin(),
        0.0,
        FRAC_PI_2,
    )
    .map_err(|_| numeric_failure("θ_P"))?;
    let w_of = move |th: f64| {
        let v = p / th.tan();
        let two_s = 2.0 * (0.5 * th).sin();
        let w_sq = (v - two_s) * (v + two_s);
        (w_sq > 0.0 && w_sq.is_finite()).then(|| w_sq.sqrt())
    };
    Ok((theta_p, w_of))
}

/// (P₀, T₀): the one θ on the push-off branch with `2 T½(w₀(θ), θ) = T₀`.
fn from_push_off_time(p: f64, t: f64) -> Result<SteadyGait, GaitError> {
    let (theta_p, w_of) = push_off_branch(p)?;
    let f = |th: f64| {
        w_of(th)
            .and_then(|w| super::half_step_time(w, th))
            .map_or(f64::INFINITY, |h| 2.0 * h - t)
    };
    let theta =
        brent_with(f, 0.0, -t, theta_p, f64::INFINITY).map_err(|_| numeric_failure("θ₀"))?;
    let w = w_of(theta).ok_or_else(|| numeric_failure("w₀"))?;
    assemble(theta, w, Some(p))
}

/// (P₀, V₀): the one θ on the push-off branch with `sin θ / T½(w₀(θ), θ) = V₀`.
fn from_push_off_speed(p: f64, v: f64) -> Result<SteadyGait, GaitError> {
    let (theta_p, w_of) = push_off_branch(p)?;
    let f = |th: f64| {
        w_of(th)
            .and_then(|w| super::half_step_time(w, th))
            .map_or(-v, |h| th.sin() / h - v)
    };
    let theta =
        brent_with(f, 0.0, f64::INFINITY, theta_p, -v).map_err(|_| numeric_failure("θ₀"))?;
    let w = w_of(theta).ok_or_else(|| numeric_failure("w₀"))?;
    assemble(theta, w, Some(p))
}

/// (V₀, T₀): D₀ = V₀T₀ fixes θ₀; then (θ₀, T₀).
fn from_speed_and_time(v: f64, t: f64) -> Result<SteadyGait, GaitError> {
    let d = v * t;
    if !(d < 2.0) {
        return Err(GaitError::no_solution(format!(
            "V₀ · T₀ = {d} leg lengths: a step is shorter than 2 leg lengths"
        )));
    }
    from_angle_time((0.5 * d).asin(), t)
}

/// A uniform slope γ ≠ 0 and the steady gaits on it (see the module's "On a slope").
struct Slope {
    ground: Ground,
    /// cos γ, as the step's [`Tilt`] has it (cos δ), so that a step length solved for and the
    /// one [`Slope::assemble`] reports are the same.
    cos_gamma: f64,
    /// The shortest step the slope allows (θ just above |γ|), found when a route first needs
    /// it ([`Slope::lo`]): the closed-form routes never do.
    lo: std::cell::OnceCell<f64>,
}

/// Sample points of the scans for roots on a slope (log-spaced from the shortest step).
const SLOPE_SCAN_POINTS: usize = 96;

/// Below this mid-stance speed the push-off branch's scan takes the step time itself rather
/// than its bounds: near the branch's end (w₀ → 0) the time grows without bound, and where it
/// stops being defined the scan must stop too.
const SLOPE_BOUND_MIN_SPEED: f64 = 1e-6;

impl Slope {
    fn new(gamma: f64) -> Result<Self, GaitError> {
        let ground = Ground::slope(gamma)?;
        Ok(Slope {
            ground,
            cos_gamma: Tilt::cos_slope(&ground),
            lo: std::cell::OnceCell::new(),
        })
    }

    /// The shortest step the slope allows ([`shortest_step`]).
    fn lo(&self) -> f64 {
        *self.lo.get_or_init(|| shortest_step(&self.ground))
    }

    /// The horizontal step length 2 sin θ cos γ.
    fn length(&self, theta: f64) -> f64 {
        2.0 * theta.sin() * self.cos_gamma
    }

    /// θ₀ from the horizontal step length D₀ = 2 sin θ₀ cos γ.
    fn half_angle_of_length(&self, d: f64) -> Result<f64, GaitError> {
        let x = d / (2.0 * self.cos_gamma);
        if !(x < 1.0) {
            return Err(GaitError::no_solution(format!(
                "on this slope a horizontal step length of {d} would need legs past horizontal (D₀ < 2 cos γ = {:.6})",
                2.0 * self.cos_gamma
            )));
        }
        Ok(x.asin())
    }

    /// T₀ = T½(w, θ − γ) + T½(w, θ + γ), when defined.
    fn time(&self, w: f64, theta: f64) -> Option<f64> {
        let tilt = Tilt::new(&self.ground, Angle::new(theta))?;
        time_tilted(w, &tilt)
    }

    /// The gait (θ₀, w₀) on the slope, P₀ from the closed form unless given, checked.
    fn assemble(&self, theta: f64, w: f64, push_off: Option<f64>) -> Result<SteadyGait, GaitError> {
        self.assemble_at(theta, w, push_off, None)
    }

    /// [`Slope::assemble`], with θ's [`Angle`] and [`Tilt`] when the caller has them already.
    fn assemble_at(
        &self,
        theta: f64,
        w: f64,
        push_off: Option<f64>,
        at: Option<(Angle, Tilt)>,
    ) -> Result<SteadyGait, GaitError> {
        if !(theta >= tol::MIN_HALF_ANGLE) {
            return Err(GaitError::no_solution(format!(
                "the steady gait would need a half-angle of {theta:e} rad, below the shortest step (1e-12)"
            )));
        }
        if !(w <= tol::INPUT_CEILING) {
            return Err(GaitError::physical(
                Reason::TakeoffBeforeHeelStrike,
                format!(
                    "the steady gait with θ₀ = {theta:e} would need a mid-stance speed of {w:e}: far past take-off (w₀ < 1)"
                ),
                None,
            ));
        }
        if !(w > 0.0) {
            return Err(GaitError::physical(
                Reason::AtRest,
                format!("a steady gait with θ₀ = {theta} would be at rest (w₀ = {w:e})"),
                None,
            ));
        }
        let (angle, tilt) = match at {
            Some(at) => at,
            None => {
                let angle = Angle::new(theta);
                let Some(tilt) = Tilt::new(&self.ground, angle) else {
                    return Err(too_steep(theta, &self.ground));
                };
                (angle, tilt)
            }
        };
        let v_minus = (w * w + tilt.before.rise()).sqrt();
        let v_plus = (w * w + tilt.after.rise()).sqrt();
        let p =
            push_off.unwrap_or_else(|| snap(push_off_tilted(w, w, angle, &tilt), f64::INFINITY));
        let ground_force = GroundForce {
            midstance: 1.0 - w * w,
            before_heel_strike: tilt.before.margin(w),
            after_heel_strike: tilt.after.margin(w),
        };
        let failed = ground_force.below(tol::FORCE_FLOOR);
        let attempt = Attempt {
            half_angle: theta,
            push_off: p,
            ground_force,
            failed_margins: failed.clone(),
        };
        if !failed.is_empty() {
            let reason = if failed == [Margin::AfterHeelStrike] {
                Reason::TakeoffAfterHeelStrike
            } else {
                Reason::TakeoffBeforeHeelStrike
            };
            let detail = format!(
                "the steady gait with θ₀ = {theta}, w₀ = {w} on a slope of {} rad leaves the ground (margins {:.6} before, {:.6} after heel-strike): it needs cos(θ₀ ∓ γ) > w₀² + 4 sin²((θ₀ ∓ γ)/2)",
                self.ground.slope_angle().unwrap_or(0.0),
                ground_force.before_heel_strike,
                ground_force.after_heel_strike
            );
            return Err(GaitError::physical(reason, detail, Some(attempt)));
        }
        if p < 0.0 {
            return Err(GaitError::physical(
                Reason::NegativePushOff,
                format!(
                    "down this slope the steady gait with θ₀ = {theta}, w₀ = {w} would have to brake (P₀ = {p:.6} < 0)"
                ),
                Some(attempt),
            ));
        }
        let (Some(t1), Some(t2)) =
            half_step_times((w, v_minus, tilt.before), (w, v_plus, tilt.after))
        else {
            return Err(GaitError::physical(
                Reason::AtRest,
                format!("a steady gait with mid-stance speed {w:e} never finishes a step"),
                None,
            ));
        };
        let step_length = 2.0 * angle.sin() * tilt.cos_delta;
        let step_time = t1 + t2;
        let speed = step_length / step_time;
        if !(step_length > 0.0 && step_time > 0.0 && speed.is_finite()) {
            return Err(GaitError::no_solution(format!(
                "no steady gait here: the step would have length {step_length:e} and last {step_time:e}"
            )));
        }
        Ok(SteadyGait {
            half_angle: theta,
            midstance_speed: w,
            push_off: p,
            heel_strike_speed: v_minus,
            after_heel_strike_speed: v_plus,
            step_length,
            slope: self.ground.slope_angle().unwrap_or(0.0),
            rise: tilt.rise,
            step_time,
            speed,
            energy: Energy::on_terrain(p, v_minus, v_plus, step_length, tilt.rise),
            ground_force,
        })
    }

    /// w₀ on the push-off branch: v⁻ = (P cos 2θ + √(P² − 2h)) / sin 2θ (the steady step map
    /// v⁺ = P sin 2θ + v⁻ cos 2θ with v⁺² = v⁻² + 2h, solved for v⁻; the root that is Eqn 13
    /// on level ground), then w₀² = v⁻² − 4 sin²((θ − γ)/2). `Err(reason)` when there is none.
    fn push_off_branch(&self, theta: f64, p: f64) -> Result<f64, Reason> {
        let angle = Angle::new(theta);
        let tilt = Tilt::new(&self.ground, angle).ok_or(Reason::StepTooSteep)?;
        push_off_branch_tilted(angle, &tilt, p)
    }

    /// (θ₀, P₀) on the slope.
    fn by_angle_push_off(&self, theta: f64, p: f64) -> Result<SteadyGait, GaitError> {
        let angle = Angle::new(theta);
        let Some(tilt) = Tilt::new(&self.ground, angle) else {
            return Err(too_steep(theta, &self.ground));
        };
        match push_off_branch_tilted(angle, &tilt, p) {
            Ok(w) => self.assemble_at(theta, w, Some(p), Some((angle, tilt))),
            Err(reason) => Err(GaitError::physical(
                reason,
                format!(
                    "with θ₀ = {theta} on this slope a push-off of {p} leaves the walker {} at mid-stance: no steady gait",
                    if reason == Reason::AtRest {
                        "at rest"
                    } else {
                        "short of"
                    }
                ),
                None,
            )),
        }
    }

    /// (θ₀, T₀): T₀(w) decreases in w and is at most 2θ₀/w; solved in ln w.
    fn by_angle_time(&self, theta: f64, t: f64) -> Result<SteadyGait, GaitError> {
        if !(t.is_finite() && t > 0.0) {
            return Err(GaitError::no_solution(format!(
                "no steady gait has step time {t}"
            )));
        }
        if Tilt::new(&self.ground, Angle::new(theta)).is_none() {
            return Err(too_steep(theta, &self.ground));
        }
        let f = |u: f64| self.time(u.exp(), theta).map_or(f64::INFINITY, |h| h - t);
        let w_hi = (2.0 * theta / t).min(tol::INPUT_CEILING);
        let f_hi = f(w_hi.ln());
        if f_hi > 0.0 {
            return Err(GaitError::physical(
                Reason::TakeoffBeforeHeelStrike,
                format!(
                    "a steady gait with θ₀ = {theta} and T₀ = {t} would need a mid-stance speed above 1e6"
                ),
                None,
            ));
        }
        let mut lo = w_hi;
        let mut f_lo = f_hi;
        while f_lo <= 0.0 {
            if lo < 1e-290 {
                return Err(GaitError::physical(
                    Reason::AtRest,
                    format!(
                        "a step time of {t} with θ₀ = {theta} needs a mid-stance speed below 1e-290: at rest"
                    ),
                    None,
                ));
            }
            lo *= 1e-3;
            f_lo = f(lo.ln());
        }
        let u = brent_with(f, lo.ln(), f_lo, w_hi.ln(), f_hi).map_err(|_| numeric_failure("w₀"))?;
        self.assemble(theta, u.exp(), None)
    }

    /// (w₀, T₀): T₀(θ) increases in θ (both stance angles do).
    fn by_speed_time(&self, w: f64, t: f64) -> Result<SteadyGait, GaitError> {
        let top = FRAC_PI_2 * (1.0 - f64::EPSILON);
        let f = |th: f64| self.time(w, th).map_or(f64::INFINITY, |h| h - t);
        let (f_lo, f_hi) = (f(self.lo()), f(top));
        if !(f_lo <= 0.0) {
            return Err(GaitError::no_solution(format!(
                "on this slope every steady gait at w₀ = {w} takes longer than T₀ = {t} (the shortest step, θ₀ = {:.6}, takes {:.6})",
                self.lo(),
                f_lo + t
            )));
        }
        if f_hi < 0.0 {
            return Err(GaitError::no_solution(format!(
                "a steady gait at w₀ = {w} with T₀ = {t} would need legs past horizontal (θ₀ ≥ π/2)"
            )));
        }
        let theta = brent_with(f, self.lo(), f_lo, top, f_hi).map_err(|_| numeric_failure("θ₀"))?;
        self.assemble(theta, w, None)
    }

    /// (w₀, P₀): the roots of the steady family P(θ) = P₀ (wᵢ = wᵢ₊₁ = w₀ on the slope), the
    /// longest feasible one.
    fn by_speed_push_off(&self, w: f64, p: f64) -> Result<SteadyGait, GaitError> {
        let roots = Family::on(w, w, &self.ground).levels(MAX_FEASIBLE_HALF_ANGLE, p);
        self.longest(roots, |th| self.assemble(th, w, Some(p)), || {
            format!("on this slope no steady gait at w₀ = {w} with a step below arccos(2/3) has P₀ = {p}")
        })
    }

    /// (w₀, V₀): the longest feasible root of 2 sin θ cos γ / T₀(θ) = V₀, from one bracket
    /// where the ends of the feasible range decide it ([`Slope::speed_speed_bracketed`]),
    /// otherwise from a scan.
    fn by_speed_speed(&self, w: f64, v: f64) -> Result<SteadyGait, GaitError> {
        let f = |th: f64| {
            self.time(w, th)
                .map_or(f64::NAN, |h| self.length(th) / h - v)
        };
        if let Some(gait) = self.speed_speed_bracketed(w, f) {
            return Ok(gait);
        }
        longest_root(
            f,
            f,
            |th| defined_or_not(f(th)),
            (self.lo(), FRAC_PI_2 * (1.0 - f64::EPSILON)),
            self.feasible_hi(),
            |th| self.assemble(th, w, None),
            || no_speed_gait(w, v),
        )
    }

    /// θ_f = arccos((w₀² + 2 + floor)/3) − |γ|: at w₀ a steady gait keeps both margins
    /// exactly below it (its larger stance angle θ + |γ| below arccos((w₀² + 2 + floor)/3),
    /// Eqns 3 and 7), so no longer step is a gait. Taken with the floor lowered by
    /// `MARGIN_SLACK`, so that it lies above every step whose rounded margins pass; `None` when
    /// no step above the shortest is below it.
    fn margin_top(&self, w: f64) -> Option<f64> {
        let gamma = self.ground.slope_angle()?;
        let cos_f = (w * w + 2.0 + tol::FORCE_FLOOR - tol::MARGIN_SLACK) / 3.0;
        if !(cos_f < 1.0) {
            return None;
        }
        let top = (cos_f.acos() - gamma.abs()).min(FRAC_PI_2 * (1.0 - f64::EPSILON));
        (top > self.lo()).then_some(top)
    }

    /// The (w₀, V₀) gait from one bracketed root of `f` = V(θ) − V₀, when the ends of the
    /// range where a gait at w₀ keeps its margins decide it; `None` to leave it to the scan.
    ///
    /// No root above θ_f ([`Slope::margin_top`]) is a gait. On [shortest step, θ_f], V(θ)
    /// rises, falls, or falls to one minimum and rises: never a maximum inside (MODEL.md has no
    /// proof; the unit test `speed_at_a_fixed_midstance_speed_has_no_maximum_inside_the_feasible_range`
    /// samples it over slopes and speeds). So where V − V₀ has opposite signs at the two ends it has
    /// exactly one root between them, which is the longest root that can be a gait; when that
    /// root is refused (a negative push-off downhill), or the ends have one sign (no root, or
    /// two about the minimum), the scan decides, as before.
    fn speed_speed_bracketed(&self, w: f64, f: impl Fn(f64) -> f64) -> Option<SteadyGait> {
        let top = self.margin_top(w)?;
        let (f_lo, f_top) = (f(self.lo()), f(top));
        if !(f_lo.is_finite() && f_top.is_finite() && f_lo * f_top < 0.0) {
            return None;
        }
        let theta = brent_with(f, self.lo(), f_lo, top, f_top).ok()?;
        self.assemble(theta, w, None).ok()
    }

    /// The bound above which no steady gait on this slope is feasible ([`feasible_bound`]).
    fn feasible_hi(&self) -> f64 {
        feasible_bound(self.ground.slope_angle().unwrap_or(0.0))
    }

    /// (P₀, V₀) or (P₀, T₀): along the push-off branch θ ↦ w₀(θ), the roots of `value` on a
    /// scan, the longest feasible one. `value(T₀, V₀, θ)` must be monotone in T₀ (with
    /// V₀ = D₀/T₀): so it is for both routes.
    ///
    /// The scan's samples skip the step time where its bounds settle the sign: T½(w, φ) =
    /// ∫₀^φ dψ/√(w² + 4 sin²(ψ/2)) lies between φ/v(φ) and φ/w (the speed rises from w at
    /// mid-stance to v(φ)), so T₀ lies between (θ − γ)/v⁻ + (θ + γ)/v⁺ and 2θ/w₀, and where
    /// `value` has one sign at both ends it has that sign at T₀. Only the samples near a root
    /// need the two R_F; the roots are the same as from every sample's exact value.
    fn by_push_off_and(
        &self,
        p: f64,
        value: impl Fn(f64, f64, f64) -> f64,
    ) -> Result<SteadyGait, GaitError> {
        let exact = |th: f64| self.push_off_value(p, &value, th);
        let gamma = self.ground.slope_angle().unwrap_or(0.0);
        let scan = |th: f64| {
            let angle = Angle::new(th);
            let Some(tilt) = Tilt::new(&self.ground, angle) else {
                return f64::NAN;
            };
            let Ok(w) = push_off_branch_tilted(angle, &tilt, p) else {
                return f64::NAN;
            };
            let length = self.length(th);
            if w > SLOPE_BOUND_MIN_SPEED {
                let v_minus = (w * w + tilt.before.rise()).sqrt();
                let v_plus = (w * w + tilt.after.rise()).sqrt();
                // Widened by 1e-12 for the rounding of the bounds themselves.
                let t_lo = ((th - gamma) / v_minus + (th + gamma) / v_plus) * (1.0 - 1e-12);
                let t_hi = (2.0 * th / w) * (1.0 + 1e-12);
                let (a, b) = (
                    value(t_lo, length / t_lo, th),
                    value(t_hi, length / t_hi, th),
                );
                if a.is_finite() && b.is_finite() && a != 0.0 && a.signum() == b.signum() {
                    return a;
                }
            }
            // The same bits as `exact`: the same angle, tilt and w₀, the same step time.
            time_tilted(w, &tilt).map_or(f64::NAN, |t| value(t, length / t, th))
        };
        if let Some(gait) = self.push_off_bracketed(p, exact) {
            return Ok(gait);
        }
        self.push_off_gait(p, scan, exact, |th| self.branch_depth(p, th))
    }

    /// The gait on the push-off branch of `p` from one bracketed root of `exact` (a route's
    /// value, monotone in T₀), when the branch's ends decide it; `None` to leave it to the scan.
    ///
    /// The branch starts at the shortest step, and its first stretch is an interval on which
    /// w₀² falls: to 0, or to where P² = 2h ends it; any further stretch lies above the
    /// feasible bound b = arccos(2/3) − |γ| (no steady gait there keeps its margins). Along the
    /// first stretch T₀ rises and V₀ falls. (No proof; the unit test
    /// `the_push_off_branch_is_one_stretch_with_a_rising_step_time_below_the_feasible_bound`
    /// samples slopes and push-offs.) So the top of the bracket is b where the branch reaches
    /// it, else the branch's end, found by Brent's method on w₀² (on P² − 2h past the end),
    /// and where `exact` has opposite signs at the two ends its one root between them is the
    /// longest that can be a gait. When that root is refused, or the signs agree, the scan
    /// decides, as before.
    fn push_off_bracketed(&self, p: f64, exact: impl Fn(f64) -> f64) -> Option<SteadyGait> {
        let (lo, b) = (self.lo(), self.feasible_hi());
        if !(b > lo) {
            return None;
        }
        let top = if self.branch_depth(p, b) > 0.0 {
            b
        } else {
            // w₀² where the branch is defined, P² − 2h (negative) past it: one sign up to the
            // end of the first stretch and the other past it, continuous where the branch ends
            // at w₀ = 0 and a jump where P² = 2h ends it (Brent closes on either).
            let depth = |th: f64| {
                let angle = Angle::new(th);
                Tilt::new(&self.ground, angle).map_or(f64::NAN, |tilt| {
                    branch_speed_squared(angle, &tilt, p)
                        .unwrap_or_else(|| branch_discriminant(&tilt, p))
                })
            };
            let (d_lo, d_b) = (depth(lo), depth(b));
            if !(d_lo > 0.0 && d_b <= 0.0) {
                return None;
            }
            let end = brent_with(depth, lo, d_lo, b, d_b).ok()?;
            // The last few doubles below the end, for one where the branch is defined.
            let mut top = end;
            for _ in 0..8 {
                if self.branch_depth(p, top) > 0.0 {
                    break;
                }
                top -= 4.0 * f64::EPSILON * top;
            }
            if !(self.branch_depth(p, top) > 0.0) {
                return None;
            }
            top
        };
        let (f_lo, f_top) = (exact(lo), exact(top));
        if !(f_lo.is_finite() && f_top.is_finite() && f_lo * f_top < 0.0) {
            return None;
        }
        let theta = brent_with(exact, lo, f_lo, top, f_top).ok()?;
        self.push_off_gait_at(p, theta).ok()
    }

    /// w₀² on the push-off branch of `p` at θ: positive exactly where the branch is defined
    /// (see [`push_off_branch_tilted`]), continuous where it ends at w₀ = 0; NaN where P² < 2h
    /// or the step is too steep.
    fn branch_depth(&self, p: f64, th: f64) -> f64 {
        let angle = Angle::new(th);
        Tilt::new(&self.ground, angle).map_or(f64::NAN, |tilt| {
            branch_speed_squared(angle, &tilt, p).map_or(f64::NAN, |w_sq| {
                if w_sq.is_finite() { w_sq } else { f64::NAN }
            })
        })
    }

    /// `value` at θ on the push-off branch, from the exact step time; NaN off the branch.
    fn push_off_value(&self, p: f64, value: impl Fn(f64, f64, f64) -> f64, th: f64) -> f64 {
        match self.push_off_branch(th, p) {
            Ok(w) => self
                .time(w, th)
                .map_or(f64::NAN, |t| value(t, self.length(th) / t, th)),
            Err(_) => f64::NAN,
        }
    }

    /// The gait at the longest feasible root on the push-off branch of `p`, from a scan of
    /// `scan` refined on `exact` (see [`RootScan`]), `depth` saying where they are defined.
    fn push_off_gait(
        &self,
        p: f64,
        scan: impl Fn(f64) -> f64,
        exact: impl Fn(f64) -> f64,
        depth: impl Fn(f64) -> f64,
    ) -> Result<SteadyGait, GaitError> {
        longest_root(
            scan,
            exact,
            depth,
            (self.lo(), FRAC_PI_2 * (1.0 - f64::EPSILON)),
            self.feasible_hi(),
            |th| self.push_off_gait_at(p, th),
            || no_push_off_gait(p),
        )
    }

    /// The gait at θ on the push-off branch of `p`, checked.
    fn push_off_gait_at(&self, p: f64, th: f64) -> Result<SteadyGait, GaitError> {
        let w = self
            .push_off_branch(th, p)
            .map_err(|_| numeric_failure("w₀"))?;
        self.assemble(th, w, Some(p))
    }

    /// The gait at the longest root that is feasible, else the longest root's error, else
    /// no solution.
    fn longest(
        &self,
        mut roots: Vec<f64>,
        gait: impl Fn(f64) -> Result<SteadyGait, GaitError>,
        none: impl FnOnce() -> String,
    ) -> Result<SteadyGait, GaitError> {
        roots.sort_by(|a, b| b.total_cmp(a));
        let mut first_error = None;
        for th in roots {
            match gait(th) {
                Ok(g) => return Ok(g),
                Err(e) => {
                    first_error.get_or_insert(e);
                }
            }
        }
        Err(first_error.unwrap_or_else(|| GaitError::no_solution(none())))
    }
}

/// The error's detail when no root of V(θ) = V₀ at mid-stance speed `w` is a gait.
fn no_speed_gait(w: f64, v: f64) -> String {
    format!("on this slope no steady gait at w₀ = {w} has V₀ = {v}")
}

/// The error's detail when no root on the push-off branch of `p` is a gait.
fn no_push_off_gait(p: f64) -> String {
    format!("on this slope no steady gait with P₀ = {p} has the other value asked for")
}

/// w₀ on the push-off branch at a step of known [`Angle`] and [`Tilt`] (see
/// [`Slope::push_off_branch`]).
#[inline]
fn push_off_branch_tilted(angle: Angle, tilt: &Tilt, p: f64) -> Result<f64, Reason> {
    let w_sq = branch_speed_squared(angle, tilt, p).ok_or(Reason::FallsBack)?;
    if w_sq > 0.0 && w_sq.is_finite() {
        Ok(w_sq.sqrt())
    } else if w_sq == 0.0 {
        Err(Reason::AtRest)
    } else {
        Err(Reason::FallsBack)
    }
}

/// w₀² on the push-off branch (see [`Slope::push_off_branch`]), before its sign is checked;
/// `None` where P² < 2h (no v⁻ at all).
#[inline]
fn branch_speed_squared(angle: Angle, tilt: &Tilt, p: f64) -> Option<f64> {
    let disc = branch_discriminant(tilt, p);
    if !(disc >= 0.0) {
        return None;
    }
    let (sin2, cos2) = angle.double();
    let v = (p * cos2 + disc.sqrt()) / sin2;
    let two_s = 2.0 * tilt.before.s;
    Some((v - two_s) * (v + two_s))
}

/// P² − 2h of the push-off branch, factored uphill where it can cancel: the branch is defined
/// only where it is at least 0.
#[inline]
fn branch_discriminant(tilt: &Tilt, p: f64) -> f64 {
    if tilt.rise > 0.0 {
        let q = (2.0 * tilt.rise).sqrt();
        (p - q) * (p + q)
    } else {
        p * p - 2.0 * tilt.rise
    }
}

/// A depth for [`RootScan`] from a value alone: 1 where it is defined, NaN where not (so the
/// edge of its domain is found by bisection only).
fn defined_or_not(v: f64) -> f64 {
    if v.is_finite() { 1.0 } else { f64::NAN }
}

/// T½(w, θ − γ) + T½(w, θ + γ) for a step of known [`Tilt`], when defined.
#[inline]
fn time_tilted(w: f64, tilt: &Tilt) -> Option<f64> {
    let v_minus = (w * w + tilt.before.rise()).sqrt();
    let v_plus = (w * w + tilt.after.rise()).sqrt();
    let (t1, t2) = half_step_times((w, v_minus, tilt.before), (w, v_plus, tilt.after));
    Some(t1? + t2?)
}

/// A feasible steady gait on a slope has both stance angles below arccos(2/3) (Eqns 3 and 7
/// with w₀ = 0 at θ₀ + |γ|), so θ₀ < arccos(2/3) − |γ|: at and above this bound every root is
/// an infeasible gait (a little above the bound, for rounding).
fn feasible_bound(gamma: f64) -> f64 {
    MAX_FEASIBLE_HALF_ANGLE - gamma.abs() + 1e-9
}

/// The gait at the longest root of `exact` on [lo, hi] that `gait` accepts, else the longest
/// root's error, else no solution (`none`): the roots of [`RootScan`], taken from the top down.
///
/// Every root at or above `feasible_hi` is known to be refused (a margin fails there, see
/// [`feasible_bound`]), so the scan starts at the first sample above it and goes down, and
/// stops at the first root that is a gait; only when none below is one does it scan above, to
/// the longest root, for its error. The answer is the one of taking every root of the whole scan,
/// longest first: the same samples, windows and roots (the routes' tests compare the two).
fn longest_root(
    scan: impl Fn(f64) -> f64,
    exact: impl Fn(f64) -> f64,
    depth: impl Fn(f64) -> f64,
    (lo, hi): (f64, f64),
    feasible_hi: f64,
    gait: impl Fn(f64) -> Result<SteadyGait, GaitError>,
    none: impl FnOnce() -> String,
) -> Result<SteadyGait, GaitError> {
    let scan = RootScan::new(scan, exact, depth, lo, hi);
    let split = scan.grid.partition_point(|&t| t < feasible_hi);
    let try_root = |r: f64, first_error: &mut Option<GaitError>| match gait(r) {
        Ok(g) => Some(g),
        Err(e) => {
            first_error.get_or_insert(e);
            None
        }
    };
    // Below the bound (the window across it included), longest first.
    let (mut found, mut below_error, mut above_error) = (None, None, None);
    scan.descending_below(split, |r| {
        found = try_root(r, &mut below_error);
        found.is_some()
    });
    if let Some(g) = found {
        return Ok(g);
    }
    // Above it every root is refused: the longest one's error is the answer, and the scan
    // stops there.
    scan.descending(split, |r| {
        found = try_root(r, &mut above_error);
        debug_assert!(
            found.is_none(),
            "a gait above the feasible bound at θ₀ = {r}"
        );
        true
    });
    match found {
        Some(g) => Ok(g),
        None => Err(above_error
            .or(below_error)
            .unwrap_or_else(|| GaitError::no_solution(none()))),
    }
}

/// A scan for roots on [lo, hi]: sign changes on a grid ([`SLOPE_SCAN_POINTS`] evenly spaced,
/// as many log-spaced from `lo` over nine decades), each refined by Brent's method, walked from
/// the top down window by window. Where the scanned function stops being defined between two
/// samples (a branch that ends), the last defined point splits the window
/// ([`RootScan::edge`]). `scan` gives the samples: wherever `exact` is defined `scan` is too
/// and has its sign (its size may differ: a bound), and wherever `exact` is not, neither is
/// `scan`; `depth` says which, cheaply, for the edge. Each sign change is confirmed and refined
/// on `exact`, from `exact`'s values at the two samples, so the roots are the same, bit for bit,
/// as a scan of `exact` itself finds.
struct RootScan<S, E, D> {
    scan: S,
    exact: E,
    /// Positive exactly where `scan` is defined; where the domain ends at its zero it is
    /// continuous there (NaN where it cannot say).
    depth: D,
    /// The sample points, increasing.
    grid: Vec<f64>,
}

impl<S: Fn(f64) -> f64, E: Fn(f64) -> f64, D: Fn(f64) -> f64> RootScan<S, E, D> {
    fn new(scan: S, exact: E, depth: D, lo: f64, hi: f64) -> Self {
        let n = SLOPE_SCAN_POINTS;
        // lo + (hi − lo) · 10^(−9 (1 − k/n)), a geometric sequence: one `powf`, not one a point.
        let ratio = 10f64.powf(9.0 / n as f64);
        let mut offset = (hi - lo) * 1e-9;
        let mut log_spaced = (0..n)
            .map(|_| {
                let t = lo + offset;
                offset *= ratio;
                t
            })
            .peekable();
        let mut even = (0..=n)
            .map(|k| lo + (hi - lo) * (k as f64 / n as f64))
            .peekable();
        // Both sequences increase: merged, not sorted, with repeats dropped.
        let mut grid: Vec<f64> = Vec::with_capacity(2 * n + 1);
        loop {
            let next = match (log_spaced.peek(), even.peek()) {
                (Some(a), Some(b)) if a.total_cmp(b).is_le() => log_spaced.next(),
                (_, Some(_)) => even.next(),
                (Some(_), None) => log_spaced.next(),
                (None, None) => break,
            };
            if let Some(t) = next
                && grid.last() != Some(&t)
            {
                grid.push(t);
            }
        }
        RootScan {
            scan,
            exact,
            depth,
            grid,
        }
    }

    /// The roots in the windows between samples `from` and up (all of them for 0), from the
    /// top down, each given to `root` until it returns true.
    fn descending(&self, from: usize, root: impl FnMut(f64) -> bool) {
        self.windows(from, self.grid.len().saturating_sub(1), root);
    }

    /// The roots in the windows up to sample `to` (the window across it included), from the
    /// top down, each given to `root` until it returns true.
    fn descending_below(&self, to: usize, root: impl FnMut(f64) -> bool) {
        self.windows(0, to.min(self.grid.len().saturating_sub(1)), root);
    }

    /// The windows between samples `from` and `to`, from the top down.
    fn windows(&self, from: usize, to: usize, mut root: impl FnMut(f64) -> bool) {
        if to <= from {
            return;
        }
        let sample = |t: f64| (t, (self.scan)(t));
        let mut upper = sample(self.grid[to]);
        for i in (from..to).rev() {
            let lower = sample(self.grid[i]);
            if lower.1.is_finite() != upper.1.is_finite() {
                // The edge of the domain, by bisection: its last defined point splits the
                // window in two.
                let edge = self.edge(lower, upper);
                if self.window(edge, upper, &mut root) || self.window(lower, edge, &mut root) {
                    return;
                }
            } else if self.window(lower, upper, &mut root) {
                return;
            }
            upper = lower;
        }
    }

    /// The last defined point between a defined sample and an undefined one, by bisection on
    /// `depth`'s sign, with its sample. Where the domain ends at a zero of `depth` (finite and
    /// of opposite signs at the two samples), Brent's root of `depth` first marks a zone of a
    /// few units in the last place about it, checked to be defined at its inner end and not at
    /// its outer one; the bisection then takes the same midpoints as ever, but evaluates
    /// `depth` only at those inside the zone and gives the others the side they lie on. So
    /// where the domain ends within the zone (however `depth`'s rounding flickers there) it
    /// ends at the same pair of neighbouring doubles as the plain bisection, from a handful
    /// of evaluations instead of fifty.
    fn edge(&self, a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        let defined = |t: f64| (self.depth)(t) > 0.0;
        let (mut inside, mut outside) = if a.1.is_finite() {
            (a.0, b.0)
        } else {
            (b.0, a.0)
        };
        // The zone (inner end, outer end), when Brent's root gives one.
        let mut zone = None;
        let (d_in, d_out) = ((self.depth)(inside), (self.depth)(outside));
        if d_in > 0.0
            && d_out < 0.0
            && let Ok(r) = brent_with(&self.depth, inside, d_in, outside, d_out)
        {
            let step = 8.0 * f64::EPSILON * r.abs();
            let (near_in, near_out) = if inside < outside {
                (r - step, r + step)
            } else {
                (r + step, r - step)
            };
            let within = |t: f64| t > inside.min(outside) && t < inside.max(outside);
            if within(near_in) && within(near_out) && defined(near_in) && !defined(near_out) {
                zone = Some((near_in, near_out));
            }
        }
        // Defined at `t`: outside the zone, the side of it `t` lies on.
        let defined_at = |t: f64| match zone {
            Some((near_in, near_out)) => {
                let toward_out = (near_out - near_in).signum();
                if (t - near_in) * toward_out <= 0.0 {
                    true
                } else if (t - near_out) * toward_out >= 0.0 {
                    false
                } else {
                    defined(t)
                }
            }
            None => defined(t),
        };
        for _ in 0..60 {
            let mid = 0.5 * (inside + outside);
            if mid == inside || mid == outside {
                break;
            }
            if defined_at(mid) {
                inside = mid;
            } else {
                outside = mid;
            }
        }
        let v = (self.scan)(inside);
        // `depth` and `scan` disagree only if `depth` is wrong: then the edge is the defined
        // sample itself, which loses no root the samples show.
        if v.is_finite() {
            (inside, v)
        } else if a.1.is_finite() {
            a
        } else {
            b
        }
    }

    /// The root in the window between samples `prev` and `cur` (below and above), if their
    /// signs change (or `cur` is one), given to `root`; whether `root` returned true.
    fn window(
        &self,
        prev: (f64, f64),
        cur: (f64, f64),
        root: &mut impl FnMut(f64) -> bool,
    ) -> bool {
        if !(prev.1.is_finite() && cur.1.is_finite()) {
            return false;
        }
        if cur.1 == 0.0 || (prev.1 != 0.0 && prev.1.signum() != cur.1.signum()) {
            // The same test on `exact`'s own values (a bound has the sign, not the size).
            let (prev, cur) = ((prev.0, (self.exact)(prev.0)), (cur.0, (self.exact)(cur.0)));
            if cur.1 == 0.0 {
                return root(cur.0);
            }
            if prev.1 != 0.0
                && prev.1.signum() != cur.1.signum()
                && let Ok(r) = brent_with(&self.exact, prev.0, prev.1, cur.0, cur.1)
            {
                return root(r);
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's human gait (1.3 m/s, ℓ = 1 m, g = 10 m/s²).
    fn human() -> SteadyGait {
        crate::gait::figures::paper_nominal().unwrap()
    }

    #[test]
    fn every_route_to_the_human_gait_agrees() {
        let g = human();
        let quantities = [
            Quantity::HalfAngle(g.half_angle),
            Quantity::InterlegAngle(g.interleg_angle()),
            Quantity::StepLength(g.step_length),
            Quantity::MidstanceSpeed(g.midstance_speed),
            Quantity::PushOff(g.push_off),
            Quantity::Speed(g.speed),
            Quantity::StepTime(g.step_time),
        ];
        for (i, &a) in quantities.iter().enumerate() {
            for &b in &quantities[i + 1..] {
                let Ok(spec) = GaitSpec::new(a, b) else {
                    continue;
                };
                let h = spec.solve().unwrap_or_else(|e| panic!("{a:?} {b:?}: {e}"));
                for (x, y, what) in [
                    (h.half_angle, g.half_angle, "θ₀"),
                    (h.midstance_speed, g.midstance_speed, "w₀"),
                    (h.push_off, g.push_off, "P₀"),
                    (h.step_time, g.step_time, "T₀"),
                ] {
                    assert!(
                        ((x - y) / y).abs() < 1e-12,
                        "{a:?} {b:?}: {what} {x} vs {y}"
                    );
                }
            }
        }
    }

    #[test]
    fn an_infeasible_gait_reports_its_margins() {
        let err = GaitSpec::new(Quantity::HalfAngle(0.7), Quantity::MidstanceSpeed(0.6))
            .unwrap()
            .solve()
            .unwrap_err();
        assert_eq!(err.reason(), Some(Reason::TakeoffBeforeHeelStrike));
        let attempt = err.failure().unwrap().attempt.as_ref().unwrap();
        assert!(attempt.ground_force.before_heel_strike < 0.0);
    }

    /// Every pair of quantities of a gait on `slope` gives back the gait.
    fn every_route_agrees_on(slope: f64, theta: f64, w: f64) {
        let g = GaitSpec::with_slope(
            Quantity::HalfAngle(theta),
            Quantity::MidstanceSpeed(w),
            slope,
        )
        .unwrap()
        .solve()
        .unwrap();
        assert_eq!(g.slope, slope);
        let quantities = [
            Quantity::HalfAngle(g.half_angle),
            Quantity::InterlegAngle(g.interleg_angle()),
            Quantity::StepLength(g.step_length),
            Quantity::MidstanceSpeed(g.midstance_speed),
            Quantity::PushOff(g.push_off),
            Quantity::Speed(g.speed),
            Quantity::StepTime(g.step_time),
        ];
        // (θ₀, P₀) has two gaits uphill when P₀ sin 2θ₀ < √(2h); the solver gives the one that
        // is stable under the step map with θ, P fixed (v⁻ sin 2θ ≥ P cos 2θ): test on those.
        let (sin2, cos2) = (2.0 * g.half_angle).sin_cos();
        assert!(
            g.heel_strike_speed * sin2 >= g.push_off * cos2,
            "{g:?} is on the other branch"
        );
        let mut routes = 0;
        for (i, &a) in quantities.iter().enumerate() {
            for &b in &quantities[i + 1..] {
                let Ok(spec) = GaitSpec::with_slope(a, b, slope) else {
                    continue;
                };
                routes += 1;
                let h = spec
                    .solve()
                    .unwrap_or_else(|e| panic!("γ = {slope}: {a:?} {b:?}: {e}"));
                for (x, y, what) in [
                    (h.half_angle, g.half_angle, "θ₀"),
                    (h.midstance_speed, g.midstance_speed, "w₀"),
                    (h.push_off, g.push_off, "P₀"),
                    (h.step_time, g.step_time, "T₀"),
                ] {
                    assert!(
                        ((x - y) / y).abs() < 1e-11,
                        "γ = {slope}: {a:?} {b:?}: {what} {x} vs {y}"
                    );
                }
            }
        }
        assert_eq!(routes, 18);
    }

    #[test]
    fn every_route_to_a_gait_on_a_slope_agrees() {
        let g = human();
        for slope in [0.05, -0.05, -0.02, 0.02, 1e-6] {
            every_route_agrees_on(slope, g.half_angle, g.midstance_speed);
        }
        every_route_agrees_on(0.1, 0.5, 0.4);
        every_route_agrees_on(-0.05, 0.3, 0.3);
    }

    /// The scan's grid as it was made up to `a75dee8`: both sequences, sorted, repeats dropped.
    fn sorted_grid(lo: f64, hi: f64) -> Vec<f64> {
        let n = SLOPE_SCAN_POINTS;
        // lo + (hi − lo) · 10^(−9 (1 − k/n)), a geometric sequence.
        let ratio = 10f64.powf(9.0 / n as f64);
        let mut offset = (hi - lo) * 1e-9;
        let mut grid: Vec<f64> = (0..n)
            .map(|_| {
                let t = lo + offset;
                offset *= ratio;
                t
            })
            .chain((0..=n).map(|k| lo + (hi - lo) * (k as f64 / n as f64)))
            .collect();
        grid.sort_by(f64::total_cmp);
        grid.dedup();
        grid
    }

    /// Every root of `f` on [lo, hi] as the routes found them before they went from the top
    /// down (up to `a75dee8`): every sample of the same grid, sorted, each domain edge by plain
    /// bisection on `f`'s finiteness, every window's root, in increasing order. Code of its own,
    /// so that the routes' `RootScan` is compared with something other than itself.
    fn every_root_of_the_whole_scan(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> Vec<f64> {
        let exact = &f;
        let grid = sorted_grid(lo, hi);
        let mut samples: Vec<(f64, f64)> = Vec::with_capacity(grid.len() + 8);
        for &t in &grid {
            let cur = (t, f(t));
            if let Some(&prev) = samples.last()
                && prev.1.is_finite() != cur.1.is_finite()
            {
                // The edge of the domain, by bisection: its last defined point joins the scan.
                let (mut inside, mut outside) = if prev.1.is_finite() {
                    (prev, cur)
                } else {
                    (cur, prev)
                };
                for _ in 0..60 {
                    let mid = 0.5 * (inside.0 + outside.0);
                    if mid == inside.0 || mid == outside.0 {
                        break;
                    }
                    let v = f(mid);
                    if v.is_finite() {
                        inside = (mid, v);
                    } else {
                        outside = (mid, v);
                    }
                }
                samples.push(inside);
            }
            samples.push(cur);
        }
        samples.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut out = Vec::new();
        for pair in samples.windows(2) {
            let (prev, cur) = (pair[0], pair[1]);
            if !(prev.1.is_finite() && cur.1.is_finite()) {
                continue;
            }
            if cur.1 == 0.0 || (prev.1 != 0.0 && prev.1.signum() != cur.1.signum()) {
                // The same test on `exact`'s own values (a bound has the sign, not the size).
                let (prev, cur) = ((prev.0, exact(prev.0)), (cur.0, exact(cur.0)));
                if cur.1 == 0.0 {
                    out.push(cur.0);
                } else if prev.1 != 0.0
                    && prev.1.signum() != cur.1.signum()
                    && let Ok(r) = brent_with(exact, prev.0, prev.1, cur.0, cur.1)
                {
                    out.push(r);
                }
            }
        }
        out
    }

    /// A push-off branch route's value of (T₀, V₀, θ).
    type Value = dyn Fn(f64, f64, f64) -> f64;

    #[test]
    fn the_bounded_scan_of_the_push_off_branch_finds_what_the_exact_scan_finds() {
        // The push-off branch's routes as they were before the scan used the step time's
        // bounds and went from the top down: every sample's exact value, every root, each
        // domain edge by plain bisection.
        let every_sample_exact = |slope: &Slope, p: f64, value: &Value| {
            let f = |th: f64| slope.push_off_value(p, value, th);
            // Every root of the whole scan, longest first.
            slope.longest(
                every_root_of_the_whole_scan(f, slope.lo(), FRAC_PI_2 * (1.0 - f64::EPSILON)),
                |th| slope.push_off_gait_at(p, th),
                || no_push_off_gait(p),
            )
        };
        let (mut compared, mut by_bracket) = (0, 0);
        for gamma in [-0.2, -0.08, -0.02, -1e-4, 1e-4, 0.03, 0.1] {
            let slope = Slope::new(gamma).unwrap();
            for p in [0.0, 0.02, 0.1, 0.2, 0.35, 0.6] {
                for v in [0.05, 0.2, 0.35, 0.41, 0.5, 0.7, 1.2] {
                    let t = 2.0 * v;
                    let by_speed = move |_: f64, speed: f64, _: f64| speed - v;
                    let by_time = move |time: f64, _: f64, _: f64| time - t;
                    let routes: [(&str, &Value); 2] = [("V", &by_speed), ("T", &by_time)];
                    for (name, value) in routes {
                        let bounded = slope.by_push_off_and(p, value);
                        let exact = every_sample_exact(&slope, p, value);
                        let bracketed = slope
                            .push_off_bracketed(p, |th: f64| slope.push_off_value(p, value, th));
                        let at = format!("γ {gamma} P {p}: {name} (V {v} or T {t})");
                        match (&bounded, &exact) {
                            // The same root: to the last few bits from the bracket, to the bit
                            // from the scan.
                            (Ok(a), Ok(b)) => assert_same_root(a, b, bracketed.is_some(), &at),
                            // The same error.
                            _ => {
                                assert_eq!(format!("{bounded:?}"), format!("{exact:?}"), "{at}");
                            }
                        }
                        compared += usize::from(bounded.is_ok());
                        by_bracket += usize::from(bracketed.is_some());
                    }
                }
            }
        }
        // Enough of the grid has gaits for the comparison to mean something, most of them
        // from the bracket.
        assert!(compared > 60, "{compared}");
        assert!(by_bracket > compared / 2, "{by_bracket} of {compared}");
    }

    #[test]
    fn the_push_off_branch_is_one_stretch_with_a_rising_step_time_below_the_feasible_bound() {
        // What `push_off_bracketed` rests on, sampled on a grid dense near the shortest step:
        // below the feasible bound the branch is defined on one interval from the shortest
        // step, w₀² falls along it, T₀ rises and V₀ falls (moves the wrong way below 1e-11 of
        // their size, rounding, are not counted). Where the branch reaches the bound it is
        // defined up to the bound.
        let (mut defined_to_bound, mut ending_below) = (0, 0);
        let slopes = (0..20).flat_map(|k| {
            let g = 1e-5 * 10f64.powf(k as f64 * 4.9 / 19.0);
            [g, -g]
        });
        for gamma in slopes.filter(|g| g.abs() < 0.84) {
            let slope = Slope::new(gamma).unwrap();
            let (lo, b) = (slope.lo(), slope.feasible_hi());
            if !(b > lo) {
                continue;
            }
            for k in 0..25 {
                let p = if k == 0 {
                    0.0
                } else {
                    1e-4 * 10f64.powf(f64::from(k) * 4.0 / 24.0)
                };
                let n = 800;
                let points: Vec<f64> = (1..60)
                    .map(|i| 1e-9 * (1e9 / f64::from(n)).powf(f64::from(i) / 60.0))
                    .chain((1..=n).map(|i| f64::from(i) / f64::from(n)))
                    .map(|u| lo + (b - lo) * u)
                    .collect();
                let depth: Vec<f64> = points.iter().map(|&th| slope.branch_depth(p, th)).collect();
                let stretch = depth.iter().take_while(|&&d| d > 0.0).count();
                let at = format!("γ {gamma} P {p}");
                assert!(
                    depth[stretch..].iter().all(|&d| !(d > 0.0)),
                    "{at}: the branch is defined again after it ends below the bound"
                );
                if stretch == depth.len() {
                    defined_to_bound += 1;
                } else {
                    ending_below += 1;
                }
                // Each sample against the extreme so far (not only its neighbour), so that
                // no slow drift the wrong way hides under the rounding allowance.
                let mut extremes: Option<(f64, f64, f64)> = None;
                for (&th, &d) in points.iter().zip(&depth).take(stretch) {
                    let w = d.sqrt();
                    let Some(t) = slope.time(w, th) else {
                        continue;
                    };
                    let v = slope.length(th) / t;
                    if let Some((d_min, t_max, v_min)) = extremes {
                        assert!(d <= d_min + 1e-11 * d_min, "{at}: w₀² rises at θ {th}");
                        assert!(t >= t_max - 1e-11 * t_max, "{at}: T₀ falls at θ {th}");
                        assert!(v <= v_min + 1e-11 * v_min, "{at}: V₀ rises at θ {th}");
                    }
                    extremes = Some(
                        extremes.map_or((d, t, v), |(a, b, c)| (a.min(d), b.max(t), c.min(v))),
                    );
                }
            }
        }
        // Both ends of the first stretch occur on the grid.
        assert!(
            defined_to_bound > 20 && ending_below > 100,
            "{defined_to_bound} {ending_below}"
        );
    }

    /// A route's gait against the old scan's: θ to 1e-13 when it came from the bracket (another
    /// bracket about the same root), the same gait to the bit when it came from the scan.
    fn assert_same_root(route: &SteadyGait, scan: &SteadyGait, from_bracket: bool, at: &str) {
        if from_bracket {
            let (a, b) = (route.half_angle, scan.half_angle);
            assert!((a - b).abs() <= 1e-13 * b.abs(), "{at}: {a} against {b}");
        } else {
            assert_eq!(route, scan, "{at}");
        }
    }

    #[test]
    fn the_speed_and_speed_route_finds_what_every_root_of_the_whole_scan_finds() {
        let (mut compared, mut by_bracket) = (0, 0);
        for gamma in [-0.3, -0.1, -0.02, -1e-4, 1e-4, 0.03, 0.1, 0.3] {
            let slope = Slope::new(gamma).unwrap();
            for w in [0.01, 0.05, 0.1, 0.2, 0.3, 0.37, 0.45, 0.6, 0.75, 0.9] {
                for v in [
                    0.05, 0.2, 0.3, 0.35, 0.38, 0.41, 0.45, 0.5, 0.6, 0.7, 0.9, 1.2,
                ] {
                    let f = |th: f64| {
                        slope
                            .time(w, th)
                            .map_or(f64::NAN, |h| slope.length(th) / h - v)
                    };
                    let every_root = slope.longest(
                        every_root_of_the_whole_scan(
                            f,
                            slope.lo(),
                            FRAC_PI_2 * (1.0 - f64::EPSILON),
                        ),
                        |th| slope.assemble(th, w, None),
                        || no_speed_gait(w, v),
                    );
                    let answer = slope.by_speed_speed(w, v);
                    let bracketed = slope.speed_speed_bracketed(w, f);
                    match (&answer, &every_root) {
                        // The same root: to the last few bits from the bracket (another bracket
                        // about it), to the bit from the scan.
                        (Ok(a), Ok(b)) => {
                            let at = format!("γ {gamma} w {w} V {v}");
                            assert_same_root(a, b, bracketed.is_some(), &at);
                            assert!((a.speed - v).abs() <= 1e-13 * v, "{at}: V {}", a.speed);
                        }
                        // The same error.
                        _ => {
                            assert_eq!(
                                format!("{answer:?}"),
                                format!("{every_root:?}"),
                                "γ {gamma} w {w} V {v}"
                            );
                        }
                    }
                    compared += usize::from(answer.is_ok());
                    by_bracket += usize::from(bracketed.is_some());
                }
            }
        }
        assert!(compared > 40, "{compared}");
        // Most gaits come from the bracket, some from the scan.
        assert!(
            by_bracket > compared / 2 && by_bracket < compared,
            "{by_bracket} of {compared}"
        );
    }

    #[test]
    fn speed_at_a_fixed_midstance_speed_has_no_maximum_inside_the_feasible_range() {
        // What `speed_speed_bracketed` rests on: at a fixed w₀ on a slope, V(θ) on [shortest
        // step, θ_f] rises, falls, or falls and then rises, once each. Sampled on a grid dense
        // near the shortest step; rises and falls below 1e-11 of V (rounding where V is
        // nearly flat) are not counted.
        let mut shapes = std::collections::BTreeMap::<String, usize>::new();
        let slopes = (0..24).flat_map(|k| {
            let g = 1e-5 * 10f64.powf(k as f64 * 4.9 / 23.0);
            [g, -g]
        });
        for gamma in slopes.filter(|g| g.abs() < 0.84) {
            let slope = Slope::new(gamma).unwrap();
            for k in 0..30 {
                let w = if k < 6 {
                    1e-5 * 10f64.powi(k)
                } else {
                    0.03 * (k - 5) as f64 + 0.2 * (k as f64 / 30.0).powi(3)
                };
                // The range the bracket takes.
                let Some(top) = slope.margin_top(w) else {
                    continue;
                };
                let (lo, n) = (slope.lo(), 600);
                // Log-spaced from 1e-9 of the range to 1/n of it, then evenly spaced.
                let points = (1..60)
                    .map(|i| 1e-9 * (1e9 / n as f64).powf(f64::from(i) / 60.0))
                    .chain((1..=n).map(|i| i as f64 / n as f64))
                    .map(|u| lo + (top - lo) * u);
                let speeds: Vec<f64> = points
                    .map(|th| slope.length(th) / slope.time(w, th).unwrap())
                    .collect();
                // Each move measured from the last sample that counted, so that a slow drift
                // under the rounding allowance still adds up to a move.
                let mut shape = String::new();
                let mut last = speeds[0];
                for &v in &speeds[1..] {
                    let d = v - last;
                    let c = if d > 1e-11 * v {
                        '+'
                    } else if d < -1e-11 * v {
                        '-'
                    } else {
                        continue;
                    };
                    last = v;
                    if !shape.ends_with(c) {
                        shape.push(c);
                    }
                }
                *shapes.entry(shape.clone()).or_default() += 1;
                assert!(
                    ["", "+", "-", "-+"].contains(&shape.as_str()),
                    "γ {gamma} w {w}: V {shape} on [{lo}, {top}]"
                );
            }
        }
        // Every shape that can occur does, so the grid reaches them.
        assert!(shapes.get("+").is_some_and(|&n| n > 100), "{shapes:?}");
        assert!(shapes.get("-+").is_some_and(|&n| n > 20), "{shapes:?}");
        assert!(shapes.contains_key("-"), "{shapes:?}");
    }

    #[test]
    fn the_scan_grid_is_both_sequences_sorted_without_repeats() {
        for (lo, hi) in [
            (0.05, FRAC_PI_2),
            (1e-12, 0.8),
            (0.3, 0.300_000_000_1),
            (1.5, 1.5),
        ] {
            let want = sorted_grid(lo, hi);
            let scan = RootScan::new(|t: f64| t, |t: f64| t, |_: f64| 1.0, lo, hi);
            assert_eq!(scan.grid, want, "[{lo}, {hi}]");
        }
    }

    #[test]
    fn the_edge_of_a_domain_is_its_last_defined_double_found_in_a_few_steps() {
        use std::cell::Cell;
        for (edge_at, a, b) in [(0.3, 0.29, 0.31), (0.3, 0.31, 0.29), (1.2345, 1.0, 1.5)] {
            // Defined below `edge_at` (or above, when a > b), with a depth that ends at a zero.
            let sign = if a < b { 1.0 } else { -1.0 };
            let calls = Cell::new(0);
            let depth = |t: f64| {
                calls.set(calls.get() + 1);
                sign * (edge_at - t)
            };
            let f = |t: f64| if depth(t) > 0.0 { t } else { f64::NAN };
            let by_zero = RootScan::new(f, f, depth, 0.1, 1.5).edge((a, f(a)), (b, f(b)));
            let with_zero = calls.replace(0);
            let by_sign = RootScan::new(f, f, |t: f64| defined_or_not(f(t)), 0.1, 1.5)
                .edge((a, f(a)), (b, f(b)));
            let with_sign = calls.replace(0);
            assert_eq!(by_zero, by_sign, "edge at {edge_at} from [{a}, {b}]");
            // The last defined double: its neighbour beyond it is not defined.
            let beyond = if a < b {
                f64::from_bits(by_zero.0.to_bits() + 1)
            } else {
                f64::from_bits(by_zero.0.to_bits() - 1)
            };
            assert!(by_zero.1.is_finite() && f(beyond).is_nan());
            assert!(
                with_zero < 25 && with_sign > 40,
                "{with_zero} against {with_sign}"
            );
        }
    }

    #[test]
    fn a_gait_on_a_slope_is_a_fixed_point_of_the_terrain_map() {
        for (slope, theta, w) in [(0.05, 0.3754, 0.3702), (-0.05, 0.3, 0.3), (0.2, 0.6, 0.3)] {
            let g = GaitSpec::with_slope(
                Quantity::HalfAngle(theta),
                Quantity::MidstanceSpeed(w),
                slope,
            )
            .unwrap()
            .solve()
            .unwrap();
            let ground = crate::gait::Ground::slope(slope).unwrap();
            let s = crate::gait::take_step_on(
                w,
                theta,
                g.push_off,
                &ground,
                &crate::gait::Limits::NONE,
            )
            .unwrap();
            assert!((s.next_speed - w).abs() < 1e-14, "{} vs {w}", s.next_speed);
            assert!((s.step_time - g.step_time).abs() < 1e-14 * g.step_time);
            assert_eq!((s.step_length, s.rise), (g.step_length, g.rise));
            // The books: the collision takes the push-off's work less the height gained.
            let e = g.energy;
            assert!((e.push_off_work - e.collision_loss - e.height_gain).abs() < 1e-15);
        }
    }

    #[test]
    fn the_passive_gait_down_a_slope_is_the_rimless_wheel_closed_form() {
        for (theta, slope) in [(0.3f64, -0.05f64), (0.2, -0.01), (0.4, -0.1), (0.25, -0.05)] {
            let g = GaitSpec::with_slope(Quantity::HalfAngle(theta), Quantity::PushOff(0.0), slope)
                .unwrap()
                .solve()
                .unwrap();
            // v⁺² = cot² 2θ · 4 sin θ sin|γ| (MODEL.md), v⁻ = v⁺ / cos 2θ.
            let v_plus = (4.0 * theta.sin() * slope.abs().sin()).sqrt() / (2.0 * theta).tan();
            assert!(((g.after_heel_strike_speed - v_plus) / v_plus).abs() < 1e-12);
            let v_minus = v_plus / (2.0 * theta).cos();
            assert!(((g.heel_strike_speed - v_minus) / v_minus).abs() < 1e-12);
            assert_eq!(g.push_off, 0.0);
            assert_eq!(g.energy.push_off_work, 0.0);
        }
        // Uphill nothing walks by itself.
        let e = GaitSpec::with_slope(Quantity::HalfAngle(0.3), Quantity::PushOff(0.0), 0.05)
            .unwrap()
            .solve()
            .unwrap_err();
        assert_eq!(e.reason(), Some(Reason::FallsBack));
    }

    #[test]
    fn a_slope_steeper_than_the_step_is_too_steep() {
        let e = GaitSpec::with_slope(Quantity::HalfAngle(0.1), Quantity::MidstanceSpeed(0.3), 0.2)
            .unwrap()
            .solve()
            .unwrap_err();
        assert_eq!(e.reason(), Some(Reason::StepTooSteep));
    }
}
