//! Rasterising a string into a coverage mask and blending it, upright or vertical.

use ab_glyph::{Font, ScaleFont, point};

use super::{HAlign, VAlign, anchor_offsets, font, layout, scale_for};
use crate::color::Color;
use crate::raster::Canvas;

/// Blank columns left and right of a rasterised string (anti-aliased edges spill over).
const MASK_PAD: i64 = 2;

/// Part of a rasterised string: coverage 0..=1 per pixel; row `baseline` is the baseline and
/// column 0 is pen position `u_start` along it.
struct Mask {
    width: usize,
    height: usize,
    baseline: usize,
    u_start: i64,
    coverage: Vec<f32>,
}

/// Rasterises the part of `text` between pen positions `u_min` and `u_max` (pixels along
/// the baseline from the pen start): only what can land on the canvas, so a long title on
/// a small image costs no more than the image.
fn rasterise(text: &str, em_px: f32, (u_min, u_max): (f32, f32)) -> Mask {
    let scaled = font().as_scaled(scale_for(em_px));
    let (glyphs, advance) = layout(text, em_px);
    // Room for scripts reaching above the ascent or below the descent.
    let pad = MASK_PAD as usize + (0.25 * em_px).ceil() as usize;
    let baseline = scaled.ascent().ceil() as usize + pad;
    let height = baseline + (-scaled.descent()).ceil() as usize + pad;
    let u_start = (u_min.max(0.0).floor() as i64) - MASK_PAD;
    let u_end = (u_max.min(advance).ceil() as i64) + MASK_PAD;
    let width = (u_end - u_start).max(0) as usize;
    let mut coverage = vec![0.0f32; width * height];
    for g in glyphs {
        // A glyph's ink stays within about an em of its pen position.
        if f64::from(g.x) + f64::from(2.0 * em_px) < u_start as f64
            || f64::from(g.x) - f64::from(em_px) > u_end as f64
        {
            continue;
        }
        let at = point(g.x - u_start as f32, baseline as f32 + g.dy);
        let glyph = g.id.with_scale_and_position(g.scale, at);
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
        u_start,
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
    // The pen's start before the anchor and the anchor's offset below the baseline, in
    // the text's own frame.
    let (along, below) = anchor_offsets(text, em_px, h, v);
    let src = color.premultiplied();
    let (w, h) = (canvas.width() as f32, canvas.height() as f32);
    // Canvas position of text point (u along the baseline, v below it):
    // upright (pen_x + u, base_y + v); vertical (base_x + v, pen_y - u).
    if vertical {
        let pen_y = (y + along).round();
        let base_x = (x - below).round();
        let mask = rasterise(text, em_px, (pen_y - h, pen_y));
        let ox = base_x as i64 - mask.baseline as i64;
        let oy = pen_y as i64 - mask.u_start;
        for my in 0..mask.height {
            for mx in 0..mask.width {
                let c = mask.coverage[my * mask.width + mx];
                if c > 0.0 {
                    canvas.blend_pixel(
                        (ox + my as i64) as i32,
                        (oy - mx as i64 - 1) as i32,
                        src,
                        c,
                    );
                }
            }
        }
    } else {
        let pen_x = (x - along).round();
        let base_y = (y - below).round();
        let mask = rasterise(text, em_px, (-pen_x, w - pen_x));
        let ox = pen_x as i64 + mask.u_start;
        let oy = base_y as i64 - mask.baseline as i64;
        for my in 0..mask.height {
            for mx in 0..mask.width {
                let c = mask.coverage[my * mask.width + mx];
                if c > 0.0 {
                    canvas.blend_pixel((ox + mx as i64) as i32, (oy + my as i64) as i32, src, c);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn a_long_string_costs_only_its_visible_part_and_lands_in_place() {
        let long = "x".repeat(200_000);
        let mask = rasterise(&long, 20.0, (1000.0, 1100.0));
        assert!(mask.width < 200, "{}", mask.width);
        let mut c = Canvas::new(64, 32, Color::WHITE).unwrap();
        draw_text(
            &mut c,
            &long,
            (-5000.0, 20.0),
            20.0,
            Color::BLACK,
            HAlign::Left,
            VAlign::Baseline,
            false,
        );
        draw_text(
            &mut c,
            &long,
            (20.0, 5000.0),
            20.0,
            Color::BLACK,
            HAlign::Left,
            VAlign::Baseline,
            true,
        );
        assert!(c.pixmap.pixels().iter().any(|p| p.red() < 100));
    }
}
