//! The scene files named on the command line: the only files the server
//! ever reads. A folder stands for the `.ron` files directly in it, listed
//! once at start; each file's text is read on request, through the CLI's
//! size cap ([`read_scene_file`]).

use crate::scene::{read_scene_file, SceneError};
use std::path::{Path, PathBuf};

/// One scene file the page may open.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CatalogEntry {
    /// Its index in the list.
    pub id: usize,
    /// The path as given (or folder/name), used in error messages.
    pub file: String,
    /// File name without `.ron`.
    pub stem: String,
    #[serde(skip)]
    path: PathBuf,
}

/// The scenes a server offers, fixed at start.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Catalog {
    entries: Vec<CatalogEntry>,
}

impl Catalog {
    /// The scenes of `args`: files as given, folders as the `.ron` files
    /// in them (sorted by name). A path that is neither is an error naming it.
    pub fn from_args(args: &[PathBuf]) -> Result<Self, SceneError> {
        let mut paths = Vec::new();
        for arg in args {
            let io = |error: std::io::Error| SceneError::Io {
                file: arg.display().to_string(),
                error,
            };
            let meta = std::fs::metadata(arg).map_err(io)?;
            if meta.is_dir() {
                let mut found: Vec<PathBuf> = std::fs::read_dir(arg)
                    .map_err(io)?
                    .filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| p.extension().is_some_and(|x| x == "ron") && p.is_file())
                    .collect();
                found.sort();
                paths.extend(found);
            } else {
                paths.push(arg.clone());
            }
        }
        let entries = paths
            .into_iter()
            .enumerate()
            .map(|(id, path)| CatalogEntry {
                id,
                file: path.display().to_string(),
                stem: stem_of(&path),
                path,
            })
            .collect();
        Ok(Self { entries })
    }

    /// The entries, in order.
    pub fn entries(&self) -> &[CatalogEntry] {
        &self.entries
    }

    /// Entry `id`, if there is one.
    pub fn get(&self, id: usize) -> Option<&CatalogEntry> {
        self.entries.get(id)
    }
}

impl CatalogEntry {
    /// The file's text, read now.
    pub fn read(&self) -> Result<String, SceneError> {
        read_scene_file(&self.path)
    }
}

fn stem_of(path: &Path) -> String {
    path.file_stem()
        .map_or_else(|| "scene".to_string(), |s| s.to_string_lossy().into_owned())
}
