//! `POST /control` over HTTP: dead-beat identities, the edges of Fig 3, batches.

use approx::assert_relative_eq;
use compass_gait::gait::{Objective, Reason, Strategy};
use compass_gait::wire::{ControlRequest, GaitIn, GaitRequest, LimitsIn};

use crate::helpers::{Server, human, model, problem};

/// One step from `wi` with `strategy`, around the human gait.
fn at(wi: f64, strategy: Strategy) -> ControlRequest {
    ControlRequest {
        nominal: human(),
        measured_speed: Some(wi),
        strategy,
        ..ControlRequest::default()
    }
}

/// The human gait's (θ₀, w₀, P₀), from the service.
async fn nominal(s: &Server) -> (f64, f64, f64) {
    let request = GaitRequest {
        human_speed_mps: Some(1.3),
        ..GaitRequest::default()
    };
    let g = s.api.gait(&request).await.unwrap();
    (g.half_angle, g.midstance_speed, g.push_off)
}

#[tokio::test]
async fn every_strategy_lands_on_the_target_in_one_step() {
    let s = Server::start().await;
    let (_, w0, _) = nominal(&s).await;
    for strategy in Strategy::ALL {
        for wi in [0.5 * w0, 0.9 * w0, w0, 1.1 * w0, 1.5 * w0] {
            let c = match s.step(&at(wi, strategy)).await {
                Ok(c) => c,
                Err(e) => {
                    // Push-off and step-length control are one-sided; tested below.
                    problem::<()>(Err(e), 422);
                    continue;
                }
            };
            let (th, p) = (c.half_angle, c.push_off);
            let next = model::next_speed(wi, th, p).expect("reaches mid-stance");
            assert!(
                (next - w0).abs() < 1e-12,
                "{} from {wi}: lands at {next}, not {w0}",
                strategy.code()
            );
            assert!((c.next_speed - w0).abs() < 1e-12);
            assert!(p >= 0.0);
            let g = c.ground_force;
            for m in [g.midstance, g.before_heel_strike, g.after_heel_strike] {
                assert!(m > 0.0);
            }
            // Energy books: ½(w'² − w²) = Wₚ − C.
            let e = c.energy;
            let lhs = 0.5 * (next * next - wi * wi);
            assert!((lhs - (e.push_off_work - e.collision_loss)).abs() < 1e-12);
            assert_relative_eq!(e.push_off_work, 0.5 * p * p, max_relative = 1e-14);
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
    let below = s.step(&at(edge * (1.0 - 1e-6), Strategy::PushOff)).await;
    assert!(below.unwrap().push_off < 1e-5);
    let above = s.step(&at(edge * (1.0 + 1e-6), Strategy::PushOff)).await;
    let p = problem(above, 422);
    assert_eq!(p.reason, Some(Reason::NegativePushOff));
    assert!(p.attempt.expect("attempt").push_off < 0.0);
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
    let at = |wi: f64| at(wi, Strategy::Switching);
    let below = s.step(&at(edge - 1e-6)).await.unwrap();
    assert_eq!(below.strategy_used, Strategy::StepLength);
    assert_relative_eq!(below.half_angle, root(edge - 1e-6), max_relative = 1e-9);
    for wi in [edge + 1e-6, 0.85, 0.95, 0.999] {
        let a = s.step(&at(wi)).await;
        assert_eq!(
            problem(a, 422).reason,
            Some(Reason::TakeoffBeforeHeelStrike),
            "at {wi}"
        );
    }
    // Below the target it is push-off control, and it has an answer all the way down.
    for wi in [0.01, 0.1, 0.5 * w0, w0 - 1e-9] {
        let a = s.step(&at(wi)).await.unwrap();
        assert_eq!(a.strategy_used, Strategy::PushOff, "at {wi}");
        assert_relative_eq!(a.half_angle, th0, max_relative = 1e-15);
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
        problem(s.step(&at(wi, Strategy::Switching)).await, 422);
        for objective in Objective::ALL {
            let request = ControlRequest {
                objective,
                ..at(wi, Strategy::Optimal)
            };
            let o = s.step(&request).await.unwrap();
            assert!((o.next_speed - w0).abs() < 1e-12, "at {wi}");
        }
    }
    let beyond = s.step(&at(optimal_edge + 1e-6, Strategy::Optimal)).await;
    assert_eq!(
        problem(beyond, 422).reason,
        Some(Reason::TakeoffBeforeHeelStrike)
    );
}

#[tokio::test]
async fn step_length_control_reports_its_other_root() {
    let s = Server::start().await;
    let (_, w0, _) = nominal(&s).await;
    let c = s.step(&at(0.999 * w0, Strategy::StepLength)).await.unwrap();
    let others = &c.other_roots;
    assert_eq!(others.len(), 1);
    let tiny = others[0].half_angle;
    assert!(tiny < 0.05 && tiny > 0.0, "tiny root {tiny}");
    assert!(c.half_angle > 0.3);
}

#[tokio::test]
async fn a_target_other_than_the_nominal_switches_gaits() {
    let s = Server::start().await;
    let request = ControlRequest {
        target_speed: Some(0.5),
        ..at(0.3, Strategy::Optimal)
    };
    let a = s.step(&request).await.unwrap();
    assert!((a.next_speed - 0.5).abs() < 1e-12);
    assert_eq!(a.target_speed, 0.5);
}

#[tokio::test]
async fn limits_bind_every_strategy() {
    let s = Server::start().await;
    let (_, w0, _) = nominal(&s).await;
    let limited = |wi: f64, strategy: Strategy, limits: LimitsIn| ControlRequest {
        limits: Some(limits),
        ..at(wi, strategy)
    };
    // Push-off control from 0.5 w₀ needs about 0.35: capped at 0.2 it is outside the limits.
    let cap = LimitsIn {
        max_push_off: Some(0.2),
        ..LimitsIn::default()
    };
    let a = s.step(&limited(0.5 * w0, Strategy::PushOff, cap)).await;
    assert_eq!(problem(a, 422).reason, Some(Reason::OutsideLimits));
    // The optimal controller within the same cap: a shorter step, push-off at most 0.2.
    let cap = LimitsIn {
        max_push_off: Some(0.25),
        min_ground_force: Some(0.1),
        ..LimitsIn::default()
    };
    let c = s
        .step(&limited(0.8 * w0, Strategy::Optimal, cap))
        .await
        .unwrap();
    assert!(c.push_off <= 0.25 + 1e-15);
    let g = c.ground_force;
    for m in [g.midstance, g.before_heel_strike, g.after_heel_strike] {
        assert!(m >= 0.1 - 1e-12);
    }
    let angles = LimitsIn {
        min_half_angle: Some(0.4),
        max_half_angle: Some(0.45),
        ..LimitsIn::default()
    };
    let m = s
        .step(&limited(0.8 * w0, Strategy::Optimal, angles))
        .await
        .unwrap();
    let th = m.half_angle;
    assert!((0.4..=0.45).contains(&th));
}

#[tokio::test]
async fn a_batch_answers_each_speed_in_order() {
    let s = Server::start().await;
    let speeds = [0.2, -1.0, 0.3, 0.95];
    let request = ControlRequest {
        nominal: human(),
        measured_speeds: Some(speeds.to_vec()),
        strategy: Strategy::PushOff,
        ..ControlRequest::default()
    };
    let results = s.batch(&request).await.unwrap();
    assert_eq!(results.len(), speeds.len());
    assert_eq!(results[0].step.as_ref().unwrap().measured_speed, 0.2);
    assert_eq!(
        results[1].problem.as_ref().unwrap().errors[0].pointer,
        "/measured_speeds/1"
    );
    assert_eq!(results[2].step.as_ref().unwrap().measured_speed, 0.3);
    assert!(results[3].problem.as_ref().unwrap().reason.is_some());
    for r in &results {
        assert!(r.step.is_some() != r.problem.is_some());
    }
}

#[tokio::test]
async fn a_batch_longer_than_the_limit_is_422() {
    let s = Server::with_args(&["--max-batch", "8"]).await;
    let batch = |n: usize| ControlRequest {
        nominal: human(),
        measured_speeds: Some(vec![0.3; n]),
        ..ControlRequest::default()
    };
    let a = s.batch(&batch(9)).await;
    assert_eq!(problem(a, 422).errors[0].pointer, "/measured_speeds");
    let ok = s.batch(&batch(8)).await.unwrap();
    assert_eq!(ok.len(), 8);
}

#[tokio::test]
async fn an_infeasible_nominal_gait_is_named_in_the_problem() {
    let s = Server::start().await;
    let request = ControlRequest {
        nominal: GaitIn {
            half_angle: Some(0.8),
            midstance_speed: Some(0.9),
            ..GaitIn::default()
        },
        measured_speed: Some(0.3),
        ..ControlRequest::default()
    };
    let p = problem(s.step(&request).await, 422);
    assert_eq!(p.reason, Some(Reason::TakeoffBeforeHeelStrike));
    assert!(p.detail.starts_with("/nominal"));
}
