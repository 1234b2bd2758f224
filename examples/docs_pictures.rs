//! Draws the README's picture of each contest question into `docs/`:
//! `cargo run --release --example docs_pictures`.
//!
//! Each picture is one of the files `run --pictures png` writes for the
//! scene; this picks one per question and writes it under `docs/`.

use benchdragon::output::{scene_files, FileOptions, ImageFormat};
use benchdragon::run::run_analytic;
use benchdragon::scene::load_scene;
use std::path::Path;

/// (scene, picture `run` writes, file under docs/).
const PICTURES: [(&str, &str, &str); 5] = [
    ("q1_coil_in", "dragon_end.png", "q1_dragon_300s.png"),
    ("q2_collision", "dragon_contact.png", "dragon_q2_contact.png"),
    ("q3_min_pitch", "clearance.png", "q3_clearance.png"),
    ("q4_turnaround", "scurve.png", "q4_scurve.png"),
    ("q5_speed_limit", "speed_ratios.png", "q5_speed_ratios.png"),
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for (scene, picture, target) in PICTURES {
        let scene = load_scene(&root.join(format!("scenes/{scene}.ron")))?;
        let report = run_analytic(&scene)?;
        let options = FileOptions {
            labels: report.outputs.labels,
            pictures: Some(ImageFormat::Png),
            animation: false,
        };
        let files = scene_files(&report, Some(scene.path.as_ref()), options)?;
        let (_, bytes) = files
            .iter()
            .find(|(name, _)| name == picture)
            .ok_or_else(|| format!("{} drew no {picture}", scene.file))?;
        let out = root.join("docs").join(target);
        std::fs::write(&out, bytes)?;
        println!("{}", out.display());
    }
    Ok(())
}
