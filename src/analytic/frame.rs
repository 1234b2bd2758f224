//! A frame of the contact search: the chain solved at one instant, with
//! each board's rectangle, rigid motion and bounding disc, kept together so
//! that the pair tests read them without recomputing.

use super::{AnalyticModel, ModelError};
use crate::chain::{board_twists, BoardTwist, ChainState};
use crate::dragon::BoardPose;
use crate::units::{Meter, Second};

/// One board at one instant: its rectangle and rigid motion.
#[derive(Clone, Copy, Debug)]
pub(super) struct Board {
    pub pose: BoardPose,
    pub twist: BoardTwist,
    /// Bounding radius about the centre (m).
    pub radius: Meter,
    /// Speed of the centre (m/s).
    pub speed: f64,
    /// |v|·|ω| (m/s²): the rate at which the centre's velocity turns.
    pub turn: f64,
}

/// The chain and its boards at one instant.
#[derive(Debug, Default)]
pub(super) struct Frame {
    pub t: Second,
    pub state: ChainState,
    pub boards: Vec<Board>,
    twists: Vec<BoardTwist>,
}

impl Frame {
    /// Solves the whole chain at `t` and fills its boards.
    pub fn build(&mut self, model: &AnalyticModel<'_>, t: Second, warm: Option<&ChainState>) -> Result<(), ModelError> {
        model.state_into(t, warm, &mut self.state)?;
        self.t = t;
        let count = self.state.len() - 1;
        self.fill_boards(model, count);
        Ok(())
    }

    /// The first `boards` boards only, at `t`, warm-started from the
    /// midpoint of `f0` and `f1`.
    pub fn build_partial(
        &mut self,
        model: &AnalyticModel<'_>,
        t: Second,
        boards: usize,
        f0: &Frame,
        f1: &Frame,
        guess: &mut ChainState,
    ) -> Result<(), ModelError> {
        guess.q.clear();
        guess.q.extend(
            f0.state.q[..=boards]
                .iter()
                .zip(&f1.state.q)
                .map(|(a, b)| 0.5 * (a + b)),
        );
        model.partial_state_into(t, boards, Some(guess), &mut self.state)?;
        self.t = t;
        self.fill_boards(model, boards);
        Ok(())
    }

    /// Boards 0..count from the state: poses, twists, bounding radii.
    fn fill_boards(&mut self, model: &AnalyticModel<'_>, count: usize) {
        board_twists(&self.state, model.dragon, &mut self.twists);
        self.boards.clear();
        let st = &self.state;
        self.boards.extend((0..count).zip(&self.twists).map(|(k, tw)| {
            let pose = st.board(model.dragon, k);
            let speed = tw.velocity.norm();
            Board {
                pose,
                twist: *tw,
                radius: pose.bounding_radius(),
                speed,
                turn: speed * tw.omega.abs(),
            }
        }));
    }
}
