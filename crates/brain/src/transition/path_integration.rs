//! Path integration's gate on the place cells (ours, a switchable addition; off by
//! default). Paper 000's conclusion names path integration as what "enables to
//! disambiguate similar visual situations": two rooms alike give look-alike views, and a
//! place learned in one wins in the other. Each place cell keeps the odometry's pose
//! estimate where it was recruited; with `TransitionParams::path_integration` = r > 0, a
//! cell farther than r from the current estimate reads 0, so a look-alike place
//! elsewhere neither wins (no transition across a wall) nor keeps a new place from being
//! recruited here. The paper's place code is untouched within r.

use serde::{Deserialize, Serialize};

use crate::check::{Checked, FieldError, Validate};
use crate::senses::Senses;

/// Where each place cell was recruited, by odometry (m); NaN where unknown (a cell of a
/// save made before the tags, which the gate never closes).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PlaceTags {
    /// `at[i]`: the pose estimate (x, y) when cell i was recruited.
    pub at: Vec<[f32; 2]>,
}

impl Validate for PlaceTags {
    fn validate(&self) -> Checked {
        for (i, p) in self.at.iter().enumerate() {
            if p.iter().any(|v| v.is_infinite()) {
                return Err(FieldError::new(
                    format!("at[{i}]"),
                    format!("must be finite (or NaN: unknown), got {p:?}"),
                ));
            }
        }
        Ok(())
    }
}

impl PlaceTags {
    /// The odometry's pose estimate (x, y) in `senses`.
    pub fn here(senses: &Senses) -> [f32; 2] {
        [
            senses.odometry_pose[0] as f32,
            senses.odometry_pose[1] as f32,
        ]
    }

    /// Zeroes the activity of every cell tagged farther than `radius` from `here`; a
    /// `radius` of 0 (off) leaves `activities` as they are.
    pub fn gate(&self, radius: f32, here: [f32; 2], activities: &mut [f32]) {
        if radius <= 0.0 {
            return;
        }
        for (a, t) in activities.iter_mut().zip(&self.at) {
            let d = (t[0] - here[0]).hypot(t[1] - here[1]);
            if d > radius {
                *a = 0.0;
            }
        }
    }

    /// Records that cell `cell` was recruited at `here` (cells before it without a tag
    /// are marked unknown).
    pub fn record(&mut self, cell: usize, here: [f32; 2]) {
        if self.at.len() <= cell {
            self.at.resize(cell + 1, [f32::NAN; 2]);
        }
        self.at[cell] = here;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gate_closes_exactly_past_its_radius() {
        let mut tags = PlaceTags::default();
        tags.record(0, [0.0, 0.0]);
        tags.record(1, [3.0, 4.0]); // 5 m from the origin
        let mut a = vec![0.9, 0.8];
        tags.gate(5.0, [0.0, 0.0], &mut a);
        assert_eq!(a, vec![0.9, 0.8], "5 m is within 5 m");
        tags.gate(4.99, [0.0, 0.0], &mut a);
        assert_eq!(a, vec![0.9, 0.0]);
        let mut b = vec![0.9, 0.8];
        tags.gate(0.0, [100.0, 0.0], &mut b);
        assert_eq!(b, vec![0.9, 0.8], "radius 0 is off");
    }

    #[test]
    fn cells_without_a_tag_are_never_gated() {
        let mut tags = PlaceTags::default();
        tags.record(2, [10.0, 0.0]);
        assert!(tags.at[0][0].is_nan() && tags.at[1][0].is_nan());
        let mut a = vec![0.5, 0.6, 0.7, 0.8];
        tags.gate(1.0, [0.0, 0.0], &mut a);
        // Cells 0 and 1 unknown, cell 2 10 m away, cell 3 beyond the tags.
        assert_eq!(a, vec![0.5, 0.6, 0.0, 0.8]);
        assert!(tags.validate().is_ok());
        tags.at[0] = [f32::INFINITY, 0.0];
        assert!(tags.validate().is_err());
    }
}
