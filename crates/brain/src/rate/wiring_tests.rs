//! Receptive fields, connection probability, weights and seeded determinism of the
//! wiring, on small hand-checked shapes.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::description::{NetworkDescription, Topology};
use super::network::Network;
use super::wiring::{centre, projection_rng, receptive_field, wire, Csc, Shape, WiringSpec};

fn field(t: Topology, pre: Shape, post: Shape, i: usize) -> Vec<u32> {
    let mut out = Vec::new();
    receptive_field(t, pre, post, i, &mut out);
    out
}

fn spec(t: Topology, pre: Shape, post: Shape, p: f32) -> WiringSpec {
    WiringSpec {
        topology: t,
        pre,
        post,
        probability: p,
        strength: 0.5,
        variation: 0.2,
        recurrent: false,
    }
}

const RECT3: Topology = Topology::Rectangular { h: 3.0, w: 3.0 };
const S5: Shape = Shape { rows: 5, cols: 5 };

#[test]
fn rectangular_3x3_on_5x5_is_the_unit_and_its_eight_neighbours() {
    // Centre (2, 2) = 12: rows 1..=3, cols 1..=3.
    assert_eq!(
        field(RECT3, S5, S5, 12),
        vec![6, 7, 8, 11, 12, 13, 16, 17, 18]
    );
    // Corner (0, 0): clipped to rows 0..=1, cols 0..=1.
    assert_eq!(field(RECT3, S5, S5, 0), vec![0, 1, 5, 6]);
    // Edge (4, 2) = 22: rows 3..=4, cols 1..=3.
    assert_eq!(field(RECT3, S5, S5, 22), vec![16, 17, 18, 21, 22, 23]);
    // With P = 1 every candidate is wired: per axis 2 + 3 + 3 + 3 + 2 = 13, so 13².
    let csr = wire(&spec(RECT3, S5, S5, 1.0), &mut ChaCha8Rng::seed_from_u64(1));
    assert_eq!(csr.len(), 169);
    assert_eq!(csr.rows(), 25);
    assert_eq!(&csr.pre[csr.range(12)], &[6, 7, 8, 11, 12, 13, 16, 17, 18]);
}

#[test]
fn one_by_one_is_one_to_one_and_small_fields_round_up_to_one_unit() {
    for t in [
        Topology::Rectangular { h: 1.0, w: 1.0 },
        Topology::Rectangular { h: 0.5, w: 0.5 },
    ] {
        for i in 0..25 {
            assert_eq!(field(t, S5, S5, i), vec![i as u32]);
        }
    }
}

#[test]
fn doughnut_1_2_is_the_twelve_units_at_distance_1_to_2() {
    let t = Topology::Doughnut { r1: 1.0, r2: 2.0 };
    // Around (2, 2): the 4 at d = 1, the 4 diagonals at √2, the 4 at d = 2; not the
    // centre (d = 0), not (±1, ±2) (√5) or (±2, ±2) (√8).
    assert_eq!(
        field(t, S5, S5, 12),
        vec![2, 6, 7, 8, 10, 11, 13, 14, 16, 17, 18, 22]
    );
    // Corner (0, 0): (0,1), (0,2), (1,0), (1,1), (2,0).
    assert_eq!(field(t, S5, S5, 0), vec![1, 2, 5, 6, 10]);
    // On a 1 × 60 line (Mhdg) the doughnut is ±1, ±2.
    let line = Shape::new(1, 60);
    assert_eq!(field(t, line, line, 30), vec![28, 29, 31, 32]);
    assert_eq!(field(t, line, line, 0), vec![1, 2]);
}

#[test]
fn nontopo_is_everything_and_probability_0_or_1_is_exact() {
    let (pre, post) = (Shape::new(4, 3), Shape::new(2, 2));
    assert_eq!(
        field(Topology::Nontopo, pre, post, 3),
        (0..12).collect::<Vec<_>>()
    );
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    assert_eq!(
        wire(&spec(Topology::Nontopo, pre, post, 1.0), &mut rng).len(),
        48
    );
    assert_eq!(
        wire(&spec(Topology::Nontopo, pre, post, 0.0), &mut rng).len(),
        0
    );
    // P = 0.5 on 900 × 900 candidates: within 5 σ of 405,000.
    let big = Shape::new(30, 30);
    let n = wire(&spec(Topology::Nontopo, big, big, 0.5), &mut rng).len() as f64;
    assert!(
        (n - 405_000.0).abs() < 5.0 * (810_000.0f64 * 0.25).sqrt(),
        "{n}"
    );
}

#[test]
fn recurrent_projections_have_no_self_synapse() {
    let mut s = spec(Topology::Nontopo, S5, S5, 1.0);
    s.recurrent = true;
    let csr = wire(&s, &mut ChaCha8Rng::seed_from_u64(4));
    assert_eq!(csr.len(), 25 * 24);
    for i in 0..25 {
        assert!(!csr.pre[csr.range(i)].contains(&(i as u32)));
    }
}

#[test]
fn different_shapes_scale_the_centre() {
    // 10 × 10 post on 5 × 5 pre: (3, 7) sits over (⌊3.5/2⌋, ⌊7.5/2⌋) = (1, 3).
    assert_eq!(centre(Shape::new(10, 10), S5, 3, 7), (1, 3));
    let one = Topology::Rectangular { h: 1.0, w: 1.0 };
    assert_eq!(field(one, S5, Shape::new(10, 10), 37), vec![8]);
    // 5 × 5 post on 10 × 10 pre: (1, 3) sits over (⌊1.5·2⌋, ⌊3.5·2⌋) = (3, 7).
    assert_eq!(centre(S5, Shape::new(10, 10), 1, 3), (3, 7));
    // HD (1 × 360) → ANT (15 × 15) with 1 × 6: column c sits over HD 24c + 12 and sees
    // HD 24c + 10 ..= 24c + 15, whatever its row.
    let (hd, ant) = (Shape::new(1, 360), Shape::new(15, 15));
    let t = Topology::Rectangular { h: 1.0, w: 6.0 };
    assert_eq!(field(t, hd, ant, 2), (58..=63).collect::<Vec<u32>>());
    assert_eq!(
        field(t, hd, ant, 14 * 15 + 2),
        (58..=63).collect::<Vec<u32>>()
    );
}

#[test]
fn weights_lie_in_strength_plus_minus_half_the_variation_and_keep_their_sign() {
    let mut s = spec(Topology::Nontopo, S5, S5, 1.0);
    let csr = wire(&s, &mut ChaCha8Rng::seed_from_u64(5));
    assert!(csr.weight.iter().all(|&w| (0.4..0.6).contains(&w)));
    let spread = csr.weight.iter().copied().fold(f32::MIN, f32::max)
        - csr.weight.iter().copied().fold(f32::MAX, f32::min);
    assert!(spread > 0.15, "weights vary: {spread}");
    s.strength = -0.05;
    s.variation = 0.2;
    let csr = wire(&s, &mut ChaCha8Rng::seed_from_u64(5));
    assert!(csr.weight.iter().all(|&w| (-0.15..=0.0).contains(&w)));
    assert!(csr.weight.contains(&0.0), "clipped at 0, never positive");
}

#[test]
fn wiring_is_determined_by_the_seed() {
    let desc = NetworkDescription::paper003();
    let (a, b, c) = (
        Network::new(&desc, 7).unwrap(),
        Network::new(&desc, 7).unwrap(),
        Network::new(&desc, 8).unwrap(),
    );
    assert_eq!(a.projections(), b.projections());
    assert_ne!(a.projections(), c.projections());
    // The keyed streams: same key, same draws; another key or seed, other draws.
    use rand::Rng;
    let draw = |seed, key| projection_rng(seed, key).random::<u64>();
    assert_eq!(draw(1, "CA3->CA3#0"), draw(1, "CA3->CA3#0"));
    assert_ne!(draw(1, "CA3->CA3#0"), draw(1, "CA3->CA3#1"));
    assert_ne!(draw(1, "CA3->CA3#0"), draw(2, "CA3->CA3#0"));
    // A projection's wiring does not depend on the others: drop the first projection
    // and the rest are wired identically.
    let mut fewer = desc.clone();
    fewer.projections.remove(0);
    let d = Network::new(&fewer, 7).unwrap();
    assert_eq!(&a.projections()[1..], d.projections());
}

#[test]
fn pushing_the_active_units_equals_the_full_product() {
    use rand::Rng;
    let (pre, post) = (Shape::new(12, 9), Shape::new(7, 8));
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let csr = wire(
        &spec(Topology::Doughnut { r1: 0.0, r2: 3.0 }, pre, post, 0.6),
        &mut rng,
    );
    let csc = Csc::of(&csr, pre.len());
    assert_eq!(csc.post.len(), csr.len());
    let s: Vec<f32> = (0..pre.len())
        .map(|_| {
            if rng.random::<f32>() < 0.2 {
                rng.random()
            } else {
                0.0
            }
        })
        .collect();
    let active: Vec<u32> = (0..pre.len() as u32)
        .filter(|&j| s[j as usize] != 0.0)
        .collect();
    let (mut full, mut pushed) = (vec![0.0; post.len()], vec![1.0; post.len()]);
    csr.mat_vec(&s, &mut full);
    csc.push(&csr, &s, &active, &mut pushed);
    for (a, b) in full.iter().zip(&pushed) {
        assert!((a - b).abs() < 1e-5, "{a} {b}");
    }
    assert!(full.iter().any(|&x| x > 0.0));
}

#[test]
fn huge_fields_cover_the_grid_without_overflow() {
    let all: Vec<u32> = (0..25).collect();
    for t in [
        Topology::Rectangular { h: 1e30, w: 1e30 },
        Topology::Doughnut { r1: 0.0, r2: 1e30 },
    ] {
        assert_eq!(field(t, S5, S5, 7), all);
    }
}
