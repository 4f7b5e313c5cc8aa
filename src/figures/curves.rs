//! Shear stress and normal displacement against shear displacement (docs/model.md, "Study
//! findings and figures"; Figs. 14 and 18): two panels side by side, so each curve gets the
//! full height and neither axis needs to line up with the other's tick labels.

use shearbox_render::{
    Color, Dash, Figure, FigureRow, LegendPlacement, MarkerShape, Panel, Plot, Series, series_color,
};

use super::{FigureError, FigureOptions, Result};
use crate::labs::direct_shear::ShearRecord;

pub(super) const SHEAR_DISP: &str = "Shear displacement u (mm)";
pub(super) const SHEAR_STRESS: &str = "Shear stress τ (MPa)";
pub(super) const NORMAL_DISP: &str = "Normal displacement v (mm), dilation +";

/// The normal displacement's colour wherever it shares a plot with the shear stress.
pub(super) const DILATION_GREEN: Color = Color::rgb(44, 140, 44);

/// A number as a reader writes it: "1", "0.5", "2.25" (at most three decimals).
pub(super) fn num(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// An axis end on a 1–2–2.5–5 step at `max` or just past it, so a range from the origin
/// ends on a labelled tick.
pub(super) fn upper_end(max: f64) -> f64 {
    if !(max.is_finite() && max > 0.0) {
        return 1.0;
    }
    let raw = max / 5.0;
    let p = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|s| *s >= raw * (1.0 - 1e-9))
        .unwrap_or(10.0 * p);
    // A run stops a hair past its target displacement: that is no reason for another tick.
    (max / step - 1e-3).ceil() * step
}

/// The end of the shear displacement axis (from 0), the same for every panel so that
/// they compare by eye: a tick at or just past the longest run, never short of its last
/// record (the plot fits its y axes to the points inside the x range), and a little room
/// when a marker (`marks_mm`) sits at the end, so that it is drawn whole.
pub(super) fn shear_axis_end<'a>(
    runs: impl IntoIterator<Item = &'a [ShearRecord]>,
    marks_mm: &[f64],
) -> f64 {
    let u = runs
        .into_iter()
        .flatten()
        .map(|r| r.shear_disp_mm)
        .filter(|u| u.is_finite())
        .fold(0.0, f64::max);
    let end = upper_end(u).max(u);
    let last_mark = marks_mm
        .iter()
        .copied()
        .filter(|m| m.is_finite())
        .fold(0.0, f64::max);
    if last_mark > 0.98 * end {
        1.03 * end.max(last_mark)
    } else {
        end
    }
}

/// Shear stress from 0, as the study draws it, unless the data go clearly below (the
/// first record of a run can be a hair negative); `None` leaves the axis to fit.
pub(super) fn stress_range<'a>(
    runs: impl IntoIterator<Item = &'a [ShearRecord]>,
) -> Option<[f64; 2]> {
    let (lo, hi) = runs
        .into_iter()
        .flatten()
        .map(|r| r.shear_stress_mpa)
        .filter(|t| t.is_finite())
        .fold((0.0f64, 0.0f64), |(a, b), t| (a.min(t), b.max(t)));
    (hi > 0.0 && lo >= -0.02 * hi).then(|| [0.0, upper_end(1.03 * hi)])
}

/// Applies the shared axes to a (shear stress, normal displacement) pair of plots.
fn shared_axes(tau: Plot, v: Plot, runs: &[&[ShearRecord]], marks_mm: &[f64]) -> (Plot, Plot) {
    let u_end = shear_axis_end(runs.iter().copied(), marks_mm);
    let mut tau = tau.x_range(0.0, u_end);
    if let Some([a, b]) = stress_range(runs.iter().copied()) {
        tau = tau.y_range(0, a, b);
    }
    (tau, v.x_range(0.0, u_end))
}

/// "σ_{n} = 2 MPa", the legend of a run.
pub(super) fn sigma_label(sigma_n_mpa: f64) -> String {
    format!("σ_{{n}} = {} MPa", num(sigma_n_mpa))
}

/// Finite (x, y) points of a history column against the shear displacement.
pub(super) fn column(h: &[ShearRecord], y: impl Fn(&ShearRecord) -> f64) -> Vec<[f64; 2]> {
    h.iter()
        .map(|r| [r.shear_disp_mm, y(r)])
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .collect()
}

/// The peak (shear displacement, shear stress) by the definition the summary uses: the
/// maximum of the filtered curve (`measure::shear_curve`), so the figure marks the number
/// the run reports.
pub(super) fn peak(h: &[ShearRecord]) -> Option<[f64; 2]> {
    let finite: Vec<ShearRecord> = h
        .iter()
        .filter(|r| r.shear_stress_mpa.is_finite() && r.shear_disp_mm.is_finite())
        .copied()
        .collect();
    if finite.is_empty() {
        return None;
    }
    let m = crate::labs::direct_shear::curve_metrics(&finite);
    Some([m.shear_disp_at_peak_mm, m.peak_shear_stress_mpa])
}

/// "Title: rest", or "Rest" without a title.
pub(super) fn caption(title: Option<&str>, rest: &str) -> String {
    match title {
        Some(t) if !t.trim().is_empty() => format!("{t}: {rest}"),
        _ => {
            let mut c = rest.chars();
            c.next()
                .map(|f| f.to_uppercase().chain(c).collect())
                .unwrap_or_default()
        }
    }
}

fn panels(tau: Plot, v: Plot, opts: &FigureOptions, caption_text: String) -> Figure {
    Figure::new(opts.width_px)
        .row(FigureRow::new(
            opts.plot_height_px,
            vec![Panel::plot(tau), Panel::plot(v)],
        ))
        .caption(caption_text)
}

/// Figs. 14/18 for one run: the shear stress curve with its peak marked, and the normal
/// displacement.
pub fn shear_curves(history: &[ShearRecord], opts: &FigureOptions) -> Result<Figure> {
    let top = peak(history).ok_or(FigureError::Empty {
        what: "shear history",
    })?;
    let tau = Plot::new(SHEAR_DISP, SHEAR_STRESS)
        .with_series(Series::line("", column(history, |r| r.shear_stress_mpa)).color(Color::INK))
        .with_series(
            Series::markers(
                format!("Peak τ = {:.2} MPa at u = {:.2} mm", top[1], top[0]),
                vec![top],
                MarkerShape::Circle,
            )
            .color(Color::TENSILE_RED),
        )
        .legend(LegendPlacement::Auto);
    let v = Plot::new(SHEAR_DISP, NORMAL_DISP)
        .with_series(Series::line("", column(history, |r| r.normal_disp_mm)).color(DILATION_GREEN))
        .legend(LegendPlacement::Hidden);
    let (tau, v) = shared_axes(tau, v, &[history], &[top[0]]);
    let text = caption(
        opts.title.as_deref(),
        "(a) shear stress and (b) normal displacement against shear displacement.",
    );
    Ok(panels(tau, v, opts, text))
}

/// Figs. 14/18 for a study: one curve per normal stress in each panel, in the order
/// given. Runs without records are left out; none at all is an error.
pub fn shear_curves_by_normal_stress(
    runs: &[(f64, &[ShearRecord])],
    opts: &FigureOptions,
) -> Result<Figure> {
    let mut tau = Plot::new(SHEAR_DISP, SHEAR_STRESS);
    let mut v = Plot::new(SHEAR_DISP, NORMAL_DISP);
    let dashes = [Dash::Solid, Dash::Dashed, Dash::DashDot, Dash::Dotted];
    for (k, (sigma, h)) in runs.iter().filter(|(_, h)| !h.is_empty()).enumerate() {
        let (color, dash) = (series_color(k), dashes[k / 10 % dashes.len()]);
        tau = tau.with_series(
            Series::line(sigma_label(*sigma), column(h, |r| r.shear_stress_mpa))
                .color(color)
                .dash(dash),
        );
        v = v.with_series(
            Series::line(sigma_label(*sigma), column(h, |r| r.normal_disp_mm))
                .color(color)
                .dash(dash),
        );
    }
    if tau.series.is_empty() {
        return Err(FigureError::Empty {
            what: "shear histories",
        });
    }
    let histories: Vec<&[ShearRecord]> = runs.iter().map(|r| r.1).collect();
    let (tau, v) = shared_axes(tau, v, &histories, &[]);
    let text = caption(
        opts.title.as_deref(),
        "(a) shear stress and (b) normal displacement against shear displacement, one curve per normal stress σ_{n}.",
    );
    Ok(panels(tau, v, opts, text))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_written() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(0.5), "0.5");
        assert_eq!(num(2.25), "2.25");
        assert_eq!(num(-0.0001), "0");
        assert_eq!(sigma_label(4.0), "σ_{n} = 4 MPa");
        assert_eq!(caption(None, "(a) x."), "(a) x.");
        assert_eq!(caption(Some("Run"), "shear."), "Run: shear.");
    }

    #[test]
    fn axis_ends_land_on_ticks() {
        assert_eq!(upper_end(5.0), 5.0);
        assert_eq!(upper_end(5.3), 6.0);
        assert_eq!(upper_end(3.7), 4.0);
        assert_eq!(upper_end(0.4), 0.4);
        assert_eq!(upper_end(0.0), 1.0);
        assert_eq!(upper_end(f64::NAN), 1.0);
    }
}
