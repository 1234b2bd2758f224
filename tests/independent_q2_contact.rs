//! Question 2 against the independent reference (`tests/reference/`): the
//! first contact of the contest's coil-in (pitch 0.55 m, head from θ = 32π
//! at 1 m/s), its time, its pair and the state of every handle at it.
//!
//! The reference scans every one of the 24,531 non-neighbour board pairs
//! from t = 0 to the contact, each interval certified by its proven bound on
//! how fast two boards can close (see `reference/scan.rs`), halving down to
//! 1e-10 s: so nothing touches anywhere before the bracket it returns, with
//! no sampling assumption, and the contact time is the zero of the pair's
//! gap in that bracket, by bisection. It takes about 23,000 chain solves
//! (about 10 s in release while other builds loaded the machine).
//!
//! Tolerances are a few times the differences measured (in the asserts'
//! comments); the figures are printed with `--nocapture`.

#[path = "independent_crate/mod.rs"]
mod independent_crate;
#[path = "reference/mod.rs"]
mod reference;

use benchdragon::analytic::{first_contact, Contact, ContactOptions};
use independent_crate::with_coil_in;
use reference::board::{gap, Rect};
use reference::chain::Motion;
use reference::path::CoilIn;
use reference::scan::{Report, Scan};
use std::sync::OnceLock;

/// The answer as printed in the README (s).
const README_TIME: f64 = 412.473_837_682_1;

fn ref_path() -> CoilIn {
    CoilIn::with_pitch(reference::PITCH_Q1)
}

fn ref_motion(path: &CoilIn) -> Motion<'_, CoilIn> {
    Motion::contest_coil_in(path)
}

/// The crate's contest coil-in, valid to 430 s (the head would reach the
/// centre at about 442 s).
fn with_model<R>(f: impl FnOnce(&benchdragon::analytic::AnalyticModel<'_>) -> R) -> R {
    with_coil_in(reference::PITCH_Q1, reference::START_THETA, 430.0, f)
}

/// The reference's scan from t = 0, computed once for all tests here.
fn reference_scan() -> &'static Report {
    static REPORT: OnceLock<Report> = OnceLock::new();
    REPORT.get_or_init(|| {
        let path = ref_path();
        let scan = Scan::contest(ref_motion(&path), 1e-10);
        let r = scan.run(0.0, 430.0, scan.lengths.len());
        eprintln!(
            "reference: contact {:?}, closest sampled {:?}, {} chain solves",
            r.contact, r.closest, r.evaluations
        );
        r
    })
}

/// The crate's contact, from t = 0 with its default options.
fn crate_contact() -> &'static Contact {
    static CONTACT: OnceLock<Contact> = OnceLock::new();
    CONTACT.get_or_init(|| with_model(|m| first_contact(m, ContactOptions::default()).unwrap().unwrap()))
}

#[test]
fn the_reference_finds_nothing_touching_before_412_4738376821_s_and_then_the_head_and_board_nine() {
    let r = reference_scan();
    let c = r.contact.expect("a contact before the centre");
    assert_eq!(c.boards, (0, 8), "boards 1 and 9 (0-based 0 and 8)");
    // The certified bracket: apart before t_lo, overlapping at t_hi.
    assert!(c.t_lo <= c.time && c.time <= c.t_hi);
    // Measured 7.5e-9 s: the gap closes at 0.026 m/s, so the last 1e-10 s
    // intervals before it cannot be certified at the bound's 6.7 m/s.
    assert!(c.t_hi - c.t_lo < 2e-8, "bracket {} .. {}", c.t_lo, c.t_hi);
    // Measured: 412.47383768211 s, 1.5e-11 s from the README's 10 decimals.
    assert!(
        (c.time - README_TIME).abs() < 1e-10,
        "reference contact at {:.12} s",
        c.time
    );
    // Every close window the scan met is the contact's own approach.
    for w in &r.windows {
        assert_eq!(w.boards, (0, 8), "{w:?}");
        assert!(w.t_lo >= c.t_lo, "{w:?}");
    }
}

#[test]
fn the_crates_contact_time_and_pair_agree_with_the_reference() {
    let r = reference_scan().contact.unwrap();
    let c = crate_contact();
    eprintln!(
        "crate {:.13} s, reference {:.13} s: {:.2e} s",
        c.time,
        r.time,
        c.time - r.time
    );
    assert_eq!(c.boards, r.boards);
    assert!(!c.at_start);
    // Measured: the same double (0 s); the crate's own accuracy is 1e-11 s.
    assert!(
        (c.time - r.time).abs() < 3e-11,
        "crate {} vs reference {}",
        c.time,
        r.time
    );
}

#[test]
fn every_handle_at_the_contact_agrees_with_the_reference_in_position_and_speed() {
    let c = crate_contact();
    let path = ref_path();
    let motion = ref_motion(&path);
    let spacings = reference::spacings();
    let (chain, speed) = motion.state(c.time, &spacings);
    let fd = motion.fd_speeds(c.time, 1e-4, &spacings);
    let (mut dp, mut dv, mut dfd): (f64, f64, f64) = (0.0, 0.0, 0.0);
    assert_eq!(chain.points.len(), 224);
    for (i, p) in chain.points.iter().enumerate() {
        dp = dp.max((c.state.position[i] - p).norm());
        dv = dv.max((c.state.speed[i] - speed[i]).abs());
        dfd = dfd.max((c.state.speed[i] - fd[i]).abs());
    }
    eprintln!("largest differences: {dp:.2e} m, {dv:.2e} m/s (projection), {dfd:.2e} m/s (central differences)");
    // Measured: 4.7e-12 m, 1.3e-15 m/s and 5.9e-9 m/s (central differences
    // over ±1e-4 s: their truncation error).
    assert!(dp < 2e-11, "position off by {dp} m");
    assert!(dv < 1e-13, "speed off by {dv} m/s");
    assert!(dfd < 3e-8, "speed off central differences by {dfd} m/s");
}

#[test]
fn in_the_reference_the_pair_is_apart_a_nanosecond_before_and_overlaps_a_nanosecond_after() {
    let t = reference_scan().contact.unwrap().time;
    let path = ref_path();
    let motion = ref_motion(&path);
    let (lengths, spacings) = (reference::board_lengths(), reference::spacings());
    let pair_gap = |t: f64| {
        let ch = motion.chain(t, &spacings[..9]);
        let r = |k: usize| Rect::new(ch.points[k], ch.points[k + 1], lengths[k]);
        gap(&r(0), &r(8))
    };
    let (before, after) = (pair_gap(t - 1e-9), pair_gap(t + 1e-9));
    eprintln!("gap 1 ns before {before:.3e} m, 1 ns after {after:.3e} m");
    assert!(before > 0.0 && after < 0.0);
}

#[test]
fn the_crates_search_finds_the_same_contact_from_other_starts_and_none_before_it() {
    let t_ref = reference_scan().contact.unwrap().time;
    with_model(|m| {
        for opts in [
            ContactOptions {
                t_start: 400.0,
                ..ContactOptions::default()
            },
            ContactOptions {
                t_start: 300.0,
                max_step: 0.5,
                ..ContactOptions::default()
            },
        ] {
            let c = first_contact(m, opts).unwrap().unwrap();
            assert!((c.time - t_ref).abs() < 3e-11, "{opts:?}: {}", c.time);
            assert_eq!(c.boards, (0, 8));
        }
        // A search that ends just before the reference's contact finds none.
        let none = first_contact(
            m,
            ContactOptions {
                t_start: 405.0,
                t_end: t_ref - 1e-9,
                ..ContactOptions::default()
            },
        )
        .unwrap();
        assert!(none.is_none(), "{none:?}");
        // A search that starts inside the overlap reports it at its start.
        let late = first_contact(
            m,
            ContactOptions {
                t_start: t_ref + 1e-3,
                ..ContactOptions::default()
            },
        )
        .unwrap()
        .unwrap();
        assert!(late.at_start);
        assert_eq!(late.boards, (0, 8));
    });
}
