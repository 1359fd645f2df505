use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    gimbal::cli::run(gimbal::cli::Cli::parse())
}
