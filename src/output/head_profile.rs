//! What a report says of a head that moved with a speed profile: the
//! `head_profile` entry of `summary.json` and of the human summary.

use crate::motion::{Interpolation, ProfileAxis, SpeedProfile};
use crate::units::MeterPerSecond;
use serde::Serialize;

/// A speed profile in a summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HeadProfileSummary {
    /// What the profile is over: `ArcLength` (m) or `Time` (s).
    pub over: ProfileAxis,
    /// How its points are joined.
    pub interpolation: Interpolation,
    /// Its points.
    pub points: usize,
    /// Slowest speed of the profile (m/s): at a point, since neither
    /// interpolation overshoots.
    pub speed_min: MeterPerSecond,
    /// Fastest speed of the profile (m/s).
    pub speed_max: MeterPerSecond,
}

impl HeadProfileSummary {
    /// The summary of `profile`.
    pub fn of(profile: &SpeedProfile) -> Self {
        let (mut lo, mut hi, mut n) = (f64::INFINITY, f64::NEG_INFINITY, 0);
        for (_, v) in profile.points() {
            lo = lo.min(v);
            hi = hi.max(v);
            n += 1;
        }
        Self {
            over: profile.axis(),
            interpolation: profile.interpolation(),
            points: n,
            speed_min: lo,
            speed_max: hi,
        }
    }
}
