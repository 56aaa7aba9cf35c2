//! Free flight (`free_flight.rs`) changes no bit: walks that bump into walls, pillars and
//! slanted edges, with obstacles added and the robot teleported on the way, give the same
//! poses, odometry and range readings at every step with it and without it.

mod common;

use animat_world::{ArenaConfig, SenseRequest, WallConfig, World, WorldOptions};
use common::{preset_text, OUTLINE};

/// A walk's commands: a new (forward, turn) every 15 steps from a fixed generator,
/// forward from −0.1 to the robot's top speed so that it often drives into things.
fn command(k: usize, seed: u64) -> (f64, f64) {
    let mut x = (k as u64 / 15 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ seed;
    x ^= x >> 31;
    x = x.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x ^= x >> 27;
    let a = (x & 0xffff) as f64 / 65535.0;
    let b = ((x >> 16) & 0xffff) as f64 / 65535.0;
    (-0.1 + 0.7 * a, 2.0 * b - 1.0)
}

/// Every step's pose, odometry and range readings, as bits.
fn walk(text: &str, seed: u64, steps: usize, free: bool) -> (Vec<u64>, u64) {
    let cfg = ArenaConfig::from_toml(text).unwrap();
    let mut w = World::new(cfg, WorldOptions { seed, dt: 0.05 }).unwrap();
    w.set_free_flight(free);
    let mut bits = Vec::new();
    for k in 0..steps {
        if k == steps / 3 {
            let [x, y, _] = w.pose();
            let at = [x + 0.6, y];
            let wall = WallConfig::segment(at, [at[0], at[1] + 0.8]);
            // The wall may not fit there; a refused wall changes nothing.
            let _ = w.add_obstacle(wall);
        }
        if k == 2 * steps / 3 {
            let [sx, sy] = w.config().arena.size;
            let _ = w.teleport(sx / 2.0, sy / 2.0, 1.0);
        }
        let (v, t) = command(k, seed);
        w.step(v, t).unwrap();
        let p = w.sense(SenseRequest {
            camera: false,
            landmarks: false,
            range: true,
        });
        bits.extend(w.pose().map(f64::to_bits));
        bits.extend(p.odometry.pose.map(f64::to_bits));
        for g in &p.range {
            bits.extend(g.values.iter().map(|v| v.to_bits() as u64));
        }
    }
    (bits, w.free_flight_steps())
}

fn same_with_and_without(name: &str, text: &str, seed: u64) {
    let steps = 3000;
    let (with, free) = walk(text, seed, steps, true);
    let (without, none) = walk(text, seed, steps, false);
    assert_eq!(none, 0, "{name}: free flight was off");
    let first = with.iter().zip(&without).position(|(a, b)| a != b);
    assert_eq!(
        first, None,
        "{name}, seed {seed}: the walks part at value {first:?}"
    );
    assert!(
        free as f64 > 0.1 * steps as f64,
        "{name}: only {free} of {steps} steps in free flight"
    );
}

#[test]
fn presets_walk_the_same_bits_with_free_flight() {
    for name in ["open-field", "two-rooms", "home-lab", "t-maze"] {
        for seed in [0, 1] {
            same_with_and_without(name, &preset_text(name), seed);
        }
    }
}

#[test]
fn an_outline_room_walks_the_same_bits_with_free_flight() {
    same_with_and_without("outline", OUTLINE, 3);
}

/// Pillars and boxes near the walls and each other, with gaps narrower than the robot.
const CLUTTER: &str = r##"
[arena]
size = [5.0, 4.0]
[[walls]]
from = [1.2, 1.0]
to = [2.0, 1.0]
thickness = 0.3
[[walls]]
from = [3.3, 2.4]
to = [3.3, 3.4]
thickness = 0.2
[[landmarks]]
kind = "pillar"
at = [0.42, 2.0]
radius = 0.12
color = "#c04040"
[[landmarks]]
kind = "pillar"
at = [2.5, 2.2]
radius = 0.2
color = "#c04040"
[[landmarks]]
kind = "pillar"
at = [2.9, 2.0]
radius = 0.1
color = "#c04040"
[[landmarks]]
kind = "pillar"
at = [4.2, 0.8]
radius = 0.25
color = "#c04040"
[robot]
start = [1.0, 3.0, 0.0]
"##;

#[test]
fn a_cluttered_room_walks_the_same_bits_with_free_flight() {
    for seed in [4, 5] {
        same_with_and_without("clutter", CLUTTER, seed);
    }
}

#[test]
fn a_fast_robot_at_a_long_step_is_never_in_free_flight_beyond_one_substep() {
    // Sub-stepped steps go through rapier: the disc is forgotten, nothing breaks.
    let cfg = ArenaConfig::from_toml(&preset_text("open-field")).unwrap();
    let mut w = World::new(cfg, WorldOptions { seed: 0, dt: 0.5 }).unwrap();
    for _ in 0..200 {
        let n = w.substeps(0.5, 0.0);
        let before = w.free_flight_steps();
        w.step(0.5, 0.0).unwrap();
        if n > 1 {
            assert_eq!(w.free_flight_steps(), before);
        }
    }
}
