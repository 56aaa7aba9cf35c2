//! Criterion benches of the rate-coded engine on the paper's full network (Tables
//! A1–A3): one cycle, and 39 cycles (a decision without vision: 3 looks × 13 cycles).

use animat_brain::rate::{HeadDirectionCells, Network, Reward};
use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn driven() -> Network {
    let mut n = Network::paper003(1);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let shape: Vec<f32> = (0..256).map(|_| rng.random::<f32>()).collect();
    let color: Vec<f32> = (0..68).map(|i| if i < 17 { 1.0 } else { 0.0 }).collect();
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

criterion_group!(benches, bench);
criterion_main!(benches);
