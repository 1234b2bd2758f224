//! Contract of the turnaround designer (issue 16): its optimum is feasible
//! when rechecked by other means than the optimiser's (the S-curve sampled
//! against the circle, the chain's continuity on a finer table, the
//! certified first-contact search over the whole passage), it is no worse
//! than any design of a grid the test lays itself, the contest's design is
//! reproduced with the S-curve length of the question-4 scene and the
//! passage time of the question-5 fastest-passage scene, and bad bounds give
//! an error that names the scene's line and field.

use benchdragon::analytic::{check_continuity, first_contact, ContactOptions, ContinuityOptions};
use benchdragon::dragon::DragonSpec;
use benchdragon::output::StudyFigures;
use benchdragon::path::{Path, SCurve, TurnaroundSpec};
use benchdragon::run::run_analytic;
use benchdragon::scene::{load_scene, parse_scene};
use benchdragon::studies::turnaround::turnaround_model;
use benchdragon::studies::{evaluate_design, turnaround_design, TurnaroundDesign, TurnaroundDesignOptions};
use rayon::prelude::*;
use std::sync::OnceLock;

/// The designer with its defaults (question 4's set-up), run once for all tests.
fn design() -> &'static TurnaroundDesign {
    static DESIGN: OnceLock<TurnaroundDesign> = OnceLock::new();
    DESIGN.get_or_init(|| turnaround_design(&DragonSpec::contest(), &TurnaroundDesignOptions::default()).unwrap())
}

#[test]
fn the_optimum_is_feasible_when_rechecked_independently() {
    let d = design();
    let o = d.optimum;
    assert!(o.feasible(), "{o:?}");
    let opts = TurnaroundDesignOptions::default();
    let sc = SCurve::design(TurnaroundSpec {
        ratio: o.ratio,
        entry_radius: Some(o.entry_radius),
        ..TurnaroundSpec::default()
    })
    .unwrap();
    // Inside the circle: the S-curve sampled every millimetre.
    let path = sc.path().unwrap();
    let n = (sc.length() / 1e-3).ceil() as usize;
    let far = (0..=n)
        .map(|k| path.point(path.q_of_s(sc.length() * k as f64 / n as f64)).coords.norm())
        .fold(0.0, f64::max);
    assert!(far <= opts.circle_radius + 1e-9, "farthest point {far} m");
    // Followable: the whole chain's continuity on a 0.25 s table (the designer uses 1 s).
    let dragon = DragonSpec::contest();
    let model = turnaround_model(&path, &dragon, 1.0);
    let (from, to) = o.passage;
    let m = ((to - from) / 0.25).ceil() as usize;
    let times: Vec<f64> = (0..=m).map(|k| from + (to - from) * k as f64 / m as f64).collect();
    let table = model.trajectory(&times).unwrap();
    assert_eq!(
        check_continuity(&model, &table, &ContinuityOptions::default()).unwrap(),
        None
    );
    // Collision-free: the certified contact search (not the sampled clearance) finds no contact.
    let contact = first_contact(
        &model,
        ContactOptions {
            t_start: from,
            t_end: to,
            ..ContactOptions::default()
        },
    )
    .unwrap();
    assert!(contact.is_none(), "{contact:?}");
    // Its reported clearance is positive and its passage time is the one the study recomputes.
    assert!(o.min_gap.unwrap().0 > 0.0);
    let again = evaluate_design(&DragonSpec::contest(), &opts, o.entry_radius, o.ratio).unwrap();
    assert_eq!(again, o);
}

#[test]
fn the_optimum_is_no_worse_than_any_design_of_a_grid_laid_by_the_test() {
    let d = design();
    let opts = TurnaroundDesignOptions::default();
    // 6 entry radii × 7 ratios, none on the designer's own 4 × 4 starting grid.
    let radii = [2.6, 3.0, 3.4, 3.8, 4.2, 4.45];
    let ratios = [0.6, 0.8, 0.95, 1.1, 1.4, 1.8, 2.5];
    let cells: Vec<(f64, f64)> = radii
        .iter()
        .flat_map(|&r| ratios.iter().map(move |&k| (r, k)))
        .collect();
    let points: Vec<_> = cells
        .par_iter()
        .map(|&(r, k)| evaluate_design(&DragonSpec::contest(), &opts, r, k).unwrap())
        .collect();
    let feasible = points.iter().filter(|p| p.feasible()).count();
    assert!(feasible >= 5, "only {feasible} feasible grid designs");
    for p in &points {
        assert!(
            d.optimum.cost() <= p.cost() + 1e-9,
            "optimum {} s beaten by {p:?}",
            d.optimum.cost()
        );
    }
    // And no worse than the contest's design, nor any design the study reports.
    for p in d.grid.iter().chain(&d.front).chain(std::iter::once(&d.contest)) {
        assert!(d.optimum.cost() <= p.cost() + 1e-9, "{p:?}");
    }
}

#[test]
fn the_contest_design_has_the_length_of_question_4_and_the_passage_time_of_question_5() {
    let d = design();
    let q4 = load_scene(std::path::Path::new("scenes/q4_turnaround.ron")).unwrap();
    let q4_length = q4.scurve.as_ref().unwrap().length();
    assert_eq!(d.contest.length, q4_length);
    assert!((d.contest.entry_radius, d.contest.ratio) == (4.5, 2.0));
    // The question-5 scene's passage is s = −100..100 m: the contest design's
    // with 100 m − L after the S-curve.
    let q5 = load_scene(std::path::Path::new("scenes/q5_fastest_passage.ron")).unwrap();
    let StudyFigures::FastestPassage(f) = run_analytic(&q5).unwrap().figures else {
        panic!("the q5 scene is a FastestPassage study");
    };
    let opts = TurnaroundDesignOptions {
        trail: 100.0 - q4_length,
        ..TurnaroundDesignOptions::default()
    };
    let p = evaluate_design(&DragonSpec::contest(), &opts, 4.5, 2.0).unwrap();
    assert_eq!(p.passage, (-100.0, 100.0));
    assert!(
        (p.passage_time.unwrap().time - f.min_passage_time).abs() <= 1e-9,
        "{:?} vs {}",
        p.passage_time,
        f.min_passage_time
    );
    // On the front's own definition its time is longer by the L metres after the S-curve.
    assert!(d.contest.cost() > p.cost());
}

#[test]
fn bad_bounds_give_an_error_naming_the_line_and_field() {
    let scene = |study: &str| {
        format!(
            "Scene(\n    dragon: Standard(),\n    path: Turnaround(pitch: 1.7, circle_radius: 4.5, ratio: 2.0),\n    \
             head: (speed: 1.0, start: ArcLength(0.0)),\n    time: (start: 0.0, end: 0.0),\n    \
             study: TurnaroundDesign(\n        {study}\n    ),\n)\n"
        )
    };
    for (study, field, words) in [
        (
            "entry_radius: (3.0, 5.0),",
            "study.entry_radius",
            "inside the turnaround circle",
        ),
        ("entry_radius: (4.0, 3.0),", "study.entry_radius", "≥ the lower"),
        ("entry_radius: (-1.0, 3.0),", "study.entry_radius", "> 0 m"),
        ("ratio: (2.0, 1.0),", "study.ratio", "≥ the lower"),
        ("ratio: (0.0, 1.0),", "study.ratio", "1e-4..=1e4"),
        ("start_grid: (0, 4),", "study.start_grid", "1..=20"),
        ("front_samples: 1000,", "study.front_samples", "at most 50"),
        ("lead: 5000.0,", "study.lead", "0..=1000"),
        ("speed_limit: 0.0,", "study.speed_limit", "> 0"),
        ("head_accel_limit: Some(-1.0),", "study.head_accel_limit", "> 0"),
    ] {
        let text = scene(study);
        let e = parse_scene(&text, "design.ron").unwrap_err().to_string();
        assert!(
            e.starts_with("design.ron:7: field `") && e.contains(field) && e.contains(words),
            "{study}: {e}"
        );
    }
    let e = parse_scene(
        &scene("").replace(
            "Turnaround(pitch: 1.7, circle_radius: 4.5, ratio: 2.0)",
            "Spiral(pitch: 0.55)",
        ),
        "design.ron",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("needs a Turnaround path"), "{e}");
}

#[test]
fn the_scene_writes_the_front_and_its_summary() {
    // The scene file with less work: a 2 × 2 grid, 3 front points, 10 iterations.
    let text = std::fs::read_to_string("scenes/turnaround_design.ron")
        .unwrap()
        .replace("start_grid: (4, 4)", "start_grid: (2, 2), max_iterations: 10")
        .replace("front_samples: 7", "front_samples: 3");
    let scene = parse_scene(&text, "turnaround_design.ron").unwrap();
    assert_eq!(scene.study.kind(), "turnaround_design");
    let report = run_analytic(&scene).unwrap();
    let StudyFigures::TurnaroundDesign(f) = &report.figures else {
        panic!("a TurnaroundDesign report");
    };
    assert_eq!(f.objective, "min_passage_time");
    assert_eq!(f.optimum.verdict, "feasible");
    assert!(f.optimum.passage_time.unwrap() <= f.contest.passage_time.unwrap());
    let (_, csv) = report
        .extra_files
        .iter()
        .find(|(name, _)| name == "design_front.csv")
        .unwrap();
    let csv = String::from_utf8(csv.clone()).unwrap();
    assert!(csv.lines().any(|l| l.starts_with("optimum,")) && csv.lines().any(|l| l.starts_with("contest,4.5")));
    assert_eq!(csv.lines().filter(|l| l.starts_with("front,")).count(), f.front_points);
}
