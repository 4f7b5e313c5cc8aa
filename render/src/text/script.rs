//! Sub- and superscript markup in labels: `_{...}` and `^{...}`.

/// Sub- and superscripts shrink to this fraction of the em...
pub(super) const SCRIPT_SCALE: f32 = 0.7;
/// ...and sit this far (in em) below or above the baseline.
pub(super) const SUB_SHIFT: f32 = 0.22;
pub(super) const SUP_SHIFT: f32 = 0.4;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Script {
    Normal,
    Sub,
    Sup,
}

/// Splits `text` at the markup `_{...}` (subscript) and `^{...}` (superscript), so labels
/// can read "σ_{n} (MPa)" or "k_{n} (N/m^{2})"; anything else, an unclosed brace included,
/// is literal text.
pub(super) fn script_runs(text: &str) -> Vec<(String, Script)> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Color;
    use crate::raster::Canvas;
    use crate::text::{HAlign, VAlign, draw_text, measure};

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
}
