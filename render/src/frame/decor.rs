//! The frame's footer (scale bar, then a legend of the layers present) and title. The footer
//! sits below the model rather than over it, so no particle is hidden by a legend box.

use super::draw::{crack_width_px, disk_color, force_scale};
use super::{CrackKind, DiskFill, FrameLayout, ModelFrame};
use crate::color::Color;
use crate::raster::{Canvas, fill_disk, stroke_segment};
use crate::text::{self, HAlign, VAlign};

/// What a legend entry shows next to its label.
enum Swatch {
    Disk(Color),
    Line { color: Color, width_px: f32 },
}

struct Item {
    swatch: Swatch,
    label: String,
}

/// Legend text is a little smaller than titles; rows are 1.5 of it apart.
fn legend_em(font_px: f32) -> f32 {
    0.9 * font_px
}

fn row_height(font_px: f32) -> f32 {
    (1.6 * legend_em(font_px)).round()
}

fn swatch_width(font_px: f32) -> f32 {
    2.0 * legend_em(font_px)
}

/// Pixels reserved for the scale bar itself (its label comes after).
fn bar_slot(avail_width: f32) -> f32 {
    (0.18 * avail_width).round()
}

fn items(frame: &ModelFrame, font_px: f32, px_per_mm: Option<f64>) -> Vec<Item> {
    let pt = font_px / 10.0;
    let st = &frame.style;
    let mut out = Vec::new();
    let finite_disks = frame
        .disks
        .iter()
        .filter(|d| d.centre.iter().all(|v| v.is_finite()));
    if !frame.group_names.is_empty() {
        let mut seen: Vec<u32> = finite_disks
            .filter_map(|d| match d.fill {
                DiskFill::Group(g) => Some(g),
                _ => None,
            })
            .collect();
        seen.sort_unstable();
        seen.dedup();
        for g in seen {
            let label = frame
                .group_names
                .get(g as usize)
                .cloned()
                .unwrap_or_else(|| format!("group {g}"));
            let color = disk_color(frame, DiskFill::Group(g));
            out.push(Item {
                swatch: Swatch::Disk(color),
                label,
            });
        }
    } else if let Some(d) = finite_disks.clone().next() {
        let label = format!("Particles ({})", finite_disks.count());
        out.push(Item {
            swatch: Swatch::Disk(disk_color(frame, d.fill)),
            label,
        });
    }
    let line = |color, width_px: f32, label: String| Item {
        swatch: Swatch::Line { color, width_px },
        label,
    };
    if !frame.bonds.is_empty() {
        out.push(line(
            st.bond_color,
            (st.bond_width_pt * pt).max(1.0),
            "Parallel bonds".into(),
        ));
    }
    let (_, max_w) = force_scale(frame, px_per_mm.unwrap_or(1.0));
    let legend_force_w = (0.7 * max_w).min(0.5 * legend_em(font_px)).max(1.0);
    if frame.forces.iter().any(|f| f.force_n > 0.0) {
        out.push(line(
            st.compression_color,
            legend_force_w,
            "Compressive force".into(),
        ));
    }
    if frame.forces.iter().any(|f| f.force_n < 0.0) {
        out.push(line(
            st.tension_color,
            legend_force_w,
            "Tensile force".into(),
        ));
    }
    if !frame.smooth_joints.is_empty() {
        out.push(line(
            st.smooth_joint_color,
            st.smooth_joint_width_pt * pt,
            "Smooth joints".into(),
        ));
    }
    if !frame.walls.is_empty() {
        out.push(line(st.wall_color, st.wall_width_pt * pt, "Walls".into()));
    }
    for (kind, color, name) in [
        (CrackKind::Tensile, st.tensile_crack_color, "Tensile cracks"),
        (CrackKind::Shear, st.shear_crack_color, "Shear cracks"),
    ] {
        let n = frame.cracks.iter().filter(|c| c.kind == kind).count();
        if n > 0 {
            let width = crack_width_px(frame, px_per_mm.unwrap_or(1.0), pt);
            out.push(line(color, width, format!("{name} ({n})")));
        }
    }
    out
}

/// Left-to-right flow with wrapping: the (row, x) of each box of the given widths.
fn flow(widths: &[f32], avail: f32, gap: f32) -> Vec<(usize, f32)> {
    let mut out = Vec::with_capacity(widths.len());
    let (mut row, mut x) = (0usize, 0.0f32);
    for &w in widths {
        if x > 0.0 && x + w > avail {
            row += 1;
            x = 0.0;
        }
        out.push((row, x));
        x += w + gap;
    }
    out
}

/// The footer's boxes: the scale bar slot first (if shown), then the legend items.
fn boxes(
    frame: &ModelFrame,
    avail: f32,
    font_px: f32,
    items: &[Item],
    legend: bool,
) -> (Vec<f32>, bool) {
    let em = legend_em(font_px);
    let mut widths = Vec::new();
    let bar = frame.style.scale_bar;
    if bar {
        widths.push(bar_slot(avail) + 0.5 * em + text::measure("000 mm", em).width);
    }
    if legend && frame.style.legend {
        for it in items {
            widths.push(swatch_width(font_px) + 0.4 * em + text::measure(&it.label, em).width);
        }
    }
    (widths, bar)
}

/// Height of the footer for a frame `avail` pixels wide (0 without scale bar and legend),
/// with or without the `legend`.
pub(super) fn footer_height(frame: &ModelFrame, avail: f32, font_px: f32, legend: bool) -> f32 {
    let items = items(frame, font_px, None);
    let (widths, _) = boxes(frame, avail, font_px, &items, legend);
    match flow(&widths, avail, 1.5 * legend_em(font_px)).last() {
        Some(&(rows, _)) => (rows + 1) as f32 * row_height(font_px) + (0.4 * font_px).round(),
        None => 0.0,
    }
}

/// The largest 1, 2 or 5 × 10^k millimetres not longer than `max_mm`.
pub(crate) fn nice_length_mm(max_mm: f64) -> f64 {
    if !(max_mm.is_finite() && max_mm > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(max_mm.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&l| l <= max_mm * (1.0 + 1e-9))
        .unwrap_or(p)
}

fn length_label(mm: f64) -> String {
    let decimals = if mm >= 1.0 {
        0
    } else {
        (-mm.log10().floor()) as usize
    };
    format!("{} mm", text::format_number(mm, decimals))
}

pub(super) fn draw_title(frame: &ModelFrame, layout: &FrameLayout, canvas: &mut Canvas) {
    let (Some(area), Some(title)) = (layout.title_area, frame.title.as_deref()) else {
        return;
    };
    let em = 1.1 * layout.font_px;
    let at = (area.x + 0.5 * area.width, area.y + 0.5 * area.height);
    text::draw_text(
        canvas,
        title,
        at,
        em,
        Color::INK,
        HAlign::Center,
        VAlign::Middle,
        false,
    );
}

pub(super) fn draw_footer(frame: &ModelFrame, layout: &FrameLayout, canvas: &mut Canvas) {
    let Some(area) = layout.footer_area else {
        return;
    };
    let font_px = layout.font_px;
    let em = legend_em(font_px);
    let items = items(frame, font_px, Some(layout.transform.px_per_mm));
    let (widths, bar) = boxes(frame, area.width, font_px, &items, layout.show_legend);
    let places = flow(&widths, area.width, 1.5 * em);
    let top = area.y + (0.4 * font_px).round();
    let row_h = row_height(font_px);
    let mid = |row: usize| top + row as f32 * row_h + 0.5 * row_h;
    let clip = canvas.full_clip();
    let mut places = places.into_iter();
    let bar_place = if bar { places.next() } else { None };
    if let Some((row, x)) = bar_place {
        draw_scale_bar(
            layout,
            canvas,
            (area.x + x, mid(row)),
            bar_slot(area.width),
            em,
        );
    }
    let shown = if layout.show_legend { items.len() } else { 0 };
    for (item, (row, x)) in items.iter().take(shown).zip(places) {
        let (x0, y) = (area.x + x, mid(row));
        let sw = swatch_width(font_px);
        match item.swatch {
            Swatch::Disk(color) => {
                let outline = color.darken(0.45).premultiplied();
                let r = 0.42 * em;
                let at = (x0 + 0.5 * sw, y);
                fill_disk(
                    canvas,
                    clip,
                    at,
                    r,
                    color.premultiplied(),
                    Some((outline, (0.08 * em).max(1.0))),
                );
            }
            Swatch::Line { color, width_px } => {
                let (a, b) = ((x0 + 0.1 * sw, y), (x0 + 0.9 * sw, y));
                stroke_segment(canvas, clip, a, b, width_px.max(1.0), color.premultiplied());
            }
        }
        let at = (x0 + sw + 0.4 * em, y);
        text::draw_text(
            canvas,
            &item.label,
            at,
            em,
            Color::INK,
            HAlign::Left,
            VAlign::Middle,
            false,
        );
    }
}

/// A solid bar of a round length with its label to the right, starting at `(x0, y)`.
fn draw_scale_bar(
    layout: &FrameLayout,
    canvas: &mut Canvas,
    (x0, y): (f32, f32),
    slot: f32,
    em: f32,
) {
    let s = layout.transform.px_per_mm;
    let len_mm = nice_length_mm(f64::from(slot) / s);
    let len_px = (len_mm * s) as f32;
    let thick = (0.3 * em).max(2.0);
    canvas.fill_rect(
        x0.round() as i32,
        (y - thick / 2.0).round() as i32,
        (x0 + len_px).round() as i32,
        (y + thick / 2.0).round() as i32,
        Color::INK,
    );
    let label = length_label(len_mm);
    let at = (x0 + len_px + 0.5 * em, y);
    text::draw_text(
        canvas,
        &label,
        at,
        em,
        Color::INK,
        HAlign::Left,
        VAlign::Middle,
        false,
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_bar_lengths_are_round() {
        assert_eq!(nice_length_mm(17.0), 10.0);
        assert_eq!(nice_length_mm(4.9), 2.0);
        assert_eq!(nice_length_mm(5.0), 5.0);
        assert!((nice_length_mm(0.07) - 0.05).abs() < 1e-12);
        assert_eq!(nice_length_mm(f64::NAN), 1.0);
        assert_eq!(length_label(0.05), "0.05 mm");
        assert_eq!(length_label(20.0), "20 mm");
    }

    #[test]
    fn flow_wraps_when_a_box_does_not_fit() {
        let p = flow(&[40.0, 40.0, 40.0], 100.0, 10.0);
        assert_eq!(p, vec![(0, 0.0), (0, 50.0), (1, 0.0)]);
    }
}
