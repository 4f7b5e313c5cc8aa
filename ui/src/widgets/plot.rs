//! An x–y history chart with axes that grow with the data.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType, Widget};

use super::short_number;
use crate::run_view::Extent;

/// One series against shear displacement. The x axis spans at least the run's target
/// displacement, so the curve's progress across the chart matches the progress gauge.
pub struct HistoryChart<'a> {
    pub title: &'a str,
    pub x_title: &'a str,
    pub y_title: &'a str,
    pub data: &'a [(f64, f64)],
    pub x_extent: Extent,
    pub y_extent: Extent,
    pub x_min_span: f64,
    pub color: Color,
}

/// Axis bounds that include zero and a little headroom, never of zero width.
pub fn bounds(extent: Extent, at_least: f64) -> [f64; 2] {
    let (lo, hi) = if extent.is_set() {
        (extent.min.min(0.0), extent.max.max(0.0).max(at_least))
    } else {
        (0.0, at_least)
    };
    let span = hi - lo;
    if span <= f64::EPSILON {
        return [lo - 0.5, hi + 0.5];
    }
    let pad = if at_least > 0.0 && hi <= at_least {
        0.0
    } else {
        span * 0.05
    };
    [if lo < 0.0 { lo - pad } else { lo }, hi + pad]
}

/// Ticks whose largest magnitude is below this are scaled by a power of 10³ (the axis
/// then says `×10⁻³`): a few µm in mm read `1.4`, not `0.00136`.
const SMALLEST_PLAIN_TICK: f64 = 1e-2;

/// At most this many decimals: past it the step is tiny next to the values.
const MAX_DECIMALS: usize = 6;

/// The labels of an axis's ends and middle, and the power of ten they are scaled by.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisTicks {
    pub labels: [String; 3],
    /// The labels show value × 10^(−exponent); 0 when they show the values.
    pub exponent: i32,
}

impl AxisTicks {
    /// `×10⁻³`, to put beside the axis; empty when unscaled.
    pub fn factor(&self) -> String {
        if self.exponent == 0 {
            return String::new();
        }
        let sup: String = self
            .exponent
            .to_string()
            .chars()
            .map(|c| match c {
                '-' => '⁻',
                d => "⁰¹²³⁴⁵⁶⁷⁸⁹"
                    .chars()
                    .nth(d.to_digit(10).unwrap_or(0) as usize)
                    .unwrap_or('⁰'),
            })
            .collect();
        format!("×10{sup}")
    }
}

/// The ticks of the bounds `b`: all three labels get the decimals that tell ticks a step
/// apart (two significant digits of the step), less the trailing zeros they all share; a
/// tick that rounds to zero reads `0`, never `-0.000`; and ticks all below 10⁻² are
/// scaled by 10³ or 10⁶ first, so the labels stay short.
pub fn axis_ticks(b: [f64; 2]) -> AxisTicks {
    let ticks = [b[0], (b[0] + b[1]) / 2.0, b[1]];
    let step = (b[1] - b[0]).abs() / 2.0;
    if !(step.is_finite() && step > 0.0) {
        return AxisTicks {
            labels: ticks.map(short_number),
            exponent: 0,
        };
    }
    let largest = ticks.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let exponent = if largest < SMALLEST_PLAIN_TICK {
        3 * (largest.log10() / 3.0).floor() as i32
    } else {
        0
    };
    let scale = 10f64.powi(-exponent);
    let step = step * scale;
    // The middle of a symmetric axis is a rounding error away from zero.
    let ticks = ticks.map(|v| {
        let v = v * scale;
        if v.abs() < 1e-9 * step { 0.0 } else { v }
    });
    let decimals = ((1 - step.log10().floor() as i32).max(0) as usize).min(MAX_DECIMALS);
    let mut labels = ticks.map(|v| without_negative_zero(format!("{v:.decimals$}")));
    while labels.iter().all(|l| l.contains('.') && l.ends_with('0')) {
        for l in &mut labels {
            l.pop();
            if l.ends_with('.') {
                l.pop();
            }
        }
    }
    AxisTicks { labels, exponent }
}

/// `-0.00` → `0.00`: a value that rounds to zero has no sign.
pub fn without_negative_zero(s: String) -> String {
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// An axis title with the ticks' scale factor after it: `mm ×10⁻³`.
fn scaled_title(title: &str, ticks: &AxisTicks) -> String {
    let factor = ticks.factor();
    match (title.is_empty(), factor.is_empty()) {
        (_, true) => title.to_string(),
        (true, false) => factor,
        (false, false) => format!("{title} {factor}"),
    }
}

impl Widget for HistoryChart<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let x = bounds(self.x_extent, self.x_min_span);
        let y = bounds(self.y_extent, 0.0);
        let dataset = Dataset::default()
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(Style::default().fg(self.color))
            .data(self.data);
        let axis_style = Style::default().fg(Color::DarkGray);
        let (x_ticks, y_ticks) = (axis_ticks(x), axis_ticks(y));
        Chart::new(vec![dataset])
            .block(Block::bordered().title(format!(" {} ", self.title)))
            .x_axis(
                Axis::default()
                    .title(scaled_title(self.x_title, &x_ticks))
                    .style(axis_style)
                    .bounds(x)
                    .labels(x_ticks.labels.map(Span::raw)),
            )
            .y_axis(
                Axis::default()
                    .title(scaled_title(self.y_title, &y_ticks))
                    .style(axis_style)
                    .bounds(y)
                    .labels(y_ticks.labels.map(Span::raw)),
            )
            .legend_position(None)
            .render(area, buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_include_zero_and_the_target_span() {
        let e = Extent { min: 0.2, max: 1.0 };
        assert_eq!(bounds(e, 4.0), [0.0, 4.0]);
        let e = Extent {
            min: -0.1,
            max: 0.3,
        };
        let b = bounds(e, 0.0);
        assert!(b[0] < -0.1 && b[1] > 0.3);
    }

    fn labels(b: [f64; 2]) -> [String; 3] {
        axis_ticks(b).labels
    }

    #[test]
    fn tick_labels_never_read_minus_zero() {
        // A symmetric axis: the middle is a rounding error below zero.
        assert_eq!(labels([-0.1 + 1e-17, 0.1]), ["-0.1", "0.0", "0.1"]);
        for b in [
            [-0.0005, 0.0005],
            [-1e-6, 2e-6],
            [-3.0, 3.0],
            [-0.02, 1e-12],
            [-0.0006, 0.0054],
            [-0.0003, 0.0],
        ] {
            for l in labels(b) {
                let negative_zero =
                    l.starts_with('-') && !l.chars().any(|c| c.is_ascii_digit() && c != '0');
                assert!(!negative_zero, "{l} in {b:?}");
            }
        }
    }

    #[test]
    fn tiny_ticks_are_scaled_and_say_by_how_much() {
        // Normal displacement of a few µm, in mm: these labels used to say -0.000.
        let t = axis_ticks([-0.0004, 0.0012]);
        assert_eq!(t.labels, ["-0.4", "0.4", "1.2"]);
        assert_eq!((t.exponent, t.factor().as_str()), (-3, "×10⁻³"));
        let t = axis_ticks([-0.00004, 0.0]);
        assert_eq!(t.labels, ["-40", "-20", "0"]);
        assert_eq!(t.factor(), "×10⁻⁶");
        assert_eq!(axis_ticks([0.0, 0.05]).exponent, 0);
        assert_eq!(scaled_title("mm", &axis_ticks([0.0, 0.002])), "mm ×10⁻³");
        assert_eq!(scaled_title("", &axis_ticks([0.0, 0.002])), "×10⁻³");
        assert_eq!(scaled_title("mm", &axis_ticks([0.0, 2.0])), "mm");
    }

    #[test]
    fn tick_labels_drop_shared_trailing_zeros() {
        assert_eq!(labels([0.0, 4.0]), ["0", "2", "4"]);
        assert_eq!(labels([0.0, 2.52]), ["0.0", "1.3", "2.5"]);
        assert_eq!(labels([0.0, 0.1]), ["0.00", "0.05", "0.10"]);
        assert_eq!(labels([0.0, 150.0]), ["0", "75", "150"]);
    }

    #[test]
    fn empty_or_flat_data_still_has_width() {
        let empty = Extent {
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        };
        assert_eq!(bounds(empty, 0.0), [-0.5, 0.5]);
        let flat = Extent { min: 0.0, max: 0.0 };
        assert_eq!(bounds(flat, 0.0), [-0.5, 0.5]);
    }
}
