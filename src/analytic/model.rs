//! `AnalyticModel`: the chain at any instant, and trajectories over a grid
//! of instants (solved in parallel chunks, each warm-started in time).

use crate::cancel::CancelToken;
use crate::chain::{handle_speeds, solve_chain, ChainError, ChainState};
use crate::dragon::DragonSpec;
use crate::motion::{HeadError, HeadMotion};
use crate::numeric::Tolerance;
use crate::path::Path;
use crate::units::Second;
use rayon::prelude::*;

/// Why the analytic model could not produce a state.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The head cannot be placed.
    #[error(transparent)]
    Head(#[from] HeadError),
    /// The chain cannot be placed behind the head.
    #[error("at t = {t} s: {source}")]
    Chain {
        /// Time (s).
        t: Second,
        /// The chain solver's reason.
        source: ChainError,
    },
    /// The contact search could not certify the next interval, even at its
    /// time accuracy.
    #[error(
        "the contact search stalled at t = {t} s after {steps} certified intervals: the boards' motion there \
         is too irregular to certify (a chord near tangency, or a handle that jumps)"
    )]
    SearchStalled {
        /// Time reached (s).
        t: Second,
        /// Intervals certified.
        steps: usize,
    },
    /// The contact search tried the most intervals it was given
    /// ([`super::ContactOptions::max_steps`]) before reaching its end: a
    /// work limit, not a failure of the method.
    #[error(
        "the contact search reached its work limit at t = {t} s, after {steps} certified intervals (the intervals \
         it may try for this dragon, certified or shortened); search a shorter span or use a smaller dragon"
    )]
    SearchLimit {
        /// Time reached (s).
        t: Second,
        /// Intervals certified.
        steps: usize,
    },
    /// The model's [`CancelToken`] was cancelled: every state asked for
    /// after that fails with this (the cancel point of every loop that
    /// solves the chain through the model).
    #[error("the run was cancelled at t = {t} s")]
    Cancelled {
        /// Time (s) of the state that was not solved.
        t: Second,
    },
}

/// Instants per warm-started run of [`AnalyticModel::trajectory`]: fixed,
/// so that the warm starts, and with them every bit of the result, are the
/// same for any number of threads.
const TRAJECTORY_RUN: usize = 32;

/// The dragon on a path with a moving head.
#[derive(Debug)]
pub struct AnalyticModel<'a> {
    /// The path every handle stays on.
    pub path: &'a dyn Path,
    /// The boards.
    pub dragon: &'a DragonSpec,
    /// The head's motion.
    pub head: HeadMotion,
    /// Accuracy of each handle's path parameter (default: [`Tolerance::default`]).
    pub tol: Tolerance,
    /// Checked before every chain solve (default: a token nobody cancels).
    pub cancel: CancelToken,
}

impl<'a> AnalyticModel<'a> {
    /// A model with the default tolerance.
    pub fn new(path: &'a dyn Path, dragon: &'a DragonSpec, head: HeadMotion) -> Self {
        Self {
            path,
            dragon,
            head,
            tol: Tolerance::default(),
            cancel: CancelToken::default(),
        }
    }

    /// The model stopping at its next chain solve once `token` is
    /// cancelled, with [`ModelError::Cancelled`].
    #[must_use]
    pub fn with_cancel(mut self, token: CancelToken) -> Self {
        self.cancel = token;
        self
    }

    /// Positions and speeds of all handles at `t` (s), warm-started from
    /// `warm` if given, written into `out`.
    pub fn state_into(&self, t: Second, warm: Option<&ChainState>, out: &mut ChainState) -> Result<(), ModelError> {
        self.partial_state_into(t, self.dragon.board_count(), warm, out)
    }

    /// Like [`Self::state_into`] but only the first `boards` boards (handles
    /// 0..=boards): enough to test a pair of early boards.
    pub fn partial_state_into(
        &self,
        t: Second,
        boards: usize,
        warm: Option<&ChainState>,
        out: &mut ChainState,
    ) -> Result<(), ModelError> {
        if self.cancel.is_cancelled() {
            return Err(ModelError::Cancelled { t });
        }
        let q = self.head.q_at(self.path, t)?;
        let spacings = &self.dragon.spacings()[..boards];
        solve_chain(self.path, spacings, q, warm, self.tol, out).map_err(|source| ModelError::Chain { t, source })?;
        out.t = t;
        handle_speeds(out, self.head.speed_at(t));
        Ok(())
    }

    /// The state at `t` (s).
    pub fn state(&self, t: Second) -> Result<ChainState, ModelError> {
        let mut st = ChainState::default();
        self.state_into(t, None, &mut st)?;
        Ok(st)
    }

    /// States at every time of `times` (s), in order. The times are split
    /// into runs of 32 consecutive instants (`TRAJECTORY_RUN`), solved in
    /// parallel; within a run each instant is warm-started from the previous
    /// ones (their handle offsets extrapolated in time). The runs do not
    /// depend on the number of threads, so neither does the result, to the
    /// last bit.
    pub fn trajectory(&self, times: &[Second]) -> Result<Vec<ChainState>, ModelError> {
        let chunk = TRAJECTORY_RUN;
        let chunks: Vec<Result<Vec<ChainState>, ModelError>> = times
            .par_chunks(chunk)
            .map(|chunk| {
                let mut states: Vec<ChainState> = Vec::with_capacity(chunk.len());
                let mut guess = ChainState::default();
                for &t in chunk {
                    let mut st = ChainState::default();
                    let warm = match states.as_slice() {
                        [.., a, b, c] => {
                            extrapolate3(a, b, c, t, &mut guess);
                            Some(&guess)
                        }
                        [a, b] => {
                            extrapolate(a, b, t, &mut guess);
                            Some(&guess)
                        }
                        [b] => Some(b),
                        [] => None,
                    };
                    self.state_into(t, warm, &mut st)?;
                    states.push(st);
                }
                Ok(states)
            })
            .collect();
        let mut all = Vec::with_capacity(times.len());
        for c in chunks {
            all.extend(c?);
        }
        Ok(all)
    }
}

/// A warm start for time `t` from the states `a` and `b` at two earlier
/// instants: each handle's parameter extrapolated linearly in time (only
/// `q` is filled; the solver uses nothing else of a warm state).
pub(crate) fn extrapolate(a: &ChainState, b: &ChainState, t: Second, out: &mut ChainState) {
    let span = b.t - a.t;
    let lambda = if span != 0.0 { (t - b.t) / span } else { 0.0 };
    out.t = t;
    out.q.clear();
    out.q
        .extend(a.q.iter().zip(&b.q).map(|(qa, qb)| qb + lambda * (qb - qa)));
}

/// Like [`extrapolate`], quadratically from three earlier states (Lagrange
/// interpolation through them, evaluated at `t`).
pub(crate) fn extrapolate3(a: &ChainState, b: &ChainState, c: &ChainState, t: Second, out: &mut ChainState) {
    let (ta, tb, tc) = (a.t, b.t, c.t);
    if ta == tb || tb == tc || ta == tc {
        return extrapolate(b, c, t, out);
    }
    let la = (t - tb) * (t - tc) / ((ta - tb) * (ta - tc));
    let lb = (t - ta) * (t - tc) / ((tb - ta) * (tb - tc));
    let lc = (t - ta) * (t - tb) / ((tc - ta) * (tc - tb));
    out.t = t;
    out.q.clear();
    out.q.extend(
        a.q.iter()
            .zip(&b.q)
            .zip(&c.q)
            .map(|((qa, qb), qc)| la * qa + lb * qb + lc * qc),
    );
}
