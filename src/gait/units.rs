//! Physical units: the scales that turn the solver's non-dimensional numbers into SI.

use super::GaitError;

/// Standard gravity, m/s².
pub const STANDARD_GRAVITY: f64 = 9.806_65;

/// Each unit must lie in `[UNIT_MIN, UNIT_MAX]`: wide enough for any walker, narrow enough
/// that no SI value of a feasible answer can overflow.
pub const UNIT_MIN: f64 = 1e-12;
/// See [`UNIT_MIN`].
pub const UNIT_MAX: f64 = 1e12;

/// Leg length ℓ, gravity g and mass M; the scales of the non-dimensional model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    leg_length_m: f64,
    gravity_mps2: f64,
    mass_kg: f64,
}

impl Default for Units {
    /// ℓ = 1 m, g = 9.80665 m/s², M = 1 kg.
    fn default() -> Self {
        Units {
            leg_length_m: 1.0,
            gravity_mps2: STANDARD_GRAVITY,
            mass_kg: 1.0,
        }
    }
}

impl Units {
    /// Validated units; each must lie in [[`UNIT_MIN`], [`UNIT_MAX`]].
    ///
    /// # Errors
    /// [`GaitError::InvalidInput`] naming the first bad field.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Units;
    /// let u = Units::new(1.0, 10.0, 70.0).unwrap();
    /// assert!((u.speed_mps(1.0) - 10f64.sqrt()).abs() < 1e-15);
    /// assert!(Units::new(0.0, 10.0, 70.0).is_err());
    /// ```
    pub fn new(leg_length_m: f64, gravity_mps2: f64, mass_kg: f64) -> Result<Self, GaitError> {
        let ok = |quantity, x: f64| {
            if (UNIT_MIN..=UNIT_MAX).contains(&x) {
                Ok(x)
            } else {
                Err(GaitError::InvalidInput {
                    quantity,
                    detail: "must be a number in [1e-12, 1e12]",
                })
            }
        };
        Ok(Units {
            leg_length_m: ok("leg_length_m", leg_length_m)?,
            gravity_mps2: ok("gravity_mps2", gravity_mps2)?,
            mass_kg: ok("mass_kg", mass_kg)?,
        })
    }

    /// ℓ, m.
    #[must_use]
    pub fn leg_length_m(&self) -> f64 {
        self.leg_length_m
    }
    /// g, m/s².
    #[must_use]
    pub fn gravity_mps2(&self) -> f64 {
        self.gravity_mps2
    }
    /// M, kg.
    #[must_use]
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }
    /// A length in m: `x·ℓ`.
    #[must_use]
    pub fn length_m(&self, x: f64) -> f64 {
        x * self.leg_length_m
    }
    /// A time in s: `t·√(ℓ/g)`.
    #[must_use]
    pub fn time_s(&self, t: f64) -> f64 {
        t * (self.leg_length_m / self.gravity_mps2).sqrt()
    }
    /// A (hip) speed in m/s: `v·√(gℓ)`. Also the hip speed of a stance-leg angular speed.
    #[must_use]
    pub fn speed_mps(&self, v: f64) -> f64 {
        v * (self.gravity_mps2 * self.leg_length_m).sqrt()
    }
    /// A non-dimensional speed from m/s: `v/√(gℓ)`.
    #[must_use]
    pub fn speed_from_mps(&self, v_mps: f64) -> f64 {
        v_mps / (self.gravity_mps2 * self.leg_length_m).sqrt()
    }
    /// An impulse in N·s: `p·M√(gℓ)`.
    #[must_use]
    pub fn impulse_ns(&self, p: f64) -> f64 {
        p * self.mass_kg * (self.gravity_mps2 * self.leg_length_m).sqrt()
    }
    /// An energy in J: `e·Mgℓ`.
    #[must_use]
    pub fn energy_j(&self, e: f64) -> f64 {
        e * self.mass_kg * self.gravity_mps2 * self.leg_length_m
    }
    /// A force in N: `f·Mg`.
    #[must_use]
    pub fn force_n(&self, f: f64) -> f64 {
        f * self.mass_kg * self.gravity_mps2
    }
}
