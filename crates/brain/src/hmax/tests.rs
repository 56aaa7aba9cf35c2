//! Tests of the whole chain on hand-drawn images.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::*;

const ROWS: usize = 48;
const COLS: usize = 64;
const BACK: f32 = 0.2;
const INK: f32 = 0.9;

/// Distance from `p` to the segment `a`–`b` (row, column).
fn to_segment(p: (f32, f32), a: (f32, f32), b: (f32, f32)) -> f32 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    let (x, y) = (a.0 + t * dx - p.0, a.1 + t * dy - p.1);
    (x * x + y * y).sqrt()
}

/// A grey image where `ink(row, column)` pixels are strokes, shifted by `(dr, dc)`.
fn draw(dr: f32, dc: f32, ink: impl Fn(f32, f32) -> bool) -> Vec<f32> {
    let mut img = vec![BACK; ROWS * COLS];
    for i in 0..ROWS {
        for j in 0..COLS {
            if ink(i as f32 - dr, j as f32 - dc) {
                img[i * COLS + j] = INK;
            }
        }
    }
    img
}

/// A capital 'A', 32 px tall, strokes 3 px wide.
fn letter_a(dr: f32, dc: f32) -> Vec<f32> {
    draw(dr, dc, |r, c| {
        let p = (r, c);
        let strokes = [
            ((8.0, 32.0), (40.0, 18.0)),
            ((8.0, 32.0), (40.0, 46.0)),
            ((28.0, 23.0), (28.0, 41.0)),
        ];
        strokes.iter().any(|&(a, b)| to_segment(p, a, b) <= 1.5)
    })
}

/// A capital 'C', 30 px tall, open on the right, strokes 3 px wide.
fn letter_c(dr: f32, dc: f32) -> Vec<f32> {
    draw(dr, dc, |r, c| {
        let (y, x) = (24.0 - r, c - 32.0);
        let radius = (x * x + y * y).sqrt();
        let angle = y.atan2(x).to_degrees().abs();
        (radius - 14.0).abs() <= 1.5 && angle >= 45.0
    })
}

fn distance(a: &[f32], b: &[f32]) -> f32 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f32>()
        .sqrt()
}

fn c2_of(h: &mut Hmax, grey: &[f32]) -> Vec<f32> {
    h.perceive_grey(grey, ROWS, COLS).unwrap();
    h.c2().to_vec()
}

/// An Hmax with 40 prototypes from 'A' and 40 from 'C'.
fn trained(seed: u64) -> Hmax {
    let mut h = Hmax::new(HmaxParams::default());
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for img in [letter_a(0.0, 0.0), letter_c(0.0, 0.0)] {
        h.perceive_grey(&img, ROWS, COLS).unwrap();
        assert_eq!(h.sample_prototypes(40, &mut rng), 40);
    }
    h
}

#[test]
fn c1_bands_on_the_front_camera() {
    let mut h = Hmax::new(HmaxParams::default());
    h.perceive_grey(&letter_a(0.0, 0.0), ROWS, COLS).unwrap();
    let shapes: Vec<(usize, usize)> = h.c1().bands.iter().map(|b| (b.rows, b.columns)).collect();
    assert_eq!(shapes, vec![(11, 15), (9, 12), (7, 10), (6, 9)]);
    // C1 is the max of S1 over its band's scales and cell: cell (0, 0) of band 0.
    for o in 0..4 {
        let mut m = 0.0f32;
        for s in 0..2 {
            let map = h.s1(s, o).unwrap();
            for i in 0..8 {
                for j in 0..8 {
                    m = m.max(map[i * COLS + j]);
                }
            }
        }
        assert_eq!(h.c1().bands[0].get(o, 0, 0), Some(m));
    }
}

#[test]
fn c2_tolerates_small_shifts_and_tells_a_from_c() {
    let mut h = trained(7);
    let a = c2_of(&mut h, &letter_a(0.0, 0.0));
    let c = c2_of(&mut h, &letter_c(0.0, 0.0));
    let between = distance(&a, &c);
    // Measured (seed 7): shifts of 2 px along an axis move C2 by 12–20 % of the A–C
    // distance, the diagonal one (2.8 px) by 17 % (A) and 28 % (C).
    for (dr, dc) in [(0.0, 2.0), (2.0, 0.0), (-2.0, -2.0)] {
        let a2 = c2_of(&mut h, &letter_a(dr, dc));
        let c2 = c2_of(&mut h, &letter_c(dr, dc));
        let (da, dcc) = (distance(&a, &a2), distance(&c, &c2));
        assert!(
            da < 0.3 * between,
            "A shift ({dr}, {dc}): {da} vs {between}"
        );
        assert!(
            dcc < 0.3 * between,
            "C shift ({dr}, {dc}): {dcc} vs {between}"
        );
        // And the shifted letters are still nearer their own kind.
        assert!(distance(&a2, &c) > 2.0 * da);
    }
    // Prototypes from 'A' (the first 40) respond more to 'A' than to 'C', and vice versa.
    let mean = |v: &[f32]| v.iter().sum::<f32>() / v.len() as f32;
    assert!(
        mean(&a[..40]) > mean(&c[..40]) + 0.1,
        "{} {}",
        mean(&a[..40]),
        mean(&c[..40])
    );
    assert!(
        mean(&c[40..]) > mean(&a[40..]) + 0.1,
        "{} {}",
        mean(&c[40..]),
        mean(&a[40..])
    );
    // A prototype sampled from an image responds 1 to it.
    assert!(a[..40].iter().all(|&v| (v - 1.0).abs() < 1e-5));
}

#[test]
fn prototype_sampling_is_deterministic_with_a_seed() {
    let (a, b, c) = (trained(11), trained(11), trained(12));
    assert_eq!(a.prototypes(), b.prototypes());
    assert_eq!(a.prototypes().len(), 80);
    assert_ne!(a.prototypes(), c.prototypes());
    assert_eq!(a, b);
    // Serialised and restored, the same C2.
    let json = serde_json::to_string(&a).unwrap();
    let mut back: Hmax = serde_json::from_str(&json).unwrap();
    assert_eq!(back, a);
    let mut a = a;
    let img = letter_c(1.0, 1.0);
    assert_eq!(c2_of(&mut a, &img), c2_of(&mut back, &img));
}

#[test]
fn rgb_images_and_bad_input() {
    let mut h = trained(1);
    // An RGB rendering of the grey 'A' gives the grey 'A''s C2 (up to rounding).
    let grey = letter_a(0.0, 0.0);
    let a = c2_of(&mut h, &grey);
    let image = Image {
        rows: ROWS,
        columns: COLS,
        pixels: grey
            .iter()
            .flat_map(|&g| [(g * 255.0).round() as u8; 3])
            .collect(),
        ..Image::default()
    };
    h.perceive(&image).unwrap();
    assert!(distance(h.c2(), &a) < 1e-2);
    assert_eq!(h.colour(), vec![0.0; 48]);
    let mut area = vec![1.0; 100];
    h.v1shape_into(&mut area);
    assert_eq!(&area[..80], h.c2());
    assert!(area[80..].iter().all(|&v| v == 0.0));
    // A broken buffer is refused and clears the outputs, without panicking.
    let mut bad = image.clone();
    bad.pixels.pop();
    assert!(h.perceive(&bad).is_err());
    assert!(h.c1().bands.is_empty());
    assert_eq!(h.c2(), vec![0.0; 80]);
    assert!(h.perceive_grey(&grey, ROWS, COLS + 1).is_err());
    assert!(h.perceive_grey(&[], 0, 0).is_err());
    // A tiny image: one cell per band, too small for a patch: C2 of 0, nothing sampled.
    h.perceive_grey(&[0.5; 6], 2, 3).unwrap();
    assert_eq!(h.c2(), vec![0.0; 80]);
    assert_eq!(h.sample_prototypes(3, &mut ChaCha8Rng::seed_from_u64(0)), 0);
    // Invalid parameters are refused.
    let mut p = HmaxParams::default();
    p.s1.first_size = 8;
    assert!(Hmax::try_new(p).is_err());
}
