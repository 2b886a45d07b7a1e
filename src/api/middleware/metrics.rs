//! Request counts and latencies per method, route template and status.

use std::convert::Infallible;
use std::future::Future;
use std::pin::Pin;
use std::sync::{Arc, OnceLock};
use std::task::{Context, Poll};
use std::time::{Duration, Instant};

use axum::extract::{MatchedPath, Request};
use axum::http::Method;
use axum::response::Response;
use pin_project_lite::pin_project;
use tower::{Layer, Service};

/// The metric names.
const REQUESTS_TOTAL: &str = "compass_gait_http_requests_total";
const REQUEST_DURATION: &str = "compass_gait_http_request_duration_seconds";
const REQUESTS_ABANDONED: &str = "compass_gait_http_requests_abandoned_total";

/// The methods with a label of their own (any other is `other`).
const METHODS: [&str; 8] = [
    "GET", "POST", "HEAD", "OPTIONS", "PUT", "DELETE", "PATCH", "other",
];

/// The statuses the service answers with, with a cached series each; any other code is
/// labelled with its number and looked up per request.
const STATUSES: [(u16, &str); 15] = [
    (200, "200"),
    (204, "204"),
    (400, "400"),
    (404, "404"),
    (405, "405"),
    (406, "406"),
    (408, "408"),
    (413, "413"),
    (414, "414"),
    (415, "415"),
    (422, "422"),
    (431, "431"),
    (500, "500"),
    (503, "503"),
    (504, "504"),
];

/// The metrics layer: counts every request and records its latency in
/// `compass_gait_http_requests_total` and `compass_gait_http_request_duration_seconds`, by
/// method, route template (`unmatched` for unknown paths) and status; a request dropped before
/// it answered (its client went away) is counted in
/// `compass_gait_http_requests_abandoned_total`, by method and route.
#[derive(Clone, Copy)]
pub struct RecordMetrics;

/// The metrics layer.
#[must_use]
pub fn record_metrics() -> RecordMetrics {
    RecordMetrics
}

impl<S> Layer<S> for RecordMetrics {
    type Service = MetricsService<S>;

    /// `Router::layer` calls this once per route (and method), so each service keeps the
    /// series of its own route.
    fn layer(&self, inner: S) -> MetricsService<S> {
        MetricsService {
            inner,
            series: Arc::new(RouteSeries::default()),
        }
    }
}

/// The service of [`RecordMetrics`].
#[derive(Clone)]
pub struct MetricsService<S> {
    inner: S,
    series: Arc<RouteSeries>,
}

/// The metric handles of one route, by method and status, each registered on first use.
struct RouteSeries {
    /// The route template this service serves, learnt from its first request.
    route: OnceLock<Box<str>>,
    handles: Box<[OnceLock<Series>]>,
    abandoned: [OnceLock<metrics::Counter>; METHODS.len()],
}

impl Default for RouteSeries {
    fn default() -> Self {
        RouteSeries {
            route: OnceLock::new(),
            handles: (0..METHODS.len() * STATUSES.len())
                .map(|_| OnceLock::new())
                .collect(),
            abandoned: Default::default(),
        }
    }
}

/// The counter and histogram of one (method, route, status).
struct Series {
    requests: metrics::Counter,
    duration: metrics::Histogram,
}

impl Series {
    fn register(method: &'static str, route: &str, status: metrics::SharedString) -> Self {
        let labels = [
            metrics::Label::from_static_parts("method", method),
            metrics::Label::new("route", route.to_owned()),
            metrics::Label::new("status", status),
        ];
        Series {
            requests: metrics::counter!(REQUESTS_TOTAL, labels.to_vec()),
            duration: metrics::histogram!(REQUEST_DURATION, labels.to_vec()),
        }
    }

    fn record(&self, latency: Duration) {
        self.requests.increment(1);
        self.duration.record(latency.as_secs_f64());
    }
}

impl<S> Service<Request> for MetricsService<S>
where
    S: Service<Request, Response = Response, Error = Infallible>,
{
    type Response = Response;
    type Error = Infallible;
    type Future = MetricsFuture<S::Future>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Infallible>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, req: Request) -> Self::Future {
        let route = req
            .extensions()
            .get::<MatchedPath>()
            .map_or("unmatched", MatchedPath::as_str);
        let ours = self.series.route.get_or_init(|| route.into());
        // Not this service's own route (not expected with `Router::layer`): no cache.
        let route = (&**ours != route).then(|| route.to_owned());
        let method = match *req.method() {
            Method::GET => 0,
            Method::POST => 1,
            Method::HEAD => 2,
            Method::OPTIONS => 3,
            Method::PUT => 4,
            Method::DELETE => 5,
            Method::PATCH => 6,
            _ => 7,
        };
        MetricsFuture {
            future: self.inner.call(req),
            series: self.series.clone(),
            method,
            route,
            started: Instant::now(),
            done: false,
        }
    }
}

pin_project! {
    /// Records the request in its series once the response is there, or as abandoned when it
    /// is dropped before (the client went away, or the server stopped).
    pub struct MetricsFuture<F> {
        #[pin]
        future: F,
        series: Arc<RouteSeries>,
        method: usize,
        route: Option<String>,
        started: Instant,
        done: bool,
    }

    impl<F> PinnedDrop for MetricsFuture<F> {
        fn drop(this: Pin<&mut Self>) {
            let this = this.project();
            if *this.done {
                return;
            }
            let method = METHODS[*this.method];
            match this.route.as_deref() {
                None => {
                    let route = this.series.route.get().map_or("unmatched", |r| r);
                    this.series.abandoned[*this.method]
                        .get_or_init(|| abandoned_counter(method, route))
                        .increment(1);
                }
                Some(route) => abandoned_counter(method, route).increment(1),
            }
        }
    }
}

/// The counter of requests of (method, route) dropped before they answered.
fn abandoned_counter(method: &'static str, route: &str) -> metrics::Counter {
    metrics::counter!(
        REQUESTS_ABANDONED,
        "method" => method,
        "route" => route.to_owned()
    )
}

impl<F: Future<Output = Result<Response, Infallible>>> Future for MetricsFuture<F> {
    type Output = Result<Response, Infallible>;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        let this = self.project();
        let Ok(response) = std::task::ready!(this.future.poll(cx));
        *this.done = true;
        let latency = this.started.elapsed();
        let code = response.status().as_u16();
        let method = METHODS[*this.method];
        let known = STATUSES.iter().position(|&(c, _)| c == code);
        match (known, this.route.as_deref()) {
            (Some(status), None) => {
                let route = this.series.route.get().map_or("unmatched", |r| r);
                this.series.handles[*this.method * STATUSES.len() + status]
                    .get_or_init(|| Series::register(method, route, STATUSES[status].1.into()))
                    .record(latency);
            }
            (known, route) => {
                let route = route.unwrap_or_else(|| this.series.route.get().map_or("", |r| r));
                let status = known.map_or_else(
                    || metrics::SharedString::from(code.to_string()),
                    |i| STATUSES[i].1.into(),
                );
                Series::register(method, route, status).record(latency);
            }
        }
        Poll::Ready(Ok(response))
    }
}
