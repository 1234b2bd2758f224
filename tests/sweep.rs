//! A sweep's figures are those of single runs at the same values.

use benchdragon::run::run_analytic;
use benchdragon::scene::{parse_scene, parse_set};
use benchdragon::sweep::{figures, sweep};

const SCENE: &str = r#"
Scene(
    dragon: Standard(body_count: 20),
    path: Spiral(pitch: 0.55),
    head: (speed: 1.0, start: Turn(8.0)),
    time: (start: 0.0, end: 50.0, step: 1.0),
    study: Trajectory(),
)
"#;

#[test]
fn sweep_points_equal_single_runs() {
    let sets = [
        parse_set("path.pitch=0.50:0.60:0.05").unwrap(),
        parse_set("head.speed=1,1.5").unwrap(),
    ];
    let points = sweep(SCENE, "inline.ron", &sets, &|| ()).unwrap();
    assert_eq!(points.len(), 6);
    for p in &points {
        let text = SCENE
            .replace("pitch: 0.55", &format!("pitch: {}", p.values[0].1))
            .replace("speed: 1.0", &format!("speed: {}", p.values[1].1));
        let single = run_analytic(&parse_scene(&text, "single.ron").unwrap()).unwrap();
        assert_eq!(*p, figures(&single, p.values.clone()));
        assert!(p.min_separation.is_finite() && p.peak_speed >= p.values[1].1 * 0.999);
    }
}

#[test]
fn a_sweep_of_an_unknown_field_names_it() {
    let err = sweep(SCENE, "inline.ron", &[parse_set("path.pich=1").unwrap()], &|| ()).unwrap_err();
    assert!(err.to_string().contains("pich"), "{err}");
}

#[test]
fn integer_fields_take_whole_numbers() {
    let ok = sweep(
        SCENE,
        "inline.ron",
        &[parse_set("dragon.body_count=5,6").unwrap()],
        &|| (),
    )
    .unwrap();
    assert_eq!(ok.len(), 2);
    let err = sweep(
        SCENE,
        "inline.ron",
        &[parse_set("dragon.body_count=5.5").unwrap()],
        &|| (),
    )
    .unwrap_err();
    assert!(err.to_string().contains("whole number"), "{err}");
}

#[test]
fn a_sweep_of_question_two_matches_single_runs() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q2_collision.ron");
    let source = std::fs::read_to_string(path).unwrap();
    let points = sweep(
        &source,
        path,
        &[parse_set("path.pitch=0.45,0.50,0.55").unwrap()],
        &|| (),
    )
    .unwrap();
    for p in &points {
        let text = source.replace("pitch: 0.55", &format!("pitch: {}", p.values[0].1));
        let single = run_analytic(&parse_scene(&text, path).unwrap()).unwrap();
        assert_eq!(*p, figures(&single, p.values.clone()));
    }
    assert!((points[2].collision_time.unwrap() - 412.473838).abs() < 1e-6);
    // Boards 1 and 9, 0-based.
    assert_eq!(points[2].colliding_boards, Some((0, 8)));
}

/// A sweep of a `Trajectory` scene reports, at each point, the first
/// contact of its table's span, which a `FirstContact` study of the same
/// motion finds on its own.
#[test]
fn a_trajectory_sweep_reports_the_tables_first_contact() {
    let coil = SCENE.replace("end: 50.0", "end: 100.0");
    let sets = [parse_set("path.pitch=0.55,0.9").unwrap()];
    let points = sweep(&coil, "inline.ron", &sets, &|| ()).unwrap();
    let mut touching = 0;
    for p in &points {
        let text = coil
            .replace("pitch: 0.55", &format!("pitch: {}", p.values[0].1))
            .replace("study: Trajectory()", "study: FirstContact()");
        let study = run_analytic(&parse_scene(&text, "contact.ron").unwrap()).unwrap();
        let expected = study.contact.as_ref().map(|c| (c.time, c.boards));
        assert_eq!(p.collision_time.zip(p.colliding_boards), expected, "{p:?}");
        if expected.is_some() {
            touching += 1;
            assert_eq!(p.min_separation, 0.0);
        }
    }
    assert_eq!(
        touching, 1,
        "the 0.55 m pitch touches within 100 s, 0.9 m does not: {points:?}"
    );
}
