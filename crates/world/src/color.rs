//! `"#rrggbb"` colours.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// An sRGB colour, 8 bits per channel, written `"#rrggbb"` in arena files.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rgb(pub [u8; 3]);

impl Rgb {
    /// Parses `#rrggbb` (case-insensitive).
    pub fn parse(s: &str) -> Option<Self> {
        let hex = s.strip_prefix('#')?;
        if hex.len() != 6 || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
            return None;
        }
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
        Some(Rgb([byte(0)?, byte(2)?, byte(4)?]))
    }

    /// The colour scaled towards black by `factor` in [0, 1].
    pub fn scaled(self, factor: f32) -> Self {
        let f = |c: u8| ((c as f32) * factor).round().clamp(0.0, 255.0) as u8;
        Rgb([f(self.0[0]), f(self.0[1]), f(self.0[2])])
    }

    /// A colour that contrasts with this one (used as the default second pattern colour).
    pub fn contrast(self) -> Self {
        let luma = 0.299 * self.0[0] as f32 + 0.587 * self.0[1] as f32 + 0.114 * self.0[2] as f32;
        if luma > 110.0 {
            self.scaled(0.25)
        } else {
            Rgb([235, 235, 235])
        }
    }

    /// `#rrggbb`.
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0[0], self.0[1], self.0[2])
    }
}

impl Serialize for Rgb {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.hex())
    }
}

impl<'de> Deserialize<'de> for Rgb {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        Rgb::parse(&s).ok_or_else(|| {
            serde::de::Error::custom(format!("colour must be written \"#rrggbb\", got {s:?}"))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_prints() {
        assert_eq!(Rgb::parse("#d02020"), Some(Rgb([0xd0, 0x20, 0x20])));
        assert_eq!(Rgb::parse("#D02020").unwrap().hex(), "#d02020");
        assert_eq!(Rgb::parse("d02020"), None);
        assert_eq!(Rgb::parse("#d0202"), None);
        assert_eq!(Rgb::parse("#zz2020"), None);
    }
}
