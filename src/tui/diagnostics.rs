//! The diagnostics pane: one line per problem of the file (with its line and column), then the
//! relaxation's; the selected one is jumped to with Enter or a click, and one marked `[f]` is
//! fixed with `f`.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::Block;

use super::app::{App, Pane};
use super::grid::border;
use crate::diagnostics::count;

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
    app.areas.diagnostics = inner;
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
    let selected = app.selected_diagnostic.min(all.len() - 1);
    if focused {
        if selected < app.diagnostics_top {
            app.diagnostics_top = selected;
        } else if selected >= app.diagnostics_top + height {
            app.diagnostics_top = selected + 1 - height;
        }
    }
    app.diagnostics_top = app.diagnostics_top.min(all.len().saturating_sub(height));
    let file_count = app.check.diagnostics.len();
    for (i, diagnostic) in all
        .iter()
        .enumerate()
        .skip(app.diagnostics_top)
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
        let y = inner.y + (i - app.diagnostics_top) as u16;
        buffer.set_stringn(inner.x, y, text, inner.width as usize, style);
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// The diagnostic on a screen line of the pane.
pub fn index_at(app: &App, y: u16) -> Option<usize> {
    let inner = app.areas.diagnostics;
    if y < inner.y || y >= inner.bottom() {
        return None;
    }
    let index = app.diagnostics_top + (y - inner.y) as usize;
    (index < app.diagnostic_count()).then_some(index)
}
