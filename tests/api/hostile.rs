//! Bad input as a hostile client sends it: every answer is a 4xx problem+json, never a 5xx.

use serde_json::{Value, json};
use tokio::io::{AsyncReadExt, AsyncWriteExt};

use crate::helpers::{Server, all_numbers};

const ENDPOINTS: [&str; 4] = ["/gait", "/control", "/reachability", "/capture"];

#[tokio::test]
async fn malformed_json_is_400_with_a_pointer() {
    let s = Server::start().await;
    for path in ENDPOINTS {
        for body in [
            "",
            "{",
            "{\"speed\": }",
            "[1, 2",
            "{\"a\": 1} trailing",
            "nul",
            "{'a': 1}",
        ] {
            let a = s.post_raw(path, "application/json", body.to_owned()).await;
            let p = a.problem(400);
            assert!(
                p["errors"][0]["pointer"].is_string(),
                "{path} {body}: {}",
                a.text
            );
        }
    }
}

#[tokio::test]
async fn a_body_that_is_not_json_is_415() {
    let s = Server::start().await;
    for ct in [
        "text/plain",
        "application/x-www-form-urlencoded",
        "application/xml",
    ] {
        let a = s
            .post_raw("/gait", ct, r#"{"step_length": 0.7, "speed": 0.4}"#)
            .await;
        a.problem(415);
    }
    let a = s
        .client
        .post(format!("{}/gait", s.base))
        .body("{}")
        .send()
        .await
        .unwrap();
    assert_eq!(a.status(), 415);
}

#[tokio::test]
async fn a_body_with_a_content_coding_is_415_not_400() {
    // Before: `Content-Encoding: gzip` on a JSON body was read as JSON and answered 400.
    let s = Server::start().await;
    let gait = r#"{"step_length": 0.7, "speed": 0.4}"#;
    let sent = |encoding: &'static str, path: &'static str| {
        s.client
            .post(format!("{}{path}", s.base))
            .header("content-type", "application/json")
            .header("content-encoding", encoding)
            .body(gait)
            .send()
    };
    for encoding in ["gzip", "br", "deflate", "identity, gzip", "x-custom"] {
        for path in ["/gait", "/simulate"] {
            let r = sent(encoding, path).await.expect("request");
            assert_eq!(r.status(), 415, "{encoding} on {path}");
            assert_eq!(r.headers()["accept-encoding"], "identity");
            assert_eq!(r.headers()["content-type"], "application/problem+json");
            let p: Value = r.json().await.expect("json");
            assert_eq!(p["type"], "/problems/unsupported-content-encoding", "{p}");
            assert_eq!(p["status"], 415);
        }
    }
    // `identity` is no coding at all: the body is read as ever.
    for encoding in ["identity", "IDENTITY", "identity, identity"] {
        let r = sent(encoding, "/gait").await.expect("request");
        assert_eq!(r.status(), 200, "{encoding}");
    }
}

#[tokio::test]
async fn unknown_keys_are_rejected_with_the_key_as_pointer() {
    let s = Server::start().await;
    let cases = [
        (
            "/gait",
            json!({"step_length": 0.7, "speed": 0.4, "sped": 1}),
        ),
        (
            "/control",
            json!({"nominal": {"step_length": 0.7, "speed": 0.4, "x": 1}, "measured_speed": 0.3}),
        ),
        (
            "/reachability",
            json!({"from_speed": 0.3, "to_speed": 0.4, "limits": {"max_pushoff": 1}}),
        ),
        ("/capture", json!({"speed": 0.3, "units": {"g": 10}})),
    ];
    let pointers = ["/sped", "/nominal/x", "/limits/max_pushoff", "/units/g"];
    for ((path, body), pointer) in cases.iter().zip(pointers) {
        let a = s.post(path, body).await;
        assert_eq!(a.problem(422)["errors"][0]["pointer"], pointer, "{path}");
    }
}

#[tokio::test]
async fn wrong_types_and_missing_keys_point_at_the_value() {
    let s = Server::start().await;
    let cases = [
        (
            "/gait",
            json!({"step_length": "0.7", "speed": 0.4}),
            "/step_length",
        ),
        ("/gait", json!({"step_length": null, "speed": 0.4}), ""),
        (
            "/control",
            json!({"nominal": {"step_length": 0.7, "speed": 0.4}, "measured_speeds": [0.3, "x"]}),
            "/measured_speeds/1",
        ),
        ("/control", json!({"measured_speed": 0.3}), "/nominal"),
        (
            "/control",
            json!({"nominal": {"step_length": 0.7, "speed": 0.4}, "measured_speed": 0.3, "strategy": "magic"}),
            "/strategy",
        ),
        ("/reachability", json!({"from_speed": 0.3}), "/to_speed"),
        ("/capture", json!([0.3]), ""),
        ("/capture", json!(0.3), ""),
    ];
    for (path, body, pointer) in cases {
        let a = s.post(path, &body).await;
        let p = a.problem(422);
        assert_eq!(
            p["errors"][0]["pointer"], pointer,
            "{path} {body}: {}",
            a.text
        );
    }
}

#[tokio::test]
async fn out_of_range_numbers_are_422_never_5xx() {
    let s = Server::start().await;
    let bad = [-1.0, 0.0, 1e300, -0.0, f64::MIN_POSITIVE / 2.0, 1e7];
    for x in bad {
        let bodies: [(&str, Value); 6] = [
            ("/gait", json!({"step_length": x, "speed": 0.4})),
            ("/gait", json!({"half_angle": 0.3, "midstance_speed": x})),
            (
                "/control",
                json!({"nominal": {"step_length": 0.7, "speed": 0.4}, "measured_speed": x}),
            ),
            (
                "/control",
                json!({"nominal": {"step_length": 0.7, "speed": 0.4}, "measured_speed": 0.3, "limits": {"max_push_off": x, "min_ground_force": x}}),
            ),
            (
                "/reachability",
                json!({"from_speed": x, "to_speed": 0.4, "units": {"mass_kg": x}}),
            ),
            ("/capture", json!({"speed": x})),
        ];
        for (path, body) in bodies {
            let a = s.post(path, &body).await;
            assert!(
                a.status.is_client_error() || a.status.is_success(),
                "{path} {body}: {}",
                a.text
            );
            let mut nums = Vec::new();
            all_numbers(&a.json, &mut nums);
            assert!(
                nums.iter().all(|n| n.is_finite()),
                "{path} {body}: {}",
                a.text
            );
        }
    }
}

#[tokio::test]
async fn numbers_json_cannot_hold_are_rejected() {
    let s = Server::start().await;
    for raw in [
        r#"{"speed": 1e400}"#,
        r#"{"speed": NaN}"#,
        r#"{"speed": Infinity}"#,
        r#"{"speed": -1e999}"#,
    ] {
        let a = s.post_raw("/capture", "application/json", raw).await;
        assert!(a.status == 400 || a.status == 422, "{raw}: {}", a.text);
        assert_eq!(a.content_type(), "application/problem+json");
    }
}

#[tokio::test]
async fn a_gait_needs_exactly_two_independent_quantities() {
    let s = Server::start().await;
    for body in [
        json!({}),
        json!({"speed": 0.4}),
        json!({"speed": 0.4, "step_time": 1.7, "push_off": 0.2}),
        json!({"half_angle": 0.3, "step_length": 0.6}),
        json!({"human_speed_mps": 1.3, "speed": 0.4}),
    ] {
        let a = s.post("/gait", &body).await;
        assert!(
            !a.problem(422)["errors"].as_array().unwrap().is_empty(),
            "{body}"
        );
    }
}

#[tokio::test]
async fn a_body_over_the_limit_is_413() {
    let s = Server::with_args(&["--body-limit-bytes", "1024"]).await;
    let big = format!(r#"{{"speed": 0.3, "pad": "{}"}}"#, "x".repeat(4096));
    let a = s.post_raw("/capture", "application/json", big).await;
    a.problem(413);
    // Without a content length (chunked) too, straight over TCP.
    let addr = s.base.trim_start_matches("http://").to_owned();
    let mut tcp = tokio::net::TcpStream::connect(&addr).await.unwrap();
    let mut req = format!(
        "POST /capture HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\nConnection: close\r\n\r\n"
    );
    for _ in 0..8 {
        req.push_str(&format!("400\r\n{}\r\n", " ".repeat(0x400)));
    }
    req.push_str("0\r\n\r\n");
    tcp.write_all(req.as_bytes()).await.unwrap();
    let mut response = String::new();
    let _ = tcp.read_to_string(&mut response).await;
    assert!(response.starts_with("HTTP/1.1 413"), "{response}");
    assert!(response.contains("application/problem+json"), "{response}");
}

#[tokio::test]
async fn deeply_nested_json_is_rejected_not_a_stack_overflow() {
    let s = Server::start().await;
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    let a = s.post_raw("/gait", "application/json", deep).await;
    assert!(a.status.is_client_error(), "{}", a.status);
}

/// A valid body for each JSON-only POST endpoint.
fn valid_bodies() -> [(&'static str, Value); 6] {
    let nominal = json!({"human_speed_mps": 1.3});
    [
        ("/gait", json!({"step_length": 0.73, "speed": 0.41})),
        (
            "/control",
            json!({"nominal": nominal, "measured_speed": 0.45}),
        ),
        ("/reachability", json!({"from_speed": 0.3, "to_speed": 0.5})),
        ("/capture", json!({"speed": 0.5})),
        (
            "/control/plan",
            json!({"nominal": nominal, "measured_speed": 0.9}),
        ),
        (
            "/simulate",
            json!({"nominal": nominal, "initial_speed": 0.37, "step_count": 2}),
        ),
    ]
}

#[tokio::test]
async fn a_json_only_endpoint_refuses_an_accept_without_json_with_406() {
    let s = Server::start().await;
    for (path, body) in valid_bodies() {
        for (accept, status) in [
            ("text/csv", 406),
            ("image/png", 406),
            ("application/json;q=0", 406),
            ("*/*", 200),
            ("application/json", 200),
            ("application/problem+json, application/json", 200),
            ("text/html, application/*;q=0.1", 200),
        ] {
            let r = s
                .client
                .post(format!("{}{path}", s.base))
                .header("accept", accept)
                .json(&body)
                .send()
                .await
                .unwrap();
            assert_eq!(r.status(), status, "{path} with Accept: {accept}");
            if status == 406 {
                assert_eq!(
                    r.headers()["content-type"],
                    "application/problem+json",
                    "{path}"
                );
            }
        }
    }
}

#[tokio::test]
async fn a_query_string_on_a_json_endpoint_is_422_not_ignored() {
    let s = Server::start().await;
    for (path, body) in valid_bodies() {
        let r = s
            .client
            .post(format!("{}{path}?speed=0.9&x=1", s.base))
            .json(&body)
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), 422, "{path}");
        let p: Value = r.json().await.unwrap();
        assert_eq!(p["errors"][0]["pointer"], "/speed", "{path}: {p}");
    }
}

#[tokio::test]
async fn an_objective_is_taken_by_every_strategy_and_changes_only_the_optimal_one() {
    // PRODUCT.md lets any /control request carry an objective; only `optimal` (and a
    // simulation's recovery plans) have a choice for it to make.
    let s = Server::start().await;
    let nominal = json!({"human_speed_mps": 1.3});
    for strategy in ["switching", "push_off", "step_length"] {
        let plain = json!({"nominal": nominal, "measured_speed": 0.45, "strategy": strategy});
        let mut with = plain.clone();
        with["objective"] = json!("least_work");
        let (a, b) = (
            s.post("/control", &plain).await,
            s.post("/control", &with).await,
        );
        assert_eq!(a.status, b.status, "{strategy}");
        assert_eq!(a.json, b.json, "{strategy}");
    }
    let optimal = |objective: &str| json!({"nominal": nominal, "measured_speed": 0.45, "strategy": "optimal", "objective": objective});
    let least = s.post("/control", &optimal("least_work")).await;
    let nearest = s.post("/control", &optimal("nearest_nominal")).await;
    assert_ne!(least.ok()["half_angle"], nearest.ok()["half_angle"]);
}
