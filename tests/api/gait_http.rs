//! `POST /gait` over HTTP: the paper's §5.1 numbers, every way of naming a gait, feasibility.

use approx::assert_relative_eq;
use compass_gait::gait::{Margin, Reason};
use compass_gait::wire::{GaitOut, GaitRequest, UnitsIn};

use crate::helpers::{Server, all_numbers, by_angle_and_speed, model, problem, si};

#[tokio::test]
async fn the_human_gait_at_1_3_mps_reproduces_section_5_1() {
    let s = Server::start().await;
    let request = GaitRequest {
        human_speed_mps: Some(1.3),
        units: Some(UnitsIn {
            gravity_mps2: Some(10.0),
            leg_length_m: Some(1.0),
            ..UnitsIn::default()
        }),
        ..GaitRequest::default()
    };
    let g = s.api.gait(&request).await.unwrap();
    // §5.1: 2θ₀ = 0.7508, w₀ = 0.3702, P₀ = 0.2072, T₀ = 1.78, with V₀ = 0.41 and D₀ = 0.73.
    assert_eq!(format!("{:.4}", g.interleg_angle), "0.7508");
    assert_eq!(format!("{:.4}", g.midstance_speed), "0.3702");
    assert_eq!(format!("{:.4}", g.push_off), "0.2072");
    assert_eq!(format!("{:.2}", g.step_time), "1.78");
    assert_eq!(format!("{:.2}", g.speed), "0.41");
    assert_eq!(format!("{:.2}", g.step_length), "0.73");
    assert_relative_eq!(si(g.si.as_ref(), "speed_mps"), 1.3, max_relative = 1e-12);
}

#[tokio::test]
async fn a_steady_gait_is_a_fixed_point_of_the_step_map() {
    let s = Server::start().await;
    let request = GaitRequest {
        step_length: Some(0.6),
        speed: Some(0.35),
        ..GaitRequest::default()
    };
    let g = s.api.gait(&request).await.unwrap();
    let (w, th, p) = (g.midstance_speed, g.half_angle, g.push_off);
    let next = model::next_speed(w, th, p).expect("reaches mid-stance");
    assert_relative_eq!(next, w, max_relative = 1e-12);
    // Eqn 13 and the definitions of D, V.
    assert_relative_eq!(p, th.tan() * model::v_minus(w, th), max_relative = 1e-12);
    assert_relative_eq!(g.step_length, 2.0 * th.sin(), max_relative = 1e-14);
    assert_relative_eq!(g.speed, g.step_length / g.step_time, max_relative = 1e-14);
    // T₀ = 2 T½ against Simpson quadrature.
    assert_relative_eq!(
        g.step_time,
        2.0 * model::half_step_time(w, th, 20_000),
        max_relative = 1e-12
    );
    // In a steady gait the collision loss equals the push-off work.
    assert_relative_eq!(
        g.energy.collision_loss,
        g.energy.push_off_work,
        max_relative = 1e-12
    );
}

/// A gait quantity: its name, its value in an answer, and its key in a request.
type Quantity = (
    &'static str,
    fn(&GaitOut) -> f64,
    fn(&mut GaitRequest) -> &mut Option<f64>,
);

/// The seven quantities that name a gait, the three angles first.
fn quantities() -> [Quantity; 7] {
    [
        ("half_angle", |g| g.half_angle, |r| &mut r.half_angle),
        (
            "interleg_angle",
            |g| g.interleg_angle,
            |r| &mut r.interleg_angle,
        ),
        ("step_length", |g| g.step_length, |r| &mut r.step_length),
        (
            "midstance_speed",
            |g| g.midstance_speed,
            |r| &mut r.midstance_speed,
        ),
        ("push_off", |g| g.push_off, |r| &mut r.push_off),
        ("speed", |g| g.speed, |r| &mut r.speed),
        ("step_time", |g| g.step_time, |r| &mut r.step_time),
    ]
}

#[tokio::test]
async fn every_pair_of_quantities_names_the_same_gait() {
    let s = Server::start().await;
    let base = s.api.gait(&by_angle_and_speed(0.3, 0.45)).await.unwrap();
    let keys = quantities();
    let angles = ["half_angle", "interleg_angle", "step_length"];
    let mut checked = 0;
    for (i, (a, get_a, set_a)) in keys.iter().enumerate() {
        for (b, get_b, set_b) in &keys[i + 1..] {
            if angles.contains(a) && angles.contains(b) {
                continue;
            }
            let mut request = GaitRequest::default();
            *set_a(&mut request) = Some(get_a(&base));
            *set_b(&mut request) = Some(get_b(&base));
            let g = s.api.gait(&request).await.unwrap();
            for (_, get, _) in &keys {
                assert_relative_eq!(get(&g), get(&base), max_relative = 1e-10);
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
    let p = problem(s.api.gait(&by_angle_and_speed(0.6, 0.7)).await, 422);
    assert_eq!(p.reason, Some(Reason::TakeoffBeforeHeelStrike));
    assert!(p.ground_force.expect("ground_force").before_heel_strike < 0.0);
    assert!(
        p.failed_margins
            .as_deref()
            .unwrap()
            .contains(&Margin::BeforeHeelStrike)
    );
}

#[tokio::test]
async fn the_feasible_region_is_the_corrected_eqn_14() {
    let s = Server::start().await;
    let w: f64 = 0.5;
    let edge = ((w * w + 2.0) / 3.0).acos();
    let inside = s
        .api
        .gait(&by_angle_and_speed(edge * (1.0 - 1e-6), w))
        .await;
    inside.unwrap();
    let outside = s
        .api
        .gait(&by_angle_and_speed(edge * (1.0 + 1e-6), w))
        .await;
    assert_eq!(
        problem(outside, 422).reason,
        Some(Reason::TakeoffBeforeHeelStrike)
    );
}

#[tokio::test]
async fn si_values_appear_only_when_units_are_given_and_scale_correctly() {
    let s = Server::start().await;
    let bare = GaitRequest {
        step_length: Some(0.7),
        speed: Some(0.4),
        ..GaitRequest::default()
    };
    assert!(s.api.gait(&bare).await.unwrap().si.is_none());
    let (l, g, m) = (0.9_f64, 9.81_f64, 60.0_f64);
    let request = GaitRequest {
        units: Some(UnitsIn {
            leg_length_m: Some(l),
            gravity_mps2: Some(g),
            mass_kg: Some(m),
        }),
        ..bare
    };
    let body = s.api.gait(&request).await.unwrap();
    let si = |key| si(body.si.as_ref(), key);
    assert_relative_eq!(si("step_length_m"), 0.7 * l, max_relative = 1e-14);
    assert_relative_eq!(si("speed_mps"), 0.4 * (g * l).sqrt(), max_relative = 1e-12);
    assert_relative_eq!(
        si("step_time_s"),
        body.step_time * (l / g).sqrt(),
        max_relative = 1e-14
    );
    assert_relative_eq!(
        si("push_off_ns"),
        body.push_off * m * (g * l).sqrt(),
        max_relative = 1e-14
    );
    assert_relative_eq!(
        si("push_off_work_j"),
        body.energy.push_off_work * m * g * l,
        max_relative = 1e-14
    );
}

#[tokio::test]
async fn every_number_of_a_gait_answer_is_finite() {
    let s = Server::start().await;
    for request in [
        by_angle_and_speed(1e-9, 0.5),
        by_angle_and_speed(0.3, 1e-12),
        GaitRequest {
            push_off: Some(1e-9),
            speed: Some(1e-6),
            ..GaitRequest::default()
        },
        GaitRequest {
            human_speed_mps: Some(0.01),
            ..GaitRequest::default()
        },
    ] {
        // A typed answer has every number its type has (a null where a number belongs would
        // not parse); a failure is a 422 problem.
        let json = match s.api.gait(&request).await {
            Ok(g) => serde_json::to_value(&g).unwrap(),
            Err(e) => serde_json::to_value(problem::<GaitOut>(Err(e), 422)).unwrap(),
        };
        let mut nums = Vec::new();
        all_numbers(&json, &mut nums);
        assert!(nums.iter().all(|x| x.is_finite()), "{request:?}: {json}");
    }
}
