//! The head's speed profile (`head.profile`): its points, from the scene or
//! from a CSV file beside it, checked and built into a [`SpeedProfile`];
//! refused beside an explicit `head.speed` and for studies that assume a
//! constant speed.

use super::Checker;
use crate::motion::{ProfileError, SpeedProfile};
use crate::scene::checked::{SceneError, Study};
use crate::scene::config::HeadConfig;
use crate::scene::head_profile::{read_profile_csv, ProfileConfig, ProfileCsvError};
use crate::scene::locate::has_field;
use std::path::Path as FsPath;
use std::sync::Arc;

/// The constant speed (m/s) a scene without `head.speed` has.
const DEFAULT_SPEED: f64 = 1.0;

impl Checker<'_> {
    /// The profile of `head`, or `None`. Errors name `head.profile` (and
    /// the point) in the scene, or the CSV file, its line and column.
    pub(super) fn head_profile(&self, head: &HeadConfig) -> Result<Option<Arc<SpeedProfile>>, SceneError> {
        let Some(config) = &head.profile else {
            return Ok(None);
        };
        if head.speed != DEFAULT_SPEED || has_field(self.source, "head.speed") {
            return Err(self.err(
                "head.speed",
                "give the head either a constant `speed` or a `profile`, not both (the profile sets the speed)",
            ));
        }
        let profile = match config {
            ProfileConfig::Points {
                over,
                points,
                interpolation,
            } => SpeedProfile::new(*over, *interpolation, points).map_err(|e| self.err("head.profile.points", e))?,
            ProfileConfig::Csv {
                file,
                over,
                interpolation,
            } => {
                self.csv_name(file)?;
                let csv_path = FsPath::new(self.file).parent().unwrap_or(FsPath::new("")).join(file);
                let shown = csv_path.display().to_string();
                let rows = read_profile_csv(&csv_path, *over).map_err(|e| match e {
                    ProfileCsvError::Io(error) => self.err("head.profile.file", format!("{shown}: {error}")),
                    ProfileCsvError::At { line, message } => csv_error(&shown, Some(line), message),
                })?;
                SpeedProfile::new(*over, *interpolation, &rows.points).map_err(|e| {
                    let line = e.index().and_then(|i| rows.lines.get(i).copied());
                    let message = match (&e, line) {
                        (ProfileError::Empty, _) => {
                            "no rows after the header: a profile needs at least one".to_string()
                        }
                        _ => strip_point(&e),
                    };
                    csv_error(&shown, line, message)
                })?
            }
        };
        Ok(Some(Arc::new(profile)))
    }

    /// A profile CSV is named by a relative path ending in `.csv` that
    /// stays in the scene's folder or below it (no `..`): a scene, which
    /// may come from elsewhere (`serve`), reads no other files.
    fn csv_name(&self, file: &str) -> Result<(), SceneError> {
        let name = FsPath::new(file);
        let inside = name
            .components()
            .all(|c| matches!(c, std::path::Component::Normal(_) | std::path::Component::CurDir));
        if !inside || !file.ends_with(".csv") || file.is_empty() {
            return Err(self.err(
                "head.profile.file",
                format!(
                    "{file:?}: the profile must be a .csv file named relative to the scene's folder, \
                     without `..` (e.g. \"profile.csv\")"
                ),
            ));
        }
        Ok(())
    }

    /// Only studies that place the head by [`crate::motion::HeadMotion`]
    /// at any speed take a profile; the others assume a constant speed.
    pub(super) fn profile_study(&self, study: &Study) -> Result<(), SceneError> {
        match study {
            Study::Trajectory { .. } | Study::FirstContact { .. } => Ok(()),
            other => Err(self.err(
                "head.profile",
                format!(
                    "the {} study assumes a constant head speed; remove head.profile (or use a Trajectory or \
                     FirstContact study)",
                    other.kind()
                ),
            )),
        }
    }
}

/// An error in the CSV file `file` at `line`, in the scene error's form
/// (`file:line: field ...`), the field being the CSV's column.
fn csv_error(file: &str, line: Option<u64>, message: String) -> SceneError {
    SceneError::Invalid {
        file: file.to_string(),
        line: line.map(|l| l as usize),
        field: "head.profile.file".to_string(),
        message,
    }
}

/// A point error's message without "point i:", the CSV line saying where.
fn strip_point(e: &ProfileError) -> String {
    let text = e.to_string();
    match text.split_once(": ") {
        Some((head, rest)) if head.starts_with("point ") => rest.replace("x = ", "the abscissa "),
        _ => text,
    }
}
