//! The auto-association of Fig. 4: a recurrent BCM area trained on the letters 'A' and
//! 'C' recalls each from a partial, noisy cue.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::description::NetworkDescription;
use super::network::Network;
use super::plasticity::Reward;

fn net(toml: &str) -> Network {
    Network::new(&NetworkDescription::from_toml(toml).unwrap(), 1).unwrap()
}

const LETTER_A: [&str; 7] = [
    "..###..", ".#...#.", "#.....#", "#######", "#.....#", "#.....#", "#.....#",
];
const LETTER_C: [&str; 7] = [
    ".#####.", "#......", "#......", "#......", "#......", "#......", ".#####.",
];

fn image(rows: &[&str; 7]) -> Vec<f32> {
    rows.iter()
        .flat_map(|r| r.chars().map(|c| if c == '#' { 1.0 } else { 0.0 }))
        .collect()
}

fn correlation(x: &[f32], y: &[f32]) -> f32 {
    let n = x.len() as f32;
    let (mx, my) = (x.iter().sum::<f32>() / n, y.iter().sum::<f32>() / n);
    let cov: f32 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let vx: f32 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let vy: f32 = y.iter().map(|b| (b - my).powi(2)).sum();
    cov / (vx * vy).sqrt().max(1e-12)
}

/// EC (7 × 7 input) → CA3 (7 × 7) one-to-one, CA3 → CA3 all-to-all from zero weights,
/// BCM-plastic (η, w_max = 0.08); δfire = 0.62 so a unit needs input or strong
/// recurrent support.
fn auto_associator(eta: f32) -> Network {
    net(&format!(
        r#"
[[areas]]
name = "EC"
rows = 7
cols = 7
role = "input"
[[areas]]
name = "CA3"
rows = 7
cols = 7
fire_threshold = 0.62
[[projections]]
from = "EC"
to = "CA3"
topology = {{ type = "rectangular", h = 1, w = 1 }}
probability = 1
strength = 1.0
[[projections]]
from = "CA3"
to = "CA3"
topology = {{ type = "nontopo" }}
probability = 1
strength = 0
plasticity = {{ rule = "bcm", eta = {eta}, w_max = 0.08 }}
"#
    ))
}

/// Recall of each letter from a cue with 30% of its pixels removed and 2 spurious
/// pixels: (fraction of the letter recalled, active units outside it, correlation
/// with the letter, correlation with the other letter).
fn recall(n: &mut Network, seed: u64) -> Vec<(f32, usize, f32, f32)> {
    let (a, c) = (image(&LETTER_A), image(&LETTER_C));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::new();
    for (letter, other) in [(&a, &c), (&c, &a)] {
        let mut cue = letter.clone();
        let on: Vec<usize> = (0..49).filter(|&i| letter[i] > 0.0).collect();
        let mut dropped = 0;
        while dropped < on.len() * 3 / 10 {
            let i = on[rng.random_range(0..on.len())];
            if cue[i] > 0.0 {
                cue[i] = 0.0;
                dropped += 1;
            }
        }
        let mut noise = 0;
        while noise < 2 {
            let i = rng.random_range(0..49);
            if letter[i] == 0.0 && cue[i] == 0.0 {
                cue[i] = 1.0;
                noise += 1;
            }
        }
        n.reset_activity();
        n.set_input("EC", &cue).unwrap();
        for _ in 0..13 {
            n.cycle();
        }
        let s = n.activity("CA3").unwrap();
        let on: Vec<f32> = s.iter().map(|&x| if x > 0.0 { 1.0 } else { 0.0 }).collect();
        let hit = on
            .iter()
            .zip(letter.iter())
            .filter(|(o, l)| **o > 0.0 && **l > 0.0)
            .count();
        let extra = on
            .iter()
            .zip(letter.iter())
            .filter(|(o, l)| **o > 0.0 && **l == 0.0)
            .count();
        let total = letter.iter().filter(|&&l| l > 0.0).count();
        out.push((
            hit as f32 / total as f32,
            extra,
            correlation(s, letter),
            correlation(s, other),
        ));
    }
    out
}

/// Fig. 4: two rounds of 13 cycles per letter, learning after each cycle.
fn train(n: &mut Network) {
    for _ in 0..2 {
        for letter in [&LETTER_A, &LETTER_C] {
            n.reset_activity();
            n.set_input("EC", &image(letter)).unwrap();
            n.run_and_learn(13, Reward::None);
        }
    }
}

#[test]
fn auto_association_recalls_a_and_c_from_partial_noisy_cues() {
    let mut n = auto_associator(0.5);
    train(&mut n);
    for seed in 0..5 {
        for (k, &(hit, extra, corr, other)) in recall(&mut n, seed).iter().enumerate() {
            let letter = ["A", "C"][k];
            assert!(hit >= 0.95, "{letter} seed {seed}: recalled {hit}");
            assert!(
                extra <= 2,
                "{letter} seed {seed}: {extra} units outside the letter"
            );
            assert!(
                corr > 0.85 && other < 0.35,
                "{letter} seed {seed}: {corr} vs {other}"
            );
        }
    }
    // Control: without learning the cue is not completed.
    let mut untrained = auto_associator(0.0);
    train(&mut untrained);
    for &(hit, ..) in &recall(&mut untrained, 0) {
        assert!(hit < 0.8, "no completion without BCM: {hit}");
    }
}
