//! Place cells (RatInABox's `PlaceCells`): each fires as a function of the distance from
//! the robot to its centre. The distance is straight (`euclidean`), straight unless a wall
//! or a pillar stands between them (`line_of_sight`: then the cell is silent), or the
//! robot's shortest free path (`geodesic`: fields wrap around walls instead of leaking
//! through them; see `geodesic.rs`).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use animat_world::World;

use crate::error::{count, positive, rates, CellError, Checked, MAX_CELLS, MAX_LENGTH};
use crate::geodesic::Geodesic;
use crate::math::exp;
use crate::population::{check_name, Population, Scratch, Surroundings};
use crate::shapes::P2;

/// Where the centres are put (defined with the placement that reads it).
pub use crate::placement::Centres;

/// The tuning curve of the distance d to the centre, for width w (RatInABox's
/// `description`); each gives 0 to 1, then scaled to `[min_fr, max_fr]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Description {
    /// `exp(−d² / 2w²)`.
    #[default]
    Gaussian,
    /// The Gaussian less its value at d = w, rescaled to peak 1: 0 beyond w.
    GaussianThreshold,
    /// A Gaussian of width w less one of width 1.5 w (scaled by 1/1.5²), rescaled to
    /// peak 1: a centre surrounded by a slight depression.
    DiffOfGaussians,
    /// 1 within w of the centre, else 0.
    TopHat,
    /// 1 for the cell whose centre is nearest (first on ties), 0 for the others.
    OneHot,
}

/// How walls enter the distance to a centre (RatInABox's `wall_geometry`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WallGeometry {
    /// The shortest free path of the robot's centre.
    #[default]
    Geodesic,
    /// The straight distance, or none (the cell silent) when an obstacle is in between.
    LineOfSight,
    /// The straight distance, through walls.
    Euclidean,
}

/// Place-cell parameters; defaults are RatInABox's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlaceCellParams {
    /// Name (the trace channel is `cells.<name>`).
    pub name: String,
    /// Number of cells (ignored with given centres: one cell per centre).
    pub n: usize,
    /// Tuning curve.
    pub description: Description,
    /// Field width w (m): the Gaussian's σ, the top hat's radius.
    pub widths: f64,
    /// How the centres are placed.
    pub place_cell_centres: Centres,
    /// How walls enter the distance.
    pub wall_geometry: WallGeometry,
    /// Rate far from the centre (Hz).
    pub min_fr: f64,
    /// Rate at the centre (Hz).
    pub max_fr: f64,
    /// Seed of the centres' placement and of the spikes.
    pub seed: u64,
}

impl Default for PlaceCellParams {
    fn default() -> Self {
        Self {
            name: "place".into(),
            n: 10,
            description: Description::Gaussian,
            widths: 0.2,
            place_cell_centres: Centres::UniformJitter,
            wall_geometry: WallGeometry::Geodesic,
            min_fr: 0.0,
            max_fr: 1.0,
            seed: 0,
        }
    }
}

impl crate::error::Validate for PlaceCellParams {
    fn validate(&self) -> Checked {
        self.check()
    }
}

impl PlaceCellParams {
    /// Checks every field, naming the first bad one.
    pub fn check(&self) -> Checked {
        check_name(&self.name)?;
        count("n", self.n, 1, MAX_CELLS)?;
        positive("widths", self.widths, MAX_LENGTH)?;
        rates(self.min_fr, self.max_fr)
    }
}

/// A population of place cells in one world.
#[derive(Clone, Debug, PartialEq)]
pub struct PlaceCells {
    /// Parameters.
    pub params: PlaceCellParams,
    /// The centres (m).
    pub centres: Vec<P2>,
    surroundings: Surroundings,
    cx: Vec<f32>,
    cy: Vec<f32>,
    /// The path graph and, vertex-major, each cell's distance to each vertex.
    geodesic: Option<(Geodesic, Vec<f32>)>,
}

impl PlaceCells {
    /// `params.n` cells placed by `params.place_cell_centres` in the free space the
    /// robot of `world` can reach.
    pub fn new(params: PlaceCellParams, world: &World) -> Result<Self, CellError> {
        params.check()?;
        if params.place_cell_centres == Centres::Given {
            return Err(CellError::new(
                "place_cell_centres",
                "\"given\" centres are passed one by one (PlaceCells::with_centres)",
            ));
        }
        let surroundings = Surroundings::of(world)?;
        let pose = world.pose();
        let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
        let centres = crate::placement::place(
            &surroundings,
            [pose[0], pose[1]],
            params.n,
            params.place_cell_centres,
            &mut rng,
        )?;
        Self::build(params, centres, surroundings)
    }

    /// One cell per centre (m), wherever they are (a centre outside the reachable free
    /// space has a field only through walls, with `euclidean`).
    pub fn with_centres(
        mut params: PlaceCellParams,
        centres: Vec<P2>,
        world: &World,
    ) -> Result<Self, CellError> {
        params.n = centres.len();
        params.place_cell_centres = Centres::Given;
        params.check()?;
        let [w, h] = world.config().arena.size;
        for (i, c) in centres.iter().enumerate() {
            crate::error::in_range(&format!("centres[{i}][0]"), c[0], 0.0, w)?;
            crate::error::in_range(&format!("centres[{i}][1]"), c[1], 0.0, h)?;
        }
        Self::build(params, centres, Surroundings::of(world)?)
    }

    fn build(
        params: PlaceCellParams,
        centres: Vec<P2>,
        surroundings: Surroundings,
    ) -> Result<Self, CellError> {
        let mut cells = Self {
            cx: centres.iter().map(|c| c[0] as f32).collect(),
            cy: centres.iter().map(|c| c[1] as f32).collect(),
            params,
            centres,
            surroundings,
            geodesic: None,
        };
        cells.rebuild()?;
        Ok(cells)
    }

    /// Rebuilds the distance fields for the current surroundings.
    fn rebuild(&mut self) -> Checked {
        self.geodesic = None;
        if self.params.wall_geometry != WallGeometry::Geodesic {
            return Ok(());
        }
        let g = Geodesic::new(&self.surroundings.shapes)?;
        let (n, v) = (self.centres.len(), g.vertices.len());
        if n.saturating_mul(v) > crate::rate_map::MAX_MAP_VALUES {
            return Err(CellError::new(
                "n",
                format!("{n} cells × {v} path vertices is too many distance values"),
            ));
        }
        let mut table = vec![f32::INFINITY; n * v];
        for (i, c) in self.centres.iter().enumerate() {
            for (k, d) in g.field(*c).into_iter().enumerate() {
                table[k * n + i] = d as f32;
            }
        }
        self.geodesic = Some((g, table));
        Ok(())
    }

    /// The distance (m) from `p` to every centre under the wall geometry, into
    /// `s.d` (infinite where there is none: no line of sight, or no path).
    pub fn distances(&self, p: P2, s: &mut Scratch) {
        distances(self, p, s)
    }
}

crate::wide_fn!(fn distances(cells: &PlaceCells, p: P2, s: &mut Scratch) => distances_in);

#[inline(always)]
fn distances_in(cells: &PlaceCells, p: P2, s: &mut Scratch) {
    let n = cells.centres.len();
    let (px, py) = (p[0] as f32, p[1] as f32);
    s.dx.clear();
    s.dx.extend(cells.cx.iter().map(|&x| x - px));
    s.dy.clear();
    s.dy.extend(cells.cy.iter().map(|&y| y - py));
    s.d.clear();
    s.d.extend(s.dx.iter().zip(&s.dy).map(|(x, y)| (x * x + y * y).sqrt()));
    let shapes = &cells.surroundings.shapes;
    match (&cells.params.wall_geometry, &cells.geodesic) {
        (WallGeometry::Euclidean, _) => {}
        (WallGeometry::LineOfSight, _) => {
            s.sight
                .look(p, &shapes.polygons, &shapes.discs, f64::INFINITY, None);
            if !s.sight.is_clear() {
                s.visible.clear();
                s.visible.resize(n, true);
                s.sight.mask(&s.dx, &s.dy, &mut s.visible);
                for (d, &v) in s.d.iter_mut().zip(&s.visible) {
                    if !v {
                        *d = f32::INFINITY;
                    }
                }
            }
        }
        (WallGeometry::Geodesic, Some((g, table))) => {
            if g.obstacles.is_empty() {
                return;
            }
            if !g.tangents(p, &mut s.sight, &mut s.seen) {
                g.visible(p, &mut s.sight, &mut s.seen);
            }
            s.visible.clear();
            s.visible.resize(n, true);
            s.sight.mask(&s.dx, &s.dy, &mut s.visible);
            s.acc.clear();
            s.acc.resize(n, f32::INFINITY);
            for &(k, l) in &s.seen {
                let row = &table[k as usize * n..(k as usize + 1) * n];
                for (a, &t) in s.acc.iter_mut().zip(row) {
                    *a = a.min(l + t);
                }
            }
            for ((d, &v), &a) in s.d.iter_mut().zip(&s.visible).zip(&s.acc) {
                if !v {
                    *d = a;
                }
            }
        }
        (WallGeometry::Geodesic, None) => {}
    }
}

/// The tuning curve at distances `d` (m) into `out`, scaled to the rate range.
pub fn tune(p: &PlaceCellParams, d: &[f32], out: &mut [f32]) {
    tune_wide(p, d, out)
}

crate::wide_fn!(fn tune_wide(p: &PlaceCellParams, d: &[f32], out: &mut [f32]) => tune_in);

#[inline(always)]
fn tune_in(p: &PlaceCellParams, d: &[f32], out: &mut [f32]) {
    let w = p.widths as f32;
    let k = -1.0 / (2.0 * w * w);
    match p.description {
        Description::Gaussian => {
            for (o, &d) in out.iter_mut().zip(d) {
                *o = exp(k * d * d);
            }
        }
        Description::GaussianThreshold => {
            let floor = (-0.5f32).exp();
            for (o, &d) in out.iter_mut().zip(d) {
                *o = (exp(k * d * d) - floor).max(0.0) / (1.0 - floor);
            }
        }
        Description::DiffOfGaussians => {
            let r2 = 1.5f32 * 1.5;
            let k2 = k / r2;
            let scale = r2 / (r2 - 1.0);
            for (o, &d) in out.iter_mut().zip(d) {
                let d2 = d * d;
                *o = (exp(k * d2) - exp(k2 * d2) / r2) * scale;
            }
        }
        Description::TopHat => {
            for (o, &d) in out.iter_mut().zip(d) {
                *o = if d < w { 1.0 } else { 0.0 };
            }
        }
        Description::OneHot => {
            let mut best: Option<(usize, f32)> = None;
            for (i, &d) in d.iter().enumerate() {
                if d.is_finite() && best.is_none_or(|b| d < b.1) {
                    best = Some((i, d));
                }
            }
            out.fill(0.0);
            if let Some((i, _)) = best {
                out[i] = 1.0;
            }
        }
    }
    let (lo, hi) = (p.min_fr as f32, p.max_fr as f32);
    if lo != 0.0 || hi != 1.0 {
        for o in out.iter_mut() {
            *o = *o * (hi - lo) + lo;
        }
    }
}

impl Population for PlaceCells {
    fn name(&self) -> &str {
        &self.params.name
    }

    fn kind(&self) -> &'static str {
        "place"
    }

    fn len(&self) -> usize {
        self.centres.len()
    }

    fn prepare(&mut self, world: &World) -> Checked {
        if self.surroundings.update(world)? {
            self.rebuild()?;
        }
        Ok(())
    }

    fn surroundings(&self) -> &Surroundings {
        &self.surroundings
    }

    fn rates_at(&self, pose: [f64; 3], s: &mut Scratch, out: &mut [f32]) {
        self.distances([pose[0], pose[1]], s);
        let d = std::mem::take(&mut s.d);
        tune(&self.params, &d, out);
        s.d = d;
    }
}
