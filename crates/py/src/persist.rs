//! Saving and loading brains as JSON, shared by every brain binding.

use std::path::Path;
use std::sync::Mutex;

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::errors::{Error, Kind, Result};

fn io(path: &Path, e: std::io::Error) -> Error {
    Error {
        kind: Kind::Io,
        field: path.display().to_string(),
        message: e.to_string(),
    }
}

/// The whole state as JSON text.
pub fn to_json<T: Serialize>(state: &T) -> Result<String> {
    serde_json::to_string(state).map_err(|e| Error::parameter("brain", e.to_string()))
}

/// A state from `to_json` text; `kind` names the brain in the error.
pub fn from_json<T: DeserializeOwned>(text: &str, kind: &str) -> Result<T> {
    serde_json::from_str(text).map_err(|e| Error {
        kind: Kind::Parameter,
        field: "text".into(),
        message: format!("not a saved {kind}: {e}"),
    })
}

/// Writes `text` to `path` atomically (beside it, then renamed).
pub fn save(path: &Path, text: &str) -> Result<()> {
    let tmp = path.with_extension("json.tmp");
    std::fs::write(&tmp, text).map_err(|e| io(path, e))?;
    std::fs::rename(&tmp, path).map_err(|e| io(path, e))
}

/// Reads a saved state's text.
pub fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| io(path, e))
}

/// Equality of two locked states; a state is equal to itself even while running.
pub fn equal<T: PartialEq>(a: &Mutex<T>, b: &Mutex<T>) -> bool {
    if std::ptr::eq(a, b) {
        return true;
    }
    match (a.try_lock(), b.try_lock()) {
        (Ok(a), Ok(b)) => *a == *b,
        _ => false,
    }
}
