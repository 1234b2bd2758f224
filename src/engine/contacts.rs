//! First contact between two boards, from rapier's narrow phase.
//!
//! rapier's `CollisionEvent::Started` fires when two colliders come within
//! the prediction distance (0.02 m by default), not when they touch, so it
//! is only the alarm: from then on the pair is watched, and after each step
//! the smallest contact-point distance `dist` of its manifolds is read.
//!
//! The narrow phase runs at the start of `step()`, before integration, so the
//! manifolds read after the step from t to t + Δt describe the poses at t:
//! every distance is stamped with the time *before* the step (the one-step
//! lag). The contact time is the zero of the distance, linearly interpolated
//! between the last positive and the first non-positive reading; its error
//! is of order (d''/d')·Δt²/8, far inside one step. Contact recycling, which
//! can leave stale distances, is turned off while a contact is searched.
//! Board colliders are in no solver group, so contacts are detected and
//! reported but never push the boards apart.
//!
//! A pair already touching when the search starts has no reading apart to
//! interpolate from: the first step's readings describe the starting poses,
//! so a pair alarmed then with a non-positive distance is the contact, at the
//! search's start (the deepest such pair, then the smallest indices, as the
//! analytic model picks it). Before, such a pair was watched and never
//! crossed zero, and the search went on to a later contact or none.

use super::world::ChainWorld;
use crate::units::{Meter, Second};
use rapier2d_f64::prelude::*;
use std::sync::Mutex;

/// The first contact the engine found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EngineContact {
    /// Time of first contact (s), interpolated between steps.
    pub time: Second,
    /// The touching boards, 0-based, front one first.
    pub boards: (usize, usize),
    /// Time (s) of the last reading with the boards apart.
    pub t_apart: Second,
    /// Contact distance (m) at `t_apart` (positive).
    pub dist_apart: Meter,
    /// Time (s) of the first reading with the boards touching.
    pub t_touching: Second,
    /// Contact distance (m) at `t_touching` (zero or negative).
    pub dist_touching: Meter,
    /// The boards already touched when the search started: `time`,
    /// `t_apart` and `t_touching` are the start, and `dist_apart` is
    /// `dist_touching` (there was no reading apart).
    pub at_start: bool,
}

/// Collects the board pairs whose `Started` events rapier reports.
#[derive(Default)]
pub(crate) struct StartedPairs(Mutex<Vec<(usize, usize)>>);

impl StartedPairs {
    /// Takes the pairs collected so far.
    pub fn take(&self) -> Vec<(usize, usize)> {
        match self.0.lock() {
            Ok(mut v) => std::mem::take(&mut *v),
            Err(poisoned) => std::mem::take(&mut *poisoned.into_inner()),
        }
    }
}

impl EventHandler for StartedPairs {
    fn handle_collision_event(
        &self,
        _bodies: &RigidBodySet,
        colliders: &ColliderSet,
        event: CollisionEvent,
        _contact_pair: Option<&ContactPair>,
    ) {
        if let CollisionEvent::Started(c1, c2, _) = event {
            if let (Some(a), Some(b)) = (colliders.get(c1), colliders.get(c2)) {
                let (a, b) = (a.user_data as usize, b.user_data as usize);
                if let Ok(mut v) = self.0.lock() {
                    v.push((a.min(b), a.max(b)));
                }
            }
        }
    }

    fn handle_contact_force_event(
        &self,
        _dt: Real,
        _bodies: &RigidBodySet,
        _colliders: &ColliderSet,
        _contact_pair: &ContactPair,
        _total_force_magnitude: Real,
    ) {
    }

    fn handle_soft_body_tear_event(&self, _soft_bodies: &SoftBodySet, _event: &SoftBodyTearEvent) {}
}

/// A pair under watch and its last distance reading.
#[derive(Clone, Copy, Debug)]
struct Watched {
    boards: (usize, usize),
    last: Option<(Second, Meter)>,
}

/// The pairs under watch since their alarm.
#[derive(Default)]
pub(crate) struct ContactWatch {
    pairs: Vec<Watched>,
}

/// Smallest contact-point distance (m) of the pair's manifolds, if the
/// narrow phase holds any point for it.
pub(crate) fn pair_distance(cw: &ChainWorld, a: usize, b: usize) -> Option<Meter> {
    let pair = cw.world.narrow_phase.contact_pair(cw.colliders[a], cw.colliders[b])?;
    let PairContacts::Rigid(rigid) = &pair.contacts else {
        return None;
    };
    rigid
        .manifolds
        .iter()
        .flat_map(|m| m.points.iter().map(|p| p.dist))
        .reduce(f64::min)
}

impl ContactWatch {
    /// Records the readings after the step that started at `t_before` (s):
    /// adds newly alarmed pairs, and returns the earliest zero crossing among
    /// the watched pairs, if any crossed. On the search's `first` step, a
    /// pair already touching is the contact, at `t_before`.
    pub fn after_step(
        &mut self,
        cw: &ChainWorld,
        started: &[(usize, usize)],
        t_before: Second,
        first: bool,
    ) -> Option<EngineContact> {
        if first {
            if let Some(c) = touching_at_start(cw, started, t_before) {
                return Some(c);
            }
        }
        for &boards in started {
            if boards.1 >= boards.0 + 2 && !self.pairs.iter().any(|w| w.boards == boards) {
                self.pairs.push(Watched { boards, last: None });
            }
        }
        let mut best: Option<EngineContact> = None;
        for w in &mut self.pairs {
            let Some(d) = pair_distance(cw, w.boards.0, w.boards.1) else {
                w.last = None;
                continue;
            };
            if let Some((t0, d0)) = w.last.filter(|&(_, d0)| d0 > 0.0 && d <= 0.0) {
                let time = t0 + (t_before - t0) * d0 / (d0 - d);
                if best.is_none_or(|c| time < c.time) {
                    best = Some(EngineContact {
                        time,
                        boards: w.boards,
                        t_apart: t0,
                        dist_apart: d0,
                        t_touching: t_before,
                        dist_touching: d,
                        at_start: false,
                    });
                }
            }
            w.last = Some((t_before, d));
        }
        best
    }
}

/// The deepest pair of non-neighbours among `started` touching in the
/// readings of the poses at `t_start` (s), the smallest indices on a tie.
fn touching_at_start(cw: &ChainWorld, started: &[(usize, usize)], t_start: Second) -> Option<EngineContact> {
    let mut best: Option<((usize, usize), Meter)> = None;
    for &boards in started.iter().filter(|b| b.1 >= b.0 + 2) {
        let Some(d) = pair_distance(cw, boards.0, boards.1).filter(|&d| d <= 0.0) else {
            continue;
        };
        if best.is_none_or(|(b, bd)| d.total_cmp(&bd).then(boards.cmp(&b)).is_lt()) {
            best = Some((boards, d));
        }
    }
    best.map(|(boards, d)| EngineContact {
        time: t_start,
        boards,
        t_apart: t_start,
        dist_apart: d,
        t_touching: t_start,
        dist_touching: d,
        at_start: true,
    })
}

#[cfg(test)]
mod test {
    use super::pair_distance;
    use crate::dragon::DragonSpec;
    use crate::engine::{EngineModel, EngineSettings};
    use crate::motion::{HeadMotion, HeadSpec};
    use crate::path::Spiral;
    use rapier2d_f64::parry::query::distance;

    /// The one-step lag: the manifold distance read after the step from t to
    /// t + Δt is the distance of the poses at t, not at t + Δt.
    #[test]
    fn manifold_distances_describe_the_poses_before_the_step() {
        let path = Spiral::coil_in(0.55);
        let dragon = DragonSpec::contest();
        let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
        let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
        let mut model = EngineModel::new(&path, &dragon, head, EngineSettings::default(), 412.3).expect("engine");
        model.cw.world.integration_parameters.contact_recycling = false;
        model.cw.set_collisions(true);
        let exact = |m: &EngineModel<'_>| {
            let c = &m.cw.world.colliders;
            let (a, b) = (&c[m.cw.colliders[0]], &c[m.cw.colliders[8]]);
            distance(a.position(), a.shape(), b.position(), b.shape()).map_or(f64::NAN, |d| d.distance)
        };
        let mut before = exact(&model);
        let mut checked = 0;
        for _ in 0..10 {
            model.step().expect("step");
            let after = exact(&model);
            if let Some(d) = pair_distance(&model.cw, 0, 8) {
                assert!((d - before).abs() < 1e-9, "manifold {d} vs before {before}");
                assert!((d - after).abs() > 1e-5, "manifold {d} vs after {after}");
                checked += 1;
            }
            before = after;
        }
        assert!(checked >= 8, "only {checked} readings");
    }
}
