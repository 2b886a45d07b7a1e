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
        // The input is the body; a query string would be ignored, so it is refused.
        if let Some(query) = req.uri().query().filter(|q| !q.is_empty()) {
            let name = query
                .split('&')
                .filter_map(|pair| pair.split('=').next())
                .find(|key| !key.is_empty())
                .unwrap_or("");
            return Err(ApiError::Invalid(vec![FieldError::new(
                format!("/{}", escape(name)),
                "unknown query parameter: this endpoint takes its input in the JSON body only",
            )]));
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
        let message = plain_words(&inner.to_string());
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

/// serde's message in the API's words: "a number", not "f64".
pub(crate) fn plain_words(message: &str) -> String {
    let mut out = message.to_owned();
    for (rust, words) in [
        ("expected f64", "expected a number"),
        ("expected f32", "expected a number"),
        ("expected u64", "expected a whole number ≥ 0"),
        (
            "expected u32",
            "expected a whole number from 0 to 4294967295",
        ),
        ("expected usize", "expected a whole number ≥ 0"),
        ("expected u16", "expected a whole number from 0 to 65535"),
        ("expected u8", "expected a whole number from 0 to 255"),
        ("floating point `", "the number `"),
        ("integer `", "the whole number `"),
    ] {
        out = out.replace(rust, words);
    }
    out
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
pub(super) fn escape(key: &str) -> String {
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
    fn a_wrong_type_says_what_is_expected_in_the_api_s_words() {
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct N {
            count: u32,
        }
        let detail = |body: &str| match parse::<N>(body.as_bytes()) {
            Err(ApiError::Invalid(e)) => e[0].detail.clone(),
            other => panic!("unexpected {other:?}"),
        };
        let d = detail(r#"{"count": 2.5}"#);
        assert!(d.contains("the number `2.5`"), "{d}");
        assert!(d.contains("a whole number from 0 to 4294967295"), "{d}");
        assert!(!d.contains("u32") && !d.contains("floating point"), "{d}");
        let d = pointer(r#"{"inner": {"x": "a"}}"#);
        assert_eq!(d.0, "/inner/x");
        let Err(ApiError::Invalid(e)) = parse::<Outer>(br#"{"inner": {"x": "a"}}"#) else {
            panic!("not invalid")
        };
        assert!(e[0].detail.contains("expected a number"), "{}", e[0].detail);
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
