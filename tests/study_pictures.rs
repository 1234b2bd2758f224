//! Questions 3, 4 and 5 draw their own pictures: each is written, is a
//! non-empty SVG, and holds the elements it promises (the scan's root and the
//! shaded feasible side; the S-curve's arcs, centres and tangent points and
//! the shortening chart's candidates; every handle's speed with the binding
//! one and the limit; the critical and peak boards in red).

use benchdragon::output::{scene_files, FileOptions, ImageFormat};
use benchdragon::run::run_analytic;
use benchdragon::scene::load_scene;
use std::path::Path;

/// The SVG pictures of a shipped scene, as (name, text).
fn pictures(scene: &str) -> Vec<(String, String)> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(scene);
    let scene = load_scene(&path).expect("scene loads");
    let report = run_analytic(&scene).expect("scene runs");
    let options = FileOptions {
        labels: report.outputs.labels,
        pictures: Some(ImageFormat::Svg),
        animation: false,
    };
    scene_files(&report, Some(scene.path.as_ref()), options)
        .expect("files")
        .into_iter()
        .filter(|(n, _)| n.ends_with(".svg"))
        .map(|(n, b)| (n, String::from_utf8(b).expect("SVG is text")))
        .collect()
}

fn svg<'a>(files: &'a [(String, String)], name: &str) -> &'a str {
    let text = &files
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("{name} drawn; got {:?}", files.iter().map(|f| &f.0).collect::<Vec<_>>()))
        .1;
    assert!(text.starts_with("<svg") && text.len() > 1000, "{name} is a picture");
    text
}

fn red_boards(svg: &str) -> usize {
    svg.split("<polygon")
        .skip(1)
        .filter(|p| p.contains("fill=\"#FF0000\""))
        .count()
}

#[test]
fn question_three_draws_the_clearance_scan_and_the_critical_contact() {
    let files = pictures("q3_min_pitch.ron");
    let clearance = svg(&files, "clearance.svg");
    assert!(clearance.contains("minimum pitch 0.45033"), "the root is labelled");
    assert!(
        clearance.contains("collision-free pitches"),
        "the feasible side is shaded"
    );
    assert!(
        clearance.matches("<circle").count() >= 26,
        "a point per scanned pitch (0.30..0.55 by 0.01)"
    );
    let critical = svg(&files, "dragon_critical.svg");
    assert_eq!(red_boards(critical), 2, "the touching pair is red");
}

#[test]
fn question_four_draws_the_s_curve_and_the_shortening_study() {
    let files = pictures("q4_turnaround.ron");
    let scurve = svg(&files, "scurve.svg");
    for text in [
        "arc 1, R1 = 3.005418 m",
        "arc 2, R2 = 1.502709 m",
        "tangent point",
        "entry",
        "exit",
        "C1",
        "C2",
    ] {
        assert!(scurve.contains(text), "the S-curve picture shows {text:?}");
    }
    let shortening = svg(&files, "shortening.svg");
    let legend: Vec<&str> = shortening
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with("ratio R1/R2 = "))
        .collect();
    assert_eq!(
        legend,
        [
            "ratio R1/R2 = 1",
            "ratio R1/R2 = 1.5",
            "ratio R1/R2 = 2",
            "ratio R1/R2 = 3",
            "ratio R1/R2 = 4"
        ],
        "a line per ratio"
    );
    // The README's table: 3 + 2 + 1 + 1 + 0 candidates the dragon follows.
    let feasible = shortening.matches("<circle").count();
    assert_eq!(feasible, 7, "filled markers are the feasible candidates");
    assert!(svg(&files, "speeds.svg").contains("narrower peaks are not shown"));
}

#[test]
fn question_five_draws_every_handle_speed_and_the_peak() {
    let files = pictures("q5_speed_limit.ron");
    let ratios = svg(&files, "speed_ratios.svg");
    assert!(ratios.contains("handle 3 (binding)"));
    assert!(ratios.contains("limit 2 m/s"));
    assert!(
        ratios.contains("peak 2.000000 m/s"),
        "the binding handle reaches the limit"
    );
    assert!(ratios.contains("1.2462664 m/s"), "the head speed is in the title");
    let peak = svg(&files, "dragon_peak.svg");
    assert_eq!(red_boards(peak), 2, "the boards at the binding handle are red");
}
