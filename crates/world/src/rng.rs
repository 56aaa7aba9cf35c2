//! Seeded random streams: one seed per run, split into independent streams.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// Names the independent streams drawn from one run seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u64)]
pub enum Stream {
    /// Sensor noise of the world.
    World = 1,
    /// The brain's own randomness.
    Brain = 2,
    /// The experiment protocol (start positions, trial order).
    Experiment = 3,
    /// The walking person's choices (way-points, speeds, pauses).
    Person = 4,
    /// The ceiling camera's detection noise and misses.
    Ceiling = 5,
}

/// A ChaCha8 generator on stream `stream` of `seed`: streams never overlap.
pub fn stream(seed: u64, stream: Stream) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream as u64);
    rng
}

/// A sub-seed for stream `stream` of `seed`, for objects that take a `u64` seed.
pub fn derive_seed(seed: u64, stream: Stream) -> u64 {
    use rand::RngCore;
    self::stream(seed, stream).next_u64()
}

/// One standard normal draw.
pub fn normal(rng: &mut ChaCha8Rng) -> f64 {
    StandardNormal.sample(rng)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::RngCore;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a = stream(7, Stream::World).next_u64();
        assert_eq!(a, stream(7, Stream::World).next_u64());
        assert_ne!(a, stream(7, Stream::Brain).next_u64());
        assert_ne!(a, stream(8, Stream::World).next_u64());
    }

    #[test]
    fn normal_has_unit_variance() {
        let mut r = stream(1, Stream::World);
        let n = 20000;
        let xs: Vec<f64> = (0..n).map(|_| normal(&mut r)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((var - 1.0).abs() < 0.05, "var {var}");
    }
}
