//! The contact search's shift symmetry (certifying only the pairs of the
//! first boards once every board has moved up to where the board ahead of
//! it started) changes nothing but the time it takes: with and without it
//! the search finds the same first contact, to the time accuracy, on the
//! contest's spiral, on a figure of eight that the dragon crosses itself
//! on (searched from many start times, some with the crossing already
//! taken), on a dragon coiling out whose tail boards touch before the
//! symmetry applies, on question 4's turnaround, for dragons whose boards
//! are not all alike, and on 64 random spirals, dragons and start times.

use benchdragon::analytic::{first_contact, AnalyticModel, ContactOptions, HeadMotion, HeadSpec};
use benchdragon::dragon::{BoardSpec, DragonSpec};
use benchdragon::path::{figure_eight, start_for, Path, Spiral, SpiralDirection};
use benchdragon::run::head_motion;
use benchdragon::scene::load_scene;

/// A first contact: time (s), pair, and whether at the start.
type Found = Option<(f64, (usize, usize), bool)>;

/// First contact with and without the symmetry.
fn both(model: &AnalyticModel<'_>, t_start: f64, t_end: f64) -> [Found; 2] {
    [true, false].map(|shift_symmetry| {
        let opts = ContactOptions {
            t_start,
            t_end,
            shift_symmetry,
            ..ContactOptions::default()
        };
        first_contact(model, opts)
            .expect("contact search")
            .map(|c| (c.time, c.boards, c.at_start))
    })
}

fn assert_same(what: &str, [with, without]: [Found; 2]) {
    match (with, without) {
        (None, None) => {}
        (Some(a), Some(b)) => {
            assert!(
                (a.0 - b.0).abs() < 1e-9 && a.1 == b.1 && a.2 == b.2,
                "{what}: with the symmetry {a:?}, without {b:?}"
            );
        }
        _ => panic!("{what}: with the symmetry {with:?}, without {without:?}"),
    }
}

#[test]
fn the_symmetry_gives_the_contest_contact_and_those_at_other_pitches() {
    let dragon = DragonSpec::contest();
    for pitch in [0.45, 0.55] {
        let path = Spiral::coil_in(pitch);
        let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
        let t_centre = path.arc_length_from_centre(32.0 * std::f64::consts::PI);
        let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
        let model = AnalyticModel::new(&path, &dragon, head);
        let r = both(&model, 0.0, t_centre - 5.0);
        assert!(r[0].is_some(), "pitch {pitch}: a contact");
        assert_same(&format!("pitch {pitch}"), r);
    }
}

#[test]
fn boards_meeting_where_a_figure_of_eight_crosses_itself_are_found_either_way() {
    // 30 boards (about 50 m of chain) on an 8 of two 6 m circles (75 m a
    // lap): the chain covers the crossing again and again, head and body
    // boards alike.
    let path = figure_eight(6.0, 6).unwrap();
    let dragon = DragonSpec::standard(3.41, 2.20, 2.20, 28, 0.30, 0.275);
    let s0 = start_for(&path, dragon.spacings()).unwrap();
    let head = HeadMotion::new(&path, HeadSpec::closed_form(path.q_of_s(s0), 1.0));
    let model = AnalyticModel::new(&path, &dragon, head);
    let (mut at_start, mut later) = (0, 0);
    for k in 0..60 {
        let t0 = 3.7 * k as f64;
        let r = both(&model, t0, t0 + 20.0);
        match r[0] {
            Some((_, _, true)) => at_start += 1,
            Some((_, _, false)) => later += 1,
            None => {}
        }
        assert_same(&format!("start {t0} s"), r);
    }
    assert!(
        at_start > 10 && later > 10,
        "{at_start} contacts at the start, {later} later"
    );
}

#[test]
fn a_contact_between_tail_boards_inside_the_window_is_not_skipped() {
    // Coiling out, the tail is on the tightest turns. With boards 0.41 m
    // wide on a 0.55 m pitch, boards 41 and 57 touch 0.49 s after a search
    // from 2.5 s begins: before board 41 has reached where board 40
    // started, so only the full search can see it. Certifying only the
    // head's pairs from the start would miss it.
    let path = Spiral::new(0.55, SpiralDirection::Outward, 0.0, false);
    let dragon = DragonSpec::standard(2.2, 2.20, 2.20, 58, 0.41, 0.275);
    let q0 = path.q_of_theta(20.0 * std::f64::consts::PI);
    let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
    let model = AnalyticModel::new(&path, &dragon, head);
    for t0 in [2.5, 2.75] {
        let r = both(&model, t0, t0 + 60.0);
        let (t, pair, at_start) = r[0].expect("a contact");
        assert!(
            !at_start && pair == (41, 57) && (t - 2.991248716).abs() < 1e-8,
            "{:?}",
            r[0]
        );
        assert_same(&format!("coiling out from {t0} s"), r);
    }
}

#[test]
fn dragons_with_unlike_boards_get_the_same_contact_either_way() {
    let path = Spiral::coil_in(0.45);
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    let t_centre = path.arc_length_from_centre(32.0 * std::f64::consts::PI);
    // A longer tail; and a dragon with every fifth board wider.
    let long_tail = DragonSpec::standard(3.41, 2.20, 3.2, 150, 0.30, 0.275);
    let mut boards = DragonSpec::standard(3.41, 2.20, 2.20, 150, 0.30, 0.275)
        .boards()
        .to_vec();
    for (k, b) in boards.iter_mut().enumerate() {
        if k % 5 == 3 {
            *b = BoardSpec { width: 0.36, ..*b };
        }
    }
    let mixed = DragonSpec::new(boards);
    for (name, dragon) in [("long tail", &long_tail), ("mixed widths", &mixed)] {
        let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
        let model = AnalyticModel::new(&path, dragon, head);
        let r = both(&model, 0.0, t_centre - 5.0);
        assert!(r[0].is_some(), "{name}: a contact");
        assert_same(name, r);
    }
}

#[test]
fn question_four_s_turnaround_has_no_contact_either_way() {
    let p = format!("{}/scenes/q4_turnaround.ron", env!("CARGO_MANIFEST_DIR"));
    let scene = load_scene(std::path::Path::new(&p)).unwrap();
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene));
    for t0 in [scene.times[0], -20.0, -5.0, 0.0] {
        assert_same(&format!("q4 from {t0} s"), both(&model, t0, scene.t_end));
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig {
        cases: 64,
        failure_persistence: None,
        ..proptest::prelude::ProptestConfig::default()
    })]

    /// Random small dragons on random spirals, coiling in or out, from
    /// random start times: the same first contact with and without the
    /// symmetry (or none with both).
    #[test]
    fn random_spirals_give_the_same_contact_either_way(
        outward in proptest::bool::ANY,
        pitch in 0.35f64..0.60,
        width in 0.28f64..0.40,
        head_length in 2.2f64..3.6,
        body_count in 8usize..60,
        turns in 5.0f64..12.0,
        t0 in 0.0f64..20.0,
    ) {
        let direction = if outward { SpiralDirection::Outward } else { SpiralDirection::Inward };
        let path = Spiral::new(pitch, direction, 0.0, false);
        let dragon = DragonSpec::standard(head_length, 2.20, 2.20, body_count, width, 0.275);
        let theta = 2.0 * std::f64::consts::PI * turns;
        let q0 = path.q_of_theta(theta);
        // Coiling in, stop 10 s before the centre.
        let t_end = if outward { t0 + 60.0 } else { (path.arc_length_from_centre(theta) - 10.0).min(t0 + 60.0) };
        proptest::prop_assume!(t_end > t0);
        let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
        let model = AnalyticModel::new(&path, &dragon, head);
        // A dragon that does not fit behind its start is not this test's case.
        proptest::prop_assume!(model.state(t0).is_ok());
        assert_same(&format!("{direction:?} pitch {pitch} width {width} from {t0} s"), both(&model, t0, t_end));
    }
}
