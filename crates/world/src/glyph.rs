//! Glyphs painted on walls and cue cards: a letter, a digit or a simple filled shape.
//!
//! A glyph is drawn in a square box with coordinates `(u, v)` in `[0, 1]²`, `u` to the
//! right and `v` up. Letters and digits come from a classic 5×7 bitmap font, centred in
//! the box with a one-cell margin (the box is 7 cells wide and 9 cells tall); shapes are
//! analytic and fill about 80 % of the box.

/// A glyph that can be painted on a surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Glyph {
    /// An upper-case ASCII letter `A`–`Z` or a digit `0`–`9`, drawn from the 5×7 font.
    Char(char),
    /// A filled disc.
    Circle,
    /// A filled axis-aligned square.
    Square,
    /// A filled triangle pointing up.
    Triangle,
    /// A plus sign.
    Cross,
    /// A filled square rotated by 45°.
    Diamond,
    /// A vertical bar.
    Bar,
}

/// Half the side of the region the shapes fill (80 % of the box).
const HALF: f32 = 0.4;

/// The 5×7 font: rows from top to bottom, bit 4 is the leftmost column.
/// Entries 0–25 are `A`–`Z`, entries 26–35 are `0`–`9`.
#[rustfmt::skip]
const FONT: [[u8; 7]; 36] = [
    [0b01110, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001], // A
    [0b11110, 0b10001, 0b10001, 0b11110, 0b10001, 0b10001, 0b11110], // B
    [0b01110, 0b10001, 0b10000, 0b10000, 0b10000, 0b10001, 0b01110], // C
    [0b11100, 0b10010, 0b10001, 0b10001, 0b10001, 0b10010, 0b11100], // D
    [0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b11111], // E
    [0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b10000], // F
    [0b01110, 0b10001, 0b10000, 0b10111, 0b10001, 0b10001, 0b01111], // G
    [0b10001, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001], // H
    [0b01110, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110], // I
    [0b00111, 0b00010, 0b00010, 0b00010, 0b00010, 0b10010, 0b01100], // J
    [0b10001, 0b10010, 0b10100, 0b11000, 0b10100, 0b10010, 0b10001], // K
    [0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b11111], // L
    [0b10001, 0b11011, 0b10101, 0b10101, 0b10001, 0b10001, 0b10001], // M
    [0b10001, 0b10001, 0b11001, 0b10101, 0b10011, 0b10001, 0b10001], // N
    [0b01110, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110], // O
    [0b11110, 0b10001, 0b10001, 0b11110, 0b10000, 0b10000, 0b10000], // P
    [0b01110, 0b10001, 0b10001, 0b10001, 0b10101, 0b10010, 0b01101], // Q
    [0b11110, 0b10001, 0b10001, 0b11110, 0b10100, 0b10010, 0b10001], // R
    [0b01111, 0b10000, 0b10000, 0b01110, 0b00001, 0b00001, 0b11110], // S
    [0b11111, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100], // T
    [0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110], // U
    [0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01010, 0b00100], // V
    [0b10001, 0b10001, 0b10001, 0b10101, 0b10101, 0b10101, 0b01010], // W
    [0b10001, 0b10001, 0b01010, 0b00100, 0b01010, 0b10001, 0b10001], // X
    [0b10001, 0b10001, 0b10001, 0b01010, 0b00100, 0b00100, 0b00100], // Y
    [0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0b11111], // Z
    [0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110], // 0
    [0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110], // 1
    [0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111], // 2
    [0b11111, 0b00010, 0b00100, 0b00010, 0b00001, 0b10001, 0b01110], // 3
    [0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010], // 4
    [0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110], // 5
    [0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110], // 6
    [0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000], // 7
    [0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110], // 8
    [0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100], // 9
];

/// The font rows of a character, or `None` if it is not in the font.
fn font_rows(c: char) -> Option<&'static [u8; 7]> {
    match c {
        'A'..='Z' => Some(&FONT[c as usize - 'A' as usize]),
        '0'..='9' => Some(&FONT[26 + c as usize - '0' as usize]),
        _ => None,
    }
}

impl Glyph {
    /// The shape names accepted by [`Glyph::parse`], in the order of the enum's variants.
    pub const SHAPES: &'static [&'static str] =
        &["circle", "square", "triangle", "cross", "diamond", "bar"];

    /// Parses a single ASCII letter (case-insensitive, stored upper-case), a single digit,
    /// or a shape name of [`Glyph::SHAPES`] (case-insensitive). Anything else is `None`.
    pub fn parse(s: &str) -> Option<Glyph> {
        let mut chars = s.chars();
        if let (Some(c), None) = (chars.next(), chars.next()) {
            return c
                .is_ascii_alphanumeric()
                .then(|| Glyph::Char(c.to_ascii_uppercase()));
        }
        const VARIANTS: [Glyph; 6] = [
            Glyph::Circle,
            Glyph::Square,
            Glyph::Triangle,
            Glyph::Cross,
            Glyph::Diamond,
            Glyph::Bar,
        ];
        Glyph::SHAPES
            .iter()
            .zip(VARIANTS)
            .find_map(|(name, g)| name.eq_ignore_ascii_case(s).then_some(g))
    }

    /// Whether the point `(u, v)` of the glyph's square box is ink.
    ///
    /// `u` runs left to right and `v` bottom to top, both in `[0, 1]`; points outside the
    /// box (or NaN) are never ink. A `Char` outside `A`–`Z`, `0`–`9` has no ink.
    pub fn covers(&self, u: f32, v: f32) -> bool {
        if !((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v)) {
            return false;
        }
        let (x, y) = (u - 0.5, v - 0.5);
        match *self {
            Glyph::Char(c) => {
                let Some(rows) = font_rows(c) else {
                    return false;
                };
                // 7 columns and 9 rows of cells; the bitmap fills columns 1..=5, rows 1..=7.
                let col = ((u * 7.0) as usize).min(6);
                let row = (((1.0 - v) * 9.0) as usize).min(8);
                if !(1..=5).contains(&col) || !(1..=7).contains(&row) {
                    return false;
                }
                rows[row - 1] & (0b10000 >> (col - 1)) != 0
            }
            Glyph::Circle => x * x + y * y <= HALF * HALF,
            Glyph::Square => x.abs() <= HALF && y.abs() <= HALF,
            Glyph::Triangle => y >= -HALF && x.abs() <= 0.5 * (HALF - y),
            Glyph::Cross => {
                let (ax, ay) = (x.abs(), y.abs());
                (ax <= 0.1 && ay <= HALF) || (ay <= 0.1 && ax <= HALF)
            }
            Glyph::Diamond => x.abs() + y.abs() <= HALF,
            Glyph::Bar => x.abs() <= 0.125 && y.abs() <= HALF,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples a glyph at the centres of its 7×9 cells, top row first.
    fn sampling(g: Glyph) -> [[bool; 7]; 9] {
        let mut out = [[false; 7]; 9];
        for (r, row) in out.iter_mut().enumerate() {
            for (c, cell) in row.iter_mut().enumerate() {
                let u = (c as f32 + 0.5) / 7.0;
                let v = 1.0 - (r as f32 + 0.5) / 9.0;
                *cell = g.covers(u, v);
            }
        }
        out
    }

    fn all_chars() -> impl Iterator<Item = char> {
        ('A'..='Z').chain('0'..='9')
    }

    #[test]
    fn parses_letters_digits_and_shapes() {
        assert_eq!(Glyph::parse("A"), Some(Glyph::Char('A')));
        assert_eq!(Glyph::parse("q"), Some(Glyph::Char('Q')));
        assert_eq!(Glyph::parse("7"), Some(Glyph::Char('7')));
        assert_eq!(Glyph::parse("circle"), Some(Glyph::Circle));
        assert_eq!(Glyph::parse("Triangle"), Some(Glyph::Triangle));
        assert_eq!(Glyph::parse("BAR"), Some(Glyph::Bar));
        let shapes: Vec<_> = Glyph::SHAPES.iter().map(|s| Glyph::parse(s)).collect();
        assert_eq!(
            shapes,
            [
                Glyph::Circle,
                Glyph::Square,
                Glyph::Triangle,
                Glyph::Cross,
                Glyph::Diamond,
                Glyph::Bar
            ]
            .map(Some)
        );
        for bad in ["AB", "", "?", "hexagon", " A", "é", "circles", "ß"] {
            assert_eq!(Glyph::parse(bad), None, "{bad:?}");
        }
    }

    #[test]
    fn vertical_strokes_on_centre_column() {
        for g in [Glyph::Char('I'), Glyph::Char('1'), Glyph::Char('T')] {
            for v in [0.3, 0.5, 0.7] {
                assert!(g.covers(0.5, v), "{g:?} at v = {v}");
            }
        }
        // The one-cell margin is blank.
        let i = Glyph::Char('I');
        assert!(!i.covers(0.5, 0.05) && !i.covers(0.5, 0.95));
        assert!(!Glyph::Char('H').covers(0.05, 0.5));
    }

    #[test]
    fn v_points_up() {
        let a = sampling(Glyph::Char('A'));
        let mut flipped = a;
        flipped.reverse();
        assert_ne!(a, flipped);
        // 'A' has a pointed top (row 1 is .###.) and open legs at the bottom (row 7 is #...#).
        assert!(!Glyph::Char('A').covers(1.5 / 7.0, 1.0 - 1.5 / 9.0));
        assert!(Glyph::Char('A').covers(1.5 / 7.0, 1.0 - 7.5 / 9.0));
        assert!(!Glyph::Char('A').covers(3.5 / 7.0, 1.0 - 7.5 / 9.0));
        // 'L' has its foot at the bottom.
        assert!(Glyph::Char('L').covers(0.6, 1.5 / 9.0));
        assert!(!Glyph::Char('L').covers(0.6, 1.0 - 1.5 / 9.0));
    }

    #[test]
    fn every_char_has_ink_and_blank() {
        for c in all_chars() {
            let s = sampling(Glyph::Char(c));
            let ink = s.iter().flatten().filter(|&&b| b).count();
            assert!(ink > 0 && ink < 35, "{c}: {ink} ink cells");
            // Margin cells are never ink.
            assert!(s[0].iter().chain(s[8].iter()).all(|&b| !b), "{c}");
            assert!(s.iter().all(|row| !row[0] && !row[6]), "{c}");
        }
    }

    #[test]
    fn chars_differ() {
        let all: Vec<_> = all_chars().map(|c| (c, sampling(Glyph::Char(c)))).collect();
        for (i, (a, sa)) in all.iter().enumerate() {
            for (b, sb) in &all[i + 1..] {
                assert_ne!(sa, sb, "{a} and {b} look the same");
            }
        }
    }

    #[test]
    fn shapes() {
        let c = Glyph::Circle;
        assert!(c.covers(0.5, 0.5));
        assert!(!c.covers(0.02, 0.02));
        assert!(c.covers(0.85, 0.5) && !c.covers(0.95, 0.5));
        assert!(Glyph::Square.covers(0.15, 0.15) && !Glyph::Square.covers(0.05, 0.5));
        let t = Glyph::Triangle;
        assert!(t.covers(0.15, 0.15) && t.covers(0.5, 0.85));
        assert!(!t.covers(0.15, 0.85) && !t.covers(0.85, 0.85));
        let x = Glyph::Cross;
        assert!(x.covers(0.5, 0.5) && x.covers(0.5, 0.15) && x.covers(0.15, 0.5));
        assert!(!x.covers(0.25, 0.25));
        let d = Glyph::Diamond;
        assert!(d.covers(0.5, 0.15) && !d.covers(0.2, 0.2));
        let b = Glyph::Bar;
        assert!(b.covers(0.5, 0.15) && b.covers(0.6, 0.5) && !b.covers(0.7, 0.5));
    }

    #[test]
    fn outside_the_box_is_blank() {
        for g in [Glyph::Char('H'), Glyph::Square, Glyph::Circle, Glyph::Bar] {
            for (u, v) in [
                (-0.1, 0.5),
                (1.1, 0.5),
                (0.5, -0.01),
                (0.5, 1.5),
                (f32::NAN, 0.5),
            ] {
                assert!(!g.covers(u, v), "{g:?} at ({u}, {v})");
            }
        }
        assert!(!Glyph::Char('?').covers(0.5, 0.5));
    }
}
