//! The source pane: its text cursor and scroll state, its keys (typing, deleting, moving) and
//! its drawing — the text with line numbers, the chart of the grid cursor's unit highlighted
//! (its one symbol brighter), error places underlined, and the text cursor.

use std::ops::Range;
use std::time::Instant;

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::Block;

use super::app::{App, Pane};
use super::buffer::ChangeKind;
use super::grid::{GridCursor, border};
use super::locate::{Place, unit_at};

/// What the source pane scrolls to at the next frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Follow {
    Nothing,
    /// The text cursor.
    Cursor,
    /// The symbol of the grid cursor's unit.
    Unit,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SourceView {
    pub top: usize,
    pub left: usize,
    pub follow: Follow,
}

/// The source pane's own state.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SourcePane {
    /// Byte offset of the text cursor.
    pub cursor: usize,
    /// The column Up and Down keep to.
    pub goal_column: Option<usize>,
    pub view: SourceView,
    /// The inner area in the last frame.
    pub area: Rect,
}

impl Default for SourcePane {
    fn default() -> SourcePane {
        SourcePane {
            cursor: 0,
            goal_column: None,
            view: SourceView {
                top: 0,
                left: 0,
                follow: Follow::Unit,
            },
            area: Rect::default(),
        }
    }
}

impl SourcePane {
    /// Scrolls by the mouse wheel.
    pub fn scroll(&mut self, up: bool) {
        self.view.top = if up {
            self.view.top.saturating_sub(3)
        } else {
            self.view.top + 3
        };
        self.view.follow = Follow::Nothing;
    }
}

impl App {
    pub(super) fn source_key(&mut self, key: KeyEvent, now: Instant) {
        let text_len = self.buffer.text().len();
        let (line, column) = self.buffer.position(self.source.cursor);
        let page = (self.source.area.height as usize).max(2) - 1;
        let goal = self.source.goal_column.unwrap_or(column);
        let mut vertical = false;
        match key.code {
            KeyCode::Esc => {
                self.focus(Pane::Grid);
                return;
            }
            KeyCode::Char(c) if !key.modifiers.contains(KeyModifiers::ALT) => {
                let mut bytes = [0u8; 4];
                self.replace_at_cursor(
                    self.source.cursor..self.source.cursor,
                    c.encode_utf8(&mut bytes),
                    ChangeKind::Typing,
                    now,
                );
                return;
            }
            KeyCode::Enter => {
                let indent: String = self
                    .buffer
                    .line(line)
                    .chars()
                    .take_while(|c| *c == ' ' || *c == '\t')
                    .collect();
                self.replace_at_cursor(
                    self.source.cursor..self.source.cursor,
                    &format!("\n{indent}"),
                    ChangeKind::Single,
                    now,
                );
                return;
            }
            KeyCode::Backspace if self.source.cursor > 0 => {
                let start = self.buffer.previous_boundary(self.source.cursor);
                self.replace_at_cursor(start..self.source.cursor, "", ChangeKind::Deleting, now);
                return;
            }
            KeyCode::Delete if self.source.cursor < text_len => {
                let end = self.buffer.next_boundary(self.source.cursor);
                self.replace_at_cursor(self.source.cursor..end, "", ChangeKind::Deleting, now);
                return;
            }
            KeyCode::Left => self.source.cursor = self.buffer.previous_boundary(self.source.cursor),
            KeyCode::Right => self.source.cursor = self.buffer.next_boundary(self.source.cursor),
            KeyCode::Up => {
                vertical = true;
                if line > 0 {
                    self.source.cursor = self.buffer.offset(line - 1, goal);
                }
            }
            KeyCode::Down => {
                vertical = true;
                if line + 1 < self.buffer.line_count() {
                    self.source.cursor = self.buffer.offset(line + 1, goal);
                }
            }
            KeyCode::PageUp => {
                vertical = true;
                self.source.cursor = self.buffer.offset(line.saturating_sub(page), goal);
            }
            KeyCode::PageDown => {
                vertical = true;
                self.source.cursor = self.buffer.offset(line + page, goal);
            }
            KeyCode::Home => self.source.cursor = self.buffer.line_range(line).start,
            KeyCode::End => self.source.cursor = self.buffer.line_range(line).end,
            _ => return,
        }
        self.source.goal_column = vertical.then_some(goal);
        self.buffer.seal();
        self.source.view.follow = Follow::Cursor;
        self.grid_follows_text_cursor();
    }

    /// Moves the grid cursor to the unit of the chart symbol under the text cursor, if any.
    pub(super) fn grid_follows_text_cursor(&mut self) {
        let (Some(diagram), true) = (&self.diagram, self.diagram_is_current()) else {
            return;
        };
        if let Some((row, bed, needle)) = unit_at(&self.check.syntax, diagram, self.source.cursor) {
            self.grid.cursor = GridCursor { row, needle, bed };
            self.grid.view.follow = true;
        }
    }

    pub(super) fn insert_text(&mut self, text: &str, now: Instant) {
        self.replace_at_cursor(
            self.source.cursor..self.source.cursor,
            text,
            ChangeKind::Single,
            now,
        );
    }

    pub(super) fn replace_at_cursor(
        &mut self,
        range: std::ops::Range<usize>,
        text: &str,
        kind: ChangeKind,
        now: Instant,
    ) {
        let start = range.start;
        self.buffer.replace(range, text, kind, None);
        self.source.cursor = start + text.len();
        self.source.goal_column = None;
        self.source.view.follow = Follow::Cursor;
        self.edited(false, now);
    }
}

/// The width of the line numbers and the space after them.
fn gutter(app: &App) -> u16 {
    app.buffer.line_count().to_string().len() as u16 + 1
}

pub fn draw(frame: &mut Frame, area: Rect, app: &mut App) {
    let focused = app.focus == Pane::Source;
    let modified = if app.buffer.is_modified() { " [+]" } else { "" };
    let block = Block::bordered()
        .title(format!(" Source · {}{modified} ", app.name))
        .border_style(border(focused));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    app.source.area = inner;
    if inner.height == 0 || inner.width <= gutter(app) {
        return;
    }
    let place = app.cursor_place();
    let (chart, symbol, unit) = match &place {
        Some(Place::Symbol(s)) => (s.chart.range(), Some(s.offset), Some(s.offset)),
        Some(Place::NoChart { insert_at, .. }) => (*insert_at..*insert_at, None, Some(*insert_at)),
        None => (0..0, None, None),
    };
    let text_width = (inner.width - gutter(app)) as usize;
    scroll(app, inner.height as usize, text_width, unit);
    let errors: Vec<Range<usize>> = if app.check.generation == app.generation {
        app.check
            .diagnostics
            .iter()
            .filter(|d| d.is_error())
            .map(|d| d.span.range())
            .collect()
    } else {
        Vec::new()
    };
    let top = app.source.view.top;
    let left = app.source.view.left;
    let width = gutter(app) as usize - 1;
    let buffer = frame.buffer_mut();
    for i in 0..inner.height {
        let line = top + i as usize;
        if line >= app.buffer.line_count() {
            break;
        }
        let y = inner.y + i;
        buffer.set_string(
            inner.x,
            y,
            format!("{:>width$}", line + 1),
            Style::new().fg(Color::DarkGray),
        );
        let start = app.buffer.line_range(line).start;
        let characters = app
            .buffer
            .line(line)
            .char_indices()
            .map(|(i, c)| (start + i, c))
            .skip(left)
            .take(text_width);
        for (x, (offset, c)) in (inner.x + gutter(app)..).zip(characters) {
            let mut style = Style::new();
            if chart.contains(&offset) {
                style = style.bg(Color::Rgb(50, 50, 70));
            }
            if symbol == Some(offset) {
                style = style.bg(Color::Yellow).fg(Color::Black);
            }
            if errors.iter().any(|e| e.contains(&offset)) {
                style = style.fg(Color::LightRed).add_modifier(Modifier::UNDERLINED);
            }
            let shown = if c == '\t' || c.is_control() { ' ' } else { c };
            if let Some(cell) = buffer.cell_mut((x, y)) {
                cell.set_char(shown).set_style(style);
            }
        }
    }
    if focused && app.overlay.is_none() {
        let (line, column) = app.buffer.position(app.source.cursor);
        if line >= top && column >= left {
            let x = inner.x + gutter(app) + (column - left) as u16;
            let y = inner.y + (line - top) as u16;
            if x < inner.right() && y < inner.bottom() {
                frame.set_cursor_position((x, y));
            }
        }
    }
}

/// Scrolls to the text cursor or to the grid cursor's symbol, as the last action asked.
fn scroll(app: &mut App, height: usize, width: usize, unit: Option<usize>) {
    let target = match app.source.view.follow {
        Follow::Nothing => None,
        Follow::Cursor => Some(app.source.cursor),
        Follow::Unit => unit,
    };
    let view = &mut app.source.view;
    if let Some(offset) = target {
        let (line, column) = app.buffer.position(offset);
        if line < view.top || line >= view.top + height {
            view.top = line.saturating_sub(height / 2);
        }
        if column < view.left {
            view.left = column;
        } else if column >= view.left + width {
            view.left = column + 1 - width;
        }
        view.follow = Follow::Nothing;
    }
    view.top = view.top.min(app.buffer.line_count().saturating_sub(1));
}

/// The text offset under a screen position in the source pane.
pub fn offset_at(app: &App, x: u16, y: u16) -> Option<usize> {
    let inner = app.source.area;
    if y < inner.y || y >= inner.bottom() {
        return None;
    }
    let line = app.source.view.top + (y - inner.y) as usize;
    if line >= app.buffer.line_count() {
        return Some(app.buffer.text().len());
    }
    let column = app.source.view.left + x.saturating_sub(inner.x + gutter(app)) as usize;
    Some(app.buffer.offset(line, column))
}
