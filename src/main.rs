//! The `srocket` command.

use std::process::ExitCode;

use clap::Parser;
use srocket::cli::{Cli, Command};
use srocket::commands;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run(args) => commands::run(&args),
        Command::Fly(args) => commands::fly(&args),
        Command::Size(args) => commands::size(&args),
        Command::Aero(args) => commands::aero(&args),
        Command::Check(args) => commands::check(&args),
        Command::Calibrate(args) => commands::calibrate(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            // Exit codes (STYLE.md): 0 ok, 1 run failed, 2 bad input.
            if commands::is_bad_input(&err) {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
