//! Eqs 2–9 on hand-computed cases, the readout, the paper's description, description
//! errors, and the auto-association of Fig. 4.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::description::NetworkDescription;
use super::network::Network;
use super::plasticity::{td_signal, BcmParams, Reward};
use super::readout::PopulationReadout;
use super::theta::theta_rhythm;

fn net(toml: &str) -> Network {
    Network::new(&NetworkDescription::from_toml(toml).unwrap(), 1).unwrap()
}

pub(super) const HAND: &str = r#"
[[areas]]
name = "A"
rows = 1
cols = 2
role = "input"
[[areas]]
name = "B"
rows = 1
cols = 1
g = 0.75
fire_threshold = 0.1
persistence = 0.5
[[areas]]
name = "C"
rows = 1
cols = 1
fire_threshold = 0.2
inhibitory = true
[[projections]]
from = "A"
to = "B"
topology = { type = "nontopo" }
probability = 1
strength = 0.4
[[projections]]
from = "B"
to = "C"
topology = { type = "rectangular", h = 1, w = 1 }
probability = 1
strength = 1.0
[[projections]]
from = "C"
to = "B"
topology = { type = "rectangular", h = 1, w = 1 }
probability = 1
strength = -0.5
"#;

pub(super) fn close(a: f32, b: f64) -> bool {
    (a as f64 - b).abs() < 1e-6
}

#[test]
fn eqs_2_to_4_on_a_hand_case() {
    // s_B(t+1) = Φ(tanh(0.75·(0.4·1 + 0.4·0.5 − 0.5·s_C(t) + 0.5·s_B(t)))), δ = 0.1;
    // s_C(t+1) = Φ(tanh(s_B(t))), δ = 0.2 (so cycle 1's tanh(0) = 0 stays 0).
    let mut n = net(HAND);
    n.set_input("A", &[1.0, 0.5]).unwrap();
    let expected = [
        (0.4218990052500079, 0.0),
        (0.5428673448936215, 0.39852903491746655),
        (0.46535652568406455, 0.49515537057063275),
    ];
    for (k, &(b, c)) in expected.iter().enumerate() {
        n.cycle();
        let (sb, sc) = (n.activity("B").unwrap()[0], n.activity("C").unwrap()[0]);
        assert!(close(sb, b) && close(sc, c), "cycle {}: {sb} {sc}", k + 1);
    }
    assert_eq!(n.cycle_count(), 3);
    // Below δfire: Post = 0.08, tanh(0.75·0.08) = 0.06 < 0.1 → 0.
    let mut n = net(HAND);
    n.set_input("A", &[0.1, 0.1]).unwrap();
    n.cycle();
    assert_eq!(n.activity("B").unwrap()[0], 0.0);
}

#[test]
fn synaptic_persistence_filters_the_input() {
    // φ = 0.25: I(1) = 0.25·0.6, I(2) = 0.25·0.6 + 0.75·I(1), ...
    let toml = HAND
        .replace("strength = 0.4", "strength = 0.4\npersistence = 0.25")
        .replace("g = 0.75\nfire_threshold = 0.1\npersistence = 0.5", "");
    let toml = toml.split("[[projections]]\nfrom = \"B\"").next().unwrap();
    let mut n = net(toml);
    n.set_input("A", &[1.0, 0.5]).unwrap();
    for b in [0.14888503362331798, 0.2566323765907325, 0.33360122616118887] {
        n.cycle();
        assert!(close(n.activity("B").unwrap()[0], b));
    }
}

#[test]
fn theta_area_follows_eq_5_and_inhibits() {
    let toml = r#"
cycles_per_input = 13
[[areas]]
name = "X"
rows = 1
cols = 1
role = "input"
[[areas]]
name = "TR"
rows = 1
cols = 1
role = "theta"
inhibitory = true
[[areas]]
name = "H"
rows = 1
cols = 1
[[projections]]
from = "X"
to = "H"
topology = { type = "nontopo" }
probability = 1
strength = 0.5
[[projections]]
from = "TR"
to = "H"
topology = { type = "nontopo" }
probability = 1
strength = -0.3
"#;
    let mut n = net(toml);
    n.set_input("X", &[1.0]).unwrap();
    for k in 0..26u64 {
        n.cycle();
        let tr = theta_rhythm(k, 13);
        assert_eq!(n.activity("TR").unwrap()[0], tr);
        let h = n.activity("H").unwrap()[0];
        assert!(close(h, (0.5 - 0.3 * tr as f64).tanh()), "cycle {k}: {h}");
    }
}

/// X (input, 1 × 2) → Y (1 × 2) one-to-one, BCM-plastic with Θ(0) = 0.25.
fn bcm_net() -> Network {
    let toml = r#"
[[areas]]
name = "X"
rows = 1
cols = 2
role = "input"
[[areas]]
name = "Y"
rows = 1
cols = 2
[[projections]]
from = "X"
to = "Y"
topology = { type = "rectangular", h = 1, w = 1 }
probability = 1
strength = 0.5
plasticity = { rule = "bcm", eta = 0.05, k1 = 0.9, k2 = 0.45 }
"#;
    net(toml)
}

#[test]
fn bcm_shape_is_negative_below_the_threshold_and_positive_above() {
    let b = BcmParams::default();
    let th = 0.25;
    assert!(b.bcm(0.1, th) < 0.0, "s ≤ Θ/2: depression");
    assert!(b.bcm(0.2, th) < 0.0, "Θ/2 < s < Θ: depression");
    assert_eq!(b.bcm(th, th), 0.0);
    assert!(b.bcm(0.4, th) > 0.0 && b.bcm(0.9, th) > b.bcm(0.6, th));
    // Continuous at Θ/2 and (1 + Θ)/2.
    for x in [th / 2.0, (1.0 + th) / 2.0] {
        assert!((b.bcm(x - 1e-4, th) - b.bcm(x + 1e-4, th)).abs() < 1e-3);
    }
    assert_eq!(b.delta(0.0, 1.0, th), 0.0);
    assert_eq!(b.delta(0.8, 0.0, th), 0.0);
}

#[test]
fn bcm_potentiates_correlated_depresses_weak_pairs_and_the_threshold_slides() {
    let mut n = bcm_net();
    // Y0 = tanh(0.5·1) = 0.46 > Θ = 0.25: potentiated; Y1 = tanh(0.5·0.4) = 0.197 in
    // (Θ/2, Θ): depressed.
    n.set_input("X", &[1.0, 0.4]).unwrap();
    n.cycle();
    let y = n.activity("Y").unwrap().to_vec();
    assert!(y[0] > 0.25 && y[1] > 0.125 && y[1] < 0.25, "{y:?}");
    let w0 = n.projections()[0].synapses.weight.clone();
    n.learn(Reward::None);
    let w1 = &n.projections()[0].synapses.weight;
    let b = BcmParams::default();
    assert!((w1[0] - (w0[0] + b.delta(y[0], 1.0, 0.25))).abs() < 1e-7);
    assert!(w1[0] > w0[0], "correlated pair potentiated");
    assert!(w1[1] < w0[1], "weakly driven pair depressed");
    // Θ slid once: Θ + 0.25·(s² − Θ).
    let theta = &n.areas()[1].bcm_theta;
    assert!((theta[0] - b.slide(0.25, y[0])).abs() < 1e-7);
    // Keep learning with a silent X: Θ → s² = 0, weights frozen (no presynaptic
    // activity) — then the same weak drive is above the lowered threshold.
    n.set_input("X", &[0.0, 0.0]).unwrap();
    for _ in 0..60 {
        n.cycle();
        n.learn(Reward::None);
    }
    assert!(n.areas()[1].bcm_theta.iter().all(|&t| t < 1e-6));
    n.set_input("X", &[1.0, 0.4]).unwrap();
    n.cycle();
    let before = n.projections()[0].synapses.weight[1];
    n.learn(Reward::None);
    assert!(
        n.projections()[0].synapses.weight[1] > before,
        "low Θ: potentiation"
    );
    // And a high Θ depresses even a strong response.
    assert!(b.bcm(0.46, 0.9) < 0.0);
}

#[test]
fn td_sign_follows_the_reward() {
    assert!((td_signal(Reward::Positive, 0.0, 0.2) - 0.8).abs() < 1e-7);
    assert!((td_signal(Reward::Negative, 0.0, 0.2) + 0.8).abs() < 1e-7);
    assert!((td_signal(Reward::None, 0.5, 0.2) - 0.3).abs() < 1e-7);
    let toml = r#"
[[areas]]
name = "CA1"
rows = 1
cols = 3
role = "input"
[[areas]]
name = "Mhdg"
rows = 1
cols = 2
[[projections]]
from = "CA1"
to = "Mhdg"
topology = { type = "nontopo" }
probability = 1
strength = 0.3
plasticity = { rule = "td", eta = 0.5 }
"#;
    let mut n = net(toml);
    n.set_input("CA1", &[1.0, 0.0, 0.5]).unwrap();
    n.cycle();
    let w0 = n.projections()[0].synapses.weight.clone();
    n.learn(Reward::None); // no value system: TD = 0 − 0
    assert_eq!(n.projections()[0].synapses.weight, w0);
    n.learn(Reward::Positive);
    let wp = n.projections()[0].synapses.weight.clone();
    n.learn(Reward::Negative);
    let wn = n.projections()[0].synapses.weight.clone();
    // Synapse order per Mhdg unit: pre 0, 1, 2.
    for k in [0, 2, 3, 5] {
        assert!(wp[k] > w0[k] && wn[k] < wp[k], "active pair {k}");
    }
    for k in [1, 4] {
        assert_eq!(wp[k], w0[k], "silent presynaptic unit {k}");
    }
    let s = n.activity("Mhdg").unwrap()[0];
    assert!(
        (wp[0] - (w0[0] + 0.5 * s * 1.0)).abs() < 1e-6,
        "eq 8 with TD = 1"
    );
}

#[test]
fn readout_peak_is_the_direction_of_a_noisy_hill() {
    let r = PopulationReadout::default();
    assert_eq!(r.preferred(15), 90.0);
    for (seed, &dir) in [0.0f32, 93.0, 180.0, 271.0, 357.0].iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(seed as u64);
        let input: Vec<f32> = (0..60)
            .map(|i| {
                let d = (r.preferred(i) - dir).to_radians();
                // A hill, a weaker second bump 120° away, and noise.
                let second = (r.preferred(i) - dir - 120.0).to_radians();
                (((d.cos() - 1.0) / 0.3).exp()
                    + 0.4 * ((second.cos() - 1.0) / 0.3).exp()
                    + rng.random_range(-0.1..0.1))
                .max(0.0)
            })
            .collect();
        let got = r.decode(&input).unwrap();
        let err = ((got - dir + 540.0).rem_euclid(360.0) - 180.0).abs();
        assert!(err <= 6.0, "direction {dir}: decoded {got}");
        let hill = r.settle(&input);
        let second = ((dir + 120.0) / 6.0).round() as usize % 60;
        let peak = ((dir / 6.0).round() as usize) % 60;
        assert!(
            hill[second] < 0.05 * hill[peak],
            "the settled hill is unimodal"
        );
    }
    assert_eq!(r.decode(&[0.0; 60]), None);
    assert_eq!(r.decode(&[1.0; 59]), None);
}

#[test]
fn voltage_dependent_inputs_count_only_above_delta_vdep() {
    // H: V = 0.3 from X (voltage-independent); Y adds V·0.5 when V ≥ δvdep.
    let toml = |vdep: f32| {
        format!(
            r#"
[[areas]]
name = "X"
rows = 1
cols = 1
role = "input"
[[areas]]
name = "Y"
rows = 1
cols = 1
role = "input"
[[areas]]
name = "H"
rows = 1
cols = 1
vdep_threshold = {vdep}
[[projections]]
from = "X"
to = "H"
topology = {{ type = "nontopo" }}
probability = 1
strength = 0.3
[[projections]]
from = "Y"
to = "H"
topology = {{ type = "nontopo" }}
probability = 1
strength = 0.5
voltage_dependent = true
"#
        )
    };
    for (vdep, post) in [(0.2f32, 0.3f64 + 0.3 * 0.5), (0.5, 0.3)] {
        let mut n = net(&toml(vdep));
        n.set_input("X", &[1.0]).unwrap();
        n.set_input("Y", &[1.0]).unwrap();
        n.cycle();
        assert!(
            close(n.activity("H").unwrap()[0], post.tanh()),
            "δvdep {vdep}"
        );
        assert_eq!(n.projection_index("Y", "H"), Ok(Some(1)));
        assert_eq!(n.projection_index("H", "Y"), Ok(None));
    }
}

#[test]
fn the_rational_tanh_matches_libm() {
    let mut worst = 0.0f32;
    for k in -20_000..=20_000 {
        let x = k as f32 * 0.001;
        worst = worst.max((super::network::tanh(x) - x.tanh()).abs());
    }
    assert!(worst < 1e-6, "{worst}");
    assert_eq!(super::network::tanh(0.0), 0.0);
    assert!((super::network::tanh(50.0) - 1.0).abs() < 1e-6);
}
