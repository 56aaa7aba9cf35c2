//! How a per-cell tuning value is drawn, in RatInABox's words (`utils.distribution_sampler`):
//! a parameter is a list of numbers and the name of a distribution that reads them.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution as _, StandardNormal};
use serde::{Deserialize, Serialize};

use crate::error::{CellError, Checked};

/// The distribution a tuning value is drawn from; what its numbers mean.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Distribution {
    /// `(low, high)`, or `(p)` for `(0.5 p, 1.5 p)`: uniform draws.
    #[default]
    Uniform,
    /// `(m1, m2, …)`: the cells split into equal modules in order, the remainder in the
    /// last one.
    Modules,
    /// `(v)`: every cell has v.
    Delta,
    /// `(loc, scale)`: normal draws.
    Normal,
    /// `(low, high)`: n values evenly spaced on a log scale, in order (no draw).
    Logarithmic,
    /// `(scale)`: Rayleigh draws.
    Rayleigh,
    /// One value per cell, as given.
    Given,
    /// `(xi, beta)`, for `sigma_distance` only: σ_d = ξ + d/β of each cell's tuning
    /// distance d (RatInABox 1.15's `diverging`).
    Diverging,
    /// `(xi, beta)`, for `sigma_distance` only: σ_d = (d/β + 1)·ξ (Hartley et al. 2000,
    /// Barry & Burgess 2007).
    Hartley,
}

impl Distribution {
    /// The snake-case name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Uniform => "uniform",
            Self::Modules => "modules",
            Self::Delta => "delta",
            Self::Normal => "normal",
            Self::Logarithmic => "logarithmic",
            Self::Rayleigh => "rayleigh",
            Self::Given => "given",
            Self::Diverging => "diverging",
            Self::Hartley => "hartley",
        }
    }

    /// Checks that `values` (the field `field`) suit this distribution for `n` cells.
    pub fn check(self, field: &str, values: &[f64], n: usize) -> Checked {
        for (i, v) in values.iter().enumerate() {
            crate::error::finite(&format!("{field}[{i}]"), *v)?;
        }
        let want = |ok: bool, what: &str| {
            if ok {
                Ok(())
            } else {
                Err(CellError::new(
                    field,
                    format!(
                        "the {} distribution takes {what}, got {} value(s)",
                        self.name(),
                        values.len()
                    ),
                ))
            }
        };
        match self {
            Self::Uniform => {
                want(matches!(values.len(), 1 | 2), "(low, high) or (p)")?;
                ordered(field, values)
            }
            Self::Modules => want(!values.is_empty(), "at least one module value"),
            Self::Delta => want(values.len() == 1, "one value"),
            Self::Normal => {
                want(values.len() == 2, "(loc, scale)")?;
                crate::error::in_range(&format!("{field}[1]"), values[1], 0.0, f64::MAX).map(|_| ())
            }
            Self::Logarithmic => {
                want(values.len() == 2, "(low, high)")?;
                for (i, v) in values.iter().enumerate() {
                    crate::error::positive(&format!("{field}[{i}]"), *v, f64::MAX)?;
                }
                ordered(field, values)
            }
            Self::Rayleigh => {
                want(values.len() == 1, "(scale)")?;
                crate::error::in_range(&format!("{field}[0]"), values[0], 0.0, f64::MAX).map(|_| ())
            }
            Self::Given => want(values.len() == n, &format!("one value per cell ({n})")),
            Self::Diverging | Self::Hartley => {
                want(values.len() == 2, "(xi, beta)")?;
                crate::error::in_range(&format!("{field}[0]"), values[0], 0.0, f64::MAX)?;
                crate::error::positive(&format!("{field}[1]"), values[1], f64::MAX).map(|_| ())
            }
        }
    }

    /// `n` values (after [`Distribution::check`]).
    pub fn sample(self, values: &[f64], n: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
        match self {
            Self::Uniform => {
                let (lo, hi) = match values {
                    [p] => (0.5 * p, 1.5 * p),
                    [lo, hi, ..] => (*lo, *hi),
                    [] => (0.0, 0.0),
                };
                (0..n)
                    .map(|_| lo + (hi - lo) * rng.random::<f64>())
                    .collect()
            }
            Self::Modules => {
                let m = values.len().max(1);
                let per = n / m;
                (0..n)
                    .map(|i| {
                        let k = i.checked_div(per).map_or(m - 1, |q| q.min(m - 1));
                        values.get(k).copied().unwrap_or(0.0)
                    })
                    .collect()
            }
            Self::Delta => vec![values.first().copied().unwrap_or(0.0); n],
            Self::Normal => (0..n)
                .map(|_| {
                    let z: f64 = StandardNormal.sample(rng);
                    values[0] + values[1] * z
                })
                .collect(),
            Self::Logarithmic => {
                let (a, b) = (values[0].log10(), values[1].log10());
                (0..n)
                    .map(|i| {
                        let t = if n > 1 {
                            i as f64 / (n - 1) as f64
                        } else {
                            0.0
                        };
                        10f64.powf(a + t * (b - a))
                    })
                    .collect()
            }
            Self::Rayleigh => (0..n)
                .map(|_| values[0] * (-2.0 * (1.0 - rng.random::<f64>()).ln()).sqrt())
                .collect(),
            Self::Given => values.to_vec(),
            // Read by the vector cells from their tuning distances.
            Self::Diverging | Self::Hartley => vec![values.first().copied().unwrap_or(0.0); n],
        }
    }

    /// Whether the values depend on each cell's tuning distance.
    pub fn diverges(self) -> bool {
        matches!(self, Self::Diverging | Self::Hartley)
    }
}

/// A (low, high) pair with low ≤ high (a single value is not a range).
fn ordered(field: &str, values: &[f64]) -> Result<(), CellError> {
    match values {
        [lo, hi] if lo > hi => Err(CellError::new(
            format!("{field}[0]"),
            format!("the range's low end ({lo}) is above its high end ({hi})"),
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn modules_split_in_order_with_the_remainder_last() {
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let v = Distribution::Modules.sample(&[0.3, 0.5, 0.8], 8, &mut rng);
        assert_eq!(v, vec![0.3, 0.3, 0.5, 0.5, 0.8, 0.8, 0.8, 0.8]);
        let u = Distribution::Uniform.sample(&[2.0], 1000, &mut rng);
        assert!(u.iter().all(|&x| (1.0..3.0).contains(&x)));
        let l = Distribution::Logarithmic.sample(&[0.1, 10.0], 3, &mut rng);
        assert!((l[1] - 1.0).abs() < 1e-12);
        assert!(Distribution::Given.check("g", &[1.0, 2.0], 3).is_err());
        let e = Distribution::Uniform
            .check("g", &[1.0, f64::NAN], 3)
            .unwrap_err();
        assert_eq!(e.field, "g[1]");
    }

    #[test]
    fn a_range_runs_from_low_to_high() {
        for d in [Distribution::Uniform, Distribution::Logarithmic] {
            let e = d.check("gridscale", &[0.8, 0.3], 3).unwrap_err();
            assert_eq!(e.field, "gridscale[0]");
            assert!(e.message.contains("above its high end"), "{e:?}");
            assert!(d.check("gridscale", &[0.3, 0.8], 3).is_ok());
        }
        // An unbounded check says so, without the largest float in full.
        let e = Distribution::Normal
            .check("g", &[0.5, -0.1], 3)
            .unwrap_err();
        assert_eq!(e.message, "must be at least 0, got -0.1");
    }
}
