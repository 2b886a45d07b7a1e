//! Beyond one step over HTTP: plans, tables, simulations, the hip path, and the optimal
//! controller against the paper's two.

use approx::assert_relative_eq;
use compass_gait::gait::plan::DEFAULT_MAX_STEPS;
use compass_gait::gait::simulate::Recovery;
use compass_gait::gait::{Objective, Reason, Strategy};
use compass_gait::wire::{
    ControlRequest, DisturbanceIn, GaitRequest, LimitsIn, PlanRequest, ReachabilityRequest,
    SimulateRequest, StepOut, TableRequest, TargetChangeIn, TrajectoryIn,
};

use crate::helpers::{Server, human, model, problem};

async fn w0(s: &Server) -> f64 {
    let request = GaitRequest {
        human_speed_mps: Some(1.3),
        ..GaitRequest::default()
    };
    s.api.gait(&request).await.unwrap().midstance_speed
}

/// One step from `wi` with `strategy`, around the human gait.
fn control(wi: f64, strategy: Strategy) -> ControlRequest {
    ControlRequest {
        nominal: human(),
        measured_speed: Some(wi),
        strategy,
        ..ControlRequest::default()
    }
}

/// A plan from `wi` to the human gait.
fn plan(wi: f64) -> PlanRequest {
    PlanRequest {
        nominal: human(),
        measured_speed: wi,
        ..PlanRequest::default()
    }
}

/// A table of `count` rows from `from` to `to`, around the human gait.
fn table(from: f64, to: f64, count: u32) -> TableRequest {
    TableRequest {
        nominal: human(),
        from_speed: from,
        to_speed: to,
        count,
        ..TableRequest::default()
    }
}

/// A walk of `steps` steps from `w`, around the human gait.
fn walk(w: f64, steps: u32) -> SimulateRequest {
    SimulateRequest {
        nominal: human(),
        initial_speed: w,
        step_count: steps,
        ..SimulateRequest::default()
    }
}

fn push(step: u32, delta_speed: f64) -> DisturbanceIn {
    DisturbanceIn { step, delta_speed }
}

fn switch(step: u32, target_speed: f64) -> TargetChangeIn {
    TargetChangeIn { step, target_speed }
}

/// Every step is feasible, chains onto the next, and lands where the step map says.
#[track_caller]
fn check_chain<'a>(steps: impl IntoIterator<Item = &'a StepOut>, start: f64) {
    let mut w = start;
    for (k, st) in steps.into_iter().enumerate() {
        assert_relative_eq!(st.measured_speed, w, max_relative = 1e-15);
        let (th, p) = (st.half_angle, st.push_off);
        assert!(p >= 0.0, "step {k}: P = {p}");
        let g = &st.ground_force;
        for (m, x) in [
            ("midstance", g.midstance),
            ("before_heel_strike", g.before_heel_strike),
            ("after_heel_strike", g.after_heel_strike),
        ] {
            assert!(x > 0.0, "step {k}: {m}");
        }
        let next = model::next_speed(w, th, p).expect("reaches mid-stance");
        assert!(
            (next - st.next_speed).abs() < 1e-12,
            "step {k}: map {next} vs {}",
            st.next_speed
        );
        w = st.next_speed;
    }
}

#[tokio::test]
async fn a_plan_from_within_one_step_reach_is_one_step() {
    let s = Server::start().await;
    let target = w0(&s).await;
    let p = s.api.plan(&plan(0.5)).await.unwrap();
    assert!(p.reached);
    assert_eq!(p.steps.len(), 1);
    check_chain(&p.steps, 0.5);
    assert!((p.final_speed - target).abs() < 1e-12);
}

#[tokio::test]
async fn from_beyond_one_step_reach_the_plan_is_a_short_multi_step_recovery() {
    let s = Server::start().await;
    let target = w0(&s).await;
    for start in [0.86, 0.9, 0.95] {
        // Not one step ...
        let one = ReachabilityRequest {
            from_speed: start,
            to_speed: target,
            ..ReachabilityRequest::default()
        };
        assert!(
            !s.api.reachability(&one).await.unwrap().reachable,
            "from {start}"
        );
        // ... but a few.
        let p = s.api.plan(&plan(start)).await.unwrap();
        assert!(p.reached, "from {start}: {p:?}");
        let steps = &p.steps;
        assert!(
            (2..=4).contains(&steps.len()),
            "from {start}: {} steps",
            steps.len()
        );
        check_chain(steps, start);
        let last = steps[steps.len() - 1].next_speed;
        assert!((last - target).abs() < 1e-12);
        // The energy books balance over the plan, and the totals are the sums.
        let work: f64 = steps.iter().map(|st| st.energy.push_off_work).sum();
        let loss: f64 = steps.iter().map(|st| st.energy.collision_loss).sum();
        assert!((0.5 * (last * last - start * start) - (work - loss)).abs() < 1e-12);
        assert_relative_eq!(p.totals.push_off_work, work, max_relative = 1e-12);
        let time: f64 = steps.iter().map(|st| st.step_time).sum();
        assert_relative_eq!(p.totals.time, time, max_relative = 1e-12);
    }
}

#[tokio::test]
async fn a_plan_that_cannot_make_it_says_how_close_it_came_and_why() {
    let s = Server::start().await;
    let request = PlanRequest {
        max_steps: Some(1),
        ..plan(0.95)
    };
    let p = s.api.plan(&request).await.unwrap();
    assert!(!p.reached);
    assert!(p.reason.is_some() && p.detail.is_some());
    assert_eq!(p.steps.len(), 1);
    // The one step it takes goes as far as one step can.
    let closest = p.final_speed;
    assert!(closest < 0.95 && closest > p.target_speed);
    // A weak ankle cannot speed up from near rest within 5 steps.
    let request = PlanRequest {
        max_steps: Some(5),
        limits: Some(LimitsIn {
            max_push_off: Some(0.1),
            ..LimitsIn::default()
        }),
        ..plan(0.05)
    };
    let p = s.api.plan(&request).await.unwrap();
    assert!(!p.reached);
    // It still takes the steps it can, all within the limit.
    assert!(!p.steps.is_empty(), "{p:?}");
    check_chain(&p.steps, 0.05);
    for st in &p.steps {
        assert!(st.push_off <= 0.1 + 1e-15);
    }
}

#[tokio::test]
async fn plan_bounds_are_422() {
    let s = Server::start().await;
    for (request, pointer) in [
        (
            PlanRequest {
                max_steps: Some(0),
                ..plan(0.5)
            },
            "/max_steps",
        ),
        (
            PlanRequest {
                max_steps: Some(1001),
                ..plan(0.5)
            },
            "/max_steps",
        ),
        (
            PlanRequest {
                target_speed: Some(1e-9),
                ..plan(0.5)
            },
            "/target_speed",
        ),
        (plan(-0.5), "/measured_speed"),
    ] {
        let a = s.api.plan(&request).await;
        assert_eq!(problem(a, 422).errors[0].pointer, pointer, "{request:?}");
    }
}

#[tokio::test]
async fn a_table_matches_control_row_by_row_and_marks_failures() {
    let s = Server::start().await;
    let t = s.api.table(&table(0.1, 0.95, 18)).await.unwrap();
    let rows = &t.rows;
    assert_eq!(rows.len(), 18);
    assert_eq!(rows[0].measured_speed, 0.1);
    assert_eq!(rows[17].measured_speed, 0.95);
    let (mut ok, mut failed) = (0, 0);
    for r in rows {
        let w = r.measured_speed;
        let c = s.step(&control(w, Strategy::default())).await;
        if r.ok {
            ok += 1;
            let c = c.unwrap();
            assert_eq!(r.half_angle, Some(c.half_angle));
            assert_eq!(r.push_off, Some(c.push_off));
            assert_eq!(r.strategy_used, Some(c.strategy_used));
        } else {
            failed += 1;
            assert!(r.half_angle.is_none());
            assert_eq!(r.reason, problem(c, 422).reason);
        }
    }
    // The switching controller fails at the high-speed end only.
    assert!(ok > 0 && failed > 0);
    assert_eq!(rows[17].reason, Some(Reason::TakeoffBeforeHeelStrike));
}

#[tokio::test]
async fn a_table_comes_as_csv_when_asked() {
    // Raw HTTP: the content type of the answer, and 406 for a type the server cannot write.
    let s = Server::start().await;
    let a = s
        .client
        .post(format!("{}/control/table", s.base))
        .header("accept", "text/csv")
        .json(&TableRequest {
            strategy: Strategy::PushOff,
            ..table(0.2, 0.85, 8)
        })
        .send()
        .await
        .unwrap();
    assert_eq!(a.status(), 200);
    assert!(
        a.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/csv")
    );
    let text = a.text().await.unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 9);
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header[0], "measured_speed");
    let reason_col = header.iter().position(|h| *h == "reason").unwrap();
    for line in &lines[1..] {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), header.len(), "{line}");
        let ok = cells[1] == "true";
        assert_eq!(ok, cells[reason_col].is_empty(), "{line}");
        if ok {
            assert!(cells[2].parse::<f64>().is_ok());
        }
    }
    // Push-off control needs a pull at the fast end (and above 0.889 the walker would leave
    // the ground before it could push).
    assert!(lines[8].ends_with("negative_push_off"), "{}", lines[8]);
    let a = s
        .client
        .post(format!("{}/control/table", s.base))
        .header("accept", "image/png")
        .json(&table(0.2, 0.9, 8))
        .send()
        .await
        .unwrap();
    assert_eq!(a.status(), 406);
}

#[tokio::test]
async fn a_table_is_bounded() {
    let s = Server::with_args(&["--max-table-rows", "100"]).await;
    let a = s.api.table(&table(0.1, 0.9, 101)).await;
    assert_eq!(problem(a, 422).errors[0].pointer, "/count");
    // The largest count the type holds is refused, not built first (a grid of 4e9 speeds
    // would be 34 GB).
    let a = s.api.table(&table(0.1, 0.9, u32::MAX)).await;
    let p = problem(a, 422);
    assert_eq!(p.errors[0].pointer, "/count");
    assert_eq!(p.errors.len(), 1, "{p:?}");
    let a = s.api.table(&table(0.9, 0.1, 10)).await;
    assert_eq!(problem(a, 422).errors[0].pointer, "/to_speed");
}

#[tokio::test]
async fn a_large_table_is_computed_whole() {
    let s = Server::start().await;
    let request = TableRequest {
        strategy: Strategy::Optimal,
        ..table(0.05, 0.95, 2000)
    };
    let rows = s.api.table(&request).await.unwrap().rows;
    assert_eq!(rows.len(), 2000);
    let mut previous = 0.0;
    for r in &rows {
        let w = r.measured_speed;
        assert!(w > previous);
        previous = w;
    }
}

#[tokio::test]
async fn a_simulated_push_is_cancelled_in_one_step() {
    let s = Server::start().await;
    let w = w0(&s).await;
    let request = SimulateRequest {
        disturbances: Some(vec![push(2, 0.15)]),
        ..walk(w, 6)
    };
    let r = s.api.simulate(&request).await.unwrap();
    assert!(r.fell.is_none());
    let steps = &r.steps;
    assert_eq!(steps.len(), 6);
    for (k, st) in steps.iter().enumerate() {
        assert_eq!(st.step, k);
        let expected = if k == 2 { 0.15 } else { 0.0 };
        assert_eq!(st.delta_speed, expected);
        // Dead-beat: every step ends on w₀.
        assert!((st.answer.next_speed - w).abs() < 1e-12, "step {k}");
    }
    assert!((steps[2].answer.measured_speed - (w + 0.15)).abs() < 1e-15);
    // Books: ½(w_end² − w_start²) = Wₚ − C + disturbance work.
    let t = &r.totals;
    let lhs = 0.5 * (steps[5].answer.next_speed.powi(2) - w * w);
    let rhs = t.push_off_work - t.collision_loss + t.disturbance_work;
    assert!((lhs - rhs).abs() < 1e-12);
}

#[tokio::test]
async fn a_push_too_hard_for_the_controller_is_a_fall_unless_it_plans() {
    let s = Server::start().await;
    let w = w0(&s).await;
    let request = |recovery: Recovery| SimulateRequest {
        strategy: Strategy::Optimal.into(),
        recovery,
        disturbances: Some(vec![push(3, 0.55)]),
        ..walk(w, 8)
    };
    let r = s.api.simulate(&request(Recovery::None)).await.unwrap();
    let fell = r.fell.as_ref().expect("a fall");
    assert_eq!(fell.step, 3);
    assert_eq!(fell.reason, Reason::TakeoffBeforeHeelStrike);
    assert_eq!(r.steps.len(), 3);
    // The fall records the push it fell from, and the books count it.
    assert_eq!(fell.delta_speed, 0.55);
    let w_end = fell.measured_speed;
    let before = r.steps[2].answer.next_speed;
    assert!((w_end - (before + 0.55)).abs() < 1e-15);
    let t = &r.totals;
    let lhs = 0.5 * (w_end * w_end - w * w);
    let rhs = t.push_off_work - t.collision_loss + t.disturbance_work;
    assert!((lhs - rhs).abs() < 1e-12, "{lhs} vs {rhs}");
    assert!(t.disturbance_work > 0.0);

    let plan = Recovery::Plan {
        max_steps: DEFAULT_MAX_STEPS,
    };
    let r = s.api.simulate(&request(plan)).await.unwrap();
    assert!(r.fell.is_none(), "{r:?}");
    let steps = &r.steps;
    assert_eq!(steps.len(), 8);
    assert!(steps[3].planned);
    // Recovered within a few steps, and on the gait after that.
    let back = (3..steps.len())
        .find(|&k| (steps[k].answer.next_speed - w).abs() < 1e-12)
        .unwrap();
    assert!(back <= 5, "recovered only at step {back}");
    let mut start = w;
    for st in steps {
        check_chain([&st.answer], start + st.delta_speed);
        start = st.answer.next_speed;
    }
}

#[tokio::test]
async fn a_gait_switch_takes_one_step() {
    let s = Server::start().await;
    let w = w0(&s).await;
    let request = SimulateRequest {
        strategy: Strategy::Optimal.into(),
        target_changes: Some(vec![switch(2, 0.55)]),
        ..walk(w, 5)
    };
    let steps = s.api.simulate(&request).await.unwrap().steps;
    assert!((steps[1].answer.next_speed - w).abs() < 1e-12);
    assert_eq!(steps[2].answer.target_speed, 0.55);
    assert!(
        (steps[2].answer.next_speed - 0.55).abs() < 1e-12,
        "switched in one step"
    );
    for st in &steps[3..] {
        assert!((st.answer.next_speed - 0.55).abs() < 1e-12);
    }
}

#[tokio::test]
async fn the_hip_path_is_continuous_on_unit_circles_and_keeps_the_step_times() {
    let s = Server::start().await;
    let w = w0(&s).await;
    let dt = 0.01;
    let request = SimulateRequest {
        disturbances: Some(vec![push(2, 0.1)]),
        trajectory: Some(TrajectoryIn { dt }),
        ..walk(0.8 * w, 4)
    };
    let r = s.api.simulate(&request).await.unwrap();
    let steps = &r.steps;
    let tr = r.trajectory.as_ref().expect("trajectory");
    let (t, x, y, step, feet) = (&tr.t, &tr.x, &tr.y, &tr.step, &tr.feet);
    assert!(t.len() == x.len() && x.len() == y.len() && y.len() == step.len());
    // The last sample is the last mid-stance; the walk's time is the sum of the step times.
    let total: f64 = steps.iter().map(|st| st.answer.step_time).sum();
    assert_relative_eq!(*t.last().unwrap(), total, max_relative = 1e-12);
    // The feet advance by the step lengths.
    for (k, st) in steps.iter().enumerate() {
        let d = feet[k + 1] - feet[k];
        assert_relative_eq!(d, st.answer.step_length, max_relative = 1e-12);
    }
    let mut step_start = 0.0;
    let mut k_prev = 0;
    for i in 0..t.len() {
        let (ti, xi, yi) = (t[i], x[i], y[i]);
        let k = step[i];
        if k != k_prev {
            step_start += steps[k_prev].answer.step_time;
            k_prev = k;
        }
        // On a unit circle about the stance foot: the step's own foot before heel-strike,
        // the next one after.
        let before = ti - step_start <= steps[k].answer.first_half_time + 1e-12;
        let foot = feet[if before { k } else { k + 1 }];
        let r2 = (xi - foot).powi(2) + yi * yi;
        assert!((r2 - 1.0).abs() < 1e-12, "sample {i}: radius² {r2}");
        assert!(yi > 0.0);
        if i > 0 {
            // Continuous: the hip moves at most its speed × dt (speeds here are below 1).
            let (dx, dy) = (xi - x[i - 1], yi - y[i - 1]);
            let step_dt = ti - t[i - 1];
            assert!(step_dt > 0.0 && step_dt <= dt + 1e-12);
            assert!(
                (dx * dx + dy * dy).sqrt() <= 1.0 * step_dt + 1e-12,
                "jump at sample {i}"
            );
            assert!(dx > 0.0, "the hip moves forward");
        }
    }
}

#[tokio::test]
async fn simulation_bounds_are_422() {
    let s = Server::with_args(&[
        "--max-simulation-steps",
        "50",
        "--max-trajectory-samples",
        "1000",
    ])
    .await;
    let w = w0(&s).await;
    let ten = walk(w, 10);
    for (request, pointer) in [
        (walk(w, 51), "/step_count"),
        (
            SimulateRequest {
                trajectory: Some(TrajectoryIn { dt: 1e-3 }),
                ..ten.clone()
            },
            "/trajectory/dt",
        ),
        (
            SimulateRequest {
                trajectory: Some(TrajectoryIn { dt: 0.0 }),
                ..ten.clone()
            },
            "/trajectory/dt",
        ),
        (
            SimulateRequest {
                disturbances: Some(vec![push(1, 0.1); 51]),
                ..ten.clone()
            },
            "/disturbances",
        ),
        (
            SimulateRequest {
                target_changes: Some(vec![switch(1, 0.0)]),
                ..ten.clone()
            },
            "/target_changes/0/target_speed",
        ),
        (
            SimulateRequest {
                disturbances: Some(vec![push(1, 0.1), push(2, 0.1), push(1, -0.1)]),
                ..ten.clone()
            },
            "/disturbances/2/step",
        ),
        (
            SimulateRequest {
                target_changes: Some(vec![switch(3, 0.3), switch(3, 0.4)]),
                ..ten.clone()
            },
            "/target_changes/1/step",
        ),
    ] {
        let a = s.api.simulate(&request).await;
        let p = problem(a, 422);
        assert_eq!(p.errors[0].pointer, pointer, "{p:?}");
    }
}

#[tokio::test]
async fn the_optimal_controller_never_does_worse_than_the_papers_two_on_its_objective() {
    let s = Server::start().await;
    let request = GaitRequest {
        human_speed_mps: Some(1.3),
        ..GaitRequest::default()
    };
    let g = s.api.gait(&request).await.unwrap();
    let (th0, w, p0) = (g.half_angle, g.midstance_speed, g.push_off);
    let nominal_cost =
        |c: &StepOut| ((c.half_angle - th0) / th0).powi(2) + ((c.push_off - p0) / p0).powi(2);
    let mut compared = 0;
    for k in 1..40 {
        let wi = 0.02 * f64::from(k);
        for strategy in [Strategy::PushOff, Strategy::StepLength] {
            let other = match s.step(&control(wi, strategy)).await {
                Ok(other) => other,
                Err(e) => {
                    problem::<()>(Err(e), 422);
                    continue;
                }
            };
            compared += 1;
            let near = s.step(&control(wi, Strategy::Optimal)).await.unwrap();
            assert!(
                nominal_cost(&near) <= nominal_cost(&other) + 1e-12,
                "{} at {wi}",
                strategy.code()
            );
            let request = ControlRequest {
                objective: Objective::LeastWork,
                ..control(wi, Strategy::Optimal)
            };
            let least = s.step(&request).await.unwrap();
            assert!(
                least.push_off <= other.push_off + 1e-12,
                "{} at {wi}",
                strategy.code()
            );
            assert!((least.next_speed - w).abs() < 1e-12);
        }
    }
    assert!(compared > 30);
}
