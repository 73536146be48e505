//! The grid's lines of transfers and racks: the cursor stops on them between rows (↑ ↓), and
//! the message lists what happens there (each transfer with its loops, each rack) and where it
//! is written; stitch keys there say why they do nothing.

use crossterm::event::{KeyCode, KeyEvent};

use super::app::{App, MessageKind};
use crate::diagram::{Diagram, EventKind, place_name};

impl App {
    /// Up and Down visit the transfer and rack lines too; true when the key was one of them
    /// (or any key while on such a line, which it leaves).
    pub(super) fn grid_events_key(&mut self, key: KeyEvent, diagram: &Diagram) -> bool {
        let rows = diagram.rows.len();
        let up = matches!(key.code, KeyCode::Up | KeyCode::Char('k'));
        let down = matches!(key.code, KeyCode::Down | KeyCode::Char('j'));
        let row = self.grid.cursor.row;
        match self.grid.events {
            Some(before) if up => {
                if before < rows {
                    self.grid.events = None;
                    self.grid.cursor.row = before;
                }
            }
            Some(before) if down => {
                if before > 0 {
                    self.grid.events = None;
                    self.grid.cursor.row = before - 1;
                }
            }
            Some(before) => {
                if matches!(key.code, KeyCode::Char('K' | 'T' | '-')) {
                    self.say(
                        MessageKind::Info,
                        format!(
                            "this line is the transfers and racks before row {}: they are written in the source (Enter shows where); ↑ ↓ go to a row",
                            before + 1
                        ),
                    );
                    return true;
                }
                if key.code == KeyCode::Enter {
                    self.show_events_in_source(diagram, before);
                    return true;
                }
                self.grid.events = None;
                return false;
            }
            None if up && !diagram.events_before(row + 1).is_empty() => {
                self.grid.events = Some(row + 1);
            }
            None if down && !diagram.events_before(row).is_empty() => {
                self.grid.events = Some(row);
            }
            None => return false,
        }
        self.grid.view.follow = true;
        if let Some(before) = self.grid.events {
            self.say(MessageKind::Info, describe_events(diagram, before));
        }
        true
    }

    /// Puts the text cursor on the first statement of a transfer line.
    fn show_events_in_source(&mut self, diagram: &Diagram, before: usize) {
        let Some(first) = diagram.events_before(before).first() else {
            return;
        };
        let offset = (first.span.start as usize).min(self.buffer.text().len());
        self.source.cursor = offset;
        self.source.goal_column = None;
        self.source.view.follow = super::source::Follow::Cursor;
        let line = self.buffer.position(offset).0 + 1;
        self.say(
            MessageKind::Info,
            format!("written from line {line} (Tab there edits the text)"),
        );
    }
}

/// What happens before row `before` (0-based): its transfers, drops and racks, in order.
pub fn describe_events(diagram: &Diagram, before: usize) -> String {
    let events = diagram.events_before(before);
    let parts: Vec<String> = events
        .iter()
        .map(|event| match event.kind {
            EventKind::Rack(racking) => format!("rack {racking}"),
            EventKind::Drop { needle, loops } => format!(
                "drop {needle} ({loops} loop{})",
                if loops == 1 { "" } else { "s" }
            ),
            EventKind::Transfer {
                from,
                to,
                loops,
                from_slider,
                to_slider,
                ..
            } => format!(
                "{} → {} ({loops} loop{})",
                place_name(from, from_slider),
                place_name(to, to_slider),
                if loops == 1 { "" } else { "s" }
            ),
        })
        .collect();
    let place = if before < diagram.rows.len() {
        format!("before row {}", before + 1)
    } else {
        "after the last row".to_owned()
    };
    format!("{place}: {}", parts.join(", "))
}
