//! Asks before quitting would lose a run in progress.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget, Wrap};

use super::centered;
use crate::run_view::RunView;

pub(super) fn render(run: &RunView, area: Rect, buf: &mut Buffer) {
    let key = Style::default()
        .fg(Color::Cyan)
        .add_modifier(Modifier::BOLD);
    let (state, keep) = if run.status.is_preparing() {
        (
            "The specimen is still being prepared. Quitting stops the run before it starts."
                .to_string(),
            "To keep it: n, and let it start.",
        )
    } else {
        (
            format!(
                "The run is at {:.0}% (step {}).",
                run.progress * 100.0,
                run.step
            ),
            if run.layout.checkpoints {
                "Quitting saves it first (a checkpoint and the results so far): the home screen's recent runs continue it."
            } else {
                "To keep it: n, and let it finish."
            },
        )
    };
    let lines = vec![
        Line::raw(state),
        Line::raw(keep),
        Line::raw(""),
        Line::from(vec![
            Span::styled("y", key),
            Span::raw(if run.layout.checkpoints && !run.status.is_preparing() {
                " save and quit   "
            } else {
                " quit   "
            }),
            Span::styled("n", key),
            Span::raw(" / esc keep running"),
        ]),
    ];
    let popup = centered(area, 54, 8);
    Clear.render(popup, buf);
    Paragraph::new(lines)
        .wrap(Wrap { trim: true })
        .block(
            Block::bordered()
                .title(" Quit? ")
                .border_style(Style::default().fg(Color::Yellow)),
        )
        .render(popup, buf);
}
