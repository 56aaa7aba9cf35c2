//! Paper 003's whole nervous system (Huang, Tang & Tian 2014, Fig. 1): the front
//! camera's image through HMAX (C2 → V1shape) and the colour channels (→ V1color), the
//! compass through the head-direction cells (eq 1 → HD → ANT), the rate-coded network
//! of Tables A1–A3 ([`crate::rate::Network`]) run 13 cycles per view with the theta
//! rhythm, Mhdg summed over the views of a decision and decoded by the population
//! readout, and the TD reward learning of CA1 → Mhdg (BCM inside the hippocampus).
//!
//! The brain perceives, decides and learns:
//!
//! 1. [`HippocampusBrain::view`] for each of the three views (GetInput, StateUpdate,
//!    HMAX, 13 cycles with BCM, S_Mhdg += S_Mhdg),
//! 2. [`HippocampusBrain::decide`] (Decoding(S_Mhdg); the viewed direction nearest the
//!    decoded one: never back),
//! 3. [`HippocampusBrain::reward`] at the end of the arm (RewardUpdate and 13 cycles of
//!    learning);
//!
//! and, as a [`crate::Brain`] in the loop, runs Algorithm 1 itself step by step
//! (`algorithm.rs`: drive to the intersection by IR, turn in place to look forward,
//! left and right, drive to the end of the chosen arm, feel the platform), one trial
//! per episode.

mod algorithm;
mod brain;
mod decision;
mod drive;
mod log;
mod recording;
mod trial;

pub use brain::{HippocampusBrain, HippocampusParams, MAX_PROTOTYPES, REQUIRED_AREAS};
pub use decision::Decision;
pub use drive::{DriveParams, IR};
pub use log::Look;
pub use trial::{Phase, Trial, WallTime};

#[cfg(test)]
mod state_tests;
#[cfg(test)]
mod tests;
