//! The one error type of the world crate: every failure names the field at fault.

use std::fmt;

/// What kind of input was wrong; the Python bindings map each to an exception class.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The arena description (TOML or JSON) is malformed or inconsistent.
    Arena,
    /// A runtime argument (a pose, a command, a sensor option) is out of its domain.
    Value,
    /// A file could not be read or written.
    Io,
}

/// An error naming the field (a dotted path such as `walls[2].to`) and what is wrong with it.
#[derive(Clone, Debug, PartialEq)]
pub struct Error {
    /// The category of the error.
    pub kind: ErrorKind,
    /// The dotted path of the offending field, or the argument's name.
    pub field: String,
    /// A human sentence saying what is wrong.
    pub message: String,
}

impl Error {
    /// An arena-description error at `field`.
    pub fn arena(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            kind: ErrorKind::Arena,
            field: field.into(),
            message: message.into(),
        }
    }

    /// A bad runtime value for the argument `field`.
    pub fn value(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            kind: ErrorKind::Value,
            field: field.into(),
            message: message.into(),
        }
    }

    /// A file-system error on the argument `field` (the file named in `message`).
    pub fn io(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            kind: ErrorKind::Io,
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.field, self.message)
        }
    }
}

impl std::error::Error for Error {}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that a number is finite, naming the field otherwise.
pub fn finite(field: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::value(
            field,
            format!("must be a finite number, got {v}"),
        ))
    }
}
