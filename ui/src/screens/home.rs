//! Home: the preset groups supplied by the binary, and the runs found on disk.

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
            Layout::vertical([Constraint::Percentage(60), Constraint::Percentage(40)]).areas(area)
        };
        self.render_groups(presets_area, buf);
        let recent: Vec<ListItem> = self
            .recent_runs
            .iter()
            .map(|r| {
                ListItem::new(Line::from(vec![
                    Span::styled(
                        r.out_dir.display().to_string(),
                        Style::default().add_modifier(Modifier::BOLD),
                    ),
                    Span::raw("  "),
                    Span::raw(r.date.clone()),
                    Span::raw("  "),
                    Span::raw(r.result.clone().unwrap_or_else(|| "no result".into())),
                ]))
            })
            .collect();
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

impl HomeState {
    /// The groups stacked: the first takes what the others leave, each other one is as
    /// tall as its list (they are short: the laboratory tests).
    fn render_groups(&self, area: Rect, buf: &mut Buffer) {
        if self.groups.is_empty() {
            list(
                " Presets ",
                Vec::new(),
                "No presets were supplied.",
                false,
                0,
                area,
                buf,
            );
            return;
        }
        let rows: Vec<Constraint> = self
            .groups
            .iter()
            .enumerate()
            .map(|(g, group)| {
                if g == 0 {
                    Constraint::Min(3)
                } else {
                    Constraint::Length(group.presets.len().max(1) as u16 + 2)
                }
            })
            .collect();
        let areas = Layout::vertical(rows).split(area);
        for (g, (group, area)) in self.groups.iter().zip(areas.iter()).enumerate() {
            let items: Vec<ListItem> = group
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
            list(
                &format!(" {} ", group.title),
                items,
                "None.",
                self.focus == HomeFocus::Presets(g),
                self.preset_index.get(g).copied().unwrap_or(0),
                *area,
                buf,
            );
        }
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
