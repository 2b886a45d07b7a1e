//! CORS, run only for the requests it concerns.

use std::convert::Infallible;
use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context, Poll};

use axum::body::Body;
use axum::extract::Request;
use axum::http::{HeaderMap, HeaderValue, Method, header};
use axum::response::Response;
use pin_project_lite::pin_project;
use tower::{Layer, Service};
use tower_http::cors::{AllowOrigin, CorsLayer};

use super::REQUEST_ID;

/// The CORS layer for these origins (`*` for any), or `None` when the list is empty (CORS
/// off). Only browsers' cross-origin requests carry `Origin`: requests with one (and
/// preflights) go through tower-http's `CorsLayer`; the rest get, without running it, the same
/// headers it would have added to them (its `Vary`, and the allow-origin and expose headers
/// that it puts on every answer).
#[must_use]
pub fn cors(origins: &[&str]) -> Option<Cors> {
    if origins.is_empty() {
        return None;
    }
    let allow = if origins.contains(&"*") {
        AllowOrigin::any()
    } else {
        AllowOrigin::list(origins.iter().filter_map(|o| HeaderValue::from_str(o).ok()))
    };
    let layer = CorsLayer::new()
        .allow_origin(allow)
        .allow_methods([Method::GET, Method::POST])
        .allow_headers([header::CONTENT_TYPE, header::ACCEPT, REQUEST_ID])
        .expose_headers([REQUEST_ID, header::RETRY_AFTER]);
    let without_origin = headers_for_requests_without_origin(&layer);
    Some(Cors {
        layer: Arc::new(layer),
        without_origin: Arc::new(without_origin),
    })
}

/// What tower-http's CORS layer adds to the answer of a request without `Origin`: found by
/// asking it once, so that the two paths cannot drift apart.
fn headers_for_requests_without_origin(layer: &CorsLayer) -> HeaderMap {
    let answer =
        |_req: Request| std::future::ready(Ok::<_, Infallible>(Response::new(Body::empty())));
    let mut service = layer.layer(tower::service_fn(answer));
    let request = Request::get("/").body(Body::empty()).unwrap_or_default();
    let mut future = std::pin::pin!(service.call(request));
    let mut cx = Context::from_waker(std::task::Waker::noop());
    match future.as_mut().poll(&mut cx) {
        Poll::Ready(Ok(response)) => response.headers().clone(),
        Poll::Pending => HeaderMap::new(),
    }
}

/// The CORS layer (see [`cors`]).
#[derive(Clone)]
pub struct Cors {
    layer: Arc<CorsLayer>,
    without_origin: Arc<HeaderMap>,
}

/// The service of [`Cors`].
#[derive(Clone)]
pub struct CorsService<S> {
    inner: S,
    layer: Arc<CorsLayer>,
    without_origin: Arc<HeaderMap>,
}

simple_layer!(Cors => CorsService { layer, without_origin });

impl<S> Service<Request> for CorsService<S>
where
    S: Service<Request, Response = Response, Error = Infallible> + Clone,
{
    type Response = Response;
    type Error = Infallible;
    type Future = CorsFuture<S::Future>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Infallible>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, req: Request) -> Self::Future {
        if req.headers().contains_key(header::ORIGIN) || req.method() == Method::OPTIONS {
            // The inner service that was polled ready goes into the CORS service; a clone
            // stays for the next request.
            let clone = self.inner.clone();
            let ready = std::mem::replace(&mut self.inner, clone);
            CorsFuture::Cors {
                future: self.layer.layer(ready).call(req),
            }
        } else {
            CorsFuture::Plain {
                future: self.inner.call(req),
                headers: self.without_origin.clone(),
            }
        }
    }
}

pin_project! {
    /// A CORS request through tower-http, or any other with the headers it would have got.
    #[project = CorsProj]
    #[allow(missing_docs)]
    pub enum CorsFuture<F> {
        /// Through tower-http's CORS service.
        Cors { #[pin] future: tower_http::cors::ResponseFuture<F> },
        /// Not a CORS request.
        Plain { #[pin] future: F, headers: Arc<HeaderMap> },
    }
}

impl<F: Future<Output = Result<Response, Infallible>>> Future for CorsFuture<F> {
    type Output = Result<Response, Infallible>;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        match self.project() {
            CorsProj::Cors { future } => future.poll(cx),
            CorsProj::Plain { future, headers } => {
                let Ok(mut response) = std::task::ready!(future.poll(cx));
                for (name, value) in headers.iter() {
                    if name == header::VARY {
                        response.headers_mut().append(name, value.clone());
                    } else {
                        response.headers_mut().insert(name, value.clone());
                    }
                }
                Poll::Ready(Ok(response))
            }
        }
    }
}
