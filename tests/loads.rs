//! The carriers' forces of the analytic model against independent truth.
//!
//! Contract: at every sample of question 1 (0..300 s) and of the question 4
//! turnaround (−100..100 s, both sides of every curvature jump)
//! - the carriers' forces add up to Σ m_k A_k and their moments about the
//!   origin to Σ (c_k × m_k A_k + I_k α_k), the accelerations being second
//!   differences of the solved positions (not the crate's own accelerations);
//! - every rail force is normal to the path tangent, sampled afresh, to
//!   1e-12 relative;
//! - the drive force's power C_0 · v_0 equals dE/dt, E the kinetic energy
//!   (translational and rotational) differentiated numerically;
//! - the forces equal those of Newton–Euler fed with finite-difference
//!   accelerations, on a dense grid;
//! - a straight line at constant speed gives zero force, and a circle of
//!   radius R the closed form C_i = −(m_{i−1} + m_i)/2 · v²/R · (P_i − O)/R
//!   (each board's mass split between its handles, pulled to the centre).
//!
//! Tolerances are a few times the errors measured (stated at each).

use benchdragon::analytic::{loads_at, newton_euler, AnalyticModel, HeadMotion, HeadSpec};
use benchdragon::chain::{board_twists, BoardAccel, CarrierLoads, ChainState, CurvatureSide};
use benchdragon::dragon::DragonSpec;
use benchdragon::path::{circle, Line, Path, Spiral};
use benchdragon::run::head_motion;
use benchdragon::scene::load_scene;
use nalgebra::{Point2, Vector2};

fn q1_path() -> Spiral {
    Spiral::coil_in(0.55)
}

fn q1_head(path: &Spiral) -> HeadMotion {
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    HeadMotion::new(path, HeadSpec::closed_form(q0, 1.0))
}

fn cross(a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Board centres and axis angles of a state.
fn centres_angles(st: &ChainState, boards: usize) -> (Vec<Point2<f64>>, Vec<f64>) {
    (0..boards)
        .map(|k| {
            let d = st.position[k] - st.position[k + 1];
            (nalgebra::center(&st.position[k], &st.position[k + 1]), d.y.atan2(d.x))
        })
        .unzip()
}

/// Wraps an angle difference into (−π, π].
fn wrap(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    a - tau * (a / tau).round()
}

/// Board accelerations by central second differences of the positions
/// solved at t − h, t, t + h.
fn fd_accels(model: &AnalyticModel<'_>, t: f64, h: f64) -> (ChainState, Vec<BoardAccel>) {
    let n = model.dragon.board_count();
    let st = model.state(t).unwrap();
    let (c0, a0) = centres_angles(&st, n);
    let (cm, am) = centres_angles(&model.state(t - h).unwrap(), n);
    let (cp, ap) = centres_angles(&model.state(t + h).unwrap(), n);
    let acc = (0..n)
        .map(|k| BoardAccel {
            centre: ((cp[k] - c0[k]) - (c0[k] - cm[k])) / (h * h),
            alpha: (wrap(ap[k] - a0[k]) - wrap(a0[k] - am[k])) / (h * h),
        })
        .collect();
    (st, acc)
}

/// Largest |F| over the handles (N).
fn scale(l: &CarrierLoads) -> f64 {
    l.force.iter().map(|f| f.norm()).fold(0.0, f64::max)
}

/// Checks the force and torque balance of `loads` against finite-difference
/// accelerations; returns the largest residuals relative to Σ|m A|.
fn balance(model: &AnalyticModel<'_>, loads: &CarrierLoads, st: &ChainState, acc: &[BoardAccel]) -> (f64, f64) {
    let (mut sum_f, mut sum_ma, mut norm_ma) = (Vector2::zeros(), Vector2::zeros(), 0.0);
    let (mut moment_f, mut moment_ma, mut norm_moment) = (0.0, 0.0, 0.0);
    for (i, f) in loads.force.iter().enumerate() {
        sum_f += f;
        moment_f += cross(st.position[i].coords, *f);
    }
    for (k, a) in acc.iter().enumerate() {
        let spec = model.dragon.boards()[k];
        let c = nalgebra::center(&st.position[k], &st.position[k + 1]).coords;
        let ma = a.centre * spec.mass();
        sum_ma += ma;
        norm_ma += ma.norm();
        let m = cross(c, ma) + spec.inertia() * a.alpha;
        moment_ma += m;
        norm_moment += cross(c, ma).abs() + (spec.inertia() * a.alpha).abs();
    }
    (
        (sum_f - sum_ma).norm() / norm_ma,
        (moment_f - moment_ma).abs() / norm_moment,
    )
}

#[test]
fn forces_and_moments_balance_the_boards_inertia_at_every_sample_of_question_one() {
    let path = q1_path();
    let dragon = DragonSpec::contest();
    let model = AnalyticModel::new(&path, &dragon, q1_head(&path));
    let (mut worst_f, mut worst_m) = (0.0_f64, 0.0_f64);
    for t in (0..=300).map(f64::from) {
        // h = 1e-2 s: truncation ~h^2 |d4x/dt4|/12, round-off ~1e-13 m/h^2
        // (at h = 1e-3 the round-off of alpha, 5e-9 rad/s^2, dominated).
        let (st, acc) = fd_accels(&model, t.max(1e-2), 1e-2);
        let loads = loads_at(&model, &st);
        assert_eq!(loads.len(), 1, "the spiral is smooth");
        let (f, m) = balance(&model, &loads[0], &st, &acc);
        worst_f = worst_f.max(f);
        worst_m = worst_m.max(m);
    }
    eprintln!("question 1: force residual {worst_f:.2e}, moment residual {worst_m:.2e} (relative)");
    // Measured 1.2e-8 (force) and 4.9e-6 (moment, where the noise of the
    // second-differenced angles weighs most).
    assert!(worst_f < 5e-8 && worst_m < 2e-5, "{worst_f:e} {worst_m:e}");
}

fn q4_scene() -> benchdragon::scene::Scene {
    load_scene(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/q4_turnaround.ron"
    )))
    .unwrap()
}

#[test]
fn forces_balance_on_the_turnaround_and_jump_where_a_handle_crosses_a_curvature_jump() {
    let scene = q4_scene();
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene));
    // At t = 0 the head stands on the joint of the coil-in spiral and the
    // first arc: two records, whose drive forces differ.
    let st0 = model.state(0.0).unwrap();
    let both = loads_at(&model, &st0);
    assert_eq!(both.len(), 2);
    assert_eq!(
        (both[0].side, both[1].side),
        (CurvatureSide::Before, CurvatureSide::After)
    );
    let jump = (both[0].drive() - both[1].drive()).norm();
    eprintln!(
        "t = 0: drive force {:.3} N before, {:.3} N after",
        both[0].drive().norm(),
        both[1].drive().norm()
    );
    assert!(
        jump > 1e-3 * scale(&both[1]),
        "the drive force jumps at t = 0 ({jump} N)"
    );
    // Off the joints, the balance at every second (h = 1e-4 s keeps the
    // second difference off the joints the handles cross within h of a
    // sample; measured 9.5e-5 relative).
    let mut worst = 0.0_f64;
    for t in (-100..=100).map(f64::from) {
        let t = if t == 0.0 { 0.5 } else { t };
        let (st, acc) = fd_accels(&model, t, 1e-3);
        let loads = loads_at(&model, &st);
        let (f, m) = balance(&model, &loads[0], &st, &acc);
        worst = worst.max(f).max(m);
    }
    eprintln!("question 4: largest balance residual {worst:.2e} (relative)");
    assert!(worst < 3e-4, "{worst:e}");
}

#[test]
fn rail_forces_are_normal_to_the_path_to_1e_12() {
    let scene = q4_scene();
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene));
    let mut worst = 0.0_f64;
    for t in (-100..=100).step_by(5).map(f64::from) {
        let st = model.state(t).unwrap();
        for loads in loads_at(&model, &st) {
            for i in 1..st.len() {
                let tangent = scene.path.sample(st.q[i]).tangent();
                let f = loads.force[i];
                if f.norm() > 0.0 {
                    worst = worst.max(f.dot(&tangent).abs() / f.norm());
                }
            }
        }
    }
    assert!(worst <= 1e-12, "{worst:e}");
}

/// Kinetic energy (J) of the dragon in `st`: translational and rotational.
fn kinetic_energy(dragon: &DragonSpec, st: &ChainState) -> f64 {
    let mut twists = Vec::new();
    board_twists(st, dragon, &mut twists);
    twists
        .iter()
        .zip(dragon.boards())
        .map(|(tw, b)| 0.5 * b.mass() * tw.velocity.norm_squared() + 0.5 * b.inertia() * tw.omega * tw.omega)
        .sum()
}

#[test]
fn the_drive_force_supplies_the_kinetic_energy_the_dragon_gains() {
    let path = q1_path();
    let dragon = DragonSpec::contest();
    let model = AnalyticModel::new(&path, &dragon, q1_head(&path));
    let scene = q4_scene();
    let turn = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene));
    let h = 1e-3;
    let mut worst = 0.0_f64;
    for (m, times) in [
        (&model, (1..300).step_by(7).collect::<Vec<i32>>()),
        (&turn, (-99..100).step_by(3).collect()),
    ] {
        for t in times.into_iter().map(|t| f64::from(t) + 0.25) {
            let st = m.state(t).unwrap();
            let loads = &loads_at(m, &st)[0];
            let power = loads.drive().dot(&(st.tangent[0] * st.speed[0]));
            let de_dt = (kinetic_energy(m.dragon, &m.state(t + h).unwrap())
                - kinetic_energy(m.dragon, &m.state(t - h).unwrap()))
                / (2.0 * h);
            // Relative to the power scale |C_0|·|v_0|: measured 1.05e-5 (the
            // O(h²) error of the centred difference of E).
            let rel = (power - de_dt).abs() / (loads.drive().norm() * st.speed[0]).max(1e-9);
            worst = worst.max(rel);
        }
    }
    eprintln!("power balance: largest residual {worst:.2e} of |C_0|·|v_0|");
    assert!(worst < 4e-5, "{worst:e}");
}

#[test]
fn forces_from_exact_accelerations_match_those_from_finite_differences_on_a_dense_grid() {
    let path = q1_path();
    let dragon = DragonSpec::contest();
    let model = AnalyticModel::new(&path, &dragon, q1_head(&path));
    let mut worst = 0.0_f64;
    for j in 0..600 {
        let t = 0.5 * f64::from(j) + 1e-2;
        let (st, acc) = fd_accels(&model, t, 1e-2);
        let exact = &loads_at(&model, &st)[0];
        let fd = newton_euler(&st, &dragon, &acc, CurvatureSide::At);
        let s = scale(exact);
        let err = exact
            .force
            .iter()
            .zip(&fd.force)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max);
        worst = worst.max(err / s);
    }
    eprintln!("exact vs finite-difference forces: largest difference {worst:.2e} of the largest force");
    // Measured 6.3e-6 (600 instants, h = 1e-2 s).
    assert!(worst < 2e-5, "{worst:e}");
}

#[test]
fn a_straight_line_at_constant_speed_needs_no_force() {
    let line = Line::from_direction(Point2::new(0.0, 0.0), Vector2::new(0.6, 0.8), 1_000.0).unwrap();
    let dragon = DragonSpec::standard(3.41, 2.2, 2.2, 20, 0.3, 0.275);
    let head = HeadMotion::new(&line, HeadSpec::closed_form(500.0, 1.3));
    let model = AnalyticModel::new(&line, &dragon, head);
    for t in [0.0, 3.0, 10.0] {
        let st = model.state(t).unwrap();
        let loads = loads_at(&model, &st);
        assert_eq!(loads.len(), 1);
        let worst = scale(&loads[0]);
        assert!(worst < 1e-9, "t = {t}: {worst:e} N");
    }
}

#[test]
fn a_circle_pulls_each_handle_to_the_centre_with_half_of_each_neighbouring_board() {
    let radius = 12.0;
    let v = 1.7;
    let path = circle(radius, 3).unwrap();
    let dragon = DragonSpec::standard(3.41, 2.2, 1.8, 15, 0.3, 0.275).with_areal_density(21.0);
    let q0 = path.q_of_s(path.s_range().0 + 100.0);
    let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, v));
    let model = AnalyticModel::new(&path, &dragon, head);
    let masses: Vec<f64> = dragon.boards().iter().map(|b| b.mass()).collect();
    let mut worst = 0.0_f64;
    for t in [0.0, 2.5, 10.0] {
        let st = model.state(t).unwrap();
        let loads = &loads_at(&model, &st)[0];
        for (i, f) in loads.force.iter().enumerate() {
            let m_front = if i > 0 { masses[i - 1] } else { 0.0 };
            let m_rear = masses.get(i).copied().unwrap_or(0.0);
            let expected = -st.position[i].coords / radius * (0.5 * (m_front + m_rear) * v * v / radius);
            worst = worst.max((f - expected).norm() / expected.norm());
        }
    }
    eprintln!("circle: largest relative difference from the closed form {worst:.2e}");
    assert!(worst < 1e-10, "{worst:e}");
}

#[test]
fn a_bad_areal_density_is_refused_naming_the_file_line_and_field() {
    for bad in ["-1.0", "0.0", "1e300", "NaN"] {
        let text = format!(
            "Scene(\n    dragon: Standard(\n        body_count: 3,\n        areal_density: {bad},\n    ),\n    path: \
             Spiral(pitch: 0.55),\n    head: (speed: 1.0, start: Turn(16.0)),\n    time: (start: 0.0, end: 2.0, step: \
             1.0),\n    study: Trajectory(report_times: [0.0]),\n)\n"
        );
        let err = benchdragon::scene::parse_scene(&text, "bad.ron")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("bad.ron:4") && err.contains("dragon.areal_density"),
            "{bad}: {err}"
        );
    }
}

#[test]
fn the_loads_scene_writes_every_force_and_the_peaks() {
    let scene = load_scene(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/loads_q1.ron"
    )))
    .unwrap();
    assert!(scene.dragon.boards().iter().all(|b| b.areal_density == 15.0));
    let report = benchdragon::run::run_analytic(&scene).unwrap();
    assert_eq!(report.loads.len(), 301);
    let options = benchdragon::output::FileOptions {
        labels: benchdragon::scene::Labels::En,
        pictures: None,
        animation: false,
    };
    let files = benchdragon::output::scene_files(&report, None, options).unwrap();
    let csv = &files.iter().find(|(n, _)| n == "loads.csv").expect("loads.csv").1;
    let text = std::str::from_utf8(csv).unwrap();
    assert!(text.starts_with("t,handle,fx,fy,side\n0,0,"));
    assert_eq!(text.lines().count(), 1 + 301 * 224);
    let summary = benchdragon::output::summary_json(&report);
    let drive = &summary["loads"]["peak_drive_force"];
    let rail = &summary["loads"]["peak_rail_force"];
    // The peaks come at the end, where the spiral is tightest (t = 300 s),
    // on the head and at handle 1, between the two heaviest boards.
    assert_eq!(
        (drive["time"].as_f64(), rail["time"].as_f64()),
        (Some(300.0), Some(300.0))
    );
    assert_eq!(rail["handle"].as_u64(), Some(1));
    let peak = report.loads.iter().map(|l| l.drive().norm()).fold(0.0, f64::max);
    assert_eq!(drive["value"].as_f64(), Some(peak));
}
