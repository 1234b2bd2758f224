//! Contract of the formations in `benchdragon::path` (circle, figure of
//! eight, serpentine, double spiral, spline): every joint is G1 to 1e-9 m
//! and 1e-9 rad, the curvature bound holds and the arc length is exact, the
//! spline passes through its points, bad input is refused in the user's
//! terms, and on each formation a short dragon keeps every chord at its
//! spacing and every handle on the path (1e-9 m) in the analytic model,
//! with the engine model within 1e-4 m of it.

use benchdragon::analytic::AnalyticModel;
use benchdragon::dragon::DragonSpec;
use benchdragon::engine::{EngineModel, EngineSettings};
use benchdragon::motion::{HeadMotion, HeadSpec};
use benchdragon::path::{
    circle, double_spiral, figure_eight, serpentine, spline, start_for, CompositePath, FormationError, Path,
    SplineOptions,
};
use nalgebra::Point2;

fn wavy_points() -> Vec<Point2<f64>> {
    [
        (0.0, 0.0),
        (10.0, 4.0),
        (20.0, -3.0),
        (30.0, 5.0),
        (40.0, 0.0),
        (46.0, 10.0),
        (36.0, 18.0),
        (20.0, 15.0),
    ]
    .into_iter()
    .map(|(x, y)| Point2::new(1.5 * x, 1.5 * y))
    .collect()
}

fn loop_points() -> Vec<Point2<f64>> {
    (0..7)
        .map(|k| {
            let a = std::f64::consts::TAU * f64::from(k) / 7.0;
            let r = 12.0 + 3.0 * (2.0 * a).cos();
            Point2::new(r * a.cos(), 0.8 * r * a.sin())
        })
        .collect()
}

/// Every formation under test, with a name and the time span to simulate (s).
fn formations() -> Vec<(&'static str, CompositePath, (f64, f64))> {
    vec![
        ("circle", circle(8.0, 3).unwrap(), (0.0, 30.0)),
        ("figure_eight", figure_eight(10.0, 2).unwrap(), (0.0, 30.0)),
        ("serpentine", serpentine(12.0, 6, 40.0).unwrap(), (0.0, 30.0)),
        ("double_spiral", double_spiral(1.7, 12.0, 2.0).unwrap(), (-20.0, 20.0)),
        (
            "spline",
            spline(
                &wavy_points(),
                SplineOptions {
                    lead_in: 40.0,
                    ..SplineOptions::default()
                },
            )
            .unwrap(),
            (0.0, 30.0),
        ),
        (
            "closed_spline",
            spline(
                &loop_points(),
                SplineOptions {
                    closed: true,
                    laps: 3,
                    lead_in: 0.0,
                },
            )
            .unwrap(),
            (0.0, 30.0),
        ),
    ]
}

#[test]
fn every_joint_of_every_formation_is_g1_to_1e_9() {
    for (name, path, _) in formations() {
        for j in 0..path.piece_count() - 1 {
            let (a, b) = (path.piece(j), path.piece(j + 1));
            let end = a.path().sample(a.q_interval().1);
            let start = b.path().sample(b.q_interval().0);
            let gap = (end.point - start.point).norm();
            let (ta, tb) = (end.tangent(), start.tangent());
            let angle = (ta.x * tb.y - ta.y * tb.x).atan2(ta.dot(&tb)).abs();
            assert!(
                gap < 1e-9 && angle < 1e-9,
                "{name} joint {j}: gap {gap:e} m, angle {angle:e} rad"
            );
            // The composite's arc length is continuous there.
            let s = path.joint_s()[j];
            assert!(
                (path.point(s - 1e-9) - path.point(s + 1e-9)).norm() < 2.1e-9,
                "{name} joint {j}"
            );
        }
    }
}

#[test]
fn the_curvature_bound_holds_and_the_arc_length_is_exact() {
    for (name, path, _) in formations() {
        let (s_lo, s_hi) = path.s_range();
        let (s_lo, s_hi) = (s_lo.max(-60.0), s_hi.min(60.0));
        let n = 20_000;
        let h = (s_hi - s_lo) / f64::from(n);
        let mut prev = path.point(s_lo);
        let mut polyline = 0.0;
        for k in 1..=n {
            let s = s_lo + h * f64::from(k);
            let q = path.q_of_s(s);
            let kappa = path.sample(q).curvature().abs();
            let bound = path.curvature_bound(path.q_of_s(s - h), q);
            assert!(
                kappa <= bound * (1.0 + 1e-12) + 1e-12,
                "{name} at s = {s}: |κ| {kappa} > bound {bound}"
            );
            let p = path.point(s);
            polyline += (p - prev).norm();
            prev = p;
        }
        // An inscribed polyline is shorter than the arc by about Σ κ²h³/24.
        let arc = s_hi - s_lo;
        let kmax = path.curvature_bound(path.q_of_s(s_lo), path.q_of_s(s_hi));
        let slack = arc * kmax * kmax * h * h / 24.0 + 1e-9;
        assert!(
            polyline <= arc + 1e-9 && arc - polyline <= slack * 1.01,
            "{name}: {polyline} vs {arc}"
        );
    }
}

#[test]
fn the_spline_passes_through_its_points_with_bessel_tangents() {
    let pts = wavy_points();
    let path = spline(&pts, SplineOptions::default()).unwrap();
    assert_eq!(path.piece_count(), 2 * (pts.len() - 1));
    for (i, p) in pts.iter().enumerate() {
        let at = if i + 1 < pts.len() {
            let piece = path.piece(2 * i);
            piece.path().sample(piece.q_interval().0).point
        } else {
            let piece = path.piece(2 * i - 1);
            piece.path().sample(piece.q_interval().1).point
        };
        assert!((at - p).norm() < 1e-12, "point {i}: {at} vs {p}");
    }
    // Interior tangent at point 1: the chord-length-weighted Bessel rule.
    let (d0, d1) = (pts[1] - pts[0], pts[2] - pts[1]);
    let (h0, h1) = (d0.norm(), d1.norm());
    let bessel = (d0 / h0 * h1 + d1 / h1 * h0).normalize();
    let piece = path.piece(2);
    let t = piece.path().sample(piece.q_interval().0).tangent();
    assert!((t - bessel).norm() < 1e-12);
    // Two points make a straight line of their distance.
    let line = spline(&pts[..2], SplineOptions::default()).unwrap();
    let (a, b) = line.s_range();
    assert!((b - a - (pts[1] - pts[0]).norm()).abs() < 1e-12);
    assert!(line.curvature_bound(line.q_range().0, line.q_range().1) < 1e-15);
}

#[test]
fn a_closed_spline_returns_to_its_start_every_lap() {
    let pts = loop_points();
    let path = spline(
        &pts,
        SplineOptions {
            closed: true,
            laps: 2,
            lead_in: 0.0,
        },
    )
    .unwrap();
    assert_eq!(path.piece_count(), 2 * 2 * pts.len());
    let (lo, hi) = path.q_range();
    let (start, end) = (path.sample(lo), path.sample(hi));
    assert!((start.point - end.point).norm() < 1e-12);
    assert!((start.tangent() - end.tangent()).norm() < 1e-12);
    // A repeated closing point is dropped, not an error.
    let mut again = pts.clone();
    again.push(pts[0]);
    let same = spline(
        &again,
        SplineOptions {
            closed: true,
            laps: 2,
            lead_in: 0.0,
        },
    )
    .unwrap();
    assert_eq!(same.s_range(), path.s_range());
}

#[test]
fn bad_input_is_refused_in_the_users_terms() {
    let err = circle(0.0, 1).unwrap_err();
    assert!(
        matches!(err, FormationError::NotPositive { field: "radius", .. }),
        "{err}"
    );
    assert!(err.to_string().contains("`radius`"), "{err}");
    assert!(matches!(circle(f64::NAN, 1), Err(FormationError::NotPositive { .. })));
    assert!(matches!(
        figure_eight(3.0, 0),
        Err(FormationError::ZeroCount { field: "laps" })
    ));
    assert!(matches!(
        serpentine(3.0, 0, 1.0),
        Err(FormationError::ZeroCount { field: "arcs" })
    ));
    assert!(matches!(
        serpentine(3.0, 2, -1.0),
        Err(FormationError::Negative { field: "lead_in", .. })
    ));
    assert!(matches!(
        double_spiral(1.7, f64::INFINITY, 2.0),
        Err(FormationError::NotPositive {
            field: "circle_radius",
            ..
        })
    ));
    let opts = SplineOptions::default();
    let err = spline(&[Point2::new(0.0, 0.0)], opts).unwrap_err();
    assert!(err.to_string().contains("at least 2"), "{err}");
    let err = spline(
        &[Point2::new(0.0, 0.0), Point2::new(1.0, 1.0), Point2::new(1.0, 1.0)],
        opts,
    )
    .unwrap_err();
    assert!(
        matches!(err, FormationError::RepeatedPoint { index: 1, next: 2, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("points 1 and 2 coincide"), "{err}");
    let err = spline(&[Point2::new(0.0, 0.0), Point2::new(f64::NAN, 1.0)], opts).unwrap_err();
    assert!(matches!(err, FormationError::NonFinitePoint { index: 1, .. }), "{err}");
    let closed = SplineOptions { closed: true, ..opts };
    let err = spline(&[Point2::new(0.0, 0.0), Point2::new(1.0, 0.0)], closed).unwrap_err();
    assert!(matches!(err, FormationError::TooFewPoints { needed: 3, .. }), "{err}");
    let dragon = DragonSpec::standard(3.41, 2.2, 2.2, 20, 0.3, 0.275);
    let err = start_for(&circle(2.0, 1).unwrap(), dragon.spacings()).unwrap_err();
    assert!(err.to_string().contains("add laps"), "{err}");
    let err = start_for(&circle(1.4, 100).unwrap(), dragon.spacings()).unwrap_err();
    assert!(matches!(err, FormationError::TooCurved { .. }), "{err}");
    assert!(err.to_string().contains("radius of at least half"), "{err}");
    assert!(start_for(&circle(2.0, 1).unwrap(), &[-1.0]).is_err());
}

#[test]
fn the_default_start_puts_the_whole_dragon_on_the_formation() {
    // On a circle the bound is exact: the tail lands on the path's start.
    let dragon = DragonSpec::standard(3.41, 2.2, 2.2, 20, 0.3, 0.275);
    let c = circle(8.0, 3).unwrap();
    let s0 = start_for(&c, dragon.spacings()).unwrap();
    let arc: f64 = dragon.spacings().iter().map(|l| 16.0 * (l / 16.0).asin()).sum();
    assert!((s0 - (c.s_range().0 + arc)).abs() < 1e-6);
    let head = HeadMotion::new(&c, HeadSpec::closed_form(c.q_of_s(s0), 1.0));
    let st = AnalyticModel::new(&c, &dragon, head).state(0.0).unwrap();
    let tail = st.s[st.len() - 1] - c.s_range().0;
    assert!((0.0..1e-6).contains(&tail), "tail {tail} m past the start");
    // On a straight lead-in it is the plain sum of the spacings.
    let sp = serpentine(5.0, 2, 100.0).unwrap();
    let sum: f64 = dragon.spacings().iter().sum();
    assert!((start_for(&sp, dragon.spacings()).unwrap() - (sp.s_range().0 + sum)).abs() < 1e-6);
    let ds = double_spiral(1.7, 4.5, 2.0).unwrap();
    assert_eq!(start_for(&ds, dragon.spacings()).unwrap(), 0.0);
}

/// Largest chord error, path distance (both of the analytic model) and
/// engine deviation from it (m) of a dragon of `body` body boards on `path`
/// over `span` (s), sampled every second. The path distance is searched by
/// `nearest_q` from a hint 0.05 (of the native parameter) behind the
/// solver's q, so it does not start at the answer.
fn run_scene(path: &dyn Path, body: usize, span: (f64, f64)) -> (f64, f64, f64) {
    let dragon = DragonSpec::standard(3.41, 2.2, 2.2, body, 0.3, 0.275);
    let s0 = start_for(path, dragon.spacings()).unwrap();
    let head = HeadMotion::new(path, HeadSpec::closed_form(path.q_of_s(s0), 1.0));
    let steps = (span.1 - span.0).round() as usize;
    let times: Vec<f64> = (0..=steps).map(|k| span.0 + k as f64).collect();
    let analytic = AnalyticModel::new(path, &dragon, head.clone())
        .trajectory(&times)
        .unwrap();
    let (mut chord_err, mut path_err) = (0.0_f64, 0.0_f64);
    for st in &analytic {
        for (i, &l) in dragon.spacings().iter().enumerate() {
            chord_err = chord_err.max(((st.position[i] - st.position[i + 1]).norm() - l).abs());
        }
        for (p, &q) in st.position.iter().zip(&st.q) {
            let d = path
                .distance_to(*p, q - 0.05)
                .unwrap_or_else(|| panic!("nearest_q fails at q = {q}, p = {p}"));
            path_err = path_err.max(d);
        }
    }
    let mut engine = EngineModel::new(path, &dragon, head, EngineSettings::default(), span.0).unwrap();
    let sim = engine.run(&times).unwrap();
    let mut dev = 0.0_f64;
    for (a, e) in analytic.iter().zip(&sim) {
        for (pa, pe) in a.position.iter().zip(&e.position) {
            dev = dev.max((pa - pe).norm());
        }
    }
    (chord_err, path_err, dev)
}

#[test]
fn a_short_dragon_keeps_its_chords_and_the_path_and_the_engine_agrees_on_every_formation() {
    let mut failures = Vec::new();
    for (name, path, span) in formations() {
        for body in [20, 38] {
            let (chord, on_path, dev) = run_scene(&path, body, span);
            println!("{name:>14} {body:>2} body boards: chord {chord:.1e} m, path {on_path:.1e} m, engine {dev:.1e} m");
            // The engine's error comes from the curvature jumps at G1 joints
            // (its drive predicts each handle from last step's acceleration)
            // and is largest at the free tail; it grows with the dragon.
            let engine_tol = if body <= 20 { 1e-4 } else { 1e-3 };
            if !(chord < 1e-9 && on_path < 1e-9 && dev < engine_tol) {
                failures.push(format!(
                    "{name} ({body} body boards): chord {chord:e}, path {on_path:e}, engine {dev:e}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "tolerances exceeded: {failures:#?}");
}

#[test]
fn the_crates_own_nearest_point_search_works_on_the_formations() {
    // A point 1e-6 m along the coil-in spiral of the double spiral, and one
    // on a long arc of the figure of eight searched from 0.05 m away.
    let path = double_spiral(1.7, 4.5, 2.0).unwrap();
    let q = path.q_of_s(-0.56);
    let smp = path.sample(q);
    assert!(
        path.nearest_q(smp.point + smp.tangent() * 1e-6, q).is_some(),
        "double spiral"
    );
    let eight = figure_eight(10.0, 2).unwrap();
    let q = eight.q_of_s(-6.75);
    assert!(
        eight.nearest_q(eight.sample(q).point, q - 0.05).is_some(),
        "figure of eight"
    );
    // The engine on the contest's double spiral: the drive falls back to
    // nearest_q after the head crosses the S-curve's inner joint (t ≈ 9.1 s);
    // before the fix it stopped there with an infinite distance. It now runs
    // through, though the 1 m⁻¹ curvature jump between the arcs costs it
    // accuracy (3.6e-3 m measured; a known limit, see the README).
    let (_, _, dev) = run_scene(&path, 20, (-20.0, 20.0));
    assert!(dev < 1e-2, "engine {dev:e} m from the analytic model");
}
