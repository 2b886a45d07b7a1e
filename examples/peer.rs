//! The Rust side of `bench/peer/compare.py`: runs the same computations as the paper's-way
//! Python on the inputs it is given (JSON on stdin), times each by repetition, and prints the
//! results and nanoseconds per call as JSON.

use std::io::Read;
use std::time::Instant;

use compass_gait::gait::{GaitSpec, Limits, Objective, Quantity, Strategy, capture, control};
use serde_json::{Value, json};

/// Calls `f` until `budget` seconds have passed (at least 256 times), returning its last value
/// and the mean nanoseconds per call.
fn time<T>(budget: f64, mut f: impl FnMut() -> T) -> (T, f64) {
    let start = Instant::now();
    let mut n = 0u64;
    loop {
        // The clock is read once per 256 calls, so that it costs nothing per call.
        for _ in 0..255 {
            std::hint::black_box(f());
        }
        let v = std::hint::black_box(f());
        n += 256;
        let elapsed = start.elapsed().as_secs_f64();
        if elapsed >= budget {
            return (v, elapsed * 1e9 / n as f64);
        }
    }
}

fn main() {
    let mut input = String::new();
    std::io::stdin().read_to_string(&mut input).expect("stdin");
    let cases: Value = serde_json::from_str(&input).expect("JSON input");
    let budget = cases["budget_s"].as_f64().unwrap_or(0.2);
    let n = |v: &Value, k: &str| v[k].as_f64().expect(k);
    let mut out = Vec::new();
    for case in cases["cases"].as_array().expect("cases") {
        let kind = case["kind"].as_str().expect("kind");
        // Only the solver call is timed; its answer becomes JSON afterwards.
        let (result, ns) = match kind {
            "steady_from_length_speed" => {
                let (d, v) = (n(case, "d"), n(case, "v"));
                let (g, ns) = time(budget, || {
                    GaitSpec::new(Quantity::StepLength(d), Quantity::Speed(v))
                        .and_then(|s| s.solve())
                });
                let g = g.expect("gait");
                (
                    json!({"half_angle": g.half_angle, "midstance_speed": g.midstance_speed, "push_off": g.push_off, "step_time": g.step_time}),
                    ns,
                )
            }
            "push_off_control" | "step_length_control" => {
                let nominal = GaitSpec::new(
                    Quantity::HalfAngle(n(case, "th0")),
                    Quantity::PushOff(n(case, "p0")),
                )
                .and_then(|s| s.solve())
                .expect("nominal");
                let strategy = if kind == "push_off_control" {
                    Strategy::PushOff
                } else {
                    Strategy::StepLength
                };
                let (wi, wt) = (n(case, "wi"), n(case, "wt"));
                let (c, ns) = time(budget, || {
                    control(
                        &nominal,
                        wi,
                        wt,
                        strategy,
                        Objective::default(),
                        &Limits::NONE,
                    )
                });
                let c = c.expect("control");
                (
                    json!({"half_angle": c.step.half_angle, "push_off": c.step.push_off, "next_speed": c.step.next_speed, "step_time": c.step.step_time}),
                    ns,
                )
            }
            "capture" => {
                let wi = n(case, "wi");
                let (c, ns) = time(budget, || capture(wi, &Limits::NONE));
                let c = c.expect("capture");
                (
                    json!({"half_angle": c.half_angle, "step_length": c.step_length}),
                    ns,
                )
            }
            other => panic!("unknown kind {other}"),
        };
        out.push(json!({"kind": kind, "result": result, "ns_per_call": ns}));
    }
    println!("{}", serde_json::to_string(&out).expect("json"));
}
