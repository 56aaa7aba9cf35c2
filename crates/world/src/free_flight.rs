//! Free flight: the robot's step when no obstacle is near enough to touch it.
//!
//! Far from every obstacle, rapier's step of the robot is the integration of a free body:
//! no contact, no force, no constraint. The pipeline around it (broad phase, narrow phase,
//! islands, the staged solver's set-up) is most of a step's time in a small arena, and
//! does nothing there. So while the robot stays inside a disc known to be clear of every
//! obstacle by [`MARGIN`], and rapier holds no collision pair for it, [`FreeFlight`]
//! advances it with the very float operations rapier's solver applies to a free body:
//! `num_solver_iterations` sub-steps of `RigidBodyVelocity::integrate_linearized` (rapier
//! 0.36, `staged_island_solver/worker.rs`), then the damping of the write-back. A step
//! near an obstacle goes through rapier as before. The bits are rapier's: the world's
//! regression fingerprints and the free-flight comparisons in `tests/free_flight.rs`
//! hold with and without it.

use rapier2d::prelude::*;

/// The clearance kept between the robot's disc and every obstacle during free flight
/// (m): more than rapier's prediction distance (2 cm) and its broad phase's detection
/// skins, so that no contact and no collision pair could have been made in the steps
/// it replaces.
pub const MARGIN: f32 = 0.1;

/// rapier's bound on a step's rotation (`MAX_ROTATION` in its solver): faster turns are
/// clamped there, so they are left to it.
const MAX_ROTATION: f32 = std::f32::consts::FRAC_PI_4;

/// The disc the robot may move in without touching anything, found at the last step
/// through rapier.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct FreeFlight {
    /// Off: every step goes through rapier.
    pub(crate) disabled: bool,
    /// The disc: centre and radius (m); `None` until a clearance is measured.
    disc: Option<(Vector, f32)>,
    /// Steps taken in free flight.
    pub(crate) steps: u64,
}

impl FreeFlight {
    /// Free flight on or off, with no disc and no step counted yet.
    pub(crate) fn switched(on: bool) -> Self {
        Self {
            disabled: !on,
            ..Self::default()
        }
    }

    /// Forgets the disc: the obstacles changed. (A robot moved by hand or by a
    /// sub-stepped step needs nothing: every step checks where it is against the disc.)
    pub(crate) fn forget(&mut self) {
        self.disc = None;
    }

    /// Advances the robot (of `radius` m) one step of free flight, its velocities already
    /// set, if the step may be one; returns whether it did. Otherwise nothing is changed
    /// and the step is rapier's.
    pub(crate) fn step(
        &mut self,
        physics: &mut PhysicsWorld,
        robot: RigidBodyHandle,
        radius: f32,
    ) -> bool {
        if self.disabled || !free_of_pairs(physics, robot) {
            return false;
        }
        let params = physics.integration_parameters;
        let rb = &physics.bodies[robot];
        let (linvel, angvel) = (rb.linvel(), rb.angvel());
        if linvel.length() > params.max_linear_velocity()
            || angvel.abs() > MAX_ROTATION * params.inv_dt()
            || rb.additional_solver_iterations() != 0
            || rb.additional_pgs_iterations() != 0
        {
            return false;
        }
        let local_com = rb.local_center_of_mass();
        let start = *rb.position();
        let damping = (rb.linear_damping(), rb.angular_damping());
        let (next, vels) = integrate(&params, start, local_com, linvel, angvel, damping);
        let at = start.translation;
        let inside = |disc: Option<(Vector, f32)>| {
            disc.is_some_and(|(c, room)| {
                (at - c).length() <= room && (next.translation - c).length() <= room
            })
        };
        if !inside(self.disc) {
            self.disc = clear_disc(physics, robot, at, radius);
            if !inside(self.disc) {
                return false;
            }
        }
        let rb = &mut physics.bodies[robot];
        rb.set_position(next, true);
        rb.set_linvel(vels.0, true);
        rb.set_angvel(vels.1, true);
        self.steps += 1;
        true
    }
}

/// Whether rapier holds no collision pair for the robot's collider (a pair, even without
/// contact points, carries state from step to step).
fn free_of_pairs(physics: &PhysicsWorld, robot: RigidBodyHandle) -> bool {
    physics.bodies[robot]
        .colliders()
        .iter()
        .all(|&c| physics.narrow_phase.contact_pairs_with(c).next().is_none())
}

/// The disc around `at` in which the robot's disc (of `radius` m) stays [`MARGIN`] clear
/// of every obstacle: its radius is the distance to the nearest obstacle less both.
fn clear_disc(
    physics: &PhysicsWorld,
    robot: RigidBodyHandle,
    at: Vector,
    radius: f32,
) -> Option<(Vector, f32)> {
    let qp = physics.query_pipeline_with_filter(QueryFilter::default().exclude_rigid_body(robot));
    let reach = radius + MARGIN + 1.0;
    let distance = match qp.project_point(at, reach, true) {
        Some((_, p)) if p.is_inside => return None,
        Some((_, p)) => (at - p.point).length(),
        None => reach,
    };
    let room = distance - radius - MARGIN;
    (room > 0.0).then_some((at, room))
}

/// rapier's step of a free body from the pose `start` (its centre of mass at `local_com`)
/// with the velocities `linvel`, `angvel`: the solver's sub-steps (no force: the world
/// has no gravity and the robot no applied force), then the write-back's damping.
/// Returns the next pose and the velocities after the step.
fn integrate(
    params: &IntegrationParameters,
    start: Pose,
    local_com: Vector,
    linvel: Vector,
    angvel: f32,
    damping: (f32, f32),
) -> (Pose, (Vector, f32)) {
    let substeps = params.num_solver_iterations;
    let dt = params.dt / substeps as f32;
    let pose = start.prepend_translation(local_com);
    let (mut translation, mut rotation) = (pose.translation, pose.rotation);
    // The velocity increments of no force are zeros, added all the same (−0 + 0 = +0).
    let (mut lin, mut ang) = (linvel, angvel);
    for _ in 0..substeps {
        lin += Vector::ZERO;
        ang += 0.0;
        let dang = ang * dt;
        let re = rotation.re - dang * rotation.im;
        let im = rotation.im + dang * rotation.re;
        rotation = Rotation::from_cos_sin_unchecked(re, im);
        rotation.normalize_mut();
        translation += lin * dt;
    }
    let next = Pose {
        rotation,
        translation,
    }
    .prepend_translation(-local_com);
    let (linear, angular) = damping;
    let lin = lin * (1.0 / (1.0 + params.dt * linear));
    let ang = ang * (1.0 / (1.0 + params.dt * angular));
    (next, (lin, ang))
}
