//! The HTTP layer: routes, request and response types, the error type, the extractor, and
//! the middleware around them. Handlers are thin: convert, call [`crate::gait`], convert back.

pub mod control;
pub mod docs;
pub mod error;
pub mod figures;
pub mod gait;
pub mod health;
pub mod json;
pub mod middleware;
pub mod model;
pub mod negotiate;
pub mod page;
pub mod query;
pub mod walk;

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use axum::Router;
use axum::routing::{get, post};
use metrics_exporter_prometheus::PrometheusHandle;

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

/// The service: every route and the middleware around them.
pub fn router(state: AppState) -> Router {
    let light = Router::new()
        .route("/gait", post(gait::post_gait))
        .route("/control", post(control::post_control))
        .route("/reachability", post(gait::post_reachability))
        .route("/capture", post(gait::post_capture))
        .route("/healthz", get(health::healthz))
        .route("/readyz", get(health::readyz))
        .route("/metrics", get(health::metrics))
        .route("/openapi.yaml", get(health::openapi_yaml))
        .route("/", get(page::index));
    let heavy = middleware::shed_load(heavy_routes(), &state.config);
    middleware::wrap(light.merge(heavy), &state).with_state(state)
}

/// The routes whose work grows with the request (tables, plans, simulations, figures): they
/// share one concurrency limit, and past it are shed with 503 so the light routes stay fast.
fn heavy_routes() -> Router<AppState> {
    Router::new()
        .route("/control/plan", post(walk::post_plan))
        .route("/control/table", post(walk::post_table))
        .route("/simulate", post(walk::post_simulate))
        .route(
            "/figures/feasible-region",
            get(figures::get_feasible_region),
        )
        .route(
            "/figures/feasible-region.svg",
            get(figures::get_feasible_region_svg),
        )
        .route("/figures/controllers", get(figures::get_controllers))
        .route(
            "/figures/controllers.svg",
            get(figures::get_controllers_svg),
        )
        .route("/figures/basin", get(figures::get_basin))
        .route("/figures/basin.svg", get(figures::get_basin_svg))
        .route("/figures/capture", get(figures::get_capture))
        .route("/figures/capture.svg", get(figures::get_capture_svg))
}

/// Runs CPU-bound work (a grid, a table, a simulation) off the async runtime, so that it
/// cannot stall other requests; rayon inside it uses the global pool.
///
/// # Errors
/// [`error::ApiError::Internal`] when the work panics.
pub async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, error::ApiError> + Send + 'static,
) -> Result<T, error::ApiError> {
    // Inside a heavy route, the work keeps a share of the request's concurrency permit until
    // it is done, even if the request is abandoned first (see `middleware::shed_load`).
    let permit = middleware::HEAVY_PERMIT.try_with(Arc::clone).ok();
    let work = move || {
        let _permit = permit;
        work()
    };
    tokio::task::spawn_blocking(work).await.unwrap_or_else(|e| {
        tracing::error!(error = %e, "blocking task failed");
        Err(error::ApiError::Internal)
    })
}
