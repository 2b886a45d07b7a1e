//! Terrain over HTTP: slopes in a gait, a step height in the one-step endpoints, a list of
//! heights in simulations and plans; each answer checked against the terrain step map written
//! again from MODEL.md (helpers::model), never against the service's own numbers alone.

use approx::assert_relative_eq;
use compass_gait::gait::{Reason, Strategy};
use compass_gait::wire::{
    CaptureRequest, ControlOut, ControlRequest, CurveQuery, GaitIn, GaitRequest, LimitsIn,
    ReachabilityRequest, SimulateRequest, StepOut, TableRequest, UnitsIn,
};
use serde_json::json;

use crate::helpers::{Server, human, model, problem};

/// A step answer fed back through the terrain step map: it lands where it says, its books
/// balance with the height term, its time, length and rise are the terrain's.
#[track_caller]
pub(crate) fn check_terrain_step(s: &StepOut, h: f64) {
    let (v_minus, v_plus, next) =
        model::terrain_step(s.measured_speed, s.half_angle, s.push_off, h);
    let next = next.expect("the step reaches the next mid-stance");
    assert_relative_eq!(next, s.next_speed, max_relative = 1e-12);
    assert_eq!(s.step_height, Some(h));
    let delta = (h / (2.0 * s.half_angle.sin())).asin();
    assert_relative_eq!(
        s.rise.unwrap(),
        2.0 * s.half_angle.sin() * delta.sin(),
        max_relative = 1e-12,
        epsilon = 1e-15
    );
    assert_relative_eq!(
        s.step_length,
        2.0 * s.half_angle.sin() * delta.cos(),
        max_relative = 1e-12
    );
    let e = &s.energy;
    let gain = e.height_gain.expect("height_gain on terrain");
    assert_relative_eq!(
        gain,
        (s.half_angle - delta).cos() - (s.half_angle + delta).cos(),
        max_relative = 1e-10,
        epsilon = 1e-15
    );
    assert_relative_eq!(
        e.collision_loss,
        0.5 * (v_minus * v_minus + s.push_off * s.push_off - v_plus * v_plus),
        max_relative = 1e-10,
        epsilon = 1e-15
    );
    let books = 0.5 * (s.next_speed.powi(2) - s.measured_speed.powi(2));
    let scale = s.measured_speed.powi(2) + v_minus * v_minus + v_plus * v_plus + s.push_off.powi(2);
    assert!(
        (books - (e.push_off_work - e.collision_loss - gain)).abs() <= 1e-12 * scale,
        "books"
    );
    // The two half-step times, by quadrature at the two stance angles.
    let first = model::half_step_time(s.measured_speed, s.half_angle - delta, 20_000);
    let second = model::half_step_time(s.next_speed, s.half_angle + delta, 20_000);
    assert_relative_eq!(s.first_half_time, first, max_relative = 1e-10);
    assert_relative_eq!(s.second_half_time, second, max_relative = 1e-10);
    // And the margins of Eqns 3 and 7 at the tilted stance angles.
    let gf = &s.ground_force;
    assert_relative_eq!(
        gf.before_heel_strike,
        (s.half_angle - delta).cos() - v_minus * v_minus,
        max_relative = 1e-10,
        epsilon = 1e-14
    );
    assert_relative_eq!(
        gf.after_heel_strike,
        (s.half_angle + delta).cos() - v_plus * v_plus,
        max_relative = 1e-10,
        epsilon = 1e-14
    );
}

fn control(measured: f64, h: f64, strategy: Strategy) -> ControlRequest {
    ControlRequest {
        nominal: human(),
        measured_speed: Some(measured),
        step_height: Some(h),
        strategy,
        ..ControlRequest::default()
    }
}

#[tokio::test]
async fn a_curb_ahead_needs_a_harder_push_and_every_strategy_lands_on_its_target() {
    let s = Server::start().await;
    let level = s
        .step(&ControlRequest {
            nominal: human(),
            measured_speed: Some(0.35),
            strategy: Strategy::PushOff,
            ..ControlRequest::default()
        })
        .await
        .unwrap();
    assert_eq!(
        (level.step_height, level.rise, level.energy.height_gain),
        (None, None, None)
    );
    for h in [0.075, -0.075, 0.02] {
        for strategy in Strategy::ALL {
            let answer = s.api.control(&control(0.35, h, strategy)).await;
            let Ok(ControlOut::Step(step)) = answer else {
                // Step-length control has no answer just above a curb (the gap of the figure).
                assert!(
                    strategy == Strategy::StepLength || strategy == Strategy::Switching,
                    "{strategy:?} {h}: {answer:?}"
                );
                continue;
            };
            check_terrain_step(&step, h);
            assert_relative_eq!(step.next_speed, step.target_speed, max_relative = 1e-12);
        }
    }
    let up = s
        .step(&control(0.35, 0.075, Strategy::PushOff))
        .await
        .unwrap();
    let down = s
        .step(&control(0.35, -0.075, Strategy::PushOff))
        .await
        .unwrap();
    assert!(up.push_off > level.push_off && level.push_off > down.push_off);
}

#[tokio::test]
async fn a_step_height_of_zero_is_level_ground_with_the_terrain_keys_at_zero() {
    let s = Server::start().await;
    let plain = ControlRequest {
        nominal: human(),
        measured_speed: Some(0.45),
        ..ControlRequest::default()
    };
    let level = s.step(&plain).await.unwrap();
    let zero = s
        .step(&ControlRequest {
            step_height: Some(0.0),
            ..plain.clone()
        })
        .await
        .unwrap();
    assert_eq!(
        (zero.step_height, zero.rise, zero.energy.height_gain),
        (Some(0.0), Some(0.0), Some(0.0))
    );
    let strip = |mut x: StepOut| {
        (x.step_height, x.rise, x.energy.height_gain) = (None, None, None);
        x
    };
    assert_eq!(strip(zero), level);
}

#[tokio::test]
async fn a_step_height_in_metres_is_per_leg_length_and_needs_units() {
    let s = Server::start().await;
    let units = UnitsIn {
        leg_length_m: Some(0.9),
        ..UnitsIn::default()
    };
    let metres = s
        .step(&ControlRequest {
            nominal: human(),
            measured_speed: Some(0.35),
            step_height_m: Some(0.075),
            units: Some(units),
            ..ControlRequest::default()
        })
        .await
        .unwrap();
    let per_leg = s
        .step(&ControlRequest {
            nominal: human(),
            measured_speed: Some(0.35),
            step_height: Some(0.075 / 0.9),
            units: Some(units),
            ..ControlRequest::default()
        })
        .await
        .unwrap();
    assert_eq!(metres.push_off, per_leg.push_off);
    let si = metres.si.as_ref().unwrap();
    assert_relative_eq!(
        si.number("step_height_m").unwrap(),
        0.075,
        max_relative = 1e-15
    );
    assert_relative_eq!(si.number("rise_m").unwrap(), 0.075, max_relative = 1e-12);
    let no_units = ControlRequest {
        nominal: human(),
        measured_speed: Some(0.35),
        step_height_m: Some(0.075),
        ..ControlRequest::default()
    };
    assert_eq!(
        problem(s.api.control(&no_units).await, 422).errors[0].pointer,
        "/step_height_m"
    );
    let both = ControlRequest {
        step_height: Some(0.07),
        units: Some(units),
        ..no_units
    };
    assert_eq!(
        problem(s.api.control(&both).await, 422).errors[0].pointer,
        "/step_height_m"
    );
}

#[tokio::test]
async fn a_passive_gait_down_a_slope_is_the_rimless_wheel() {
    let s = Server::start().await;
    for (theta, gamma) in [(0.3_f64, 0.05_f64), (0.2, 0.02), (0.35, 0.1)] {
        let g = s
            .api
            .gait(&GaitRequest {
                half_angle: Some(theta),
                push_off: Some(0.0),
                slope: Some(-gamma),
                ..GaitRequest::default()
            })
            .await
            .unwrap();
        assert_eq!((g.push_off, g.slope), (0.0, Some(-gamma)));
        // Heel-strike alone: v⁺ = v⁻ cos 2θ, and a steady gait gains back v⁺² − v⁻² = 4 sin θ sin γ
        // going down: v⁺² = cot² 2θ · 4 sin θ sin γ (MODEL.md).
        let v_plus_sq = 4.0 * theta.sin() * gamma.sin() / (2.0 * theta).tan().powi(2);
        let (_, v_plus, next) = model::terrain_step(
            g.midstance_speed,
            theta,
            0.0,
            -2.0 * theta.sin() * gamma.sin(),
        );
        assert_relative_eq!(v_plus * v_plus, v_plus_sq, max_relative = 1e-12);
        assert_relative_eq!(next.unwrap(), g.midstance_speed, max_relative = 1e-12);
        assert_relative_eq!(
            g.rise.unwrap(),
            -2.0 * theta.sin() * gamma.sin(),
            max_relative = 1e-12
        );
        assert_relative_eq!(g.energy.push_off_work, 0.0);
        // Down a slope the collision takes exactly what the descent gives.
        assert_relative_eq!(
            g.energy.collision_loss,
            -g.energy.height_gain.unwrap(),
            max_relative = 1e-12
        );
    }
    // No passive gait on level ground.
    let level = GaitRequest {
        half_angle: Some(0.3),
        push_off: Some(0.0),
        ..GaitRequest::default()
    };
    problem(s.api.gait(&level).await, 422);
}

#[tokio::test]
async fn a_steady_gait_on_a_slope_is_a_fixed_point_and_its_routes_agree() {
    let s = Server::start().await;
    for gamma in [0.04, -0.04] {
        let g = s
            .api
            .gait(&GaitRequest {
                half_angle: Some(0.35),
                midstance_speed: Some(0.35),
                slope: Some(gamma),
                ..GaitRequest::default()
            })
            .await
            .unwrap();
        let h = 2.0 * g.half_angle.sin() * gamma.sin();
        let (_, _, next) = model::terrain_step(g.midstance_speed, g.half_angle, g.push_off, h);
        assert_relative_eq!(next.unwrap(), g.midstance_speed, max_relative = 1e-12);
        assert_relative_eq!(
            g.step_length,
            2.0 * g.half_angle.sin() * gamma.cos(),
            max_relative = 1e-14
        );
        assert_relative_eq!(g.speed, g.step_length / g.step_time, max_relative = 1e-14);
        assert_relative_eq!(
            g.energy.cost_of_transport,
            g.energy.push_off_work / g.step_length,
            max_relative = 1e-14
        );
        // Every other pair of its quantities names the same gait.
        /// `step_length`, `midstance_speed`, `speed`, `step_time`.
        type Pair = (Option<f64>, Option<f64>, Option<f64>, Option<f64>);
        let pairs: [Pair; 4] = [
            (Some(g.step_length), None, Some(g.speed), None),
            (None, Some(g.midstance_speed), None, Some(g.step_time)),
            (Some(g.step_length), None, None, Some(g.step_time)),
            (None, Some(g.midstance_speed), Some(g.speed), None),
        ];
        for (step_length, midstance_speed, speed, step_time) in pairs {
            let other = s
                .api
                .gait(&GaitRequest {
                    step_length,
                    midstance_speed,
                    speed,
                    step_time,
                    slope: Some(gamma),
                    ..GaitRequest::default()
                })
                .await
                .unwrap();
            assert_relative_eq!(other.half_angle, g.half_angle, max_relative = 1e-10);
            assert_relative_eq!(other.push_off, g.push_off, max_relative = 1e-10);
        }
    }
    let up = s
        .api
        .gait(&GaitRequest {
            half_angle: Some(0.35),
            midstance_speed: Some(0.35),
            slope: Some(0.04),
            ..GaitRequest::default()
        })
        .await
        .unwrap();
    let level = s
        .api
        .gait(&GaitRequest {
            half_angle: Some(0.35),
            midstance_speed: Some(0.35),
            ..GaitRequest::default()
        })
        .await
        .unwrap();
    assert!(up.push_off > level.push_off, "uphill needs more push-off");
    assert_eq!((level.slope, level.rise), (None, None));
}

#[tokio::test]
async fn reachability_over_a_step_agrees_with_a_dense_scan_of_the_step_map() {
    let s = Server::start().await;
    for (from, to, h) in [(0.35, 0.37, 0.05), (0.5, 0.3, -0.05), (0.3, 0.5, 0.1)] {
        let r = s
            .api
            .reachability(&ReachabilityRequest {
                from_speed: from,
                to_speed: to,
                step_height: Some(h),
                ..ReachabilityRequest::default()
            })
            .await
            .unwrap();
        let inside = |theta: f64| {
            r.half_angle_intervals
                .iter()
                .any(|i| (i.min_half_angle..=i.max_half_angle).contains(&theta))
        };
        let mut checked = 0;
        for k in 1..4000 {
            let theta = 0.841 * f64::from(k) / 4000.0;
            if 2.0 * (theta.sin()).powi(2) <= h.abs() * (1.0 + 1e-9) {
                continue; // too steep for θ: no step at all
            }
            let delta = (h / (2.0 * theta.sin())).asin();
            // The push-off that lands on `to`, from the terrain map.
            let v_minus = (from * from + 2.0 * (1.0 - (theta - delta).cos())).sqrt();
            let v_plus = (to * to + 2.0 * (1.0 - (theta + delta).cos())).sqrt();
            let p = (v_plus - v_minus * (2.0 * theta).cos()) / (2.0 * theta).sin();
            let margins = [
                1.0 - from * from,
                (theta - delta).cos() - v_minus * v_minus,
                (theta + delta).cos() - v_plus * v_plus,
            ];
            let works = p >= 0.0 && margins.iter().all(|&m| m > 1e-9);
            let near_edge = margins.iter().any(|m| m.abs() < 1e-6)
                || p.abs() < 1e-6
                || r.half_angle_intervals.iter().any(|i| {
                    (theta - i.min_half_angle).abs() < 1e-6
                        || (theta - i.max_half_angle).abs() < 1e-6
                });
            if !near_edge {
                assert_eq!(
                    inside(theta),
                    works,
                    "from {from} to {to} over {h}: θ = {theta}, P = {p}, margins {margins:?}"
                );
                checked += 1;
            }
        }
        assert!(checked > 1000, "only {checked} half-angles checked");
        check_terrain_step(r.choice.as_ref().expect("reachable"), h);
    }
}

#[tokio::test]
async fn the_capture_point_on_a_step_up_or_down_brings_the_walker_to_rest() {
    let s = Server::start().await;
    for h in [0.05, -0.05] {
        let c = s
            .api
            .capture(&CaptureRequest {
                speed: 0.4,
                step_height: Some(h),
                ..CaptureRequest::default()
            })
            .await
            .unwrap();
        let (_, v_plus, next) = model::terrain_step(0.4, c.half_angle, 0.0, h);
        let delta = (h / (2.0 * c.half_angle.sin())).asin();
        // Just enough to rise to the new mid-stance and stop there.
        assert_relative_eq!(
            v_plus,
            2.0 * ((c.half_angle + delta) / 2.0).sin(),
            max_relative = 1e-10
        );
        assert!(next.is_none_or(|w| w < 1e-6));
        assert_eq!(c.step_height, Some(h));
    }
    let up = s
        .api
        .capture(&CaptureRequest {
            speed: 0.4,
            step_height: Some(0.05),
            ..CaptureRequest::default()
        })
        .await
        .unwrap();
    let level = s
        .api
        .capture(&CaptureRequest {
            speed: 0.4,
            ..CaptureRequest::default()
        })
        .await
        .unwrap();
    assert!(
        up.half_angle < level.half_angle,
        "a step up stops the walker with a shorter step"
    );
}

#[tokio::test]
async fn a_walk_over_three_steps_up_sees_each_height_and_its_books_balance() {
    let s = Server::start().await;
    let gait = s
        .api
        .gait(&GaitRequest {
            human_speed_mps: Some(1.3),
            ..GaitRequest::default()
        })
        .await
        .unwrap();
    let walk = s
        .api
        .simulate(&SimulateRequest {
            nominal: human(),
            initial_speed: gait.midstance_speed,
            step_count: 6,
            strategy: Strategy::Optimal.into(),
            terrain: Some(vec![0.0, 0.05, 0.05, 0.05]),
            limits: Some(LimitsIn {
                min_ground_force: Some(0.02),
                ..LimitsIn::default()
            }),
            ..SimulateRequest::default()
        })
        .await
        .unwrap();
    assert!(walk.fell.is_none(), "{:?}", walk.fell);
    let heights: Vec<f64> = walk
        .steps
        .iter()
        .map(|s| s.answer.step_height.unwrap())
        .collect();
    assert_eq!(heights, [0.0, 0.05, 0.05, 0.05, 0.0, 0.0]);
    for st in &walk.steps {
        check_terrain_step(&st.answer, st.answer.step_height.unwrap());
    }
    let t = &walk.totals;
    let (w0, w1) = (
        walk.steps[0].answer.measured_speed,
        walk.steps.last().unwrap().answer.next_speed,
    );
    let books = 0.5 * (w1 * w1 - w0 * w0);
    assert_relative_eq!(
        books,
        t.push_off_work - t.collision_loss - t.height_gain.unwrap(),
        epsilon = 1e-12
    );
    assert_relative_eq!(t.height_gain.unwrap(), 0.15, max_relative = 1e-12);
}

#[tokio::test]
async fn a_table_for_a_stair_has_every_row_on_the_stair() {
    let s = Server::start().await;
    let table = s
        .api
        .table(&TableRequest {
            nominal: human(),
            from_speed: 0.2,
            to_speed: 0.6,
            count: 5,
            step_height: Some(0.15),
            strategy: Strategy::Optimal,
            ..TableRequest::default()
        })
        .await
        .unwrap();
    for row in &table.rows {
        assert_eq!(row.step_height, Some(0.15));
        if row.ok {
            assert_relative_eq!(row.rise.flatten().unwrap(), 0.15, max_relative = 1e-12);
        }
    }
    let csv = s
        .api
        .table_csv(&TableRequest {
            nominal: human(),
            from_speed: 0.2,
            to_speed: 0.6,
            count: 5,
            step_height: Some(0.15),
            ..TableRequest::default()
        })
        .await
        .unwrap();
    assert!(csv.starts_with("measured_speed,ok,half_angle,interleg_angle,push_off,next_speed,step_length,step_height,rise,step_time,"), "{csv}");
    assert!(csv.lines().all(|l| l.split(',').count() == 17), "{csv}");
}

#[tokio::test]
async fn hostile_terrain_is_422_with_its_pointer() {
    let s = Server::with_args(&["--body-limit-bytes", "16000000"]).await;
    let nominal = json!({"human_speed_mps": 1.3});
    for (path, body, pointer) in [
        (
            "/control",
            json!({"nominal": nominal, "measured_speed": 0.3, "step_height": 1e308}),
            "/step_height",
        ),
        (
            "/control",
            json!({"nominal": nominal, "measured_speed": 0.3, "step_height": -2}),
            "/step_height",
        ),
        (
            "/reachability",
            json!({"from_speed": 0.3, "to_speed": 0.4, "step_height": "high"}),
            "/step_height",
        ),
        (
            "/capture",
            json!({"speed": 0.3, "step_height": 2.5}),
            "/step_height",
        ),
        (
            "/gait",
            json!({"half_angle": 0.3, "midstance_speed": 0.3, "slope": 1.2}),
            "/slope",
        ),
        (
            "/simulate",
            json!({"nominal": nominal, "initial_speed": 0.37, "step_count": 3, "terrain": [0.0, 1e308]}),
            "/terrain/1",
        ),
        (
            "/simulate",
            json!({"nominal": nominal, "initial_speed": 0.37, "step_count": 3, "terrain": [0.0, 0.0, 0.0, 0.0]}),
            "/terrain",
        ),
        (
            "/control/plan",
            json!({"nominal": nominal, "measured_speed": 0.37, "terrain": [0.1, -3]}),
            "/terrain/1",
        ),
    ] {
        let a = s.post(path, &body).await;
        assert_eq!(
            a.problem(422)["errors"][0]["pointer"],
            pointer,
            "{path} {body}: {}",
            a.text
        );
    }
    // A million heights: refused at its length, not walked.
    let many = vec![0.01; 1_000_000];
    let a = s
        .post(
            "/simulate",
            &json!({"nominal": nominal, "initial_speed": 0.37, "step_count": 10, "terrain": many}),
        )
        .await;
    assert_eq!(
        a.problem(422)["errors"][0]["pointer"],
        "/terrain",
        "{}",
        &a.text[..200]
    );
    // NaN is no JSON number.
    let a = s
        .post_raw(
            "/control",
            "application/json",
            r#"{"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.3, "step_height": NaN}"#,
        )
        .await;
    a.problem(400);
}

#[tokio::test]
async fn a_step_too_steep_for_its_half_angle_is_step_too_steep() {
    let s = Server::start().await;
    // A nominal step of θ₀ ≈ 0.375 cannot go up 0.3: |h| ≥ 2 sin²θ₀ ≈ 0.27.
    let e = s.api.control(&control(0.37, 0.3, Strategy::PushOff)).await;
    let p = problem(e, 422);
    assert_eq!(p.reason, Some(Reason::StepTooSteep), "{p:?}");
    assert_eq!(p.type_, "/problems/step-too-steep");
}

#[tokio::test]
async fn the_figures_take_a_slope_and_a_step_ahead() {
    let s = Server::start().await;
    let down = CurveQuery {
        slope: Some(-0.05),
        resolution: Some(11),
        ..CurveQuery::default()
    };
    let f = s.api.feasible_region(&down).await.unwrap();
    assert_eq!(f.slope, Some(-0.05));
    let lower = f.lower.as_ref().expect("a lower boundary on a slope");
    for (l, u) in lower.iter().zip(&f.boundary) {
        assert!(l.half_angle <= u.half_angle);
    }
    let level = s
        .api
        .feasible_region(&CurveQuery {
            resolution: Some(11),
            ..CurveQuery::default()
        })
        .await
        .unwrap();
    assert_eq!((level.slope.is_none(), level.lower.is_none()), (true, true));
    let curb = CurveQuery {
        step_height: Some(0.075),
        resolution: Some(21),
        ..CurveQuery::default()
    };
    let c = s.api.controllers(&curb).await.unwrap();
    assert_eq!(c.step_height, Some(0.075));
    let flat = s
        .api
        .controllers(&CurveQuery {
            resolution: Some(21),
            ..CurveQuery::default()
        })
        .await
        .unwrap();
    // A curb ahead: push-off control needs a pull only from a higher speed on.
    assert!(c.push_off_control.answers[0].max_speed > flat.push_off_control.answers[0].max_speed);
    let svg = s
        .api
        .figure_svg(compass_gait::gait::figures::Figure::Controllers, &curb)
        .await
        .unwrap();
    assert!(
        svg.contains("step up"),
        "the curb figure shows level ground beside the step"
    );
    for (figure, query) in [
        (
            compass_gait::gait::figures::Figure::Capture,
            CurveQuery {
                slope: Some(0.05),
                ..CurveQuery::default()
            },
        ),
        (
            compass_gait::gait::figures::Figure::FeasibleRegion,
            CurveQuery {
                step_height: Some(0.05),
                ..CurveQuery::default()
            },
        ),
    ] {
        let e = s.api.figure_csv(figure, &query).await;
        assert_eq!(problem(e, 422).errors.len(), 1, "{figure:?}");
    }
    let gait_on_slope = GaitIn {
        human_speed_mps: Some(1.3),
        slope: Some(0.03),
        ..GaitIn::default()
    };
    let up = s
        .step(&ControlRequest {
            nominal: gait_on_slope,
            measured_speed: Some(0.4),
            ..ControlRequest::default()
        })
        .await
        .unwrap();
    // Around a nominal gait on a slope, the step is on the slope.
    let h = 2.0 * up.half_angle.sin() * 0.03f64.sin();
    let (_, _, next) = model::terrain_step(up.measured_speed, up.half_angle, up.push_off, h);
    assert_relative_eq!(next.unwrap(), up.next_speed, max_relative = 1e-12);
}
