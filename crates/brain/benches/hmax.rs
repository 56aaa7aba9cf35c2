//! Criterion bench of the HMAX front end: one full pass (grey, S1, C1, C2, colour) on
//! a 64 × 48 front camera image with 256 prototypes (the paper's 16 × 16 V1shape)
//! sampled from other views of the same kind of scene.

use animat_brain::hmax::{Hmax, HmaxParams};
use animat_brain::Image;
use criterion::{criterion_group, criterion_main, Criterion};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const ROWS: usize = 48;
const COLS: usize = 64;

/// A 90° front view: a wall over a floor with 8 random coloured rectangles.
fn scene(seed: u64) -> Image {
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
    for _ in 0..8 {
        let (c0, r0, w, h) = (next() % COLS, next() % 40, 3 + next() % 12, 3 + next() % 12);
        let rgb = [next() as u8, next() as u8, next() as u8];
        for i in r0..(r0 + h).min(ROWS) {
            for j in c0..(c0 + w).min(COLS) {
                pixels[(i * COLS + j) * 3..][..3].copy_from_slice(&rgb);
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
    let mut h = Hmax::new(HmaxParams::default());
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for k in 0..8 {
        h.perceive(&scene(k)).unwrap();
        h.sample_prototypes(32, &mut rng);
    }
    assert_eq!(h.prototypes().len(), 256);
    let images: Vec<Image> = (0..20).map(|k| scene(1000 + k)).collect();
    let mut i = 0;
    c.bench_function("hmax_perceive_64x48_256_prototypes", |b| {
        b.iter(|| {
            i += 1;
            h.perceive(&images[i % images.len()]).unwrap();
        })
    });
}

/// The same without prototypes: grey, S1, C1 and colour only.
fn bench_no_prototypes(c: &mut Criterion) {
    let mut h = Hmax::new(HmaxParams::default());
    let images: Vec<Image> = (0..20).map(|k| scene(1000 + k)).collect();
    let mut i = 0;
    c.bench_function("hmax_perceive_64x48_no_prototypes", |b| {
        b.iter(|| {
            i += 1;
            h.perceive(&images[i % images.len()]).unwrap();
        })
    });
}

criterion_group!(benches, bench, bench_no_prototypes);
criterion_main!(benches);
