//! Beyond one step over HTTP: plans, tables, simulations, the hip path, and the optimal
//! controller against the paper's two.

use approx::assert_relative_eq;
use serde_json::{Value, json};

use crate::helpers::{Server, model, num};

fn human() -> Value {
    json!({"human_speed_mps": 1.3})
}

async fn w0(s: &Server) -> f64 {
    num(s.post("/gait", &human()).await.ok(), "midstance_speed")
}

/// Every step is feasible, chains onto the next, and lands where the step map says.
#[track_caller]
fn check_chain(steps: &[Value], start: f64) {
    let mut w = start;
    for (k, st) in steps.iter().enumerate() {
        assert_relative_eq!(num(st, "measured_speed"), w, max_relative = 1e-15);
        let (th, p) = (num(st, "half_angle"), num(st, "push_off"));
        assert!(p >= 0.0, "step {k}: P = {p}");
        for m in ["midstance", "before_heel_strike", "after_heel_strike"] {
            assert!(num(&st["ground_force"], m) > 0.0, "step {k}: {m}");
        }
        let next = model::next_speed(w, th, p).expect("reaches mid-stance");
        assert!(
            (next - num(st, "next_speed")).abs() < 1e-12,
            "step {k}: map {next} vs {}",
            num(st, "next_speed")
        );
        w = num(st, "next_speed");
    }
}

#[tokio::test]
async fn a_plan_from_within_one_step_reach_is_one_step() {
    let s = Server::start().await;
    let target = w0(&s).await;
    let a = s
        .post(
            "/control/plan",
            &json!({"nominal": human(), "measured_speed": 0.5}),
        )
        .await;
    let p = a.ok();
    assert_eq!(p["reached"], true);
    let steps = p["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 1);
    check_chain(steps, 0.5);
    assert!((num(p, "final_speed") - target).abs() < 1e-12);
}

#[tokio::test]
async fn from_beyond_one_step_reach_the_plan_is_a_short_multi_step_recovery() {
    let s = Server::start().await;
    let target = w0(&s).await;
    for start in [0.86, 0.9, 0.95] {
        // Not one step ...
        let one = s
            .post(
                "/reachability",
                &json!({"from_speed": start, "to_speed": target}),
            )
            .await;
        assert_eq!(one.ok()["reachable"], false, "from {start}");
        // ... but a few.
        let a = s
            .post(
                "/control/plan",
                &json!({"nominal": human(), "measured_speed": start}),
            )
            .await;
        let p = a.ok();
        assert_eq!(p["reached"], true, "from {start}: {}", a.text);
        let steps = p["steps"].as_array().unwrap();
        assert!(
            (2..=4).contains(&steps.len()),
            "from {start}: {} steps",
            steps.len()
        );
        check_chain(steps, start);
        let last = num(&steps[steps.len() - 1], "next_speed");
        assert!((last - target).abs() < 1e-12);
        // The energy books balance over the plan, and the totals are the sums.
        let work: f64 = steps
            .iter()
            .map(|st| num(&st["energy"], "push_off_work"))
            .sum();
        let loss: f64 = steps
            .iter()
            .map(|st| num(&st["energy"], "collision_loss"))
            .sum();
        assert!((0.5 * (last * last - start * start) - (work - loss)).abs() < 1e-12);
        assert_relative_eq!(
            num(&p["totals"], "push_off_work"),
            work,
            max_relative = 1e-12
        );
        let time: f64 = steps.iter().map(|st| num(st, "step_time")).sum();
        assert_relative_eq!(num(&p["totals"], "time"), time, max_relative = 1e-12);
    }
}

#[tokio::test]
async fn a_plan_that_cannot_make_it_says_how_close_it_came_and_why() {
    let s = Server::start().await;
    let a = s
        .post(
            "/control/plan",
            &json!({"nominal": human(), "measured_speed": 0.95, "max_steps": 1}),
        )
        .await;
    let p = a.ok();
    assert_eq!(p["reached"], false);
    assert!(p["reason"].is_string() && p["detail"].is_string());
    assert_eq!(p["steps"].as_array().unwrap().len(), 1);
    // The one step it takes goes as far as one step can.
    let closest = num(p, "final_speed");
    assert!(closest < 0.95 && closest > num(p, "target_speed"));
    // A weak ankle cannot speed up from near rest within 5 steps.
    let a = s
        .post(
            "/control/plan",
            &json!({"nominal": human(), "measured_speed": 0.05, "max_steps": 5, "limits": {"max_push_off": 0.1}}),
        )
        .await;
    let p = a.ok();
    assert_eq!(p["reached"], false);
    // It still takes the steps it can, all within the limit.
    assert!(!p["steps"].as_array().unwrap().is_empty(), "{}", a.text);
    check_chain(p["steps"].as_array().unwrap(), 0.05);
    for st in p["steps"].as_array().unwrap() {
        assert!(num(st, "push_off") <= 0.1 + 1e-15);
    }
}

#[tokio::test]
async fn plan_bounds_are_422() {
    let s = Server::start().await;
    for (body, pointer) in [
        (
            json!({"nominal": human(), "measured_speed": 0.5, "max_steps": 0}),
            "/max_steps",
        ),
        (
            json!({"nominal": human(), "measured_speed": 0.5, "max_steps": 1001}),
            "/max_steps",
        ),
        (
            json!({"nominal": human(), "measured_speed": 0.5, "target_speed": 1e-9}),
            "/target_speed",
        ),
        (
            json!({"nominal": human(), "measured_speed": -0.5}),
            "/measured_speed",
        ),
    ] {
        let a = s.post("/control/plan", &body).await;
        assert_eq!(a.problem(422)["errors"][0]["pointer"], pointer, "{body}");
    }
}

#[tokio::test]
async fn a_table_matches_control_row_by_row_and_marks_failures() {
    let s = Server::start().await;
    let a = s
        .post(
            "/control/table",
            &json!({"nominal": human(), "from_speed": 0.1, "to_speed": 0.95, "count": 18}),
        )
        .await;
    let t = a.ok();
    let rows = t["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 18);
    assert_eq!(num(&rows[0], "measured_speed"), 0.1);
    assert_eq!(num(&rows[17], "measured_speed"), 0.95);
    let (mut ok, mut failed) = (0, 0);
    for r in rows {
        let w = num(r, "measured_speed");
        let c = s
            .post(
                "/control",
                &json!({"nominal": human(), "measured_speed": w}),
            )
            .await;
        if r["ok"] == true {
            ok += 1;
            assert_eq!(num(r, "half_angle"), num(c.ok(), "half_angle"));
            assert_eq!(num(r, "push_off"), num(c.ok(), "push_off"));
            assert_eq!(r["strategy_used"], c.ok()["strategy_used"]);
        } else {
            failed += 1;
            assert!(r["half_angle"].is_null());
            assert_eq!(r["reason"], c.problem(422)["reason"]);
        }
    }
    // The switching controller fails at the high-speed end only.
    assert!(ok > 0 && failed > 0);
    assert_eq!(rows[17]["reason"], "takeoff_before_heel_strike");
}

#[tokio::test]
async fn a_table_comes_as_csv_when_asked() {
    let s = Server::start().await;
    let a = s
        .client
        .post(format!("{}/control/table", s.base))
        .header("accept", "text/csv")
        .json(&json!({"nominal": human(), "from_speed": 0.2, "to_speed": 0.85, "count": 8, "strategy": "push_off"}))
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
        .json(&json!({"nominal": human(), "from_speed": 0.2, "to_speed": 0.9, "count": 8}))
        .send()
        .await
        .unwrap();
    assert_eq!(a.status(), 406);
}

#[tokio::test]
async fn a_table_is_bounded() {
    let s = Server::with_args(&["--max-table-rows", "100"]).await;
    let a = s
        .post(
            "/control/table",
            &json!({"nominal": human(), "from_speed": 0.1, "to_speed": 0.9, "count": 101}),
        )
        .await;
    assert_eq!(a.problem(422)["errors"][0]["pointer"], "/count");
    // The largest count the type holds is refused, not built first (a grid of 4e9 speeds
    // would be 34 GB).
    let a = s
        .post(
            "/control/table",
            &json!({"nominal": human(), "from_speed": 0.1, "to_speed": 0.9, "count": u32::MAX}),
        )
        .await;
    assert_eq!(a.problem(422)["errors"][0]["pointer"], "/count");
    assert_eq!(a.json["errors"].as_array().unwrap().len(), 1, "{}", a.text);
    let a = s
        .post(
            "/control/table",
            &json!({"nominal": human(), "from_speed": 0.9, "to_speed": 0.1, "count": 10}),
        )
        .await;
    assert_eq!(a.problem(422)["errors"][0]["pointer"], "/to_speed");
}

#[tokio::test]
async fn a_large_table_is_computed_whole() {
    let s = Server::start().await;
    let a = s.post("/control/table", &json!({"nominal": human(), "from_speed": 0.05, "to_speed": 0.95, "count": 2000, "strategy": "optimal"})).await;
    let rows = a.ok()["rows"].as_array().unwrap().clone();
    assert_eq!(rows.len(), 2000);
    let mut previous = 0.0;
    for r in &rows {
        let w = num(r, "measured_speed");
        assert!(w > previous);
        previous = w;
    }
}

#[tokio::test]
async fn a_simulated_push_is_cancelled_in_one_step() {
    let s = Server::start().await;
    let w = w0(&s).await;
    let a = s
        .post(
            "/simulate",
            &json!({"nominal": human(), "initial_speed": w, "step_count": 6, "disturbances": [{"step": 2, "delta_speed": 0.15}]}),
        )
        .await;
    let r = a.ok();
    assert!(r["fell"].is_null());
    let steps = r["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 6);
    for (k, st) in steps.iter().enumerate() {
        assert_eq!(st["step"], k);
        let expected = if k == 2 { 0.15 } else { 0.0 };
        assert_eq!(num(st, "delta_speed"), expected);
        // Dead-beat: every step ends on w₀.
        assert!((num(st, "next_speed") - w).abs() < 1e-12, "step {k}");
    }
    assert!((num(&steps[2], "measured_speed") - (w + 0.15)).abs() < 1e-15);
    // Books: ½(w_end² − w_start²) = Wₚ − C + disturbance work.
    let t = &r["totals"];
    let lhs = 0.5 * (num(&steps[5], "next_speed").powi(2) - w * w);
    let rhs = num(t, "push_off_work") - num(t, "collision_loss") + num(t, "disturbance_work");
    assert!((lhs - rhs).abs() < 1e-12);
}

#[tokio::test]
async fn a_push_too_hard_for_the_controller_is_a_fall_unless_it_plans() {
    let s = Server::start().await;
    let w = w0(&s).await;
    let body = |recovery: &str| {
        json!({"nominal": human(), "initial_speed": w, "step_count": 8, "strategy": "optimal",
               "recovery": recovery, "disturbances": [{"step": 3, "delta_speed": 0.55}]})
    };
    let fell = s.post("/simulate", &body("none")).await;
    let r = fell.ok();
    assert_eq!(r["fell"]["step"], 3);
    assert_eq!(r["fell"]["reason"], "takeoff_before_heel_strike");
    assert_eq!(r["steps"].as_array().unwrap().len(), 3);
    // The fall records the push it fell from, and the books count it.
    assert_eq!(num(&r["fell"], "delta_speed"), 0.55);
    let w_end = num(&r["fell"], "measured_speed");
    let before = num(&r["steps"][2], "next_speed");
    assert!((w_end - (before + 0.55)).abs() < 1e-15);
    let t = &r["totals"];
    let lhs = 0.5 * (w_end * w_end - w * w);
    let rhs = num(t, "push_off_work") - num(t, "collision_loss") + num(t, "disturbance_work");
    assert!((lhs - rhs).abs() < 1e-12, "{lhs} vs {rhs}");
    assert!(num(t, "disturbance_work") > 0.0);

    let planned = s.post("/simulate", &body("plan")).await;
    let r = planned.ok();
    assert!(r["fell"].is_null(), "{}", planned.text);
    let steps = r["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 8);
    assert_eq!(steps[3]["planned"], true);
    // Recovered within a few steps, and on the gait after that.
    let back = (3..steps.len())
        .find(|&k| (num(&steps[k], "next_speed") - w).abs() < 1e-12)
        .unwrap();
    assert!(back <= 5, "recovered only at step {back}");
    let mut start = w;
    for st in steps {
        check_chain(std::slice::from_ref(st), start + num(st, "delta_speed"));
        start = num(st, "next_speed");
    }
}

#[tokio::test]
async fn a_gait_switch_takes_one_step() {
    let s = Server::start().await;
    let w = w0(&s).await;
    let a = s
        .post(
            "/simulate",
            &json!({"nominal": human(), "initial_speed": w, "step_count": 5, "strategy": "optimal",
                    "target_changes": [{"step": 2, "target_speed": 0.55}]}),
        )
        .await;
    let steps = a.ok()["steps"].as_array().unwrap().clone();
    assert!((num(&steps[1], "next_speed") - w).abs() < 1e-12);
    assert_eq!(num(&steps[2], "target_speed"), 0.55);
    assert!(
        (num(&steps[2], "next_speed") - 0.55).abs() < 1e-12,
        "switched in one step"
    );
    for st in &steps[3..] {
        assert!((num(st, "next_speed") - 0.55).abs() < 1e-12);
    }
}

#[tokio::test]
async fn the_hip_path_is_continuous_on_unit_circles_and_keeps_the_step_times() {
    let s = Server::start().await;
    let w = w0(&s).await;
    let dt = 0.01;
    let a = s
        .post(
            "/simulate",
            &json!({"nominal": human(), "initial_speed": 0.8 * w, "step_count": 4,
                    "disturbances": [{"step": 2, "delta_speed": 0.1}], "trajectory": {"dt": dt}}),
        )
        .await;
    let r = a.ok();
    let steps = r["steps"].as_array().unwrap();
    let tr = &r["trajectory"];
    let (t, x, y, step, feet) = (
        tr["t"].as_array().unwrap(),
        tr["x"].as_array().unwrap(),
        tr["y"].as_array().unwrap(),
        tr["step"].as_array().unwrap(),
        tr["feet"].as_array().unwrap(),
    );
    assert!(t.len() == x.len() && x.len() == y.len() && y.len() == step.len());
    // The last sample is the last mid-stance; the walk's time is the sum of the step times.
    let total: f64 = steps.iter().map(|st| num(st, "step_time")).sum();
    assert_relative_eq!(
        t.last().unwrap().as_f64().unwrap(),
        total,
        max_relative = 1e-12
    );
    // The feet advance by the step lengths.
    for (k, st) in steps.iter().enumerate() {
        let d = feet[k + 1].as_f64().unwrap() - feet[k].as_f64().unwrap();
        assert_relative_eq!(d, num(st, "step_length"), max_relative = 1e-12);
    }
    let mut step_start = 0.0;
    let mut k_prev = 0;
    for i in 0..t.len() {
        let (ti, xi, yi) = (
            t[i].as_f64().unwrap(),
            x[i].as_f64().unwrap(),
            y[i].as_f64().unwrap(),
        );
        let k = step[i].as_u64().unwrap() as usize;
        if k != k_prev {
            step_start += num(&steps[k_prev], "step_time");
            k_prev = k;
        }
        // On a unit circle about the stance foot: the step's own foot before heel-strike,
        // the next one after.
        let before = ti - step_start <= num(&steps[k], "first_half_time") + 1e-12;
        let foot = feet[if before { k } else { k + 1 }].as_f64().unwrap();
        let r2 = (xi - foot).powi(2) + yi * yi;
        assert!((r2 - 1.0).abs() < 1e-12, "sample {i}: radius² {r2}");
        assert!(yi > 0.0);
        if i > 0 {
            // Continuous: the hip moves at most its speed × dt (speeds here are below 1).
            let (dx, dy) = (
                xi - x[i - 1].as_f64().unwrap(),
                yi - y[i - 1].as_f64().unwrap(),
            );
            let step_dt = ti - t[i - 1].as_f64().unwrap();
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
    for (body, pointer) in [
        (
            json!({"nominal": human(), "initial_speed": w, "step_count": 51}),
            "/step_count",
        ),
        (
            json!({"nominal": human(), "initial_speed": w, "step_count": 10, "trajectory": {"dt": 1e-3}}),
            "/trajectory/dt",
        ),
        (
            json!({"nominal": human(), "initial_speed": w, "step_count": 10, "trajectory": {"dt": 0}}),
            "/trajectory/dt",
        ),
        (
            json!({"nominal": human(), "initial_speed": w, "step_count": 10, "disturbances": vec![json!({"step": 1, "delta_speed": 0.1}); 51]}),
            "/disturbances",
        ),
        (
            json!({"nominal": human(), "initial_speed": w, "step_count": 10, "target_changes": [{"step": 1, "target_speed": 0.0}]}),
            "/target_changes/0/target_speed",
        ),
        (
            json!({"nominal": human(), "initial_speed": w, "step_count": 10, "disturbances": [{"step": 1, "delta_speed": 0.1}, {"step": 2, "delta_speed": 0.1}, {"step": 1, "delta_speed": -0.1}]}),
            "/disturbances/2/step",
        ),
        (
            json!({"nominal": human(), "initial_speed": w, "step_count": 10, "target_changes": [{"step": 3, "target_speed": 0.3}, {"step": 3, "target_speed": 0.4}]}),
            "/target_changes/1/step",
        ),
    ] {
        let a = s.post("/simulate", &body).await;
        assert_eq!(
            a.problem(422)["errors"][0]["pointer"],
            pointer,
            "{}",
            a.text
        );
    }
}

#[tokio::test]
async fn the_optimal_controller_never_does_worse_than_the_papers_two_on_its_objective() {
    let s = Server::start().await;
    let g = s.post("/gait", &human()).await;
    let (th0, w, p0) = (
        num(g.ok(), "half_angle"),
        num(g.ok(), "midstance_speed"),
        num(g.ok(), "push_off"),
    );
    let nominal_cost = |c: &Value| {
        ((num(c, "half_angle") - th0) / th0).powi(2) + ((num(c, "push_off") - p0) / p0).powi(2)
    };
    let mut compared = 0;
    for k in 1..40 {
        let wi = 0.02 * f64::from(k);
        for strategy in ["push_off", "step_length"] {
            let other = s
                .post(
                    "/control",
                    &json!({"nominal": human(), "measured_speed": wi, "strategy": strategy}),
                )
                .await;
            if other.status != 200 {
                continue;
            }
            compared += 1;
            let near = s
                .post(
                    "/control",
                    &json!({"nominal": human(), "measured_speed": wi, "strategy": "optimal"}),
                )
                .await;
            assert!(
                nominal_cost(near.ok()) <= nominal_cost(other.ok()) + 1e-12,
                "{strategy} at {wi}"
            );
            let least = s
                .post("/control", &json!({"nominal": human(), "measured_speed": wi, "strategy": "optimal", "objective": "least_work"}))
                .await;
            assert!(
                num(least.ok(), "push_off") <= num(other.ok(), "push_off") + 1e-12,
                "{strategy} at {wi}"
            );
            assert!((num(least.ok(), "next_speed") - w).abs() < 1e-12);
        }
    }
    assert!(compared > 30);
}
