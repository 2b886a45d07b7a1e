//! The HTTP layer: thin handlers that convert a request into the solver's inputs, call
//! [`crate::gait`], and answer with [`crate::wire`] types.
//!
//! # Layout
//! - One file per resource, named as its route: [`gait`], [`control`], [`reachability`],
//!   [`capture`], [`plan`], [`table`], [`simulate`], [`figures`], [`ops`] (health, readiness,
//!   metrics, the spec) and [`page`] (the home page). Each holds its handler and its spec.
//! - [`extract`]: the extractors (a JSON body, a query, the `Accept` header), on [`decode`]
//!   (serde with errors as data) and [`accept`] (RFC 9110 negotiation).
//! - [`input`]: validation, `TryFrom<Request> for Input`, once, at the border.
//! - [`error`]: the one error type, its problem+json answer, the spec's error answers.
//! - [`middleware`]: the layers around the routes.
//! - [`heavy`]: admission of the heavy work (its slots, the budget of answer bytes in flight)
//!   and answers that hold their slot until they are written.
//! - [`state`]: what every handler may use (the configuration, readiness, metrics) and
//!   [`blocking`], which runs heavy work off the async runtime.
//! - [`openapi`]: the document; with this file's router, the only module that depends on the
//!   routes.
//!
//! A handler reads: extract, `Input::try_from`, call the solver, answer. Nothing here does
//! physics.

pub mod accept;
pub mod capture;
pub mod control;
pub mod decode;
pub mod error;
pub mod extract;
pub mod figures;
pub mod gait;
pub mod heavy;
pub mod input;
pub mod middleware;
pub mod openapi;
pub mod ops;
pub mod page;
pub mod plan;
pub mod reachability;
pub mod simulate;
pub mod state;
pub mod table;

use axum::Router;
use axum::routing::{get, post};

pub use state::{AppState, Shared, blocking, blocking_with};

use crate::gait::figures::{Basin, CaptureCurve, Controllers, FeasibleRegion};

/// The service: every route and the middleware around them.
pub fn router(state: AppState) -> Router {
    let light = Router::new()
        .route("/gait", post(gait::post_gait))
        .route("/control", post(control::post_control))
        .route("/reachability", post(reachability::post_reachability))
        .route("/capture", post(capture::post_capture))
        .route("/healthz", get(ops::healthz))
        .route("/readyz", get(ops::readyz))
        .route("/metrics", get(ops::metrics))
        .route("/openapi.yaml", get(ops::openapi_yaml))
        .route("/", get(page::index));
    let heavy = middleware::shed_load(heavy_routes(), &state);
    middleware::wrap(light.merge(heavy), &state).with_state(state)
}

/// The routes whose work grows with the request (tables, plans, simulations, figures): they
/// share the heavy group's slots and answer budget ([`heavy`]) with the long `/control`
/// batches, and past them are shed with 503 so the light routes stay fast.
fn heavy_routes() -> Router<AppState> {
    let figure = |router: Router<AppState>, name: &str, data, drawing| {
        router
            .route(&format!("/figures/{name}"), data)
            .route(&format!("/figures/{name}.svg"), drawing)
    };
    let routes = Router::new()
        .route("/control/plan", post(plan::post_plan))
        .route("/control/table", post(table::post_table))
        .route("/simulate", post(simulate::post_simulate));
    let routes = figure(
        routes,
        <FeasibleRegion as figures::Drawn>::NAME,
        get(figures::data::<FeasibleRegion>),
        get(figures::drawing::<FeasibleRegion>),
    );
    let routes = figure(
        routes,
        <Controllers as figures::Drawn>::NAME,
        get(figures::data::<Controllers>),
        get(figures::drawing::<Controllers>),
    );
    let routes = figure(
        routes,
        <Basin as figures::Drawn>::NAME,
        get(figures::data::<Basin>),
        get(figures::drawing::<Basin>),
    );
    figure(
        routes,
        <CaptureCurve as figures::Drawn>::NAME,
        get(figures::data::<CaptureCurve>),
        get(figures::drawing::<CaptureCurve>),
    )
}
