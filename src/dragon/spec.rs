//! `DragonSpec`: the boards of a dragon as plain data, front to back.
//!
//! Board `k` (0-based here, "board k+1" to users) carries handle `k` in its
//! front hole and handle `k+1` in its rear hole, so `n` boards have `n+1`
//! handles. Handle spacing L_k = length − 2·hole_offset.
//!
//! Mass model (for the loads of [`crate::analytic::carrier_loads`] and the
//! engine's bodies): each board is a uniform rectangle length × width of
//! areal density ρ_A (kg/m², [`BoardSpec::areal_density`], default
//! [`DEFAULT_AREAL_DENSITY`] = 15, about 3 cm of pine with its fittings),
//! so m = ρ_A·length·width and I = m·(length² + width²)/12 about its
//! centre, which is the midpoint of its two holes. The pins are massless.
//! Before this field the engine used a fixed 18 kg/m² for every board.

use crate::units::{Kilogram, KilogramPerSquareMeter, Meter};
use serde::{Deserialize, Serialize};

/// One board: a rectangle with a hole near each end, on its centre line.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoardSpec {
    /// Board length (m).
    pub length: Meter,
    /// Board width (m).
    pub width: Meter,
    /// Distance from each end of the board to the centre of its hole (m).
    pub hole_offset: Meter,
    /// Mass per unit area of the board (kg/m²) (default: `15.0`).
    #[serde(default = "default_areal_density")]
    pub areal_density: KilogramPerSquareMeter,
}

/// Areal density of a board (kg/m²) when a scene gives none: about 3 cm of
/// pine (500 kg/m³) with its fittings.
pub const DEFAULT_AREAL_DENSITY: KilogramPerSquareMeter = 15.0;

fn default_areal_density() -> KilogramPerSquareMeter {
    DEFAULT_AREAL_DENSITY
}

impl BoardSpec {
    /// Distance between the board's two handles (m).
    pub fn spacing(&self) -> Meter {
        self.length - 2.0 * self.hole_offset
    }
    /// Mass (kg): areal density × length × width.
    pub fn mass(&self) -> Kilogram {
        self.areal_density * self.length * self.width
    }
    /// Moment of inertia (kg·m²) about the board's centre, a uniform
    /// rectangle: m·(length² + width²)/12.
    pub fn inertia(&self) -> f64 {
        self.mass() * (self.length * self.length + self.width * self.width) / 12.0
    }
}

/// The whole dragon, front to back.
#[derive(Clone, Debug, PartialEq)]
pub struct DragonSpec {
    boards: Vec<BoardSpec>,
    spacings: Vec<Meter>,
}

impl DragonSpec {
    /// A dragon from its boards, front to back. The caller validates them.
    pub fn new(boards: Vec<BoardSpec>) -> Self {
        let spacings = boards.iter().map(BoardSpec::spacing).collect();
        Self { boards, spacings }
    }

    /// The contest's dragon: a 3.41 m head, 221 body boards and a tail of
    /// 2.20 m, all 0.30 m wide with holes 0.275 m from the ends.
    pub fn contest() -> Self {
        Self::standard(3.41, 2.20, 2.20, 221, 0.30, 0.275)
    }

    /// A head, `body_count` body boards and a tail.
    pub fn standard(
        head_length: Meter,
        body_length: Meter,
        tail_length: Meter,
        body_count: usize,
        width: Meter,
        hole_offset: Meter,
    ) -> Self {
        let board = |length| BoardSpec {
            length,
            width,
            hole_offset,
            areal_density: DEFAULT_AREAL_DENSITY,
        };
        let mut boards = Vec::with_capacity(body_count + 2);
        boards.push(board(head_length));
        boards.extend(std::iter::repeat_n(board(body_length), body_count));
        boards.push(board(tail_length));
        Self::new(boards)
    }

    /// The same dragon with every board of areal density `density` (kg/m²).
    #[must_use]
    pub fn with_areal_density(mut self, density: KilogramPerSquareMeter) -> Self {
        for b in &mut self.boards {
            b.areal_density = density;
        }
        self
    }

    /// The boards, front to back.
    pub fn boards(&self) -> &[BoardSpec] {
        &self.boards
    }
    /// Handle spacing L_k (m) of every board.
    pub fn spacings(&self) -> &[Meter] {
        &self.spacings
    }
    /// Number of boards.
    pub fn board_count(&self) -> usize {
        self.boards.len()
    }
    /// Number of handles (boards + 1).
    pub fn handle_count(&self) -> usize {
        self.boards.len() + 1
    }

    /// English name of handle `i` as the contest tables use it: "head",
    /// "body N", "tail", "tail (rear)".
    pub fn handle_name_en(&self, i: usize) -> String {
        let n = self.handle_count();
        match i {
            0 => "head".into(),
            _ if i + 1 == n => "tail (rear)".into(),
            _ if i + 2 == n => "tail".into(),
            _ => format!("body {i}"),
        }
    }

    /// Chinese name of handle `i` as in the contest's templates.
    pub fn handle_name_zh(&self, i: usize) -> String {
        let n = self.handle_count();
        match i {
            0 => "龙头".into(),
            _ if i + 1 == n => "龙尾（后）".into(),
            _ if i + 2 == n => "龙尾".into(),
            _ => format!("第{i}节龙身"),
        }
    }
}
