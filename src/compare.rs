//! Lines up the two models' samples and measures how far apart they are.
//!
//! Both models are sampled at the same instants; for each instant and
//! handle the position error is the distance (m) between the two models'
//! handle positions and the speed error the difference of their speeds
//! (m/s).

use crate::chain::ChainState;
use crate::units::{Meter, MeterPerSecond, Second};

/// Errors of one handle at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComparisonRow {
    /// Time (s).
    pub t: Second,
    /// Handle index.
    pub handle: usize,
    /// Distance between the two models' positions (m).
    pub position_error: Meter,
    /// Engine speed minus analytic speed (m/s).
    pub speed_error: MeterPerSecond,
}

/// The comparison of two runs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Comparison {
    /// Every instant and handle.
    pub rows: Vec<ComparisonRow>,
    /// Per instant: (t, largest position error, largest |speed error|).
    pub per_time: Vec<(Second, Meter, MeterPerSecond)>,
    /// Largest position error (m).
    pub max_position_error: Meter,
    /// Root mean square of the position errors (m).
    pub rms_position_error: Meter,
    /// Largest |speed error| (m/s).
    pub max_speed_error: MeterPerSecond,
}

/// Compares `engine` against `analytic`, instant by instant (the shorter
/// list and the common handles bound what is compared).
pub fn compare_states(analytic: &[ChainState], engine: &[ChainState]) -> Comparison {
    let mut c = Comparison::default();
    let mut sum_sq = 0.0;
    for (a, e) in analytic.iter().zip(engine) {
        let (mut worst_p, mut worst_v) = (0.0f64, 0.0f64);
        for h in 0..a.len().min(e.len()) {
            let position_error = (a.position[h] - e.position[h]).norm();
            let speed_error = e.speed[h] - a.speed[h];
            sum_sq += position_error * position_error;
            worst_p = worst_p.max(position_error);
            worst_v = worst_v.max(speed_error.abs());
            c.rows.push(ComparisonRow {
                t: a.t,
                handle: h,
                position_error,
                speed_error,
            });
        }
        c.per_time.push((a.t, worst_p, worst_v));
        c.max_position_error = c.max_position_error.max(worst_p);
        c.max_speed_error = c.max_speed_error.max(worst_v);
    }
    if !c.rows.is_empty() {
        c.rms_position_error = (sum_sq / c.rows.len() as f64).sqrt();
    }
    c
}

/// `comparison.csv`: `t,handle,position_error,speed_error`.
pub fn comparison_csv(c: &Comparison) -> Result<Vec<u8>, csv::Error> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(["t", "handle", "position_error", "speed_error"])?;
    for r in &c.rows {
        w.write_record([
            format!("{}", r.t),
            r.handle.to_string(),
            format!("{:.6e}", r.position_error),
            format!("{:.6e}", r.speed_error),
        ])?;
    }
    w.into_inner().map_err(|e| e.into_error().into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point2;

    fn state(t: f64, xs: &[f64], speeds: &[f64]) -> ChainState {
        ChainState {
            t,
            q: vec![0.0; xs.len()],
            s: vec![0.0; xs.len()],
            position: xs.iter().map(|&x| Point2::new(x, 0.0)).collect(),
            tangent: vec![Default::default(); xs.len()],
            speed: speeds.to_vec(),
        }
    }

    #[test]
    fn errors_are_distances_and_speed_differences() {
        let a = [state(0.0, &[0.0, 1.0], &[1.0, 1.0])];
        let e = [state(0.0, &[0.0, 1.003], &[1.0, 0.998])];
        let c = compare_states(&a, &e);
        assert!((c.max_position_error - 0.003).abs() < 1e-12);
        assert!((c.max_speed_error - 0.002).abs() < 1e-12);
        assert!((c.rms_position_error - (0.003f64.powi(2) / 2.0).sqrt()).abs() < 1e-12);
    }
}
