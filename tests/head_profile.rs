//! A head speed given as a profile (issue 16): the head's timing against
//! independent quadrature, RK4 against the closed form, handle speeds
//! against finite differences of handle positions, the engine against the
//! analytic model, and bad profiles refused with the file, line and field.
//!
//! Every tolerance is a few times the error measured here (printed with
//! `--nocapture`).

use assert_cmd::cargo::cargo_bin_cmd;
use benchdragon::analytic::{AnalyticModel, HeadIntegrator, HeadMotion, HeadSpec};
use benchdragon::compare::compare_states;
use benchdragon::motion::{Interpolation, ProfileAxis, SpeedProfile};
use benchdragon::run::{run_analytic, run_engine};
use benchdragon::scene::{load_scene, parse_scene, Scene, SceneError};
use std::sync::Arc;

/// Question 1's spiral and start, with `head` as the scene's head section.
fn q1_text(head: &str, study: &str) -> String {
    format!(
        "Scene(dragon: Standard(), path: Spiral(pitch: 0.55, direction: Inward), head: ({head}), \
         time: (start: 0.0, end: 60.0, step: 1.0), study: {study})"
    )
}

fn q1_scene() -> Scene {
    parse_scene(&q1_text("start: Turn(16.0)", "Trajectory()"), "q1.ron").unwrap()
}

/// Profiles of each kind: speeds between 0.6 and 1.9 m/s, over the first
/// 60 m or 60 s of the head's motion.
fn profiles() -> Vec<SpeedProfile> {
    let pts = [(0.0, 1.0), (12.0, 1.9), (25.0, 1.2), (40.0, 0.6), (60.0, 1.5)];
    let mut out = Vec::new();
    for axis in [ProfileAxis::ArcLength, ProfileAxis::Time] {
        for interp in [Interpolation::Linear, Interpolation::Cubic] {
            // Over arc length the points are offsets from the head's start.
            let offset = match axis {
                ProfileAxis::ArcLength => q1_scene().path.s_of_q(q1_scene().head_q0),
                ProfileAxis::Time => 0.0,
            };
            let shifted: Vec<(f64, f64)> = pts.iter().map(|&(x, v)| (x + offset, v)).collect();
            out.push(SpeedProfile::new(axis, interp, &shifted).unwrap());
        }
    }
    out
}

fn head(scene: &Scene, integrator: HeadIntegrator, profile: Option<SpeedProfile>) -> HeadMotion {
    HeadMotion::with_profile(
        scene.path.as_ref(),
        HeadSpec {
            q0: scene.head_q0,
            speed: 1.0,
            integrator,
            t_min: 0.0,
            t_max: 60.0,
        },
        profile.map(Arc::new),
    )
}

/// ∫_a^b f by composite Simpson with `n` (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut sum = f(a) + f(b);
    for k in 1..n {
        sum += f(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}

/// ∫_a^b f piece by piece between the profile's points (Simpson on each,
/// so the kinks at the points cost no accuracy).
fn piecewise_simpson(f: impl Fn(f64) -> f64, knots: &[f64], a: f64, b: f64) -> f64 {
    let mut cuts = vec![a];
    cuts.extend(knots.iter().copied().filter(|&k| k > a && k < b));
    cuts.push(b);
    cuts.windows(2).map(|w| simpson(&f, w[0], w[1], 2000)).sum()
}

#[test]
fn a_constant_profile_moves_the_head_as_the_constant_speed_does() {
    let scene = q1_scene();
    let s0 = scene.path.s_of_q(scene.head_q0);
    let mut worst = 0.0f64;
    for integrator in [HeadIntegrator::ClosedForm, HeadIntegrator::Rk4 { step: 0.01 }] {
        let plain = head(&scene, integrator, None);
        for profile in [
            SpeedProfile::constant(ProfileAxis::Time, 1.0).unwrap(),
            SpeedProfile::new(
                ProfileAxis::ArcLength,
                Interpolation::Cubic,
                &[(s0 - 5.0, 1.0), (s0 + 90.0, 1.0)],
            )
            .unwrap(),
        ] {
            let profiled = head(&scene, integrator, Some(profile));
            for k in 0..=600 {
                let t = 0.1 * k as f64;
                let a = scene.path.sample(plain.q_at(scene.path.as_ref(), t).unwrap()).point;
                let b = scene.path.sample(profiled.q_at(scene.path.as_ref(), t).unwrap()).point;
                worst = worst.max((a - b).norm());
                assert_eq!(profiled.speed_at(t), 1.0);
                assert_eq!(profiled.accel_at(t), 0.0);
            }
        }
    }
    println!("constant profile vs constant speed: {worst:.3e} m");
    assert!(worst <= 1e-12, "{worst:.3e} m");
}

#[test]
fn the_closed_form_timing_matches_independent_quadrature() {
    let scene = q1_scene();
    let s0 = scene.path.s_of_q(scene.head_q0);
    for profile in profiles() {
        let knots: Vec<f64> = profile.points().map(|p| p.0).collect();
        let label = format!("{:?} {:?}", profile.axis(), profile.interpolation());
        let h = head(&scene, HeadIntegrator::ClosedForm, Some(profile.clone()));
        let mut worst = 0.0f64;
        match profile.axis() {
            ProfileAxis::Time => {
                // s(t) − s0 = ∫_0^t v dt, beyond the last point too.
                for k in 1..=70 {
                    let t = k as f64;
                    let quad = piecewise_simpson(|t| profile.speed(t), &knots, 0.0, t);
                    worst = worst.max((h.s_at(t) - s0 - quad).abs());
                }
            }
            ProfileAxis::ArcLength => {
                // t(s) = ∫_{s0}^{s} ds / v, and s(t(s)) = s.
                for k in 1..=70 {
                    let s = s0 + k as f64;
                    let quad = piecewise_simpson(|s| 1.0 / profile.speed(s), &knots, s0, s);
                    worst = worst.max((h.t_of_s(s) - quad).abs());
                    worst = worst.max((h.s_at(quad) - s).abs());
                }
            }
        }
        println!("{label}: closed form vs Simpson {worst:.3e}");
        // Measured at most 4.5e-13 (s or m), round-off of sums of ~100.
        assert!(worst < 2e-12, "{label}: {worst:.3e}");
    }
}

#[test]
fn the_head_speed_and_acceleration_are_the_derivatives_of_its_position() {
    let scene = q1_scene();
    for profile in profiles() {
        let label = format!("{:?} {:?}", profile.axis(), profile.interpolation());
        let h = head(&scene, HeadIntegrator::ClosedForm, Some(profile));
        let (mut dv, mut da) = (0.0f64, 0.0f64);
        let e = 1e-4;
        for k in 0..=300 {
            // Off the points, where a linear profile's slope jumps.
            let t = 0.2 * k as f64 + 0.0137;
            let fd_v = (h.s_at(t + e) - h.s_at(t - e)) / (2.0 * e);
            let fd_a = (h.speed_at(t + e) - h.speed_at(t - e)) / (2.0 * e);
            dv = dv.max((fd_v - h.speed_at(t)).abs());
            da = da.max((fd_a - h.accel_at(t)).abs());
        }
        println!("{label}: speed vs d/dt s {dv:.3e} m/s, acceleration vs d/dt v {da:.3e} m/s²");
        // Measured at most 3.3e-10 m/s and 3.9e-11 m/s² (the differences'
        // round-off over a 2e-4 s span).
        assert!(dv < 1e-9, "{label}: {dv:.3e}");
        assert!(da < 1.5e-10, "{label}: {da:.3e}");
    }
}

#[test]
fn rk4_follows_the_closed_form_with_a_profile() {
    let scene = q1_scene();
    for profile in profiles() {
        let label = format!("{:?} {:?}", profile.axis(), profile.interpolation());
        let profile_axis = profile.axis();
        let exact = head(&scene, HeadIntegrator::ClosedForm, Some(profile.clone()));
        let rk4 = head(&scene, HeadIntegrator::Rk4 { step: 0.01 }, Some(profile));
        let mut worst = 0.0f64;
        for k in 0..=600 {
            let t = 0.1 * k as f64 + 0.003;
            let a = scene.path.sample(exact.q_at(scene.path.as_ref(), t).unwrap()).point;
            let b = scene.path.sample(rk4.q_at(scene.path.as_ref(), t).unwrap()).point;
            worst = worst.max((a - b).norm());
        }
        println!("{label}: RK4 (0.01 s) vs closed form {worst:.3e} m");
        // Measured at 0.01 s: 3.3e-7 m (linear) and 1.9e-7 m (cubic) over
        // arc length, where the steps straddle the points and the jump of
        // dv/ds (of d²v/ds² for the cubic) costs RK4 its order there; 3e-12 m
        // over time, whose points fall on the RK4 grid.
        let tol = match profile_axis {
            ProfileAxis::ArcLength => 1e-6,
            ProfileAxis::Time => 1e-11,
        };
        assert!(worst < tol, "{label}: {worst:.3e} m");
    }
}

#[test]
fn handle_speeds_are_the_derivatives_of_handle_positions() {
    let scene = q1_scene();
    for profile in profiles() {
        let label = format!("{:?} {:?}", profile.axis(), profile.interpolation());
        let model = AnalyticModel::new(
            scene.path.as_ref(),
            &scene.dragon,
            head(&scene, HeadIntegrator::ClosedForm, Some(profile)),
        );
        let e = 1e-3;
        let mut worst = 0.0f64;
        for t in [3.3, 17.7, 31.1, 52.9] {
            let (a, b, mid) = (
                model.state(t - e).unwrap(),
                model.state(t + e).unwrap(),
                model.state(t).unwrap(),
            );
            for i in 0..mid.len() {
                let fd = (b.position[i] - a.position[i]).norm() / (2.0 * e);
                worst = worst.max((fd - mid.speed[i]).abs());
            }
            // Not a fixed multiple of the head's speed any more.
            assert_eq!(mid.speed[0], model.head.speed_at(t));
        }
        println!("{label}: handle speeds vs central differences {worst:.3e} m/s");
        // Measured at most 1.2e-8 m/s (the differences' O(ε²) term).
        assert!(worst < 4e-8, "{label}: {worst:.3e} m/s");
    }
}

#[test]
fn the_engine_follows_the_analytic_model_with_a_profile() {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/formation_speed_profile.ron");
    let mut scene = load_scene(std::path::Path::new(p)).unwrap();
    scene.times.retain(|&t| t <= 20.0);
    if let benchdragon::scene::Study::Trajectory { report_times, .. } = &mut scene.study {
        report_times.clear();
    }
    let analytic = run_analytic(&scene).unwrap();
    let (engine, _) = run_engine(&scene).unwrap();
    let c = compare_states(&analytic.states, &engine.states);
    println!(
        "engine vs analytic, speed profile, 20 s: {:.3e} m, {:.3e} m/s",
        c.max_position_error, c.max_speed_error
    );
    let head_speed_gap = analytic
        .states
        .iter()
        .zip(&engine.states)
        .map(|(a, e)| (a.speed[0] - e.speed[0]).abs())
        .fold(0.0, f64::max);
    println!("head speed, engine vs profile: {head_speed_gap:.3e} m/s");
    // Measured 6.6e-5 m and 5.5e-4 m/s (the head's engine speed, the
    // chord velocity of the last step, 1.2e-4 m/s off). At constant speed
    // the same 20 s are 8.2e-7 m and 9.8e-5 m/s off: the engine's error
    // under an accelerating head is its own (README, "Variable head speed").
    assert!(c.max_position_error < 2e-4, "{:.3e} m", c.max_position_error);
    assert!(c.max_speed_error < 2e-3, "{:.3e} m/s", c.max_speed_error);
}

/// The error of loading `scene` (text) as `dir/scene.ron`, with `files`
/// (name, contents) written beside it.
fn load_error(scene: &str, files: &[(&str, &[u8])]) -> (SceneError, String) {
    let dir = tempfile::tempdir().unwrap();
    for (name, bytes) in files {
        std::fs::write(dir.path().join(name), bytes).unwrap();
    }
    let file = dir.path().join("scene.ron");
    std::fs::write(&file, scene).unwrap();
    let e = load_scene(&file).unwrap_err();
    let shown = e.to_string();
    // The CLI says the same and fails.
    let out = cargo_bin_cmd!("benchdragon")
        .args(["run", file.to_str().unwrap(), "--out"])
        .arg(dir.path().join("out"))
        .output()
        .unwrap();
    assert!(!out.status.success(), "{shown}");
    assert!(!dir.path().join("out").exists(), "no partial output");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    (e, stderr)
}

fn invalid(e: &SceneError) -> (&str, Option<usize>, &str) {
    match e {
        SceneError::Invalid { file, line, field, .. } => (file.as_str(), *line, field.as_str()),
        other => panic!("not an invalid field: {other}"),
    }
}

#[test]
fn bad_profiles_are_refused_naming_the_file_line_and_field() {
    let points = |pts: &str| {
        q1_text(
            &format!("start: Turn(16.0),\n profile: Some(Points(over: Time,\n points: {pts}))"),
            "Trajectory()",
        )
    };
    // A speed ≤ 0.
    let (e, stderr) = load_error(&points("[(0.0, 1.0), (5.0, 0.0)]"), &[]);
    assert_eq!(invalid(&e).1, Some(3));
    assert_eq!(invalid(&e).2, "head.profile.points");
    assert!(stderr.contains("point 1") && stderr.contains("> 0 m/s"), "{stderr}");
    // Not strictly increasing.
    let (e, stderr) = load_error(&points("[(0.0, 1.0), (5.0, 2.0), (5.0, 1.0)]"), &[]);
    assert_eq!(invalid(&e).2, "head.profile.points");
    assert!(stderr.contains("point 2"), "{stderr}");
    // Both a speed and a profile.
    let both = q1_text(
        "speed: 1.2, start: Turn(16.0), profile: Some(Points(over: Time, points: [(0.0, 1.0)]))",
        "Trajectory()",
    );
    let (e, _) = load_error(&both, &[]);
    assert_eq!(invalid(&e).2, "head.speed");
    // A study that assumes a constant speed.
    let study = q1_text(
        "start: Turn(16.0), profile: Some(Points(over: Time, points: [(0.0, 1.0)]))",
        "MinPitch(circle_radius: 4.5)",
    );
    let (e, stderr) = load_error(&study, &[]);
    assert_eq!(invalid(&e).2, "head.profile", "{stderr}");

    let csv_scene = q1_text(
        "start: Turn(16.0),\n profile: Some(Csv(file: \"profile.csv\", over: ArcLength))",
        "Trajectory()",
    );
    // Missing file: the scene's field, and the file it looked for.
    let (e, stderr) = load_error(&csv_scene, &[]);
    assert_eq!(invalid(&e).2, "head.profile.file");
    assert_eq!(invalid(&e).1, Some(2));
    assert!(stderr.contains("profile.csv"), "{stderr}");
    // Unknown column: the CSV's header line.
    let (e, stderr) = load_error(&csv_scene, &[("profile.csv", b"s,speed\n0,1\n")]);
    assert!(invalid(&e).0.ends_with("profile.csv"));
    assert_eq!(invalid(&e).1, Some(1));
    assert!(stderr.contains("no column `head_speed`"), "{stderr}");
    // A speed ≤ 0 on line 4 of the CSV.
    let (e, stderr) = load_error(
        &csv_scene,
        &[(
            "profile.csv",
            b"s,t,head_speed,binding_handle\n0,0,1,0\n1,1,2,3\n2,2,-1,3\n",
        )],
    );
    assert!(invalid(&e).0.ends_with("profile.csv"));
    assert_eq!(invalid(&e).1, Some(4), "{stderr}");
    // Too many rows: refused at the first row past the limit.
    let mut big = String::from("s,head_speed\n");
    for k in 0..=benchdragon::motion::MAX_PROFILE_POINTS {
        big.push_str(&format!("{k},1\n"));
    }
    let (e, stderr) = load_error(&csv_scene, &[("profile.csv", big.as_bytes())]);
    assert_eq!(
        invalid(&e).1,
        Some(benchdragon::motion::MAX_PROFILE_POINTS + 2),
        "{stderr}"
    );
    // Outside the scene's folder, or not a CSV file.
    for name in ["../profile.csv", "/etc/passwd", "profile.txt"] {
        let text = csv_scene.replace("profile.csv", name);
        let (e, stderr) = load_error(&text, &[]);
        assert_eq!(invalid(&e).2, "head.profile.file", "{stderr}");
        assert!(stderr.contains("relative to the scene's folder"), "{stderr}");
    }
    // Too many bytes: refused before parsing.
    let huge = vec![b' '; benchdragon::scene::MAX_PROFILE_BYTES as usize + 1];
    let (e, stderr) = load_error(&csv_scene, &[("profile.csv", &huge)]);
    assert_eq!(invalid(&e).2, "head.profile.file");
    assert!(stderr.contains("MAX_PROFILE_BYTES"), "{stderr}");
}

#[test]
fn a_profile_csv_beside_the_scene_is_read_by_header_name() {
    let dir = tempfile::tempdir().unwrap();
    let scene = q1_scene();
    let s0 = scene.path.s_of_q(scene.head_q0);
    // The FastestPassage study's columns, in its order.
    let csv = format!(
        "s,t,head_speed,binding_handle\n{},0,1.0,0\n{},40,1.5,7\n",
        s0,
        s0 + 50.0
    );
    std::fs::write(dir.path().join("profile.csv"), csv).unwrap();
    let text = q1_text(
        "start: Turn(16.0), profile: Some(Csv(file: \"profile.csv\", over: ArcLength, interpolation: Cubic))",
        "Trajectory()",
    );
    let file = dir.path().join("scene.ron");
    std::fs::write(&file, text).unwrap();
    let loaded = load_scene(&file).unwrap();
    let profile = loaded.head_profile.as_deref().unwrap();
    assert_eq!(profile.points().collect::<Vec<_>>(), vec![(s0, 1.0), (s0 + 50.0, 1.5)]);
    let report = run_analytic(&loaded).unwrap();
    let last = report.states.last().unwrap();
    assert!(last.speed[0] > 1.0 && last.speed[0] <= 1.5);
}
