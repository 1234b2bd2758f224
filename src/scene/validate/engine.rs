//! The `engine` section: presets and their settings, checked.

use super::Checker;
use crate::engine::EngineSettings;
use crate::scene::checked::SceneError;
use crate::scene::config::{EngineConfig, EnginePreset};

impl Checker<'_> {
    pub(super) fn engine(&self, e: &EngineConfig, boards: usize) -> Result<EngineSettings, SceneError> {
        let mut s = match e.preset {
            EnginePreset::Accurate => EngineSettings::accurate(),
            EnginePreset::Fast => EngineSettings::fast(),
        };
        if let Some(v) = e.step_hz {
            s.step_hz = v;
        }
        if let Some(v) = e.substeps {
            s.substeps = v;
        }
        if let Some(v) = e.path_correction {
            s.path_correction = v;
        }
        if let Some(v) = e.joint_tolerance {
            s.joint_tolerance = v;
        }
        if let Some(v) = e.path_tolerance {
            s.path_tolerance = v;
        }
        if let Some(v) = e.chunk_boards {
            s.chunk_boards = v;
        }
        if let Some(v) = e.mass_grading {
            s.mass_grading = v;
        }
        s.validate_for_boards(boards).map_err(|err| match &err {
            crate::engine::EngineError::InvalidSetting { field, .. } => self.err(&format!("engine.{field}"), &err),
            _ => self.err("engine", &err),
        })?;
        Ok(s)
    }
}
