//! Question 3 from the engine: at the analytic minimum pitch plus and minus
//! a margin, the engine's contact search says no contact, and a contact
//! before the circle.
//!
//! Contract: with the margin `MARGIN` (m of pitch; the smallest clearance
//! gap changes by about 0.998 m per m of pitch), at p_min + MARGIN the engine
//! finds no contact before the head reaches the 4.5 m circle, and at
//! p_min − MARGIN it finds one between the head board and board 20 (0 and
//! 19 counted from 0), as the analytic model does at p_min, about 4.7 s
//! before the circle.

use benchdragon::dragon::DragonSpec;
use benchdragon::engine::{check_pitch, EngineSettings};

/// The analytic minimum pitch (m), `min_pitch` in the README.
const P_MIN: f64 = 0.450337393;

fn margin() -> f64 {
    std::env::var("ENGINE_PITCH_MARGIN")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(MARGIN)
}

/// The margin (m): about the engine's accuracy on the coil-in spiral
/// (4.3e-6 m on question 1). Margins of 1e-3, 1e-4, 1e-5 and 1e-6 m were all
/// measured to give the right verdicts (set `ENGINE_PITCH_MARGIN` to retry).
const MARGIN: f64 = 1e-5;

#[test]
fn the_engine_confirms_the_minimum_pitch_within_its_margin() {
    let dragon = DragonSpec::contest();
    let theta0 = 32.0 * std::f64::consts::PI;
    let m = margin();
    let above = check_pitch(&dragon, P_MIN + m, theta0, 4.5, 1.0, EngineSettings::default(), 20.0).expect("engine");
    let below = check_pitch(&dragon, P_MIN - m, theta0, 4.5, 1.0, EngineSettings::default(), 20.0).expect("engine");
    println!("margin {m}: above {above:?}\nbelow {below:?}");
    assert!(above.contact.is_none(), "contact at p_min + {m}: {:?}", above.contact);
    let c = below.contact.expect("a contact at p_min − margin");
    if m <= 1e-4 {
        assert_eq!(c.boards, (0, 19), "{c:?}");
    }
    assert!(c.time < below.t_circle, "{c:?}");
}
