//! Criterion bench of the closed loop with `RandomWalk` in `open-field`.

use animat_brain::{RandomWalk, RandomWalkParams};
use animat_sim::{run, RunOptions};
use animat_world::{ArenaConfig, World, WorldOptions};
use criterion::{criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let text = include_str!("../../../python/animat/arenas/open-field.toml");
    let cfg = ArenaConfig::from_toml(text).expect("preset parses");
    let mut world = World::new(cfg, WorldOptions::default()).expect("world builds");
    let mut brain = RandomWalk::new(RandomWalkParams::default(), 1);
    let opts = RunOptions::default();
    c.bench_function("loop_random_walk_1000_steps", |b| {
        b.iter(|| run(&mut world, &mut brain, 1000, &opts).unwrap())
    });
    let cam = RunOptions {
        camera_every: 1,
        ..RunOptions::default()
    };
    c.bench_function("loop_random_walk_camera_100_steps", |b| {
        b.iter(|| run(&mut world, &mut brain, 100, &cam).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
