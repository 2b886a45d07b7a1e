//! The query-string extractor: parameters are validated like bodies are. An unknown or
//! repeated parameter, or a value of the wrong type, is a 422 problem with the pointer
//! `/name` of the parameter.

use axum::extract::{FromRequestParts, RawQuery};
use axum::http::request::Parts;
use serde::de::DeserializeOwned;
use serde_path_to_error::Segment;

use super::error::{ApiError, FieldError};

/// `Query<T>` with problem+json rejections (`T` should `deny_unknown_fields`).
#[derive(Debug, Clone, Copy, Default)]
pub struct ApiQuery<T>(pub T);

impl<S, T> FromRequestParts<S> for ApiQuery<T>
where
    T: DeserializeOwned,
    S: Send + Sync,
{
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, state: &S) -> Result<Self, Self::Rejection> {
        let RawQuery(query) = RawQuery::from_request_parts(parts, state)
            .await
            .unwrap_or(RawQuery(None));
        parse(query.as_deref().unwrap_or("")).map(ApiQuery)
    }
}

/// Decodes a query string into `T`.
///
/// # Errors
/// [`ApiError::Invalid`] with the offending parameter as `/name`.
pub fn parse<T: DeserializeOwned>(query: &str) -> Result<T, ApiError> {
    let de = serde_urlencoded::Deserializer::new(form_urlencoded::parse(query.as_bytes()));
    serde_path_to_error::deserialize(de).map_err(|e| {
        let message = super::json::plain_words(&e.inner().to_string());
        let mut pointer: String = e
            .path()
            .iter()
            .filter_map(|s| match s {
                Segment::Map { key } => Some(format!("/{}", super::json::escape(key))),
                _ => None,
            })
            .collect();
        // serde names an unknown, missing or repeated parameter only in its message.
        for prefix in ["unknown field `", "missing field `", "duplicate field `"] {
            if let Some(rest) = message.strip_prefix(prefix)
                && let Some(end) = rest.find('`')
            {
                pointer = format!("/{}", super::json::escape(&rest[..end]));
            }
        }
        let detail = if message.starts_with("unknown field") {
            message.replacen("unknown field", "unknown query parameter", 1)
        } else if message.starts_with("duplicate field") {
            message.replacen("duplicate field", "repeated query parameter", 1)
        } else {
            format!("invalid value: {message}")
        };
        ApiError::Invalid(vec![FieldError::new(pointer, detail)])
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Q {
        resolution: Option<usize>,
        min_speed: Option<f64>,
        grid: Option<bool>,
    }

    fn pointer(query: &str) -> String {
        match parse::<Q>(query) {
            Err(ApiError::Invalid(e)) => e[0].pointer.clone(),
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn good_parameters_parse() {
        let q: Q = parse("resolution=11&min_speed=0.2&grid=true").unwrap();
        assert_eq!(q.resolution, Some(11));
        assert_eq!(q.min_speed, Some(0.2));
        assert_eq!(q.grid, Some(true));
        assert!(parse::<Q>("").is_ok());
    }

    #[test]
    fn a_bad_parameter_is_named_by_its_pointer() {
        assert_eq!(pointer("resolution=many"), "/resolution");
        assert_eq!(pointer("resolution=-3"), "/resolution");
        assert_eq!(pointer("min_speed=x&resolution=3"), "/min_speed");
        assert_eq!(pointer("colour=red"), "/colour");
        assert_eq!(pointer("grid=maybe"), "/grid");
        assert_eq!(pointer("resolution=3&resolution=4"), "/resolution");
    }
}
