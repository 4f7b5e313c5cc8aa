//! Rasterising a plot with tiny-skia: a few long anti-aliased paths with joins and dashes,
//! clipped to the data area by a mask; text through `text`.

use tiny_skia::{FillRule, LineCap, Mask, Paint, PathBuilder, Pixmap, Stroke, Transform};

use super::layout::PlotLayout;
use super::marks::{clipped_runs, draw_marker_set, line_width_px, marker_size_px, stroke_polyline};
use super::{LegendPlacement, Plot, Series, legend};
use crate::color::{Color, series_color};
use crate::error::Result;
use crate::frame::PixelRect;
use crate::image::Image;
use crate::raster::Canvas;
use crate::text::{self, HAlign, VAlign};

impl Plot {
    /// Renders the plot into a `width` × `height` image on white.
    pub fn render(&self, width: u32, height: u32) -> Result<Image> {
        let layout = self.layout(width, height)?;
        let mut canvas = Canvas::new(width, height, Color::WHITE)?;
        self.draw_into(&layout, &mut canvas);
        Ok(canvas.into_image())
    }

    pub fn render_png(&self, width: u32, height: u32) -> Result<Vec<u8>> {
        self.render(width, height)?.to_png()
    }

    /// The y axis a series is drawn against (axis 0 if its index names no axis).
    pub(super) fn axis_of(&self, s: &Series) -> usize {
        if s.y_axis < self.y_axes.len() {
            s.y_axis
        } else {
            0
        }
    }

    fn draw_into(&self, layout: &PlotLayout, canvas: &mut Canvas) {
        let pt = layout.font_px / 10.0;
        let area = layout.area;
        let mask = area_mask(canvas.width(), canvas.height(), area);
        if self.grid {
            draw_grid(layout, &mut canvas.pixmap, pt);
        }
        for (i, s) in self.series.iter().enumerate() {
            self.draw_series(i, s, layout, &mut canvas.pixmap, pt, mask.as_ref());
        }
        draw_axes(self, layout, canvas, pt);
        let boxed = !matches!(self.legend, LegendPlacement::Below)
            && layout.legend.is_some_and(|r| r.bottom() <= area.bottom());
        legend::draw(self, layout, canvas, boxed);
    }

    fn draw_series(
        &self,
        i: usize,
        s: &Series,
        layout: &PlotLayout,
        pixmap: &mut Pixmap,
        pt: f32,
        mask: Option<&Mask>,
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
            stroke_polyline(pixmap, &runs, color, line, pt, mask);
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
            draw_marker_set(pixmap, &pts, color, marker, pt, mask);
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

pub(super) fn paint(color: Color) -> Paint<'static> {
    let mut p = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    p.set_color(color.to_skia());
    p
}

fn area_mask(width: u32, height: u32, area: PixelRect) -> Option<Mask> {
    let mut mask = Mask::new(width, height)?;
    let rect = tiny_skia::Rect::from_xywh(area.x, area.y, area.width, area.height)?;
    mask.fill_path(
        &PathBuilder::from_rect(rect),
        FillRule::Winding,
        false,
        Transform::identity(),
    );
    Some(mask)
}

/// A straight line between two pixel positions.
type PxLine = ((f32, f32), (f32, f32));

fn stroke_lines(pixmap: &mut Pixmap, lines: &[PxLine], color: Color, width: f32) {
    let mut pb = PathBuilder::new();
    for &((x0, y0), (x1, y1)) in lines {
        pb.move_to(x0, y0);
        pb.line_to(x1, y1);
    }
    if let Some(path) = pb.finish() {
        let stroke = Stroke {
            width,
            line_cap: LineCap::Square,
            ..Stroke::default()
        };
        pixmap.stroke_path(&path, &paint(color), &stroke, Transform::identity(), None);
    }
}

fn draw_grid(layout: &PlotLayout, pixmap: &mut Pixmap, pt: f32) {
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
    let mut pb = PathBuilder::new();
    for &((x0, y0), (x1, y1)) in &lines {
        pb.move_to(x0, y0);
        pb.line_to(x1, y1);
    }
    if let Some(path) = pb.finish() {
        let stroke = Stroke {
            width: (0.5 * pt).max(1.0),
            ..Stroke::default()
        };
        pixmap.stroke_path(
            &path,
            &paint(Color::LIGHT_GREY),
            &stroke,
            Transform::identity(),
            None,
        );
    }
}

fn draw_axes(plot: &Plot, layout: &PlotLayout, canvas: &mut Canvas, pt: f32) {
    let a = layout.area;
    let em = layout.font_px;
    let width = (0.8 * pt).max(1.0);
    let tick_len = (0.45 * em).round();
    let gap = (0.3 * em).round();
    let m = text::measure("0", em);
    let text_h = m.ascent + m.descent;

    // The box: the x axis and the first two y axes.
    if let Some(rect) = tiny_skia::Rect::from_xywh(a.x, a.y, a.width, a.height) {
        let stroke = Stroke {
            width,
            ..Stroke::default()
        };
        let path = PathBuilder::from_rect(rect);
        canvas.pixmap.stroke_path(
            &path,
            &paint(Color::INK),
            &stroke,
            Transform::identity(),
            None,
        );
    }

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
    stroke_lines(&mut canvas.pixmap, &ticks, Color::INK, width);
    for &(t, x) in &xt {
        let at = (x, a.bottom() + tick_len + gap);
        text::draw_text(
            canvas,
            &layout.x.label(t),
            at,
            em,
            Color::INK,
            HAlign::Center,
            VAlign::Top,
            false,
        );
    }
    if !plot.x_axis.label.is_empty() {
        let at = (a.x + 0.5 * a.width, layout.x_label_y);
        let color = plot.x_axis.color.unwrap_or(Color::INK);
        text::draw_text(
            canvas,
            &plot.x_axis.label,
            at,
            em,
            color,
            HAlign::Center,
            VAlign::Baseline,
            false,
        );
    }

    // y axes: the left one, then the right ones outward.
    for (i, map) in layout.y.iter().enumerate() {
        let axis = plot.y_axes.get(i);
        let color = axis.and_then(|ax| ax.color).unwrap_or(Color::INK);
        let spine = layout.y_spine_x.get(i).copied().unwrap_or(a.x);
        let dir = if i == 0 { -1.0 } else { 1.0 };
        if i >= 2 {
            stroke_lines(
                &mut canvas.pixmap,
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
        stroke_lines(&mut canvas.pixmap, &ticks, tick_color, width);
        let h = if i == 0 { HAlign::Right } else { HAlign::Left };
        let mut widest = 0.0f32;
        for &(t, y) in &yt {
            let label = map.label(t);
            widest = widest.max(text::measure(&label, em).width);
            let at = (spine + dir * (tick_len + gap), y);
            text::draw_text(canvas, &label, at, em, color, h, VAlign::Middle, false);
        }
        if let Some(ax) = axis.filter(|ax| !ax.label.is_empty()) {
            let x = spine + dir * (tick_len + gap + widest + 0.5 * em);
            let x = if i == 0 { x - text_h } else { x };
            let at = (x, a.y + 0.5 * a.height);
            text::draw_text(
                canvas,
                &ax.label,
                at,
                em,
                color,
                HAlign::Center,
                VAlign::Top,
                true,
            );
        }
    }

    if let (Some(title), Some(y)) = (plot.title.as_deref(), layout.title_y) {
        let at = (a.x + 0.5 * a.width, y);
        text::draw_text(
            canvas,
            title,
            at,
            1.15 * em,
            Color::INK,
            HAlign::Center,
            VAlign::Baseline,
            false,
        );
    }
}
