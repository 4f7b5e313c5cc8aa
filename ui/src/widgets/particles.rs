//! The live particle picture on a braille canvas, cracks painted over the blocks.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Canvas, Points};
use ratatui::widgets::{Block, Paragraph, Widget};

use crate::run_view::ParticleLayers;

/// Colours of the picture (docs/model.md, "Study findings and figures"; Fig. 5: red
/// tensile cracks, blue shear cracks).
pub const UPPER_BLOCK: Color = Color::Yellow;
pub const LOWER_BLOCK: Color = Color::Gray;
pub const TENSILE_CRACK: Color = Color::Red;
pub const SHEAR_CRACK: Color = Color::LightBlue;

pub struct ParticleCanvas<'a> {
    pub layers: Option<&'a ParticleLayers>,
    /// The run is going, so a missing picture is still to come.
    pub live: bool,
}

/// Widens one of the ranges so a millimetre is as long across as up. A braille cell holds
/// 2 × 4 dots and is about twice as tall as wide, so dots are roughly square.
pub fn fit_aspect(x: [f64; 2], y: [f64; 2], cols: u16, rows: u16) -> ([f64; 2], [f64; 2]) {
    let (w, h) = (x[1] - x[0], y[1] - y[0]);
    if cols == 0 || rows == 0 || w <= 0.0 || h <= 0.0 {
        return (x, y);
    }
    let dots_x = 2.0 * cols as f64;
    let dots_y = 4.0 * rows as f64;
    let mm_per_dot = (w / dots_x).max(h / dots_y);
    let (cx, cy) = ((x[0] + x[1]) / 2.0, (y[0] + y[1]) / 2.0);
    let (half_w, half_h) = (mm_per_dot * dots_x / 2.0, mm_per_dot * dots_y / 2.0);
    ([cx - half_w, cx + half_w], [cy - half_h, cy + half_h])
}

impl Widget for ParticleCanvas<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let block = Block::bordered().title(Line::from(vec![
            Span::raw(" particles  "),
            Span::styled("tensile", Style::default().fg(TENSILE_CRACK)),
            Span::raw(" "),
            Span::styled("shear", Style::default().fg(SHEAR_CRACK)),
            Span::raw(" "),
        ]));
        let Some(layers) = self.layers else {
            let why = if self.live {
                "waiting for the first picture from the engine"
            } else {
                "no picture of this run"
            };
            Paragraph::new(why)
                .style(Style::default().fg(Color::DarkGray))
                .block(block)
                .render(area, buf);
            return;
        };
        let inner = block.inner(area);
        let (x, y) = fit_aspect(
            layers.x_range_mm,
            layers.y_range_mm,
            inner.width,
            inner.height,
        );
        Canvas::default()
            .block(block)
            .marker(Marker::Braille)
            .x_bounds(x)
            .y_bounds(y)
            .paint(|ctx| {
                ctx.draw(&Points::new(&layers.lower, LOWER_BLOCK));
                ctx.draw(&Points::new(&layers.upper, UPPER_BLOCK));
                // A new layer per crack class so a crack is never hidden by a particle dot
                // that shares its braille cell.
                ctx.layer();
                ctx.draw(&Points::new(&layers.shear, SHEAR_CRACK));
                ctx.layer();
                ctx.draw(&Points::new(&layers.tensile, TENSILE_CRACK));
            })
            .render(area, buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wide_picture_in_a_square_area_is_padded_vertically() {
        // 100 × 10 mm in 40 × 10 cells (80 × 40 dots): 1.25 mm per dot, 50 mm tall.
        let (x, y) = fit_aspect([0.0, 100.0], [0.0, 10.0], 40, 10);
        assert_eq!(x, [0.0, 100.0]);
        assert!((y[1] - y[0] - 50.0).abs() < 1e-9);
        assert!((y[0] + y[1] - 10.0).abs() < 1e-9, "stays centred");
    }
}
