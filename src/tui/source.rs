//! The source pane: the text with line numbers, the chart of the grid cursor's unit
//! highlighted (its one symbol brighter), error places underlined, and the text cursor.

use std::ops::Range;

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::Block;

use super::app::{App, Follow, Pane};
use super::grid::border;
use super::locate::Place;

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
    app.areas.source = inner;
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
    let top = app.source_view.top;
    let left = app.source_view.left;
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
        let (line, column) = app.buffer.position(app.source_cursor);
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
    let target = match app.source_view.follow {
        Follow::Nothing => None,
        Follow::Cursor => Some(app.source_cursor),
        Follow::Unit => unit,
    };
    let view = &mut app.source_view;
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
    let inner = app.areas.source;
    if y < inner.y || y >= inner.bottom() {
        return None;
    }
    let line = app.source_view.top + (y - inner.y) as usize;
    if line >= app.buffer.line_count() {
        return Some(app.buffer.text().len());
    }
    let column = app.source_view.left + x.saturating_sub(inner.x + gutter(app)) as usize;
    Some(app.buffer.offset(line, column))
}
