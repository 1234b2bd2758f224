//! The dragon at one instant: every board as its rectangle, the path behind
//! it, the handles as dots, the head board and handle highlighted, and an
//! optional pair of boards (say, the first two to touch) in red. Both axes
//! have the same scale, so the picture is the dragon's true shape.

use super::figure::{draw_err, draw_legend, plane_chart, render, Chart, Figure, ImageFormat, PlotError};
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
    /// Geometry drawn over the dragon: circles and labelled points.
    pub marks: &'a [Mark],
    /// The part of the plane shown ((x₀, x₁), (y₀, y₁), m); `None` shows the
    /// whole dragon.
    pub view: Option<((f64, f64), (f64, f64))>,
}

/// Geometry drawn over the dragon.
#[derive(Clone, Debug, PartialEq)]
pub enum Mark {
    /// A whole circle (m), its label in the legend.
    Circle {
        /// Centre (m).
        centre: (f64, f64),
        /// Radius (m).
        radius: f64,
        /// Legend text.
        label: String,
    },
    /// A curve (m) drawn bold, its label in the legend.
    Curve {
        /// The curve's points (m).
        points: Vec<(f64, f64)>,
        /// Legend text.
        label: String,
    },
    /// A point (m) with its label beside it.
    Point {
        /// Where (m).
        at: (f64, f64),
        /// Text beside it.
        label: String,
    },
    /// Arrows (m), each from its start to its tip, one label in the legend
    /// for them all (e.g. the carriers' forces, `forces.rs`).
    Arrows {
        /// (start, tip) of each arrow (m).
        arrows: Vec<Arrow>,
        /// Legend text.
        label: String,
    },
}

/// Colours of the marks' circles, in turn.
const MARK_COLOURS: [RGBColor; 3] = [RGBColor(120, 120, 120), RGBColor(0, 114, 178), RGBColor(0, 158, 115)];

impl<'a> DragonPicture<'a> {
    /// A picture of `state` with no path, no highlight and the default title.
    pub fn new(dragon: &'a DragonSpec, state: &'a ChainState) -> Self {
        Self {
            dragon,
            state,
            path: None,
            highlight: None,
            title: None,
            marks: &[],
            view: None,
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

impl DragonPicture<'_> {
    /// Every board's corners, and the window (m) that holds them with a
    /// margin, or the view asked for.
    fn outlines_and_window(&self) -> Result<(Vec<Outline>, Window), PlotError> {
        let boards: Vec<Outline> = (0..self.dragon.board_count())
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
        let window = match self.view {
            Some(((a, b), (c, d))) if a < b && c < d && [a, b, c, d].iter().all(|v| v.is_finite()) => ((a, b), (c, d)),
            _ => ((x0 - pad, x1 + pad), (y0 - pad, y1 + pad)),
        };
        Ok((boards, window))
    }

    /// The boards, tail first so the head lies on top, highlighted ones last.
    fn draw_boards<DB: DrawingBackend>(
        &self,
        chart: &mut Chart<'_, DB>,
        boards: &[Outline],
        window: Window,
    ) -> Result<(), PlotError> {
        let n = boards.len();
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
            let mut outline = clip_convex(&boards[k], window);
            if outline.len() < 3 {
                continue;
            }
            chart
                .draw_series(std::iter::once(Polygon::new(outline.clone(), fill.filled())))
                .map_err(draw_err)?;
            outline.push(outline[0]);
            chart
                .draw_series(std::iter::once(PathElement::new(outline, BOARD_EDGE.stroke_width(1))))
                .map_err(draw_err)?;
        }
        Ok(())
    }

    /// The handles as dots, the head's front handle larger.
    fn draw_handles<DB: DrawingBackend>(&self, chart: &mut Chart<'_, DB>, window: Window) -> Result<(), PlotError> {
        let handles = self
            .state
            .position
            .iter()
            .skip(1)
            .filter(|p| inside((p.x, p.y), window))
            .map(|p| Circle::new((p.x, p.y), 2, BLACK.filled()));
        chart.draw_series(handles).map_err(draw_err)?;
        let head = self.state.position[0];
        if inside((head.x, head.y), window) {
            chart
                .draw_series([
                    Circle::new((head.x, head.y), 6, HEAD_FILL.filled()),
                    Circle::new((head.x, head.y), 6, BLACK.stroke_width(2)),
                ])
                .map_err(draw_err)?;
        }
        Ok(())
    }

    /// The marks (circles, curves with a legend entry; labelled points).
    /// Returns how many legend entries were made.
    fn draw_marks<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        chart: &mut Chart<'_, DB>,
        window: Window,
    ) -> Result<usize, PlotError> {
        let mut legend = 0;
        for mark in self.marks {
            let (points, width, label) = match mark {
                Mark::Circle { centre, radius, label } => {
                    let ring: Vec<(f64, f64)> = (0..=720)
                        .map(|i| {
                            let a = i as f64 * std::f64::consts::TAU / 720.0;
                            (centre.0 + radius * a.cos(), centre.1 + radius * a.sin())
                        })
                        .collect();
                    (ring, (1, 2), label)
                }
                Mark::Curve { points, label } => (points.clone(), (4, 4), label),
                Mark::Point { at, label } => {
                    if inside(*at, window) {
                        draw_point(root, chart, *at, label)?;
                    }
                    continue;
                }
                Mark::Arrows { arrows, label } => {
                    let colour = MARK_COLOURS[legend % MARK_COLOURS.len()];
                    legend += 1;
                    draw_arrows(chart, arrows, label, colour, window)?;
                    continue;
                }
            };
            let colour = MARK_COLOURS[legend % MARK_COLOURS.len()];
            legend += 1;
            for (i, run) in runs_inside(&points, window).into_iter().enumerate() {
                let drawn = chart
                    .draw_series(std::iter::once(PathElement::new(run, colour.stroke_width(width.0))))
                    .map_err(draw_err)?;
                if i == 0 {
                    drawn.label(label.as_str()).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(width.1))
                    });
                }
            }
        }
        Ok(legend)
    }
}

/// Arrows from `a` to `b` (those wholly inside `window`), the first with a
/// legend entry.
fn draw_arrows<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    arrows: &[Arrow],
    label: &str,
    colour: RGBColor,
    window: Window,
) -> Result<(), PlotError> {
    let mut labelled = false;
    for &(a, b) in arrows.iter().filter(|(a, b)| inside(*a, window) && inside(*b, window)) {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        // Head: two strokes a quarter of the shaft long, ±25° off it.
        let (c, s) = (25f64.to_radians().cos(), 25f64.to_radians().sin());
        let barb = |sign: f64| {
            (
                b.0 - 0.25 * (c * dx - sign * s * dy),
                b.1 - 0.25 * (sign * s * dx + c * dy),
            )
        };
        let drawn = chart
            .draw_series([
                PathElement::new(vec![a, b], colour.stroke_width(2)),
                PathElement::new(vec![barb(1.0), b, barb(-1.0)], colour.stroke_width(2)),
            ])
            .map_err(draw_err)?;
        if !labelled {
            labelled = true;
            let label = label.to_string();
            drawn
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
        }
    }
    Ok(())
}

/// A labelled point mark.
fn draw_point<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &mut Chart<'_, DB>,
    at: (f64, f64),
    label: &str,
) -> Result<(), PlotError> {
    chart
        .draw_series([
            Circle::new(at, 5, MARK_COLOURS[1].filled()),
            Circle::new(at, 5, BLACK.stroke_width(1)),
        ])
        .map_err(draw_err)?;
    let (px, py) = chart.backend_coord(&at);
    root.draw(&Text::new(
        label.to_string(),
        (px + 8, py - 18),
        ("sans-serif", 15).into_font().color(&BLACK),
    ))
    .map_err(draw_err)
}

impl Figure for DragonPicture<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let (boards, window) = self.outlines_and_window()?;
        let title = format!(
            "{}, t = {} s",
            self.title.unwrap_or("Bench dragon"),
            format_time(self.state.t)
        );
        let area = root.titled(&title, ("sans-serif", 24)).map_err(draw_err)?;
        // What is drawn is clipped to the chart, which plane_chart widens
        // to the pixels' aspect.
        let (mut chart, window) = plane_chart(&area, window.0, window.1)?;
        let ((xa, _), (_, yb)) = window;
        if let Some(path) = self.path {
            for run in runs_inside(&path_polyline(path, self.state), window) {
                chart
                    .draw_series(std::iter::once(PathElement::new(run, PATH_COLOUR.stroke_width(1))))
                    .map_err(draw_err)?;
            }
        }
        self.draw_boards(&mut chart, &boards, window)?;
        self.draw_handles(&mut chart, window)?;
        if self.draw_marks(root, &mut chart, window)? > 0 {
            draw_legend(&mut chart, SeriesLabelPosition::LowerRight)?;
        }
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

/// An arrow from its start to its tip (m).
type Arrow = ((f64, f64), (f64, f64));

/// A board's four corners (m).
type Outline = [(f64, f64); 4];

/// A window of the plane ((x₀, x₁), (y₀, y₁)) (m).
type Window = ((f64, f64), (f64, f64));

fn inside(p: (f64, f64), w: Window) -> bool {
    p.0 >= w.0 .0 && p.0 <= w.0 .1 && p.1 >= w.1 .0 && p.1 <= w.1 .1
}

/// The runs of a polyline whose points lie inside `w` (plotters does not
/// clip; a point outside would be drawn on the chart's edge).
fn runs_inside(line: &[(f64, f64)], w: Window) -> Vec<Vec<(f64, f64)>> {
    let mut runs = vec![Vec::new()];
    for &p in line {
        if inside(p, w) {
            runs.last_mut().expect("one run at least").push(p);
        } else if !runs.last().expect("one run at least").is_empty() {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| r.len() > 1);
    runs
}

/// A convex polygon clipped to `w` (Sutherland–Hodgman, one edge of the
/// window at a time); fewer than three points when nothing is inside.
fn clip_convex(polygon: &[(f64, f64)], w: Window) -> Vec<(f64, f64)> {
    let mut pts = polygon.to_vec();
    // Each edge as (axis, bound, keep the side above the bound).
    for (axis, bound, above) in [
        (0, w.0 .0, true),
        (0, w.0 .1, false),
        (1, w.1 .0, true),
        (1, w.1 .1, false),
    ] {
        let coord = |p: (f64, f64)| if axis == 0 { p.0 } else { p.1 };
        let keep = |p: (f64, f64)| if above { coord(p) >= bound } else { coord(p) <= bound };
        let mut out = Vec::with_capacity(pts.len() + 2);
        for i in 0..pts.len() {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            if keep(a) {
                out.push(a);
            }
            if keep(a) != keep(b) {
                let f = (bound - coord(a)) / (coord(b) - coord(a));
                out.push((a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
            }
        }
        pts = out;
        if pts.is_empty() {
            break;
        }
    }
    pts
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
    use super::super::figure::test_support::{count_tag, png_size, polygons, small_dragon, straight_state};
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
