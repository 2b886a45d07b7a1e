//! `POST /reachability` and `POST /capture` over HTTP: Fig 5's basin and Fig 6's edge.

use approx::assert_relative_eq;
use compass_gait::gait::Reason;
use compass_gait::wire::{LimitsIn, ReachabilityRequest};

use crate::helpers::{Server, capture, model, problem};

/// Whether one step takes `wi` to `wt`, within `limits`.
fn reach(wi: f64, wt: f64, limits: Option<LimitsIn>) -> ReachabilityRequest {
    ReachabilityRequest {
        from_speed: wi,
        to_speed: wt,
        limits,
        ..ReachabilityRequest::default()
    }
}

#[tokio::test]
async fn every_half_angle_inside_an_interval_reaches_the_target() {
    let s = Server::start().await;
    for (wi, wt) in [(0.3, 0.5), (0.5, 0.3), (0.2, 0.9), (0.6, 0.6), (0.45, 0.46)] {
        let r = s.api.reachability(&reach(wi, wt, None)).await.unwrap();
        assert!(r.reachable, "{wi} → {wt}");
        for i in &r.half_angle_intervals {
            let (lo, hi) = (i.min_half_angle, i.max_half_angle);
            for k in 1..20 {
                let th = lo + (hi - lo) * f64::from(k) / 20.0;
                let p = model::push_off_for(wi, wt, th);
                assert!(p >= -1e-12, "{wi} → {wt} at θ = {th}: P = {p}");
                assert!(model::margin(wi, th) > 0.0 && model::margin(wt, th) > 0.0);
                let next = model::next_speed(wi, th, p).unwrap();
                assert!((next - wt).abs() < 1e-12);
            }
        }
        let c = r.choice.as_ref().expect("choice");
        assert!((model::next_speed(wi, c.half_angle, c.push_off).unwrap() - wt).abs() < 1e-12);
    }
}

#[tokio::test]
async fn slowing_down_hard_is_out_of_reach_by_eqn_3() {
    let s = Server::start().await;
    // The fourth edge of Fig 5: from high speed, the long step needed to slow down leaves the ground.
    let r = s.api.reachability(&reach(0.95, 0.05, None)).await.unwrap();
    assert!(!r.reachable);
    assert_eq!(r.reason, Some(Reason::TakeoffBeforeHeelStrike));
    assert!(r.choice.is_none());
    assert!(r.half_angle_intervals.is_empty());
}

#[tokio::test]
async fn the_basin_edge_for_slowing_down_is_where_the_passive_step_meets_eqn_3() {
    let s = Server::start().await;
    let wt = 0.2;
    // Slowing from wᵢ to wt without push-off needs θ with P(θ) = 0; Eqn 3 bounds θ by
    // 3 cos θ − 2 > wᵢ². The edge wᵢ solves both at once.
    let passive = |wi: f64| model::bisect(|th| model::push_off_for(wi, wt, th), 1e-3, 0.84);
    let edge = model::bisect(|wi| model::margin(wi, passive(wi)), 0.3, 0.95);
    let inside = s.api.reachability(&reach(edge - 1e-6, wt, None)).await;
    assert!(inside.unwrap().reachable);
    let outside = s.api.reachability(&reach(edge + 1e-6, wt, None)).await;
    assert!(!outside.unwrap().reachable);
}

#[tokio::test]
async fn limits_shrink_the_intervals() {
    let s = Server::start().await;
    let free = s.api.reachability(&reach(0.3, 0.5, None)).await.unwrap();
    let cap = LimitsIn {
        max_push_off: Some(0.6),
        max_half_angle: Some(0.5),
        ..LimitsIn::default()
    };
    let capped = s
        .api
        .reachability(&reach(0.3, 0.5, Some(cap)))
        .await
        .unwrap();
    let (f, c) = (
        &free.half_angle_intervals[0],
        &capped.half_angle_intervals[0],
    );
    // Without a cap the band reaches the model's range of P (1e6) towards θ → 0.
    assert_eq!(f.max_push_off, 1e6);
    assert!(f.min_half_angle < 1e-5);
    assert!(c.max_push_off <= 0.6 + 1e-12);
    assert!(c.min_half_angle > 0.0);
    assert!(c.max_half_angle <= 0.5);
    let weak = LimitsIn {
        max_push_off: Some(0.3),
        ..LimitsIn::default()
    };
    let none = s
        .api
        .reachability(&reach(0.3, 0.5, Some(weak)))
        .await
        .unwrap();
    assert_eq!(none.reason, Some(Reason::OutsideLimits));
}

#[tokio::test]
async fn the_capture_step_brings_the_walker_to_rest() {
    let s = Server::start().await;
    for w in [0.05, 0.2, 0.3702, 0.6, 0.78] {
        let c = s.api.capture(&capture(w)).await.unwrap();
        let th = c.half_angle;
        // P = 0 and wᵢ₊₁ = 0: v⁻ cos 2θ = 2 sin(θ/2).
        assert!((model::v_minus(w, th) * (2.0 * th).cos() - 2.0 * (th / 2.0).sin()).abs() < 1e-14);
        assert_relative_eq!(c.step_length, 2.0 * th.sin(), max_relative = 1e-15);
        assert_eq!(c.push_off, 0.0);
    }
}

#[tokio::test]
async fn the_capture_point_stops_existing_above_an_edge_speed() {
    let s = Server::start().await;
    let theta = |w: f64| {
        model::bisect(
            |th| model::v_minus(w, th) * (2.0 * th).cos() - 2.0 * (th / 2.0).sin(),
            1e-9,
            0.78,
        )
    };
    let edge = model::bisect(|w| model::margin(w, theta(w)), 0.5, 0.95);
    assert!((0.78..0.80).contains(&edge), "edge {edge}");
    let below = s.api.capture(&capture(edge - 1e-6)).await;
    below.unwrap();
    for w in [edge + 1e-6, 0.9, 0.99, 1.5] {
        let a = s.api.capture(&capture(w)).await;
        assert_eq!(
            problem(a, 422).reason,
            Some(Reason::TakeoffBeforeHeelStrike),
            "at {w}"
        );
    }
}
