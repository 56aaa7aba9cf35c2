//! The bounds of every number an arena file or a world call may hold, and why.
//!
//! The physics and the ray casts run in f32: a number beyond these bounds either cannot
//! be represented there (it becomes infinite, or a position loses its millimetres), or
//! makes a call allocate or loop without limit. Each bound is checked where the number
//! enters, and the error names the field and the bound. The README's arena section
//! lists them.

/// Largest side of an arena (m): f32 positions keep a resolution of 0.06 mm
/// (2⁻¹⁴ m) up to there.
pub const MAX_ARENA_SIZE: f64 = 1000.0;

/// Largest other length (m): heights, radii, thicknesses, widths, periods, zone sizes,
/// the camera's height. Nothing is larger than the largest arena.
pub const MAX_LENGTH: f64 = 1000.0;

/// Smallest dimension of an obstacle (m): the thickness and the length of a wall or of
/// an added obstacle, the diameter of a pillar. It sets the shortest physics sub-step.
pub const MIN_FEATURE: f64 = 0.02;

/// Smallest pillar radius (m): half of [`MIN_FEATURE`].
pub const MIN_PILLAR_RADIUS: f64 = MIN_FEATURE / 2.0;

/// Smallest robot radius (m): with [`MIN_FEATURE`] it sets the shortest physics sub-step.
pub const MIN_ROBOT_RADIUS: f64 = 0.02;

/// Smallest period of stripes and checkers (m): a millimetre, still 16 f32 steps at the
/// far end of the largest arena.
pub const MIN_PERIOD: f64 = 0.001;

/// Slowest `robot.max_speed` (m/s): a millimetre a second.
pub const MIN_SPEED: f64 = 1e-3;

/// Largest `robot.max_speed` (m/s): bounds the number of physics sub-steps
/// ([`MAX_SUBSTEPS`]).
pub const MAX_SPEED: f64 = 10.0;

/// Slowest `robot.max_turn` (degrees/s).
pub const MIN_TURN: f64 = 0.1;

/// Largest `robot.max_turn` (degrees/s): two turns a second.
pub const MAX_TURN: f64 = 720.0;

/// Shortest time step (s): rapier is made for steps of milliseconds and more (a
/// `dt` of 1e-300 is 0 in f32, and nothing moves); a robot at the default 0.5 m/s still
/// moves 8 f32 steps per step at the far end of the largest arena.
pub const MIN_DT: f64 = 1e-3;

/// Longest time step (s).
pub const MAX_DT: f64 = 1.0;

/// One physics sub-step moves the robot at most this fraction of the smaller of its
/// radius and the thinnest obstacle, so that it can neither pass through an obstacle
/// nor reach its far half (where the contact would push it out on the wrong side).
pub const SUBSTEP_FRACTION: f64 = 0.5;

/// One physics sub-step moves the robot at most this far (m): the default robot's whole
/// step (0.5 m/s for 0.05 s), a little more than the 2 cm within which rapier finds
/// contacts before they happen.
pub const MAX_SUBSTEP_LENGTH: f64 = 0.025;

/// One physics sub-step turns the robot at most this much (rad, 11.5°): well under
/// rapier's cap of 45° per step and under half a turn, so that each sub-step's rotation
/// is integrated as at the default settings (9° a step) and recovered exactly from the
/// wrapped headings.
pub const MAX_SUBSTEP_TURN: f64 = 0.2;

/// Most physics sub-steps in one step: [`MAX_SPEED`] · [`MAX_DT`] over
/// [`SUBSTEP_FRACTION`] · min([`MIN_ROBOT_RADIUS`], [`MIN_FEATURE`]) (the turn needs at
/// most 63: [`MAX_TURN`] · [`MAX_DT`] over [`MAX_SUBSTEP_TURN`]).
pub const MAX_SUBSTEPS: usize = 1000;

/// Largest camera range, range-sensor range and range noise (m): longer than the
/// diagonal of the largest arena, so no ray is cut short by the bound.
pub const MAX_RANGE: f64 = 2000.0;

/// Most columns of the robot's camera.
pub const MAX_CAMERA_COLUMNS: usize = 16384;

/// Most rows of the robot's camera.
pub const MAX_CAMERA_ROWS: usize = 4096;

/// Most pixels of the robot's camera (columns × rows): a 12 MB image, rendered on every
/// sense.
pub const MAX_CAMERA_PIXELS: usize = 1 << 22;

/// Most rays in one range fan.
pub const MAX_RANGE_RAYS: usize = 4096;

/// Most entries in any list of an arena file (walls, landmarks, zones, range fans, the
/// person's points).
pub const MAX_ITEMS: usize = 10_000;

/// Most cells of a free-space grid (the metrics' grids and the person's planning grid):
/// 4 M cells, 32 MB for a distance field.
pub const MAX_GRID_CELLS: usize = 1 << 22;

/// Largest standard deviation of an angular noise (degrees): compass, odometry drift,
/// landmark azimuth. Beyond a turn, more noise means nothing more.
pub const MAX_ANGLE_NOISE: f64 = 360.0;

/// Largest relative noise of odometry (distance and turn; 10 = 1000 %).
pub const MAX_RELATIVE_NOISE: f64 = 10.0;

/// Largest camera pixel noise (grey levels): four times the whole range of a pixel.
pub const MAX_PIXEL_NOISE: f64 = 1024.0;

/// Smallest and largest radius of the person (m).
pub const PERSON_RADIUS: [f64; 2] = [0.01, 2.0];

/// Smallest and largest height of the person (m).
pub const PERSON_HEIGHT: [f64; 2] = [0.01, 100.0];

/// Slowest and fastest mean walking speed of the person (m/s).
pub const PERSON_SPEED: [f64; 2] = [0.01, 10.0];

/// Cell side (m) of the person's planning grid: with [`MAX_GRID_CELLS`] it bounds the
/// area of an arena with a person.
pub const PERSON_GRID_RESOLUTION: f64 = 0.05;

/// Longest pause of the person (s).
pub const MAX_PAUSE: f64 = 3600.0;

/// Lowest and highest lens of the ceiling camera (m).
pub const CEILING_HEIGHT: [f64; 2] = [0.1, 100.0];

/// Most pixels along each side of the ceiling camera's image.
pub const MAX_CEILING_PIXELS: u32 = 16384;

/// Smallest and largest focal length of the ceiling camera (pixels per radian).
pub const CEILING_FOCAL: [f64; 2] = [1e-3, 1e6];

/// Largest principal-point offset of the ceiling camera (pixels, each way).
pub const MAX_CENTRE_OFFSET: f64 = 1e6;

/// Largest ceiling-camera pixel noise (pixels).
pub const MAX_CEILING_NOISE: f64 = 1e4;

/// How deep (m) the robot may lie inside an obstacle and still be in the free space.
/// Rapier's soft contacts let a robot driven into a wall sink a little on impact (up to
/// 4.9 mm at the presets' settings, then it rests 0.05 mm deep): [`crate::World::is_free`]
/// forgives this much, and a step that leaves the robot deeper (a fast robot at short
/// steps, a wedge between two walls) puts it back on the obstacle's surface. The bump
/// sensor's "touching" is the same 5 mm.
pub const CONTACT_TOLERANCE: f64 = 0.005;
