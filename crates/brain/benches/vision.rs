//! Criterion bench of the visual system: one `perceive` on a 360 × 48 panorama with the
//! landmark neurons full (500), learning off.

use std::f32::consts::TAU;

use animat_brain::vision::{VisualLandmarks, VisualParams};
use animat_brain::Image;
use criterion::{criterion_group, criterion_main, Criterion};

const ROWS: usize = 48;
const COLS: usize = 360;

/// A wall band over a floor with 30 random grey rectangles, rolled by `seed` columns.
fn noise_scene(seed: u64) -> Image {
    let mut s = seed;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 33) as usize
    };
    let mut pixels = vec![0u8; ROWS * COLS * 3];
    for i in 0..ROWS {
        let c = if i < 30 {
            [170, 170, 170]
        } else {
            [90, 90, 90]
        };
        for j in 0..COLS {
            pixels[(i * COLS + j) * 3..][..3].copy_from_slice(&c);
        }
    }
    let roll = seed as usize % COLS;
    for _ in 0..30 {
        let (c0, r0, w, h, g) = (
            next() % COLS,
            next() % 40,
            3 + next() % 10,
            3 + next() % 10,
            (next() % 256) as u8,
        );
        for i in r0..(r0 + h).min(ROWS) {
            for j in c0..c0 + w {
                pixels[(i * COLS + (j + roll) % COLS) * 3..][..3].copy_from_slice(&[g, g, g]);
            }
        }
    }
    Image {
        rows: ROWS,
        columns: COLS,
        pixels,
        ..Image::default()
    }
}

fn bench(c: &mut Criterion) {
    let mut v = VisualLandmarks::new(VisualParams::default());
    let mut out = Vec::new();
    let mut seed = 1u64;
    while v.landmark_count() < v.params().landmarks.max_landmarks {
        v.perceive(&noise_scene(seed), TAU, 0.0, true, &mut out);
        seed += 1;
    }
    let images: Vec<Image> = (0..20).map(|k| noise_scene(1000 + k)).collect();
    let mut i = 0;
    c.bench_function("vision_perceive_360x48_500_landmarks", |b| {
        b.iter(|| {
            i += 1;
            v.perceive(
                &images[i % images.len()],
                TAU,
                0.1 * i as f32,
                false,
                &mut out,
            );
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
