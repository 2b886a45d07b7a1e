//! What every handler may use, and the way heavy work leaves the async runtime.

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use metrics_exporter_prometheus::PrometheusHandle;

use super::error::ApiError;
use super::heavy::{Heavy, Slot};
use crate::config::Config;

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
    /// The heavy group's admission: shared by the heavy routes and the long `/control`
    /// batches.
    pub heavy: Heavy,
}

impl AppState {
    /// The state for this configuration, readiness flag and metrics registry.
    #[must_use]
    pub fn new(config: Config, draining: Arc<AtomicBool>, metrics: PrometheusHandle) -> Self {
        let heavy = Heavy::from(&config);
        AppState(Arc::new(Shared {
            config,
            draining,
            metrics,
            heavy,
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
    /// The heavy-group slot of the request being handled (the heavy routes' load shedding and
    /// a long `/control` batch set it), for [`blocking`].
    pub(super) static HEAVY_SLOT: Slot;
}

/// Runs CPU-bound work (a grid, a table, a simulation) off the async runtime, so that it
/// cannot stall other requests; rayon inside it uses the global pool.
///
/// # Errors
/// [`ApiError::Internal`] when the work panics.
pub async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    // Inside a heavy request, the work keeps a share of the request's slot until it is done,
    // even if the request is abandoned first (see `super::heavy`).
    let permit = HEAVY_SLOT.try_with(Slot::clone).ok();
    let work = move || {
        let _permit = permit;
        work()
    };
    tokio::task::spawn_blocking(work).await.unwrap_or_else(|e| {
        tracing::error!(error = %e, "blocking task failed");
        Err(ApiError::Internal)
    })
}
