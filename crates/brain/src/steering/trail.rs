//! The way the body came: the odometry positions it passed, a crumb every
//! [`CRUMB_SPACING`] m, the newest last. The stall escape backs out along it when the
//! most open direction leads nowhere (a nook entered at an angle, whose way out looks
//! blocked on both flanks from inside).

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use crate::check::{finite, Checked, Validate};

/// Distance between two crumbs (m).
pub const CRUMB_SPACING: f64 = 0.1;

/// The most crumbs kept: 6.4 m of the way back.
pub const MAX_CRUMBS: usize = 64;

/// Positions the body passed, oldest first.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Trail {
    crumbs: VecDeque<(f64, f64)>,
}

impl Validate for Trail {
    fn validate(&self) -> Checked {
        for (k, &(x, y)) in self.crumbs.iter().enumerate() {
            finite(&format!("trail[{k}].x"), x)?;
            finite(&format!("trail[{k}].y"), y)?;
        }
        Ok(())
    }
}

impl Trail {
    /// Notes the body at (x, y): a new crumb once it is [`CRUMB_SPACING`] from the last.
    pub fn pass(&mut self, x: f64, y: f64) {
        let far = self
            .crumbs
            .back()
            .is_none_or(|&(cx, cy)| (x - cx).hypot(y - cy) >= CRUMB_SPACING);
        if far {
            if self.crumbs.len() == MAX_CRUMBS {
                self.crumbs.pop_front();
            }
            self.crumbs.push_back((x, y));
        }
    }

    /// The newest crumb at least `distance` m from (x, y), the crumbs after it dropped
    /// (a second escape backs out farther); `None` if every crumb is nearer.
    pub fn back_out(&mut self, x: f64, y: f64, distance: f64) -> Option<(f64, f64)> {
        let k = self
            .crumbs
            .iter()
            .rposition(|&(cx, cy)| (x - cx).hypot(y - cy) >= distance)?;
        self.crumbs.truncate(k + 1);
        self.crumbs.back().copied()
    }

    /// Crumbs kept.
    pub fn len(&self) -> usize {
        self.crumbs.len()
    }

    /// Whether no crumb is kept.
    pub fn is_empty(&self) -> bool {
        self.crumbs.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crumbs_are_spaced_and_bounded() {
        let mut t = Trail::default();
        for k in 0..=100 {
            t.pass(0.01 * k as f64, 0.0); // 1 m in 1 cm steps
        }
        // Crumbs at 0, 0.1, ..., 1.0 (floating steps may land a hair short: 10 or 11).
        assert!((10..=11).contains(&t.len()), "{}", t.len());
        for k in 0..1000 {
            t.pass(0.2 * k as f64, 5.0);
        }
        assert_eq!(t.len(), MAX_CRUMBS);
    }

    #[test]
    fn backing_out_goes_to_the_newest_crumb_far_enough_and_forgets_the_rest() {
        let mut t = Trail::default();
        // In along x to 1 m (crumbs 1/8 m apart, exact in binary), then cycling within
        // a few cm of (1.0, 0.0).
        for k in 0..=8 {
            t.pass(0.125 * k as f64, 0.0);
        }
        for k in 0..50 {
            t.pass(1.0, 0.04 * (k % 2) as f64);
        }
        let c = t.back_out(1.0, 0.0, 0.5).unwrap();
        assert_eq!(c, (0.5, 0.0));
        assert_eq!(t.len(), 5, "crumbs 0.0 to 0.5 remain");
        // A second escape from the same spot backs out farther.
        let c = t.back_out(1.0, 0.0, 0.5).unwrap();
        assert_eq!(c, (0.5, 0.0), "the same crumb is still the newest far one");
        let c = t.back_out(0.5, 0.0, 0.5).unwrap();
        assert_eq!(c, (0.0, 0.0));
        assert_eq!(t.back_out(0.0, 0.0, 0.5), None, "nothing that far");
        assert_eq!(Trail::default().back_out(0.0, 0.0, 0.1), None);
    }
}
