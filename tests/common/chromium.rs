//! Where the browser tests find Chromium, and what they do without it.
//! Included by `#[path]` from the test crates that drive a browser; the
//! including crate provides `in_ci()` and `note(line)` at its root or in the
//! module that includes this one.

use std::path::PathBuf;

/// Debian's Chromium; `BENCHDRAGON_CHROMIUM` names another binary.
pub fn chromium_binary() -> PathBuf {
    std::env::var_os("BENCHDRAGON_CHROMIUM").map_or_else(|| PathBuf::from("/usr/bin/chromium"), PathBuf::from)
}

/// Whether Chromium is there to run the browser checks. Without it a check
/// is skipped with a line saying why, except under `CI=true`, where a check
/// that cannot run is a failure.
pub fn chromium_present() -> bool {
    let bin = chromium_binary();
    if bin.exists() {
        return true;
    }
    let why = format!(
        "chromium not found at {} (set BENCHDRAGON_CHROMIUM to another binary, or apt-get install chromium)",
        bin.display()
    );
    assert!(!super::in_ci(), "CI=true and the browser checks cannot run: {why}");
    super::note(&format!("SKIPPED: {why}"));
    false
}
