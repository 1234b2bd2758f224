//! What every figure shares: the output format, the errors, the embedded
//! font and the one place a figure meets a plotters backend.
//!
//! The figures themselves live next door (see the module list in
//! `plot/mod.rs`). Text is laid out with the DejaVu Sans font compiled into
//! the crate (`assets/DejaVuSans.ttf`), so no system font is needed.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};
use std::path::{Path as FsPath, PathBuf};
use std::sync::Once;

/// Default picture size (pixels): 1000 × 1000.
pub const DEFAULT_PICTURE_SIZE: (u32, u32) = (1000, 1000);

/// The font of every picture (DejaVu Sans 2.37, Bitstream Vera licence; see
/// `assets/README.md`).
static FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans.ttf");

/// The format of a picture (`svg` or `png` on the command line).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, clap::ValueEnum, serde::Serialize, serde::Deserialize)]
pub enum ImageFormat {
    /// Scalable vector graphics (UTF-8 text).
    Svg,
    /// Portable network graphics (8-bit RGB).
    Png,
}

impl ImageFormat {
    /// The format a file name asks for by its extension (`.svg` or `.png`,
    /// any case), or `None`.
    pub fn from_path(path: &FsPath) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "svg" => Some(Self::Svg),
            "png" => Some(Self::Png),
            _ => None,
        }
    }

    /// The usual file extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            Self::Svg => "svg",
            Self::Png => "png",
        }
    }
}

/// Why a picture could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The input holds nothing to draw.
    #[error("nothing to plot: {0}")]
    Empty(&'static str),
    /// A handle index beyond the dragon.
    #[error("handle {handle} does not exist: the dragon has {count} handles")]
    NoSuchHandle {
        /// The index asked for.
        handle: usize,
        /// Number of handles.
        count: usize,
    },
    /// A state whose handle count is not the dragon's.
    #[error("a state holds {got} handles but the dragon has {expected}")]
    HandleCount {
        /// Handles in the state.
        got: usize,
        /// Handles of the dragon.
        expected: usize,
    },
    /// A board index beyond the dragon.
    #[error("board {board} (0-based) does not exist: the dragon has {count} boards")]
    NoSuchBoard {
        /// The index asked for (0-based).
        board: usize,
        /// Number of boards.
        count: usize,
    },
    /// A picture size with a zero or a too small side.
    #[error("picture size {width} × {height} px is too small (at least 200 × 200)")]
    TooSmall {
        /// Width (px).
        width: u32,
        /// Height (px).
        height: u32,
    },
    /// The drawing library failed.
    #[error("drawing failed: {0}")]
    Draw(String),
    /// The PNG encoder's scratch file failed.
    #[error("{path}: {source}")]
    Io {
        /// The scratch file.
        path: PathBuf,
        /// The reason.
        source: std::io::Error,
    },
}

/// A drawing failure as a [`PlotError`].
pub(crate) fn draw_err<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// A figure that can draw itself on any plotters backend.
pub(crate) trait Figure {
    /// Draws the figure on `root`, which is already filled white.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError>;
}

/// Registers the embedded font as plotters' `sans-serif`, once.
fn ensure_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // The font is compiled in and known to parse; the test
        // `the_embedded_font_parses` guards it.
        let _ = register_font("sans-serif", FontStyle::Normal, FONT);
        let _ = register_font("sans-serif", FontStyle::Bold, FONT);
    });
}

/// Draws `figure` at `size` (px) in `format` and returns the file's bytes.
pub(crate) fn render(figure: &impl Figure, format: ImageFormat, size: (u32, u32)) -> Result<Vec<u8>, PlotError> {
    if size.0 < 200 || size.1 < 200 {
        return Err(PlotError::TooSmall {
            width: size.0,
            height: size.1,
        });
    }
    ensure_font();
    match format {
        ImageFormat::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
                root.fill(&WHITE).map_err(draw_err)?;
                figure.draw(&root)?;
                root.present().map_err(draw_err)?;
            }
            Ok(svg.into_bytes())
        }
        ImageFormat::Png => {
            // plotters encodes PNG only into a file; a scratch file keeps the
            // crate free of a direct image-encoder dependency.
            let dir = tempfile::tempdir().map_err(|source| PlotError::Io {
                path: std::env::temp_dir(),
                source,
            })?;
            let file = dir.path().join("picture.png");
            {
                let root = BitMapBackend::new(&file, size).into_drawing_area();
                root.fill(&WHITE).map_err(draw_err)?;
                figure.draw(&root)?;
                root.present().map_err(draw_err)?;
            }
            std::fs::read(&file).map_err(|source| PlotError::Io { path: file, source })
        }
    }
}

/// Ranges `(x, y)` that hold the box `[x0, x1] × [y0, y1]` (m) and have equal
/// metres per pixel on a plotting area of `pixels` (width, height).
pub(crate) fn equal_aspect(x: (f64, f64), y: (f64, f64), pixels: (u32, u32)) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (f64::from(pixels.0.max(1)), f64::from(pixels.1.max(1)));
    let (dx, dy) = ((x.1 - x.0).max(1e-9), (y.1 - y.0).max(1e-9));
    let metres_per_px = (dx / w).max(dy / h);
    let (cx, cy) = (0.5 * (x.0 + x.1), 0.5 * (y.0 + y.1));
    let (hx, hy) = (0.5 * metres_per_px * w, 0.5 * metres_per_px * h);
    ((cx - hx, cx + hx), (cy - hy, cy + hy))
}

/// A short number for axis labels and titles: 3 significant digits in
/// engineering style for tiny or huge values, else up to 3 decimals.
pub(crate) fn short_number(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() < 1e-3 || v.abs() >= 1e5 {
        format!("{v:.1e}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// A chart with `f64` axes, as most figures draw.
pub(crate) type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The grid, ticks and axis names of a figure: light grid lines, numbers
/// shortened by [`short_number`] (a tick of round-off size, −2.8e−17, shown
/// as 0) and 14 px labels.
pub(crate) fn draw_mesh<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    x_desc: &str,
    y_desc: &str,
) -> Result<(), PlotError> {
    let tick = |v: &f64| short_number(if v.abs() < 1e-12 { 0.0 } else { *v });
    chart
        .configure_mesh()
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(215, 215, 215))
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(draw_err)
}

/// A chart of the plane in metres with both axes at one scale: the window
/// `x` × `y` (m) widened to the plot's pixel aspect, the grid drawn. Returns
/// the chart and the window it shows.
#[expect(clippy::type_complexity, reason = "a chart and the ((x₀, x₁), (y₀, y₁)) it shows")]
pub(crate) fn plane_chart<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, Shift>,
    x: (f64, f64),
    y: (f64, f64),
) -> Result<(Chart<'a, DB>, ((f64, f64), (f64, f64))), PlotError> {
    let (margin, x_area, y_area) = (15u32, 45u32, 60u32);
    let (w, h) = area.dim_in_pixel();
    let plot_px = (
        w.saturating_sub(2 * margin + y_area),
        h.saturating_sub(2 * margin + x_area),
    );
    let ((xa, xb), (ya, yb)) = equal_aspect(x, y, plot_px);
    let mut chart = ChartBuilder::on(area)
        .margin(margin)
        .x_label_area_size(x_area)
        .y_label_area_size(y_area)
        .build_cartesian_2d(xa..xb, ya..yb)
        .map_err(draw_err)?;
    draw_mesh(&mut chart, "x (m)", "y (m)")?;
    Ok((chart, ((xa, xb), (ya, yb))))
}

/// The legend of a figure's labelled series at `position`, on a light
/// box.
pub(crate) fn draw_legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    position: SeriesLabelPosition,
) -> Result<(), PlotError> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(RGBColor(200, 200, 200))
        .label_font(("sans-serif", 14))
        .position(position)
        .draw()
        .map_err(draw_err)
}

#[cfg(test)]
pub(crate) mod test_support {
    //! Fixtures and checks on the produced bytes, shared by the figures'
    //! tests.

    use crate::chain::ChainState;
    use crate::dragon::DragonSpec;
    use crate::output::OutputConfig;
    use crate::output::Report;
    use nalgebra::{Point2, Vector2};

    /// A dragon of a 3.41 m head and `n - 1` boards of 2.2 m.
    pub fn small_dragon(n: usize) -> DragonSpec {
        DragonSpec::standard(3.41, 2.2, 2.2, n - 2, 0.3, 0.275)
    }

    /// The dragon stretched straight along the x axis, its head at `x_head`
    /// (m), at time `t` (s); handle `h` moves at `1 - 0.01 h` m/s.
    pub fn straight_state(dragon: &DragonSpec, x_head: f64, t: f64) -> ChainState {
        let mut x = x_head;
        let mut st = ChainState {
            t,
            ..ChainState::default()
        };
        for h in 0..dragon.handle_count() {
            st.q.push(x);
            st.s.push(x);
            st.position.push(Point2::new(x, 0.1 * x.sin()));
            st.tangent.push(Vector2::new(1.0, 0.0));
            st.speed.push(1.0 - 0.01 * h as f64);
            if h < dragon.board_count() {
                x -= dragon.spacings()[h];
            }
        }
        st
    }

    /// A report of the straight dragon moving at 1 m/s for `samples` seconds.
    pub fn straight_report(n: usize, samples: usize) -> Report {
        let dragon = small_dragon(n);
        let states = (0..samples)
            .map(|i| straight_state(&dragon, i as f64, i as f64))
            .collect();
        Report {
            scene: "straight".into(),
            name: "straight".into(),
            study: "trajectory",
            model: "analytic",
            dragon,
            states,
            rows: Vec::new(),
            contact: None,
            table_contact: Default::default(),
            figures: crate::output::StudyFigures::None,
            engine: None,
            analytic_check: None,
            extra_files: Vec::new(),
            study_plot: None,
            outputs: OutputConfig::default(),
            loads: Vec::new(),
            head_profile: None,
        }
    }

    /// Width and height of a PNG, from its signature and IHDR chunk.
    pub fn png_size(bytes: &[u8]) -> Option<(u32, u32)> {
        const SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
        if bytes.len() < 24 || bytes[..8] != SIGNATURE || &bytes[12..16] != b"IHDR" {
            return None;
        }
        let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
        Some((be(16), be(20)))
    }

    /// Number of `<tag ` elements in an SVG text.
    pub fn count_tag(svg: &str, tag: &str) -> usize {
        svg.matches(&format!("<{tag} ")).count()
    }

    /// The `<polygon …/>` elements of an SVG text.
    pub fn polygons(svg: &str) -> Vec<&str> {
        svg.match_indices("<polygon ")
            .map(|(i, _)| {
                let end = svg[i..].find("/>").map_or(svg.len(), |e| i + e);
                &svg[i..end]
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_font_parses() {
        assert!(register_font("benchdragon-test", FontStyle::Normal, FONT).is_ok());
    }

    #[test]
    fn the_format_follows_the_file_extension() {
        assert_eq!(ImageFormat::from_path(FsPath::new("a/b.SVG")), Some(ImageFormat::Svg));
        assert_eq!(ImageFormat::from_path(FsPath::new("b.png")), Some(ImageFormat::Png));
        assert_eq!(ImageFormat::from_path(FsPath::new("b.jpg")), None);
        assert_eq!(ImageFormat::from_path(FsPath::new("b")), None);
    }

    #[test]
    fn equal_aspect_ranges_have_the_same_scale_on_both_axes() {
        let ((x0, x1), (y0, y1)) = equal_aspect((0.0, 10.0), (0.0, 2.0), (500, 400));
        assert!(((x1 - x0) / 500.0 - (y1 - y0) / 400.0).abs() < 1e-12);
        assert!(x0 <= 0.0 && x1 >= 10.0 && y0 <= 0.0 && y1 >= 2.0);
    }

    #[test]
    fn short_numbers_drop_trailing_zeros() {
        assert_eq!(short_number(1.5), "1.5");
        assert_eq!(short_number(2.0), "2");
        assert_eq!(short_number(1.0e-6), "1.0e-6");
    }
}
