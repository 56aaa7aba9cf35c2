//! The camera's ray caster gives rapier's hits bit for bit: over random origins (in the
//! room, inside walls and pillars, outside the arena, on faces) and random, axis-aligned
//! and grazing directions in several arenas (presets, an outline arena with slanted
//! walls, added obstacles, a walking person), every layer's collider, entity and
//! distance is the one rapier's query pipeline finds by casting again and again with
//! the colliders already hit excluded (what the camera did before the caster), and so
//! is the texture coordinate at the hit. And renders see the world as it is now: an
//! obstacle just added, the person where it just walked or was put.

mod common;
use common::OUTLINE;

use animat_world::caster::{Caster, MAX_LAYERS};
use animat_world::{ArenaConfig, SenseRequest, WallConfig, World, WorldOptions};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier2d::prelude::*;

fn world(text: &str) -> World {
    let cfg = ArenaConfig::from_toml(text).unwrap_or_else(|e| panic!("{e}"));
    World::new(cfg, WorldOptions { seed: 3, dt: 0.05 }).unwrap_or_else(|e| panic!("{e}"))
}

fn preset(name: &str) -> World {
    world(&common::preset_text(name))
}

/// The layers rapier's pipeline gives along a ray: the nearest hit, then the nearest
/// with it excluded, and so on.
fn rapier_layers(
    qp: &QueryPipeline<'_>,
    o: Vector,
    d: Vector,
    range: f32,
) -> Vec<(ColliderHandle, f32)> {
    let mut excluded: Vec<ColliderHandle> = Vec::new();
    let mut out = Vec::new();
    for _ in 0..MAX_LAYERS {
        let pred = |h: ColliderHandle, _: &Collider| !excluded.contains(&h);
        let mut q = *qp;
        q.filter = q.filter.predicate(&pred);
        let Some((h, toi)) = q.cast_ray(&Ray::new(o, d), range, true) else {
            break;
        };
        out.push((h, toi));
        excluded.push(h);
    }
    out
}

/// Directions from `o`: random ones, the axes and diagonals (zero components), and the
/// two tangents to every disc, nudged both ways by a few ulps' worth.
fn directions(qp: &QueryPipeline<'_>, o: Vector, rng: &mut ChaCha8Rng) -> Vec<Vector> {
    let mut a: Vec<f64> = (0..64).map(|_| rng.random_range(-3.2..3.2)).collect();
    a.extend((0..8).map(|k| k as f64 * std::f64::consts::FRAC_PI_4));
    for (_, co) in qp.colliders.iter() {
        let Some(ball) = co.shape().as_ball() else {
            continue;
        };
        let c = co.position().translation - o;
        let (d, r) = (c.length() as f64, ball.radius as f64);
        if d > r {
            let (mid, half) = ((c.y as f64).atan2(c.x as f64), (r / d).asin());
            for eps in [-1e-6, 0.0, 1e-6] {
                a.extend([mid - half + eps, mid + half + eps]);
            }
        }
    }
    let mut dirs: Vec<Vector> = a
        .iter()
        .map(|a| Vector::new(a.cos() as f32, a.sin() as f32))
        .collect();
    dirs.extend([Vector::new(1.0, 0.0), Vector::new(0.0, -1.0)]);
    dirs
}

/// Compares the caster with rapier from `n` random origins; returns the rays cast, the
/// layers compared and how many of those tie with another layer (as far).
fn compare(w: &World, n: usize, seed: u64) -> (usize, usize, usize) {
    let [sx, sy] = w.config().arena.size;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut rays, mut layers) = (0, 0);
    let mut ties = 0;
    w.with_query(|qp| {
        for k in 0..n {
            let o = match k % 10 {
                // On the outer faces now and then.
                0 => Vector::new(0.0, rng.random_range(0.0..sy) as f32),
                1 => Vector::new(rng.random_range(0.0..sx) as f32, sy as f32),
                // Elsewhere anywhere, the walls, pillars and outside included.
                _ => Vector::new(
                    rng.random_range(-0.3..sx + 0.3) as f32,
                    rng.random_range(-0.3..sy + 0.3) as f32,
                ),
            };
            let range = if k % 7 == 3 { 1.5 } else { 30.0 };
            let caster = Caster::new(qp, o);
            for d in directions(qp, o, &mut rng) {
                let want = rapier_layers(qp, o, d, range);
                let mut got = [None; MAX_LAYERS];
                let count = caster.cast_layers(d, range, &mut got);
                let got: Vec<_> = got.iter().flatten().copied().collect();
                let at =
                    format!("origin {o:?}, direction {d:?}, range {range}: {got:?} vs {want:?}");
                assert_eq!(count, want.len(), "{at}");
                for (g, &(h, toi)) in got.iter().zip(&want) {
                    assert_eq!((g.handle, g.toi.to_bits()), (h, toi.to_bits()), "{at}");
                    let e = qp.colliders[h].user_data as usize;
                    assert_eq!(g.entity, e, "{at}");
                    let p = o + d * toi;
                    let s = w.scene().surface_coordinate(e, p);
                    assert_eq!(w.scene().surface_coordinate(g.entity, o + d * g.toi), s);
                    ties += got.iter().filter(|x| x.toi == g.toi).count() - 1;
                }
                assert_eq!(caster.cast(d, range), got.first().copied(), "{at}");
                rays += 1;
                layers += want.len();
            }
        }
    });
    (rays, layers, ties)
}

#[test]
fn the_presets_are_seen_as_rapier_sees_them() {
    let mut all_ties = 0;
    for (k, name) in ["open-field", "two-rooms", "home-lab", "t-maze", "plus-maze"]
        .iter()
        .enumerate()
    {
        let (rays, layers, ties) = compare(&preset(name), 150, k as u64);
        assert!(
            rays > 10_000 && layers > rays,
            "{name}: {rays} rays, {layers} layers"
        );
        all_ties += ties;
    }
    // The mazes' walls meet end to end with faces that coincide, and some origins lie
    // inside two walls: ties the caster leaves to rapier happen, and were compared.
    assert!(all_ties > 10, "{all_ties} tied layers");
}

#[test]
fn an_outline_arena_with_slanted_walls_and_added_obstacles() {
    let mut w = world(OUTLINE);
    compare(&w, 150, 11);
    w.add_obstacle(WallConfig::segment([4.0, 0.4], [5.2, 1.6]))
        .unwrap();
    w.add_obstacle(WallConfig::rectangle([1.6, 4.4], [0.5, 0.3]))
        .unwrap();
    compare(&w, 150, 12);
}

#[test]
fn the_walking_person_is_seen_as_rapier_sees_it() {
    let mut w = preset("follow-person");
    for round in 0..6 {
        for _ in 0..40 {
            w.step(0.2, 0.4).unwrap();
        }
        compare(&w, 25, 20 + round);
    }
}

/// Each column's depth against rapier's first hit along the same ray, bit for bit.
fn assert_depths_are_rapier(w: &World, pano: &animat_world::Panorama) {
    let [x, y, h] = w.pose();
    let o = Vector::new(x as f32, y as f32);
    let (ch, sh) = ((h as f32).cos(), (h as f32).sin());
    let range = w.camera().config().range as f32;
    w.with_query(|qp| {
        for j in 0..pano.columns {
            let (ca, sa) = w.camera().column_direction(j);
            let d = Vector::new(ch * ca - sh * sa, sh * ca + ch * sa);
            let want = qp
                .cast_ray(&Ray::new(o, d), range, true)
                .map_or(f32::INFINITY, |(_, t)| t);
            assert_eq!(pano.depth[j].to_bits(), want.to_bits(), "column {j}");
        }
    });
}

#[test]
fn a_render_sees_an_obstacle_added_just_before() {
    let mut w = world("[arena]\nsize = [6.0, 3.0]\n[robot]\nstart = [1.0, 1.5, 0.0]\n");
    let j = w.camera().config().columns / 2;
    let before = w.render();
    assert!(
        (before.depth[j] - 5.0).abs() < 1e-3,
        "the east wall, {}",
        before.depth[j]
    );
    let id = w
        .add_obstacle(WallConfig::rectangle([2.5, 1.5], [0.2, 1.0]))
        .unwrap();
    let after = w.render();
    assert_eq!(after.hit[j], id as i32);
    assert!((after.depth[j] - 1.4).abs() < 1e-3, "{}", after.depth[j]);
    assert_ne!(after.pixels, before.pixels);
    assert_depths_are_rapier(&w, &after);
    let sensed = w.sense(SenseRequest::default()).panorama.unwrap();
    assert_eq!(sensed, after);
}

#[test]
fn a_render_sees_the_person_where_it_walked_and_where_it_was_put() {
    let text = "[arena]\nsize = [6.0, 3.0]\n[robot]\nstart = [1.0, 1.5, 0.0]\n\
                [person]\nstart = [3.0, 0.5]\nmode = \"scripted\"\n\
                points = [[3.0, 2.5], [3.0, 0.5]]\npause_probability = 0.0\n";
    let mut w = world(text);
    let person = w.person_entity().unwrap() as i32;
    let mut seen = 0;
    for _ in 0..300 {
        w.step(0.0, 0.0).unwrap();
        let pano = w.render();
        assert_depths_are_rapier(&w, &pano);
        seen += pano.hit.contains(&person) as usize;
    }
    assert!(seen > 250, "seen in {seen} of 300 renders");
    w.set_person_stand(2.0, 1.5).unwrap();
    let pano = w.render();
    let j = pano.columns / 2;
    assert_eq!(pano.hit[j], person, "put right ahead");
    assert!((pano.depth[j] - 0.75).abs() < 1e-3, "{}", pano.depth[j]);
    assert_depths_are_rapier(&w, &pano);
}
