//! Command line and configuration: every setting has a flag, a `COMPASS_GAIT_*` environment
//! variable and a working default.

use std::time::Duration;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// compass-gait: gait computations of a point-mass compass-gait walker over HTTP/JSON.
#[derive(Debug, Parser)]
#[command(
    name = "compass-gait",
    version,
    about,
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    /// What to do (default: serve).
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Server settings, when no subcommand is given.
    #[command(flatten)]
    pub config: Config,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Serve the HTTP API (the default).
    Serve(Config),
    /// Exit 0 when the server at `--addr` answers `GET /healthz` with 200, else 1.
    Healthcheck(HealthcheckArgs),
    /// Print the OpenAPI document (the same bytes as `openapi.yaml` and `GET /openapi.yaml`).
    Openapi,
    /// Write the paper's four figures for its parameters as SVG files into a folder.
    Figures(FiguresArgs),
}

/// Arguments of `compass-gait figures`.
#[derive(Debug, Clone, Args)]
pub struct FiguresArgs {
    /// The folder to write `{feasible-region,controllers,basin,capture}.svg` into.
    #[arg(default_value = "docs/figures")]
    pub dir: std::path::PathBuf,
}

/// Arguments of `compass-gait healthcheck`.
#[derive(Debug, Clone, Args)]
pub struct HealthcheckArgs {
    /// The server to check, HOST:PORT.
    #[arg(long, env = "COMPASS_GAIT_ADDR", default_value = "127.0.0.1:8080")]
    pub addr: String,
    /// Give up after this many milliseconds.
    #[arg(
        long,
        env = "COMPASS_GAIT_HEALTHCHECK_TIMEOUT_MS",
        default_value_t = 2000
    )]
    pub timeout_ms: u64,
}

/// Log output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum LogFormat {
    /// Human-readable lines.
    #[default]
    Text,
    /// One JSON object a line.
    Json,
}

/// Server settings.
#[derive(Debug, Clone, Args)]
pub struct Config {
    /// Address to listen on, HOST:PORT (the container sets 0.0.0.0:8080).
    #[arg(long, env = "COMPASS_GAIT_ADDR", default_value = "127.0.0.1:8080")]
    pub addr: String,
    /// Log format.
    #[arg(long, env = "COMPASS_GAIT_LOG_FORMAT", value_enum, default_value_t = LogFormat::Text)]
    pub log_format: LogFormat,
    /// Log filter, in `tracing_subscriber::EnvFilter` syntax (e.g. `info`, `compass_gait=debug`).
    #[arg(long, env = "COMPASS_GAIT_LOG", default_value = "info")]
    pub log: String,
    /// Most log lines waiting for the writer thread (at least 1). Logging never blocks a
    /// request: when the queue is full (standard output is slow or stuck), a line is dropped
    /// and counted in `compass_gait_log_lines_dropped_total`.
    #[arg(
        long,
        env = "COMPASS_GAIT_LOG_BUFFER_LINES",
        default_value_t = 8192,
        value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..)
    )]
    pub log_buffer_lines: usize,
    /// Largest request body, bytes (larger ones get 413).
    #[arg(long, env = "COMPASS_GAIT_BODY_LIMIT_BYTES", default_value_t = 256 * 1024)]
    pub body_limit_bytes: usize,
    /// Time limit of one request, milliseconds: a slower handler gets 503, a client that has
    /// not sent its whole body by then 408.
    #[arg(
        long,
        env = "COMPASS_GAIT_REQUEST_TIMEOUT_MS",
        default_value_t = 10_000,
        value_parser = clap::value_parser!(u64).range(1..)
    )]
    pub request_timeout_ms: u64,
    /// How many heavy requests (tables, simulations, plans, figures) may run at once; more are
    /// shed with 503 and `Retry-After`. 0 means one per CPU.
    #[arg(long, env = "COMPASS_GAIT_HEAVY_CONCURRENCY", default_value_t = 0)]
    pub heavy_concurrency: usize,
    /// Most bytes of heavy answers in flight (built, not yet all handed to the connection:
    /// clients that read slowly or not at all hold theirs until the write timeout); while
    /// they hold this many, further heavy requests are shed with 503 and `Retry-After`. The
    /// default fits the Deployment's 256 MiB memory limit with headroom.
    #[arg(
        long,
        env = "COMPASS_GAIT_ANSWER_BUDGET_BYTES",
        default_value_t = 64 * 1024 * 1024,
        value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..)
    )]
    pub answer_budget_bytes: usize,
    /// Most entries of a `POST /control` batch served as a light request; a longer batch is
    /// heavy: it takes a slot of the heavy group (or is shed with 503) and runs off the async
    /// runtime.
    #[arg(long, env = "COMPASS_GAIT_MAX_LIGHT_BATCH", default_value_t = 16)]
    pub max_light_batch: usize,
    /// Seconds a shed client is told to wait (`Retry-After`).
    #[arg(long, env = "COMPASS_GAIT_RETRY_AFTER_S", default_value_t = 1)]
    pub retry_after_s: u64,
    /// Longest batch in `POST /control` (`measured_speeds`).
    #[arg(long, env = "COMPASS_GAIT_MAX_BATCH", default_value_t = 1024)]
    pub max_batch: usize,
    /// Most rows of a `POST /control/table`.
    #[arg(long, env = "COMPASS_GAIT_MAX_TABLE_ROWS", default_value_t = 10_000)]
    pub max_table_rows: usize,
    /// Most steps of a `POST /simulate` (and entries of its `disturbances`, `target_changes`).
    #[arg(
        long,
        env = "COMPASS_GAIT_MAX_SIMULATION_STEPS",
        default_value_t = 10_000
    )]
    pub max_simulation_steps: usize,
    /// Most hip-path samples of a `POST /simulate` trajectory.
    #[arg(
        long,
        env = "COMPASS_GAIT_MAX_TRAJECTORY_SAMPLES",
        default_value_t = 200_000
    )]
    pub max_trajectory_samples: usize,
    /// Origins allowed by CORS, comma-separated, each `*` (any) or `scheme://host[:port]`.
    /// Empty (the default): CORS off.
    #[arg(
        long,
        env = "COMPASS_GAIT_CORS_ORIGINS",
        value_delimiter = ',',
        default_value = "",
        value_parser = parse_origin
    )]
    pub cors_origins: Vec<String>,
    /// On SIGTERM or Ctrl-C, how long in-flight requests may take to finish, milliseconds.
    #[arg(long, env = "COMPASS_GAIT_SHUTDOWN_GRACE_MS", default_value_t = 10_000)]
    pub shutdown_grace_ms: u64,
    /// How long a client may take to send a request's head (request line and headers), and
    /// how long a kept-alive connection may wait idle for its next request, milliseconds; the
    /// connection is closed after that.
    #[arg(
        long,
        env = "COMPASS_GAIT_HEADER_READ_TIMEOUT_MS",
        default_value_t = 5000,
        value_parser = clap::value_parser!(u64).range(1..)
    )]
    pub header_read_timeout_ms: u64,
    /// Most client connections open at once (at least 1); at the cap the server accepts no
    /// more until one closes.
    #[arg(
        long,
        env = "COMPASS_GAIT_MAX_CONNECTIONS",
        default_value_t = 10_000,
        value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..)
    )]
    pub max_connections: usize,
    /// How long a write of an answer may wait for a client that does not read it,
    /// milliseconds; the connection is closed after that. (A client that reads, however
    /// slowly, resets it with every byte it takes.)
    #[arg(
        long,
        env = "COMPASS_GAIT_WRITE_TIMEOUT_MS",
        default_value_t = 10_000,
        value_parser = clap::value_parser!(u64).range(1..)
    )]
    pub write_timeout_ms: u64,
}

impl Config {
    /// The configuration from these flags (and the `COMPASS_GAIT_*` environment), as the
    /// binary would parse them; `from_args::<&str>(&[])` gives the defaults.
    ///
    /// # Errors
    /// The clap error for an invalid flag or variable.
    pub fn from_args<S: AsRef<str>>(args: &[S]) -> Result<Self, clap::Error> {
        #[derive(Parser)]
        struct Wrapper {
            #[command(flatten)]
            config: Config,
        }
        let argv = std::iter::once("compass-gait").chain(args.iter().map(AsRef::as_ref));
        Wrapper::try_parse_from(argv).map(|w| w.config)
    }

    /// The request time limit.
    #[must_use]
    pub fn request_timeout(&self) -> Duration {
        Duration::from_millis(self.request_timeout_ms)
    }

    /// The graceful-shutdown grace period.
    #[must_use]
    pub fn shutdown_grace(&self) -> Duration {
        Duration::from_millis(self.shutdown_grace_ms)
    }

    /// The longest wait for a request's head, and for the next request on an idle connection.
    #[must_use]
    pub fn header_read_timeout(&self) -> Duration {
        Duration::from_millis(self.header_read_timeout_ms)
    }

    /// The longest a write may wait on a client that does not read.
    #[must_use]
    pub fn write_timeout(&self) -> Duration {
        Duration::from_millis(self.write_timeout_ms)
    }

    /// Heavy requests allowed at once (0 resolved to the CPU count).
    #[must_use]
    pub fn heavy_concurrency(&self) -> usize {
        if self.heavy_concurrency > 0 {
            self.heavy_concurrency
        } else {
            std::thread::available_parallelism().map_or(2, std::num::NonZero::get)
        }
    }

    /// The CORS origins, without empty entries.
    #[must_use]
    pub fn cors_origins(&self) -> Vec<&str> {
        self.cors_origins
            .iter()
            .map(|s| s.trim())
            .filter(|s| !s.is_empty())
            .collect()
    }
}

/// One entry of `--cors-origins`: empty (skipped), `*`, or an origin as a browser sends it in
/// its `Origin` header (RFC 6454: `scheme://host[:port]`, no path, no user, no query),
/// lower-cased as browsers send it. Anything else would never match a request and is refused
/// at start rather than silently allowing nothing (or echoing garbage).
fn parse_origin(raw: &str) -> Result<String, String> {
    let origin = raw.trim();
    if origin.is_empty() || origin == "*" {
        return Ok(origin.to_owned());
    }
    let refuse = |why: &str| {
        Err(format!(
            "`{origin}` is not an origin ({why}); expected `*` or scheme://host[:port], e.g. https://app.example:8443"
        ))
    };
    let Some((scheme, authority)) = origin.split_once("://") else {
        return refuse("no scheme");
    };
    let mut chars = scheme.chars();
    if !chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        || !chars.all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c))
    {
        return refuse("a scheme is a letter, then letters, digits, `+`, `-` or `.`");
    }
    if authority.is_empty() {
        return refuse("no host");
    }
    if authority.contains(['/', '?', '#']) {
        return refuse("an origin has no path, query or fragment, not even a trailing `/`");
    }
    if authority.contains('@') {
        return refuse("an origin has no user name");
    }
    if authority.parse::<axum::http::uri::Authority>().is_err() {
        return refuse("not a valid host[:port]");
    }
    // The port, if any, follows the last `:` that is not inside an IPv6 literal's brackets.
    let (host, port) = match authority.rfind(':') {
        Some(i) if !authority[i..].contains(']') => (&authority[..i], Some(&authority[i + 1..])),
        _ => (authority, None),
    };
    if host.is_empty() || host == "[]" {
        return refuse("no host");
    }
    if port.is_some_and(|p| p.parse::<u16>().is_err()) {
        return refuse("the port is not a number from 0 to 65535");
    }
    if axum::http::HeaderValue::from_str(origin).is_err() {
        return refuse("not valid in a header");
    }
    Ok(origin.to_ascii_lowercase())
}
