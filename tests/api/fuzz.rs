//! Fuzzing the decoders and, through them, the solver: arbitrary bytes, arbitrary JSON, and
//! near-valid requests (the right keys, any numbers) sent to every endpoint through the real
//! router (`compass_gait::app`, no socket). Whatever comes in: no panic, no 5xx, no NaN or
//! infinity out (serde_json writes a NaN as `null`, so an unexpected `null` is one), every
//! error a complete problem+json, and every success keeps the ground-force margins it claims.
//!
//! `PROPTEST_CASES` sets the cases per test (default 1000; each case is sent to every
//! endpoint).

use std::sync::OnceLock;
use std::time::Duration;

use axum::Router;
use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use proptest::prelude::*;
use proptest::test_runner::{Config as ProptestConfig, TestCaseError};
use serde_json::{Map, Value, json};
use tower::ServiceExt;

const ENDPOINTS: [&str; 4] = ["/gait", "/control", "/reachability", "/capture"];

/// The heavy POST endpoints: plans, tables, simulations.
const WALK_ENDPOINTS: [&str; 3] = ["/control/plan", "/control/table", "/simulate"];

/// Keys that may be `null` in a successful answer (documented as nullable).
const NULLABLE: [&str; 2] = ["max_push_off", "choice"];

/// In plans, tables and simulations also: a table row where no step works has no controls, a
/// walk that did not fall has no `fell`, and so on (each documented as nullable).
const WALK_NULLABLE: [&str; 18] = [
    "max_push_off",
    "choice",
    "target_speed",
    "max_steps",
    "half_angle",
    "interleg_angle",
    "push_off",
    "next_speed",
    "step_length",
    "step_time",
    "first_half_time",
    "push_off_work",
    "collision_loss",
    "min_ground_force",
    "strategy_used",
    "reason",
    "fell",
    "trajectory",
];

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000);
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// One runtime and one service for every case (as in production: one app, many requests).
fn harness() -> &'static (tokio::runtime::Runtime, Router) {
    static HARNESS: OnceLock<(tokio::runtime::Runtime, Router)> = OnceLock::new();
    HARNESS.get_or_init(|| {
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .enable_all()
            .build()
            .expect("runtime");
        let config = compass_gait::config::Config::from_args::<&str>(&[]).expect("config");
        (runtime, compass_gait::app(config))
    })
}

/// Sends `body` to `path` and checks the answer against every promise.
/// Sends `request` through the router (no socket) and returns the status, the content type
/// and the body; a request unanswered within `limit` fails the test.
fn call(request: Request<Body>, limit: Duration) -> (StatusCode, String, axum::body::Bytes) {
    let (runtime, app) = harness();
    runtime.block_on(async {
        let response = tokio::time::timeout(limit, app.clone().oneshot(request))
            .await
            .unwrap_or_else(|_| panic!("no answer within {limit:?}"))
            .expect("infallible");
        let status = response.status();
        let content_type = response
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_owned();
        let bytes = axum::body::to_bytes(response.into_body(), usize::MAX)
            .await
            .expect("body");
        (status, content_type, bytes)
    })
}

/// A JSON `POST path`.
fn json_post(path: &str, body: &Value) -> Request<Body> {
    Request::post(path)
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(serde_json::to_vec(body).expect("serialize")))
        .expect("request")
}

fn post_and_check(path: &str, content_type: &str, body: Vec<u8>) -> Result<(), TestCaseError> {
    let request = Request::post(path)
        .header(header::CONTENT_TYPE, content_type)
        .body(Body::from(body.clone()))
        .expect("request");
    let (status, response_type, bytes) = call(request, Duration::from_secs(10));
    let shown = || {
        format!(
            "{path} {} -> {status} {}",
            String::from_utf8_lossy(&body),
            String::from_utf8_lossy(&bytes)
        )
    };
    prop_assert!(
        [200, 400, 413, 415, 422].contains(&status.as_u16()),
        "{}",
        shown()
    );
    let answer: Value = serde_json::from_slice(&bytes)
        .map_err(|e| TestCaseError::fail(format!("not JSON ({e}): {}", shown())))?;
    if status == StatusCode::OK {
        prop_assert_eq!(&response_type, "application/json", "{}", shown());
        let nullable: &[&str] = if WALK_ENDPOINTS.contains(&path) {
            &WALK_NULLABLE
        } else {
            &NULLABLE
        };
        check_success(&answer, "", nullable)
            .map_err(|e| TestCaseError::fail(format!("{e}: {}", shown())))?;
    } else {
        prop_assert_eq!(&response_type, "application/problem+json", "{}", shown());
        prop_assert_eq!(&answer["status"], status.as_u16(), "{}", shown());
        for key in ["type", "title", "detail"] {
            prop_assert!(answer[key].is_string(), "no {key}: {}", shown());
        }
    }
    Ok(())
}

/// No `null` but where documented (a NaN would serialize as one), and every step or gait that
/// is an answer (not the failed attempt of a problem) has positive ground-force margins.
fn check_success(v: &Value, at: &str, nullable: &[&str]) -> Result<(), String> {
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                let here = format!("{at}/{k}");
                match x {
                    Value::Null if !nullable.contains(&k.as_str()) => {
                        return Err(format!("null at {here}"));
                    }
                    // A batch entry's problem, and a fall, carry the margins that failed.
                    _ if k == "problem" || k == "fell" => {}
                    Value::Object(g) if k == "ground_force" => {
                        for (margin, f) in g {
                            if !f.as_f64().is_some_and(|f| f > 0.0 && f.is_finite()) {
                                return Err(format!("margin {here}/{margin} = {f}"));
                            }
                        }
                    }
                    _ => check_success(x, &here, nullable)?,
                }
            }
            Ok(())
        }
        Value::Array(a) => a
            .iter()
            .enumerate()
            .try_for_each(|(i, x)| check_success(x, &format!("{at}/{i}"), nullable)),
        Value::Number(n) if !n.as_f64().is_some_and(f64::is_finite) => Err(format!("{n} at {at}")),
        _ => Ok(()),
    }
}

// -------------------------------------------------------------------------------------------
// Inputs

/// Numbers where solvers break: zeros, subnormals, the domain edges, huge, negative.
fn number() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        4 => 0.0..1.2f64,
        2 => -2.0..2.0f64,
        2 => any::<f64>().prop_filter("JSON holds finite numbers only", |x| x.is_finite()),
        2 => prop::sample::select(vec![
            0.0,
            -0.0,
            5e-324,
            f64::MIN_POSITIVE,
            1e-300,
            1e-12,
            1e-9,
            0.5,
            1.0,
            2.0,
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::PI,
            0.841_068_670_567_930_3,
            1e6,
            1e6 + 1.0,
            1e12,
            1e300,
            f64::MAX,
            -1.0,
            -f64::MAX,
        ]),
    ]
}

/// A mid-stance speed: mostly where walkers walk, sometimes any number.
fn speed() -> impl Strategy<Value = Value> + Clone {
    prop_oneof![3 => (0.0..1.2f64).prop_map(|x| json!(x)), 1 => json_number()]
}

fn json_number() -> impl Strategy<Value = Value> + Clone {
    prop_oneof![
        4 => number().prop_map(|x| json!(x)),
        1 => any::<i64>().prop_map(|x| json!(x)),
        1 => any::<u64>().prop_map(|x| json!(x)),
    ]
}

/// Every key a request may have, and some it may not.
const KEYS: [&str; 35] = [
    "half_angle",
    "interleg_angle",
    "step_length",
    "midstance_speed",
    "push_off",
    "speed",
    "step_time",
    "human_speed_mps",
    "units",
    "leg_length_m",
    "gravity_mps2",
    "mass_kg",
    "nominal",
    "measured_speed",
    "measured_speeds",
    "target_speed",
    "strategy",
    "objective",
    "limits",
    "max_push_off",
    "min_half_angle",
    "max_half_angle",
    "min_ground_force",
    "from_speed",
    "to_speed",
    "initial_speed",
    "step_count",
    "disturbances",
    "target_changes",
    "trajectory",
    "recovery",
    "max_steps",
    "",
    "sped",
    "a/b~c",
];

/// Any JSON value, keys mostly from the API's own vocabulary.
fn any_json() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        json_number(),
        prop_oneof![
            prop::sample::select(vec![
                "switching",
                "push_off",
                "step_length",
                "optimal",
                "least_work",
                "nearest_nominal"
            ])
            .prop_map(str::to_owned),
            ".{0,12}",
        ]
        .prop_map(Value::String),
    ];
    leaf.prop_recursive(4, 48, 8, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..8).prop_map(Value::Array),
            prop::collection::vec(
                (
                    prop_oneof![
                        prop::sample::select(KEYS.to_vec()).prop_map(str::to_owned),
                        "[a-z_]{1,10}"
                    ],
                    inner
                ),
                0..8
            )
            .prop_map(|kv| Value::Object(kv.into_iter().collect())),
        ]
    })
}

/// An object with each of `keys` present (with a value from `value`) or not.
fn object_of(
    keys: &'static [&'static str],
    value: impl Strategy<Value = Value> + Clone + 'static,
) -> impl Strategy<Value = Value> {
    prop::collection::vec(prop::option::weighted(0.4, value), keys.len()).prop_map(move |vs| {
        let map: Map<String, Value> = keys
            .iter()
            .zip(vs)
            .filter_map(|(k, v)| v.map(|v| ((*k).to_owned(), v)))
            .collect();
        Value::Object(map)
    })
}

const GAIT_KEYS: [&str; 8] = [
    "half_angle",
    "interleg_angle",
    "step_length",
    "midstance_speed",
    "push_off",
    "speed",
    "step_time",
    "human_speed_mps",
];
const UNIT_KEYS: [&str; 3] = ["leg_length_m", "gravity_mps2", "mass_kg"];
const LIMIT_KEYS: [&str; 4] = [
    "max_push_off",
    "min_half_angle",
    "max_half_angle",
    "min_ground_force",
];

/// A gait object: often one that exists, else any mix of its keys.
fn gait() -> impl Strategy<Value = Value> {
    prop_oneof![
        1 => Just(json!({"step_length": 0.73, "speed": 0.41})),
        1 => (0.05..2.5f64).prop_map(|v| json!({"human_speed_mps": v})),
        1 => (0.05..0.8f64, 0.05..0.9f64).prop_map(|(t, w)| json!({"half_angle": t, "midstance_speed": w})),
        3 => two_quantities(),
        2 => object_of(&GAIT_KEYS, json_number()),
    ]
}

/// Two of the seven gait quantities (the form most gaits are named by), any values.
fn two_quantities() -> impl Strategy<Value = Value> {
    (
        prop::sample::subsequence(GAIT_KEYS[..7].to_vec(), 2),
        0.0..1.5f64,
        number(),
        any::<bool>(),
    )
        .prop_map(|(keys, a, b, plausible)| {
            // Mostly plausible values (the solver's interior), sometimes any number.
            let b = if plausible { a.mul_add(0.7, 0.1) } else { b };
            json!({keys[0]: a, keys[1]: b})
        })
}

/// A nominal gait: mostly one that exists.
fn nominal() -> impl Strategy<Value = Value> {
    prop_oneof![
        3 => prop::sample::select(vec![
            json!({"step_length": 0.73, "speed": 0.41}),
            json!({"human_speed_mps": 1.3}),
            json!({"half_angle": 0.3, "midstance_speed": 0.3}),
        ]),
        1 => gait(),
    ]
}

fn strategy() -> impl Strategy<Value = Option<Value>> {
    maybe(
        prop::sample::select(vec![
            "switching",
            "push_off",
            "step_length",
            "optimal",
            "magic",
        ])
        .prop_map(|s| json!(s)),
    )
}

fn maybe(v: impl Strategy<Value = Value>) -> impl Strategy<Value = Option<Value>> {
    prop::option::weighted(0.5, v)
}

/// Sets the keys that are `Some`.
fn with(mut base: Value, extra: Vec<(&str, Option<Value>)>) -> Value {
    if let Value::Object(o) = &mut base {
        for (k, v) in extra {
            if let Some(v) = v {
                o.insert(k.to_owned(), v);
            }
        }
    }
    base
}

fn units() -> impl Strategy<Value = Option<Value>> {
    maybe(object_of(&UNIT_KEYS, json_number()))
}

fn limits() -> impl Strategy<Value = Option<Value>> {
    maybe(object_of(&LIMIT_KEYS, json_number()))
}

/// A request for `path` with the right keys and any numbers.
fn near_valid(path: &'static str) -> BoxedStrategy<Value> {
    match path {
        "/gait" => (gait(), units())
            .prop_map(|(g, u)| with(g, vec![("units", u)]))
            .boxed(),
        "/control" => (
            nominal(),
            prop_oneof![
                speed().prop_map(|w| ("measured_speed", w)),
                prop::collection::vec(speed(), 0..12)
                    .prop_map(|ws| ("measured_speeds", Value::Array(ws))),
            ],
            maybe(json_number()),
            maybe(
                prop::sample::select(vec![
                    "switching",
                    "push_off",
                    "step_length",
                    "optimal",
                    "magic",
                ])
                .prop_map(|s| json!(s)),
            ),
            maybe(
                prop::sample::select(vec!["least_work", "nearest_nominal"]).prop_map(|s| json!(s)),
            ),
            limits(),
            units(),
        )
            .prop_map(
                |(nominal, (key, measured), target, strategy, objective, limits, units)| {
                    with(
                        json!({"nominal": nominal}),
                        vec![
                            (key, Some(measured)),
                            ("target_speed", target),
                            ("strategy", strategy),
                            ("objective", objective),
                            ("limits", limits),
                            ("units", units),
                        ],
                    )
                },
            )
            .boxed(),
        "/reachability" => (speed(), speed(), limits(), units())
            .prop_map(|(a, b, l, u)| {
                with(
                    json!({"from_speed": a, "to_speed": b}),
                    vec![("limits", l), ("units", u)],
                )
            })
            .boxed(),
        "/control/plan" => (
            nominal(),
            speed(),
            maybe(speed()),
            maybe((0u32..40).prop_map(|n| json!(n))),
            limits(),
        )
            .prop_map(|(nominal, w, target, max_steps, limits)| {
                with(
                    json!({"nominal": nominal, "measured_speed": w}),
                    vec![
                        ("target_speed", target),
                        ("max_steps", max_steps),
                        ("limits", limits),
                    ],
                )
            })
            .boxed(),
        "/control/table" => (nominal(), speed(), speed(), 0u32..300, strategy(), limits())
            .prop_map(|(nominal, a, b, count, strategy, limits)| {
                with(
                    json!({"nominal": nominal, "from_speed": a, "to_speed": b, "count": count}),
                    vec![("strategy", strategy), ("limits", limits)],
                )
            })
            .boxed(),
        "/simulate" => (
            nominal(),
            speed(),
            0u32..60,
            strategy(),
            prop::collection::vec((0u32..70, -0.5..0.5f64), 0..4),
            prop::collection::vec((0u32..70, speed()), 0..3),
            maybe(prop_oneof![Just(json!("none")), Just(json!("plan"))]),
            maybe((0.0..0.5f64).prop_map(|dt| json!({"dt": dt}))),
        )
            .prop_map(
                |(nominal, w, n, strategy, pushes, changes, recovery, trajectory)| {
                    let pushes: Vec<Value> = pushes
                        .into_iter()
                        .map(|(k, dw)| json!({"step": k, "delta_speed": dw}))
                        .collect();
                    let changes: Vec<Value> = changes
                        .into_iter()
                        .map(|(k, t)| json!({"step": k, "target_speed": t}))
                        .collect();
                    with(
                        json!({"nominal": nominal, "initial_speed": w, "step_count": n}),
                        vec![
                            ("strategy", strategy),
                            ("disturbances", Some(Value::Array(pushes))),
                            ("target_changes", Some(Value::Array(changes))),
                            ("recovery", recovery),
                            ("trajectory", trajectory),
                        ],
                    )
                },
            )
            .boxed(),
        _ => (speed(), limits(), units())
            .prop_map(|(w, l, u)| with(json!({"speed": w}), vec![("limits", l), ("units", u)]))
            .boxed(),
    }
}

// -------------------------------------------------------------------------------------------
// The fuzz tests

proptest! {
    #![proptest_config(config())]

    #[test]
    fn arbitrary_bytes_are_answered_with_a_problem_never_a_5xx(
        body in prop_oneof![
            prop::collection::vec(any::<u8>(), 0..256),
            // Bytes that start like JSON get further into the decoder.
            prop::collection::vec(prop::sample::select(b"{}[]\",:0123456789.eE+-truefalsnul \\u".to_vec()), 0..128)
                .prop_map(|mut v| { v.insert(0, b'{'); v }),
        ],
    ) {
        for path in ENDPOINTS.iter().chain(&WALK_ENDPOINTS) {
            post_and_check(path, "application/json", body.clone())?;
        }
    }

    #[test]
    fn arbitrary_json_is_answered_with_a_problem_or_a_sound_answer(value in any_json()) {
        let body = serde_json::to_vec(&value).expect("serialize");
        for path in ENDPOINTS.iter().chain(&WALK_ENDPOINTS) {
            post_and_check(path, "application/json", body.clone())?;
        }
    }

    #[test]
    fn near_valid_requests_reach_the_solver_and_get_sound_answers(
        gait in near_valid("/gait"),
        control in near_valid("/control"),
        reach in near_valid("/reachability"),
        capture in near_valid("/capture"),
    ) {
        for (path, body) in [("/gait", gait), ("/control", control), ("/reachability", reach), ("/capture", capture)] {
            post_and_check(path, "application/json", serde_json::to_vec(&body).expect("serialize"))?;
        }
    }

    #[test]
    fn any_content_type_is_answered_without_a_5xx(
        content_type in prop_oneof![
            Just("application/json; charset=utf-8".to_owned()),
            Just("application/problem+json".to_owned()),
            Just("APPLICATION/JSON".to_owned()),
            "[ -~]{0,40}",
        ],
    ) {
        for path in ENDPOINTS {
            post_and_check(path, &content_type, br#"{"speed": 0.5}"#.to_vec())?;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: config().cases / 4 + 1, ..config() })]

    #[test]
    fn near_valid_plans_tables_and_walks_get_sound_answers(
        plan in near_valid("/control/plan"),
        table in near_valid("/control/table"),
        walk in near_valid("/simulate"),
    ) {
        for (path, body) in [("/control/plan", plan), ("/control/table", table), ("/simulate", walk)] {
            post_and_check(path, "application/json", serde_json::to_vec(&body).expect("serialize"))?;
        }
    }

    #[test]
    fn any_figure_query_is_answered_without_a_5xx_and_draws_no_nan(
        figure in prop::sample::select(vec!["feasible-region", "controllers", "basin", "capture"]),
        svg in any::<bool>(),
        query in prop::collection::vec(
            (
                prop::sample::select(vec![
                    "resolution", "min_speed", "max_speed", "min_from_speed", "max_from_speed",
                    "min_to_speed", "max_to_speed", "grid", "half_angle", "step_length", "speed",
                    "midstance_speed", "push_off", "step_time", "human_speed_mps",
                    "leg_length_m", "gravity_mps2", "bogus",
                ]),
                prop_oneof![
                    number().prop_map(|x| x.to_string()),
                    (0u32..400).prop_map(|n| n.to_string()),
                    prop::sample::select(vec!["true", "false", "", "NaN", "inf", "-1", "1e999", "%ZZ", "0x10"])
                        .prop_map(str::to_owned),
                ],
            ),
            0..5,
        ),
    ) {
        let query: Vec<String> = query.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let path = format!("/figures/{figure}{}?{}", if svg { ".svg" } else { "" }, query.join("&"));
        get_and_check(&path)?;
    }
}

/// `GET path`: never a 5xx; a problem+json when not 200; SVG that is SVG and has no NaN.
fn get_and_check(path: &str) -> Result<(), TestCaseError> {
    let request = Request::get(path).body(Body::empty()).expect("request");
    let (status, content_type, bytes) = call(request, Duration::from_secs(30));
    let text = String::from_utf8_lossy(&bytes);
    let shown = || {
        format!(
            "{path} -> {status} {}",
            text.chars().take(400).collect::<String>()
        )
    };
    prop_assert!([200, 400, 422].contains(&status.as_u16()), "{}", shown());
    if status != StatusCode::OK {
        prop_assert_eq!(
            content_type.as_str(),
            "application/problem+json",
            "{}",
            shown()
        );
        let answer: Value = serde_json::from_slice(&bytes)
            .map_err(|e| TestCaseError::fail(format!("not JSON ({e}): {}", shown())))?;
        prop_assert_eq!(&answer["status"], status.as_u16(), "{}", shown());
    } else if path.contains(".svg") {
        prop_assert!(content_type.starts_with("image/svg+xml"), "{}", shown());
        prop_assert!(text.contains("<svg"), "{}", shown());
        prop_assert!(
            !text.contains("NaN") && !text.contains("inf\""),
            "{}",
            shown()
        );
    } else {
        let answer: Result<Value, _> = serde_json::from_slice(&bytes);
        prop_assert!(answer.is_ok(), "{}", shown());
    }
    Ok(())
}

#[test]
fn the_fuzzer_itself_flags_a_nan_written_as_null() {
    // `check_success` must be able to fail: a NaN that serde_json wrote as null.
    let answer = json!({"half_angle": null, "ground_force": {"midstance": 0.5}});
    assert!(check_success(&answer, "", &NULLABLE).is_err());
    let answer = json!({"ground_force": {"midstance": -0.1}});
    assert!(check_success(&answer, "", &NULLABLE).is_err());
    let answer =
        json!({"results": [{"problem": {"ground_force": {"midstance": -0.1}}}], "choice": null});
    assert!(check_success(&answer, "", &NULLABLE).is_ok());
}

#[test]
fn near_valid_requests_often_get_past_validation_to_the_solver() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    for path in ENDPOINTS.into_iter().chain(WALK_ENDPOINTS) {
        let strategy = near_valid(path);
        let (mut solved, mut physical) = (0, 0);
        for _ in 0..300 {
            let body = strategy.new_tree(&mut runner).expect("tree").current();
            let (status, _, bytes) = call(json_post(path, &body), Duration::from_secs(10));
            let answer: Value = serde_json::from_slice(&bytes).unwrap_or(Value::Null);
            if status == StatusCode::OK {
                solved += 1;
            }
            // A physical failure: a 422 problem, or an unreachable pair (a 200 answer).
            if answer["reason"].is_string() {
                physical += 1;
            }
        }
        eprintln!(
            "{path}: of 300 near-valid requests, {solved} answered, {physical} without a physical answer"
        );
        assert!(solved >= 30, "{path}: only {solved} of 300 got an answer");
        assert!(
            physical >= 3,
            "{path}: only {physical} of 300 reached a physical failure"
        );
    }
}

/// Inputs the fuzzer found, kept as regressions.
#[test]
fn the_inputs_the_fuzzer_found_stay_fixed() {
    // A vanishing step time drove θ₀ to 0: speed 0/0, serialized as null.
    for body in [
        json!({"midstance_speed": 0.3380780433808561, "step_time": 5e-324}),
        json!({"push_off": 0.2, "step_time": 5e-324}),
        json!({"speed": 0.4, "step_time": 5e-324}),
    ] {
        post_and_check(
            "/gait",
            "application/json",
            serde_json::to_vec(&body).unwrap(),
        )
        .unwrap_or_else(|e| panic!("{body}: {e}"));
    }
    // A half-angle limit of 5e-324 left an interval whose least push-off overflowed.
    let body =
        json!({"from_speed": 0.0205, "to_speed": 0.678, "limits": {"max_half_angle": 5e-324}});
    post_and_check(
        "/reachability",
        "application/json",
        serde_json::to_vec(&body).unwrap(),
    )
    .unwrap_or_else(|e| panic!("{body}: {e}"));
}

/// Found by schemathesis: serde_json's fast float parsing read 1000000000000.0001 as 1e12
/// (one ulp off), so a value over the documented maximum passed. Numbers are now read as the
/// nearest double (`float_roundtrip`).
#[test]
fn numbers_are_read_as_the_nearest_double_so_bounds_hold_exactly() {
    let (runtime, app) = harness();
    let send = |body: Value| {
        let request = Request::post("/capture")
            .header(header::CONTENT_TYPE, "application/json")
            .body(Body::from(serde_json::to_vec(&body).expect("serialize")))
            .expect("request");
        runtime
            .block_on(app.clone().oneshot(request))
            .expect("infallible")
            .status()
    };
    let over = 1e12_f64.next_up();
    assert_eq!(over.to_string(), "1000000000000.0001");
    assert_eq!(
        send(json!({"speed": 0.5, "units": {"leg_length_m": over}})),
        StatusCode::UNPROCESSABLE_ENTITY
    );
    assert_eq!(
        send(json!({"speed": 0.5, "units": {"leg_length_m": 1e12}})),
        StatusCode::OK
    );
    let parsed: f64 = compass_gait::api::decode::json(b"0.30000000000000004").expect("parse");
    assert_eq!(parsed, 0.1 + 0.2);
}

/// Found by schemathesis: a step index past the spec's int32 (2147483648) was accepted, and
/// so was any step the simulation never takes, silently ignored. Now each must be a step of
/// the simulation.
#[test]
fn a_push_or_target_change_at_a_step_the_walk_never_takes_is_422_with_its_pointer() {
    let body = json!({
        "nominal": {"human_speed_mps": 1.3}, "initial_speed": 0.37, "step_count": 10,
        "disturbances": [{"step": 2, "delta_speed": 0.1}, {"step": 10, "delta_speed": 0.1}],
        "target_changes": [{"step": 2147483648u64, "target_speed": 0.5}],
    });
    let (status, _, bytes) = call(json_post("/simulate", &body), Duration::from_secs(10));
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    let problem: Value = serde_json::from_slice(&bytes).expect("json");
    let pointers: Vec<&str> = problem["errors"]
        .as_array()
        .expect("errors")
        .iter()
        .filter_map(|e| e["pointer"].as_str())
        .collect();
    assert_eq!(
        pointers,
        ["/disturbances/1/step", "/target_changes/0/step"],
        "{problem}"
    );
}
