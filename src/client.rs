//! A typed client for the service, for other services and programs written in Rust: one
//! async method per endpoint, the requests and answers of [`crate::wire`], and an [`Error`]
//! that holds the problem document the server answered with (its `reason`, `failed_margins`
//! and field `errors`), or the transport failure. Behind the `client` cargo feature, so the
//! server binary does not carry it.
//!
//! ```no_run
//! # async fn run() -> Result<(), compass_gait::client::Error> {
//! use compass_gait::client::Client;
//! use compass_gait::wire::{ControlOut, ControlRequest, GaitIn};
//!
//! let client = Client::builder("http://127.0.0.1:8080").timeout(std::time::Duration::from_millis(50)).build()?;
//! let request = ControlRequest {
//!     nominal: GaitIn { human_speed_mps: Some(1.3), ..GaitIn::default() },
//!     measured_speed: Some(0.45),
//!     ..ControlRequest::default()
//! };
//! if let ControlOut::Step(step) = client.control(&request).await? {
//!     println!("step to θ = {}, push off P = {}", step.half_angle, step.push_off);
//! }
//! # Ok(()) }
//! ```
//!
//! Plain HTTP only (reqwest without TLS): put the service behind a TLS-terminating proxy, or
//! enable a TLS feature of `reqwest` in your own build.

use std::time::Duration;

use reqwest::header::{ACCEPT, CONTENT_TYPE};
use reqwest::{Method, RequestBuilder, StatusCode, Url};
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::gait::Reason;
use crate::gait::figures::Figure;
use crate::wire::HorizonOut;
use crate::wire::{
    BasinOut, BasinQuery, CaptureFigureOut, CaptureOut, CaptureRequest, ControlOut, ControlRequest,
    ControllersOut, CurveQuery, FeasibleRegionOut, GaitOut, GaitRequest, Health, PlanOut,
    PlanRequest, Problem, ReachabilityOut, ReachabilityRequest, SimulateOut, SimulateRequest,
    TableOut, TableRequest,
};

/// Why a call failed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The server answered with a problem document (4xx or 5xx, sent as
    /// `application/problem+json`; its `status` is the answer's).
    #[error("{} {}: {}", .0.status, .0.title, .0.detail)]
    Problem(Box<Problem>),
    /// The request did not complete: connection, timeout, or an answer that could not be read.
    #[error("the request failed: {0}")]
    Transport(#[from] reqwest::Error),
    /// The server answered with something that is neither the answer nor a problem document.
    #[error("unexpected answer, status {status}: {body}")]
    Unexpected {
        /// The HTTP status.
        status: u16,
        /// The start of the body.
        body: String,
    },
    /// The base URL does not parse, or cannot take a path.
    #[error("invalid base URL {0:?}")]
    BaseUrl(String),
    /// A query could not be written as a query string.
    #[error("the query cannot be written: {0}")]
    Query(#[from] serde_urlencoded::ser::Error),
    /// A request this method cannot send: its answer would be another method's.
    #[error("not sent: {0}")]
    Request(String),
}

impl Error {
    /// The problem document, when the server answered with one.
    #[must_use]
    pub fn problem(&self) -> Option<&Problem> {
        match self {
            Error::Problem(p) => Some(p),
            _ => None,
        }
    }

    /// Why the request has no physical answer, when that is the failure.
    #[must_use]
    pub fn reason(&self) -> Option<Reason> {
        self.problem().and_then(|p| p.reason)
    }

    /// The HTTP status the server answered with, when it answered.
    #[must_use]
    pub fn status(&self) -> Option<u16> {
        match self {
            Error::Problem(p) => Some(p.status),
            Error::Unexpected { status, .. } => Some(*status),
            Error::Transport(e) => e.status().map(|s| s.as_u16()),
            Error::BaseUrl(_) | Error::Query(_) | Error::Request(_) => None,
        }
    }
}

/// Sets up a [`Client`]: the base URL, and the timeouts.
#[derive(Debug, Clone)]
pub struct ClientBuilder {
    base: String,
    timeout: Option<Duration>,
    connect_timeout: Option<Duration>,
}

impl ClientBuilder {
    /// The longest a whole call may take (none by default).
    #[must_use]
    pub fn timeout(mut self, timeout: Duration) -> Self {
        self.timeout = Some(timeout);
        self
    }

    /// The longest connecting may take (none by default).
    #[must_use]
    pub fn connect_timeout(mut self, timeout: Duration) -> Self {
        self.connect_timeout = Some(timeout);
        self
    }

    /// The client.
    ///
    /// # Errors
    /// [`Error::BaseUrl`] for a base that is not an http(s) URL; [`Error::Transport`] when the
    /// HTTP client cannot be made.
    pub fn build(self) -> Result<Client, Error> {
        let mut base = Url::parse(&self.base).map_err(|_| Error::BaseUrl(self.base.clone()))?;
        if base.cannot_be_a_base() || !matches!(base.scheme(), "http" | "https") {
            return Err(Error::BaseUrl(self.base));
        }
        // Paths are joined onto the base: `http://host/api` serves `/api/gait`.
        if !base.path().ends_with('/') {
            base.set_path(&format!("{}/", base.path()));
        }
        let mut http = reqwest::Client::builder();
        if let Some(t) = self.timeout {
            http = http.timeout(t);
        }
        if let Some(t) = self.connect_timeout {
            http = http.connect_timeout(t);
        }
        Ok(Client {
            http: http.build()?,
            base,
        })
    }
}

/// A client of one server. Cheap to clone (the connection pool is shared).
#[derive(Debug, Clone)]
pub struct Client {
    http: reqwest::Client,
    base: Url,
}

impl Client {
    /// A builder for the server at `base` (e.g. `http://127.0.0.1:8080`).
    #[must_use]
    pub fn builder(base: impl Into<String>) -> ClientBuilder {
        ClientBuilder {
            base: base.into(),
            timeout: None,
            connect_timeout: None,
        }
    }

    /// The base URL.
    #[must_use]
    pub fn base(&self) -> &Url {
        &self.base
    }

    fn request(&self, method: Method, path: &str) -> Result<RequestBuilder, Error> {
        let url = self
            .base
            .join(path.trim_start_matches('/'))
            .map_err(|_| Error::BaseUrl(self.base.to_string()))?;
        Ok(self.http.request(method, url))
    }

    fn post(&self, path: &str, body: &impl Serialize) -> Result<RequestBuilder, Error> {
        Ok(self.request(Method::POST, path)?.json(body))
    }

    fn get(&self, path: &str, query: &impl Serialize) -> Result<RequestBuilder, Error> {
        let query = serde_urlencoded::to_string(query)?;
        let path = if query.is_empty() {
            path.to_owned()
        } else {
            format!("{path}?{query}")
        };
        self.request(Method::GET, &path)
    }

    /// Sends the request and reads a JSON answer.
    async fn json<T: DeserializeOwned>(request: RequestBuilder) -> Result<T, Error> {
        let response = request.header(ACCEPT, "application/json").send().await?;
        let status = response.status();
        if !status.is_success() {
            return Err(problem(response).await);
        }
        let bytes = response.bytes().await?;
        serde_json::from_slice(&bytes).map_err(|_| unexpected(status, &bytes))
    }

    /// Sends the request and reads a text answer (CSV, SVG, YAML, metrics).
    async fn text(request: RequestBuilder, accept: &str) -> Result<String, Error> {
        let response = request.header(ACCEPT, accept).send().await?;
        if !response.status().is_success() {
            return Err(problem(response).await);
        }
        Ok(response.text().await?)
    }

    /// `POST /gait`: the steady gait named by two of its quantities.
    ///
    /// # Errors
    /// [`Error::Problem`] with the server's problem (422 when no feasible gait has the
    /// values); [`Error::Transport`] when the call fails.
    pub async fn gait(&self, request: &GaitRequest) -> Result<GaitOut, Error> {
        Self::json(self.post("/gait", request)?).await
    }

    /// `POST /control`: the step, or a batch of them.
    ///
    /// # Errors
    /// As [`Client::gait`] (422 when the controller has no step).
    pub async fn control(&self, request: &ControlRequest) -> Result<ControlOut, Error> {
        Self::json(self.post("/control", request)?).await
    }

    /// `POST /reachability`.
    ///
    /// # Errors
    /// As [`Client::gait`].
    pub async fn reachability(
        &self,
        request: &ReachabilityRequest,
    ) -> Result<ReachabilityOut, Error> {
        Self::json(self.post("/reachability", request)?).await
    }

    /// `POST /capture`.
    ///
    /// # Errors
    /// As [`Client::gait`] (422 when no capture step exists).
    pub async fn capture(&self, request: &CaptureRequest) -> Result<CaptureOut, Error> {
        Self::json(self.post("/capture", request)?).await
    }

    /// `POST /control/plan` without `horizon`: the fewest steps. A request with `horizon` is
    /// refused here, before it is sent (its answer is [`Client::plan_horizon`]'s).
    ///
    /// # Errors
    /// As [`Client::gait`]; 503 when the server is at its heavy-request limit.
    pub async fn plan(&self, request: &PlanRequest) -> Result<PlanOut, Error> {
        if request.horizon.is_some() {
            return Err(Error::Request(
                "plan is the fewest steps: a request with `horizon` is plan_horizon's".to_owned(),
            ));
        }
        Self::json(self.post("/control/plan", request)?).await
    }

    /// `POST /control/plan` with `horizon`: an N-step plan of least energy. A request without
    /// `horizon` is refused here, before it is sent (its answer is [`Client::plan`]'s).
    ///
    /// # Errors
    /// As [`Client::plan`]; a 422 whose `reason` names the constraint no plan meets
    /// (`arrival_time_unreachable`, `distance_unreachable`, `target_unreachable`,
    /// `step_too_steep`).
    pub async fn plan_horizon(&self, request: &PlanRequest) -> Result<HorizonOut, Error> {
        Self::needs_horizon(request)?;
        Self::json(self.post("/control/plan", request)?).await
    }

    /// `POST /control/plan` with `horizon` and `Accept: image/svg+xml`: the N-step plan drawn
    /// (speed, push-off and step length by step, the ground beneath, the reacting walker's
    /// plan beside it with `compare: reactive`). Refused before it is sent without `horizon`.
    ///
    /// # Errors
    /// As [`Client::plan_horizon`].
    pub async fn plan_horizon_svg(&self, request: &PlanRequest) -> Result<String, Error> {
        Self::needs_horizon(request)?;
        Self::text(self.post("/control/plan", request)?, "image/svg+xml").await
    }

    fn needs_horizon(request: &PlanRequest) -> Result<(), Error> {
        if request.horizon.is_none() {
            return Err(Error::Request(
                "an N-step plan needs a request with `horizon` (use plan for the fewest steps)"
                    .to_owned(),
            ));
        }
        Ok(())
    }

    /// `POST /control/table`, as JSON.
    ///
    /// # Errors
    /// As [`Client::plan`].
    pub async fn table(&self, request: &TableRequest) -> Result<TableOut, Error> {
        Self::json(self.post("/control/table", request)?).await
    }

    /// `POST /control/table`, as CSV.
    ///
    /// # Errors
    /// As [`Client::plan`].
    pub async fn table_csv(&self, request: &TableRequest) -> Result<String, Error> {
        Self::text(self.post("/control/table", request)?, "text/csv").await
    }

    /// `POST /simulate`.
    ///
    /// # Errors
    /// As [`Client::plan`].
    pub async fn simulate(&self, request: &SimulateRequest) -> Result<SimulateOut, Error> {
        Self::json(self.post("/simulate", request)?).await
    }

    /// `GET /figures/feasible-region`: Fig 4's data.
    ///
    /// # Errors
    /// As [`Client::plan`].
    pub async fn feasible_region(&self, query: &CurveQuery) -> Result<FeasibleRegionOut, Error> {
        Self::json(self.get("/figures/feasible-region", query)?).await
    }

    /// `GET /figures/controllers`: Fig 3's data.
    ///
    /// # Errors
    /// As [`Client::plan`].
    pub async fn controllers(&self, query: &CurveQuery) -> Result<ControllersOut, Error> {
        Self::json(self.get("/figures/controllers", query)?).await
    }

    /// `GET /figures/basin`: Fig 5's data.
    ///
    /// # Errors
    /// As [`Client::plan`].
    pub async fn basin(&self, query: &BasinQuery) -> Result<BasinOut, Error> {
        Self::json(self.get("/figures/basin", query)?).await
    }

    /// `GET /figures/capture`: Fig 6's data.
    ///
    /// # Errors
    /// As [`Client::plan`].
    pub async fn capture_figure(&self, query: &CurveQuery) -> Result<CaptureFigureOut, Error> {
        Self::json(self.get("/figures/capture", query)?).await
    }

    /// `GET /figures/{name}` as CSV (`query` is a [`CurveQuery`], or a [`BasinQuery`] for
    /// the basin).
    ///
    /// # Errors
    /// As [`Client::plan`].
    pub async fn figure_csv(
        &self,
        figure: Figure,
        query: &impl Serialize,
    ) -> Result<String, Error> {
        let path = format!("/figures/{}", figure.name());
        Self::text(self.get(&path, query)?, "text/csv").await
    }

    /// `GET /figures/{name}.svg`: the figure drawn.
    ///
    /// # Errors
    /// As [`Client::plan`].
    pub async fn figure_svg(
        &self,
        figure: Figure,
        query: &impl Serialize,
    ) -> Result<String, Error> {
        let path = format!("/figures/{}.svg", figure.name());
        Self::text(self.get(&path, query)?, "image/svg+xml").await
    }

    /// `GET /healthz`.
    ///
    /// # Errors
    /// [`Error::Transport`] when the server does not answer.
    pub async fn healthz(&self) -> Result<Health, Error> {
        Self::json(self.request(Method::GET, "/healthz")?).await
    }

    /// `GET /readyz`: `ready` when the server takes new work, `shutting_down` (its 503) once
    /// it is stopping.
    ///
    /// # Errors
    /// [`Error::Transport`] when the server does not answer; [`Error::Unexpected`] for any
    /// other answer.
    pub async fn readyz(&self) -> Result<Health, Error> {
        let response = self.request(Method::GET, "/readyz")?.send().await?;
        let status = response.status();
        let bytes = response.bytes().await?;
        match status {
            StatusCode::OK | StatusCode::SERVICE_UNAVAILABLE => {
                serde_json::from_slice(&bytes).map_err(|_| unexpected(status, &bytes))
            }
            _ => Err(unexpected(status, &bytes)),
        }
    }

    /// `GET /metrics`, in the Prometheus text format.
    ///
    /// # Errors
    /// [`Error::Transport`] when the server does not answer.
    pub async fn metrics(&self) -> Result<String, Error> {
        Self::text(self.request(Method::GET, "/metrics")?, "text/plain").await
    }

    /// `GET /openapi.yaml`: the spec.
    ///
    /// # Errors
    /// [`Error::Transport`] when the server does not answer.
    pub async fn openapi(&self) -> Result<String, Error> {
        Self::text(
            self.request(Method::GET, "/openapi.yaml")?,
            "application/yaml",
        )
        .await
    }
}

/// The error for a failed answer: its problem document, when it is one (sent as
/// `application/problem+json`, with the status it says), or what it was instead.
async fn problem(response: reqwest::Response) -> Error {
    let status = response.status();
    let is_problem = response
        .headers()
        .get(CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|v| v.starts_with("application/problem+json"));
    let bytes = match response.bytes().await {
        Ok(b) => b,
        Err(e) => return Error::Transport(e),
    };
    match serde_json::from_slice::<Problem>(&bytes) {
        Ok(p) if is_problem && p.status == status.as_u16() => Error::Problem(Box::new(p)),
        _ => unexpected(status, &bytes),
    }
}

fn unexpected(status: StatusCode, body: &[u8]) -> Error {
    let body = String::from_utf8_lossy(&body[..body.len().min(512)]).into_owned();
    Error::Unexpected {
        status: status.as_u16(),
        body,
    }
}
