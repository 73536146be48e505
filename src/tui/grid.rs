//! The stitch grid pane: its cursor and scroll state, its keys (moving, setting a stitch,
//! showing a unit's symbol in the source) and its drawing — the knitting rows bottom to top as
//! a chart, the front and back unit of every needle side by side (one symbol each, coloured by
//! the row's yarn), the transfers and racks marked on a line between rows, and brackets joining
//! the rows of one pattern course.

use std::time::Instant;

use crossterm::event::{KeyCode, KeyEvent};
use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Block, Paragraph, Wrap};

use super::app::{App, MessageKind, Pane};
use super::buffer::ChangeKind;
use super::copies::{GridEdit, Scope};
use super::grid_rows::RowEdit;
use super::locate::{Place, new_chart, repeat_copies};
use super::source::Follow;
use crate::diagram::{Bed, Diagram, Event, EventKind, Op, column};
use crate::syntax::rewrite::Edit;

/// A unit of the grid: a 0-based diagram row, a 1-based needle, a bed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GridCursor {
    pub row: usize,
    pub needle: u32,
    pub bed: Bed,
}

/// A line of the grid, bottom to top: a knitting row, or the transfers and racks before one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GridLine {
    Row(usize),
    /// The events before this row (`rows.len()` for those after the last row).
    Events(usize),
}

/// Scroll position of the grid: the top display line and the first needle shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GridView {
    pub top: usize,
    pub left: u32,
    /// Scroll to the cursor at the next frame.
    pub follow: bool,
}

/// The grid pane's own state.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GridPane {
    pub cursor: GridCursor,
    pub view: GridView,
    /// Bottom to top.
    pub lines: Vec<GridLine>,
    /// Index in `lines` of each row.
    row_lines: Vec<usize>,
    /// The cursor is on the line of transfers and racks before this row (`rows.len()`: after
    /// the last row) instead of on its unit.
    pub events: Option<usize>,
    /// The inner area in the last frame, for the mouse and the page size.
    pub area: Rect,
}

impl Default for GridPane {
    fn default() -> GridPane {
        GridPane {
            cursor: GridCursor {
                row: 0,
                needle: 1,
                bed: Bed::Front,
            },
            view: GridView {
                top: 0,
                left: 1,
                follow: true,
            },
            lines: Vec::new(),
            row_lines: Vec::new(),
            events: None,
            area: Rect::default(),
        }
    }
}

impl GridPane {
    /// Takes the lines of a new diagram and keeps the cursor inside it.
    pub fn set_diagram(&mut self, diagram: &Diagram) {
        let mut lines = Vec::with_capacity(diagram.rows.len() + diagram.events.len());
        let mut row_lines = Vec::with_capacity(diagram.rows.len());
        for row in 0..=diagram.rows.len() {
            if !diagram.events_before(row).is_empty() {
                lines.push(GridLine::Events(row));
            }
            if row < diagram.rows.len() {
                row_lines.push(lines.len());
                lines.push(GridLine::Row(row));
            }
        }
        self.lines = lines;
        self.row_lines = row_lines;
        if self
            .events
            .is_some_and(|before| diagram.events_before(before).is_empty())
        {
            self.events = None;
        }
        let cursor = &mut self.cursor;
        cursor.row = cursor.row.min(diagram.rows.len().saturating_sub(1));
        cursor.needle = cursor.needle.clamp(1, diagram.wales.max(1));
    }

    /// Display line (0 = top) of a row in the grid.
    pub fn row_display_line(&self, row: usize) -> usize {
        let line = self.row_lines.get(row).copied().unwrap_or(0);
        self.lines.len().saturating_sub(1 + line)
    }

    /// Display line of the cursor: its row's, or its transfer line's.
    fn cursor_display_line(&self) -> usize {
        let events = self.events.and_then(|before| {
            let line = self
                .lines
                .iter()
                .position(|&l| l == GridLine::Events(before))?;
            Some(self.lines.len().saturating_sub(1 + line))
        });
        events.unwrap_or_else(|| self.row_display_line(self.cursor.row))
    }

    /// Scrolls by the mouse wheel.
    pub fn scroll(&mut self, up: bool) {
        self.view.top = if up {
            self.view.top.saturating_sub(3)
        } else {
            self.view.top + 3
        };
        self.view.follow = false;
    }
}

impl App {
    pub(super) fn grid_key(&mut self, key: KeyEvent, now: Instant) {
        let Some(diagram) = self.diagram.clone() else {
            return;
        };
        let rows = diagram.rows.len();
        if rows == 0 {
            return;
        }
        if self.grid_events_key(key, &diagram) {
            return;
        }
        let wales = diagram.wales;
        let page = (self.grid.area.height as usize).saturating_sub(3).max(1);
        let mut cursor = self.grid.cursor;
        match key.code {
            KeyCode::Left | KeyCode::Char('h') => match cursor.bed {
                Bed::Back => cursor.bed = Bed::Front,
                Bed::Front if cursor.needle > 1 => {
                    cursor.needle -= 1;
                    cursor.bed = Bed::Back;
                }
                Bed::Front => {}
            },
            KeyCode::Right | KeyCode::Char('l') => match cursor.bed {
                Bed::Front => cursor.bed = Bed::Back,
                Bed::Back if cursor.needle < wales => {
                    cursor.needle += 1;
                    cursor.bed = Bed::Front;
                }
                Bed::Back => {}
            },
            KeyCode::Up | KeyCode::Char('k') => cursor.row = (cursor.row + 1).min(rows - 1),
            KeyCode::Down | KeyCode::Char('j') => cursor.row = cursor.row.saturating_sub(1),
            KeyCode::PageUp => cursor.row = (cursor.row + page).min(rows - 1),
            KeyCode::PageDown => cursor.row = cursor.row.saturating_sub(page),
            KeyCode::Char('g') => cursor.row = 0,
            KeyCode::Char('G') => cursor.row = rows - 1,
            KeyCode::Home | KeyCode::Char('0') => {
                cursor.needle = 1;
                cursor.bed = Bed::Front;
            }
            KeyCode::End | KeyCode::Char('$') => {
                cursor.needle = wales;
                cursor.bed = Bed::Back;
            }
            KeyCode::Char('b') => cursor.bed = cursor.bed.opposite(),
            KeyCode::Char(symbol @ ('K' | 'T' | '-')) => {
                self.set_stitch(symbol, None, now);
                return;
            }
            KeyCode::Enter => {
                self.show_unit_in_source();
                return;
            }
            KeyCode::Char('o') => {
                self.edit_row(RowEdit::AddAbove, None, now);
                return;
            }
            KeyCode::Char('Y') => {
                self.edit_row(RowEdit::Duplicate, None, now);
                return;
            }
            KeyCode::Char('D') => {
                self.edit_row(RowEdit::Delete, None, now);
                return;
            }
            _ => {
                self.say(MessageKind::Info, super::app::no_such_key(key, "the grid"));
                return;
            }
        }
        self.move_grid_cursor(cursor);
    }

    pub(super) fn move_grid_cursor(&mut self, cursor: GridCursor) {
        self.grid.cursor = cursor;
        self.grid.events = None;
        self.grid.view.follow = true;
        self.source.view.follow = Follow::Unit;
    }

    /// Puts the text cursor on the grid cursor's symbol and says where it is; the focus stays
    /// in the grid (a key that moved it silently made the next `T` a typed letter).
    fn show_unit_in_source(&mut self) {
        let offset = match self.cursor_place() {
            Some(Place::Symbol(symbol)) => symbol.offset,
            Some(Place::NoChart { insert_at, .. }) => insert_at,
            None => {
                self.say(
                    MessageKind::Warning,
                    "the grid is out of date: fix the errors first".to_owned(),
                );
                return;
            }
        };
        self.source.cursor = offset;
        self.source.goal_column = None;
        self.source.view.follow = Follow::Unit;
        let (line, column) = self.buffer.position(offset);
        self.say(
            MessageKind::Info,
            format!(
                "written on line {}, column {} (highlighted in the source; Tab there edits the text at it)",
                line + 1,
                column + 1
            ),
        );
    }

    /// Sets the unit under the grid cursor to `symbol` by rewriting its one character (or
    /// adding a chart for its bed); `scope` says which copies change, `None` asks when the unit
    /// is one of several.
    pub(super) fn set_stitch(&mut self, symbol: char, scope: Option<Scope>, now: Instant) {
        if self.check.generation != self.generation {
            self.run_check();
        }
        let (Some(diagram), true) = (self.diagram.clone(), self.diagram_is_current()) else {
            self.say(
                MessageKind::Warning,
                "the grid shows the last version without errors: fix the errors (Tab to the diagnostics) before editing stitches".to_owned(),
            );
            return;
        };
        let cursor = self.grid.cursor;
        let unit = format!(
            "row {} {}{}",
            cursor.row + 1,
            cursor.bed.letter(),
            cursor.needle
        );
        let Some(place) = self.cursor_place() else {
            self.say(
                MessageKind::Error,
                format!("cannot find where {unit} is written"),
            );
            return;
        };
        let (edit, copies, what) = match &place {
            Place::Symbol(symbol_place) => {
                let at = symbol_place.offset;
                let current = self.buffer.text().get(at..).and_then(|t| t.chars().next());
                if !matches!(current, Some('K' | 'T' | '-')) {
                    self.say(
                        MessageKind::Error,
                        format!("cannot find the symbol of {unit} in the text"),
                    );
                    return;
                }
                if current == Some(symbol) {
                    self.say(MessageKind::Info, format!("{unit} is already {symbol}"));
                    return;
                }
                let edit = Edit {
                    range: at..at + 1,
                    text: symbol.to_string(),
                };
                (edit, symbol_place.copies(), format!("{unit} set"))
            }
            Place::NoChart { insert_at, repeats } => {
                if symbol == '-' {
                    self.say(
                        MessageKind::Info,
                        format!(
                            "{unit} is already a float (the row has no {} chart)",
                            cursor.bed.name()
                        ),
                    );
                    return;
                }
                let edit = Edit {
                    range: *insert_at..*insert_at,
                    text: new_chart(cursor.bed, diagram.wales, cursor.needle, symbol),
                };
                let what = format!("added a {} chart to the row of {unit}", cursor.bed.name());
                (edit, repeat_copies(repeats), what)
            }
        };
        let edit = match scope {
            None if copies > 1 => {
                self.ask_copies(GridEdit::Stitch(symbol), &unit, &place, copies);
                return;
            }
            Some(Scope::One) if copies > 1 => match self.only_this_copy(&place, edit, true) {
                Ok(edit) => edit,
                Err(message) => {
                    self.say(MessageKind::Error, message);
                    return;
                }
            },
            _ => edit,
        };
        let line = self.buffer.position(edit.range.start).0 + 1;
        let text = if copies <= 1 {
            format!("{what} (line {line})")
        } else if scope == Some(Scope::One) {
            format!("{what} in this copy only, written on its own from line {line} (u undoes)")
        } else {
            format!("{what} in all {copies} copies (line {line}; u undoes)")
        };
        self.buffer.replace(
            edit.range.clone(),
            &edit.text,
            ChangeKind::Single,
            Some(cursor),
        );
        self.source.cursor = edit.range.start;
        self.say(MessageKind::Info, text);
        self.source.view.follow = Follow::Unit;
        self.edited(true, now);
    }
}

/// Screen columns per needle: the front unit, the back unit, a gap.
const CELL: u16 = 3;

/// The legend on the grid's last line, or its last two when the pane is narrower.
const LEGEND: [&str; 2] = [
    "f front b back (shaded) · K loop T tuck ",
    "· float >< transfer o lands ┌│└ course",
];

/// The legend's lines for a pane `width` columns wide.
fn legend(width: u16) -> Vec<String> {
    let whole = LEGEND.concat();
    if whole.chars().count() <= usize::from(width) {
        vec![whole]
    } else {
        LEGEND.iter().map(|l| l.trim().to_owned()).collect()
    }
}

/// The lines above the rows: the needle numbers, and `f b` over each needle's two units.
pub const HEADER: u16 = 2;

/// The width of the row labels: the row number, a course bracket, a space.
fn margin(diagram: &Diagram) -> u16 {
    digits(diagram.rows.len().max(1)) + 3
}

fn digits(n: usize) -> u16 {
    n.to_string().len() as u16
}

/// The border style of a pane, brighter when it has the focus.
pub fn border(focused: bool) -> Style {
    if focused {
        Style::new().fg(Color::Yellow)
    } else {
        Style::new().fg(Color::DarkGray)
    }
}

pub fn yarn_color(diagram: &Diagram, yarn: u32) -> Color {
    diagram.yarns.get(yarn as usize).map_or(Color::White, |y| {
        Color::Rgb(y.color[0], y.color[1], y.color[2])
    })
}

pub fn draw(frame: &mut Frame, area: Rect, app: &mut App) {
    let title = match &app.diagram {
        Some(d) => format!(
            " Grid · {} · {} wales × {} rows · {} courses{} ",
            d.name,
            d.wales,
            d.rows.len(),
            d.courses,
            if app.diagram_is_current() {
                ""
            } else {
                " · last clean version"
            }
        ),
        None => " Grid ".to_owned(),
    };
    let block = Block::bordered()
        .title(title)
        .border_style(border(app.focus == Pane::Grid));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    app.grid.area = inner;
    let Some(diagram) = app.diagram.clone() else {
        let text = "No diagram yet: the file has errors (Tab to the diagnostics).";
        frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: true }), inner);
        return;
    };
    let legend = legend(inner.width);
    let legend_height = legend.len() as u16;
    if inner.height < HEADER + legend_height + 1 || inner.width <= margin(&diagram) + CELL {
        return;
    }
    let body = inner.height - HEADER - legend_height;
    let visible = ((inner.width - margin(&diagram)) / CELL) as u32;
    scroll(app, &diagram, body as usize, visible);
    let buffer = frame.buffer_mut();
    header(buffer, inner, &diagram, app.grid.view.left, visible);
    let lines = &app.grid.lines;
    for i in 0..body {
        let display = app.grid.view.top + i as usize;
        let Some(&line) = lines
            .len()
            .checked_sub(display + 1)
            .and_then(|l| lines.get(l))
        else {
            break;
        };
        let y = inner.y + HEADER + i;
        match line {
            GridLine::Row(row) => draw_row(buffer, inner, y, &diagram, row, app),
            GridLine::Events(before) => draw_events(buffer, inner, y, &diagram, before, app),
        }
    }
    for (i, line) in legend.iter().enumerate() {
        buffer.set_stringn(
            inner.x,
            inner.bottom() - legend_height + i as u16,
            line,
            inner.width as usize,
            Style::new().fg(Color::DarkGray),
        );
    }
}

/// Keeps the cursor in view after it moved, and the view inside the grid.
fn scroll(app: &mut App, diagram: &Diagram, body: usize, visible: u32) {
    let cursor = app.grid.cursor;
    let line = app.grid.cursor_display_line();
    let lines = app.grid.lines.len();
    let view = &mut app.grid.view;
    if view.follow {
        if line < view.top {
            view.top = line;
        } else if line >= view.top + body {
            view.top = line + 1 - body;
        }
        if cursor.needle < view.left {
            view.left = cursor.needle;
        } else if cursor.needle >= view.left + visible {
            view.left = cursor.needle + 1 - visible;
        }
        view.follow = false;
    }
    view.top = view.top.min(lines.saturating_sub(body));
    view.left = view
        .left
        .clamp(1, (diagram.wales + 1).saturating_sub(visible).max(1));
}

/// Needle numbers: over every needle when they fit, else over the first and every 2nd, 5th,
/// 10th, ... needle; below them `f` and `b` over the front and back unit of every needle.
fn header(buffer: &mut Buffer, inner: Rect, diagram: &Diagram, left: u32, visible: u32) {
    let style = Style::new().fg(Color::DarkGray);
    let start = inner.x + margin(diagram);
    let last = (left + visible).min(diagram.wales + 1);
    let widest = digits(last as usize) as u32 + 1;
    let step = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000]
        .into_iter()
        .find(|step| step * u32::from(CELL) >= widest)
        .unwrap_or(1000);
    for needle in left..last {
        if needle != 1 && needle % step != 0 {
            continue;
        }
        let x = start + (needle - left) as u16 * CELL;
        let label = needle.to_string();
        if x + label.len() as u16 <= inner.right() {
            buffer.set_string(x, inner.y, &label, style);
        }
    }
    let back = Style::new().fg(Color::DarkGray).bg(Color::Rgb(38, 38, 44));
    for needle in left..last {
        let x = start + (needle - left) as u16 * CELL;
        if x + 1 < inner.right() {
            buffer.set_string(x, inner.y + 1, "f", style);
            buffer.set_string(x + 1, inner.y + 1, "b", back);
        }
    }
}

fn draw_row(buffer: &mut Buffer, inner: Rect, y: u16, diagram: &Diagram, row: usize, app: &App) {
    let rows = &diagram.rows;
    let course = rows[row].course;
    let below = row > 0 && rows[row - 1].course == course;
    let above = rows.get(row + 1).is_some_and(|r| r.course == course);
    let bracket = match (above, below) {
        (true, true) => '│',
        (true, false) => '└',
        (false, true) => '┌',
        (false, false) => ' ',
    };
    let width = digits(rows.len().max(1)) as usize;
    let cursor_row = app.grid.cursor.row == row;
    let label_style = if cursor_row {
        Style::new().fg(Color::Yellow).add_modifier(Modifier::BOLD)
    } else {
        Style::new().fg(Color::Gray)
    };
    buffer.set_string(
        inner.x,
        y,
        format!("{:>width$} {bracket} ", row + 1),
        label_style,
    );
    let color = yarn_color(diagram, rows[row].yarn);
    let start = inner.x + margin(diagram);
    let left = app.grid.view.left;
    let front = diagram.row_ops(row, Bed::Front);
    let back = diagram.row_ops(row, Bed::Back);
    for (i, needle) in (left..=diagram.wales).enumerate() {
        let x = start + i as u16 * CELL;
        if x + 1 >= inner.right() {
            break;
        }
        let index = needle as usize - 1;
        for (offset, bed, op) in [(0, Bed::Front, front[index]), (1, Bed::Back, back[index])] {
            let (symbol, mut style) = match op {
                Op::Knit => ('K', Style::new().fg(color)),
                Op::Tuck => ('T', Style::new().fg(color)),
                Op::Float => ('·', Style::new().fg(Color::DarkGray)),
            };
            if bed == Bed::Back {
                style = style.bg(Color::Rgb(38, 38, 44));
            }
            let here = GridCursor { row, needle, bed };
            if app.grid.cursor == here && app.grid.events.is_none() {
                style = style.add_modifier(Modifier::REVERSED | Modifier::BOLD);
            }
            if let Some(cell) = buffer.cell_mut((x + offset, y)) {
                cell.set_char(symbol).set_style(style);
            }
        }
    }
}

/// The transfers and racks before a row: `>` or `<` on each unit whose loops moved (the way
/// they went along the chart), `o` where they landed, and a summary after the units.
fn draw_events(
    buffer: &mut Buffer,
    inner: Rect,
    y: u16,
    diagram: &Diagram,
    before: usize,
    app: &App,
) {
    let events = diagram.events_before(before);
    let racks: Vec<String> = events
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::Rack(r) => Some(r.to_string()),
            EventKind::Transfer { .. } | EventKind::Drop { .. } => None,
        })
        .collect();
    let count = |drop: bool| {
        let counted = |e: &&Event| match e.kind {
            EventKind::Transfer { .. } => !drop,
            EventKind::Drop { .. } => drop,
            EventKind::Rack(_) => false,
        };
        events.iter().filter(counted).count()
    };
    let (transfers, drops) = (count(false), count(true));
    let style = Style::new().fg(Color::Cyan);
    let label = if transfers > 0 {
        "xfer"
    } else if drops > 0 {
        "drop"
    } else {
        "rack"
    };
    let width = margin(diagram) as usize;
    let label_style = if app.grid.events == Some(before) {
        style.add_modifier(Modifier::REVERSED | Modifier::BOLD)
    } else {
        style
    };
    buffer.set_stringn(inner.x, y, format!("{label:>width$}"), width, label_style);
    let start = inner.x + margin(diagram);
    let left = app.grid.view.left;
    // The screen column of a unit, when it is on screen.
    let unit_x = |needle: u32, bed: Bed| {
        let dx = needle.checked_sub(left)? as u64 * u64::from(CELL) + u64::from(bed == Bed::Back);
        (u64::from(start) + dx < u64::from(inner.right())).then(|| start + dx as u16)
    };
    let mut put = |x: Option<u16>, symbol: char, over: bool| {
        if let Some(cell) = x.and_then(|x| buffer.cell_mut((x, y)))
            && (over || cell.symbol() == " ")
        {
            cell.set_char(symbol).set_style(style);
        }
    };
    for event in events {
        match event.kind {
            EventKind::Transfer { from, to, .. } => {
                put(unit_x(to.index, to.bed), 'o', false);
                let symbol = if column(to) > column(from) { '>' } else { '<' };
                put(unit_x(from.index, from.bed), symbol, true);
            }
            EventKind::Drop { needle, .. } => put(unit_x(needle.index, needle.bed), 'x', true),
            EventKind::Rack(_) => {}
        }
    }
    let end =
        u64::from(start) + u64::from((diagram.wales + 1).saturating_sub(left)) * u64::from(CELL);
    let mut summary = Vec::new();
    if transfers > 0 {
        summary.push(format!(
            "{transfers} transfer{}",
            if transfers == 1 { "" } else { "s" }
        ));
    }
    if drops > 0 {
        summary.push(format!("{drops} drop{}", if drops == 1 { "" } else { "s" }));
    }
    if !racks.is_empty() {
        summary.push(format!("rack {}", racks.join(" → ")));
    }
    if end < u64::from(inner.right()) {
        let end = end as u16;
        buffer.set_stringn(
            end,
            y,
            summary.join(", "),
            (inner.right() - end) as usize,
            Style::new().fg(Color::DarkGray),
        );
    }
}

/// The unit under a screen position in the grid, if any.
pub fn unit_at(app: &App, x: u16, y: u16) -> Option<GridCursor> {
    let diagram = app.diagram.as_ref()?;
    let inner = app.grid.area;
    let legend_height = legend(inner.width).len() as u16;
    if y < inner.y + HEADER || y + legend_height >= inner.bottom() || x < inner.x + margin(diagram)
    {
        return None;
    }
    let display = app.grid.view.top + (y - inner.y - HEADER) as usize;
    let line = app.grid.lines.len().checked_sub(display + 1)?;
    let GridLine::Row(row) = *app.grid.lines.get(line)? else {
        return None;
    };
    let offset = x - inner.x - margin(diagram);
    let needle = app.grid.view.left + u32::from(offset / CELL);
    let bed = match offset % CELL {
        0 => Bed::Front,
        1 => Bed::Back,
        _ => return None,
    };
    (needle <= diagram.wales).then_some(GridCursor { row, needle, bed })
}
