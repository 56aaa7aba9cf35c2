//! Grey level and gradient magnitude of a camera image.
//!
//! The grey level is the Rec. 601 luma `0.299 R + 0.587 G + 0.114 B`, scaled to [0, 1]
//! (closer to what a monochrome CCD sees than the plain mean of the channels). The
//! gradient magnitude is the Sobel operator normalised by 1/8, so that it estimates the
//! grey level's derivative per pixel: a step of height `h` between two columns gives
//! `h/2` on each of the two columns beside it. Rows are clamped (the border row is
//! repeated); columns wrap around when `wrap` is set (a 360° panorama) and are clamped
//! otherwise.

use crate::senses::Image;

/// Writes the grey level (luma in [0, 1]) of each pixel of `image` into `out`
/// (rows × columns, row-major). `image.pixels` must hold rows × columns × 3 bytes.
pub fn grey(image: &Image, out: &mut Vec<f32>) {
    let n = image.rows * image.columns;
    out.clear();
    out.extend(image.pixels[..n * 3].chunks_exact(3).map(|p| {
        (0.299 / 255.0) * f32::from(p[0])
            + (0.587 / 255.0) * f32::from(p[1])
            + (0.114 / 255.0) * f32::from(p[2])
    }));
}

/// Writes the Sobel gradient magnitude of `grey` (rows × columns, row-major) into
/// `out`; columns wrap around when `wrap` is set, rows are clamped.
pub fn gradient(grey: &[f32], rows: usize, columns: usize, wrap: bool, out: &mut Vec<f32>) {
    out.clear();
    out.resize(rows * columns, 0.0);
    if rows == 0 || columns == 0 {
        return;
    }
    let left = |j: usize| match j {
        0 if wrap => columns - 1,
        0 => 0,
        _ => j - 1,
    };
    let right = |j: usize| match j + 1 {
        c if c < columns => c,
        _ if wrap => 0,
        _ => columns - 1,
    };
    for i in 0..rows {
        let up = &grey[i.saturating_sub(1) * columns..][..columns];
        let mid = &grey[i * columns..][..columns];
        let down = &grey[(i + 1).min(rows - 1) * columns..][..columns];
        let row = &mut out[i * columns..][..columns];
        for (j, g) in row.iter_mut().enumerate() {
            let (l, r) = (left(j), right(j));
            let gx = (up[r] + 2.0 * mid[r] + down[r]) - (up[l] + 2.0 * mid[l] + down[l]);
            let gy = (down[l] + 2.0 * down[j] + down[r]) - (up[l] + 2.0 * up[j] + up[r]);
            *g = 0.125 * (gx * gx + gy * gy).sqrt();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(rows: usize, columns: usize, f: impl Fn(usize, usize) -> [u8; 3]) -> Image {
        let mut pixels = Vec::with_capacity(rows * columns * 3);
        for i in 0..rows {
            for j in 0..columns {
                pixels.extend_from_slice(&f(i, j));
            }
        }
        Image {
            rows,
            columns,
            pixels,
            ..Image::default()
        }
    }

    #[test]
    fn grey_is_luma() {
        let img = image(1, 4, |_, j| match j {
            0 => [255, 0, 0],
            1 => [0, 255, 0],
            2 => [0, 0, 255],
            _ => [255, 255, 255],
        });
        let mut g = Vec::new();
        grey(&img, &mut g);
        let expected = [0.299, 0.587, 0.114, 1.0];
        for (a, b) in g.iter().zip(expected) {
            assert!((a - b).abs() < 1e-6, "{a} vs {b}");
        }
    }

    #[test]
    fn vertical_step_gives_half_height_on_both_sides() {
        // Columns 0..5 are 0, columns 5..10 are 1.
        let (rows, cols) = (4, 10);
        let g: Vec<f32> = (0..rows * cols)
            .map(|k| if k % cols >= 5 { 1.0 } else { 0.0 })
            .collect();
        let mut out = Vec::new();
        gradient(&g, rows, cols, false, &mut out);
        for i in 0..rows {
            for j in 0..cols {
                let e = if j == 4 || j == 5 { 0.5 } else { 0.0 };
                assert!((out[i * cols + j] - e).abs() < 1e-6, "({i},{j})");
            }
        }
        // Wrapping adds the step between column 9 (1) and column 0 (0).
        gradient(&g, rows, cols, true, &mut out);
        for i in 0..rows {
            for j in 0..cols {
                let e = if [0, 4, 5, 9].contains(&j) { 0.5 } else { 0.0 };
                assert!((out[i * cols + j] - e).abs() < 1e-6, "({i},{j})");
            }
        }
    }

    #[test]
    fn horizontal_step_and_clamped_rows() {
        // Rows 0..3 are 0, rows 3..6 are 0.8: the gradient is 0.4 on rows 2 and 3 only
        // (the clamped border rows see no step).
        let (rows, cols) = (6, 5);
        let g: Vec<f32> = (0..rows * cols)
            .map(|k| if k / cols >= 3 { 0.8 } else { 0.0 })
            .collect();
        let mut out = Vec::new();
        gradient(&g, rows, cols, true, &mut out);
        for i in 0..rows {
            for j in 0..cols {
                let e = if i == 2 || i == 3 { 0.4 } else { 0.0 };
                assert!((out[i * cols + j] - e).abs() < 1e-6, "({i},{j})");
            }
        }
    }

    #[test]
    fn inner_corner() {
        // A unit square's inner corner pixel (2, 2) of the block rows 2.., columns 2..:
        // gx = gy = (0 + 2 + 1)/8, magnitude 3√2/8.
        let (rows, cols) = (6, 6);
        let g: Vec<f32> = (0..rows * cols)
            .map(|k| {
                if k / cols >= 2 && k % cols >= 2 {
                    1.0
                } else {
                    0.0
                }
            })
            .collect();
        let mut out = Vec::new();
        gradient(&g, rows, cols, false, &mut out);
        assert!((out[2 * cols + 2] - 3.0 * 2f32.sqrt() / 8.0).abs() < 1e-6);
        // Outer corner (1, 1): gx = gy = 1/8.
        assert!((out[cols + 1] - 2f32.sqrt() / 8.0).abs() < 1e-6);
    }
}
