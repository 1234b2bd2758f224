//! `trajectory.csv`: one row per sample and handle, `t,handle,x,y,speed`.

use super::Report;

/// The tidy trajectory table as bytes: seconds, handle index, metres, m/s,
/// with 12 decimals (at least 10 significant digits for anything above 1 mm).
pub fn trajectory_csv(report: &Report) -> Result<Vec<u8>, csv::Error> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(["t", "handle", "x", "y", "speed"])?;
    for st in &report.states {
        let t = format!("{}", st.t);
        for h in 0..st.len() {
            w.write_record([
                t.as_str(),
                &h.to_string(),
                &format!("{:.12}", st.position[h].x),
                &format!("{:.12}", st.position[h].y),
                &format!("{:.12}", st.speed[h]),
            ])?;
        }
    }
    w.into_inner().map_err(|e| e.into_error().into())
}
