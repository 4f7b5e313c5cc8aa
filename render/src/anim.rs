//! Animated GIFs of model frames (crack growth during shear; docs/model.md, "Study findings
//! and figures"), written atomically. Frames are rendered and encoded one at a time, so a
//! long animation costs the memory of one frame, not of all of them.

use std::io::Write;

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use serde::{Deserialize, Serialize};

use crate::error::{RenderError, Result};
use crate::frame::ModelFrame;
use crate::image::Image;

/// Timing and quality of a GIF.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GifOptions {
    /// Time each frame is shown, milliseconds (GIF rounds to 10 ms).
    pub delay_ms: u32,
    /// Loop forever, or play once.
    pub repeat: bool,
    /// Colour quantisation effort, 1 (best, slow) to 30 (fast); 10 is a good compromise.
    pub speed: i32,
}

impl Default for GifOptions {
    fn default() -> Self {
        GifOptions {
            delay_ms: 200,
            repeat: true,
            speed: 10,
        }
    }
}

fn gif_err(e: image::ImageError) -> RenderError {
    RenderError::Encode {
        format: "GIF",
        message: e.to_string(),
    }
}

/// Encodes already rendered images (all the same size) as an animated GIF in memory.
pub fn encode_gif(images: &[Image], options: &GifOptions) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    encode_stream(&mut out, images.iter().cloned().map(Ok), options)?;
    Ok(out)
}

/// Renders model frames at `width` × `height` and streams them as an animated GIF into
/// `out` (one frame in memory at a time). Frames without an explicit force scale share the
/// largest force of the whole series, so chain widths compare from frame to frame.
pub fn write_gif<W: Write>(
    out: W,
    frames: &[ModelFrame],
    width: u32,
    height: u32,
    options: &GifOptions,
) -> Result<()> {
    let shared_max = frames
        .iter()
        .flat_map(|f| &f.forces)
        .map(|c| c.force_n.abs())
        .filter(|f| f.is_finite())
        .fold(0.0, f64::max);
    let images = frames.iter().map(|f| {
        if f.force_scale.max_force_n.is_none() && shared_max > 0.0 {
            let mut f = f.clone();
            f.force_scale.max_force_n = Some(shared_max);
            f.render(width, height)
        } else {
            f.render(width, height)
        }
    });
    let mut buffered = std::io::BufWriter::new(out);
    encode_stream(&mut buffered, images, options)?;
    buffered.flush().map_err(|e| RenderError::Encode {
        format: "GIF",
        message: e.to_string(),
    })
}

fn encode_stream<W: Write>(
    out: W,
    images: impl Iterator<Item = Result<Image>>,
    options: &GifOptions,
) -> Result<()> {
    if !(1..=30).contains(&options.speed) {
        return Err(RenderError::InvalidParameter {
            field: "speed",
            value: options.speed.to_string(),
            reason: "must be between 1 and 30",
        });
    }
    let mut encoder = GifEncoder::new_with_speed(out, options.speed);
    let repeat = if options.repeat {
        Repeat::Infinite
    } else {
        Repeat::Finite(0)
    };
    encoder.set_repeat(repeat).map_err(gif_err)?;
    let delay = Delay::from_numer_denom_ms(options.delay_ms.max(10), 1);
    let mut size = None;
    let mut count = 0usize;
    for (index, image) in images.enumerate() {
        let image = image?;
        let (w, h) = *size.get_or_insert((image.width, image.height));
        if (image.width, image.height) != (w, h) {
            return Err(RenderError::FrameSizeMismatch {
                index,
                width: image.width,
                height: image.height,
                expected_width: w,
                expected_height: h,
            });
        }
        let buffer = RgbaImage::from_raw(image.width, image.height, image.rgba).ok_or(
            RenderError::InvalidParameter {
                field: "rgba.len()",
                value: index.to_string(),
                reason: "frame buffer does not match its size",
            },
        )?;
        encoder
            .encode_frame(Frame::from_parts(buffer, 0, 0, delay))
            .map_err(gif_err)?;
        count += 1;
    }
    if count == 0 {
        return Err(RenderError::EmptyAnimation);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Color;

    #[test]
    fn gif_has_all_frames_and_is_deterministic() {
        let frames = [Color::WHITE, Color::TENSILE_RED, Color::SHEAR_BLUE]
            .map(|c| Image::filled(8, 6, c).unwrap());
        let a = encode_gif(&frames, &GifOptions::default()).unwrap();
        assert_eq!(a, encode_gif(&frames, &GifOptions::default()).unwrap());
        use image::AnimationDecoder;
        let decoded = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(&a)).unwrap();
        let frames = decoded.into_frames().collect_frames().unwrap();
        assert_eq!(frames.len(), 3);
        let p = frames[1].buffer().get_pixel(3, 3);
        assert!(p[0] > 200 && p[2] < 60, "{p:?}");
    }

    #[test]
    fn empty_and_mismatched_animations_are_errors() {
        assert!(matches!(
            encode_gif(&[], &GifOptions::default()),
            Err(RenderError::EmptyAnimation)
        ));
        let frames = [
            Image::filled(8, 6, Color::WHITE).unwrap(),
            Image::filled(6, 8, Color::WHITE).unwrap(),
        ];
        let err = encode_gif(&frames, &GifOptions::default())
            .unwrap_err()
            .to_string();
        assert!(err.contains("frame 1"), "{err}");
        let bad = GifOptions {
            speed: 0,
            ..GifOptions::default()
        };
        assert!(encode_gif(&frames[..1], &bad).is_err());
    }
}
