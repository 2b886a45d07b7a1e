//! The extractors: a JSON body, a query string, and the `Accept` header. Every way a request
//! can be wrong becomes an [`ApiError`], so it is answered with problem+json.

use axum::body::Bytes;
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::request::Parts;
use axum::http::{HeaderMap, StatusCode, header};
use serde::de::DeserializeOwned;

use super::accept::{Format, negotiate};
use super::decode;
use super::error::ApiError;
use crate::wire::FieldError;

/// The configured body limit, put in each request's extensions so rejections can cite it.
#[derive(Debug, Clone, Copy)]
pub struct BodyLimit(pub usize);

/// A JSON body decoded into `T` ([`decode::json`]): 415 when it is not JSON or comes with a
/// content coding (`Content-Encoding` other than `identity`), 413 when it is
/// too large, 400 when it is malformed, 422 when it does not fit `T` or a query string comes
/// with it (the input is the body alone: a query would be ignored).
#[derive(Debug, Clone, Copy, Default)]
pub struct ApiJson<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned> FromRequest<S> for ApiJson<T> {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, ApiError> {
        if !is_json(req.headers()) {
            return Err(ApiError::UnsupportedMediaType);
        }
        if !is_identity(req.headers()) {
            return Err(ApiError::UnsupportedEncoding);
        }
        if let Some(query) = req.uri().query().filter(|q| !q.is_empty()) {
            let name = query
                .split('&')
                .filter_map(|pair| pair.split('=').next())
                .find(|key| !key.is_empty())
                .unwrap_or("");
            return Err(ApiError::Invalid(vec![FieldError::new(
                format!("/{}", decode::escape(name)),
                "unknown query parameter: this endpoint takes its input in the JSON body only",
            )]));
        }
        let limit = req.extensions().get::<BodyLimit>().map_or(0, |l| l.0);
        let bytes = Bytes::from_request(req, state).await.map_err(|rejection| {
            if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::PayloadTooLarge(limit)
            } else {
                ApiError::Malformed(FieldError::new("", "the body could not be read"))
            }
        })?;
        decode::json(&bytes).map(ApiJson)
    }
}

/// Whether the request says its body is JSON (`application/json` or `application/*+json`).
fn is_json(headers: &HeaderMap) -> bool {
    let Some(Ok(value)) = headers.get(header::CONTENT_TYPE).map(|v| v.to_str()) else {
        return false;
    };
    let essence = value
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase();
    essence == "application/json"
        || (essence.starts_with("application/") && essence.ends_with("+json"))
}

/// Whether the body is sent as it is: no `Content-Encoding`, or only `identity` codings
/// (RFC 9110 §8.4; a list may come in several fields, with empty elements). Anything else
/// (`gzip`, `br`, a value that is not text) is a coding this service does not decode.
fn is_identity(headers: &HeaderMap) -> bool {
    headers.get_all(header::CONTENT_ENCODING).iter().all(|v| {
        v.to_str().is_ok_and(|v| {
            v.split(',')
                .map(str::trim)
                .all(|coding| coding.is_empty() || coding.eq_ignore_ascii_case("identity"))
        })
    })
}

/// A query string decoded into `T` ([`decode::query`]); `T` should refuse unknown keys.
#[derive(Debug, Clone, Copy, Default)]
pub struct ApiQuery<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned> FromRequestParts<S> for ApiQuery<T> {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, ApiError> {
        decode::query(parts.uri.query().unwrap_or("")).map(ApiQuery)
    }
}

/// The best of `offered` for the request's `Accept` (RFC 9110 §12.5.1); an `Accept` that is
/// not visible ASCII counts as absent.
fn negotiated(parts: &Parts, offered: &'static [Format]) -> Result<Format, ApiError> {
    let accept = parts
        .headers
        .get(header::ACCEPT)
        .and_then(|v| v.to_str().ok());
    negotiate(accept, offered).ok_or(ApiError::NotAcceptable(offered))
}

/// For the endpoints that answer only in JSON: the request's `Accept` allows JSON (or says
/// nothing), else 406, checked before the body is read.
#[derive(Debug, Clone, Copy)]
pub struct JsonOnly;

impl<S: Send + Sync> FromRequestParts<S> for JsonOnly {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, ApiError> {
        negotiated(parts, &[Format::Json]).map(|_| JsonOnly)
    }
}

/// For the endpoints that answer in JSON or CSV: the format the request's `Accept` prefers
/// (JSON on a tie), else 406, checked before the body is read.
impl<S: Send + Sync> FromRequestParts<S> for Format {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, ApiError> {
        negotiated(parts, &[Format::Json, Format::Csv])
    }
}

/// For `/control/plan`: JSON, or with `horizon` the plan drawn as SVG; the format the
/// request's `Accept` prefers (JSON on a tie), else 406, checked before the body is read.
#[derive(Debug, Clone, Copy)]
pub struct JsonOrSvg(pub Format);

impl<S: Send + Sync> FromRequestParts<S> for JsonOrSvg {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, ApiError> {
        negotiated(parts, &[Format::Json, Format::Svg]).map(JsonOrSvg)
    }
}
