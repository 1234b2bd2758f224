//! Question 3 against the independent reference (`tests/reference/`): the
//! crate's minimum pitch p_min is bracketed by the reference to 1e-6 m. At
//! p_min + 1e-6 m the reference's scan of the whole coil-in (t = 0, head at
//! θ = 32π, until the head reaches the 4.5 m circle; every non-neighbour
//! pair of all 223 boards) finds no contact; at p_min − 1e-6 m it finds
//! the head board overlapping board 20. The crate's own certified contact
//! search (`first_contact`) is run at both pitches too.
//!
//! Certainty: at p_min + 1e-6 m the smallest gap is about 1e-6 m, which
//! the scan's proven closing-speed bound (6.7 m/s) could only certify on
//! 3e-7 s intervals. The scan certifies everything else, halving down to
//! 1e-4 s; the one window it cannot (pair (0, 19), about 216 s) it samples
//! every 1e-4 s and refines each sampled minimum by golden section, which
//! assumes no second dip of the gap between samples 1e-4 s apart (see
//! `reference/scan.rs`). An overlap, on the other hand, is certain as soon
//! as one instant shows it. The whole file takes about 15 s in release on
//! a loaded machine.

#[path = "independent_crate/mod.rs"]
mod independent_crate;
#[path = "reference/mod.rs"]
mod reference;

use benchdragon::analytic::{first_contact, ContactOptions};
use benchdragon::dragon::DragonSpec;
use benchdragon::studies::{coil_in_clearance, min_pitch, MinPitchOptions};
use independent_crate::with_coil_in;
use reference::chain::Motion;
use reference::path::CoilIn;
use reference::scan::{Report, Scan};
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Distance of the pitches tried from p_min (m).
const DELTA: f64 = 1e-6;

/// The crate's answer with its default options.
fn crate_min_pitch() -> f64 {
    static P: OnceLock<f64> = OnceLock::new();
    *P.get_or_init(|| {
        let res = min_pitch(&DragonSpec::contest(), &MinPitchOptions::default()).unwrap();
        eprintln!("crate: p_min = {:.12} m", res.min_pitch);
        res.min_pitch
    })
}

/// Time (s) at which the reference's head reaches polar angle θ.
fn time_at_theta(path: &CoilIn, theta: f64) -> f64 {
    path.spiral.arc(reference::START_THETA) - path.spiral.arc(theta)
}

/// Time (s) at which the head reaches the turnaround circle at `pitch`.
fn end_time(pitch: f64) -> f64 {
    let path = CoilIn::with_pitch(pitch);
    time_at_theta(&path, 0.5 * reference::CIRCLE_DIAMETER / path.spiral.b)
}

/// The reference's scan at `pitch` over [t_start, head at the circle].
fn reference_scan(pitch: f64, t_start: f64) -> Report {
    let path = CoilIn::with_pitch(pitch);
    let scan = Scan::contest(Motion::contest_coil_in(&path), 1e-3);
    let r = scan.run(t_start, end_time(pitch), scan.lengths.len());
    eprintln!(
        "reference at {pitch:.12} m: contact {:?}, windows {:?}, {} chain solves",
        r.contact, r.windows, r.evaluations
    );
    r
}

fn crate_contact(pitch: f64) -> Option<benchdragon::analytic::Contact> {
    let t_end = end_time(pitch);
    with_coil_in(pitch, reference::START_THETA, t_end, |m| {
        first_contact(
            m,
            ContactOptions {
                t_end,
                ..ContactOptions::default()
            },
        )
        .unwrap()
    })
}

#[test]
fn above_the_minimum_pitch_the_reference_finds_no_contact_over_the_whole_coil_in() {
    let p = crate_min_pitch() + DELTA;
    let r = reference_scan(p, 0.0);
    assert!(r.contact.is_none(), "{:?}", r.contact);
    let g = r.min_gap();
    assert!(g > 0.0);
    // The gap grows at about 1 m per metre of pitch: about DELTA here.
    assert!(g > 0.5 * DELTA && g < 2.0 * DELTA, "smallest gap {g} m");
    // The crate's clearance agrees with the reference's smallest gap.
    let c = coil_in_clearance(&DragonSpec::contest(), p, &MinPitchOptions::default()).unwrap();
    let w = r.windows.iter().min_by(|a, b| a.min_gap.total_cmp(&b.min_gap)).unwrap();
    eprintln!(
        "crate clearance {:.6e} m at {:.6} s, reference {:.6e} m at {:.6} s: differences {:.2e} m, {:.2e} s",
        c.min_gap,
        c.time,
        w.min_gap,
        w.t_min,
        c.min_gap - w.min_gap,
        c.time - w.t_min
    );
    assert_eq!(c.boards, w.boards);
    // Measured: 5.6e-17 m (round-off of 5 m coordinates is 9e-16 m), and
    // 1.05e-6 s in the time of so flat a minimum.
    assert!((c.min_gap - w.min_gap).abs() < 2e-15, "{} vs {}", c.min_gap, w.min_gap);
    assert!((c.time - w.t_min).abs() < 5e-6, "{} vs {}", c.time, w.t_min);
    // Every window where a pair came within the certificate's reach lies
    // in the last two turns of the head: the study's default window (last
    // two turns, boards within two turns) misses nothing here.
    let path = CoilIn::with_pitch(p);
    let theta_end = 0.5 * reference::CIRCLE_DIAMETER / path.spiral.b;
    let t_two_turns = time_at_theta(&path, theta_end + 4.0 * PI);
    for w in &r.windows {
        assert!(w.t_lo > t_two_turns, "{w:?} before {t_two_turns} s");
    }
}

#[test]
fn below_the_minimum_pitch_the_reference_finds_the_head_overlapping_board_twenty() {
    let p = crate_min_pitch() - DELTA;
    // An overlap is certain from one instant: the scan of the last 20 s
    // finds it (the whole coil-in is scanned above, at the larger pitch).
    let r = reference_scan(p, end_time(p) - 20.0);
    let c = r.contact.expect("an overlap below the minimum pitch");
    assert_eq!(c.boards, (0, 19));
    let ours = crate_contact(p).expect("the crate's search finds it too");
    eprintln!(
        "first contact: crate {:.9} s, reference {:.9} s: {:.2e} s",
        ours.time,
        c.time,
        ours.time - c.time
    );
    assert_eq!(ours.boards, c.boards);
    // Measured: 1.7e-11 s (the crate's time accuracy is 1e-11 s).
    assert!((ours.time - c.time).abs() < 5e-11, "{} vs {}", ours.time, c.time);
}

#[test]
fn the_crates_certified_search_agrees_at_both_pitches() {
    let p = crate_min_pitch();
    assert!(crate_contact(p + DELTA).is_none());
    let c = crate_contact(p - DELTA).unwrap();
    assert_eq!(c.boards, (0, 19));
    // The head is still outside the circle, 4.6 s before it.
    assert!(c.time < end_time(p - DELTA) - 4.0);
}
