//! The range fans read what rapier's query pipeline reads, bit for bit: the fans cast
//! through the camera's caster (`caster.rs`), and every reading of `World::sense` is
//! compared with the one the fans gave when each ray went through the pipeline
//! (`QueryPipeline::cast_ray` from the robot's centre, less its radius, capped at the
//! range), over random poses and along walks that rub the walls, in the presets, an
//! outline arena with slanted walls, with obstacles added, and with the person walking.

mod common;
use common::OUTLINE;

use animat_world::{
    ArenaConfig, RangeConfig, RangeReading, SenseRequest, WallConfig, World, WorldOptions,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier2d::prelude::*;

const RANGE_ONLY: SenseRequest = SenseRequest {
    camera: false,
    landmarks: false,
    range: true,
};

/// The arena in `text` with its own fans and, besides, a dense one: 90 rays out to 3 m,
/// so that rays graze pillars and run along walls.
fn world(text: &str) -> World {
    let mut cfg = ArenaConfig::from_toml(text).unwrap_or_else(|e| panic!("{e}"));
    cfg.robot.range.push(RangeConfig {
        name: "dense".into(),
        angles: (0..90).map(|k| -180.0 + 4.0 * k as f64 + 0.37).collect(),
        max_range: 3.0,
    });
    World::new(cfg, WorldOptions { seed: 5, dt: 0.05 }).unwrap_or_else(|e| panic!("{e}"))
}

fn preset(name: &str) -> World {
    world(&common::preset_text(name))
}

/// What one fan read when its rays went through rapier's pipeline (noise off).
fn rapier_fan(w: &World, g: &RangeReading) -> Vec<f32> {
    let [x, y, h] = w.pose();
    let (o, heading) = (Vector::new(x as f32, y as f32), h as f32);
    let radius = w.config().robot.radius as f32;
    w.with_query(|qp| {
        g.angles
            .iter()
            .map(|&a| {
                let th = heading + a;
                let ray = Ray::new(o, Vector::new(th.cos(), th.sin()));
                let d = match qp.cast_ray(&ray, radius + g.max_range, true) {
                    Some((_, toi)) => (toi - radius).max(0.0),
                    None => g.max_range,
                };
                d.min(g.max_range)
            })
            .collect()
    })
}

/// Compares every fan's readings where the robot stands; returns the rays compared and
/// how many of them hit something within range.
fn compare_here(w: &mut World) -> (usize, usize) {
    assert_eq!(w.config().robot.noise.range, 0.0);
    let p = w.sense(RANGE_ONLY);
    let (mut rays, mut hits) = (0, 0);
    for g in &p.range {
        let want = rapier_fan(w, g);
        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(&g.values),
            bits(&want),
            "fan {} at {:?}: {:?} vs {:?}",
            g.name,
            w.pose(),
            g.values,
            want
        );
        rays += want.len();
        hits += want.iter().filter(|&&d| d < g.max_range).count();
    }
    (rays, hits)
}

/// Random free poses, then a walk that drives into walls and slides along them.
fn compare(w: &mut World, poses: usize, seed: u64) -> (usize, usize) {
    let [sx, sy] = w.config().arena.size;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut rays, mut hits) = (0, 0);
    let mut add = |(r, h): (usize, usize)| {
        rays += r;
        hits += h;
    };
    let mut placed = 0;
    while placed < poses {
        let (x, y) = (rng.random_range(0.0..sx), rng.random_range(0.0..sy));
        let heading = rng.random_range(-3.2..3.2);
        if w.teleport(x, y, heading).is_ok() {
            add(compare_here(w));
            placed += 1;
        }
    }
    for k in 0..poses * 2 {
        let turn = if k % 40 < 30 { 0.0 } else { 2.0 };
        w.step(0.5, turn).unwrap();
        add(compare_here(w));
    }
    (rays, hits)
}

#[test]
fn the_presets_read_as_rapier_reads_them() {
    for (k, name) in [
        "open-field",
        "two-rooms",
        "home-lab",
        "t-maze",
        "plus-maze",
        "survival",
    ]
    .iter()
    .enumerate()
    {
        let (rays, hits) = compare(&mut preset(name), 200, k as u64);
        assert!(hits > rays / 5, "{name}: {hits} hits of {rays} rays");
    }
}

#[test]
fn an_outline_arena_and_added_obstacles_read_as_rapier_reads_them() {
    let mut w = world(OUTLINE);
    compare(&mut w, 200, 11);
    w.add_obstacle(WallConfig::segment([4.0, 0.4], [5.2, 1.6]))
        .unwrap();
    w.add_obstacle(WallConfig::rectangle([1.6, 4.4], [0.5, 0.3]))
        .unwrap();
    let (rays, hits) = compare(&mut w, 200, 12);
    assert!(hits > rays / 5, "{hits} hits of {rays} rays");
}

#[test]
fn the_walking_person_reads_as_rapier_reads_it() {
    let mut w = preset("follow-person");
    let (mut rays, mut hits) = (0, 0);
    for round in 0..6 {
        for _ in 0..40 {
            w.step(0.2, 0.4).unwrap();
            let (r, h) = compare_here(&mut w);
            rays += r;
            hits += h;
        }
        compare(&mut w, 20, 20 + round);
    }
    assert!(hits > 0, "{hits} hits of {rays} rays");
}
