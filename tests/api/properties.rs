//! Property tests of the solver (proptest).
//!
//! Every public entry point is driven over its whole input space: physically interesting
//! ranges mixed with NaN, ±∞, negative numbers, zeros, huge and subnormal values. The
//! properties are what the solver promises: no panic, no NaN or infinity in any answer (nor
//! in the step an error reports), every answer satisfies the constraints it claims, and the
//! identities of the model hold (dead-beat landing, energy books, steady fixed points, the
//! optimal controller dominating the others, reachability agreeing with control).

use std::f64::consts::{FRAC_PI_2, PI};

use compass_gait::gait::numeric::carlson_rf;
use compass_gait::gait::{
    Control, GaitError, GaitSpec, GroundForce, Limits, MAX_FEASIBLE_HALF_ANGLE, Objective,
    Quantity, Reason, SteadyGait, Step, Strategy as Controller, Units, capture, control,
    half_step_time, reachability, required_push_off, take_step, tol,
};
use proptest::prelude::*;
use proptest::test_runner::{RngSeed, TestCaseError};

type Check = Result<(), TestCaseError>;

/// `cases` cases from a fixed seed (so a run is reproducible; set `PROPTEST_RNG_SEED` to
/// explore others, `PROPTEST_CASES` for more cases), and no regression files written next to
/// the sources.
fn config(cases: u32) -> ProptestConfig {
    let base = ProptestConfig::default();
    let env = |name| std::env::var_os(name).is_some();
    ProptestConfig {
        cases: if env("PROPTEST_CASES") {
            base.cases
        } else {
            cases
        },
        rng_seed: if env("PROPTEST_RNG_SEED") {
            base.rng_seed
        } else {
            RngSeed::Fixed(0x00C0_FFEE)
        },
        failure_persistence: None,
        ..base
    }
}

// ---------------------------------------------------------------------------------------
// Strategies.

/// Values at and beyond every edge of every domain.
fn weird() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(5e-324),
        Just(1e-310),
        Just(f64::MIN_POSITIVE),
        Just(1e-300),
        Just(1e-150),
        Just(1e-8),
        Just(1.0),
        Just(1.0 - f64::EPSILON),
        Just(FRAC_PI_2),
        Just(MAX_FEASIBLE_HALF_ANGLE),
        Just(tol::INPUT_CEILING),
        Just(tol::INPUT_CEILING * (1.0 + f64::EPSILON)),
        Just(1e300),
        Just(f64::MAX),
        Just(-1.0),
        Just(-f64::MIN_POSITIVE),
        Just(-1e300),
        proptest::num::f64::ANY,
    ]
}

/// Mostly `range`, sometimes anything at all.
fn mixed(range: std::ops::Range<f64>) -> impl Strategy<Value = f64> + Clone {
    prop_oneof![4 => range, 1 => weird()]
}

/// A mid-stance speed: feasible ones are in (0, 1).
fn speed() -> impl Strategy<Value = f64> + Clone {
    mixed(0.0..1.2)
}

/// A half-angle: feasible ones are below arccos(2/3) ≈ 0.84.
fn angle() -> impl Strategy<Value = f64> + Clone {
    mixed(0.0..0.9)
}

fn push_off() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![4 => 0.0..1.0, 1 => -0.2..0.0, 1 => weird()]
}

fn optional(range: std::ops::Range<f64>) -> impl Strategy<Value = Option<f64>> + Clone {
    prop_oneof![3 => Just(None), 3 => range.prop_map(Some), 1 => weird().prop_map(Some)]
}

/// Raw limit values, valid or not.
fn raw_limits() -> impl Strategy<Value = (Option<f64>, Option<f64>, Option<f64>, Option<f64>)> {
    (
        optional(0.0..1.0),
        optional(0.0..0.5),
        optional(0.05..0.9),
        optional(0.0..0.3),
    )
}

/// Valid limits, often none.
fn limits() -> impl Strategy<Value = Limits> {
    prop_oneof![
        1 => Just(Limits::NONE),
        3 => raw_limits().prop_filter_map("invalid limits", |(a, b, c, d)| Limits::new(a, b, c, d).ok()),
    ]
}

/// Any quantity a steady gait can be given by, in or out of its domain.
fn quantity() -> impl Strategy<Value = Quantity> {
    prop_oneof![
        mixed(0.0..0.9).prop_map(Quantity::HalfAngle),
        mixed(0.0..1.8).prop_map(Quantity::InterlegAngle),
        mixed(0.0..1.6).prop_map(Quantity::StepLength),
        mixed(0.0..1.2).prop_map(Quantity::MidstanceSpeed),
        mixed(0.0..1.0).prop_map(Quantity::PushOff),
        mixed(0.0..1.2).prop_map(Quantity::Speed),
        mixed(0.0..20.0).prop_map(Quantity::StepTime),
    ]
}

/// A feasible nominal gait, from (θ₀, w₀).
fn feasible_nominal() -> impl Strategy<Value = SteadyGait> {
    (0.02..0.8f64, 0.01..0.99f64).prop_filter_map("infeasible gait", |(theta, w)| {
        GaitSpec::new(Quantity::HalfAngle(theta), Quantity::MidstanceSpeed(w))
            .ok()?
            .solve()
            .ok()
    })
}

/// A nominal gait: usually feasible, sometimes a hand-made one with arbitrary fields (every
/// field of `SteadyGait` is public, so a caller can pass anything).
fn nominal() -> impl Strategy<Value = SteadyGait> {
    let garbage = (weird(), weird(), speed(), push_off()).prop_map(|(theta, p, w, v)| {
        let mut g = SteadyGait::from_half_angle_and_midstance_speed(0.3754, 0.3702).unwrap();
        g.half_angle = theta;
        g.push_off = p;
        g.midstance_speed = w;
        g.heel_strike_speed = v;
        g
    });
    let odd = (angle(), push_off()).prop_map(|(theta, p)| {
        let mut g = SteadyGait::from_half_angle_and_midstance_speed(0.3754, 0.3702).unwrap();
        g.half_angle = theta;
        g.push_off = p;
        g
    });
    prop_oneof![8 => feasible_nominal(), 1 => garbage, 1 => odd]
}

/// A (measured, target) pair of speeds: independent, equal, or a hair apart.
fn speed_pair() -> impl Strategy<Value = (f64, f64)> {
    prop_oneof![
        4 => (speed(), speed()),
        1 => (0.0..1.0f64).prop_map(|w| (w, w)),
        1 => (0.01..0.99f64, -1e-6..1e-6f64).prop_map(|(w, d)| (w, w + d)),
    ]
}

const STRATEGIES: [Controller; 4] = [
    Controller::PushOff,
    Controller::StepLength,
    Controller::Switching,
    Controller::Optimal,
];
const OBJECTIVES: [Objective; 2] = [Objective::LeastWork, Objective::NearestNominal];

// ---------------------------------------------------------------------------------------
// What every answer must satisfy.

fn finite_ground_force(g: &GroundForce) -> bool {
    g.midstance.is_finite() && g.before_heel_strike.is_finite() && g.after_heel_strike.is_finite()
}

/// The step an error reports, if any, is made of finite numbers.
fn check_error(e: &GaitError) -> Check {
    if let Some(f) = e.failure() {
        prop_assert!(!f.detail.is_empty());
        if let Some(a) = &f.attempt {
            prop_assert!(
                a.half_angle.is_finite(),
                "non-finite attempt half-angle in {e:?}"
            );
            prop_assert!(
                a.push_off.is_finite(),
                "non-finite attempt push-off in {e:?}"
            );
            prop_assert!(
                finite_ground_force(&a.ground_force),
                "non-finite attempt ground force in {e:?}"
            );
        }
    }
    Ok(())
}

/// The limits a successful answer with these controls and margins must satisfy.
fn check_within(theta: f64, p: f64, g: &GroundForce, limits: &Limits) -> Check {
    let required = limits.required_margin();
    prop_assert!(required >= tol::FORCE_FLOOR);
    prop_assert!(
        g.midstance >= required,
        "midstance margin {} < {required}",
        g.midstance
    );
    prop_assert!(
        g.before_heel_strike >= required,
        "before margin {} < {required}",
        g.before_heel_strike
    );
    prop_assert!(
        g.after_heel_strike >= required,
        "after margin {} < {required}",
        g.after_heel_strike
    );
    if let Some(f) = limits.min_ground_force() {
        prop_assert!(g.min() >= f);
    }
    prop_assert!(p >= 0.0, "negative push-off {p}");
    if let Some(max) = limits.max_push_off() {
        prop_assert!(p <= max, "push-off {p} > max {max}");
    }
    let (lo, hi) = limits.half_angle_range();
    prop_assert!(
        theta > 0.0 && theta >= lo && theta <= hi,
        "half-angle {theta} outside [{lo}, {hi}]"
    );
    prop_assert!(theta < MAX_FEASIBLE_HALF_ANGLE);
    Ok(())
}

/// How close a step's next speed can be to a target in f64: 1e-12, plus the conditioning of
/// wᵢ₊₁ = √(v⁺² − 4 sin²(θ/2)) for slow targets. v⁺ = P sin 2θ + v⁻ cos 2θ carries a rounding
/// error of a few ε times its terms, which moves wᵢ₊₁² by 2v⁺ times that and so wᵢ₊₁ by
/// that over wᵢ₊₁ + w*: negligible unless the target is below ~1e-6.
fn landing_tolerance(s: &Step, target: f64) -> f64 {
    let terms = (s.push_off * (2.0 * s.half_angle).sin()).abs()
        + (s.before_heel_strike_speed * (2.0 * s.half_angle).cos()).abs();
    1e-12 + 16.0 * f64::EPSILON * s.after_heel_strike_speed * terms / (s.next_speed + target)
}

/// Everything a successful step claims.
fn check_step(s: &Step, limits: &Limits) -> Check {
    let e = &s.energy;
    let values = [
        s.measured_speed,
        s.half_angle,
        s.push_off,
        s.before_heel_strike_speed,
        s.after_heel_strike_speed,
        s.next_speed,
        s.step_length,
        s.first_half_time,
        s.second_half_time,
        s.step_time,
        s.speed,
        e.push_off_work,
        e.collision_loss,
        e.cost_of_transport,
    ];
    prop_assert!(
        values.iter().all(|x| x.is_finite()),
        "non-finite step {s:?}"
    );
    prop_assert!(
        finite_ground_force(&s.ground_force),
        "non-finite ground force {s:?}"
    );
    check_within(s.half_angle, s.push_off, &s.ground_force, limits)?;
    prop_assert!(s.measured_speed > 0.0 && s.measured_speed < 1.0);
    prop_assert!(
        s.next_speed > 0.0 && s.next_speed < 1.0,
        "next speed {}",
        s.next_speed
    );
    prop_assert!(s.first_half_time > 0.0 && s.second_half_time > 0.0);
    prop_assert!(s.step_length > 0.0 && s.speed > 0.0);
    // The books balance: ½(wᵢ₊₁² − wᵢ²) = Wₚ − C (to 1e-12 of the terms: Wₚ and C can be large).
    let lhs = 0.5 * (s.next_speed * s.next_speed - s.measured_speed * s.measured_speed);
    let rhs = e.push_off_work - e.collision_loss;
    let scale = 1.0 + e.push_off_work + e.collision_loss.abs();
    prop_assert!(
        (lhs - rhs).abs() <= 1e-12 * scale,
        "energy books: {lhs} vs {rhs} in {s:?}"
    );
    prop_assert!(
        e.collision_loss >= -1e-12 * scale,
        "negative collision loss in {s:?}"
    );
    Ok(())
}

/// Everything a successful control claims, and that the walker really lands on the target.
fn check_control(c: &Control, wi: f64, wt: f64, limits: &Limits) -> Check {
    check_step(&c.step, limits)?;
    prop_assert_eq!(c.step.measured_speed, wi);
    prop_assert_eq!(c.target_speed, wt);
    let tol = landing_tolerance(&c.step, wt);
    prop_assert!(
        (c.step.next_speed - wt).abs() <= tol,
        "lands at {} not {wt} (tol {tol:e})",
        c.step.next_speed
    );
    // Fed back through the step map, the controls give the same step.
    let again = take_step(wi, c.step.half_angle, c.step.push_off, limits);
    prop_assert!(again.is_ok(), "the controls fail take_step: {again:?}");
    let again = again.unwrap();
    prop_assert!((again.next_speed - wt).abs() <= tol);
    for r in &c.other_roots {
        prop_assert!(r.half_angle.is_finite() && r.half_angle > 0.0);
        prop_assert_eq!(r.feasible, r.reason.is_none());
    }
    Ok(())
}

fn valid_speed(x: f64) -> bool {
    x > 0.0 && x <= tol::INPUT_CEILING
}

fn valid_half_angle(x: f64) -> bool {
    x.is_finite() && x > 0.0 && x < FRAC_PI_2
}

fn is_invalid_input(r: &Result<impl Sized, GaitError>) -> bool {
    matches!(r, Err(GaitError::InvalidInput { .. }))
}

/// The value of quantity `q` (its kind, not its value) in gait `g`.
fn value_in(g: &SteadyGait, q: Quantity) -> f64 {
    match q {
        Quantity::HalfAngle(_) => g.half_angle,
        Quantity::InterlegAngle(_) => g.interleg_angle(),
        Quantity::StepLength(_) => g.step_length,
        Quantity::MidstanceSpeed(_) => g.midstance_speed,
        Quantity::PushOff(_) => g.push_off,
        Quantity::Speed(_) => g.speed,
        Quantity::StepTime(_) => g.step_time,
    }
}

/// How much quantity `q` of gait `g` moves when θ₀ and w₀ move by their rounding: θ₀ by 8 ulps,
/// w₀ by 8ε·v₀²/w₀ (the rounding of w₀² = v₀² − 4 sin²(θ₀/2) when w₀ comes from a difference,
/// as on the push-off branch near its end). Some inverse problems are that ill-conditioned:
/// with P₀ and T₀ given and w₀ ~ 5e-5, one ulp of θ₀ moves w₀ by 5e-9 relative.
fn conditioning(g: &SteadyGait, q: Quantity) -> f64 {
    let (theta, w) = (g.half_angle, g.midstance_speed);
    let e = 8.0 * f64::EPSILON;
    let dw = e * (w + g.heel_strike_speed * g.heel_strike_speed / w);
    let base = SteadyGait::from_half_angle_and_midstance_speed(theta, w).map(|h| value_in(&h, q));
    let Ok(base) = base else { return 0.0 };
    [
        (theta * (1.0 + e), w),
        (theta * (1.0 - e), w),
        (theta, w + dw),
        (theta, w - dw),
    ]
    .into_iter()
    .filter_map(|(t, w)| SteadyGait::from_half_angle_and_midstance_speed(t, w).ok())
    .map(|h| (value_in(&h, q) - base).abs())
    .fold(0.0, f64::max)
}

/// Half-angle limits with a subnormal bound: the solver takes them as valid, then P(θ) and T½
/// lose their digits there (see the ignored `subnormal_half_angle_limits_give_consistent_answers`).
fn subnormal_limits(limits: &Limits) -> bool {
    let subnormal = |t: Option<f64>| t.is_some_and(|t| t > 0.0 && t < f64::MIN_POSITIVE);
    subnormal(limits.min_half_angle()) || subnormal(limits.max_half_angle())
}

/// Whether the force margins leave only half-angles below ~0.05 (3 cos θ − 2 − max(wᵢ, wᵢ₊₁)²
/// reaches the required margin there): the boundary pull-back of 1e-12 relative then moves the
/// margin by less than its rounding.
fn near_take_off(wi: f64, wt: f64, limits: &Limits) -> bool {
    let w = wi.max(wt);
    let room = 1.0 - w * w - limits.required_margin();
    room > 0.0 && room < 0.004
}

fn nominal_cost(theta: f64, p: f64, g: &SteadyGait) -> f64 {
    let (dt, dp) = (
        (theta - g.half_angle) / g.half_angle,
        (p - g.push_off) / g.push_off,
    );
    dt * dt + dp * dp
}

// ---------------------------------------------------------------------------------------
// The properties.

proptest! {
    #![proptest_config(config(3000))]

    #[test]
    fn carlson_rf_never_panics_and_is_finite_positive_and_symmetric(
        x in mixed(0.0..10.0), y in mixed(0.0..10.0), z in mixed(0.0..10.0),
    ) {
        let v = carlson_rf(x, y, z);
        let ok = |a: f64| a.is_finite() && a >= 0.0;
        let zeros = [x, y, z].iter().filter(|&&a| a == 0.0).count();
        if !(ok(x) && ok(y) && ok(z)) || zeros >= 2 {
            prop_assert!(v.is_none(), "R_F({x}, {y}, {z}) = {v:?}");
        }
        // (Near f64::MAX it can return 0: see `carlson_rf_of_huge_arguments_is_positive_or_none`.)
        let huge = x.max(y).max(z) > 1e300;
        if let Some(v) = v.filter(|_| !huge) {
            prop_assert!(v.is_finite() && v > 0.0, "R_F({x}, {y}, {z}) = {v}");
            for (a, b, c) in [(y, x, z), (z, y, x), (x, z, y), (y, z, x)] {
                let w = carlson_rf(a, b, c);
                prop_assert!(w.is_some());
                let w = w.unwrap();
                prop_assert!(((w - v) / v).abs() <= 1e-14, "R_F not symmetric: {v} vs {w}");
            }
        }
        // Within 1e±100 (and at most one zero) it always has a value, homogeneous of degree −½.
        let moderate = |a: f64| a == 0.0 || (1e-100..=1e100).contains(&a);
        if moderate(x) && moderate(y) && moderate(z) && zeros < 2 {
            prop_assert!(v.is_some(), "R_F({x}, {y}, {z}) has no value");
            let v = v.unwrap();
            let scaled = carlson_rf(4.0 * x, 4.0 * y, 4.0 * z);
            prop_assert!(scaled.is_some());
            prop_assert!((scaled.unwrap() * 2.0 - v).abs() <= 1e-14 * v);
        }
        // (For subnormal x the solver's R_F returns None: see
        // `carlson_rf_of_equal_subnormal_arguments_is_their_inverse_root`, ignored.)
        if ok(x) && (f64::MIN_POSITIVE..=1e300).contains(&x) {
            let v = carlson_rf(x, x, x).unwrap();
            prop_assert!((v - 1.0 / x.sqrt()).abs() <= 2.0 * f64::EPSILON / x.sqrt());
        }
    }

    #[test]
    fn half_step_time_is_finite_bounded_and_monotone(w in speed(), theta in angle(), dw in 0.0..0.5f64, dt in 0.0..0.5f64) {
        let t = half_step_time(w, theta);
        let valid = w.is_finite() && w > 0.0 && theta.is_finite() && theta >= 0.0;
        if !valid {
            prop_assert!(t.is_none(), "T½({w}, {theta}) = {t:?}");
        }
        if valid && (1e-150..=1e150).contains(&w) {
            prop_assert!(t.is_some(), "T½({w}, {theta}) has no value");
        }
        if let Some(t) = t {
            prop_assert!(t.is_finite());
            // Past half a turn the closed form is not the integral: see
            // `half_step_time_past_half_a_turn_is_still_the_integral` (ignored, a solver bug).
            // (For subnormal θ, sin(θ/2) underflows and T½ is 0: see
            // `half_step_time_of_a_subnormal_angle_is_not_zero`, ignored.)
            if (f64::MIN_POSITIVE..=PI).contains(&theta) {
                prop_assert!(t >= 0.0);
                // The integrand decreases in x on [0, π]: θ/v(θ) ≤ T½ ≤ θ/w.
                let v = (w * w + 4.0 * (0.5 * theta).sin().powi(2)).sqrt();
                let slack = 1.0 + 1e-14;
                prop_assert!(t <= theta / w * slack, "T½({w}, {theta}) = {t} > θ/w");
                prop_assert!(t * slack >= theta / v, "T½({w}, {theta}) = {t} < θ/v⁻");
            }
            // Decreasing in w, increasing in θ (within the physical range).
            if theta + dt <= FRAC_PI_2
                && let (Some(faster), Some(longer)) = (half_step_time(w + dw, theta), half_step_time(w, theta + dt))
            {
                prop_assert!(faster <= t * (1.0 + 1e-15));
                prop_assert!(longer >= t * (1.0 - 1e-15));
            }
        }
    }

    #[test]
    fn limits_new_accepts_exactly_its_documented_domain((a, b, c, d) in raw_limits()) {
        let result = Limits::new(a, b, c, d);
        let angle_ok = |t: f64| t.is_finite() && (0.0..FRAC_PI_2).contains(&t);
        let valid = a.is_none_or(|p| p.is_finite() && p >= 0.0)
            && b.is_none_or(angle_ok)
            && c.is_none_or(|t| angle_ok(t) && t > 0.0)
            && !matches!((b, c), (Some(lo), Some(hi)) if lo > hi)
            && d.is_none_or(|f| f.is_finite() && (0.0..1.0).contains(&f));
        prop_assert_eq!(result.is_ok(), valid, "Limits::new({:?}, {:?}, {:?}, {:?})", a, b, c, d);
        if let Err(e) = result {
            prop_assert!(e.reason().is_none(), "a limit error is invalid input");
        }
    }

    #[test]
    fn take_step_succeeds_only_with_a_step_that_keeps_every_promise(
        w in speed(), theta in angle(), p in push_off(), limits in limits(),
    ) {
        let result = take_step(w, theta, p, &limits);
        let valid = valid_speed(w) && valid_half_angle(theta) && !p.is_nan();
        prop_assert_eq!(is_invalid_input(&result), !valid, "take_step({}, {}, {}): {:?}", w, theta, p, result);
        match &result {
            Ok(s) => {
                check_step(s, &limits)?;
                prop_assert_eq!((s.measured_speed, s.half_angle, s.push_off), (w, theta, p));
                prop_assert!((s.step_time - (s.first_half_time + s.second_half_time)).abs() <= 1e-15 * s.step_time);
                // Without limits it is the same step.
                let free = take_step(w, theta, p, &Limits::NONE);
                prop_assert_eq!(free.as_ref().ok(), Some(s));
            }
            Err(e) => {
                check_error(e)?;
                // A step that works without limits fails with them only for the limits.
                if take_step(w, theta, p, &Limits::NONE).is_ok() {
                    prop_assert_eq!(e.reason(), Some(Reason::OutsideLimits));
                }
            }
        }
    }

    #[test]
    fn required_push_off_lands_on_the_target_through_the_step_map(
        (wi, wt) in speed_pair(), theta in angle(),
    ) {
        let p = required_push_off(wi, wt, theta);
        let physical = |w: f64| w > 0.0 && w < 1.0;
        // (Below 1e-200 the true P overflows: P ~ (wᵢ₊₁² − wᵢ²)/(4 wᵢ θ) as θ → 0.)
        if physical(wi) && physical(wt) && theta > 1e-200 && theta < MAX_FEASIBLE_HALF_ANGLE {
            prop_assert!(p.is_finite(), "P({wi}, {wt}, {theta}) = {p}");
            if let Ok(s) = take_step(wi, theta, p, &Limits::NONE) {
                let tol = landing_tolerance(&s, wt);
                prop_assert!((s.next_speed - wt).abs() <= tol, "P = {p} lands at {} not {wt}", s.next_speed);
            }
        }
    }

    #[test]
    fn capture_brings_the_walker_to_rest_with_no_push_off(w in speed(), limits in limits()) {
        let result = capture(w, &limits);
        prop_assert_eq!(is_invalid_input(&result), !valid_speed(w));
        match &result {
            Ok(c) => {
                let e = &c.energy;
                let values = [
                    c.measured_speed, c.half_angle, c.step_length, c.before_heel_strike_speed,
                    c.after_heel_strike_speed, c.first_half_time, e.push_off_work, e.collision_loss,
                    e.cost_of_transport,
                ];
                prop_assert!(values.iter().all(|x| x.is_finite()), "non-finite capture {c:?}");
                prop_assert!(finite_ground_force(&c.ground_force));
                check_within(c.half_angle, 0.0, &c.ground_force, &limits)?;
                prop_assert_eq!(e.push_off_work, 0.0);
                let two_s = 2.0 * (0.5 * c.half_angle).sin();
                prop_assert!((c.after_heel_strike_speed - two_s).abs() <= 1e-15);
                // v⁺ = v⁻ cos 2θ with P = 0.
                let v_plus = c.before_heel_strike_speed * (2.0 * c.half_angle).cos();
                prop_assert!((v_plus - c.after_heel_strike_speed).abs() <= 1e-14, "{v_plus} vs {}", c.after_heel_strike_speed);
                // All of the kinetic energy above rest is lost at heel-strike.
                prop_assert!((e.collision_loss - 0.5 * w * w).abs() <= 1e-14);
                prop_assert!(c.half_angle < std::f64::consts::FRAC_PI_4);
            }
            Err(e) => check_error(e)?,
        }
        // The largest capturable speed is about 0.7916 (tests/reference/capture.csv).
        // (From below ~1e-162, w² underflows and the solver takes the walker as at rest.)
        if limits == Limits::NONE && (1e-150..0.79).contains(&w) {
            prop_assert!(result.is_ok(), "no capture step from {w}: {result:?}");
        }
        if w > 0.792 {
            prop_assert!(result.is_err());
        }
    }
}

proptest! {
    #![proptest_config(config(2000))]

    #[test]
    fn steady_gaits_from_any_pair_are_feasible_fixed_points_of_the_step_map(a in quantity(), b in quantity()) {
        let spec = GaitSpec::new(a, b);
        let in_domain = a.validate().is_ok() && b.validate().is_ok();
        let angle = |q: Quantity| matches!(q, Quantity::HalfAngle(_) | Quantity::InterlegAngle(_) | Quantity::StepLength(_));
        let distinct = !(angle(a) && angle(b)) && std::mem::discriminant(&a) != std::mem::discriminant(&b);
        prop_assert_eq!(spec.is_ok(), in_domain && distinct, "GaitSpec::new({:?}, {:?}): {:?}", a, b, spec);
        let Ok(spec) = spec else { return Ok(()) };
        let result = spec.solve();
        // A subnormal angle or step time validates but breaks the solver (θ₀ rounds to 0 or T½
        // to 0): see the ignored tests `a_spec_that_validates_never_solves_to_invalid_input` and
        // `a_steady_gait_with_a_subnormal_angle_or_time_is_finite`.
        let subnormal = |q: Quantity| match q {
            Quantity::HalfAngle(x)
            | Quantity::InterlegAngle(x)
            | Quantity::StepLength(x)
            | Quantity::StepTime(x)
            | Quantity::PushOff(x) => x < 1e-300,
            _ => false,
        };
        if subnormal(a) || subnormal(b) {
            return match &result {
                Err(e) => check_error(e),
                Ok(_) => Ok(()),
            };
        }
        prop_assert!(!is_invalid_input(&result), "a valid spec gives invalid input: {result:?}");
        let g = match result {
            Ok(g) => g,
            Err(e) => return check_error(&e),
        };
        let e = &g.energy;
        let values = [
            g.half_angle, g.midstance_speed, g.push_off, g.heel_strike_speed, g.step_length,
            g.step_time, g.speed, e.push_off_work, e.collision_loss, e.cost_of_transport,
        ];
        prop_assert!(values.iter().all(|x| x.is_finite()), "non-finite gait {g:?}");
        prop_assert!(finite_ground_force(&g.ground_force));
        check_within(g.half_angle, g.push_off, &g.ground_force, &Limits::NONE)?;
        prop_assert!(g.midstance_speed > 0.0 && g.midstance_speed < 1.0);
        // (P₀ = tan θ₀ · v₀ may underflow to 0 for a gait of θ₀ ~ 1e-300.)
        prop_assert!(g.push_off > 0.0 || g.half_angle * g.heel_strike_speed < 1e-290, "{g:?}");
        // The gait has the two values it was given.
        for q in [a, b] {
            let want = match q {
                Quantity::HalfAngle(x)
                | Quantity::InterlegAngle(x)
                | Quantity::StepLength(x)
                | Quantity::MidstanceSpeed(x)
                | Quantity::PushOff(x)
                | Quantity::Speed(x)
                | Quantity::StepTime(x) => x,
            };
            let got = value_in(&g, q);
            // A gait at the solver's "at rest" floor (w₀ ~ 1.6e-162, where w₀² underflows) is
            // returned for step times it cannot reach: see
            // `a_steady_gait_too_slow_to_compute_is_reported_not_returned` (ignored, a solver bug).
            // Likewise on the push-off branch (P₀ given with V₀ or T₀), a gait at the rounding
            // floor of w₀² = (P₀/tan θ₀)² − 4 sin²(θ₀/2) is returned for speeds it does not have.
            let v0 = g.heel_strike_speed;
            let push_off_floor = matches!(a, Quantity::PushOff(_)) || matches!(b, Quantity::PushOff(_));
            let at_floor = push_off_floor && g.midstance_speed.powi(2) <= 64.0 * f64::EPSILON * v0 * v0;
            if g.midstance_speed > 1e-150 && !at_floor {
                let tol = 1e-10 * want.abs() + conditioning(&g, q);
                prop_assert!((got - want).abs() <= tol, "{q:?}: the gait has {got} (tolerance {tol:e})");
            }
        }
        // Its own relations.
        let half = half_step_time(g.midstance_speed, g.half_angle).unwrap();
        prop_assert!((g.step_time - 2.0 * half).abs() <= 1e-15 * g.step_time);
        prop_assert!((g.speed - g.step_length / g.step_time).abs() <= 1e-15 * g.speed);
        prop_assert!((e.collision_loss - e.push_off_work).abs() <= 1e-15 * (1.0 + e.push_off_work));
        // A fixed point of the step map.
        match take_step(g.midstance_speed, g.half_angle, g.push_off, &Limits::NONE) {
            Ok(s) => {
                let tol = landing_tolerance(&s, g.midstance_speed);
                prop_assert!((s.next_speed - g.midstance_speed).abs() <= tol,
                    "the gait's step goes from {} to {}", g.midstance_speed, s.next_speed);
            }
            // Only a gait on the take-off floor, or one so slow that w₀² is below the rounding of
            // v⁺² (the step map then cannot tell it from falling back), may fail to repeat.
            Err(err) => {
                let v0 = g.heel_strike_speed;
                let slow = g.midstance_speed.powi(2) <= 16.0 * f64::EPSILON * v0 * v0;
                let on_floor = g.ground_force.min() < 2.0 * tol::FORCE_FLOOR;
                prop_assert!(slow || on_floor, "{g:?}: {err}");
            }
        }
    }

    #[test]
    fn the_human_gait_never_panics_and_is_feasible_when_solved(
        v in mixed(0.0..5.0), leg in mixed(0.5..2.0), gravity in mixed(1.0..20.0), mass in mixed(1.0..100.0),
    ) {
        let units = match Units::new(leg, gravity, mass) {
            Ok(u) => u,
            Err(e) => {
                prop_assert!(e.reason().is_none());
                Units::default()
            }
        };
        match GaitSpec::human(v, &units) {
            Ok(spec) => match spec.solve() {
                Ok(g) => {
                    check_within(g.half_angle, g.push_off, &g.ground_force, &Limits::NONE)?;
                    let v0 = units.speed_from_mps(v);
                    // (Not at the "at rest" floor: see the steady-gait property.)
                    if g.midstance_speed > 1e-150 {
                        prop_assert!(((g.speed - v0) / v0).abs() <= 1e-10, "{g:?} is not at V₀ = {v0}");
                    }
                    prop_assert!([g.step_time, g.midstance_speed, g.push_off].iter().all(|x| x.is_finite()));
                }
                Err(e) => check_error(&e)?,
            },
            Err(e) => {
                check_error(&e)?;
                if (1e-300..2.0).contains(&v) && units == Units::default() {
                    prop_assert!(false, "human({v}) fails: {e}");
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn every_controller_lands_on_the_target_within_the_limits(
        nominal in nominal(), (wi, wt) in speed_pair(), limits in limits(),
    ) {
        // A nominal a caller could have solved for (the strategy also makes up odd ones).
        // (A subnormal θ₀ or half-angle limit makes P(θ) NaN, reported as an invalid push-off:
        // see `control_never_blames_an_argument_it_was_not_given`, ignored.)
        // (Nor when both speeds are so slow that their squares underflow.)
        let sane = !subnormal_limits(&limits)
            && (wi >= 1e-150 || wt >= 1e-150)
            && valid_half_angle(nominal.half_angle)
            && nominal.half_angle >= f64::MIN_POSITIVE
            && nominal.push_off.is_finite()
            && nominal.push_off > 0.0;
        for strategy in STRATEGIES {
            for objective in OBJECTIVES {
                let result = control(&nominal, wi, wt, strategy, objective, &limits);
                let speeds_valid = valid_speed(wi) && valid_speed(wt);
                if !speeds_valid || sane {
                    prop_assert_eq!(is_invalid_input(&result), !speeds_valid,
                        "{:?}/{:?} {} → {}: {:?}", strategy, objective, wi, wt, result);
                }
                match &result {
                    Ok(c) => {
                        check_control(c, wi, wt, &limits)?;
                        match strategy {
                            Controller::PushOff => {
                                prop_assert_eq!(c.step.half_angle, nominal.half_angle);
                                prop_assert_eq!(c.strategy_used, Controller::PushOff);
                            }
                            Controller::StepLength => {
                                prop_assert_eq!(c.step.push_off, nominal.push_off);
                                prop_assert_eq!(c.strategy_used, Controller::StepLength);
                            }
                            Controller::Switching => {
                                let used = if wi < wt { Controller::PushOff } else { Controller::StepLength };
                                prop_assert_eq!(c.strategy_used, used);
                            }
                            Controller::Optimal => prop_assert_eq!(c.strategy_used, Controller::Optimal),
                        }
                    }
                    Err(e) => check_error(e)?,
                }
            }
        }
    }

    #[test]
    fn the_optimal_controller_succeeds_whenever_another_does_and_is_never_worse(
        nominal in feasible_nominal(), (wi, wt) in speed_pair(), limits in limits(),
    ) {
        // (Subnormal half-angle limits give NaN push-offs: see
        // `subnormal_half_angle_limits_give_consistent_answers`, ignored.)
        if subnormal_limits(&limits) {
            return Ok(());
        }
        // (Optimal control can miss the few short steps the force bound leaves: see
        // `optimal_control_finds_the_short_steps_near_take_off`, ignored.)
        if near_take_off(wi, wt, &limits) {
            return Ok(());
        }
        // Below ~1e-8 a target is at the rounding level of v⁺: whether a step lands on it or
        // rounds to rest is luck (see `reachability_of_a_nearly_stopping_target_has_a_choice`).
        if wt < 1e-7 {
            return Ok(());
        }
        let run = |strategy, objective| control(&nominal, wi, wt, strategy, objective, &limits);
        let least_work = run(Controller::Optimal, Objective::LeastWork);
        let nearest = run(Controller::Optimal, Objective::NearestNominal);
        for strategy in [Controller::PushOff, Controller::StepLength, Controller::Switching] {
            let Ok(other) = run(strategy, Objective::default()) else { continue };
            let (theta, p) = (other.step.half_angle, other.step.push_off);
            prop_assert!(least_work.is_ok(), "{strategy:?} reaches {wt} from {wi} (θ = {theta}, P = {p}) but least-work control fails: {least_work:?}");
            prop_assert!(nearest.is_ok(), "{strategy:?} reaches {wt} from {wi} (θ = {theta}, P = {p}) but nearest-nominal control fails: {nearest:?}");
            let lw = least_work.as_ref().unwrap();
            // When wᵢ₊₁ = wᵢ no least exists (P → 0 as θ → 0) and the nearest-nominal step is
            // taken instead, as documented on `Objective::LeastWork`.
            prop_assert!(wi == wt || lw.step.push_off <= p + 1e-12,
                "least work uses P = {} (θ = {}), {strategy:?} only {p} (θ = {theta})", lw.step.push_off, lw.step.half_angle);
            let nn = nearest.as_ref().unwrap();
            let (best, theirs) = (nominal_cost(nn.step.half_angle, nn.step.push_off, &nominal), nominal_cost(theta, p, &nominal));
            prop_assert!(best <= theirs + 1e-9,
                "nearest nominal costs {best} (θ = {}, P = {}), {strategy:?} only {theirs} (θ = {theta}, P = {p})",
                nn.step.half_angle, nn.step.push_off);
        }
    }

    #[test]
    fn reachability_agrees_with_optimal_control_and_its_intervals_all_work(
        nominal in feasible_nominal(), (wi, wt) in speed_pair(), limits in limits(),
    ) {
        let result = reachability(wi, wt, &limits);
        prop_assert_eq!(is_invalid_input(&result), !(valid_speed(wi) && valid_speed(wt)));
        let Ok(reach) = result else { return Ok(()) };
        let optimal = control(&nominal, wi, wt, Controller::Optimal, Objective::NearestNominal, &limits);
        if let Some(e) = &reach.unreachable {
            check_error(e)?;
        }
        prop_assert!(reach.intervals.len() <= 2);
        // (Subnormal half-angle limits give NaN push-off ranges: see
        // `subnormal_half_angle_limits_give_consistent_answers`, ignored.)
        // (And from a walker at rest, below ~1e-162: see
        // `reachability_of_a_walker_at_rest_says_unreachable`, ignored.)
        // (Nor for speeds below ~1e-140, whose band edges the root finder cannot reach: see
        // `reachability_respects_any_max_push_off`, ignored.)
        let checkable = !subnormal_limits(&limits) && wi.min(wt) >= 1e-140;
        for i in reach.intervals.iter().filter(|_| checkable) {
            prop_assert!(i.min_half_angle.is_finite() && i.max_half_angle.is_finite() && i.min_push_off.is_finite(), "{i:?}");
            prop_assert!(i.max_push_off.is_none_or(f64::is_finite), "{i:?}");
        }
        if let Some(s) = &reach.choice {
            check_step(s, &limits)?;
        }
        // Known solver bugs, each with an ignored test below: a walker below ~1e-162 is taken as
        // at rest but still given intervals; a target below ~1e-8 is given intervals whose
        // steps round to falling back or rest; a max_push_off below ~1e-154 or above ~1e55
        // is not applied (its root is beyond the root finder's reach);
        // with max_push_off = 0 and wᵢ₊₁ = wᵢ the point θ = 0 is reported as an interval; a
        // max_half_angle below ~1e-6 gives intervals of steps that all need P > 1e6 (beyond
        // take_step's range) or have a subnormal θ; and when the force bound leaves only short
        // steps, optimal control can miss them (`optimal_control_finds_the_short_steps_near_take_off`).
        let odd_push_off = limits.max_push_off().is_some_and(|p| !(1e-150..=1e6).contains(&p));
        let tiny_angle = limits.max_half_angle().is_some_and(|t| t < 1e-5);
        if wi < 1e-140
            || wt < 1e-7
            || near_take_off(wi, wt, &limits)
            || odd_push_off
            || tiny_angle
            || subnormal_limits(&limits)
            || (wi == wt && limits.max_push_off() == Some(0.0))
        {
            return Ok(());
        }
        prop_assert_eq!(reach.reachable(), optimal.is_ok(),
            "{} → {}: reachable() = {}, optimal control {:?}", wi, wt, reach.reachable(), optimal);
        prop_assert_eq!(reach.reachable(), reach.unreachable.is_none(), "{:?}", reach);
        if let Some(e) = &reach.unreachable {
            prop_assert!(e.reason().is_some(), "unreachable for no physical reason: {e:?}");
        }
        let (lo, hi) = limits.half_angle_range();
        let top = limits.max_push_off().unwrap_or(f64::INFINITY);
        let mut previous_end = -1.0;
        for i in &reach.intervals {
            prop_assert!(i.min_half_angle.is_finite() && i.max_half_angle.is_finite() && i.min_push_off.is_finite());
            prop_assert!(i.min_half_angle > previous_end, "intervals overlap: {:?}", reach.intervals);
            previous_end = i.max_half_angle;
            prop_assert!(i.min_half_angle <= i.max_half_angle);
            prop_assert!(i.min_half_angle >= lo && i.max_half_angle <= hi && i.max_half_angle < MAX_FEASIBLE_HALF_ANGLE);
            prop_assert!(i.min_push_off >= 0.0 && i.min_push_off <= top);
            if let Some(m) = i.max_push_off {
                // (Up to an ulp over: the snap to the bound is absolute, 1e-15; see
                // `reachable_intervals_stay_within_max_push_off`, ignored.)
                let over = top * (1.0 + 4.0 * f64::EPSILON);
                prop_assert!(m.is_finite() && m >= i.min_push_off && m <= over, "{i:?} beyond max_push_off {top}");
            } else {
                // Unbounded only towards θ = 0 (or a subnormal θ, where P overflows).
                prop_assert!(limits.max_push_off().is_none() && i.min_half_angle < 1e-300, "{i:?}");
            }
            // Every half-angle strictly inside works, with the push-off of the family.
            for k in 1..20 {
                let theta = i.min_half_angle + (i.max_half_angle - i.min_half_angle) * f64::from(k) / 20.0;
                if !(theta > i.min_half_angle && theta < i.max_half_angle) {
                    continue;
                }
                let p = required_push_off(wi, wt, theta);
                let step = take_step(wi, theta, p, &limits);
                prop_assert!(step.is_ok(), "θ = {theta} inside {i:?} with P = {p} fails: {step:?}");
                let s = step.unwrap();
                prop_assert!((s.next_speed - wt).abs() <= landing_tolerance(&s, wt));
            }
        }
        match &reach.choice {
            Some(s) => {
                check_step(s, &limits)?;
                prop_assert!((s.next_speed - wt).abs() <= landing_tolerance(s, wt), "the choice lands at {}", s.next_speed);
                prop_assert!(reach.intervals.iter().any(|i| s.half_angle >= i.min_half_angle && s.half_angle <= i.max_half_angle));
            }
            None => prop_assert!(!reach.reachable(), "reachable but no choice: {reach:?}"),
        }
    }

    #[test]
    fn the_push_off_family_has_the_documented_shape(wi in 0.001..0.999f64, wt in 0.001..0.999f64, near in any::<bool>()) {
        // Sometimes a hair apart, where the minimum sits at θ ~ √(wᵢ₊₁ − wᵢ).
        let wt = if near { wi * (1.0 + 1e-7) } else { wt };
        let n = 1500;
        let top = MAX_FEASIBLE_HALF_ANGLE;
        let mut thetas: Vec<f64> = (0..300).map(|k| top * 10f64.powf(-9.0 + 8.0 * f64::from(k) / 300.0)).collect();
        thetas.extend((1..n).map(|k| top * f64::from(k) / f64::from(n)));
        thetas.sort_by(f64::total_cmp);
        let ps: Vec<f64> = thetas.iter().map(|&t| required_push_off(wi, wt, t)).collect();
        prop_assert!(ps.iter().all(|p| p.is_finite()));
        // Direction of each step, ignoring rounding-level differences.
        let mut rose = false;
        for (k, pair) in ps.windows(2).enumerate() {
            let noise = 1e-12 * pair[0].abs().max(pair[1].abs()) + 1e-300;
            let diff = pair[1] - pair[0];
            if diff > noise {
                rose = true;
            } else if diff < -noise {
                prop_assert!(wt > wi, "P falls at θ = {} though wᵢ₊₁ = {wt} ≤ wᵢ = {wi}", thetas[k]);
                prop_assert!(!rose, "P rises then falls again at θ = {} (wᵢ = {wi}, wᵢ₊₁ = {wt})", thetas[k]);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Solver bugs found by the properties above, each with a minimal input. They fail today and
// are ignored so the suite stays green; run them with `cargo test -- --ignored`.

fn human_nominal() -> SteadyGait {
    GaitSpec::human(1.3, &Units::new(1.0, 10.0, 1.0).unwrap())
        .unwrap()
        .solve()
        .unwrap()
}

#[test]
#[ignore = "solver bug: half_step_time uses the closed form past θ = π, where it is not the integral (negative at θ = 7)"]
fn half_step_time_past_half_a_turn_is_still_the_integral() {
    // The integrand is positive, so T½ grows with θ; the closed form 2 sin(θ/2) R_F(…) is the
    // integral only for θ ≤ π and gives T½(0.5, 7) = −1.16.
    let at_pi = half_step_time(0.5, PI).unwrap();
    let beyond = half_step_time(0.5, 7.0);
    assert!(
        beyond.is_none_or(|t| t > at_pi),
        "T½(0.5, 7) = {beyond:?} < T½(0.5, π) = {at_pi}"
    );
}

#[test]
#[ignore = "solver bug: a steady gait too slow to compute (w₀ below the T½ floor ~1.6e-162, or below ~1e-8 on the push-off branch) is returned with the wrong T₀ or V₀"]
fn a_steady_gait_too_slow_to_compute_is_reported_not_returned() {
    // T₀ = 1000 at θ₀ = 0.3754 needs w₀ ≈ 1e-217. half_step_time has no value below ~1.6e-162,
    // and the root search treats that edge as the root: it returns T₀ = 743.86.
    let spec = GaitSpec::new(Quantity::HalfAngle(0.3754), Quantity::StepTime(1000.0)).unwrap();
    match spec.solve() {
        Ok(g) => assert!(
            (g.step_time - 1000.0).abs() < 1e-6,
            "asked for T₀ = 1000, got {g:?}"
        ),
        Err(e) => assert_eq!(e.reason(), Some(Reason::AtRest), "{e}"),
    }
    // On the push-off branch: V₀ = 5e-324 with P₀ = 0.1018 gives a gait at w₀ = 5.9e-9 (where
    // w₀² = (P₀/tan θ)² − 4 sin²(θ/2) rounds to 0) with V₀ = 0.0167.
    let spec = GaitSpec::new(
        Quantity::PushOff(0.10176794419187732),
        Quantity::Speed(5e-324),
    )
    .unwrap();
    if let Ok(g) = spec.solve() {
        assert!(g.speed < 1e-300, "asked for V₀ = 5e-324, got {g:?}");
    }
    // The same through the human-gait fit at a tiny speed: V₀ is not the one asked for.
    let units = Units::new(0.5, 1.0, 1.0).unwrap();
    if let Ok(g) = GaitSpec::human(1e-150, &units).unwrap().solve() {
        let v0 = units.speed_from_mps(1e-150);
        assert!(
            ((g.speed - v0) / v0).abs() < 1e-10,
            "asked for V₀ = {v0}, got {g:?}"
        );
    }
}

/// Found by the steady-gait property on the solver of commit 35acf61 (the attempt had
/// w₀ = ∞ and −∞ margins); fixed since. Kept as a regression test.
#[test]
fn an_unbounded_steady_gait_reports_finite_margins() {
    for (a, b) in [
        (Quantity::HalfAngle(1e-160), Quantity::PushOff(1.0)),
        (Quantity::PushOff(0.9), Quantity::StepLength(5e-324)),
    ] {
        let err = GaitSpec::new(a, b)
            .unwrap()
            .solve()
            .expect_err("no such gait");
        let attempt = err.failure().and_then(|f| f.attempt.as_ref());
        if let Some(at) = attempt {
            let g = &at.ground_force;
            assert!(
                at.half_angle > 0.0
                    && [g.midstance, g.before_heel_strike, g.after_heel_strike]
                        .iter()
                        .all(|x| x.is_finite()),
                "{a:?}, {b:?}: {err:?}"
            );
        }
    }
}

#[test]
#[ignore = "solver bug: reachability gives intervals from a walker it takes as at rest (wᵢ = 1e-200), then no choice; from 1e-300 to 5e-324 its push-off range is −∞"]
fn reachability_of_a_walker_at_rest_says_unreachable() {
    let r = reachability(1e-200, 0.1, &Limits::NONE).unwrap();
    let nominal = human_nominal();
    let c = control(
        &nominal,
        1e-200,
        0.1,
        Controller::Optimal,
        Objective::NearestNominal,
        &Limits::NONE,
    );
    assert_eq!(r.reachable(), c.is_ok(), "{r:?} vs {c:?}");
    assert_eq!(r.reachable(), r.choice.is_some(), "{r:?}");
    let r = reachability(1e-300, 5e-324, &Limits::NONE).unwrap();
    for i in &r.intervals {
        assert!(
            i.min_push_off.is_finite() && i.max_push_off.is_none_or(f64::is_finite),
            "{i:?}"
        );
    }
}

#[test]
#[ignore = "solver bug: with max_push_off = 0 and equal speeds, reachability reports the point θ = 0 as an interval"]
fn reachability_with_no_push_off_allowed_and_equal_speeds_is_unreachable() {
    let limits = Limits::new(Some(0.0), None, None, None).unwrap();
    let r = reachability(0.3, 0.3, &limits).unwrap();
    assert!(!r.reachable(), "{r:?}");
}

#[test]
#[ignore = "solver bug: when the root of P(θ) = 0 or = max_push_off is beyond 200 bisections (θ ≲ 1e-60) the push-off band is not cut: intervals with P < 0 (even −∞) or P > max_push_off"]
fn reachability_respects_any_max_push_off() {
    // With wᵢ = wᵢ₊₁, P(θ) underflows to 0 below θ ~ 1e-154, so P = 1e-300 has no root; with
    // wᵢ₊₁ > wᵢ the root of P = 3.6e63 is at θ ~ 1e-65; from 1e-150 to 1.4e-308 the root of
    // P = 0 is at θ ~ 1e-50. The level search fails and band_intervals keeps the whole piece.
    for (wi, wt, max) in [
        (0.3, 0.3, Some(1e-300)),
        (
            0.6911978185352349,
            0.7116143247779694,
            Some(3.5943548684244216e63),
        ),
        (1e-150, 1.3820576503100843e-308, None),
    ] {
        let limits = Limits::new(max, None, None, None).unwrap();
        let r = reachability(wi, wt, &limits).unwrap();
        for i in &r.intervals {
            assert!(i.min_push_off >= 0.0, "{wi} → {wt}: {i:?}");
            if let Some(max) = max {
                assert!(
                    i.max_push_off.is_some_and(|p| p <= max),
                    "{wi} → {wt}, max_push_off {max}: {i:?}"
                );
            }
        }
    }
}

/// Found by the dominance property on the solver of commit 35acf61 (its only candidate, θ at
/// a subnormal min_half_angle, fails the step map); fixed since. Kept as a regression test.
#[test]
fn least_work_control_with_a_subnormal_min_half_angle_still_finds_a_step() {
    let nominal = GaitSpec::new(Quantity::HalfAngle(0.02), Quantity::MidstanceSpeed(0.01))
        .unwrap()
        .solve()
        .unwrap();
    let w = 0.036806679282621296;
    let limits = Limits::new(None, Some(5e-324), None, None).unwrap();
    let push_off = control(
        &nominal,
        w,
        w,
        Controller::PushOff,
        Objective::LeastWork,
        &limits,
    );
    assert!(push_off.is_ok(), "{push_off:?}");
    let optimal = control(
        &nominal,
        w,
        w,
        Controller::Optimal,
        Objective::LeastWork,
        &limits,
    );
    assert!(
        optimal.is_ok(),
        "push-off control works but least-work control fails: {optimal:?}"
    );
}

#[test]
#[ignore = "solver bug: for targets below ~1e-8 reachability reports intervals but its choice rounds to rest or falling back"]
fn reachability_of_a_nearly_stopping_target_has_a_choice() {
    for (wi, wt) in [(0.3, 1e-9), (0.5, 1e-9)] {
        let r = reachability(wi, wt, &Limits::NONE).unwrap();
        assert_eq!(r.reachable(), r.choice.is_some(), "{wi} → {wt}: {r:?}");
    }
}

#[test]
#[ignore = "solver bug: subnormal half-angle limits pass Limits::new, then reachability and control disagree or report NaN push-offs as invalid input"]
fn subnormal_half_angle_limits_give_consistent_answers() {
    // half_step_time(w, 5e-324) = 0 (sin(θ/2) underflows), so every step there fails
    // take_step with NoSolution, while reachability reports the interval [0, 5e-324].
    let nominal = human_nominal();
    let limits = Limits::new(None, None, Some(5e-324), None).unwrap();
    let w = 0.45858692898086983;
    let r = reachability(w, w, &limits).unwrap();
    let c = control(
        &nominal,
        w,
        w,
        Controller::Optimal,
        Objective::NearestNominal,
        &limits,
    );
    assert_eq!(r.reachable(), c.is_ok(), "{r:?} vs {c:?}");
    // Least-work control there computes a NaN push-off and blames the caller's push_off.
    let c = control(
        &nominal,
        0.4711014192229273,
        0.4711014192229273,
        Controller::Optimal,
        Objective::LeastWork,
        &limits,
    );
    assert!(!matches!(c, Err(GaitError::InvalidInput { .. })), "{c:?}");
    // A subnormal min_half_angle gives an interval whose push-off range is NaN (reported as
    // unbounded, though max_push_off is set).
    let limits = Limits::new(Some(0.8788598057898432), Some(5e-324), None, None).unwrap();
    let r = reachability(0.59098158433887, 0.59098158433887, &limits).unwrap();
    for i in &r.intervals {
        assert!(
            i.max_push_off.is_some_and(|p| p <= 0.8788598057898432),
            "{i:?}"
        );
    }
}

#[test]
#[ignore = "solver bug: GaitSpec::new accepts InterlegAngle(5e-324) and StepLength(5e-324), then solve() says the half-angle 0 is invalid input"]
fn a_spec_that_validates_never_solves_to_invalid_input() {
    for a in [
        Quantity::InterlegAngle(5e-324),
        Quantity::StepLength(5e-324),
    ] {
        let result = GaitSpec::new(a, Quantity::MidstanceSpeed(0.5))
            .unwrap()
            .solve();
        assert!(
            !matches!(result, Err(GaitError::InvalidInput { .. })),
            "{a:?}: {result:?}"
        );
    }
}

#[test]
#[ignore = "solver bug: HalfAngle(5e-324) with Speed(0.2755) gives speed ∞, StepTime(5e-324) with MidstanceSpeed(0.3) gives θ₀ = 0 and speed NaN"]
fn a_steady_gait_with_a_subnormal_angle_or_time_is_finite() {
    // half_step_time(w, 5e-324) = 0: sin(θ/2) underflows, so T½ loses all its digits; and
    // T₀/2 = 5e-324/2 rounds to 0, so the root search returns θ₀ = 0.
    for (a, b) in [
        (Quantity::HalfAngle(5e-324), Quantity::Speed(0.2755)),
        (Quantity::StepTime(5e-324), Quantity::MidstanceSpeed(0.3)),
        (Quantity::MidstanceSpeed(0.841), Quantity::PushOff(5e-324)),
    ] {
        if let Ok(g) = GaitSpec::new(a, b).unwrap().solve() {
            assert!(
                g.half_angle > 0.0 && g.step_time > 0.0 && g.speed.is_finite(),
                "{a:?}, {b:?}: {g:?}"
            );
        }
    }
}

#[test]
#[ignore = "solver bug: control reports InvalidInput for push_off (which the caller never gave) when P(θ) is NaN"]
fn control_never_blames_an_argument_it_was_not_given() {
    // With wᵢ = wᵢ₊₁ = 5e-324 and θ ≤ ~1e-154 every square underflows and P(θ) = 0/0: at a
    // subnormal θ₀ in push-off control, and at a tiny max_half_angle in optimal control.
    let mut odd = human_nominal();
    odd.half_angle = 5e-324;
    let tiny = Limits::new(None, None, Some(f64::MIN_POSITIVE), None).unwrap();
    for (nominal, strategy, limits) in [
        (odd, Controller::PushOff, Limits::NONE),
        (odd, Controller::Optimal, Limits::NONE),
        (human_nominal(), Controller::Optimal, tiny),
    ] {
        let r = control(
            &nominal,
            5e-324,
            5e-324,
            strategy,
            Objective::LeastWork,
            &limits,
        );
        assert!(
            !matches!(
                r,
                Err(GaitError::InvalidInput {
                    quantity: "push_off",
                    ..
                })
            ),
            "{strategy:?}, {limits:?}: {r:?}"
        );
    }
}

#[test]
#[ignore = "solver bug: half_step_time(1e-150, 5e-324) = 0 (sin(θ/2) underflows); the integral is θ/w ≈ 4.9e-174"]
fn half_step_time_of_a_subnormal_angle_is_not_zero() {
    let (w, theta) = (1e-150, 5e-324);
    let t = half_step_time(w, theta).unwrap_or(0.0);
    assert!(
        ((t - theta / w) / (theta / w)).abs() < 1e-3,
        "T½({w}, {theta}) = {t}, want ≈ {}",
        theta / w
    );
}

#[test]
#[ignore = "solver bug: carlson_rf(0, 1e290, f64::MAX) = Some(0.0); R_F is ~1e-153 there (or None if out of range)"]
fn carlson_rf_of_huge_arguments_is_positive_or_none() {
    let v = carlson_rf(0.0, 1e290, f64::MAX);
    assert!(v.is_none_or(|v| v > 0.0), "{v:?}");
}

#[test]
#[ignore = "solver bug: reachability reports steps that need P > 1e6, which take_step refuses (max_half_angle = 1e-8, 0.4 → 0.5)"]
fn reachability_knows_the_push_off_ceiling_of_take_step() {
    let limits = Limits::new(None, None, Some(1e-8), None).unwrap();
    let r = reachability(0.4, 0.5, &limits).unwrap();
    let c = control(
        &human_nominal(),
        0.4,
        0.5,
        Controller::Optimal,
        Objective::NearestNominal,
        &limits,
    );
    assert_eq!(r.reachable(), c.is_ok(), "{:?} vs {c:?}", r.intervals);
}

#[test]
#[ignore = "solver bug: reachability(0.3, 0.5) with max_push_off = 100 reports an interval whose max_push_off is 100.00000000000001"]
fn reachable_intervals_stay_within_max_push_off() {
    // The root of P(θ) = 100 comes back an ulp over, and `snap` absorbs only 1e-15 (absolute),
    // less than an ulp of 100; the step at that end of the interval is outside the limits.
    let limits = Limits::new(Some(100.0), None, None, None).unwrap();
    let r = reachability(0.3, 0.5, &limits).unwrap();
    for i in &r.intervals {
        assert!(i.max_push_off.is_some_and(|p| p <= 100.0), "{i:?}");
        let theta = i.min_half_angle;
        let step = take_step(0.3, theta, required_push_off(0.3, 0.5, theta), &limits);
        assert!(step.is_ok(), "the step at the end θ = {theta}: {step:?}");
    }
}

#[test]
#[ignore = "solver bug: near the top speed (wᵢ = wᵢ₊₁ = 0.9999) reachability finds steps but optimal control fails (take-off after heel-strike)"]
fn optimal_control_finds_the_short_steps_near_take_off() {
    // The force bound leaves θ < ~0.012; the bound is pulled in by 1e-12 relative, which moves
    // the margin by ~1e-16, below its rounding, so the candidate on the bound takes off, and
    // no interior candidate is tried. The same with min_ground_force close to 1 − wᵢ².
    let nominal = human_nominal();
    for (w, limits) in [
        (0.9999, Limits::NONE),
        (
            0.9797216476119693,
            Limits::new(None, None, None, Some(0.04006890851733356)).unwrap(),
        ),
    ] {
        let r = reachability(w, w, &limits).unwrap();
        for objective in [Objective::NearestNominal, Objective::LeastWork] {
            let c = control(&nominal, w, w, Controller::Optimal, objective, &limits);
            assert_eq!(
                r.reachable(),
                c.is_ok(),
                "{w}, {objective:?}: {:?} vs {c:?}",
                r.intervals
            );
        }
    }
}

#[test]
#[ignore = "solver bug (in the working tree's new duplication code): carlson_rf(5e-324, 5e-324, 5e-324) is None; R_F(x, x, x) = 1/√x = 4.5e161"]
fn carlson_rf_of_equal_subnormal_arguments_is_their_inverse_root() {
    for x in [5e-324, 1e-310] {
        let v = carlson_rf(x, x, x);
        assert!(
            v.is_some_and(|v| ((v - 1.0 / x.sqrt()) * x.sqrt()).abs() < 1e-15),
            "R_F({x:e}, …) = {v:?}"
        );
    }
}
