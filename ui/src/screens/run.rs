//! The run screen: the two history charts, the particle picture, counters, energy and the
//! progress gauge.
//!
//! Under 120 × 34 the compact layout puts the charts side by side above the picture and a
//! condensed panel, so 80 × 24 still shows everything.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Gauge, Paragraph, Widget, Wrap};

use crate::run_view::RunView;
use crate::telemetry::{EnergyBalance, RunStatus};
use crate::widgets::particles::{ParticleCanvas, SHEAR_CRACK, TENSILE_CRACK};
use crate::widgets::plot::HistoryChart;
use crate::widgets::{duration, short_number};

const ROOMY_WIDTH: u16 = 120;
const ROOMY_HEIGHT: u16 = 34;

/// Threshold above which the energy balance error is shown in red: past a few percent the
/// run is not quasi-static or the time step is too large.
const ENERGY_ERROR_WARN: f64 = 0.05;

pub(crate) fn status_span(status: &RunStatus) -> Span<'static> {
    let color = match status {
        RunStatus::Running => Color::Green,
        RunStatus::Paused => Color::Yellow,
        RunStatus::Finished => Color::Cyan,
        RunStatus::Failed(_) => Color::Red,
    };
    Span::styled(
        status.label().to_string(),
        Style::default().fg(color).add_modifier(Modifier::BOLD),
    )
}

impl Widget for &RunView {
    fn render(self, area: Rect, buf: &mut Buffer) {
        if area.width >= ROOMY_WIDTH && area.height >= ROOMY_HEIGHT {
            roomy(self, area, buf);
        } else {
            compact(self, area, buf);
        }
    }
}

fn compact(view: &RunView, area: Rect, buf: &mut Buffer) {
    let [gauge, top, bottom] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Percentage(50),
        Constraint::Min(0),
    ])
    .areas(area);
    progress(view, gauge, buf);
    let [stress, dilation] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(top);
    stress_chart(view).render(stress, buf);
    dilation_chart(view).render(dilation, buf);
    let [picture, panel] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(bottom);
    ParticleCanvas {
        layers: view.particles.as_ref(),
    }
    .render(picture, buf);
    let mut lines = counter_lines(view);
    lines.extend(energy_compact(view.energy.as_ref()));
    Paragraph::new(lines)
        .block(Block::bordered().title(" run "))
        .wrap(Wrap { trim: true })
        .render(panel, buf);
}

fn roomy(view: &RunView, area: Rect, buf: &mut Buffer) {
    let [body, gauge] = Layout::vertical([Constraint::Min(0), Constraint::Length(3)]).areas(area);
    let [charts, side] =
        Layout::horizontal([Constraint::Percentage(60), Constraint::Percentage(40)]).areas(body);
    let [stress, dilation] =
        Layout::vertical([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(charts);
    stress_chart(view).render(stress, buf);
    dilation_chart(view).render(dilation, buf);
    let [picture, counters, energy] = Layout::vertical([
        Constraint::Min(0),
        Constraint::Length(8),
        Constraint::Length(8),
    ])
    .areas(side);
    ParticleCanvas {
        layers: view.particles.as_ref(),
    }
    .render(picture, buf);
    Paragraph::new(counter_lines(view))
        .block(Block::bordered().title(" run "))
        .wrap(Wrap { trim: true })
        .render(counters, buf);
    Paragraph::new(energy_full(view.energy.as_ref()))
        .block(Block::bordered().title(" energy balance (J) "))
        .render(energy, buf);
    let block = Block::bordered().title(" progress ");
    let inner = block.inner(gauge);
    block.render(gauge, buf);
    progress(view, inner, buf);
}

fn progress(view: &RunView, area: Rect, buf: &mut Buffer) {
    let eta = match (&view.status, view.eta_s) {
        (RunStatus::Finished, _) => "done".to_string(),
        (_, Some(s)) => format!("ETA {}", duration(s)),
        (_, None) => "ETA —".to_string(),
    };
    Gauge::default()
        .ratio(view.progress)
        .label(format!("{:.0}%  {eta}", view.progress * 100.0))
        .gauge_style(Style::default().fg(Color::Green).bg(Color::Black))
        .use_unicode(true)
        .render(area, buf);
}

fn stress_chart(view: &RunView) -> HistoryChart<'_> {
    HistoryChart {
        title: "shear stress (MPa)",
        x_title: "mm",
        y_title: "",
        data: &view.stress_series,
        x_extent: view.shear_disp,
        y_extent: view.shear_stress,
        x_min_span: view.max_shear_disp_mm,
        color: Color::Yellow,
    }
}

fn dilation_chart(view: &RunView) -> HistoryChart<'_> {
    HistoryChart {
        title: "normal displacement (mm)",
        x_title: "mm",
        y_title: "",
        data: &view.dilation_series,
        x_extent: view.shear_disp,
        y_extent: view.normal_disp,
        x_min_span: view.max_shear_disp_mm,
        color: Color::Magenta,
    }
}

fn key(s: &str) -> Span<'static> {
    Span::styled(format!("{s:<9}"), Style::default().fg(Color::DarkGray))
}

fn counter_lines(view: &RunView) -> Vec<Line<'static>> {
    let mut lines = Vec::new();
    if let RunStatus::Failed(msg) = &view.status {
        lines.push(Line::styled(
            format!("failed: {msg}"),
            Style::default().fg(Color::Red),
        ));
    }
    lines.push(Line::from(vec![
        key("cracks"),
        Span::styled(
            format!("tensile {}", view.tensile_cracks),
            Style::default().fg(TENSILE_CRACK),
        ),
        Span::raw("  "),
        Span::styled(
            format!("shear {}", view.shear_cracks),
            Style::default().fg(SHEAR_CRACK),
        ),
    ]));
    let peak = match view.peak {
        Some((tau, at)) => format!("{} MPa at {} mm", short_number(tau), short_number(at)),
        None => "—".to_string(),
    };
    lines.push(Line::from(vec![key("peak τ"), Span::raw(peak)]));
    let sigma = view
        .normal_stress_mpa()
        .map_or("—".to_string(), |s| format!("{} MPa", short_number(s)));
    lines.push(Line::from(vec![key("σn"), Span::raw(sigma)]));
    lines.push(Line::from(vec![
        key("steps"),
        Span::raw(format!("{}  ({:.0}/s)", view.step, view.steps_per_second)),
    ]));
    lines.push(Line::from(vec![
        key("sim time"),
        Span::raw(format!("{:.4} s", view.sim_time_s)),
    ]));
    lines
}

fn error_span(relative_error: f64) -> Span<'static> {
    let style = if relative_error.abs() > ENERGY_ERROR_WARN {
        Style::default().fg(Color::Red)
    } else {
        Style::default().fg(Color::Green)
    };
    Span::styled(format!("{:.2}%", relative_error * 100.0), style)
}

fn energy_compact(energy: Option<&EnergyBalance>) -> Vec<Line<'static>> {
    let Some(e) = energy else {
        return vec![Line::from(vec![key("energy"), Span::raw("—")])];
    };
    vec![
        Line::raw(format!("Ek {:.2e}  Es {:.2e}", e.kinetic_j, e.strain_j)),
        Line::raw(format!("Ef {:.2e}  Ed {:.2e}", e.friction_j, e.damping_j)),
        Line::from(vec![
            Span::raw(format!("W  {:.2e}  error ", e.boundary_work_j)),
            error_span(e.relative_error),
        ]),
    ]
}

fn energy_full(energy: Option<&EnergyBalance>) -> Vec<Line<'static>> {
    let Some(e) = energy else {
        return vec![Line::raw("no energy balance yet")];
    };
    let row = |name: &str, v: f64| {
        Line::from(vec![
            Span::styled(format!("{name:<15}"), Style::default().fg(Color::DarkGray)),
            Span::raw(format!("{v:>10.3e}")),
        ])
    };
    vec![
        row("kinetic", e.kinetic_j),
        row("strain", e.strain_j),
        row("friction", e.friction_j),
        row("damping", e.damping_j),
        row("boundary work", e.boundary_work_j),
        Line::from(vec![
            Span::styled(
                format!("{:<15}", "balance error"),
                Style::default().fg(Color::DarkGray),
            ),
            error_span(e.relative_error),
        ]),
    ]
}
