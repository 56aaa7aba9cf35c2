//! The panorama is the image the camera made before it had its own ray caster, bit for
//! bit: pixels, depths and hit ids from many origins and headings (anywhere, walls and
//! outside included) in several arenas, with the person walking and obstacles added,
//! and from the robot's own pose. The reference below is that renderer: one cast per
//! column and layer through rapier's query pipeline, each layer excluding the colliders
//! already hit, its rows shaded pixel by pixel.

use animat_world::caster::Caster;
use animat_world::scene::EntityKind;
use animat_world::{ArenaConfig, Panorama, WallConfig, World, WorldOptions, NO_HIT};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier2d::prelude::*;

const MAX_LAYERS: usize = 4;

fn reference(w: &World, origin: Vector, heading: f32) -> Panorama {
    let (scene, cfg) = (w.scene(), w.camera().config());
    let (rows, cols) = (cfg.rows, cfg.columns);
    let vfov = cfg.vfov.to_radians();
    let rows_tan: Vec<f32> = (0..rows)
        .map(|i| (vfov / 2.0 - (i as f64 + 0.5) * vfov / rows as f64).tan() as f32)
        .collect();
    let mut out = Panorama {
        rows,
        columns: cols,
        pixels: vec![0; rows * cols * 3],
        depth: vec![f32::INFINITY; cols],
        hit: vec![NO_HIT; cols],
    };
    let (ch, sh) = (heading.cos(), heading.sin());
    let (range, cam_h) = (cfg.range as f32, cfg.height as f32);
    w.with_query(|qp| {
        for j in 0..cols {
            let (ca, sa) = w.camera().column_direction(j);
            let dir = Vector::new(ch * ca - sh * sa, sh * ca + ch * sa);
            let mut filled = vec![false; rows];
            let mut excluded: Vec<ColliderHandle> = Vec::new();
            for layer in 0..MAX_LAYERS {
                let pred = |h: ColliderHandle, _: &Collider| !excluded.contains(&h);
                let mut q = *qp;
                q.filter = q.filter.predicate(&pred);
                let Some((handle, toi)) = q.cast_ray(&Ray::new(origin, dir), range, true) else {
                    break;
                };
                let id = qp.colliders[handle].user_data as usize;
                let entity = &scene.entities[id];
                let (s, side) = scene.surface_coordinate(id, origin + dir * toi);
                let length = scene.surface_length(id);
                let is_wall = matches!(entity.kind, EntityKind::Wall | EntityKind::OuterWall);
                let on = |c: &usize| {
                    let card = &scene.cards[*c];
                    s >= card.s0 && s <= card.s1 && (card.side == 0 || card.side == side)
                };
                if layer == 0 {
                    out.depth[j] = toi;
                    out.hit[j] = id as i32;
                    if is_wall {
                        for c in entity.cards.iter().filter(|c| on(c)) {
                            out.hit[j] = scene.cards[*c].landmark as i32;
                        }
                    }
                }
                let s_view = if side > 0 && is_wall { length - s } else { s };
                for (i, &t) in rows_tan.iter().enumerate() {
                    let z = cam_h + toi * t;
                    if filled[i] || z < 0.0 || z > entity.height {
                        continue;
                    }
                    let mut color = entity.material.sample(s_view, z, length, entity.height);
                    for c in entity.cards.iter().filter(|c| on(c)) {
                        let card = &scene.cards[*c];
                        if z >= card.z0 && z <= card.z1 {
                            let u = if side > 0 { card.s1 - s } else { s - card.s0 };
                            let (cw, chh) = (card.s1 - card.s0, card.z1 - card.z0);
                            color = card.material.sample(u, z - card.z0, cw, chh);
                        }
                    }
                    let k = (i * cols + j) * 3;
                    out.pixels[k..k + 3].copy_from_slice(&color.0);
                    filled[i] = true;
                }
                let done = filled.iter().all(|&f| f);
                if done || entity.height >= scene.max_height || filled[0] {
                    break;
                }
                excluded.push(handle);
            }
            for (i, &t) in rows_tan.iter().enumerate() {
                if !filled[i] {
                    let color = if t < 0.0 { scene.floor } else { scene.sky };
                    let k = (i * cols + j) * 3;
                    out.pixels[k..k + 3].copy_from_slice(&color.0);
                }
            }
        }
    });
    out
}

fn world(text: &str) -> World {
    let cfg = ArenaConfig::from_toml(text).unwrap_or_else(|e| panic!("{e}"));
    World::new(cfg, WorldOptions { seed: 5, dt: 0.05 }).unwrap_or_else(|e| panic!("{e}"))
}

fn preset(name: &str, extra: &str) -> World {
    let path = format!(
        "{}/../../python/animat/arenas/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    world(&(std::fs::read_to_string(path).unwrap() + extra))
}

/// The camera's image from `n` random origins and headings against the reference's.
fn compare(w: &World, n: usize, seed: u64) {
    let [sx, sy] = w.config().arena.size;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut pano = Panorama::default();
    for k in 0..n {
        let o = Vector::new(
            rng.random_range(-0.2..sx + 0.2) as f32,
            rng.random_range(-0.2..sy + 0.2) as f32,
        );
        // Axis-aligned headings now and then: rays with a zero component.
        let heading = if k % 5 == 0 {
            (k % 4) as f32 * std::f32::consts::FRAC_PI_2
        } else {
            rng.random_range(-3.2..3.2)
        };
        w.with_query(|qp| {
            w.camera()
                .render(w.scene(), &Caster::new(qp, o), heading, &mut pano)
        });
        let want = reference(w, o, heading);
        assert_eq!(pano.depth, want.depth, "origin {o:?}, heading {heading}");
        assert_eq!(pano.hit, want.hit, "origin {o:?}, heading {heading}");
        assert!(
            pano.pixels == want.pixels,
            "origin {o:?}, heading {heading}"
        );
    }
}

#[test]
fn the_presets_look_as_they_did() {
    for (k, name) in ["open-field", "two-rooms", "home-lab", "t-maze", "survival"]
        .iter()
        .enumerate()
    {
        compare(&preset(name, ""), 40, k as u64);
    }
}

#[test]
fn other_cameras_low_walls_and_added_obstacles_look_as_they_did() {
    // A narrow camera of many rows, low enough to see over the box.
    let camera = "\n[robot.camera]\ncolumns = 97\nrows = 131\nfov = 75.0\nvfov = 80.0\n\
                  height = 0.6\nrange = 5.0\n";
    let mut w = preset("home-lab", camera);
    compare(&w, 30, 7);
    let mut low = WallConfig::segment([1.0, 1.0], [2.2, 1.7]);
    low.height = Some(0.3);
    w.add_obstacle(low).unwrap();
    w.add_obstacle(WallConfig::rectangle([3.0, 2.0], [0.3, 0.6]))
        .unwrap();
    compare(&w, 30, 8);
}

#[test]
fn the_walking_person_looks_as_it_did() {
    let mut w = preset("follow-person", "");
    for round in 0..5 {
        for _ in 0..50 {
            w.step(0.25, 0.3).unwrap();
        }
        compare(&w, 8, 30 + round);
        let [x, y, h] = w.pose();
        let want = reference(&w, Vector::new(x as f32, y as f32), h as f32);
        assert_eq!(w.render(), want, "from the robot's pose, round {round}");
    }
}
