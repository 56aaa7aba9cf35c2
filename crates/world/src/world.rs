//! The world: an arena in rapier2d with one differential-drive robot and its senses,
//! optionally a walking person (`person_body.rs`, its controls in `world_person.rs`) and
//! a ceiling camera. The robot's body is in `robot_body.rs`, its sub-steps in
//! `substep.rs`, its senses in `world_sense.rs`.

use rand_chacha::ChaCha8Rng;
use rapier2d::prelude::*;

use crate::camera::Camera;
use crate::ceiling::CeilingCamera;
use crate::config::{ArenaConfig, WallConfig};
use crate::error::{finite, Error, Result};
use crate::geometry::{degrees_to_radians, reduce_angle};
use crate::limits::{CONTACT_TOLERANCE, MAX_DT, MIN_DT};
use crate::odometry::Odometry;
use crate::person_body::{self, PersonBody};
use crate::rng::{stream, Stream};
use crate::robot_body;
use crate::scene::{build, Scene};
use crate::sensors::RangeReading;
use crate::substep;

/// Physics and sensing parameters of a world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldOptions {
    /// Seed of the world's noise stream.
    pub seed: u64,
    /// Time step (s).
    pub dt: f64,
}

impl Default for WorldOptions {
    fn default() -> Self {
        Self { seed: 0, dt: 0.05 }
    }
}

/// An arena with a robot in it.
pub struct World {
    pub(crate) config: ArenaConfig,
    options: WorldOptions,
    pub(crate) physics: PhysicsWorld,
    pub(crate) scene: Scene,
    pub(crate) robot: RigidBodyHandle,
    pub(crate) camera: Camera,
    pub(crate) rng: ChaCha8Rng,
    pub(crate) odometry: Odometry,
    pub(crate) time: f64,
    steps: u64,
    last_command: [f64; 2],
    pub(crate) range_template: Vec<RangeReading>,
    /// The longest range of the fans (m), from the body's surface.
    pub(crate) range_reach: f32,
    /// The walking person, if the arena has one.
    pub(crate) person: Option<PersonBody>,
    /// The ceiling camera and its noise stream, if the arena has one.
    pub(crate) ceiling: Option<(CeilingCamera, ChaCha8Rng)>,
    /// Obstacles added by `add_obstacle`, in order.
    pub(crate) added: Vec<WallConfig>,
    /// What keeps this world's layout as its arena gives it (`fix_layout`), if anything.
    pub(crate) layout_fixed_by: Option<&'static str>,
    /// The smaller of the robot's radius and the thinnest obstacle (m): what one
    /// physics sub-step may move the robot by a fraction of.
    pub(crate) thinnest: f64,
    /// Where the robot started (m): the free space is what is reachable from there.
    pub(crate) start: [f64; 2],
    /// The reachable free space, filled on first use and emptied when obstacles change.
    pub(crate) reach: std::sync::OnceLock<std::sync::Arc<crate::reach::Reach>>,
    /// The steps far from every obstacle that skip rapier's pipeline (`free_flight.rs`).
    pub(crate) free: crate::free_flight::FreeFlight,
}

impl World {
    /// Builds a world from a validated arena.
    pub fn new(config: ArenaConfig, options: WorldOptions) -> Result<Self> {
        let dt = crate::bounds::closed(MIN_DT, MAX_DT, " s", "what rapier can step");
        crate::bounds::check(crate::error::ErrorKind::Value, "dt", options.dt, &dt)?;
        crate::validate::validate(&config)?;
        let mut physics = PhysicsWorld::new();
        physics.gravity = Vector::ZERO;
        physics.integration_parameters.dt = options.dt as f32;
        // Contacts computed afresh at every step: recycled ones may be 5 cm stale, and
        // depend on the steps before, which free flight (`free_flight.rs`) skips.
        physics.integration_parameters.contact_recycling = false;
        let mut scene = build(&config, &mut physics);
        let r = &config.robot;
        let start =
            r.start
                .unwrap_or([config.arena.size[0] / 2.0, config.arena.size[1] / 2.0, 0.0]);
        if r.start.is_none() {
            let (segs, pillars) = crate::validate::obstacles(&config);
            crate::placement::check_free(
                "robot.start",
                [start[0], start[1]],
                r.radius,
                config.arena.size,
                &segs,
                &pillars,
            )?;
        }
        let robot = robot_body::insert_robot(r, start, &mut physics, &mut scene);
        let handles = config
            .person
            .as_ref()
            .map(|p| {
                person_body::insert_person(
                    p,
                    [start[0], start[1]],
                    r.radius,
                    &mut physics,
                    &mut scene,
                )
            })
            .transpose()?;
        // One step with no motion fills the query BVH; later steps keep it current.
        physics.step();
        // The walker plans on the filled BVH.
        let size = config.arena.size;
        let person = match (&config.person, handles) {
            (Some(p), Some(h)) => Some(person_body::spawn_walker(
                p,
                h,
                &physics,
                &scene,
                size,
                options.seed,
            )?),
            _ => None,
        };
        let range_template = r
            .range
            .iter()
            .map(|g| RangeReading {
                name: g.name.clone(),
                angles: g
                    .angles
                    .iter()
                    .map(|&a| degrees_to_radians(a) as f32)
                    .collect(),
                values: vec![g.max_range as f32; g.angles.len()],
                max_range: g.max_range as f32,
            })
            .collect();
        let range_reach = r
            .range
            .iter()
            .map(|g| g.max_range as f32)
            .fold(0.0, f32::max);
        let mut world = Self {
            range_reach,
            camera: Camera::new(r.camera),
            rng: stream(options.seed, Stream::World),
            odometry: Odometry::default(),
            time: 0.0,
            steps: 0,
            last_command: [0.0; 2],
            range_template,
            config,
            options,
            physics,
            scene,
            robot,
            person,
            ceiling: None,
            added: Vec::new(),
            layout_fixed_by: None,
            thinnest: 0.0,
            start: [start[0], start[1]],
            reach: std::sync::OnceLock::new(),
            free: Default::default(),
        };
        world.thinnest = substep::thinnest(&world.config);
        world.odometry = Odometry::at(world.pose());
        if let Some(c) = world.config.ceiling_camera {
            let cam = CeilingCamera::new(c, world.config.arena.size);
            world.ceiling = Some((cam, stream(options.seed, Stream::Ceiling)));
        }
        Ok(world)
    }

    /// The arena this world was built from.
    pub fn config(&self) -> &ArenaConfig {
        &self.config
    }

    /// The options this world was built with.
    pub fn options(&self) -> WorldOptions {
        self.options
    }

    /// The static scene: entities, cards, colours.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The camera.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The last command applied, after clamping: forward (m/s), turn (rad/s).
    pub fn last_command(&self) -> [f64; 2] {
        self.last_command
    }

    /// The true pose: x, y (m), heading (rad, in (−π, π]).
    pub fn pose(&self) -> [f64; 3] {
        robot_body::pose(&self.physics, self.robot)
    }

    /// The odometry state.
    pub fn odometry(&self) -> Odometry {
        self.odometry
    }

    pub(crate) fn query(&self) -> QueryPipeline<'_> {
        self.physics
            .query_pipeline_with_filter(QueryFilter::default().exclude_rigid_body(self.robot))
    }

    /// Advances one time step with a command: forward speed (m/s) and turn rate (rad/s),
    /// each clamped to the robot's limits. Walls stop the robot; it slides along them.
    ///
    /// The command is aimed along the heading the step starts with; the physics runs in
    /// [`World::substeps`] sub-steps: one at the presets' settings, more when the robot
    /// is fast, the step long or the obstacles thin, so that it never passes through one.
    /// A robot left deeper than [`CONTACT_TOLERANCE`] inside an obstacle (rapier's soft
    /// contacts give way to a fast robot at short steps) is put back on its surface.
    /// The person, if any, walks the whole step first.
    pub fn step(&mut self, forward: f64, turn: f64) -> Result<()> {
        finite("forward", forward)?;
        finite("turn", turn)?;
        let r = &self.config.robot;
        let v = forward.clamp(-r.max_speed, r.max_speed);
        let max_turn = r.max_turn.to_radians();
        let w = turn.clamp(-max_turn, max_turn);
        let radius = r.radius;
        let before = self.pose();
        let n = self.substeps(v, w);
        robot_body::drive(&mut self.physics, self.robot, v, w);
        if let Some(p) = &mut self.person {
            p.walker
                .step(self.options.dt, ([before[0], before[1]], radius));
            let [x, y] = p.walker.position();
            self.physics.colliders[p.collider].set_translation(Vector::new(x as f32, y as f32));
        }
        let noise = self.config.robot.noise;
        if n == 1 {
            let free = self.person.is_none()
                && self.free.step(&mut self.physics, self.robot, radius as f32);
            if !free {
                self.physics.step();
                substep::depenetrate(
                    &mut self.physics,
                    self.robot,
                    radius,
                    [before[0], before[1]],
                );
            }
            let after = self.pose();
            self.odometry
                .integrate(before, after, &noise, &mut self.rng);
        } else {
            let dt = self.options.dt;
            let (after, turned) =
                substep::substep(&mut self.physics, self.robot, radius, dt, n, before);
            self.odometry
                .integrate_turned(before, after, turned, &noise, &mut self.rng);
        }
        self.last_command = [v, w];
        self.steps += 1;
        self.time = self.steps as f64 * self.options.dt;
        Ok(())
    }

    /// How many physics sub-steps a step with the (clamped) command `v` (m/s), `w`
    /// (rad/s) takes: enough that none moves the robot more than
    /// [`crate::limits::SUBSTEP_FRACTION`] of the smaller of its radius and the thinnest
    /// obstacle, nor more than [`crate::limits::MAX_SUBSTEP_LENGTH`], nor turns it more
    /// than [`crate::limits::MAX_SUBSTEP_TURN`]. One at the presets' settings; at most
    /// [`crate::limits::MAX_SUBSTEPS`].
    pub fn substeps(&self, v: f64, w: f64) -> usize {
        substep::substeps(self.options.dt, self.thinnest, v, w)
    }

    /// Whether a disc of the robot's radius at (x, y) lies in the free space (clear of
    /// the obstacles and of the person, and reachable from the robot's start: a sealed
    /// room is never free), forgiving [`CONTACT_TOLERANCE`]: the robot's own pose, even
    /// pushed against a wall, is free.
    pub fn is_free(&self, x: f64, y: f64) -> bool {
        if !self.robot_fits(x, y, true, CONTACT_TOLERANCE) {
            return false;
        }
        let reach = self.reach();
        reach.contains(x, y)
            || reach.joins_sliver(x, y, self.config.robot.radius, |x, y| {
                self.robot_fits(x, y, false, CONTACT_TOLERANCE)
            })
    }

    /// Whether a disc of the robot's radius less `slack` at (x, y) is clear of the
    /// obstacles, and of the person too when `with_person`.
    pub(crate) fn robot_fits(&self, x: f64, y: f64, with_person: bool, slack: f64) -> bool {
        let ball = Ball::new((self.config.robot.radius - slack) as f32);
        let pose = Pose::from_translation(Vector::new(x as f32, y as f32));
        let inside = x >= 0.0
            && y >= 0.0
            && x <= self.config.arena.size[0]
            && y <= self.config.arena.size[1];
        if !inside {
            return false;
        }
        match &self.person {
            Some(p) if !with_person => {
                let person = p.collider;
                let filter = QueryFilter::default().exclude_rigid_body(self.robot);
                let pred = |h: ColliderHandle, _: &Collider| h != person;
                let qp = self
                    .physics
                    .query_pipeline_with_filter(filter.predicate(&pred));
                let free = qp.intersect_shape(pose, &ball).next().is_none();
                free
            }
            _ => self.query().intersect_shape(pose, &ball).next().is_none(),
        }
    }

    /// Moves the robot to a pose (heading in rad) and stops it; odometry restarts there.
    pub fn teleport(&mut self, x: f64, y: f64, heading: f64) -> Result<()> {
        finite("x", x)?;
        finite("y", y)?;
        finite("heading", heading)?;
        if !self.is_free(x, y) {
            return Err(Error::value(
                "x, y",
                format!(
                    "({x}, {y}) is not free space for a robot of radius {} m",
                    self.config.robot.radius
                ),
            ));
        }
        let body = &mut self.physics.bodies[self.robot];
        body.set_position(
            Pose::new(
                Vector::new(x as f32, y as f32),
                reduce_angle(heading) as f32,
            ),
            true,
        );
        body.set_linvel(Vector::ZERO, true);
        body.set_angvel(0.0, true);
        // Refresh contacts and the query BVH at the new place without moving anything.
        self.physics.detect_collisions(&(), &());
        self.odometry = Odometry::at(self.pose());
        Ok(())
    }

    /// The ceiling camera, if the arena has one (its `project` maps floor points to
    /// pixels without noise, for evaluation).
    pub fn ceiling_camera(&self) -> Option<&CeilingCamera> {
        self.ceiling.as_ref().map(|c| &c.0)
    }

    /// A shared view of the query pipeline that ignores the robot (for metrics).
    pub fn with_query<T>(&self, f: impl FnOnce(&QueryPipeline<'_>) -> T) -> T {
        f(&self.query())
    }
}
