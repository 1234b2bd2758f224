//! The contest's workbooks: `result1`/`result4` (positions and speeds
//! sheets, a column per sample) and `result2` (one sheet at the contact).
//!
//! Labels match the contest's templates (附件1/2/4.xlsx) byte for byte,
//! including their two spaces in `第1节龙身  (m/s)` and `龙尾  (m/s)`
//! (`tests/xlsx_templates.rs` checks them against a copy of the templates'
//! labels). Values are rounded to `outputs.xlsx_decimals` (default six, a
//! micrometre, as the templates ask; `None` keeps full precision) and shown
//! with six decimals.
//!
//! Speed: the numbers dominate a workbook (135,000 cells for question 1). A
//! column format rather than a format per cell spares hashing the format at
//! every cell; numbers are formatted by `zmij` (rust_xlsxwriter's feature);
//! six decimals halve the XML to compress; and the zip container is
//! deflated at level 1, which on these sheets costs a quarter of level 6's
//! time for a file about a fifth larger. The creation time stored in the
//! file is fixed, so that reruns are byte-identical.

use super::Labels;
use super::Report;
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use rust_xlsxwriter::{ColNum, DocProperties, ExcelDateTime, Format, Workbook, Worksheet, XlsxError};

/// The zip container's deflate level (1 fastest … 9 smallest; the crate's
/// default is 6).
const ZIP_LEVEL: u8 = 1;

/// The creation time written into every workbook: fixed, so that the same
/// run gives the same bytes (the contest's day, 2024-09-05).
const CREATED: (u16, u8, u8) = (2024, 9, 5);

fn name(dragon: &DragonSpec, labels: Labels, h: usize) -> String {
    match labels {
        Labels::En => dragon.handle_name_en(h),
        Labels::Zh => dragon.handle_name_zh(h),
    }
}

/// Label of a position row: "head x (m)" or "龙头x (m)".
fn position_label(dragon: &DragonSpec, labels: Labels, h: usize, axis: &str) -> String {
    match labels {
        Labels::En => format!("{} {axis} (m)", name(dragon, labels, h)),
        Labels::Zh => format!("{}{axis} (m)", name(dragon, labels, h)),
    }
}

/// Label of a speed row: "body 1 (m/s)", or the template's "第1节龙身  (m/s)":
/// its body and tail rows have two spaces before the unit, the head and the
/// tail's rear handle one.
fn speed_label(dragon: &DragonSpec, labels: Labels, h: usize) -> String {
    let gap = match labels {
        Labels::Zh if h > 0 && h + 1 < dragon.handle_count() => "  ",
        _ => " ",
    };
    format!("{}{gap}(m/s)", name(dragon, labels, h))
}

/// Column header of a sample: "0 s", "-100 s", "0.5 s".
fn time_label(t: f64) -> String {
    format!("{t} s")
}

/// `x` rounded to `decimals` (or unchanged for `None`). A value too large
/// for the scaling to be exact is left as it is.
fn rounded(x: f64, decimals: Option<u8>) -> f64 {
    match decimals {
        Some(d) => {
            let scale = 10f64.powi(i32::from(d));
            let r = (x * scale).round() / scale;
            if r.is_finite() {
                r
            } else {
                x
            }
        }
        None => x,
    }
}

/// A new workbook with the fixed creation time and the fast zip level.
fn workbook() -> Result<Workbook, XlsxError> {
    let mut wb = Workbook::new();
    let (y, m, d) = CREATED;
    let created = ExcelDateTime::from_ymd(y, m, d)?;
    wb.set_properties(&DocProperties::new().set_creation_datetime(&created));
    wb.set_zip_compression_level(ZIP_LEVEL);
    Ok(wb)
}

/// The six-decimal display format.
fn number_format() -> Format {
    Format::new().set_num_format("0.000000")
}

/// One sheet of a trajectory workbook: a header of times, a label per row
/// and a number per (row, sample), given by `value(sample, row)`.
///
/// The rows are written last row first. The worksheet keeps its cells in a
/// `BTreeMap` of rows and looks the row up again for every cell; a row
/// written before all those already there is found at the front of each
/// node instead of at its end. On question 1's positions sheet (135,000
/// cells) that fills the sheet in 11.4–12.1 ms instead of 13.5–15.6 ms
/// (medians of 9, four runs at real-time priority, load 5), and the save
/// takes 0.3–0.9 ms longer. The saved bytes are the same: the workbook
/// writes the cells and numbers the strings in row order whatever the
/// order they were written in (`tests/xlsx_templates.rs` and the contest
/// files' bytes check it).
fn sample_sheet(
    name: &str,
    report: &Report,
    labels: &[String],
    decimals: Option<u8>,
    value: impl Fn(&ChainState, usize) -> f64,
) -> Result<Worksheet, XlsxError> {
    let mut ws = Worksheet::new();
    ws.set_name(name)?;
    let num = number_format();
    for (c, st) in report.states.iter().enumerate() {
        let col = c as ColNum + 1;
        ws.set_column_format(col, &num)?;
        ws.write_string(0, col, time_label(st.t))?;
    }
    for (r, label) in labels.iter().enumerate().rev() {
        let row = r as u32 + 1;
        ws.write_string(row, 0, label)?;
        for (c, st) in report.states.iter().enumerate() {
            ws.write_number(row, c as ColNum + 1, rounded(value(st, r), decimals))?;
        }
    }
    ws.set_column_width(0, 22)?;
    Ok(ws)
}

/// One of the two sheets of a trajectory workbook.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum TrajectorySheet {
    /// `positions` (`位置`): an x and a y row per handle (m).
    Positions,
    /// `speeds` (`速度`): a row per handle (m/s).
    Speeds,
}

/// The sheet `which` of the trajectory workbook, filled. Storing the cells
/// is most of a sheet's cost, so the two sheets can be filled on two
/// threads and then saved by [`sheets_workbook`].
pub(super) fn trajectory_sheet(
    report: &Report,
    labels: Labels,
    which: TrajectorySheet,
) -> Result<Worksheet, XlsxError> {
    let dragon = &report.dragon;
    let decimals = report.outputs.xlsx_decimals;
    let n = dragon.handle_count();
    match which {
        TrajectorySheet::Positions => {
            let name = match labels {
                Labels::En => "positions",
                Labels::Zh => "位置",
            };
            let rows: Vec<String> = (0..n)
                .flat_map(|h| {
                    [
                        position_label(dragon, labels, h, "x"),
                        position_label(dragon, labels, h, "y"),
                    ]
                })
                .collect();
            sample_sheet(name, report, &rows, decimals, |st, r| {
                let p = st.position[r / 2];
                if r % 2 == 0 {
                    p.x
                } else {
                    p.y
                }
            })
        }
        TrajectorySheet::Speeds => {
            let name = match labels {
                Labels::En => "speeds",
                Labels::Zh => "速度",
            };
            let rows: Vec<String> = (0..n).map(|h| speed_label(dragon, labels, h)).collect();
            sample_sheet(name, report, &rows, decimals, |st, r| st.speed[r])
        }
    }
}

/// Bytes of the saved container for each cell, a little more than the
/// 10.5 measured on question 1's workbook (2.12 MB for 202,000 cells at
/// six decimals, deflate level 1), so that the buffer is reserved once
/// instead of grown and copied a dozen times.
const SAVED_BYTES_PER_CELL: usize = 12;

/// What every workbook holds besides its cells (styles, theme, strings,
/// zip headers), reserved on top (bytes).
const SAVED_BYTES_FIXED: usize = 64 * 1024;

/// The trajectory workbook of its two filled sheets, as xlsx bytes, and
/// the workbook itself, still holding every cell: the same bytes however
/// the sheets were filled (the workbook numbers its strings and formats in
/// sheet order when it saves). Freeing 200,000 cells takes milliseconds,
/// so the caller decides when and where (see `files.rs`).
pub(super) fn sheets_workbook(
    report: &Report,
    positions: Worksheet,
    speeds: Worksheet,
) -> Result<(Vec<u8>, Workbook), XlsxError> {
    // An x, a y and a speed per handle and sample.
    let cells = 3 * report.dragon.handle_count() * report.states.len();
    let mut wb = workbook()?;
    wb.push_worksheet(positions);
    wb.push_worksheet(speeds);
    let mut bytes = Vec::with_capacity(SAVED_BYTES_FIXED + SAVED_BYTES_PER_CELL * cells);
    wb.save_to_writer(&mut bytes)?;
    Ok((bytes, wb))
}

/// The positions-and-speeds workbook of a trajectory, as xlsx bytes (its
/// two sheets filled side by side).
pub fn trajectory_workbook(report: &Report, labels: Labels) -> Result<Vec<u8>, XlsxError> {
    let (positions, speeds) = rayon::join(
        || trajectory_sheet(report, labels, TrajectorySheet::Positions),
        || trajectory_sheet(report, labels, TrajectorySheet::Speeds),
    );
    Ok(sheets_workbook(report, positions?, speeds?)?.0)
}

/// The one-sheet workbook of all handles at one instant (`result2`), its
/// numbers rounded to `decimals`.
pub fn contact_workbook(
    dragon: &DragonSpec,
    state: &ChainState,
    labels: Labels,
    decimals: Option<u8>,
) -> Result<Vec<u8>, XlsxError> {
    let mut wb = workbook()?;
    let heads = match labels {
        Labels::En => ["x (m)", "y (m)", "speed (m/s)"],
        Labels::Zh => ["横坐标x (m)", "纵坐标y (m)", "速度 (m/s)"],
    };
    let ws = wb.add_worksheet();
    let num = number_format();
    for (c, h) in heads.iter().enumerate() {
        ws.set_column_format(c as ColNum + 1, &num)?;
        ws.write_string(0, c as ColNum + 1, *h)?;
    }
    for h in 0..state.len() {
        let r = 1 + h as u32;
        ws.write_string(r, 0, name(dragon, labels, h))?;
        ws.write_number(r, 1, rounded(state.position[h].x, decimals))?;
        ws.write_number(r, 2, rounded(state.position[h].y, decimals))?;
        ws.write_number(r, 3, rounded(state.speed[h], decimals))?;
    }
    ws.set_column_width(0, 16)?;
    wb.save_to_buffer()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_keeps_six_decimals_and_leaves_full_precision_alone() {
        assert_eq!(rounded(5.799_208_7, Some(6)), 5.799_209);
        assert_eq!(rounded(-4.084_887_4, Some(6)), -4.084_887);
        assert_eq!(rounded(1.0 / 3.0, None), 1.0 / 3.0);
        // Too large to scale: unchanged rather than infinite.
        assert_eq!(rounded(1e300, Some(12)), 1e300);
    }

    #[test]
    fn speed_labels_have_the_templates_spaces() {
        let d = DragonSpec::contest();
        assert_eq!(speed_label(&d, Labels::Zh, 0), "龙头 (m/s)");
        assert_eq!(speed_label(&d, Labels::Zh, 1), "第1节龙身  (m/s)");
        assert_eq!(speed_label(&d, Labels::Zh, 222), "龙尾  (m/s)");
        assert_eq!(speed_label(&d, Labels::Zh, 223), "龙尾（后） (m/s)");
        assert_eq!(speed_label(&d, Labels::En, 1), "body 1 (m/s)");
    }
}
