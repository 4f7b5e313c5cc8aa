//! The pixel buffer and the hand-written anti-aliased primitives used for model frames.
//!
//! A frame holds ~10^5 disks a few pixels wide and ~10^5 short lines. A tiny-skia path per
//! primitive costs an allocation, an edge list and a supersampled scan each; here every disk
//! and line is one analytic coverage pass over exactly the pixels it touches (about 20x
//! faster, measured with `examples/bench_frame.rs`). Plots, with few long paths, dashes and
//! joins, use tiny-skia on the same pixmap through the drawing surface (`surface.rs`).

mod disk;
mod line;
mod surface;

pub(crate) use disk::fill_disk;
pub(crate) use line::stroke_segment;
pub(crate) use surface::Raster;

use tiny_skia::Pixmap;

use crate::color::Color;
use crate::error::{RenderError, Result, check_size};
use crate::image::Image;

/// A premultiplied RGBA8 canvas (a tiny-skia pixmap, so paths and our primitives mix).
pub(crate) struct Canvas {
    pub pixmap: Pixmap,
}

/// A half-open pixel rectangle [x0, x1) x [y0, y1) that primitives are clipped to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Clip {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl Canvas {
    pub fn new(width: u32, height: u32, background: Color) -> Result<Canvas> {
        check_size(width, height)?;
        let mut pixmap = Pixmap::new(width, height).ok_or(RenderError::InvalidSize {
            field: "width x height",
            value: u64::from(width) * u64::from(height),
            max: crate::error::MAX_PIXELS,
        })?;
        pixmap.fill(background.to_skia());
        Ok(Canvas { pixmap })
    }

    pub fn width(&self) -> u32 {
        self.pixmap.width()
    }

    pub fn height(&self) -> u32 {
        self.pixmap.height()
    }

    /// The whole canvas as a clip rectangle.
    pub fn full_clip(&self) -> Clip {
        Clip {
            x0: 0,
            y0: 0,
            x1: self.width() as i32,
            y1: self.height() as i32,
        }
    }

    pub fn into_image(self) -> Image {
        Image::from_pixmap(self.pixmap)
    }

    /// Blends `src` (premultiplied) over the pixel at byte offset `i` with coverage
    /// `cov` in 0..=256.
    #[inline(always)]
    pub fn blend_at(data: &mut [u8], i: usize, src: [u8; 4], cov: u32) {
        let Some(dst) = data.get_mut(i..i + 4) else {
            return;
        };
        if cov >= 256 && src[3] == 255 {
            dst.copy_from_slice(&src);
            return;
        }
        let cov = cov.min(256);
        let sa = (u32::from(src[3]) * cov) >> 8;
        let inv = 255 - sa;
        for k in 0..4 {
            let s = (u32::from(src[k]) * cov) >> 8;
            dst[k] = (s + div255(u32::from(dst[k]) * inv)).min(255) as u8;
        }
    }

    /// Blends `color` into pixel (x, y) with coverage in 0..=1 (text, masks, swatches).
    pub fn blend_pixel(&mut self, x: i32, y: i32, color: [u8; 4], coverage: f32) {
        if x < 0 || y < 0 || x >= self.width() as i32 || y >= self.height() as i32 {
            return;
        }
        let cov = (coverage.clamp(0.0, 1.0) * 256.0) as u32;
        if cov == 0 {
            return;
        }
        let i = 4 * (y as usize * self.width() as usize + x as usize);
        Canvas::blend_at(self.pixmap.data_mut(), i, color, cov);
    }

    /// Fills an axis-aligned pixel rectangle (no anti-aliasing: swatches, panel backgrounds).
    pub fn fill_rect(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, color: Color) {
        let c = color.premultiplied();
        let (w, h) = (self.width() as i32, self.height() as i32);
        let (x0, x1) = (x0.clamp(0, w), x1.clamp(0, w));
        let (y0, y1) = (y0.clamp(0, h), y1.clamp(0, h));
        let stride = self.width() as usize * 4;
        let data = self.pixmap.data_mut();
        for y in y0..y1 {
            for x in x0..x1 {
                Canvas::blend_at(data, y as usize * stride + x as usize * 4, c, 256);
            }
        }
    }
}

/// x / 255 rounded, exact for x in 0..=65025.
#[inline(always)]
fn div255(x: u32) -> u32 {
    let x = x + 128;
    (x + (x >> 8)) >> 8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn div255_is_exact() {
        for x in 0..=65025u32 {
            assert_eq!(div255(x), (x as f64 / 255.0).round() as u32, "x = {x}");
        }
    }

    #[test]
    fn half_coverage_black_on_white_is_mid_grey() {
        let mut data = vec![255u8; 4];
        Canvas::blend_at(&mut data, 0, [0, 0, 0, 255], 128);
        assert_eq!(data, vec![128, 128, 128, 255]);
    }
}
