//! Colours: straight (not premultiplied) sRGB with alpha, written "#rrggbb" or "#rrggbbaa" in
//! scene files. The named colours follow the study's figures (docs/model.md, "Study findings
//! and figures"): tensile cracks red, shear cracks blue, smooth joints green.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// An sRGB colour with straight alpha.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Color {
    pub r: u8,
    pub g: u8,
    pub b: u8,
    pub a: u8,
}

impl Color {
    pub const WHITE: Color = Color::rgb(255, 255, 255);
    pub const BLACK: Color = Color::rgb(0, 0, 0);
    /// Text, axes and frames: near-black reads as black in print but is softer on screen.
    pub const INK: Color = Color::rgb(26, 26, 26);
    pub const GREY: Color = Color::rgb(128, 128, 128);
    /// Grid lines: visible in print, quiet next to data.
    pub const LIGHT_GREY: Color = Color::rgb(225, 225, 225);
    /// Tensile cracks (docs/model.md, "Study findings and figures": red).
    pub const TENSILE_RED: Color = Color::rgb(220, 20, 20);
    /// Shear cracks (docs/model.md, "Study findings and figures": blue).
    pub const SHEAR_BLUE: Color = Color::rgb(20, 60, 230);
    /// Smooth joint contacts (docs/model.md, "Study findings and figures": green).
    pub const SMOOTH_JOINT_GREEN: Color = Color::rgb(0, 150, 40);
    /// Compressive contact forces: black chains as in PFC2D plots.
    pub const COMPRESSION: Color = Color::rgb(20, 20, 20);
    /// Tensile contact forces: orange, so they are not mistaken for tensile cracks.
    pub const TENSION: Color = Color::rgb(240, 130, 0);
    /// Parallel bonds: mid grey, present but behind forces and cracks.
    pub const BOND: Color = Color::rgb(110, 110, 110);
    /// Walls of the shear box.
    pub const WALL: Color = Color::rgb(45, 45, 45);

    pub const fn rgb(r: u8, g: u8, b: u8) -> Color {
        Color { r, g, b, a: 255 }
    }

    pub const fn rgba(r: u8, g: u8, b: u8, a: u8) -> Color {
        Color { r, g, b, a }
    }

    /// A grey level from 0 (black) to 1 (white); non-finite values give mid grey.
    pub fn grey(level: f32) -> Color {
        let level = if level.is_finite() {
            level.clamp(0.0, 1.0)
        } else {
            0.5
        };
        let v = (level * 255.0).round() as u8;
        Color::rgb(v, v, v)
    }

    /// The same colour with another alpha.
    pub const fn with_alpha(self, a: u8) -> Color {
        Color { a, ..self }
    }

    /// Mixes towards black by `amount` (0 keeps the colour, 1 gives black): disk outlines.
    pub fn darken(self, amount: f32) -> Color {
        let k = 1.0 - amount.clamp(0.0, 1.0);
        let f = |c: u8| (f32::from(c) * k).round() as u8;
        Color::rgba(f(self.r), f(self.g), f(self.b), self.a)
    }

    /// Premultiplied channels, the form the rasteriser blends with.
    pub(crate) fn premultiplied(self) -> [u8; 4] {
        let a = u16::from(self.a);
        let m = |c: u8| ((u16::from(c) * a + 127) / 255) as u8;
        [m(self.r), m(self.g), m(self.b), self.a]
    }

    pub(crate) fn to_skia(self) -> tiny_skia::Color {
        tiny_skia::Color::from_rgba8(self.r, self.g, self.b, self.a)
    }

    /// "#rrggbb", or "#rrggbbaa" when not opaque.
    pub fn to_hex(self) -> String {
        if self.a == 255 {
            format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
        } else {
            format!("#{:02x}{:02x}{:02x}{:02x}", self.r, self.g, self.b, self.a)
        }
    }

    /// Parses "#rgb", "#rrggbb" or "#rrggbbaa" (the '#' is optional).
    pub fn from_hex(text: &str) -> Option<Color> {
        let hex = text.strip_prefix('#').unwrap_or(text);
        if !hex.is_ascii() {
            return None;
        }
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
        match hex.len() {
            3 => {
                let nib = |i: usize| u8::from_str_radix(&hex[i..=i], 16).ok().map(|v| v * 17);
                Some(Color::rgb(nib(0)?, nib(1)?, nib(2)?))
            }
            6 => Some(Color::rgb(byte(0)?, byte(2)?, byte(4)?)),
            8 => Some(Color::rgba(byte(0)?, byte(2)?, byte(4)?, byte(6)?)),
            _ => None,
        }
    }
}

impl Serialize for Color {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&self.to_hex())
    }
}

impl<'de> Deserialize<'de> for Color {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Color, D::Error> {
        let text = String::deserialize(deserializer)?;
        Color::from_hex(&text).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "invalid colour {text:?}: expected \"#rrggbb\" or \"#rrggbbaa\""
            ))
        })
    }
}

/// Light fills for particle groups (blocks, layers): pale enough that black force chains and
/// red/blue/green cracks and joints stay visible on top of them.
pub const GROUP_PALETTE: [Color; 8] = [
    Color::rgb(232, 214, 170), // sandstone
    Color::rgb(190, 206, 228), // pale blue
    Color::rgb(206, 226, 190), // pale sage
    Color::rgb(232, 196, 196), // pale rose
    Color::rgb(214, 200, 230), // pale lavender
    Color::rgb(240, 226, 150), // pale yellow
    Color::rgb(190, 222, 218), // pale teal
    Color::rgb(214, 214, 214), // pale grey
];

/// The fill of particle group `index`; the palette repeats for many groups.
pub fn group_color(index: u32) -> Color {
    GROUP_PALETTE[index as usize % GROUP_PALETTE.len()]
}

/// Plot series colours (Tableau 10): distinct in print and for most colour-blind readers.
pub const SERIES_PALETTE: [Color; 10] = [
    Color::rgb(31, 119, 180),
    Color::rgb(214, 39, 40),
    Color::rgb(44, 160, 44),
    Color::rgb(255, 127, 14),
    Color::rgb(148, 103, 189),
    Color::rgb(140, 86, 75),
    Color::rgb(227, 119, 194),
    Color::rgb(127, 127, 127),
    Color::rgb(188, 189, 34),
    Color::rgb(23, 190, 207),
];

/// The automatic colour of plot series `index`.
pub fn series_color(index: usize) -> Color {
    SERIES_PALETTE[index % SERIES_PALETTE.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_round_trip() {
        for c in [Color::TENSILE_RED, Color::rgba(1, 2, 3, 4), Color::WHITE] {
            assert_eq!(Color::from_hex(&c.to_hex()), Some(c));
        }
        assert_eq!(Color::from_hex("#fff"), Some(Color::WHITE));
        assert_eq!(Color::from_hex("#ggg"), None);
        assert_eq!(Color::from_hex("#ééé"), None);
    }

    #[test]
    fn premultiplied_halves_channels_at_half_alpha() {
        assert_eq!(
            Color::rgba(255, 100, 0, 128).premultiplied(),
            [128, 50, 0, 128]
        );
    }

    #[test]
    fn grey_clamps_and_survives_nan() {
        assert_eq!(Color::grey(2.0), Color::WHITE);
        assert_eq!(Color::grey(f32::NAN), Color::rgb(128, 128, 128));
    }
}
