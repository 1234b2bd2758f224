//! Question 3 from the engine: at a given pitch, does the dragon coil in to
//! the turnaround circle without two boards touching? The engine's contact
//! search (`contacts.rs`, rapier's collision events and manifold distances)
//! answers it; run at the analytic minimum pitch plus and minus a margin, it
//! confirms the analytic answer to within that margin.
//!
//! The engine starts `lead` seconds before the head reaches the circle, from
//! the chain placed on the path there (as every engine run starts), and
//! searches for a contact until the head is on the circle. The analytic
//! study finds the critical contact 4.6 s before the circle at the minimum
//! pitch, so a lead of 20 s covers it.

use super::{EngineContact, EngineError, EngineModel, EngineSettings, SweepStats};
use crate::cancel::CancelToken;
use crate::dragon::DragonSpec;
use crate::motion::{HeadMotion, HeadSpec};
use crate::path::{Path, Spiral};
use crate::units::{Meter, MeterPerSecond, Radian, Second};

/// The engine's verdict at one pitch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchCheck {
    /// The pitch (m).
    pub pitch: Meter,
    /// When the head reaches the circle (s, from the start on the spiral).
    pub t_circle: Second,
    /// The first contact before then, if any.
    pub contact: Option<EngineContact>,
    /// Engine steps the search took.
    pub steps: u64,
    /// Largest joint gap (m) seen in the search.
    pub max_joint_gap: Meter,
    /// Largest distance (m) of a handle from the path in the search.
    pub max_path_distance: Meter,
    /// How the search used rapier's sweeps.
    pub sweeps: SweepStats,
}

/// Coils `dragon` in on a spiral of `pitch` (m) from polar angle
/// `start_theta` (rad) at `speed` (m/s) and searches, from `lead` (s) before
/// the head reaches `circle_radius` (m) until it does, for a contact.
/// A head that starts inside the circle is [`EngineError::StartsInsideCircle`].
pub fn check_pitch(
    dragon: &DragonSpec,
    pitch: Meter,
    start_theta: Radian,
    circle_radius: Meter,
    speed: MeterPerSecond,
    settings: EngineSettings,
    lead: Second,
) -> Result<PitchCheck, EngineError> {
    check_pitch_cancellable(
        dragon,
        pitch,
        start_theta,
        circle_radius,
        speed,
        settings,
        lead,
        &CancelToken::default(),
    )
}

/// [`check_pitch`], stopping with [`EngineError::Cancelled`] once `cancel`
/// is cancelled.
#[allow(
    clippy::too_many_arguments,
    reason = "the seven figures of check_pitch and the token"
)]
pub fn check_pitch_cancellable(
    dragon: &DragonSpec,
    pitch: Meter,
    start_theta: Radian,
    circle_radius: Meter,
    speed: MeterPerSecond,
    settings: EngineSettings,
    lead: Second,
    cancel: &CancelToken,
) -> Result<PitchCheck, EngineError> {
    let path = Spiral::coil_in(pitch);
    let q0 = path.q_of_theta(start_theta);
    let q_circle = path.q_of_theta(circle_radius / path.b());
    let t_circle = (path.s_of_q(q_circle) - path.s_of_q(q0)) / speed;
    if t_circle.is_nan() || t_circle <= 0.0 {
        return Err(EngineError::StartsInsideCircle {
            pitch,
            start_radius: path.b() * start_theta,
            circle_radius,
        });
    }
    let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, speed));
    let t_start = (t_circle - lead).max(0.0);
    let mut model = EngineModel::new(&path, dragon, head, settings, t_start)?.with_cancel(cancel.clone());
    let contact = model.first_contact(t_circle)?;
    Ok(PitchCheck {
        pitch,
        t_circle,
        contact,
        steps: model.steps(),
        max_joint_gap: model.max_joint_gap(),
        max_path_distance: model.max_path_distance(),
        sweeps: model.sweep_stats(),
    })
}
