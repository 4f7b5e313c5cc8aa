//! Drawing a plot on a surface (the raster or the SVG writer): a few long paths with joins
//! and dashes, the series clipped to the data area; text through the surface.

use super::layout::PlotLayout;
use super::marks::{clipped_runs, draw_marker_set, line_width_px, marker_size_px, stroke_polyline};
use super::{LegendPlacement, Plot, Series, legend};
use crate::color::{Color, series_color};
use crate::error::Result;
use crate::image::Image;
use crate::raster::{Canvas, Raster};
use crate::surface::{Cap, Shape, StrokeStyle, Surface, TextStyle};
use crate::svg::SvgWriter;
use crate::text::{self, HAlign, VAlign};

impl Plot {
    /// Renders the plot into a `width` × `height` image on white.
    pub fn render(&self, width: u32, height: u32) -> Result<Image> {
        let layout = self.layout(width, height)?;
        let mut canvas = Canvas::new(width, height, Color::WHITE)?;
        self.draw_into(&layout, &mut Raster::new(&mut canvas));
        Ok(canvas.into_image())
    }

    pub fn render_png(&self, width: u32, height: u32) -> Result<Vec<u8>> {
        self.render(width, height)?.to_png()
    }

    /// The plot as an SVG document of `width` × `height` pixels: the same layout, colours
    /// and line styles as [`Plot::render`], with text as `<text>` so that it stays text in a
    /// journal's or LaTeX's hands. Same input, same bytes.
    pub fn render_svg(&self, width: u32, height: u32) -> Result<String> {
        let layout = self.layout(width, height)?;
        let mut svg = SvgWriter::new(width, height, Color::WHITE);
        self.draw_into(&layout, &mut svg);
        Ok(svg.finish())
    }

    /// The y axis a series is drawn against (axis 0 if its index names no axis).
    pub(super) fn axis_of(&self, s: &Series) -> usize {
        if s.y_axis < self.y_axes.len() {
            s.y_axis
        } else {
            0
        }
    }

    /// Draws the plot laid out as `layout` (the surface's size) on `surface`.
    pub(crate) fn draw_into(&self, layout: &PlotLayout, surface: &mut dyn Surface) {
        let pt = layout.font_px / 10.0;
        let area = layout.area;
        if self.grid {
            draw_grid(layout, surface, pt);
        }
        surface.clip(Some(area));
        for (i, s) in self.series.iter().enumerate() {
            surface.begin_group("series", &s.label);
            self.draw_series(i, s, layout, surface, pt);
            surface.end_group();
        }
        surface.clip(None);
        draw_axes(self, layout, surface, pt);
        let boxed = !matches!(self.legend, LegendPlacement::Below)
            && layout.legend.is_some_and(|r| r.bottom() <= area.bottom());
        legend::draw(self, layout, surface, boxed);
    }

    fn draw_series(
        &self,
        i: usize,
        s: &Series,
        layout: &PlotLayout,
        surface: &mut dyn Surface,
        pt: f32,
    ) {
        let color = series_color_of(self, i);
        let axis = self.axis_of(s);
        let px: Vec<Option<[f64; 2]>> = s
            .points
            .iter()
            .map(|p| {
                let q = layout.data_to_px(axis, p[0], p[1])?;
                (q[0].is_finite() && q[1].is_finite()).then_some(q)
            })
            .collect();
        if let Some(line) = s.line {
            let margin = f64::from(4.0 * line_width_px(line, pt).unwrap_or(1.0) + 2.0);
            let runs = clipped_runs(&px, layout.area, margin);
            stroke_polyline(surface, &runs, color, line, pt);
        }
        if let Some(marker) = s.marker {
            let r = f64::from(marker_size_px(marker, pt).unwrap_or(2.0));
            let a = layout.area;
            let near = |q: &[f64; 2]| {
                q[0] >= f64::from(a.x) - r
                    && q[0] <= f64::from(a.right()) + r
                    && q[1] >= f64::from(a.y) - r
                    && q[1] <= f64::from(a.bottom()) + r
            };
            let pts: Vec<(f32, f32)> = px
                .iter()
                .flatten()
                .filter(|q| near(q))
                .map(|q| (q[0] as f32, q[1] as f32))
                .collect();
            draw_marker_set(surface, &pts, color, marker, pt);
        }
    }
}

/// The colour series `i` is drawn in.
pub(super) fn series_color_of(plot: &Plot, i: usize) -> Color {
    plot.series
        .get(i)
        .and_then(|s| s.color)
        .unwrap_or_else(|| series_color(i))
}

/// A straight line between two pixel positions.
type PxLine = ((f32, f32), (f32, f32));

fn stroke_lines(surface: &mut dyn Surface, lines: &[PxLine], color: Color, width: f32) {
    let style = StrokeStyle::new(width).cap(Cap::Square);
    surface.stroke(&Shape::lines(lines), color, &style);
}

fn draw_grid(layout: &PlotLayout, surface: &mut dyn Surface, pt: f32) {
    let a = layout.area;
    let inside_x = |v: f64| v > f64::from(a.x) + 1.0 && v < f64::from(a.right()) - 1.0;
    let inside_y = |v: f64| v > f64::from(a.y) + 1.0 && v < f64::from(a.bottom()) - 1.0;
    let mut lines = Vec::new();
    for &t in &layout.x.ticks {
        let x = layout.x.to_px(t);
        if inside_x(x) {
            lines.push(((x as f32, a.y), (x as f32, a.bottom())));
        }
    }
    if let Some(y0) = layout.y.first() {
        for &t in &y0.ticks {
            let y = y0.to_px(t);
            if inside_y(y) {
                lines.push(((a.x, y as f32), (a.right(), y as f32)));
            }
        }
    }
    let style = StrokeStyle::new((0.5 * pt).max(1.0));
    surface.stroke(&Shape::lines(&lines), Color::LIGHT_GREY, &style);
}

fn draw_axes(plot: &Plot, layout: &PlotLayout, surface: &mut dyn Surface, pt: f32) {
    let a = layout.area;
    let em = layout.font_px;
    let width = (0.8 * pt).max(1.0);
    let tick_len = (0.45 * em).round();
    let gap = (0.3 * em).round();
    let m = text::measure("0", em);
    let text_h = m.ascent + m.descent;

    // The box: the x axis and the first two y axes.
    surface.stroke(&Shape::rect(a), Color::INK, &StrokeStyle::new(width));

    // x ticks and labels.
    let xt: Vec<_> = layout
        .x
        .ticks
        .iter()
        .map(|&t| (t, layout.x.to_px(t) as f32))
        .collect();
    let ticks: Vec<_> = xt
        .iter()
        .map(|&(_, x)| ((x, a.bottom()), (x, a.bottom() + tick_len)))
        .collect();
    stroke_lines(surface, &ticks, Color::INK, width);
    for &(t, x) in &xt {
        let at = (x, a.bottom() + tick_len + gap);
        let style = TextStyle::new(em, Color::INK, HAlign::Center, VAlign::Top);
        surface.text(&layout.x.label(t), at, style);
    }
    if !plot.x_axis.label.is_empty() {
        let at = (a.x + 0.5 * a.width, layout.x_label_y);
        let color = plot.x_axis.color.unwrap_or(Color::INK);
        let style = TextStyle::new(em, color, HAlign::Center, VAlign::Baseline);
        surface.text(&plot.x_axis.label, at, style);
    }

    // y axes: the left one, then the right ones outward.
    for (i, map) in layout.y.iter().enumerate() {
        let axis = plot.y_axes.get(i);
        let color = axis.and_then(|ax| ax.color).unwrap_or(Color::INK);
        let spine = layout.y_spine_x.get(i).copied().unwrap_or(a.x);
        let dir = if i == 0 { -1.0 } else { 1.0 };
        if i >= 2 {
            stroke_lines(
                surface,
                &[((spine, a.y), (spine, a.bottom()))],
                color,
                width,
            );
        }
        let tick_color = if i >= 1 { color } else { Color::INK };
        let yt: Vec<_> = map
            .ticks
            .iter()
            .map(|&t| (t, map.to_px(t) as f32))
            .collect();
        let ticks: Vec<_> = yt
            .iter()
            .map(|&(_, y)| ((spine, y), (spine + dir * tick_len, y)))
            .collect();
        stroke_lines(surface, &ticks, tick_color, width);
        let h = if i == 0 { HAlign::Right } else { HAlign::Left };
        let mut widest = 0.0f32;
        for &(t, y) in &yt {
            let label = map.label(t);
            widest = widest.max(text::measure(&label, em).width);
            let at = (spine + dir * (tick_len + gap), y);
            surface.text(&label, at, TextStyle::new(em, color, h, VAlign::Middle));
        }
        if let Some(ax) = axis.filter(|ax| !ax.label.is_empty()) {
            let x = spine + dir * (tick_len + gap + widest + 0.5 * em);
            let x = if i == 0 { x - text_h } else { x };
            let at = (x, a.y + 0.5 * a.height);
            let style = TextStyle::new(em, color, HAlign::Center, VAlign::Top).vertical();
            surface.text(&ax.label, at, style);
        }
    }

    if let (Some(title), Some(y)) = (plot.title.as_deref(), layout.title_y) {
        let at = (a.x + 0.5 * a.width, y);
        let style = TextStyle::new(1.15 * em, Color::INK, HAlign::Center, VAlign::Baseline);
        surface.text(title, at, style);
    }
}
