//! Request ids: the caller's when usable, else generated; echoed on the answer.

use std::convert::Infallible;
use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::task::{Context, Poll};

use axum::extract::Request;
use axum::http::{HeaderMap, HeaderName, HeaderValue};
use axum::response::Response;
use pin_project_lite::pin_project;
use tower::{Layer, Service};

/// The request-id header, taken from the client when present, else generated.
pub const REQUEST_ID: HeaderName = HeaderName::from_static("x-request-id");

/// The longest request id taken from a client.
pub const MAX_REQUEST_ID_LEN: usize = 128;

/// The request-id layer: a caller's `x-request-id` is kept when it is usable (see
/// [`MAX_REQUEST_ID_LEN`]), otherwise replaced by a generated one, which is set on the request
/// (for the span) and echoed on the response.
#[derive(Clone)]
pub struct RequestIds {
    ids: CountedRequestId,
}

/// The request-id layer (one counter for every route it wraps).
#[must_use]
pub fn request_ids() -> RequestIds {
    RequestIds {
        ids: CountedRequestId::new(),
    }
}

/// The service of [`RequestIds`].
#[derive(Clone)]
pub struct RequestIdService<S> {
    inner: S,
    ids: CountedRequestId,
}

simple_layer!(RequestIds => RequestIdService { ids });

impl<S> Service<Request> for RequestIdService<S>
where
    S: Service<Request, Response = Response, Error = Infallible>,
{
    type Response = Response;
    type Error = Infallible;
    type Future = RequestIdFuture<S::Future>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Infallible>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, mut req: Request) -> Self::Future {
        let id = match usable_request_id(req.headers()) {
            Some(id) => id.clone(),
            None => {
                let id = self.ids.next();
                // `insert` replaces every value a caller sent.
                req.headers_mut().insert(REQUEST_ID, id.clone());
                id
            }
        };
        RequestIdFuture {
            future: self.inner.call(req),
            id: Some(id),
        }
    }
}

pin_project! {
    /// Echoes the request id on the response.
    pub struct RequestIdFuture<F> {
        #[pin]
        future: F,
        id: Option<HeaderValue>,
    }
}

impl<F: Future<Output = Result<Response, Infallible>>> Future for RequestIdFuture<F> {
    type Output = Result<Response, Infallible>;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        let this = self.project();
        let Ok(mut response) = std::task::ready!(this.future.poll(cx));
        if let Some(id) = this.id.take() {
            response.headers_mut().entry(REQUEST_ID).or_insert(id);
        }
        Poll::Ready(Ok(response))
    }
}

/// A caller's `x-request-id` is taken as it is only when it is a short token (at most
/// [`MAX_REQUEST_ID_LEN`] bytes of letters, digits and `-._:/+=`) and the only one given:
/// anything else goes into no log and no answer, and the request gets a generated id.
fn usable_request_id(headers: &HeaderMap) -> Option<&HeaderValue> {
    let mut values = headers.get_all(&REQUEST_ID).iter();
    let (Some(value), None) = (values.next(), values.next()) else {
        return None;
    };
    let b = value.as_bytes();
    let usable = !b.is_empty()
        && b.len() <= MAX_REQUEST_ID_LEN
        && b.iter()
            .all(|c| c.is_ascii_alphanumeric() || b"-._:/+=".contains(c));
    usable.then_some(value)
}

/// Request ids without a system call per request: a random 64-bit prefix drawn once per
/// process (so replicas differ) and a counter, shaped like a UUID.
#[derive(Clone)]
struct CountedRequestId {
    prefix: u64,
    next: Arc<AtomicU64>,
}

impl CountedRequestId {
    fn new() -> Self {
        use std::hash::{BuildHasher, Hasher};
        // RandomState is seeded from the OS's randomness: a cheap 64-bit random number.
        let mut h = std::collections::hash_map::RandomState::new().build_hasher();
        h.write_u128(
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos()),
        );
        CountedRequestId {
            prefix: h.finish(),
            next: Arc::new(AtomicU64::new(0)),
        }
    }

    /// `pppppppp-pppp-pppp-nnnn-nnnnnnnnnnnn`: the prefix, then the counter, in hex.
    fn next(&self) -> HeaderValue {
        const HEX: &[u8; 16] = b"0123456789abcdef";
        let n = self.next.fetch_add(1, Ordering::Relaxed);
        let digits = (u128::from(self.prefix) << 64) | u128::from(n);
        let mut out = [b'-'; 36];
        let mut shift = 128;
        for (i, slot) in out.iter_mut().enumerate() {
            if matches!(i, 8 | 13 | 18 | 23) {
                continue;
            }
            shift -= 4;
            *slot = HEX[((digits >> shift) & 0xf) as usize];
        }
        HeaderValue::from_bytes(&out).unwrap_or(HeaderValue::from_static("-"))
    }
}
