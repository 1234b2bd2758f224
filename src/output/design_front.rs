//! `design_front.csv`: every design the turnaround designer reports (its
//! starting grid, the front, the contest's design and the optimum), one row
//! each, with the S-curve's length, the passage time and the smallest
//! clearance. Boards are numbered from 1, as in every file for people.

use super::figures::DesignFigures;
use std::fmt::Write as _;

/// One row of `design_front.csv`.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignRow {
    /// `grid`, `front`, `contest` or `optimum`.
    pub kind: &'static str,
    /// The design.
    pub design: DesignFigures,
}

/// The header of `design_front.csv`.
pub const DESIGN_FRONT_HEADER: &str = "kind,entry_radius_m,ratio,r1_m,r2_m,length_m,passage_from_m,passage_to_m,\
passage_time_s,constant_speed_time_s,min_gap_m,board_a,board_b,verdict";

/// The rows as CSV text (empty cells where a figure is absent).
pub fn design_front_csv(rows: &[DesignRow]) -> String {
    let mut csv = String::from(DESIGN_FRONT_HEADER);
    csv.push('\n');
    let opt = |x: Option<f64>, decimals: usize| x.map_or(String::new(), |v| format!("{v:.decimals$}"));
    for r in rows {
        let d = &r.design;
        let (a, b) = d.min_gap_boards.map_or((String::new(), String::new()), |(a, b)| {
            ((a + 1).to_string(), (b + 1).to_string())
        });
        let _ = writeln!(
            csv,
            "{},{:.9},{:.9},{:.9},{:.9},{:.9},{:.6},{:.6},{},{},{},{a},{b},{}",
            r.kind,
            d.entry_radius,
            d.ratio,
            d.radii[0],
            d.radii[1],
            d.length,
            d.passage[0],
            d.passage[1],
            opt(d.passage_time, 6),
            opt(d.constant_speed_time, 6),
            opt(d.min_gap, 9),
            d.verdict
        );
    }
    csv
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_have_every_column_and_boards_from_one() {
        let design = DesignFigures {
            entry_radius: 4.5,
            ratio: 2.0,
            radii: [3.0, 1.5],
            length: 13.6,
            passage: [-100.0, 113.6],
            passage_time: Some(171.4),
            constant_speed_time: Some(171.4),
            min_gap: Some(0.279),
            min_gap_boards: Some((0, 16)),
            verdict: "feasible",
        };
        let blocked = DesignFigures {
            passage_time: None,
            constant_speed_time: None,
            min_gap: None,
            min_gap_boards: None,
            verdict: "not_followable",
            ..design.clone()
        };
        let csv = design_front_csv(&[
            DesignRow {
                kind: "contest",
                design,
            },
            DesignRow {
                kind: "grid",
                design: blocked,
            },
        ]);
        let lines: Vec<&str> = csv.lines().collect();
        let columns = DESIGN_FRONT_HEADER.split(',').count();
        assert_eq!(lines.len(), 3);
        assert!(lines.iter().all(|l| l.split(',').count() == columns));
        assert!(lines[1].starts_with("contest,4.5") && lines[1].contains(",1,17,feasible"));
        assert!(lines[2].ends_with(",,,,,,not_followable"));
    }
}
