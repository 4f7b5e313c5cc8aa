//! The parameter form: one row per field, its value, what is allowed, and the errors.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use crate::app::ParamsState;
use crate::field::FieldKind;
use crate::form::Form;

const VALUE_WIDTH: usize = 18;

impl Widget for &ParamsState {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let form = &self.form;
        let title = match &self.preset {
            Some(name) => format!(" Parameters: preset {name} "),
            None => " Parameters ".to_string(),
        };
        let block = Block::bordered().title(title);
        let inner = block.inner(area);
        block.render(area, buf);

        let rows = form.spec.fields.len() as u16 + 2;
        let [fields_area, messages_area] =
            Layout::vertical([Constraint::Length(rows), Constraint::Min(0)]).areas(inner);
        let label_width = form
            .spec
            .fields
            .iter()
            .map(|f| label_text(&f.label, &f.unit).chars().count())
            .max()
            .unwrap_or(0);
        let mut lines: Vec<Line> = (0..form.spec.fields.len())
            .map(|i| field_line(form, i, label_width))
            .collect();
        lines.push(Line::raw(""));
        lines.push(start_line(form));
        Paragraph::new(lines).render(fields_area, buf);

        let mut messages: Vec<Line> = Vec::new();
        if let Some(e) = &self.estimate {
            messages.push(Line::from(vec![
                Span::styled("Cost ", Style::default().add_modifier(Modifier::BOLD)),
                Span::styled(e.clone(), Style::default().fg(Color::Cyan)),
            ]));
        }
        // What the chosen options give (a quality's measured accuracy), field by field.
        for (field, text) in form.spec.fields.iter().zip(&form.texts) {
            if let Some(note) = field.note(text) {
                messages.push(Line::from(vec![
                    Span::styled(
                        format!("{} {text} ", field.label),
                        Style::default().add_modifier(Modifier::BOLD),
                    ),
                    Span::styled(note.to_string(), Style::default().fg(Color::Gray)),
                ]));
            }
        }
        let errors = form.errors();
        // The focused field's error first (it is the one being typed), then the others.
        let mut ordered: Vec<_> = errors.iter().filter(|(i, _)| *i == form.focus).collect();
        ordered.extend(errors.iter().filter(|(i, _)| *i != form.focus));
        for (_, e) in ordered {
            messages.push(Line::styled(
                format!("✗ {e}"),
                Style::default().fg(Color::Red),
            ));
        }
        if let Some(notice) = &self.notice {
            messages.push(Line::styled(
                notice.clone(),
                Style::default()
                    .fg(Color::Yellow)
                    .add_modifier(Modifier::BOLD),
            ));
        }
        Paragraph::new(messages)
            .wrap(Wrap { trim: true })
            .render(messages_area, buf);
    }
}

fn label_text(label: &str, unit: &str) -> String {
    if unit.is_empty() {
        label.to_string()
    } else {
        format!("{label} ({unit})")
    }
}

fn field_line(form: &Form, i: usize, label_width: usize) -> Line<'static> {
    let field = &form.spec.fields[i];
    let focused = form.focus == i;
    let enabled = form.is_enabled(i);
    let error = form.error(i);
    let marker = if focused { "▶ " } else { "  " };
    let label = format!(
        "{marker}{:<label_width$}  ",
        label_text(&field.label, &field.unit)
    );
    let text = &form.texts[i];
    let (value, hint) = match &field.kind {
        FieldKind::Choice { options } => {
            let pos = options.iter().position(|o| o == text).map_or(0, |p| p + 1);
            let value = if focused {
                format!("◀ {text} ▶")
            } else {
                text.clone()
            };
            (value, format!("{pos} of {}", options.len()))
        }
        _ => {
            let value = if focused {
                format!("{text}▏")
            } else {
                text.clone()
            };
            (value, field.allowed())
        }
    };
    let value = format!("{value:<VALUE_WIDTH$}");
    if !enabled {
        let cond = field
            .enabled_when
            .as_ref()
            .map(|c| {
                let by = form.spec.fields.iter().find(|f| f.key == c.key);
                let by = by.map_or(c.key.as_str(), |f| f.label.as_str());
                format!("only when {by} is {}", c.equals)
            })
            .unwrap_or_default();
        let dim = Style::default().fg(Color::DarkGray);
        return Line::from(vec![
            Span::styled(label, dim),
            Span::styled(format!("{:<VALUE_WIDTH$}", "—"), dim),
            Span::styled(format!("  {cond}"), dim),
        ]);
    }
    let label_style = if focused {
        Style::default().add_modifier(Modifier::BOLD)
    } else {
        Style::default()
    };
    let mut value_style = match error {
        Some(_) => Style::default().fg(Color::Red),
        None => Style::default().fg(Color::Cyan),
    };
    if focused {
        value_style = value_style.add_modifier(Modifier::REVERSED);
    }
    let mark = if error.is_some() { "✗" } else { " " };
    Line::from(vec![
        Span::styled(label, label_style),
        Span::styled(value, value_style),
        Span::styled(mark.to_string(), Style::default().fg(Color::Red)),
        Span::styled(format!(" {hint}"), Style::default().fg(Color::DarkGray)),
    ])
}

fn start_line(form: &Form) -> Line<'static> {
    let focused = form.focus == form.start_row();
    let invalid = form.errors().len();
    let mut style = if invalid == 0 {
        Style::default()
            .fg(Color::Green)
            .add_modifier(Modifier::BOLD)
    } else {
        Style::default().fg(Color::DarkGray)
    };
    if focused {
        style = style.add_modifier(Modifier::REVERSED);
    }
    let marker = if focused { "▶ " } else { "  " };
    let note = match invalid {
        0 => "  enter starts the run".to_string(),
        1 => "  1 field invalid: fix it to start".to_string(),
        n => format!("  {n} fields invalid: fix them to start"),
    };
    Line::from(vec![
        Span::raw(marker),
        Span::styled("[ Start run ]", style),
        Span::styled(note, Style::default().fg(Color::DarkGray)),
    ])
}
