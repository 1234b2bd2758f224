//! A field of every handle against time as a heat map (time across,
//! handle index up, colour = value) with a colour bar: the speeds, and the
//! carriers' forces (on a logarithmic scale, since they span decades).
//!
//! Colours are quantised to [`LEVELS`] steps of the viridis map, and the
//! cells of one handle that fall in the same step at consecutive samples are
//! merged into one rectangle: a smooth speed field becomes a few thousand
//! rectangles, not one per sample and handle, which keeps an SVG small.

use super::figure::{draw_err, render, short_number, Figure, ImageFormat, PlotError};
use crate::output::Report;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Colour steps of the map and the bar.
pub const LEVELS: usize = 64;

/// Viridis (matplotlib's default map) at nine evenly spaced stops.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];

/// The viridis colour at `u` in [0, 1] (clamped), linearly between stops.
pub(crate) fn viridis(u: f64) -> RGBColor {
    let x = u.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - i as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The step (0..LEVELS) of speed `v` on `[lo, hi]`.
fn level(v: f64, lo: f64, hi: f64) -> usize {
    let u = ((v - lo) / (hi - lo)).clamp(0.0, 1.0);
    ((u * LEVELS as f64) as usize).min(LEVELS - 1)
}

/// Colour of step `k`: the map at the step's middle.
fn level_colour(k: usize) -> RGBColor {
    viridis((k as f64 + 0.5) / LEVELS as f64)
}

struct SpeedMap {
    /// Sample times (s), increasing.
    times: Vec<f64>,
    /// The value of every handle at every sample.
    values: Vec<Vec<f64>>,
    lo: f64,
    hi: f64,
    /// What the picture shows, with its unit; the samples' spacing is added.
    what: &'static str,
    /// Colour bar labels are 10^value (a logarithmic map).
    log: bool,
}

/// Speed (m/s) of every handle at every sample of `report` as a heat map
/// with a colour bar, as SVG or PNG bytes of `size` (px). The colour range
/// is the smallest to the largest speed of the report.
pub fn speed_heatmap(report: &Report, format: ImageFormat, size: (u32, u32)) -> Result<Vec<u8>, PlotError> {
    if report.states.is_empty() {
        return Err(PlotError::Empty("a report without samples"));
    }
    let count = report.dragon.handle_count();
    if let Some(st) = report.states.iter().find(|st| st.len() != count) {
        return Err(PlotError::HandleCount {
            got: st.len(),
            expected: count,
        });
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in report.states.iter().flat_map(|st| &st.speed).filter(|v| v.is_finite()) {
        (lo, hi) = (lo.min(*v), hi.max(*v));
    }
    if !lo.is_finite() {
        return Err(PlotError::Empty("no finite speed"));
    }
    if hi - lo < 1e-9 {
        (lo, hi) = (lo - 0.5e-3, hi + 0.5e-3);
    }
    let map = SpeedMap {
        times: report.states.iter().map(|st| st.t).collect(),
        values: report.states.iter().map(|st| st.speed.clone()).collect(),
        lo,
        hi,
        what: "Handle speeds (m/s)",
        log: false,
    };
    render(&map, format, size)
}

/// The force (N) every carrier applies to the dragon at every record of
/// `report.loads`, |F| on a logarithmic colour scale (forces below a
/// millionth of the largest are drawn at that floor). At an instant with
/// two records (a curvature jump) the one after the jump is drawn.
pub fn force_heatmap(report: &Report, format: ImageFormat, size: (u32, u32)) -> Result<Vec<u8>, PlotError> {
    let mut records: Vec<&crate::chain::CarrierLoads> = Vec::with_capacity(report.loads.len());
    for l in &report.loads {
        match records.last_mut() {
            Some(last) if last.t == l.t => *last = l,
            _ => records.push(l),
        }
    }
    if records.is_empty() {
        return Err(PlotError::Empty("a report without loads"));
    }
    let peak = records
        .iter()
        .flat_map(|l| l.force.iter().map(|f| f.norm()))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    if peak <= 0.0 {
        return Err(PlotError::Empty("no force above zero"));
    }
    let floor = peak * 1e-6;
    let values: Vec<Vec<f64>> = records
        .iter()
        .map(|l| l.force.iter().map(|f| f.norm().max(floor).log10()).collect())
        .collect();
    let (lo, hi) = values
        .iter()
        .flatten()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    let (lo, hi) = if hi - lo < 1e-9 { (lo - 0.5, hi + 0.5) } else { (lo, hi) };
    let map = SpeedMap {
        times: records.iter().map(|l| l.t).collect(),
        values,
        lo,
        hi,
        what: "Carrier force |F| (N, log scale)",
        log: true,
    };
    render(&map, format, size)
}

/// Cell edges in time: halfway between samples, half a spacing beyond the
/// ends (1 s for a single sample).
fn time_edges(times: &[f64]) -> Vec<f64> {
    if times.len() == 1 {
        return vec![times[0] - 0.5, times[0] + 0.5];
    }
    let mut e = Vec::with_capacity(times.len() + 1);
    e.push(times[0] - 0.5 * (times[1] - times[0]));
    e.extend(times.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    let n = times.len();
    e.push(times[n - 1] + 0.5 * (times[n - 1] - times[n - 2]));
    e
}

impl Figure for SpeedMap {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let values = &self.values;
        let handles = values.iter().map(Vec::len).min().unwrap_or(0);
        let times = &self.times;
        let edges = time_edges(times);
        // Each cell is one sample's speed: a peak narrower than the samples'
        // spacing is not drawn, and the picture says so.
        let title = if times.len() > 1 {
            format!(
                "{} at the table's samples, every {} s: narrower peaks are not shown",
                self.what,
                short_number((times[times.len() - 1] - times[0]) / (times.len() - 1) as f64)
            )
        } else {
            format!("{} at one sample", self.what)
        };
        let area = root.titled(&title, ("sans-serif", 20)).map_err(draw_err)?;
        let (w, _) = area.dim_in_pixel();
        let (main, bar) = area.split_horizontally(w.saturating_sub(120));
        let mut chart = ChartBuilder::on(&main)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(edges[0]..edges[edges.len() - 1], -0.5..handles as f64 - 0.5)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("t (s)")
            .y_desc("handle (0 = head)")
            .x_label_formatter(&|v| short_number(*v))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(draw_err)?;
        let mut cells = Vec::new();
        for h in 0..handles {
            let mut j = 0;
            while j < values.len() {
                let k = level(values[j][h], self.lo, self.hi);
                let mut end = j + 1;
                while end < values.len() && level(values[end][h], self.lo, self.hi) == k {
                    end += 1;
                }
                let y = h as f64;
                cells.push(Rectangle::new(
                    [(edges[j], y - 0.5), (edges[end], y + 0.5)],
                    level_colour(k).filled(),
                ));
                j = end;
            }
        }
        chart.draw_series(cells).map_err(draw_err)?;

        let mut scale = ChartBuilder::on(&bar)
            .margin_top(15)
            .margin_bottom(15 + 45)
            .margin_left(10)
            .right_y_label_area_size(70)
            .build_cartesian_2d(0.0..1.0, self.lo..self.hi)
            .map_err(draw_err)?;
        scale
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_label_formatter(&|v| {
                if self.log {
                    short_number(10f64.powf(*v))
                } else {
                    format!("{v:.4}")
                }
            })
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(draw_err)?;
        let step = (self.hi - self.lo) / LEVELS as f64;
        scale
            .draw_series((0..LEVELS).map(|k| {
                let v = self.lo + k as f64 * step;
                Rectangle::new([(0.0, v), (1.0, v + step)], level_colour(k).filled())
            }))
            .map_err(draw_err)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::figure::test_support::{count_tag, png_size, straight_report};
    use super::*;

    #[test]
    fn viridis_runs_from_purple_to_yellow() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(2.0), viridis(1.0));
    }

    #[test]
    fn cells_of_equal_colour_merge_and_the_bar_has_every_level() {
        // Speeds are constant in time per handle: one cell per handle.
        let report = straight_report(6, 30);
        let svg = String::from_utf8(speed_heatmap(&report, ImageFormat::Svg, (900, 600)).unwrap()).unwrap();
        let handles = report.dragon.handle_count();
        let rects = count_tag(&svg, "rect");
        assert!(
            rects >= handles + LEVELS && rects <= handles + LEVELS + 4,
            "{rects} rectangles for {handles} handles and {LEVELS} levels"
        );
        let png = speed_heatmap(&report, ImageFormat::Png, (900, 600)).unwrap();
        assert_eq!(png_size(&png), Some((900, 600)));
    }

    #[test]
    fn time_edges_lie_halfway_between_samples() {
        assert_eq!(time_edges(&[0.0, 1.0, 3.0]), vec![-0.5, 0.5, 2.0, 4.0]);
        assert_eq!(time_edges(&[2.0]), vec![1.5, 2.5]);
    }
}
