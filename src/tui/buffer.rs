//! The text being edited: its lines, the undo and redo history, whether it differs from what was
//! last saved.

use std::ops::Range;

use super::grid::GridCursor;

/// How a change joins the one before it in the undo history.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChangeKind {
    /// A typed character: consecutive ones on a line undo together.
    Typing,
    /// Backspace or Delete: consecutive ones undo together.
    Deleting,
    /// A stitch set from the grid, a paste, a chart inserted: always its own step.
    Single,
}

/// One reversible change: `removed` at `at` was replaced by `inserted`.
#[derive(Clone, Debug)]
struct Change {
    at: usize,
    removed: String,
    inserted: String,
    kind: ChangeKind,
    /// The grid cursor when the change was made from the grid, to put it back on undo.
    grid: Option<GridCursor>,
    revision_before: u64,
    revision_after: u64,
}

/// Where the text changed after an undo or redo, so the cursors can follow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Applied {
    /// Byte offset just after the restored text.
    pub cursor: usize,
    pub grid: Option<GridCursor>,
}

/// The text with its line starts and history.
#[derive(Debug)]
pub struct Buffer {
    text: String,
    line_starts: Vec<usize>,
    undo: Vec<Change>,
    redo: Vec<Change>,
    /// The next change may not join the last one (the cursor moved, the file was saved).
    sealed: bool,
    revision: u64,
    next_revision: u64,
    saved_revision: Option<u64>,
}

impl Buffer {
    /// A buffer holding `text`; `saved` says whether it is what the file holds on disk.
    pub fn new(text: String, saved: bool) -> Buffer {
        let line_starts = line_starts(&text);
        Buffer {
            text,
            line_starts,
            undo: Vec::new(),
            redo: Vec::new(),
            sealed: true,
            revision: 0,
            next_revision: 1,
            saved_revision: saved.then_some(0),
        }
    }

    pub fn text(&self) -> &str {
        &self.text
    }

    /// Numbers the states of the text: it changes with every edit, undo and redo.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// True when the text differs from the file's last saved state.
    pub fn is_modified(&self) -> bool {
        self.saved_revision != Some(self.revision)
    }

    /// Records that the current text is what the file now holds.
    pub fn mark_saved(&mut self) {
        self.saved_revision = Some(self.revision);
        self.sealed = true;
    }

    /// Ends the current typing group: the next change is a new undo step.
    pub fn seal(&mut self) {
        self.sealed = true;
    }

    /// Replaces `range` (byte offsets on character boundaries) by `inserted`.
    pub fn replace(
        &mut self,
        range: Range<usize>,
        inserted: &str,
        kind: ChangeKind,
        grid: Option<GridCursor>,
    ) {
        let removed = self.text[range.clone()].to_owned();
        if removed == inserted {
            return;
        }
        self.text.replace_range(range.clone(), inserted);
        self.line_starts = line_starts(&self.text);
        self.redo.clear();
        let revision_after = self.next_revision;
        self.next_revision += 1;
        let joins = !self.sealed
            && self.undo.last().is_some_and(|last| {
                last.kind == kind
                    && match kind {
                        ChangeKind::Typing => {
                            last.removed.is_empty()
                                && removed.is_empty()
                                && last.at + last.inserted.len() == range.start
                                && inserted != "\n"
                        }
                        ChangeKind::Deleting => {
                            last.inserted.is_empty()
                                && inserted.is_empty()
                                && (range.end == last.at || range.start == last.at)
                        }
                        ChangeKind::Single => false,
                    }
            });
        match self.undo.last_mut() {
            Some(last) if joins => {
                if kind == ChangeKind::Typing {
                    last.inserted.push_str(inserted);
                } else if range.end == last.at {
                    last.removed.insert_str(0, &removed);
                    last.at = range.start;
                } else {
                    last.removed.push_str(&removed);
                }
                last.revision_after = revision_after;
            }
            _ => self.undo.push(Change {
                at: range.start,
                removed,
                inserted: inserted.to_owned(),
                kind,
                grid,
                revision_before: self.revision,
                revision_after,
            }),
        }
        self.revision = revision_after;
        self.sealed = kind == ChangeKind::Single;
    }

    /// Takes back the last change.
    pub fn undo(&mut self) -> Option<Applied> {
        let change = self.undo.pop()?;
        let range = change.at..change.at + change.inserted.len();
        self.text.replace_range(range, &change.removed);
        self.line_starts = line_starts(&self.text);
        self.revision = change.revision_before;
        self.sealed = true;
        let applied = Applied {
            cursor: change.at + change.removed.len(),
            grid: change.grid,
        };
        self.redo.push(change);
        Some(applied)
    }

    /// Makes the last undone change again.
    pub fn redo(&mut self) -> Option<Applied> {
        let change = self.redo.pop()?;
        let range = change.at..change.at + change.removed.len();
        self.text.replace_range(range, &change.inserted);
        self.line_starts = line_starts(&self.text);
        self.revision = change.revision_after;
        self.sealed = true;
        let applied = Applied {
            cursor: change.at + change.inserted.len(),
            grid: change.grid,
        };
        self.undo.push(change);
        Some(applied)
    }

    pub fn line_count(&self) -> usize {
        self.line_starts.len()
    }

    /// Byte range of line `line` (0-based), without its newline.
    pub fn line_range(&self, line: usize) -> Range<usize> {
        let start = self.line_starts[line];
        let end = self
            .line_starts
            .get(line + 1)
            .map_or(self.text.len(), |next| next - 1);
        start..end.max(start)
    }

    pub fn line(&self, line: usize) -> &str {
        &self.text[self.line_range(line)]
    }

    /// 0-based line and column (in characters) of a byte offset.
    pub fn position(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = self.line_starts.partition_point(|&s| s <= offset) - 1;
        let start = self.line_starts[line];
        let column = self.text[start..offset].chars().count();
        (line, column)
    }

    /// Byte offset of a 0-based line and character column, clamped to the line.
    pub fn offset(&self, line: usize, column: usize) -> usize {
        let line = line.min(self.line_count() - 1);
        let range = self.line_range(line);
        self.text[range.clone()]
            .char_indices()
            .nth(column)
            .map_or(range.end, |(i, _)| range.start + i)
    }

    /// The character boundary before `offset`.
    pub fn previous_boundary(&self, offset: usize) -> usize {
        self.text[..offset]
            .char_indices()
            .next_back()
            .map_or(0, |(i, _)| i)
    }

    /// The character boundary after `offset`.
    pub fn next_boundary(&self, offset: usize) -> usize {
        self.text[offset..]
            .chars()
            .next()
            .map_or(offset, |c| offset + c.len_utf8())
    }
}

fn line_starts(text: &str) -> Vec<usize> {
    std::iter::once(0)
        .chain(
            text.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i + 1),
        )
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typing_undoes_as_one_step_and_redo_restores_it() {
        let mut buffer = Buffer::new("ab\n".to_owned(), true);
        for (i, c) in ["x", "y", "z"].iter().enumerate() {
            buffer.replace(1 + i..1 + i, c, ChangeKind::Typing, None);
        }
        assert_eq!(buffer.text(), "axyzb\n");
        assert!(buffer.is_modified());
        assert_eq!(buffer.undo().map(|a| a.cursor), Some(1));
        assert_eq!(buffer.text(), "ab\n");
        assert!(!buffer.is_modified());
        buffer.redo();
        assert_eq!(buffer.text(), "axyzb\n");
        assert!(buffer.undo().is_some());
        assert!(buffer.undo().is_none());
    }

    #[test]
    fn backspaces_join_and_a_seal_splits_typing() {
        let mut buffer = Buffer::new("abcd".to_owned(), true);
        buffer.replace(3..4, "", ChangeKind::Deleting, None);
        buffer.replace(2..3, "", ChangeKind::Deleting, None);
        assert_eq!(buffer.text(), "ab");
        buffer.replace(2..2, "x", ChangeKind::Typing, None);
        buffer.seal();
        buffer.replace(3..3, "y", ChangeKind::Typing, None);
        buffer.undo();
        assert_eq!(buffer.text(), "abx");
        buffer.undo();
        buffer.undo();
        assert_eq!(buffer.text(), "abcd");
    }

    #[test]
    fn lines_and_positions_agree() {
        let buffer = Buffer::new("é1\n\nlast".to_owned(), true);
        assert_eq!(buffer.line_count(), 3);
        assert_eq!(buffer.line(0), "é1");
        assert_eq!(buffer.line(1), "");
        assert_eq!(buffer.position(2), (0, 1));
        assert_eq!(buffer.offset(0, 1), 2);
        assert_eq!(buffer.offset(2, 99), buffer.text().len());
        assert_eq!(buffer.previous_boundary(2), 0);
        assert_eq!(buffer.next_boundary(0), 2);
    }
}
