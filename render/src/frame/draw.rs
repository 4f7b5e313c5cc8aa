//! Rasterising a model frame's layers. Non-finite primitives are skipped one by one, so a
//! single NaN from a diverging run does not cost the whole picture.

use super::{CrackKind, DiskFill, FrameLayout, ModelFrame, Segment, decor};
use crate::color::{Color, group_color};
use crate::error::Result;
use crate::image::Image;
use crate::raster::{Canvas, Clip, fill_disk, stroke_segment};

impl ModelFrame {
    /// Renders the frame into a `width` × `height` image (white background, model fitted
    /// with its aspect ratio kept, title above, scale bar and legend below).
    pub fn render(&self, width: u32, height: u32) -> Result<Image> {
        let layout = self.layout(width, height)?;
        let mut canvas = Canvas::new(width, height, self.style.background)?;
        self.draw_model(&layout, &mut canvas);
        decor::draw_title(self, &layout, &mut canvas);
        decor::draw_footer(self, &layout, &mut canvas);
        Ok(canvas.into_image())
    }

    /// Renders and encodes as PNG.
    pub fn render_png(&self, width: u32, height: u32) -> Result<Vec<u8>> {
        self.render(width, height)?.to_png()
    }

    fn draw_model(&self, layout: &FrameLayout, canvas: &mut Canvas) {
        let clip = layout.model_area.clip();
        let t = layout.transform;
        let pt = layout.font_px / 10.0;
        let st = &self.style;

        let outline_from = st.disk_outline_min_radius_px.unwrap_or(f32::INFINITY);
        for d in &self.disks {
            let r = (d.radius_mm * t.px_per_mm) as f32;
            let color = disk_color(self, d.fill);
            let outline = (r >= outline_from)
                .then(|| (color.darken(0.4).premultiplied(), (0.08 * r).max(1.0)));
            fill_disk(
                canvas,
                clip,
                t.to_px_f32(d.centre),
                r,
                color.premultiplied(),
                outline,
            );
        }

        let bond_w = st.bond_width_pt * pt;
        draw_segments(canvas, clip, layout, &self.bonds, bond_w, st.bond_color);

        let (max_force, max_w) = force_scale(self, t.px_per_mm);
        let (comp, tens) = (
            st.compression_color.premultiplied(),
            st.tension_color.premultiplied(),
        );
        for f in &self.forces {
            let w = (f.force_n.abs() / max_force) as f32 * max_w;
            // Below a twentieth of a pixel a chain adds no visible ink.
            if w.is_nan() || w < 0.05 {
                continue;
            }
            let color = if f.force_n >= 0.0 { comp } else { tens };
            stroke_segment(canvas, clip, t.to_px_f32(f.a), t.to_px_f32(f.b), w, color);
        }

        // Joints, walls and cracks are what the picture is about: never thinner than a pixel.
        let sj_w = (st.smooth_joint_width_pt * pt).max(1.0);
        draw_segments(
            canvas,
            clip,
            layout,
            &self.smooth_joints,
            sj_w,
            st.smooth_joint_color,
        );
        draw_segments(
            canvas,
            clip,
            layout,
            &self.walls,
            (st.wall_width_pt * pt).max(1.0),
            st.wall_color,
        );

        let crack_w = crack_width_px(self, t.px_per_mm, pt);
        for c in &self.cracks {
            let color = match c.kind {
                CrackKind::Tensile => st.tensile_crack_color,
                CrackKind::Shear => st.shear_crack_color,
            };
            let (a, b) = c.endpoints();
            let (a, b) = lengthen(
                t.to_px_f32(a),
                t.to_px_f32(b),
                st.crack_min_length_px.max(0.0),
            );
            stroke_segment(canvas, clip, a, b, crack_w, color.premultiplied());
        }
    }
}

fn draw_segments(
    canvas: &mut Canvas,
    clip: Clip,
    layout: &FrameLayout,
    segs: &[Segment],
    width: f32,
    color: Color,
) {
    let c = color.premultiplied();
    let t = layout.transform;
    for s in segs {
        stroke_segment(canvas, clip, t.to_px_f32(s.a), t.to_px_f32(s.b), width, c);
    }
}

/// Extends a segment symmetrically to at least `min_len` pixels.
fn lengthen(a: (f32, f32), b: (f32, f32), min_len: f32) -> ((f32, f32), (f32, f32)) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = (dx * dx + dy * dy).sqrt();
    if len.is_nan() || len >= min_len || len <= 1e-6 {
        return (a, b);
    }
    let k = 0.5 * (min_len / len - 1.0);
    ((a.0 - k * dx, a.1 - k * dy), (b.0 + k * dx, b.1 + k * dy))
}

/// The fill of a particle.
pub(super) fn disk_color(frame: &ModelFrame, fill: DiskFill) -> Color {
    match fill {
        DiskFill::Group(g) => match frame.group_colors.len() {
            0 => group_color(g),
            n => frame.group_colors[g as usize % n],
        },
        DiskFill::Grey(level) => Color::grey(level),
        DiskFill::Color(c) => c,
    }
}

/// (force drawn at full width in N, that width in pixels) for this frame at `px_per_mm`.
pub(super) fn force_scale(frame: &ModelFrame, px_per_mm: f64) -> (f64, f32) {
    let max_force = frame
        .force_scale
        .max_force_n
        .filter(|f| f.is_finite() && *f > 0.0)
        .unwrap_or_else(|| {
            frame
                .forces
                .iter()
                .map(|f| f.force_n.abs())
                .filter(|f| f.is_finite())
                .fold(0.0, f64::max)
        });
    let max_force = if max_force > 0.0 { max_force } else { 1.0 };
    let max_w = match frame
        .force_scale
        .max_width_px
        .filter(|w| w.is_finite() && *w > 0.0)
    {
        Some(w) => w,
        None => mean_diameter_px(frame, px_per_mm).map_or(3.0, |d| (0.5 * d).clamp(1.0, 10.0)),
    };
    (max_force, max_w)
}

/// The mean particle diameter on screen, `None` without particles.
pub(super) fn mean_diameter_px(frame: &ModelFrame, px_per_mm: f64) -> Option<f32> {
    let radii = frame
        .disks
        .iter()
        .map(|d| d.radius_mm)
        .filter(|r| r.is_finite() && *r > 0.0);
    let (sum, n) = radii.fold((0.0, 0usize), |(s, n), r| (s + r, n + 1));
    (n > 0).then(|| (2.0 * sum / n as f64 * px_per_mm) as f32)
}

/// Crack line width: the style's width, but no more than a third of a particle across (so
/// a whole-sample view is not all crack) and never below 1.5 px.
pub(super) fn crack_width_px(frame: &ModelFrame, px_per_mm: f64, pt: f32) -> f32 {
    let styled = frame.style.crack_width_pt * pt;
    let by_size = mean_diameter_px(frame, px_per_mm).map_or(styled, |d| d / 3.0);
    styled.min(by_size).max(1.5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_segments_are_lengthened_about_their_middle() {
        let (a, b) = lengthen((10.0, 10.0), (11.0, 10.0), 5.0);
        assert!(
            (a.0 - 8.0).abs() < 1e-5 && (b.0 - 13.0).abs() < 1e-5,
            "{a:?} {b:?}"
        );
        let (a, b) = lengthen((0.0, 0.0), (10.0, 0.0), 5.0);
        assert_eq!((a, b), ((0.0, 0.0), (10.0, 0.0)));
    }
}
