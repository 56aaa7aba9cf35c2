//! Criterion benches: a world step and a 360 × 48 panorama in `open-field`.

use animat_world::{ArenaConfig, SenseRequest, World, WorldOptions};
use criterion::{criterion_group, criterion_main, Criterion};

fn open_field() -> World {
    let text = include_str!("../../../python/animat/arenas/open-field.toml");
    let cfg = ArenaConfig::from_toml(text).expect("preset parses");
    World::new(cfg, WorldOptions::default()).expect("world builds")
}

fn bench(c: &mut Criterion) {
    let mut w = open_field();
    c.bench_function("world_step", |b| b.iter(|| w.step(0.2, 0.3).unwrap()));
    let mut w = open_field();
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
    let w = open_field();
    c.bench_function("panorama_360x48", |b| b.iter(|| w.render()));
}

criterion_group!(benches, bench);
criterion_main!(benches);
