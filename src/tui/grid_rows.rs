//! The grid's row edits: `o` adds a plain row above the cursor's, `Y` duplicates the cursor's
//! row, `D` deletes it. Each rewrites whole lines of the source (the row statement's, with its
//! indent) as one undoable edit; a row inside a `repeat` asks first whether every copy
//! changes or only this one.

use std::time::Instant;

use super::app::{App, MessageKind};
use super::buffer::ChangeKind;
use super::copies::{GridEdit, Scope};
use super::locate::{locate, repeat_copies};
use super::source::Follow;
use crate::syntax::rewrite::Edit;

/// What a row key does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RowEdit {
    /// A row of loops on the front bed in the same yarn, above (after, in the text).
    AddAbove,
    Duplicate,
    Delete,
}

impl App {
    /// `scope` says which copies of a repeated row change; `None` asks.
    pub(super) fn edit_row(&mut self, edit: RowEdit, scope: Option<Scope>, now: Instant) {
        if self.check.generation != self.generation {
            self.run_check();
        }
        let (Some(diagram), true) = (self.diagram.clone(), self.diagram_is_current()) else {
            self.say(
                MessageKind::Warning,
                "the grid shows the last version without errors: fix the errors before editing rows"
                    .to_owned(),
            );
            return;
        };
        let cursor = self.grid.cursor;
        let Some(row) = diagram.rows.get(cursor.row) else {
            return;
        };
        let place = locate(
            &self.check.syntax,
            &diagram,
            cursor.row,
            cursor.bed,
            cursor.needle,
        );
        let copies = place.as_ref().map_or(1, |p| repeat_copies(p.repeats()));
        // The statement's whole lines, with the line break after them.
        let text = self.buffer.text();
        let first = self.buffer.position(row.span.start as usize).0;
        let last = self.buffer.position(row.span.end as usize).0;
        let start = self.buffer.line_range(first).start;
        let end = (self.buffer.line_range(last).end + 1).min(text.len());
        let lines = text[start..end].to_owned();
        let with_break = if lines.ends_with('\n') {
            lines.clone()
        } else {
            format!("\n{lines}")
        };
        let indent: String = lines
            .chars()
            .take_while(|c| *c == ' ' || *c == '\t')
            .collect();
        let yarn = diagram
            .yarns
            .get(row.yarn as usize)
            .map_or("main", |y| y.name.as_str());
        let number = cursor.row + 1;
        let edit_kind = edit;
        let (range, inserted, what, moved_to) = match edit {
            RowEdit::AddAbove => {
                let new = format!(
                    "{indent}row {yarn} front \"{}\"\n",
                    "K".repeat(diagram.wales as usize)
                );
                let inserted = if lines.ends_with('\n') {
                    new
                } else {
                    format!("\n{}", new.trim_end())
                };
                (
                    end..end,
                    inserted,
                    format!("added a row of loops above row {number}"),
                    cursor.row + 1,
                )
            }
            RowEdit::Duplicate => (
                end..end,
                with_break,
                format!("duplicated row {number}"),
                cursor.row + 1,
            ),
            RowEdit::Delete => (
                start..end,
                String::new(),
                format!("deleted row {number}"),
                cursor.row.saturating_sub(1),
            ),
        };
        let mut edit = Edit {
            range,
            text: inserted,
        };
        if let Some(place) = place.as_ref().filter(|_| copies > 1) {
            match scope {
                None => {
                    let what = format!("row {number}");
                    self.ask_copies(GridEdit::Row(edit_kind), &what, place, copies);
                    return;
                }
                Some(Scope::One) => match self.only_this_copy(place, edit, false) {
                    Ok(one) => edit = one,
                    Err(message) => {
                        self.say(MessageKind::Error, message);
                        return;
                    }
                },
                Some(Scope::All) => {}
            }
        }
        let line = self.buffer.position(edit.range.start).0 + 1;
        self.buffer.replace(
            edit.range.clone(),
            &edit.text,
            ChangeKind::Single,
            Some(cursor),
        );
        self.source.cursor = edit.range.start.min(self.buffer.text().len());
        self.source.goal_column = None;
        self.source.view.follow = Follow::Cursor;
        self.grid.cursor.row = moved_to;
        self.grid.view.follow = true;
        let text = match scope {
            Some(Scope::One) => format!("{what} in this copy only (from line {line}; u undoes)"),
            Some(Scope::All) => format!("{what} in all {copies} copies (line {line}; u undoes)"),
            None => format!("{what} (line {line}; u undoes)"),
        };
        self.say(MessageKind::Info, text);
        self.edited(true, now);
    }
}
