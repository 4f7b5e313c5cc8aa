//! Where things go in a frame image: title band, model area, footer (scale bar and legend),
//! and the world-to-pixel mapping of the model area. Exposed so tests and callers can find
//! the pixel a world point lands on.

use serde::{Deserialize, Serialize};

use super::{ModelFrame, PointMm, decor};
use crate::error::{Result, check_font, check_size};
use crate::raster::Clip;

/// A world rectangle in millimetres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ViewWindow {
    pub x_min_mm: f64,
    pub y_min_mm: f64,
    pub x_max_mm: f64,
    pub y_max_mm: f64,
}

impl ViewWindow {
    pub fn new(x_min_mm: f64, y_min_mm: f64, x_max_mm: f64, y_max_mm: f64) -> ViewWindow {
        ViewWindow {
            x_min_mm,
            y_min_mm,
            x_max_mm,
            y_max_mm,
        }
    }

    fn width(&self) -> f64 {
        self.x_max_mm - self.x_min_mm
    }

    fn height(&self) -> f64 {
        self.y_max_mm - self.y_min_mm
    }

    /// Finite with positive extent (anything else falls back to fitting the content).
    fn is_usable(&self) -> bool {
        let all = [self.x_min_mm, self.y_min_mm, self.x_max_mm, self.y_max_mm];
        all.iter().all(|v| v.is_finite()) && self.width() > 0.0 && self.height() > 0.0
    }
}

/// A rectangle in image pixels (y down), top-left corner plus size.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PixelRect {
    pub x: f32,
    pub y: f32,
    pub width: f32,
    pub height: f32,
}

impl PixelRect {
    pub fn right(&self) -> f32 {
        self.x + self.width
    }

    pub fn bottom(&self) -> f32 {
        self.y + self.height
    }

    pub fn contains(&self, x: f32, y: f32) -> bool {
        x >= self.x && x <= self.right() && y >= self.y && y <= self.bottom()
    }

    /// The pixels whose centres lie inside, as a clip rectangle.
    pub(crate) fn clip(&self) -> Clip {
        Clip {
            x0: (self.x - 0.5).ceil().max(0.0) as i32,
            y0: (self.y - 0.5).ceil().max(0.0) as i32,
            x1: (self.right() + 0.5).floor().max(0.0) as i32,
            y1: (self.bottom() + 0.5).floor().max(0.0) as i32,
        }
    }
}

/// World millimetres (y up) to image pixels (y down): uniform scale, so shapes keep their
/// aspect ratio.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WorldToPixel {
    pub px_per_mm: f64,
    /// Pixel position of the world origin.
    pub origin_px: [f64; 2],
}

impl WorldToPixel {
    /// Continuous pixel coordinates; the pixel containing the point is their floor.
    pub fn to_px(self, p: PointMm) -> [f64; 2] {
        [
            self.origin_px[0] + p[0] * self.px_per_mm,
            self.origin_px[1] - p[1] * self.px_per_mm,
        ]
    }

    pub(crate) fn to_px_f32(self, p: PointMm) -> (f32, f32) {
        let [x, y] = self.to_px(p);
        (x as f32, y as f32)
    }

    pub fn to_world(self, px: [f64; 2]) -> PointMm {
        [
            (px[0] - self.origin_px[0]) / self.px_per_mm,
            (self.origin_px[1] - px[1]) / self.px_per_mm,
        ]
    }
}

/// The placement of every part of a frame image.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrameLayout {
    pub font_px: f32,
    /// The view window on screen; the model is clipped to it.
    pub model_area: PixelRect,
    pub transform: WorldToPixel,
    /// The world rectangle shown (the requested view, or the fitted content).
    pub view: ViewWindow,
    pub title_area: Option<PixelRect>,
    pub footer_area: Option<PixelRect>,
    /// False when the legend was dropped for lack of room (the scale bar stays).
    pub show_legend: bool,
}

/// A font size that reads well when the image is printed at column width: about 2.2% of
/// the image's geometric mean side (≈ 14 px at 640×480, ≈ 34 px at 2400×1000).
pub(crate) fn auto_font_px(width: u32, height: u32) -> f32 {
    (0.022 * (f64::from(width) * f64::from(height)).sqrt()).clamp(11.0, 96.0) as f32
}

impl ModelFrame {
    /// Computes where the model and its decorations go in a `width` × `height` image.
    pub fn layout(&self, width: u32, height: u32) -> Result<FrameLayout> {
        check_size(width, height)?;
        let font_px = match self.style.font_px {
            Some(f) => check_font("style.font_px", f)?,
            None => auto_font_px(width, height),
        };
        let (w, h) = (width as f32, height as f32);
        let pad = (0.5 * font_px).round();
        let title_h = if self.title.as_deref().is_some_and(|t| !t.is_empty()) {
            (1.7 * font_px).round()
        } else {
            0.0
        };
        // Decorations may take up to 45% of the height: without room the legend goes
        // first, then title and scale bar (a thumbnail shows the model alone).
        let fits = |title: f32, footer: f32| title + footer + 2.0 * pad <= 0.45 * h;
        let full = decor::footer_height(self, w - 2.0 * pad, font_px, true);
        let bar_only = decor::footer_height(self, w - 2.0 * pad, font_px, false);
        let (title_h, footer_h, pad) = if fits(title_h, full) {
            (title_h, full, pad)
        } else if fits(title_h, bar_only) {
            (title_h, bar_only, pad)
        } else {
            (0.0, 0.0, (0.02 * w.min(h)).floor())
        };
        let show_legend = footer_h == full && full > 0.0;
        let avail = PixelRect {
            x: pad,
            y: pad + title_h,
            width: (w - 2.0 * pad).max(1.0),
            height: (h - 2.0 * pad - title_h - footer_h).max(1.0),
        };
        let view = self
            .view
            .filter(ViewWindow::is_usable)
            .unwrap_or_else(|| self.content_bounds());
        let px_per_mm =
            (f64::from(avail.width) / view.width()).min(f64::from(avail.height) / view.height());
        let model_w = view.width() * px_per_mm;
        let model_h = view.height() * px_per_mm;
        let left = f64::from(avail.x) + 0.5 * (f64::from(avail.width) - model_w);
        let top = f64::from(avail.y) + 0.5 * (f64::from(avail.height) - model_h);
        let transform = WorldToPixel {
            px_per_mm,
            origin_px: [
                left - view.x_min_mm * px_per_mm,
                top + view.y_max_mm * px_per_mm,
            ],
        };
        let model_area = PixelRect {
            x: left as f32,
            y: top as f32,
            width: model_w as f32,
            height: model_h as f32,
        };
        let title_area = (title_h > 0.0).then_some(PixelRect {
            x: pad,
            y: pad,
            width: w - 2.0 * pad,
            height: title_h,
        });
        let footer_area = (footer_h > 0.0).then_some(PixelRect {
            x: pad,
            y: h - pad - footer_h,
            width: w - 2.0 * pad,
            height: footer_h,
        });
        Ok(FrameLayout {
            font_px,
            model_area,
            transform,
            view,
            title_area,
            footer_area,
            show_legend,
        })
    }

    /// The bounding box of everything drawable with a 2% margin; non-finite primitives are
    /// ignored, an empty frame gives the unit square.
    pub fn content_bounds(&self) -> ViewWindow {
        let mut b = Bounds::default();
        for d in &self.disks {
            if d.radius_mm.is_finite() && d.radius_mm >= 0.0 {
                b.add([d.centre[0] - d.radius_mm, d.centre[1] - d.radius_mm]);
                b.add([d.centre[0] + d.radius_mm, d.centre[1] + d.radius_mm]);
            }
        }
        let segments = self
            .bonds
            .iter()
            .chain(&self.smooth_joints)
            .chain(&self.walls);
        for s in segments {
            b.add_segment(s.a, s.b);
        }
        for f in &self.forces {
            b.add_segment(f.a, f.b);
        }
        for c in &self.cracks {
            let (p, q) = c.endpoints();
            b.add_segment(p, q);
        }
        b.window()
    }
}

/// A running bounding box over finite points.
#[derive(Default)]
struct Bounds {
    min: Option<PointMm>,
    max: Option<PointMm>,
}

impl Bounds {
    fn add(&mut self, p: PointMm) {
        if !(p[0].is_finite() && p[1].is_finite()) {
            return;
        }
        let min = self.min.get_or_insert(p);
        *min = [min[0].min(p[0]), min[1].min(p[1])];
        let max = self.max.get_or_insert(p);
        *max = [max[0].max(p[0]), max[1].max(p[1])];
    }

    /// Both ends or neither: half a segment would stretch the view towards nothing.
    fn add_segment(&mut self, a: PointMm, b: PointMm) {
        if a.iter().chain(&b).all(|v| v.is_finite()) {
            self.add(a);
            self.add(b);
        }
    }

    fn window(&self) -> ViewWindow {
        let (Some(min), Some(max)) = (self.min, self.max) else {
            return ViewWindow::new(0.0, 0.0, 1.0, 1.0);
        };
        let span = (max[0] - min[0]).max(max[1] - min[1]);
        let margin = if span > 0.0 { 0.02 * span } else { 0.5 };
        let w = ViewWindow::new(
            min[0] - margin,
            min[1] - margin,
            max[0] + margin,
            max[1] + margin,
        );
        if w.is_usable() {
            w
        } else {
            ViewWindow::new(0.0, 0.0, 1.0, 1.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::{Disk, DiskFill};

    #[test]
    fn world_to_pixel_round_trips_and_keeps_aspect() {
        let frame = ModelFrame {
            view: Some(ViewWindow::new(0.0, 0.0, 100.0, 40.0)),
            ..Default::default()
        };
        let l = frame.layout(1000, 1000).unwrap();
        let r = l.model_area;
        assert!((r.width / r.height - 2.5).abs() < 1e-3, "{r:?}");
        let p = l.transform.to_px([0.0, 40.0]);
        assert!((p[0] - f64::from(r.x)).abs() < 1e-3 && (p[1] - f64::from(r.y)).abs() < 1e-3);
        let w = l.transform.to_world(l.transform.to_px([12.5, 7.0]));
        assert!((w[0] - 12.5).abs() < 1e-9 && (w[1] - 7.0).abs() < 1e-9);
    }

    #[test]
    fn bounds_ignore_non_finite_disks() {
        let frame = ModelFrame {
            disks: vec![
                Disk {
                    centre: [1.0, 1.0],
                    radius_mm: 1.0,
                    fill: DiskFill::Group(0),
                },
                Disk {
                    centre: [f64::NAN, 1e9],
                    radius_mm: 1.0,
                    fill: DiskFill::Group(0),
                },
            ],
            ..Default::default()
        };
        let v = frame.content_bounds();
        assert!(v.x_max_mm < 3.0 && v.y_max_mm < 3.0, "{v:?}");
    }

    #[test]
    fn bad_view_falls_back_and_bad_font_is_an_error() {
        let mut frame = ModelFrame {
            view: Some(ViewWindow::new(0.0, 0.0, f64::NAN, 1.0)),
            ..Default::default()
        };
        assert!(frame.layout(100, 100).is_ok());
        frame.style.font_px = Some(-1.0);
        let err = frame.layout(100, 100).unwrap_err().to_string();
        assert!(err.contains("style.font_px"), "{err}");
    }
}
