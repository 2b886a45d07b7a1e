//! One step, mid-stance to mid-stance (Eqns 1–12): speeds, ground-force margins, time, energy.
//!
//! [`take_step`] is the level step map; [`take_step_on`] takes a [`Ground`] and, off level
//! ground, evaluates the same map with the two stance angles θ − δ and θ + δ of a
//! `Tilt` (`take_step_with_tilt`). Both take their half-step times from `half_step_times`, the
//! level map with the same angle twice.

use super::numeric::{carlson_rf_from_roots, carlson_rf_pair_from_roots, rf_from_roots_unchecked};
use super::terrain::{Ground, Tilt};
use super::{Attempt, GaitError, Limits, Margin, Reason, half_angle, positive, tol};

/// The three ground-force margins `F = cos φ − φ̇²` of a step, each at the point of its arc
/// where it is smallest (MODEL.md). A step is feasible when all three are positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundForce {
    /// `1 − wᵢ²`, at mid-stance.
    pub midstance: f64,
    /// `cos θ − v⁻² = 3 cos θ − 2 − wᵢ²`, just before heel-strike (Eqn 3).
    pub before_heel_strike: f64,
    /// `cos θ − v⁺²`, just after heel-strike (Eqn 7).
    pub after_heel_strike: f64,
}

impl GroundForce {
    /// The margins below `required`, in the order the walker meets them.
    #[must_use]
    pub fn below(&self, required: f64) -> Vec<Margin> {
        [
            (Margin::Midstance, self.midstance),
            (Margin::BeforeHeelStrike, self.before_heel_strike),
            (Margin::AfterHeelStrike, self.after_heel_strike),
        ]
        .into_iter()
        .filter(|&(_, m)| m < required)
        .map(|(which, _)| which)
        .collect()
    }

    /// The smallest of the three.
    #[must_use]
    pub fn min(&self) -> f64 {
        self.midstance
            .min(self.before_heel_strike)
            .min(self.after_heel_strike)
    }
}

/// The energy books of a step, per M g ℓ (MODEL.md, "Energy per step").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// `Wₚ = P²/2`: the push-off impulse is orthogonal to the velocity it acts on.
    pub push_off_work: f64,
    /// `C = ½(v⁻² + P² − v⁺²)`, lost at heel-strike.
    pub collision_loss: f64,
    /// `Wₚ / D`: positive work per weight per (horizontal) distance.
    pub cost_of_transport: f64,
    /// The potential energy gained, `h` per M g ℓ (0 on level ground), so that
    /// `½(wᵢ₊₁² − wᵢ²) = Wₚ − C − h`.
    pub height_gain: f64,
}

impl Energy {
    /// The books of a step with push-off `p`, speeds `v⁻`, `v⁺` and length `d`.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Energy;
    /// // A steady step (v⁺ = v⁻): the collision takes back exactly the push-off's work.
    /// let e = Energy::of(0.2, 0.5, 0.5, 0.7);
    /// assert_eq!(e.push_off_work, 0.5 * 0.2 * 0.2);
    /// assert!((e.collision_loss - e.push_off_work).abs() < 1e-17);
    /// ```
    #[must_use]
    pub fn of(p: f64, v_minus: f64, v_plus: f64, d: f64) -> Self {
        let push_off_work = 0.5 * p * p;
        // ½(v⁻² + P² − v⁺²) = ½((v⁻ − v⁺)(v⁻ + v⁺) + P²): no cancellation when v⁺ ≈ v⁻.
        // It is ≥ 0 exactly (v⁺ is a projection of the velocity (v⁻, P)); rounding can make a
        // lossless collision come out as −1e-17, which is put back at 0.
        let collision_loss = (0.5 * ((v_minus - v_plus) * (v_minus + v_plus) + p * p)).max(0.0);
        Energy {
            push_off_work,
            collision_loss,
            cost_of_transport: push_off_work / d,
            height_gain: 0.0,
        }
    }

    /// The books of a step that also rises `height_gain` (h, per ℓ) over a horizontal length
    /// `d`: [`Self::of`] with the potential term.
    ///
    /// # Formula
    /// `Wₚ = P²/2`, `C = ½(v⁻² + P² − v⁺²)`, height gain h, cost of transport `Wₚ / D`
    /// (per horizontal distance): `½(wᵢ₊₁² − wᵢ²) = Wₚ − C − h`.
    ///
    /// # Examples
    /// ```
    /// use compass_gait::gait::Energy;
    /// let e = Energy::on_terrain(0.3, 0.5, 0.55, 0.7, 0.02);
    /// assert_eq!((e.height_gain, e.push_off_work), (0.02, 0.045));
    /// assert_eq!(Energy::on_terrain(0.3, 0.5, 0.55, 0.7, -0.0).height_gain.to_bits(), 0);
    /// ```
    #[must_use]
    pub fn on_terrain(p: f64, v_minus: f64, v_plus: f64, d: f64, height_gain: f64) -> Self {
        Energy {
            // `+ 0.0`: a level step gains 0, not −0.
            height_gain: height_gain + 0.0,
            ..Energy::of(p, v_minus, v_plus, d)
        }
    }
}

/// One feasible step of the walker: its controls, the speeds it passes through, its length,
/// time and speed, its energy and its ground-force margins.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// wᵢ, the mid-stance speed the step starts from.
    pub measured_speed: f64,
    /// θ, half the inter-leg angle at heel-strike.
    pub half_angle: f64,
    /// P, the push-off impulse.
    pub push_off: f64,
    /// v⁻, the stance-leg angular speed just before heel-strike (Eqn 1).
    pub before_heel_strike_speed: f64,
    /// v⁺, just after heel-strike (Eqn 5).
    pub after_heel_strike_speed: f64,
    /// wᵢ₊₁, the next mid-stance speed (Eqn 9).
    pub next_speed: f64,
    /// D = 2 sin θ (Eqn 10); on terrain the horizontal length 2 sin θ cos δ.
    pub step_length: f64,
    /// The step height asked for: how much higher the landing foot is than the stance foot
    /// (per ℓ; 0 on level ground; on a slope 2 sin θ sin γ).
    pub step_height: f64,
    /// The rise of the step, 2 sin θ sin δ: the step height, as the step's geometry has it.
    pub rise: f64,
    /// T½(wᵢ, θ), mid-stance to heel-strike (Eqn 4); on terrain T½(wᵢ, θ − δ).
    pub first_half_time: f64,
    /// T½(wᵢ₊₁, θ), heel-strike to the next mid-stance (Eqn 8); on terrain T½(wᵢ₊₁, θ + δ).
    pub second_half_time: f64,
    /// T, the sum of the two (Eqn 11).
    pub step_time: f64,
    /// V = D / T (Eqn 12).
    pub speed: f64,
    /// The energy books.
    pub energy: Energy,
    /// The three margins.
    pub ground_force: GroundForce,
}

impl Step {
    /// 2θ.
    #[must_use]
    pub fn interleg_angle(&self) -> f64 {
        2.0 * self.half_angle
    }
}

/// The time from mid-stance at speed `w` to a stance angle `θ` (Eqns 4 and 8), in closed form.
///
/// # Formula
/// `T½(w, θ) = ∫₀^θ dx / √(w² + 4 sin²(x/2)) = 2 sin φ · R_F(w² cos² φ, w² + 4 sin² φ, w²)`
/// with φ = θ/2 (MODEL.md), Carlson's R_F from [`carlson_rf`](super::numeric::carlson_rf).
///
/// Defined for w > 0 and θ = 0 or θ in [[`f64::MIN_POSITIVE`], π]; `None` elsewhere (NaN,
/// infinite, negative, subnormal θ). Accurate down to the smallest positive w.
///
/// # Examples
/// ```
/// use compass_gait::gait::half_step_time;
/// // The §5.1 human gait: T₀ = 2 T½(w₀, θ₀) = 1.78.
/// let t0 = 2.0 * half_step_time(0.370_176, 0.375_400).unwrap();
/// assert!((t0 - 1.78).abs() < 0.005);
/// // Small angles: T½ ≈ θ / w.
/// assert!((half_step_time(0.5, 1e-8).unwrap() - 2e-8).abs() < 1e-20);
/// assert!(half_step_time(0.0, 0.3).is_none());
/// ```
#[must_use]
pub fn half_step_time(w: f64, theta: f64) -> Option<f64> {
    if theta == 0.0 && w.is_finite() && w > 0.0 {
        return Some(0.0);
    }
    // Past π the closed form is not the integral; the walker's angles never come near it.
    if !(f64::MIN_POSITIVE..=std::f64::consts::PI).contains(&theta) {
        return None;
    }
    half_step_time_at(w, Angle::new(theta))
}

/// T½(w, θ) with the half-angle's sine and cosine known: R_F's arguments are (w c)²,
/// w² + 4s², w², given by their roots.
#[inline]
pub(crate) fn half_step_time_at(w: f64, a: Angle) -> Option<f64> {
    if !(w.is_finite() && w > 0.0) {
        return None;
    }
    // v = √(w² + 4 sin²(θ/2)); `hypot` (slower) only where the squares could overflow or
    // underflow.
    let two_s = 2.0 * a.s;
    let v = if (1e-150..1e150).contains(&w) && two_s > 1e-150 {
        (w * w + two_s * two_s).sqrt()
    } else {
        w.hypot(two_s)
    };
    if typical(w, v) {
        let [r] = rf_from_roots_unchecked([(w * a.c, v, w)]);
        return Some(2.0 * a.s * r).filter(|t| t.is_finite());
    }
    nearly_at_rest(w, v, a)
        .or_else(|| carlson_rf_from_roots((w * a.c, v, w)).map(|r| 2.0 * a.s * r))
        .filter(|t| t.is_finite())
}

/// Whether T½'s roots (w cos(θ/2), v, w) are ordinary: within a factor 1e9 of each other and
/// far from the ends of the double range, so that the unchecked duplication applies.
#[inline]
fn typical(w: f64, v: f64) -> bool {
    w >= 1e-9 * v && (1e-100..1e100).contains(&w) && v < 1e100
}

/// T½ for w ≤ 1e-9 v (a walker nearly at rest): R_F's limit for two small roots,
/// `R_F((wc)², v², w²) → ln(4v / (w(1 + c))) / v`, with the logarithm split so that a subnormal
/// w keeps its digits (`w c` would round). Exact to below 1e-17 relative there.
#[inline]
fn nearly_at_rest(w: f64, v: f64, a: Angle) -> Option<f64> {
    (w > 0.0 && w <= 1e-9 * v).then(|| 2.0 * a.s * (4f64.ln() + v.ln() - w.ln() - a.c.ln_1p()) / v)
}

/// A half-angle θ with sin(θ/2) and cos(θ/2), from which every other function of θ the step
/// needs follows by double-angle identities: one `sin_cos` a step.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Angle {
    /// sin(θ/2).
    pub s: f64,
    /// cos(θ/2).
    pub c: f64,
}

impl Angle {
    #[inline]
    pub(crate) fn new(theta: f64) -> Self {
        let (s, c) = super::trig::sin_cos(0.5 * theta);
        Angle { s, c }
    }
    /// 4 sin²(θ/2) = 2(1 − cos θ).
    #[inline]
    pub(crate) fn rise(self) -> f64 {
        4.0 * self.s * self.s
    }
    /// sin θ.
    #[inline]
    pub(crate) fn sin(self) -> f64 {
        2.0 * self.s * self.c
    }
    /// cos θ = 1 − 2 sin²(θ/2).
    #[inline]
    pub(crate) fn cos(self) -> f64 {
        1.0 - 2.0 * self.s * self.s
    }
    /// (sin 2θ, cos 2θ), with cos 2θ = 1 − 2 sin²θ (accurate for the small θ of most steps).
    #[inline]
    pub(crate) fn double(self) -> (f64, f64) {
        let (sin, cos) = (self.sin(), self.cos());
        (2.0 * sin * cos, 1.0 - 2.0 * sin * sin)
    }
    /// The margin `3 cos θ − 2 − w² = 1 − 6 sin²(θ/2) − w²` (Eqns 3 and 7).
    #[inline]
    pub(crate) fn margin(self, w: f64) -> f64 {
        1.0 - 6.0 * self.s * self.s - w * w
    }
}

/// `4 sin²(θ/2) = 2(1 − cos θ)`, the drop in v² from mid-stance to θ (Eqn 1), accurate for small θ.
#[inline]
pub(crate) fn rise(theta: f64) -> f64 {
    let s = (0.5 * theta).sin();
    4.0 * s * s
}

/// The margin `3 cos θ − 2 − w²` of Eqns 3 and 7, written `1 − 6 sin²(θ/2) − w²` so that
/// it stays accurate for small θ.
#[inline]
pub(crate) fn margin(w: f64, theta: f64) -> f64 {
    1.0 - 1.5 * rise(theta) - w * w
}

/// Evaluates the step map (Eqns 1, 5, 9) and checks it: returns the step when it reaches the
/// next mid-stance with every margin at least `limits.required_margin()`, a push-off in
/// `[0, max_push_off]` and a half-angle within the limits.
///
/// # Formula
/// `v⁻ = √(wᵢ² + 4 sin²(θ/2))`, `v⁺ = P sin 2θ + v⁻ cos 2θ`,
/// `wᵢ₊₁ = √((v⁺ − 2 sin(θ/2))(v⁺ + 2 sin(θ/2)))`, `D = 2 sin θ`,
/// `T = T½(wᵢ, θ) + T½(wᵢ₊₁, θ)`, `V = D/T`.
///
/// # Errors
/// [`GaitError::InvalidInput`] for wᵢ outside (0, 1e6], θ outside [1e-12, π/2) or a NaN P; then,
/// in the order the walker meets them: [`Reason::TakeoffBeforeHeelStrike`],
/// [`Reason::NegativePushOff`], [`Reason::FallsBack`] (v⁺ < 2 sin(θ/2): it stops short of
/// mid-stance, or rolls back at once when v⁺ ≤ 0), [`Reason::TakeoffAfterHeelStrike`],
/// [`Reason::AtRest`] (it stops exactly at mid-stance), and last [`Reason::OutsideLimits`].
/// [`Reason::NoSolution`] when |P| > 1e6 or the numbers overflow.
///
/// # Examples
/// ```
/// use compass_gait::gait::{take_step, Limits};
/// // A steady step of the §5.1 gait returns to its own speed.
/// let (w0, th0, p0) = (0.370_176_4, 0.375_400_6, 0.207_153);
/// let s = take_step(w0, th0, p0, &Limits::NONE).unwrap();
/// assert!((s.next_speed - w0).abs() < 1e-4);
/// // Energy balances: ½(wᵢ₊₁² − wᵢ²) = Wₚ − C.
/// let lhs = 0.5 * (s.next_speed.powi(2) - w0 * w0);
/// assert!((lhs - (s.energy.push_off_work - s.energy.collision_loss)).abs() < 1e-15);
/// // Without push-off a long step cannot reach the next mid-stance.
/// assert!(take_step(0.2, 0.6, 0.0, &Limits::NONE).is_err());
/// ```
pub fn take_step(
    measured_speed: f64,
    theta: f64,
    push_off: f64,
    limits: &Limits,
) -> Result<Step, GaitError> {
    let wi = positive("measured_speed", measured_speed)?;
    let theta = half_angle("half_angle", theta)?;
    take_step_at(wi, theta, Angle::new(theta), push_off, limits)
}

/// [`take_step`] with θ already validated and its [`Angle`] known (callers that computed the
/// push-off from the same angle save a `sin_cos`).
pub(crate) fn take_step_at(
    measured_speed: f64,
    theta: f64,
    a: Angle,
    push_off: f64,
    limits: &Limits,
) -> Result<Step, GaitError> {
    let wi = positive("measured_speed", measured_speed)?;
    let p = push_off;
    if p.is_nan() {
        return Err(GaitError::InvalidInput {
            quantity: "push_off",
            detail: "must be a number",
        });
    }
    if p.abs() > tol::INPUT_CEILING {
        let reason = if p < 0.0 {
            Reason::NegativePushOff
        } else {
            Reason::NoSolution
        };
        let detail =
            format!("the step needs a push-off of {p:e}, beyond the model's range (|P| ≤ 1e6)");
        return Err(GaitError::physical(reason, detail, None));
    }
    let two_s = 2.0 * a.s;
    let v_minus = (wi * wi + two_s * two_s).sqrt();
    let (sin2, cos2) = a.double();
    let v_plus = p * sin2 + v_minus * cos2;
    let ground_force = GroundForce {
        midstance: 1.0 - wi * wi,
        before_heel_strike: a.margin(wi),
        after_heel_strike: a.cos() - v_plus * v_plus,
    };
    let required = limits.required_margin();
    let attempt = |required: f64| Attempt {
        half_angle: theta,
        push_off: p,
        ground_force,
        failed_margins: ground_force.below(required),
    };
    let fail = |reason, detail: String| {
        Err(GaitError::physical(
            reason,
            detail,
            Some(attempt(tol::FORCE_FLOOR)),
        ))
    };

    if ground_force.midstance < tol::FORCE_FLOOR
        || ground_force.before_heel_strike < tol::FORCE_FLOOR
    {
        return fail(
            Reason::TakeoffBeforeHeelStrike,
            format!(
                "from mid-stance speed {wi} the ground force vanishes before heel-strike at half-angle {theta} (margin {:.6}; Eqn 3 needs 3 cos θ − 2 > wᵢ²)",
                ground_force.before_heel_strike.min(ground_force.midstance)
            ),
        );
    }
    if p < 0.0 {
        return fail(
            Reason::NegativePushOff,
            format!("the step needs a push-off of {p}, a pull on the trailing leg"),
        );
    }
    if v_plus <= 0.0 {
        return fail(
            Reason::FallsBack,
            format!("after heel-strike the speed is {v_plus} ≤ 0: the walker rolls back at once"),
        );
    }
    // wᵢ₊₁² = v⁺² − 4 sin²(θ/2), factored to keep the difference accurate.
    let next_sq = (v_plus - two_s) * (v_plus + two_s);
    if next_sq < 0.0 {
        return fail(
            Reason::FallsBack,
            format!(
                "after heel-strike the speed {v_plus} is below 2 sin(θ/2) = {two_s}: the walker stops short of mid-stance and falls back"
            ),
        );
    }
    if ground_force.after_heel_strike < tol::FORCE_FLOOR {
        return fail(
            Reason::TakeoffAfterHeelStrike,
            format!(
                "the ground force vanishes just after heel-strike (margin {:.6}; Eqn 7 needs cos θ > v⁺²)",
                ground_force.after_heel_strike
            ),
        );
    }
    let next_speed = next_sq.sqrt();
    let (Some(first_half_time), Some(second_half_time)) =
        half_step_times((wi, v_minus, a), (next_speed, v_plus, a))
    else {
        return fail(
            Reason::AtRest,
            format!(
                "the walker comes to rest at the next mid-stance (speed {next_speed:e}): the step never ends"
            ),
        );
    };
    if let Some(detail) = limit_violation(theta, p, &ground_force, limits) {
        return Err(GaitError::physical(
            Reason::OutsideLimits,
            detail,
            Some(attempt(required)),
        ));
    }

    let step_length = 2.0 * a.sin();
    let step_time = first_half_time + second_half_time;
    let step = Step {
        measured_speed: wi,
        half_angle: theta,
        push_off: p,
        before_heel_strike_speed: v_minus,
        after_heel_strike_speed: v_plus,
        next_speed,
        step_length,
        step_height: 0.0,
        rise: 0.0,
        first_half_time,
        second_half_time,
        step_time,
        speed: step_length / step_time,
        energy: Energy::of(p, v_minus, v_plus, step_length),
        ground_force,
    };
    let e = &step.energy;
    if [
        step.step_time,
        step.speed,
        e.push_off_work,
        e.collision_loss,
        e.cost_of_transport,
    ]
    .iter()
    .all(|x| x.is_finite())
    {
        Ok(step)
    } else {
        Err(GaitError::no_solution(format!(
            "a step of half-angle {theta:e} with push-off {p:e} is beyond the model's numeric range"
        )))
    }
}

/// T½(w₁, θ₁) and T½(w₂, θ₂) together, given v₁ = √(w₁² + 4 sin²(θ₁/2)) and v₂ likewise (the
/// speeds at the stance angles, which the step map has already): R_F's arguments are (w c)², v²,
/// w², so their square roots are known and the first duplication is free; where both lanes are
/// typical they run in lock-step. A level step passes θ twice; a terrain step θ₁ = θ − δ and
/// θ₂ = θ + δ. One function serves both so that the lock-step R_F has one caller, into which
/// it is inlined (a level copy of this function beside it made two, and it was inlined into
/// neither: BENCHMARKS.md, "Level ground at the cost before terrain").
#[inline]
pub(crate) fn half_step_times(
    (w1, v1, a1): (f64, f64, Angle),
    (w2, v2, a2): (f64, f64, Angle),
) -> (Option<f64>, Option<f64>) {
    let ok = |w: f64| w.is_finite() && w > 0.0;
    if typical(w1, v1) && typical(w2, v2) {
        let [r1, r2] = rf_from_roots_unchecked([(w1 * a1.c, v1, w1), (w2 * a2.c, v2, w2)]);
        let t = |a: Angle, r: f64| Some(2.0 * a.s * r).filter(|t| t.is_finite());
        return (t(a1, r1), t(a2, r2));
    }
    if nearly_at_rest(w1, v1, a1).is_some() || nearly_at_rest(w2, v2, a2).is_some() {
        return (half_step_time_at(w1, a1), half_step_time_at(w2, a2));
    }
    let (r1, r2) = carlson_rf_pair_from_roots((w1 * a1.c, v1, w1), (w2 * a2.c, v2, w2));
    let t = |w: f64, a: Angle, r: Option<f64>| {
        r.filter(|_| ok(w))
            .map(|r| 2.0 * a.s * r)
            .filter(|t| t.is_finite())
    };
    (t(w1, a1, r1), t(w2, a2, r2))
}

/// The step map on `ground` (MODEL.md, "Terrain"): [`take_step`] with the stance leg leaning
/// θ − δ at heel-strike and the new one θ + δ after it. On level ground it is [`take_step`]
/// itself (the same code and bits).
///
/// # Formula
/// With δ the chord angle of the ground ([`Ground::chord_angle`]):
/// `v⁻ = √(wᵢ² + 4 sin²((θ − δ)/2))`, `v⁺ = P sin 2θ + v⁻ cos 2θ`,
/// `wᵢ₊₁ = √(v⁺² − 4 sin²((θ + δ)/2))`; margins `1 − wᵢ²`, `cos(θ − δ) − v⁻²`,
/// `cos(θ + δ) − v⁺²`; `T = T½(wᵢ, θ − δ) + T½(wᵢ₊₁, θ + δ)`; horizontal `D = 2 sin θ cos δ`,
/// rise `h = 2 sin θ sin δ`; energy `½(wᵢ₊₁² − wᵢ²) = Wₚ − C − h`, cost of transport `Wₚ / D`.
///
/// # Errors
/// As [`take_step`]; before the physics, [`Reason::StepTooSteep`] when |δ| ≥ θ (for a step
/// height: |h| ≥ 2 sin²θ, which includes |h| ≥ 2 sin θ).
///
/// # Examples
/// ```
/// use compass_gait::gait::{take_step, take_step_on, Ground, Limits, Reason};
/// // Onto a 5 cm curb (ℓ = 1 m) the same controls leave the walker slower: it climbed.
/// let up = Ground::step(0.05).unwrap();
/// let level = take_step(0.37, 0.375, 0.21, &Limits::NONE).unwrap();
/// let s = take_step_on(0.37, 0.375, 0.21, &up, &Limits::NONE).unwrap();
/// assert!(s.next_speed < level.next_speed);
/// assert_eq!((s.step_height, s.rise, s.energy.height_gain), (0.05, 0.05, 0.05));
/// // The books: ½(wᵢ₊₁² − wᵢ²) = Wₚ − C − h.
/// let lhs = 0.5 * (s.next_speed.powi(2) - 0.37f64.powi(2));
/// let rhs = s.energy.push_off_work - s.energy.collision_loss - s.energy.height_gain;
/// assert!((lhs - rhs).abs() < 1e-15);
/// // Level ground is the level step, bit for bit.
/// assert_eq!(take_step_on(0.37, 0.375, 0.21, &Ground::LEVEL, &Limits::NONE).unwrap(), level);
/// // A short step cannot reach a high curb.
/// let e = take_step_on(0.37, 0.1, 0.21, &up, &Limits::NONE).unwrap_err();
/// assert_eq!(e.reason(), Some(Reason::StepTooSteep));
/// ```
pub fn take_step_on(
    measured_speed: f64,
    theta: f64,
    push_off: f64,
    ground: &Ground,
    limits: &Limits,
) -> Result<Step, GaitError> {
    if ground.is_level() {
        return take_step(measured_speed, theta, push_off, limits);
    }
    let wi = positive("measured_speed", measured_speed)?;
    let theta = half_angle("half_angle", theta)?;
    let p = not_nan_push_off(push_off)?;
    let a = Angle::new(theta);
    let Some(tilt) = Tilt::new(ground, a) else {
        return Err(too_steep(theta, ground));
    };
    step_with_tilt(wi, theta, a, &tilt, p, limits)
}

/// The push-off, refused when it is not a number.
#[inline]
fn not_nan_push_off(p: f64) -> Result<f64, GaitError> {
    if p.is_nan() {
        return Err(GaitError::InvalidInput {
            quantity: "push_off",
            detail: "must be a number",
        });
    }
    Ok(p)
}

/// The error for a step of half-angle `theta` that `ground` makes too steep.
pub(crate) fn too_steep(theta: f64, ground: &Ground) -> GaitError {
    let detail = match (ground.step_height(), ground.slope_angle()) {
        (Some(h), _) => format!(
            "a step of half-angle {theta} cannot land {h} leg lengths {}: the legs would cross the vertical (|δ| ≥ θ, i.e. |h| ≥ 2 sin²θ = {:.6}; steps from θ = {:.6} can)",
            if h > 0.0 { "up" } else { "down" },
            2.0 * theta.sin().powi(2),
            ground.min_half_angle()
        ),
        (None, Some(g)) => format!(
            "a step of half-angle {theta} cannot walk on a slope of {g} rad: the legs would cross the vertical (|γ| ≥ θ)"
        ),
        (None, None) => format!("a step of half-angle {theta} is too steep"),
    };
    GaitError::physical(Reason::StepTooSteep, detail, None)
}

/// [`take_step_on`] with θ validated and the step's [`Tilt`] known (push-off control computed
/// it for P).
pub(crate) fn take_step_with_tilt(
    measured_speed: f64,
    theta: f64,
    a: Angle,
    tilt: &Tilt,
    push_off: f64,
    limits: &Limits,
) -> Result<Step, GaitError> {
    let wi = positive("measured_speed", measured_speed)?;
    let p = not_nan_push_off(push_off)?;
    step_with_tilt(wi, theta, a, tilt, p, limits)
}

/// The step map off level ground, the speed, θ and P checked (a positive speed, P a number).
#[inline]
fn step_with_tilt(
    wi: f64,
    theta: f64,
    a: Angle,
    tilt: &Tilt,
    p: f64,
    limits: &Limits,
) -> Result<Step, GaitError> {
    if p.abs() > tol::INPUT_CEILING {
        let reason = if p < 0.0 {
            Reason::NegativePushOff
        } else {
            Reason::NoSolution
        };
        let detail =
            format!("the step needs a push-off of {p:e}, beyond the model's range (|P| ≤ 1e6)");
        return Err(GaitError::physical(reason, detail, None));
    }
    let (before, after) = (tilt.before, tilt.after);
    let two_s_before = 2.0 * before.s;
    let v_minus = (wi * wi + two_s_before * two_s_before).sqrt();
    let (sin2, cos2) = a.double();
    let v_plus = p * sin2 + v_minus * cos2;
    let ground_force = GroundForce {
        midstance: 1.0 - wi * wi,
        before_heel_strike: before.margin(wi),
        after_heel_strike: after.cos() - v_plus * v_plus,
    };
    let required = limits.required_margin();
    let attempt = |required: f64| Attempt {
        half_angle: theta,
        push_off: p,
        ground_force,
        failed_margins: ground_force.below(required),
    };
    let fail = |reason, detail: String| {
        Err(GaitError::physical(
            reason,
            detail,
            Some(attempt(tol::FORCE_FLOOR)),
        ))
    };
    if ground_force.midstance < tol::FORCE_FLOOR
        || ground_force.before_heel_strike < tol::FORCE_FLOOR
    {
        return fail(
            Reason::TakeoffBeforeHeelStrike,
            format!(
                "from mid-stance speed {wi} the ground force vanishes before heel-strike at half-angle {theta} (margin {:.6}; Eqn 3 on terrain needs cos(θ − δ) > v⁻²)",
                ground_force.before_heel_strike.min(ground_force.midstance)
            ),
        );
    }
    if p < 0.0 {
        return fail(
            Reason::NegativePushOff,
            format!("the step needs a push-off of {p}, a pull on the trailing leg"),
        );
    }
    if v_plus <= 0.0 {
        return fail(
            Reason::FallsBack,
            format!("after heel-strike the speed is {v_plus} ≤ 0: the walker rolls back at once"),
        );
    }
    let two_s_after = 2.0 * after.s;
    let next_sq = (v_plus - two_s_after) * (v_plus + two_s_after);
    if next_sq < 0.0 {
        return fail(
            Reason::FallsBack,
            format!(
                "after heel-strike the speed {v_plus} is below 2 sin((θ + δ)/2) = {two_s_after}: the walker stops short of mid-stance and falls back"
            ),
        );
    }
    if ground_force.after_heel_strike < tol::FORCE_FLOOR {
        return fail(
            Reason::TakeoffAfterHeelStrike,
            format!(
                "the ground force vanishes just after heel-strike (margin {:.6}; Eqn 7 on terrain needs cos(θ + δ) > v⁺²)",
                ground_force.after_heel_strike
            ),
        );
    }
    let next_speed = next_sq.sqrt();
    let (Some(first_half_time), Some(second_half_time)) =
        half_step_times((wi, v_minus, before), (next_speed, v_plus, after))
    else {
        return fail(
            Reason::AtRest,
            format!(
                "the walker comes to rest at the next mid-stance (speed {next_speed:e}): the step never ends"
            ),
        );
    };
    if let Some(detail) = limit_violation(theta, p, &ground_force, limits) {
        return Err(GaitError::physical(
            Reason::OutsideLimits,
            detail,
            Some(attempt(required)),
        ));
    }
    let step_length = 2.0 * a.sin() * tilt.cos_delta;
    let step_time = first_half_time + second_half_time;
    let step = Step {
        measured_speed: wi,
        half_angle: theta,
        push_off: p,
        before_heel_strike_speed: v_minus,
        after_heel_strike_speed: v_plus,
        next_speed,
        step_length,
        step_height: tilt.rise,
        rise: tilt.rise,
        first_half_time,
        second_half_time,
        step_time,
        speed: step_length / step_time,
        energy: Energy::on_terrain(p, v_minus, v_plus, step_length, tilt.rise),
        ground_force,
    };
    let e = &step.energy;
    if [
        step.step_time,
        step.speed,
        e.push_off_work,
        e.collision_loss,
        e.cost_of_transport,
    ]
    .iter()
    .all(|x| x.is_finite())
    {
        Ok(step)
    } else {
        Err(GaitError::no_solution(format!(
            "a step of half-angle {theta:e} with push-off {p:e} is beyond the model's numeric range"
        )))
    }
}

/// Which limit a step with these controls and margins breaks, as a sentence.
pub(crate) fn limit_violation(
    theta: f64,
    p: f64,
    ground_force: &GroundForce,
    limits: &Limits,
) -> Option<String> {
    if let Some(max) = limits.max_push_off()
        && p > max
    {
        return Some(format!(
            "the step needs a push-off of {p}, above max_push_off = {max}"
        ));
    }
    let (lo, hi) = limits.half_angle_range();
    if theta < lo {
        return Some(format!(
            "the step needs a half-angle of {theta}, below min_half_angle = {lo}"
        ));
    }
    if theta > hi {
        return Some(format!(
            "the step needs a half-angle of {theta}, above max_half_angle = {hi}"
        ));
    }
    if let Some(min) = limits.min_ground_force()
        && ground_force.min() < min
    {
        return Some(format!(
            "the step's smallest ground-force margin is {:.6}, below min_ground_force = {min}",
            ground_force.min()
        ));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_step_time_matches_the_small_angle_limit() {
        // T½ = θ/w − θ³/(24 w³)(…) for small θ: at θ = 1e-6 the first term is exact to 1e-12.
        let t = half_step_time(0.3, 1e-6).unwrap();
        assert!((t - 1e-6 / 0.3).abs() < 1e-17);
    }

    #[test]
    fn a_huge_push_off_is_a_take_off_not_an_overflow() {
        let err = take_step(0.3, 0.3, 1e5, &Limits::NONE).unwrap_err();
        assert_eq!(err.reason(), Some(Reason::TakeoffAfterHeelStrike));
        let err = take_step(0.3, 0.3, f64::MAX, &Limits::NONE).unwrap_err();
        assert_eq!(err.reason(), Some(Reason::NoSolution));
    }

    #[test]
    fn margins_below_lists_the_failing_ones_in_order() {
        let g = GroundForce {
            midstance: 0.5,
            before_heel_strike: -0.1,
            after_heel_strike: 0.01,
        };
        assert_eq!(
            g.below(0.05),
            vec![Margin::BeforeHeelStrike, Margin::AfterHeelStrike]
        );
    }
}

#[cfg(test)]
mod terrain_tests {
    use super::*;

    #[test]
    fn a_terrain_step_balances_its_books_with_the_height_gained() {
        for (h, theta, p) in [(0.05, 0.375, 0.21), (-0.05, 0.375, 0.1), (0.2, 0.5, 0.6)] {
            let ground = Ground::step(h).unwrap();
            let s = take_step_on(0.37, theta, p, &ground, &Limits::NONE).unwrap();
            let lhs = 0.5 * (s.next_speed.powi(2) - 0.37f64.powi(2));
            let e = s.energy;
            let rhs = e.push_off_work - e.collision_loss - e.height_gain;
            assert!((lhs - rhs).abs() < 1e-15, "{lhs} vs {rhs}");
            assert_eq!((s.step_height, s.rise, e.height_gain), (h, h, h));
            // The step time is the two half-step times at θ ∓ δ.
            let d = ground.chord_angle(theta).unwrap();
            let t1 = half_step_time(0.37, theta - d).unwrap();
            let t2 = half_step_time(s.next_speed, theta + d).unwrap();
            assert!((s.step_time - (t1 + t2)).abs() < 1e-14 * s.step_time);
            assert!((s.step_length - 2.0 * theta.sin() * d.cos()).abs() < 1e-15);
        }
    }

    #[test]
    fn a_step_too_steep_for_its_half_angle_is_a_typed_error() {
        let up = Ground::step(0.3).unwrap();
        let e = take_step_on(0.3, 0.3, 0.2, &up, &Limits::NONE).unwrap_err();
        assert_eq!(e.reason(), Some(Reason::StepTooSteep));
        let hill = Ground::slope(-0.3).unwrap();
        let e = take_step_on(0.3, 0.29, 0.2, &hill, &Limits::NONE).unwrap_err();
        assert_eq!(e.reason(), Some(Reason::StepTooSteep));
    }

    #[test]
    fn level_steps_carry_exact_zeros_for_the_height() {
        let s = take_step(0.37, 0.375, 0.21, &Limits::NONE).unwrap();
        assert_eq!(
            (
                s.step_height.to_bits(),
                s.rise.to_bits(),
                s.energy.height_gain.to_bits()
            ),
            (0, 0, 0)
        );
    }
}
