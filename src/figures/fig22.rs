//! The study's Fig. 22 (docs/model.md, "Study findings and figures"): shear stress, normal
//! displacement and the cumulative tensile and shear crack counts on one shear-displacement
//! axis (three y axes), with snapshots of the model below, their shear displacements marked
//! on the stress curve — so a reader sees where asperity damage starts and how fast it
//! grows after the peak.

use shearbox_render::{
    Axis, Color, Dash, Figure, FigureRow, LegendPlacement, MarkerShape, ModelFrame, Panel,
    PanelContent, Plot, Series,
};

use super::curves::{
    DILATION_GREEN, NORMAL_DISP, SHEAR_DISP, SHEAR_STRESS, caption, column, shear_axis_end,
    stress_range,
};
use super::{FigureError, FigureOptions, Result, fitted_height};
use crate::labs::direct_shear::ShearRecord;

/// A model frame taken at a shear displacement.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub shear_disp_mm: f64,
    pub frame: ModelFrame,
}

/// Snapshot views wider than this (width over height) get a full row each.
const ONE_PER_ROW_ASPECT: f64 = 3.0;

/// The shear stress at `u`, linearly interpolated along the history.
fn stress_at(h: &[ShearRecord], u: f64) -> Option<f64> {
    let after = h.iter().position(|r| r.shear_disp_mm >= u)?;
    let b = &h[after];
    let Some(a) = after.checked_sub(1).map(|k| &h[k]) else {
        return Some(b.shear_stress_mpa);
    };
    let span = b.shear_disp_mm - a.shear_disp_mm;
    let t = if span > 0.0 {
        (u - a.shear_disp_mm) / span
    } else {
        1.0
    };
    Some(a.shear_stress_mpa + t * (b.shear_stress_mpa - a.shear_stress_mpa))
}

/// The plot of panel (a).
fn curves(history: &[ShearRecord], snapshots: &[Snapshot]) -> Plot {
    let crack_axis = Axis::new("Cumulative cracks");
    let mut plot = Plot::new(SHEAR_DISP, SHEAR_STRESS)
        .add_y_axis(Axis::new(NORMAL_DISP).color(DILATION_GREEN))
        .add_y_axis(crack_axis)
        .with_series(
            Series::line("Shear stress", column(history, |r| r.shear_stress_mpa))
                .color(Color::INK)
                .width_pt(2.0),
        )
        .with_series(
            Series::line("Normal displacement", column(history, |r| r.normal_disp_mm))
                .color(DILATION_GREEN)
                .on_axis(1),
        )
        .with_series(
            Series::line(
                "Tensile cracks",
                column(history, |r| r.cracks_tensile as f64),
            )
            .color(Color::TENSILE_RED)
            .dash(Dash::Dashed)
            .on_axis(2),
        )
        .with_series(
            Series::line("Shear cracks", column(history, |r| r.cracks_shear as f64))
                .color(Color::SHEAR_BLUE)
                .dash(Dash::DashDot)
                .on_axis(2),
        )
        .legend(LegendPlacement::Auto);
    let marks: Vec<[f64; 2]> = snapshots
        .iter()
        .filter_map(|s| Some([s.shear_disp_mm, stress_at(history, s.shear_disp_mm)?]))
        .collect();
    if !marks.is_empty() {
        plot = plot.with_series(
            Series::markers("Snapshots", marks, MarkerShape::Diamond).color(Color::INK),
        );
    }
    let marked: Vec<f64> = snapshots.iter().map(|s| s.shear_disp_mm).collect();
    plot = plot.x_range(0.0, shear_axis_end([history], &marked));
    if let Some([a, b]) = stress_range([history]) {
        plot = plot.y_range(0, a, b);
    }
    // Counts start at zero: an axis from 0 reads as "how many so far".
    let top = history
        .iter()
        .map(|r| (r.cracks_tensile.max(r.cracks_shear)) as f64)
        .fold(0.0, f64::max);
    if top < 5.0 {
        plot = plot.y_range(2, 0.0, 5.0);
    }
    plot
}

/// Width over height of what a frame shows.
fn aspect(frame: &ModelFrame) -> f64 {
    let w = frame.view.unwrap_or_else(|| frame.content_bounds());
    let a = (w.x_max_mm - w.x_min_mm) / (w.y_max_mm - w.y_min_mm);
    if a.is_finite() && a > 0.0 { a } else { 1.0 }
}

/// Rows of snapshots, one or two to a row by their shape, each row as tall as its
/// frames need at the cell width; fonts follow the figure's `em`.
fn snapshot_rows(snapshots: &[Snapshot], em: f32, opts: &FigureOptions) -> Result<Vec<FigureRow>> {
    let wide = snapshots
        .iter()
        .any(|s| aspect(&s.frame) >= ONE_PER_ROW_ASPECT);
    let columns = if wide || snapshots.len() < 2 { 1 } else { 2 };
    // The cell width as `Figure` lays it out: a gap of 0.6 em around and between cells.
    let gap = (0.6 * em).round() as u32;
    let inner = opts.width_px.saturating_sub(2 * gap);
    let cell_w = (inner.saturating_sub(gap * (columns as u32 - 1)) / columns as u32).max(1);
    let mut rows = Vec::new();
    for (row, chunk) in snapshots.chunks(columns).enumerate() {
        let mut height = 1;
        let mut panels = Vec::with_capacity(columns);
        for (k, s) in chunk.iter().enumerate() {
            let last = row * columns + k + 1 == snapshots.len();
            let mut frame = s.frame.clone();
            frame.style.font_px.get_or_insert(0.9 * em);
            // One legend, under the last snapshot: the same keys repeated would crowd
            // the snapshots, and the counts are on the plot.
            frame.style.legend &= last;
            height = height.max(fitted_height(&frame, cell_w, opts.frame_height_px)?);
            panels.push(Panel::frame(frame));
        }
        while panels.len() < columns {
            panels.push(Panel {
                content: PanelContent::Empty,
                weight: 1.0,
            });
        }
        rows.push(FigureRow::new(height, panels));
    }
    Ok(rows)
}

fn caption_text(snapshots: usize, title: Option<&str>) -> String {
    let views = match snapshots {
        0 => String::new(),
        n => {
            let letters = if n == 1 {
                "(b)".to_string()
            } else {
                format!("(b)–({})", (b'a' + n.min(25) as u8) as char)
            };
            format!(
                "; {letters} the model at the shear displacements marked ◆ (tensile cracks red, shear cracks blue, smooth joints green, contact forces black with width ∝ force)"
            )
        }
    };
    caption(
        title,
        &format!(
            "(a) shear stress, normal displacement and cumulative tensile and shear cracks against shear displacement{views}."
        ),
    )
}

/// Fig. 22 of one run. Snapshots may be empty (the plot alone); an empty history is an
/// error.
pub fn fig22(
    history: &[ShearRecord],
    snapshots: &[Snapshot],
    opts: &FigureOptions,
) -> Result<Figure> {
    if history.is_empty() {
        return Err(FigureError::Empty {
            what: "shear history",
        });
    }
    // The figure's font is fixed here (as render would pick it) so that the snapshot rows
    // can be sized for the frames' own decorations.
    let em = (0.016 * opts.width_px as f32).clamp(12.0, 64.0);
    let mut figure = Figure {
        font_px: Some(em),
        ..Figure::new(opts.width_px)
    }
    .row(FigureRow::new(
        opts.plot_height_px,
        vec![Panel::plot(curves(history, snapshots))],
    ));
    figure.rows.extend(snapshot_rows(snapshots, em, opts)?);
    Ok(figure.caption(caption_text(snapshots.len(), opts.title.as_deref())))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rec(u: f64, tau: f64) -> ShearRecord {
        ShearRecord {
            shear_disp_mm: u,
            shear_stress_mpa: tau,
            ..ShearRecord::default()
        }
    }

    #[test]
    fn stress_is_interpolated_between_records() {
        let h = [rec(0.0, 0.0), rec(1.0, 2.0), rec(2.0, 1.0)];
        assert_eq!(stress_at(&h, 0.5), Some(1.0));
        assert_eq!(stress_at(&h, 1.5), Some(1.5));
        assert_eq!(stress_at(&h, -1.0), Some(0.0));
        assert_eq!(stress_at(&h, 3.0), None);
    }
}
