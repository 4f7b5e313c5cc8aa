//! Number formatting and line wrapping for labels and captions.

use super::measure;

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
