//! Saving and loading brains as JSON, shared by every brain binding.

use std::path::Path;

use serde::de::DeserializeOwned;
use serde::Serialize;

use animat_brain::check::Validate;

use crate::errors::{Error, Kind, Result};

/// A file error on the argument `path`, the file named in the message.
fn io(path: &Path, e: std::io::Error) -> Error {
    Error {
        kind: Kind::Io,
        field: "path".into(),
        message: format!("{}: {e}", path.display()),
    }
}

/// The whole state as JSON text.
pub fn to_json<T: Serialize>(state: &T) -> Result<String> {
    serde_json::to_string(state).map_err(|e| Error::parameter("brain", e.to_string()))
}

/// A state from `to_json` text, checked as the constructor checks its arguments: a
/// malformed or inconsistent field is a `ParameterError` naming its JSON path
/// (`map.links[0].to`); `kind` names the brain in the message.
pub fn from_json<T: DeserializeOwned + Validate>(text: &str, kind: &str) -> Result<T> {
    let mut de = serde_json::Deserializer::from_str(text);
    let state: T = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        Error {
            kind: Kind::Parameter,
            field: if path == "." { String::new() } else { path },
            message: format!("not a saved {kind}: {}", e.inner()),
        }
    })?;
    // A saved state and nothing after it: a file with two states, or a state and
    // garbage, is not one brain.
    de.end().map_err(|e| Error {
        kind: Kind::Parameter,
        field: String::new(),
        message: format!("not a saved {kind}: {e} after the saved state"),
    })?;
    state.validate().map_err(|e| Error {
        kind: Kind::Parameter,
        field: e.field,
        message: format!("not a valid saved {kind}: {}", e.message),
    })?;
    Ok(state)
}

/// Writes `text` to `path` atomically: beside it, flushed, then renamed, so the file is
/// whole or absent (an earlier file of that name stays until the new one is complete). A
/// failed write removes its temporary file.
pub fn save(path: &Path, text: &str) -> Result<()> {
    use std::io::Write;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let written = std::fs::File::create(&tmp).and_then(|mut f| {
        f.write_all(text.as_bytes())?;
        f.sync_all()
    });
    let done = written.and_then(|_| std::fs::rename(&tmp, path));
    done.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(path, e)
    })
}

/// Reads a saved state's text.
pub fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| io(path, e))
}
