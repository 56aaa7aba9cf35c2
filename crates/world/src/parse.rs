//! Reading and writing arena files (TOML, or JSON for arenas built in code).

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
        validate(&cfg)?;
        Ok(cfg)
    }

    /// Parses and validates an arena from JSON text (the shape of the TOML file).
    pub fn from_json(text: &str) -> Result<Self> {
        let mut de = serde_json::Deserializer::from_str(text);
        let cfg: ArenaConfig = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let path = e.path().to_string();
            Error::arena(clean_path(&path), e.inner().to_string())
        })?;
        validate(&cfg)?;
        Ok(cfg)
    }

    /// Reads an arena file (TOML).
    pub fn load(path: &std::path::Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::io(path.display().to_string(), e.to_string()))?;
        Self::from_toml(&text)
    }

    /// The arena as TOML text; `from_toml(to_toml())` gives the same arena back.
    pub fn to_toml(&self) -> String {
        // Serialising plain structs of numbers, strings and tables cannot fail.
        toml::to_string(self).unwrap_or_else(|e| format!("# could not serialise: {e}\n"))
    }
}

/// serde_path_to_error writes `.` for the root and `walls[2].to` for nested fields.
fn clean_path(path: &str) -> String {
    if path == "." {
        String::new()
    } else {
        path.to_string()
    }
}

fn toml_error(text: &str, path: &str, e: &toml::de::Error) -> Error {
    // toml's message carries a source excerpt; keep its first line plus the location.
    let msg = e.message().to_string();
    // serde_path_to_error's path already ends with an unknown key's own name.
    let field = clean_path(path);
    let location = e
        .span()
        .map(|s| {
            let line = 1 + text.as_bytes()[..s.start.min(text.len())]
                .iter()
                .filter(|&&b| b == b'\n')
                .count();
            format!(" (line {line})")
        })
        .unwrap_or_default();
    Error::arena(field, format!("{msg}{location}"))
}
