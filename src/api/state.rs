//! What every handler may use, and the way heavy work leaves the async runtime.

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use metrics_exporter_prometheus::PrometheusHandle;

use super::error::ApiError;
use crate::config::Config;
use tokio::sync::OwnedSemaphorePermit;

/// What every handler may need; cloned for every request, so one `Arc` for all of it.
#[derive(Clone)]
pub struct AppState(Arc<Shared>);

/// The contents of [`AppState`].
pub struct Shared {
    /// The configuration.
    pub config: Config,
    /// Set once shutdown starts: readiness turns 503.
    pub draining: Arc<AtomicBool>,
    /// The Prometheus registry's handle.
    pub metrics: PrometheusHandle,
}

impl AppState {
    /// The state for this configuration, readiness flag and metrics registry.
    #[must_use]
    pub fn new(config: Config, draining: Arc<AtomicBool>, metrics: PrometheusHandle) -> Self {
        AppState(Arc::new(Shared {
            config,
            draining,
            metrics,
        }))
    }
}

impl std::ops::Deref for AppState {
    type Target = Shared;
    fn deref(&self) -> &Shared {
        &self.0
    }
}

tokio::task_local! {
    /// The heavy-group permit of the request being handled (the heavy routes' load shedding
    /// sets it), for [`blocking`].
    pub(super) static HEAVY_PERMIT: Arc<OwnedSemaphorePermit>;
}

/// Runs CPU-bound work (a grid, a table, a simulation) off the async runtime, so that it
/// cannot stall other requests; rayon inside it uses the global pool.
///
/// # Errors
/// [`ApiError::Internal`] when the work panics.
pub async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    // Inside a heavy route, the work keeps a share of the request's concurrency permit until
    // it is done, even if the request is abandoned first (see `middleware::shed_load`).
    let permit = HEAVY_PERMIT.try_with(Arc::clone).ok();
    let work = move || {
        let _permit = permit;
        work()
    };
    tokio::task::spawn_blocking(work).await.unwrap_or_else(|e| {
        tracing::error!(error = %e, "blocking task failed");
        Err(ApiError::Internal)
    })
}
