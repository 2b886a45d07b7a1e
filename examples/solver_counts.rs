//! The solver benches' terrain twins and their level-ground twins as plain loops, for counting
//! instructions with callgrind (`bench/solver_counts.sh`): a count does not move with the load
//! on the machine, where criterion's times here move 10–40 % between runs.
//!
//! `solver_counts <bench> <iterations>` runs one bench's call that many times; `solver_counts
//! --list` prints the pairs (terrain bench, level twin). The inputs are those of
//! `benches/solver.rs`.

use std::hint::black_box;

use compass_gait::gait::plan::{plan, plan_on};
use compass_gait::gait::{
    GaitSpec, Ground, Limits, Objective, capture, capture_on, control, control_on, reachability,
    reachability_on, required_push_off_on, take_step, take_step_on,
};

#[path = "../benches/shared/inputs.rs"]
mod inputs;
use inputs::{CONTROLS, SLOPE_ROUTES, human, on_slope, routes, step_up};

/// Each bench: its name (as in `benches/solver.rs`) and one call, which says whether the
/// solver answered `Ok` (every bench's inputs have an answer; `main` checks it once).
type Bench = (String, Box<dyn Fn() -> bool>);

fn benches() -> Vec<Bench> {
    let g = human();
    let (w0, th0, p0) = (g.midstance_speed, g.half_angle, g.push_off);
    let up = step_up();
    let level = Ground::LEVEL;
    let mut out: Vec<Bench> = Vec::new();
    let mut add = |name: &str, f: Box<dyn Fn() -> bool>| out.push((name.to_owned(), f));
    add(
        "take_step",
        Box::new(move || {
            black_box(take_step(
                black_box(0.9 * w0),
                black_box(th0),
                black_box(p0),
                &Limits::NONE,
            ))
            .is_ok()
        }),
    );
    add(
        "take_step/step_up",
        Box::new(move || {
            black_box(take_step_on(
                black_box(0.9 * w0),
                black_box(th0),
                black_box(p0),
                &up,
                &Limits::NONE,
            ))
            .is_ok()
        }),
    );
    for (name, ground) in [
        ("required_push_off_on/level", level),
        ("required_push_off/step_up", up),
    ] {
        add(
            name,
            Box::new(move || {
                black_box(required_push_off_on(
                    black_box(0.9 * w0),
                    black_box(w0),
                    black_box(th0),
                    &ground,
                ))
                .is_ok()
            }),
        );
    }
    for (name, strategy, objective, start) in CONTROLS {
        let wi = start * w0;
        let at = move |wi| control(&g, wi, w0, strategy, objective, &Limits::NONE);
        let on_step = move |wi| control_on(&g, wi, w0, &up, strategy, objective, &Limits::NONE);
        add(
            &format!("control/{name}"),
            Box::new(move || black_box(at(black_box(wi))).is_ok()),
        );
        add(
            &format!("control/{name}/step_up"),
            Box::new(move || black_box(on_step(black_box(wi))).is_ok()),
        );
    }
    let hill = Ground::slope(inputs::SLOPE).unwrap();
    for (name, ground) in [("reachability/step_up", up), ("reachability/slope", hill)] {
        add(
            name,
            Box::new(move || {
                black_box(reachability_on(
                    black_box(0.3),
                    black_box(0.5),
                    &ground,
                    &Limits::NONE,
                ))
                .is_ok()
            }),
        );
    }
    add(
        "reachability",
        Box::new(|| black_box(reachability(black_box(0.3), black_box(0.5), &Limits::NONE)).is_ok()),
    );
    add(
        "capture",
        Box::new(|| black_box(capture(black_box(0.5), &Limits::NONE)).is_ok()),
    );
    add(
        "capture/step_up",
        Box::new(move || black_box(capture_on(black_box(0.5), &up, &Limits::NONE)).is_ok()),
    );
    for (name, terrain) in [
        ("plan/recovery_from_0.9", None),
        ("plan/recovery_from_0.9/three_steps_up", Some([up; 3])),
    ] {
        add(
            name,
            Box::new(move || {
                let (start, n, objective) = (black_box(0.9), 10, Objective::NearestNominal);
                match &terrain {
                    None => black_box(plan(&g, start, w0, n, objective, &Limits::NONE)).is_ok(),
                    Some(steps) => {
                        black_box(plan_on(&g, start, w0, n, objective, &Limits::NONE, steps))
                            .is_ok()
                    }
                }
            }),
        );
    }
    // The steady routes: each on level ground at the paper's gait, and on the slope at the
    // gait of the same step length and speed there (as the criterion benches).
    let s = on_slope(&g);
    for ((name, a, b), (_, sa, sb)) in routes(&g, &SLOPE_ROUTES)
        .into_iter()
        .zip(routes(&s, &SLOPE_ROUTES))
    {
        add(
            &format!("steady_gait/{name}"),
            Box::new(move || {
                black_box(GaitSpec::new(black_box(a), black_box(b)).and_then(|s| s.solve())).is_ok()
            }),
        );
        add(
            &format!("steady_gait_on_slope/{name}"),
            Box::new(move || {
                black_box(
                    GaitSpec::with_slope(black_box(sa), black_box(sb), inputs::SLOPE)
                        .and_then(|s| s.solve()),
                )
                .is_ok()
            }),
        );
    }
    out
}

/// Each terrain bench with its level twin.
const PAIRS: &[(&str, &str)] = &[
    ("take_step/step_up", "take_step"),
    ("required_push_off/step_up", "required_push_off_on/level"),
    ("capture/step_up", "capture"),
    ("reachability/step_up", "reachability"),
    ("reachability/slope", "reachability"),
    (
        "plan/recovery_from_0.9/three_steps_up",
        "plan/recovery_from_0.9",
    ),
    ("control/push_off/step_up", "control/push_off"),
    ("control/step_length/step_up", "control/step_length"),
    ("control/switching_below/step_up", "control/switching_below"),
    ("control/switching_above/step_up", "control/switching_above"),
    (
        "control/optimal_nearest_nominal/step_up",
        "control/optimal_nearest_nominal",
    ),
    (
        "control/optimal_least_work/step_up",
        "control/optimal_least_work",
    ),
    (
        "steady_gait_on_slope/half_angle+midstance_speed",
        "steady_gait/half_angle+midstance_speed",
    ),
    (
        "steady_gait_on_slope/half_angle+push_off",
        "steady_gait/half_angle+push_off",
    ),
    (
        "steady_gait_on_slope/step_length+speed",
        "steady_gait/step_length+speed",
    ),
    (
        "steady_gait_on_slope/midstance_speed+push_off",
        "steady_gait/midstance_speed+push_off",
    ),
    (
        "steady_gait_on_slope/midstance_speed+speed",
        "steady_gait/midstance_speed+speed",
    ),
    (
        "steady_gait_on_slope/push_off+speed",
        "steady_gait/push_off+speed",
    ),
];

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--list") {
        for (terrain, level) in PAIRS {
            println!("{terrain} {level}");
        }
        return;
    }
    let [name, n] = args.as_slice() else {
        eprintln!("usage: solver_counts <bench> <iterations> | --list");
        std::process::exit(2);
    };
    let n: u64 = n.parse().expect("iterations: a whole number");
    let all = benches();
    let Some((_, f)) = all.iter().find(|(b, _)| b == name) else {
        eprintln!("no bench {name}; the benches:");
        for (b, _) in &all {
            eprintln!("  {b}");
        }
        std::process::exit(2);
    };
    if !f() {
        eprintln!("{name}: the solver refused the bench's inputs");
        std::process::exit(1);
    }
    for _ in 0..n {
        f();
    }
}
