//! Question 5's picture: every handle's speed over the turnaround passage at
//! the largest admissible head speed, the binding handle highlighted (its
//! curve sampled finely around the peak, so the peak touches the limit), the
//! limit drawn across.

use super::figure::{draw_err, draw_legend, draw_mesh, render, Chart, Figure, ImageFormat, PlotError};
use crate::units::{MeterPerSecond, Second};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Most points drawn for all handles together; beyond it the samples are
/// thinned evenly (the binding handle's fine curve is always drawn whole).
const MAX_POINTS: usize = 60_000;
/// Every handle (grey).
const OTHERS: RGBColor = RGBColor(170, 170, 170);
/// The binding handle (orange).
const PEAK: RGBColor = RGBColor(230, 120, 0);
/// The limit (red).
const LIMIT: RGBColor = RGBColor(213, 0, 0);

/// What the figure shows: every handle's speed over the passage at the
/// answer's head speed, and the binding handle's peak.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedRatios {
    /// Sample times (s) at the answer's head speed.
    pub times: Vec<Second>,
    /// Every handle's speed (m/s) at every sample: `speeds[k][h]`.
    pub speeds: Vec<Vec<MeterPerSecond>>,
    /// The binding handle.
    pub peak_handle: usize,
    /// The binding handle's curve, finely sampled around the peak, as
    /// (t (s), speed (m/s)).
    pub peak_curve: Vec<(Second, MeterPerSecond)>,
    /// The refined peak (t (s), speed (m/s)).
    pub peak: (Second, MeterPerSecond),
    /// The handle speed limit (m/s).
    pub limit: MeterPerSecond,
    /// The answer: the largest head speed (m/s), in the title.
    pub head_speed: MeterPerSecond,
}

struct RatioFigure<'a>(&'a SpeedRatios);

/// `data` as SVG or PNG bytes of `size` (px): every handle's speed in grey,
/// the binding one highlighted with its fine curve and peak, the limit
/// across, and a lower panel zoomed on the peak.
pub fn speed_ratio_plot(data: &SpeedRatios, format: ImageFormat, size: (u32, u32)) -> Result<Vec<u8>, PlotError> {
    if data.times.is_empty() || data.speeds.len() != data.times.len() {
        return Err(PlotError::Empty("speed samples that do not match their times"));
    }
    render(&RatioFigure(data), format, size)
}

/// Half-width (s) of the lower panel's window around the peak.
const ZOOM: Second = 6.0;

impl Figure for RatioFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let title = format!(
            "Question 5: handle speeds at the largest head speed, {:.7} m/s",
            self.0.head_speed
        );
        let area = root.titled(&title, ("sans-serif", 22)).map_err(draw_err)?;
        let (_, h) = area.dim_in_pixel();
        let (top, bottom) = area.split_vertically(h * 55 / 100);
        let (t0, t1) = (self.0.times[0], self.0.times[self.0.times.len() - 1]);
        self.panel(&top, (t0, t1), "time (s), 0 when the head starts the S-curve")?;
        let zoom = ((self.0.peak.0 - ZOOM).max(t0), (self.0.peak.0 + ZOOM).min(t1));
        self.panel(&bottom, zoom, "time (s), around the peak")?;
        Ok(())
    }
}

impl RatioFigure<'_> {
    /// One panel over the times `span` (s).
    fn panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        span: (Second, Second),
        x_desc: &str,
    ) -> Result<(), PlotError> {
        let (t0, t1) = (span.0, span.1.max(span.0 + 1e-9));
        let in_span = |t: f64| t >= t0 && t <= t1;
        let handles = self.0.speeds.iter().map(Vec::len).max().unwrap_or(0);
        let shown = self.0.times.iter().filter(|&&t| in_span(t)).count();
        let stride = (shown * handles).div_ceil(MAX_POINTS).max(1);
        let samples = || {
            self.0
                .times
                .iter()
                .zip(&self.0.speeds)
                .filter(|(&t, _)| in_span(t))
                .step_by(stride)
        };
        let finite = |v: &&f64| v.is_finite();
        let hi = samples()
            .flat_map(|(_, row)| row.iter())
            .chain(self.0.peak_curve.iter().filter(|p| in_span(p.0)).map(|p| &p.1))
            .filter(finite)
            .copied()
            .fold(self.0.limit, f64::max);
        let lo = samples()
            .flat_map(|(_, row)| row.iter())
            .filter(finite)
            .copied()
            .fold(f64::INFINITY, f64::min)
            .min(hi - 0.1);
        let pad = 0.05 * (hi - lo);
        let mut chart = ChartBuilder::on(area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad))
            .map_err(draw_err)?;
        draw_mesh(&mut chart, x_desc, "handle speed (m/s)")?;
        for h in (0..handles).filter(|&h| h != self.0.peak_handle) {
            let line: Vec<(f64, f64)> = samples()
                .filter_map(|(&t, row)| row.get(h).map(|&v| (t, v)))
                .filter(|p| p.1.is_finite())
                .collect();
            let drawn = chart
                .draw_series(std::iter::once(PathElement::new(line, OTHERS.stroke_width(1))))
                .map_err(draw_err)?;
            if h == usize::from(self.0.peak_handle == 0) {
                drawn
                    .label("every other handle")
                    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], OTHERS.stroke_width(2)));
            }
        }
        let line = self.binding_line(&in_span);
        chart
            .draw_series(std::iter::once(PathElement::new(line, PEAK.stroke_width(2))))
            .map_err(draw_err)?
            .label(format!("handle {} (binding)", self.0.peak_handle))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], PEAK.stroke_width(2)));
        self.draw_limit_and_peak(&mut chart, (t0, t1))?;
        draw_legend(&mut chart, SeriesLabelPosition::LowerRight)?;
        Ok(())
    }

    /// The binding handle's speed: the coarse samples outside the fine
    /// window, the fine curve inside it, within the span.
    fn binding_line(&self, in_span: &dyn Fn(f64) -> bool) -> Vec<(f64, f64)> {
        let (f0, f1) = match (self.0.peak_curve.first(), self.0.peak_curve.last()) {
            (Some(a), Some(b)) => (a.0, b.0),
            _ => (f64::INFINITY, f64::NEG_INFINITY),
        };
        let mut line: Vec<(f64, f64)> = self
            .0
            .times
            .iter()
            .zip(&self.0.speeds)
            .filter_map(|(&t, row)| row.get(self.0.peak_handle).map(|&v| (t, v)))
            .filter(|p| p.0 < f0 || p.0 > f1)
            .chain(self.0.peak_curve.iter().copied())
            .filter(|p| in_span(p.0) && p.1.is_finite())
            .collect();
        line.sort_by(|a, b| a.0.total_cmp(&b.0));
        line
    }

    /// The speed limit across the span (s) and the peak, when inside it.
    fn draw_limit_and_peak<DB: DrawingBackend>(
        &self,
        chart: &mut Chart<'_, DB>,
        (t0, t1): (Second, Second),
    ) -> Result<(), PlotError> {
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(t0, self.0.limit), (t1, self.0.limit)],
                LIMIT.stroke_width(1),
            )))
            .map_err(draw_err)?
            .label(format!("limit {} m/s", self.0.limit))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], LIMIT.stroke_width(2)));
        if self.0.peak.0 >= t0 && self.0.peak.0 <= t1 {
            chart
                .draw_series(std::iter::once(Circle::new(self.0.peak, 6, LIMIT.filled())))
                .map_err(draw_err)?
                .label(format!("peak {:.6} m/s at t = {:.5} s", self.0.peak.1, self.0.peak.0))
                .legend(|(x, y)| Circle::new((x + 10, y), 5, LIMIT.filled()));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_handle_the_binding_one_and_the_limit_are_drawn() {
        let times: Vec<f64> = (0..50).map(f64::from).collect();
        let speeds: Vec<Vec<f64>> = times
            .iter()
            .map(|&t| (0..5).map(|h| 1.0 + 0.1 * f64::from(h) * (t / 49.0)).collect())
            .collect();
        let data = SpeedRatios {
            times,
            speeds,
            peak_handle: 4,
            peak_curve: vec![(48.5, 1.38), (49.0, 1.4)],
            peak: (49.0, 1.4),
            limit: 2.0,
            head_speed: 1.25,
        };
        let svg = speed_ratio_plot(&data, ImageFormat::Svg, (800, 600)).unwrap();
        let svg = String::from_utf8(svg).unwrap();
        assert!(svg.contains("handle 4 (binding)"));
        assert!(svg.contains("limit 2 m/s"));
        assert!(svg.contains("peak 1.400000 m/s"));
        assert!(svg.contains("1.2500000 m/s"), "the head speed is in the title");
        let empty = SpeedRatios {
            times: Vec::new(),
            speeds: Vec::new(),
            peak_curve: Vec::new(),
            ..data
        };
        assert!(speed_ratio_plot(&empty, ImageFormat::Svg, (800, 600)).is_err());
    }
}
