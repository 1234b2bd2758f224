//! The turnaround designer's front as a chart: passage time against S-curve
//! length, every feasible design a dot coloured by its smallest clearance
//! (red: least, blue: most), the front (the best ratio per entry radius)
//! joined by a line, the contest's design and the optimum labelled.

use super::figure::{draw_err, draw_legend, draw_mesh, render, Figure, ImageFormat, PlotError};
use crate::output::DesignRow;
use plotters::coord::Shift;
use plotters::prelude::*;

struct FrontFigure<'a> {
    rows: &'a [DesignRow],
}

/// The designs' passage times (s) against S-curve length (m), as SVG or PNG
/// bytes of `size` (px); an error when no design has a passage time.
pub fn design_front_plot(rows: &[DesignRow], format: ImageFormat, size: (u32, u32)) -> Result<Vec<u8>, PlotError> {
    if !rows.iter().any(|r| drawn(r).is_some()) {
        return Err(PlotError::Empty("a turnaround design without a feasible design"));
    }
    render(&FrontFigure { rows }, format, size)
}

/// (length (m), passage time (s), smallest gap (m)) of a row that has them.
fn drawn(r: &DesignRow) -> Option<(f64, f64, f64)> {
    let d = &r.design;
    let (t, g) = (d.passage_time?, d.min_gap?);
    (d.length.is_finite() && t.is_finite() && g.is_finite()).then_some((d.length, t, g))
}

/// Red at the least gap, blue at the most.
fn gap_colour(g: f64, (lo, hi): (f64, f64)) -> RGBColor {
    let f = if hi > lo {
        ((g - lo) / (hi - lo)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    let mix = |a: f64, b: f64| (a + (b - a) * f).round() as u8;
    RGBColor(mix(213.0, 0.0), mix(94.0, 114.0), mix(0.0, 178.0))
}

impl Figure for FrontFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let pts: Vec<(&DesignRow, (f64, f64, f64))> = self.rows.iter().filter_map(|r| Some((r, drawn(r)?))).collect();
        let span = |f: fn(&(f64, f64, f64)) -> f64| {
            pts.iter()
                .map(|p| f(&p.1))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
        };
        let pad = |(a, b): (f64, f64)| {
            let d = (b - a).max(1e-3);
            (a - 0.08 * d, b + 0.08 * d)
        };
        let ((x0, x1), (y0, y1), gaps) = (pad(span(|p| p.0)), pad(span(|p| p.1)), span(|p| p.2));
        let area = root
            .titled(
                "Turnaround design: passage time against S-curve length",
                ("sans-serif", 22),
            )
            .map_err(draw_err)?;
        let mut chart = ChartBuilder::on(&area)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(draw_err)?;
        draw_mesh(&mut chart, "S-curve length (m)", "passage time (s)")?;
        let mut front: Vec<(f64, f64)> = pts
            .iter()
            .filter(|p| p.0.kind == "front")
            .map(|p| (p.1 .0, p.1 .1))
            .collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        if front.len() > 1 {
            let c = RGBColor(90, 90, 90);
            chart
                .draw_series(std::iter::once(PathElement::new(front, c.stroke_width(2))))
                .map_err(draw_err)?
                .label("front: the best ratio at each entry radius")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
        for (r, (l, t, g)) in &pts {
            let c = gap_colour(*g, gaps);
            let radius = if r.kind == "grid" { 4 } else { 6 };
            chart
                .draw_series(std::iter::once(Circle::new((*l, *t), radius, c.filled())))
                .map_err(draw_err)?;
            let label = match r.kind {
                "optimum" => format!("optimum: k = {:.3}, {t:.2} s", r.design.ratio),
                "contest" => format!("contest (k = 2): {t:.2} s"),
                _ => continue,
            };
            chart
                .draw_series(std::iter::once(Circle::new((*l, *t), 10, BLACK.stroke_width(2))))
                .map_err(draw_err)?;
            let (px, py) = chart.backend_coord(&(*l, *t));
            root.draw(&Text::new(
                label,
                (px - 220, py - 22),
                ("sans-serif", 15).into_font().color(&BLACK),
            ))
            .map_err(draw_err)?;
        }
        let (px, py) = chart.backend_coord(&(x0, y1));
        root.draw(&Text::new(
            format!(
                "dots: feasible designs, coloured by smallest clearance, red {:.3} m to blue {:.3} m; small: starting grid",
                gaps.0, gaps.1
            ),
            (px + 10, py + 10),
            ("sans-serif", 15).into_font().color(&BLACK),
        ))
        .map_err(draw_err)?;
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::DesignFigures;

    fn row(kind: &'static str, length: f64, time: Option<f64>) -> DesignRow {
        DesignRow {
            kind,
            design: DesignFigures {
                entry_radius: length / 3.0,
                ratio: 1.2,
                radii: [1.0, 1.0],
                length,
                passage: [-100.0, length + 100.0],
                passage_time: time,
                constant_speed_time: time,
                min_gap: time.map(|_| length / 50.0),
                min_gap_boards: Some((0, 14)),
                verdict: if time.is_some() { "feasible" } else { "collision" },
            },
        }
    }

    #[test]
    fn every_feasible_design_is_a_dot_and_the_two_named_designs_are_labelled() {
        let rows = [
            row("grid", 9.0, Some(180.0)),
            row("grid", 10.0, None),
            row("front", 11.0, Some(140.0)),
            row("front", 13.0, Some(125.0)),
            row("contest", 13.6, Some(171.0)),
            row("optimum", 13.6, Some(125.0)),
        ];
        let svg = String::from_utf8(design_front_plot(&rows, ImageFormat::Svg, (900, 600)).unwrap()).unwrap();
        // Five dots and two rings round the labelled designs.
        assert_eq!(svg.matches("<circle").count(), 7);
        assert!(svg.contains("optimum: k = 1.200") && svg.contains("contest (k = 2)"));
        assert!(design_front_plot(&rows[1..2], ImageFormat::Svg, (900, 600)).is_err());
    }
}
