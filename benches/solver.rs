//! Criterion benchmarks of every solver entry point, on the §5.1 human gait; beside each
//! one-step entry point its terrain twin onto a 2 cm step up (`…/step_up`, the same inputs),
//! and steady gaits on a slope of 0.05 rad (`steady_gait_on_slope`).

use std::hint::black_box;

use compass_gait::gait::horizon::{HorizonInput, HorizonSpec, plan_horizon};
use compass_gait::gait::plan::{plan, plan_on};
use compass_gait::gait::table::{control_table, speed_grid};
use compass_gait::gait::{
    GaitSpec, Ground, Limits, Objective, Quantity, Strategy, Units, capture, capture_on, control,
    control_on, half_step_time, reachability, reachability_on, required_push_off,
    required_push_off_on, take_step, take_step_on,
};

use criterion::{Criterion, criterion_group, criterion_main};

#[path = "shared/inputs.rs"]
mod inputs;
use inputs::{CONTROLS, Kind, SLOPE_ROUTES, human, on_slope, routes, step_up};

/// The steady routes with a step time, benched on level ground only.
const TIME_ROUTES: [(Kind, Kind); 4] = [
    (Quantity::HalfAngle, Quantity::StepTime),
    (Quantity::MidstanceSpeed, Quantity::StepTime),
    (Quantity::PushOff, Quantity::StepTime),
    (Quantity::Speed, Quantity::StepTime),
];

fn kernels(c: &mut Criterion) {
    let g = human();
    let (w0, th0, p0) = (g.midstance_speed, g.half_angle, g.push_off);
    c.bench_function("half_step_time", |b| {
        b.iter(|| half_step_time(black_box(w0), black_box(th0)))
    });
    c.bench_function("take_step", |b| {
        b.iter(|| {
            take_step(
                black_box(0.9 * w0),
                black_box(th0),
                black_box(p0),
                &Limits::NONE,
            )
        })
    });
    c.bench_function("required_push_off", |b| {
        b.iter(|| required_push_off(black_box(0.9 * w0), black_box(w0), black_box(th0)))
    });
    let up = step_up();
    assert!(take_step_on(0.9 * w0, th0, p0, &up, &Limits::NONE).is_ok());
    c.bench_function("take_step/step_up", |b| {
        b.iter(|| {
            take_step_on(
                black_box(0.9 * w0),
                black_box(th0),
                black_box(p0),
                &up,
                &Limits::NONE,
            )
        })
    });
    // The same entry point as the step up's (a `Result`, the half-angle checked), on level
    // ground: the terrain bench's level twin.
    assert!(required_push_off_on(0.9 * w0, w0, th0, &Ground::LEVEL).is_ok());
    c.bench_function("required_push_off_on/level", |b| {
        b.iter(|| {
            required_push_off_on(
                black_box(0.9 * w0),
                black_box(w0),
                black_box(th0),
                &Ground::LEVEL,
            )
        })
    });
    c.bench_function("required_push_off/step_up", |b| {
        b.iter(|| required_push_off_on(black_box(0.9 * w0), black_box(w0), black_box(th0), &up))
    });
}

fn steady(c: &mut Criterion) {
    let g = human();
    let mut group = c.benchmark_group("steady_gait");
    // The six routes benched on a slope too, then the four with a step time.
    let pairs = routes(&g, &SLOPE_ROUTES)
        .into_iter()
        .chain(routes(&g, &TIME_ROUTES));
    for (name, a, b) in pairs {
        group.bench_function(name, |bench| {
            bench.iter(|| GaitSpec::new(black_box(a), black_box(b)).and_then(|s| s.solve()))
        });
    }
    group.bench_function("human_speed_mps", |b| {
        let units = Units::new(1.0, 10.0, 1.0).unwrap();
        b.iter(|| GaitSpec::human(black_box(1.3), &units).and_then(|s| s.solve()))
    });
    group.finish();
    // The same gait's quantities on a slope of 0.05 rad (each route on its own gait).
    let s = on_slope(&g);
    let mut group = c.benchmark_group("steady_gait_on_slope");
    for (name, a, b) in routes(&s, &SLOPE_ROUTES) {
        let solve = |a, b| GaitSpec::with_slope(a, b, inputs::SLOPE).and_then(|s| s.solve());
        assert!(solve(a, b).is_ok(), "{name}");
        group.bench_function(name, |bench| {
            bench.iter(|| solve(black_box(a), black_box(b)))
        });
    }
    group.finish();
}

fn controllers(c: &mut Criterion) {
    let g = human();
    let w0 = g.midstance_speed;
    let mut group = c.benchmark_group("control");
    // Below the target (push-off's side) and above it (step-length's side), on level ground
    // and onto the step (the same inputs).
    let up = step_up();
    for (name, strategy, objective, start) in CONTROLS {
        let wi = start * w0;
        group.bench_function(name, |b| {
            b.iter(|| control(&g, black_box(wi), w0, strategy, objective, &Limits::NONE))
        });
        let on_step = |wi| control_on(&g, wi, w0, &up, strategy, objective, &Limits::NONE);
        assert!(on_step(wi).is_ok(), "{name}/step_up");
        group.bench_function(format!("{name}/step_up"), |b| {
            b.iter(|| on_step(black_box(wi)))
        });
    }
    let limits = Limits::new(Some(0.3), Some(0.1), Some(0.6), Some(0.05)).unwrap();
    group.bench_function("optimal_nearest_nominal_limited", |b| {
        b.iter(|| {
            control(
                &g,
                black_box(1.1 * w0),
                w0,
                Strategy::Optimal,
                Objective::NearestNominal,
                &limits,
            )
        })
    });
    group.finish();
}

fn multi_step(c: &mut Criterion) {
    let g = human();
    let w0 = g.midstance_speed;
    let mut group = c.benchmark_group("plan");
    for (name, start) in [("one_step_from_0.5", 0.5), ("recovery_from_0.9", 0.9)] {
        group.bench_function(name, |b| {
            b.iter(|| {
                plan(
                    &g,
                    black_box(start),
                    w0,
                    10,
                    Objective::NearestNominal,
                    &Limits::NONE,
                )
            })
        });
    }
    let stairs = [step_up(); 3];
    group.bench_function("recovery_from_0.9/three_steps_up", |b| {
        b.iter(|| {
            plan_on(
                &g,
                black_box(0.9),
                w0,
                10,
                Objective::NearestNominal,
                &Limits::NONE,
                &stairs,
            )
        })
    });
    let weak = Limits::new(Some(0.1), None, None, None).unwrap();
    group.bench_function("ten_weak_steps_from_0.05", |b| {
        b.iter(|| {
            plan(
                &g,
                black_box(0.05),
                w0,
                10,
                Objective::NearestNominal,
                &weak,
            )
        })
    });
    group.finish();
}

fn large(c: &mut Criterion) {
    let g = human();
    let w0 = g.midstance_speed;
    let speeds = speed_grid(0.01, 0.99, 10_000).unwrap();
    let mut group = c.benchmark_group("control_table_10000_rows");
    group.sample_size(10);
    for (name, strategy) in [
        ("switching", Strategy::Switching),
        ("optimal", Strategy::Optimal),
    ] {
        group.bench_function(format!("{name}/rayon"), |b| {
            b.iter(|| {
                control_table(
                    &g,
                    black_box(&speeds),
                    w0,
                    strategy,
                    Objective::NearestNominal,
                    &Limits::NONE,
                )
            })
        });
        group.bench_function(format!("{name}/serial"), |b| {
            b.iter(|| {
                speeds
                    .iter()
                    .map(|&w| {
                        control(
                            &g,
                            w,
                            w0,
                            strategy,
                            Objective::NearestNominal,
                            &Limits::NONE,
                        )
                    })
                    .collect::<Vec<_>>()
            })
        });
    }
    group.finish();
}

fn one_step(c: &mut Criterion) {
    c.bench_function("reachability", |b| {
        b.iter(|| reachability(black_box(0.3), black_box(0.5), &Limits::NONE))
    });
    c.bench_function("capture", |b| {
        b.iter(|| capture(black_box(0.5), &Limits::NONE))
    });
    let up = step_up();
    c.bench_function("reachability/step_up", |b| {
        b.iter(|| reachability_on(black_box(0.3), black_box(0.5), &up, &Limits::NONE))
    });
    c.bench_function("capture/step_up", |b| {
        b.iter(|| capture_on(black_box(0.5), &up, &Limits::NONE))
    });
    let hill = Ground::slope(inputs::SLOPE).unwrap();
    c.bench_function("reachability/slope", |b| {
        b.iter(|| reachability_on(black_box(0.3), black_box(0.5), &hill, &Limits::NONE))
    });
}

/// N-step plans (`gait::horizon`) at the §5.1 gait, arriving in N nominal step times: 15
/// steps over a 7.5 cm curb at step 8 with the step length fixed at θ₀, then with both inputs
/// free and the distance of the fixed plan, and 100 steps with a curb every 10.
fn horizon(c: &mut Criterion) {
    let g = human();
    let curb = Ground::step(0.075).unwrap();
    let spec = |n: usize, every: usize, free: bool| {
        let mut input = HorizonInput::new(g.midstance_speed, n, g.midstance_speed);
        input.terrain = (0..n)
            .map(|k| {
                if k % every == every - 1 {
                    curb
                } else {
                    Ground::LEVEL
                }
            })
            .collect();
        input.arrival_time = Some(n as f64 * g.step_time);
        input.limits = Limits::new(None, Some(g.half_angle), Some(g.half_angle), None).unwrap();
        if free {
            let fixed = plan_horizon(&HorizonSpec::new(input.clone()).unwrap()).unwrap();
            input.limits = Limits::NONE;
            input.distance = Some(fixed.totals.distance);
        }
        HorizonSpec::new(input).unwrap()
    };
    let mut group = c.benchmark_group("horizon");
    for (name, s) in [
        ("15_steps_curb_fixed_length", spec(15, 8, false)),
        ("15_steps_curb_both_free", spec(15, 8, true)),
        ("100_steps_curbs_fixed_length", spec(100, 10, false)),
    ] {
        assert!(plan_horizon(&s).is_ok(), "{name}");
        group.bench_function(name, |b| b.iter(|| plan_horizon(black_box(&s))));
    }
    group.finish();
}

criterion_group!(
    benches,
    kernels,
    steady,
    controllers,
    one_step,
    multi_step,
    large,
    horizon
);
criterion_main!(benches);
