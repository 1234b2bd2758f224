//! Every scene shipped in `scenes/` loads and passes validation.

#[test]
fn every_shipped_scene_loads() {
    let mut count = 0;
    for entry in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes")).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "ron") {
            benchdragon::scene::load_scene(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            count += 1;
        }
    }
    assert!(count >= 2);
}

#[test]
fn question_two_scene_finds_the_contact_to_a_microsecond() {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q2_collision.ron");
    let scene = benchdragon::scene::load_scene(std::path::Path::new(p)).unwrap();
    let report = benchdragon::run::run_analytic(&scene).unwrap();
    let c = report.contact.expect("a contact");
    assert!((c.time - 412.473838).abs() < 1e-6, "{}", c.time);
    // Boards 1 and 9, 0-based.
    assert_eq!(c.boards, (0, 8));
}

fn figure(report: &benchdragon::output::Report, name: &str) -> serde_json::Value {
    serde_json::json!(report.figures)
        .get(name)
        .cloned()
        .unwrap_or_else(|| panic!("no figure {name}"))
}

#[test]
fn question_five_scene_reports_the_head_speed_limit() {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q5_speed_limit.ron");
    let scene = benchdragon::scene::load_scene(std::path::Path::new(p)).unwrap();
    let report = benchdragon::run::run_analytic(&scene).unwrap();
    let v = figure(&report, "max_head_speed").as_f64().unwrap();
    assert!((v - 1.2462664).abs() < 1e-7, "{v}");
    assert!((figure(&report, "turnaround_length").as_f64().unwrap() - 13.621245).abs() < 1e-6);
    assert_eq!(figure(&report, "peak_handle"), 3);
}

#[test]
fn question_four_scene_gives_the_contest_table_and_the_s_curve() {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q4_turnaround.ron");
    let mut scene = benchdragon::scene::load_scene(std::path::Path::new(p)).unwrap();
    // The shortening study is checked in tests/turnaround.rs; skip it here.
    if let benchdragon::scene::Study::Turnaround { shortening, .. } = &mut scene.study {
        *shortening = None;
    }
    let report = benchdragon::run::run_analytic(&scene).unwrap();
    assert_eq!(report.states.len(), 201);
    assert_eq!(report.states[0].t, -100.0);
    let radii = figure(&report, "arc_radii");
    assert!((radii[0].as_f64().unwrap() - 2.0 * radii[1].as_f64().unwrap()).abs() < 1e-12);
    let head0 = &report.states[100];
    assert!((head0.position[0].x + 2.711856).abs() < 1e-6 && (head0.position[0].y + 3.591078).abs() < 1e-6);
}
