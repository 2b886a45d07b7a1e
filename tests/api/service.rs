//! The service around the solver: health, readiness, the spec, unknown routes and methods.

use crate::helpers::Server;

#[tokio::test]
async fn healthz_and_readyz_answer_200() {
    let s = Server::start().await;
    let health = s.api.healthz().await.unwrap();
    assert_eq!(health.status, "ok");
    assert_eq!(health.version, env!("CARGO_PKG_VERSION"));
    let ready = s.api.readyz().await.unwrap();
    assert_eq!(
        (ready.status.as_ref(), ready.version.as_ref()),
        ("ready", env!("CARGO_PKG_VERSION"))
    );
    assert_eq!(s.get("/readyz").await.ok()["status"], "ready");
}

#[tokio::test]
async fn the_served_spec_is_the_committed_openapi_yaml() {
    let s = Server::start().await;
    let a = s.get("/openapi.yaml").await;
    assert_eq!(a.status, 200);
    assert_eq!(a.content_type(), "application/yaml");
    let file =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml")).unwrap();
    assert!(
        a.text == file,
        "served /openapi.yaml differs from openapi.yaml"
    );
}

#[test]
fn the_committed_openapi_yaml_is_generated_from_the_code() {
    let generated = compass_gait::api::openapi::openapi_yaml();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml");
    if std::env::var_os("UPDATE_OPENAPI").is_some() {
        std::fs::write(path, &generated).unwrap();
    }
    let file = std::fs::read_to_string(path).unwrap();
    assert!(
        file == generated,
        "openapi.yaml is stale: regenerate it with `cargo run -- openapi > openapi.yaml` (or UPDATE_OPENAPI=1 cargo test)"
    );
}

#[test]
fn the_spec_documents_every_route_and_every_reason() {
    let spec = compass_gait::api::openapi::openapi_yaml();
    for path in [
        "/gait:",
        "/control:",
        "/reachability:",
        "/capture:",
        "/healthz:",
        "/readyz:",
        "/metrics:",
        "/openapi.yaml:",
    ] {
        assert!(spec.contains(&format!("  {path}")), "spec lacks {path}");
    }
    for reason in compass_gait::gait::Reason::ALL {
        assert!(spec.contains(reason.code()), "spec lacks reason {reason}");
    }
}

#[tokio::test]
async fn unknown_routes_and_methods_are_problems() {
    let s = Server::start().await;
    s.get("/nowhere").await.problem(404);
    let a = s.get("/gait").await;
    a.problem(405);
    let a = s
        .client
        .delete(format!("{}/healthz", s.base))
        .send()
        .await
        .unwrap();
    assert_eq!(a.status(), 405);
}

#[tokio::test]
async fn every_answer_carries_a_request_id_and_echoes_the_callers() {
    let s = Server::start().await;
    let a = s.get("/healthz").await;
    assert!(a.headers.get("x-request-id").is_some());
    let r = s
        .client
        .get(format!("{}/healthz", s.base))
        .header("x-request-id", "abc-123")
        .send()
        .await
        .unwrap();
    assert_eq!(r.headers()["x-request-id"], "abc-123");
}

#[tokio::test]
async fn an_unusable_request_id_is_replaced_not_echoed() {
    let s = Server::start().await;
    let long = "a".repeat(129);
    let at_most = "b".repeat(128);
    for (given, echoed) in [
        (long.as_str(), false),
        (at_most.as_str(), true),
        ("has space", false),
        ("quote\"d", false),
        ("{\"json\":1}", false),
        ("trace-7f3a.b:c/d+e=", true),
    ] {
        let r = s
            .client
            .get(format!("{}/healthz", s.base))
            .header("x-request-id", given)
            .send()
            .await
            .unwrap();
        let id = r.headers()["x-request-id"].to_str().unwrap().to_owned();
        assert_eq!(id == given, echoed, "{given:?} → {id:?}");
        assert!(id.len() <= 128 && !id.is_empty());
    }
    // Two ids: neither is taken.
    let r = s
        .client
        .get(format!("{}/healthz", s.base))
        .header("x-request-id", "one")
        .header("x-request-id", "two")
        .send()
        .await
        .unwrap();
    let ids: Vec<_> = r.headers().get_all("x-request-id").iter().collect();
    assert_eq!(ids.len(), 1);
    assert!(ids[0] != "one" && ids[0] != "two");
}

#[tokio::test]
async fn a_stopped_server_refuses_new_connections() {
    let s = Server::start().await;
    let addr = s.base.trim_start_matches("http://").to_owned();
    s.get("/healthz").await.ok();
    s.stop().await;
    assert!(tokio::net::TcpStream::connect(&addr).await.is_err());
}

#[test]
fn every_operation_documents_the_head_limits_414_and_431_as_problems() {
    let doc = compass_gait::api::openapi::openapi();
    let mut operations = 0;
    for (path, item) in &doc.paths.paths {
        for operation in [&item.get, &item.post].into_iter().flatten() {
            operations += 1;
            for status in ["414", "431"] {
                assert!(
                    operation.responses.responses.contains_key(status),
                    "{path} does not document {status}"
                );
            }
        }
    }
    assert!(operations >= 20, "only {operations} operations");
    let components = doc.components.expect("components");
    for name in ["UriTooLong", "HeaderFieldsTooLarge", "UnsupportedMediaType"] {
        assert!(components.responses.contains_key(name), "no {name}");
    }
}
