//! What the layers' futures share: an answer given without calling the inner service.

use std::convert::Infallible;
use std::future::Future;
use std::pin::Pin;
use std::task::{Context, Poll};

use axum::response::{IntoResponse, Response};
use pin_project_lite::pin_project;

use crate::api::error::ApiError;

pin_project! {
    /// The inner service's future, or an answer given without calling it.
    #[project = OrAnswerProj]
    #[allow(missing_docs)]
    pub enum OrAnswer<F> {
        /// The request went on to the inner service.
        Inner { #[pin] future: F },
        /// The layer answered itself.
        Answer { response: Option<Response> },
    }
}

impl<F> OrAnswer<F> {
    pub(super) fn answer(response: Response) -> Self {
        OrAnswer::Answer {
            response: Some(response),
        }
    }
}

impl<F: Future<Output = Result<Response, Infallible>>> Future for OrAnswer<F> {
    type Output = Result<Response, Infallible>;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        match self.project() {
            OrAnswerProj::Inner { future } => future.poll(cx),
            OrAnswerProj::Answer { response } => {
                Poll::Ready(Ok(response.take().unwrap_or_else(|| {
                    ApiError::Internal.into_response() // polled after completion: a bug
                })))
            }
        }
    }
}
