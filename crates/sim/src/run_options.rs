//! What a run records besides poses and commands, and when it stops early.

/// What to record besides poses and commands.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunOptions {
    /// Record a row (pose, command, range, exports) every this many steps; 0 records
    /// nothing at all, so a run of any length holds no memory for its trace. Events (zone
    /// entries, the brain's own) are recorded at every step unless this is 0.
    pub record_every: usize,
    /// Record a camera frame every this many steps (0: never). The camera is rendered on
    /// those steps even if the brain does not need it.
    pub camera_every: usize,
    /// Sense and record the range fans every step even if the brain does not need them.
    pub record_range: bool,
    /// Stop early once the robot's centre is within the radius of this point:
    /// (x, y, radius) in metres. The step that arrives is the last one recorded.
    pub stop_at: Option<[f64; 3]>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            record_every: 1,
            camera_every: 0,
            record_range: true,
            stop_at: None,
        }
    }
}
