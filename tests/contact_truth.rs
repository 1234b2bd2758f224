//! The crate's contact search against the independent reference
//! (`tests/reference/`) at other pitches than the contest's: the reference
//! scans every non-neighbour pair from t = 0 to the contact, certified by
//! its proven closing-speed bound down to 1e-10 s (see
//! `reference/scan.rs`), so nothing touches before the bracket it returns;
//! the crate's contact must have the same pair and lie in that bracket.
//! Question 2's pitch (0.55 m) is `tests/independent_q2_contact.rs`. Both
//! pitches take about 18 s in release on a loaded machine (190,000 chain
//! solves, most on short chains near the contacts).

#[path = "independent_crate/mod.rs"]
mod independent_crate;
#[path = "reference/mod.rs"]
mod reference;

use benchdragon::analytic::{first_contact, ContactOptions};
use benchdragon::path::Spiral;
use independent_crate::with_coil_in;
use reference::chain::Motion;
use reference::path::CoilIn;
use reference::scan::Scan;

fn check_pitch(pitch: f64) {
    let t_centre = Spiral::coil_in(pitch).arc_length_from_centre(reference::START_THETA);
    let opts = ContactOptions {
        t_end: t_centre - 5.0,
        ..ContactOptions::default()
    };
    let c = with_coil_in(pitch, reference::START_THETA, t_centre, |m| {
        first_contact(m, opts).unwrap()
    })
    .expect("a contact before the centre");

    let rpath = CoilIn::with_pitch(pitch);
    let scan = Scan::contest(Motion::contest_coil_in(&rpath), 1e-10);
    let r = scan.run(0.0, t_centre - 5.0, scan.lengths.len());
    let rc = r.contact.expect("the reference finds a contact");
    eprintln!(
        "pitch {pitch}: crate {:.12} s {:?}, reference {:.12} s {:?} in [{:.12}, {:.12}], {} chain solves",
        c.time, c.boards, rc.time, rc.boards, rc.t_lo, rc.t_hi, r.evaluations
    );
    assert_eq!(c.boards, rc.boards, "pitch {pitch}");
    // The crate's time accuracy is 1e-11 s.
    assert!(
        c.time >= rc.t_lo - 1e-11 && c.time <= rc.t_hi + 1e-11,
        "pitch {pitch}: crate's {} outside the reference's bracket",
        c.time
    );
    // Measured: 3e-12 s at 0.45 m, under 1e-12 s at 0.50 m.
    assert!(
        (c.time - rc.time).abs() < 2e-11,
        "pitch {pitch}: {} vs {}",
        c.time,
        rc.time
    );
}

#[test]
fn contacts_agree_with_the_reference_at_pitch_0_45() {
    check_pitch(0.45);
}

#[test]
fn contacts_agree_with_the_reference_at_pitch_0_50() {
    check_pitch(0.50);
}
