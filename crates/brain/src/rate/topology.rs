//! The receptive field of a projection (Fig. 3) as the description file names it: what
//! the wiring lays out around each postsynaptic unit's centre.

use serde::{Deserialize, Serialize};

/// The receptive field of a projection (Fig. 3), in units of the presynaptic grid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum Topology {
    /// "[] h × w": a block of round(h) × round(w) presynaptic units (at least 1 × 1).
    Rectangular {
        /// Height h.
        h: f32,
        /// Width w.
        w: f32,
    },
    /// "Θ r1 × r2": presynaptic units at a distance d with r1 ≤ d ≤ r2.
    Doughnut {
        /// Inner radius r1.
        r1: f32,
        /// Outer radius r2.
        r2: f32,
    },
    /// "nontopo": every presynaptic unit is a candidate.
    Nontopo,
}
