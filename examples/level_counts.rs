//! Level-ground solver calls for callgrind, written against the API the solver had before
//! terrain (`2fab5d6`) as well as today's, so that the same file, copied into a worktree at
//! that commit, counts both builds: `valgrind --tool=callgrind <binary> <call> N`, N and 2N
//! times, (count(2N) − count(N)) / N instructions a call. The calls are those of
//! `benches/solver.rs`'s level benches: `nearest` (optimal control, nearest nominal),
//! `least_work`, `switching_below`, `plan` (recovery from 0.9), `ha_ms` (the steady gait from
//! θ₀ and w₀), `speed_time` (from the speed and the step time), and `take_step`, `push_off`,
//! `step_length`, `switching_above`, `reachability` (0.3 → 0.5) and `capture` (from 0.5).
use std::hint::black_box;

use compass_gait::gait::plan::plan;
use compass_gait::gait::{
    GaitSpec, Limits, Objective, Quantity, Strategy, capture, control, reachability, take_step,
};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args[2].parse().unwrap();
    let g = compass_gait::gait::figures::paper_nominal().unwrap();
    let w0 = g.midstance_speed;
    let one_step = |start: f64, strategy| {
        control(
            &g,
            black_box(start * w0),
            w0,
            strategy,
            Objective::NearestNominal,
            &Limits::NONE,
        )
    };
    for _ in 0..n {
        match args[1].as_str() {
            "take_step" => {
                let (th, p) = (black_box(g.half_angle), black_box(g.push_off));
                let _ = black_box(take_step(black_box(0.9 * w0), th, p, &Limits::NONE));
            }
            "push_off" => {
                let _ = black_box(one_step(0.9, Strategy::PushOff));
            }
            "step_length" => {
                let _ = black_box(one_step(1.1, Strategy::StepLength));
            }
            "switching_above" => {
                let _ = black_box(one_step(1.1, Strategy::Switching));
            }
            "reachability" => {
                let _ = black_box(reachability(black_box(0.3), black_box(0.5), &Limits::NONE));
            }
            "capture" => {
                let _ = black_box(capture(black_box(0.5), &Limits::NONE));
            }
            "nearest" => {
                let _ = black_box(control(
                    &g,
                    black_box(1.1 * w0),
                    w0,
                    Strategy::Optimal,
                    Objective::NearestNominal,
                    &Limits::NONE,
                ));
            }
            "least_work" => {
                let _ = black_box(control(
                    &g,
                    black_box(1.1 * w0),
                    w0,
                    Strategy::Optimal,
                    Objective::LeastWork,
                    &Limits::NONE,
                ));
            }
            "switching_below" => {
                let _ = black_box(control(
                    &g,
                    black_box(0.9 * w0),
                    w0,
                    Strategy::Switching,
                    Objective::NearestNominal,
                    &Limits::NONE,
                ));
            }
            "plan" => {
                let _ = black_box(plan(
                    &g,
                    black_box(0.9),
                    w0,
                    10,
                    Objective::NearestNominal,
                    &Limits::NONE,
                ));
            }
            "ha_ms" => {
                let _ = black_box(
                    GaitSpec::new(
                        black_box(Quantity::HalfAngle(g.half_angle)),
                        black_box(Quantity::MidstanceSpeed(w0)),
                    )
                    .and_then(|s| s.solve()),
                );
            }
            "speed_time" => {
                let _ = black_box(
                    GaitSpec::new(
                        black_box(Quantity::Speed(g.speed)),
                        black_box(Quantity::StepTime(g.step_time)),
                    )
                    .and_then(|s| s.solve()),
                );
            }
            other => panic!("{other}"),
        }
    }
}
