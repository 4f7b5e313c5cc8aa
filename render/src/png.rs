//! PNG encoding. Every image this crate makes is opaque (white background), so PNGs are
//! encoded as RGB8 when possible: a quarter smaller and faster. The crate writes no files:
//! it hands back bytes (or writes into any `io::Write`), and the program's one atomic
//! writer (`shearbox::output`) puts them on disk.

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ExtendedColorType, ImageEncoder};

use crate::error::{RenderError, Result, check_size};
use crate::image::Image;

/// Encodes an image as PNG; RGB8 if every pixel is opaque, RGBA8 otherwise.
pub fn encode_png(image: &Image) -> Result<Vec<u8>> {
    check_size(image.width, image.height)?;
    let expected = 4 * image.width as usize * image.height as usize;
    if image.rgba.len() != expected {
        return Err(RenderError::InvalidParameter {
            field: "rgba.len()",
            value: image.rgba.len().to_string(),
            reason: "must equal 4 x width x height",
        });
    }
    let opaque = image.rgba.chunks_exact(4).all(|p| p[3] == 255);
    let mut out = Vec::new();
    let encoder =
        PngEncoder::new_with_quality(&mut out, CompressionType::Fast, FilterType::Adaptive);
    let result = if opaque {
        let rgb: Vec<u8> = image
            .rgba
            .chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect();
        encoder.write_image(&rgb, image.width, image.height, ExtendedColorType::Rgb8)
    } else {
        encoder.write_image(
            &image.rgba,
            image.width,
            image.height,
            ExtendedColorType::Rgba8,
        )
    };
    result.map_err(|e| RenderError::Encode {
        format: "PNG",
        message: e.to_string(),
    })?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inconsistent_buffer_is_an_error() {
        let img = Image {
            width: 2,
            height: 2,
            rgba: vec![0; 3],
        };
        assert!(encode_png(&img).is_err());
    }
}
