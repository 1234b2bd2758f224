//! The sweep figure: each of a sweep's figures against the swept value, one
//! panel per figure (first contact time, smallest separation, peak speed).

use super::figure::{draw_err, draw_mesh, render, Figure, ImageFormat, PlotError};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One panel: a name with its unit and the (swept value, figure) points;
/// points that are not finite (no contact, say) are left out.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepSeries {
    /// Axis label, e.g. "first contact (s)".
    pub label: String,
    /// (swept value, figure) points.
    pub points: Vec<(f64, f64)>,
}

struct SweepFigure<'a> {
    x_label: &'a str,
    series: &'a [SweepSeries],
}

/// Each series against the swept value `x_label`, stacked panels sharing
/// the x axis, as SVG or PNG bytes of `size` (px).
pub fn sweep_plot(
    x_label: &str,
    series: &[SweepSeries],
    format: ImageFormat,
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    if !series
        .iter()
        .any(|s| s.points.iter().any(|p| p.0.is_finite() && p.1.is_finite()))
    {
        return Err(PlotError::Empty("a sweep without finite figures"));
    }
    render(&SweepFigure { x_label, series }, format, size)
}

impl Figure for SweepFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let panels = root.split_evenly((self.series.len().max(1), 1));
        for (panel, s) in panels.iter().zip(self.series) {
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .collect();
            if pts.is_empty() {
                continue;
            }
            let (x0, x1) = pts
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.0), b.max(p.0)));
            let (y0, y1) = pts
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.1), b.max(p.1)));
            let pad = |a: f64, b: f64| {
                if b > a {
                    (a - 0.05 * (b - a), b + 0.05 * (b - a))
                } else {
                    (a - 1.0, b + 1.0)
                }
            };
            let ((x0, x1), (y0, y1)) = (pad(x0, x1), pad(y0, y1));
            let mut chart = ChartBuilder::on(panel)
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(80)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(draw_err)?;
            draw_mesh(&mut chart, self.x_label, s.label.as_str())?;
            let c = RGBColor(0, 114, 178);
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
                .map_err(draw_err)?;
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))
                .map_err(draw_err)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_panel_per_figure_with_its_points() {
        let series = [
            SweepSeries {
                label: "first contact (s)".into(),
                points: vec![(0.4, 1.0), (0.5, 2.0), (0.6, f64::NAN)],
            },
            SweepSeries {
                label: "peak speed (m/s)".into(),
                points: vec![(0.4, 1.0), (0.5, 1.0), (0.6, 1.0)],
            },
        ];
        let svg = String::from_utf8(sweep_plot("path.pitch", &series, ImageFormat::Svg, (600, 600)).unwrap()).unwrap();
        assert!(svg.contains("first contact (s)") && svg.contains("peak speed (m/s)"));
        assert_eq!(svg.matches("<circle").count(), 5, "two points, then three");
        assert!(sweep_plot("x", &[], ImageFormat::Svg, (600, 600)).is_err());
    }
}
