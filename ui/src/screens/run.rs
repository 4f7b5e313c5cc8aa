//! The run screen: the history charts of the run's layout (one or two), the particle
//! picture, counters, the result, energy and the progress gauge.
//!
//! Under 120 × 34 the compact layout puts the charts side by side above the picture and a
//! condensed panel, so 80 × 24 still shows everything. Which panels appear, and what the
//! charts and readouts are called, is the [`RunLayout`](crate::RunLayout)'s.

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
        RunStatus::Preparing { .. } => Color::Magenta,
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

/// The charts of the layout side by side (`horizontal`) or stacked.
fn charts(view: &RunView, area: Rect, horizontal: bool, buf: &mut Buffer) {
    let Some(second) = second_chart(view) else {
        first_chart(view).render(area, buf);
        return;
    };
    let halves = [Constraint::Percentage(50), Constraint::Percentage(50)];
    let [a, b] = if horizontal {
        Layout::horizontal(halves).areas(area)
    } else {
        Layout::vertical(halves).areas(area)
    };
    first_chart(view).render(a, buf);
    second.render(b, buf);
}

fn picture(view: &RunView) -> ParticleCanvas<'_> {
    ParticleCanvas {
        layers: view.particles.as_ref(),
        live: view.status.in_progress(),
    }
}

/// A picture at least about as tall as wide (a compression sample, a disc) gets a full-
/// height column in the compact layout; a wide one (a joint band) the bottom row.
fn portrait_picture(view: &RunView) -> bool {
    view.particles.as_ref().is_some_and(|p| {
        let (w, h) = (
            p.x_range_mm[1] - p.x_range_mm[0],
            p.y_range_mm[1] - p.y_range_mm[0],
        );
        h >= 0.8 * w && h > 0.0
    })
}

fn compact(view: &RunView, area: Rect, buf: &mut Buffer) {
    let [gauge, body] = Layout::vertical([Constraint::Length(1), Constraint::Min(0)]).areas(area);
    progress(view, gauge, buf);
    let (top, picture_area, panel) = if portrait_picture(view) {
        let [left, right] =
            Layout::horizontal([Constraint::Percentage(70), Constraint::Percentage(30)])
                .areas(body);
        let [top, panel] =
            Layout::vertical([Constraint::Percentage(50), Constraint::Min(0)]).areas(left);
        (top, right, panel)
    } else {
        let [top, bottom] =
            Layout::vertical([Constraint::Percentage(50), Constraint::Min(0)]).areas(body);
        let [picture_area, panel] =
            Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)])
                .areas(bottom);
        (top, picture_area, panel)
    };
    charts(view, top, true, buf);
    picture(view).render(picture_area, buf);
    let mut lines = result_lines(view);
    lines.extend(counter_lines(view));
    if view.layout.energy {
        lines.extend(energy_compact(view.energy.as_ref()));
    }
    Paragraph::new(lines)
        .block(Block::bordered().title(" run "))
        .wrap(Wrap { trim: true })
        .render(panel, buf);
}

fn roomy(view: &RunView, area: Rect, buf: &mut Buffer) {
    let [body, gauge] = Layout::vertical([Constraint::Min(0), Constraint::Length(3)]).areas(area);
    let [charts_area, side] =
        Layout::horizontal([Constraint::Percentage(60), Constraint::Percentage(40)]).areas(body);
    charts(view, charts_area, false, buf);
    let counters = counter_lines(view);
    let result = result_lines(view);
    let mut rows = vec![
        Constraint::Min(0),
        Constraint::Length(counters.len() as u16 + 2),
    ];
    if view.layout.energy {
        rows.push(Constraint::Length(10));
    }
    if !result.is_empty() {
        rows.push(Constraint::Length(result.len() as u16 + 2));
    }
    let areas = Layout::vertical(rows).split(side);
    picture(view).render(areas[0], buf);
    Paragraph::new(counters)
        .block(Block::bordered().title(" run "))
        .wrap(Wrap { trim: true })
        .render(areas[1], buf);
    let mut next = 2;
    if view.layout.energy {
        Paragraph::new(energy_full(view.energy.as_ref()))
            .block(Block::bordered().title(" energy balance (J) "))
            .render(areas[next], buf);
        next += 1;
    }
    if !result.is_empty() {
        Paragraph::new(result)
            .block(Block::bordered().title(" result "))
            .wrap(Wrap { trim: true })
            .render(areas[next], buf);
    }
    let block = Block::bordered().title(" progress ");
    let inner = block.inner(gauge);
    block.render(gauge, buf);
    progress(view, inner, buf);
}

fn progress(view: &RunView, area: Rect, buf: &mut Buffer) {
    let eta = match (&view.status, view.eta_s) {
        (RunStatus::Finished, _) => "done".to_string(),
        (RunStatus::Preparing { .. }, _) => "preparing the specimen".to_string(),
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

fn first_chart(view: &RunView) -> HistoryChart<'_> {
    let labels = &view.layout.chart;
    HistoryChart {
        title: &labels.title,
        x_title: &labels.x_title,
        y_title: &labels.y_title,
        data: &view.first_series,
        x_extent: view.x,
        y_extent: view.y1,
        x_min_span: view.layout.x_min_span,
        color: Color::Yellow,
    }
}

fn second_chart(view: &RunView) -> Option<HistoryChart<'_>> {
    let labels = view.layout.second_chart.as_ref()?;
    Some(HistoryChart {
        title: &labels.title,
        x_title: &labels.x_title,
        y_title: &labels.y_title,
        data: &view.second_series,
        x_extent: view.x,
        y_extent: view.y2,
        x_min_span: view.layout.x_min_span,
        color: Color::Magenta,
    })
}

fn key(s: &str) -> Span<'static> {
    Span::styled(format!("{s:<9}"), Style::default().fg(Color::DarkGray))
}

/// The result the binary sent, bold: it is what the run was for.
fn result_lines(view: &RunView) -> Vec<Line<'static>> {
    let Some(result) = &view.result else {
        return Vec::new();
    };
    result
        .iter()
        .map(|r| {
            Line::from(vec![
                key(&r.label),
                Span::styled(
                    r.value.clone(),
                    Style::default().add_modifier(Modifier::BOLD),
                ),
            ])
        })
        .collect()
}

fn counter_lines(view: &RunView) -> Vec<Line<'static>> {
    let layout = &view.layout;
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
        Some((y, at)) => format!(
            "{} {} at {} {}",
            short_number(y),
            layout.y_unit,
            short_number(at),
            layout.x_unit
        ),
        None => "—".to_string(),
    };
    lines.push(Line::from(vec![key(&layout.peak_label), Span::raw(peak)]));
    if let Some((name, unit)) = &layout.level {
        let level = view
            .level()
            .map_or("—".to_string(), |s| format!("{} {unit}", short_number(s)));
        lines.push(Line::from(vec![key(name), Span::raw(level)]));
    }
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
        row("bond fracture", e.fracture_j),
        row("boundary work", e.boundary_work_j),
        row("joint formation", e.joint_formation_j),
        Line::from(vec![
            Span::styled(
                format!("{:<15}", "balance error"),
                Style::default().fg(Color::DarkGray),
            ),
            error_span(e.relative_error),
        ]),
    ]
}
