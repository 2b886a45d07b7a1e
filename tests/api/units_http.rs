//! `units` in any request: every answer that carries a dimensional quantity carries it in SI
//! too, and each SI value is the non-dimensional one times its scale.

use compass_gait::client::Client;
use compass_gait::gait::Strategy;
use compass_gait::wire::{
    CaptureRequest, ControlRequest, DisturbanceIn, GaitRequest, LimitsIn, PlanRequest,
    ReachabilityRequest, SimulateRequest, TableRequest, TrajectoryIn, UnitsIn,
};
use serde_json::{Map, Value};

use crate::helpers::{Server, human};

/// ℓ, g, M of every request here (none of them 1, so a missing scale shows).
const L: f64 = 0.9;
const G: f64 = 9.81;
const M: f64 = 70.0;

fn units() -> Option<UnitsIn> {
    Some(UnitsIn {
        leg_length_m: Some(L),
        gravity_mps2: Some(G),
        mass_kg: Some(M),
    })
}

/// The keys that have a dimension, and so an SI twin wherever they appear.
const DIMENSIONAL: [&str; 31] = [
    "measured_speed",
    "target_speed",
    "next_speed",
    "midstance_speed",
    "speed",
    "from_speed",
    "to_speed",
    "final_speed",
    "delta_speed",
    "step_length",
    "distance",
    "push_off",
    "min_push_off",
    "max_push_off",
    "step_time",
    "first_half_time",
    "second_half_time",
    "time",
    "dt",
    "push_off_work",
    "collision_loss",
    "disturbance_work",
    "min_ground_force",
    "t",
    "x",
    "y",
    "feet",
    "step_height",
    "rise",
    "height_gain",
    "foot_heights",
];

/// The scale of an SI suffix, and the base key it belongs to.
fn scale_of(key: &str) -> Option<(&str, f64)> {
    let v = (G * L).sqrt();
    [
        ("_mps", v),
        ("_ns", M * v),
        ("_j", M * G * L),
        ("_n", M * G),
        ("_m", L),
        ("_s", (L / G).sqrt()),
    ]
    .into_iter()
    .find_map(|(suffix, scale)| key.strip_suffix(suffix).map(|base| (base, scale)))
}

fn close(si: f64, base: f64, scale: f64, at: &str) {
    let want = base * scale;
    assert!(
        (si - want).abs() <= 1e-12 * want.abs().max(1e-300),
        "{at}: SI {si} but {base} × {scale} = {want}"
    );
}

/// Checks one SI value against the base value it scales.
fn check_pair(si: &Value, base: &Value, scale: f64, at: &str) {
    match (si, base) {
        (Value::Number(a), Value::Number(b)) => {
            close(a.as_f64().unwrap(), b.as_f64().unwrap(), scale, at);
        }
        (Value::Null, Value::Null) => {}
        (Value::Array(a), Value::Array(b)) => {
            assert_eq!(a.len(), b.len(), "{at}");
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                check_pair(x, y, scale, &format!("{at}/{i}"));
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            // ground_force_n: each margin as a force.
            for (k, x) in a {
                let base_key = k.strip_suffix("_n").unwrap_or(k);
                check_pair(x, &b[base_key], scale, &format!("{at}/{k}"));
            }
        }
        _ => panic!("{at}: SI {si} against {base}"),
    }
}

/// Where a base key lives: in the object, or in its `energy`.
fn base_value<'a>(obj: &'a Map<String, Value>, key: &str) -> Option<&'a Value> {
    obj.get(key)
        .or_else(|| obj.get("energy").and_then(|e| e.get(key)))
}

/// Walks the whole answer: every object with a dimensional key has an `si` whose values are
/// its values scaled, and a twin for each dimensional key. Returns how many `si` were checked.
fn check_si(v: &Value, at: &str) -> usize {
    let mut checked = 0;
    match v {
        Value::Object(obj) => {
            let dimensional: Vec<&String> = obj
                .keys()
                .filter(|k| DIMENSIONAL.contains(&k.as_str()))
                .collect();
            if let Some(Value::Object(si)) = obj.get("si") {
                for (k, x) in si {
                    if ["leg_length_m", "gravity_mps2", "mass_kg"].contains(&k.as_str()) {
                        continue;
                    }
                    let (base_key, scale) =
                        scale_of(k).unwrap_or_else(|| panic!("{at}/si/{k}: no unit suffix"));
                    let base_key = if base_key == "ground_force" {
                        "ground_force"
                    } else {
                        base_key
                    };
                    let base = base_value(obj, base_key)
                        .unwrap_or_else(|| panic!("{at}/si/{k}: no {base_key} beside it"));
                    check_pair(x, base, scale, &format!("{at}/si/{k}"));
                }
                if obj.get("ground_force").is_some_and(Value::is_object) {
                    assert!(
                        si.contains_key("ground_force_n"),
                        "{at}: ground_force has no SI twin"
                    );
                }
                for k in &dimensional {
                    assert!(
                        si.keys()
                            .any(|s| scale_of(s).is_some_and(|(b, _)| b == k.as_str())),
                        "{at}: {k} has no SI twin in {}",
                        Value::Object(si.clone())
                    );
                }
                checked += 1;
            } else {
                assert!(
                    dimensional.is_empty(),
                    "{at}: {dimensional:?} but no si in {v}"
                );
            }
            for (k, x) in obj {
                // A problem's `attempt` (the controls tried) is a diagnosis, not an answer.
                if !["si", "energy", "ground_force", "attempt"].contains(&k.as_str()) {
                    checked += check_si(x, &format!("{at}/{k}"));
                }
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                checked += check_si(x, &format!("{at}/{i}"));
            }
        }
        _ => {}
    }
    checked
}

/// A request to one endpoint, typed.
#[derive(Debug, Clone)]
enum Call {
    Gait(GaitRequest),
    Control(ControlRequest),
    Plan(PlanRequest),
    Table(TableRequest),
    Reachability(ReachabilityRequest),
    Capture(CaptureRequest),
    Simulate(SimulateRequest),
}

impl Call {
    fn path(&self) -> &'static str {
        match self {
            Call::Gait(_) => "/gait",
            Call::Control(_) => "/control",
            Call::Plan(_) => "/control/plan",
            Call::Table(_) => "/control/table",
            Call::Reachability(_) => "/reachability",
            Call::Capture(_) => "/capture",
            Call::Simulate(_) => "/simulate",
        }
    }

    /// The same request without units.
    fn without_units(&self) -> Call {
        let mut call = self.clone();
        match &mut call {
            Call::Gait(r) => r.units = None,
            Call::Control(r) => r.units = None,
            Call::Plan(r) => r.units = None,
            Call::Table(r) => r.units = None,
            Call::Reachability(r) => r.units = None,
            Call::Capture(r) => r.units = None,
            Call::Simulate(r) => r.units = None,
        }
        call
    }

    /// The request's JSON body.
    fn body(&self) -> Value {
        match self {
            Call::Gait(r) => serde_json::to_value(r),
            Call::Control(r) => serde_json::to_value(r),
            Call::Plan(r) => serde_json::to_value(r),
            Call::Table(r) => serde_json::to_value(r),
            Call::Reachability(r) => serde_json::to_value(r),
            Call::Capture(r) => serde_json::to_value(r),
            Call::Simulate(r) => serde_json::to_value(r),
        }
        .unwrap()
    }

    /// The typed answer through the client, written back as JSON.
    async fn answer(&self, api: &Client) -> Value {
        let path = self.path();
        let answer = match self {
            Call::Gait(r) => api.gait(r).await.map(serde_json::to_value),
            Call::Control(r) => api.control(r).await.map(serde_json::to_value),
            Call::Plan(r) => api.plan(r).await.map(serde_json::to_value),
            Call::Table(r) => api.table(r).await.map(serde_json::to_value),
            Call::Reachability(r) => api.reachability(r).await.map(serde_json::to_value),
            Call::Capture(r) => api.capture(r).await.map(serde_json::to_value),
            Call::Simulate(r) => api.simulate(r).await.map(serde_json::to_value),
        };
        answer.unwrap_or_else(|e| panic!("{path}: {e:?}")).unwrap()
    }
}

#[tokio::test]
async fn every_answer_with_units_carries_every_quantity_in_si() {
    let s = Server::start().await;
    let u = units();
    let cases = [
        Call::Gait(GaitRequest {
            step_length: Some(0.73),
            speed: Some(0.41),
            units: u,
            ..GaitRequest::default()
        }),
        Call::Control(ControlRequest {
            nominal: human(),
            measured_speed: Some(0.45),
            units: u,
            ..ControlRequest::default()
        }),
        Call::Control(ControlRequest {
            nominal: human(),
            measured_speeds: Some(vec![0.2, 0.45, 0.95]),
            strategy: Strategy::Optimal,
            units: u,
            ..ControlRequest::default()
        }),
        Call::Plan(PlanRequest {
            nominal: human(),
            measured_speed: 0.9,
            units: u,
            ..PlanRequest::default()
        }),
        Call::Plan(PlanRequest {
            nominal: human(),
            measured_speed: 0.05,
            max_steps: Some(2),
            limits: Some(LimitsIn {
                max_push_off: Some(0.05),
                ..LimitsIn::default()
            }),
            units: u,
            ..PlanRequest::default()
        }),
        Call::Table(TableRequest {
            nominal: human(),
            from_speed: 0.1,
            to_speed: 0.95,
            count: 12,
            units: u,
            ..TableRequest::default()
        }),
        Call::Reachability(ReachabilityRequest {
            from_speed: 0.3,
            to_speed: 0.5,
            units: u,
            ..ReachabilityRequest::default()
        }),
        Call::Reachability(ReachabilityRequest {
            from_speed: 0.95,
            to_speed: 0.1,
            units: u,
            ..ReachabilityRequest::default()
        }),
        Call::Capture(CaptureRequest {
            speed: 0.5,
            units: u,
            ..CaptureRequest::default()
        }),
        Call::Simulate(SimulateRequest {
            nominal: human(),
            initial_speed: 0.37,
            step_count: 4,
            disturbances: Some(vec![DisturbanceIn {
                step: 1,
                delta_speed: 0.1,
            }]),
            trajectory: Some(TrajectoryIn { dt: 0.2 }),
            units: u,
            ..SimulateRequest::default()
        }),
        Call::Simulate(SimulateRequest {
            nominal: human(),
            initial_speed: 0.37,
            step_count: 4,
            disturbances: Some(vec![DisturbanceIn {
                step: 2,
                delta_speed: 0.6,
            }]),
            units: u,
            ..SimulateRequest::default()
        }),
        // Terrain: a gait on a slope, a curb ahead, a stair table, a walk over steps, a plan
        // over a curb; their steps' heights, rises and height gains have SI twins too.
        Call::Gait(GaitRequest {
            half_angle: Some(0.3),
            push_off: Some(0.0),
            slope: Some(-0.05),
            units: u,
            ..GaitRequest::default()
        }),
        Call::Control(ControlRequest {
            nominal: human(),
            measured_speed: Some(0.35),
            step_height: Some(0.075),
            strategy: Strategy::Optimal,
            units: u,
            ..ControlRequest::default()
        }),
        Call::Capture(CaptureRequest {
            speed: 0.4,
            step_height: Some(-0.05),
            units: u,
            ..CaptureRequest::default()
        }),
        Call::Reachability(ReachabilityRequest {
            from_speed: 0.35,
            to_speed: 0.37,
            step_height: Some(0.05),
            units: u,
            ..ReachabilityRequest::default()
        }),
        Call::Table(TableRequest {
            nominal: human(),
            from_speed: 0.1,
            to_speed: 0.95,
            count: 12,
            step_height: Some(0.1),
            units: u,
            ..TableRequest::default()
        }),
        Call::Simulate(SimulateRequest {
            nominal: human(),
            initial_speed: 0.37,
            step_count: 5,
            strategy: Strategy::Optimal.into(),
            terrain: Some(vec![0.0, 0.05, 0.05]),
            trajectory: Some(TrajectoryIn { dt: 0.2 }),
            units: u,
            ..SimulateRequest::default()
        }),
        Call::Plan(PlanRequest {
            nominal: human(),
            measured_speed: 0.37,
            terrain: Some(vec![0.075]),
            units: u,
            ..PlanRequest::default()
        }),
    ];
    for call in cases {
        let path = call.path();
        // The typed answer, written back as JSON: the walk checks the client's round trip too.
        let v = call.answer(&s.api).await;
        let n = check_si(&v, path);
        assert!(n > 0, "{path}: no si at all in {v}");
        // Without units, no si anywhere: in the bytes the server sends (a typed answer could
        // not tell an `"si": null` from none).
        let b = s.post(path, &call.without_units().body()).await;
        assert!(!b.text.contains("\"si\""), "{path}: {}", b.text);
    }
}

#[tokio::test]
async fn a_csv_table_with_units_has_si_columns_that_scale_its_own() {
    let s = Server::start().await;
    let request = TableRequest {
        nominal: human(),
        from_speed: 0.1,
        to_speed: 0.95,
        count: 12,
        units: units(),
        ..TableRequest::default()
    };
    let text = s.api.table_csv(&request).await.unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let mut failures = 0;
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), header.len(), "{line}");
        for (i, h) in header.iter().enumerate() {
            let Some((base, scale)) = scale_of(h) else {
                continue;
            };
            let (si, plain) = (cells[i], cells[col(base)]);
            if plain.is_empty() {
                assert!(si.is_empty(), "{h}: {line}");
                failures += 1;
                continue;
            }
            close(si.parse().unwrap(), plain.parse().unwrap(), scale, h);
        }
    }
    // The table crosses the switching controller's high-speed gap: some rows have no step.
    assert!(failures > 0, "{text}");
}
