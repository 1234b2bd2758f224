//! Issue 16's picture: the fastest passage's head speed against the head's
//! arc length, over the velocity limit curve and the constant-speed answer,
//! and below it the binding handle along the passage (a second panel on the
//! same s axis, coloured where the acceleration limit holds the head).

use super::figure::{draw_err, draw_legend, draw_mesh, render, Figure, ImageFormat, PlotError};
use crate::units::{Meter, MeterPerSecond};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The profile (blue).
const PROFILE: RGBColor = RGBColor(21, 101, 192);
/// The limit curve (grey).
const LIMIT: RGBColor = RGBColor(150, 150, 150);
/// The constant speed (red).
const CONSTANT: RGBColor = RGBColor(213, 0, 0);
/// The binding handle (orange).
const BINDING: RGBColor = RGBColor(230, 120, 0);

/// What the figure shows.
#[derive(Clone, Debug, PartialEq)]
pub struct PassagePlot {
    /// (s (m), head speed (m/s), v_lim (m/s), binding handle, whether the
    /// acceleration limit holds the head from here) at every profile point.
    pub points: Vec<(Meter, MeterPerSecond, MeterPerSecond, usize, bool)>,
    /// The largest constant head speed (m/s).
    pub constant_speed: MeterPerSecond,
    /// The least passage time (s) and the constant-speed time (s), in the title.
    pub times: (f64, f64),
}

struct PassageFigure<'a>(&'a PassagePlot);

/// `data` as SVG or PNG bytes of `size` (px).
pub fn passage_plot(data: &PassagePlot, format: ImageFormat, size: (u32, u32)) -> Result<Vec<u8>, PlotError> {
    if data.points.len() < 2 {
        return Err(PlotError::Empty("a profile of fewer than two points"));
    }
    render(&PassageFigure(data), format, size)
}

impl Figure for PassageFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let d = self.0;
        let title = format!(
            "Fastest passage: {:.6} s, against {:.6} s at the constant {:.7} m/s",
            d.times.0, d.times.1, d.constant_speed
        );
        let area = root.titled(&title, ("sans-serif", 22)).map_err(draw_err)?;
        let (_, h) = area.dim_in_pixel();
        let (top, bottom) = area.split_vertically(h * 62 / 100);
        let s0 = d.points[0].0;
        let s1 = d.points[d.points.len() - 1].0.max(s0 + 1e-9);
        let v_hi = d
            .points
            .iter()
            .map(|p| p.2.max(p.1))
            .filter(|v| v.is_finite())
            .fold(d.constant_speed, f64::max);
        let mut chart = ChartBuilder::on(&top)
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(s0..s1, 0.0..(1.08 * v_hi))
            .map_err(draw_err)?;
        draw_mesh(&mut chart, "head arc length s (m)", "head speed (m/s)")?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                d.points.iter().map(|p| (p.0, p.2)).collect::<Vec<_>>(),
                LIMIT.stroke_width(1),
            )))
            .map_err(draw_err)?
            .label("limit curve: speed limit / largest ratio")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], LIMIT.stroke_width(2)));
        chart
            .draw_series(std::iter::once(PathElement::new(
                d.points.iter().map(|p| (p.0, p.1)).collect::<Vec<_>>(),
                PROFILE.stroke_width(2),
            )))
            .map_err(draw_err)?
            .label("fastest profile")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], PROFILE.stroke_width(2)));
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(s0, d.constant_speed), (s1, d.constant_speed)],
                CONSTANT.stroke_width(1),
            )))
            .map_err(draw_err)?
            .label(format!("constant speed {:.7} m/s", d.constant_speed))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], CONSTANT.stroke_width(2)));
        draw_legend(&mut chart, SeriesLabelPosition::LowerLeft)?;

        let h_hi = d.points.iter().map(|p| p.3).max().unwrap_or(0) as f64;
        let mut lower = ChartBuilder::on(&bottom)
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(s0..s1, -0.5..(h_hi + 1.5))
            .map_err(draw_err)?;
        draw_mesh(&mut lower, "head arc length s (m)", "binding handle (0 = head)")?;
        // Shade where the acceleration limit holds the head.
        lower
            .draw_series(
                d.points
                    .windows(2)
                    .filter(|w| w[0].4)
                    .map(|w| Rectangle::new([(w[0].0, -0.5), (w[1].0, h_hi + 1.5)], PROFILE.mix(0.15).filled())),
            )
            .map_err(draw_err)?;
        let mut steps = Vec::with_capacity(2 * d.points.len());
        for w in d.points.windows(2) {
            steps.push((w[0].0, w[0].3 as f64));
            steps.push((w[1].0, w[0].3 as f64));
        }
        lower
            .draw_series(std::iter::once(PathElement::new(steps, BINDING.stroke_width(2))))
            .map_err(draw_err)?
            .label("binding handle (shaded: acceleration limit binds)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BINDING.stroke_width(2)));
        draw_legend(&mut lower, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_profile_draws_as_svg_with_its_title() {
        let data = PassagePlot {
            points: vec![
                (0.0, 2.0, 2.0, 0, false),
                (1.0, 1.5, 1.5, 3, true),
                (2.0, 2.0, 2.0, 0, false),
            ],
            constant_speed: 1.5,
            times: (1.1, 1.3),
        };
        let svg = String::from_utf8(passage_plot(&data, ImageFormat::Svg, (800, 600)).unwrap()).unwrap();
        assert!(svg.contains("Fastest passage"));
        assert!(svg.contains("binding handle"));
    }

    #[test]
    fn a_profile_of_one_point_is_refused() {
        let data = PassagePlot {
            points: vec![(0.0, 2.0, 2.0, 0, false)],
            constant_speed: 1.5,
            times: (1.0, 1.0),
        };
        assert!(passage_plot(&data, ImageFormat::Svg, (800, 600)).is_err());
    }
}
