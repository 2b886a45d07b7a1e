//! N-step plans of least energy (`POST /control/plan` with `horizon`), through the typed
//! client as a planner would call them: each step fed back through the terrain step map written
//! again from MODEL.md, the plan's constraints and books checked from its steps, and the
//! published facts (the nominal gait on level ground, the speed profile around a curb,
//! anticipation cheaper than reaction) asked of the answers.

use approx::assert_relative_eq;
use compass_gait::gait::Reason;
use compass_gait::wire::{
    Compare, DisturbanceIn, GaitRequest, HorizonOut, LimitsIn, PlanObjective, PlanRequest,
    SimulateRequest, UnitsIn, WalkStrategy,
};
use serde_json::json;

use crate::helpers::{Server, human, problem};
use crate::terrain_http::check_terrain_step;

/// The curb of the README: 7.5 cm (ℓ = 1 m) under the eighth of 15 steps.
const CURB: f64 = 0.075;
const CURB_STEP: usize = 7;
const STEPS: usize = 15;

/// The nominal human gait at 1.3 m/s: (θ₀, w₀, T₀).
async fn nominal(s: &Server) -> (f64, f64, f64) {
    let g = s
        .api
        .gait(&GaitRequest {
            human_speed_mps: Some(1.3),
            ..GaitRequest::default()
        })
        .await
        .expect("the nominal gait");
    (g.half_angle, g.midstance_speed, g.step_time)
}

fn curb() -> Vec<f64> {
    let mut t = vec![0.0; CURB_STEP + 1];
    t[CURB_STEP] = CURB;
    t
}

/// A 15-step plan from the nominal speed with the nominal total time, over `terrain`.
fn request(w0: f64, t0: f64, terrain: Vec<f64>, limits: Option<LimitsIn>) -> PlanRequest {
    PlanRequest {
        nominal: human(),
        measured_speed: w0,
        horizon: Some(STEPS as u32),
        terrain: Some(terrain),
        arrival_time: Some(STEPS as f64 * t0),
        limits,
        ..PlanRequest::default()
    }
}

fn fixed(theta: f64) -> Option<LimitsIn> {
    Some(LimitsIn {
        min_half_angle: Some(theta),
        max_half_angle: Some(theta),
        ..LimitsIn::default()
    })
}

/// What every plan must be: N steps, chained, each a true step of the model on its ground
/// with every margin positive, meeting what was asked; its books are its steps' sums.
#[track_caller]
fn check_plan(p: &HorizonOut, req: &PlanRequest) {
    let n = req.horizon.expect("a horizon") as usize;
    let terrain = req.terrain.clone().unwrap_or_default();
    assert_eq!(p.horizon, n);
    assert_eq!(p.plan.steps.len(), n);
    assert_eq!(p.plan.steps[0].measured_speed, req.measured_speed);
    for (k, step) in p.plan.steps.iter().enumerate() {
        check_terrain_step(step, terrain.get(k).copied().unwrap_or(0.0));
        if let Some(next) = p.plan.steps.get(k + 1) {
            assert_eq!(step.next_speed, next.measured_speed, "step {k} chains");
        }
        let g = &step.ground_force;
        let min = req
            .limits
            .as_ref()
            .and_then(|l| l.min_ground_force)
            .unwrap_or(0.0);
        assert!(
            g.midstance > min && g.before_heel_strike > min && g.after_heel_strike > min,
            "step {k}: {g:?}"
        );
        assert!(step.push_off >= 0.0);
    }
    let last = p.plan.steps.last().expect("steps");
    assert_relative_eq!(last.next_speed, p.target_speed, epsilon = 1e-9);
    let t: f64 = p.plan.steps.iter().map(|s| s.step_time).sum();
    let d: f64 = p.plan.steps.iter().map(|s| s.step_length).sum();
    let work: f64 = p.plan.steps.iter().map(|s| s.energy.push_off_work).sum();
    let rise: f64 = p.plan.steps.iter().map(|s| s.rise.unwrap()).sum();
    assert_relative_eq!(p.plan.totals.time, t, max_relative = 1e-12);
    assert_relative_eq!(p.plan.totals.distance, d, max_relative = 1e-12);
    assert_relative_eq!(p.plan.totals.push_off_work, work, max_relative = 1e-12);
    assert_relative_eq!(p.plan.totals.height_gain.unwrap(), rise, epsilon = 1e-12);
    if let Some(at) = req.arrival_time {
        assert!((t - at).abs() < 1e-9, "arrives at {t}, asked {at}");
        assert!(p.plan.residuals.time.unwrap().abs() < 1e-9);
    }
    if let Some(dist) = req.distance {
        assert!((d - dist).abs() < 1e-9, "covers {d}, asked {dist}");
        assert!(p.plan.residuals.distance.unwrap().abs() < 1e-9);
    }
    assert!(
        p.plan.optimality.kkt_residual < 1e-9,
        "{:?}",
        p.plan.optimality
    );
}

#[tokio::test]
async fn on_level_ground_on_time_the_plan_is_the_nominal_gait() {
    let s = Server::start().await;
    let (theta, w0, t0) = nominal(&s).await;
    for limits in [fixed(theta), None] {
        let mut req = request(w0, t0, Vec::new(), limits);
        if limits.is_none() {
            req.distance = Some(STEPS as f64 * 2.0 * theta.sin());
        }
        let p = s.api.plan_horizon(&req).await.expect("a plan");
        check_plan(&p, &req);
        for step in &p.plan.steps {
            assert_relative_eq!(step.measured_speed, w0, epsilon = 1e-9);
            assert_relative_eq!(step.half_angle, theta, epsilon = 1e-9);
            assert_relative_eq!(step.step_time, t0, epsilon = 1e-9);
        }
        assert_relative_eq!(
            p.plan.cost,
            STEPS as f64 * p.plan.steps[0].energy.push_off_work,
            max_relative = 1e-9
        );
    }
}

#[tokio::test]
async fn over_a_curb_the_walker_speeds_up_before_it_and_anticipating_costs_less_than_reacting() {
    let s = Server::start().await;
    let (theta, w0, t0) = nominal(&s).await;
    let mut req = request(w0, t0, curb(), fixed(theta));
    req.compare = Some(Compare::Reactive);
    let p = s.api.plan_horizon(&req).await.expect("a plan");
    check_plan(&p, &req);
    let w: Vec<f64> = p.plan.steps.iter().map(|s| s.measured_speed).collect();
    // Faster into the curb, every step of the way up to it; slower just after it.
    for k in 3..=CURB_STEP {
        assert!(w[k] > w[k - 1], "speeds up before the curb: {w:?}");
    }
    assert!(w[CURB_STEP] > w0 && w[CURB_STEP + 1] < w0, "{w:?}");
    assert_relative_eq!(p.plan.totals.height_gain.unwrap(), CURB, epsilon = 1e-12);

    // The walker that reacts keeps the nominal step through the curb, then recovers.
    let r = p.reactive.as_ref().expect("the reactive plan");
    assert_eq!(r.nominal_steps, CURB_STEP + 1);
    for step in &r.plan.steps[..CURB_STEP] {
        assert_relative_eq!(step.measured_speed, w0, max_relative = 1e-9);
        assert_relative_eq!(step.half_angle, theta, max_relative = 1e-12);
    }
    let reactive_req = PlanRequest {
        compare: None,
        ..req.clone()
    };
    let rp = HorizonOut {
        plan: r.plan.clone(),
        ..p.clone()
    };
    check_plan(&rp, &reactive_req);
    assert!(
        r.plan.cost > p.plan.cost && r.extra_cost > 0.0,
        "reacting {} against anticipating {}",
        r.plan.cost,
        p.plan.cost
    );
    assert_relative_eq!(
        r.extra_cost,
        r.plan.cost - p.plan.cost,
        max_relative = 1e-12
    );
}

#[tokio::test]
async fn freeing_the_step_length_never_costs_more_than_fixing_it() {
    let s = Server::start().await;
    let (theta, w0, t0) = nominal(&s).await;
    for terrain in [curb(), vec![0.0, 0.0, -0.05, 0.0, 0.04], Vec::new()] {
        let req = request(w0 * 1.1, t0, terrain, fixed(theta));
        let fixed_plan = s.api.plan_horizon(&req).await.expect("fixed");
        check_plan(&fixed_plan, &req);
        let free_req = PlanRequest {
            distance: Some(fixed_plan.plan.totals.distance),
            limits: None,
            ..req
        };
        let free = s.api.plan_horizon(&free_req).await.expect("free");
        check_plan(&free, &free_req);
        assert!(
            free.plan.cost <= fixed_plan.plan.cost * (1.0 + 1e-12),
            "free {} against fixed {}",
            free.plan.cost,
            fixed_plan.plan.cost
        );
        assert!(free.plan.multipliers.distance.is_some());
    }
}

#[tokio::test]
async fn a_cost_of_time_makes_the_walk_faster_and_is_in_the_cost() {
    let s = Server::start().await;
    let (theta, w0, _) = nominal(&s).await;
    let mut times = Vec::new();
    for time_cost in [0.001, 0.01, 0.05] {
        let req = PlanRequest {
            nominal: human(),
            measured_speed: w0,
            horizon: Some(10),
            terrain: Some(curb()),
            objective: Some(PlanObjective::EnergyTime),
            time_cost: Some(time_cost),
            limits: fixed(theta),
            ..PlanRequest::default()
        };
        let p = s.api.plan_horizon(&req).await.expect("a plan");
        check_plan(&p, &req);
        assert_eq!(p.objective, PlanObjective::EnergyTime);
        assert_eq!(p.time_cost, Some(time_cost));
        assert!(p.plan.multipliers.time.is_none());
        assert_relative_eq!(
            p.plan.cost,
            p.plan.totals.push_off_work + time_cost * p.plan.totals.time,
            max_relative = 1e-12
        );
        times.push(p.plan.totals.time);
    }
    assert!(times[0] > times[1] && times[1] > times[2], "{times:?}");
}

#[tokio::test]
async fn a_plan_no_steps_can_make_says_which_constraint_fails() {
    let s = Server::start().await;
    let (theta, w0, t0) = nominal(&s).await;
    // Far too soon for a push-off of at most 0.25, and far too late.
    for (at, max_push_off) in [(5.0 * t0, Some(0.25)), (1e4, None)] {
        let req = PlanRequest {
            arrival_time: Some(at),
            limits: Some(LimitsIn {
                max_push_off,
                ..fixed(theta).unwrap()
            }),
            ..request(w0, t0, curb(), None)
        };
        let p = problem(s.api.plan_horizon(&req).await, 422);
        assert_eq!(p.reason, Some(Reason::ArrivalTimeUnreachable), "{p:?}");
        // The text names the limits that bound the walk.
        if let Some(most) = max_push_off {
            assert!(
                p.detail.contains(&format!("push-off at most {most}")),
                "{}",
                p.detail
            );
        }
        assert!(p.detail.contains("the half-angle fixed at"), "{}", p.detail);
    }
    // A fixed step length covers what it covers.
    let req = PlanRequest {
        distance: Some(3.0),
        ..request(w0, t0, curb(), fixed(theta))
    };
    let p = problem(s.api.plan_horizon(&req).await, 422);
    assert_eq!(p.reason, Some(Reason::DistanceUnreachable), "{p:?}");
    // A curb taller than the step is long.
    let req = request(w0, t0, vec![0.0, 0.9], fixed(theta));
    let p = problem(s.api.plan_horizon(&req).await, 422);
    assert_eq!(p.reason, Some(Reason::StepTooSteep), "{p:?}");
}

#[tokio::test]
async fn a_plan_request_that_mixes_the_two_kinds_is_refused_at_each_word() {
    let s = Server::start().await;
    let cases = [
        (json!({"horizon": 15}), "/distance"),
        (json!({"horizon": 0, "distance": 10.0}), "/horizon"),
        (json!({"horizon": 201, "distance": 10.0}), "/horizon"),
        (
            json!({"horizon": 15, "distance": 10.0, "max_steps": 5}),
            "/max_steps",
        ),
        (json!({"arrival_time": 20.0}), "/arrival_time"),
        (json!({"distance": 20.0}), "/distance"),
        (json!({"compare": "reactive"}), "/compare"),
        (
            json!({"objective": "energy_time", "time_cost": 0.1}),
            "/objective",
        ),
        (
            json!({"horizon": 15, "distance": 10.0, "objective": "energy_time"}),
            "/time_cost",
        ),
        (
            json!({"horizon": 15, "distance": 10.0, "time_cost": 0.1}),
            "/time_cost",
        ),
        (
            json!({"horizon": 15, "distance": 10.0, "objective": "nearest_nominal"}),
            "/objective",
        ),
        (
            json!({"horizon": 2, "distance": 2.0, "terrain": [0, 0, 0.01]}),
            "/terrain",
        ),
        (json!({"horizon": 15, "distance": -1.0}), "/distance"),
        (
            json!({"horizon": 15, "distance": 10.0, "arrival_time": 0.0}),
            "/arrival_time",
        ),
    ];
    let base = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.37});
    refused_at(&s, "/control/plan", &base, &cases).await;
    // The client does not send a fewest-steps request to the plan_horizon method.
    let req = PlanRequest {
        nominal: human(),
        measured_speed: 0.37,
        ..PlanRequest::default()
    };
    assert!(s.api.plan_horizon(&req).await.is_err());
}

#[tokio::test]
async fn with_units_the_plan_has_si_values() {
    let s = Server::start().await;
    let (theta, w0, t0) = nominal(&s).await;
    let req = PlanRequest {
        units: Some(UnitsIn {
            leg_length_m: Some(1.0),
            gravity_mps2: Some(10.0),
            mass_kg: Some(70.0),
        }),
        terrain: None,
        terrain_m: Some(curb()),
        ..request(w0, t0, Vec::new(), fixed(theta))
    };
    let p = s.api.plan_horizon(&req).await.expect("a plan");
    let si = p.si.as_ref().expect("si");
    let t_s = si.number("arrival_time_s").expect("arrival_time_s");
    assert_relative_eq!(t_s, STEPS as f64 * t0 / 10f64.sqrt(), max_relative = 1e-12);
    assert!(si.number("cost_j").expect("cost_j") > 0.0);
    let step = &p.plan.steps[CURB_STEP];
    assert_eq!(step.step_height, Some(CURB));
    assert!(step.si.as_ref().and_then(|s| s.number("rise_m")).is_some());
}

/// The walk of [`STEPS`] steps over the curb by a receding-horizon walker that sees the walk's
/// end, on time (the plan's request, as a simulation).
fn receding_walk(w0: f64, t0: f64, theta: f64) -> SimulateRequest {
    SimulateRequest {
        nominal: human(),
        initial_speed: w0,
        step_count: STEPS as u32,
        strategy: WalkStrategy::Plan,
        horizon: Some(STEPS as u32),
        arrival_time: Some(STEPS as f64 * t0),
        terrain: Some(curb()),
        limits: fixed(theta),
        ..SimulateRequest::default()
    }
}

#[tokio::test]
async fn a_receding_horizon_walk_without_pushes_is_the_plan_step_by_step() {
    let s = Server::start().await;
    let (theta, w0, t0) = nominal(&s).await;
    let plan = s
        .api
        .plan_horizon(&request(w0, t0, curb(), fixed(theta)))
        .await
        .expect("the plan");
    let walk = s
        .api
        .simulate(&receding_walk(w0, t0, theta))
        .await
        .expect("the walk");
    assert!(walk.fell.is_none(), "{:?}", walk.fell);
    assert_eq!(walk.steps.len(), STEPS);
    // Bellman: re-planned at every step from where the last one went, over what is left, the
    // walker takes the steps the first plan had for it.
    for (k, (walked, planned)) in walk.steps.iter().zip(&plan.plan.steps).enumerate() {
        assert!(walked.planned, "step {k} is planned");
        assert_eq!(walked.step, k);
        check_terrain_step(&walked.answer, curb().get(k).copied().unwrap_or(0.0));
        for (got, want) in [
            (walked.answer.measured_speed, planned.measured_speed),
            (walked.answer.push_off, planned.push_off),
            (walked.answer.step_time, planned.step_time),
            (walked.answer.next_speed, planned.next_speed),
        ] {
            assert!(
                (got - want).abs() < 1e-8,
                "step {k}: {got} walked, {want} planned"
            );
        }
    }
    assert!((walk.totals.time - STEPS as f64 * t0).abs() < 1e-9);
    assert!((walk.totals.push_off_work - plan.plan.totals.push_off_work).abs() < 1e-9);
}

#[tokio::test]
async fn a_receding_horizon_walker_pushed_on_the_way_still_arrives_on_time() {
    let s = Server::start().await;
    let (theta, w0, t0) = nominal(&s).await;
    let calm = s.api.simulate(&receding_walk(w0, t0, theta)).await.unwrap();
    for delta_speed in [0.05, -0.05] {
        let req = SimulateRequest {
            disturbances: Some(vec![DisturbanceIn {
                step: 3,
                delta_speed,
            }]),
            ..receding_walk(w0, t0, theta)
        };
        let walk = s.api.simulate(&req).await.expect("the walk");
        assert!(walk.fell.is_none(), "{delta_speed}: {:?}", walk.fell);
        // Up to the push the walker does what it planned; from there it re-plans, and still
        // arrives on time at the target speed.
        for k in 0..3 {
            assert_eq!(walk.steps[k].answer, calm.steps[k].answer, "step {k}");
        }
        let at3 = &walk.steps[3].answer;
        assert_relative_eq!(
            at3.measured_speed,
            calm.steps[3].answer.measured_speed + delta_speed,
            max_relative = 1e-12
        );
        assert!(
            (walk.totals.time - STEPS as f64 * t0).abs() < 1e-9,
            "{delta_speed}"
        );
        let last = &walk.steps[STEPS - 1].answer;
        assert_relative_eq!(last.next_speed, w0, epsilon = 1e-9);
        // Pushed forward it spends less after the push than it would have; pushed back, more.
        let after = |w: &compass_gait::wire::SimulateOut| -> f64 {
            w.steps[3..]
                .iter()
                .map(|s| s.answer.energy.push_off_work)
                .sum()
        };
        if delta_speed > 0.0 {
            assert!(after(&walk) < after(&calm), "{delta_speed}");
        } else {
            assert!(after(&walk) > after(&calm), "{delta_speed}");
        }
    }
    // Pushed back too hard to make up the time within a push-off limit just above what the
    // calm walk needs: it falls, and says why.
    let most = calm
        .steps
        .iter()
        .map(|s| s.answer.push_off)
        .fold(0.0, f64::max);
    let req = SimulateRequest {
        disturbances: Some(vec![DisturbanceIn {
            step: 12,
            delta_speed: -0.2,
        }]),
        limits: Some(LimitsIn {
            max_push_off: Some(1.02 * most),
            ..fixed(theta).unwrap()
        }),
        ..receding_walk(w0, t0, theta)
    };
    let walk = s.api.simulate(&req).await.expect("the walk");
    let fell = walk.fell.expect("a fall");
    assert_eq!(fell.step, 12);
    assert_eq!(fell.reason, Reason::ArrivalTimeUnreachable, "{fell:?}");
}

#[tokio::test]
async fn a_walker_that_looks_a_few_steps_ahead_walks_a_long_way_over_curbs() {
    let s = Server::start().await;
    let (theta, w0, _) = nominal(&s).await;
    // 40 steps, a curb up at step 10 and down at step 25, looking 8 steps ahead with a price
    // on time (no arrival time: it is the walk's, and an 8-step plan does not see the end).
    let mut terrain = vec![0.0; 26];
    terrain[10] = CURB;
    terrain[25] = -CURB;
    let req = SimulateRequest {
        nominal: human(),
        initial_speed: w0,
        step_count: 40,
        strategy: WalkStrategy::Plan,
        horizon: Some(8),
        objective: Some(PlanObjective::EnergyTime),
        time_cost: Some(0.01),
        terrain: Some(terrain.clone()),
        limits: fixed(theta),
        ..SimulateRequest::default()
    };
    let walk = s.api.simulate(&req).await.expect("the walk");
    assert!(walk.fell.is_none(), "{:?}", walk.fell);
    assert_eq!(walk.steps.len(), 40);
    for (k, step) in walk.steps.iter().enumerate() {
        check_terrain_step(&step.answer, terrain.get(k).copied().unwrap_or(0.0));
        assert!(step.planned && step.answer.push_off >= 0.0);
        if let Some(next) = walk.steps.get(k + 1) {
            assert_eq!(step.answer.next_speed, next.answer.measured_speed);
        }
    }
    assert_relative_eq!(walk.totals.height_gain.unwrap(), 0.0, epsilon = 1e-12);
    // The step up is taken faster than the level walk before it.
    let w: Vec<f64> = walk.steps.iter().map(|s| s.answer.measured_speed).collect();
    assert!(w[10] > w[4], "{w:?}");
}

#[tokio::test]
async fn a_receding_horizon_request_is_refused_at_each_word_that_does_not_belong() {
    let s = Server::start().await;
    let cases = [
        (json!({"strategy": "plan"}), "/horizon"),
        (json!({"horizon": 5}), "/horizon"),
        (json!({"arrival_time": 5.0}), "/arrival_time"),
        (json!({"distance": 5.0}), "/distance"),
        (
            json!({"objective": "energy_time", "time_cost": 0.1}),
            "/objective",
        ),
        (
            json!({"strategy": "optimal", "time_cost": 0.1}),
            "/time_cost",
        ),
        (
            json!({"strategy": "plan", "horizon": 5, "recovery": "plan"}),
            "/recovery",
        ),
        (
            json!({"strategy": "plan", "horizon": 5, "objective": "nearest_nominal"}),
            "/objective",
        ),
        (
            json!({"strategy": "plan", "horizon": 5, "objective": "energy_time"}),
            "/time_cost",
        ),
        (json!({"strategy": "plan", "horizon": 0}), "/horizon"),
        (json!({"strategy": "plan", "horizon": 201}), "/horizon"),
        // The walk's arrival time needs plans that see the walk's end.
        (
            json!({"strategy": "plan", "horizon": 5, "arrival_time": 20.0}),
            "/horizon",
        ),
        // A free step length with nothing to stop least work drifting to ever shorter steps.
        (
            json!({"strategy": "plan", "horizon": 10, "limits": {}}),
            "/distance",
        ),
        // A walk of no steps still has its words checked.
        (
            json!({"strategy": "plan", "horizon": 5, "step_count": 0, "arrival_time": -1.0}),
            "/arrival_time",
        ),
        // Σ min(horizon, steps left) over 10000 steps of 200-step plans.
        (
            json!({"strategy": "plan", "horizon": 200, "step_count": 10000}),
            "/horizon",
        ),
    ];
    let base = json!({
        "nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37, "step_count": 10,
        "limits": {"min_half_angle": 0.37, "max_half_angle": 0.37},
    });
    refused_at(&s, "/simulate", &base, &cases).await;
}

#[tokio::test]
async fn the_arrival_time_and_distance_may_be_given_in_seconds_and_metres() {
    let s = Server::start().await;
    let (theta, w0, t0) = nominal(&s).await;
    // ℓ = 0.9 m, g = 9.81 m/s²: a time unit is √(ℓ/g) s, a length unit ℓ m.
    let units = UnitsIn {
        leg_length_m: Some(0.9),
        gravity_mps2: Some(9.81),
        mass_kg: None,
    };
    let second = (0.9f64 / 9.81).sqrt();
    let plain = PlanRequest {
        units: Some(units),
        distance: Some(STEPS as f64 * 2.0 * theta.sin()),
        limits: None,
        ..request(w0, t0, curb(), None)
    };
    let want = s.api.plan_horizon(&plain).await.expect("the plan");
    let si = PlanRequest {
        arrival_time: None,
        distance: None,
        arrival_time_s: plain.arrival_time.map(|t| t * second),
        distance_m: plain.distance.map(|d| d * 0.9),
        ..plain.clone()
    };
    let got = s.api.plan_horizon(&si).await.expect("the plan in SI");
    for (a, b) in got.plan.steps.iter().zip(&want.plan.steps) {
        assert_relative_eq!(a.measured_speed, b.measured_speed, epsilon = 1e-9);
        assert_relative_eq!(a.half_angle, b.half_angle, epsilon = 1e-9);
    }
    assert_relative_eq!(got.plan.cost, want.plan.cost, max_relative = 1e-9);
    assert!(got.plan.residuals.time.unwrap().abs() < 1e-9);
    // The receding-horizon walk takes them too.
    let walk = SimulateRequest {
        units: Some(units),
        arrival_time: None,
        arrival_time_s: Some(STEPS as f64 * t0 * second),
        ..receding_walk(w0, t0, theta)
    };
    let walk = s.api.simulate(&walk).await.expect("the walk");
    assert!(walk.fell.is_none());
    assert!((walk.totals.time - STEPS as f64 * t0).abs() < 1e-9);
    // Both forms, SI without units, a negative time: refused at the SI name.
    let base = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.37, "horizon": 5,
        "limits": {"min_half_angle": 0.37, "max_half_angle": 0.37}});
    let cases = [
        (
            json!({"arrival_time": 9.0, "arrival_time_s": 3.0, "units": {}}),
            "/arrival_time_s",
        ),
        (json!({"arrival_time_s": 3.0}), "/arrival_time_s"),
        (json!({"distance_m": 3.0}), "/distance_m"),
        (
            json!({"arrival_time_s": -3.0, "units": {}}),
            "/arrival_time_s",
        ),
    ];
    refused_at(&s, "/control/plan", &base, &cases).await;
}

#[tokio::test]
async fn the_client_draws_a_plan_and_keeps_the_two_kinds_of_plan_apart() {
    let s = Server::start().await;
    let (theta, w0, t0) = nominal(&s).await;
    let mut req = request(w0, t0, curb(), fixed(theta));
    req.compare = Some(Compare::Reactive);
    let svg = s.api.plan_horizon_svg(&req).await.expect("the picture");
    let doc = roxmltree::Document::parse(&svg).expect("an SVG document");
    let text: String = doc
        .descendants()
        .filter(|n| n.is_text())
        .filter_map(|n| n.text())
        .collect::<Vec<_>>()
        .join(" ");
    // The four panels (speed, push-off, step length, the ground beneath) and both plans.
    for label in [
        "An optimal plan of 15 steps",
        "mid-stance speed w",
        "push-off P",
        "step length D",
        "ground height",
        "anticipating (the optimal plan)",
        "reacting",
    ] {
        assert!(text.contains(label), "{label} not drawn: {text}");
    }
    // Without compare the reacting walker is not drawn.
    req.compare = None;
    let svg = s.api.plan_horizon_svg(&req).await.expect("the picture");
    assert!(!svg.contains("reacting"));
    // Each method refuses the other kind of plan before sending it.
    assert!(matches!(
        s.api.plan(&req).await,
        Err(compass_gait::client::Error::Request(_))
    ));
    req.horizon = None;
    assert!(matches!(
        s.api.plan_horizon_svg(&req).await,
        Err(compass_gait::client::Error::Request(_))
    ));
}

/// Each `(extra, pointer)`: `base` with `extra`'s keys over it, posted to `path`, is a 422 that
/// names `pointer` among its errors.
async fn refused_at(
    s: &Server,
    path: &str,
    base: &serde_json::Value,
    cases: &[(serde_json::Value, &str)],
) {
    for (extra, pointer) in cases {
        let mut body = base.clone();
        body.as_object_mut()
            .unwrap()
            .extend(extra.as_object().unwrap().clone());
        let p = s.post(path, &body).await.problem(422).clone();
        let pointers: Vec<&str> = p["errors"]
            .as_array()
            .map(|e| e.iter().filter_map(|e| e["pointer"].as_str()).collect())
            .unwrap_or_default();
        assert!(pointers.contains(pointer), "{body}: {p}");
    }
}
