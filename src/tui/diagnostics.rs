//! The diagnostics pane: its selection and scroll state, its keys (select, jump, apply a fix)
//! and its drawing — one line per problem of the file (with its line and column), then the
//! relaxation's; the selected one is jumped to with Enter or a click, and one marked `[f]` is
//! fixed with `f`.

use std::time::Instant;

use crossterm::event::{KeyCode, KeyEvent};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::Block;

use super::app::{App, MessageKind, Pane};
use super::buffer::ChangeKind;
use super::grid::border;
use super::source::Follow;
use crate::diagnostics::count;

/// The diagnostics pane's own state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DiagnosticsPane {
    pub selected: usize,
    pub top: usize,
    /// The inner area in the last frame.
    pub area: Rect,
}

impl DiagnosticsPane {
    /// Scrolls by the mouse wheel.
    pub fn scroll(&mut self, up: bool) {
        self.top = if up {
            self.top.saturating_sub(3)
        } else {
            self.top + 3
        };
    }
}

impl App {
    pub(super) fn diagnostics_key(&mut self, key: KeyEvent, now: Instant) {
        let count = self.diagnostic_count();
        if count == 0 {
            return;
        }
        let page = (self.diagnostics.area.height as usize).max(1);
        let selected = &mut self.diagnostics.selected;
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => *selected = selected.saturating_sub(1),
            KeyCode::Down | KeyCode::Char('j') => *selected = (*selected + 1).min(count - 1),
            KeyCode::PageUp => *selected = selected.saturating_sub(page),
            KeyCode::PageDown => *selected = (*selected + page).min(count - 1),
            KeyCode::Home | KeyCode::Char('g') => *selected = 0,
            KeyCode::End | KeyCode::Char('G') => *selected = count - 1,
            KeyCode::Enter => self.jump_to_diagnostic(),
            KeyCode::Char('f') => self.apply_fix(now),
            _ => self.say(
                MessageKind::Info,
                super::app::no_such_key(key, "the diagnostics"),
            ),
        }
    }

    /// Applies the selected diagnostic's fix to the text, as one undoable edit.
    fn apply_fix(&mut self, now: Instant) {
        if self.check.generation != self.generation {
            self.run_check();
        }
        let fix = self
            .check
            .diagnostics
            .get(self.diagnostics.selected)
            .and_then(|d| d.fix);
        let Some((range, text)) = fix.and_then(|fix| fix.edit(self.buffer.text())) else {
            self.say(
                MessageKind::Info,
                "this diagnostic has no fix to apply (those that have one are marked [f])"
                    .to_owned(),
            );
            return;
        };
        let first = self.buffer.position(range.start).0 + 1;
        let last = self.buffer.position(range.end).0 + 1;
        self.buffer
            .replace(range.clone(), &text, ChangeKind::Single, None);
        self.source.cursor = range.start;
        self.source.goal_column = None;
        self.source.view.follow = Follow::Cursor;
        let lines = if first == last {
            format!("line {first}")
        } else {
            format!("lines {first}-{last}")
        };
        self.say(
            MessageKind::Info,
            format!("wrapped {lines} in `course {{ }}` (u undoes)"),
        );
        self.edited(true, now);
    }

    /// Puts the text cursor at the selected diagnostic's place and focuses the source.
    pub(super) fn jump_to_diagnostic(&mut self) {
        let Some(diagnostic) = self.all_diagnostics().nth(self.diagnostics.selected) else {
            return;
        };
        let located = self.diagnostics.selected < self.check.diagnostics.len();
        let offset = diagnostic.span.start as usize;
        let help = diagnostic.help.clone();
        let fixable = diagnostic.fix.is_some();
        if located && self.check.generation == self.generation {
            let text = self.buffer.text();
            let mut offset = offset.min(text.len());
            while !text.is_char_boundary(offset) {
                offset -= 1;
            }
            self.source.cursor = offset;
            self.source.goal_column = None;
            self.focus(Pane::Source);
        }
        if let Some(help) = help {
            let key = match (fixable, self.focus) {
                (false, _) => "",
                (true, Pane::Diagnostics) => " (f applies the fix)",
                (true, _) => " (Tab back, then f applies the fix)",
            };
            self.say(MessageKind::Info, format!("help: {help}{key}"));
        }
    }
}

pub fn draw(frame: &mut Frame, area: Rect, app: &mut App) {
    let focused = app.focus == Pane::Diagnostics;
    let all: Vec<_> = app.all_diagnostics().cloned().collect();
    let (errors, warnings) = count(&all);
    let block = Block::bordered()
        .title(format!(
            " Diagnostics · {errors} error{} · {warnings} warning{} ",
            plural(errors),
            plural(warnings)
        ))
        .border_style(border(focused));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    app.diagnostics.area = inner;
    let height = inner.height as usize;
    if height == 0 {
        return;
    }
    let buffer = frame.buffer_mut();
    if all.is_empty() {
        buffer.set_string(
            inner.x,
            inner.y,
            "No problems.",
            Style::new().fg(Color::Green),
        );
        return;
    }
    let selected = app.diagnostics.selected.min(all.len() - 1);
    if focused {
        if selected < app.diagnostics.top {
            app.diagnostics.top = selected;
        } else if selected >= app.diagnostics.top + height {
            app.diagnostics.top = selected + 1 - height;
        }
    }
    app.diagnostics.top = app.diagnostics.top.min(all.len().saturating_sub(height));
    let file_count = app.check.diagnostics.len();
    for (i, diagnostic) in all
        .iter()
        .enumerate()
        .skip(app.diagnostics.top)
        .take(height)
    {
        let (mark, color) = if diagnostic.is_error() {
            ("error", Color::LightRed)
        } else {
            ("warning", Color::Yellow)
        };
        let place = if i < file_count {
            let (line, column) = app.check.source.line_column(diagnostic.span.start);
            format!("{line}:{column}")
        } else {
            "relax".to_owned()
        };
        let fix = if diagnostic.fix.is_some() { "[f] " } else { "" };
        let text = format!("{mark:<7} {place:>7}  {fix}{}", diagnostic.message);
        let mut style = Style::new().fg(color);
        if i == selected && focused {
            style = style.add_modifier(Modifier::REVERSED);
        }
        let y = inner.y + (i - app.diagnostics.top) as u16;
        buffer.set_stringn(inner.x, y, text, inner.width as usize, style);
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// The diagnostic on a screen line of the pane.
pub fn index_at(app: &App, y: u16) -> Option<usize> {
    let inner = app.diagnostics.area;
    if y < inner.y || y >= inner.bottom() {
        return None;
    }
    let index = app.diagnostics.top + (y - inner.y) as usize;
    (index < app.diagnostic_count()).then_some(index)
}
