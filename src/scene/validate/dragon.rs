//! The `dragon` section: boards and their sizes, checked.

use super::{Checker, MAX_BOARDS};
use crate::dragon::{BoardSpec, DragonSpec};
use crate::scene::checked::SceneError;
use crate::scene::config::DragonConfig;

/// Smallest areal density (kg/m²) a scene may give a board: a sheet of
/// paper is about 0.08 kg/m²; below 1e-6 the engine's inverse masses
/// would grow past anything its solver can weigh against the pins.
pub const MIN_AREAL_DENSITY: f64 = 1e-6;
/// Largest areal density (kg/m²): 1e6 is a slab of osmium 44 m thick, far
/// beyond any board, and keeps forces (mass × a few m/s²) far from overflow.
pub const MAX_AREAL_DENSITY: f64 = 1e6;

impl Checker<'_> {
    pub(super) fn dragon(&self, d: &DragonConfig) -> Result<DragonSpec, SceneError> {
        let boards: Vec<BoardSpec> = match d {
            DragonConfig::Standard {
                head_length,
                body_length,
                tail_length,
                body_count,
                width,
                hole_offset,
                areal_density,
            } => {
                if *body_count > MAX_BOARDS - 2 {
                    return Err(self.err(
                        "dragon.body_count",
                        format!("{body_count} boards; at most {}", MAX_BOARDS - 2),
                    ));
                }
                let w = self.size("dragon.width", *width, false, "the width")?;
                let h = self.size("dragon.hole_offset", *hole_offset, true, "the hole offset")?;
                for (field, len) in [
                    ("dragon.head_length", head_length),
                    ("dragon.body_length", body_length),
                    ("dragon.tail_length", tail_length),
                ] {
                    self.size(field, *len, false, "a board length")?;
                    self.num(
                        field,
                        *len,
                        *len > 2.0 * h,
                        &format!(
                            "must exceed twice the hole offset ({} m), so that the handle spacing is > 0",
                            2.0 * h
                        ),
                    )?;
                }
                let rho = self.areal_density("dragon.areal_density", *areal_density, "the areal density")?;
                return Ok(
                    DragonSpec::standard(*head_length, *body_length, *tail_length, *body_count, w, h)
                        .with_areal_density(rho),
                );
            }
            DragonConfig::Boards(list) => list.clone(),
        };
        if boards.is_empty() || boards.len() > MAX_BOARDS {
            return Err(self.err("dragon", format!("needs 1..={MAX_BOARDS} boards, got {}", boards.len())));
        }
        for (k, b) in boards.iter().enumerate() {
            let f = |name: &str| format!("dragon.{name}");
            let ctx = format!("board {} ", k + 1);
            self.size(&f("width"), b.width, false, &format!("{ctx}width"))?;
            self.size(&f("hole_offset"), b.hole_offset, true, &format!("{ctx}hole offset"))?;
            self.size(&f("length"), b.length, false, &format!("{ctx}length"))?;
            self.num(
                &f("width"),
                b.width,
                b.width > 0.0,
                &format!("{ctx}width must be > 0 m"),
            )?;
            self.num(
                &f("hole_offset"),
                b.hole_offset,
                b.hole_offset >= 0.0,
                &format!("{ctx}hole offset must be ≥ 0 m"),
            )?;
            self.num(
                &f("length"),
                b.length,
                b.spacing() > 0.0,
                &format!("{ctx}length must exceed twice its hole offset, so that the handle spacing is > 0"),
            )?;
            self.areal_density(&f("areal_density"), b.areal_density, &format!("{ctx}areal density"))?;
        }
        Ok(DragonSpec::new(boards))
    }

    /// An areal density (kg/m²): finite and within
    /// [`MIN_AREAL_DENSITY`]..=[`MAX_AREAL_DENSITY`].
    fn areal_density(&self, field: &str, value: f64, what: &str) -> Result<f64, SceneError> {
        self.num(
            field,
            value,
            (MIN_AREAL_DENSITY..=MAX_AREAL_DENSITY).contains(&value),
            &format!(
                "{what} must lie in {MIN_AREAL_DENSITY:e}..={MAX_AREAL_DENSITY:e} kg/m² (below, the engine's \
                 inverse masses overflow its solver; above is beyond any material)"
            ),
        )
    }
}
