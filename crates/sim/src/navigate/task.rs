//! The task shared by every world of a vector: the arena, its free-space grid, the
//! reachable cells that starts and goals are drawn from, and a fixed goal's distance
//! field, computed once.

use std::sync::Arc;

use animat_brain::check::Validate;
use animat_world::reach::Reach;
use animat_world::sensors::in_zone;
use animat_world::{ArenaConfig, FreeGrid, Moves, World, WorldOptions, ZoneConfig, ZoneKind};

use super::error::{parameter, NavigateError};
use super::observe::Layout;
use super::params::{Goal, NavigateParams};

/// An episode's goal: its zone and the geodesic distance to it from every cell.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// The goal zone (a disc, or an arena zone's rectangle); reached when the robot's
    /// centre is in it.
    pub zone: ZoneConfig,
    /// Geodesic distance (m) from every cell of the task's grid to the goal's centre,
    /// infinite where unreachable.
    pub field: Arc<Vec<f64>>,
}

/// A navigation task in one arena.
#[derive(Clone, Debug)]
pub struct Task {
    /// The arena every world is built from.
    pub config: ArenaConfig,
    /// The task's parameters.
    pub params: NavigateParams,
    /// The robot's free space (cells its centre may occupy).
    pub grid: FreeGrid,
    /// The grid's moves, made once: every episode's goal needs a distance field.
    pub(crate) moves: Moves,
    /// What a world's observation holds.
    pub layout: Layout,
    /// The free cells reachable from the arena's start (or from a fixed goal).
    pub(crate) reachable: Vec<usize>,
    /// A fixed goal and the cells a start may be drawn from.
    pub(crate) fixed: Option<(Target, Vec<usize>)>,
    /// For drawn goals: a cell known to have starts far enough from it (an end of the
    /// free space's longest geodesic found), used when random draws keep failing.
    pub(crate) fallback_goal: usize,
    /// The reachable free space of the arena, made once and shared by every episode's
    /// world (a teleport checks it).
    pub(crate) reach: Arc<Reach>,
}

/// The most a cell's lookup reaches out for a finite distance (cells).
const LOOKUP_REACH: i64 = 2;

impl Task {
    /// Sets a task up: checks the parameters and the arena, builds the grid, and finds the
    /// goal or checks that goals can be drawn `min_goal_distance` from a start.
    pub fn new(config: ArenaConfig, params: NavigateParams) -> Result<Self, NavigateError> {
        params.validate()?;
        let probe = World::new(
            config.clone(),
            WorldOptions {
                seed: 0,
                dt: params.dt,
            },
        )?;
        let grid = probe.free_grid(params.resolution)?;
        let reach = probe.reach().clone();
        let moves = grid.moves();
        let layout = Layout::new(&config, &params.observations)?;
        let mut task = Self {
            config,
            params,
            grid,
            moves,
            layout,
            reachable: Vec::new(),
            fixed: None,
            fallback_goal: 0,
            reach,
        };
        match task.params.goal.clone() {
            Goal::Random => task.random_goals(probe.pose())?,
            Goal::Point(p) => {
                let zone = ZoneConfig {
                    kind: ZoneKind::Goal,
                    at: p,
                    radius: Some(task.params.goal_radius),
                    size: None,
                    name: None,
                };
                task.fix(zone)?;
            }
            Goal::Zone(name) => {
                let zone = task.zone(&name)?;
                task.fix(zone)?;
            }
        }
        Ok(task)
    }

    /// A fresh world of this task, its noise seeded by `seed`, the robot at the arena's
    /// start; its layout is fixed (the goal fields are the arena's).
    pub fn world(&self, seed: u64) -> Result<World, NavigateError> {
        let options = WorldOptions {
            seed,
            dt: self.params.dt,
        };
        let mut world = World::new(self.config.clone(), options)?;
        world.share_reach(self.reach.clone());
        world.fix_layout("a navigation task (NavigateEnv, VectorNavigate)");
        Ok(world)
    }

    /// Geodesic distance (m) from `p` to the goal of `field`: the least, over the cells
    /// around `p`, of a cell's distance plus the straight line from `p` to its centre
    /// (continuous in `p`, so that shaping rewards every small step). `None` when no
    /// cell near `p` reaches the goal.
    pub fn distance(&self, field: &[f64], p: [f64; 2]) -> Option<f64> {
        let g = &self.grid;
        let clamp = |v: f64, n: usize| ((v / g.resolution).floor() as i64).clamp(0, n as i64 - 1);
        let (ix, iy) = (clamp(p[0], g.nx), clamp(p[1], g.ny));
        for reach in 1..=LOOKUP_REACH {
            let mut best: Option<f64> = None;
            for jy in (iy - reach).max(0)..=(iy + reach).min(g.ny as i64 - 1) {
                for jx in (ix - reach).max(0)..=(ix + reach).min(g.nx as i64 - 1) {
                    let c = jy as usize * g.nx + jx as usize;
                    if field[c].is_finite() {
                        let q = g.centre(c);
                        let d = field[c] + (q[0] - p[0]).hypot(q[1] - p[1]);
                        best = Some(best.map_or(d, |b: f64| b.min(d)));
                    }
                }
            }
            if best.is_some() {
                return best;
            }
        }
        None
    }

    /// Whether cell `c` may start an episode whose goal is `target`.
    pub(crate) fn may_start(&self, target: &Target, c: usize) -> bool {
        let d = target.field[c];
        d.is_finite()
            && d >= self.params.min_goal_distance
            && !in_zone(&target.zone, self.grid.centre(c))
    }

    /// The distance field from the free cell nearest `at`, which must lie in `zone` if
    /// one is given (the robot's centre must be able to enter the goal).
    fn field(
        &self,
        at: [f64; 2],
        zone: Option<&ZoneConfig>,
        what: &str,
    ) -> Result<Vec<f64>, NavigateError> {
        let cell = self
            .grid
            .nearest_free(at[0], at[1])
            .filter(|&c| zone.is_none_or(|z| in_zone(z, self.grid.centre(c))));
        let cell = cell.ok_or_else(|| {
            parameter(
                "goal",
                format!(
                    "{what} at ({}, {}) is out of the robot's reach: no place its centre can \
                     take lies there, on the {} m grid of `resolution` (a goal zone must hold a \
                     free cell's centre: a goal_radius of at least {:.3} m, or a finer grid)",
                    at[0],
                    at[1],
                    self.grid.resolution,
                    self.grid.resolution * std::f64::consts::FRAC_1_SQRT_2
                ),
            )
        })?;
        Ok(self.grid.distance_field_with(cell, &self.moves))
    }

    fn fix(&mut self, zone: ZoneConfig) -> Result<(), NavigateError> {
        let field = Arc::new(self.field(zone.at, Some(&zone), "the goal")?);
        let target = Target { zone, field };
        let all = 0..self.grid.free.len();
        self.reachable = all.filter(|&c| target.field[c].is_finite()).collect();
        let starts: Vec<usize> = self
            .reachable
            .iter()
            .copied()
            .filter(|&c| self.may_start(&target, c))
            .collect();
        if starts.is_empty() {
            let field = if matches!(self.params.goal, Goal::Point(_)) {
                "goal_radius"
            } else {
                "goal"
            };
            self.outside(&target, field)?;
            let far = self.reachable.iter().map(|&c| target.field[c]);
            let far = far.fold(0.0, f64::max);
            return Err(parameter(
                "min_goal_distance",
                format!(
                    "no start outside the goal is {} m from it (the farthest reachable place \
                     is {far:.2} m away)",
                    self.params.min_goal_distance
                ),
            ));
        }
        self.fixed = Some((target, starts));
        Ok(())
    }

    /// The arena's zone named `name`, or else the first zone of that kind.
    fn zone(&self, name: &str) -> Result<ZoneConfig, NavigateError> {
        let zones = &self.config.zones;
        let by_name = zones.iter().find(|z| z.name.as_deref() == Some(name));
        let by_kind = || zones.iter().find(|z| z.kind.name() == name);
        match by_name.or_else(by_kind) {
            Some(z) => Ok(z.clone()),
            None => {
                let known: Vec<String> = zones
                    .iter()
                    .map(|z| z.name.clone().unwrap_or_else(|| z.kind.name().into()))
                    .collect();
                Err(parameter(
                    "goal",
                    format!(
                        "arena {:?} has no zone named {name:?} (its zones: {})",
                        self.config.arena.name,
                        if known.is_empty() {
                            "none".to_string()
                        } else {
                            known.join(", ")
                        }
                    ),
                ))
            }
        }
    }

    /// An error naming `field` when the goal covers every reachable place, so that no
    /// start lies outside it whatever `min_goal_distance` is.
    fn outside(&self, target: &Target, field: &str) -> Result<(), NavigateError> {
        let free = |&c: &usize| !in_zone(&target.zone, self.grid.centre(c));
        if self.reachable.iter().any(free) {
            return Ok(());
        }
        let what = match target.zone.radius {
            Some(r) => format!("a goal of radius {r} m"),
            None => "the goal zone".to_string(),
        };
        Err(parameter(
            field,
            format!("{what} covers every place the robot can reach: no start lies outside it"),
        ))
    }

    /// Drawn goals: the cells reachable from the arena's start, and a double sweep of
    /// geodesic distances to check that some pair is `min_goal_distance` apart.
    fn random_goals(&mut self, start: [f64; 3]) -> Result<(), NavigateError> {
        let from = self.field([start[0], start[1]], None, "the arena's start")?;
        self.reachable = (0..from.len()).filter(|&c| from[c].is_finite()).collect();
        // The farthest cell, the lowest index among equals (deterministic).
        let farthest = |field: &[f64], cells: &[usize]| {
            let best = cells
                .iter()
                .max_by(|&&a, &&b| field[a].total_cmp(&field[b]).then(b.cmp(&a)));
            best.copied().unwrap_or(0)
        };
        let end = farthest(&from, &self.reachable);
        let target = self.disc_target(end);
        let span = target.field[farthest(&target.field, &self.reachable)];
        if !self.reachable.iter().any(|&c| self.may_start(&target, c)) {
            self.outside(&target, "goal_radius")?;
            return Err(parameter(
                "min_goal_distance",
                format!(
                    "no two reachable places outside a goal of radius {} m are {} m apart \
                     (the longest path found is {span:.2} m)",
                    self.params.goal_radius, self.params.min_goal_distance
                ),
            ));
        }
        self.fallback_goal = end;
        Ok(())
    }
}
