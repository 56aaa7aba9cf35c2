//! How the colour of a surface is sampled: solid, stripes, checkers or a glyph.
//!
//! A surface is parametrised by `s`, the distance along it from its start (m), and `z`,
//! the height above the floor (m). [`Material::sample`] is called once per camera pixel,
//! so it allocates nothing and does only a few arithmetic operations.

use crate::color::Rgb;
use crate::config::Pattern;
use crate::glyph::Glyph;

/// The look of a surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Main colour: the whole surface when solid, the even cells of stripes and
    /// checkers, the background of a glyph.
    pub color: Rgb,
    /// Second colour: the odd cells of stripes and checkers, the ink of a glyph.
    pub color2: Rgb,
    /// Which pattern is painted.
    pub pattern: Pattern,
    /// Width of a stripe or side of a checker square (m); must be positive for those
    /// patterns.
    pub period: f32,
    /// The glyph of [`Pattern::Glyph`]; with `None` that pattern shows only `color`.
    pub glyph: Option<Glyph>,
}

/// Fraction of the surface's smaller dimension taken by the side of a glyph's box.
const GLYPH_FILL: f32 = 0.7;

/// Whether `floor(x)` is even (NaN and out-of-range values count as even).
#[inline]
fn even(x: f32) -> bool {
    // `x.floor() as i64` without libm's `floorf` (a call on baseline x86-64): the
    // truncation, one less where it rounded up. The same for every f32, NaN and the
    // saturating ends included.
    let t = x as i64;
    let floor = if (t as f32) > x {
        t.saturating_sub(1)
    } else {
        t
    };
    floor & 1 == 0
}

impl Material {
    /// A single-coloured material; `color2` is the contrasting shade of `color` and
    /// `period` the arena file's default of 0.25 m, so that only `pattern` has to be
    /// changed to get a visible pattern.
    pub fn solid(color: Rgb) -> Self {
        Material {
            color,
            color2: color.contrast(),
            pattern: Pattern::Solid,
            period: 0.25,
            glyph: None,
        }
    }

    /// Whether the colour depends on the height `z` (checkers and glyphs), not only on
    /// the coordinate along the surface.
    pub fn varies_with_height(&self) -> bool {
        match self.pattern {
            Pattern::Solid | Pattern::Stripes => false,
            Pattern::Checker => true,
            Pattern::Glyph => self.glyph.is_some(),
        }
    }

    /// The colour at `s` metres along the surface (`0..length`) and `z` metres above the
    /// floor (`0..height`).
    ///
    /// Stripes are vertical: `color` where `floor(s / period)` is even, else `color2`.
    /// Checkers use `floor(s / period) + floor(z / period)`. A glyph is drawn in `color2`
    /// on `color`, in a square box of side `0.7 · min(length, height)` centred on the
    /// surface.
    /// A renderer walking down one column at `s` takes [`Material::column`] once and
    /// asks it for each height.
    #[inline]
    pub fn sample(&self, s: f32, z: f32, length: f32, height: f32) -> Rgb {
        self.column(s, length, height).at(z)
    }
}

/// A material's colours down one column of a surface, at one `s`: what depends on `s`
/// alone (a stripe's parity, a glyph's `u`) worked out once, the rest per height.
/// [`Material::sample`] is one column asked once.
#[derive(Clone, Copy, Debug)]
pub struct ColumnSample {
    material: Material,
    height: f32,
    /// The side of a glyph's box.
    side: f32,
    /// A glyph's horizontal coordinate in its box.
    u: f32,
    /// Whether the stripe or checker column at `s` is even.
    s_even: bool,
}

impl Material {
    /// The column at `s` metres along a surface of `length` × `height` m.
    #[inline]
    pub fn column(&self, s: f32, length: f32, height: f32) -> ColumnSample {
        let side = GLYPH_FILL * length.min(height);
        let (u, s_even) = match self.pattern {
            Pattern::Glyph => ((s - 0.5 * length) / side + 0.5, true),
            Pattern::Stripes | Pattern::Checker => (0.0, even(s / self.period)),
            Pattern::Solid => (0.0, true),
        };
        ColumnSample {
            material: *self,
            height,
            side,
            u,
            s_even,
        }
    }
}

impl ColumnSample {
    /// The colour `z` metres above the floor: `sample(s, z, length, height)`.
    #[inline]
    pub fn at(&self, z: f32) -> Rgb {
        let m = &self.material;
        match m.pattern {
            Pattern::Solid => m.color,
            Pattern::Stripes => {
                if self.s_even {
                    m.color
                } else {
                    m.color2
                }
            }
            Pattern::Checker => {
                if self.s_even == even(z / m.period) {
                    m.color
                } else {
                    m.color2
                }
            }
            Pattern::Glyph => match m.glyph {
                Some(g) => {
                    let v = (z - 0.5 * self.height) / self.side + 0.5;
                    if g.covers(self.u, v) {
                        m.color2
                    } else {
                        m.color
                    }
                }
                None => m.color,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn even_is_the_parity_of_the_floor() {
        let mut xs = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            2.999,
            -2.999,
            1e7 + 1.0,
            -8388609.0,
        ];
        xs.extend([
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            f32::MIN,
            1e-40,
        ]);
        xs.extend((0..2000).map(|k| (k as f32 - 1000.0) * 0.0137));
        for x in xs {
            assert_eq!(even(x), (x.floor() as i64) & 1 == 0, "{x}");
        }
    }

    const RED: Rgb = Rgb([200, 30, 30]);
    const BLUE: Rgb = Rgb([20, 40, 220]);

    fn mat(pattern: Pattern, glyph: Option<Glyph>) -> Material {
        Material {
            color: RED,
            color2: BLUE,
            pattern,
            period: 0.25,
            glyph,
        }
    }

    #[test]
    fn solid_is_one_colour() {
        let m = Material::solid(RED);
        assert_eq!(m.pattern, Pattern::Solid);
        assert_eq!(m.color2, RED.contrast());
        assert_eq!(m.glyph, None);
        for (s, z) in [(0.0, 0.0), (0.3, 0.1), (1.7, 0.45), (-2.0, 3.0)] {
            assert_eq!(m.sample(s, z, 2.0, 0.5), RED);
        }
    }

    #[test]
    fn stripe_boundaries() {
        let m = mat(Pattern::Stripes, None);
        // [0, 0.25) red, [0.25, 0.5) blue, [0.5, 0.75) red, ...; z does not matter.
        assert_eq!(m.sample(0.0, 0.0, 2.0, 0.5), RED);
        assert_eq!(m.sample(0.24, 0.4, 2.0, 0.5), RED);
        assert_eq!(m.sample(0.25, 0.0, 2.0, 0.5), BLUE);
        assert_eq!(m.sample(0.49, 0.2, 2.0, 0.5), BLUE);
        assert_eq!(m.sample(0.5, 0.3, 2.0, 0.5), RED);
        assert_eq!(m.sample(0.8, 0.1, 2.0, 0.5), BLUE);
        assert_eq!(m.sample(1.1, 0.0, 2.0, 0.5), RED);
        // Just before the start: floor(-0.4) = -1 is odd.
        assert_eq!(m.sample(-0.1, 0.0, 2.0, 0.5), BLUE);
    }

    #[test]
    fn checker_parity_includes_z() {
        let m = mat(Pattern::Checker, None);
        // (i, j) = (floor(s / 0.25), floor(z / 0.25)); red where i + j is even.
        assert_eq!(m.sample(0.1, 0.1, 2.0, 1.0), RED); // (0, 0)
        assert_eq!(m.sample(0.3, 0.1, 2.0, 1.0), BLUE); // (1, 0)
        assert_eq!(m.sample(0.1, 0.3, 2.0, 1.0), BLUE); // (0, 1)
        assert_eq!(m.sample(0.3, 0.3, 2.0, 1.0), RED); // (1, 1)
        assert_eq!(m.sample(0.6, 0.8, 2.0, 1.0), BLUE); // (2, 3)
        assert_eq!(m.sample(1.0, 0.5, 2.0, 1.0), RED); // (4, 2)
        assert_eq!(m.sample(0.1, 0.26, 2.0, 1.0), BLUE); // (0, 1)
        assert_eq!(m.sample(0.1, 0.24, 2.0, 1.0), RED); // (0, 0)
    }

    #[test]
    fn glyph_centre_corner_and_background() {
        let m = mat(Pattern::Glyph, Some(Glyph::Circle));
        // A 2 m × 0.5 m card: the box has side 0.35 m, centred at (1.0, 0.25).
        assert_eq!(m.sample(1.0, 0.25, 2.0, 0.5), BLUE);
        // The disc has radius 0.4 · 0.35 = 0.14 m.
        assert_eq!(m.sample(1.13, 0.25, 2.0, 0.5), BLUE);
        assert_eq!(m.sample(1.0, 0.38, 2.0, 0.5), BLUE);
        assert_eq!(m.sample(1.15, 0.25, 2.0, 0.5), RED);
        // Corner of the box, (1.0 ± 0.17, 0.25 ± 0.17): outside the disc.
        assert_eq!(m.sample(0.83, 0.08, 2.0, 0.5), RED);
        assert_eq!(m.sample(1.17, 0.42, 2.0, 0.5), RED);
        // Far from the glyph.
        assert_eq!(m.sample(0.1, 0.25, 2.0, 0.5), RED);
        assert_eq!(m.sample(1.9, 0.45, 2.0, 0.5), RED);
        // Without a glyph only the background shows.
        let none = mat(Pattern::Glyph, None);
        assert_eq!(none.sample(1.0, 0.25, 2.0, 0.5), RED);
    }

    #[test]
    fn glyph_is_upright() {
        // 'L' on a 1 m square panel: box side 0.7 m from 0.15 to 0.85 on both axes.
        let m = mat(Pattern::Glyph, Some(Glyph::Char('L')));
        // The foot (bitmap row 7 = cell row 7 of 9, counted from the top) is near the bottom.
        let foot_z = 0.15 + 0.7 * (1.5 / 9.0);
        let top_z = 0.15 + 0.7 * (1.0 - 1.5 / 9.0);
        let right_s = 0.15 + 0.7 * (4.5 / 7.0);
        assert_eq!(m.sample(right_s, foot_z, 1.0, 1.0), BLUE);
        assert_eq!(m.sample(right_s, top_z, 1.0, 1.0), RED);
    }

    #[test]
    fn degenerate_surfaces_do_not_panic() {
        let g = mat(Pattern::Glyph, Some(Glyph::Square));
        assert_eq!(g.sample(0.0, 0.0, 0.0, 0.0), RED);
        let mut s = mat(Pattern::Stripes, None);
        s.period = 0.0;
        let _ = s.sample(0.3, 0.3, 1.0, 1.0);
    }
}
