//! The smallest gap between non-neighbour boards over several instants at
//! once: what [`super::min_separation_of`] gives at each instant, the
//! smallest of those (earliest on a tie), found with less work.
//!
//! Each instant's candidate pairs are the grid broad phase's
//! ([`super::broad_phase`]), as for one instant. The pruning is exact: the
//! separating-axis gap is the largest of four axis gaps, so a pair with one
//! axis gap above the best found so far, over every instant searched until
//! then, cannot beat it and is dropped after that axis
//! ([`sat_gap_unless_above`]); every other pair gets the full gap, to the
//! last bit the gap [`crate::dragon::sat_gap`] gives. The answer is
//! therefore the one-instant search's, minimised over the instants (the
//! smallest gap, then the earliest time, then the first pair), and
//! `tests/serve_clearance.rs` checks it against a brute force over every
//! pair on random frames.
//!
//! The instants are searched last first, then in order: a dragon coiling
//! in is tightest near its end, and an early small best prunes the most.

use super::broad_phase::{Disc, DiscGrid};
use super::PairGap;
use crate::chain::ChainState;
use crate::dragon::{sat_gap_unless_above, BoardPose, DragonSpec};
use crate::units::Meter;
use std::cmp::Ordering;

/// Most boards for which every pair's discs are tested directly, without
/// the grid: below this the direct test (a few multiplications a pair, in
/// a loop the compiler vectorises) costs less than the grid's sort and
/// searches; above it the grid keeps the cost linear.
const ALL_PAIRS_UP_TO: usize = 512;

/// Smallest separating-axis gap over `frames` and over the non-neighbour
/// pairs whose bounding circles come within `margin` (m) at that frame:
/// the smallest gap, then the earliest time, then the first pair (front
/// board, then rear board); `None` if no pair comes that close at any
/// frame.
pub fn min_separation_over(dragon: &DragonSpec, frames: &[&ChainState], margin: Meter) -> Option<PairGap> {
    let mut best: Option<PairGap> = None;
    let mut poses: Vec<BoardPose> = Vec::new();
    let mut grid = DiscGrid::default();
    let mut discs: Vec<Disc> = Vec::new();
    let mut near: Vec<u32> = Vec::new();
    let order = frames
        .len()
        .checked_sub(1)
        .into_iter()
        .chain(0..frames.len().saturating_sub(1));
    for f in order {
        let st = frames[f];
        poses.clear();
        poses.extend((0..st.len().saturating_sub(1)).map(|k| st.board(dragon, k)));
        discs.clear();
        discs.extend(poses.iter().map(|p| Disc {
            x: p.centre.x,
            y: p.centre.y,
            r: p.bounding_radius(),
        }));
        let mut consider = |a: usize, b: usize| {
            let bound = best.map_or(f64::INFINITY, |g| g.gap);
            let Some(gap) = sat_gap_unless_above(&poses[a], &poses[b], bound) else {
                return;
            };
            let cand = PairGap {
                t: st.t,
                gap,
                boards: (a, b),
            };
            if best.is_none_or(|cur| order_of(&cand, &cur).is_lt()) {
                best = Some(cand);
            }
        };
        if discs.len() <= ALL_PAIRS_UP_TO {
            near.resize(discs.len(), 0);
            for a in 0..discs.len() {
                let da = discs[a];
                // Branch-free: every pair is tested, the partners written
                // into `near` and counted.
                let mut found = 0;
                for (b, db) in discs.iter().enumerate().skip(a + 2) {
                    near[found] = b as u32;
                    found += usize::from(da.within(db, margin));
                }
                for &b in &near[..found] {
                    consider(a, b as usize);
                }
            }
        } else {
            grid.rebuild(discs.iter().copied(), margin);
            for a in 0..discs.len() {
                grid.for_each_partner(a, 2, |b| consider(a, b));
            }
        }
    }
    best
}

/// The order of the answer: the smaller gap, then the earlier time, then
/// the first pair.
fn order_of(a: &PairGap, b: &PairGap) -> Ordering {
    a.gap
        .total_cmp(&b.gap)
        .then(a.t.total_cmp(&b.t))
        .then(a.boards.cmp(&b.boards))
}
