//! The framework's own floor: a bare axum server on the same lockfile (so the same axum,
//! hyper and tokio) as the service, for `bench/load.sh` to measure side by side with it.
//!
//! - `GET /healthz` answers `ok`;
//! - `POST /echo` parses its JSON body into a `serde_json::Value` and answers it back as JSON;
//! - `POST /gait` is the service's own handler (`compass_gait::api::gait::post_gait`) with none
//!   of its layers: the work of a `/gait` without the stack, to price the stack under load
//!   (`bench/cpu_per_request.sh`).
//!
//! ```sh
//! cargo run --release --example bare-axum -- 127.0.0.1:8081
//! cargo run --release --example bare-axum -- 127.0.0.1:8081 --accept-loop
//! ```
//!
//! `--accept-loop` serves the same two routes with compass-gait's own accept loop
//! (`compass_gait::server::serve`: connection cap, header-read and write timeouts, graceful
//! shutdown) instead of `axum::serve`, to measure what that loop costs under load.

use axum::routing::{get, post};
use axum::{Json, Router};
use serde_json::Value;

#[tokio::main]
async fn main() -> std::io::Result<()> {
    let mut args = std::env::args().skip(1);
    let addr = args.next().unwrap_or_else(|| "127.0.0.1:8081".to_owned());
    let accept_loop = args.any(|a| a == "--accept-loop");
    let app = Router::new()
        .route("/healthz", get(|| async { "ok" }))
        .route(
            "/echo",
            post(|Json(body): Json<Value>| async { Json(body) }),
        )
        .route("/gait", post(compass_gait::api::gait::post_gait));
    let listener = tokio::net::TcpListener::bind(&addr).await?;
    println!("listening on {}", listener.local_addr()?);
    let stop = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    if accept_loop {
        let config = compass_gait::config::Config::from_args::<&str>(&[])
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        let limits = compass_gait::server::Limits::from_config(&config);
        compass_gait::server::serve(listener, app, limits, stop).await;
        Ok(())
    } else {
        axum::serve(listener, app)
            .with_graceful_shutdown(stop)
            .await
    }
}
