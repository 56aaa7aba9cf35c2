//! Place cells that learn the current place code (paper 000, Section II; Fig. 1) and
//! the product space that merges "what" and "where" into that code.

use serde::{Deserialize, Serialize};

use crate::check::{
    above_up_to, all_finite, count, inside, length, positive, Checked, FieldError, Validate,
};

/// The most place cells: a place with its transitions and their synapses of the
/// cognitive map costs about a kilobyte, and the goal gradient visits every transition.
pub const MAX_PLACES: usize = 100_000;

/// The most azimuth bins of the product space: a tenth of a degree each.
pub const MAX_BINS: u32 = 3600;

/// A sparse code: (index, activity) sorted by index.
pub type Code = Vec<(u32, f32)>;

/// The product space of landmarks × azimuths ("what and where", Fig. 1): a landmark
/// recognised at level L in absolute azimuth θ activates the neurons (landmark, bin a)
/// by L·exp(−Δ(a, θ)²/2σ²).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProductSpace {
    /// Azimuth bins around the circle, in 4..=[`MAX_BINS`].
    pub bins: u32,
    /// Width σ of the azimuth tuning (rad), in (0, π).
    pub sigma: f32,
}

impl Validate for ProductSpace {
    fn validate(&self) -> Checked {
        count("bins", self.bins, 4, MAX_BINS as u64)?;
        inside("sigma", self.sigma, 0.0, std::f64::consts::PI)
    }
}

/// A sparse code's entries finite and sorted by strictly increasing index, as the
/// place cells' merge of two codes needs them.
pub fn check_code(field: &str, code: &Code) -> Checked {
    for (k, &(i, v)) in code.iter().enumerate() {
        if !v.is_finite() {
            return Err(FieldError::new(
                format!("{field}[{k}]"),
                format!("must hold a finite activity, got {v}"),
            ));
        }
        if k > 0 && i <= code[k - 1].0 {
            return Err(FieldError::new(
                format!("{field}[{k}]"),
                format!(
                    "index {i} after {}: a code is sorted by increasing index",
                    code[k - 1].0
                ),
            ));
        }
    }
    Ok(())
}

impl Default for ProductSpace {
    fn default() -> Self {
        Self {
            bins: 72,
            sigma: 10f32.to_radians(),
        }
    }
}

impl ProductSpace {
    /// Encodes sightings (landmark id, recognition level, absolute azimuth) into `out`.
    pub fn encode(&self, sightings: impl Iterator<Item = (u32, f32, f32)>, out: &mut Code) {
        out.clear();
        let width = std::f32::consts::TAU / self.bins as f32;
        let reach = ((3.0 * self.sigma) / width).ceil() as i64;
        for (id, level, az) in sightings {
            let centre = (az.rem_euclid(std::f32::consts::TAU) / width).floor() as i64;
            for d in -reach..=reach {
                let bin = (centre + d).rem_euclid(self.bins as i64) as u32;
                let a = (bin as f32 + 0.5) * width;
                let delta = wrap(a - az);
                let v = level * (-delta * delta / (2.0 * self.sigma * self.sigma)).exp();
                // An identity too large for the code's neurons has none (never in practice:
                // identities are landmark indices).
                let neuron = id.checked_mul(self.bins).and_then(|n| n.checked_add(bin));
                if let (true, Some(n)) = (v > 1e-3, neuron) {
                    out.push((n, v));
                }
            }
        }
        out.sort_by_key(|e| e.0);
        // Several interpretations may hit the same neuron: keep the strongest.
        out.dedup_by(|b, a| {
            if a.0 == b.0 {
                a.1 = a.1.max(b.1);
                true
            } else {
                false
            }
        });
    }
}

fn wrap(a: f32) -> f32 {
    let t = std::f32::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f32::consts::PI {
        r - t
    } else {
        r
    }
}

/// Place cells over a sparse code, recruited when every activity is under `vigilance`.
/// A cell learns the code of its place in one shot; its activity is the code's
/// projection on the learned one, Σ w·x / Σ w², or (with `cosine`) their cosine
/// Σ w·x / (|w|·|x|), clipped to [0, 1]: 1 at the learned place and decreasing as the
/// code drifts away (the localisation gradient). The cosine also counts landmarks seen
/// now but not at learning against the place.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaceCells {
    /// Recruitment threshold.
    pub vigilance: f32,
    /// Largest number of cells.
    pub max_cells: usize,
    /// Cosine similarity instead of the projection.
    #[serde(default)]
    pub cosine: bool,
    /// Learned codes.
    pub prototypes: Vec<Code>,
    norms: Vec<f32>,
}

impl Validate for PlaceCells {
    /// The vigilance and the size bound in their domains; one finite, non-negative norm
    /// per prototype; prototypes that are sorted codes.
    fn validate(&self) -> Checked {
        above_up_to("vigilance", self.vigilance, 0.0, 1.0)?;
        count("max_cells", self.max_cells, 1, MAX_PLACES as u64)?;
        length(
            "norms",
            self.norms.len(),
            self.prototypes.len(),
            "the number of prototypes",
        )?;
        for (k, code) in self.prototypes.iter().enumerate() {
            check_code(&format!("prototypes[{k}]"), code)?;
        }
        all_finite("norms", &self.norms)?;
        match self.norms.iter().position(|&n| n < 0.0) {
            Some(k) => Err(FieldError::new(
                format!("norms[{k}]"),
                format!("must be non-negative, got {}", self.norms[k]),
            )),
            None => Ok(()),
        }
    }
}

impl PlaceCells {
    /// No cells yet.
    pub fn new(vigilance: f32, max_cells: usize) -> Self {
        Self {
            vigilance,
            max_cells,
            cosine: false,
            prototypes: Vec::new(),
            norms: Vec::new(),
        }
    }

    /// The same cells comparing codes by cosine (`true`) or projection.
    pub fn with_cosine(mut self, cosine: bool) -> Self {
        self.cosine = cosine;
        self
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.prototypes.len()
    }

    /// Whether none is recruited.
    pub fn is_empty(&self) -> bool {
        self.prototypes.is_empty()
    }

    /// Activities of every cell for the code `x`.
    pub fn activities(&self, x: &Code, out: &mut Vec<f32>) {
        out.clear();
        let xn: f32 = if self.cosine {
            x.iter().map(|e| e.1 * e.1).sum::<f32>().sqrt()
        } else {
            0.0
        };
        for (w, &norm) in self.prototypes.iter().zip(&self.norms) {
            let (mut i, mut j, mut dot) = (0, 0, 0.0_f32);
            while i < w.len() && j < x.len() {
                match w[i].0.cmp(&x[j].0) {
                    std::cmp::Ordering::Less => i += 1,
                    std::cmp::Ordering::Greater => j += 1,
                    std::cmp::Ordering::Equal => {
                        dot += w[i].1 * x[j].1;
                        i += 1;
                        j += 1;
                    }
                }
            }
            let a = match (self.cosine, norm > 0.0) {
                (_, false) => 0.0,
                (false, true) => dot / norm,
                (true, true) if xn > 0.0 => dot / (norm.sqrt() * xn),
                (true, true) => 0.0,
            };
            out.push(a.clamp(0.0, 1.0));
        }
    }

    /// Recruits a cell for `x` when every activity is under the vigilance (and `x` is
    /// not empty). Returns its index; `activities` is updated to include it.
    pub fn learn(&mut self, x: &Code, activities: &mut Vec<f32>) -> Option<usize> {
        let max = activities.iter().copied().fold(0.0_f32, f32::max);
        if max >= self.vigilance || x.is_empty() || self.len() >= self.max_cells {
            return None;
        }
        self.norms.push(x.iter().map(|e| e.1 * e.1).sum());
        self.prototypes.push(x.clone());
        activities.push(1.0);
        Some(self.len() - 1)
    }
}

/// Gaussian place cells of the true position: "any system providing a localization
/// gradient" (Section III). Recruited at the current position under the vigilance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IdealPlaceCells {
    /// Field width σ (m).
    pub sigma: f32,
    /// Recruitment threshold.
    pub vigilance: f32,
    /// Largest number of cells.
    pub max_cells: usize,
    /// Field centres (m).
    pub centres: Vec<[f32; 2]>,
}

impl Validate for IdealPlaceCells {
    fn validate(&self) -> Checked {
        positive("sigma", self.sigma)?;
        above_up_to("vigilance", self.vigilance, 0.0, 1.0)?;
        count("max_cells", self.max_cells, 1, MAX_PLACES as u64)?;
        for (k, c) in self.centres.iter().enumerate() {
            all_finite(&format!("centres[{k}]"), c)?;
        }
        Ok(())
    }
}

impl IdealPlaceCells {
    /// Activities exp(−d²/2σ²) at position `p`.
    pub fn activities(&self, p: [f32; 2], out: &mut Vec<f32>) {
        out.clear();
        let s2 = 2.0 * self.sigma * self.sigma;
        out.extend(self.centres.iter().map(|c| {
            let d2 = (c[0] - p[0]).powi(2) + (c[1] - p[1]).powi(2);
            (-d2 / s2).exp()
        }));
    }

    /// Recruits a cell at `p` when every activity is under the vigilance.
    pub fn learn(&mut self, p: [f32; 2], activities: &mut Vec<f32>) -> Option<usize> {
        let max = activities.iter().copied().fold(0.0_f32, f32::max);
        if max >= self.vigilance || self.centres.len() >= self.max_cells {
            return None;
        }
        self.centres.push(p);
        activities.push(1.0);
        Some(self.centres.len() - 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn product_space_overlap_is_the_azimuth_similarity() {
        let ps = ProductSpace::default();
        let mut x = Code::new();
        let mut y = Code::new();
        ps.encode([(3, 1.0, 0.5)].into_iter(), &mut x);
        ps.encode([(3, 1.0, 0.5 + 10f32.to_radians())].into_iter(), &mut y);
        let mut cells = PlaceCells::new(0.5, 10);
        let mut act = Vec::new();
        cells.activities(&x, &mut act);
        assert_eq!(cells.learn(&x, &mut act), Some(0));
        cells.activities(&x, &mut act);
        assert!((act[0] - 1.0).abs() < 1e-6);
        cells.activities(&y, &mut act);
        // Two Gaussian bumps 10° apart with σ = 10°: overlap ≈ exp(−δ²/4σ²) = e^(−1/4).
        assert!((act[0] - (-0.25f32).exp()).abs() < 0.03, "{}", act[0]);
        // Another landmark at the same azimuth is another "what": no overlap.
        ps.encode([(4, 1.0, 0.5)].into_iter(), &mut y);
        cells.activities(&y, &mut act);
        assert_eq!(act[0], 0.0);
    }

    #[test]
    fn recruitment_obeys_the_vigilance() {
        let mut cells = IdealPlaceCells {
            sigma: 0.5,
            vigilance: 0.6,
            max_cells: 100,
            centres: vec![],
        };
        let mut act = Vec::new();
        cells.activities([1.0, 1.0], &mut act);
        assert_eq!(cells.learn([1.0, 1.0], &mut act), Some(0));
        // 0.4 m away: exp(−0.16/0.5) = 0.73 ≥ 0.6: no new cell.
        cells.activities([1.4, 1.0], &mut act);
        assert!((act[0] - (-0.32f32).exp()).abs() < 1e-6);
        assert_eq!(cells.learn([1.4, 1.0], &mut act), None);
        // 0.6 m away: exp(−0.36/0.5) = 0.49 < 0.6: a new cell.
        cells.activities([1.6, 1.0], &mut act);
        assert_eq!(cells.learn([1.6, 1.0], &mut act), Some(1));
    }
}
