//! Grid edits to a unit that stands for several copies (its row inside `repeat N { … }`, its
//! symbol in a `"…" * N` motif): the question asked first, saying how many copies would change,
//! and its answers — every copy (the one character edited), or only this one (the repeat and
//! the motif split around it by [`crate::syntax::rewrite`], as one undoable edit).

use std::time::Instant;

use crossterm::event::{KeyCode, KeyEvent};

use super::app::{App, MessageKind, Overlay};
use super::grid_rows::RowEdit;
use super::locate::Place;
use crate::syntax::rewrite::{Edit, one_copy, split_term};

/// Which copies an edit changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    All,
    One,
}

/// A grid edit waiting for the answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GridEdit {
    Stitch(char),
    Row(RowEdit),
}

impl App {
    /// Runs a grid edit; `None` asks first when the unit is one of several copies.
    pub(super) fn grid_edit(&mut self, edit: GridEdit, scope: Option<Scope>, now: Instant) {
        match edit {
            GridEdit::Stitch(symbol) => self.set_stitch(symbol, scope, now),
            GridEdit::Row(row) => self.edit_row(row, scope, now),
        }
    }

    /// Asks whether `edit` of `what` (a unit or a row) changes all its `copies` or one.
    pub(super) fn ask_copies(&mut self, edit: GridEdit, what: &str, place: &Place, copies: i64) {
        let question = format!(
            "{what} is one of {copies} copies: {}.",
            self.copy_sources(place, matches!(edit, GridEdit::Stitch(_)))
        );
        self.overlay = Some(Overlay::Copies {
            edit,
            copies,
            question,
        });
    }

    /// Where the copies come from: the line written, the motif and the repeats around it.
    pub(super) fn copy_sources(&self, place: &Place, with_motif: bool) -> String {
        let text = self.buffer.text();
        let mut sources = Vec::new();
        let line = match place {
            Place::Symbol(symbol) => {
                if with_motif && symbol.motif_times > 1 {
                    let term = text.get(symbol.term.span.range()).unwrap_or("");
                    sources.push(format!("the motif {term}"));
                }
                self.buffer.position(symbol.offset).0 + 1
            }
            Place::NoChart { insert_at, .. } => self.buffer.position(*insert_at).0 + 1,
        };
        for repeat in place.repeats() {
            let repeat_line = self.buffer.position(repeat.statement.start as usize).0 + 1;
            sources.push(format!("repeat {} on line {repeat_line}", repeat.count));
        }
        format!("written on line {line}, through {}", sources.join(" and "))
    }

    /// The edit that changes only the cursor's copy: `edit` (of the first copy's text) with
    /// the repeats around it split, and its motif when `in_motif` (a symbol's edit); a message
    /// when that cannot be written.
    pub(super) fn only_this_copy(
        &self,
        place: &Place,
        edit: Edit,
        in_motif: bool,
    ) -> Result<Edit, String> {
        let text = self.buffer.text();
        let cannot = || {
            "cannot write this copy on its own here (a repeat on one line with the row?): edit the source".to_owned()
        };
        let edit = match place {
            Place::Symbol(symbol) if in_motif && symbol.motif_times > 1 => {
                split_term(text, &symbol.term, symbol.term_copy, &edit).ok_or_else(cannot)?
            }
            _ => edit,
        };
        one_copy(text, place.repeats(), edit).ok_or_else(cannot)
    }

    /// The answer to the question: `a` every copy, `o` only this one, Esc nothing.
    pub(super) fn copies_key(&mut self, key: KeyEvent, overlay: Overlay, now: Instant) {
        let Overlay::Copies { edit, .. } = overlay else {
            return;
        };
        match key.code {
            KeyCode::Char('a') => self.grid_edit(edit, Some(Scope::All), now),
            KeyCode::Char('o') => self.grid_edit(edit, Some(Scope::One), now),
            KeyCode::Esc | KeyCode::Char('n') => {
                self.say(MessageKind::Info, "nothing changed".to_owned());
            }
            _ => self.overlay = Some(overlay),
        }
    }
}
