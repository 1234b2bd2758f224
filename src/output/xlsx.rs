//! The contest's workbooks: `result1`/`result4` (positions and speeds
//! sheets, a column per sample) and `result2` (one sheet at the contact).
//!
//! Values are written at full precision and shown with six decimals.

use super::Report;
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use crate::scene::Labels;
use rust_xlsxwriter::{Format, Workbook, XlsxError};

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

/// Column header of a sample: "0 s", "-100 s", "0.5 s".
fn time_label(t: f64) -> String {
    format!("{t} s")
}

/// The positions-and-speeds workbook of a trajectory, as xlsx bytes.
pub fn trajectory_workbook(report: &Report, labels: Labels) -> Result<Vec<u8>, XlsxError> {
    let mut wb = Workbook::new();
    let num = Format::new().set_num_format("0.000000");
    let dragon = &report.dragon;
    let (pos_name, speed_name) = match labels {
        Labels::En => ("positions", "speeds"),
        Labels::Zh => ("位置", "速度"),
    };
    let n = dragon.handle_count();
    {
        let ws = wb.add_worksheet();
        ws.set_name(pos_name)?;
        for (c, st) in report.states.iter().enumerate() {
            ws.write_string(0, c as u16 + 1, time_label(st.t))?;
        }
        for h in 0..n {
            ws.write_string(1 + 2 * h as u32, 0, position_label(dragon, labels, h, "x"))?;
            ws.write_string(2 + 2 * h as u32, 0, position_label(dragon, labels, h, "y"))?;
        }
        for (c, st) in report.states.iter().enumerate() {
            for h in 0..n {
                ws.write_number_with_format(1 + 2 * h as u32, c as u16 + 1, st.position[h].x, &num)?;
                ws.write_number_with_format(2 + 2 * h as u32, c as u16 + 1, st.position[h].y, &num)?;
            }
        }
        ws.set_column_width(0, 22)?;
    }
    {
        let ws = wb.add_worksheet();
        ws.set_name(speed_name)?;
        for (c, st) in report.states.iter().enumerate() {
            ws.write_string(0, c as u16 + 1, time_label(st.t))?;
        }
        for h in 0..n {
            ws.write_string(1 + h as u32, 0, format!("{} (m/s)", name(dragon, labels, h)))?;
        }
        for (c, st) in report.states.iter().enumerate() {
            for h in 0..n {
                ws.write_number_with_format(1 + h as u32, c as u16 + 1, st.speed[h], &num)?;
            }
        }
        ws.set_column_width(0, 22)?;
    }
    wb.save_to_buffer()
}

/// The one-sheet workbook of all handles at one instant (`result2`).
pub fn contact_workbook(dragon: &DragonSpec, state: &ChainState, labels: Labels) -> Result<Vec<u8>, XlsxError> {
    let mut wb = Workbook::new();
    let num = Format::new().set_num_format("0.000000");
    let heads = match labels {
        Labels::En => ["x (m)", "y (m)", "speed (m/s)"],
        Labels::Zh => ["横坐标x (m)", "纵坐标y (m)", "速度 (m/s)"],
    };
    let ws = wb.add_worksheet();
    for (c, h) in heads.iter().enumerate() {
        ws.write_string(0, c as u16 + 1, *h)?;
    }
    for h in 0..state.len() {
        let r = 1 + h as u32;
        ws.write_string(r, 0, name(dragon, labels, h))?;
        ws.write_number_with_format(r, 1, state.position[h].x, &num)?;
        ws.write_number_with_format(r, 2, state.position[h].y, &num)?;
        ws.write_number_with_format(r, 3, state.speed[h], &num)?;
    }
    ws.set_column_width(0, 16)?;
    wb.save_to_buffer()
}
