//! The help popup (`?` or F1): every key, by where it works.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, BorderType, Clear, Paragraph};

/// A heading (empty keys) or a key and what it does.
type Entry = (&'static str, &'static str);

const LEFT: &[Entry] = &[
    ("", "Everywhere"),
    ("Tab Shift-Tab", "next / previous pane"),
    ("Ctrl-S", "save (atomically)"),
    ("Ctrl-Q Ctrl-C", "quit (asks if unsaved)"),
    ("Ctrl-Z", "undo"),
    ("Ctrl-Y Ctrl-R", "redo"),
    ("F1", "this help"),
    ("", "Grid, diagnostics, preview"),
    ("?", "this help"),
    (":", "command line (below)"),
    ("u", "undo"),
    ("q", "quit (asks if unsaved)"),
    ("", "Grid"),
    ("← → h l", "previous / next unit (f1 b1 f2 …)"),
    ("↑ ↓ k j", "row above / below"),
    ("PgUp PgDn", "a page of rows up / down"),
    ("g G", "first (bottom) / last row"),
    ("Home 0  End $", "first / last needle"),
    ("b", "the other bed"),
    ("K T -", "set loop / tuck / float"),
    ("Enter", "show the symbol in the source"),
];

const RIGHT: &[Entry] = &[
    ("", "Source"),
    ("typing Enter", "insert (Enter keeps the indent)"),
    ("Backspace Del", "delete"),
    ("arrows Home End", "move"),
    ("PgUp PgDn", "a page up / down"),
    ("Esc", "back to the grid"),
    ("", "Diagnostics"),
    ("↑ ↓ k j PgUp PgDn", "select"),
    ("g G Home End", "first / last"),
    ("Enter", "jump to its place"),
    ("f", "apply the fix of one marked [f]"),
    ("", "Preview"),
    ("m", "masses / displacement heat map"),
    ("", "Commands (after :)"),
    (":w :q :q! :wq", "save, quit, discard, both"),
    (":export FILE", ".obj .ply .json of the yarns"),
    (":render FILE", ".png .svg picture of the yarns"),
    ("", "Mouse"),
    ("click", "place the cursor, select"),
    ("wheel", "scroll the pane"),
    ("", "Questions"),
    ("s d Esc", "quit: save, discard, cancel"),
    ("r d Esc", "recovery: restore, delete, keep"),
    ("", "Any key closes this help."),
];

pub fn draw(frame: &mut Frame) {
    let screen = frame.area();
    let width = screen.width.min(104);
    let height = (LEFT.len().max(RIGHT.len()) as u16 + 2).min(screen.height);
    let area = Rect {
        x: screen.x + (screen.width - width) / 2,
        y: screen.y + (screen.height - height) / 2,
        width,
        height,
    };
    let block = Block::bordered()
        .border_type(BorderType::Double)
        .title(" Keys · knitc edit ")
        .style(Style::new().fg(Color::White).bg(Color::Black));
    let inner = block.inner(area);
    frame.render_widget(Clear, area);
    frame.render_widget(block, area);
    let [left, right] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(inner);
    frame.render_widget(Paragraph::new(lines(LEFT)), left);
    frame.render_widget(Paragraph::new(lines(RIGHT)), right);
}

fn lines(entries: &[Entry]) -> Vec<Line<'static>> {
    let width = entries
        .iter()
        .map(|(k, _)| k.chars().count())
        .max()
        .unwrap_or(0);
    entries
        .iter()
        .map(|&(keys, action)| {
            if keys.is_empty() {
                Line::styled(
                    action,
                    Style::new().fg(Color::Yellow).add_modifier(Modifier::BOLD),
                )
            } else {
                let pad = width - keys.chars().count();
                Line::from(vec![
                    Span::styled(
                        format!(" {keys}{} ", " ".repeat(pad)),
                        Style::new().fg(Color::Cyan),
                    ),
                    Span::raw(action),
                ])
            }
        })
        .collect()
}
