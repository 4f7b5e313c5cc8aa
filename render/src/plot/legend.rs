//! The plot legend: a box of (sample, label) rows placed in the data area's emptiest corner,
//! or a strip of entries below the x axis label when every corner would hide data.

use super::draw::series_color_of;
use super::layout::{Metrics, PlotLayout};
use super::marks::{draw_marker_set, stroke_polyline};
use super::{LegendPlacement, Plot};
use crate::color::Color;
use crate::frame::PixelRect;
use crate::surface::{Shape, StrokeStyle, Surface, TextStyle};
use crate::text::{self, HAlign, VAlign};

/// Legend sizes, relative to the plot font.
struct Sizes {
    em: f32,
    row_h: f32,
    sample_w: f32,
    inner: f32,
    label_gap: f32,
}

impl Sizes {
    fn new(font_px: f32) -> Sizes {
        let em = 0.9 * font_px;
        Sizes {
            em,
            row_h: (1.45 * em).round(),
            sample_w: 2.4 * em,
            inner: 0.5 * em,
            label_gap: 0.5 * em,
        }
    }
}

/// Indices of series that appear in the legend.
fn entries(plot: &Plot) -> Vec<usize> {
    (0..plot.series.len())
        .filter(|&i| !plot.series[i].label.is_empty())
        .collect()
}

pub(super) fn has_entries(plot: &Plot) -> bool {
    !entries(plot).is_empty()
}

fn box_size(plot: &Plot, s: &Sizes) -> (f32, f32) {
    let idx = entries(plot);
    let label_w = idx
        .iter()
        .map(|&i| text::measure(&plot.series[i].label, s.em).width)
        .fold(0.0, f32::max);
    let w = 2.0 * s.inner + s.sample_w + s.label_gap + label_w;
    let h = 2.0 * s.inner + idx.len() as f32 * s.row_h;
    (w.ceil(), h.ceil())
}

/// The legend box in one inside corner of the data area.
pub(super) fn corner_rect(
    plot: &Plot,
    layout: &PlotLayout,
    corner: LegendPlacement,
) -> Option<PixelRect> {
    if !has_entries(plot) {
        return None;
    }
    let s = Sizes::new(layout.font_px);
    let (w, h) = box_size(plot, &s);
    let a = layout.area;
    let inset = (0.6 * layout.font_px).round();
    let left = a.x + inset;
    let right = a.right() - inset - w;
    let top = a.y + inset;
    let bottom = a.bottom() - inset - h;
    let (x, y) = match corner {
        LegendPlacement::TopLeft => (left, top),
        LegendPlacement::BottomLeft => (left, bottom),
        LegendPlacement::BottomRight => (right, bottom),
        _ => (right, top),
    };
    Some(PixelRect {
        x: x.round(),
        y: y.round(),
        width: w,
        height: h,
    })
}

/// The inside corner covering no data (top right, top left, bottom right, bottom left, in
/// that order of preference), `None` if each corner covers some or the box does not fit.
pub(super) fn best_inside(plot: &Plot, layout: &PlotLayout) -> Option<PixelRect> {
    let corners = [
        LegendPlacement::TopRight,
        LegendPlacement::TopLeft,
        LegendPlacement::BottomRight,
        LegendPlacement::BottomLeft,
    ];
    for corner in corners {
        let rect = corner_rect(plot, layout, corner)?;
        let fits = rect.x >= layout.area.x && rect.right() <= layout.area.right();
        let fits = fits && rect.y >= layout.area.y && rect.bottom() <= layout.area.bottom();
        if fits && !covers_data(plot, layout, rect) {
            return Some(rect);
        }
    }
    None
}

/// Whether any drawn line or marker passes through `rect` (grown by a margin), sampled
/// every two pixels along each line.
fn covers_data(plot: &Plot, layout: &PlotLayout, rect: PixelRect) -> bool {
    let margin = 0.4 * layout.font_px;
    let r = PixelRect {
        x: rect.x - margin,
        y: rect.y - margin,
        width: rect.width + 2.0 * margin,
        height: rect.height + 2.0 * margin,
    };
    let inside = |p: [f64; 2]| r.contains(p[0] as f32, p[1] as f32);
    for s in &plot.series {
        let axis = plot.axis_of(s);
        let px: Vec<Option<[f64; 2]>> = s
            .points
            .iter()
            .map(|p| {
                let q = layout.data_to_px(axis, p[0], p[1])?;
                (q[0].is_finite() && q[1].is_finite()).then_some(q)
            })
            .collect();
        if s.marker.is_some() && px.iter().flatten().any(|&q| inside(q)) {
            return true;
        }
        if s.line.is_some() {
            for pair in px.windows(2) {
                let (Some(a), Some(b)) = (pair[0], pair[1]) else {
                    continue;
                };
                let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
                let n = ((len / 2.0).ceil() as usize).clamp(1, 100_000);
                for k in 0..=n {
                    let t = k as f64 / n as f64;
                    if inside([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]) {
                        return true;
                    }
                }
            }
        }
    }
    false
}

/// Entry positions of the strip below the plot, as a grid of as few rows as fit in
/// `avail_w` (columns as wide as their widest entry, filled row by row): (row, x offset) of
/// each entry and the width of each row.
fn below_places(plot: &Plot, avail_w: f32, s: &Sizes) -> (Vec<(usize, f32)>, Vec<f32>) {
    let spacing = 1.5 * s.em;
    let widths: Vec<f32> = entries(plot)
        .into_iter()
        .map(|i| s.sample_w + s.label_gap + text::measure(&plot.series[i].label, s.em).width)
        .collect();
    let n = widths.len().max(1);
    let grid = |rows: usize| {
        let cols = n.div_ceil(rows);
        let mut col_w = vec![0.0f32; cols];
        for (k, w) in widths.iter().enumerate() {
            col_w[k % cols] = col_w[k % cols].max(*w);
        }
        let total = col_w.iter().sum::<f32>() + spacing * (cols - 1) as f32;
        (cols, col_w, total)
    };
    let rows = (1..=n).find(|&r| grid(r).2 <= avail_w).unwrap_or(n);
    let (cols, col_w, total) = grid(rows);
    let col_x: Vec<f32> = col_w
        .iter()
        .scan(0.0, |x, w| {
            let at = *x;
            *x += w + spacing;
            Some(at)
        })
        .collect();
    let places = (0..widths.len())
        .map(|k| (k / cols, col_x[k % cols]))
        .collect();
    (places, vec![total; n.div_ceil(cols)])
}

pub(super) fn below_height(plot: &Plot, avail_w: f32, m: &Metrics) -> f32 {
    if !has_entries(plot) {
        return 0.0;
    }
    let s = Sizes::new(m.em);
    let (_, rows) = below_places(plot, avail_w, &s);
    rows.len() as f32 * s.row_h + 0.6 * m.em
}

pub(super) fn below_rect(
    plot: &Plot,
    layout: &PlotLayout,
    (width, height): (f32, f32),
    m: &Metrics,
) -> Option<PixelRect> {
    if !has_entries(plot) {
        return None;
    }
    let s = Sizes::new(m.em);
    let (_, rows) = below_places(plot, width - 2.0 * m.pad, &s);
    let h = rows.len() as f32 * s.row_h;
    let w = rows.iter().copied().fold(0.0, f32::max).ceil();
    let centred = layout.area.x + 0.5 * (layout.area.width - w);
    Some(PixelRect {
        x: centred.min(width - m.pad - w).max(m.pad).round(),
        y: (height - m.pad - h).round(),
        width: w,
        height: h,
    })
}

/// Draws the legend into its rectangle.
pub(super) fn draw(plot: &Plot, layout: &PlotLayout, surface: &mut dyn Surface, boxed: bool) {
    let Some(rect) = layout.legend else {
        return;
    };
    let s = Sizes::new(layout.font_px);
    let pt = layout.font_px / 10.0;
    surface.begin_group("legend", "");
    let (origin, places) = if boxed {
        fill_and_frame(surface, rect, pt);
        let places = (0..entries(plot).len())
            .map(|k| (k, 0.0))
            .collect::<Vec<_>>();
        ((rect.x + s.inner, rect.y + s.inner), places)
    } else {
        let avail = surface.width() as f32 - 2.0 * Metrics::new(layout.font_px).pad;
        let (places, _) = below_places(plot, avail, &s);
        ((rect.x, rect.y), places)
    };
    for (i, (row, dx)) in entries(plot).into_iter().zip(places) {
        let series = &plot.series[i];
        let color = series_color_of(plot, i);
        let y = origin.1 + (row as f32 + 0.5) * s.row_h;
        let x0 = origin.0 + dx;
        if let Some(line) = series.line {
            let pts = [vec![(x0, y), (x0 + s.sample_w, y)]];
            stroke_polyline(surface, &pts, color, line, pt);
        }
        if let Some(marker) = series.marker {
            draw_marker_set(surface, &[(x0 + 0.5 * s.sample_w, y)], color, marker, pt);
        }
        let at = (x0 + s.sample_w + s.label_gap, y);
        let style = TextStyle::new(s.em, Color::INK, HAlign::Left, VAlign::Middle);
        surface.text(&series.label, at, style);
    }
    surface.end_group();
}

/// A nearly opaque white box with a thin grey frame: grid lines fade behind it, and it
/// reads as a legend rather than as data.
fn fill_and_frame(surface: &mut dyn Surface, rect: PixelRect, pt: f32) {
    let shape = Shape::rect(rect);
    surface.fill(&shape, Color::WHITE.with_alpha(235));
    let style = StrokeStyle::new((0.6 * pt).max(1.0));
    surface.stroke(&shape, Color::rgb(190, 190, 190), &style);
}
