//! The request span and the access-log line.

use std::convert::Infallible;
use std::fmt;
use std::future::Future;
use std::pin::Pin;
use std::task::{Context, Poll};
use std::time::{Duration, Instant};

use axum::extract::Request;
use axum::http::Uri;
use axum::response::Response;
use pin_project_lite::pin_project;
use tower::{Layer, Service};

use super::REQUEST_ID;

/// The longest request target written into a log line.
const MAX_LOGGED_URI: usize = 1024;

/// The span and access-log layer: each request runs in an `info` span `request` with its
/// method, target and request id (recorded once, when the span is made), and ends with one
/// `info` line with its status and latency. Health checks (`/healthz`, `/readyz`: every few
/// seconds from every prober) are logged at `debug`. With the level off, it costs a filter
/// check.
#[derive(Clone, Copy)]
pub struct AccessLog;

/// The span and access-log layer.
#[must_use]
pub fn access_log() -> AccessLog {
    AccessLog
}

/// The service of [`AccessLog`].
#[derive(Clone)]
pub struct AccessLogService<S> {
    inner: S,
}

simple_layer!(AccessLog => AccessLogService {});

impl<S> Service<Request> for AccessLogService<S>
where
    S: Service<Request, Response = Response, Error = Infallible>,
{
    type Response = Response;
    type Error = Infallible;
    type Future = AccessLogFuture<S::Future>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Infallible>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, req: Request) -> Self::Future {
        let id = req
            .headers()
            .get(REQUEST_ID)
            .and_then(|id| id.to_str().ok())
            .unwrap_or("-");
        let health = matches!(req.uri().path(), "/healthz" | "/readyz");
        let (method, uri) = (req.method(), Bounded(req.uri()));
        let span = if health {
            tracing::debug_span!("request", %method, %uri, request_id = id)
        } else {
            tracing::info_span!("request", %method, %uri, request_id = id)
        };
        // Timed when there is a line to write (the span can be off while its line is on, as
        // with `--log warn,tower_http=info`).
        let logged = !span.is_disabled()
            || if health {
                tracing::enabled!(target: "tower_http::trace::on_response", tracing::Level::DEBUG)
            } else {
                tracing::enabled!(target: "tower_http::trace::on_response", tracing::Level::INFO)
            };
        let started = logged.then(Instant::now);
        let future = {
            let _entered = span.enter();
            // The same target as the access log always had (tower-http's), so that existing
            // `--log` filters select the same lines.
            tracing::debug!(target: "tower_http::trace::on_request", "started processing request");
            self.inner.call(req)
        };
        AccessLogFuture {
            future,
            span,
            started,
            health,
        }
    }
}

pin_project! {
    /// Runs the request inside its span, and logs its end: its answer, or that it was
    /// abandoned (dropped before it answered: the client went away, or the server stopped).
    pub struct AccessLogFuture<F> {
        #[pin]
        future: F,
        span: tracing::Span,
        // Set while the request is logged and has not answered yet.
        started: Option<Instant>,
        // A health check: its lines are at `debug`.
        health: bool,
    }

    impl<F> PinnedDrop for AccessLogFuture<F> {
        fn drop(this: Pin<&mut Self>) {
            let this = this.project();
            if let Some(started) = this.started.take() {
                this.span.in_scope(|| {
                    tracing::info!(
                        target: "tower_http::trace::on_response",
                        latency = %Micros(started.elapsed()),
                        "abandoned before its answer"
                    );
                });
            }
        }
    }
}

impl<F: Future<Output = Result<Response, Infallible>>> Future for AccessLogFuture<F> {
    type Output = Result<Response, Infallible>;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        let this = self.project();
        let _entered = this.span.enter();
        let Ok(response) = std::task::ready!(this.future.poll(cx));
        if let Some(started) = this.started.take() {
            let (latency, status) = (Micros(started.elapsed()), response.status().as_u16());
            if *this.health {
                tracing::debug!(target: "tower_http::trace::on_response", %latency, status, "finished processing request");
            } else {
                tracing::info!(target: "tower_http::trace::on_response", %latency, status, "finished processing request");
            }
        }
        Poll::Ready(Ok(response))
    }
}

/// A latency as the access log writes it: whole microseconds.
struct Micros(Duration);

impl fmt::Display for Micros {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} μs", self.0.as_micros())
    }
}

/// A request target as the log writes it: at most [`MAX_LOGGED_URI`] bytes.
struct Bounded<'a>(&'a Uri);

impl fmt::Display for Bounded<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let target = self.0.path_and_query().map_or("/", |pq| pq.as_str());
        if self.0.authority().is_none() && target.len() <= MAX_LOGGED_URI {
            return f.write_str(target);
        }
        let full = self.0.to_string();
        match full.char_indices().nth(MAX_LOGGED_URI) {
            Some((end, _)) => write!(f, "{}…", &full[..end]),
            None => f.write_str(&full),
        }
    }
}
