//! What the command-line tests share: a tiny scene and a way to write it.
#![allow(dead_code, reason = "each test file uses the parts it needs")]

use std::path::{Path, PathBuf};

/// A small dragon (5 boards) on the contest spiral: quick to run.
pub const TINY: &str = r#"
Scene(
    name: "tiny",
    dragon: Standard(body_count: 3),
    path: Spiral(pitch: 0.55),
    head: (speed: 1.0, start: Turn(16.0)),
    time: (start: 0.0, end: 10.0, step: 1.0),
    study: Trajectory(report_times: [0.0, 10.0]),
    outputs: (trajectory_csv: true, xlsx: "result1"),
)
"#;

/// Writes `text` to `dir/name` (making its folders) and returns the path.
pub fn write_scene(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    if let Some(d) = p.parent() {
        std::fs::create_dir_all(d).unwrap();
    }
    std::fs::write(&p, text).unwrap();
    p
}

/// [`TINY`] with another `name`.
pub fn tiny(name: &str) -> String {
    TINY.replace(r#"name: "tiny""#, &format!(r#"name: "{name}""#))
}
