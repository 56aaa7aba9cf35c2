//! The grid of a rate map over the reachable free space, and the map it evaluates: every
//! unit's value at every inside point, in parallel. Each point is computed on its own, so
//! the map is the same bits whatever the number of threads.

use rayon::prelude::*;

use crate::error::CellError;
use crate::free_space::FreeSpace;
use crate::shapes::{Shapes, P2};

/// The most values (points × units) one map may hold: 2^27 f32, 512 MiB.
pub const MAX_MAP_VALUES: usize = 1 << 27;

/// The finest grid a map may be evaluated on (m).
pub const MIN_RESOLUTION: f64 = 1e-3;

/// Rates over a grid: cell `(iy, ix)` is centred at `((ix + ½)·res, (iy + ½)·res)`.
#[derive(Clone, Debug, PartialEq)]
pub struct RateMap {
    /// Cell side (m).
    pub resolution: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Units per point.
    pub units: usize,
    /// The heading the map was evaluated at (rad).
    pub heading: f64,
    /// Point-major rates: `data[(iy * nx + ix) * units + u]` (Hz, or the unit's
    /// activity for a brain); NaN where the point is not reachable free space.
    pub data: Vec<f32>,
}

impl RateMap {
    /// Unit `u`'s rate at cell `(iy, ix)`.
    pub fn at(&self, u: usize, iy: usize, ix: usize) -> f32 {
        self.data[(iy * self.nx + ix) * self.units + u]
    }
}

/// The grid of a map and which of its points are reachable free space.
#[derive(Clone, Debug, PartialEq)]
pub struct MapGrid {
    /// Cell side (m).
    pub resolution: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Whether each cell's centre (row-major) is reachable free space.
    pub inside: Vec<bool>,
}

impl MapGrid {
    /// The grid at `resolution` (m) over `shapes`, its inside the part of the free
    /// space `free` connected to `from` (the robot's position).
    pub fn new(
        shapes: &Shapes,
        free: &FreeSpace,
        from: P2,
        resolution: f64,
    ) -> Result<Self, CellError> {
        crate::error::finite("resolution", resolution)?;
        let [w, h] = shapes.size;
        if !(MIN_RESOLUTION..=w.max(h)).contains(&resolution) {
            return Err(CellError::new(
                "resolution",
                format!(
                    "must be in [{MIN_RESOLUTION}, {}] m, got {resolution}",
                    w.max(h)
                ),
            ));
        }
        let nx = (w / resolution).ceil().max(1.0) as usize;
        let ny = (h / resolution).ceil().max(1.0) as usize;
        if nx.saturating_mul(ny) > MAX_MAP_VALUES {
            return Err(CellError::new(
                "resolution",
                format!("{resolution} m gives {nx} × {ny} points, more than {MAX_MAP_VALUES}"),
            ));
        }
        let region = free.region(from);
        let inside = (0..nx * ny)
            .into_par_iter()
            .with_min_len(256)
            .map(|c| free.contains(shapes, crate::free_space::centre(c, nx, resolution), region))
            .collect();
        Ok(Self {
            resolution,
            nx,
            ny,
            inside,
        })
    }

    /// Centre of cell `c` (m).
    pub fn centre(&self, c: usize) -> P2 {
        crate::free_space::centre(c, self.nx, self.resolution)
    }

    /// Evaluates `units` values at every inside point with `eval(state, point, out)`,
    /// each thread's `state` made by `init`, on `threads` threads (0: rayon's default).
    pub fn evaluate<S, I, E>(
        &self,
        units: usize,
        heading: f64,
        threads: usize,
        init: I,
        eval: E,
    ) -> Result<RateMap, CellError>
    where
        I: Fn() -> S + Sync + Send,
        E: Fn(&mut S, P2, &mut [f32]) + Sync + Send,
    {
        let points = self.nx * self.ny;
        if points.saturating_mul(units.max(1)) > MAX_MAP_VALUES {
            return Err(CellError::new(
                "resolution",
                format!(
                    "{points} points × {units} units is more than {MAX_MAP_VALUES} values; \
                     use a coarser resolution"
                ),
            ));
        }
        let mut data = vec![f32::NAN; points * units];
        if units > 0 {
            let run = |data: &mut Vec<f32>| {
                data.par_chunks_mut(units)
                    .enumerate()
                    .with_min_len(32)
                    .for_each_init(&init, |s, (c, out)| {
                        if self.inside[c] {
                            eval(s, self.centre(c), out);
                        }
                    });
            };
            in_pool(threads, || run(&mut data))?;
        }
        Ok(RateMap {
            resolution: self.resolution,
            nx: self.nx,
            ny: self.ny,
            units,
            heading,
            data,
        })
    }
}

/// Runs `f` on a pool of `threads` threads (0: the global pool).
pub fn in_pool<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> Result<R, CellError> {
    if threads == 0 {
        return Ok(f());
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| {
            CellError::new("threads", format!("could not start {threads} threads: {e}"))
        })?;
    Ok(pool.install(f))
}
