//! The help popup (`?` or F1): every key, by where it works; in two columns on a wide screen,
//! in one that scrolls on a narrow or short one.

use crossterm::event::{KeyCode, KeyEvent};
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
    ("↑ ↓ k j", "row (or transfer line) above / below"),
    ("PgUp PgDn", "a page of rows up / down"),
    ("g G", "first (bottom) / last row"),
    ("Home 0  End $", "first / last needle"),
    ("b", "the other bed"),
    ("K T -", "set loop / tuck / float"),
    ("o Y D", "add a row above / duplicate / delete"),
    ("Enter", "find its symbol in the source"),
];

const RIGHT: &[Entry] = &[
    ("", "Source"),
    ("typing Enter", "insert (Enter keeps the indent)"),
    ("Backspace Del", "delete"),
    ("arrows Home End", "move"),
    ("PgUp PgDn", "a page up / down"),
    ("Esc", "back to the grid"),
    (":", "typed; Esc then : for commands"),
    ("", "Diagnostics"),
    ("↑ ↓ k j PgUp PgDn", "select"),
    ("g G Home End", "first / last"),
    ("Enter", "jump to its place"),
    ("f", "apply the fix of one marked [f]"),
    ("", "Preview"),
    ("h", "yarns / displacement heat map"),
    ("v", "seen from the front / the back"),
    ("z", "full screen / back to the panes"),
    ("", "Commands (after :)"),
    (":w :q :q! :wq", "save, quit, discard, both"),
    (":w FILE", "save as FILE, then edit it"),
    (":export FILE", ".obj .ply .json of the yarns"),
    (":render FILE", ".png .svg picture of the yarns"),
    ("", "Mouse"),
    ("click", "place the cursor, select"),
    ("wheel", "scroll the pane"),
    ("", "Questions"),
    ("s d Esc", "quit: save, discard, cancel"),
    ("r d Esc", "recovery: restore, delete, keep"),
    ("a o Esc", "repeated: all copies, this one, cancel"),
    ("", "FILE is read from the edited file's folder."),
    ("", "↑ ↓ PgUp PgDn scroll; other keys close."),
];

/// The narrowest screen that shows the two columns side by side; below it they are one
/// column, scrolled.
const TWO_COLUMNS: u16 = 104;

/// The help's own keys: the arrows, j k, PgUp PgDn, Home End scroll (from line `top`); any
/// other key closes it (false).
pub fn key(top: &mut usize, key: KeyEvent) -> bool {
    match key.code {
        KeyCode::Up | KeyCode::Char('k') => *top = top.saturating_sub(1),
        KeyCode::Down | KeyCode::Char('j') => *top += 1,
        KeyCode::PageUp => *top = top.saturating_sub(10),
        KeyCode::PageDown | KeyCode::Char(' ') => *top += 10,
        KeyCode::Home | KeyCode::Char('g') => *top = 0,
        KeyCode::End | KeyCode::Char('G') => *top = usize::MAX,
        _ => return false,
    }
    true
}

/// Draws the help from line `top`, which is kept inside the text.
pub fn draw(frame: &mut Frame, top: &mut usize) {
    let screen = frame.area();
    let two_columns = screen.width >= TWO_COLUMNS;
    let length = if two_columns {
        LEFT.len().max(RIGHT.len())
    } else {
        LEFT.len() + RIGHT.len()
    };
    let width = screen.width.min(TWO_COLUMNS);
    let height = (length as u16 + 2).min(screen.height);
    let area = Rect {
        x: screen.x + (screen.width - width) / 2,
        y: screen.y + (screen.height - height) / 2,
        width,
        height,
    };
    let visible = usize::from(height.saturating_sub(2));
    *top = (*top).min(length.saturating_sub(visible));
    let mut block = Block::bordered()
        .border_type(BorderType::Double)
        .title(" Keys · knitc edit ")
        .style(Style::new().fg(Color::White).bg(Color::Black));
    if visible < length {
        block = block.title_bottom(format!(
            " lines {}-{} of {length} · ↑ ↓ PgUp PgDn scroll · other keys close ",
            *top + 1,
            (*top + visible).min(length)
        ));
    }
    let inner = block.inner(area);
    frame.render_widget(Clear, area);
    frame.render_widget(block, area);
    let scroll = (u16::try_from(*top).unwrap_or(u16::MAX), 0);
    if two_columns {
        let [left, right] =
            Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)])
                .areas(inner);
        frame.render_widget(Paragraph::new(lines(LEFT)).scroll(scroll), left);
        frame.render_widget(Paragraph::new(lines(RIGHT)).scroll(scroll), right);
    } else {
        let mut all = lines(LEFT);
        all.extend(lines(RIGHT));
        frame.render_widget(Paragraph::new(all).scroll(scroll), inner);
    }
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
