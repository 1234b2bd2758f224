//! The dragon at the instant of the largest carrier force, with an arrow at
//! every handle for the force its carrier applies (`forces_peak.<ext>`),
//! beside the force heat map of `heatmap.rs` (`forces.<ext>`).

use super::dragon::{dragon_picture, DragonPicture, Mark};
use super::figure::{ImageFormat, PlotError};
use crate::chain::{CarrierLoads, LoadPeaks};
use crate::output::{side_name, Report};
use crate::path::Path;

/// Longest arrow as a fraction of the dragon's extent.
const ARROW_SPAN: f64 = 0.12;

/// The record of `report.loads` with the largest force at any handle (the
/// first such), with its state, or `None` without loads or without a state
/// at that time.
fn peak_record(report: &Report) -> Option<(&CarrierLoads, &crate::chain::ChainState)> {
    let peaks = LoadPeaks::of(&report.loads)?;
    let (t, side) = if peaks.drive >= peaks.rail {
        (peaks.drive_time, peaks.drive_side)
    } else {
        (peaks.rail_time, peaks.rail_side)
    };
    let record = report.loads.iter().find(|l| l.t == t && l.side == side)?;
    let state = report
        .states
        .iter()
        .chain(report.contact.as_ref().map(|c| &c.state))
        .find(|s| s.t == t)?;
    Some((record, state))
}

/// The dragon at the peak instant with the forces as arrows (the longest
/// 12 % of the dragon's extent; the legend gives the scale), as
/// SVG or PNG bytes of `size` (px).
pub fn force_picture(
    report: &Report,
    path: Option<&dyn Path>,
    format: ImageFormat,
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    let (record, state) = peak_record(report).ok_or(PlotError::Empty("a report without loads"))?;
    let peak = record.force.iter().map(|f| f.norm()).fold(0.0, f64::max);
    let (mut lo, mut hi) = (state.position[0], state.position[0]);
    for p in &state.position {
        (lo.x, lo.y, hi.x, hi.y) = (lo.x.min(p.x), lo.y.min(p.y), hi.x.max(p.x), hi.y.max(p.y));
    }
    let extent = (hi - lo).norm().max(1.0);
    let scale = if peak > 0.0 { ARROW_SPAN * extent / peak } else { 0.0 };
    let arrows = state
        .position
        .iter()
        .zip(&record.force)
        .filter(|(_, f)| f.norm() * scale > 1e-3 * extent)
        .map(|(p, f)| ((p.x, p.y), (p.x + f.x * scale, p.y + f.y * scale)))
        .collect();
    let marks = [Mark::Arrows {
        arrows,
        label: format!(
            "carrier forces: 1 m of arrow = {:.3} N (largest {:.3} N)",
            1.0 / scale.max(f64::MIN_POSITIVE),
            peak
        ),
    }];
    let title = match record.side {
        crate::chain::CurvatureSide::At => format!("{}: largest carrier force", report.name),
        side => format!(
            "{}: largest carrier force ({} the curvature jump)",
            report.name,
            side_name(side)
        ),
    };
    let picture = DragonPicture {
        path,
        title: Some(&title),
        marks: &marks,
        ..DragonPicture::new(&report.dragon, state)
    };
    dragon_picture(&picture, format, size)
}
