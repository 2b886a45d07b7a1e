//! The JSON body extractor: every way a body can be wrong becomes a problem+json answer with a
//! JSON pointer to the offending value.

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::{HeaderMap, header};
use serde::Deserialize;
use serde::de::DeserializeOwned;
use serde_path_to_error::Segment;

use super::error::{ApiError, FieldError};

mod strict;

/// The configured body limit, put in each request's extensions so rejections can cite it.
#[derive(Debug, Clone, Copy)]
pub struct BodyLimit(pub usize);

/// `Json<T>` with problem+json rejections: 415 when the body is not JSON, 413 when it is too
/// large, 400 when it is malformed, 422 when it does not fit `T` (wrong type, unknown key,
/// missing key), each with the pointer to the offending value.
#[derive(Debug, Clone, Copy, Default)]
pub struct ApiJson<T>(pub T);

impl<S, T> FromRequest<S> for ApiJson<T>
where
    T: DeserializeOwned,
    S: Send + Sync,
{
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        if !is_json(req.headers()) {
            return Err(ApiError::UnsupportedMediaType);
        }
        let limit = req.extensions().get::<BodyLimit>().map_or(0, |l| l.0);
        let bytes = Bytes::from_request(req, state).await.map_err(|rejection| {
            if rejection.status() == axum::http::StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::PayloadTooLarge(limit)
            } else {
                ApiError::Malformed(FieldError::new("", "the body could not be read"))
            }
        })?;
        parse(&bytes).map(ApiJson)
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

/// Decodes a JSON body into `T`, mapping each failure to its status and pointer.
///
/// # Errors
/// [`ApiError::Malformed`] for bad syntax or trailing data, [`ApiError::Invalid`] for a body
/// that does not fit `T`.
pub fn parse<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, ApiError> {
    // The fast path: no path tracking (it allocates a string per key). Only a body that fails
    // is decoded again, with the path, to say where.
    let mut de = serde_json::Deserializer::from_slice(bytes);
    if let Ok(value) = T::deserialize(strict::Strict(&mut de))
        && de.end().is_ok()
    {
        return Ok(value);
    }
    let mut de = serde_json::Deserializer::from_slice(bytes);
    // Strict: a struct only from a JSON object, never from an array of its fields.
    let value: T = serde_path_to_error::deserialize(strict::Strict(&mut de)).map_err(|e| {
        let mut pointer = pointer_of(e.path());
        let inner = e.inner();
        let message = inner.to_string();
        match inner.classify() {
            // A body that does not fit is only "invalid" if it is JSON at all.
            serde_json::error::Category::Data if !well_formed(bytes) => ApiError::Malformed(
                FieldError::new("", "malformed JSON: the body is not one JSON value"),
            ),
            serde_json::error::Category::Data => {
                // Name the key itself, not the object holding it.
                for prefix in ["unknown field `", "missing field `"] {
                    if let Some(rest) = message.strip_prefix(prefix)
                        && let Some(end) = rest.find('`')
                    {
                        let key = format!("/{}", escape(&rest[..end]));
                        if !pointer.ends_with(&key) {
                            pointer.push_str(&key);
                        }
                    }
                }
                ApiError::Invalid(vec![FieldError::new(pointer, message)])
            }
            _ => ApiError::Malformed(FieldError::new(
                pointer,
                format!("malformed JSON: {message}"),
            )),
        }
    })?;
    de.end()
        .map_err(|e| ApiError::Malformed(FieldError::new("", format!("malformed JSON: {e}"))))?;
    Ok(value)
}

/// Whether `bytes` is exactly one JSON value (checked only on the error path).
fn well_formed(bytes: &[u8]) -> bool {
    let mut de = serde_json::Deserializer::from_slice(bytes);
    serde::de::IgnoredAny::deserialize(&mut de).is_ok() && de.end().is_ok()
}

/// RFC 6901 pointer of a deserializer path.
fn pointer_of(path: &serde_path_to_error::Path) -> String {
    let mut out = String::new();
    for segment in path.iter() {
        match segment {
            Segment::Seq { index } => {
                out.push('/');
                out.push_str(&index.to_string());
            }
            Segment::Map { key } | Segment::Enum { variant: key } => {
                out.push('/');
                out.push_str(&escape(key));
            }
            Segment::Unknown => {}
        }
    }
    out
}

/// Escapes a key for a JSON pointer.
fn escape(key: &str) -> String {
    key.replace('~', "~0").replace('/', "~1")
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Inner {
        x: f64,
    }
    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Outer {
        inner: Inner,
        list: Option<Vec<f64>>,
    }

    fn pointer(body: &str) -> (String, bool) {
        match parse::<Outer>(body.as_bytes()) {
            Err(ApiError::Invalid(e)) => (e[0].pointer.clone(), false),
            Err(ApiError::Malformed(e)) => (e.pointer.clone(), true),
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn a_wrong_type_points_at_the_value() {
        assert_eq!(
            pointer(r#"{"inner": {"x": "a"}}"#),
            ("/inner/x".to_owned(), false)
        );
        assert_eq!(
            pointer(r#"{"inner": {"x": 1}, "list": [1, "b"]}"#),
            ("/list/1".to_owned(), false)
        );
    }

    #[test]
    fn an_unknown_key_points_at_the_key() {
        assert_eq!(
            pointer(r#"{"inner": {"x": 1, "y/z": 2}}"#),
            ("/inner/y~1z".to_owned(), false)
        );
    }

    #[test]
    fn a_missing_key_points_at_where_it_belongs() {
        assert_eq!(pointer(r#"{"inner": {}}"#), ("/inner/x".to_owned(), false));
    }

    #[test]
    fn bad_syntax_and_trailing_data_are_malformed() {
        assert!(pointer(r#"{"inner": "#).1);
        assert!(pointer(r#"{"inner": {"x": 1}} x"#).1);
    }
}
