//! The broad phase: which discs come close, in time linear in their number.
//!
//! Every board is held by a disc: its bounding circle at one instant, or for
//! the contact search the disc it stays inside over a whole interval. Two
//! boards whose discs are more than the margin apart cannot touch, so only
//! the pairs this finds go on to the exact tests.
//!
//! The discs are binned in a uniform grid of square cells as wide as the
//! largest reach (two of the largest radii plus the margin), so every pair
//! within reach lies in the same or adjacent cells. The cells are sorted
//! by (column, row), which makes the three cells of one column next to a
//! disc's own row a contiguous range found by binary search. For any layout
//! of bounded density (a spiral with many turns included) the cost is
//! O(n log n) for the sort plus the pairs found, and the pairs come out in
//! the same order for any number of threads.

use crate::units::Meter;

/// A disc: centre (m) and radius (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Disc {
    /// Centre, x (m).
    pub x: f64,
    /// Centre, y (m).
    pub y: f64,
    /// Radius (m).
    pub r: Meter,
}

impl Disc {
    /// Whether the two discs overlap (touching counts as apart).
    pub fn meets(&self, other: &Disc) -> bool {
        self.within(other, 0.0)
    }

    /// Whether the two discs come closer than `margin` (m).
    pub fn within(&self, other: &Disc, margin: Meter) -> bool {
        let reach = self.r + other.r + margin;
        let (ex, ey) = (other.x - self.x, other.y - self.y);
        ex * ex + ey * ey < reach * reach
    }
}

/// Discs binned in a uniform grid.
#[derive(Debug, Default)]
pub(crate) struct DiscGrid {
    discs: Vec<Disc>,
    /// (column, row, disc index), sorted.
    cells: Vec<(i64, i64, u32)>,
    /// Side of a cell (m); not finite or not positive if no pair is reachable.
    cell: Meter,
    margin: Meter,
}

impl DiscGrid {
    /// Rebuilds the grid over `discs`, for pairs within `margin` (m) of
    /// touching. Reuses the grid's storage.
    pub fn rebuild(&mut self, discs: impl IntoIterator<Item = Disc>, margin: Meter) {
        self.discs.clear();
        self.discs.extend(discs);
        self.margin = margin;
        let r_max = self.discs.iter().map(|d| d.r).fold(0.0, f64::max);
        self.cell = 2.0 * r_max + margin;
        self.cells.clear();
        if !self.usable() {
            return;
        }
        let cell = self.cell;
        self.cells.extend(self.discs.iter().enumerate().map(|(k, d)| {
            let (cx, cy) = key(d, cell);
            (cx, cy, k as u32)
        }));
        self.cells.sort_unstable();
    }

    /// Number of discs.
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.discs.len()
    }

    fn usable(&self) -> bool {
        self.cell.is_finite() && self.cell > 0.0 && self.discs.len() <= u32::MAX as usize
    }

    /// Calls `f(b)` for every disc `b ≥ a + skip` within the margin of disc
    /// `a`, in ascending order of the cells scanned (not of `b`).
    pub fn for_each_partner(&self, a: usize, skip: usize, mut f: impl FnMut(usize)) {
        if !self.usable() {
            return;
        }
        let da = &self.discs[a];
        let (cx, cy) = key(da, self.cell);
        for dx in -1..=1i64 {
            let col = cx.saturating_add(dx);
            let lo = self
                .cells
                .partition_point(|&(x, y, _)| (x, y) < (col, cy.saturating_sub(1)));
            let hi = self
                .cells
                .partition_point(|&(x, y, _)| (x, y) <= (col, cy.saturating_add(1)));
            for &(_, _, b) in &self.cells[lo..hi] {
                let b = b as usize;
                if b < a + skip {
                    continue;
                }
                if da.within(&self.discs[b], self.margin) {
                    f(b);
                }
            }
        }
    }

    /// All pairs (a, b), b ≥ a + `skip`, within the margin, sorted (the
    /// brute-force reference in the tests; the models stream the pairs).
    #[cfg(test)]
    pub fn pairs(&self, skip: usize, out: &mut Vec<(usize, usize)>) {
        out.clear();
        for a in 0..self.len() {
            self.for_each_partner(a, skip, |b| out.push((a, b)));
        }
        out.sort_unstable();
    }
}

/// Cell of a disc's centre. Saturating float-to-int casts: a non-finite or
/// huge centre lands in an edge cell rather than panicking, and the reach
/// test decides.
fn key(d: &Disc, cell: Meter) -> (i64, i64) {
    ((d.x / cell).floor() as i64, (d.y / cell).floor() as i64)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pairs by brute force.
    fn brute(discs: &[Disc], margin: f64, skip: usize) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for a in 0..discs.len() {
            for b in a + skip..discs.len() {
                let reach = discs[a].r + discs[b].r + margin;
                if (discs[b].x - discs[a].x).powi(2) + (discs[b].y - discs[a].y).powi(2) < reach * reach {
                    out.push((a, b));
                }
            }
        }
        out
    }

    #[test]
    fn grid_finds_exactly_the_pairs_brute_force_finds() {
        // A deterministic scatter of discs of mixed sizes, some far out.
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let discs: Vec<Disc> = (0..600)
            .map(|k| Disc {
                x: 40.0 * next() - 20.0 + if k % 97 == 0 { 1e6 } else { 0.0 },
                y: 40.0 * next() - 20.0,
                r: 0.1 + 1.5 * next(),
            })
            .collect();
        let mut grid = DiscGrid::default();
        for (margin, skip) in [(0.0, 2), (0.7, 1), (3.0, 5)] {
            grid.rebuild(discs.iter().copied(), margin);
            let mut got = Vec::new();
            grid.pairs(skip, &mut got);
            assert_eq!(got, brute(&discs, margin, skip));
        }
    }

    #[test]
    fn non_finite_discs_give_no_pairs_and_no_panic() {
        let discs = [
            Disc {
                x: 0.0,
                y: 0.0,
                r: f64::NAN,
            },
            Disc { x: 0.0, y: 0.0, r: 1.0 },
            Disc {
                x: f64::INFINITY,
                y: 0.0,
                r: 1.0,
            },
        ];
        let mut grid = DiscGrid::default();
        grid.rebuild(discs, 0.0);
        let mut got = Vec::new();
        grid.pairs(1, &mut got);
        assert!(got.is_empty());
        grid.rebuild(
            [
                Disc { x: 0.0, y: 0.0, r: 1.0 },
                Disc {
                    x: f64::INFINITY,
                    y: 1.0,
                    r: 1.0,
                },
            ],
            0.0,
        );
        grid.pairs(1, &mut got);
        assert!(got.is_empty());
    }
}
