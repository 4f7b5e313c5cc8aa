//! Text through ab_glyph with the shipped DejaVu Sans (assets/fonts, Bitstream Vera licence):
//! one font everywhere, so figures look the same on every machine and golden images hold.
//!
//! A string is rasterised once into a coverage mask and then blended, upright or turned a
//! quarter turn anticlockwise (y-axis labels), onto the canvas. Text origins are snapped to
//! whole pixels so that baselines stay crisp.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, GlyphId, PxScale, ScaleFont, point};

use crate::color::Color;
use crate::raster::Canvas;

static FONT_BYTES: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

fn font() -> &'static FontRef<'static> {
    static FONT: OnceLock<FontRef<'static>> = OnceLock::new();
    FONT.get_or_init(|| {
        FontRef::try_from_slice(FONT_BYTES).expect("the shipped DejaVuSans.ttf is a valid font")
    })
}

/// ab_glyph scales by ascent−descent; callers think in em (the CSS/TeX font size).
fn scale_for(em_px: f32) -> PxScale {
    let f = font();
    let upem = f.units_per_em().unwrap_or(2048.0);
    PxScale::from(em_px * f.height_unscaled() / upem)
}

/// Horizontal placement of a string relative to its anchor point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum HAlign {
    Left,
    Center,
    Right,
}

/// Vertical placement relative to the anchor point: `Middle` centres the cap height, which
/// is what the eye takes as the middle of "0.5" or "MPa".
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum VAlign {
    Top,
    Middle,
    Baseline,
}

/// Size and extent of a laid-out string, in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TextExtent {
    pub width: f32,
    pub ascent: f32,
    pub descent: f32,
}

/// Glyph ids and pen positions of a string at `em_px`.
fn layout(text: &str, em_px: f32) -> (Vec<(GlyphId, f32)>, f32) {
    let scaled = font().as_scaled(scale_for(em_px));
    let mut glyphs = Vec::with_capacity(text.len());
    let mut x = 0.0;
    let mut prev: Option<GlyphId> = None;
    for ch in text.chars() {
        let id = scaled.glyph_id(ch);
        if let Some(p) = prev {
            x += scaled.kern(p, id);
        }
        glyphs.push((id, x));
        x += scaled.h_advance(id);
        prev = Some(id);
    }
    (glyphs, x)
}

/// Width, ascent and descent (both positive) of `text` at `em_px`.
pub(crate) fn measure(text: &str, em_px: f32) -> TextExtent {
    let scaled = font().as_scaled(scale_for(em_px));
    let (_, width) = layout(text, em_px);
    TextExtent {
        width,
        ascent: scaled.ascent(),
        descent: -scaled.descent(),
    }
}

/// The cap height (top of "H" above the baseline) at `em_px`, for vertical centring.
pub(crate) fn cap_height(em_px: f32) -> f32 {
    0.729 * em_px // DejaVu Sans: 1493 / 2048 units
}

/// A rasterised string: coverage 0..=1 per pixel, baseline at `baseline` rows from the top.
struct Mask {
    width: usize,
    height: usize,
    baseline: usize,
    coverage: Vec<f32>,
}

fn rasterise(text: &str, em_px: f32) -> Mask {
    let scaled = font().as_scaled(scale_for(em_px));
    let (glyphs, advance) = layout(text, em_px);
    let pad = 2usize;
    let baseline = scaled.ascent().ceil() as usize + pad;
    let width = advance.ceil() as usize + 2 * pad;
    let height = baseline + (-scaled.descent()).ceil() as usize + pad;
    let mut coverage = vec![0.0f32; width * height];
    for (id, x) in glyphs {
        let glyph =
            id.with_scale_and_position(scaled.scale(), point(pad as f32 + x, baseline as f32));
        let Some(outlined) = font().outline_glyph(glyph) else {
            continue; // spaces and missing glyphs have no outline
        };
        let b = outlined.px_bounds();
        outlined.draw(|gx, gy, c| {
            let x = b.min.x as i64 + i64::from(gx);
            let y = b.min.y as i64 + i64::from(gy);
            if x >= 0 && y >= 0 && (x as usize) < width && (y as usize) < height {
                let cell = &mut coverage[y as usize * width + x as usize];
                *cell = (*cell + c).min(1.0);
            }
        });
    }
    Mask {
        width,
        height,
        baseline,
        coverage,
    }
}

/// Draws `text` with its anchor at (x, y): upright, or (`vertical`) reading bottom to top
/// with the alignments taken along the rotated baseline.
#[allow(clippy::too_many_arguments)]
pub(crate) fn draw_text(
    canvas: &mut Canvas,
    text: &str,
    (x, y): (f32, f32),
    em_px: f32,
    color: Color,
    h: HAlign,
    v: VAlign,
    vertical: bool,
) {
    if text.is_empty() || !(x.is_finite() && y.is_finite() && em_px.is_finite()) || em_px <= 0.0 {
        return;
    }
    let ext = measure(text, em_px);
    let along = match h {
        HAlign::Left => 0.0,
        HAlign::Center => ext.width / 2.0,
        HAlign::Right => ext.width,
    };
    // Offset of the anchor below the baseline, in the text's own frame.
    let below = match v {
        VAlign::Top => -ext.ascent,
        VAlign::Middle => -cap_height(em_px) / 2.0,
        VAlign::Baseline => 0.0,
    };
    let mask = rasterise(text, em_px);
    let pad = 2.0;
    let src = color.premultiplied();
    // Text-frame origin (mask pixel (0, 0)) in canvas pixels.
    if vertical {
        // Mask column u runs up the canvas, mask row v runs right.
        let ox = (x - mask.baseline as f32 - below).round() as i32;
        let oy = (y + along + pad).round() as i32;
        for my in 0..mask.height {
            for mx in 0..mask.width {
                let c = mask.coverage[my * mask.width + mx];
                if c > 0.0 {
                    canvas.blend_pixel(ox + my as i32, oy - mx as i32 - 1, src, c);
                }
            }
        }
    } else {
        let ox = (x - along - pad).round() as i32;
        let oy = (y - mask.baseline as f32 - below).round() as i32;
        for my in 0..mask.height {
            for mx in 0..mask.width {
                let c = mask.coverage[my * mask.width + mx];
                if c > 0.0 {
                    canvas.blend_pixel(ox + mx as i32, oy + my as i32, src, c);
                }
            }
        }
    }
}

/// Breaks `text` into lines no wider than `max_width` pixels at `em_px` (greedy, on spaces;
/// a single over-long word gets a line of its own).
pub(crate) fn wrap(text: &str, em_px: f32, max_width: f32) -> Vec<String> {
    let mut lines = Vec::new();
    for paragraph in text.split('\n') {
        let mut line = String::new();
        for word in paragraph.split_whitespace() {
            let candidate = if line.is_empty() {
                word.to_string()
            } else {
                format!("{line} {word}")
            };
            if !line.is_empty() && measure(&candidate, em_px).width > max_width {
                lines.push(std::mem::replace(&mut line, word.to_string()));
            } else {
                line = candidate;
            }
        }
        lines.push(line);
    }
    lines
}

/// Formats a number for a label with `decimals` digits and a true minus sign (U+2212),
/// as typeset figures use.
pub(crate) fn format_number(value: f64, decimals: usize) -> String {
    let s = format!("{value:.decimals$}");
    // "-0.0" after rounding is zero.
    let s = if s
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    };
    s.replace('-', "\u{2212}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn font_loads_and_measures() {
        let e = measure("Shear stress (MPa)", 20.0);
        assert!(e.width > 100.0 && e.width < 250.0, "{e:?}");
        assert!(e.ascent > 15.0 && e.ascent < 22.0, "{e:?}");
        assert!(measure("", 20.0).width == 0.0);
    }

    #[test]
    fn text_leaves_ink_near_its_anchor() {
        let mut c = Canvas::new(200, 60, Color::WHITE).unwrap();
        draw_text(
            &mut c,
            "Hello",
            (100.0, 30.0),
            20.0,
            Color::BLACK,
            HAlign::Center,
            VAlign::Middle,
            false,
        );
        let dark: Vec<(u32, u32)> = (0..60)
            .flat_map(|y| (0..200).map(move |x| (x, y)))
            .filter(|&(x, y)| c.pixmap.pixel(x, y).unwrap().red() < 100)
            .collect();
        assert!(!dark.is_empty());
        let (xmin, xmax) = (
            dark.iter().map(|p| p.0).min().unwrap(),
            dark.iter().map(|p| p.0).max().unwrap(),
        );
        let (ymin, ymax) = (
            dark.iter().map(|p| p.1).min().unwrap(),
            dark.iter().map(|p| p.1).max().unwrap(),
        );
        assert!(
            ((xmin + xmax) as f32 / 2.0 - 100.0).abs() < 3.0,
            "{xmin}..{xmax}"
        );
        assert!(
            ((ymin + ymax) as f32 / 2.0 - 30.0).abs() < 3.0,
            "{ymin}..{ymax}"
        );
    }

    #[test]
    fn numbers_use_a_true_minus_and_no_negative_zero() {
        assert_eq!(format_number(-1.5, 1), "\u{2212}1.5");
        assert_eq!(format_number(-0.0001, 2), "0.00");
        assert_eq!(format_number(2.0, 0), "2");
    }

    #[test]
    fn wrap_respects_width() {
        let lines = wrap(
            "Fig. 22. Shear stress, normal displacement and cracks",
            16.0,
            150.0,
        );
        assert!(lines.len() > 1);
        for l in &lines {
            assert!(measure(l, 16.0).width <= 150.0 || !l.contains(' '));
        }
    }
}
