//! The `benchdragon` command; all logic lives in the library.

use std::process::ExitCode;

/// mimalloc keeps freed pages for reuse; see `Cargo.toml`.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> ExitCode {
    match benchdragon::cli::run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("Error: {}", benchdragon::cli::error_message(&e));
            ExitCode::FAILURE
        }
    }
}
