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

fn labels(b: [f64; 2]) -> Vec<Span<'static>> {
    let mid = (b[0] + b[1]) / 2.0;
    [b[0], mid, b[1]]
        .into_iter()
        .map(|v| Span::raw(short_number(v)))
        .collect()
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
        Chart::new(vec![dataset])
            .block(Block::bordered().title(format!(" {} ", self.title)))
            .x_axis(
                Axis::default()
                    .title(self.x_title.to_string())
                    .style(axis_style)
                    .bounds(x)
                    .labels(labels(x)),
            )
            .y_axis(
                Axis::default()
                    .title(self.y_title.to_string())
                    .style(axis_style)
                    .bounds(y)
                    .labels(labels(y)),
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
