//! Paper 003 (Huang, Tang & Tian 2014, "Vision enhanced neuro-cognitive structure for
//! robotic spatial cognition"): the general rate-coded network engine behind its 19
//! areas. Mean-firing-rate units (eqs 2–4), projections with rectangular, doughnut and
//! non-topographic receptive fields (Fig. 3) stored as CSR, the theta rhythm (eq 5),
//! the modified BCM rule (eqs 6–7) and the TD reward rule (eqs 8–9), head-direction
//! cells (eq 1), the Mhdg population readout (Section 2.7), and the network
//! description file with the paper's Tables A1–A3 as default (`paper003.toml`).
//!
//! Where the paper is garbled or silent, `DECISIONS.md` in this folder says what we
//! chose and why.

pub mod description;
pub mod head_direction;
pub mod network;
pub mod plasticity;
pub mod readout;
pub mod theta;
pub mod wiring;

pub use description::{
    AreaDescription, AreaRole, DescriptionError, NetworkDescription, Plasticity,
    ProjectionDescription, Topology, PAPER003_TOML,
};
pub use head_direction::HeadDirectionCells;
pub use network::{Area, AreaParams, Network, NetworkError, Projection};
pub use plasticity::{td_signal, BcmParams, Reward, TdParams};
pub use readout::{PopulationReadout, ReadoutParams};
pub use theta::theta_rhythm;
pub use wiring::{receptive_field, Csr, Shape};

#[cfg(test)]
#[path = "wiring_tests.rs"]
mod wiring_tests;

#[cfg(test)]
#[path = "network_tests.rs"]
mod network_tests;
