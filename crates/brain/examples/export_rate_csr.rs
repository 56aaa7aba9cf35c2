//! Export the paper-003 network (Tables A1–A3, seed 1, driven as in the criterion
//! bench) as JSON for `benchmarks/bench_rate_numpy.py`: the state after 13 warm-up
//! cycles, and the state 39 cycles later, so the script can check its own cycle.
//!
//! `cargo run --release -p animat-brain --example export_rate_csr -- OUT.json`

use animat_brain::rate::{HeadDirectionCells, Network};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: export_rate_csr OUT.json")?;
    let mut n = Network::paper003(1);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let shape: Vec<f32> = (0..256).map(|_| rng.random::<f32>()).collect();
    let color: Vec<f32> = (0..48).map(|i| if i < 12 { 1.0 } else { 0.0 }).collect();
    let mut hd = Vec::new();
    HeadDirectionCells::default().activity(1.0, &mut hd);
    n.set_input("V1shape", &shape)?;
    n.set_input("V1color", &color)?;
    n.set_input("HD", &hd)?;
    for _ in 0..13 {
        n.cycle();
    }
    let before = serde_json::to_value(&n)?;
    for _ in 0..39 {
        n.cycle();
    }
    let after = serde_json::to_value(&n)?;
    let out = serde_json::json!({ "before": before, "after": after, "cycles": 39 });
    std::fs::write(&path, serde_json::to_string(&out)?)?;
    println!(
        "{path}: {} areas, {} neurons, {} synapses",
        n.area_count(),
        n.neuron_count(),
        n.synapse_count()
    );
    Ok(())
}
