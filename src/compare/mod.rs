//! Lines up the two models' samples and measures how far apart they are.
//!
//! Both models are sampled at the same instants; for each instant and
//! handle the position error is the distance (m) between the two models'
//! handle positions and the speed error the difference of their speeds
//! (m/s). [`locate`] says where on the path the largest of each occurred:
//! the time, the handle, its arc length and the path's curvature there, so
//! that an error can be told apart as a curvature jump, an arc or a line.

mod loads;

pub use self::loads::{compare_loads, LoadComparison};
use crate::chain::ChainState;
use crate::path::Path;
use crate::units::{Meter, MeterPerSecond, PerMeter, Second};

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
    /// The row of the largest position error (`None` when nothing was compared).
    pub worst_position: Option<ComparisonRow>,
    /// The row of the largest |speed error|.
    pub worst_speed: Option<ComparisonRow>,
}

/// Where on the path an error occurred.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ErrorSite {
    /// Time (s).
    pub t: Second,
    /// Handle index (0 = the head's front handle).
    pub handle: usize,
    /// The error there (m for positions, m/s for speeds).
    pub error: f64,
    /// Arc length of the handle on the path (m), from the analytic state.
    pub s: Meter,
    /// Signed curvature of the path there (1/m; 0 on a line).
    pub curvature: PerMeter,
    /// Largest |curvature change| (1/m) between path samples 5 cm apart
    /// within ±1.65 m of arc (one board's handle spacing) around the handle:
    /// the size of a curvature jump near a joint of two pieces, about
    /// 0.05 m·|dκ/ds| on a smooth stretch.
    pub curvature_jump_nearby: PerMeter,
}

/// Where `row` (an error of `error`) lies on `path`, reading the handle's
/// arc length from the analytic state at the same instant.
pub fn locate(path: &dyn Path, analytic: &[ChainState], row: &ComparisonRow, error: f64) -> Option<ErrorSite> {
    let st = analytic.iter().find(|a| a.t == row.t)?;
    let s = *st.s.get(row.handle)?;
    let k = path.curvature(s);
    let (lo, hi) = path.s_range();
    // Sample the curvature at 5 cm steps over ±1.65 m; keep the largest step between neighbours.
    let ks: Vec<f64> = (-33..=33)
        .map(|j| path.curvature((s + 0.05 * f64::from(j)).clamp(lo, hi)))
        .collect();
    let jump = ks.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
    Some(ErrorSite {
        t: row.t,
        handle: row.handle,
        error,
        s,
        curvature: k,
        curvature_jump_nearby: jump,
    })
}

/// The states of `analytic` and `engine` at the instants both hold (times
/// within 1e-9 s), in `analytic`'s order: what [`compare_states`] compares.
pub fn common_states(analytic: &[ChainState], engine: &[ChainState]) -> (Vec<ChainState>, Vec<ChainState>) {
    common_pairs(analytic, engine)
        .into_iter()
        .map(|(i, j)| (analytic[i].clone(), engine[j].clone()))
        .unzip()
}

/// The indices `(i, j)` of the states of `analytic` and `engine` at the
/// instants both hold (times within 1e-9 s), in `analytic`'s order: each
/// analytic state paired with the first engine state within 1e-9 s of it.
/// Both lists sorted by time (as every run's are) are merged in one pass;
/// otherwise each analytic state looks through all of `engine`.
pub fn common_pairs(analytic: &[ChainState], engine: &[ChainState]) -> Vec<(usize, usize)> {
    const SAME: f64 = 1e-9;
    let sorted = |v: &[ChainState]| v.windows(2).all(|w| w[0].t <= w[1].t);
    if !(sorted(analytic) && sorted(engine)) {
        return analytic
            .iter()
            .enumerate()
            .filter_map(|(i, a)| engine.iter().position(|e| (e.t - a.t).abs() < SAME).map(|j| (i, j)))
            .collect();
    }
    let mut j = 0;
    analytic
        .iter()
        .enumerate()
        .filter_map(|(i, a)| {
            // Engine states at least SAME before `a` match no later state.
            while j < engine.len() && a.t - engine[j].t >= SAME {
                j += 1;
            }
            let e = engine.get(j)?;
            ((e.t - a.t).abs() < SAME).then_some((i, j))
        })
        .collect()
}

/// Compares `engine` against `analytic`, instant by instant (the shorter
/// list and the common handles bound what is compared).
pub fn compare_states(analytic: &[ChainState], engine: &[ChainState]) -> Comparison {
    compare_pairs(analytic.iter().zip(engine), true)
}

/// Compares each pair (analytic, engine) of states at one instant; with
/// `keep_rows` false the comparison holds no [`Comparison::rows`] (every
/// instant × handle), only its figures, worst rows and `per_time`.
pub fn compare_pairs<'s>(pairs: impl Iterator<Item = (&'s ChainState, &'s ChainState)>, keep_rows: bool) -> Comparison {
    let mut c = Comparison::default();
    let mut sum_sq = 0.0;
    let mut count = 0usize;
    for (a, e) in pairs {
        let (mut worst_p, mut worst_v) = (0.0f64, 0.0f64);
        for h in 0..a.len().min(e.len()) {
            let position_error = (a.position[h] - e.position[h]).norm();
            let speed_error = e.speed[h] - a.speed[h];
            sum_sq += position_error * position_error;
            count += 1;
            worst_p = worst_p.max(position_error);
            worst_v = worst_v.max(speed_error.abs());
            let row = ComparisonRow {
                t: a.t,
                handle: h,
                position_error,
                speed_error,
            };
            if c.worst_position.is_none_or(|w| position_error > w.position_error) {
                c.worst_position = Some(row);
            }
            if c.worst_speed.is_none_or(|w| speed_error.abs() > w.speed_error.abs()) {
                c.worst_speed = Some(row);
            }
            if keep_rows {
                c.rows.push(row);
            }
        }
        c.per_time.push((a.t, worst_p, worst_v));
        c.max_position_error = c.max_position_error.max(worst_p);
        c.max_speed_error = c.max_speed_error.max(worst_v);
    }
    if count > 0 {
        c.rms_position_error = (sum_sq / count as f64).sqrt();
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

    /// The one-pass merge pairs the same states as looking each one up:
    /// missing instants on either side, times within 1e-9 s, a repeated
    /// engine time (the first is taken), and unsorted lists.
    #[test]
    fn the_merge_pairs_what_a_lookup_pairs() {
        let st = |t: f64, x: f64| state(t, &[x], &[1.0]);
        let lookup = |a: &[ChainState], e: &[ChainState]| -> Vec<(f64, f64)> {
            a.iter()
                .filter_map(|a| {
                    e.iter()
                        .find(|e| (e.t - a.t).abs() < 1e-9)
                        .map(|e| (a.t, e.position[0].x))
                })
                .collect()
        };
        let pairs = |(a, e): (Vec<ChainState>, Vec<ChainState>)| -> Vec<(f64, f64)> {
            a.iter().zip(&e).map(|(a, e)| (a.t, e.position[0].x)).collect()
        };
        let analytic = [st(0.0, 0.0), st(1.0, 0.0), st(2.0, 0.0), st(3.0, 0.0), st(5.0, 0.0)];
        let engine = [
            st(-1.0, 9.0),
            st(1.0 + 5e-10, 1.0),
            st(2.0 - 5e-10, 2.0),
            st(2.0, 2.5),
            st(4.0, 4.0),
            st(5.0 + 2e-9, 5.0),
        ];
        let merged = pairs(common_states(&analytic, &engine));
        assert_eq!(merged, lookup(&analytic, &engine));
        assert_eq!(merged, vec![(1.0, 1.0), (2.0, 2.0)]);
        let mut shuffled = engine.to_vec();
        shuffled.reverse();
        assert_eq!(pairs(common_states(&analytic, &shuffled)), lookup(&analytic, &shuffled));
        assert!(common_states(&analytic, &[]).0.is_empty());
    }

    #[test]
    fn errors_are_distances_and_speed_differences() {
        let a = [state(0.0, &[0.0, 1.0], &[1.0, 1.0])];
        let e = [state(0.0, &[0.0, 1.003], &[1.0, 0.998])];
        let c = compare_states(&a, &e);
        assert!((c.max_position_error - 0.003).abs() < 1e-12);
        assert!((c.max_speed_error - 0.002).abs() < 1e-12);
        assert!((c.rms_position_error - (0.003f64.powi(2) / 2.0).sqrt()).abs() < 1e-12);
        assert_eq!(c.worst_position.map(|r| r.handle), Some(1));
        assert_eq!(c.worst_speed.map(|r| r.handle), Some(1));
    }

    #[test]
    fn an_error_is_located_by_arc_length_and_curvature() {
        let path = crate::path::serpentine(8.0, 2, 10.0).expect("path");
        // The lead-in ends at the first arc's start; read s there off the path.
        let (s0, _) = path.s_range();
        let joint = s0 + 10.0;
        let mut a = state(0.0, &[0.0, 0.0], &[1.0, 1.0]);
        a.s = vec![joint + 2.0, joint - 0.5];
        let row = ComparisonRow {
            t: 0.0,
            handle: 1,
            position_error: 1e-3,
            speed_error: 0.0,
        };
        let site = locate(&path, &[a.clone()], &row, 1e-3).expect("site");
        assert_eq!((site.handle, site.s), (1, joint - 0.5));
        assert!(site.curvature.abs() < 1e-12, "on the lead-in line: {}", site.curvature);
        assert!(
            (site.curvature_jump_nearby - 1.0 / 8.0).abs() < 1e-9,
            "0.5 m before the first arc"
        );
        let on_arc = ComparisonRow { handle: 0, ..row };
        let site = locate(&path, &[a], &on_arc, 1e-3).expect("site");
        assert!((site.curvature.abs() - 1.0 / 8.0).abs() < 1e-9);
    }
}
