//! `Trace`: what a run recorded, as flat arrays.

use std::collections::BTreeMap;

use animat_brain::Image;

/// A named per-step vector exported by a brain; its width may change between steps
/// (a brain that recruits cells exports a growing vector).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Channel {
    /// Steps at which the channel was written.
    pub steps: Vec<u64>,
    /// `data[offsets[k]..offsets[k + 1]]` is the vector of `steps[k]`.
    pub offsets: Vec<usize>,
    /// Concatenated values.
    pub data: Vec<f32>,
}

impl Channel {
    /// The common width of every row, if all rows have the same width.
    pub fn width(&self) -> Option<usize> {
        let w = self
            .offsets
            .windows(2)
            .map(|w| w[1] - w[0])
            .collect::<Vec<_>>();
        match w.first() {
            Some(&first) if w.iter().all(|&x| x == first) => Some(first),
            None => Some(0),
            _ => None,
        }
    }

    fn push(&mut self, step: u64, values: &[f32]) {
        if self.offsets.is_empty() {
            self.offsets.push(0);
        }
        self.steps.push(step);
        self.data.extend_from_slice(values);
        self.offsets.push(self.data.len());
    }
}

/// A named event at a step.
#[derive(Clone, Debug, PartialEq)]
pub struct Event {
    /// Step index.
    pub step: u64,
    /// Name.
    pub name: String,
    /// Value.
    pub value: f64,
}

/// One range fan over the run: `values[k * width..(k + 1) * width]` is step `k`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RangeTrace {
    /// Ray directions relative to the heading (rad).
    pub angles: Vec<f32>,
    /// Largest reading (m).
    pub max_range: f32,
    /// Readings, one row per recorded step.
    pub values: Vec<f32>,
}

/// What a run recorded. Row `k` is step `k`: the state the brain sensed, and the command
/// it chose, before the world moved.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trace {
    /// Brain name.
    pub brain: String,
    /// Time step (s).
    pub dt: f64,
    /// Step indices (since the world was built).
    pub step: Vec<u64>,
    /// Time (s).
    pub time: Vec<f64>,
    /// True pose x, y (m), heading (rad).
    pub pose: Vec<[f64; 3]>,
    /// Odometry's pose estimate.
    pub odometry_pose: Vec<[f64; 3]>,
    /// Applied command (after clamping): forward (m/s), turn (rad/s).
    pub command: Vec<[f64; 2]>,
    /// Touching an obstacle.
    pub bump: Vec<bool>,
    /// Range fans by name (recorded when sensed).
    pub range: BTreeMap<String, RangeTrace>,
    /// Camera frames with their step.
    pub frames: Vec<(u64, Image)>,
    /// Brain exports.
    pub channels: BTreeMap<String, Channel>,
    /// Events: zone entries and exits, and the brain's own.
    pub events: Vec<Event>,
}

impl Trace {
    /// Number of recorded steps.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Appends a brain export.
    pub fn push_channel(&mut self, name: &str, step: u64, values: &[f32]) {
        if let Some(c) = self.channels.get_mut(name) {
            c.push(step, values);
        } else {
            let mut c = Channel::default();
            c.push(step, values);
            self.channels.insert(name.to_string(), c);
        }
    }

    /// Appends the rows of `other` (a later chunk of the same run).
    pub fn extend(&mut self, other: Trace) {
        if self.brain.is_empty() {
            self.brain = other.brain.clone();
            self.dt = other.dt;
        }
        self.step.extend(other.step);
        self.time.extend(other.time);
        self.pose.extend(other.pose);
        self.odometry_pose.extend(other.odometry_pose);
        self.command.extend(other.command);
        self.bump.extend(other.bump);
        for (name, r) in other.range {
            let e = self.range.entry(name).or_insert_with(|| RangeTrace {
                angles: r.angles.clone(),
                max_range: r.max_range,
                values: Vec::new(),
            });
            e.values.extend(r.values);
        }
        self.frames.extend(other.frames);
        for (name, c) in other.channels {
            let e = self.channels.entry(name).or_default();
            if e.offsets.is_empty() {
                e.offsets.push(0);
            }
            let base = e.data.len();
            e.steps.extend(c.steps);
            e.data.extend(c.data);
            e.offsets.extend(c.offsets.iter().skip(1).map(|o| o + base));
        }
        self.events.extend(other.events);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channels_track_variable_widths() {
        let mut t = Trace::default();
        t.push_channel("a", 0, &[1.0]);
        t.push_channel("a", 1, &[2.0, 3.0]);
        let c = &t.channels["a"];
        assert_eq!(c.width(), None);
        assert_eq!(&c.data[c.offsets[1]..c.offsets[2]], &[2.0, 3.0]);
        let mut u = Trace::default();
        u.push_channel("a", 2, &[4.0, 5.0]);
        t.extend(u);
        let c = &t.channels["a"];
        assert_eq!(c.steps, vec![0, 1, 2]);
        assert_eq!(c.offsets, vec![0, 1, 3, 5]);
    }
}
