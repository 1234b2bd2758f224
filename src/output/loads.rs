//! The carriers' forces for people and programs: `loads.csv` and the peak
//! figures of the summary.
//!
//! `loads.csv` has one row per sample and handle: `t,handle,fx,fy,side`,
//! t in s, handle 0-based (0 = the head's front handle, whose carrier
//! drives), fx, fy the force in N that the carrier applies to the dragon.
//! `side` is `at` where the path is smooth under every handle; at an
//! instant where a handle stands on a curvature jump (in question 4, t = 0:
//! the head enters the S-curve) the forces jump, and the instant has two
//! sets of rows, `before` (the limit from earlier times) and `after`.

use super::Report;
use crate::chain::{CurvatureSide, LoadPeaks};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// The name of a [`CurvatureSide`] in the files.
pub fn side_name(side: CurvatureSide) -> &'static str {
    match side {
        CurvatureSide::At => "at",
        CurvatureSide::Before => "before",
        CurvatureSide::After => "after",
    }
}

/// `loads.csv` of `report` (see the module doc); header only when the
/// report has no loads.
pub fn loads_csv(report: &Report) -> Vec<u8> {
    let rows: usize = report.loads.iter().map(|l| l.force.len()).sum();
    let mut s = String::with_capacity(40 * rows + 32);
    s.push_str("t,handle,fx,fy,side\n");
    for l in &report.loads {
        let side = side_name(l.side);
        for (i, f) in l.force.iter().enumerate() {
            let _ = writeln!(s, "{},{},{:.9},{:.9},{}", l.t, i, f.x, f.y, side);
        }
    }
    s.into_bytes()
}

/// The summary's `loads` figure: the peak drive force of carrier 0 and the
/// peak rail force (value in N, handle 0-based, time in s, side), or
/// `None` without loads.
pub fn loads_summary(report: &Report) -> Option<Value> {
    let p = LoadPeaks::of(&report.loads)?;
    Some(json!({
        "unit": "N",
        "peak_drive_force": {"value": p.drive, "handle": 0, "time": p.drive_time, "side": side_name(p.drive_side)},
        "peak_rail_force": {
            "value": p.rail,
            "handle": p.rail_handle,
            "handle_name": report.dragon.handle_name_en(p.rail_handle),
            "time": p.rail_time,
            "side": side_name(p.rail_side),
        },
        "records": report.loads.len(),
    }))
}

/// The peaks as lines for the human summary, or `None` without loads.
pub fn loads_text(report: &Report) -> Option<String> {
    let p = LoadPeaks::of(&report.loads)?;
    let side = |s: CurvatureSide| match s {
        CurvatureSide::At => String::new(),
        other => format!(" ({} the curvature jump)", side_name(other)),
    };
    Some(format!(
        "  peak drive force (carrier 0) = {:.6} N at t = {} s{}\n  peak rail force = {:.6} N at handle {} ({}), t = {} s{}\n",
        p.drive,
        p.drive_time,
        side(p.drive_side),
        p.rail,
        p.rail_handle,
        report.dragon.handle_name_en(p.rail_handle),
        p.rail_time,
        side(p.rail_side)
    ))
}
