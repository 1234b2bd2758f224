//! The animation page: one self-contained HTML file that plays the motion
//! of one or two models of the same dragon on a `<canvas>`.
//!
//! The page needs no network: its script and style are inline and its data
//! is embedded as compact JSON (positions in units of 0.1 mm, speeds in
//! 0.1 mm/s, at most [`DEFAULT_MAX_FRAMES`] frames per model, evenly
//! subsampled). The page itself is `animate_page.html`; this file gathers
//! and checks the data.
//!
//! The page offers play/pause (`#play`), a time slider (`#time`), the
//! playback rate (`#rate`), fit-to-view (`#fit`), follow-the-head
//! (`#follow`), colouring the first model's boards by speed (`#by-speed`),
//! wheel zoom and drag pan. It shows the time (`#time-label`) and head
//! speed (`#head-speed`), lists each model's first contact (`#contacts`),
//! marks it on the slider and draws the touching pair red once the time
//! reaches it.
//!
//! The address fragment sets the start: `#t=12.5` (time, s), `&play`
//! (start playing), `&view=head` (follow the head), `&zoom=4` (times the
//! fitted scale), `&colour=speed`; `&selftest` makes the page write a JSON
//! self-check into `<pre id="selftest">` (after that many ms with
//! `&selftest=1500`). Scripts can drive it through `window.benchdragon`:
//! `setTime(t)`, `currentTime()`, `frameCount`, `drawnBoards()`,
//! `headPosition(model)`, `timeRange`, `labels`, `pixelCounts()`, `play()`,
//! `pause()`.

use super::Report;
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use crate::path::Path;
use crate::units::Second;
use serde::Serialize;
use serde_json::Value;

/// Most frames kept per model (default of [`Animation::max_frames`]).
pub const DEFAULT_MAX_FRAMES: usize = 2000;

/// Positions and speeds are stored as integers of this many per metre
/// (0.1 mm resolution).
const SCALE: f64 = 1.0e4;

/// Most points of the path polyline.
const MAX_PATH_POINTS: usize = 20_000;

/// The page, with `__TITLE__` and `__DATA__` to fill in.
const PAGE: &str = include_str!("animate_page.html");

/// The first contact of a model, as the page shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnimationContact {
    /// Time of the contact (s).
    pub time: Second,
    /// The touching boards, 0-based (the head board is 0).
    pub boards: (usize, usize),
}

/// One model's motion: its frames in time order and its first contact.
#[derive(Clone, Copy, Debug)]
pub struct AnimationModel<'a> {
    /// Name in the legend, e.g. "analytic" or "engine".
    pub label: &'a str,
    /// All handles at increasing times.
    pub frames: &'a [ChainState],
    /// The model's first contact, if it found one.
    pub contact: Option<AnimationContact>,
}

impl<'a> AnimationModel<'a> {
    /// The samples and contact of a report, labelled by its model.
    pub fn from_report(report: &'a Report) -> Self {
        Self {
            label: report.model,
            frames: &report.states,
            contact: report.contact.as_ref().map(|c| AnimationContact {
                time: c.time,
                boards: c.boards,
            }),
        }
    }
}

/// Everything the page shows.
#[derive(Clone, Copy, Debug)]
pub struct Animation<'a> {
    /// Page title and heading.
    pub title: &'a str,
    /// The boards (their lengths and widths give the rectangles).
    pub dragon: &'a DragonSpec,
    /// The path, drawn behind over the arc length the frames cover plus a
    /// margin; `None` draws no path.
    pub path: Option<&'a dyn Path>,
    /// One or two models of the same dragon; the first is drawn in wood
    /// colours, the second in translucent blue on top.
    pub models: &'a [AnimationModel<'a>],
    /// Most frames kept per model (default: [`DEFAULT_MAX_FRAMES`]); longer
    /// runs are subsampled evenly, keeping the first and last frame.
    pub max_frames: usize,
}

impl<'a> Animation<'a> {
    /// A page of `models` with no path and the default frame limit.
    pub fn new(title: &'a str, dragon: &'a DragonSpec, models: &'a [AnimationModel<'a>]) -> Self {
        Self {
            title,
            dragon,
            path: None,
            models,
            max_frames: DEFAULT_MAX_FRAMES,
        }
    }
}

/// Why the page could not be made.
#[derive(Debug, thiserror::Error)]
pub enum AnimateError {
    /// Not one or two models.
    #[error("an animation shows one or two models, not {0}")]
    ModelCount(usize),
    /// A model without frames.
    #[error("model {label} has no frames")]
    NoFrames {
        /// The model's label.
        label: String,
    },
    /// A frame whose handle count is not the dragon's.
    #[error("model {label}: a frame at t = {t} s holds {got} handles, but the dragon has {expected}")]
    HandleCount {
        /// The model's label.
        label: String,
        /// Time of the frame (s).
        t: Second,
        /// Handles in the frame.
        got: usize,
        /// Handles of the dragon.
        expected: usize,
    },
    /// Frames out of time order, or a position or time that is not finite.
    #[error("model {label}: frame {index} (t = {t} s) is out of time order or not finite")]
    BadFrame {
        /// The model's label.
        label: String,
        /// Index of the frame.
        index: usize,
        /// Its time (s).
        t: Second,
    },
    /// A contact naming a board beyond the dragon.
    #[error("model {label}: contact board {board} (0-based) does not exist; the dragon has {count} boards")]
    NoSuchBoard {
        /// The model's label.
        label: String,
        /// The board (0-based).
        board: usize,
        /// Number of boards.
        count: usize,
    },
}

/// The animation page as HTML text.
///
/// The data is written straight from the frames into the page: no JSON
/// value tree (for question 1, 200,000 `Value`s of 32 bytes and a list
/// per frame), no string grown by doubling, no two more copies of the
/// 1.4 MB page to escape `</` and fill the template. Its bytes are those
/// of `serde_json::to_string(&page_data(animation))`, which a test checks.
pub fn animation_html(animation: &Animation<'_>) -> Result<String, AnimateError> {
    let data = page_struct(animation)?;
    let mut json = Vec::with_capacity(data.size_hint());
    serde_json::to_writer(&mut json, &data).expect("the page's data always serialises");
    let json = String::from_utf8(json).expect("serde_json writes UTF-8");
    // `</` must not end the <script> element that holds the data early.
    // Only the title and the labels can hold it: numbers and keys cannot.
    let json = if json.contains("</") {
        json.replace("</", "<\\/")
    } else {
        json
    };
    let page = PAGE.replace("__TITLE__", &html_escape(animation.title));
    // `page.replace("__DATA__", &json)`, without a second copy of the data.
    let mut html = String::with_capacity(page.len() + json.len());
    let mut pieces = page.split("__DATA__");
    html.push_str(pieces.next().unwrap_or_default());
    for piece in pieces {
        html.push_str(&json);
        html.push_str(piece);
    }
    Ok(html)
}

/// The animation page of one report: its samples and contact, titled by
/// the scene's name, with `path` drawn behind when given.
pub fn report_animation(report: &Report, path: Option<&dyn Path>) -> Result<String, AnimateError> {
    let models = [AnimationModel::from_report(report)];
    animation_html(&Animation {
        path,
        ..Animation::new(&report.name, &report.dragon, &models)
    })
}

/// The page's data as JSON: `title`, `scale`, `length` and `width` of every
/// board (m), `path` (flat x, y list in 1/scale m) and `models`, each with
/// `label`, `t` (s), `xy` (one flat list per frame), `v` (speeds in
/// 1/scale m/s) and `contact` (`{t, boards}` 0-based, or null).
pub fn page_data(animation: &Animation<'_>) -> Result<Value, AnimateError> {
    Ok(serde_json::to_value(page_struct(animation)?).expect("the page's data always serialises"))
}

/// The page's data, its fields in the order of `serde_json`'s sorted
/// object keys, so that it serialises to the bytes of its [`Value`].
#[derive(Serialize)]
struct PageData<'a> {
    length: Vec<f64>,
    models: Vec<ModelData<'a>>,
    path: Vec<i64>,
    scale: f64,
    title: &'a str,
    width: Vec<f64>,
}

/// One model of [`PageData`], fields in sorted order.
#[derive(Serialize)]
struct ModelData<'a> {
    contact: Option<ContactData>,
    label: &'a str,
    t: Vec<f64>,
    v: Frames<'a>,
    xy: Frames<'a>,
}

/// A model's contact, fields in sorted order.
#[derive(Serialize)]
struct ContactData {
    boards: [usize; 2],
    t: f64,
}

/// The kept frames' speeds or positions, as one list of integers (in
/// 1/[`SCALE`]) per frame, made while they are written.
struct Frames<'a> {
    frames: Vec<&'a ChainState>,
    positions: bool,
}

/// One frame of [`Frames`].
struct Frame<'a> {
    frame: &'a ChainState,
    positions: bool,
}

/// `v` in 1/[`SCALE`], rounded to the nearest integer.
fn quantised(v: f64) -> i64 {
    (v * SCALE).round() as i64
}

impl Serialize for Frames<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.frames.iter().map(|&frame| Frame {
            frame,
            positions: self.positions,
        }))
    }
}

impl Serialize for Frame<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let f = self.frame;
        if self.positions {
            serializer.collect_seq(f.position.iter().flat_map(|p| [quantised(p.x), quantised(p.y)]))
        } else {
            serializer.collect_seq(f.speed.iter().map(|&v| if v.is_finite() { quantised(v) } else { 0 }))
        }
    }
}

impl PageData<'_> {
    /// A little more than the serialised length (bytes): at most 8 bytes
    /// per integer of positions (sign, up to 6 digits, comma; 0.1 mm
    /// within 100 m), 7 per speed, 25 per other number.
    fn size_hint(&self) -> usize {
        let mut n = 4096 + self.title.len() + 8 * self.path.len() + 25 * (self.length.len() + self.width.len());
        for m in &self.models {
            let handles = m.xy.frames.first().map_or(0, |f| f.position.len());
            n += m.label.len() + 25 * m.t.len() + m.xy.frames.len() * (2 * 8 + 7) * handles;
        }
        n
    }
}

/// The page's data, checked.
fn page_struct<'a>(animation: &Animation<'a>) -> Result<PageData<'a>, AnimateError> {
    let models = animation.models;
    if models.is_empty() || models.len() > 2 {
        return Err(AnimateError::ModelCount(models.len()));
    }
    let handles = animation.dragon.handle_count();
    for m in models {
        check_model(m, handles, animation.dragon.board_count())?;
    }
    let model_data: Vec<ModelData<'a>> = models
        .iter()
        .map(|m| {
            let keep = subsample(m.frames.len(), animation.max_frames.max(2));
            let frames: Vec<&ChainState> = keep.iter().map(|&i| &m.frames[i]).collect();
            ModelData {
                contact: m.contact.map(|c| ContactData {
                    boards: [c.boards.0, c.boards.1],
                    t: c.time,
                }),
                label: m.label,
                t: frames.iter().map(|f| f.t).collect(),
                v: Frames {
                    frames: frames.clone(),
                    positions: false,
                },
                xy: Frames {
                    frames,
                    positions: true,
                },
            }
        })
        .collect();
    let path: Vec<i64> = animation
        .path
        .map(|p| path_points(p, models))
        .unwrap_or_default()
        .into_iter()
        .flat_map(|(x, y)| [quantised(x), quantised(y)])
        .collect();
    let boards = animation.dragon.boards();
    Ok(PageData {
        length: boards.iter().map(|b| b.length).collect(),
        models: model_data,
        path,
        scale: SCALE,
        title: animation.title,
        width: boards.iter().map(|b| b.width).collect(),
    })
}

fn check_model(m: &AnimationModel<'_>, handles: usize, boards: usize) -> Result<(), AnimateError> {
    let label = || m.label.to_string();
    if m.frames.is_empty() {
        return Err(AnimateError::NoFrames { label: label() });
    }
    let mut last = f64::NEG_INFINITY;
    for (index, f) in m.frames.iter().enumerate() {
        if f.position.len() != handles || f.speed.len() != handles {
            return Err(AnimateError::HandleCount {
                label: label(),
                t: f.t,
                got: f.position.len(),
                expected: handles,
            });
        }
        let finite = f.t.is_finite() && f.position.iter().all(|p| p.x.is_finite() && p.y.is_finite());
        if !finite || f.t < last {
            return Err(AnimateError::BadFrame {
                label: label(),
                index,
                t: f.t,
            });
        }
        last = f.t;
    }
    if let Some(c) = m.contact {
        for board in [c.boards.0, c.boards.1] {
            if board >= boards {
                return Err(AnimateError::NoSuchBoard {
                    label: label(),
                    board,
                    count: boards,
                });
            }
        }
    }
    Ok(())
}

/// Indices of at most `max` of `n` frames, evenly spread, first and last
/// always kept.
pub(crate) fn subsample(n: usize, max: usize) -> Vec<usize> {
    if n <= max {
        return (0..n).collect();
    }
    let mut keep: Vec<usize> = (0..max)
        .map(|i| ((i as f64) * (n - 1) as f64 / (max - 1) as f64).round() as usize)
        .collect();
    keep.dedup();
    keep
}

/// The path over the arc length all frames cover, plus a tenth of that span
/// (at least 5 m) either side, within the path's domain, every 5 cm or
/// coarser so that at most [`MAX_PATH_POINTS`] points are kept.
fn path_points(path: &dyn Path, models: &[AnimationModel<'_>]) -> Vec<(f64, f64)> {
    let s = models
        .iter()
        .flat_map(|m| m.frames.iter().flat_map(|f| f.s.iter().copied()));
    super::plot::path_around(path, s, MAX_PATH_POINTS - 1)
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::super::plot::test_support::{small_dragon, straight_state};
    use super::*;
    use serde_json::json;

    #[test]
    fn subsampling_keeps_the_ends_and_the_limit() {
        assert_eq!(subsample(5, 10), vec![0, 1, 2, 3, 4]);
        let k = subsample(10_001, 2000);
        assert_eq!(k.len(), 2000);
        assert_eq!((k[0], k[1999]), (0, 10_000));
    }

    #[test]
    fn the_page_embeds_its_data_and_needs_no_network() {
        let dragon = small_dragon(6);
        let frames: Vec<ChainState> = (0..30).map(|i| straight_state(&dragon, i as f64, i as f64)).collect();
        let models = [AnimationModel {
            label: "analytic </script>",
            frames: &frames,
            contact: Some(AnimationContact {
                time: 12.5,
                boards: (0, 4),
            }),
        }];
        let anim = Animation {
            max_frames: 10,
            ..Animation::new("straight & <narrow>", &dragon, &models)
        };
        let html = animation_html(&anim).unwrap();
        assert!(html.contains("<title>straight &amp; &lt;narrow&gt;</title>"));
        assert!(
            !html.contains("analytic </script>"),
            "the data cannot close its script early"
        );
        for needle in ["src=", "href=\"http", "https://", "@import"] {
            assert!(!html.contains(needle), "no external resource ({needle})");
        }
        for id in [
            "id=\"play\"",
            "id=\"time\"",
            "id=\"rate\"",
            "id=\"canvas\"",
            "id=\"selftest\"",
        ] {
            assert!(html.contains(id), "control {id}");
        }
        let data = page_data(&anim).unwrap();
        assert_eq!(data["models"][0]["t"].as_array().unwrap().len(), 10);
        assert_eq!(data["models"][0]["xy"][0].as_array().unwrap().len(), 2 * 7);
        assert_eq!(data["models"][0]["xy"][0][0], 0);
        assert_eq!(data["models"][0]["xy"][9][0], 290_000, "29 m in 0.1 mm");
        assert_eq!(data["models"][0]["contact"]["boards"], json!([0, 4]));
    }

    #[test]
    fn the_page_written_straight_is_the_page_of_its_json_value() {
        let dragon = small_dragon(6);
        let frames: Vec<ChainState> = (0..30)
            .map(|i| straight_state(&dragon, 0.37 * i as f64, -1.5 + 0.123_456_789 * i as f64))
            .collect();
        let path = crate::path::Spiral::new(0.55, crate::path::SpiralDirection::Inward, 0.0, false);
        for contact in [
            None,
            Some(AnimationContact {
                time: 3.25,
                boards: (1, 3),
            }),
        ] {
            let models = [
                AnimationModel {
                    label: "analytic </script>",
                    frames: &frames,
                    contact,
                },
                AnimationModel {
                    label: "engine",
                    frames: &frames[..17],
                    contact: None,
                },
            ];
            let anim = Animation {
                path: Some(&path),
                max_frames: 12,
                ..Animation::new("a </b> & __DATA__", &dragon, &models)
            };
            let value = page_data(&anim).unwrap();
            assert!(
                value["path"].as_array().is_some_and(|p| p.len() > 10),
                "a path is drawn"
            );
            // The page as it was made from the value tree.
            let json = serde_json::to_string(&value).unwrap().replace("</", "<\\/");
            let expected = PAGE
                .replace("__TITLE__", &html_escape(anim.title))
                .replace("__DATA__", &json);
            assert_eq!(animation_html(&anim).unwrap(), expected);
        }
    }

    #[test]
    fn three_models_or_a_short_frame_are_refused() {
        let dragon = small_dragon(6);
        let frames = vec![straight_state(&dragon, 0.0, 0.0)];
        let m = AnimationModel {
            label: "a",
            frames: &frames,
            contact: None,
        };
        let three = [m, m, m];
        assert!(matches!(
            animation_html(&Animation::new("x", &dragon, &three)),
            Err(AnimateError::ModelCount(3))
        ));
        let other = small_dragon(7);
        let one = [m];
        assert!(matches!(
            animation_html(&Animation::new("x", &other, &one)),
            Err(AnimateError::HandleCount {
                got: 7,
                expected: 8,
                ..
            })
        ));
    }
}
