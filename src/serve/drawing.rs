//! What the page draws, packed compactly: a JSON header followed by
//! little-endian `Float32` arrays the page reads with `DataView`/
//! `Float32Array` without parsing numbers.
//!
//! Layout: the 4 bytes `BDR1` ([`DRAWING_MAGIC`]), a `u32` header length
//! `n`, `n` bytes of JSON (padded with spaces to a multiple of 4), then
//! `positions` (frames × handles × (x, y), metres), `ratio` (handles: each
//! handle's largest speed over the drawn frames ÷ the head's speed) and
//! `path` (points × (x, y), metres). The header gives the counts, the
//! frame times, the boards, the CLI's summary, the first contact (its state
//! is the last frame) or else the smallest clearance over 16 of the drawn
//! frames (evenly spread, the last kept; one search over all 16, pruned by
//! the best gap so far, [`min_separation_over`]: about 0.05 ms a frame for
//! question 1), and the fastest handle.
//!
//! At most [`MAX_DRAWN_FRAMES`] frames are sent, evenly spread, first and
//! last kept (`Float32` rounds positions to about 4 µm at 30 m, far below a
//! pixel); the full table is only in the downloaded results.

use crate::analytic::{min_separation_over, PairGap};
use crate::chain::ChainState;
use crate::output::{path_around, subsample as spread, summary_json, Report};
use crate::scene::Scene;
use serde_json::json;

/// The first bytes of every drawing.
pub const DRAWING_MAGIC: &[u8; 4] = b"BDR1";
/// Most frames sent for drawing.
pub const MAX_DRAWN_FRAMES: usize = 400;
/// Most frames searched for the smallest clearance (evenly spread over the
/// drawn ones, the last kept).
const CLEARANCE_FRAMES: usize = 16;
/// Pairs farther apart than this (m) are not looked at for the clearance.
const CLEARANCE_MARGIN: f64 = 1.0;
/// Most path points.
const MAX_PATH_POINTS: usize = 4000;

/// The drawing of `report`, a run of `scene`.
pub fn drawing_bytes(scene: &Scene, report: &Report) -> Vec<u8> {
    let mut frames: Vec<&ChainState> = spread(report.states.len(), MAX_DRAWN_FRAMES)
        .into_iter()
        .map(|i| &report.states[i])
        .collect();
    if let Some(c) = &report.contact {
        frames.push(&c.state);
    }
    let handles = frames.first().map_or(0, |f| f.len());
    let (clearance, path) = rayon::join(
        || {
            if report.contact.is_some() {
                return None;
            }
            smallest_clearance(scene, &frames)
        },
        || {
            path_around(
                scene.path.as_ref(),
                frames.iter().flat_map(|f| f.s.iter().copied()),
                MAX_PATH_POINTS - 1,
            )
        },
    );
    let (ratio, fastest) = speed_ratios(&frames, handles);
    let boards: Vec<[f64; 3]> = scene
        .dragon
        .boards()
        .iter()
        .map(|b| [b.length, b.width, b.hole_offset])
        .collect();
    let header = json!({
        "name": scene.name,
        "file": scene.file,
        "study": scene.study.kind(),
        "summary": summary_json(report),
        "head_speed": scene.head_speed,
        "handles": handles,
        "frames": frames.len(),
        "times": frames.iter().map(|f| f.t).collect::<Vec<_>>(),
        "path_points": path.len(),
        "boards": boards,
        "contact": report.contact.as_ref().map(|c| json!({
            "time": c.time,
            "boards": [c.boards.0, c.boards.1],
            "frame": frames.len() - 1,
        })),
        "clearance": clearance.map(|g| json!({"gap": g.gap, "boards": [g.boards.0, g.boards.1], "t": g.t})),
        "clearance_margin": CLEARANCE_MARGIN,
        "fastest": fastest.map(|(h, v, t)| json!({"handle": h, "speed": v, "t": t})),
    });
    pack(&header, &frames, &ratio, &path)
}

/// The smallest clearance over [`CLEARANCE_FRAMES`] of the drawn frames
/// (one search over all of them, pruned by the best so far).
fn smallest_clearance(scene: &Scene, frames: &[&ChainState]) -> Option<PairGap> {
    let searched: Vec<&ChainState> = spread(frames.len(), CLEARANCE_FRAMES)
        .into_iter()
        .map(|i| frames[i])
        .collect();
    min_separation_over(&scene.dragon, &searched, CLEARANCE_MARGIN)
}

/// Each handle's largest ratio of its speed to the head's in the same frame
/// (the head's speed varies with a speed profile), and the fastest handle:
/// (handle, speed (m/s), time (s)).
fn speed_ratios(frames: &[&ChainState], handles: usize) -> (Vec<f64>, Option<(usize, f64, f64)>) {
    let mut ratio = vec![0.0f64; handles];
    let mut fastest: Option<(usize, f64, f64)> = None;
    for f in frames {
        let head_speed = f.speed.first().map_or(0.0, |v| v.abs());
        for (h, &v) in f.speed.iter().enumerate() {
            if head_speed > 0.0 {
                ratio[h] = ratio[h].max(v.abs() / head_speed);
            }
            if fastest.is_none_or(|(_, best, _)| v.abs() > best) {
                fastest = Some((h, v.abs(), f.t));
            }
        }
    }
    (ratio, fastest)
}

/// The bytes: magic, header length, the header padded to 4 bytes, then the
/// positions, ratios and path as little-endian `Float32`.
fn pack(header: &serde_json::Value, frames: &[&ChainState], ratio: &[f64], path: &[(f64, f64)]) -> Vec<u8> {
    let handles = ratio.len();
    let mut text = header.to_string().into_bytes();
    while !text.len().is_multiple_of(4) {
        text.push(b' ');
    }
    let floats = frames.len() * handles * 2 + handles + path.len() * 2;
    let mut out = Vec::with_capacity(8 + text.len() + 4 * floats);
    out.extend_from_slice(DRAWING_MAGIC);
    out.extend_from_slice(&(text.len() as u32).to_le_bytes());
    out.extend_from_slice(&text);
    let mut put = |x: f64| out.extend_from_slice(&(x as f32).to_le_bytes());
    for f in frames {
        for p in &f.position {
            put(p.x);
            put(p.y);
        }
    }
    for &r in ratio {
        put(r);
    }
    for &(x, y) in path {
        put(x);
        put(y);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_arrays_hold_the_states_the_header_counts() {
        let text = "Scene(path: Spiral(pitch: 0.55), head: (start: Turn(16.0)), time: (start: 0.0, end: 20.0, step: 1.0), study: Trajectory(report_times: [0.0]))";
        let scene = crate::scene::parse_scene(text, "t.ron").unwrap();
        let report = crate::run::run_analytic(&scene).unwrap();
        let bytes = drawing_bytes(&scene, &report);
        assert_eq!(&bytes[..4], DRAWING_MAGIC);
        let n = u32::from_le_bytes(bytes[4..8].try_into().unwrap()) as usize;
        let header: serde_json::Value = serde_json::from_slice(&bytes[8..8 + n]).unwrap();
        let (frames, handles) = (header["frames"].as_u64().unwrap() as usize, 224);
        assert_eq!(frames, 21);
        let points = header["path_points"].as_u64().unwrap() as usize;
        assert_eq!(bytes.len(), 8 + n + 4 * (frames * handles * 2 + handles + points * 2));
        // Frame 20, handle 0: the head's position, as f32.
        let at = 8 + n + 4 * (20 * handles * 2);
        let x = f32::from_le_bytes(bytes[at..at + 4].try_into().unwrap());
        let head = report.states[20].position[0];
        assert!((f64::from(x) - head.x).abs() < 1e-5 * head.x.abs().max(1.0));
        // The head's ratio is 1 (it moves at the head speed).
        let r = f32::from_le_bytes(bytes[8 + n + 4 * frames * handles * 2..][..4].try_into().unwrap());
        assert!((r - 1.0).abs() < 1e-6, "{r}");
        assert!(header["clearance"]["gap"].as_f64().unwrap() > 0.0);
    }
}
