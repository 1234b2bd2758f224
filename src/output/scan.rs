//! `scan.csv`: question 3's clearance at every scanned pitch, boards
//! numbered from 1.

use super::ScanRow;
use std::fmt::Write as _;

/// The scan as CSV: pitch (m), smallest gap (m), its time (s), the pair,
/// the head's radius then (m) and whether the pitch is feasible.
pub fn scan_csv(scan: &[ScanRow]) -> String {
    let mut csv = String::from("pitch,min_gap,time,board_a,board_b,head_radius,feasible\n");
    for r in scan {
        let c = &r.clearance;
        let _ = writeln!(
            csv,
            "{},{:.12},{:.9},{},{},{:.9},{}",
            c.pitch,
            c.min_gap,
            c.time,
            c.boards.0 + 1,
            c.boards.1 + 1,
            c.head_radius,
            r.feasible
        );
    }
    csv
}
