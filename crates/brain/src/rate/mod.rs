//! Paper 003 (Huang, Tang & Tian 2014, "Vision enhanced neuro-cognitive structure for
//! robotic spatial cognition"): the general rate-coded network engine behind its 19
//! areas. Mean-firing-rate units (eqs 2–4), projections with rectangular, doughnut and
//! non-topographic receptive fields (Fig. 3) stored as CSR, the theta rhythm (eq 5),
//! the modified BCM rule (eqs 6–7) and the TD reward rule (eqs 8–9), head-direction
//! cells (eq 1), the Mhdg population readout (Section 2.7), and the network
//! description file with the paper's Tables A1–A3 as default (`paper003.toml`).
//!
//! Where the paper is garbled or silent, docs/reproduction.md (paper 003) says what we
//! chose and why.
//!
//! # The description file (TOML)
//!
//! ```toml
//! name = "example"            # optional
//! cycles_per_input = 13       # optional (13): eq 5's period, eq 9's delay
//! value_area = "S"            # optional: the value system S of eq 9
//!
//! [[areas]]
//! name = "CA3"                # unique
//! rows = 15                   # > 0; rows × cols ≤ 65,536 (MAX_AREA_UNITS)
//! cols = 15                   # > 0
//! g = 0.75                    # optional (1), > 0
//! fire_threshold = 0.05       # δfire, optional (0)
//! vdep_threshold = 0.1        # δvdep, optional (0)
//! persistence = 0.5           # ω, optional (0)
//! inhibitory = false          # optional (false): its projections must be ≤ 0
//! role = "neural"             # optional: "neural" | "input" | "theta"
//!
//! [[projections]]
//! from = "DG"                 # a known area
//! to = "CA3"                  # a known "neural" area
//! topology = { type = "rectangular", h = 3, w = 3 }  # or { type = "doughnut",
//!                             # r1 = 1, r2 = 2 } (r2 ≥ r1) or { type = "nontopo" }
//! probability = 0.06          # in [0, 1]
//! strength = 0.45             # sign must match the source area
//! variation = 0.15            # optional (0), ≥ 0: uniform in strength ± variation/2
//! persistence = 0.25          # φ, optional (1), in [0, 1]
//! voltage_dependent = false   # optional (false)
//! plasticity = { rule = "bcm", eta = 0.05, k1 = 0.9, k2 = 0.45 }
//! # or { rule = "td", eta = 0.05 } or omitted (fixed); BCM also takes rho,
//! # theta_rate, theta_init, w_max; TD takes w_max.
//! ```
//!
//! Sizes are bounded: at most 256 areas, 4,096 projections, 1,000 cycles per input and
//! 2^24 candidate synapses (postsynaptic units × receptive field) in all.
//! Unknown keys are errors. Every error names its field path, e.g.
//! `projections[3].to: unknown area "CA9"`.

pub mod description;
pub mod head_direction;
pub mod network;
pub mod plasticity;
pub mod readout;
pub mod theta;
pub mod topology;
pub mod wiring;

pub use description::{
    AreaDescription, AreaRole, DescriptionError, NetworkDescription, Plasticity,
    ProjectionDescription, MAX_AREAS, MAX_AREA_UNITS, MAX_CANDIDATES, MAX_CYCLES_PER_INPUT,
    MAX_PROJECTIONS, PAPER003_TOML,
};
pub use head_direction::HeadDirectionCells;
pub use network::{Area, AreaParams, Network, NetworkError, Projection, MAX_RUN_CYCLES};
pub use plasticity::{td_signal, BcmParams, Reward, TdParams};
pub use readout::{PopulationReadout, ReadoutParams, MAX_ITERATIONS, MAX_READOUT_UNITS};
pub use theta::theta_rhythm;
pub use topology::Topology;
pub use wiring::{receptive_field, Csr, Shape};

#[cfg(test)]
#[path = "wiring_tests.rs"]
mod wiring_tests;

#[cfg(test)]
#[path = "network_tests.rs"]
mod network_tests;

#[cfg(test)]
#[path = "association_tests.rs"]
mod association_tests;

#[cfg(test)]
#[path = "description_tests.rs"]
mod description_tests;

#[cfg(test)]
#[path = "state_tests.rs"]
pub(crate) mod state_tests;
