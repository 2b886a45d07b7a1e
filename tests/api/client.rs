//! The typed client against the real server: answers arrive typed, failures as the server's
//! problem document or as the transport's error, and the base URL and timeouts hold.

use std::time::Duration;

use compass_gait::client::{Client, Error};
use compass_gait::gait::figures::Figure;
use compass_gait::gait::{Margin, Reason};
use compass_gait::wire::{
    CaptureRequest, ControlOut, ControlRequest, CurveQuery, GaitIn, GaitRequest,
    ReachabilityRequest, TableRequest,
};

use crate::helpers::Server;

fn human() -> GaitIn {
    GaitIn {
        human_speed_mps: Some(1.3),
        ..GaitIn::default()
    }
}

#[tokio::test]
async fn a_typed_call_gives_the_same_answer_as_the_json_one() {
    let s = Server::start().await;
    let request = GaitRequest {
        step_length: Some(0.73),
        speed: Some(0.41),
        ..GaitRequest::default()
    };
    let typed = s.api.gait(&request).await.unwrap();
    let raw = s
        .post("/gait", &serde_json::to_value(&request).unwrap())
        .await;
    assert_eq!(serde_json::to_value(&typed).unwrap(), *raw.ok());
    // The client sends only the keys given.
    assert_eq!(
        serde_json::to_string(&request).unwrap(),
        r#"{"step_length":0.73,"speed":0.41}"#
    );
}

#[tokio::test]
async fn a_physical_failure_is_a_problem_with_its_reason_and_margins() {
    let s = Server::start().await;
    let request = ControlRequest {
        nominal: human(),
        measured_speed: Some(0.8),
        ..ControlRequest::default()
    };
    let e = s.api.control(&request).await.unwrap_err();
    assert_eq!(e.status(), Some(422));
    assert_eq!(e.reason(), Some(Reason::TakeoffBeforeHeelStrike));
    let p = e.problem().unwrap();
    assert_eq!(
        p.failed_margins.as_deref(),
        Some(&[Margin::BeforeHeelStrike][..])
    );
    assert!(p.ground_force.unwrap().before_heel_strike < 0.0);
    assert!(e.to_string().starts_with("422 "), "{e}");
}

#[tokio::test]
async fn invalid_input_is_a_problem_with_every_pointer() {
    let s = Server::start().await;
    let request = ReachabilityRequest {
        from_speed: -1.0,
        to_speed: 0.0,
        ..ReachabilityRequest::default()
    };
    let e = s.api.reachability(&request).await.unwrap_err();
    let p = e.problem().unwrap();
    assert_eq!(p.status, 422);
    let pointers: Vec<&str> = p.errors.iter().map(|f| f.pointer.as_str()).collect();
    assert_eq!(pointers, ["/from_speed", "/to_speed"]);
    assert_eq!(e.reason(), None);
}

#[tokio::test]
async fn a_batch_answers_each_speed_in_order() {
    let s = Server::start().await;
    let request = ControlRequest {
        nominal: human(),
        measured_speeds: Some(vec![0.3, 0.95, -1.0]),
        ..ControlRequest::default()
    };
    let ControlOut::Batch(b) = s.api.control(&request).await.unwrap() else {
        panic!("not a batch");
    };
    assert!(b.results[0].step.is_some());
    assert!(b.results[1].problem.as_ref().unwrap().reason.is_some());
    let invalid = b.results[2].problem.as_ref().unwrap();
    assert_eq!(invalid.errors[0].pointer, "/measured_speeds/2");
}

#[tokio::test]
async fn text_answers_come_as_text() {
    let s = Server::start().await;
    let table = TableRequest {
        nominal: human(),
        from_speed: 0.2,
        to_speed: 0.4,
        count: 3,
        ..TableRequest::default()
    };
    let csv = s.api.table_csv(&table).await.unwrap();
    assert!(csv.starts_with("measured_speed,ok,"), "{csv}");
    assert_eq!(csv.lines().count(), 4);
    let query = CurveQuery {
        resolution: Some(5),
        ..CurveQuery::default()
    };
    let svg = s.api.figure_svg(Figure::Capture, &query).await.unwrap();
    assert!(svg.starts_with("<svg"), "{}", &svg[..40]);
    let csv = s.api.figure_csv(Figure::Capture, &query).await.unwrap();
    assert_eq!(csv.lines().count(), 6);
    assert_eq!(s.api.capture_figure(&query).await.unwrap().samples.len(), 5);
    let spec = s.api.openapi().await.unwrap();
    assert_eq!(spec, compass_gait::api::openapi::OPENAPI_YAML);
    assert!(
        s.api
            .metrics()
            .await
            .unwrap()
            .contains("compass_gait_http_requests_total")
    );
    assert_eq!(s.api.healthz().await.unwrap().status, "ok");
    assert_eq!(s.api.readyz().await.unwrap().status, "ready");
}

#[tokio::test]
async fn a_base_with_a_path_prefix_is_joined_not_replaced() {
    let c = Client::builder("http://127.0.0.1:9/api").build().unwrap();
    assert_eq!(c.base().as_str(), "http://127.0.0.1:9/api/");
    for bad in ["not a url", "ftp://host/", "mailto:someone"] {
        assert!(
            matches!(Client::builder(bad).build(), Err(Error::BaseUrl(_))),
            "{bad}"
        );
    }
}

#[tokio::test]
async fn no_server_is_a_transport_error() {
    // A port nothing listens on: bind one, then let it go.
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let c = Client::builder(format!("http://127.0.0.1:{port}"))
        .connect_timeout(Duration::from_secs(2))
        .build()
        .unwrap();
    let e = c.capture(&CaptureRequest::default()).await.unwrap_err();
    assert!(matches!(e, Error::Transport(_)), "{e:?}");
    assert_eq!(e.problem(), None);
}

#[tokio::test]
async fn a_call_slower_than_the_timeout_is_a_transport_error() {
    // A listener that accepts and never answers.
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let hold = tokio::spawn(async move {
        let (_socket, _) = listener.accept().await.unwrap();
        tokio::time::sleep(Duration::from_secs(5)).await;
    });
    let c = Client::builder(format!("http://{addr}"))
        .timeout(Duration::from_millis(200))
        .build()
        .unwrap();
    let started = std::time::Instant::now();
    let e = c.healthz().await.unwrap_err();
    assert!(matches!(&e, Error::Transport(t) if t.is_timeout()), "{e:?}");
    assert!(started.elapsed() < Duration::from_secs(3));
    hold.abort();
}

/// A server that answers every request with `head` and `body`, once per connection.
async fn answering(head: &'static str, body: &'static str) -> String {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    tokio::spawn(async move {
        for _ in 0..8 {
            let Ok((mut socket, _)) = listener.accept().await else {
                return;
            };
            let mut buf = [0u8; 4096];
            let _ = socket.read(&mut buf).await;
            let answer = format!(
                "{head}\r\ncontent-length: {}\r\nconnection: close\r\n\r\n{body}",
                body.len()
            );
            let _ = socket.write_all(answer.as_bytes()).await;
        }
    });
    format!("http://{addr}")
}

#[tokio::test]
async fn only_a_problem_document_with_its_own_status_is_a_problem() {
    let body = r#"{"type":"/problems/at-rest","title":"t","status":422,"detail":"d","reason":"at_rest","failed_margins":[]}"#;
    let good = answering(
        "HTTP/1.1 422 Unprocessable Entity\r\ncontent-type: application/problem+json",
        body,
    )
    .await;
    let e = Client::builder(good)
        .build()
        .unwrap()
        .capture(&CaptureRequest::default())
        .await
        .unwrap_err();
    assert_eq!(e.reason(), Some(Reason::AtRest), "{e:?}");
    for head in [
        // A 500 whose body says 422, and a problem sent as plain JSON.
        "HTTP/1.1 500 Internal Server Error\r\ncontent-type: application/problem+json",
        "HTTP/1.1 422 Unprocessable Entity\r\ncontent-type: application/json",
    ] {
        let base = answering(head, body).await;
        let e = Client::builder(base)
            .build()
            .unwrap()
            .capture(&CaptureRequest::default())
            .await
            .unwrap_err();
        assert!(matches!(e, Error::Unexpected { .. }), "{head}: {e:?}");
        assert_eq!(e.problem(), None);
    }
}

#[tokio::test]
async fn a_request_sends_only_what_differs_from_the_defaults() {
    let request = ControlRequest {
        nominal: human(),
        measured_speed: Some(0.3),
        ..ControlRequest::default()
    };
    assert_eq!(
        serde_json::to_string(&request).unwrap(),
        r#"{"nominal":{"human_speed_mps":1.3},"measured_speed":0.3}"#
    );
    let optimal = ControlRequest {
        strategy: compass_gait::gait::Strategy::Optimal,
        ..request
    };
    assert!(
        serde_json::to_string(&optimal)
            .unwrap()
            .contains(r#""strategy":"optimal""#)
    );
}
