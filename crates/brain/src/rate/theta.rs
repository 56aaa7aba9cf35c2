//! The theta rhythm TR (eq 5) that inhibits the hippocampal areas: half a sine wave
//! repeated every 13 cycles, the cycles the network runs for one input.

/// Eq 5: TR(n) = sin(mod(n·π/period, π)), n the running cycle number (period 13 in
/// the paper). Zero at every multiple of the period, peak 1 half-way through.
pub fn theta_rhythm(n: u64, period: u32) -> f32 {
    let period = period.max(1) as u64;
    let phase = (n % period) as f64 * std::f64::consts::PI / period as f64;
    phase.sin() as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_sine_every_thirteen_cycles() {
        assert_eq!(theta_rhythm(0, 13), 0.0);
        assert!(theta_rhythm(13, 13).abs() < 1e-6);
        assert!((theta_rhythm(1, 13) - (std::f32::consts::PI / 13.0).sin()).abs() < 1e-6);
        assert_eq!(theta_rhythm(3, 13), theta_rhythm(16, 13));
        assert!((0..13).all(|n| theta_rhythm(n, 13) >= 0.0));
        let peak = (0..13).max_by(|&a, &b| theta_rhythm(a, 13).total_cmp(&theta_rhythm(b, 13)));
        assert!(peak == Some(6) || peak == Some(7));
    }
}
