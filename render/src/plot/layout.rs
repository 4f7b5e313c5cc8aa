//! Margins, axis ranges and ticks of a plot, and the data-to-pixel mapping they imply.
//! Vertical margins are fixed by the font, so the y ticks come first; their label widths
//! then fix the horizontal margins and hence the x ticks.

use serde::{Deserialize, Serialize};

use super::legend;
use super::ticks::{auto_range, decimals_for, next_step, snap, ticks_in};
use super::{LegendPlacement, Plot};
use crate::error::{Result, check_font, check_size};
use crate::frame::PixelRect;
use crate::text::{self, format_number};

/// One axis on screen: the data range, where its ends land in pixels, and its ticks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AxisMap {
    pub min: f64,
    pub max: f64,
    /// Pixel coordinate (x for the x axis, y for y axes) of `min` and of `max`.
    pub px_at_min: f64,
    pub px_at_max: f64,
    pub ticks: Vec<f64>,
    /// Digits after the point in tick labels.
    pub decimals: usize,
}

impl AxisMap {
    /// Continuous pixel coordinate of data value `v` (linear axis).
    pub fn to_px(&self, v: f64) -> f64 {
        self.px_at_min + (v - self.min) / (self.max - self.min) * (self.px_at_max - self.px_at_min)
    }

    pub(crate) fn label(&self, v: f64) -> String {
        format_number(v, self.decimals)
    }

    fn step(&self) -> f64 {
        match self.ticks.as_slice() {
            [a, b, ..] => b - a,
            _ => self.max - self.min,
        }
    }
}

/// Where everything of a plot goes, in pixels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlotLayout {
    pub font_px: f32,
    /// The data area (inside the axes box).
    pub area: PixelRect,
    pub x: AxisMap,
    /// One per `Plot::y_axes`.
    pub y: Vec<AxisMap>,
    /// x pixel of each y axis's spine: the box's left and right edges, then further right.
    pub y_spine_x: Vec<f32>,
    /// The legend box, inside the area or below the x label; `None` when hidden or empty.
    pub legend: Option<PixelRect>,
    /// Baseline of the x axis label and of the title, for the drawing code.
    pub(crate) x_label_y: f32,
    pub(crate) title_y: Option<f32>,
}

impl PlotLayout {
    /// The pixel of data point (x, y) on y axis `y_axis`, `None` for a missing axis.
    pub fn data_to_px(&self, y_axis: usize, x: f64, y: f64) -> Option<[f64; 2]> {
        Some([self.x.to_px(x), self.y.get(y_axis)?.to_px(y)])
    }
}

/// Fixed proportions of the font size.
pub(crate) struct Metrics {
    pub em: f32,
    pub pad: f32,
    pub tick_len: f32,
    pub gap: f32,
    pub text_h: f32,
    pub title_em: f32,
}

impl Metrics {
    pub fn new(em: f32) -> Metrics {
        let e = text::measure("0", em);
        Metrics {
            em,
            pad: (0.6 * em).round(),
            tick_len: (0.45 * em).round(),
            gap: (0.3 * em).round(),
            text_h: e.ascent + e.descent,
            title_em: 1.15 * em,
        }
    }
}

/// A font size that reads at column width (see frame::view::auto_font_px), a little larger
/// for plots, whose text is their point.
fn auto_font_px(width: u32, height: u32) -> f32 {
    (0.026 * (f64::from(width) * f64::from(height)).sqrt()).clamp(11.0, 96.0) as f32
}

impl Plot {
    /// Computes the layout for a `width` × `height` image.
    pub fn layout(&self, width: u32, height: u32) -> Result<PlotLayout> {
        check_size(width, height)?;
        let em = match self.font_px {
            Some(f) => check_font("font_px", f)?,
            None => auto_font_px(width, height),
        };
        let below = matches!(self.legend, LegendPlacement::Below);
        let mut layout = self.compute(width, height, em, below);
        if self.legend == LegendPlacement::Auto && legend::has_entries(self) {
            match legend::best_inside(self, &layout) {
                Some(rect) => layout.legend = Some(rect),
                None => layout = self.compute(width, height, em, true),
            }
        }
        Ok(layout)
    }

    /// The (min, max) of finite data on y axis `axis`, only points inside an explicit x range.
    fn y_extent(&self, axis: usize) -> Option<(f64, f64)> {
        let xr = self.x_axis.range;
        let pts = self
            .series
            .iter()
            .filter(|s| s.y_axis == axis || (axis == 0 && s.y_axis >= self.y_axes.len()))
            .flat_map(|s| &s.points)
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .filter(|p| xr.is_none_or(|[a, b]| p[0] >= a.min(b) && p[0] <= a.max(b)));
        extent(pts.map(|p| p[1]))
    }

    fn x_extent(&self) -> Option<(f64, f64)> {
        let pts = self.series.iter().flat_map(|s| &s.points);
        extent(
            pts.filter(|p| p[0].is_finite() && p[1].is_finite())
                .map(|p| p[0]),
        )
    }

    fn compute(&self, width: u32, height: u32, em: f32, legend_below: bool) -> PlotLayout {
        let m = Metrics::new(em);
        let (w, h) = (width as f32, height as f32);
        let has_title = self.title.as_deref().is_some_and(|t| !t.is_empty());
        let top = if has_title {
            m.pad + 1.4 * m.title_em + m.gap
        } else {
            m.pad + 0.5 * m.text_h
        };
        let legend_h = if legend_below {
            legend::below_height(self, w - 2.0 * m.pad, &m)
        } else {
            0.0
        };
        let x_label_h = if self.x_axis.label.is_empty() {
            0.0
        } else {
            m.text_h + 0.5 * m.em
        };
        let bottom = m.tick_len + m.gap + m.text_h + x_label_h + m.pad + legend_h;
        let area_h = (h - top - bottom).max(1.0);

        let y_target = ((area_h / (3.2 * em)).round() as usize).clamp(2, 8);
        let n_axes = self.y_axes.len().max(1);
        let y: Vec<AxisMap> = (0..n_axes)
            .map(|i| {
                let range = self.y_axes.get(i).and_then(|a| a.range);
                axis_map(
                    range,
                    self.y_extent(i),
                    0.04,
                    y_target,
                    (f64::from(top + area_h), f64::from(top)),
                )
            })
            .collect();
        let label_w = |a: &AxisMap| {
            a.ticks
                .iter()
                .map(|&v| text::measure(&a.label(v), em).width)
                .fold(0.0, f32::max)
        };
        let has_label = |i: usize| self.y_axes.get(i).is_some_and(|a| !a.label.is_empty());
        let axis_w = |i: usize| {
            m.tick_len
                + m.gap
                + label_w(&y[i])
                + if has_label(i) {
                    0.5 * em + m.text_h
                } else {
                    0.0
                }
        };
        let left = m.pad + axis_w(0);
        let right_axes: Vec<f32> = (1..n_axes).map(axis_w).collect();
        let axis_sep = 0.6 * em;
        let mut right = if right_axes.is_empty() {
            1.5 * em
        } else {
            right_axes.iter().sum::<f32>() + axis_sep * (right_axes.len() - 1) as f32 + m.pad
        };

        let markers = self.series.iter().any(|s| s.marker.is_some());
        let x_pad = if markers { 0.04 } else { 0.0 };
        let mut x;
        let mut area_w;
        loop {
            area_w = (w - left - right).max(1.0);
            let x_target = ((area_w / (6.5 * em)).round() as usize).clamp(2, 10);
            x = axis_map(
                self.x_axis.range,
                self.x_extent(),
                x_pad,
                x_target,
                (f64::from(left), f64::from(left + area_w)),
            );
            spread_labels(&mut x, self.x_axis.range, em);
            // The last x label is centred on the box edge: keep it inside the image.
            let last_half = x
                .ticks
                .last()
                .map_or(0.0, |&v| 0.5 * text::measure(&x.label(v), em).width);
            if right_axes.is_empty() && last_half + 0.3 * em > right {
                right = last_half + 0.3 * em;
                continue;
            }
            break;
        }

        let area = PixelRect {
            x: left,
            y: top,
            width: area_w,
            height: area_h,
        };
        let mut y_spine_x = vec![left];
        let mut at = left + area_w;
        for (i, aw) in right_axes.iter().enumerate() {
            y_spine_x.push(at);
            at += aw
                + if i + 1 < right_axes.len() {
                    axis_sep
                } else {
                    0.0
                };
        }
        let tick_label_bottom = top + area_h + m.tick_len + m.gap + m.text_h;
        let x_label_y = tick_label_bottom + 0.5 * em + text::measure("0", em).ascent;
        let title_y = has_title.then_some(m.pad + text::measure("0", m.title_em).ascent);
        let mut layout = PlotLayout {
            font_px: em,
            area,
            x,
            y,
            y_spine_x,
            legend: None,
            x_label_y,
            title_y,
        };
        layout.legend = match self.legend {
            _ if legend_below => legend::below_rect(self, &layout, (w, h), &m),
            LegendPlacement::Hidden | LegendPlacement::Auto | LegendPlacement::Below => None,
            corner => legend::corner_rect(self, &layout, corner),
        };
        layout
    }
}

/// Min and max of the values, `None` if there are none.
fn extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((a, b)) => Some((a.min(v), b.max(v))),
    })
}

/// An axis from an explicit range (used as given, ticks inside it) or from the data.
fn axis_map(
    range: Option<[f64; 2]>,
    data: Option<(f64, f64)>,
    pad: f64,
    target: usize,
    px: (f64, f64),
) -> AxisMap {
    let explicit = range.filter(|[a, b]| a.is_finite() && b.is_finite() && a != b);
    let (min, max, step) = match explicit {
        Some([a, b]) => {
            let (lo, hi) = (a.min(b), a.max(b));
            (
                lo,
                hi,
                super::ticks::nice_step((hi - lo) / target.max(1) as f64),
            )
        }
        None => auto_range(data, pad, target),
    };
    AxisMap {
        min,
        max,
        px_at_min: px.0,
        px_at_max: px.1,
        ticks: ticks_in(min, max, step),
        decimals: decimals_for(step),
    }
}

/// Widens the x tick step until neighbouring labels are at least one em apart.
fn spread_labels(x: &mut AxisMap, explicit: Option<[f64; 2]>, em: f32) {
    for _ in 0..12 {
        let step = x.step();
        let step_px = (x.to_px(step) - x.to_px(0.0)).abs() as f32;
        let widest = x
            .ticks
            .iter()
            .map(|&v| text::measure(&x.label(v), em).width)
            .fold(0.0, f32::max);
        if step_px >= widest + em || x.ticks.len() <= 2 {
            return;
        }
        let step = next_step(step);
        if explicit.is_none() {
            let (lo, hi, _) = snap(x.min, x.max, step);
            x.min = lo;
            x.max = hi;
        }
        x.ticks = ticks_in(x.min, x.max, step);
        x.decimals = decimals_for(step);
    }
}

#[cfg(test)]
mod tests {
    use super::super::Series;
    use super::*;

    #[test]
    fn data_maps_inside_the_area_and_axes_point_the_right_way() {
        let plot = Plot::new("u (mm)", "τ (MPa)")
            .with_series(Series::line("a", vec![[0.0, 0.0], [10.0, 2.0]]));
        let l = plot.layout(800, 600).unwrap();
        let [x0, y0] = l.data_to_px(0, 0.0, 0.0).unwrap();
        let [x1, y1] = l.data_to_px(0, 10.0, 2.0).unwrap();
        assert!(x1 > x0 && y1 < y0, "x grows right, y grows up");
        assert!(l.area.contains(x0 as f32, y0 as f32) && l.area.contains(x1 as f32, y1 as f32));
        assert_eq!(l.x.min, 0.0);
        assert_eq!(l.y[0].min, 0.0);
        assert!(l.data_to_px(3, 0.0, 0.0).is_none());
    }

    #[test]
    fn x_tick_labels_do_not_overlap_on_a_narrow_plot() {
        let plot =
            Plot::new("x", "y").with_series(Series::line("a", vec![[0.0, 0.0], [12345.0, 1.0]]));
        let l = plot.layout(300, 300).unwrap();
        let widest =
            l.x.ticks
                .iter()
                .map(|&v| text::measure(&l.x.label(v), l.font_px).width)
                .fold(0.0, f32::max);
        let step_px = (l.x.to_px(l.x.ticks[1]) - l.x.to_px(l.x.ticks[0])) as f32;
        assert!(step_px >= widest, "{step_px} < {widest}");
    }

    #[test]
    fn explicit_ranges_are_kept_exactly() {
        let plot = Plot::new("x", "y").x_range(0.0, 7.0).y_range(0, -1.0, 3.0);
        let l = plot.layout(640, 480).unwrap();
        assert_eq!((l.x.min, l.x.max), (0.0, 7.0));
        assert_eq!((l.y[0].min, l.y[0].max), (-1.0, 3.0));
    }
}
