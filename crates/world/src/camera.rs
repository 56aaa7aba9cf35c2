//! The 2.5-D panoramic camera: one ray per column, each row's elevation decides
//! wall, floor or sky.
//!
//! Convention: angles are counter-clockwise, heading 0 is +x; column `j` looks at the
//! relative azimuth `+fov/2 − (j + 0.5)·fov/columns` (the image's left is the robot's
//! left, the middle column looks ahead); row `i` looks at the elevation
//! `+vfov/2 − (i + 0.5)·vfov/rows` (row 0 is the top).

use std::ops::Not;

use rapier2d::prelude::*;

use crate::caster::{Caster, Hit, MAX_LAYERS};
use crate::material::ColumnSample;
use crate::robot_config::CameraConfig;
use crate::scene::{Card, EntityKind, Scene};

/// No entity was hit by a column's ray within the camera's range.
pub const NO_HIT: i32 = -1;

/// One panoramic image with its per-column depth and hit identity.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Panorama {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub columns: usize,
    /// rows × columns × 3 RGB bytes, row-major.
    pub pixels: Vec<u8>,
    /// Distance (m) from the camera centre to the first hit along each column's ray;
    /// `f32::INFINITY` when nothing is within range.
    pub depth: Vec<f32>,
    /// Entity id of the first hit of each column, or [`NO_HIT`].
    pub hit: Vec<i32>,
}

/// A camera with its ray directions and row elevations precomputed.
#[derive(Clone, Debug)]
pub struct Camera {
    config: CameraConfig,
    /// (cos, sin) of each column's relative azimuth.
    columns: Vec<(f32, f32)>,
    /// tan(elevation) of each row.
    rows_tan: Vec<f32>,
}

impl Camera {
    /// Precomputes the rays of `config` (already validated).
    pub fn new(config: CameraConfig) -> Self {
        let fov = config.fov.to_radians();
        let vfov = config.vfov.to_radians();
        let columns = (0..config.columns)
            .map(|j| {
                let a = fov / 2.0 - (j as f64 + 0.5) * fov / config.columns as f64;
                (a.cos() as f32, a.sin() as f32)
            })
            .collect();
        let rows_tan = (0..config.rows)
            .map(|i| (vfov / 2.0 - (i as f64 + 0.5) * vfov / config.rows as f64).tan() as f32)
            .collect();
        Self {
            config,
            columns,
            rows_tan,
        }
    }

    /// The camera's configuration.
    pub fn config(&self) -> &CameraConfig {
        &self.config
    }

    /// Relative azimuth (radians) of column `j`.
    pub fn column_azimuth(&self, j: usize) -> f32 {
        let (c, s) = self.columns[j];
        s.atan2(c)
    }

    /// (cos, sin) of column `j`'s relative azimuth, as its ray is cast: the world
    /// direction is the heading's (cos, sin) rotated by it.
    pub fn column_direction(&self, j: usize) -> (f32, f32) {
        self.columns[j]
    }

    /// Renders the view from the caster's origin with heading `heading` into `out`. Up
    /// to [`MAX_LAYERS`] surfaces are composited along one column (a low object in front
    /// of a taller one shows both). `caster` must leave out the carrying robot's own
    /// collider.
    pub fn render(&self, scene: &Scene, caster: &Caster<'_>, heading: f32, out: &mut Panorama) {
        let origin = caster.origin();
        let (rows, cols) = (self.config.rows, self.config.columns);
        out.rows = rows;
        out.columns = cols;
        self.fill_floor_and_sky(scene, &mut out.pixels);
        out.depth.resize(cols, f32::INFINITY);
        out.hit.resize(cols, NO_HIT);
        let (ch, sh) = (heading.cos(), heading.sin());
        let range = self.config.range as f32;
        let cam_h = self.config.height as f32;
        let mut filled = vec![false; rows];
        // The cards at the hit point of one column and layer.
        let mut covering: Vec<(&Card, ColumnSample)> = Vec::new();
        let mut layers: [Option<Hit>; MAX_LAYERS] = [None; MAX_LAYERS];
        // Each layer's run of rows in the last column.
        let mut runs = [(0, 0); MAX_LAYERS];
        for (j, &(ca, sa)) in self.columns.iter().enumerate() {
            // World direction = heading rotated by the column's azimuth.
            let dir = Vector::new(ch * ca - sh * sa, sh * ca + ch * sa);
            filled.iter_mut().for_each(|f| *f = false);
            let mut remaining = rows;
            out.depth[j] = f32::INFINITY;
            out.hit[j] = NO_HIT;
            caster.cast_layers(dir, range, &mut layers);
            for (layer, hit) in layers.iter().enumerate() {
                let Some(Hit {
                    entity: id, toi, ..
                }) = *hit
                else {
                    break;
                };
                let Some(entity) = scene.entities.get(id) else {
                    break;
                };
                let p = origin + dir * toi;
                let (s, side) = scene.surface_coordinate(id, p);
                let length = scene.surface_length(id);
                let is_wall = matches!(entity.kind, EntityKind::Wall | EntityKind::OuterWall);
                if layer == 0 {
                    out.depth[j] = toi;
                    out.hit[j] = id as i32;
                    if is_wall {
                        for &c in &entity.cards {
                            let card = &scene.cards[c];
                            if s >= card.s0 && s <= card.s1 && (card.side == 0 || card.side == side)
                            {
                                out.hit[j] = card.landmark as i32;
                            }
                        }
                    }
                }
                // The rows that see this surface form one run (z = cam_h + toi·tan grows
                // as the row index falls): shade the run, with what does not depend on
                // the row (the texture coordinate, the cards at `s`, a colour that
                // varies only along the surface) worked out once for the column.
                // Both are searched from where they were in the last column, for the same
                // layer: neighbouring columns mostly see the same surface.
                let z_of = |t: f32| cam_h + toi * t;
                let (first, end) = &mut runs[layer];
                *first = partition_near(&self.rows_tan, *first, |t| z_of(t) > entity.height);
                *end = partition_near(&self.rows_tan, *end, |t| z_of(t) >= 0.0);
                let (first, end) = (*first, *end);
                // Seen from the left of its direction a wall's `s` runs to the viewer's
                // left: mirror it so that glyphs read the right way round.
                let s_view = if side > 0 && is_wall { length - s } else { s };
                covering.clear();
                covering.extend(entity.cards.iter().filter_map(|&c| {
                    let card = &scene.cards[c];
                    let seen =
                        s >= card.s0 && s <= card.s1 && (card.side == 0 || card.side == side);
                    seen.then(|| {
                        let u = if side > 0 { card.s1 - s } else { s - card.s0 };
                        let (length, height) = (card.s1 - card.s0, card.z1 - card.z0);
                        (card, card.material.column(u, length, height))
                    })
                }));
                let column = entity.material.column(s_view, length, entity.height);
                let flat = entity
                    .material
                    .varies_with_height()
                    .not()
                    .then(|| column.at(0.0));
                let run = first..end.max(first);
                // The first layer finds every row empty.
                let fresh = layer == 0;
                if let (Some(color), true) = (flat, covering.is_empty()) {
                    // One colour for the whole run: no height to work out per row.
                    if fresh && !run.is_empty() {
                        let stride = cols * 3;
                        let column = out.pixels[(run.start * cols + j) * 3..].chunks_mut(stride);
                        for px in column.take(run.len()) {
                            px[..3].copy_from_slice(&color.0);
                        }
                        filled[run.clone()].fill(true);
                        remaining -= run.len();
                    } else if !fresh {
                        for i in run {
                            if !filled[i] {
                                let k = (i * cols + j) * 3;
                                out.pixels[k..k + 3].copy_from_slice(&color.0);
                                filled[i] = true;
                                remaining -= 1;
                            }
                        }
                    }
                } else {
                    for i in run {
                        if !fresh && filled[i] {
                            continue;
                        }
                        let z = z_of(self.rows_tan[i]);
                        let mut color = match flat {
                            Some(c) => c,
                            None => column.at(z),
                        };
                        // The last card listed that covers the pixel paints it.
                        for (card, card_column) in &covering {
                            if z >= card.z0 && z <= card.z1 {
                                color = card_column.at(z - card.z0);
                            }
                        }
                        let k = (i * cols + j) * 3;
                        out.pixels[k..k + 3].copy_from_slice(&color.0);
                        filled[i] = true;
                        remaining -= 1;
                    }
                }
                // Something taller may show above this surface only if it is lower than
                // the tallest surface and some upper row is still empty.
                let top_row_free = filled.first().is_some_and(|f| !f);
                if remaining == 0 || entity.height >= scene.max_height || !top_row_free {
                    break;
                }
            }
        }
    }

    /// Fills `pixels` with the image as if no surface were seen: floor below the
    /// horizon, sky above it. Each row is one colour, so the first row of each is painted
    /// pixel by pixel and copied into the others; nothing is zeroed first.
    fn fill_floor_and_sky(&self, scene: &Scene, pixels: &mut Vec<u8>) {
        let width = self.config.columns * 3;
        pixels.clear();
        pixels.reserve(self.config.rows * width);
        let (mut floor_row, mut sky_row) = (None, None);
        for &t in &self.rows_tan {
            let (color, model) = if t < 0.0 {
                (scene.floor, &mut floor_row)
            } else {
                (scene.sky, &mut sky_row)
            };
            let row = pixels.len();
            match *model {
                Some(src) => pixels.extend_from_within(src..src + width),
                None => {
                    for _ in 0..self.config.columns {
                        pixels.extend_from_slice(&color.0);
                    }
                    *model = Some(row);
                }
            }
        }
    }
}

/// `ts.partition_point(pred)` for a `pred` true on a prefix of `ts`, looked for first
/// within a few steps of `guess`: the same index, found in one to three tests when the
/// guess is near, by bisection of what is left when it is not.
fn partition_near(ts: &[f32], guess: usize, pred: impl Fn(f32) -> bool) -> usize {
    const STEPS: usize = 3;
    let mut i = guess.min(ts.len());
    if i < ts.len() && pred(ts[i]) {
        // The point is past `i`.
        for _ in 0..STEPS {
            i += 1;
            if i == ts.len() || !pred(ts[i]) {
                return i;
            }
        }
        i + 1 + ts[i + 1..].partition_point(|&t| pred(t))
    } else {
        // The point is at `i` or before.
        for _ in 0..STEPS {
            if i == 0 || pred(ts[i - 1]) {
                return i;
            }
            i -= 1;
        }
        ts[..i].partition_point(|&t| pred(t))
    }
}

#[cfg(test)]
mod tests {
    use super::partition_near;

    #[test]
    fn partition_near_is_partition_point_from_any_guess() {
        let ts: Vec<f32> = (0..20).map(|i| 1.0 - 0.1 * i as f32).collect();
        for cut in 0..=ts.len() {
            let pred = |t: f32| t > ts.get(cut).copied().unwrap_or(f32::NEG_INFINITY);
            let want = ts.partition_point(|&t| pred(t));
            assert_eq!(want, cut);
            for guess in 0..ts.len() + 5 {
                assert_eq!(
                    partition_near(&ts, guess, pred),
                    want,
                    "cut {cut}, guess {guess}"
                );
            }
        }
        assert_eq!(partition_near(&[], 3, |_| true), 0);
    }
}
