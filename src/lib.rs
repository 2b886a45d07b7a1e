//! compass-gait: the gait computations of a point-mass compass-gait walker controlled by
//! ankle push-off and foot placement, as a library and an HTTP/JSON service.
//!
//! # Layout
//! ```text
//!  request ─→ api::extract ─→ api::input ─→ gait ──────┐   (the solver: pure, exact)
//!             (decode, accept)  (TryFrom)               │
//!  answer  ←─ api::{gait, control, …, figures, ops} ←─ wire ←─→ client (feature `client`)
//!                         api::openapi describes wire and the routes
//! ```
//! - [`gait`]: the solver. Pure and exact: plain functions and types, typed errors, no HTTP.
//! - [`wire`]: every request and answer, defined once; depends on the solver alone. The server
//!   reads requests and writes answers with it, the client the reverse, the spec describes it.
//! - [`api`]: the HTTP layer: one file per route, the extractors, validation (`TryFrom`), the
//!   error type, middleware and the spec; handlers convert, call [`gait`], answer.
//! - `client` (cargo feature `client`): the typed client for other services.
//! - [`plot`]: the paper's figures drawn as SVG (plotters), from [`gait::figures`].
//! - [`config`]: the command line and environment (`COMPASS_GAIT_*`).
//! - [`server`]: the accept loop: hyper HTTP/1.1 connections with a header-read timeout, an
//!   idle timeout, a write timeout by progress and a connection cap, and graceful shutdown.
//! - [`telemetry`]: logs (through a bounded queue and a writer thread: never blocking) and the
//!   metrics registry.
//! - This file: [`app`] builds the service, [`run`] serves it on a listener until a shutdown
//!   signal, [`serve`], [`healthcheck`] and [`write_figures`] are what the binary's
//!   subcommands do.

pub mod api;
#[cfg(feature = "client")]
pub mod client;
pub mod config;
pub mod gait;
pub mod plot;
pub mod server;
pub mod telemetry;
pub mod wire;

use std::future::Future;
use std::io;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use axum::Router;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};

use crate::api::AppState;
use crate::config::{Config, HealthcheckArgs};

/// The state the service starts with.
#[must_use]
pub fn state(config: Config) -> AppState {
    AppState::new(
        config,
        Arc::new(AtomicBool::new(false)),
        telemetry::metrics(),
    )
}

/// The whole service as a router (tests drive it without a socket).
pub fn app(config: Config) -> Router {
    api::router(state(config))
}

/// Serves on `listener` until `shutdown` completes, then stops accepting, lets in-flight
/// requests finish for up to the configured grace period, and returns. Connections are
/// bounded as [`server`] describes (header-read timeout, idle timeout, connection cap).
///
/// # Errors
/// None at present: accept errors (such as `EMFILE`) are logged and retried, not returned.
pub async fn run(
    listener: TcpListener,
    config: Config,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> io::Result<()> {
    let limits = server::Limits::from_config(&config);
    run_with(listener, config, limits, shutdown).await
}

/// [`run`] under these connection limits.
async fn run_with(
    listener: TcpListener,
    config: Config,
    limits: server::Limits,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> io::Result<()> {
    let state = state(config);
    let draining = state.draining.clone();
    let signal = async move {
        shutdown.await;
        draining.store(true, Ordering::Relaxed);
        tracing::info!("shutting down: no new connections, finishing requests in flight");
    };
    server::serve(listener, api::router(state), limits, signal).await;
    Ok(())
}

/// Completes on SIGTERM or Ctrl-C.
pub async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        () = ctrl_c => {},
        () = terminate => {},
    }
}

/// The end of the shutdown grace period kept for writing out the last log lines: a tenth of
/// it, at most this long. (On a working standard output that takes microseconds; on a stuck
/// one nothing helps, and the process exits anyway.)
const LOG_FLUSH_RESERVE: Duration = Duration::from_millis(250);

/// `compass-gait serve`: logs, bind, serve until SIGTERM or Ctrl-C, write out the logs. From
/// the signal to the return takes at most the grace period, whatever standard output does.
///
/// # Errors
/// A bad log filter, or an address that cannot be bound.
pub async fn serve(config: Config) -> Result<(), Box<dyn std::error::Error>> {
    telemetry::init_logs(config.log_format, &config.log, config.log_buffer_lines)?;
    let grace = config.shutdown_grace();
    let stopping = Arc::new(std::sync::OnceLock::new());
    let result = async {
        let listener = TcpListener::bind(&config.addr).await?;
        tracing::info!(addr = %listener.local_addr()?, version = env!("CARGO_PKG_VERSION"), "listening");
        let mut limits = server::Limits::from_config(&config);
        limits.shutdown_grace = grace.saturating_sub((grace / 10).min(LOG_FLUSH_RESERVE));
        let signalled = stopping.clone();
        let signal = async move {
            shutdown_signal().await;
            let _ = signalled.set(Instant::now());
        };
        run_with(listener, config, limits, signal).await?;
        tracing::info!("stopped");
        Ok::<(), Box<dyn std::error::Error>>(())
    }
    .await;
    // Whatever is left of the grace period after the signal (a failed start: up to a second).
    let deadline = stopping.get().map_or_else(
        || Instant::now() + grace.min(Duration::from_secs(1)),
        |t| *t + grace,
    );
    telemetry::flush_logs(deadline.saturating_duration_since(Instant::now()));
    result
}

/// The step of the README's curb figure, per ℓ: a 7.5 cm curb for a 1 m leg.
pub const CURB_HEIGHT: f64 = 0.075;

/// `compass-gait figures DIR`: writes the paper's four figures as `DIR/{name}.svg` (creating
/// `DIR`), and the controllers before a 7.5 cm curb beside level ground as
/// `DIR/controllers-step-up.svg` (what `GET /figures/controllers.svg?step_height=0.075`
/// draws), and the curb plan ([`curb_plan`]) with the reactive one beside it as
/// `DIR/plan-curb.svg`; returns the paths written.
///
/// # Errors
/// A drawing or I/O error.
pub fn write_figures(
    dir: &std::path::Path,
) -> Result<Vec<std::path::PathBuf>, Box<dyn std::error::Error>> {
    use gait::figures::{self, DEFAULT_RESOLUTION, SpeedRange};
    std::fs::create_dir_all(dir)?;
    let mut written = Vec::new();
    let mut write = |name: &str, svg: String| -> std::io::Result<()> {
        let path = dir.join(format!("{name}.svg"));
        std::fs::write(&path, svg)?;
        written.push(path);
        Ok(())
    };
    for figure in figures::Figure::ALL {
        write(figure.name(), plot::paper_figure(figure)?)?;
    }
    let nominal = figures::paper_nominal()?;
    let (axis, n) = (SpeedRange::FULL, DEFAULT_RESOLUTION);
    let level = figures::controllers(&nominal, axis, n)?;
    let curb = figures::controllers_on(&nominal, axis, n, &gait::Ground::step(CURB_HEIGHT)?)?;
    write(
        "controllers-step-up",
        plot::controllers_on_step(&level, &curb)?,
    )?;
    let spec = curb_plan(&nominal)?;
    let plan = gait::horizon::plan_horizon(&spec)?;
    let reactive = gait::horizon::plan_reactive(&spec, &nominal)?;
    write("plan-curb", plot::horizon_plan(&plan, Some(&reactive))?)?;
    Ok(written)
}

/// The README's curb plan: 15 steps from `nominal`'s speed back to it, the curb
/// ([`CURB_HEIGHT`]) under the eighth, arriving after 15 nominal step times, the step length
/// fixed at the nominal's (what `POST /control/plan` draws for `{"nominal": {"half_angle": θ₀,
/// "midstance_speed": w₀}, "measured_speed": w₀, "horizon": 15, "terrain": [0, 0, 0, 0, 0, 0, 0,
/// 0.075], "arrival_time": 15 T₀, "limits": {"min_half_angle": θ₀, "max_half_angle": θ₀},
/// "compare": "reactive"}`).
///
/// # Errors
/// When the plan's request is invalid for this nominal.
pub fn curb_plan(
    nominal: &gait::SteadyGait,
) -> Result<gait::horizon::HorizonSpec, gait::GaitError> {
    let mut input =
        gait::horizon::HorizonInput::new(nominal.midstance_speed, 15, nominal.midstance_speed);
    input.terrain = vec![gait::Ground::LEVEL; 7];
    input.terrain.push(gait::Ground::step(CURB_HEIGHT)?);
    input.arrival_time = Some(15.0 * nominal.step_time);
    let theta = Some(nominal.half_angle);
    input.limits = gait::Limits::new(None, theta, theta, None)?;
    gait::horizon::HorizonSpec::new(input)
}

/// `compass-gait healthcheck`: whether the server at `args.addr` answers `GET /healthz` with 200.
pub async fn healthcheck(args: &HealthcheckArgs) -> bool {
    // A wildcard listen address is reached through loopback.
    let addr = args
        .addr
        .replace("0.0.0.0", "127.0.0.1")
        .replace("[::]", "[::1]");
    let check = async {
        let mut stream = TcpStream::connect(&addr).await?;
        let request = format!("GET /healthz HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n");
        stream.write_all(request.as_bytes()).await?;
        let mut head = [0u8; 12];
        stream.read_exact(&mut head).await?;
        Ok::<bool, io::Error>(
            head.starts_with(b"HTTP/1.1 200") || head.starts_with(b"HTTP/1.0 200"),
        )
    };
    matches!(
        tokio::time::timeout(Duration::from_millis(args.timeout_ms), check).await,
        Ok(Ok(true))
    )
}
