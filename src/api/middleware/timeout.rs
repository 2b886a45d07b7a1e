//! The request timeout: 503 when the server is slow, 408 when the client is.

use std::convert::Infallible;
use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::task::{Context, Poll};
use std::time::Duration;

use axum::body::{Body, Bytes, HttpBody};
use axum::extract::Request;
use axum::response::{IntoResponse, Response};
use http_body::{Frame, SizeHint};
use pin_project_lite::pin_project;
use tower::{Layer, Service};

use crate::api::error::ApiError;

/// The timeout layer: a request that takes longer than the limit is answered 408 (and its
/// connection closed) when at that moment the handler was waiting for the client to send more
/// of its body, the client's fault, and 503 with `Retry-After` when the server itself was too
/// slow. The timer is armed only once the request has to wait (a handler that answers at its
/// first poll never touches the timer wheel), and only a request with a body gets the watcher
/// that tells the two apart.
#[derive(Clone, Copy)]
pub struct RequestTimeout {
    limit: Duration,
}

/// The timeout layer, with this limit.
#[must_use]
pub fn request_timeout(limit: Duration) -> RequestTimeout {
    RequestTimeout { limit }
}

/// The service of [`RequestTimeout`].
#[derive(Clone)]
pub struct TimeoutService<S> {
    inner: S,
    limit: Duration,
}

simple_layer!(RequestTimeout => TimeoutService { limit });

impl<S> Service<Request> for TimeoutService<S>
where
    S: Service<Request, Response = Response, Error = Infallible>,
{
    type Response = Response;
    type Error = Infallible;
    type Future = TimeoutFuture<S::Future>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Infallible>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, req: Request) -> Self::Future {
        let started = tokio::time::Instant::now();
        // A request without a body (most GETs) cannot stall on it: no wrapper, no allocation.
        let (req, waiting) = if req.body().is_end_stream() {
            (req, None)
        } else {
            let waiting = Arc::new(AtomicBool::new(false));
            let watched = waiting.clone();
            let req = req.map(|inner| {
                Body::new(WatchedBody {
                    inner,
                    waiting: watched,
                })
            });
            (req, Some(waiting))
        };
        TimeoutFuture {
            future: self.inner.call(req),
            timer: None,
            deadline: started + self.limit,
            waiting,
        }
    }
}

pin_project! {
    /// The request's future against its deadline.
    pub struct TimeoutFuture<F> {
        #[pin]
        future: F,
        timer: Option<Pin<Box<tokio::time::Sleep>>>,
        deadline: tokio::time::Instant,
        waiting: Option<Arc<AtomicBool>>,
    }
}

impl<F: Future<Output = Result<Response, Infallible>>> Future for TimeoutFuture<F> {
    type Output = Result<Response, Infallible>;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        let this = self.project();
        if let Poll::Ready(response) = this.future.poll(cx) {
            return Poll::Ready(response);
        }
        let deadline = *this.deadline;
        let timer = this
            .timer
            .get_or_insert_with(|| Box::pin(tokio::time::sleep_until(deadline)));
        std::task::ready!(timer.as_mut().poll(cx));
        let slow_client = this
            .waiting
            .as_ref()
            .is_some_and(|w| w.load(Ordering::Relaxed));
        Poll::Ready(Ok(if slow_client {
            ApiError::RequestTimeout.into_response()
        } else {
            ApiError::Timeout.into_response()
        }))
    }
}

/// A request body that records whether its reader is waiting on the client: whether its last
/// poll found no data yet. (The flag outlives the body: the timeout drops the request, body
/// and all, before it reads the flag.)
struct WatchedBody {
    inner: Body,
    waiting: Arc<AtomicBool>,
}

impl HttpBody for WatchedBody {
    type Data = Bytes;
    type Error = axum::Error;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Bytes>, axum::Error>>> {
        let poll = Pin::new(&mut self.inner).poll_frame(cx);
        self.waiting.store(poll.is_pending(), Ordering::Relaxed);
        poll
    }

    fn is_end_stream(&self) -> bool {
        self.inner.is_end_stream()
    }

    fn size_hint(&self) -> SizeHint {
        self.inner.size_hint()
    }
}
