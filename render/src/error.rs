//! One error type for the crate: bad sizes and parameters are reported with the offending
//! field and value, so a caller building draw lists from a scene file can say what to fix.

/// Largest accepted side of an image, in pixels.
pub const MAX_SIDE_PX: u32 = 16_384;
/// Largest accepted pixel count (64 Mpx, 256 MB of RGBA): bigger is almost surely a unit slip.
pub const MAX_PIXELS: u64 = 64 * 1024 * 1024;

/// Everything that can go wrong while rendering or writing images.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// An image dimension is zero or too large.
    #[error("invalid image size: {field} = {value} (must be between 1 and {max})")]
    InvalidSize {
        field: &'static str,
        value: u64,
        max: u64,
    },
    /// A numeric parameter (font size, line width, delay...) is out of range or not finite.
    #[error("invalid parameter: {field} = {value} ({reason})")]
    InvalidParameter {
        field: &'static str,
        value: String,
        reason: &'static str,
    },
    /// The frames of an animation or a figure panel disagree in size.
    #[error(
        "frame {index} is {width}x{height} pixels, expected {expected_width}x{expected_height}"
    )]
    FrameSizeMismatch {
        index: usize,
        width: u32,
        height: u32,
        expected_width: u32,
        expected_height: u32,
    },
    /// An animation needs at least one frame.
    #[error("an animation needs at least one frame")]
    EmptyAnimation,
    /// The PNG or GIF encoder failed.
    #[error("{format} encoding failed: {message}")]
    Encode {
        format: &'static str,
        message: String,
    },
}

/// Shorthand used throughout the crate.
pub type Result<T> = std::result::Result<T, RenderError>;

/// Checks an image size requested by a caller before any buffer is allocated.
pub fn check_size(width: u32, height: u32) -> Result<()> {
    for (field, value) in [("width", width), ("height", height)] {
        if value == 0 || value > MAX_SIDE_PX {
            return Err(RenderError::InvalidSize {
                field,
                value: value.into(),
                max: MAX_SIDE_PX.into(),
            });
        }
    }
    let pixels = u64::from(width) * u64::from(height);
    if pixels > MAX_PIXELS {
        return Err(RenderError::InvalidSize {
            field: "width x height",
            value: pixels,
            max: MAX_PIXELS,
        });
    }
    Ok(())
}

/// Rejects a non-finite or non-positive optional parameter, naming it.
pub fn check_positive(field: &'static str, value: f32) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(RenderError::InvalidParameter {
            field,
            value: value.to_string(),
            reason: "must be finite and positive",
        })
    }
}

/// Largest accepted font size in pixels: enough for a poster, small enough that one glyph
/// row never dominates memory.
pub const MAX_FONT_PX: f32 = 512.0;

/// Rejects a font size that is not finite, not positive or above `MAX_FONT_PX`.
pub fn check_font(field: &'static str, value: f32) -> Result<f32> {
    check_positive(field, value)?;
    if value > MAX_FONT_PX {
        return Err(RenderError::InvalidParameter {
            field,
            value: value.to_string(),
            reason: "must be at most 512 pixels",
        });
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_width_names_the_field() {
        let err = check_size(0, 10).unwrap_err().to_string();
        assert!(err.contains("width = 0"), "{err}");
    }

    #[test]
    fn huge_area_is_rejected_even_when_each_side_is_fine() {
        let err = check_size(16_000, 16_000).unwrap_err().to_string();
        assert!(err.contains("width x height"), "{err}");
        assert!(check_size(2400, 1000).is_ok());
    }

    #[test]
    fn nan_parameter_is_rejected() {
        assert!(check_positive("font_px", f32::NAN).is_err());
        assert!(check_positive("font_px", 12.0).is_ok());
        assert!(
            check_font("font_px", 1e6)
                .unwrap_err()
                .to_string()
                .contains("512")
        );
    }
}
