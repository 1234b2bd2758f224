//! The `dragon` section: boards and their sizes, checked.

use super::{Checker, MAX_BOARDS};
use crate::dragon::{BoardSpec, DragonSpec};
use crate::scene::checked::SceneError;
use crate::scene::config::DragonConfig;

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
                return Ok(DragonSpec::standard(
                    *head_length,
                    *body_length,
                    *tail_length,
                    *body_count,
                    w,
                    h,
                ));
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
        }
        Ok(DragonSpec::new(boards))
    }
}
