//! Reading and writing arena files (TOML, or JSON for arenas built in code); every
//! error names a field, [`DOCUMENT`] when it concerns the whole text.

use crate::config::ArenaConfig;
use crate::error::{Error, Result};
use crate::validate::validate;

impl ArenaConfig {
    /// Parses and validates an arena from TOML text.
    pub fn from_toml(text: &str) -> Result<Self> {
        let de = toml::Deserializer::parse(text).map_err(|e| toml_error(text, "", &e))?;
        let cfg: ArenaConfig = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            toml_error(text, &path, e.inner())
        })?;
        // The text parsed once already: it parses again.
        if let Ok(given) = toml::from_str::<serde_json::Value>(text) {
            same_lengths(&given, &cfg)?;
        }
        validate(&cfg)?;
        Ok(cfg)
    }

    /// Parses and validates an arena from JSON text (the shape of the TOML file).
    pub fn from_json(text: &str) -> Result<Self> {
        let mut de = serde_json::Deserializer::from_str(text);
        let cfg: ArenaConfig = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let mut message = e.inner().to_string();
            // serde_json's word for a fixed-size list given too many items.
            if message.starts_with("trailing characters") {
                message = "has more items than it takes".into();
            }
            Error::arena(serde_field(&e.path().to_string(), &message), message)
        })?;
        if let Ok(given) = serde_json::from_str::<serde_json::Value>(text) {
            same_lengths(&given, &cfg)?;
        }
        validate(&cfg)?;
        Ok(cfg)
    }

    /// Reads an arena file (TOML).
    pub fn load(path: &std::path::Path) -> Result<Self> {
        let bytes = std::fs::read(path)
            .map_err(|e| Error::io("path", format!("{}: {e}", path.display())))?;
        let text = String::from_utf8(bytes).map_err(|e| {
            let valid = e.utf8_error().valid_up_to();
            let before = std::str::from_utf8(&e.as_bytes()[..valid]).unwrap_or("");
            unreadable(before, "holds bytes that are not UTF-8")
        })?;
        Self::from_toml(&text)
    }

    /// The arena as TOML text; `from_toml(to_toml())` gives the same arena back.
    pub fn to_toml(&self) -> String {
        // Serialising plain structs of numbers, strings and tables cannot fail.
        toml::to_string(self).unwrap_or_else(|e| format!("# could not serialise: {e}\n"))
    }
}

/// Refuses a list longer than the fixed-size one it filled (a point of three numbers,
/// `size = [4, 3, 5]`): serde reads the first numbers and drops the rest without a word.
/// Compares every list of the text with the arena read from it.
fn same_lengths(given: &serde_json::Value, cfg: &ArenaConfig) -> Result<()> {
    let Ok(read) = serde_json::to_value(cfg) else {
        return Ok(());
    };
    compare(given, &read, &mut String::new())
}

fn compare(given: &serde_json::Value, read: &serde_json::Value, path: &mut String) -> Result<()> {
    use serde_json::Value;
    match (given, read) {
        (Value::Object(g), Value::Object(r)) => {
            for (key, value) in g {
                if let Some(other) = r.get(key) {
                    let len = path.len();
                    if !path.is_empty() {
                        path.push('.');
                    }
                    path.push_str(key);
                    compare(value, other, path)?;
                    path.truncate(len);
                }
            }
        }
        (Value::Array(g), Value::Array(r)) => {
            if g.len() != r.len() {
                return Err(Error::arena(
                    path.clone(),
                    format!("must have {} items, got {}", r.len(), g.len()),
                ));
            }
            for (i, (a, b)) in g.iter().zip(r).enumerate() {
                let len = path.len();
                path.push_str(&format!("[{i}]"));
                compare(a, b, path)?;
                path.truncate(len);
            }
        }
        _ => {}
    }
    Ok(())
}

/// The field named by errors about the whole document (a syntax error outside every
/// table, a document that is not a table).
pub const DOCUMENT: &str = "document";

/// An error about text that cannot be read right after `before` (a byte that is not
/// UTF-8, a lone surrogate in a Python string): `what` is wrong there, and the field is
/// the table and key it lies in.
pub fn unreadable(before: &str, what: &str) -> Error {
    let loc = crate::locate::locate(before, before.len(), before.len());
    let field = crate::locate::join(&loc.table, &loc.prefix);
    // Lines before the bad one that are no TOML: not a TOML file at all (a binary file),
    // whose first bytes name no field.
    let whole_lines = &before[..before.rfind('\n').map_or(0, |k| k + 1)];
    let toml_so_far = whole_lines.parse::<toml::Table>().is_ok();
    let field = if field.is_empty() || !toml_so_far || (loc.line == 1 && !before.contains('=')) {
        DOCUMENT.to_string()
    } else {
        field
    };
    Error::arena(field, format!("{what} (line {})", loc.line))
}

/// The field of a serde error at `path` (serde_path_to_error writes `.` for the root and
/// `walls[2].to` for nested fields, ending with an unknown key's own name): a missing or
/// duplicated field is named too, and the root is [`DOCUMENT`].
fn serde_field(path: &str, message: &str) -> String {
    let path = if path == "." { "" } else { path };
    let named = ["missing field `", "duplicate field `"]
        .iter()
        .find_map(|p| message.strip_prefix(p))
        .and_then(|rest| rest.split('`').next());
    let field = match named {
        Some(key) => crate::locate::join(path, key),
        None => path.to_string(),
    };
    if field.is_empty() {
        DOCUMENT.to_string()
    } else {
        field
    }
}

fn toml_error(text: &str, path: &str, e: &toml::de::Error) -> Error {
    // toml's message carries a source excerpt; keep its first line plus the location.
    let msg = e.message().lines().next().unwrap_or("").to_string();
    let Some(span) = e.span() else {
        return Error::arena(serde_field(path, &msg), msg);
    };
    let loc = crate::locate::locate(text, span.start, span.end);
    let line = loc.line;
    if !path.is_empty() && path != "." {
        return Error::arena(serde_field(path, &msg), format!("{msg} (line {line})"));
    }
    let (field, message) = match (msg.as_str(), &loc.key) {
        ("duplicate key", Some(key)) if loc.on_header => (
            loc.table.clone(),
            format!("duplicate table [{key}] (line {line})"),
        ),
        ("duplicate key", Some(key)) => {
            let table = crate::locate::join(&loc.table, &loc.prefix);
            let field = if table.is_empty() { key.clone() } else { table };
            (field, format!("duplicate key {key:?} (line {line})"))
        }
        _ if loc.on_header => (loc.table.clone(), format!("{msg} (line {line})")),
        _ => (
            crate::locate::join(&loc.table, &loc.prefix),
            format!("{msg} (line {line})"),
        ),
    };
    let field = if field.is_empty() || msg.starts_with("missing field `") {
        // A missing field is named by itself, not by the table its span points at.
        serde_field(path, &msg)
    } else if !field_like(&field) {
        // A header too broken to name a table (`[[[`, bytes that are not text).
        DOCUMENT.to_string()
    } else {
        field
    };
    Error::arena(field, message)
}

/// Whether `s` reads as a field path: keys of letters, digits, `_` and `-`, joined by
/// `.`, each maybe indexed (`walls[2].to`).
fn field_like(s: &str) -> bool {
    s.split('.').all(|part| {
        let key = part.split('[').next().unwrap_or("");
        !key.is_empty()
            && key
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
            && part[key.len()..].split_terminator(']').all(|i| {
                i.strip_prefix('[')
                    .is_some_and(|n| n.chars().all(|c| c.is_ascii_digit()))
            })
    })
}
