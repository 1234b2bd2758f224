//! Issue 16's fastest passage against independent truth.
//!
//! - The limit curve 2 / max_i r_i(s) at every point of the profile against
//!   the independent reference (`tests/reference/`: its own S-curve, chain
//!   placement by a march and a bracketing root on chord distance, speeds
//!   by the projection rule written out; it never names the crate), every
//!   one of the 224 handles solved.
//! - The passage time against Simpson's rule on a 0.05 m grid of that
//!   reference (its own error estimated against the 0.1 m grid).
//! - With an acceleration limit, on the same reference grid: the ramps
//!   stay under the curve and v² never changes faster than 2a per metre.
//! - The forward–backward core against closed forms: a straight line with
//!   one speed bump, a standing start and stop (trapezoid and triangle).
//! - Check it by running it: the analytic model driven by the piecewise
//!   linear `run_profile` (a head speed profile over arc length, as a
//!   scene's `head.profile` sets it) keeps every handle at or under 2 m/s
//!   to 1e-9 m/s on a 0.02 s grid and at every node; a short engine run
//!   around the peak exceeds it only by the engine's own distance from the
//!   analytic speeds (measured 0.54 m/s there).
//!
//! Tolerances are a few times the differences measured (in the comments).

#[path = "reference/mod.rs"]
mod reference;

use benchdragon::analytic::{AnalyticModel, HeadMotion, HeadSpec};
use benchdragon::dragon::DragonSpec;
use benchdragon::engine::{EngineModel, EngineSettings};
use benchdragon::motion::{Interpolation, ProfileAxis, SpeedProfile};
use benchdragon::path::{CompositePath, Path, SCurve as CrateSCurve, TurnaroundSpec};
use benchdragon::studies::passage_profile::{time_optimal_profile, LimitPiece, ProfileOptions, SegmentKind};
use benchdragon::studies::{fastest_passage, PassageOptions, PassageResult, PassageSegment};
use rayon::prelude::*;
use reference::chain::{projection_speeds, Motion};
use reference::path::Turnaround;
use reference::scurve::SCurve;
use std::sync::{Arc, OnceLock};

const LIMIT: f64 = 2.0;
const ACCEL: f64 = 0.5;
/// The reference grid step (m).
const H: f64 = 0.05;

fn ref_path() -> Turnaround {
    Turnaround {
        s_curve: SCurve::construct(
            reference::PITCH_Q4,
            0.5 * reference::CIRCLE_DIAMETER,
            reference::ARC_RATIO,
        ),
    }
}

/// The reference's largest ratio with the head at arc length `s` (m).
fn ref_ratio(path: &Turnaround, s: f64) -> f64 {
    let motion = Motion::turnaround(path, 1.0);
    let chain = motion.chain(s, &reference::spacings());
    projection_speeds(path, &chain, 1.0).into_iter().fold(0.0, f64::max)
}

/// (s, R(s)) on the reference grid over [−100, 100] m.
fn ref_grid() -> &'static Vec<(f64, f64)> {
    static GRID: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    GRID.get_or_init(|| {
        let path = ref_path();
        let n = (200.0 / H).round() as usize;
        (0..=n)
            .into_par_iter()
            .map(|k| {
                let s = -100.0 + 200.0 * k as f64 / n as f64;
                (s, ref_ratio(&path, s))
            })
            .collect()
    })
}

fn crate_path() -> CompositePath {
    CrateSCurve::design(TurnaroundSpec::default()).unwrap().path().unwrap()
}

fn study(accel: Option<f64>) -> PassageResult {
    fastest_passage(
        &DragonSpec::contest(),
        &crate_path(),
        &PassageOptions {
            coil_in_end: Some(0.0),
            head_accel_limit: accel,
            ..PassageOptions::default()
        },
    )
    .unwrap()
}

fn plain() -> &'static PassageResult {
    static R: OnceLock<PassageResult> = OnceLock::new();
    R.get_or_init(|| study(None))
}

fn accelerated() -> &'static PassageResult {
    static R: OnceLock<PassageResult> = OnceLock::new();
    R.get_or_init(|| study(Some(ACCEL)))
}

#[test]
fn the_constant_speed_is_question_5s_answer() {
    let r = plain();
    // The contest answer 1.2462663582 m/s (README), from the same peak.
    assert!((r.constant_speed - 1.2462663582).abs() < 1e-9, "{}", r.constant_speed);
    assert!((r.constant_speed_time - 200.0 / r.constant_speed).abs() < 1e-12);
    assert_eq!(r.peak_handle, 3);
}

#[test]
fn the_limit_curve_matches_the_reference_at_every_profile_point() {
    let r = plain();
    let path = ref_path();
    let worst = r
        .profile
        .par_iter()
        .map(|p| {
            let v_ref = (LIMIT / ref_ratio(&path, p.s)).min(LIMIT);
            assert!(
                (p.head_speed - p.v_lim).abs() <= 1e-15 * p.v_lim,
                "without an acceleration limit the profile is the curve"
            );
            ((p.v_lim - v_ref).abs(), p.s)
        })
        .reduce(|| (0.0, 0.0), |a, b| if a.0 >= b.0 { a } else { b });
    println!(
        "{} points, largest |v_lim − reference| = {:.3e} m/s at s = {} m",
        r.profile.len(),
        worst.0,
        worst.1
    );
    // Measured 1.9e-12 m/s (the reference's root tolerance).
    assert!(worst.0 < 1e-10, "{worst:?}");
}

/// Simpson's rule of 1 / v over the reference grid taken every `stride`
/// points (the count of intervals must be even).
fn simpson(grid: &[(f64, f64)], stride: usize) -> f64 {
    let pts: Vec<f64> = grid.iter().step_by(stride).map(|&(_, r)| r.max(1.0) / LIMIT).collect();
    let n = pts.len() - 1;
    assert!(n.is_multiple_of(2));
    let h = H * stride as f64;
    let mut sum = pts[0] + pts[n];
    for (k, &f) in pts.iter().enumerate().take(n).skip(1) {
        sum += if k % 2 == 1 { 4.0 * f } else { 2.0 * f };
    }
    sum * h / 3.0
}

#[test]
fn the_passage_time_matches_quadrature_of_the_reference_grid() {
    let r = plain();
    let grid = ref_grid();
    let fine = simpson(grid, 1);
    let coarse = simpson(grid, 2);
    let diff = r.min_passage_time - fine;
    println!(
        "T = {:.9} s; reference Simpson 0.05 m: {fine:.9} s (0.1 m: {coarse:.9} s); difference {diff:+.3e} s, \
         the reference's own {:+.3e} s",
        r.min_passage_time,
        fine - coarse
    );
    // Measured: difference −2.7e-6 s with the reference's grids 2.4e-5 s
    // apart (Simpson across ~220 kinks converges only as h²): the crate is
    // within the reference's own error.
    assert!(diff.abs() < 2.0 * (fine - coarse).abs() + 1e-6, "{diff}");
    assert!(r.time_error < 1e-9, "{}", r.time_error);
}

/// The accelerated profile's speed at `s` (m) on the reference grid's
/// point `k`: a ramp in closed form, the curve by the reference.
fn profile_speed(segments: &[PassageSegment], s: f64, r_ref: f64) -> (f64, bool) {
    let sg = segments.iter().find(|sg| sg.s0 <= s && s <= sg.s1).unwrap();
    let curve = (LIMIT / r_ref).min(LIMIT);
    match sg.kind {
        SegmentKind::Curve => (curve, false),
        SegmentKind::Accelerate { c } => ((c + 2.0 * ACCEL * s).sqrt(), true),
        SegmentKind::Brake { c } => ((c - 2.0 * ACCEL * s).sqrt(), true),
    }
}

#[test]
fn with_an_acceleration_limit_the_ramps_stay_under_the_curve_and_the_speed_changes_at_most_at_the_limit() {
    let r = accelerated();
    let grid = ref_grid();
    let mut over: f64 = f64::NEG_INFINITY;
    let mut slope: f64 = 0.0;
    let mut ramps = 0;
    let mut prev: Option<(f64, f64)> = None;
    for &(s, rr) in grid {
        let (v, ramp) = profile_speed(&r.segments, s, rr);
        if ramp {
            ramps += 1;
            over = over.max(v * rr - LIMIT);
        }
        if let Some((s0, v0)) = prev {
            slope = slope.max(((v * v - v0 * v0) / (s - s0)).abs());
        }
        prev = Some((s, v));
    }
    println!(
        "{ramps} grid points on ramps, largest handle speed there − limit {over:+.3e} m/s; largest |d(v²)/ds| \
         {slope:.9} m/s² against 2a = {}; T = {:.9} s",
        2.0 * ACCEL,
        r.min_passage_time
    );
    assert!(ramps > 100);
    // Measured: −0.0 (a ramp touches the curve where it leaves it) and
    // |d(v²)/ds| = 2a to 1e-9 on ramp chords.
    assert!(over <= 1e-10, "{over}");
    assert!(slope <= 2.0 * ACCEL * (1.0 + 1e-6), "{slope}");
    assert!(r.min_passage_time > plain().min_passage_time);
}

#[test]
fn one_speed_bump_on_a_straight_line_gives_the_closed_form_ramps_and_time() {
    // v_lim = min(V, v_b + c·|s − s_b|): a kinked bump to v_b at s_b on an
    // otherwise fast straight line. With the acceleration limit a the
    // profile is min(V, √(v_b² + 2a·|s − s_b|)): ramps of d = (V² − v_b²)/(2a)
    // either side, T = 2(V − v_b)/a + (L − 2d)/V.
    let (l, big_v, v_b, s_b, c, a) = (100.0, 3.0, 1.0, 40.0, 20.0, 0.5);
    let v = move |s: f64| (v_b + c * (s - s_b).abs()).min(big_v);
    let dk = (big_v - v_b) / c;
    let pieces = LimitPiece::pieces(v, &[0.0, s_b - dk, s_b, s_b + dk, l], 0.5);
    let opts = ProfileOptions {
        accel_limit: Some(a),
        ..ProfileOptions::default()
    };
    let r = time_optimal_profile(&pieces, |s| Ok(v(s)), &opts).unwrap();
    let d = (big_v * big_v - v_b * v_b) / (2.0 * a);
    let exact = 2.0 * (big_v - v_b) / a + (l - 2.0 * d) / big_v;
    println!("{:?}; T = {} (exact {exact})", r.segments, r.time);
    assert_eq!(r.segments.len(), 4, "curve, brake, accelerate, curve");
    assert!((r.segments[0].s1 - (s_b - d)).abs() < 1e-9);
    assert!((r.segments[1].s1 - s_b).abs() < 1e-9);
    assert!((r.segments[2].s1 - (s_b + d)).abs() < 1e-9);
    assert!((r.time - exact).abs() < 1e-9, "{} vs {exact}", r.time);
    // Without the limit: 2·ln(V/v_b)/c + (L − 2·dk)/V.
    let r0 = time_optimal_profile(&pieces, |s| Ok(v(s)), &ProfileOptions::default()).unwrap();
    let exact0 = 2.0 * (big_v / v_b).ln() / c + (l - 2.0 * dk) / big_v;
    assert!((r0.time - exact0).abs() < 1e-10, "{} vs {exact0}", r0.time);
}

#[test]
fn a_standing_start_and_stop_give_the_trapezoid_and_the_triangle() {
    let a = 0.5;
    for (l, big_v, exact) in [
        (100.0, 2.0, 2.0 * 2.0 / a + (100.0 - 2.0 * 4.0) / 2.0),
        (4.0, 2.0, 2.0 * (4.0_f64 / a).sqrt()),
    ] {
        let pieces = LimitPiece::pieces(|_| big_v, &[0.0, l], 0.25);
        let opts = ProfileOptions {
            accel_limit: Some(a),
            start_speed: Some(0.0),
            end_speed: Some(0.0),
            ..ProfileOptions::default()
        };
        let r = time_optimal_profile(&pieces, |_| Ok(big_v), &opts).unwrap();
        assert!((r.time - exact).abs() < 1e-9, "L = {l}: {} vs {exact}", r.time);
        assert!(r.points[0].v.abs() < 1e-12 && r.points.last().unwrap().v.abs() < 1e-12);
    }
}

/// The analytic model driven by `r.run_profile` over arc length.
fn driven(path: &CompositePath, dragon: &DragonSpec, r: &PassageResult) -> (AnalyticModel<'static>, Vec<f64>) {
    let profile = SpeedProfile::new(ProfileAxis::ArcLength, Interpolation::Linear, &r.run_profile).unwrap();
    let path: &'static CompositePath = Box::leak(Box::new(path.clone()));
    let dragon: &'static DragonSpec = Box::leak(Box::new(dragon.clone()));
    let head = HeadMotion::with_profile(
        path,
        HeadSpec::closed_form(path.q_of_s(-100.0), 1.0),
        Some(Arc::new(profile)),
    );
    let mut times: Vec<f64> = r.run_profile.iter().map(|&(s, _)| head.t_of_s(s)).collect();
    let t_end = *times.last().unwrap();
    times.extend((0..=(t_end / 0.02) as usize).map(|k| k as f64 * 0.02));
    times.sort_by(f64::total_cmp);
    (AnalyticModel::new(path, dragon, head), times)
}

#[test]
fn running_the_profile_keeps_every_handle_at_or_under_the_limit() {
    let path = crate_path();
    let dragon = DragonSpec::contest();
    for r in [plain(), accelerated()] {
        let (model, times) = driven(&path, &dragon, r);
        let t_end = *times.last().unwrap();
        let states = model.trajectory(&times).unwrap();
        let (mut worst, mut at) = (0.0f64, 0.0);
        for st in &states {
            for &v in &st.speed {
                if v > worst {
                    (worst, at) = (v, st.t);
                }
            }
        }
        println!(
            "{} instants over {t_end:.6} s (profile time {:.9} s, optimum {:.9} s): largest handle speed {worst:.15} \
             m/s at t = {at:.6} s",
            times.len(),
            r.run_profile_time,
            r.min_passage_time
        );
        assert!(
            (t_end - r.run_profile_time).abs() < 1e-9,
            "the run takes the profile's time"
        );
        // Measured: 2 − 2e-13 m/s at a node on the curve.
        assert!(worst <= LIMIT + 1e-9, "{worst}");
        assert!(worst >= LIMIT - 1e-6, "the profile is tight: {worst}");
        assert!(r.run_profile_time - r.min_passage_time < 0.2, "{}", r.run_profile_time);
    }
}

#[test]
fn the_engine_runs_the_profile_and_exceeds_the_limit_only_by_its_own_error() {
    let path = crate_path();
    let dragon = DragonSpec::contest();
    let r = plain();
    let (model, _) = driven(&path, &dragon, r);
    // Ten seconds around the peak (the head at s = 14.48 m).
    let t0 = model.head.t_of_s(10.0);
    let times: Vec<f64> = (0..=100).map(|k| t0 + 0.1 * k as f64).collect();
    let mut engine = EngineModel::new(
        model.path,
        model.dragon,
        model.head.clone(),
        EngineSettings::default(),
        t0,
    )
    .unwrap();
    let states = engine.run(&times).unwrap();
    let analytic = model.trajectory(&times).unwrap();
    let (mut worst, mut diff) = (0.0f64, 0.0f64);
    for (e, a) in states.iter().zip(&analytic) {
        for (ve, va) in e.speed.iter().zip(&a.speed) {
            worst = worst.max(*ve);
            diff = diff.max((ve - va).abs());
        }
    }
    println!("engine: largest handle speed {worst:.6} m/s, largest |engine − analytic| {diff:.3e} m/s");
    assert!(
        worst <= LIMIT + 2.0 * diff + 1e-9,
        "{worst} with the engine's error {diff}"
    );
}

#[test]
fn the_passage_time_does_not_depend_on_the_grid() {
    // The kinks are cut exactly and every piece is integrated to 1e-11 s,
    // so the grid only decides what is found, not how well: measured
    // differences 1e-13 s between grids of 0.5, 0.25, 0.125 and 0.0625 m.
    for accel in [None, Some(ACCEL)] {
        let coarse = fastest_passage(
            &DragonSpec::contest(),
            &crate_path(),
            &PassageOptions {
                coil_in_end: Some(0.0),
                head_accel_limit: accel,
                grid_step: 0.5,
                ..PassageOptions::default()
            },
        )
        .unwrap();
        let fine = if accel.is_some() { accelerated() } else { plain() };
        let d = coarse.min_passage_time - fine.min_passage_time;
        println!("{accel:?}: 0.5 m grid − 0.25 m grid = {d:+.3e} s");
        assert!(d.abs() < 1e-9, "{d}");
    }
}

/// The q5 scene with `study` in place of its study.
fn scene_with(study: &str) -> Result<benchdragon::scene::Scene, benchdragon::scene::SceneError> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q5_fastest_passage.ron")).unwrap();
    let line = text.lines().find(|l| l.trim_start().starts_with("study:")).unwrap();
    benchdragon::scene::parse_scene(&text.replace(line, &format!("    study: {study},")), "passage.ron")
}

#[test]
fn bad_settings_are_refused_naming_their_field_and_line() {
    for (study, field) in [
        ("FastestPassage(from: 10.0, to: 5.0)", "study.to"),
        (
            "FastestPassage(from: 0.0, to: 5.0, start_speed: Some(1.0))",
            "study.start_speed",
        ),
        (
            "FastestPassage(from: 0.0, to: 5.0, head_accel_limit: Some(-1.0))",
            "study.head_accel_limit",
        ),
        (
            "FastestPassage(from: 0.0, to: 5.0, head_speed_limit: Some(0.0))",
            "study.head_speed_limit",
        ),
        (
            "FastestPassage(from: 0.0, to: 5.0, speed_limit: -2.0)",
            "study.speed_limit",
        ),
        ("FastestPassage(from: 0.0, to: 5.0, grid_step: 0.0)", "study.grid_step"),
        (
            "FastestPassage(from: 0.0, to: 1000.0, grid_step: 0.001)",
            "study.grid_step",
        ),
    ] {
        let e = scene_with(study).unwrap_err().to_string();
        assert!(e.contains(field) && e.contains("passage.ron:"), "{study}: {e}");
    }
}

#[test]
fn the_engine_refuses_the_study_by_name() {
    let scene = scene_with("FastestPassage(from: -100.0, to: 100.0)").unwrap();
    let e = benchdragon::run::run_engine(&scene).unwrap_err().to_string();
    assert!(e.contains("FastestPassage") && e.contains("analytic"), "{e}");
}

#[test]
fn the_shipped_run_scene_driven_by_the_profile_keeps_every_handle_under_the_limit() {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/fastest_passage_run.ron");
    let scene = benchdragon::scene::load_scene(std::path::Path::new(p)).unwrap();
    let report = benchdragon::run::run_analytic(&scene).unwrap();
    let worst = report
        .states
        .iter()
        .flat_map(|st| st.speed.iter().copied())
        .fold(0.0, f64::max);
    let head_end = report.states.last().unwrap().s[0];
    println!(
        "{} samples, largest handle speed {worst:.15} m/s, head at {head_end:.6} m at the end",
        report.states.len()
    );
    // Measured: 2 + 1e-15 m/s on the 0.1 s table, the CSV read back as the
    // scene's head profile.
    assert!(worst <= LIMIT + 1e-9 && worst > 1.99, "{worst}");
    assert!(head_end > 99.9 && head_end < 100.0, "{head_end}");
}

/// The options a scene's `study` line checks to (the q5 scene's path).
fn scene_options(study: &str) -> PassageOptions {
    match scene_with(study).unwrap().study {
        benchdragon::scene::Study::FastestPassage { options } => options,
        _ => unreachable!(),
    }
}

#[test]
fn an_acceleration_limit_below_the_rounding_floor_is_refused_and_one_above_keeps_the_closed_form() {
    // At 1e-20 m/s² a ramp's v² = 1 + 2a·s rounds to 1 everywhere and its
    // time (√u₁ − √u₀)/a came out 0 s for a 20 s passage (exit 0).
    for a in ["1e-20", "1e-13", "1e-6"] {
        let study =
            format!("FastestPassage(from: -10.0, to: 10.0, head_accel_limit: Some({a}), start_speed: Some(1.0), end_speed: Some(1.0))");
        let e = scene_with(&study).unwrap_err().to_string();
        assert!(
            e.contains("study.head_accel_limit") && e.contains("8.882e-5"),
            "{a}: {e}"
        );
        let lib = fastest_passage(
            &DragonSpec::contest(),
            &crate_path(),
            &PassageOptions {
                from: -10.0,
                to: 10.0,
                head_accel_limit: Some(a.parse().unwrap()),
                start_speed: Some(1.0),
                end_speed: Some(1.0),
                coil_in_end: Some(0.0),
                ..PassageOptions::default()
            },
        );
        assert!(lib.unwrap_err().to_string().contains("head_accel_limit"), "{a}");
    }
    // Just above the floor: from 1 m/s the curve (≥ 1.8 m/s here) is never
    // reached, so the head speeds up to the middle and brakes back:
    // T = 2·(√(1 + 2a·10) − 1)/a.
    let a: f64 = 1e-4;
    let opts = scene_options(&format!(
        "FastestPassage(from: -10.0, to: 10.0, head_accel_limit: Some({a}), start_speed: Some(1.0), end_speed: Some(1.0))"
    ));
    let r = fastest_passage(&DragonSpec::contest(), &crate_path(), &opts).unwrap();
    let exact = 2.0 * ((1.0 + 2.0 * a * 10.0).sqrt() - 1.0) / a;
    println!("a = {a}: {} s, closed form {exact} s", r.min_passage_time);
    assert!(
        (r.min_passage_time - exact).abs() < 1e-9,
        "{} vs {exact}",
        r.min_passage_time
    );
}

#[test]
fn a_grid_coarser_than_the_kinks_is_refused_and_the_coarsest_allowed_finds_the_reference_peak() {
    // grid_step 10 m on a 20 m passage: 10.0 s instead of 10.035 s and a
    // constant speed of 1.967 m/s at which handle 1 exceeds 2 m/s.
    for step in ["10.0", "8.0", "0.41"] {
        let e = scene_with(&format!("FastestPassage(from: -10.0, to: 10.0, grid_step: {step})"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("study.grid_step") && e.contains("0.2750"), "{step}: {e}");
    }
    // The coarsest step the scene accepts (a sixth of the 1.65 m spacing)
    // against the independent reference's largest ratio on a 5 mm grid.
    let opts = scene_options("FastestPassage(from: -10.0, to: 10.0, grid_step: 0.275)");
    let r = fastest_passage(&DragonSpec::contest(), &crate_path(), &opts).unwrap();
    let path = ref_path();
    let n = 4000;
    let ref_peak = (0..=n)
        .into_par_iter()
        .map(|k| ref_ratio(&path, -10.0 + 20.0 * k as f64 / n as f64))
        .reduce(|| 0.0, f64::max);
    println!("peak ratio {} (reference {ref_peak})", r.peak_ratio);
    // The 5 mm grid lies under the true peak by at most curvature × h²/8.
    assert!(
        r.peak_ratio >= ref_peak - 1e-12 && r.peak_ratio - ref_peak < 1e-5,
        "{} vs {ref_peak}",
        r.peak_ratio
    );
    assert!(
        (r.constant_speed - LIMIT / ref_peak).abs() < 1e-5,
        "{}",
        r.constant_speed
    );
}
