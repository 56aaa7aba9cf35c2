//! Quick timings of rate maps and per-step rates (not a test): `cargo run --release -p
//! animat-cells --example timing`.

use std::time::Instant;

use animat_cells::*;
use animat_world::{ArenaConfig, World, WorldOptions};

const WALLS: &str = "[[walls]]\nfrom = [1.5, 1.5]\nto = [1.5, 4.0]\n\
    [[walls]]\nfrom = [3.5, 5.5]\nto = [6.0, 5.5]\n\
    [[walls]]\nfrom = [5.0, 1.0]\nto = [5.0, 3.0]\n\
    [[walls]]\nfrom = [2.5, 3.5]\nto = [4.0, 3.5]\n";

fn best<T>(n: usize, mut f: impl FnMut() -> T) -> f64 {
    let mut b = f64::INFINITY;
    for _ in 0..n {
        let t = Instant::now();
        std::hint::black_box(f());
        b = b.min(t.elapsed().as_secs_f64());
    }
    b
}

fn main() {
    micro();
    let only: Option<String> = std::env::args().nth(1);
    for (room, walls) in [("box", ""), ("interior", WALLS)] {
        if only.as_deref().is_some_and(|o| o != room) {
            continue;
        }
        let toml = format!("[arena]\nsize = [7.0, 7.0]\n{walls}[robot]\nstart = [3.5, 2.0, 0.0]\n");
        let w = World::new(
            ArenaConfig::from_toml(&toml).unwrap(),
            WorldOptions::default(),
        )
        .unwrap();
        println!("-- {room}");
        place(&w);
        bvc(&w);
    }
}

fn place(w: &World) {
    for g in [
        WallGeometry::Euclidean,
        WallGeometry::LineOfSight,
        WallGeometry::Geodesic,
    ] {
        let t0 = Instant::now();
        let mut pc = PlaceCells::new(
            PlaceCellParams {
                n: 100,
                wall_geometry: g,
                ..Default::default()
            },
            w,
        )
        .unwrap();
        let build = t0.elapsed().as_secs_f64();
        let first = best(1, || rate_map(&mut pc, w, 0.05, 0.0, 1).unwrap());
        let t = best(7, || rate_map(&mut pc, w, 0.05, 0.0, 1).unwrap());
        let mut s = Scratch::default();
        let mut out = vec![0.0; 100];
        let step = best(5, || {
            for _ in 0..10000 {
                pc.rates_at([3.5, 2.0, 0.0], &mut s, &mut out);
            }
        }) / 10000.0;
        println!(
            "place {g:?}: build {:.1} ms, first map {:.1} ms, map {:.2} ms, step {:.2} us",
            build * 1e3,
            first * 1e3,
            t * 1e3,
            step * 1e6
        );
    }
}

fn bvc(w: &World) {
    let mut bvc = BoundaryVectorCells::new(
        BoundaryVectorParams {
            n: 100,
            ..Default::default()
        },
        w,
    )
    .unwrap();
    let t = best(5, || rate_map(&mut bvc, w, 0.05, 0.0, 1).unwrap());
    let mut s = Scratch::default();
    let mut out = vec![0.0; 100];
    let step = best(3, || {
        for _ in 0..1000 {
            bvc.rates_at([3.5, 2.0, 0.0], &mut s, &mut out);
        }
    }) / 1000.0;
    println!("bvc: map {:.2} ms, step {:.2} us", t * 1e3, step * 1e6);
    let grid = MapGrid::new(
        &bvc.surroundings().shapes,
        bvc.surroundings().free(),
        [3.5, 2.0],
        0.05,
    )
    .unwrap();
    let tg = best(5, || {
        MapGrid::new(
            &bvc.surroundings().shapes,
            bvc.surroundings().free(),
            [3.5, 2.0],
            0.05,
        )
        .unwrap()
    });
    println!(
        "grid {} x {}, inside {}, {:.2} ms",
        grid.nx,
        grid.ny,
        grid.inside.iter().filter(|&&b| b).count(),
        tg * 1e3
    );
}

#[allow(dead_code)]
fn micro() {
    let xs: Vec<f32> = (0..1_000_000).map(|i| -(i as f32) * 1e-4).collect();
    let mut ys = vec![0.0f32; xs.len()];
    let t = best(5, || {
        for (y, &x) in ys.iter_mut().zip(&xs) {
            *y = animat_cells::math::exp(x);
        }
        ys[7]
    });
    println!("exp: {:.2} ns", t * 1e9 / 1e6);
    let t = best(5, || {
        for (y, &x) in ys.iter_mut().zip(&xs) {
            *y = x.exp();
        }
        ys[7]
    });
    println!("std exp: {:.2} ns", t * 1e9 / 1e6);
}
