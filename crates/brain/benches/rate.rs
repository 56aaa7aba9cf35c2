//! Criterion benches of the rate-coded engine on the paper's full network (Tables
//! A1–A3): one cycle, and 39 cycles (a decision without vision: 3 looks × 13 cycles);
//! and a whole decision of the `HippocampusBrain` (3 views of 64 × 48 through HMAX,
//! 256 prototypes, 3 × 13 cycles with BCM, the readout) and a reward (13 cycles of
//! BCM + TD).

use animat_brain::hippocampus::{HippocampusBrain, HippocampusParams};
use animat_brain::rate::{HeadDirectionCells, Network, Reward};
use animat_brain::Image;
use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn driven() -> Network {
    let mut n = Network::paper003(1);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let shape: Vec<f32> = (0..256).map(|_| rng.random::<f32>()).collect();
    let color: Vec<f32> = (0..48).map(|i| if i < 12 { 1.0 } else { 0.0 }).collect();
    let mut hd = Vec::new();
    HeadDirectionCells::default().activity(1.0, &mut hd);
    n.set_input("V1shape", &shape).unwrap();
    n.set_input("V1color", &color).unwrap();
    n.set_input("HD", &hd).unwrap();
    // Warm up to a running state.
    for _ in 0..13 {
        n.cycle();
    }
    n
}

fn bench(c: &mut Criterion) {
    let mut n = driven();
    println!(
        "paper003: {} areas, {} neurons, {} synapses",
        n.area_count(),
        n.neuron_count(),
        n.synapse_count()
    );
    c.bench_function("rate/paper003/cycle", |b| b.iter(|| n.cycle()));
    let mut n = driven();
    c.bench_function("rate/paper003/39_cycles", |b| {
        b.iter(|| {
            for _ in 0..39 {
                n.cycle();
            }
        })
    });
    let mut n = driven();
    c.bench_function("rate/paper003/39_cycles_with_learning", |b| {
        b.iter(|| n.run_and_learn(39, Reward::None))
    });
    // The worst case: every unit of every area active, so every projection is a full
    // CSR product (39 cycles' worth of eq 2, without the activation).
    let n = driven();
    let dense: Vec<Vec<f32>> = n.areas().iter().map(|a| vec![0.5; a.shape.len()]).collect();
    let mut out: Vec<Vec<f32>> = n
        .projections()
        .iter()
        .map(|p| vec![0.0; p.input.len()])
        .collect();
    c.bench_function("rate/paper003/39_dense_matvecs", |b| {
        b.iter(|| {
            for _ in 0..39 {
                for (p, o) in n.projections().iter().zip(&mut out) {
                    p.synapses.mat_vec(&dense[p.from], o);
                }
            }
        })
    });
}

/// A 64 × 48 view: a coloured card with a bright square, placed at column `at`.
fn card(colour: [u8; 3], at: usize) -> Image {
    let (rows, columns) = (48, 64);
    let mut pixels = vec![128u8; rows * columns * 3];
    for r in 8..40 {
        for c in at..(at + 24).min(columns) {
            let bright = (14..34).contains(&r) && (at + 6..at + 18).contains(&c);
            let px = if bright { [255, 255, 255] } else { colour };
            pixels[(r * columns + c) * 3..][..3].copy_from_slice(&px);
        }
    }
    Image {
        rows,
        columns,
        pixels,
        depth: vec![1.0; columns],
        hit: vec![0; columns],
    }
}

fn decision(c: &mut Criterion) {
    let views = [
        (card([200, 40, 40], 20), 0.0f64),
        (card([40, 60, 200], 10), 90f64.to_radians()),
        (card([40, 160, 60], 30), 180f64.to_radians()),
        (card([230, 200, 20], 5), 270f64.to_radians()),
    ];
    let mut b = HippocampusBrain::paper003(HippocampusParams::default());
    // The prototypes come from the first four views.
    for (img, compass) in &views {
        b.view(img, *compass, true).unwrap();
    }
    b.decide();
    c.bench_function("hippocampus/decision_3_views_with_hmax", |bn| {
        bn.iter(|| {
            for (img, compass) in &views[..3] {
                b.view(img, *compass, true).unwrap();
            }
            b.decide()
        })
    });
    c.bench_function("hippocampus/reward_13_cycles_with_hmax", |bn| {
        bn.iter(|| b.reward(&views[0].0, views[0].1, true).unwrap())
    });
}

criterion_group!(benches, bench, decision);
criterion_main!(benches);
