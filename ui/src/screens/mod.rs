//! Drawing: read-only views of [`App`], one file per screen.
//!
//! Every screen fits 80 × 24; bigger terminals get roomier layouts (see `run.rs`).

mod help;
mod home;
mod params;
mod quit;
mod run;

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget, Wrap};

use crate::app::{App, Mode, Overlay};
use crate::telemetry::RunStatus;

/// The smallest terminal every screen is laid out for.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// Below the smallest size: only the "too small" message is drawn (and, `App::too_small`,
/// no key but Ctrl-C acts).
pub fn is_too_small(area: Rect) -> bool {
    area.width < MIN_WIDTH || area.height < MIN_HEIGHT
}

/// Draws the whole interface into a frame.
pub fn draw(app: &App, frame: &mut Frame) {
    frame.render_widget(app, frame.area());
}

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        if is_too_small(area) {
            too_small(area, buf);
            return;
        }
        // A notice longer than the screen is wide (a checkpoint's path, a refusal's reason)
        // wraps onto up to three lines instead of being cut.
        let footer_rows = self.notice.as_ref().map_or(1, |n| {
            let chars = n.chars().count() as u16 + 1;
            chars.div_ceil(area.width.max(1)).clamp(1, 3)
        });
        let [header, body, footer] = Layout::vertical([
            Constraint::Length(1),
            Constraint::Min(0),
            Constraint::Length(footer_rows),
        ])
        .areas(area);
        header_line(self, header.width).render(header, buf);
        match self.mode {
            Mode::Home => self.home.render(body, buf),
            Mode::Params => self.params.render(body, buf),
            Mode::Run => self.run.render(body, buf),
        }
        Paragraph::new(footer_line(self))
            .wrap(Wrap { trim: false })
            .render(footer, buf);
        match self.overlay {
            Some(Overlay::Help) => help::render(self.mode, &self.run.layout, area, buf),
            Some(Overlay::ConfirmQuit) => quit::render(&self.run, area, buf),
            None => {}
        }
    }
}

fn too_small(area: Rect, buf: &mut Buffer) {
    let text = format!(
        "Terminal too small: {}×{}. Shearbox needs at least {MIN_WIDTH}×{MIN_HEIGHT}. \
         Ctrl-C quits.",
        area.width, area.height
    );
    Paragraph::new(text)
        .wrap(Wrap { trim: true })
        .render(area, buf);
}

/// The header; on the run screen a long title is cut short (`…`) so the status, which
/// matters more, always shows.
fn header_line(app: &App, width: u16) -> Line<'static> {
    let title = Style::default().add_modifier(Modifier::BOLD);
    let mut spans = vec![Span::styled(" Shearbox", title), Span::raw(" · ")];
    match app.mode {
        Mode::Home => spans.push(Span::raw("home")),
        Mode::Params => spans.push(Span::raw("parameters")),
        Mode::Run => {
            let status = run::status_span(&app.run.status);
            let fixed = " Shearbox ·  · ".chars().count() + status.content.chars().count();
            let room = (width as usize).saturating_sub(fixed);
            spans.push(Span::raw(shorten(&app.run.title, room)));
            spans.push(Span::raw(" · "));
            spans.push(status);
        }
    }
    Line::from(spans)
}

/// `text`, or its start and `…` when it has more than `max` characters.
fn shorten(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        return text.to_string();
    }
    let mut s: String = text.chars().take(max.saturating_sub(1)).collect();
    s.push('…');
    s
}

fn footer_line(app: &App) -> Line<'static> {
    if let Some(notice) = &app.notice {
        return Line::from(Span::styled(
            format!(" {notice}"),
            Style::default().fg(Color::Yellow),
        ));
    }
    let hints = match app.mode {
        Mode::Home => "↑↓ select  tab switch list  enter open  ? help  q quit".to_string(),
        Mode::Params => {
            "↑↓ move  ←→ choose  type/⌫ edit  del clear  enter next/start  esc back  F1 help"
                .to_string()
        }
        Mode::Run => run_hints(app),
    };
    Line::from(Span::styled(
        format!(" {hints}"),
        Style::default().fg(Color::DarkGray),
    ))
}

/// The run screen's keys: only those that do something now, for this kind of run (no
/// step, export or checkpoint while the specimen is being prepared).
fn run_hints(app: &App) -> String {
    let layout = &app.run.layout;
    let mut keys: Vec<&str> = Vec::new();
    if app.run_in_progress() {
        keys.push("space pause/resume");
        if !app.run.status.is_preparing() {
            if layout.single_step && app.run.status == RunStatus::Paused {
                keys.push("s step");
                keys.push("r record");
            }
            if layout.export {
                keys.push("e export");
            }
            if layout.checkpoints {
                keys.push("c checkpoint");
            }
        }
    } else {
        if layout.export {
            keys.push("e export");
        }
        keys.push("esc home");
    }
    keys.extend(["? help", "q quit"]);
    keys.join("  ")
}

/// A box of at most `width` × `height` centred in `area`, for overlays.
pub(crate) fn centered(area: Rect, width: u16, height: u16) -> Rect {
    let w = width.min(area.width);
    let h = height.min(area.height);
    Rect::new(
        area.x + (area.width - w) / 2,
        area.y + (area.height - h) / 2,
        w,
        h,
    )
}
