//! Source rewrites that give one copy of a repeated statement or motif its own text, so that an
//! edit changes that copy only: a `repeat N { … }` around it is written as the copies before
//! (`repeat k { … }`), the edited copy, and the copies after; a chart term `"…" * N` as
//! `"…" * k + "changed" + "…" * m`. Everything outside the rewritten statement stays byte for
//! byte, and so does the body of every copy that is not edited.

use std::ops::Range;

use crate::diagnostics::Span;
use crate::syntax::ast::{ChartTerm, Statement, StatementKind};

/// Replace `range` of the text by `text`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Edit {
    pub range: Range<usize>,
    pub text: String,
}

/// A `repeat` block around the statement being edited, and which of its copies is edited.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RepeatCopy {
    /// The whole `repeat N { … }` statement.
    pub statement: Span,
    /// The count `N`.
    pub count_span: Span,
    pub count: i64,
    /// Between the braces.
    pub body: Span,
    /// 0-based.
    pub copy: i64,
}

impl RepeatCopy {
    /// Copy `copy` of a `repeat` statement; `None` for another statement or an unclosed block.
    pub fn new(statement: &Statement, copy: i64) -> Option<RepeatCopy> {
        let StatementKind::Repeat { count, block } = &statement.kind else {
            return None;
        };
        if !block.closed {
            return None;
        }
        Some(RepeatCopy {
            statement: statement.span,
            count_span: count.span,
            count: count.value?,
            body: Span {
                start: block.open.end,
                end: statement.span.end.checked_sub(1)?,
            },
            copy,
        })
    }
}

/// Splits `term` (`"MOTIF" * N`) so that copy `copy` (0-based) of its motif is written alone,
/// with `edit` (inside the motif's text between the quotes) applied to it. `None` when the term
/// has escapes, no count, or the edit is not inside its motif.
pub fn split_term(text: &str, term: &ChartTerm, copy: i64, edit: &Edit) -> Option<Edit> {
    let motif = &term.motif;
    let times = term.times.as_ref()?.value?;
    let content = motif.content.range();
    if motif.escaped
        || !(0..times).contains(&copy)
        || edit.range.start < content.start
        || edit.range.end > content.end
    {
        return None;
    }
    let literal = text.get(motif.span.range())?;
    let changed = format!(
        "\"{}{}{}\"",
        text.get(content.start..edit.range.start)?,
        edit.text,
        text.get(edit.range.end..content.end)?
    );
    let copies = |n: i64| match n {
        0 => None,
        1 => Some(literal.to_owned()),
        n => Some(format!("{literal} * {n}")),
    };
    let parts: Vec<String> = [copies(copy), Some(changed), copies(times - 1 - copy)]
        .into_iter()
        .flatten()
        .collect();
    Some(Edit {
        range: term.span.range(),
        text: parts.join(" + "),
    })
}

/// Makes `edit`, inside the body of the innermost of `repeats` (outermost first), change only
/// the chosen copy of each: every repeat, innermost first, becomes its copies before the chosen
/// one, the chosen one with the edit, and its copies after. `None` when the edit is not inside
/// the bodies, or a copy is out of range.
pub fn one_copy(text: &str, repeats: &[RepeatCopy], edit: Edit) -> Option<Edit> {
    let mut edit = edit;
    for repeat in repeats.iter().rev() {
        let body = repeat.body.range();
        if edit.range.start < body.start
            || edit.range.end > body.end
            || !(0..repeat.count).contains(&repeat.copy)
        {
            return None;
        }
        let original = text.get(body.clone())?;
        let changed = format!(
            "{}{}{}",
            text.get(body.start..edit.range.start)?,
            edit.text,
            text.get(edit.range.end..body.end)?
        );
        let statement = repeat.statement.range();
        let line_start = text[..statement.start].rfind('\n').map_or(0, |at| at + 1);
        let before_on_line = &text[line_start..statement.start];
        // On a line of its own, the copies go on lines of their own at the same indent.
        let (indent, separator) = if before_on_line.trim().is_empty() {
            (before_on_line, format!("\n{before_on_line}"))
        } else {
            ("", " ".to_owned())
        };
        // `repeat k { … }`, written as the original (its spacing, its body).
        let head = text.get(statement.start..repeat.count_span.start as usize)?;
        let between = text.get(repeat.count_span.end as usize..body.start)?;
        let copies = |n: i64, body: &str| match n {
            0 => None,
            1 => plain(body, indent),
            n => Some(format!("{head}{n}{between}{body}}}")),
        };
        let parts: Vec<String> = [
            copies(repeat.copy, original),
            plain(&changed, indent),
            copies(repeat.count - 1 - repeat.copy, original),
        ]
        .into_iter()
        .flatten()
        .collect();
        edit = Edit {
            range: statement,
            text: parts.join(&separator),
        };
    }
    Some(edit)
}

/// A block's body written without its braces: the blank first and last lines dropped, the
/// lines moved left by their common indent, every line after the first at `indent`. `None`
/// when the body is blank.
fn plain(body: &str, indent: &str) -> Option<String> {
    let mut lines: Vec<&str> = body.split('\n').collect();
    // The text after `{` on its line, and before `}` on its line.
    let first = lines.first()?.trim();
    let last_blank = lines.len() > 1 && lines.last()?.trim().is_empty();
    if last_blank {
        lines.pop();
    }
    let rest = &lines[1.min(lines.len())..];
    let common = rest
        .iter()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.len() - l.trim_start().len())
        .min()
        .unwrap_or(0);
    let mut out: Vec<String> = Vec::new();
    if !first.is_empty() {
        out.push(first.to_owned());
    }
    for line in rest {
        if line.trim().is_empty() {
            out.push(String::new());
        } else {
            let kept = line.get(common..).unwrap_or(line.trim_start());
            out.push(format!("{indent}{}", kept.trim_end()));
        }
    }
    while out.last().is_some_and(String::is_empty) {
        out.pop();
    }
    let start = out.iter().position(|l| !l.trim().is_empty())?;
    let mut joined = out[start..].join("\n");
    // The first line is placed by the caller, after the indent already in the text.
    joined.replace_range(..joined.len() - joined.trim_start().len(), "");
    Some(joined)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::ast::File;

    fn tree(text: &str) -> File {
        let (file, diagnostics) = crate::syntax::parse(text);
        assert!(diagnostics.is_empty(), "{diagnostics:?}");
        file
    }

    fn apply(text: &str, edit: &Edit) -> String {
        let mut out = text.to_owned();
        out.replace_range(edit.range.clone(), &edit.text);
        out
    }

    fn replace_at(text: &str, needle: &str, by: &str) -> Edit {
        let at = text.find(needle).unwrap();
        Edit {
            range: at..at + needle.len(),
            text: by.to_owned(),
        }
    }

    #[test]
    fn a_repeat_is_split_around_the_edited_copy_and_the_rest_kept() {
        let text = "wales 2\nyarn a\n# before\nrepeat 4 {\n  row a front \"KK\"\n  row a front \"TT\"\n}\n# after\n";
        let file = tree(text);
        let edit = replace_at(text, "TT", "T-");
        let at = |copy| [RepeatCopy::new(&file.statements[2], copy).unwrap()];
        let first = apply(text, &one_copy(text, &at(0), edit.clone()).unwrap());
        assert_eq!(
            first,
            "wales 2\nyarn a\n# before\nrow a front \"KK\"\nrow a front \"T-\"\nrepeat 3 {\n  row a front \"KK\"\n  row a front \"TT\"\n}\n# after\n"
        );
        let middle = apply(text, &one_copy(text, &at(1), edit.clone()).unwrap());
        assert_eq!(
            middle,
            "wales 2\nyarn a\n# before\nrow a front \"KK\"\nrow a front \"TT\"\nrow a front \"KK\"\nrow a front \"T-\"\nrepeat 2 {\n  row a front \"KK\"\n  row a front \"TT\"\n}\n# after\n"
        );
        let last = apply(text, &one_copy(text, &at(3), edit.clone()).unwrap());
        assert_eq!(
            last,
            "wales 2\nyarn a\n# before\nrepeat 3 {\n  row a front \"KK\"\n  row a front \"TT\"\n}\nrow a front \"KK\"\nrow a front \"T-\"\n# after\n"
        );
        assert_eq!(one_copy(text, &at(4), edit), None);
    }

    #[test]
    fn nested_repeats_are_split_at_every_level_keeping_their_indent() {
        let text = "wales 1\nyarn a\ncourse {\n  repeat 2 {\n    row a front \"K\"\n    repeat 3 {\n      row a front \"T\"\n    }\n  }\n}\n";
        let file = tree(text);
        let StatementKind::Course(course) = &file.statements[2].kind else {
            panic!("course");
        };
        let outer = &course.body[0];
        let StatementKind::Repeat { block, .. } = &outer.kind else {
            panic!("repeat");
        };
        let inner = &block.body[1];
        let repeats = [
            RepeatCopy::new(outer, 1).unwrap(),
            RepeatCopy::new(inner, 2).unwrap(),
        ];
        let edit = replace_at(text, "\"T\"", "\"-\"");
        let out = apply(text, &one_copy(text, &repeats, edit).unwrap());
        assert_eq!(
            out,
            "wales 1\nyarn a\ncourse {\n  row a front \"K\"\n  repeat 3 {\n    row a front \"T\"\n  }\n  row a front \"K\"\n  repeat 2 {\n    row a front \"T\"\n  }\n  row a front \"-\"\n}\n"
        );
    }

    #[test]
    fn a_repeat_on_one_line_is_split_on_that_line() {
        let text = "wales 1\nyarn a\nrow a front \"K\" repeat 2 { row a front \"T\" }\n";
        let file = tree(text);
        let edit = replace_at(text, "\"T\"", "\"K\"");
        let repeats = [RepeatCopy::new(&file.statements[3], 0).unwrap()];
        let out = apply(text, &one_copy(text, &repeats, edit).unwrap());
        assert_eq!(
            out,
            "wales 1\nyarn a\nrow a front \"K\" row a front \"K\" row a front \"T\"\n"
        );
    }

    #[test]
    fn a_motif_term_is_split_at_its_first_middle_and_last_copy() {
        let text = "wales 12\nyarn a\nrow a front \"KKKT\" * 3\n";
        let file = tree(text);
        let StatementKind::Row(row) = &file.statements[2].kind else {
            panic!("row");
        };
        let term = &row.charts[0].1.terms[0];
        let content = term.motif.content.start as usize;
        let edit = Edit {
            range: content + 1..content + 2,
            text: "T".to_owned(),
        };
        let split = |copy| split_term(text, term, copy, &edit).map(|e| apply(text, &e));
        assert_eq!(
            split(0).unwrap(),
            "wales 12\nyarn a\nrow a front \"KTKT\" + \"KKKT\" * 2\n"
        );
        assert_eq!(
            split(1).unwrap(),
            "wales 12\nyarn a\nrow a front \"KKKT\" + \"KTKT\" + \"KKKT\"\n"
        );
        assert_eq!(
            split(2).unwrap(),
            "wales 12\nyarn a\nrow a front \"KKKT\" * 2 + \"KTKT\"\n"
        );
        assert_eq!(split(3), None);
        let outside = Edit {
            range: 0..1,
            text: "x".to_owned(),
        };
        assert_eq!(split_term(text, term, 0, &outside), None);
    }

    #[test]
    fn an_edit_outside_the_repeat_body_is_refused() {
        let text = "wales 1\nyarn a\nrepeat 2 {\n  row a front \"K\"\n}\n";
        let file = tree(text);
        let repeats = [RepeatCopy::new(&file.statements[2], 0).unwrap()];
        let edit = replace_at(text, "wales", "WALES");
        assert_eq!(one_copy(text, &repeats, edit), None);
        assert_eq!(RepeatCopy::new(&file.statements[0], 0), None);
    }
}
