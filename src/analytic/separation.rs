//! How close the dragon's boards come at one instant: the first overlapping
//! pair (the start check) and the smallest gap between non-neighbour boards
//! (clearances and the contact search's start), each through the grid broad
//! phase ([`super::broad_phase`]) and the separating-axis gap.

use super::broad_phase::{Disc, DiscGrid};
use super::AnalyticModel;
use crate::chain::ChainState;
use crate::dragon::{sat_gap, BoardPose, DragonSpec};
use crate::units::{Meter, Second};

/// A gap between a pair of boards at an instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairGap {
    /// Time (s).
    pub t: Second,
    /// Signed separating-axis gap (m).
    pub gap: Meter,
    /// The pair, 0-based, front one first.
    pub boards: (usize, usize),
}

/// Smallest separating-axis gap (m) over the non-neighbour pairs whose
/// bounding circles come within `margin` (m), and the pair (the first in
/// order on a tie); `None` if no pair comes that close. `grid` is scratch.
/// The pairs are streamed, not collected: a dragon lying on itself many
/// times over (100,000 boards on one circle) has billions of them.
pub(super) fn smallest_gap(poses: &[BoardPose], margin: Meter, grid: &mut DiscGrid) -> Option<(Meter, (usize, usize))> {
    rebuild_grid(grid, poses, margin);
    let mut best: Option<(Meter, (usize, usize))> = None;
    for a in 0..poses.len() {
        grid.for_each_partner(a, 2, |b| {
            let cand = (sat_gap(&poses[a], &poses[b]), (a, b));
            let better = best.is_none_or(|cur| cand.0.total_cmp(&cur.0).then(cand.1.cmp(&cur.1)).is_lt());
            if better {
                best = Some(cand);
            }
        });
    }
    best
}

fn rebuild_grid(grid: &mut DiscGrid, poses: &[BoardPose], margin: Meter) {
    grid.rebuild(
        poses.iter().map(|p| Disc {
            x: p.centre.x,
            y: p.centre.y,
            r: p.bounding_radius(),
        }),
        margin,
    );
}

/// The first pair of non-neighbour boards that overlap at `st` (smallest
/// front board, then smallest rear board), with its (negative) gap, or
/// `None`. Stops at the first front board with an overlap, so a refusal
/// costs no more than finding it; memory is the grid's, linear in the
/// number of boards.
pub fn first_overlap(model: &AnalyticModel<'_>, st: &ChainState) -> Option<PairGap> {
    let poses: Vec<BoardPose> = (0..st.len().saturating_sub(1))
        .map(|k| st.board(model.dragon, k))
        .collect();
    let mut grid = DiscGrid::default();
    rebuild_grid(&mut grid, &poses, 0.0);
    for a in 0..poses.len() {
        let mut hit: Option<(usize, Meter)> = None;
        grid.for_each_partner(a, 2, |b| {
            let gap = sat_gap(&poses[a], &poses[b]);
            if gap < 0.0 && hit.is_none_or(|(hb, _)| b < hb) {
                hit = Some((b, gap));
            }
        });
        if let Some((b, gap)) = hit {
            return Some(PairGap {
                t: st.t,
                gap,
                boards: (a, b),
            });
        }
    }
    None
}

/// Smallest gap (m) over the non-neighbour pairs whose bounding circles come
/// within `margin` (m) at the state given, or `None` if no pair does.
pub fn min_separation(model: &AnalyticModel<'_>, st: &ChainState, margin: Meter) -> Option<PairGap> {
    min_separation_of(model.dragon, st, margin)
}

/// [`min_separation`] of the boards of `dragon` at `st`, without a model.
pub fn min_separation_of(dragon: &DragonSpec, st: &ChainState, margin: Meter) -> Option<PairGap> {
    let poses: Vec<BoardPose> = (0..st.len().saturating_sub(1)).map(|k| st.board(dragon, k)).collect();
    smallest_gap(&poses, margin, &mut DiscGrid::default()).map(|(gap, boards)| PairGap { t: st.t, gap, boards })
}
