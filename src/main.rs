//! The `srocket` command.

use std::process::ExitCode;

use clap::Parser;
use srocket::cli::Cli;

fn main() -> ExitCode {
    let result = srocket::commands::run(Cli::parse().command);
    if let Err(err) = &result
        && !srocket::error::is_closed_output(err)
    {
        eprintln!("error: {err:#}");
    }
    srocket::error::exit_code(&result)
}
