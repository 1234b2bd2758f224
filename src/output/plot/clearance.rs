//! Question 3's picture: the smallest clearance between non-neighbour
//! boards over the whole coil-in against the pitch, the scan's points, the
//! root (the minimum pitch) marked and the feasible side shaded.

use super::figure::{draw_err, draw_legend, draw_mesh, render, Figure, ImageFormat, PlotError};
use crate::units::Meter;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Fill of the feasible side (light green).
const FEASIBLE: RGBColor = RGBColor(220, 240, 220);
/// The scan's line and points (blue).
const SCAN: RGBColor = RGBColor(0, 114, 178);
/// The root (red).
const ROOT: RGBColor = RGBColor(213, 94, 0);

struct ClearanceFigure<'a> {
    scan: &'a [(Meter, Meter)],
    root: Meter,
}

/// The clearance (m) against pitch (m) of `scan`, with `root`, as SVG or PNG
/// bytes of `size` (px). Points that are not finite are left out.
pub fn clearance_plot(
    scan: &[(Meter, Meter)],
    root: Meter,
    format: ImageFormat,
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    if !scan.iter().any(|p| p.0.is_finite() && p.1.is_finite()) {
        return Err(PlotError::Empty("a clearance scan without finite points"));
    }
    render(&ClearanceFigure { scan, root }, format, size)
}

impl Figure for ClearanceFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let pts: Vec<(f64, f64)> = self
            .scan
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        let fold = |f: fn(&(f64, f64)) -> f64| {
            pts.iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
        };
        let (x0, x1) = fold(|p| p.0);
        let (y0, y1) = fold(|p| p.1);
        let (y0, y1) = (y0.min(0.0), y1.max(0.0));
        let pad = |a: f64, b: f64| {
            let d = (b - a).max(1e-6);
            (a - 0.05 * d, b + 0.05 * d)
        };
        let ((x0, x1), (y0, y1)) = (pad(x0, x1), pad(y0, y1));
        let area = root
            .titled(
                "Question 3: smallest clearance over the coil-in against pitch",
                ("sans-serif", 22),
            )
            .map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(75)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(draw_err)?;
        if self.root.is_finite() {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(self.root.max(x0), y0), (x1, y1)],
                    FEASIBLE.filled(),
                )))
                .map_err(draw_err)?
                .label("collision-free pitches")
                .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], FEASIBLE.filled()));
        }
        draw_mesh(&mut chart, "pitch (m)", "smallest gap between boards (m)")?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(x0, 0.0), (x1, 0.0)],
                BLACK.stroke_width(1),
            )))
            .map_err(draw_err)?;
        chart
            .draw_series(LineSeries::new(pts.iter().copied(), SCAN.stroke_width(2)))
            .map_err(draw_err)?
            .label("scan")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], SCAN.stroke_width(2)));
        chart
            .draw_series(pts.iter().map(|&p| Circle::new(p, 4, SCAN.filled())))
            .map_err(draw_err)?;
        if self.root.is_finite() {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(self.root, y0), (self.root, y1)],
                    ROOT.stroke_width(2),
                )))
                .map_err(draw_err)?
                .label(format!("minimum pitch {:.9} m", self.root))
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], ROOT.stroke_width(2)));
            chart
                .draw_series(std::iter::once(Circle::new((self.root, 0.0), 6, ROOT.filled())))
                .map_err(draw_err)?;
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scan_the_root_and_the_feasible_side_are_drawn() {
        let scan: Vec<(f64, f64)> = (0..26)
            .map(|i| {
                let p = 0.30 + 0.01 * f64::from(i);
                (p, p - 0.45)
            })
            .collect();
        let svg = String::from_utf8(clearance_plot(&scan, 0.45, ImageFormat::Svg, (800, 600)).unwrap()).unwrap();
        assert!(svg.contains("minimum pitch 0.450000000 m"));
        assert!(svg.contains("collision-free pitches"));
        assert!(svg.contains("#DCF0DC"), "the feasible side is shaded");
        assert!(
            svg.matches("<circle").count() > 26,
            "a dot per scanned pitch and the root"
        );
        assert!(clearance_plot(&[(f64::NAN, 1.0)], 0.4, ImageFormat::Svg, (800, 600)).is_err());
    }
}
