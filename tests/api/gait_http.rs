//! `POST /gait` over HTTP: the paper's §5.1 numbers, every way of naming a gait, feasibility.

use approx::assert_relative_eq;
use serde_json::json;

use crate::helpers::{Server, all_numbers, model, num};

#[tokio::test]
async fn the_human_gait_at_1_3_mps_reproduces_section_5_1() {
    let s = Server::start().await;
    let a = s
        .post(
            "/gait",
            &json!({"human_speed_mps": 1.3, "units": {"gravity_mps2": 10, "leg_length_m": 1}}),
        )
        .await;
    let g = a.ok();
    // §5.1: 2θ₀ = 0.7508, w₀ = 0.3702, P₀ = 0.2072, T₀ = 1.78, with V₀ = 0.41 and D₀ = 0.73.
    assert_eq!(format!("{:.4}", num(g, "interleg_angle")), "0.7508");
    assert_eq!(format!("{:.4}", num(g, "midstance_speed")), "0.3702");
    assert_eq!(format!("{:.4}", num(g, "push_off")), "0.2072");
    assert_eq!(format!("{:.2}", num(g, "step_time")), "1.78");
    assert_eq!(format!("{:.2}", num(g, "speed")), "0.41");
    assert_eq!(format!("{:.2}", num(g, "step_length")), "0.73");
    assert_relative_eq!(num(&g["si"], "speed_mps"), 1.3, max_relative = 1e-12);
}

#[tokio::test]
async fn a_steady_gait_is_a_fixed_point_of_the_step_map() {
    let s = Server::start().await;
    let g = s
        .post("/gait", &json!({"step_length": 0.6, "speed": 0.35}))
        .await;
    let g = g.ok();
    let (w, th, p) = (
        num(g, "midstance_speed"),
        num(g, "half_angle"),
        num(g, "push_off"),
    );
    let next = model::next_speed(w, th, p).expect("reaches mid-stance");
    assert_relative_eq!(next, w, max_relative = 1e-12);
    // Eqn 13 and the definitions of D, V.
    assert_relative_eq!(p, th.tan() * model::v_minus(w, th), max_relative = 1e-12);
    assert_relative_eq!(num(g, "step_length"), 2.0 * th.sin(), max_relative = 1e-14);
    assert_relative_eq!(
        num(g, "speed"),
        num(g, "step_length") / num(g, "step_time"),
        max_relative = 1e-14
    );
    // T₀ = 2 T½ against Simpson quadrature.
    assert_relative_eq!(
        num(g, "step_time"),
        2.0 * model::half_step_time(w, th, 20_000),
        max_relative = 1e-12
    );
    // In a steady gait the collision loss equals the push-off work.
    assert_relative_eq!(
        num(&g["energy"], "collision_loss"),
        num(&g["energy"], "push_off_work"),
        max_relative = 1e-12
    );
}

#[tokio::test]
async fn every_pair_of_quantities_names_the_same_gait() {
    let s = Server::start().await;
    let base = s
        .post(
            "/gait",
            &json!({"half_angle": 0.3, "midstance_speed": 0.45}),
        )
        .await
        .ok()
        .clone();
    let keys = [
        "half_angle",
        "interleg_angle",
        "step_length",
        "midstance_speed",
        "push_off",
        "speed",
        "step_time",
    ];
    let angles = ["half_angle", "interleg_angle", "step_length"];
    let mut checked = 0;
    for (i, a) in keys.iter().enumerate() {
        for b in &keys[i + 1..] {
            if angles.contains(a) && angles.contains(b) {
                continue;
            }
            let body = json!({ *a: base[*a], *b: base[*b] });
            let g = s.post("/gait", &body).await;
            let g = g.ok();
            for k in keys {
                assert_relative_eq!(num(g, k), num(&base, k), max_relative = 1e-10);
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 4 * 3 + 6);
}

#[tokio::test]
async fn an_infeasible_gait_is_422_with_the_failed_margins() {
    let s = Server::start().await;
    // θ₀ = 0.6, w₀ = 0.7: 3 cos θ₀ − 2 = 0.476 < w₀² = 0.49, take-off (corrected Eqn 14).
    let a = s
        .post("/gait", &json!({"half_angle": 0.6, "midstance_speed": 0.7}))
        .await;
    let p = a.problem(422);
    assert_eq!(p["reason"], "takeoff_before_heel_strike");
    assert!(num(&p["ground_force"], "before_heel_strike") < 0.0);
    assert!(
        p["failed_margins"]
            .as_array()
            .unwrap()
            .iter()
            .any(|m| m == "before_heel_strike")
    );
}

#[tokio::test]
async fn the_feasible_region_is_the_corrected_eqn_14() {
    let s = Server::start().await;
    let w: f64 = 0.5;
    let edge = ((w * w + 2.0) / 3.0).acos();
    let inside = s
        .post(
            "/gait",
            &json!({"half_angle": edge * (1.0 - 1e-6), "midstance_speed": w}),
        )
        .await;
    inside.ok();
    let outside = s
        .post(
            "/gait",
            &json!({"half_angle": edge * (1.0 + 1e-6), "midstance_speed": w}),
        )
        .await;
    assert_eq!(outside.problem(422)["reason"], "takeoff_before_heel_strike");
}

#[tokio::test]
async fn si_values_appear_only_when_units_are_given_and_scale_correctly() {
    let s = Server::start().await;
    let bare = s
        .post("/gait", &json!({"step_length": 0.7, "speed": 0.4}))
        .await;
    assert!(bare.ok().get("si").is_none());
    let (l, g, m) = (0.9_f64, 9.81_f64, 60.0_f64);
    let a = s.post("/gait", &json!({"step_length": 0.7, "speed": 0.4, "units": {"leg_length_m": l, "gravity_mps2": g, "mass_kg": m}})).await;
    let body = a.ok();
    let si = &body["si"];
    assert_relative_eq!(num(si, "step_length_m"), 0.7 * l, max_relative = 1e-14);
    assert_relative_eq!(
        num(si, "speed_mps"),
        0.4 * (g * l).sqrt(),
        max_relative = 1e-12
    );
    assert_relative_eq!(
        num(si, "step_time_s"),
        num(body, "step_time") * (l / g).sqrt(),
        max_relative = 1e-14
    );
    assert_relative_eq!(
        num(si, "push_off_ns"),
        num(body, "push_off") * m * (g * l).sqrt(),
        max_relative = 1e-14
    );
    assert_relative_eq!(
        num(si, "push_off_work_j"),
        num(&body["energy"], "push_off_work") * m * g * l,
        max_relative = 1e-14
    );
}

#[tokio::test]
async fn every_number_of_a_gait_answer_is_finite() {
    let s = Server::start().await;
    for body in [
        json!({"half_angle": 1e-9, "midstance_speed": 0.5}),
        json!({"half_angle": 0.3, "midstance_speed": 1e-12}),
        json!({"push_off": 1e-9, "speed": 1e-6}),
        json!({"human_speed_mps": 0.01}),
    ] {
        let a = s.post("/gait", &body).await;
        assert!(
            a.status.as_u16() == 200 || a.status.as_u16() == 422,
            "{body}: {}",
            a.text
        );
        let mut nums = Vec::new();
        all_numbers(&a.json, &mut nums);
        assert!(nums.iter().all(|x| x.is_finite()), "{body}: {}", a.text);
    }
}
