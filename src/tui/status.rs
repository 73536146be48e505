//! The status bar: the file and its modified mark, the grid cursor, the counts of errors and
//! warnings, the relaxation's state; below them the last message.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use super::app::{App, MessageKind, Pane, RelaxState};
use crate::diagnostics::count;

pub fn draw(frame: &mut Frame, area: Rect, app: &App) {
    let bar = Style::new().bg(Color::Rgb(30, 30, 40)).fg(Color::Gray);
    let modified = if app.buffer.is_modified() { " [+]" } else { "" };
    let cursor = app.grid.cursor;
    let all: Vec<_> = app.all_diagnostics().cloned().collect();
    let (errors, warnings) = count(&all);
    let spans = vec![
        Span::styled(
            format!(" {}{modified} ", app.name),
            Style::new().add_modifier(Modifier::BOLD).fg(Color::White),
        ),
        Span::raw("│ "),
        Span::raw(match app.grid.events {
            Some(before) => format!("transfers before row {} ", before + 1),
            None => format!(
                "row {} · needle {} · {} ",
                cursor.row + 1,
                cursor.needle,
                cursor.bed.name()
            ),
        }),
        Span::raw("│ "),
        Span::styled(
            format!("{errors} E "),
            Style::new().fg(if errors > 0 {
                Color::LightRed
            } else {
                Color::Gray
            }),
        ),
        Span::styled(
            format!("{warnings} W "),
            Style::new().fg(if warnings > 0 {
                Color::Yellow
            } else {
                Color::Gray
            }),
        ),
        Span::raw("│ "),
        relaxation(app),
    ];
    let message = match &app.message {
        Some(message) => {
            let color = match message.kind {
                MessageKind::Info => Color::Cyan,
                MessageKind::Warning => Color::Yellow,
                MessageKind::Error => Color::LightRed,
            };
            Span::styled(format!(" {}", message.text), Style::new().fg(color))
        }
        None => Span::styled(hint(app.focus), Style::new().fg(Color::DarkGray)),
    };
    let lines = vec![Line::from(spans), Line::from(message)];
    frame.render_widget(Paragraph::new(lines).style(bar), area);
}

/// The keys of the focused pane, when there is no message.
fn hint(focus: Pane) -> &'static str {
    match focus {
        Pane::Grid => {
            " K T - set · arrows move · b bed · Enter find in source · : command · ? help"
        }
        Pane::Source => " typing edits · Esc to the grid, then : for commands · Tab next pane",
        Pane::Diagnostics => " ↑ ↓ select · Enter go to its place · f apply its [f] fix · ? help",
        Pane::Preview => " h yarns / heat map · v front / back · z full screen · Tab next pane",
    }
}

fn relaxation(app: &App) -> Span<'static> {
    let (text, color) = match &app.relax {
        RelaxState::Waiting => ("relax: waiting for edits".to_owned(), Color::Gray),
        RelaxState::Blocked => ("relax: errors in the file".to_owned(), Color::LightRed),
        RelaxState::Running {
            solver,
            step,
            max_steps,
            residual,
        } => {
            let text = if *max_steps == 0 {
                "relaxing…".to_owned()
            } else {
                format!("relaxing: {solver} step {step}/{max_steps} r={residual:.1e}")
            };
            (text, Color::Cyan)
        }
        RelaxState::Done => match &app.relaxed {
            Some(p) if p.stats.converged => {
                (format!("relaxed ✓ {} steps", p.stats.steps), Color::Green)
            }
            Some(p) => (
                format!("relaxed, not converged r={:.1e}", p.stats.residual),
                Color::Yellow,
            ),
            None => ("relaxed".to_owned(), Color::Green),
        },
        RelaxState::Failed => ("relax: failed".to_owned(), Color::LightRed),
        RelaxState::Crashed => ("relax: crashed".to_owned(), Color::LightRed),
    };
    Span::styled(text, Style::new().fg(color))
}
