//! The `compass-gait` binary: parse the command line and dispatch. Everything else is in the library.

use std::process::ExitCode;

use clap::Parser;
use compass_gait::config::{Cli, Command};

#[tokio::main]
async fn main() -> ExitCode {
    let cli = Cli::parse();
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
            print!("{}", compass_gait::api::docs::openapi_yaml());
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
