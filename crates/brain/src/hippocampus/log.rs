//! What a `HippocampusBrain` keeps while recording: a snapshot of some areas after
//! every network cycle, and every image it looked at with its C2. Neither saved nor
//! compared.

use crate::senses::Image;

/// One image the brain perceived during a trial: a look at the intersection, the close
/// view at an arm's end.
#[derive(Clone, Debug, PartialEq)]
pub struct Look {
    /// What it was: `look forward`, `look left`, `look right`, `arm end (reward)` or
    /// `close view (probe)`.
    pub what: &'static str,
    /// The compass heading it was taken at (degrees).
    pub heading: f64,
    /// The network's cycle count before its cycles ran.
    pub cycle: u64,
    /// The camera image.
    pub image: Image,
    /// Its C2 responses (one per prototype).
    pub c2: Vec<f32>,
}

/// Snapshots and looks kept while recording.
#[derive(Clone, Debug, Default)]
pub(super) struct Log {
    /// The recorded areas (None: not recording).
    pub areas: Option<Vec<String>>,
    /// (cycle count, one activity vector per recorded area) after each cycle.
    pub cycles: Vec<(u64, Vec<Vec<f32>>)>,
    /// The looks since the last `take_looks`.
    pub looks: Vec<Look>,
}

impl PartialEq for Log {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}
