//! Text through ab_glyph with the shipped DejaVu Sans (assets/fonts, Bitstream Vera licence):
//! one font everywhere, so figures look the same on every machine and golden images hold.
//!
//! A string is rasterised once into a coverage mask and then blended, upright or turned a
//! quarter turn anticlockwise (y-axis labels), onto the canvas. Text origins are snapped to
//! whole pixels so that baselines stay crisp.

mod draw;
mod format;
mod script;

pub(crate) use draw::draw_text;
pub(crate) use format::{format_number, wrap};

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, GlyphId, PxScale, ScaleFont};

use script::{SCRIPT_SCALE, SUB_SHIFT, SUP_SHIFT, Script, script_runs};

static FONT_BYTES: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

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

/// A glyph placed on the pen line: id, pen x, shift below the baseline, its scale.
struct Placed {
    id: GlyphId,
    x: f32,
    dy: f32,
    scale: PxScale,
}

/// A run of text in one script: its characters, its size as a fraction of the em, and how
/// far (pixels) it sits below the baseline (negative: above).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Span {
    pub text: String,
    pub scale: f32,
    pub shift: f32,
}

/// Size factor and shift below the baseline of a run in `script` at `em_px`.
fn script_metrics(script: Script, em_px: f32) -> (f32, f32) {
    match script {
        Script::Normal => (1.0, 0.0),
        Script::Sub => (SCRIPT_SCALE, SUB_SHIFT * em_px),
        Script::Sup => (SCRIPT_SCALE, -SUP_SHIFT * em_px),
    }
}

/// The runs of `text` (its `_{..}` and `^{..}` markup resolved) at `em_px`.
pub(crate) fn spans(text: &str, em_px: f32) -> Vec<Span> {
    script_runs(text)
        .into_iter()
        .map(|(text, script)| {
            let (scale, shift) = script_metrics(script, em_px);
            Span { text, scale, shift }
        })
        .collect()
}

/// Glyphs and pen positions of a string at `em_px`, and its advance width.
fn layout(text: &str, em_px: f32) -> (Vec<Placed>, f32) {
    let mut glyphs = Vec::with_capacity(text.len());
    let mut x = 0.0;
    for (run, script) in script_runs(text) {
        let (factor, dy) = script_metrics(script, em_px);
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

/// Where a string's pen starts before its anchor along the baseline, and how far the
/// anchor lies below the baseline (negative: above), for an alignment.
pub(crate) fn anchor_offsets(text: &str, em_px: f32, h: HAlign, v: VAlign) -> (f32, f32) {
    let ext = measure(text, em_px);
    let along = match h {
        HAlign::Left => 0.0,
        HAlign::Center => ext.width / 2.0,
        HAlign::Right => ext.width,
    };
    let below = match v {
        VAlign::Top => -ext.ascent,
        VAlign::Middle => -cap_height(em_px) / 2.0,
        VAlign::Baseline => 0.0,
    };
    (along, below)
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
}
