//! `GET /healthz`, `GET /readyz`: liveness and readiness.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// A health answer.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
pub struct Health {
    /// `ok`, `ready` or `shutting_down`.
    #[schema(value_type = String)]
    pub status: Cow<'static, str>,
    /// The crate version.
    #[schema(value_type = String)]
    pub version: Cow<'static, str>,
}

impl Health {
    /// This server's health, `status`.
    #[must_use]
    pub const fn of(status: &'static str) -> Self {
        Health {
            status: Cow::Borrowed(status),
            version: Cow::Borrowed(env!("CARGO_PKG_VERSION")),
        }
    }
}
