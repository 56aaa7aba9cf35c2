//! The one error of this crate is the project's `FieldError` (a value out of its domain,
//! named by the dotted path of its field: `widths`, `gridscale[2]`, `centres[3][0]`),
//! here called `CellError`, and the small checks the parameter structs share. The
//! bindings turn it into a `ParameterError`.

pub use animat_brain::check::{join, Checked, FieldError as CellError, Validate};

/// The most cells one population may hold (its rates are recorded every step).
pub const MAX_CELLS: usize = 100_000;

/// A finite number.
pub fn finite(field: &str, v: f64) -> Checked<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(CellError::new(
            field,
            format!("must be a finite number, got {v}"),
        ))
    }
}

/// A finite number above 0 and at most `max`.
pub fn positive(field: &str, v: f64, max: f64) -> Checked<f64> {
    finite(field, v)?;
    if v > 0.0 && v <= max {
        Ok(v)
    } else if max == f64::MAX {
        Err(CellError::new(field, format!("must be positive, got {v}")))
    } else {
        Err(CellError::new(
            field,
            format!("must be in (0, {max}], got {v}"),
        ))
    }
}

/// A finite number in `[lo, hi]`.
pub fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Checked<f64> {
    finite(field, v)?;
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else if hi == f64::MAX {
        Err(CellError::new(
            field,
            format!("must be at least {lo}, got {v}"),
        ))
    } else {
        Err(CellError::new(
            field,
            format!("must be in [{lo}, {hi}], got {v}"),
        ))
    }
}

/// A count in `[lo, hi]`.
pub fn count(field: &str, v: usize, lo: usize, hi: usize) -> Checked<usize> {
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(CellError::new(
            field,
            format!("must be a count in [{lo}, {hi}], got {v}"),
        ))
    }
}

/// The firing-rate range: `0 <= min_fr <= max_fr`, both finite and bounded.
pub fn rates(min_fr: f64, max_fr: f64) -> Checked {
    in_range("min_fr", min_fr, 0.0, MAX_RATE)?;
    in_range("max_fr", max_fr, 0.0, MAX_RATE)?;
    if min_fr > max_fr {
        return Err(CellError::new(
            "min_fr",
            format!("must be at most max_fr ({max_fr} Hz), got {min_fr}"),
        ));
    }
    Ok(())
}

/// The highest firing rate a cell may be given (Hz).
pub const MAX_RATE: f64 = 10_000.0;

/// The longest length a tuning may name (m): the world's largest arena side.
pub const MAX_LENGTH: f64 = animat_world::limits::MAX_ARENA_SIZE;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_join_and_errors_name_them() {
        assert_eq!(join("a", "b"), "a.b");
        assert_eq!(join("a", "[0]"), "a[0]");
        assert_eq!(join("", "b"), "b");
        let e = positive("widths", -1.0, 10.0).unwrap_err().under("params");
        assert_eq!(e.field, "params.widths");
        assert_eq!(e.to_string(), "params.widths: must be in (0, 10], got -1");
        assert!(finite("x", f64::NAN).is_err());
        assert!(rates(2.0, 1.0).unwrap_err().field == "min_fr");
        assert!(count("n", 0, 1, 5).is_err());
        assert!(in_range("a", 0.5, 0.0, 1.0).is_ok());
    }
}
