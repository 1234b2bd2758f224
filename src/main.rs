//! The `benchdragon` command; all logic lives in the library.

use std::process::ExitCode;

fn main() -> ExitCode {
    match benchdragon::cli::run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("Error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
