//! Line figures: the x–y trajectories of chosen handles over a report's
//! samples, and the engine-against-analytic error curves on a log axis.

use super::figure::{draw_err, draw_legend, plane_chart, render, short_number, Figure, ImageFormat, PlotError};
use crate::output::Report;
use crate::units::Second;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Line colours, in order (a colour-blind-safe set, Okabe–Ito).
pub(crate) const LINE_COLOURS: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

fn colour(i: usize) -> RGBColor {
    LINE_COLOURS[i % LINE_COLOURS.len()]
}

struct Trajectories<'a> {
    report: &'a Report,
    handles: &'a [usize],
}

/// The x–y trajectories of `handles` (indices, 0 = head front) over every
/// sample of `report`, one line each with its start marked by a dot, on
/// equal axes, as SVG or PNG bytes of `size` (px).
pub fn trajectory_plot(
    report: &Report,
    handles: &[usize],
    format: ImageFormat,
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    if report.states.is_empty() {
        return Err(PlotError::Empty("a report without samples"));
    }
    if handles.is_empty() {
        return Err(PlotError::Empty("no handles chosen"));
    }
    let count = report.dragon.handle_count();
    if let Some(&handle) = handles.iter().find(|&&h| h >= count) {
        return Err(PlotError::NoSuchHandle { handle, count });
    }
    if let Some(st) = report.states.iter().find(|st| st.len() != count) {
        return Err(PlotError::HandleCount {
            got: st.len(),
            expected: count,
        });
    }
    render(&Trajectories { report, handles }, format, size)
}

impl Figure for Trajectories<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let lines: Vec<Vec<(f64, f64)>> = self
            .handles
            .iter()
            .map(|&h| {
                self.report
                    .states
                    .iter()
                    .map(|st| (st.position[h].x, st.position[h].y))
                    .collect()
            })
            .collect();
        let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for &(x, y) in lines.iter().flatten() {
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
        let pad = 0.04 * (x1 - x0).max(y1 - y0).max(1.0);
        let (t_first, t_last) = (
            self.report.states[0].t,
            self.report.states[self.report.states.len() - 1].t,
        );
        let title = format!(
            "Handle trajectories, t = {} .. {} s",
            short_number(t_first),
            short_number(t_last)
        );
        let area = root.titled(&title, ("sans-serif", 24)).map_err(draw_err)?;
        let (mut chart, _) = plane_chart(&area, (x0 - pad, x1 + pad), (y0 - pad, y1 + pad))?;
        for (i, (line, &h)) in lines.into_iter().zip(self.handles).enumerate() {
            let c = colour(i);
            let start = line[0];
            chart
                .draw_series(std::iter::once(PathElement::new(line, c.stroke_width(2))))
                .map_err(draw_err)?
                .label(self.report.dragon.handle_name_en(h))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
            chart
                .draw_series(std::iter::once(Circle::new(start, 4, c.filled())))
                .map_err(draw_err)?;
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        Ok(())
    }
}

struct ErrorCurves<'a> {
    position: &'a [(Second, f64)],
    speed: &'a [(Second, f64)],
}

/// The largest position error (m) and speed error (m/s) of one model
/// against another at each time (s), on a logarithmic y axis, as SVG or PNG
/// bytes of `size` (px). Points that are zero, negative or not finite
/// cannot stand on a log axis and are left out.
pub fn error_plot(
    position: &[(Second, f64)],
    speed: &[(Second, f64)],
    format: ImageFormat,
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    let drawable = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite() && p.1 > 0.0;
    if !position.iter().chain(speed).any(|p| drawable(&p)) {
        return Err(PlotError::Empty("no positive error to draw on a log axis"));
    }
    render(&ErrorCurves { position, speed }, format, size)
}

impl Figure for ErrorCurves<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let keep = |pts: &[(f64, f64)]| -> Vec<(f64, f64)> {
            pts.iter()
                .copied()
                .filter(|p| p.0.is_finite() && p.1.is_finite() && p.1 > 0.0)
                .collect()
        };
        let (pos, spd) = (keep(self.position), keep(self.speed));
        let all = pos.iter().chain(&spd);
        let (t0, t1) = all
            .clone()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.0), b.max(p.0)));
        let (e0, e1) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.1), b.max(p.1)));
        let (t0, t1) = if t1 > t0 { (t0, t1) } else { (t0 - 1.0, t1 + 1.0) };
        let (e0, e1) = (e0 / 2.0, e1 * 2.0);
        let mut chart = ChartBuilder::on(root)
            .caption("Engine against analytic model", ("sans-serif", 24))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(75)
            .build_cartesian_2d(t0..t1, (e0..e1).log_scale())
            .map_err(draw_err)?;
        // A log axis: its own ticks, not draw_mesh's.
        chart
            .configure_mesh()
            .light_line_style(RGBColor(238, 238, 238))
            .x_desc("t (s)")
            .y_desc("largest error over all handles")
            .x_label_formatter(&|v| short_number(*v))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(draw_err)?;
        for (i, (pts, label)) in [(pos, "position (m)"), (spd, "speed (m/s)")].into_iter().enumerate() {
            if pts.is_empty() {
                continue;
            }
            let c = colour(i);
            chart
                .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                .map_err(draw_err)?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(RGBColor(200, 200, 200))
            .label_font(("sans-serif", 14))
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(draw_err)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::figure::test_support::{count_tag, png_size, straight_report};
    use super::*;

    #[test]
    fn each_chosen_handle_gets_a_line_and_a_legend_entry() {
        let report = straight_report(6, 20);
        let svg = trajectory_plot(&report, &[0, 3, 6], ImageFormat::Svg, (800, 600)).unwrap();
        let svg = String::from_utf8(svg).unwrap();
        assert!(count_tag(&svg, "polyline") >= 6, "three lines and three legend marks");
        for name in ["head", "body 3", "tail (rear)"] {
            assert!(svg.contains(&format!("\n{name}\n</text>")), "legend entry {name}");
        }
        assert!(matches!(
            trajectory_plot(&report, &[7], ImageFormat::Svg, (800, 600)),
            Err(PlotError::NoSuchHandle { handle: 7, count: 7 })
        ));
    }

    #[test]
    fn error_curves_draw_both_series_on_a_log_axis() {
        let pos: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, 1e-9 * (1.0 + i as f64))).collect();
        let spd: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, 1e-7 * (1.0 + i as f64))).collect();
        let svg = String::from_utf8(error_plot(&pos, &spd, ImageFormat::Svg, (800, 500)).unwrap()).unwrap();
        assert!(count_tag(&svg, "polyline") >= 4, "two curves and two legend marks");
        assert!(svg.contains("position (m)") && svg.contains("speed (m/s)"));
        let png = error_plot(&pos, &spd, ImageFormat::Png, (700, 400)).unwrap();
        assert_eq!(png_size(&png), Some((700, 400)));
    }

    #[test]
    fn errors_that_are_all_zero_cannot_be_drawn_on_a_log_axis() {
        let zero = [(0.0, 0.0), (1.0, 0.0)];
        assert!(matches!(
            error_plot(&zero, &zero, ImageFormat::Svg, (400, 400)),
            Err(PlotError::Empty(_))
        ));
    }
}
