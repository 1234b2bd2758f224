//! Question 5 from the engine: the largest ratio of any handle's speed to
//! the head's over a passage, read from rapier's body velocities, and the
//! head-speed limit it gives.
//!
//! Handle speeds are proportional to the head's (the chain's geometry fixes
//! every ratio), so the limit is `speed_limit / max ratio`. After every
//! engine step each handle's speed is the magnitude of its board's velocity
//! at the hole (`ChainWorld::handle_motion`); a handle whose ratio peaks
//! between steps is refined by the parabola through its three samples
//! around the peak (the step is 1/120 s, the peak's width seconds, so the
//! parabola's own error is far below the engine's).

use super::{EngineError, EngineModel};
use crate::units::{MeterPerSecond, Second};

/// The largest speed ratio the engine saw.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct SpeedRatioPeak {
    /// Largest handle speed over the head speed.
    pub ratio: f64,
    /// The handle (0 = the head's front handle).
    pub handle: usize,
    /// When (s), refined between steps.
    pub time: Second,
    /// `speed_limit / ratio`: the head speed (m/s) at which that handle
    /// just reaches the limit.
    pub max_head_speed: MeterPerSecond,
}

impl SpeedRatioPeak {
    /// Keeps the ratio `r` of handle `i` at time `t` (s) if it is the largest yet.
    fn consider(&mut self, r: f64, i: usize, t: Second) {
        if r > self.ratio {
            *self = Self {
                ratio: r,
                handle: i,
                time: t,
                max_head_speed: 0.0,
            };
        }
    }
}

impl EngineModel<'_> {
    /// Steps at the nominal length until `t_end` (s), watching every
    /// handle's speed; returns the largest ratio to the head speed and the
    /// head-speed limit for `speed_limit` (m/s).
    pub fn speed_ratio_peak(
        &mut self,
        t_end: Second,
        speed_limit: MeterPerSecond,
    ) -> Result<SpeedRatioPeak, EngineError> {
        if !t_end.is_finite() {
            return Err(EngineError::NonFiniteTime { requested: t_end });
        }
        let head_speed = self.head_speed();
        let n = self.cw.handle_count();
        // Each handle's last two samples (t, ratio).
        let mut last: Vec<[(Second, f64); 2]> = vec![[(f64::NAN, f64::NAN); 2]; n];
        let mut best = SpeedRatioPeak::default();
        // Whole steps of at most 1/step_hz, the last one ending at t_end.
        let t0 = self.time();
        let count = ((t_end - t0) * self.settings().step_hz - 1e-9).ceil().max(0.0) as u64;
        for j in 1..=count {
            let t_next = if j == count {
                t_end
            } else {
                t0 + (t_end - t0) * j as f64 / count as f64
            };
            self.advance_to(t_next)?;
            let t = self.time();
            for (i, hist) in last.iter_mut().enumerate() {
                let (_, v) = self.cw.handle_motion(i);
                let r = v.norm() / head_speed;
                let [(t0, r0), (t1, r1)] = *hist;
                best.consider(r, i, t);
                // A local maximum at the middle sample: refine by the parabola.
                if r1 >= r0 && r1 >= r && r1 > 0.0 {
                    if let Some((tp, rp)) = parabola_peak((t0, r0), (t1, r1), (t, r)) {
                        best.consider(rp, i, tp);
                    }
                }
                *hist = [(t1, r1), (t, r)];
            }
        }
        best.max_head_speed = speed_limit / best.ratio;
        Ok(best)
    }
}

/// Vertex of the parabola through three samples, when they bracket a
/// maximum (the middle one highest) at distinct times.
fn parabola_peak(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> Option<(f64, f64)> {
    let (h1, h2) = (b.0 - a.0, c.0 - b.0);
    if !(h1 > 0.0 && h2 > 0.0) {
        return None;
    }
    let (d1, d2) = ((b.1 - a.1) / h1, (c.1 - b.1) / h2);
    let curvature = (d2 - d1) / (0.5 * (h1 + h2));
    if curvature.is_nan() || curvature >= 0.0 {
        return None;
    }
    // Slope at b from the parabola, then the vertex.
    let slope_b = (d1 * h2 + d2 * h1) / (h1 + h2);
    let dt = -slope_b / curvature;
    Some((b.0 + dt, b.1 + 0.5 * slope_b * dt))
}

#[cfg(test)]
mod test {
    use super::parabola_peak;

    #[test]
    fn the_parabola_finds_the_vertex_of_a_quadratic() {
        let f = |t: f64| 2.0 - 3.0 * (t - 0.37) * (t - 0.37);
        let (t, r) = parabola_peak((0.3, f(0.3)), (0.4, f(0.4)), (0.55, f(0.55))).expect("a peak");
        assert!((t - 0.37).abs() < 1e-12 && (r - 2.0).abs() < 1e-12, "{t} {r}");
        assert!(parabola_peak((0.0, 0.0), (1.0, 1.0), (2.0, 2.0)).is_none());
    }
}
