//! sin and cos together for the small angles of a step, without argument reduction.
//!
//! Every function of a step's half-angle θ follows from sin(θ/2) and cos(θ/2), and θ/2 < π/4
//! for every step, so the step map needs the two only on [0, π/4]. There the kernel
//! polynomials of fdlibm (Sun Microsystems, 1993, `k_sin.c`/`k_cos.c`, in the form of musl's
//! `__sin`/`__cos`) are accurate to below 1 ulp with no reduction at all: one short branch-free
//! evaluation instead of two library calls.

/// fdlibm `k_sin.c`: sin x ≈ x + x³(S1 + x²(S2 + … )) on |x| ≤ π/4 (the exact bit patterns
/// of the source, its decimal values in the comments).
const S1: f64 = f64::from_bits(0xBFC5555555555549); // -1.66666666666666324348e-01
const S2: f64 = f64::from_bits(0x3F8111111110F8A6); // 8.33333333332248946124e-03
const S3: f64 = f64::from_bits(0xBF2A01A019C161D5); // -1.98412698298579493134e-04
const S4: f64 = f64::from_bits(0x3EC71DE357B1FE7D); // 2.75573137070700676789e-06
const S5: f64 = f64::from_bits(0xBE5AE5E68A2B9CEB); // -2.50507602534068634195e-08
const S6: f64 = f64::from_bits(0x3DE5D93A5ACFD57C); // 1.58969099521155010221e-10
/// fdlibm `k_cos.c`: cos x ≈ 1 − x²/2 + x⁴(C1 + x²(C2 + … )) on |x| ≤ π/4.
const C1: f64 = f64::from_bits(0x3FA555555555554C); // 4.16666666666666019037e-02
const C2: f64 = f64::from_bits(0xBF56C16C16C15177); // -1.38888888888741095749e-03
const C3: f64 = f64::from_bits(0x3EFA01A019CB1590); // 2.48015872894767294178e-05
const C4: f64 = f64::from_bits(0xBE927E4F809C52AD); // -2.75573143513906633035e-07
const C5: f64 = f64::from_bits(0x3E21EE9EBDB4B1C4); // 2.08757232129817482790e-09
const C6: f64 = f64::from_bits(0xBDA8FAE9BE8838D4); // -1.13596475577881948265e-11

/// (sin x, cos x), by the fdlibm kernels on |x| ≤ π/4 and by the library elsewhere.
///
/// # Examples
/// ```
/// use compass_gait::gait::trig::sin_cos;
/// for x in [0.0, 1e-300, 1e-8, 0.1875, 0.5, std::f64::consts::FRAC_PI_4, 2.0] {
///     let (s, c) = sin_cos(x);
///     assert!((s - x.sin()).abs() <= 2.0 * f64::EPSILON * x.sin().abs());
///     assert!((c - x.cos()).abs() <= 2.0 * f64::EPSILON * x.cos().abs());
/// }
/// ```
#[inline]
#[must_use]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() <= std::f64::consts::FRAC_PI_4) {
        return x.sin_cos();
    }
    let z = x * x;
    let w = z * z;
    let rs = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let sin = x + z * x * (S1 + z * rs);
    let rc = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let one_minus_hz = 1.0 - hz;
    // The rounding of 1 − hz is carried into the correction (musl's `__cos`).
    let cos = one_minus_hz + (((1.0 - one_minus_hz) - hz) + z * rc);
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_kernels_agree_with_the_library_to_an_ulp_on_the_quarter_turn() {
        let ulps = |a: f64, b: f64| (a.to_bits() as i64 - b.to_bits() as i64).abs();
        let (mut worst_sin, mut worst_cos) = (0, 0);
        let mut x = 1e-300;
        for i in 0..200_000 {
            let t = if i % 2 == 0 {
                std::f64::consts::FRAC_PI_4 * f64::from(i) / 200_000.0
            } else {
                x
            };
            x *= 1.0035;
            if t > std::f64::consts::FRAC_PI_4 {
                continue;
            }
            let (s, c) = sin_cos(t);
            worst_sin = worst_sin.max(ulps(s, t.sin()));
            worst_cos = worst_cos.max(ulps(c, t.cos()));
        }
        assert!(
            worst_sin <= 1 && worst_cos <= 1,
            "sin {worst_sin} ulps, cos {worst_cos} ulps"
        );
    }
}
