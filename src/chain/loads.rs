//! `CarrierLoads`: the force every carrier applies to the dragon at one
//! instant, the record both models fill (the analytic model by inverse
//! dynamics, `analytic/loads.rs`; the engine from its joint impulses,
//! `engine/loads.rs`) and the writers read.

use super::CurvatureSide;
use crate::units::{Newton, Second};
use nalgebra::Vector2;

/// The carriers' forces at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct CarrierLoads {
    /// Time (s).
    pub t: Second,
    /// Which one-sided limit this is: [`CurvatureSide::At`] where the path
    /// is smooth under every handle; at an instant where a handle stands on
    /// a curvature jump, two records, [`CurvatureSide::Before`] and
    /// [`CurvatureSide::After`]. The engine's records are always `At`.
    pub side: CurvatureSide,
    /// Force (N) the carrier at handle i applies to the dragon, handle 0
    /// (the head's front handle) first: the drive force there, a rail force
    /// normal to the path at every other handle.
    pub force: Vec<Vector2<Newton>>,
}

impl CarrierLoads {
    /// The drive force of carrier 0 (N).
    pub fn drive(&self) -> Vector2<Newton> {
        self.force[0]
    }

    /// The largest rail force (handles 1..) as (|F| in N, handle), or `None`
    /// for a dragon without trailing handles.
    pub fn peak_rail(&self) -> Option<(Newton, usize)> {
        self.force
            .iter()
            .enumerate()
            .skip(1)
            .map(|(i, f)| (f.norm(), i))
            .fold(None, |best, (v, i)| match best {
                Some((bv, _)) if bv >= v => best,
                _ => Some((v, i)),
            })
    }
}

/// The peaks of a series of [`CarrierLoads`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct LoadPeaks {
    /// Largest |drive force| of carrier 0 (N).
    pub drive: Newton,
    /// When (s).
    pub drive_time: Second,
    /// On which side of a curvature jump, if the peak is at one.
    pub drive_side: CurvatureSide,
    /// Largest |rail force| of any other carrier (N).
    pub rail: Newton,
    /// At which handle (0-based; handle 0 is the head's front handle).
    pub rail_handle: usize,
    /// When (s).
    pub rail_time: Second,
    /// On which side of a curvature jump, if the peak is at one.
    pub rail_side: CurvatureSide,
}

impl LoadPeaks {
    /// The peaks over `series`, or `None` when it is empty. Ties keep the
    /// earliest record.
    pub fn of(series: &[CarrierLoads]) -> Option<Self> {
        let first = series.first()?;
        let mut p = Self {
            drive: first.drive().norm(),
            drive_time: first.t,
            drive_side: first.side,
            rail: 0.0,
            rail_handle: 0,
            rail_time: first.t,
            rail_side: first.side,
        };
        for l in series {
            let d = l.drive().norm();
            if d > p.drive {
                (p.drive, p.drive_time, p.drive_side) = (d, l.t, l.side);
            }
            if let Some((r, i)) = l.peak_rail() {
                if r > p.rail || p.rail_handle == 0 {
                    (p.rail, p.rail_handle, p.rail_time, p.rail_side) = (r, i, l.t, l.side);
                }
            }
        }
        Some(p)
    }
}
