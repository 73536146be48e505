//! Error recovery: a span the grammar could not read (`junk` in the grammar) is re-parsed
//! strictly for a precise message, and the statement it ran into is set aside as unreadable.

use pest::Parser as _;

use super::messages::pest_error;
use super::tree::Builder;
use super::{KnitParser, Rule};
use crate::diagnostics::{Diagnostic, Span};

impl Builder<'_, '_> {
    /// A span the grammar could not read. Re-parsing it strictly (from the start of the
    /// statement before it when that ends on the same line) gives pest's precise message.
    /// Returns true when the statement before is part of the error.
    pub(super) fn junk(&mut self, span: Span, previous: Option<Span>) -> bool {
        let text = &self.text[span.range()];
        let keyword: String = text
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        self.unreadable.push((span, keyword));
        if text.starts_with('}') {
            if self.junk_open_blocks > 0 {
                // Closes a block whose opening line was unreadable (already reported).
                self.junk_open_blocks -= 1;
            } else {
                let at = span.start as usize;
                self.diagnostics.push(
                    Diagnostic::error(
                        "knit::unmatched_brace",
                        "unmatched `}`",
                        Span::new(at, at + 1),
                    )
                    .with_label("no block is open here")
                    .with_help("remove it, or open a block with `course {` or `repeat N {`"),
                );
            }
            return false;
        }
        self.junk_open_blocks += unmatched_opens(text);
        if text.starts_with(';') {
            let at = span.start as usize;
            self.diagnostics.push(
                Diagnostic::error("knit::syntax", "unexpected `;`", Span::new(at, at + 1))
                    .with_label("not part of any statement")
                    .with_help("statements need no terminator: remove the `;`"),
            );
            return false;
        }
        let same_line = |a: u32, b: u32| !self.text[a as usize..b as usize].contains('\n');
        let joined = previous.filter(|p| same_line(p.end, span.start));
        let from = joined.map_or(span.start, |p| p.start);
        let diagnostic = match KnitParser::parse(
            Rule::statements_strict,
            &self.text[from as usize..span.end as usize],
        ) {
            Err(error) => pest_error(self.text, from as usize, error),
            Ok(_) => Diagnostic::error("knit::syntax", "cannot read this", span)
                .with_label("not a statement"),
        };
        let covered = Span::new(from as usize, span.end as usize);
        self.diagnostics.push(diagnostic.clamp_to(covered));
        joined.is_some()
    }
}

/// `{` minus `}` in a piece of text, outside strings and comments.
fn unmatched_opens(text: &str) -> usize {
    let mut depth: usize = 0;
    let mut in_string = false;
    for c in text.chars() {
        match c {
            '"' => in_string = !in_string,
            '#' if !in_string => break,
            '{' if !in_string => depth += 1,
            '}' if !in_string => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    depth
}

impl Diagnostic {
    /// Keeps a re-parse error inside the junk it explains.
    fn clamp_to(mut self, span: Span) -> Diagnostic {
        if self.span.start < span.start || self.span.start > span.end {
            self.span = span;
        }
        self.span.end = self.span.end.min(span.end).max(self.span.start);
        self
    }
}
