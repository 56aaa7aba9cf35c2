//! Eqs 2–9 on hand-computed cases, the readout, the paper's description, description
//! errors, and the auto-association of Fig. 4.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::description::{NetworkDescription, Plasticity};
use super::network::{Network, NetworkError};
use super::plasticity::{td_signal, BcmParams, Reward};
use super::readout::PopulationReadout;
use super::theta::theta_rhythm;

fn net(toml: &str) -> Network {
    Network::new(&NetworkDescription::from_toml(toml).unwrap(), 1).unwrap()
}

const HAND: &str = r#"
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

fn close(a: f32, b: f64) -> bool {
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
fn the_paper_description_parses_and_builds_with_the_expected_counts() {
    let desc = NetworkDescription::paper003();
    assert_eq!(desc.areas.len(), 20, "19 areas of Table A1 + TR");
    assert_eq!(
        desc.projections.len(),
        38,
        "29 (A2) + 7 (A3) + CA1→Mhdg + HD→Mhdg"
    );
    let gains = desc.projections.iter().filter(|p| p.gain != 1.0).count();
    assert_eq!(gains, 10, "the input gains of docs/reproduction.md");
    let bcm = desc
        .projections
        .iter()
        .filter(|p| matches!(p.plasticity, Plasticity::Bcm(_)));
    assert_eq!(bcm.count(), 7);
    let n = Network::paper003(1);
    assert_eq!(n.area_count(), 20);
    assert_eq!(n.neuron_count(), 8684 + 100);
    let synapses = n.synapse_count();
    assert!((110_000..150_000).contains(&synapses), "{synapses}");
    assert_eq!(n.activity("CA1").unwrap().len(), 400);
    assert_eq!(n.activity("Mhdg").unwrap().len(), 60);
    // The network runs: drive the inputs, 13 cycles, activity reaches CA1 and Mhdg.
    let mut n = n;
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let shape: Vec<f32> = (0..256).map(|_| rng.random::<f32>()).collect();
    let color: Vec<f32> = (0..48).map(|i| if i < 12 { 1.0 } else { 0.0 }).collect();
    let mut hd = Vec::new();
    super::HeadDirectionCells::default().activity(1.0, &mut hd);
    n.set_input("V1shape", &shape).unwrap();
    n.set_input("V1color", &color).unwrap();
    n.set_input("HD", &hd).unwrap();
    n.run_and_learn(13, Reward::None);
    for a in n.areas() {
        assert!(
            a.activity.iter().all(|x| (0.0..=1.0).contains(x)),
            "{}",
            a.name
        );
    }
    // With the input gains (docs/reproduction.md) the activity reaches the
    // hippocampus proper and the motor area.
    for area in ["IT", "ANT", "ECII&III", "DG", "CA3", "CA1", "Mhdg"] {
        assert!(
            n.activity(area).unwrap().iter().any(|&x| x > 0.0),
            "{area} is active"
        );
    }
}

fn err(toml: &str) -> String {
    NetworkDescription::from_toml(toml).unwrap_err().field
}

#[test]
fn gains_multiply_the_input_and_are_checked() {
    let toml = |gain: f32| {
        format!(
            "[[areas]]\nname = \"X\"\nrows = 1\ncols = 1\nrole = \"input\"\n\
             [[areas]]\nname = \"H\"\nrows = 1\ncols = 1\n\
             [[projections]]\nfrom = \"X\"\nto = \"H\"\ntopology = {{ type = \"nontopo\" }}\n\
             probability = 1\nstrength = 0.2\ngain = {gain}\n"
        )
    };
    let mut n = net(&toml(3.0));
    n.set_input("X", &[1.0]).unwrap();
    n.cycle();
    assert!(close(n.activity("H").unwrap()[0], 0.6f64.tanh()));
    assert_eq!(err(&toml(-1.0)), "projections[0].gain");
}

#[test]
fn bad_descriptions_name_the_field() {
    let area = "[[areas]]\nname = \"A\"\nrows = 2\ncols = 2\n";
    let proj = |body: &str| format!("{area}[[projections]]\n{body}");
    let ok = "from = \"A\"\nto = \"A\"\ntopology = { type = \"nontopo\" }\nprobability = 0.5\nstrength = 0.1\n";
    assert!(NetworkDescription::from_toml(&proj(ok)).is_ok());
    assert_eq!(
        err(&proj(&ok.replace("to = \"A\"", "to = \"CA9\""))),
        "projections[0].to"
    );
    assert_eq!(
        err(&proj(&ok.replace("from = \"A\"", "from = \"B\""))),
        "projections[0].from"
    );
    assert_eq!(
        err(&proj(&ok.replace("0.5", "1.5"))),
        "projections[0].probability"
    );
    assert_eq!(
        err(&proj(&ok.replace("0.5", "-0.1"))),
        "projections[0].probability"
    );
    assert_eq!(
        err(&proj(&ok.replace("0.1", "-0.1"))),
        "projections[0].strength"
    );
    let donut = ok.replace(
        "{ type = \"nontopo\" }",
        "{ type = \"doughnut\", r1 = 3, r2 = 2 }",
    );
    assert_eq!(err(&proj(&donut)), "projections[0].topology.r2");
    let rect = ok.replace(
        "{ type = \"nontopo\" }",
        "{ type = \"rectangular\", h = 0, w = 2 }",
    );
    assert_eq!(err(&proj(&rect)), "projections[0].topology.h");
    let bcm = format!("{ok}plasticity = {{ rule = \"bcm\", eta = -1 }}\n");
    assert_eq!(err(&proj(&bcm)), "projections[0].plasticity.eta");
    assert_eq!(err(&area.replace("rows = 2", "rows = 0")), "areas[0].rows");
    assert_eq!(err(&area.replace("cols = 2", "cols = 0")), "areas[0].cols");
    assert_eq!(err(&format!("{area}{area}")), "areas[1].name");
    // Type errors and unknown fields come from the parser with their path.
    assert_eq!(
        err(&area.replace("rows = 2", "rows = \"x\"")),
        "areas[0].rows"
    );
    assert_eq!(err(&area.replace("rows = 2", "rows = -2")), "areas[0].rows");
    assert_eq!(err(&format!("{area}colour = 1\n")), "areas[0].colour");
    assert_eq!(
        err("value_area = \"S\"\n[[areas]]\nname = \"A\"\nrows = 1\ncols = 1\n"),
        "value_area"
    );
    let e = NetworkDescription::from_toml(&proj(&ok.replace("0.5", "2"))).unwrap_err();
    assert!(
        e.to_string().starts_with("projections[0].probability: "),
        "{e}"
    );
}

#[test]
fn network_misuse_names_the_area() {
    let mut n = net(HAND);
    assert_eq!(
        n.set_input("Z", &[1.0]),
        Err(NetworkError::UnknownArea("Z".into()))
    );
    assert_eq!(
        n.set_input("B", &[1.0]),
        Err(NetworkError::NotInput("B".into()))
    );
    assert_eq!(
        n.set_input("A", &[1.0]),
        Err(NetworkError::Length {
            area: "A".into(),
            expected: 2,
            got: 1
        })
    );
    assert!(n.activity("Z").is_err());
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
