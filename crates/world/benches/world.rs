//! Criterion benches: a world step, and a 360 × 48 panorama from the start pose in
//! `open-field`, `two-rooms` and `home-lab` (`panorama_360x48` is open-field's).

use animat_world::{ArenaConfig, SenseRequest, World, WorldOptions};
use criterion::{criterion_group, criterion_main, Criterion};

fn preset(name: &str) -> World {
    let path = format!(
        "{}/../../python/animat/arenas/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("preset is readable");
    let cfg = ArenaConfig::from_toml(&text).expect("preset parses");
    World::new(cfg, WorldOptions::default()).expect("world builds")
}

fn bench(c: &mut Criterion) {
    let mut w = preset("open-field");
    c.bench_function("world_step", |b| b.iter(|| w.step(0.2, 0.3).unwrap()));
    let mut w = preset("open-field");
    let range_only = SenseRequest {
        camera: false,
        landmarks: false,
        range: true,
    };
    let mut p = animat_world::Percept::default();
    c.bench_function("world_step_and_range", |b| {
        b.iter(|| {
            w.sense_into(range_only, &mut p);
            w.step(0.2, 0.3).unwrap()
        })
    });
    let w = preset("open-field");
    c.bench_function("panorama_360x48", |b| b.iter(|| w.render()));
    for name in ["two-rooms", "home-lab"] {
        let w = preset(name);
        c.bench_function(&format!("panorama_360x48_{name}"), |b| {
            b.iter(|| w.render())
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
