//! A panic becomes a 500 problem+json that says nothing internal.

use std::any::Any;
use std::convert::Infallible;
use std::future::Future;
use std::panic::AssertUnwindSafe;
use std::pin::Pin;
use std::task::{Context, Poll};

use axum::extract::Request;
use axum::response::{IntoResponse, Response};
use pin_project_lite::pin_project;
use tower::{Layer, Service};

use super::OrAnswer;
use crate::api::error::ApiError;

/// The catch-panic layer: a panic in a handler (or a layer inside this one) becomes a 500
/// problem+json that says nothing internal; the panic message goes to the log.
#[derive(Clone, Copy)]
pub struct CatchPanic;

/// The catch-panic layer.
#[must_use]
pub fn catch_panic() -> CatchPanic {
    CatchPanic
}

/// The service of [`CatchPanic`].
#[derive(Clone)]
pub struct CatchPanicService<S> {
    inner: S,
}

simple_layer!(CatchPanic => CatchPanicService {});

impl<S> Service<Request> for CatchPanicService<S>
where
    S: Service<Request, Response = Response, Error = Infallible>,
{
    type Response = Response;
    type Error = Infallible;
    type Future = CatchPanicFuture<S::Future>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Infallible>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, req: Request) -> Self::Future {
        match std::panic::catch_unwind(AssertUnwindSafe(|| self.inner.call(req))) {
            Ok(future) => CatchPanicFuture {
                inner: OrAnswer::Inner { future },
            },
            Err(panic) => CatchPanicFuture {
                inner: OrAnswer::answer(panic_response(&*panic)),
            },
        }
    }
}

pin_project! {
    /// Polls the request's future, turning a panic into a 500.
    pub struct CatchPanicFuture<F> {
        #[pin]
        inner: OrAnswer<F>,
    }
}

impl<F: Future<Output = Result<Response, Infallible>>> Future for CatchPanicFuture<F> {
    type Output = Result<Response, Infallible>;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        let mut inner = self.project().inner;
        match std::panic::catch_unwind(AssertUnwindSafe(|| inner.as_mut().poll(cx))) {
            Ok(poll) => poll,
            Err(panic) => {
                // The future is spent: answer, and never poll it again.
                let response = panic_response(&*panic);
                inner.set(OrAnswer::Answer { response: None });
                Poll::Ready(Ok(response))
            }
        }
    }
}

/// A panic in a handler: log it, answer 500 with nothing internal.
fn panic_response(err: &(dyn Any + Send + 'static)) -> Response {
    let message = err
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| err.downcast_ref::<&str>().copied())
        .unwrap_or("non-string panic payload");
    tracing::error!(panic = message, "handler panicked");
    ApiError::Internal.into_response()
}
