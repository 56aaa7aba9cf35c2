//! Boundary-vector cells (RatInABox's `BoundaryVectorCells`, after Barry & Burgess 2007
//! and de Cothi & Barry 2020): a fan of rays every `dtheta` degrees finds the distance
//! d_k to the first boundary in each direction θ_k, and cell i fires
//!
//!   Σ_k G(d_k; μ_i, σ_d,i) · V(θ_k; φ_i, σ_θ,i)  /  Σ_k V(θ_k; 0, σ_θ,i)
//!
//! (G a Gaussian and V a von Mises curve, both of peak 1): 1 when a boundary lies at its
//! preferred distance in every direction, scaled to `[min_fr, max_fr]`. Egocentric cells
//! turn the fan with the robot. A ray's terms are skipped when the boundary is so far
//! that every cell's Gaussian is below e^−40 of its peak (beyond μ + √80 σ_d), which is
//! what makes a rate map of many cells cheap. In a rate map the row of every cell's term
//! for one (ray, distance) is computed once and added wherever it comes back (`terms.rs`):
//! along a row of points a wall parallel to it is at the same distance along each ray.

use std::f64::consts::TAU;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use animat_world::World;

use crate::distribution::Distribution;
use crate::error::{count, in_range, rates, CellError, Checked, MAX_CELLS};
use crate::fan::{Fan, Rays};
use crate::math::{exp, von_mises_exponent};
use crate::population::{check_name, Population, Scratch, Surroundings};
use crate::vector::{ReferenceFrame, Spec, VectorTuning};

/// The Gaussian exponent below which a ray's term is dropped: e^−40 ≈ 4·10⁻¹⁸.
const CUTOFF: f64 = 40.0;

/// Boundary-vector-cell parameters; defaults are RatInABox's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BoundaryVectorParams {
    /// Name (the trace channel is `cells.<name>`).
    pub name: String,
    /// Number of cells (with `given` tunings, their length).
    pub n: usize,
    /// The frame of the preferred directions.
    pub reference_frame: ReferenceFrame,
    /// Preferred distance (m), read by `tuning_distance_distribution`.
    pub tuning_distance: Vec<f64>,
    /// How the preferred distances are drawn.
    pub tuning_distance_distribution: Distribution,
    /// Distance width (m), read by `sigma_distance_distribution` (`diverging`: ξ, β).
    pub sigma_distance: Vec<f64>,
    /// How the distance widths are drawn.
    pub sigma_distance_distribution: Distribution,
    /// Preferred direction (degrees), read by `tuning_angle_distribution`.
    pub tuning_angle: Vec<f64>,
    /// How the preferred directions are drawn.
    pub tuning_angle_distribution: Distribution,
    /// Direction width (degrees), read by `sigma_angle_distribution`.
    pub sigma_angle: Vec<f64>,
    /// How the direction widths are drawn.
    pub sigma_angle_distribution: Distribution,
    /// The fan's angular step (degrees): ⌊360 / dtheta⌋ rays evenly spaced.
    pub dtheta: f64,
    /// Rate with no boundary in the field (Hz).
    pub min_fr: f64,
    /// Rate with a boundary at the preferred distance all around (Hz).
    pub max_fr: f64,
    /// Seed of the draws.
    pub seed: u64,
}

impl Default for BoundaryVectorParams {
    fn default() -> Self {
        Self {
            name: "boundary_vector".into(),
            n: 10,
            reference_frame: ReferenceFrame::Allocentric,
            tuning_distance: vec![0.05, 0.3],
            tuning_distance_distribution: Distribution::Uniform,
            sigma_distance: vec![0.08, 12.0],
            sigma_distance_distribution: Distribution::Diverging,
            tuning_angle: vec![0.0, 360.0],
            tuning_angle_distribution: Distribution::Uniform,
            sigma_angle: vec![10.0, 30.0],
            sigma_angle_distribution: Distribution::Uniform,
            dtheta: 2.0,
            min_fr: 0.0,
            max_fr: 1.0,
            seed: 0,
        }
    }
}

impl crate::error::Validate for BoundaryVectorParams {
    fn validate(&self) -> Checked {
        self.check()
    }
}

impl BoundaryVectorParams {
    /// The tuning fields.
    pub fn spec(&self) -> Spec<'_> {
        Spec {
            tuning_distance: (&self.tuning_distance, self.tuning_distance_distribution),
            sigma_distance: (&self.sigma_distance, self.sigma_distance_distribution),
            tuning_angle: (&self.tuning_angle, self.tuning_angle_distribution),
            sigma_angle: (&self.sigma_angle, self.sigma_angle_distribution),
        }
    }

    /// Checks every field, naming the first bad one.
    pub fn check(&self) -> Checked {
        check_name(&self.name)?;
        count("n", self.n, 1, MAX_CELLS)?;
        self.spec().check(self.n)?;
        in_range("dtheta", self.dtheta, 0.1, 90.0)?;
        rates(self.min_fr, self.max_fr)
    }
}

/// A population of boundary-vector cells.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundaryVectorCells {
    /// Parameters.
    pub params: BoundaryVectorParams,
    /// Each cell's tuning.
    pub tuning: VectorTuning,
    fan: Fan,
    /// Per cell: μ (m) and 1 / 2σ_d² (1/m²).
    mu: Vec<f32>,
    inv: Vec<f32>,
    /// Ray-major: `angular[k * n + i]`, the log of cell i's von Mises term for ray k.
    angular: Vec<f32>,
    /// Per cell: 1 / Σ_k V(θ_k; 0, σ_θ).
    norm: Vec<f32>,
    /// Beyond this distance (m) no cell hears a boundary.
    reach: f64,
    surroundings: Surroundings,
}

impl BoundaryVectorCells {
    /// Cells drawn from `params`, reading the boundaries of `world`.
    pub fn new(params: BoundaryVectorParams, world: &World) -> Result<Self, CellError> {
        params.check()?;
        let n = params.n;
        let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
        let tuning = params.spec().draw(n, &mut rng)?;
        let rays = (360.0 / params.dtheta).floor() as usize;
        let fan = Fan::new(rays);
        let step = TAU / rays as f64;
        let mut angular = vec![0.0; rays * n];
        let mut norm = vec![0.0; n];
        for i in 0..n {
            let (phi, sigma) = (tuning.tuning_angles[i], tuning.sigma_angles[i]);
            let mut total = 0.0;
            for k in 0..rays {
                let theta = k as f64 * step;
                angular[k * n + i] = von_mises_exponent(theta, phi, sigma) as f32;
                total += von_mises_exponent(theta, 0.0, sigma).exp();
            }
            norm[i] = (1.0 / total) as f32;
        }
        let reach = tuning
            .tuning_distances
            .iter()
            .zip(&tuning.sigma_distances)
            .map(|(m, s)| m + (2.0 * CUTOFF).sqrt() * s)
            .fold(0.0, f64::max);
        Ok(Self {
            mu: tuning.tuning_distances.iter().map(|&m| m as f32).collect(),
            inv: tuning
                .sigma_distances
                .iter()
                .map(|&s| (1.0 / (2.0 * s * s)) as f32)
                .collect(),
            params,
            tuning,
            fan,
            angular,
            norm,
            reach,
            surroundings: Surroundings::of(world)?,
        })
    }

    /// The fan's ray count.
    pub fn rays(&self) -> usize {
        self.fan.n
    }

    /// The boundary distance (m) along every ray of the fan from `pose` (infinite
    /// beyond the cells' reach): ray k points `k · 360° / rays` from east, or from the
    /// heading for egocentric cells.
    pub fn boundary_distances(&self, pose: [f64; 3], rays: &mut Rays, out: &mut Vec<f32>) {
        let offset = match self.params.reference_frame {
            ReferenceFrame::Allocentric => 0.0,
            ReferenceFrame::Egocentric => pose[2],
        };
        self.fan.turn(offset, rays);
        self.fan.cast(
            &self.surroundings.shapes,
            [pose[0], pose[1]],
            self.reach,
            rays,
            out,
        );
    }
}

impl BoundaryVectorCells {
    /// Every cell's term for ray `k` meeting a boundary at `d` (m), into `row`: the
    /// same arithmetic as the sum in `rates_at`, so a cached row adds the same bits.
    fn terms(&self, k: usize, d: f32, row: &mut [f32]) {
        let n = self.mu.len();
        let angular = &self.angular[k * n..(k + 1) * n];
        for (((t, &m), &inv), &lv) in row.iter_mut().zip(&self.mu).zip(&self.inv).zip(angular) {
            let e = d - m;
            *t = exp(lv - e * e * inv);
        }
    }
}

impl Population for BoundaryVectorCells {
    fn name(&self) -> &str {
        &self.params.name
    }

    fn kind(&self) -> &'static str {
        "boundary_vector"
    }

    fn len(&self) -> usize {
        self.mu.len()
    }

    fn prepare(&mut self, world: &World) -> Checked {
        self.surroundings.update(world).map(|_| ())
    }

    fn surroundings(&self) -> &Surroundings {
        &self.surroundings
    }

    fn rates_at(&self, pose: [f64; 3], s: &mut Scratch, out: &mut [f32]) {
        bvc_rates(self, pose, s, out)
    }
}

crate::wide_fn!(
    fn bvc_rates(cells: &BoundaryVectorCells, pose: [f64; 3], s: &mut Scratch, out: &mut [f32])
        => rates_body
);

#[inline(always)]
fn rates_body(cells: &BoundaryVectorCells, pose: [f64; 3], s: &mut Scratch, out: &mut [f32]) {
    cells.rates_in(pose, s, out)
}

impl BoundaryVectorCells {
    #[inline(always)]
    fn rates_in(&self, pose: [f64; 3], s: &mut Scratch, out: &mut [f32]) {
        let n = self.mu.len();
        let mut rays = std::mem::take(&mut s.rays);
        let mut fan = std::mem::take(&mut s.fan);
        let mut terms = s.terms.take();
        self.boundary_distances(pose, &mut fan, &mut rays);
        s.acc.clear();
        s.acc.resize(n, 0.0);
        // In a rate map the kernel's address names it in the cache: one map, one kernel.
        let owner = self.angular.as_ptr() as u64;
        for (k, &d) in rays.iter().enumerate() {
            if !d.is_finite() {
                continue;
            }
            if let Some(cache) = &mut terms {
                let row = cache.row(owner, n, k, d, |row| self.terms(k, d, row));
                for (a, &t) in s.acc.iter_mut().zip(row) {
                    *a += t;
                }
                continue;
            }
            let row = &self.angular[k * n..(k + 1) * n];
            for (((a, &m), &inv), &lv) in s.acc.iter_mut().zip(&self.mu).zip(&self.inv).zip(row) {
                let e = d - m;
                *a += exp(lv - e * e * inv);
            }
        }
        let (lo, hi) = (self.params.min_fr as f32, self.params.max_fr as f32);
        for ((o, &a), &z) in out.iter_mut().zip(&s.acc).zip(&self.norm) {
            *o = a * z * (hi - lo) + lo;
        }
        s.rays = rays;
        s.fan = fan;
        s.terms = terms;
    }
}
