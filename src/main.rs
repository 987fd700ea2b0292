//! The `srocket` command.

use std::process::ExitCode;

use clap::Parser;
use srocket::cli::Cli;

fn main() -> ExitCode {
    let result = srocket::commands::run(Cli::parse().command);
    if let Err(err) = &result {
        eprintln!("error: {err:#}");
    }
    srocket::error::exit_code(&result)
}
