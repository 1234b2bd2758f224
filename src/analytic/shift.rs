//! The chain's shift symmetry, which spares the contact search most pairs.
//!
//! In the analytic model every handle is placed by a function of the
//! handle ahead of it alone (the first point behind at the board's chord
//! distance), so a board's rectangle, and those of all the boards behind
//! it, depend only on where its front handle is on the path. Two boards
//! with the same sizes, in the same place, trail the same boards.
//!
//! Take a pair (a, b) of boards with boards a − 1 … b all alike (the same
//! length, width and hole offset). While every handle moves forward, board
//! a − 1 passed through each position board a reaches: if at time t board a
//! is at q_a(t) ≥ q_{a−1}(t₀) (t₀ the start of the search), there is an
//! earlier τ ∈ [t₀, t) with q_{a−1}(τ) = q_a(t), and at τ the pair
//! (a − 1, b − 1) stood exactly as (a, b) stands at t. By induction on the
//! front board, (a, b) cannot touch first: some pair with a direct
//! certificate would have touched earlier. So once every board has moved
//! up to where the board ahead of it was at t₀ (the window, about one
//! board's travel), only the *direct* pairs need certifying: those with
//! a = 0, or whose boards a − 1 … b are not all alike. For the contest's
//! dragon (a head and 222 equal boards) that is the pairs of boards 0 and
//! 1 with the rest: linear in the number of boards instead of quadratic.
//!
//! The argument needs every handle moving forward; the search checks that
//! every handle's speed is positive and its path parameter grew at both
//! ends of each interval (the same smoothness the rate bounds of
//! [`super::certify`] rest on), and certifies all pairs otherwise.

use crate::chain::ChainState;
use crate::dragon::DragonSpec;

/// Which pairs of boards need a certificate of their own.
#[derive(Clone, Debug)]
pub(super) struct ShiftSymmetry {
    /// First board of the run of alike boards that holds each board.
    run_start: Vec<usize>,
    /// Number of direct pairs.
    direct: usize,
}

impl ShiftSymmetry {
    pub fn new(dragon: &DragonSpec) -> Self {
        let boards = dragon.boards();
        let mut run_start = Vec::with_capacity(boards.len());
        for k in 0..boards.len() {
            let start = if k > 0 && boards[k] == boards[k - 1] {
                run_start[k - 1]
            } else {
                k
            };
            run_start.push(start);
        }
        let direct = (2..boards.len()).map(|b| run_start[b].min(b - 2) + 1).sum();
        Self { run_start, direct }
    }

    /// Number of direct pairs among non-neighbours.
    pub fn direct_count(&self) -> usize {
        self.direct
    }

    /// Calls `f(a)` for every front board a of a direct pair (a, b), b ≥ 2,
    /// in ascending order.
    pub fn direct_fronts(&self, b: usize, f: impl FnMut(usize)) {
        (0..=self.run_start[b].min(b - 2)).for_each(f);
    }

    /// Whether pair (a, b) needs a certificate of its own.
    pub fn is_direct(&self, a: usize, b: usize) -> bool {
        a == 0 || self.run_start[b] >= a
    }

    /// Whether every board that is alike the board ahead of it has its
    /// front handle at or beyond where that board's was at the start
    /// (`start`): from then on only direct pairs need certifying.
    pub fn window_passed(&self, start: &ChainState, now: &ChainState) -> bool {
        (1..self.run_start.len())
            .filter(|&a| self.run_start[a] < a)
            .all(|a| now.q[a] >= start.q[a - 1])
    }
}

/// Whether every handle moves forward from `s0` to `s1`: positive, finite
/// speeds at both instants and a larger path parameter at the later one.
/// (That the handles move continuously in between, the other half of the
/// argument, is checked for every interval by [`super::certify::swept_disc`].)
pub(super) fn moving_forward(s0: &ChainState, s1: &ChainState) -> bool {
    s0.len() == s1.len()
        && s0.speed.iter().chain(&s1.speed).all(|&v| v > 0.0 && v.is_finite())
        && s0.q.iter().zip(&s1.q).all(|(q0, q1)| q1 > q0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contest_dragon_needs_only_the_first_two_boards_pairs() {
        let sym = ShiftSymmetry::new(&DragonSpec::contest());
        let n = DragonSpec::contest().board_count();
        assert_eq!(sym.direct_count(), 1 + 2 * (n - 3));
        for b in 2..n {
            let mut fronts = Vec::new();
            sym.direct_fronts(b, |a| fronts.push(a));
            assert_eq!(fronts, if b == 2 { vec![0] } else { vec![0, 1] });
            assert!((0..b - 1).all(|a| sym.is_direct(a, b) == fronts.contains(&a)));
        }
    }

    #[test]
    fn a_different_tail_makes_its_pairs_direct() {
        let dragon = DragonSpec::standard(3.41, 2.20, 3.0, 20, 0.30, 0.275);
        let sym = ShiftSymmetry::new(&dragon);
        let tail = dragon.board_count() - 1;
        assert!((0..tail - 1).all(|a| sym.is_direct(a, tail)));
        assert!(!sym.is_direct(2, tail - 1));
    }
}
