//! Home: the presets supplied by the binary, and the runs found on disk.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, List, ListItem, ListState, Paragraph, StatefulWidget, Widget};

use crate::app::{HomeFocus, HomeState};

/// Wide terminals show the two lists side by side.
const SIDE_BY_SIDE_WIDTH: u16 = 120;

impl Widget for &HomeState {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let [presets_area, recent_area] = if area.width >= SIDE_BY_SIDE_WIDTH {
            Layout::horizontal([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(area)
        } else {
            Layout::vertical([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(area)
        };
        let presets: Vec<ListItem> = self
            .presets
            .iter()
            .map(|p| {
                ListItem::new(Line::from(vec![
                    Span::styled(
                        p.name.clone(),
                        Style::default().add_modifier(Modifier::BOLD),
                    ),
                    Span::raw("  "),
                    Span::raw(p.description.clone()),
                ]))
            })
            .collect();
        let recent: Vec<ListItem> = self
            .recent_runs
            .iter()
            .map(|r| {
                let peak = match r.peak_shear_stress_mpa {
                    Some(tau) => format!("peak τ {tau:.2} MPa"),
                    None => "peak τ unknown".to_string(),
                };
                ListItem::new(Line::from(vec![
                    Span::styled(
                        r.out_dir.display().to_string(),
                        Style::default().add_modifier(Modifier::BOLD),
                    ),
                    Span::raw("  "),
                    Span::raw(r.date.clone()),
                    Span::raw("  "),
                    Span::raw(peak),
                ]))
            })
            .collect();
        list(
            " Presets: enter edits the parameters ",
            presets,
            "No presets were supplied.",
            self.focus == HomeFocus::Presets,
            self.preset_index,
            presets_area,
            buf,
        );
        list(
            " Recent runs: enter opens ",
            recent,
            "No runs yet: finished runs appear here.",
            self.focus == HomeFocus::Recent,
            self.recent_index,
            recent_area,
            buf,
        );
    }
}

fn list(
    title: &str,
    items: Vec<ListItem>,
    empty: &str,
    focused: bool,
    selected: usize,
    area: Rect,
    buf: &mut Buffer,
) {
    let border = if focused {
        Style::default().fg(Color::Cyan)
    } else {
        Style::default().fg(Color::DarkGray)
    };
    let block = Block::bordered()
        .title(title.to_string())
        .border_style(border);
    if items.is_empty() {
        Paragraph::new(empty.to_string())
            .style(Style::default().fg(Color::DarkGray))
            .block(block)
            .render(area, buf);
        return;
    }
    let highlight = if focused {
        Style::default().bg(Color::Cyan).fg(Color::Black)
    } else {
        Style::default().add_modifier(Modifier::BOLD)
    };
    // The selection lives in the app; a fresh ListState per frame keeps drawing read-only.
    let mut state = ListState::default().with_selected(Some(selected));
    StatefulWidget::render(
        List::new(items)
            .block(block)
            .highlight_style(highlight)
            .highlight_symbol("▶ "),
        area,
        buf,
        &mut state,
    );
}
