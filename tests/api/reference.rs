//! The solver against reference values computed independently (tests/reference/).
//!
//! The tables are made by `tests/reference/generate.py` with mpmath at 50 digits: the
//! half-step time by quadrature (not Carlson's R_F), every inverse problem by `findroot` on
//! the step map. Each test prints the largest relative error it saw (`--nocapture`).

use std::collections::BTreeMap;

use approx::assert_relative_eq;
use compass_gait::gait::numeric::carlson_rf;
use compass_gait::gait::{
    GaitError, GaitSpec, Ground, Limits, Objective, Quantity, Reason, SteadyGait, Strategy, Units,
    capture, control, half_step_time, required_push_off, take_step, take_step_on,
};

const HALF_STEP_TIME: &str = include_str!("../reference/half_step_time.csv");
const STEP_MAP: &str = include_str!("../reference/step_map.csv");
const STEADY: &str = include_str!("../reference/steady.csv");
const CAPTURE: &str = include_str!("../reference/capture.csv");
const PUSH_OFF_CONTROL: &str = include_str!("../reference/push_off_control.csv");
const STEP_LENGTH_ROOTS: &str = include_str!("../reference/step_length_roots.csv");
const EXTREMES: &str = include_str!("../reference/extremes.csv");
const TERRAIN_STEP_MAP: &str = include_str!("../reference/terrain_step_map.csv");
const SLOPE_STEADY: &str = include_str!("../reference/slope_steady.csv");

/// One CSV row, by column name.
struct Row<'a> {
    fields: BTreeMap<&'a str, &'a str>,
}

impl Row<'_> {
    fn text(&self, column: &str) -> &str {
        self.fields
            .get(column)
            .unwrap_or_else(|| panic!("no column {column}"))
    }

    fn num(&self, column: &str) -> f64 {
        let text = self.text(column);
        text.parse()
            .unwrap_or_else(|_| panic!("column {column}: {text:?} is not a number"))
    }
}

fn rows(csv: &str) -> Vec<Row<'_>> {
    let mut lines = csv.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let out: Vec<Row<'_>> = lines
        .map(|line| {
            let values: Vec<&str> = line.split(',').collect();
            assert_eq!(values.len(), header.len(), "ragged row {line:?}");
            Row {
                fields: header.iter().copied().zip(values).collect(),
            }
        })
        .collect();
    assert!(!out.is_empty(), "an empty table");
    out
}

/// The largest relative error seen per quantity, printed when dropped.
struct Worst {
    table: &'static str,
    max: BTreeMap<&'static str, (f64, String)>,
}

impl Worst {
    fn new(table: &'static str) -> Self {
        Worst {
            table,
            max: BTreeMap::new(),
        }
    }

    /// Asserts `got` matches `want` to `rel` relative (or `abs` absolute, for values near 0)
    /// and records the relative error.
    fn check(&mut self, what: &'static str, got: f64, want: f64, rel: f64, abs: f64, row: &str) {
        assert!(got.is_finite(), "{what} = {got} for {row}");
        let err = if want == 0.0 {
            got.abs()
        } else {
            ((got - want) / want).abs()
        };
        let slot = self.max.entry(what).or_insert((0.0, String::new()));
        if err >= slot.0 {
            *slot = (err, row.to_owned());
        }
        assert!(
            (got - want).abs() <= abs || err <= rel,
            "{what}: got {got:e}, want {want:e} (relative error {err:e} > {rel:e}) for {row}"
        );
    }
}

impl Drop for Worst {
    fn drop(&mut self) {
        if std::thread::panicking() {
            return;
        }
        let mut report = String::new();
        for (what, (err, row)) in &self.max {
            report += &format!(
                "[reference] {:<18} {what:<32} max relative error {err:.3e} at {row}\n",
                self.table
            );
        }
        eprint!("{report}");
    }
}

fn quantity(name: &str, value: f64) -> Quantity {
    match name {
        "half_angle" => Quantity::HalfAngle(value),
        "interleg_angle" => Quantity::InterlegAngle(value),
        "step_length" => Quantity::StepLength(value),
        "midstance_speed" => Quantity::MidstanceSpeed(value),
        "push_off" => Quantity::PushOff(value),
        "speed" => Quantity::Speed(value),
        "step_time" => Quantity::StepTime(value),
        other => panic!("unknown quantity {other}"),
    }
}

fn reason(code: &str) -> Reason {
    *Reason::ALL
        .iter()
        .find(|r| r.code() == code)
        .unwrap_or_else(|| panic!("unknown reason {code}"))
}

#[test]
fn the_reference_tables_have_the_promised_size() {
    assert!(rows(HALF_STEP_TIME).len() >= 400);
    assert!(
        rows(STEP_MAP)
            .iter()
            .filter(|r| r.text("status") == "ok")
            .count()
            >= 30
    );
    assert!(rows(STEADY).len() >= 25);
    assert!(
        rows(CAPTURE)
            .iter()
            .filter(|r| r.text("status") == "ok")
            .count()
            >= 20
    );
    assert!(rows(PUSH_OFF_CONTROL).len() >= 20);
}

#[test]
fn half_step_time_matches_quadrature_to_1e_13_relative() {
    let mut worst = Worst::new("half_step_time");
    for r in rows(HALF_STEP_TIME) {
        let (w, theta) = (r.num("w"), r.num("theta"));
        let want = r.num("half_step_time");
        let got = half_step_time(w, theta).unwrap_or_else(|| panic!("no T½ for w={w}, θ={theta}"));
        worst.check(
            "half_step_time",
            got,
            want,
            1e-13,
            0.0,
            &format!("w={w}, θ={theta}"),
        );
    }
}

/// The ends of the double range (`extremes.csv`, by the same quadrature, split at w, 10w, ...
/// so that it resolves a walker nearly at rest): T½ for w from 1e-20 down to the smallest
/// subnormal, with θ from the shortest step 1e-12, and the first half of a step from there.
#[test]
fn half_step_time_of_a_walker_nearly_at_rest_matches_quadrature_to_1e_13_relative() {
    let mut worst = Worst::new("extremes");
    let table = rows(EXTREMES);
    let cases: Vec<_> = table
        .iter()
        .filter(|r| r.text("kind") == "half_step_time")
        .collect();
    assert_eq!(cases.len(), 15);
    for r in cases {
        let (w, theta, want) = (r.num("a"), r.num("b"), r.num("value"));
        let got = half_step_time(w, theta).unwrap_or_else(|| panic!("no T½ for w={w}, θ={theta}"));
        let at = format!("w={w:e}, θ={theta}");
        worst.check("half_step_time (slow)", got, want, 1e-13, 0.0, &at);
        if w == 5e-324 {
            let s = take_step(w, theta, 0.3, &Limits::NONE).expect("a step from 5e-324");
            worst.check(
                "first_half_time (slow)",
                s.first_half_time,
                want,
                1e-13,
                0.0,
                &at,
            );
        }
    }
}

/// The capture step of a very slow walker (`extremes.csv`: mpmath findroot at 50 digits).
#[test]
fn capture_of_a_very_slow_walker_matches_mpmath_to_1e_12_relative() {
    let mut worst = Worst::new("extremes");
    let table = rows(EXTREMES);
    let cases: Vec<_> = table
        .iter()
        .filter(|r| r.text("kind") == "capture")
        .collect();
    assert_eq!(cases.len(), 4);
    for r in cases {
        let (w, want) = (r.num("a"), r.num("value"));
        let c = capture(w, &Limits::NONE).unwrap_or_else(|e| panic!("capture({w:e}): {e}"));
        worst.check(
            "capture half_angle (slow)",
            c.half_angle,
            want,
            1e-12,
            0.0,
            &format!("w={w:e}"),
        );
    }
}

/// R_F at huge arguments (`extremes.csv`: mpmath's `elliprf`); found on the solver of commit
/// 35acf61, which gave 0 for carlson_rf(0, 1e290, f64::MAX).
#[test]
fn carlson_rf_of_huge_arguments_matches_mpmath() {
    let table = rows(EXTREMES);
    let r = table
        .iter()
        .find(|r| r.text("kind") == "carlson_rf")
        .expect("a carlson_rf row");
    let want = r.num("value");
    let got = carlson_rf(r.num("a"), r.num("b"), r.num("c")).expect("a value");
    assert!(((got - want) / want).abs() < 1e-14, "{got:e} vs {want:e}");
}

#[test]
fn the_step_map_matches_the_high_precision_step_on_every_feasible_row() {
    let mut worst = Worst::new("step_map");
    for r in rows(STEP_MAP).iter().filter(|r| r.text("status") == "ok") {
        let (w, theta, p) = (r.num("w"), r.num("theta"), r.num("push_off"));
        let row = format!("take_step({w:?}, {theta:?}, {p:?})");
        let s = take_step(w, theta, p, &Limits::NONE).unwrap_or_else(|e| panic!("{row}: {e}"));
        assert_eq!((s.measured_speed, s.half_angle, s.push_off), (w, theta, p));
        let speeds = [
            ("before_heel_strike_speed", s.before_heel_strike_speed),
            ("after_heel_strike_speed", s.after_heel_strike_speed),
            ("next_speed", s.next_speed),
            ("first_half_time", s.first_half_time),
            ("second_half_time", s.second_half_time),
            ("step_time", s.step_time),
            ("step_length", s.step_length),
            ("speed", s.speed),
            ("push_off_work", s.energy.push_off_work),
            ("cost_of_transport", s.energy.cost_of_transport),
        ];
        for (what, got) in speeds {
            worst.check(what, got, r.num(what), 1e-12, 0.0, &row);
        }
        // Differences of O(1) terms: accurate to a few ulps of 1, not relative to themselves.
        let differences = [
            ("collision_loss", s.energy.collision_loss),
            ("ground_force_midstance", s.ground_force.midstance),
            (
                "ground_force_before_heel_strike",
                s.ground_force.before_heel_strike,
            ),
            (
                "ground_force_after_heel_strike",
                s.ground_force.after_heel_strike,
            ),
        ];
        for (what, got) in differences {
            worst.check(what, got, r.num(what), 1e-12, 1e-15, &row);
        }
    }
}

#[test]
fn the_step_map_fails_for_the_reason_the_reference_gives() {
    let mut failures = 0;
    for r in rows(STEP_MAP).iter().filter(|r| r.text("status") != "ok") {
        let (w, theta, p) = (r.num("w"), r.num("theta"), r.num("push_off"));
        let err = take_step(w, theta, p, &Limits::NONE).expect_err("an infeasible step");
        assert_eq!(
            err.reason(),
            Some(reason(r.text("status"))),
            "take_step({w:?}, {theta:?}, {p:?}): {err}"
        );
        failures += 1;
    }
    assert!(failures >= 10);
}

#[test]
fn steady_gaits_from_every_pair_of_quantities_match_the_findroot_solution() {
    let mut worst = Worst::new("steady");
    let mut kinds = std::collections::BTreeSet::new();
    for r in rows(STEADY) {
        let (a, b) = (
            quantity(r.text("first"), r.num("first_value")),
            quantity(r.text("second"), r.num("second_value")),
        );
        let row = format!("{a:?}, {b:?}");
        let g = GaitSpec::new(a, b)
            .and_then(|s| s.solve())
            .unwrap_or_else(|e| panic!("{row}: {e}"));
        for (what, got) in [
            ("half_angle", g.half_angle),
            ("midstance_speed", g.midstance_speed),
            ("push_off", g.push_off),
            ("step_length", g.step_length),
            ("step_time", g.step_time),
            ("speed", g.speed),
        ] {
            worst.check(what, got, r.num(what), 1e-10, 0.0, &row);
        }
        let angle = |n: &str| matches!(n, "half_angle" | "interleg_angle" | "step_length");
        let (x, y) = (r.text("first"), r.text("second"));
        let key = |n: &str| {
            if angle(n) {
                "angle".to_owned()
            } else {
                n.to_owned()
            }
        };
        let (mut kx, mut ky) = (key(x), key(y));
        if kx > ky {
            std::mem::swap(&mut kx, &mut ky);
        }
        kinds.insert((kx, ky));
    }
    assert_eq!(kinds.len(), 10, "every pair kind is covered: {kinds:?}");
}

#[test]
fn the_human_gait_at_1_3_mps_is_the_reference_gait_and_gives_the_papers_digits() {
    let units = Units::new(1.0, 10.0, 1.0).unwrap();
    let spec = GaitSpec::human(1.3, &units).unwrap();
    let (Quantity::StepLength(d0), Quantity::Speed(v0)) = spec.quantities() else {
        panic!("the human gait is given by step length and speed: {spec:?}");
    };
    let r = rows(STEADY)
        .into_iter()
        .find(|r| {
            r.text("first") == "step_length"
                && r.num("first_value") == d0
                && r.num("second_value") == v0
        })
        .expect("a reference row for the human gait");
    let g = spec.solve().unwrap();
    let mut worst = Worst::new("steady (human)");
    for (what, got) in [
        ("half_angle", g.half_angle),
        ("midstance_speed", g.midstance_speed),
        ("push_off", g.push_off),
        ("step_time", g.step_time),
    ] {
        worst.check(what, got, r.num(what), 1e-10, 0.0, "human(1.3)");
    }
    assert_eq!(format!("{:.4}", g.interleg_angle()), "0.7508");
    assert_eq!(format!("{:.4}", g.midstance_speed), "0.3702");
    assert_eq!(format!("{:.4}", g.push_off), "0.2072");
    assert_eq!(format!("{:.2}", g.step_time), "1.78");
}

#[test]
fn capture_steps_match_the_reference_below_the_largest_capturable_speed() {
    let mut worst = Worst::new("capture");
    for r in rows(CAPTURE).iter().filter(|r| r.text("status") == "ok") {
        let w = r.num("speed");
        let row = format!("capture({w:?})");
        let c = capture(w, &Limits::NONE).unwrap_or_else(|e| panic!("{row}: {e}"));
        for (what, got, abs) in [
            ("half_angle", c.half_angle, 0.0),
            ("step_length", c.step_length, 0.0),
            ("before_heel_strike_speed", c.before_heel_strike_speed, 0.0),
            ("first_half_time", c.first_half_time, 0.0),
            (
                "ground_force_before_heel_strike",
                c.ground_force.before_heel_strike,
                1e-15,
            ),
            (
                "ground_force_after_heel_strike",
                c.ground_force.after_heel_strike,
                1e-15,
            ),
        ] {
            worst.check(what, got, r.num(what), 1e-12, abs, &row);
        }
        assert_eq!(c.energy.push_off_work, 0.0);
    }
}

#[test]
fn capture_fails_with_take_off_above_the_largest_capturable_speed() {
    let failing: Vec<_> = rows(CAPTURE)
        .into_iter()
        .filter(|r| r.text("status") != "ok")
        .collect();
    assert!(!failing.is_empty());
    for r in failing {
        let w = r.num("speed");
        let err = capture(w, &Limits::NONE).expect_err("no capture step");
        assert_eq!(
            err.reason(),
            Some(reason(r.text("status"))),
            "capture({w}): {err}"
        );
        let attempt = err
            .failure()
            .and_then(|f| f.attempt.as_ref())
            .expect("the step tried");
        assert_relative_eq!(
            attempt.half_angle,
            r.num("half_angle"),
            max_relative = 1e-12
        );
        assert_relative_eq!(
            attempt.ground_force.before_heel_strike,
            r.num("ground_force_before_heel_strike"),
            epsilon = 1e-15,
            max_relative = 1e-12
        );
    }
}

/// A nominal gait with half-angle `theta` (its speed is irrelevant to push-off control).
fn nominal_with_half_angle(theta: f64) -> SteadyGait {
    GaitSpec::new(Quantity::HalfAngle(theta), Quantity::MidstanceSpeed(0.1))
        .unwrap()
        .solve()
        .unwrap()
}

#[test]
fn required_push_off_matches_the_findroot_push_off() {
    let mut worst = Worst::new("push_off_control");
    for r in rows(PUSH_OFF_CONTROL) {
        let (wi, wt, theta) = (
            r.num("measured_speed"),
            r.num("target_speed"),
            r.num("half_angle"),
        );
        let row = format!("required_push_off({wi:?}, {wt:?}, {theta:?})");
        worst.check(
            "required_push_off",
            required_push_off(wi, wt, theta),
            r.num("push_off"),
            1e-12,
            0.0,
            &row,
        );
    }
}

#[test]
fn push_off_control_matches_the_findroot_push_off_and_lands_on_the_target() {
    let mut worst = Worst::new("push_off_control");
    for r in rows(PUSH_OFF_CONTROL) {
        let (wi, wt, theta) = (
            r.num("measured_speed"),
            r.num("target_speed"),
            r.num("half_angle"),
        );
        let nominal = nominal_with_half_angle(theta);
        assert_eq!(nominal.half_angle, theta);
        let row = format!("push-off control {wi:?} → {wt:?} at θ₀ = {theta:?}");
        let result = control(
            &nominal,
            wi,
            wt,
            Strategy::PushOff,
            Objective::default(),
            &Limits::NONE,
        );
        match r.text("status") {
            "ok" => {
                let c = result.unwrap_or_else(|e| panic!("{row}: {e}"));
                assert_eq!(c.step.half_angle, theta);
                worst.check(
                    "control push_off",
                    c.step.push_off,
                    r.num("push_off"),
                    1e-12,
                    0.0,
                    &row,
                );
                worst.check(
                    "control next_speed",
                    c.step.next_speed,
                    wt,
                    1e-12,
                    0.0,
                    &row,
                );
            }
            status => {
                let err: GaitError = result.expect_err(&row);
                assert_eq!(err.reason(), Some(reason(status)), "{row}: {err}");
            }
        }
    }
}

#[test]
fn step_length_control_takes_the_feasible_root_nearest_the_nominal_half_angle() {
    let mut worst = Worst::new("step_length_roots");
    let table = rows(STEP_LENGTH_ROOTS);
    let mut cases: BTreeMap<(u64, u64, u64, u64), Vec<&Row<'_>>> = BTreeMap::new();
    for r in &table {
        let key = [
            "measured_speed",
            "target_speed",
            "push_off",
            "nominal_half_angle",
        ]
        .map(|c| r.num(c).to_bits());
        cases
            .entry((key[0], key[1], key[2], key[3]))
            .or_default()
            .push(r);
    }
    assert!(cases.len() >= 8);
    for ((wi, wt, p0, theta0), roots) in cases {
        let [wi, wt, p0, theta0] = [wi, wt, p0, theta0].map(f64::from_bits);
        let nominal = GaitSpec::new(Quantity::HalfAngle(theta0), Quantity::PushOff(p0))
            .unwrap()
            .solve()
            .unwrap();
        assert_eq!((nominal.half_angle, nominal.push_off), (theta0, p0));
        let row = format!("step-length control {wi:?} → {wt:?} with P₀ = {p0:?}, θ₀ = {theta0:?}");
        let result = control(
            &nominal,
            wi,
            wt,
            Strategy::StepLength,
            Objective::default(),
            &Limits::NONE,
        );
        let mut feasible: Vec<f64> = roots
            .iter()
            .filter(|r| r.text("status") == "ok")
            .map(|r| r.num("half_angle"))
            .collect();
        if feasible.is_empty() {
            assert!(result.is_err(), "{row}: no feasible root, but {result:?}");
            continue;
        }
        feasible.sort_by(|a, b| (a - theta0).abs().total_cmp(&(b - theta0).abs()));
        let c = result.unwrap_or_else(|e| panic!("{row}: {e}"));
        worst.check(
            "chosen half_angle",
            c.step.half_angle,
            feasible[0],
            1e-12,
            0.0,
            &row,
        );
        worst.check("next_speed", c.step.next_speed, wt, 1e-12, 0.0, &row);
        assert_eq!(c.step.push_off, p0);
        let all: Vec<f64> = roots.iter().map(|r| r.num("half_angle")).collect();
        assert_eq!(
            c.other_roots.len(),
            all.len() - 1,
            "{row}: {:?}",
            c.other_roots
        );
        for other in &c.other_roots {
            let nearest = all.iter().copied().min_by(|a, b| {
                (a - other.half_angle)
                    .abs()
                    .total_cmp(&(b - other.half_angle).abs())
            });
            let nearest = nearest.unwrap_or(f64::NAN);
            worst.check(
                "other root half_angle",
                other.half_angle,
                nearest,
                1e-10,
                0.0,
                &row,
            );
        }
    }
}

/// The ground of a terrain row: a step height or a slope.
fn ground(r: &Row<'_>) -> Ground {
    let value = r.num("value");
    match r.text("ground") {
        "step" => Ground::step(value).unwrap(),
        "slope" => Ground::slope(value).unwrap(),
        other => panic!("unknown ground {other}"),
    }
}

/// The step map with unequal stance angles θ − δ and θ + δ (terrain_step_map.csv: mpmath,
/// the half-step times by quadrature): the step time to 1e-13 relative, the rest to 1e-12.
#[test]
fn the_terrain_step_map_matches_the_high_precision_step_on_every_feasible_row() {
    let mut worst = Worst::new("terrain_step_map");
    let table = rows(TERRAIN_STEP_MAP);
    let ok: Vec<_> = table.iter().filter(|r| r.text("status") == "ok").collect();
    assert!(ok.len() >= 30, "{} feasible rows", ok.len());
    let mut kinds = std::collections::BTreeSet::new();
    for r in ok {
        let (w, theta, p, g) = (r.num("w"), r.num("theta"), r.num("push_off"), ground(r));
        kinds.insert(r.text("ground").to_owned());
        let row = format!("take_step_on({w:?}, {theta:?}, {p:?}, {g:?})");
        let s =
            take_step_on(w, theta, p, &g, &Limits::NONE).unwrap_or_else(|e| panic!("{row}: {e}"));
        for (what, got, rel) in [
            ("first_half_time", s.first_half_time, 1e-13),
            ("second_half_time", s.second_half_time, 1e-13),
            ("step_time", s.step_time, 1e-13),
            (
                "before_heel_strike_speed",
                s.before_heel_strike_speed,
                1e-12,
            ),
            ("after_heel_strike_speed", s.after_heel_strike_speed, 1e-12),
            ("next_speed", s.next_speed, 1e-12),
            ("step_length", s.step_length, 1e-12),
            ("speed", s.speed, 1e-12),
            ("push_off_work", s.energy.push_off_work, 1e-12),
            ("cost_of_transport", s.energy.cost_of_transport, 1e-12),
            ("rise", s.rise, 1e-12),
            ("height_gain", s.energy.height_gain, 1e-12),
        ] {
            worst.check(what, got, r.num(what), rel, 0.0, &row);
        }
        for (what, got) in [
            ("collision_loss", s.energy.collision_loss),
            ("ground_force_midstance", s.ground_force.midstance),
            (
                "ground_force_before_heel_strike",
                s.ground_force.before_heel_strike,
            ),
            (
                "ground_force_after_heel_strike",
                s.ground_force.after_heel_strike,
            ),
        ] {
            worst.check(what, got, r.num(what), 1e-12, 1e-15, &row);
        }
    }
    assert_eq!(kinds.len(), 2, "steps and slopes: {kinds:?}");
}

#[test]
fn the_terrain_step_map_fails_for_the_reason_the_reference_gives() {
    let mut reasons = std::collections::BTreeSet::new();
    for r in rows(TERRAIN_STEP_MAP)
        .iter()
        .filter(|r| r.text("status") != "ok")
    {
        let (w, theta, p, g) = (r.num("w"), r.num("theta"), r.num("push_off"), ground(r));
        let err = take_step_on(w, theta, p, &g, &Limits::NONE).expect_err("an infeasible step");
        let want = reason(r.text("status"));
        assert_eq!(
            err.reason(),
            Some(want),
            "take_step_on({w:?}, {theta:?}, {p:?}, {g:?}): {err}"
        );
        reasons.insert(want);
    }
    assert!(
        reasons.contains(&Reason::StepTooSteep) && reasons.len() >= 5,
        "{reasons:?}"
    );
}

/// Steady gaits on slopes (slope_steady.csv: mpmath findroot on the terrain map, one unknown
/// at a time, for the given pair after rounding to f64), every pair kind, and passive gaits.
#[test]
fn steady_gaits_on_slopes_from_every_pair_match_the_findroot_solution() {
    let mut worst = Worst::new("slope_steady");
    let mut kinds = std::collections::BTreeSet::new();
    let mut passive = 0;
    for r in rows(SLOPE_STEADY) {
        let slope = r.num("slope");
        let (a, b) = (
            quantity(r.text("first"), r.num("first_value")),
            quantity(r.text("second"), r.num("second_value")),
        );
        let row = format!("{a:?}, {b:?} on {slope}");
        let g = GaitSpec::with_slope(a, b, slope)
            .and_then(|s| s.solve())
            .unwrap_or_else(|e| panic!("{row}: {e}"));
        assert_eq!(g.slope, slope);
        for (what, got) in [
            ("half_angle", g.half_angle),
            ("midstance_speed", g.midstance_speed),
            ("push_off", g.push_off),
            ("step_length", g.step_length),
            ("step_time", g.step_time),
            ("speed", g.speed),
        ] {
            worst.check(what, got, r.num(what), 1e-10, 1e-15, &row);
        }
        if r.num("second_value") == 0.0 {
            passive += 1;
            assert_eq!(g.push_off, 0.0);
        }
        let key = |n: &str| {
            if matches!(n, "half_angle" | "interleg_angle" | "step_length") {
                "angle".to_owned()
            } else {
                n.to_owned()
            }
        };
        let (mut kx, mut ky) = (key(r.text("first")), key(r.text("second")));
        if kx > ky {
            std::mem::swap(&mut kx, &mut ky);
        }
        kinds.insert((kx, ky));
    }
    assert_eq!(kinds.len(), 10, "every pair kind is covered: {kinds:?}");
    assert!(passive >= 5);
}
