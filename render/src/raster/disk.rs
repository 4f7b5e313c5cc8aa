//! Anti-aliased filled disks, optionally with an outline ring, in one pass per row.
//!
//! Coverage of a pixel is approximated by `clamp(r + 0.5 - d, 0, 1)` with `d` the distance
//! from the pixel centre to the disk centre: exact for straight edges, within a few percent
//! for radii above one pixel, and cheap. Rows are split into an interior span (coverage 1,
//! plain copies) and two short edge spans, so cost grows with the area only through memcpy.

use super::{Canvas, Clip};

/// Disks smaller than this radius (pixels) are drawn at this radius with alpha scaled by
/// area, so that sub-pixel particles still add up to the right amount of ink.
const MIN_RADIUS_PX: f32 = 0.6;

/// Fills a disk centred at (cx, cy) of radius `r` pixels with premultiplied `fill`; with an
/// `outline` (colour, width in pixels) the outer ring is drawn in that colour instead.
pub(crate) fn fill_disk(
    canvas: &mut Canvas,
    clip: Clip,
    (cx, cy): (f32, f32),
    r: f32,
    fill: [u8; 4],
    outline: Option<([u8; 4], f32)>,
) {
    if !(cx.is_finite() && cy.is_finite() && r.is_finite()) || r <= 0.0 {
        return;
    }
    let (r, alpha) = if r < MIN_RADIUS_PX {
        ((MIN_RADIUS_PX), (r / MIN_RADIUS_PX).powi(2))
    } else {
        (r, 1.0)
    };
    let fill = scale_alpha(fill, alpha);
    // The fill reaches radius `r_in`; the ring (if any) covers r_in..r.
    let (ring, r_in) = match outline {
        Some((color, w)) if w.is_finite() && w > 0.0 && w < r => {
            (Some(scale_alpha(color, alpha)), r - w)
        }
        _ => (None, r),
    };
    let outer = r + 0.5;
    // Pixel rows whose centres (j + 0.5) lie within the outer radius.
    let j0 = ((cy - outer - 0.5).ceil() as i32).max(clip.y0);
    let j1 = ((cy + outer - 0.5).floor() as i32).min(clip.y1 - 1);
    if j0 > j1 {
        return;
    }
    let width = canvas.width() as usize;
    let data = canvas.pixmap.data_mut();
    let solid = r_in - 0.5; // pixel centres nearer than this are fully inside the fill
    for j in j0..=j1 {
        let dy = j as f32 + 0.5 - cy;
        let half = (outer * outer - dy * dy).max(0.0).sqrt();
        let i0 = ((cx - half - 0.5).ceil() as i32).max(clip.x0);
        let i1 = ((cx + half - 0.5).floor() as i32).min(clip.x1 - 1);
        if i0 > i1 {
            continue;
        }
        // Interior span with full fill coverage (empty when the row misses the solid core).
        let (s0, s1) = if solid > dy.abs() {
            let h = (solid * solid - dy * dy).sqrt();
            (
                ((cx - h - 0.5).ceil() as i32).max(i0),
                ((cx + h - 0.5).floor() as i32).min(i1),
            )
        } else {
            (i1 + 1, i1)
        };
        let row = j as usize * width;
        let mut i = i0;
        while i <= i1 {
            if i == s0 && s0 <= s1 {
                for k in s0..=s1 {
                    Canvas::blend_at(data, 4 * (row + k as usize), fill, 256);
                }
                i = s1 + 1;
                continue;
            }
            let dx = i as f32 + 0.5 - cx;
            let d = (dx * dx + dy * dy).sqrt();
            let cov_out = coverage(r - d);
            let idx = 4 * (row + i as usize);
            match ring {
                Some(ring) => {
                    Canvas::blend_at(data, idx, ring, cov_out);
                    Canvas::blend_at(data, idx, fill, coverage(r_in - d));
                }
                None => Canvas::blend_at(data, idx, fill, cov_out),
            }
            i += 1;
        }
    }
}

/// Coverage 0..=256 of a pixel whose centre is `inside` pixels inside an edge.
#[inline(always)]
fn coverage(inside: f32) -> u32 {
    ((inside + 0.5).clamp(0.0, 1.0) * 256.0) as u32
}

/// Multiplies a premultiplied colour by `alpha` in 0..=1.
pub(super) fn scale_alpha(c: [u8; 4], alpha: f32) -> [u8; 4] {
    if alpha >= 1.0 {
        return c;
    }
    let a = alpha.clamp(0.0, 1.0);
    c.map(|v| (f32::from(v) * a).round() as u8)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Color;

    fn ink(canvas: &Canvas) -> f64 {
        canvas
            .pixmap
            .data()
            .chunks_exact(4)
            .map(|p| f64::from(255 - p[0]) / 255.0)
            .sum()
    }

    #[test]
    fn ink_matches_the_disk_area() {
        for r in [0.3f32, 1.0, 2.5, 7.0] {
            let mut c = Canvas::new(40, 40, Color::WHITE).unwrap();
            let clip = c.full_clip();
            fill_disk(&mut c, clip, (20.3, 19.8), r, [0, 0, 0, 255], None);
            let area = std::f64::consts::PI * f64::from(r).powi(2);
            let got = ink(&c);
            assert!(
                (got - area).abs() < 0.08 * area + 0.1,
                "r = {r}: ink {got} vs area {area}"
            );
        }
    }

    #[test]
    fn centre_is_filled_and_far_pixels_untouched() {
        let mut c = Canvas::new(20, 20, Color::WHITE).unwrap();
        let clip = c.full_clip();
        fill_disk(
            &mut c,
            clip,
            (10.0, 10.0),
            4.0,
            [255, 0, 0, 255],
            Some(([0, 0, 0, 255], 1.0)),
        );
        let px = |x, y| c.pixmap.pixel(x, y).unwrap();
        assert_eq!((px(10, 10).red(), px(10, 10).green()), (255, 0));
        assert!(px(13, 10).red() < 40, "ring pixel is the outline colour");
        assert_eq!(px(1, 1).green(), 255);
    }

    #[test]
    fn clip_is_respected_and_nan_is_skipped() {
        let mut c = Canvas::new(20, 20, Color::WHITE).unwrap();
        let clip = Clip {
            x0: 0,
            y0: 0,
            x1: 10,
            y1: 20,
        };
        fill_disk(&mut c, clip, (10.0, 10.0), 5.0, [0, 0, 0, 255], None);
        fill_disk(&mut c, clip, (f32::NAN, 10.0), 5.0, [0, 0, 0, 255], None);
        fill_disk(
            &mut c,
            clip,
            (5.0, 5.0),
            f32::INFINITY,
            [0, 0, 0, 255],
            None,
        );
        assert_eq!(c.pixmap.pixel(11, 10).unwrap().green(), 255);
        assert_eq!(c.pixmap.pixel(9, 10).unwrap().green(), 0);
    }
}
