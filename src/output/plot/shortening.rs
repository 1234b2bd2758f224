//! Question 4's shortening study as a chart: the S-curve's length against
//! its entry radius, one line per radius ratio, candidates the dragon can
//! follow without a collision filled, the others crossed.

use super::figure::{draw_err, draw_legend, draw_mesh, render, Figure, ImageFormat, PlotError};
use super::lines::LINE_COLOURS;
use super::study::ShorteningPoint;
use plotters::coord::Shift;
use plotters::prelude::*;

struct ShorteningFigure<'a> {
    points: &'a [ShorteningPoint],
}

/// The candidates' lengths (m) against entry radius (m), as SVG or PNG bytes
/// of `size` (px).
pub fn shortening_plot(
    points: &[ShorteningPoint],
    format: ImageFormat,
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    if !points
        .iter()
        .any(|p| p.entry_radius.is_finite() && p.length.is_finite())
    {
        return Err(PlotError::Empty("a shortening study without finite candidates"));
    }
    render(&ShorteningFigure { points }, format, size)
}

impl Figure for ShorteningFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let pts: Vec<&ShorteningPoint> = self
            .points
            .iter()
            .filter(|p| p.entry_radius.is_finite() && p.length.is_finite())
            .collect();
        let span = |f: fn(&ShorteningPoint) -> f64| {
            pts.iter()
                .map(|p| f(p))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
        };
        let (x0, x1) = span(|p| p.entry_radius);
        let (y0, y1) = span(|p| p.length);
        let pad = |a: f64, b: f64| {
            let d = (b - a).max(1e-3);
            (a - 0.08 * d, b + 0.08 * d)
        };
        let ((x0, x1), (y0, y1)) = (pad(x0, x1), pad(y0, y1));
        let area = root
            .titled("Question 4: S-curve length against where it starts", ("sans-serif", 22))
            .map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(draw_err)?;
        draw_mesh(&mut chart, "entry radius (m)", "S-curve length (m)")?;
        let mut ratios: Vec<f64> = pts.iter().map(|p| p.ratio).collect();
        ratios.sort_by(f64::total_cmp);
        ratios.dedup();
        for (i, &k) in ratios.iter().enumerate() {
            let c = LINE_COLOURS[i % LINE_COLOURS.len()];
            let mut line: Vec<&ShorteningPoint> = pts.iter().copied().filter(|p| p.ratio == k).collect();
            line.sort_by(|a, b| a.entry_radius.total_cmp(&b.entry_radius));
            // Lines of equal length lie on each other: offset each ratio's
            // markers slightly in x so all stay visible.
            let dx = (i as f64 - (ratios.len() as f64 - 1.0) / 2.0) * 0.012 * (x1 - x0);
            chart
                .draw_series(std::iter::once(PathElement::new(
                    line.iter().map(|p| (p.entry_radius + dx, p.length)).collect::<Vec<_>>(),
                    c.stroke_width(1),
                )))
                .map_err(draw_err)?
                .label(format!("ratio R1/R2 = {k}"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
            for p in &line {
                let at = (p.entry_radius + dx, p.length);
                if p.feasible {
                    chart
                        .draw_series(std::iter::once(Circle::new(at, 6, c.filled())))
                        .map_err(draw_err)?;
                } else {
                    chart
                        .draw_series(std::iter::once(Cross::new(at, 6, c.stroke_width(2))))
                        .map_err(draw_err)?;
                }
            }
        }
        let (px, py) = chart.backend_coord(&(x0, y1));
        root.draw(&Text::new(
            "filled: the dragon follows it without a collision; crossed: it cannot",
            (px + 10, py + 10),
            ("sans-serif", 15).into_font().color(&BLACK),
        ))
        .map_err(draw_err)?;
        draw_legend(&mut chart, SeriesLabelPosition::LowerRight)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_per_ratio_with_feasible_and_infeasible_candidates() {
        let mut points = Vec::new();
        for k in [1.0, 2.0] {
            for r in [3.0, 3.5, 4.0, 4.5] {
                points.push(ShorteningPoint {
                    ratio: k,
                    entry_radius: r,
                    length: 3.0 * r,
                    feasible: r > 3.2 || k == 1.0,
                });
            }
        }
        let svg = String::from_utf8(shortening_plot(&points, ImageFormat::Svg, (800, 600)).unwrap()).unwrap();
        assert!(svg.contains("ratio R1/R2 = 1") && svg.contains("ratio R1/R2 = 2"));
        assert_eq!(svg.matches("<circle").count(), 7, "seven candidates feasible");
        assert!(shortening_plot(&[], ImageFormat::Svg, (800, 600)).is_err());
    }
}
