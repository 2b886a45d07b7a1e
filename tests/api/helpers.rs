//! A real server on an ephemeral port, a client, and an independent restatement of the
//! model's equations (MODEL.md) to check answers against.

use std::fmt::Debug;
use std::time::Duration;

use compass_gait::client::Error;
use compass_gait::config::Config;
use compass_gait::wire::{
    BatchEntry, CaptureRequest, ControlOut, ControlRequest, GaitIn, GaitRequest, Problem, Si,
    StepOut,
};
use reqwest::StatusCode;
use reqwest::header::HeaderMap;
use serde_json::Value;
use tokio::net::TcpListener;
use tokio::sync::oneshot;
use tokio::task::JoinHandle;

/// The service running on 127.0.0.1:<ephemeral>, stopped when dropped.
pub struct Server {
    pub base: String,
    /// The typed client, as another service would call it.
    pub api: compass_gait::client::Client,
    /// A plain HTTP client, for raw requests.
    pub client: reqwest::Client,
    shutdown: Option<oneshot::Sender<()>>,
    handle: Option<JoinHandle<std::io::Result<()>>>,
}

/// An answer: status, headers, body as JSON (`Value::Null` when not JSON) and raw text.
#[derive(Debug)]
pub struct Answer {
    pub status: StatusCode,
    pub headers: HeaderMap,
    pub json: Value,
    pub text: String,
}

impl Answer {
    /// The `content-type` header.
    pub fn content_type(&self) -> &str {
        self.headers
            .get("content-type")
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
    }

    /// Asserts a problem+json answer with this status, and returns its body.
    #[track_caller]
    pub fn problem(&self, status: u16) -> &Value {
        assert_eq!(self.status.as_u16(), status, "status of {}", self.text);
        assert_eq!(
            self.content_type(),
            "application/problem+json",
            "{}",
            self.text
        );
        assert_eq!(self.json["status"], status, "{}", self.text);
        for key in ["type", "title", "detail"] {
            assert!(
                self.json[key].is_string(),
                "problem without {key}: {}",
                self.text
            );
        }
        // A physical failure always names its margins (an empty list when none was at fault).
        if self.json.get("reason").is_some() {
            assert!(
                self.json["failed_margins"].is_array(),
                "a physical failure without failed_margins: {}",
                self.text
            );
        }
        &self.json
    }

    /// Asserts a 200 JSON answer and returns its body.
    #[track_caller]
    pub fn ok(&self) -> &Value {
        assert_eq!(self.status, StatusCode::OK, "{}", self.text);
        &self.json
    }
}

impl Server {
    /// With the default configuration.
    pub async fn start() -> Self {
        Self::with(Config::from_args::<&str>(&[]).expect("default config")).await
    }

    /// With these flags.
    pub async fn with_args(args: &[&str]) -> Self {
        Self::with(Config::from_args(args).expect("config")).await
    }

    /// With this configuration.
    pub async fn with(config: Config) -> Self {
        let listener = TcpListener::bind("127.0.0.1:0").await.expect("bind");
        let addr = listener.local_addr().expect("addr");
        let (tx, rx) = oneshot::channel::<()>();
        let handle = tokio::spawn(compass_gait::run(listener, config, async {
            let _ = rx.await;
        }));
        let client = reqwest::Client::builder()
            .timeout(Duration::from_secs(30))
            .build()
            .expect("client");
        let base = format!("http://{addr}");
        let api = compass_gait::client::Client::builder(&base)
            .timeout(Duration::from_secs(30))
            .build()
            .expect("typed client");
        Server {
            base,
            api,
            client,
            shutdown: Some(tx),
            handle: Some(handle),
        }
    }

    /// `POST path` with a JSON body.
    pub async fn post(&self, path: &str, body: &Value) -> Answer {
        let req = self.client.post(format!("{}{path}", self.base)).json(body);
        answer(req.send().await.expect("request")).await
    }

    /// `POST path` with a raw body and content type.
    pub async fn post_raw(
        &self,
        path: &str,
        content_type: &str,
        body: impl Into<reqwest::Body>,
    ) -> Answer {
        let req = self
            .client
            .post(format!("{}{path}", self.base))
            .header("content-type", content_type)
            .body(body);
        answer(req.send().await.expect("request")).await
    }

    /// `GET path`.
    pub async fn get(&self, path: &str) -> Answer {
        answer(
            self.client
                .get(format!("{}{path}", self.base))
                .send()
                .await
                .expect("request"),
        )
        .await
    }

    /// `POST /control` for one measured speed, through the typed client: the step.
    ///
    /// # Errors
    /// The client's error (a problem document when the controller has no step).
    pub async fn step(&self, request: &ControlRequest) -> Result<StepOut, Error> {
        match self.api.control(request).await? {
            ControlOut::Step(step) => Ok(*step),
            ControlOut::Batch(b) => panic!("a batch for one measured speed: {b:?}"),
        }
    }

    /// `POST /control` for `measured_speeds`, through the typed client: the entries, in order.
    ///
    /// # Errors
    /// The client's error (a problem document when the request as a whole is refused).
    pub async fn batch(&self, request: &ControlRequest) -> Result<Vec<BatchEntry>, Error> {
        match self.api.control(request).await? {
            ControlOut::Batch(b) => Ok(b.results),
            ControlOut::Step(step) => panic!("one step for a batch: {step:?}"),
        }
    }

    /// Stops the server and waits for it to finish.
    pub async fn stop(mut self) {
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
        if let Some(h) = self.handle.take() {
            let _ = tokio::time::timeout(Duration::from_secs(15), h).await;
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
    }
}

async fn answer(r: reqwest::Response) -> Answer {
    let status = r.status();
    let headers = r.headers().clone();
    let text = r.text().await.expect("body");
    let json = serde_json::from_str(&text).unwrap_or(Value::Null);
    Answer {
        status,
        headers,
        json,
        text,
    }
}

/// The §5.1 human gait at 1.3 m/s: the nominal gait of most tests.
pub fn human() -> GaitIn {
    GaitIn {
        human_speed_mps: Some(1.3),
        ..GaitIn::default()
    }
}

/// `POST /gait`: the gait named by its half-angle and mid-stance speed.
pub fn by_angle_and_speed(half_angle: f64, midstance_speed: f64) -> GaitRequest {
    GaitRequest {
        half_angle: Some(half_angle),
        midstance_speed: Some(midstance_speed),
        ..GaitRequest::default()
    }
}

/// `POST /capture`: the capture step from `speed`.
pub fn capture(speed: f64) -> CaptureRequest {
    CaptureRequest {
        speed,
        ..CaptureRequest::default()
    }
}

/// Asserts that a typed call failed with a problem document of this status, and returns it
/// (the typed twin of [`Answer::problem`]). The client's `Error::Problem` is a body that parsed
/// as a problem: `type`, `title`, `status` and `detail` there, `reason` and `failed_margins`
/// among the known codes.
#[track_caller]
pub fn problem<T: Debug>(answer: Result<T, Error>, status: u16) -> Problem {
    let e = match answer {
        Ok(a) => panic!("an answer where a {status} problem was expected: {a:?}"),
        Err(e) => e,
    };
    let Some(p) = e.problem() else {
        panic!("not a problem document: {e:?}");
    };
    assert_eq!(p.status, status, "{p:?}");
    assert_eq!(e.status(), Some(status), "{e:?}");
    // A physical failure always names its margins (an empty list when none was at fault).
    if p.reason.is_some() {
        assert!(
            p.failed_margins.is_some(),
            "a physical failure without failed_margins: {p:?}"
        );
    }
    p.clone()
}

/// The SI number at `key` of an answer's `si`.
#[track_caller]
pub fn si(si: Option<&Si>, key: &str) -> f64 {
    si.and_then(|s| s.number(key))
        .unwrap_or_else(|| panic!("no SI number {key} in {si:?}"))
}

/// Every number in a JSON value is finite (serde_json cannot even hold NaN; this checks that
/// no number is missing where one belongs and that none is absurd).
pub fn all_numbers(v: &Value, out: &mut Vec<f64>) {
    match v {
        Value::Number(n) => out.push(n.as_f64().unwrap_or(f64::NAN)),
        Value::Array(a) => a.iter().for_each(|x| all_numbers(x, out)),
        Value::Object(o) => o.values().for_each(|x| all_numbers(x, out)),
        _ => {}
    }
}

/// The model's equations again, written from MODEL.md independently of `src/gait`.
pub mod model {
    /// Eqn 1: v⁻ = √(w² + 2(1 − cos θ)).
    pub fn v_minus(w: f64, theta: f64) -> f64 {
        (w * w + 2.0 * (1.0 - theta.cos())).sqrt()
    }

    /// Eqn 9: the next mid-stance speed, or None when the walker does not get there.
    pub fn next_speed(w: f64, theta: f64, p: f64) -> Option<f64> {
        let v_plus = p * (2.0 * theta).sin() + v_minus(w, theta) * (2.0 * theta).cos();
        let sq = v_plus * v_plus - 2.0 * (1.0 - theta.cos());
        (v_plus > 0.0 && sq > 0.0).then(|| sq.sqrt())
    }

    /// Eqn 5 solved for P: the push-off that takes w to w_next with half-angle θ.
    pub fn push_off_for(w: f64, w_next: f64, theta: f64) -> f64 {
        let v_plus = (w_next * w_next + 2.0 * (1.0 - theta.cos())).sqrt();
        (v_plus - v_minus(w, theta) * (2.0 * theta).cos()) / (2.0 * theta).sin()
    }

    /// Eqns 3 and 7 as margins: cos θ − v².
    pub fn margin(w: f64, theta: f64) -> f64 {
        3.0 * theta.cos() - 2.0 - w * w
    }

    /// Bisection for a sign change of f on [a, b] (f(a), f(b) of opposite signs).
    pub fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
        let fa = f(a);
        assert!(fa * f(b) < 0.0, "not bracketed on [{a}, {b}]");
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if (f(m) < 0.0) == (fa < 0.0) {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    }

    /// The terrain step map (MODEL.md, "Terrain"): a step of half-angle θ onto a foot `h`
    /// higher, δ = asin(h / (2 sin θ)); the stance angles θ − δ before and θ + δ after
    /// heel-strike. `(v⁻, v⁺, next speed)`, the next speed `None` when it is not reached.
    pub fn terrain_step(w: f64, theta: f64, p: f64, h: f64) -> (f64, f64, Option<f64>) {
        let delta = (h / (2.0 * theta.sin())).asin();
        let v_minus = (w * w + 2.0 * (1.0 - (theta - delta).cos())).sqrt();
        let v_plus = p * (2.0 * theta).sin() + v_minus * (2.0 * theta).cos();
        let sq = v_plus * v_plus - 2.0 * (1.0 - (theta + delta).cos());
        (
            v_minus,
            v_plus,
            (v_plus > 0.0 && sq > 0.0).then(|| sq.sqrt()),
        )
    }

    /// The half-step time by composite Simpson quadrature (n even), an independent check.
    pub fn half_step_time(w: f64, theta: f64, n: usize) -> f64 {
        let f = |x: f64| 1.0 / (w * w + 4.0 * (x / 2.0).sin().powi(2)).sqrt();
        let h = theta / n as f64;
        let mut s = f(0.0) + f(theta);
        for k in 1..n {
            s += f(k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }
}
