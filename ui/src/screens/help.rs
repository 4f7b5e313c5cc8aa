//! The help overlay: every key, the current screen's section first.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget};

use super::centered;
use crate::app::Mode;
use crate::layout::RunLayout;

const EVERYWHERE: &[(&str, &str)] = &[
    ("? / F1", "this help; esc closes it"),
    ("q", "quit (asks while a run is in progress)"),
    ("Ctrl-C", "quit at once"),
];
const HOME: &[(&str, &str)] = &[
    ("↑↓ tab", "choose a preset or a recent run"),
    ("enter", "edit the preset / open the run"),
];
const PARAMS: &[(&str, &str)] = &[
    ("↑↓ tab", "move between fields"),
    ("←→ space", "change a choice"),
    ("type ⌫ del", "edit a number; del clears it"),
    ("enter", "next field; on Start run: start"),
    ("esc", "back to home"),
];
const RUN: &[(&str, &str)] = &[
    ("space", "pause / resume"),
    ("[N] s / n", "N steps, one without N (when paused)"),
    ("r", "to the next record (when paused)"),
    ("e", "export PNG frame and plots now"),
    ("c", "save a checkpoint"),
    ("esc", "back to home once the run is over"),
];

/// What the energy panel's last lines mean (a run with an energy ledger).
const ENERGY: &[(&str, &str)] = &[
    ("error", "|held + lost − came in| / came in: large"),
    ("", "while little has come in (a run's start),"),
    ("", "about 0.1-1% once settled; if it grows, the"),
    ("", "time step or the loading rate is too large"),
    ("formation", "what joints' fade-in let in, less exits"),
];

/// The run keys this kind of run offers.
fn run_keys(layout: &RunLayout) -> Vec<(&'static str, &'static str)> {
    RUN.iter()
        .copied()
        .filter(|(k, _)| match *k {
            "[N] s / n" | "r" => layout.single_step,
            "e" => layout.export,
            "c" => layout.checkpoints,
            _ => true,
        })
        .collect()
}

fn section(lines: &mut Vec<Line<'static>>, title: &str, keys: &[(&str, &str)]) {
    lines.push(Line::styled(
        title.to_string(),
        Style::default().add_modifier(Modifier::BOLD),
    ));
    for (k, what) in keys {
        lines.push(Line::from(vec![
            Span::styled(format!("  {k:<11}"), Style::default().fg(Color::Cyan)),
            Span::raw(what.to_string()),
        ]));
    }
}

pub(super) fn render(mode: Mode, layout: &RunLayout, area: Rect, buf: &mut Buffer) {
    let run = run_keys(layout);
    let mut sections = vec![("Home", HOME), ("Parameters", PARAMS), ("Run", &run[..])];
    let current = match mode {
        Mode::Home => 0,
        Mode::Params => 1,
        Mode::Run => 2,
    };
    let first = sections.remove(current);
    sections.insert(0, first);
    let energy = mode == Mode::Run && layout.energy;
    if energy {
        sections.insert(1, ("Energy balance", ENERGY));
    }
    // The current screen's sections always; the other screens' only where they fit.
    let own = 1 + usize::from(energy);
    let height_of = |s: &[(&str, &[(&str, &str)])]| -> usize {
        s.iter().map(|(_, k)| k.len() + 1).sum::<usize>() + EVERYWHERE.len() + 1 + 2
    };
    while sections.len() > own && height_of(&sections) > area.height as usize {
        sections.pop();
    }
    let mut lines = Vec::new();
    for (title, keys) in sections {
        section(&mut lines, title, keys);
    }
    section(&mut lines, "Everywhere", EVERYWHERE);
    let height = lines.len() as u16 + 2;
    let popup = centered(area, 58, height);
    Clear.render(popup, buf);
    Paragraph::new(lines)
        .block(
            Block::bordered()
                .title(" Keys ")
                .border_style(Style::default().fg(Color::Cyan)),
        )
        .render(popup, buf);
}
