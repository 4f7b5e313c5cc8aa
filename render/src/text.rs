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

/// Sub- and superscripts shrink to this fraction of the em...
const SCRIPT_SCALE: f32 = 0.7;
/// ...and sit this far (in em) below or above the baseline.
const SUB_SHIFT: f32 = 0.22;
const SUP_SHIFT: f32 = 0.4;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Script {
    Normal,
    Sub,
    Sup,
}

/// Splits `text` at the markup `_{...}` (subscript) and `^{...}` (superscript), so labels
/// can read "σ_{n} (MPa)" or "k_{n} (N/m^{2})"; anything else, an unclosed brace included,
/// is literal text.
fn script_runs(text: &str) -> Vec<(String, Script)> {
    let mut runs = vec![(String::new(), Script::Normal)];
    let mut rest = text;
    while let Some(ch) = rest.chars().next() {
        let script = match ch {
            '_' => Script::Sub,
            '^' => Script::Sup,
            _ => Script::Normal,
        };
        let opens = script != Script::Normal && rest[1..].starts_with('{');
        let closing = if opens { rest[2..].find('}') } else { None };
        if let Some(end) = closing {
            runs.push((rest[2..2 + end].to_string(), script));
            runs.push((String::new(), Script::Normal));
            rest = &rest[3 + end..];
            continue;
        }
        if let Some(last) = runs.last_mut() {
            last.0.push(ch);
        }
        rest = &rest[ch.len_utf8()..];
    }
    runs.retain(|(t, _)| !t.is_empty());
    runs
}

/// A glyph placed on the pen line: id, pen x, shift below the baseline, its scale.
struct Placed {
    id: GlyphId,
    x: f32,
    dy: f32,
    scale: PxScale,
}

/// Glyphs and pen positions of a string at `em_px`, and its advance width.
fn layout(text: &str, em_px: f32) -> (Vec<Placed>, f32) {
    let mut glyphs = Vec::with_capacity(text.len());
    let mut x = 0.0;
    for (run, script) in script_runs(text) {
        let (factor, dy) = match script {
            Script::Normal => (1.0, 0.0),
            Script::Sub => (SCRIPT_SCALE, SUB_SHIFT * em_px),
            Script::Sup => (SCRIPT_SCALE, -SUP_SHIFT * em_px),
        };
        let scaled = font().as_scaled(scale_for(factor * em_px));
        let mut prev: Option<GlyphId> = None;
        for ch in run.chars() {
            let id = scaled.glyph_id(ch);
            if let Some(p) = prev {
                x += scaled.kern(p, id);
            }
            glyphs.push(Placed {
                id,
                x,
                dy,
                scale: scaled.scale(),
            });
            x += scaled.h_advance(id);
            prev = Some(id);
        }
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
    fn scripts_are_parsed_and_narrower_than_plain_text() {
        let runs = script_runs("σ_{n} (N/m^{2}) a_b ^{x");
        let texts: Vec<&str> = runs.iter().map(|r| r.0.as_str()).collect();
        assert_eq!(texts, ["σ", "n", " (N/m", "2", ") a_b ^{x"]);
        assert_eq!(runs[1].1, Script::Sub);
        assert_eq!(runs[3].1, Script::Sup);
        assert!(measure("σ_{n}", 20.0).width < measure("σn", 20.0).width);
        let mut c = Canvas::new(80, 40, Color::WHITE).unwrap();
        draw_text(
            &mut c,
            "x^{2}_{i}",
            (5.0, 20.0),
            16.0,
            Color::BLACK,
            HAlign::Left,
            VAlign::Middle,
            false,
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
