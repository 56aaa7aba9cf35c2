//! What every population of cells is: a named set of units whose firing rates (Hz)
//! are a function of the robot's pose and of the world's obstacles, which it reads once
//! per geometry (`prepare`) and then evaluates at any pose (`rates_at`), from many
//! threads at once (rate maps).

use std::sync::{Arc, Mutex, OnceLock};

use animat_world::World;

use crate::error::{CellError, Checked};
use crate::free_space::FreeSpace;
use crate::map_grid::MapGrid;
use crate::shadow::Sight;
use crate::shapes::{Shapes, P2};

/// The obstacles a population was prepared with, their free space (labelled on first
/// use: only sampling and rate maps need it) and the grid of its last rate map (made
/// again only for another resolution or another region).
#[derive(Debug, Default)]
pub struct Surroundings {
    /// The world's static obstacles.
    pub shapes: Shapes,
    free: OnceLock<FreeSpace>,
    grid: Mutex<Option<(u64, u32, Arc<MapGrid>)>>,
}

impl Clone for Surroundings {
    fn clone(&self) -> Self {
        Self {
            shapes: self.shapes.clone(),
            free: self.free.clone(),
            grid: Mutex::new(None),
        }
    }
}

impl PartialEq for Surroundings {
    fn eq(&self, other: &Self) -> bool {
        self.shapes == other.shapes
    }
}

impl Surroundings {
    /// The surroundings of `world` now.
    pub fn of(world: &World) -> Result<Self, CellError> {
        Ok(Self::from_shapes(Shapes::of(world)?))
    }

    /// Surroundings from their obstacles.
    pub fn from_shapes(shapes: Shapes) -> Self {
        Self {
            shapes,
            free: OnceLock::new(),
            grid: Mutex::new(None),
        }
    }

    /// The free space, labelled by connected region.
    pub fn free(&self) -> &FreeSpace {
        self.free.get_or_init(|| FreeSpace::new(&self.shapes))
    }

    /// The grid of a rate map at `resolution` (m) over the free space connected to
    /// `from` ([`MapGrid::new`]), kept for the next map at the same resolution in the
    /// same region.
    pub fn grid(&self, from: P2, resolution: f64) -> Result<Arc<MapGrid>, CellError> {
        let region = self.free().region(from);
        let key = resolution.to_bits();
        let mut kept = self.grid.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((k, r, g)) = kept.as_ref() {
            if *k == key && *r == region {
                return Ok(g.clone());
            }
        }
        let g = Arc::new(MapGrid::new(&self.shapes, self.free(), from, resolution)?);
        *kept = Some((key, region, g.clone()));
        Ok(g)
    }

    /// Replaces these surroundings by `world`'s if its obstacles changed; returns
    /// whether they did (then what depends on them must be rebuilt).
    pub fn update(&mut self, world: &World) -> Result<bool, CellError> {
        let shapes = Shapes::of(world)?;
        if shapes == self.shapes {
            return Ok(false);
        }
        *self = Self::from_shapes(shapes);
        Ok(true)
    }
}

/// Buffers reused between evaluations (one per thread).
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    /// Lines of sight from the evaluated point.
    pub sight: Sight,
    /// Per-cell x offsets (m).
    pub dx: Vec<f32>,
    /// Per-cell y offsets (m).
    pub dy: Vec<f32>,
    /// Per-cell distances (m) or squared distances.
    pub d: Vec<f32>,
    /// Per-cell visibility.
    pub visible: Vec<bool>,
    /// Path vertices seen, with their distance.
    pub seen: Vec<(u32, f32)>,
    /// Ray distances of a fan.
    pub rays: Vec<f32>,
    /// A fan's turned directions.
    pub fan: crate::fan::Rays,
    /// Per-cell accumulators.
    pub acc: Vec<f32>,
    /// Term rows kept between the points of a rate map (`None` at a single pose, where
    /// nothing comes back; see `terms.rs`).
    pub terms: Option<crate::terms::TermCache>,
}

impl Scratch {
    /// Buffers for the points of one population's rate map: with a term cache.
    pub fn for_maps() -> Self {
        Self {
            terms: Some(crate::terms::TermCache::new()),
            ..Self::default()
        }
    }
}

/// A population of cells.
pub trait Population: Send + Sync {
    /// The population's name: the trace records its rates as channel `cells.<name>`.
    fn name(&self) -> &str;

    /// What kind of cells: `place`, `grid`, `boundary_vector`, `head_direction`,
    /// `object_vector`.
    fn kind(&self) -> &'static str;

    /// Number of cells.
    fn len(&self) -> usize;

    /// Whether there are no cells.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Reads `world`'s obstacles, rebuilding what depends on them if they changed since
    /// the last call (a wall added at run time); cheap when they did not.
    fn prepare(&mut self, world: &World) -> Checked;

    /// The surroundings it was last prepared with.
    fn surroundings(&self) -> &Surroundings;

    /// Firing rates (Hz) at `pose` (x, y in m, heading in rad) into `out` (`len()` long),
    /// in the surroundings of the last `prepare`.
    fn rates_at(&self, pose: [f64; 3], scratch: &mut Scratch, out: &mut [f32]);

    /// Firing rates (Hz) where the robot of `world` stands now.
    fn rates(&mut self, world: &World) -> Result<Vec<f32>, CellError> {
        self.prepare(world)?;
        let mut out = vec![0.0; self.len()];
        self.rates_at(world.pose(), &mut Scratch::default(), &mut out);
        Ok(out)
    }
}

/// Checks a population's name: it becomes a channel and an entity path.
pub fn check_name(name: &str) -> Checked {
    let ok = !name.is_empty()
        && name.len() <= 64
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if ok {
        Ok(())
    } else {
        Err(CellError::new(
            "name",
            format!(
                "must be 1 to 64 ASCII letters, digits, '_' or '-' (it names a trace \
                 channel), got {name:?}"
            ),
        ))
    }
}
