//! The rendered picture handed back to callers: straight RGBA8, row-major, top row first.
//! It is plain data so that figures can be composed from it and tests can read pixels.

use serde::{Deserialize, Serialize};

use crate::color::Color;
use crate::error::{Result, check_size};
use crate::png;

/// An RGBA8 image (straight alpha), `rgba.len() == 4 * width * height`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Image {
    /// A blank image filled with one colour.
    pub fn filled(width: u32, height: u32, color: Color) -> Result<Image> {
        check_size(width, height)?;
        let px = [color.r, color.g, color.b, color.a];
        let rgba = px.repeat(width as usize * height as usize);
        Ok(Image {
            width,
            height,
            rgba,
        })
    }

    /// The colour at (x, y), `None` outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> Option<Color> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = 4 * (y as usize * self.width as usize + x as usize);
        let p = self.rgba.get(i..i + 4)?;
        Some(Color::rgba(p[0], p[1], p[2], p[3]))
    }

    /// Encodes as PNG (deterministic: same pixels give the same bytes).
    pub fn to_png(&self) -> Result<Vec<u8>> {
        png::encode_png(self)
    }

    /// Converts a tiny-skia pixmap (premultiplied) to straight alpha.
    pub(crate) fn from_pixmap(pixmap: tiny_skia::Pixmap) -> Image {
        let (width, height) = (pixmap.width(), pixmap.height());
        let mut rgba = pixmap.take();
        for p in rgba.chunks_exact_mut(4) {
            let a = p[3];
            if a != 255 && a != 0 {
                for c in &mut p[..3] {
                    *c = ((u16::from(*c) * 255 + u16::from(a) / 2) / u16::from(a)).min(255) as u8;
                }
            }
        }
        Image {
            width,
            height,
            rgba,
        }
    }
}
