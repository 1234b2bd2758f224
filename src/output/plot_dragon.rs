//! The dragon at one instant: every board as its rectangle, the path behind
//! it, the handles as dots, the head board and handle highlighted, and an
//! optional pair of boards (say, the first two to touch) in red. Both axes
//! have the same scale, so the picture is the dragon's true shape.

use super::plot::{draw_err, equal_aspect, render, short_number, Figure, ImageFormat, PlotError};
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use crate::path::Path;
use crate::units::Meter;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Fill of an ordinary board (light wood).
const BOARD_FILL: RGBColor = RGBColor(232, 200, 150);
/// Outline of every board (dark brown).
const BOARD_EDGE: RGBColor = RGBColor(110, 70, 30);
/// Fill of the head board (orange).
const HEAD_FILL: RGBColor = RGBColor(255, 140, 0);
/// Fill of a highlighted board: pure red, `#FF0000` in an SVG.
pub const HIGHLIGHT_FILL: RGBColor = RGBColor(255, 0, 0);
/// Colour of the path line (light blue-grey).
const PATH_COLOUR: RGBColor = RGBColor(150, 170, 200);

/// What to draw: one state of a dragon.
#[derive(Clone, Copy, Debug)]
pub struct DragonPicture<'a> {
    /// The boards.
    pub dragon: &'a DragonSpec,
    /// All handles at one instant.
    pub state: &'a ChainState,
    /// The path, drawn behind the dragon over the arc length it covers plus
    /// a margin; `None` draws no path.
    pub path: Option<&'a dyn Path>,
    /// Two boards (0-based indices) drawn in red, e.g. a colliding pair.
    pub highlight: Option<(usize, usize)>,
    /// Title; the time is appended ("…, t = 412.473838 s"). `None` gives
    /// "Bench dragon".
    pub title: Option<&'a str>,
}

impl<'a> DragonPicture<'a> {
    /// A picture of `state` with no path, no highlight and the default title.
    pub fn new(dragon: &'a DragonSpec, state: &'a ChainState) -> Self {
        Self {
            dragon,
            state,
            path: None,
            highlight: None,
            title: None,
        }
    }
}

/// The dragon at one instant as SVG or PNG bytes of `size` (px). Boards are
/// the only filled polygons of the SVG, one `<polygon>` each; highlighted
/// boards are filled [`HIGHLIGHT_FILL`].
pub fn dragon_picture(
    picture: &DragonPicture<'_>,
    format: ImageFormat,
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    let n = picture.dragon.board_count();
    if picture.state.len() != n + 1 {
        return Err(PlotError::HandleCount {
            got: picture.state.len(),
            expected: n + 1,
        });
    }
    if n == 0 {
        return Err(PlotError::Empty("a dragon without boards"));
    }
    if let Some((a, b)) = picture.highlight {
        for board in [a, b] {
            if board >= n {
                return Err(PlotError::NoSuchBoard { board, count: n });
            }
        }
    }
    render(picture, format, size)
}

/// Path samples over the arc length the dragon covers plus a margin of a
/// tenth of that span (at least 5 m), within the path's own domain.
fn path_polyline(path: &dyn Path, state: &ChainState) -> Vec<(f64, f64)> {
    path_around(path, state.s.iter().copied(), 8000)
}

/// Path samples every 5 cm (coarser if that needs more than `max_steps`
/// steps) over the arc lengths `s` (m) span, plus a tenth of that span (at
/// least 5 m) either side, within the path's own domain. Shared by the
/// pictures and the animation page.
pub(crate) fn path_around(path: &dyn Path, s: impl Iterator<Item = f64>, max_steps: usize) -> Vec<(f64, f64)> {
    let (lo, hi) = s
        .filter(|s| s.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| (a.min(s), b.max(s)));
    if !lo.is_finite() || !hi.is_finite() {
        return Vec::new();
    }
    let margin: Meter = (0.1 * (hi - lo)).max(5.0);
    let (s_min, s_max) = path.s_range();
    let (a, b) = ((lo - margin).max(s_min), (hi + margin).min(s_max));
    if !(a.is_finite() && b.is_finite() && b > a) {
        return Vec::new();
    }
    let steps = (((b - a) / 0.05).ceil() as usize).clamp(2, max_steps);
    (0..=steps)
        .map(|i| path.point(a + (b - a) * i as f64 / steps as f64))
        .filter(|p| p.x.is_finite() && p.y.is_finite())
        .map(|p| (p.x, p.y))
        .collect()
}

impl Figure for DragonPicture<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let n = self.dragon.board_count();
        let boards: Vec<[(f64, f64); 4]> = (0..n)
            .map(|k| self.state.board(self.dragon, k).corners().map(|p| (p.x, p.y)))
            .collect();
        let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for &(x, y) in boards.iter().flatten() {
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
        if !(x0.is_finite() && x1.is_finite() && y0.is_finite() && y1.is_finite()) {
            return Err(PlotError::Empty("a state without finite handle positions"));
        }
        let pad = 0.04 * (x1 - x0).max(y1 - y0).max(1.0);
        let title = format!(
            "{}, t = {} s",
            self.title.unwrap_or("Bench dragon"),
            format_time(self.state.t)
        );
        let area = root.titled(&title, ("sans-serif", 24)).map_err(draw_err)?;
        let (margin, x_area, y_area) = (15u32, 45u32, 60u32);
        let (w, h) = area.dim_in_pixel();
        let plot_px = (
            w.saturating_sub(2 * margin + y_area),
            h.saturating_sub(2 * margin + x_area),
        );
        let ((xa, xb), (ya, yb)) = equal_aspect((x0 - pad, x1 + pad), (y0 - pad, y1 + pad), plot_px);
        let mut chart = ChartBuilder::on(&area)
            .margin(margin)
            .x_label_area_size(x_area)
            .y_label_area_size(y_area)
            .build_cartesian_2d(xa..xb, ya..yb)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .light_line_style(RGBColor(238, 238, 238))
            .bold_line_style(RGBColor(215, 215, 215))
            .x_desc("x (m)")
            .y_desc("y (m)")
            .x_label_formatter(&|v| short_number(*v))
            .y_label_formatter(&|v| short_number(*v))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(draw_err)?;

        if let Some(path) = self.path {
            let line = path_polyline(path, self.state);
            chart
                .draw_series(std::iter::once(PathElement::new(line, PATH_COLOUR.stroke_width(1))))
                .map_err(draw_err)?;
        }

        // Tail first, so the head lies on top; highlighted boards last.
        let red = |k: usize| self.highlight.is_some_and(|(a, b)| k == a || k == b);
        let order = (1..n)
            .rev()
            .filter(|&k| !red(k))
            .chain(std::iter::once(0).filter(|&k| !red(k)));
        let order: Vec<usize> = order.chain((0..n).filter(|&k| red(k))).collect();
        for k in order {
            let fill = if red(k) {
                HIGHLIGHT_FILL
            } else if k == 0 {
                HEAD_FILL
            } else {
                BOARD_FILL
            };
            let c = boards[k];
            chart
                .draw_series(std::iter::once(Polygon::new(c.to_vec(), fill.filled())))
                .map_err(draw_err)?;
            let outline = vec![c[0], c[1], c[2], c[3], c[0]];
            chart
                .draw_series(std::iter::once(PathElement::new(outline, BOARD_EDGE.stroke_width(1))))
                .map_err(draw_err)?;
        }

        let handles = self
            .state
            .position
            .iter()
            .skip(1)
            .map(|p| Circle::new((p.x, p.y), 2, BLACK.filled()));
        chart.draw_series(handles).map_err(draw_err)?;
        let head = self.state.position[0];
        chart
            .draw_series([
                Circle::new((head.x, head.y), 6, HEAD_FILL.filled()),
                Circle::new((head.x, head.y), 6, BLACK.stroke_width(2)),
            ])
            .map_err(draw_err)?;

        if let Some((a, b)) = self.highlight {
            let note = format!("boards {} and {} (1-based) in red", a + 1, b + 1);
            let (px, py) = chart.backend_coord(&(xa, yb));
            root.draw(&Text::new(
                note,
                (px + 8, py + 8),
                ("sans-serif", 16).into_font().color(&HIGHLIGHT_FILL),
            ))
            .map_err(draw_err)?;
        }
        Ok(())
    }
}

/// Time for a title: whole seconds plainly, else to the microsecond.
fn format_time(t: f64) -> String {
    if t.fract() == 0.0 && t.abs() < 1e9 {
        format!("{t:.0}")
    } else {
        format!("{t:.6}")
    }
}

#[cfg(test)]
mod tests {
    use super::super::plot::test_support::{count_tag, png_size, polygons, small_dragon, straight_state};
    use super::*;

    fn straight(n: usize) -> (DragonSpec, ChainState) {
        let dragon = small_dragon(n);
        let st = straight_state(&dragon, 0.0, 0.0);
        (dragon, st)
    }

    #[test]
    fn every_board_is_one_polygon_of_the_svg() {
        let (dragon, st) = straight(12);
        let svg = dragon_picture(&DragonPicture::new(&dragon, &st), ImageFormat::Svg, (800, 600)).unwrap();
        let svg = String::from_utf8(svg).unwrap();
        assert_eq!(count_tag(&svg, "polygon"), 12);
        assert_eq!(
            count_tag(&svg, "circle"),
            13 + 1,
            "a dot per handle, the head's drawn twice"
        );
        assert!(svg.contains("t = 0 s"), "the title holds the time");
        assert!(!svg.contains("#FF0000"), "nothing is red without a highlight");
    }

    #[test]
    fn the_highlighted_pair_is_filled_red() {
        let (dragon, st) = straight(12);
        let pic = DragonPicture {
            highlight: Some((0, 8)),
            ..DragonPicture::new(&dragon, &st)
        };
        let svg = String::from_utf8(dragon_picture(&pic, ImageFormat::Svg, (800, 600)).unwrap()).unwrap();
        let red = polygons(&svg).iter().filter(|p| p.contains("fill=\"#FF0000\"")).count();
        assert_eq!(red, 2);
    }

    #[test]
    fn a_png_has_the_asked_size() {
        let (dragon, st) = straight(5);
        let png = dragon_picture(&DragonPicture::new(&dragon, &st), ImageFormat::Png, (640, 480)).unwrap();
        assert_eq!(png_size(&png), Some((640, 480)));
    }

    #[test]
    fn a_board_beyond_the_dragon_is_refused() {
        let (dragon, st) = straight(5);
        let pic = DragonPicture {
            highlight: Some((0, 5)),
            ..DragonPicture::new(&dragon, &st)
        };
        assert!(matches!(
            dragon_picture(&pic, ImageFormat::Svg, (400, 400)),
            Err(PlotError::NoSuchBoard { board: 5, count: 5 })
        ));
    }
}
