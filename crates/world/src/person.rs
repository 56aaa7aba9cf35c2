//! The person's walker: where it goes and how fast, independent of the physics.
//!
//! The person plans on its own occupancy grid (its radius plus [`CLEARANCE`], ignoring
//! robot-only obstacles), walks along geodesic polylines at a speed drawn per leg,
//! pauses at way-points with some probability, and waits while the robot stands in its
//! way. All its randomness comes from its own stream.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::geodesic::FreeGrid;
use crate::person_config::{PersonConfig, PersonModeKind};
use crate::rng::normal;

/// Extra margin (m) of the person's planning grid beyond its radius: more than the half
/// diagonal of a cell, so that following the grid's free segments never touches a wall.
pub const CLEARANCE: f64 = 0.05;

/// Cell side (m) of the person's planning grid (a bound of the arena file, so it lives
/// with the others in `limits.rs`).
pub use crate::limits::PERSON_GRID_RESOLUTION as GRID_RESOLUTION;

/// Every this long (s) blocked by the robot, the person plans a detour around it.
const DETOUR_SECONDS: f64 = 0.5;

/// After this long (s) blocked by the robot on one leg, a wandering person picks another
/// goal (a scripted or sent person keeps trying).
const GIVE_UP_SECONDS: f64 = 3.0;

/// How far a random way-point must be from the person (m), when such a point exists.
const MIN_LEG: f64 = 1.0;

/// What the person is doing now.
#[derive(Clone, Debug, PartialEq)]
pub enum PersonMode {
    /// Walking to random reachable way-points.
    Waypoints,
    /// Walking through `points` in order, from `next`; again from the first if `looped`.
    Scripted {
        /// The way-points (m).
        points: Vec<[f64; 2]>,
        /// Whether to start again after the last.
        looped: bool,
        /// Index of the next point to walk to.
        next: usize,
    },
    /// Finishing the current path (if any), then standing still.
    Stand,
}

/// The walking person's state.
#[derive(Clone, Debug)]
pub struct Walker {
    config: PersonConfig,
    grid: FreeGrid,
    reachable: Vec<usize>,
    mode: PersonMode,
    position: [f64; 2],
    heading: f64,
    path: Vec<[f64; 2]>,
    leg_speed: f64,
    pause_left: f64,
    /// Time blocked by the robot since the current leg was planned (s).
    blocked_for: f64,
    /// Blocked time at which the next detour is planned (s).
    next_detour: f64,
    moving: bool,
    rng: ChaCha8Rng,
}

impl Walker {
    /// A walker of `config` (validated) on `grid`, drawing from `rng`.
    pub fn new(config: PersonConfig, grid: FreeGrid, rng: ChaCha8Rng) -> Self {
        let mode = match config.mode {
            PersonModeKind::Waypoints => PersonMode::Waypoints,
            PersonModeKind::Scripted => PersonMode::Scripted {
                points: config.points.clone(),
                looped: config.looped,
                next: 0,
            },
            PersonModeKind::Stand => PersonMode::Stand,
        };
        let mut w = Self {
            position: config.start,
            leg_speed: config.speed,
            config,
            grid,
            reachable: Vec::new(),
            mode,
            heading: 0.0,
            path: Vec::new(),
            pause_left: 0.0,
            blocked_for: 0.0,
            next_detour: DETOUR_SECONDS,
            moving: false,
            rng,
        };
        w.refresh_reachable();
        w
    }

    /// Its configuration.
    pub fn config(&self) -> &PersonConfig {
        &self.config
    }

    /// Its planning grid.
    pub fn grid(&self) -> &FreeGrid {
        &self.grid
    }

    /// Position (m).
    pub fn position(&self) -> [f64; 2] {
        self.position
    }

    /// Direction of the last motion (rad, counter-clockwise from +x).
    pub fn heading(&self) -> f64 {
        self.heading
    }

    /// Whether it moved in the last step.
    pub fn moving(&self) -> bool {
        self.moving
    }

    /// Whether it is pausing at a way-point.
    pub fn pausing(&self) -> bool {
        self.pause_left > 0.0
    }

    /// The current mode.
    pub fn mode(&self) -> &PersonMode {
        &self.mode
    }

    /// The rest of the current path (the next corner first).
    pub fn path(&self) -> &[[f64; 2]] {
        &self.path
    }

    /// Whether `p` can be reached from where the person is.
    pub fn can_reach(&self, p: [f64; 2]) -> bool {
        self.grid.path(self.position, p).is_some()
    }

    /// Replaces the planning grid (after an obstacle was added) and replans.
    pub fn set_grid(&mut self, grid: FreeGrid) {
        self.grid = grid;
        self.refresh_reachable();
        if let Some(&goal) = self.path.last() {
            self.path.clear();
            self.plan(goal);
        }
    }

    /// Sets the mode; the current path is dropped and the next goal chosen next step.
    pub fn set_mode(&mut self, mode: PersonMode) {
        self.mode = mode;
        self.path.clear();
        self.pause_left = 0.0;
    }

    /// Walks to `target` along a geodesic, then stands there; `false` if unreachable.
    pub fn walk_to(&mut self, target: [f64; 2]) -> bool {
        self.set_mode(PersonMode::Stand);
        self.plan(target)
    }

    /// Puts the person at `at` (already checked free), standing still.
    pub fn place(&mut self, at: [f64; 2]) {
        self.set_mode(PersonMode::Stand);
        self.position = at;
        self.moving = false;
        self.refresh_reachable();
    }

    fn refresh_reachable(&mut self) {
        self.reachable.clear();
        if let Some(c) = self.grid.nearest_free(self.position[0], self.position[1]) {
            let reach = self.grid.reachable(c);
            self.reachable
                .extend((0..reach.len()).filter(|&k| reach[k]));
        }
    }

    fn plan(&mut self, goal: [f64; 2]) -> bool {
        match self.grid.path(self.position, goal) {
            Some(mut p) => {
                p.remove(0);
                self.path = p;
                self.blocked_for = 0.0;
                self.next_detour = DETOUR_SECONDS;
                let s = self.config.speed;
                let v = s * (1.0 + self.config.speed_noise * normal(&mut self.rng));
                self.leg_speed = v.clamp(0.5 * s, 1.5 * s);
                true
            }
            None => false,
        }
    }

    /// Chooses the next goal when the path is done.
    fn next_goal(&mut self) {
        match &mut self.mode {
            PersonMode::Waypoints => {
                if self.reachable.is_empty() {
                    return;
                }
                let mut goal = self.grid.centre(self.reachable[0]);
                for _ in 0..20 {
                    let k = self.rng.random_range(0..self.reachable.len());
                    goal = self.grid.centre(self.reachable[k]);
                    let d = (goal[0] - self.position[0]).hypot(goal[1] - self.position[1]);
                    if d >= MIN_LEG {
                        break;
                    }
                }
                self.plan(goal);
            }
            PersonMode::Scripted { points, .. } => {
                // Unreachable points (cut off by an added obstacle) are skipped.
                for _ in 0..points.len() {
                    let Some(goal) = self.next_scripted() else {
                        break;
                    };
                    if self.plan(goal) {
                        return;
                    }
                }
                self.mode = PersonMode::Stand;
            }
            PersonMode::Stand => {}
        }
    }

    /// Replans to the current goal on a copy of the grid where the cells within `keep` m
    /// of the robot's centre `rc` are blocked; keeps the old path if there is no way.
    fn detour(&mut self, rc: [f64; 2], keep: f64) {
        let Some(&goal) = self.path.last() else {
            return;
        };
        let mut grid = self.grid.clone();
        for c in 0..grid.free.len() {
            let q = grid.centre(c);
            if (q[0] - rc[0]).hypot(q[1] - rc[1]) < keep {
                grid.free[c] = false;
            }
        }
        if let Some(mut p) = grid.path(self.position, goal) {
            p.remove(0);
            self.path = p;
        }
    }

    /// The next scripted point, advancing the index; `None` at the end of an unlooped
    /// script.
    fn next_scripted(&mut self) -> Option<[f64; 2]> {
        let PersonMode::Scripted {
            points,
            looped,
            next,
        } = &mut self.mode
        else {
            return None;
        };
        if *next >= points.len() {
            if !*looped || points.is_empty() {
                return None;
            }
            *next = 0;
        }
        *next += 1;
        Some(points[*next - 1])
    }

    /// Advances `dt` s; `robot` is the robot's centre and radius, whom the person does
    /// not walk into (it waits instead).
    pub fn step(&mut self, dt: f64, robot: ([f64; 2], f64)) {
        self.moving = false;
        if self.pause_left > 0.0 {
            self.pause_left -= dt;
            return;
        }
        if self.path.is_empty() {
            self.next_goal();
            if self.path.is_empty() {
                return;
            }
        }
        // Walk `leg_speed · dt` along the path, on a copy until we know it is allowed.
        let mut budget = self.leg_speed * dt;
        let mut p = self.position;
        let mut reached = 0;
        for q in &self.path {
            let d = (q[0] - p[0]).hypot(q[1] - p[1]);
            if d <= budget {
                budget -= d;
                p = *q;
                reached += 1;
            } else {
                let t = budget / d;
                p = [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])];
                break;
            }
        }
        let (rc, rr) = robot;
        let gap = self.config.radius + rr + 0.02;
        let now = (self.position[0] - rc[0]).hypot(self.position[1] - rc[1]);
        let next = (p[0] - rc[0]).hypot(p[1] - rc[1]);
        if next < gap && next < now {
            self.blocked_for += dt;
            if self.blocked_for > GIVE_UP_SECONDS && self.mode == PersonMode::Waypoints {
                self.path.clear();
            } else if self.blocked_for >= self.next_detour {
                self.next_detour += DETOUR_SECONDS;
                self.detour(rc, gap + 0.02);
            }
            return;
        }
        let (dx, dy) = (p[0] - self.position[0], p[1] - self.position[1]);
        if dx != 0.0 || dy != 0.0 {
            self.heading = dy.atan2(dx);
            self.moving = true;
        }
        self.position = p;
        self.path.drain(..reached);
        if self.path.is_empty() && self.rng.random::<f64>() < self.config.pause_probability {
            let [lo, hi] = self.config.pause_seconds;
            self.pause_left = lo + (hi - lo) * self.rng.random::<f64>();
        }
    }
}
