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

/// The smallest terminal every screen is laid out for.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// Draws the whole interface into a frame.
pub fn draw(app: &App, frame: &mut Frame) {
    frame.render_widget(app, frame.area());
}

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
            too_small(area, buf);
            return;
        }
        let [header, body, footer] = Layout::vertical([
            Constraint::Length(1),
            Constraint::Min(0),
            Constraint::Length(1),
        ])
        .areas(area);
        header_line(self).render(header, buf);
        match self.mode {
            Mode::Home => self.home.render(body, buf),
            Mode::Params => self.params.render(body, buf),
            Mode::Run => self.run.render(body, buf),
        }
        footer_line(self).render(footer, buf);
        match self.overlay {
            Some(Overlay::Help) => help::render(self.mode, area, buf),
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

fn header_line(app: &App) -> Line<'static> {
    let title = Style::default().add_modifier(Modifier::BOLD);
    let mut spans = vec![Span::styled(" Shearbox", title), Span::raw(" · ")];
    match app.mode {
        Mode::Home => spans.push(Span::raw("home")),
        Mode::Params => spans.push(Span::raw("parameters")),
        Mode::Run => {
            spans.push(Span::raw(app.run.title.clone()));
            spans.push(Span::raw(" · "));
            spans.push(run::status_span(&app.run.status));
        }
    }
    Line::from(spans)
}

fn footer_line(app: &App) -> Line<'static> {
    if let Some(notice) = &app.notice {
        return Line::from(Span::styled(
            format!(" {notice}"),
            Style::default().fg(Color::Yellow),
        ));
    }
    let hints = match app.mode {
        Mode::Home => "↑↓ select  tab switch list  enter open  ? help  q quit",
        Mode::Params => {
            "↑↓ move  ←→ choose  type/⌫ edit  del clear  enter next/start  esc back  F1 help"
        }
        Mode::Run if app.run_in_progress() => {
            "space pause/resume  s step  e export  c checkpoint  ? help  q quit"
        }
        Mode::Run => "e export  esc home  ? help  q quit",
    };
    Line::from(Span::styled(
        format!(" {hints}"),
        Style::default().fg(Color::DarkGray),
    ))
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
