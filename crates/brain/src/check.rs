//! Checked values: the one error every parameter struct and every saved state gives,
//! naming the field by its path (`map.lambda`, `transitions.arrival[3]`), and the
//! small checks they share.
//!
//! A parameter struct's `validate()` and a loaded brain's `validate()` are the same
//! rules the constructors apply, so a saved brain can never hold what a new one could
//! not. Paths are the serde names, so they match the JSON a saved brain is written in
//! and the nested keywords of the Python constructors.

use std::fmt;

/// A value out of its domain, with the dotted path of its field.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldError {
    /// The path of the offending field from the checked value (`map.links[0].to`); empty
    /// for the value itself.
    pub field: String,
    /// What is wrong, as a sentence fragment (`must be positive, got -1`).
    pub message: String,
}

impl FieldError {
    /// An error about `field`.
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            message: message.into(),
        }
    }

    /// The same error seen from the struct that holds the checked value under `name`
    /// (a field name, or an index such as `[3]`).
    pub fn under(mut self, name: &str) -> Self {
        self.field = join(name, &self.field);
        self
    }
}

/// `outer` + `inner` as a path: `a` + `b` = `a.b`, `a` + `[0].b` = `a[0].b`.
pub fn join(outer: &str, inner: &str) -> String {
    if inner.is_empty() {
        outer.to_string()
    } else if outer.is_empty() {
        inner.to_string()
    } else if inner.starts_with('[') {
        format!("{outer}{inner}")
    } else {
        format!("{outer}.{inner}")
    }
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            f.write_str(&self.message)
        } else {
            write!(f, "{}: {}", self.field, self.message)
        }
    }
}

impl std::error::Error for FieldError {}

/// The result of a check.
pub type Checked<T = ()> = Result<T, FieldError>;

/// A parameter struct or a learned state that can say whether it is consistent.
pub trait Validate {
    /// Checks every field, naming the first bad one by its path from `self`.
    fn validate(&self) -> Checked;
}

/// Validates `value` and names its errors from the holder's field `name`.
pub fn nested<V: Validate + ?Sized>(name: &str, value: &V) -> Checked {
    value.validate().map_err(|e| e.under(name))
}

/// Validates each item, naming errors `name[k]`.
pub fn each<V: Validate>(name: &str, items: &[V]) -> Checked {
    for (k, v) in items.iter().enumerate() {
        v.validate().map_err(|e| e.under(&format!("{name}[{k}]")))?;
    }
    Ok(())
}

/// A finite number.
pub fn finite(field: &str, v: impl Into<f64>) -> Checked {
    let v = v.into();
    if v.is_finite() {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must be a finite number, got {v}"),
        ))
    }
}

/// A finite number above zero.
pub fn positive(field: &str, v: impl Into<f64>) -> Checked {
    let v = v.into();
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(FieldError::new(field, format!("must be positive, got {v}")))
    }
}

/// A finite number of at least zero.
pub fn non_negative(field: &str, v: impl Into<f64>) -> Checked {
    let v = v.into();
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must be non-negative, got {v}"),
        ))
    }
}

/// A finite number in `[lo, hi]`.
pub fn in_range(field: &str, v: impl Into<f64>, lo: f64, hi: f64) -> Checked {
    let v = v.into();
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must be in [{lo}, {hi}], got {v}"),
        ))
    }
}

/// A finite number in `(lo, hi)`, both ends excluded.
pub fn inside(field: &str, v: impl Into<f64>, lo: f64, hi: f64) -> Checked {
    let v = v.into();
    if v.is_finite() && v > lo && v < hi {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must be in ({lo}, {hi}), got {v}"),
        ))
    }
}

/// A finite number in `(lo, hi]`.
pub fn above_up_to(field: &str, v: impl Into<f64>, lo: f64, hi: f64) -> Checked {
    let v = v.into();
    if v.is_finite() && v > lo && v <= hi {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("must be in ({lo}, {hi}], got {v}"),
        ))
    }
}

/// A count in `lo..=hi`; sizes have an upper bound so that no setting allocates more
/// than the model can use.
pub fn count(field: &str, n: impl TryInto<u64> + Copy + fmt::Display, lo: u64, hi: u64) -> Checked {
    match n.try_into() {
        Ok(v) if (lo..=hi).contains(&v) => Ok(()),
        _ => Err(FieldError::new(
            field,
            format!("must be in {lo}..={hi}, got {n}"),
        )),
    }
}

/// An index into something of `len` items.
pub fn index(field: &str, i: impl TryInto<usize> + Copy + fmt::Display, len: usize) -> Checked {
    match i.try_into() {
        Ok(v) if v < len => Ok(()),
        _ => Err(FieldError::new(
            field,
            format!("refers to item {i}, but there are {len}"),
        )),
    }
}

/// A length that must equal another's.
pub fn length(field: &str, len: usize, expected: usize, of_what: &str) -> Checked {
    if len == expected {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("has {len} items, but {of_what} is {expected}"),
        ))
    }
}

/// Every value finite, naming the first that is not (`field[k]`).
pub fn all_finite(field: &str, values: &[f32]) -> Checked {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(FieldError::new(
            format!("{field}[{k}]"),
            format!("must be a finite number, got {}", values[k]),
        )),
    }
}

/// Every value finite (f64).
pub fn all_finite64(field: &str, values: &[f64]) -> Checked {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(FieldError::new(
            format!("{field}[{k}]"),
            format!("must be a finite number, got {}", values[k]),
        )),
    }
}

/// Every index below `len`, naming the first that is not.
pub fn all_indices<I>(field: &str, values: &[I], len: usize) -> Checked
where
    I: TryInto<usize> + Copy + fmt::Display,
{
    for (k, &i) in values.iter().enumerate() {
        index(&format!("{field}[{k}]"), i, len)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Inner {
        rate: f32,
    }

    impl Validate for Inner {
        fn validate(&self) -> Checked {
            in_range("rate", self.rate, 0.0, 1.0)
        }
    }

    struct Outer {
        map: Inner,
        cells: Vec<Inner>,
    }

    impl Validate for Outer {
        fn validate(&self) -> Checked {
            nested("map", &self.map)?;
            each("cells", &self.cells)
        }
    }

    #[test]
    fn paths_name_the_nested_field() {
        let ok = Outer {
            map: Inner { rate: 0.5 },
            cells: vec![Inner { rate: 0.1 }],
        };
        assert_eq!(ok.validate(), Ok(()));
        let bad = Outer {
            map: Inner { rate: -1.0 },
            cells: vec![],
        };
        let e = bad.validate().unwrap_err();
        assert_eq!(e.field, "map.rate");
        assert_eq!(e.to_string(), "map.rate: must be in [0, 1], got -1");
        let bad = Outer {
            map: Inner { rate: 0.5 },
            cells: vec![Inner { rate: 0.5 }, Inner { rate: 2.0 }],
        };
        assert_eq!(bad.validate().unwrap_err().field, "cells[1].rate");
        assert_eq!(e.clone().under("brain").field, "brain.map.rate");
    }

    #[test]
    fn checks_reject_out_of_domain_values() {
        assert!(positive("x", 0.0).is_err());
        assert!(positive("x", f64::NAN).is_err());
        assert!(positive("x", 1e-300).is_ok());
        assert!(non_negative("x", 0.0).is_ok());
        assert!(in_range("x", 1.0, 0.0, 1.0).is_ok());
        assert!(inside("x", 1.0, 0.0, 1.0).is_err());
        assert!(above_up_to("x", 1.0, 0.0, 1.0).is_ok());
        assert!(above_up_to("x", 0.0, 0.0, 1.0).is_err());
        assert!(count("n", 5usize, 1, 4).is_err());
        assert!(count("n", -1i64, 0, 4).is_err());
        assert_eq!(
            index("links[0].to", 7u32, 3).unwrap_err().to_string(),
            "links[0].to: refers to item 7, but there are 3"
        );
        assert_eq!(
            all_finite("w", &[0.0, f32::INFINITY]).unwrap_err().field,
            "w[1]"
        );
        assert_eq!(all_indices("a", &[0u32, 3], 3).unwrap_err().field, "a[1]");
        assert!(length("a", 2, 3, "the number of places").is_err());
        assert_eq!(join("", "[2]"), "[2]");
    }
}
