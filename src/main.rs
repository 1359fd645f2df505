use std::process::ExitCode;

fn main() -> ExitCode {
    match gimbal::cli::parse() {
        Ok(cli) => gimbal::cli::run(cli),
        Err(code) => code,
    }
}
