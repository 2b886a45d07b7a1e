//! The head and body limits: 414, 431, and 413 for a declared length over the limit.

use std::convert::Infallible;
use std::task::{Context, Poll};

use axum::body::HttpBody;
use axum::extract::{DefaultBodyLimit, Request};
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use tower::{Layer, Service};

use super::OrAnswer;
use crate::api::error::ApiError;
use crate::api::extract::BodyLimit;

/// The longest request target (path and query) served; longer ones get 414 problem+json.
/// (hyper itself answers an empty 414 beyond 65,534 bytes, before this layer sees the request.)
pub const MAX_URI_BYTES: usize = 8 * 1024;

/// The most bytes of header fields served (names, values and their separators); more get 431
/// problem+json. (hyper itself answers an empty 431 for more than 100 fields, or a head
/// larger than its read buffer, about 400 KiB.)
pub const MAX_HEADER_BYTES: usize = 32 * 1024;

/// The admission layer: a request target over [`MAX_URI_BYTES`] is answered 414, header
/// fields over [`MAX_HEADER_BYTES`] 431, and a body declared (`Content-Length`) larger than
/// the body limit 413 at once, before any of it is read (the connection then closes). A body
/// that turns out larger than its declaration said, or was sent without one, is cut at the
/// limit when it is read (413 from the JSON extractor). Requests without a body pass with no
/// more than the two length checks.
#[derive(Clone, Copy)]
pub struct Admission {
    body_limit: usize,
}

/// The admission layer, with this body limit in bytes.
#[must_use]
pub fn admission(body_limit: usize) -> Admission {
    Admission { body_limit }
}

/// The service of [`Admission`].
#[derive(Clone)]
pub struct AdmissionService<S> {
    inner: S,
    body_limit: usize,
}

simple_layer!(Admission => AdmissionService { body_limit });

impl<S> Service<Request> for AdmissionService<S>
where
    S: Service<Request, Response = Response, Error = Infallible>,
{
    type Response = Response;
    type Error = Infallible;
    type Future = OrAnswer<S::Future>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Infallible>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, mut req: Request) -> Self::Future {
        let uri = req.uri();
        let target = uri.path_and_query().map_or(0, |pq| pq.as_str().len())
            + uri.authority().map_or(0, |a| a.as_str().len());
        if target > MAX_URI_BYTES {
            return OrAnswer::answer(ApiError::UriTooLong(MAX_URI_BYTES).into_response());
        }
        let fields: usize = req
            .headers()
            .iter()
            .map(|(name, value)| name.as_str().len() + value.len() + 4)
            .sum();
        if fields > MAX_HEADER_BYTES {
            return OrAnswer::answer(ApiError::HeadersTooLarge(MAX_HEADER_BYTES).into_response());
        }
        if !req.body().is_end_stream() {
            let limit = self.body_limit;
            let declared = req
                .headers()
                .get(header::CONTENT_LENGTH)
                .and_then(|v| v.to_str().ok()?.parse::<u64>().ok());
            if declared.is_some_and(|n| n > limit as u64) {
                let mut response = ApiError::PayloadTooLarge(limit).into_response();
                // The body is never read: the connection cannot carry another request.
                response
                    .headers_mut()
                    .insert(header::CONNECTION, HeaderValue::from_static("close"));
                return OrAnswer::answer(response);
            }
            DefaultBodyLimit::max(limit).apply(&mut req);
            req.extensions_mut().insert(BodyLimit(limit));
        }
        OrAnswer::Inner {
            future: self.inner.call(req),
        }
    }
}
