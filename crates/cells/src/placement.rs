//! Where place-cell centres go, as RatInABox's `Environment.sample_positions` puts them,
//! but in the free space the robot can reach (a centre inside a wall, or in a room it
//! cannot enter, would never fire).

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::CellError;
use crate::population::Surroundings;
use crate::shapes::P2;

/// Where the centres are put (RatInABox's `place_cell_centres` names).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Centres {
    /// On a square grid over the reachable free space, each jittered by up to 0.45 of
    /// the grid step.
    #[default]
    UniformJitter,
    /// On a square grid over the reachable free space.
    Uniform,
    /// Drawn uniformly over the reachable free space.
    Random,
    /// Given one by one ([`crate::PlaceCells::with_centres`]).
    Given,
}

/// `n` centres placed by `how` in the region of the free space that holds `from`.
pub fn place(
    s: &Surroundings,
    from: P2,
    n: usize,
    how: Centres,
    rng: &mut ChaCha8Rng,
) -> Result<Vec<P2>, CellError> {
    let free = s.free();
    let shapes = &s.shapes;
    let region = free.region(from);
    if region == 0 {
        return Err(CellError::new(
            "world",
            format!(
                "the robot at ({:.3}, {:.3}) stands in no free space",
                from[0], from[1]
            ),
        ));
    }
    if how == Centres::Random {
        return free.sample(shapes, region, n, rng);
    }
    let cell_area = free.resolution * free.resolution;
    let area = free.label.iter().filter(|&&l| l == region).count() as f64 * cell_area;
    let delta = (area / n as f64).sqrt();
    let [w, h] = shapes.size;
    let (kx, ky) = ((w / delta).floor() as usize, (h / delta).floor() as usize);
    let axis = |k: usize, len: f64| -> Vec<f64> {
        // numpy's linspace(delta / 2, len - delta / 2, k).
        match k {
            0 => Vec::new(),
            1 => vec![delta / 2.0],
            _ => (0..k)
                .map(|i| delta / 2.0 + (len - delta) * i as f64 / (k - 1) as f64)
                .collect(),
        }
    };
    let (xs, ys) = (axis(kx, w), axis(ky, h));
    let inside = |p: P2| free.contains(shapes, p, region);
    let mut grid: Vec<P2> = ys
        .iter()
        .flat_map(|&y| xs.iter().map(move |&x| [x, y]))
        .filter(|&p| inside(p))
        .collect();
    grid.truncate(n);
    // A jitter that would leave the free space is drawn again, a few times, else dropped.
    let jitter = |p: P2, amp: f64, rng: &mut ChaCha8Rng| -> P2 {
        for _ in 0..32 {
            let q = [
                p[0] + amp * (2.0 * rng.random::<f64>() - 1.0),
                p[1] + amp * (2.0 * rng.random::<f64>() - 1.0),
            ];
            if inside(q) {
                return q;
            }
        }
        p
    };
    if how == Centres::UniformJitter {
        for p in grid.iter_mut() {
            *p = jitter(*p, 0.45 * delta, rng);
        }
    }
    if grid.is_empty() {
        return free.sample(shapes, region, n, rng);
    }
    // The ones the grid could not hold: copies of grid points, jittered by half as much.
    let uniform = grid.len();
    while grid.len() < n {
        let p = grid[rng.random_range(0..uniform)];
        grid.push(jitter(p, 0.45 * delta / 2.0, rng));
    }
    Ok(grid)
}
