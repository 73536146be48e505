//! The stitch grid: the knitting rows bottom to top as a chart, the front and back unit of
//! every needle side by side (one symbol each, coloured by the row's yarn), the transfers and
//! racks marked on a line between rows, and brackets joining the rows of one pattern course.

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Block, Paragraph, Wrap};

use super::app::{App, GridCursor, GridLine, Pane};
use crate::diagram::{Bed, Diagram, Event, EventKind, Op, column};

/// Screen columns per needle: the front unit, the back unit, a gap.
const CELL: u16 = 3;

/// The legend on the grid's last line.
const LEGEND: &str = "K loop  T tuck  · float  >< transfer  o lands  ┌│└ course";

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
    app.areas.grid = inner;
    let Some(diagram) = app.diagram.clone() else {
        let text = "No diagram yet: the file has errors (Tab to the diagnostics).";
        frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: true }), inner);
        return;
    };
    if inner.height < 3 || inner.width <= margin(&diagram) + CELL {
        return;
    }
    let body = inner.height - 2;
    let visible = ((inner.width - margin(&diagram)) / CELL) as u32;
    scroll(app, &diagram, body as usize, visible);
    let buffer = frame.buffer_mut();
    header(buffer, inner, &diagram, app.grid_view.left, visible);
    let lines = &app.grid_lines;
    for i in 0..body {
        let display = app.grid_view.top + i as usize;
        let Some(&line) = lines
            .len()
            .checked_sub(display + 1)
            .and_then(|l| lines.get(l))
        else {
            break;
        };
        let y = inner.y + 1 + i;
        match line {
            GridLine::Row(row) => draw_row(buffer, inner, y, &diagram, row, app),
            GridLine::Events(before) => draw_events(buffer, inner, y, &diagram, before, app),
        }
    }
    buffer.set_stringn(
        inner.x,
        inner.bottom() - 1,
        LEGEND,
        inner.width as usize,
        Style::new().fg(Color::DarkGray),
    );
}

/// Keeps the cursor in view after it moved, and the view inside the grid.
fn scroll(app: &mut App, diagram: &Diagram, body: usize, visible: u32) {
    let cursor = app.grid_cursor;
    let line = app.row_display_line(cursor.row);
    let lines = app.grid_lines.len();
    let view = &mut app.grid_view;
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
/// 10th, ... needle.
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
    let cursor_row = app.grid_cursor.row == row;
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
    let left = app.grid_view.left;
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
            if app.grid_cursor == here {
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
    buffer.set_stringn(inner.x, y, format!("{label:>width$}"), width, style);
    let start = inner.x + margin(diagram);
    let left = app.grid_view.left;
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
    let inner = app.areas.grid;
    if y <= inner.y || y + 1 >= inner.bottom() || x < inner.x + margin(diagram) {
        return None;
    }
    let display = app.grid_view.top + (y - inner.y - 1) as usize;
    let line = app.grid_lines.len().checked_sub(display + 1)?;
    let GridLine::Row(row) = *app.grid_lines.get(line)? else {
        return None;
    };
    let offset = x - inner.x - margin(diagram);
    let needle = app.grid_view.left + u32::from(offset / CELL);
    let bed = match offset % CELL {
        0 => Bed::Front,
        1 => Bed::Back,
        _ => return None,
    };
    (needle <= diagram.wales).then_some(GridCursor { row, needle, bed })
}
