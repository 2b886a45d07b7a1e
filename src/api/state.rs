//! What every handler may use, and the way heavy work leaves the async runtime (and stops when
//! nobody waits for it any more).

use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use metrics_exporter_prometheus::PrometheusHandle;

use super::error::ApiError;
use super::heavy::{Heavy, Slot};
use crate::config::Config;
use crate::gait::Cancel;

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
/// cannot stall other requests; rayon inside it uses the global pool. The work cannot be
/// stopped early: for long work use [`blocking_with`].
///
/// # Errors
/// [`ApiError::Internal`] when the work panics.
pub async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    blocking_with(move |_| work()).await
}

/// [`blocking`] for work that looks at a cancellation token: the token is cancelled when the
/// request is dropped before the work is done (its client hung up, or the request timed out
/// and was answered 503) or, in a heavy request, at the request's deadline. Work that then
/// stops (its result an error) is logged (`computation stopped`, with why and how long it had
/// run) and counted in `compass_gait_computations_cancelled_total{cause}` (`abandoned`: the
/// request was dropped; `time_limit`: its deadline passed).
///
/// # Errors
/// [`ApiError::Internal`] when the work panics; whatever the work returns.
pub async fn blocking_with<T: Send + 'static>(
    work: impl FnOnce(&Cancel) -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    // Inside a heavy request, the work keeps a share of the request's slot until it is done,
    // even if the request is abandoned first (see `super::heavy`); cancelled, it is done soon.
    let slot = HEAVY_SLOT.try_with(Slot::clone).ok();
    let cancel = Cancel::new(slot.as_ref().and_then(Slot::deadline));
    let mut on_drop = CancelOnDrop(Some(cancel.clone()));
    let span = tracing::Span::current();
    let work = move || {
        let _slot = slot;
        let started = Instant::now();
        let result = work(&cancel);
        if result.is_err() && cancel.is_cancelled() {
            let cause = match cancel.deadline() {
                Some(deadline) if Instant::now() >= deadline => "time_limit",
                _ => "abandoned",
            };
            metrics::counter!("compass_gait_computations_cancelled_total", "cause" => cause)
                .increment(1);
            span.in_scope(|| {
                tracing::info!(
                    cause,
                    ran_ms = started.elapsed().as_millis() as u64,
                    "computation stopped"
                );
            });
        }
        result
    };
    let result = tokio::task::spawn_blocking(work).await.unwrap_or_else(|e| {
        tracing::error!(error = %e, "blocking task failed");
        Err(ApiError::Internal)
    });
    on_drop.0 = None; // done: nothing to cancel
    result
}

/// Cancels its token when dropped: when the request future that awaits the work is dropped
/// before the work is done.
struct CancelOnDrop(Option<Cancel>);

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        if let Some(cancel) = self.0.take() {
            cancel.cancel();
        }
    }
}
