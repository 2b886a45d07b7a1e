//! N-step plans of least energy (`POST /control/plan` with `horizon`), through the typed
//! client as a planner would call them: each step fed back through the terrain step map written
//! again from MODEL.md, the plan's constraints and books checked from its steps, and the
//! published facts (the nominal gait on level ground, the speed profile around a curb,
//! anticipation cheaper than reaction) asked of the answers.

use approx::assert_relative_eq;
use compass_gait::gait::Reason;
use compass_gait::wire::{
    Compare, GaitRequest, HorizonOut, LimitsIn, PlanObjective, PlanRequest, UnitsIn,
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
    for (extra, pointer) in cases {
        let mut body = json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.37});
        body.as_object_mut()
            .unwrap()
            .extend(extra.as_object().unwrap().clone());
        let a = s.post("/control/plan", &body).await;
        let p = a.problem(422);
        let pointers: Vec<&str> = p["errors"]
            .as_array()
            .map(|e| e.iter().filter_map(|e| e["pointer"].as_str()).collect())
            .unwrap_or_default();
        assert!(pointers.contains(&pointer), "{body}: {p}");
    }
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
