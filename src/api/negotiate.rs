//! Content negotiation for the endpoints that answer in JSON or CSV (`Accept` header).

use axum::extract::FromRequestParts;
use axum::http::request::Parts;
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};

use super::error::ApiError;

/// The media type of CSV answers.
pub const TEXT_CSV: &str = "text/csv; charset=utf-8";

/// The format the client accepts, JSON preferred on a tie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// `application/json`.
    Json,
    /// `text/csv`.
    Csv,
}

impl Format {
    /// The best of JSON and CSV for an `Accept` header value (RFC 9110 §12.5.1, with q-values);
    /// `None` when it accepts neither.
    #[must_use]
    pub fn from_accept(accept: Option<&str>) -> Option<Format> {
        let (json, csv) = qualities(accept);
        if json <= 0.0 && csv <= 0.0 {
            None
        } else if csv > json {
            Some(Format::Csv)
        } else {
            Some(Format::Json)
        }
    }
}

/// The q-values an `Accept` header gives JSON and CSV (1 and 1 when it says nothing).
fn qualities(accept: Option<&str>) -> (f64, f64) {
    let Some(accept) = accept.filter(|a| !a.trim().is_empty()) else {
        return (1.0, 1.0);
    };
    let (mut json, mut csv) = (0.0_f64, 0.0_f64);
    for range in accept.split(',') {
        let mut parts = range.split(';');
        let media = parts.next().unwrap_or("").trim().to_ascii_lowercase();
        let q = parts
            .filter_map(|p| {
                p.trim()
                    .strip_prefix("q=")
                    .and_then(|v| v.trim().parse::<f64>().ok())
            })
            .next()
            .unwrap_or(1.0)
            .clamp(0.0, 1.0);
        match media.as_str() {
            "application/json" => json = json.max(q),
            "text/csv" => csv = csv.max(q),
            "*/*" => {
                json = json.max(q);
                csv = csv.max(q);
            }
            "application/*" => json = json.max(q),
            "text/*" => csv = csv.max(q),
            _ => {}
        }
    }
    (json, csv)
}

/// For the endpoints that answer only in JSON: the request's `Accept` allows JSON (or says
/// nothing), else 406.
#[derive(Debug, Clone, Copy)]
pub struct JsonOnly;

impl<S: Send + Sync> FromRequestParts<S> for JsonOnly {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, Self::Rejection> {
        let Some(accept) = parts.headers.get(header::ACCEPT) else {
            return Ok(JsonOnly);
        };
        let accept = accept.to_str().ok();
        if qualities(accept).0 > 0.0 {
            Ok(JsonOnly)
        } else {
            Err(ApiError::NotAcceptable("application/json"))
        }
    }
}

impl<S: Send + Sync> FromRequestParts<S> for Format {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, Self::Rejection> {
        let accept = parts
            .headers
            .get(header::ACCEPT)
            .and_then(|v| v.to_str().ok());
        Format::from_accept(accept).ok_or(ApiError::NotAcceptable("application/json or text/csv"))
    }
}

/// An optional number as a CSV cell (empty when absent).
pub(crate) fn csv_cell(x: Option<f64>) -> String {
    x.map(|v| v.to_string()).unwrap_or_default()
}

/// A CSV body as a response.
#[must_use]
pub fn csv_response(body: String) -> Response {
    (
        [(header::CONTENT_TYPE, HeaderValue::from_static(TEXT_CSV))],
        body,
    )
        .into_response()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accept_headers_choose_the_format() {
        assert_eq!(Format::from_accept(None), Some(Format::Json));
        assert_eq!(Format::from_accept(Some("text/csv")), Some(Format::Csv));
        assert_eq!(Format::from_accept(Some("*/*")), Some(Format::Json));
        assert_eq!(
            Format::from_accept(Some("text/csv;q=0.5, application/json;q=0.4")),
            Some(Format::Csv)
        );
        assert_eq!(
            Format::from_accept(Some("application/json, text/csv")),
            Some(Format::Json)
        );
        assert_eq!(Format::from_accept(Some("image/png")), None);
        assert_eq!(Format::from_accept(Some("text/csv;q=0")), None);
    }

    #[test]
    fn json_only_routes_take_any_accept_that_allows_json() {
        let json = |a: Option<&str>| qualities(a).0 > 0.0;
        for ok in [
            None,
            Some(""),
            Some("*/*"),
            Some("application/json"),
            Some("application/*"),
            Some("application/problem+json, application/json"),
            Some("text/csv, application/json;q=0.1"),
        ] {
            assert!(json(ok), "{ok:?}");
        }
        for no in [
            Some("text/csv"),
            Some("image/png"),
            Some("application/json;q=0"),
            // Only errors acceptable: a success is JSON, which it does not allow.
            Some("application/problem+json"),
        ] {
            assert!(!json(no), "{no:?}");
        }
    }
}
