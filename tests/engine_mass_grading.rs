//! The engine's graded solver masses (`engine.mass_grading`): the setting
//! is checked where a user writes it, the loads studies (forces read from
//! joint impulses) refuse it, and a graded chain still follows question 1
//! (the masses change only the solver's conditioning). The measurements
//! that decided against making it the default are in
//! `src/engine/adaptive.rs`.

use benchdragon::compare::compare_states;
use benchdragon::engine::{EngineModel, EngineSettings};
use benchdragon::run::{head_motion, run_analytic, run_engine};
use benchdragon::scene::parse_scene;

fn q1_text() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q1_coil_in.ron")).expect("scene")
}

#[test]
fn a_grading_below_1_or_too_steep_for_the_dragon_is_refused_naming_the_file_line_and_field() {
    // 3^222 = 4e105: the tail's factor would pass the 1e-100 floor.
    for (bad, reason) in [("0.5", ">= 1"), ("-1.0", ">= 1"), ("3.0", "too large for this dragon")] {
        let text = q1_text().replace(
            "    outputs:",
            &format!("    engine: (mass_grading: {bad}),\n    outputs:"),
        );
        let err = parse_scene(&text, "graded.ron").expect_err("refused").to_string();
        for needle in ["graded.ron:", "engine.mass_grading", reason] {
            assert!(err.contains(needle), "{needle:?} missing from: {err}");
        }
    }
    let text = q1_text().replace("    outputs:", "    engine: (mass_grading: 2.0),\n    outputs:");
    let scene = parse_scene(&text, "graded.ron").expect("r = 2 fits 223 boards");
    assert_eq!(scene.engine.mass_grading, 2.0);
}

#[test]
fn a_non_finite_grading_is_refused_by_the_settings() {
    for bad in [f64::NAN, f64::INFINITY] {
        let s = EngineSettings {
            mass_grading: bad,
            ..EngineSettings::default()
        };
        let err = s.validate().expect_err("refused").to_string();
        assert!(err.contains("mass_grading"), "{err}");
    }
}

#[test]
fn a_loads_run_refuses_graded_masses_naming_the_setting() {
    let scene = parse_scene(&q1_text(), "q1.ron").expect("scene");
    let settings = EngineSettings {
        substeps: 1,
        mass_grading: 1.1,
        ..scene.engine
    };
    let mut model =
        EngineModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene), settings, 0.0).expect("engine");
    let err = model.run_with_loads(&[0.0, 1.0], 0.0).expect_err("refused").to_string();
    assert!(err.contains("mass_grading") && err.contains("must be 1"), "{err}");
    assert_eq!(model.steps(), 0, "refused after stepping");
}

#[test]
fn a_graded_chain_still_follows_question_1_within_its_measured_error() {
    let text = q1_text()
        .replace("end: 300.0", "end: 2.0")
        .replace("[0.0, 60.0, 120.0, 180.0, 240.0, 300.0]", "[0.0, 2.0]")
        .replace("    outputs:", "    engine: (mass_grading: 1.05),\n    outputs:");
    let scene = parse_scene(&text, "q1_graded.ron").expect("scene");
    assert_eq!(scene.engine.mass_grading, 1.05);
    let analytic = run_analytic(&scene).expect("analytic");
    let (engine, fig) = run_engine(&scene).expect("engine");
    let c = compare_states(&analytic.states, &engine.states);
    // Measured (December 2026): 9.6e-6 m at the tail (t = 1 s) and a
    // largest joint gap of 7.1e-7 m over 0..2 s, against 8.2e-7 m and
    // 4.8e-7 m with the real masses; see `adaptive.rs`.
    assert!(
        c.max_position_error < 3e-5,
        "position error {:e} m",
        c.max_position_error
    );
    assert!(fig.max_joint_error < 2e-6, "joint gap {:e} m", fig.max_joint_error);
}
