//! The `compass-gait` binary: parse the command line and dispatch. Everything else is in the library.

use std::process::ExitCode;

use clap::Parser;
use compass_gait::config::{Cli, Command};

fn main() -> ExitCode {
    let Ok(runtime) = tokio::runtime::Runtime::new() else {
        eprintln!("compass-gait: cannot start the async runtime");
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
                eprintln!("compass-gait: {e}");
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
        Command::Openapi => {
            print!("{}", compass_gait::api::openapi::openapi_yaml());
            ExitCode::SUCCESS
        }
        Command::Figures(args) => match compass_gait::write_figures(&args.dir) {
            Ok(paths) => {
                paths.iter().for_each(|p| println!("{}", p.display()));
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("compass-gait: {e}");
                ExitCode::FAILURE
            }
        },
    }
}
