//! Property tests: random scene *texts*, sane and hostile, through the whole
//! pipeline (`parse_scene` → validation → `run_analytic` → every writer, and
//! a few through `run_engine`).
//!
//! The contract: no input panics or hangs. Each scene either runs with its
//! invariants intact (every chord equals its board's handle spacing, every
//! position and speed is finite, every output file is complete), or fails
//! with a [`SceneError`] whose message names the file and a line or field.
//!
//! Cases stay small so the file runs in well under two minutes in release:
//! most dragons have a few boards, large ones (up to 5,000 boards) get few
//! samples, and the engine sees only tiny dragons over a second or two.
//! proptest's `timeout` needs its `fork` feature; instead every case times
//! itself and fails if it takes longer than [`CASE_LIMIT`].
//!
//! `cargo test --release --test fuzz_scenes -- --nocapture` prints how many
//! cases of each property were refused, stopped by the model or ran;
//! `FUZZ_VERBOSE=1` also prints every refusal. Seeds are random on each run
//! (set `PROPTEST_RNG_SEED` to replay one); the failures found so far are
//! kept as plain tests at the end of the file.

use benchdragon::analytic::AnalyticModel;
use benchdragon::chain::ChainState;
use benchdragon::output::report_files;
use benchdragon::run::{head_motion, run_analytic, run_engine};
use benchdragon::scene::{parse_scene, Labels, Scene, SceneError, MAX_SHORTENING_WORK};
use proptest::prelude::*;
use proptest::test_runner::Config;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The name every scene text is parsed under; errors must mention it.
const FILE: &str = "fuzz.ron";
/// Longest a single case may take before it counts as a hang: the limits
/// bound every generated case to a few seconds on an idle machine (the
/// table's contact search, the slowest part left, to about 5 s by
/// `MAX_CONTACT_WORK`; see [`SHORTENING_BUDGET`] for the other), and CI
/// runs this file's properties side by side with other tests on two
/// cores, which makes a case up to four times slower.
const CASE_LIMIT: Duration = Duration::from_secs(60);
/// Largest shortening study a generated scene asks for, in the limit's
/// unit (candidates × handles²), about 0.5 s; a scene whose study would
/// be larger but still allowed (up to [`MAX_SHORTENING_WORK`], about
/// 15 s) gets no candidates. Those sizes are the limit tests' business
/// (`tests/issue_010_limits_errors.rs`); larger ones are kept, to be
/// refused.
const SHORTENING_BUDGET: f64 = 3e5;
/// Largest samples × handles a generated scene asks for (keeps cases fast).
const CELL_BUDGET: usize = 4_000;

/// Values a user should not write but can: zero, signs, non-finite,
/// extremes, subnormals (5e-324, whose reciprocal overflows), the smallest
/// normal number, and sizes whose products overflow (1e155² and 1e200²
/// exceed f64::MAX).
const HOSTILE: [f64; 16] = [
    0.0,
    -0.0,
    -1.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e300,
    1e-300,
    1e-9,
    5e-324,
    -5e-324,
    f64::MIN_POSITIVE,
    1e155,
    1e200,
    -1e200,
];

/// A number: mostly in `lo..hi`, one time in 40 hostile (a scene has about
/// 20 numbers, so about half the scenes hold a hostile one).
fn num(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![39 => lo..hi, 1 => prop::sample::select(HOSTILE.to_vec())]
}

/// RON spelling of a float (RON reads `inf`, `-inf` and `NaN`).
fn ron(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        format!("{x:?}")
    }
}

#[derive(Clone, Debug)]
enum Dragon {
    /// `dragon:` omitted: the contest's 223 boards.
    Default,
    Standard {
        head: f64,
        body: f64,
        tail: f64,
        count: i128,
        width: f64,
        hole: f64,
    },
    Boards(Vec<(f64, f64, f64)>),
}

impl Dragon {
    /// Number of handles if the scene were valid (for the cost budget).
    fn handles(&self) -> usize {
        match self {
            Dragon::Default => 224,
            Dragon::Standard { count, .. } => (*count).clamp(0, 100_000) as usize + 3,
            Dragon::Boards(b) => b.len() + 1,
        }
    }
}

#[derive(Clone, Debug)]
enum StudyKind {
    Trajectory,
    FirstContact,
    /// circle radius, scan, scan step, tolerance
    MinPitch(f64, (f64, f64), f64, f64),
    /// ratios, entry radii
    Turnaround(Vec<f64>, Vec<f64>),
    /// speed limit
    MaxHeadSpeed(f64),
}

fn study_kind() -> impl Strategy<Value = StudyKind> {
    prop_oneof![
        12 => Just(StudyKind::Trajectory),
        4 => Just(StudyKind::FirstContact),
        1 => (num(1.0, 6.0), (num(0.2, 0.5), num(0.3, 0.8)), num(0.01, 0.2), num(1e-6, 1e-2))
            .prop_map(|(r, s, st, tol)| StudyKind::MinPitch(r, s, st, tol)),
        3 => (prop::collection::vec(num(0.5, 4.0), 0..3), prop::collection::vec(num(2.0, 6.0), 0..2))
            .prop_map(|(a, b)| StudyKind::Turnaround(a, b)),
        1 => num(0.5, 4.0).prop_map(StudyKind::MaxHeadSpeed),
    ]
}

#[derive(Clone, Debug)]
enum Start {
    Turn(f64),
    Theta(f64),
    ArcLength(f64),
    Point(f64, f64),
}

#[derive(Clone, Debug)]
struct Spec {
    dragon: Dragon,
    pitch: f64,
    outward: Option<bool>,
    rotation: Option<f64>,
    mirrored: Option<bool>,
    speed: Option<f64>,
    start: Start,
    rk4: Option<f64>,
    /// `Some((circle_radius, ratio, entry_radius))`: a `Turnaround` path.
    turnaround: Option<(f64, f64, Option<f64>)>,
    /// `Some(text)`: a formation path (circle, figure eight, serpentine,
    /// double spiral, spline), already written; wins over the others.
    formation: Option<String>,
    t0: f64,
    t1: f64,
    step: Option<f64>,
    study: StudyKind,
    report_times: Vec<f64>,
    report_handles: Option<Vec<i64>>,
    csv: bool,
    xlsx: Option<String>,
    zh: bool,
    engine: Option<(bool, f64, i64)>,
}

impl Spec {
    /// The scene as RON text, with the time span shortened (if it is sane)
    /// so that samples × handles stays within [`CELL_BUDGET`].
    fn text(&self) -> String {
        let mut t1 = self.t1;
        let step = self.step.unwrap_or(1.0);
        if self.t0.is_finite() && t1.is_finite() && step.is_finite() && step > 1e-6 && t1 > self.t0 {
            let max_samples = (CELL_BUDGET / self.dragon.handles()).max(2) as f64;
            t1 = t1.min(self.t0 + step * (max_samples - 1.0));
        }
        let mut s = String::from("// generated\nScene(\n    name: \"fuzz\",\n");
        match &self.dragon {
            Dragon::Default => {}
            Dragon::Standard {
                head,
                body,
                tail,
                count,
                width,
                hole,
            } => s += &format!(
                "    dragon: Standard(\n        head_length: {},\n        body_length: {},\n        tail_length: {},\n        body_count: {count},\n        width: {},\n        hole_offset: {},\n    ),\n",
                ron(*head),
                ron(*body),
                ron(*tail),
                ron(*width),
                ron(*hole)
            ),
            Dragon::Boards(list) => {
                s += "    dragon: Boards([\n";
                for (l, w, h) in list {
                    s += &format!("        (length: {}, width: {}, hole_offset: {}),\n", ron(*l), ron(*w), ron(*h));
                }
                s += "    ]),\n";
            }
        }
        if let Some(f) = &self.formation {
            s += &format!("    path: {f},\n");
        } else if let Some((radius, ratio, entry)) = self.turnaround {
            s += &format!(
                "    path: Turnaround(pitch: {}, circle_radius: {}, ratio: {}{}),\n",
                ron(self.pitch),
                ron(radius),
                ron(ratio),
                entry.map_or(String::new(), |e| format!(", entry_radius: Some({})", ron(e)))
            );
        } else {
            s += &format!("    path: Spiral(\n        pitch: {},\n", ron(self.pitch));
            if let Some(o) = self.outward {
                s += &format!("        direction: {},\n", if o { "Outward" } else { "Inward" });
            }
            if let Some(r) = self.rotation {
                s += &format!("        rotation: {},\n", ron(r));
            }
            if let Some(m) = self.mirrored {
                s += &format!("        mirrored: {m},\n");
            }
            s += "    ),\n";
        }
        s += "    head: (\n";
        if let Some(v) = self.speed {
            s += &format!("        speed: {},\n", ron(v));
        }
        s += &match self.start {
            Start::Turn(n) => format!("        start: Turn({}),\n", ron(n)),
            Start::Theta(th) => format!("        start: Theta({}),\n", ron(th)),
            Start::ArcLength(a) => format!("        start: ArcLength({}),\n", ron(a)),
            Start::Point(x, y) => format!("        start: Point({}, {}),\n", ron(x), ron(y)),
        };
        if let Some(h) = self.rk4 {
            s += &format!("        integrator: Rk4(step: {}),\n", ron(h));
        }
        s += "    ),\n";
        s += &format!("    time: (start: {}, end: {}", ron(self.t0), ron(t1));
        if let Some(h) = self.step {
            s += &format!(", step: {}", ron(h));
        }
        s += "),\n";
        let handles = match &self.report_handles {
            Some(v) => format!(
                "report_handles: Some([{}])",
                v.iter().map(|h| h.to_string()).collect::<Vec<_>>().join(", ")
            ),
            None => String::new(),
        };
        let times = self
            .report_times
            .iter()
            .map(|&f| {
                ron(if (0.0..=1.0).contains(&f) {
                    self.t0 + f * (t1 - self.t0)
                } else {
                    f
                })
            })
            .collect::<Vec<_>>()
            .join(", ");
        let sep = if handles.is_empty() { "" } else { ", " };
        // The searches (minimum pitch, head-speed limit) run many contact
        // searches: only for small dragons.
        let small = self.dragon.handles() <= 24;
        s += &match &self.study {
            StudyKind::FirstContact => format!("    study: FirstContact({handles}),\n"),
            StudyKind::MinPitch(r, (a, b), step, tol) if small => format!(
                "    study: MinPitch(circle_radius: {}, scan: ({}, {}), scan_step: {}, tolerance: {}),\n",
                ron(*r),
                ron(*a),
                ron(*b),
                ron(*step),
                ron(*tol)
            ),
            StudyKind::Turnaround(ratios, radii) => {
                let candidates = (ratios.len() * radii.len().max(1)) as f64;
                let work = candidates * (self.dragon.handles() as f64).powi(2);
                let ratios: &[f64] = if work > SHORTENING_BUDGET && work <= MAX_SHORTENING_WORK {
                    &[]
                } else {
                    ratios
                };
                format!(
                    "    study: Turnaround(report_times: [{times}]{sep}{handles}, ratios: [{}], entry_radii: [{}]),\n",
                    ratios.iter().map(|&x| ron(x)).collect::<Vec<_>>().join(", "),
                    radii.iter().map(|&x| ron(x)).collect::<Vec<_>>().join(", ")
                )
            }
            StudyKind::MaxHeadSpeed(limit) if small => {
                format!("    study: MaxHeadSpeed(speed_limit: {}),\n", ron(*limit))
            }
            _ => format!("    study: Trajectory(report_times: [{times}]{sep}{handles}),\n"),
        };
        s += &format!("    outputs: (trajectory_csv: {}", self.csv);
        if let Some(x) = &self.xlsx {
            s += &format!(", xlsx: Some({x:?})");
        }
        s += &format!(", labels: {}),\n", if self.zh { "Zh" } else { "En" });
        if let Some((fast, hz, substeps)) = self.engine {
            s += &format!(
                "    engine: (preset: {}, step_hz: Some({}), substeps: Some({substeps})),\n",
                if fast { "Fast" } else { "Accurate" },
                ron(hz)
            );
        }
        s += ")\n";
        s
    }
}

/// Board counts: mostly a handful, sometimes hundreds, rarely thousands or
/// hostile.
/// hostile: negative, just over the limit, 2^53 + 1 (the first integer a
/// double cannot hold), u64::MAX and one less (their sum with 2 overflows),
/// and 1e20 (beyond u64).
fn body_count() -> impl Strategy<Value = i128> {
    prop_oneof![
        30 => 0i128..12,
        6 => 12i128..250,
        1 => 250i128..5_000,
        2 => prop::sample::select(vec![
            -1i128,
            99_999,
            100_000,
            1 << 40,
            (1 << 53) + 1,
            u64::MAX as i128 - 1,
            u64::MAX as i128,
            100_000_000_000_000_000_000,
        ]),
    ]
}

fn dragon() -> impl Strategy<Value = Dragon> {
    prop_oneof![
        1 => Just(Dragon::Default),
        6 => (num(0.6, 4.0), num(0.6, 3.0), num(0.6, 3.0), body_count(), num(0.05, 0.6), num(0.0, 0.29)).prop_map(
            |(head, body, tail, count, width, hole)| Dragon::Standard { head, body, tail, count, width, hole }
        ),
        2 => prop::collection::vec((num(0.3, 4.0), num(0.05, 0.6), num(0.0, 0.14)), 0..8).prop_map(Dragon::Boards),
    ]
}

/// Laps and counts: mostly small, sometimes hostile.
fn count_u32() -> impl Strategy<Value = i64> {
    prop_oneof![12 => 0i64..6, 1 => prop::sample::select(vec![-1i64, 1000, 1001, 10_001, 1 << 32])]
}

/// Formation paths as RON text.
fn formation() -> impl Strategy<Value = String> {
    prop_oneof![
        (num(0.5, 20.0), count_u32()).prop_map(|(r, l)| format!("Circle(radius: {}, laps: {l})", ron(r))),
        (num(0.5, 20.0), count_u32()).prop_map(|(r, l)| format!("FigureEight(radius: {}, laps: {l})", ron(r))),
        (num(0.5, 20.0), count_u32(), num(0.0, 30.0)).prop_map(|(r, a, li)| format!(
            "Serpentine(radius: {}, arcs: {a}, lead_in: {})",
            ron(r),
            ron(li)
        )),
        (num(0.3, 3.0), num(1.0, 8.0), num(0.5, 4.0)).prop_map(|(p, c, k)| format!(
            "DoubleSpiral(pitch: {}, circle_radius: {}, ratio: {})",
            ron(p),
            ron(c),
            ron(k)
        )),
        (
            prop::collection::vec((num(-20.0, 20.0), num(-20.0, 20.0)), 0..8),
            any::<bool>(),
            count_u32(),
            num(0.0, 30.0)
        )
            .prop_map(|(pts, closed, laps, li)| format!(
                "Spline(points: [{}], closed: {closed}, laps: {laps}, lead_in: {})",
                pts.iter()
                    .map(|(x, y)| format!("({}, {})", ron(*x), ron(*y)))
                    .collect::<Vec<_>>()
                    .join(", "),
                ron(li)
            )),
    ]
}

fn start() -> impl Strategy<Value = Start> {
    prop_oneof![
        4 => num(0.0, 30.0).prop_map(Start::Turn),
        2 => num(0.0, 200.0).prop_map(Start::Theta),
        3 => num(-3000.0, 300.0).prop_map(Start::ArcLength),
        1 => (num(-10.0, 10.0), num(-10.0, 10.0)).prop_map(|(x, y)| Start::Point(x, y)),
        // A point on the default spiral (pitch 0.55, not rotated): on the
        // path only when the scene's spiral is that one.
        1 => (0.0f64..200.0).prop_map(|th| {
            let b = 0.55 / (2.0 * std::f64::consts::PI);
            Start::Point(b * th * th.cos(), b * th * th.sin())
        }),
    ]
}

fn spec() -> impl Strategy<Value = Spec> {
    let path = (
        prop_oneof![3 => Just(0.55), 6 => num(0.1, 3.0)],
        prop::option::of(any::<bool>()),
        prop::option::of(num(-7.0, 7.0)),
        prop::option::of(any::<bool>()),
    );
    let head = (
        prop::option::of(num(0.1, 5.0)),
        start(),
        prop_oneof![3 => Just(None), 1 => num(0.001, 1.0).prop_map(Some)],
    );
    let turnaround = prop::option::weighted(0.25, (num(1.0, 8.0), num(0.5, 4.0), prop::option::of(num(1.0, 8.0))));
    let formation = prop::option::weighted(0.2, formation());
    let time = (
        num(-50.0, 50.0),
        num(-10.0, 400.0),
        prop::option::of(prop_oneof![4 => 0.05f64..10.0, 1 => prop::sample::select(HOSTILE.to_vec())]),
    );
    let study = (
        study_kind(),
        // Fractions of the time span (see `Spec::text`).
        prop::collection::vec(num(0.0, 1.0), 0..4),
        prop::option::of(prop::collection::vec(
            prop_oneof![16 => 0i64..4, 4 => 0i64..20, 1 => prop::sample::select(vec![-1i64, 223, 224, 1 << 33])],
            0..6,
        )),
    );
    let outputs = (
        prop::bool::weighted(0.9),
        prop::option::of(prop::sample::select(vec![
            "result1".to_string(),
            "result1".to_string(),
            "result1".to_string(),
            String::new(),
            "../up".into(),
            ".hidden".into(),
            "结果".into(),
        ])),
        any::<bool>(),
        prop::option::weighted(
            0.2,
            (
                any::<bool>(),
                prop_oneof![4 => 10.0f64..240.0, 1 => prop::sample::select(HOSTILE.to_vec())],
                prop_oneof![4 => 1i64..8, 1 => prop::sample::select(vec![0i64, -1, 1001, 1 << 40])],
            ),
        ),
    );
    (dragon(), path, head, (turnaround, formation), time, study, outputs).prop_map(
        |(
            dragon,
            (pitch, outward, rotation, mirrored),
            (speed, mut start, rk4),
            (turnaround, formation),
            (t0, t1, step),
            (study, report_times, report_handles),
            (csv, xlsx, zh, engine),
        )| {
            if let (true, Start::Turn(x) | Start::Theta(x)) = (turnaround.is_some() || formation.is_some(), &start) {
                if x.fract() < 0.8 {
                    start = Start::ArcLength(-10.0 * x);
                }
            }
            Spec {
                dragon,
                pitch,
                outward,
                rotation,
                mirrored,
                speed,
                start,
                rk4,
                turnaround,
                formation,
                t0,
                t1,
                step,
                study,
                report_times,
                report_handles,
                csv,
                xlsx,
                zh,
                engine,
            }
        },
    )
}

/// A scene error must say which file, and where or which field.
fn check_error(e: &SceneError, text: &str) -> Result<(), TestCaseError> {
    let msg = e.to_string();
    prop_assert!(
        msg.starts_with(&format!("{FILE}:")),
        "error does not name the file: {msg}\n{text}"
    );
    match e {
        SceneError::Syntax { line, .. } => {
            prop_assert!(*line >= 1, "syntax error without a line: {msg}\n{text}")
        }
        SceneError::Invalid { field, .. } => {
            prop_assert!(!field.is_empty(), "error without a field: {msg}\n{text}")
        }
        SceneError::Io { .. } => prop_assert!(false, "I/O error from text: {msg}"),
        SceneError::Cancelled { .. } => prop_assert!(false, "nothing cancels these runs: {msg}"),
    }
    Ok(())
}

/// Every state's handles are finite and each board's chord equals its
/// handle spacing to 1e-9 m, scaled by the size of the numbers involved.
fn check_states(scene: &Scene, states: &[ChainState], text: &str) -> Result<(), TestCaseError> {
    let spacings = scene.dragon.spacings();
    for st in states {
        prop_assert_eq!(st.len(), spacings.len() + 1);
        prop_assert!(st.t.is_finite());
        for h in 0..st.len() {
            let p = st.position[h];
            prop_assert!(
                p.x.is_finite() && p.y.is_finite() && st.speed[h].is_finite(),
                "handle {} at t = {} is not finite: {:?}, speed {}\n{}",
                h,
                st.t,
                p,
                st.speed[h],
                text
            );
        }
        for (k, &l) in spacings.iter().enumerate() {
            let chord = (st.position[k + 1] - st.position[k]).norm();
            let scale = 1f64.max(l).max(st.position[k].coords.norm());
            prop_assert!(
                (chord - l).abs() <= 1e-9 * scale,
                "board {} at t = {}: chord {} m, spacing {} m\n{}",
                k + 1,
                st.t,
                chord,
                l,
                text
            );
        }
    }
    Ok(())
}

/// Every handle of a table moves forward continuously: speeds finite and
/// ≥ 0, and each handle's advance between samples what its speeds allow.
///
/// Independent of the crate's detector (which bisects): an interval whose
/// advance differs from the trapezoid rule on its end speeds by more than
/// half the faster end's travel is resampled at 64 equal substeps with the
/// model, and the advance must then match the finer trapezoid sum to 2 %
/// of the distance travelled plus 1e-6 m. A jump does not shrink with the
/// substeps, a smooth motion's error falls as their square.
fn check_motion(scene: &Scene, states: &[ChainState], text: &str) -> Result<(), TestCaseError> {
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(scene));
    for st in states {
        for (h, &v) in st.speed.iter().enumerate() {
            prop_assert!(
                v.is_finite() && v >= -1e-9 * st.speed[0].abs(),
                "handle {h} at t = {} has speed {v}\n{text}",
                st.t
            );
        }
    }
    for w in states.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let dt = b.t - a.t;
        for h in 0..a.len().min(b.len()) {
            let adv = b.s[h] - a.s[h];
            let scale = 1f64.max(a.s[h].abs()).max(b.s[h].abs());
            let trapezoid = 0.5 * (a.speed[h] + b.speed[h]) * dt;
            if adv >= -1e-9 * scale && (adv - trapezoid).abs() <= 0.5 * a.speed[h].max(b.speed[h]) * dt + 1e-9 * scale {
                continue;
            }
            let n = 64;
            let mut fine = 0.0;
            let mut travel = 0.0;
            let mut prev = a.clone();
            for k in 1..=n {
                let t = if k == n { b.t } else { a.t + dt * k as f64 / n as f64 };
                let mut st = ChainState::default();
                if model.partial_state_into(t, a.len() - 1, Some(&prev), &mut st).is_err() {
                    return Err(TestCaseError::fail(format!(
                        "no state at t = {t} inside the table\n{text}"
                    )));
                }
                let piece = 0.5 * (prev.speed[h] + st.speed[h]) * (t - prev.t);
                fine += piece;
                travel += piece.abs();
                prev = st;
            }
            prop_assert!(
                (adv - fine).abs() <= 0.02 * travel + 1e-6 * scale,
                "handle {h} jumps between t = {} and {}: advance {adv} m, its speeds allow {fine} m\n{text}",
                a.t,
                b.t
            );
        }
    }
    Ok(())
}

/// Every file the scene asks for is there and complete.
fn check_files(scene: &Scene, report: &benchdragon::output::Report, text: &str) -> Result<(), TestCaseError> {
    for labels in [Labels::En, Labels::Zh] {
        let files = match report_files(report, labels) {
            Ok(f) => f,
            Err(e) => return Err(TestCaseError::fail(format!("writer failed: {e}\n{text}"))),
        };
        let get = |name: &str| files.iter().find(|(n, _)| n == name).map(|(_, b)| b);
        if scene.outputs.trajectory_csv {
            let csv = get("trajectory.csv").expect("trajectory.csv");
            let rows: usize = report.states.iter().map(|s| s.len()).sum();
            let text_csv = std::str::from_utf8(csv).expect("UTF-8 CSV");
            prop_assert_eq!(text_csv.lines().count(), rows + 1);
            prop_assert!(text_csv.ends_with('\n'));
        } else {
            prop_assert!(get("trajectory.csv").is_none());
        }
        if let Some(stem) = &scene.outputs.xlsx {
            let x = get(&format!("{stem}.xlsx")).expect("workbook");
            prop_assert!(x.starts_with(b"PK"), "workbook is not a zip");
        }
        let json: serde_json::Value = serde_json::from_slice(get("summary.json").expect("summary")).expect("JSON");
        prop_assert_eq!(json["samples"].as_u64(), Some(report.states.len() as u64));
        prop_assert_eq!(json["handles"].as_u64(), Some(scene.dragon.handle_count() as u64));
    }
    Ok(())
}

/// Parses, checks, runs and writes one text; `engine` also runs the engine.
fn pipeline(text: &str, engine: bool) -> Result<Outcome, TestCaseError> {
    let started = Instant::now();
    let scene = match parse_scene(text, FILE) {
        Ok(s) => s,
        Err(e) => {
            check_error(&e, text)?;
            if std::env::var_os("FUZZ_VERBOSE").is_some() {
                eprintln!("refused: {e}");
            }
            return Ok(Outcome::Rejected);
        }
    };
    let outcome = match run_analytic(&scene) {
        Ok(report) => {
            check_states(&scene, &report.states, text)?;
            check_motion(&scene, &report.states, text)?;
            if let Some(c) = &report.contact {
                check_states(&scene, std::slice::from_ref(&c.state), text)?;
                prop_assert!(c.time.is_finite() && c.boards.0 < c.boards.1);
            }
            check_files(&scene, &report, text)?;
            Outcome::Ran
        }
        Err(e) => {
            check_error(&e, text)?;
            if std::env::var_os("FUZZ_VERBOSE").is_some() {
                eprintln!("stopped: {e}");
            }
            Outcome::Failed
        }
    };
    if engine {
        match run_engine(&scene) {
            Ok((report, _)) => {
                for st in &report.states {
                    prop_assert!(st.position.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
                }
                check_files(&scene, &report, text)?;
            }
            Err(e) => check_error(&e, text)?,
        }
    }
    prop_assert!(
        started.elapsed() < CASE_LIMIT,
        "case took {:?} (a hang?)\n{}",
        started.elapsed(),
        text
    );
    Ok(outcome)
}

/// Outcomes of one property's cases, printed when its last case is done
/// (see them with `--nocapture`).
struct Tally {
    name: &'static str,
    cases: u32,
    counts: [AtomicUsize; 3],
}

impl Tally {
    const fn new(name: &'static str, cases: u32) -> Self {
        Self {
            name,
            cases,
            counts: [AtomicUsize::new(0), AtomicUsize::new(0), AtomicUsize::new(0)],
        }
    }

    /// Counts `outcome`; shrinking runs past `cases` and is not printed again.
    fn add(&self, outcome: Outcome) {
        self.counts[outcome as usize].fetch_add(1, Ordering::Relaxed);
        let [r, f, ran] = self.counts.each_ref().map(|c| c.load(Ordering::Relaxed));
        if r + f + ran == self.cases as usize {
            eprintln!(
                "{}: {} cases: {r} refused by validation, {f} stopped by the model with a scene error, {ran} ran",
                self.name, self.cases
            );
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Outcome {
    /// Refused by the parser or the checks.
    Rejected,
    /// Accepted, but the model stopped with an error in the scene's terms.
    Failed,
    /// Ran and wrote every file.
    Ran,
}

fn config(cases: u32) -> Config {
    Config {
        cases,
        max_shrink_iters: 200,
        max_shrink_time: 60_000,
        failure_persistence: None,
        ..Config::default()
    }
}

/// Text mutations: truncate, delete a span, insert a character, replace a
/// character, duplicate a span.
#[derive(Clone, Debug)]
enum Mutation {
    Truncate(usize),
    Delete(usize, usize),
    Insert(usize, char),
    Replace(usize, char),
    Duplicate(usize, usize),
}

fn mutate(text: &str, muts: &[Mutation]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for m in muts {
        let n = chars.len().max(1);
        match *m {
            Mutation::Truncate(at) => chars.truncate(at % n),
            Mutation::Delete(at, len) => {
                let a = (at % n).min(chars.len());
                let b = (a + len % 16).min(chars.len());
                chars.drain(a..b);
            }
            Mutation::Insert(at, c) => chars.insert((at % n).min(chars.len()), c),
            Mutation::Replace(at, c) => {
                if !chars.is_empty() {
                    let i = at % chars.len();
                    chars[i] = c;
                }
            }
            Mutation::Duplicate(at, len) => {
                let a = (at % n).min(chars.len());
                let b = (a + len % 32).min(chars.len());
                let copy: Vec<char> = chars[a..b].to_vec();
                for (k, c) in copy.into_iter().enumerate() {
                    chars.insert(b + k, c);
                }
            }
        }
    }
    chars.into_iter().collect()
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let ch = prop_oneof![
        prop::sample::select(vec![
            '(', ')', '[', ']', ',', ':', '"', '/', '*', '-', '.', 'e', '0', '9', ' ', '\n'
        ]),
        any::<char>(),
    ];
    prop_oneof![
        (any::<usize>()).prop_map(Mutation::Truncate),
        (any::<usize>(), any::<usize>()).prop_map(|(a, l)| Mutation::Delete(a, l)),
        (any::<usize>(), ch.clone()).prop_map(|(a, c)| Mutation::Insert(a, c)),
        (any::<usize>(), ch).prop_map(|(a, c)| Mutation::Replace(a, c)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, l)| Mutation::Duplicate(a, l)),
    ]
}

/// The shipped scenes, texts to mutate.
fn shipped() -> Vec<String> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes");
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("scenes/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .map(|p| std::fs::read_to_string(p).expect("scene text"))
        .collect();
    v.sort();
    v
}

const RANDOM_CASES: u32 = 700;
const LARGE_CASES: u32 = 12;
const ENGINE_CASES: u32 = 60;
const MUTATED_CASES: u32 = 1500;
static RANDOM: Tally = Tally::new("random scenes", RANDOM_CASES);
static LARGE: Tally = Tally::new("large dragons", LARGE_CASES);
static ENGINE: Tally = Tally::new("engine scenes", ENGINE_CASES);
static MUTATED: Tally = Tally::new("mutated texts", MUTATED_CASES);
static GARBAGE: Tally = Tally::new("garbage texts", MUTATED_CASES);

proptest! {
    #![proptest_config(config(RANDOM_CASES))]

    /// Random structured scenes, hostile numbers included.
    #[test]
    fn random_scenes_run_or_fail_with_a_named_field(s in spec()) {
        let text = s.text();
        RANDOM.add(pipeline(&text, false)?);
    }
}

proptest! {
    #![proptest_config(config(LARGE_CASES))]

    /// Large dragons (250–5,000 boards), one or two samples each.
    #[test]
    fn large_dragons_are_placed_and_written(count in 250i64..5_000, pitch in 0.3f64..3.0, turn in 0.0f64..40.0,
                                           contact in prop::bool::weighted(0.3)) {
        let text = format!(
            "Scene(dragon: Standard(body_count: {count}), path: Spiral(pitch: {pitch:?}), \
             head: (start: Turn({turn:?})), time: (start: 0.0, end: 1.0), \
             study: {}, outputs: (xlsx: \"r\"))",
            if contact { "FirstContact()" } else { "Trajectory()" }
        );
        LARGE.add(pipeline(&text, false)?);
    }
}

proptest! {
    #![proptest_config(config(ENGINE_CASES))]

    /// A few small scenes through the engine model as well, over a short span.
    #[test]
    fn small_scenes_also_run_in_the_engine(mut s in spec(), count in 0i128..6, span in 0.0f64..1.5) {
        s.dragon = match s.dragon {
            Dragon::Standard { head, body, tail, width, hole, .. } =>
                Dragon::Standard { head, body, tail, count, width, hole },
            Dragon::Boards(mut b) => { b.truncate(6); Dragon::Boards(b) }
            Dragon::Default => Dragon::Standard { head: 3.41, body: 2.2, tail: 2.2, count, width: 0.3, hole: 0.275 },
        };
        if s.t0.is_finite() {
            s.t1 = s.t0 + span;
        }
        s.step = Some(0.5);
        // The engine runs trajectories and contact searches; keep the rest
        // of the scene as drawn, hostile numbers included.
        if !matches!(s.study, StudyKind::FirstContact) {
            s.study = StudyKind::Trajectory;
        }
        s.xlsx = s.xlsx.filter(|x| x == "result1");
        ENGINE.add(pipeline(&s.text(), true)?);
    }
}

proptest! {
    #![proptest_config(config(MUTATED_CASES))]

    /// Shipped and generated scenes, truncated and mutated.
    #[test]
    fn mutated_scene_texts_never_panic(which in 0usize..3, s in spec(),
                                       muts in prop::collection::vec(mutation(), 1..5)) {
        let base = match which {
            0 | 1 => shipped()[which % shipped().len()].clone(),
            _ => s.text(),
        };
        // Keep a mutated shipped scene cheap if it still parses: the
        // contest's 300 s at 1 s are fine, its 440 s contact search too.
        MUTATED.add(pipeline(&mutate(&base, &muts), false)?);
    }

    /// Arbitrary text, including control characters and non-ASCII.
    #[test]
    fn garbage_text_is_refused_with_a_line(text in any::<String>()) {
        let outcome = pipeline(&text, false)?;
        GARBAGE.add(outcome);
        prop_assert_eq!(outcome, Outcome::Rejected);
    }
}

/// A valid scene with a placeholder for each number (see [`DEFAULTS`]).
const TEMPLATE: &str = "Scene(dragon: Standard(head_length: HEAD, body_length: BODY, body_count: 5, width: WIDTH, \
                        hole_offset: HOLE), path: Spiral(pitch: PITCH, rotation: ROT), \
                        head: (speed: SPEED, start: Turn(TURN)), time: (start: T0, end: T1, step: STEP), \
                        study: Trajectory(report_times: [RT]), outputs: (xlsx: \"r\"), engine: (step_hz: HZ))";

/// The placeholders of [`TEMPLATE`] and their valid values.
const DEFAULTS: [(&str, &str); 13] = [
    ("PITCH", "0.55"),
    ("ROT", "0.0"),
    ("SPEED", "1.0"),
    ("TURN", "16.0"),
    ("T0", "0.0"),
    ("T1", "3.0"),
    ("STEP", "1.0"),
    ("HEAD", "3.41"),
    ("BODY", "2.2"),
    ("WIDTH", "0.3"),
    ("HOLE", "0.275"),
    ("HZ", "120.0"),
    ("RT", "1.0"),
];

/// [`TEMPLATE`] with the given placeholders set, the rest at their defaults.
fn filled(values: &[(&str, f64)]) -> String {
    let mut text = TEMPLATE.to_string();
    for (k, d) in DEFAULTS {
        let v = values
            .iter()
            .find(|(f, _)| *f == k)
            .map_or(d.to_string(), |(_, v)| ron(*v));
        text = text.replace(k, &v);
    }
    text
}

/// Pairs of fields whose product (an area, a distance, an arc length)
/// overflows double precision when both are huge: each is refused at a
/// field or runs cleanly.
#[test]
fn overflowing_products_of_two_fields_are_handled() {
    let pairs = [
        ("WIDTH", "BODY"),
        ("WIDTH", "HEAD"),
        ("HEAD", "BODY"),
        ("PITCH", "TURN"),
        ("PITCH", "BODY"),
        ("SPEED", "T1"),
        ("SPEED", "T0"),
        ("STEP", "T1"),
    ];
    let mut tried = 0;
    for (f, g) in pairs {
        for v in [1e155, 1e200, 1.3e154, 1e300] {
            for w in [v, 1.0 / v] {
                let text = filled(&[(f, v), (g, w)]);
                pipeline(&text, false).unwrap_or_else(|e| panic!("{f} = {v}, {g} = {w}: {e}"));
                tried += 1;
            }
        }
    }
    eprintln!("overflowing products: {tried} cases");
}

/// The hostile values one at a time, each in the field it is hostile to,
/// on an otherwise valid scene: every one is refused or runs cleanly.
#[test]
fn each_hostile_value_in_each_numeric_field_is_handled() {
    let fields = [
        "PITCH", "ROT", "SPEED", "TURN", "T0", "T1", "STEP", "HEAD", "BODY", "WIDTH", "HOLE", "HZ", "RT",
    ];
    let mut tried = 0;
    let mut counts = [0usize; 3];
    for field in fields {
        for &v in HOSTILE.iter().chain(&[1e6, -1e6, 1e15]) {
            match pipeline(&filled(&[(field, v)]), false) {
                Ok(outcome) => counts[outcome as usize] += 1,
                Err(e) => panic!("{field} = {v}: {e}"),
            }
            tried += 1;
        }
    }
    assert_eq!(tried, fields.len() * (HOSTILE.len() + 3));
    eprintln!(
        "hostile values: {tried} cases: {} refused by validation, {} stopped by the model, {} ran",
        counts[0], counts[1], counts[2]
    );
}

/// The failures the properties found, kept as plain tests: each scene is
/// refused at the field named, with the line.
#[test]
fn the_found_failures_are_refused_at_their_field() {
    let cases = [
        // A workbook of 20,001 samples has more columns than a worksheet
        // (the writer failed after the whole run).
        (
            "Scene(dragon: Boards([(length: 2.2, width: 0.3, hole_offset: 0.275)]), path: Spiral(pitch: 0.55),\n\
             head: (start: Turn(16.0)), time: (start: 0.0, end: 200.0, step: 0.01),\n\
             study: Trajectory(), outputs: (xlsx: \"r\"))",
            "outputs.xlsx",
        ),
        // The S-curve of a turnaround whose spiral enters the circle almost
        // radially (a panic in `SCurve::design`).
        (
            "Scene(path: Turnaround(pitch: 1e300, circle_radius: 1.0, ratio: 0.5),\n\
             head: (start: ArcLength(0.0)), time: (start: 0.0, end: 0.0), study: Trajectory())",
            "path.pitch",
        ),
        // An S-curve starting 1e-300 m from the centre (the same panic).
        (
            "Scene(path: Turnaround(pitch: 0.55, circle_radius: 1.0, ratio: 0.5, entry_radius: Some(1e-300)),\n\
             head: (start: ArcLength(0.0)), time: (start: 0.0, end: 0.0), study: Trajectory())",
            "path.entry_radius",
        ),
        // Numbers beyond double precision: handles 1.65 m apart on a spiral
        // 1e301 m across.
        (
            "Scene(path: Spiral(pitch: 1e300), head: (start: Turn(16.0)), time: (start: 0.0, end: 1.0),\n\
             study: Trajectory())",
            "path.pitch",
        ),
    ];
    for (text, field) in cases {
        match parse_scene(text, FILE) {
            Ok(_) => panic!("accepted:\n{text}"),
            Err(e @ SceneError::Invalid { .. }) => {
                let msg = e.to_string();
                assert!(msg.starts_with("fuzz.ron:"), "{msg}");
                assert!(msg.contains(&format!("field `{field}`")), "{msg}");
            }
            Err(e) => panic!("{e}"),
        }
    }
}

/// 5,000 boards on a spiral of pitch 1e-9 m, head 16 turns out (16 nm from
/// the centre): the chain must wind out to θ ≈ 1e10 rad before a 1.65 m
/// chord fits. It runs with every chord held, or is refused at a field.
#[test]
fn a_long_dragon_on_a_nanometre_pitch_runs_or_is_refused() {
    let text = "Scene(dragon: Standard(body_count: 5000), path: Spiral(pitch: 1e-9), head: (start: Turn(16.0)),\n\
                time: (start: 0.0, end: 0.0), study: Trajectory())";
    let outcome = pipeline(text, false).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("nanometre pitch: {outcome:?}");
}

/// Found by the properties: a double spiral whose S-curve circle is 1e300 m
/// across panicked in the S-curve design.
#[test]
fn a_double_spiral_with_a_huge_circle_is_refused() {
    let text = "Scene(path: DoubleSpiral(pitch: 0.3, circle_radius: 1e300, ratio: 0.5), \
                head: (start: ArcLength(0.0)), time: (start: 0.0, end: 0.0), study: Trajectory())";
    let Err(e) = parse_scene(text, FILE) else {
        panic!("accepted: {text}")
    };
    assert!(e.to_string().contains("field `path.circle_radius`"), "{e}");
}
