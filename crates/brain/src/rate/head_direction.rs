//! Head-direction cells (eq 1, Section 2.2): 360 units with cosine tuning to the
//! compass, feeding ATN (HD → ATN → EC).

use serde::{Deserialize, Serialize};

/// The HD area: unit i prefers heading i·360/n degrees.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HeadDirectionCells {
    /// Number of units (eq 1: 360, one per degree).
    pub n: usize,
}

impl Default for HeadDirectionCells {
    fn default() -> Self {
        Self { n: 360 }
    }
}

impl HeadDirectionCells {
    /// Preferred heading of unit `i`, in radians.
    pub fn preferred(&self, i: usize) -> f32 {
        std::f32::consts::TAU * i as f32 / self.n as f32
    }

    /// Eq 1: HD_i = cos(2π·i/360 − HDC), HDC the compass in radians, rectified at 0
    /// because a firing rate lies in [0, 1] (Section 2.3). `out` gets `n` values.
    pub fn activity(&self, compass: f32, out: &mut Vec<f32>) {
        out.clear();
        out.extend((0..self.n).map(|i| (self.preferred(i) - compass).cos().max(0.0)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cosine_tuning_peaks_at_the_compass() {
        let hd = HeadDirectionCells::default();
        let mut out = Vec::new();
        hd.activity(90f32.to_radians(), &mut out);
        assert_eq!(out.len(), 360);
        let peak = (0..360).max_by(|&a, &b| out[a].total_cmp(&out[b])).unwrap();
        assert_eq!(peak, 90);
        assert!((out[90] - 1.0).abs() < 1e-6);
        assert!(
            (out[30] - 0.5).abs() < 1e-5,
            "cos 60° = 0.5, got {}",
            out[30]
        );
        assert_eq!(out[270], 0.0);
        assert!(out.iter().all(|&v| (0.0..=1.0).contains(&v)));
    }
}
