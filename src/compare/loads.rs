//! Lines up the two models' carrier forces and measures how far apart they
//! are: for every instant both models have (the engine has none at its
//! start; at an analytic curvature jump the engine's one record is set
//! against both one-sided analytic answers and the nearer counts), the
//! difference of the drive force of carrier 0 and the largest difference of
//! any rail force, in N, with where the largest of each occurred.
//! `compare` prints [`LoadComparison::summary`] and writes
//! [`LoadComparison::csv`] as `loads_compare.csv`.

use crate::chain::CarrierLoads;
use crate::units::{Newton, Second};
use std::fmt::Write as _;

/// The comparison of two runs' forces.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct LoadComparison {
    #[serde(skip)]
    /// Per instant: (t, |ΔF| of the drive force, largest |ΔF| of a rail
    /// force and its handle), in N.
    pub per_time: Vec<(Second, Newton, Newton, usize)>,
    /// Largest drive-force difference (N) and its time (s).
    pub max_drive: (Newton, Second),
    /// Largest rail-force difference (N), its handle and time (s).
    pub max_rail: (Newton, usize, Second),
    /// Largest analytic |drive force| over the instants compared (N).
    pub peak_drive: Newton,
    /// Largest analytic |rail force| over the instants compared (N).
    pub peak_rail: Newton,
}

/// Compares `engine` with `analytic` (each in time order) at the instants
/// both have, matched to 1e-9 s; handles beyond the shorter record are not
/// compared.
pub fn compare_loads(analytic: &[CarrierLoads], engine: &[CarrierLoads]) -> LoadComparison {
    let mut out = LoadComparison::default();
    for e in engine {
        let matches = analytic.iter().filter(|a| (a.t - e.t).abs() <= 1e-9);
        let mut best: Option<(Newton, Newton, usize, &CarrierLoads)> = None;
        for a in matches {
            let n = a.force.len().min(e.force.len());
            if n == 0 {
                continue;
            }
            let drive = (a.force[0] - e.force[0]).norm();
            let (rail, handle) = (1..n)
                .map(|i| ((a.force[i] - e.force[i]).norm(), i))
                .fold((0.0, 0), |b, x| if x.0 > b.0 { x } else { b });
            if best.is_none_or(|b| drive.max(rail) < b.0.max(b.1)) {
                best = Some((drive, rail, handle, a));
            }
        }
        let Some((drive, rail, handle, a)) = best else {
            continue;
        };
        out.per_time.push((e.t, drive, rail, handle));
        if drive > out.max_drive.0 {
            out.max_drive = (drive, e.t);
        }
        if rail > out.max_rail.0 {
            out.max_rail = (rail, handle, e.t);
        }
        out.peak_drive = out.peak_drive.max(a.force[0].norm());
        out.peak_rail = a.force.iter().skip(1).map(|f| f.norm()).fold(out.peak_rail, f64::max);
    }
    out
}

impl LoadComparison {
    /// The per-instant table: `t,drive_error,rail_error,rail_handle` (s, N,
    /// N, 0-based handle).
    pub fn csv(&self) -> String {
        let mut s = String::from("t,drive_error,rail_error,rail_handle\n");
        for (t, d, r, h) in &self.per_time {
            let _ = writeln!(s, "{t},{d:.9},{r:.9},{h}");
        }
        s
    }

    /// The two lines the command line prints.
    pub fn summary(&self) -> String {
        format!(
            "drive force: max |ΔF| = {:.3e} N at t = {} s (peak {:.3} N)\nrail force: max |ΔF| = {:.3e} N at handle \
             {}, t = {} s (peak {:.3} N)",
            self.max_drive.0,
            self.max_drive.1,
            self.peak_drive,
            self.max_rail.0,
            self.max_rail.1,
            self.max_rail.2,
            self.peak_rail
        )
    }
}
