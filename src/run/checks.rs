//! The checks every run makes before it reports: a start clear of itself,
//! a table without jumps, every chord at its board's spacing, and, for a
//! table of free motion, whether boards pass through each other in it.

use super::errors::{continuity_error, model_error};
use crate::analytic::{
    check_continuity, first_contact, first_overlap, AnalyticModel, ContactOptions, ContinuityOptions, ModelError,
};
use crate::chain::{ChainError, ChainState};
use crate::output::{SearchStop, TableContact};
use crate::scene::{contact_intervals, Scene, SceneError, Study};

/// Refuses a table in which a handle jumps along the path, moves backwards
/// or has a speed that is not finite ([`check_continuity`]), naming the
/// time, the handle and the scene field that sets how tightly the path
/// turns.
pub fn check_continuous(scene: &Scene, model: &AnalyticModel<'_>, states: &[ChainState]) -> Result<(), SceneError> {
    let found = check_continuity(model, states, &ContinuityOptions::default()).map_err(|e| match e {
        // Between two samples the first root vanished: the same fold.
        ModelError::Chain {
            t,
            source: ChainError::NoRoot { handle, .. },
        } => scene.error(
            scene.turn_field,
            format!(
                "at t = {t:.9} s, between two samples, handle {handle} ({}) has no place on the path at its \
                 board's spacing behind the handle ahead: the chord turns tangent to the path and the handle jumps. \
                 The path turns too tightly for the boards: change `{}` (a wider turn) or use shorter boards",
                scene.dragon.handle_name_en(handle),
                scene.turn_field
            ),
        ),
        e => model_error(scene, e),
    })?;
    match found {
        Some(d) => Err(continuity_error(scene, &d)),
        None => Ok(()),
    }
}

/// Refuses a start at which two non-neighbour boards overlap, for studies
/// that do not allow it ([`Study::refuses_start_overlap`](crate::scene::Study::refuses_start_overlap)): such a start
/// is almost always a path that crosses itself under the dragon, or a start
/// too deep in a tight spiral, and no board can be where the scene puts it.
pub fn check_start_clear(scene: &Scene, model: &AnalyticModel<'_>, start: &ChainState) -> Result<(), SceneError> {
    if !scene.study.refuses_start_overlap() {
        return Ok(());
    }
    let Some(g) = first_overlap(model, start) else {
        return Ok(());
    };
    let (a, b) = g.boards;
    let (pa, pb) = (start.board(&scene.dragon, a), start.board(&scene.dragon, b));
    let at = nalgebra::center(&pa.centre, &pb.centre);
    Err(scene.error(
        "head.start",
        format!(
            "at the start (t = {} s) boards {} and {} overlap by {:.4} m near ({:.3}, {:.3}) m: the path crosses \
             itself, or its turns lie too close, under the dragon. Start the head elsewhere or use fewer boards; \
             if the formation crosses itself on purpose, set `allow_overlap: true` in the study",
            start.t,
            a + 1,
            b + 1,
            -g.gap,
            at.x,
            at.y
        ),
    ))
}

/// Largest error of a chord against its board's handle spacing, per metre
/// of the larger of 1 m, the spacing and the handle's distance from the
/// origin.
pub const CHORD_TOLERANCE: f64 = 1e-9;

/// The backstop behind the scene checks: every handle of `st` is finite and
/// every board's chord equals its handle spacing to [`CHORD_TOLERANCE`].
/// A scene whose numbers defeat double precision fails here, in its terms,
/// rather than writing a wrong table.
pub fn check_chain(scene: &Scene, st: &ChainState) -> Result<(), SceneError> {
    let bad = |what: String| {
        scene.error(
            "path",
            format!(
                "at t = {} s the chain cannot be placed to {CHORD_TOLERANCE} m: {what}; the scene's numbers \
                 (pitch, start, board sizes) are beyond what double precision resolves",
                st.t
            ),
        )
    };
    for (h, p) in st.position.iter().enumerate() {
        if !(p.x.is_finite() && p.y.is_finite() && st.speed[h].is_finite()) {
            return Err(bad(format!(
                "handle {h} ({}) is at ({}, {}) with speed {}",
                scene.dragon.handle_name_en(h),
                p.x,
                p.y,
                st.speed[h]
            )));
        }
    }
    for (k, &l) in scene
        .dragon
        .spacings()
        .iter()
        .enumerate()
        .take(st.len().saturating_sub(1))
    {
        let chord = (st.position[k + 1] - st.position[k]).norm();
        let scale = 1f64.max(l).max(st.position[k].coords.norm());
        if (chord - l).abs() > CHORD_TOLERANCE * scale {
            return Err(bad(format!(
                "the handles of board {} are {chord} m apart, not {l} m",
                k + 1
            )));
        }
    }
    Ok(())
}

/// The first contact between non-neighbour boards over the table's span
/// (`scene.times[0]` to `scene.t_end`), by the exact search of the
/// `FirstContact` study ([`first_contact`], the time to 1e-11 s), for the
/// studies whose table shows free motion; [`TableContact::NotSearched`]
/// for the others. A table past a contact is still written (the boards
/// pass through each other there); this is what says so. The search
/// takes at most [`contact_intervals`] intervals; one that stops before
/// the span's end is [`TableContact::Unsettled`].
pub fn table_contact(scene: &Scene, model: &AnalyticModel<'_>) -> Result<TableContact, SceneError> {
    if !matches!(scene.study, Study::Trajectory { .. } | Study::Turnaround { .. }) {
        return Ok(TableContact::NotSearched);
    }
    let opts = ContactOptions {
        t_start: scene.times[0],
        t_end: scene.t_end,
        max_steps: contact_intervals(scene.dragon.handle_count()),
        ..ContactOptions::default()
    };
    let unsettled = |searched_to, intervals, reason| TableContact::Unsettled {
        searched_to,
        intervals,
        reason,
    };
    Ok(match first_contact(model, opts) {
        Ok(None) => TableContact::Clear,
        Ok(Some(c)) => TableContact::Found {
            time: c.time,
            boards: c.boards,
            at_start: c.at_start,
        },
        // A search that stops before the span's end leaves the table as it
        // is, with a warning that says how far it is checked.
        Err(ModelError::SearchLimit { t, steps }) => unsettled(t, steps, SearchStop::WorkLimit),
        Err(ModelError::SearchStalled { t, steps }) => unsettled(t, steps, SearchStop::Stalled),
        Err(e) => return Err(model_error(scene, e)),
    })
}
