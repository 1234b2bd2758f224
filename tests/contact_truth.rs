//! Independent checks of the contact search at several pitches: the pair it
//! reports touches at the time it reports (gap of a cold-solved chain within
//! 1e-9 m), and a brute-force scan over all non-neighbour pairs finds no
//! overlap before it.

use benchdragon::analytic::{first_contact, AnalyticModel, ContactOptions, HeadIntegrator, HeadMotion};
use benchdragon::chain::ChainState;
use benchdragon::dragon::{sat_gap, DragonSpec};
use benchdragon::path::Spiral;

/// Smallest gap over all non-neighbour pairs, by brute force.
fn brute_min_gap(st: &ChainState, dragon: &DragonSpec) -> (f64, (usize, usize)) {
    let boards: Vec<_> = (0..dragon.board_count()).map(|k| st.board(dragon, k)).collect();
    let mut best = (f64::INFINITY, (0, 0));
    for a in 0..boards.len() {
        for b in a + 2..boards.len() {
            let g = sat_gap(&boards[a], &boards[b]);
            if g < best.0 {
                best = (g, (a, b));
            }
        }
    }
    best
}

fn check_pitch(pitch: f64) {
    let path = Spiral::coil_in(pitch);
    let dragon = DragonSpec::contest();
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    let t_centre = path.arc_length_from_centre(32.0 * std::f64::consts::PI);
    let head = HeadMotion::new(&path, q0, 1.0, HeadIntegrator::ClosedForm, 0.0, t_centre);
    let model = AnalyticModel::new(&path, &dragon, head);
    let opts = ContactOptions {
        t_end: t_centre - 5.0,
        ..ContactOptions::default()
    };
    let c = first_contact(&model, opts)
        .unwrap()
        .expect("a contact before the centre");
    let at = model.state(c.time).unwrap();
    let g = sat_gap(&at.board(&dragon, c.boards.0), &at.board(&dragon, c.boards.1));
    assert!(
        g.abs() < 1e-9,
        "pitch {pitch}: pair {:?} has gap {g} at the reported {}",
        c.boards,
        c.time
    );
    let after = model.state(c.time + 1e-6).unwrap();
    assert!(
        brute_min_gap(&after, &dragon).0 < 0.0,
        "pitch {pitch}: nothing overlaps just after the contact"
    );
    // Brute force over the 40 s before the contact, every 0.02 s.
    let mut t = (c.time - 40.0).max(0.0);
    while t < c.time - 1e-6 {
        let st = model.state(t).unwrap();
        let (gap, pair) = brute_min_gap(&st, &dragon);
        assert!(
            gap > 0.0,
            "pitch {pitch}: boards {pair:?} overlap at t = {t}, before the reported {}",
            c.time
        );
        t += 0.02;
    }
}

#[test]
fn contacts_are_real_and_first_at_pitch_0_45() {
    check_pitch(0.45);
}

#[test]
fn contacts_are_real_and_first_at_pitch_0_50() {
    check_pitch(0.50);
}

#[test]
fn contacts_are_real_and_first_at_pitch_0_55() {
    check_pitch(0.55);
}
