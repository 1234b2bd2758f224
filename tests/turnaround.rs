//! Contract of the turnaround (question 4) and of the studies of questions
//! 3 and 5: the S-curve is tangent everywhere to 1e-12, the composite path
//! is continuous in arc length, the chain solver keeps every chord at its
//! spacing and every handle on the path when chords span pieces, speeds
//! match finite differences across joints, the question-4 table agrees with
//! an independent bisection solver, and the figures of questions 3–5 hold.

use benchdragon::chain::ChainState;
use benchdragon::dragon::DragonSpec;
use benchdragon::path::{CompositeError, CompositePath, Line, Path, PathPiece, Spiral};
use benchdragon::path::{SCurve, TurnaroundSpec};
use benchdragon::studies::turnaround::turnaround_model;
use benchdragon::studies::{
    coil_in_clearance, max_head_speed, min_pitch, q4_trajectory, shortening_study, MinPitchOptions, ShorteningOptions,
    SpeedLimitOptions,
};
use nalgebra::{Point2, Vector2};

fn cross(a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

fn designs() -> Vec<SCurve> {
    let mut out = Vec::new();
    for r in [4.5, 3.0] {
        for k in [1.0, 2.0, 3.0] {
            out.push(
                SCurve::design(TurnaroundSpec {
                    ratio: k,
                    entry_radius: Some(r),
                    ..TurnaroundSpec::default()
                })
                .unwrap(),
            );
        }
    }
    out
}

#[test]
fn the_arcs_are_tangent_to_each_other_and_to_both_spirals_to_1e_12() {
    for sc in designs() {
        let [a1, a2] = sc.arcs;
        let s1 = a1.sample(0.0);
        let e1 = a1.sample(a1.length());
        let s2 = a2.sample(0.0);
        let e2 = a2.sample(a2.length());
        let th = sc.entry_theta;
        let spin = sc.coil_in.sample(sc.coil_in.q_of_theta(th));
        let spout = sc.coil_out.sample(sc.coil_out.q_of_theta(th));
        // Positions.
        assert!((s1.point - spin.point).norm() < 1e-12);
        assert!((e1.point - s2.point).norm() < 1e-12);
        assert!((e2.point - spout.point).norm() < 1e-12);
        assert!((spin.point.coords.norm() - sc.entry_radius()).abs() < 1e-12);
        assert!((sc.exit.coords + sc.entry.coords).norm() < 1e-12);
        // Unit tangent directions (same direction of travel, not just parallel).
        for (a, b) in [
            (s1.tangent(), spin.tangent()),
            (e1.tangent(), s2.tangent()),
            (e2.tangent(), spout.tangent()),
        ] {
            assert!(cross(a, b).abs() < 1e-12 && a.dot(&b) > 0.0, "{a:?} vs {b:?}");
        }
        // The arcs touch externally: |C1 − C2| = R1 + R2, and turn opposite ways.
        let [c1, c2] = sc.centres();
        let [r1, r2] = sc.radii();
        assert!(((c1 - c2).norm() - (r1 + r2)).abs() < 1e-12);
        assert!((r1 / r2 - sc.spec.ratio).abs() < 1e-12);
        assert!(a1.sweep() * a2.sweep() < 0.0);
        assert!(sc.max_distance_from_centre() <= sc.spec.circle_radius + 1e-12);
        // The composite accepts the joints at 1e-12.
        sc.path().unwrap();
    }
}

#[test]
fn the_contest_s_curve_has_the_known_radii_and_the_length_does_not_depend_on_the_ratio() {
    let sc = SCurve::design(TurnaroundSpec::default()).unwrap();
    let [r1, r2] = sc.radii();
    assert!((r1 - 3.005417667789).abs() < 1e-9 && (r2 - 1.502708833895).abs() < 1e-9);
    assert!((sc.length() - 13.621244906821).abs() < 1e-9);
    for k in [0.5, 1.0, 1.7, 3.0, 10.0] {
        let other = SCurve::design(TurnaroundSpec {
            ratio: k,
            ..TurnaroundSpec::default()
        })
        .unwrap();
        assert!((other.length() - sc.length()).abs() < 1e-12);
    }
}

#[test]
fn arc_length_is_continuous_across_every_joint() {
    let sc = SCurve::design(TurnaroundSpec::default()).unwrap();
    let path = sc.path().unwrap();
    let joints = path.joint_s();
    assert_eq!(joints.len(), 3);
    assert_eq!(joints[0], 0.0);
    assert!((joints[2] - sc.length()).abs() < 1e-12);
    for (j, &s) in joints.iter().enumerate() {
        let (_, q_end) = path.piece_q_range(j);
        let (q_start, _) = path.piece_q_range(j + 1);
        assert_eq!(q_end, q_start);
        let h = 1e-7;
        let left = path.s_of_q(q_end - h);
        let right = path.s_of_q(q_end + h);
        assert!((path.s_of_q(q_end) - s).abs() < 1e-12);
        // dS/dQ = 1 on both sides of every joint of this path.
        let slope = (right - left) / (2.0 * h);
        assert!((slope - 1.0).abs() < 1e-6, "joint {j}: dS/dQ = {slope}");
        for ds in [-0.3, -1e-9, 0.0, 1e-9, 0.3] {
            assert!((path.s_of_q(path.q_of_s(s + ds)) - (s + ds)).abs() < 1e-11);
            assert!((path.point(s + ds) - path.sample(path.q_of_s(s + ds)).point).norm() < 1e-15);
        }
        let pl = path.point(s - 1e-9);
        let pr = path.point(s + 1e-9);
        assert!((pl - pr).norm() < 2.1e-9);
    }
}

#[test]
fn a_broken_joint_is_named_in_the_error() {
    let sp = Spiral::coil_in(1.7);
    let q = sp.q_of_theta(10.0);
    let p = sp.sample(q);
    let bent = Line::from_direction(p.point, Vector2::new(-p.tangent().y, p.tangent().x), 2.0).unwrap();
    let err = CompositePath::new(vec![
        PathPiece::new(sp.clone(), f64::NEG_INFINITY, q),
        PathPiece::whole(bent),
    ])
    .unwrap_err();
    assert!(matches!(err, CompositeError::TangentKink { joint: 0, .. }), "{err}");
    let away = Line::from_direction(p.point + Vector2::new(0.0, 1e-6), p.tangent(), 2.0).unwrap();
    let err = CompositePath::new(vec![PathPiece::new(sp, f64::NEG_INFINITY, q), PathPiece::whole(away)]).unwrap_err();
    assert!(err.to_string().contains("joint 0"), "{err}");
}

/// Whether `p` lies on piece `j` of the S-curve path, checked from the
/// pieces' own geometry (spiral equation, circle equation and sweep).
fn on_piece(sc: &SCurve, j: usize, p: Point2<f64>, tol: f64) -> bool {
    let th = sc.entry_theta;
    match j {
        0 => sc.coil_in.theta_of_point(p, tol).is_some_and(|t| t >= th - 1e-9),
        3 => sc.coil_out.theta_of_point(p, tol).is_some_and(|t| t >= th - 1e-9),
        _ => {
            let a = sc.arcs[j - 1];
            let r = p - a.centre();
            let rel = ((r.y.atan2(r.x) - a.start_angle()) * a.sweep().signum()).rem_euclid(2.0 * std::f64::consts::PI);
            (r.norm() - a.radius()).abs() <= tol && rel <= a.sweep().abs() + 1e-9
        }
    }
}

#[test]
fn every_chord_equals_its_spacing_and_every_handle_is_on_the_path_at_every_second_of_q4() {
    let dragon = DragonSpec::contest();
    let traj = q4_trajectory(&dragon, TurnaroundSpec::default(), 1.0, (-100.0, 100.0, 1.0)).unwrap();
    assert_eq!(traj.states.len(), 201);
    let mut spanning = 0;
    for st in &traj.states {
        assert_eq!(st.len(), 224);
        for (k, &l) in dragon.spacings().iter().enumerate() {
            let d = (st.position[k] - st.position[k + 1]).norm();
            assert!((d - l).abs() < 1e-9, "t = {}, board {k}: chord {d} vs {l}", st.t);
            // Handles go back along the path.
            assert!(st.s[k + 1] < st.s[k]);
            let (a, b) = (traj.path.piece_at_s(st.s[k]), traj.path.piece_at_s(st.s[k + 1]));
            spanning += usize::from(a != b);
        }
        for i in 0..st.len() {
            let j = traj.path.piece_at_s(st.s[i]);
            assert!(
                on_piece(&traj.scurve, j, st.position[i], 1e-9),
                "t = {}, handle {i}",
                st.t
            );
        }
    }
    // Boards spanning two pieces were solved too.
    assert!(spanning > 100, "{spanning}");
}

#[test]
fn speeds_match_central_differences_of_arc_length_across_the_joints() {
    let dragon = DragonSpec::contest();
    let sc = SCurve::design(TurnaroundSpec::default()).unwrap();
    let path = sc.path().unwrap();
    let model = turnaround_model(&path, &dragon, 1.0);
    let h = 1e-6;
    for t in [0.31, 2.2, 9.17, 13.7, 14.48, 15.3, 40.7, 95.2] {
        let st = model.state(t).unwrap();
        let lo = model.state(t - h).unwrap();
        let hi = model.state(t + h).unwrap();
        for i in 0..st.len() {
            let fd = (hi.s[i] - lo.s[i]) / (2.0 * h);
            assert!(
                (fd - st.speed[i]).abs() < 2e-5,
                "t = {t}, handle {i}: {fd} vs {}",
                st.speed[i]
            );
        }
    }
}

/// The independent solver: each handle by marching back 2 cm at a time in
/// arc length until the chord reaches the spacing, then 80 bisections;
/// speeds by the projection rule written out again.
fn bisection_state(path: &CompositePath, dragon: &DragonSpec, s_head: f64) -> (Vec<Point2<f64>>, Vec<f64>) {
    let mut s = vec![s_head];
    let mut p = vec![path.point(s_head)];
    for &l in dragon.spacings() {
        let (si, pi) = (*s.last().unwrap(), *p.last().unwrap());
        let chord = |sig: f64| (path.point(si - sig) - pi).norm() - l;
        let mut lo = l;
        let mut hi = l;
        while chord(hi) < 0.0 {
            lo = hi;
            hi += 0.02;
        }
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if chord(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let sig = 0.5 * (lo + hi);
        s.push(si - sig);
        p.push(path.point(si - sig));
    }
    let mut v = vec![1.0];
    for k in 0..dragon.board_count() {
        let u = p[k] - p[k + 1];
        let (tf, tr) = (path.tangent(s[k]), path.tangent(s[k + 1]));
        v.push(v[k] * u.dot(&tf) / u.dot(&tr));
    }
    (p, v)
}

#[test]
fn the_q4_table_agrees_with_an_independent_bisection_solver() {
    let dragon = DragonSpec::contest();
    let traj = q4_trajectory(&dragon, TurnaroundSpec::default(), 1.0, (-100.0, 100.0, 1.0)).unwrap();
    for t in [-100.0, -50.0, 0.0, 7.0, 13.0, 14.0, 50.0, 100.0] {
        let st: &ChainState = &traj.states[(t + 100.0) as usize];
        assert_eq!(st.t, t);
        let (p, v) = bisection_state(&traj.path, &dragon, t);
        for i in 0..224 {
            assert!((p[i] - st.position[i]).norm() < 1e-9, "t = {t}, handle {i}");
            assert!(
                (v[i] - st.speed[i]).abs() < 1e-8,
                "t = {t}, handle {i}: {} vs {}",
                v[i],
                st.speed[i]
            );
        }
    }
    // The reported rows at t = 0: the head at the entry point at 1 m/s.
    let st0 = &traj.states[100];
    assert!((st0.position[0] - traj.scurve.entry).norm() < 1e-12);
    assert!((st0.position[0].x + 2.711856).abs() < 1e-6 && (st0.position[0].y + 3.591078).abs() < 1e-6);
}

#[test]
fn the_shortening_study_finds_no_gain_from_the_ratio_and_flags_arcs_too_tight_to_follow() {
    let dragon = DragonSpec::contest();
    let opts = ShorteningOptions {
        ratios: vec![1.0, 2.0, 3.0],
        entry_radii: vec![4.5],
        ..ShorteningOptions::default()
    };
    let study = shortening_study(&dragon, &opts).unwrap();
    assert!(study.length_spread_over_ratio < 1e-12);
    let row = |k: f64| *study.rows.iter().find(|r| r.ratio == k).unwrap();
    assert_eq!(row(2.0).collision_free, Some(true));
    assert_eq!(row(1.0).collision_free, Some(true));
    assert!(row(2.0).min_gap.unwrap().0 > 0.25);
    // R2 = 1.127 m: the head board's chord becomes tangent to the path.
    assert_eq!(row(3.0).traversable, Some(false));
    assert!(study.markdown().lines().count() == 5);
    assert!(study.conclusion.contains("13.621245"));
}

#[test]
fn the_minimum_pitch_is_0_4503374_and_feasibility_is_monotone() {
    let dragon = DragonSpec::contest();
    let opts = MinPitchOptions::default();
    let res = min_pitch(&dragon, &opts).unwrap();
    assert!((res.min_pitch - 0.450_337_393).abs() < 1e-7, "{}", res.min_pitch);
    assert!(res.monotone);
    assert_eq!(res.scan.len(), 26);
    assert!(res.critical.min_gap.abs() < 1e-9);
    assert_eq!(res.critical.boards, (0, 19));
    // The restricted window (last two turns, boards within two turns) gives
    // the same clearance as the whole passage with every board.
    let full = MinPitchOptions {
        window_turns: f64::INFINITY,
        outer_turns: f64::INFINITY,
        ..opts
    };
    for p in [res.min_pitch + 1e-6, 0.5] {
        let a = coil_in_clearance(&dragon, p, &opts).unwrap();
        let b = coil_in_clearance(&dragon, p, &full).unwrap();
        assert!((a.min_gap - b.min_gap).abs() < 1e-9, "{a:?} vs {b:?}");
        assert_eq!(b.boards_checked, 223);
    }
}

#[test]
fn the_largest_head_speed_is_1_2462664_and_finer_grids_agree() {
    let dragon = DragonSpec::contest();
    let sc = SCurve::design(TurnaroundSpec::default()).unwrap();
    let path = sc.path().unwrap();
    let res = max_head_speed(&path, sc.length(), &dragon, &SpeedLimitOptions::default()).unwrap();
    assert!((res.max_head_speed - 1.246_266_358).abs() < 1e-7, "{res:?}");
    assert_eq!(res.peak_handle, 3);
    assert_eq!(res.peak_handles, (3, 7));
    assert!((res.peak_time_unit_speed - 14.47997).abs() < 1e-4);
    // The one-second table misses the narrow peak by about 11 %.
    let model = turnaround_model(&path, &dragon, 1.0);
    let table_peak = (0..=100)
        .map(|t| model.state(t as f64).unwrap().speed.iter().copied().fold(0.0, f64::max))
        .fold(0.0, f64::max);
    assert!(table_peak < 0.9 * res.peak_ratio);
    // A finer grid finds the same maximum.
    let fine = SpeedLimitOptions {
        sample_dt: 0.2,
        ..SpeedLimitOptions::default()
    };
    let res2 = max_head_speed(&path, sc.length(), &dragon, &fine).unwrap();
    assert!((res2.max_head_speed - res.max_head_speed).abs() < 1e-9);
    // The study rests on speeds scaling with the head speed: at the limit
    // speed, at the same place, every handle runs at the limit speed times
    // its speed at 1 m/s. (The peak itself is checked against an
    // independent reference in tests/independent_q5_speed_limit.rs.)
    let fast = turnaround_model(&path, &dragon, res.max_head_speed);
    let st = fast.state(res.peak_time).unwrap();
    let unit = model.state(res.peak_time_unit_speed).unwrap();
    let (mut dp, mut dv): (f64, f64) = (0.0, 0.0);
    for i in 0..st.len() {
        dp = dp.max((st.position[i] - unit.position[i]).norm());
        dv = dv.max((st.speed[i] - res.max_head_speed * unit.speed[i]).abs());
    }
    eprintln!("scaling: {dp:.2e} m, {dv:.2e} m/s");
    // Measured: 0 m and 4.4e-15 m/s (round-off).
    assert!(dp < 1e-13 && dv < 5e-14, "{dp:.2e} m, {dv:.2e} m/s");
    // Handles behind the first board wholly on the coil-in spiral are slower
    // than its front handle (Vogt's theorem), as the scan assumes.
    for t in [5.0, 14.48, 60.0, 200.0, 360.0] {
        let st = model.state(t).unwrap();
        let j = st.s.iter().position(|&s| s <= 0.0).unwrap();
        assert!(st.speed[j..].iter().all(|&v| v <= st.speed[j] + 1e-15), "t = {t}");
    }
}
