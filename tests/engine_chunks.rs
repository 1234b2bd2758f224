//! The engine's multibody chunks (`engine.chunk_boards`,
//! `src/engine/chunks.rs`): the setting is checked where a user writes it,
//! and a chunked chain follows the analytic model on question 1. The
//! measurements that decided against making chunks the default are in
//! `src/engine/adaptive.rs`.

use benchdragon::compare::compare_states;
use benchdragon::engine::{EngineModel, EngineSettings};
use benchdragon::run::{head_motion, run_analytic, run_engine};
use benchdragon::scene::parse_scene;

fn q1_text() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q1_coil_in.ron")).expect("scene")
}

#[test]
fn a_chunk_size_of_zero_or_above_1000_is_refused_naming_the_file_line_and_field() {
    for bad in ["0", "1001"] {
        let text = q1_text().replace(
            "    outputs:",
            &format!("    engine: (chunk_boards: {bad}),\n    outputs:"),
        );
        let err = parse_scene(&text, "chunky.ron").expect_err("refused").to_string();
        for needle in ["chunky.ron:", "engine.chunk_boards", "1..=1000"] {
            assert!(err.contains(needle), "{needle:?} missing from: {err}");
        }
    }
}

#[test]
fn a_chain_of_four_board_chunks_follows_question_1_within_its_measured_error() {
    let text = q1_text()
        .replace("end: 300.0", "end: 10.0")
        .replace("[0.0, 60.0, 120.0, 180.0, 240.0, 300.0]", "[0.0, 10.0]")
        .replace("    outputs:", "    engine: (chunk_boards: 4),\n    outputs:");
    let scene = parse_scene(&text, "q1_chunks.ron").expect("scene");
    assert_eq!(scene.engine.chunk_boards, 4);
    let analytic = run_analytic(&scene).expect("analytic");
    let (engine, fig) = run_engine(&scene).expect("engine");
    let c = compare_states(&analytic.states, &engine.states);
    // Measured (December 2026): 1.24e-5 m at the tail (t = 1 s) and a
    // largest joint gap of 5.0e-7 m over 0..10 s, against 8.2e-7 m for the
    // all-impulse chain; see `adaptive.rs`.
    assert!(
        c.max_position_error < 4e-5,
        "position error {:e} m",
        c.max_position_error
    );
    assert!(fig.max_joint_error < 1.5e-6, "joint gap {:e} m", fig.max_joint_error);
}

#[test]
fn a_loads_run_refuses_chunks_naming_the_setting() {
    let scene = parse_scene(&q1_text(), "q1.ron").expect("scene");
    let settings = EngineSettings {
        substeps: 1,
        chunk_boards: 4,
        ..scene.engine
    };
    let mut model =
        EngineModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene), settings, 0.0).expect("engine");
    let err = model.run_with_loads(&[0.0, 1.0], 0.0).expect_err("refused").to_string();
    assert!(err.contains("chunk_boards") && err.contains("must be 1"), "{err}");
    assert_eq!(model.steps(), 0, "refused after stepping");
}
