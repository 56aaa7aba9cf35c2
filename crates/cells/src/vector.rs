//! What boundary-vector and object-vector cells share (RatInABox's `VectorCells`): each
//! cell prefers a distance (a Gaussian of width σ_d around `tuning_distance`) in a
//! direction (a von Mises curve of width σ_θ around `tuning_angle`), in the room's frame
//! (`allocentric`) or the robot's (`egocentric`: 0° is straight ahead, 90° its left).

use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::distribution::Distribution;
use crate::error::{CellError, Checked, MAX_LENGTH};

/// The frame the preferred directions are in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReferenceFrame {
    /// The room's: 0° is +x (east), counter-clockwise.
    #[default]
    Allocentric,
    /// The robot's: 0° is its heading, counter-clockwise.
    Egocentric,
}

/// The tuning fields as given (borrowed from a parameter struct).
#[derive(Clone, Copy, Debug)]
pub struct Spec<'a> {
    /// Preferred distances (m) and their distribution.
    pub tuning_distance: (&'a [f64], Distribution),
    /// Distance widths (m) and their distribution (`diverging`, `hartley`: (ξ, β)).
    pub sigma_distance: (&'a [f64], Distribution),
    /// Preferred directions (degrees) and their distribution.
    pub tuning_angle: (&'a [f64], Distribution),
    /// Direction widths (degrees) and their distribution.
    pub sigma_angle: (&'a [f64], Distribution),
}

/// Each cell's drawn tuning.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VectorTuning {
    /// Preferred distance (m).
    pub tuning_distances: Vec<f64>,
    /// Distance width σ_d (m).
    pub sigma_distances: Vec<f64>,
    /// Preferred direction (rad).
    pub tuning_angles: Vec<f64>,
    /// Direction width σ_θ (rad).
    pub sigma_angles: Vec<f64>,
}

impl Spec<'_> {
    /// Checks the fields for `n` cells.
    pub fn check(&self, n: usize) -> Checked {
        let fields = [
            ("tuning_distance", self.tuning_distance),
            ("sigma_distance", self.sigma_distance),
            ("tuning_angle", self.tuning_angle),
            ("sigma_angle", self.sigma_angle),
        ];
        for (name, (values, d)) in fields {
            if d.diverges() && name != "sigma_distance" {
                return Err(CellError::new(
                    format!("{name}_distribution"),
                    format!("\"{}\" applies to sigma_distance only", d.name()),
                ));
            }
            d.check(name, values, n)?;
            // A width drawn from a bounded distribution is positive for every seed only
            // if its whole range is (else one seed would accept what another refuses).
            let bounded = matches!(
                d,
                Distribution::Uniform
                    | Distribution::Delta
                    | Distribution::Modules
                    | Distribution::Given
            );
            let low = match (d, values) {
                (Distribution::Uniform, [p]) => 0.5 * p,
                _ => values.iter().copied().fold(f64::INFINITY, f64::min),
            };
            if name.starts_with("sigma") && bounded && low <= 0.0 {
                return Err(CellError::new(
                    name,
                    format!("is a width: every value it can draw must be positive, got {values:?}"),
                ));
            }
        }
        Ok(())
    }

    /// Draws `n` cells' tunings (after [`Spec::check`]); a draw out of its domain (a
    /// negative width) is an error naming the field.
    pub fn draw(&self, n: usize, rng: &mut ChaCha8Rng) -> Result<VectorTuning, CellError> {
        let (v, d) = self.tuning_distance;
        // RatInABox bounds the preferred distance at 0 (|d|).
        let tuning_distances: Vec<f64> = d.sample(v, n, rng).iter().map(|x| x.abs()).collect();
        let (v, d) = self.sigma_distance;
        let sigma_distances: Vec<f64> = match d {
            Distribution::Diverging => tuning_distances.iter().map(|t| v[0] + t / v[1]).collect(),
            Distribution::Hartley => tuning_distances
                .iter()
                .map(|t| (t / v[1] + 1.0) * v[0])
                .collect(),
            _ => d.sample(v, n, rng),
        };
        let (v, d) = self.tuning_angle;
        let tuning_angles: Vec<f64> = d.sample(v, n, rng).iter().map(|a| a.to_radians()).collect();
        let (v, d) = self.sigma_angle;
        let sigma_angles: Vec<f64> = d.sample(v, n, rng).iter().map(|a| a.to_radians()).collect();
        let positive = |name: &str, xs: &[f64], max: f64| -> Checked {
            for (i, &x) in xs.iter().enumerate() {
                if !(x > 0.0 && x <= max) {
                    return Err(CellError::new(
                        name,
                        format!("gives cell {i} a width of {x}, which must be in (0, {max}]"),
                    ));
                }
            }
            Ok(())
        };
        positive("sigma_distance", &sigma_distances, MAX_LENGTH)?;
        positive("sigma_angle", &sigma_angles, std::f64::consts::TAU)?;
        if let Some((i, x)) = tuning_distances
            .iter()
            .enumerate()
            .find(|(_, x)| **x > MAX_LENGTH)
        {
            return Err(CellError::new(
                "tuning_distance",
                format!("gives cell {i} a distance of {x} m, beyond {MAX_LENGTH} m"),
            ));
        }
        Ok(VectorTuning {
            tuning_distances,
            sigma_distances,
            tuning_angles,
            sigma_angles,
        })
    }
}
