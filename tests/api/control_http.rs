//! `POST /control` over HTTP: dead-beat identities, the edges of Fig 3, batches.

use approx::assert_relative_eq;
use serde_json::{Value, json};

use crate::helpers::{Server, model, num};

/// The §5.1 gait, as every test here names it.
fn human() -> Value {
    json!({"human_speed_mps": 1.3})
}

/// The human gait's (θ₀, w₀, P₀), from the service.
async fn nominal(s: &Server) -> (f64, f64, f64) {
    let g = s.post("/gait", &json!({"human_speed_mps": 1.3})).await;
    let g = g.ok();
    (
        num(g, "half_angle"),
        num(g, "midstance_speed"),
        num(g, "push_off"),
    )
}

#[tokio::test]
async fn every_strategy_lands_on_the_target_in_one_step() {
    let s = Server::start().await;
    let (_, w0, _) = nominal(&s).await;
    for strategy in ["switching", "push_off", "step_length", "optimal"] {
        for wi in [0.5 * w0, 0.9 * w0, w0, 1.1 * w0, 1.5 * w0] {
            let a = s
                .post(
                    "/control",
                    &json!({"nominal": human(), "measured_speed": wi, "strategy": strategy}),
                )
                .await;
            if a.status != 200 {
                continue; // push-off and step-length control are one-sided; tested below.
            }
            let c = a.ok();
            let (th, p) = (num(c, "half_angle"), num(c, "push_off"));
            let next = model::next_speed(wi, th, p).expect("reaches mid-stance");
            assert!(
                (next - w0).abs() < 1e-12,
                "{strategy} from {wi}: lands at {next}, not {w0}"
            );
            assert!((num(c, "next_speed") - w0).abs() < 1e-12);
            assert!(p >= 0.0);
            for m in ["midstance", "before_heel_strike", "after_heel_strike"] {
                assert!(num(&c["ground_force"], m) > 0.0);
            }
            // Energy books: ½(w'² − w²) = Wₚ − C.
            let e = &c["energy"];
            let lhs = 0.5 * (next * next - wi * wi);
            assert!((lhs - (num(e, "push_off_work") - num(e, "collision_loss"))).abs() < 1e-12);
            assert_relative_eq!(num(e, "push_off_work"), 0.5 * p * p, max_relative = 1e-14);
        }
    }
}

#[tokio::test]
async fn push_off_control_needs_a_negative_push_off_above_its_edge() {
    let s = Server::start().await;
    let (th0, w0, _) = nominal(&s).await;
    // P = 0 at θ₀: v⁻(wᵢ) cos 2θ₀ = √(w₀² + 2(1 − cos θ₀)), in closed form.
    let rise = 2.0 * (1.0 - th0.cos());
    let edge = ((w0 * w0 + rise) / (2.0 * th0).cos().powi(2) - rise).sqrt();
    let below = s.post("/control", &json!({"nominal": human(), "measured_speed": edge * (1.0 - 1e-6), "strategy": "push_off"})).await;
    assert!(num(below.ok(), "push_off") < 1e-5);
    let above = s.post("/control", &json!({"nominal": human(), "measured_speed": edge * (1.0 + 1e-6), "strategy": "push_off"})).await;
    let p = above.problem(422);
    assert_eq!(p["reason"], "negative_push_off");
    assert!(num(&p["attempt"], "push_off") < 0.0);
}

#[tokio::test]
async fn the_switching_controller_has_no_answer_above_a_high_speed_edge() {
    let s = Server::start().await;
    let (th0, w0, p0) = nominal(&s).await;
    // Step-length control's root θ(wᵢ) (P = P₀) meets Eqn 3 at the edge: find both by bisection.
    let root = |wi: f64| model::bisect(|th| model::push_off_for(wi, w0, th) - p0, 0.2, 0.84);
    let edge = model::bisect(|wi| model::margin(wi, root(wi)), 0.5, 0.85);
    // The paper reads 0.78 off its Fig 3.
    assert!((0.74..0.80).contains(&edge), "edge {edge}");
    let at = |wi: f64| json!({"nominal": human(), "measured_speed": wi, "strategy": "switching"});
    let below = s.post("/control", &at(edge - 1e-6)).await;
    assert_eq!(below.ok()["strategy_used"], "step_length");
    assert_relative_eq!(
        num(below.ok(), "half_angle"),
        root(edge - 1e-6),
        max_relative = 1e-9
    );
    for wi in [edge + 1e-6, 0.85, 0.95, 0.999] {
        let a = s.post("/control", &at(wi)).await;
        assert_eq!(
            a.problem(422)["reason"],
            "takeoff_before_heel_strike",
            "at {wi}"
        );
    }
    // Below the target it is push-off control, and it has an answer all the way down.
    for wi in [0.01, 0.1, 0.5 * w0, w0 - 1e-9] {
        let a = s.post("/control", &at(wi)).await;
        assert_eq!(a.ok()["strategy_used"], "push_off", "at {wi}");
        assert_relative_eq!(num(a.ok(), "half_angle"), th0, max_relative = 1e-15);
    }
}

#[tokio::test]
async fn the_optimal_controller_answers_where_switching_has_none() {
    let s = Server::start().await;
    let (_, w0, p0) = nominal(&s).await;
    // Switching fails above its edge; with both inputs free, the walker can slow down until
    // even a passive step (P = 0, the least energy kept) needs a θ that breaks Eqn 3.
    let root = |wi: f64| model::bisect(|th| model::push_off_for(wi, w0, th) - p0, 0.2, 0.84);
    let switching_edge = model::bisect(|wi| model::margin(wi, root(wi)), 0.5, 0.85);
    let passive = |wi: f64| model::bisect(|th| model::push_off_for(wi, w0, th), 1e-3, 0.84);
    let optimal_edge = model::bisect(|wi| model::margin(wi, passive(wi)), 0.5, 0.95);
    assert!(
        optimal_edge > switching_edge + 0.03,
        "{switching_edge} {optimal_edge}"
    );
    for k in 1..10 {
        let wi = switching_edge + (optimal_edge - switching_edge) * f64::from(k) / 10.0;
        let a = s
            .post(
                "/control",
                &json!({"nominal": human(), "measured_speed": wi, "strategy": "switching"}),
            )
            .await;
        a.problem(422);
        for objective in ["nearest_nominal", "least_work"] {
            let o = s
                .post("/control", &json!({"nominal": human(), "measured_speed": wi, "strategy": "optimal", "objective": objective}))
                .await;
            assert!((num(o.ok(), "next_speed") - w0).abs() < 1e-12, "at {wi}");
        }
    }
    let beyond = s.post("/control", &json!({"nominal": human(), "measured_speed": optimal_edge + 1e-6, "strategy": "optimal"})).await;
    assert_eq!(beyond.problem(422)["reason"], "takeoff_before_heel_strike");
}

#[tokio::test]
async fn step_length_control_reports_its_other_root() {
    let s = Server::start().await;
    let (_, w0, _) = nominal(&s).await;
    let a = s
        .post(
            "/control",
            &json!({"nominal": human(), "measured_speed": 0.999 * w0, "strategy": "step_length"}),
        )
        .await;
    let c = a.ok();
    let others = c["other_roots"].as_array().expect("other_roots");
    assert_eq!(others.len(), 1);
    let tiny = num(&others[0], "half_angle");
    assert!(tiny < 0.05 && tiny > 0.0, "tiny root {tiny}");
    assert!(num(c, "half_angle") > 0.3);
}

#[tokio::test]
async fn a_target_other_than_the_nominal_switches_gaits() {
    let s = Server::start().await;
    let a = s.post("/control", &json!({"nominal": human(), "measured_speed": 0.3, "target_speed": 0.5, "strategy": "optimal"})).await;
    assert!((num(a.ok(), "next_speed") - 0.5).abs() < 1e-12);
    assert_eq!(num(a.ok(), "target_speed"), 0.5);
}

#[tokio::test]
async fn limits_bind_every_strategy() {
    let s = Server::start().await;
    let (_, w0, _) = nominal(&s).await;
    // Push-off control from 0.5 w₀ needs about 0.35: capped at 0.2 it is outside the limits.
    let a = s.post("/control", &json!({"nominal": human(), "measured_speed": 0.5 * w0, "strategy": "push_off", "limits": {"max_push_off": 0.2}})).await;
    assert_eq!(a.problem(422)["reason"], "outside_limits");
    // The optimal controller within the same cap: a shorter step, push-off at most 0.2.
    let o = s.post("/control", &json!({"nominal": human(), "measured_speed": 0.8 * w0, "strategy": "optimal", "limits": {"max_push_off": 0.25, "min_ground_force": 0.1}})).await;
    let c = o.ok();
    assert!(num(c, "push_off") <= 0.25 + 1e-15);
    for m in ["midstance", "before_heel_strike", "after_heel_strike"] {
        assert!(num(&c["ground_force"], m) >= 0.1 - 1e-12);
    }
    let m = s.post("/control", &json!({"nominal": human(), "measured_speed": 0.8 * w0, "strategy": "optimal", "limits": {"min_half_angle": 0.4, "max_half_angle": 0.45}})).await;
    let th = num(m.ok(), "half_angle");
    assert!((0.4..=0.45).contains(&th));
}

#[tokio::test]
async fn a_batch_answers_each_speed_in_order() {
    let s = Server::start().await;
    let speeds = [0.2, -1.0, 0.3, 0.95];
    let a = s
        .post(
            "/control",
            &json!({"nominal": human(), "measured_speeds": speeds, "strategy": "push_off"}),
        )
        .await;
    let results = a.ok()["results"].as_array().expect("results").clone();
    assert_eq!(results.len(), speeds.len());
    assert_eq!(num(&results[0]["step"], "measured_speed"), 0.2);
    assert_eq!(
        results[1]["problem"]["errors"][0]["pointer"],
        "/measured_speeds/1"
    );
    assert_eq!(num(&results[2]["step"], "measured_speed"), 0.3);
    assert!(results[3]["problem"]["reason"].is_string());
    for r in &results {
        assert!(r.get("step").is_some() != r.get("problem").is_some());
    }
}

#[tokio::test]
async fn a_batch_longer_than_the_limit_is_422() {
    let s = Server::with_args(&["--max-batch", "8"]).await;
    let a = s
        .post(
            "/control",
            &json!({"nominal": human(), "measured_speeds": vec![0.3; 9]}),
        )
        .await;
    assert_eq!(a.problem(422)["errors"][0]["pointer"], "/measured_speeds");
    let ok = s
        .post(
            "/control",
            &json!({"nominal": human(), "measured_speeds": vec![0.3; 8]}),
        )
        .await;
    assert_eq!(ok.ok()["results"].as_array().unwrap().len(), 8);
}

#[tokio::test]
async fn an_infeasible_nominal_gait_is_named_in_the_problem() {
    let s = Server::start().await;
    let a = s
        .post(
            "/control",
            &json!({"nominal": {"half_angle": 0.8, "midstance_speed": 0.9}, "measured_speed": 0.3}),
        )
        .await;
    let p = a.problem(422);
    assert_eq!(p["reason"], "takeoff_before_heel_strike");
    assert!(p["detail"].as_str().unwrap().starts_with("/nominal"));
}
