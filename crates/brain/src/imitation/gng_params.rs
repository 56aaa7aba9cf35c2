//! The parameters of the growing neural gas (Algorithm 1, eqs 1–5).

use serde::{Deserialize, Serialize};

/// Parameters of Algorithm 1 and eqs 1–4. The paper gives only σ; the rates are
/// Fritzke's (NIPS 1995, Fig. 1–4 simulations), the rest ours.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GngParams {
    /// ε_b (ε_w of eq 4), the winner's learning rate. Fritzke 1995: 0.2.
    pub epsilon_b: f32,
    /// ε_n, the neighbours' learning rate. Fritzke 1995: 0.006.
    pub epsilon_n: f32,
    /// λ, a neuron is inserted every λ signals. Fritzke 1995: 100.
    pub lambda: u32,
    /// a_max, edges older than this are removed. Fritzke 1995: 50.
    pub a_max: u32,
    /// α, the errors of q and f are multiplied by α at an insertion. Fritzke 1995: 0.5.
    pub alpha: f32,
    /// d, all errors are multiplied by d after each signal. Fritzke 1995: 0.995.
    pub d: f32,
    /// Stopping criterion (step 11): no insertion beyond this many neurons. Ours: 500.
    pub max_nodes: usize,
    /// σ_x, σ_y of the neurons' Gaussian observation areas (eqs 1, 5): "both are set as
    /// 20 pixels", read as standard deviations (px).
    pub sigma: [f32; 2],
    /// a, the scaling factor of eqs 1 and 5. Ours: 1 (the activity of a neuron under a
    /// concentrated cloud is then ≤ 1).
    pub activity_scale: f32,
    /// The person "moves" when the estimate moved at least this far since the last
    /// step (px); only then the GNG learns. Ours: 1 px.
    pub min_motion: f32,
}

impl Default for GngParams {
    fn default() -> Self {
        Self {
            epsilon_b: 0.2,
            epsilon_n: 0.006,
            lambda: 100,
            a_max: 50,
            alpha: 0.5,
            d: 0.995,
            max_nodes: 500,
            sigma: [20.0, 20.0],
            activity_scale: 1.0,
            min_motion: 1.0,
        }
    }
}

impl GngParams {
    /// Checks the ranges.
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("epsilon_b", self.epsilon_b),
            ("epsilon_n", self.epsilon_n),
            ("alpha", self.alpha),
            ("d", self.d),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err(format!("gng.{name} must be in [0, 1], got {v}"));
            }
        }
        if self.lambda == 0 {
            return Err("gng.lambda must be positive, got 0".to_string());
        }
        if self.max_nodes < 2 || self.max_nodes > u32::MAX as usize {
            return Err(format!(
                "gng.max_nodes must be in [2, 2^32), got {}",
                self.max_nodes
            ));
        }
        if !self.sigma.iter().all(|s| s.is_finite() && *s > 0.0) {
            return Err(format!(
                "gng.sigma must be finite and positive, got {:?}",
                self.sigma
            ));
        }
        if !(self.activity_scale.is_finite() && self.activity_scale > 0.0) {
            return Err(format!(
                "gng.activity_scale must be finite and positive, got {}",
                self.activity_scale
            ));
        }
        if !(self.min_motion.is_finite() && self.min_motion >= 0.0) {
            return Err(format!(
                "gng.min_motion must be finite and non-negative, got {}",
                self.min_motion
            ));
        }
        Ok(())
    }
}
