//! Numerical kernels: Carlson's symmetric elliptic integral R_F and a bracketed root finder.
//!
//! Both are self-contained and deterministic; their tolerances and iteration limits are the
//! named constants of [`super::tol`].

use super::tol;

/// Carlson's symmetric elliptic integral of the first kind,
/// `R_F(x, y, z) = ½ ∫₀^∞ dt / √((t+x)(t+y)(t+z))`.
///
/// # Formula
/// The duplication algorithm of Carlson (1995, *Numerical Algorithms* 10, 13–26) with the
/// seventh-order series of the same paper, as in Boost.Math `ellint_rf`: iterate
/// `λ = √x√y + √x√z + √y√z`, `(x, y, z) ← (x + λ, y + λ, z + λ)/4` until the arguments agree
/// to within the series' truncation error, then sum the series in the normalised deviations.
/// The relative error is at the level of a few ulps.
///
/// Returns `None` when an argument is negative or not finite, or when two arguments are zero
/// (the integral diverges).
///
/// # Examples
/// ```
/// use compass_gait::gait::numeric::carlson_rf;
/// // R_F(0, 1, 2) = 1.3110287771460599... (DLMF 19.36.ii)
/// let v = carlson_rf(0.0, 1.0, 2.0).unwrap();
/// assert!((v - 1.311_028_777_146_059_9).abs() < 1e-15);
/// // R_F(x, x, x) = 1/√x
/// assert!((carlson_rf(4.0, 4.0, 4.0).unwrap() - 0.5).abs() < 1e-16);
/// assert!(carlson_rf(0.0, 0.0, 1.0).is_none());
/// ```
#[must_use]
pub fn carlson_rf(x: f64, y: f64, z: f64) -> Option<f64> {
    if !rf_arguments_valid(x, y, z) {
        return None;
    }
    // From the roots: the square roots halve the exponents' spread, and the first duplication
    // comes free.
    carlson_rf_from_roots((x.sqrt(), y.sqrt(), z.sqrt()))
}

/// `R_F(a², b², c²)` from the square roots `(a, b, c)` of its arguments: the first duplication
/// needs no square root, and the squares may underflow (a walker nearly at rest) without harm.
/// `None` when a root is negative or not finite, or two are zero.
///
/// # Examples
/// ```
/// use compass_gait::gait::numeric::{carlson_rf, carlson_rf_from_roots};
/// let direct = carlson_rf(0.25, 1.0, 4.0).unwrap();
/// assert!((carlson_rf_from_roots((0.5, 1.0, 2.0)).unwrap() - direct).abs() < 1e-16);
/// // Squares that underflow are no trouble: R_F(ε², 1, ε²) → ½ ln(16/(2ε)²) as ε → 0,
/// // here ½ ln(4e400), though ε² = 1e-400 is below the smallest double.
/// let tiny = carlson_rf_from_roots((1e-200, 1.0, 1e-200)).unwrap();
/// let limit = 0.5 * (4f64.ln() + 400.0 * 10f64.ln());
/// assert!((tiny - limit).abs() < 1e-12 * limit);
/// ```
#[must_use]
pub fn carlson_rf_from_roots(r: (f64, f64, f64)) -> Option<f64> {
    lane(r)
}

/// Two R_F at once, in lock-step, each given by the square roots of its arguments
/// (see [`carlson_rf_from_roots`]): the two chains of square roots overlap in the pipeline.
/// Iterating a lane past its own convergence only shrinks its truncation error further.
///
/// # Examples
/// ```
/// use compass_gait::gait::numeric::{carlson_rf_from_roots, carlson_rf_pair_from_roots};
/// let (a, b) = carlson_rf_pair_from_roots((0.3, 0.5, 0.31), (0.6, 0.7, 0.65));
/// let close = |x: f64, y: f64| (x - y).abs() <= 4.0 * f64::EPSILON * y;
/// assert!(close(a.unwrap(), carlson_rf_from_roots((0.3, 0.5, 0.31)).unwrap()));
/// assert!(close(b.unwrap(), carlson_rf_from_roots((0.6, 0.7, 0.65)).unwrap()));
/// ```
#[must_use]
pub fn carlson_rf_pair_from_roots(
    a: (f64, f64, f64),
    b: (f64, f64, f64),
) -> (Option<f64>, Option<f64>) {
    let (Some((na, ka)), Some((nb, kb))) = (normalised_roots(a), normalised_roots(b)) else {
        return (lane(a), lane(b));
    };
    if far_apart(na).is_some() || far_apart(nb).is_some() {
        return (lane(a), lane(b));
    }
    let (a, b) = (na, nb);
    let sq = |r: (f64, f64, f64)| (r.0 * r.0, r.1 * r.1, r.2 * r.2);
    let ((ax, ay, az), (bx, by, bz)) = (sq(a), sq(b));
    let (mut da, mut db) = (Duplication::new(ax, ay, az), Duplication::new(bx, by, bz));
    if !da.converged() || !db.converged() {
        da.step_with_roots(a.0, a.1, a.2);
        db.step_with_roots(b.0, b.1, b.2);
    }
    for _ in 0..tol::RF_MAX_ITERATIONS {
        if da.converged() && db.converged() {
            break;
        }
        da.step();
        db.step();
    }
    let finite = |v: Option<f64>, k: f64| v.map(|v| v / k).filter(|v| v.is_finite());
    (finite(da.value(), ka), finite(db.value(), kb))
}

/// When two roots are below 1e-9 of the third, `Some(R_F)` from the limit
/// `R_F(a², b², c²) → ln(4b / (a + c)) / b` for a, c ≪ b (DLMF 19.27 (ii)), exact to below
/// 1e-17 relative there; the duplication would lose digits to subnormals or never start.
fn far_apart(r: (f64, f64, f64)) -> Option<f64> {
    let (big, small) = if r.0 >= r.1 && r.0 >= r.2 {
        (r.0, r.1 + r.2)
    } else if r.1 >= r.2 {
        (r.1, r.0 + r.2)
    } else {
        (r.2, r.0 + r.1)
    };
    (small > 0.0 && small <= 1e-9 * big)
        .then(|| (4f64.ln() + big.ln() - small.ln()) / big)
        .filter(|v| v.is_finite())
}

/// R_F from roots known to be finite, positive and within a factor 1e9 of one another (the
/// arguments of a step's half-step times): the duplication without the checks and rescaling
/// of [`carlson_rf_from_roots`], whose value it is, for `N` such triples at once in lock-step
/// (their square roots overlap in the pipeline). A lane that converged early takes the other
/// lanes' extra duplications, which only shrink its truncation error.
#[inline]
pub(crate) fn rf_from_roots_unchecked<const N: usize>(roots: [(f64, f64, f64); N]) -> [f64; N] {
    let mut r = roots;
    let x0: [f64; N] = std::array::from_fn(|i| r[i].0 * r[i].0);
    let y0: [f64; N] = std::array::from_fn(|i| r[i].1 * r[i].1);
    let z0: [f64; N] = std::array::from_fn(|i| r[i].2 * r[i].2);
    let a0: [f64; N] = std::array::from_fn(|i| (x0[i] + y0[i] + z0[i]) * (1.0 / 3.0));
    // Carlson's bound: stop once 4^-n · Q < A_n, with Q = (3ε)^(-1/8) · max|A₀ − x₀|.
    let mut q: [f64; N] = std::array::from_fn(|i| {
        tol::RF_SERIES_FACTOR
            * (a0[i] - x0[i])
                .abs()
                .max((a0[i] - y0[i]).abs())
                .max((a0[i] - z0[i]).abs())
    });
    let (mut x, mut y, mut z, mut a, mut scale) = (x0, y0, z0, a0, 1.0);
    for _ in 0..tol::RF_MAX_ITERATIONS {
        if (0..N).all(|i| q[i] < a[i]) {
            break;
        }
        for i in 0..N {
            let (sx, sy, sz) = r[i];
            let lambda = sx * sy + sx * sz + sy * sz;
            a[i] = (a[i] + lambda) * 0.25;
            x[i] = (x[i] + lambda) * 0.25;
            y[i] = (y[i] + lambda) * 0.25;
            z[i] = (z[i] + lambda) * 0.25;
            q[i] *= 0.25;
            r[i] = (x[i].sqrt(), y[i].sqrt(), z[i].sqrt());
        }
        scale *= 4.0;
    }
    std::array::from_fn(|i| rf_series(a0[i], x0[i], y0[i], a[i], scale))
}

/// R_F after the duplications: Carlson's series in the deviations from the mean, computed
/// from the initial values (A₀, x₀, y₀) to avoid cancellation, over √A_n; `scale` is 4ⁿ.
#[inline]
fn rf_series(a0: f64, x0: f64, y0: f64, a: f64, scale: f64) -> f64 {
    let inv = 1.0 / (a * scale);
    let dx = (a0 - x0) * inv;
    let dy = (a0 - y0) * inv;
    let dz = -dx - dy;
    let e2 = dx * dy - dz * dz;
    let e3 = dx * dy * dz;
    let series = 1.0
        + e3 * (1.0 / 14.0 + 3.0 * e3 / 104.0)
        + e2 * (-1.0 / 10.0 + e2 / 24.0 - 3.0 * e3 / 44.0 - 5.0 * e2 * e2 / 208.0 + e2 * e3 / 16.0);
    series / a.sqrt()
}

/// One R_F from its roots (see [`carlson_rf_from_roots`]).
fn lane(r: (f64, f64, f64)) -> Option<f64> {
    let (r, k) = normalised_roots(r)?;
    if let Some(v) = far_apart(r) {
        return Some(v / k).filter(|v| v.is_finite());
    }
    let mut d = Duplication::new(r.0 * r.0, r.1 * r.1, r.2 * r.2);
    if !d.converged() {
        d.step_with_roots(r.0, r.1, r.2);
    }
    for _ in 0..tol::RF_MAX_ITERATIONS {
        if d.converged() {
            break;
        }
        d.step();
    }
    d.value().map(|v| v / k).filter(|v| v.is_finite())
}

/// Roots scaled by their largest `k` when it is far from 1 (R_F(k²x, ...) = R_F(x, ...)/k),
/// with `k`; `None` for invalid roots.
fn normalised_roots(r: (f64, f64, f64)) -> Option<((f64, f64, f64), f64)> {
    let ok = |v: f64| v.is_finite() && v >= 0.0;
    let zeros = u8::from(r.0 == 0.0) + u8::from(r.1 == 0.0) + u8::from(r.2 == 0.0);
    if !(ok(r.0) && ok(r.1) && ok(r.2) && zeros < 2) {
        return None;
    }
    let k = r.0.max(r.1).max(r.2);
    if (1e-50..=1e50).contains(&k) {
        Some((r, 1.0))
    } else {
        Some(((r.0 / k, r.1 / k, r.2 / k), k))
    }
}

/// Finite, non-negative, at most one zero.
#[inline]
fn rf_arguments_valid(x: f64, y: f64, z: f64) -> bool {
    let ok = |v: f64| v.is_finite() && v >= 0.0;
    let zeros = u8::from(x == 0.0) + u8::from(y == 0.0) + u8::from(z == 0.0);
    ok(x) && ok(y) && ok(z) && zeros < 2
}

/// The state of Carlson's duplication for one R_F.
#[derive(Clone, Copy)]
struct Duplication {
    x0: f64,
    y0: f64,
    a0: f64,
    x: f64,
    y: f64,
    z: f64,
    a: f64,
    q: f64,
    scale: f64,
}

impl Duplication {
    #[inline]
    fn new(x: f64, y: f64, z: f64) -> Self {
        let a0 = (x + y + z) / 3.0;
        // Carlson's bound: stop once 4^-n · Q < |A_n|, with Q = (3ε)^(-1/8) · max|A₀ − x₀|.
        let q = tol::RF_SERIES_FACTOR * (a0 - x).abs().max((a0 - y).abs()).max((a0 - z).abs());
        Duplication {
            x0: x,
            y0: y,
            a0,
            x,
            y,
            z,
            a: a0,
            q,
            scale: 1.0,
        }
    }

    #[inline]
    fn converged(&self) -> bool {
        self.q < self.a.abs()
    }

    #[inline]
    fn step(&mut self) {
        let (rx, ry, rz) = (self.x.sqrt(), self.y.sqrt(), self.z.sqrt());
        self.step_with_roots(rx, ry, rz);
    }

    /// One duplication, with √x, √y, √z given.
    #[inline]
    fn step_with_roots(&mut self, rx: f64, ry: f64, rz: f64) {
        let lambda = rx * ry + rx * rz + ry * rz;
        self.a = (self.a + lambda) * 0.25;
        self.x = (self.x + lambda) * 0.25;
        self.y = (self.y + lambda) * 0.25;
        self.z = (self.z + lambda) * 0.25;
        self.q *= 0.25;
        self.scale *= 4.0;
    }

    #[inline]
    fn value(&self) -> Option<f64> {
        let value = rf_series(self.a0, self.x0, self.y0, self.a, self.scale);
        value.is_finite().then_some(value)
    }
}

/// Why a bracketed root search did not return a root.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RootError {
    /// `f(lo)` and `f(hi)` have the same sign (or one is NaN): no root is bracketed.
    NotBracketed,
    /// The iteration limit was reached before the bracket shrank to the tolerance.
    NoConvergence,
}

/// Finds a root of `f` in `[lo, hi]` by Brent's method (Brent 1973, *Algorithms for
/// Minimization without Derivatives*, ch. 4), which never leaves the bracket.
///
/// `f(lo)` and `f(hi)` must have opposite signs (either may be `±∞`: such an end only steers
/// the search, by bisection). The result `x` satisfies `|x − x*| ≤ 4ε|x| + tol::ROOT_ABS_TOL`
/// for a root `x*`, or `f(x) == 0`.
///
/// # Errors
/// [`RootError::NotBracketed`] when the signs at the ends agree, [`RootError::NoConvergence`]
/// after [`tol::ROOT_MAX_ITERATIONS`] iterations.
///
/// # Examples
/// ```
/// use compass_gait::gait::numeric::brent;
/// let r = brent(|x| x * x - 2.0, 0.0, 2.0).unwrap();
/// assert!((r - 2f64.sqrt()).abs() < 1e-15);
/// assert!(brent(|x| x * x + 1.0, 0.0, 2.0).is_err());
/// ```
pub fn brent(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64) -> Result<f64, RootError> {
    let (fa0, fb0) = (f(lo), f(hi));
    brent_with(&mut f, lo, fa0, hi, fb0)
}

/// [`brent`] with the end values already known (saves two evaluations when the caller has
/// them from a scan).
///
/// # Errors
/// As [`brent`].
///
/// # Examples
/// ```
/// use compass_gait::gait::numeric::brent_with;
/// let f = |x: f64| x.cos() - x;
/// let r = brent_with(f, 0.0, f(0.0), 1.0, f(1.0)).unwrap();
/// assert!(f(r).abs() < 1e-15);
/// ```
pub fn brent_with(
    mut f: impl FnMut(f64) -> f64,
    lo: f64,
    f_lo: f64,
    hi: f64,
    f_hi: f64,
) -> Result<f64, RootError> {
    let (mut a, mut b, mut fa, mut fb) = (lo, hi, f_lo, f_hi);
    if fa.is_nan() || fb.is_nan() || !(a.is_finite() && b.is_finite()) {
        return Err(RootError::NotBracketed);
    }
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(RootError::NotBracketed);
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..tol::ROOT_MAX_ITERATIONS {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol::ROOT_ABS_TOL;
        let m = 0.5 * (c - b);
        if m.abs() <= tol1 || fb == 0.0 {
            return Ok(b);
        }
        let interpolate =
            e.abs() >= tol1 && fa.abs() > fb.abs() && fa.is_finite() && fc.is_finite();
        let mut bisect = true;
        if interpolate {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                // Secant.
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                // Inverse quadratic interpolation.
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if p.is_finite()
                && q.is_finite()
                && 2.0 * p < (3.0 * m * q - (tol1 * q).abs()).min((e * q).abs())
            {
                e = d;
                d = p / q;
                bisect = false;
            }
        }
        if bisect {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(m) };
        fb = f(b);
        if fb.is_nan() {
            return Err(RootError::NotBracketed);
        }
    }
    Err(RootError::NoConvergence)
}

/// Minimises a unimodal `f` on `[lo, hi]` by golden-section search, to
/// [`tol::MIN_REL_TOL`] relative in the argument. Returns `(x, f(x))`.
///
/// # Examples
/// ```
/// use compass_gait::gait::numeric::golden_min;
/// let (x, fx) = golden_min(|x| (x - 0.3) * (x - 0.3), 0.0, 1.0);
/// assert!((x - 0.3).abs() < 1e-7 && fx < 1e-14);
/// ```
pub fn golden_min(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    const INV_PHI: f64 = 0.618_033_988_749_894_9;
    let (mut a, mut b) = (lo, hi);
    let mut x1 = b - INV_PHI * (b - a);
    let mut x2 = a + INV_PHI * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..tol::ROOT_MAX_ITERATIONS {
        if (b - a).abs() <= tol::MIN_REL_TOL * (a.abs() + b.abs()) + tol::ROOT_ABS_TOL {
            break;
        }
        if f1 <= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - INV_PHI * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + INV_PHI * (b - a);
            f2 = f(x2);
        }
    }
    if f1 <= f2 { (x1, f1) } else { (x2, f2) }
}

/// Carlson's symmetric elliptic integral of the second kind,
/// `R_D(x, y, z) = (3/2) ∫₀^∞ dt / ((t+x)^½ (t+y)^½ (t+z)^{3/2})` (symmetric in x and y).
///
/// # Formula
/// Carlson's duplication (1995, *Numerical Algorithms* 10, 13–26, §2): the same steps as
/// [`carlson_rf`], plus the sum `3 Σ 4⁻ᵐ / (√zₘ (zₘ + λₘ))`, and the fifth-order series in the
/// normalised deviations from `A₀ = (x + y + 3z)/5`. The relative error is a few ulps.
///
/// Returns `None` when an argument is negative or not finite, when x and y are both zero, or
/// when z is zero (the integral diverges).
///
/// # Examples
/// ```
/// use compass_gait::gait::numeric::carlson_rd;
/// // Carlson (1995) §3: R_D(0, 2, 1) = 1.7972103521033883112, R_D(2, 3, 4) = 0.16510527294261053349.
/// assert!((carlson_rd(0.0, 2.0, 1.0).unwrap() - 1.797_210_352_103_388_3).abs() < 1e-15);
/// assert!((carlson_rd(2.0, 3.0, 4.0).unwrap() - 0.165_105_272_942_610_53).abs() < 1e-16);
/// // R_D(x, x, x) = x^(-3/2).
/// assert!((carlson_rd(4.0, 4.0, 4.0).unwrap() - 0.125).abs() < 1e-16);
/// assert!(carlson_rd(1.0, 1.0, 0.0).is_none());
/// ```
#[must_use]
pub fn carlson_rd(x: f64, y: f64, z: f64) -> Option<f64> {
    rf_rd(x, y, z).map(|(_, d)| d)
}

/// `(R_F(x, y, z), R_D(x, y, z))` from one duplication sequence: R_D's steps are R_F's, so a
/// caller that needs both (a half-step time and its derivative in the speed) pays for one.
/// `None` as for [`carlson_rd`].
pub(crate) fn rf_rd(x: f64, y: f64, z: f64) -> Option<(f64, f64)> {
    let ok = |v: f64| v.is_finite() && v >= 0.0;
    if !(ok(x) && ok(y) && ok(z) && z > 0.0 && x + y > 0.0) {
        return None;
    }
    let (x0, y0) = (x, y);
    let af0 = (x + y + z) / 3.0;
    let ad0 = (x + y + 3.0 * z) / 5.0;
    let spread = |a: f64| (a - x).abs().max((a - y).abs()).max((a - z).abs());
    let mut qf = tol::RF_SERIES_FACTOR * spread(af0);
    let mut qd = tol::RD_SERIES_FACTOR * spread(ad0);
    let (mut x, mut y, mut z, mut af, mut ad) = (x, y, z, af0, ad0);
    let (mut sum, mut weight, mut scale) = (0.0, 1.0, 1.0);
    for _ in 0..tol::RF_MAX_ITERATIONS {
        if qf < af && qd < ad {
            break;
        }
        let (rx, ry, rz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lambda = rx * ry + rx * rz + ry * rz;
        sum += weight / (rz * (z + lambda));
        weight *= 0.25;
        x = (x + lambda) * 0.25;
        y = (y + lambda) * 0.25;
        z = (z + lambda) * 0.25;
        af = (af + lambda) * 0.25;
        ad = (ad + lambda) * 0.25;
        qf *= 0.25;
        qd *= 0.25;
        scale *= 4.0;
    }
    let rf = rf_series(af0, x0, y0, af, scale);
    let inv = 1.0 / (ad * scale);
    let dx = (ad0 - x0) * inv;
    let dy = (ad0 - y0) * inv;
    let dz = -(dx + dy) / 3.0;
    let xy = dx * dy;
    let dz2 = dz * dz;
    let e2 = xy - 6.0 * dz2;
    let e3 = (3.0 * xy - 8.0 * dz2) * dz;
    let e4 = 3.0 * (xy - dz2) * dz2;
    let e5 = xy * dz2 * dz;
    let series = 1.0 - 3.0 * e2 / 14.0 + e3 / 6.0 + 9.0 * e2 * e2 / 88.0
        - 3.0 * e4 / 22.0
        - 9.0 * e2 * e3 / 52.0
        + 3.0 * e5 / 26.0;
    let rd = series * inv / ad.sqrt() + 3.0 * sum;
    (rf.is_finite() && rd.is_finite()).then_some((rf, rd))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn carlson_rf_matches_published_values() {
        // Carlson (1995) §3 test values.
        let cases = [
            ((1.0, 2.0, 0.0), 1.311_028_777_146_059_9),
            ((2.0, 3.0, 4.0), 0.584_082_841_677_151_7),
            ((0.5, 1.0, 0.0), 1.854_074_677_301_371_9),
        ];
        for ((x, y, z), want) in cases {
            let got = carlson_rf(x, y, z).unwrap();
            assert!(
                ((got - want) / want).abs() < 2e-16,
                "R_F({x},{y},{z}) = {got}, want {want}"
            );
        }
    }

    #[test]
    fn carlson_rd_matches_mpmath() {
        // mpmath.elliprd at 30 digits.
        let cases = [
            ((0.0, 2.0, 1.0), 1.797_210_352_103_388_3),
            ((2.0, 3.0, 4.0), 0.165_105_272_942_610_53),
            ((0.3, 0.7, 0.01), 52.387_043_670_566_45),
        ];
        for ((x, y, z), want) in cases {
            let (rf, rd) = rf_rd(x, y, z).unwrap();
            assert!(
                ((rd - want) / want).abs() < 4e-16,
                "R_D({x},{y},{z}) = {rd}, want {want}"
            );
            let f = carlson_rf(x, y, z).unwrap();
            assert!(((rf - f) / f).abs() < 4e-16);
        }
    }

    #[test]
    fn carlson_rf_is_homogeneous_of_degree_minus_half() {
        let (x, y, z) = (0.3, 1.7, 0.9);
        let lambda: f64 = 1e-6;
        let a = carlson_rf(lambda * x, lambda * y, lambda * z).unwrap();
        let b = carlson_rf(x, y, z).unwrap() / lambda.sqrt();
        assert!(((a - b) / b).abs() < 1e-15);
    }

    #[test]
    fn carlson_rf_rejects_bad_arguments() {
        assert!(carlson_rf(-1.0, 1.0, 1.0).is_none());
        assert!(carlson_rf(f64::NAN, 1.0, 1.0).is_none());
        assert!(carlson_rf(f64::INFINITY, 1.0, 1.0).is_none());
    }

    #[test]
    fn brent_handles_an_infinite_end() {
        let r = brent(
            |x| {
                if x == 0.0 {
                    f64::INFINITY
                } else {
                    1.0 / x - 2.0
                }
            },
            0.0,
            1.0,
        )
        .unwrap();
        assert!((r - 0.5).abs() < 1e-15);
    }

    #[test]
    fn brent_reports_an_unbracketed_interval() {
        assert_eq!(brent(|x| x + 1.0, 0.0, 1.0), Err(RootError::NotBracketed));
        assert_eq!(brent(|_| f64::NAN, 0.0, 1.0), Err(RootError::NotBracketed));
    }
}
