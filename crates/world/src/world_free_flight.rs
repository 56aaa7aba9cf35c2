//! The switch of free flight on [`World`] (`free_flight.rs`), and its count of steps.

use crate::free_flight::FreeFlight;
use crate::World;

impl World {
    /// Turns free flight on (the default) or off. Off, every step goes through rapier's
    /// pipeline; the motion is the same to the bit, only slower. For comparisons.
    pub fn set_free_flight(&mut self, on: bool) {
        self.free = FreeFlight::switched(on);
    }

    /// How many of the steps since the world was made (or free flight last switched)
    /// were taken in free flight.
    pub fn free_flight_steps(&self) -> u64 {
        self.free.steps
    }

    /// Whether free flight is on.
    pub fn free_flight(&self) -> bool {
        !self.free.disabled
    }
}
