//! The `compass-gait` binary: parse the command line and dispatch. Everything else is in the library.

use std::io::{self, Write};
use std::process::ExitCode;

use clap::Parser;
use compass_gait::config::{Cli, Command};

fn main() -> ExitCode {
    let Ok(runtime) = tokio::runtime::Runtime::new() else {
        complain("cannot start the async runtime");
        return ExitCode::FAILURE;
    };
    let code = runtime.block_on(run(Cli::parse()));
    // Exit now: work abandoned at the end of the shutdown grace period (a heavy computation
    // on a blocking thread) must not hold the process past it.
    runtime.shutdown_background();
    code
}

async fn run(cli: Cli) -> ExitCode {
    match cli.command.unwrap_or(Command::Serve(cli.config)) {
        Command::Serve(config) => match compass_gait::serve(config).await {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                complain(&e.to_string());
                ExitCode::FAILURE
            }
        },
        Command::Healthcheck(args) => {
            if compass_gait::healthcheck(&args).await {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            }
        }
        Command::Openapi => print(compass_gait::api::openapi::openapi_yaml().as_bytes()),
        Command::Figures(args) => match compass_gait::write_figures(&args.dir) {
            Ok(paths) => {
                let list: String = paths.iter().map(|p| format!("{}\n", p.display())).collect();
                print(list.as_bytes())
            }
            Err(e) => {
                complain(&e.to_string());
                ExitCode::FAILURE
            }
        },
    }
}

/// Writes `out` to standard output. A reader that went away (`| head -c1`: `EPIPE`) is not a
/// failure of this program; any other failure (`>/dev/full`) is said in one line on stderr.
/// `print!` would panic instead.
fn print(out: &[u8]) -> ExitCode {
    let mut stdout = io::stdout().lock();
    match stdout.write_all(out).and_then(|()| stdout.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            complain(&format!("cannot write to standard output: {e}"));
            ExitCode::FAILURE
        }
    }
}

/// One line on stderr, if stderr takes it (`eprintln!` would panic when it does not).
fn complain(message: &str) {
    let _ = writeln!(io::stderr(), "compass-gait: {message}");
}
