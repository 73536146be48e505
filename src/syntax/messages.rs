//! Messages for what the grammar could not read: pest's expected rules in words, and the
//! "did you mean" keyword within two edits.

use pest::error::{ErrorVariant, InputLocation};

use super::Rule;
use crate::diagnostics::{Diagnostic, Span};

/// Levenshtein distance with adjacent transpositions (optimal string alignment), for short
/// words; the diagram stage's name suggestions use it too.
pub(crate) use strsim::osa_distance as edit_distance;

/// The statement keywords, for "did you mean" help.
const STATEMENT_KEYWORDS: &[&str] = &[
    "pattern",
    "gating",
    "wales",
    "yarn",
    "set",
    "row",
    "course",
    "repeat",
    "xfer",
    "drop",
    "rack",
    "cable",
    "machine",
    "gauge",
    "position",
    "width",
    "carriers",
    "stitch",
    "pause",
    "inhook",
    "releasehook",
    "outhook",
    "miss",
    "kick",
    "knitout",
];

fn describe(rule: Rule) -> Option<&'static str> {
    Some(match rule {
        Rule::ident => "a name",
        Rule::integer => "an integer",
        Rule::number => "a number",
        Rule::string | Rule::chart | Rule::chart_term => "a string in double quotes",
        Rule::direction => "`->` or `<-`",
        Rule::bed | Rule::bed_chart | Rule::kw_front | Rule::kw_back => "`front` or `back`",
        Rule::needle_range | Rule::needle => "a needle such as `f3` or `b2..b5`",
        Rule::kw_slider => "`slider`",
        Rule::row_rack | Rule::kw_at => "`at rack R`",
        Rule::equals => "`=`",
        Rule::arrow => "`->`",
        Rule::star => "`*`",
        Rule::plus => "`+`",
        Rule::block_open => "`{`",
        Rule::block_close => "`}`",
        Rule::cross | Rule::kw_over | Rule::kw_under => "`over` or `under`",
        Rule::kw_color => "`color`",
        Rule::kw_radius => "`radius`",
        Rule::kw_carrier => "`carrier`",
        Rule::EOI => "end of file",
        _ => return None,
    })
}

fn is_statement_start(rule: Rule) -> bool {
    matches!(
        rule,
        Rule::statements_strict
            | Rule::file
            | Rule::block_body
            | Rule::pattern_stmt
            | Rule::gating_stmt
            | Rule::wales_stmt
            | Rule::yarn_stmt
            | Rule::set_stmt
            | Rule::row_stmt
            | Rule::course_block
            | Rule::repeat_block
            | Rule::xfer_stmt
            | Rule::drop_stmt
            | Rule::rack_stmt
            | Rule::cable_stmt
            | Rule::kw_pattern
            | Rule::kw_gating
            | Rule::kw_wales
            | Rule::kw_yarn
            | Rule::kw_set
            | Rule::kw_row
            | Rule::kw_course
            | Rule::kw_repeat
            | Rule::kw_xfer
            | Rule::kw_drop
            | Rule::kw_rack
            | Rule::kw_cable
    )
}

/// Turns a pest error (from parsing `text[offset..]`) into a located diagnostic.
pub(super) fn pest_error(text: &str, offset: usize, error: pest::error::Error<Rule>) -> Diagnostic {
    let at = offset
        + match error.location {
            InputLocation::Pos(p) => p,
            InputLocation::Span((s, _)) => s,
        };
    let rest = &text[at.min(text.len())..];
    let found_len = rest
        .char_indices()
        .find(|&(_, c)| c.is_whitespace() || c == '"' || c == '{' || c == '}')
        .map_or(rest.len(), |(i, c)| if i == 0 { c.len_utf8() } else { i });
    let found_text = &rest[..found_len];
    let found = if rest.is_empty() {
        "end of file".to_owned()
    } else if rest.starts_with(['\n', '\r']) {
        "end of line".to_owned()
    } else {
        format!("`{found_text}`")
    };
    let span = if found_len == 0 || rest.starts_with(['\n', '\r']) {
        Span::new(at, at)
    } else {
        Span::new(at, at + found_len)
    };
    let mut expected: Vec<&str> = Vec::new();
    let mut statement = false;
    if let ErrorVariant::ParsingError { positives, .. } = &error.variant {
        for &rule in positives {
            if is_statement_start(rule) {
                statement = true;
            } else if let Some(text) = describe(rule)
                && !expected.contains(&text)
            {
                expected.push(text);
            }
        }
    }
    // After `row NAME` the arrow is optional: name the bed, the arrow is in the help.
    if expected.contains(&"`front` or `back`") {
        expected.retain(|e| *e != "`->` or `<-`");
    }
    // "end of file" is only worth saying when nothing else fits.
    if statement || expected.len() > 1 {
        expected.retain(|e| *e != "end of file");
    }
    if statement {
        expected.insert(0, "a statement");
    }
    let expected = match expected.as_slice() {
        [] => "something else".to_owned(),
        [one] => (*one).to_owned(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    };
    let mut diagnostic = Diagnostic::error(
        "knit::syntax",
        format!("expected {expected}, found {found}"),
        span,
    )
    .with_label(format!("expected {expected}"));
    let candidates: &[&str] = if statement {
        STATEMENT_KEYWORDS
    } else if expected.contains("`front` or `back`") {
        &["front", "back"]
    } else if expected.contains("`over` or `under`") {
        &["over", "under"]
    } else {
        &[]
    };
    if let Some(suggestion) = closest_keyword(found_text, candidates) {
        diagnostic = diagnostic.with_help(format!("did you mean `{suggestion}`?"));
    } else if statement {
        diagnostic = diagnostic.with_help(
            "statements start with pattern, gating, wales, yarn, set, row, course, repeat, xfer, drop, rack or cable, or a machine directive (docs/language.md)",
        );
    }
    diagnostic
}

/// The keyword within two edits of `word`, if `word` is not a keyword itself (then a
/// neighbour such as `drop` for `row` would mislead).
fn closest_keyword(word: &str, candidates: &[&'static str]) -> Option<&'static str> {
    if word.is_empty() || word.len() > 12 || candidates.contains(&word) {
        return None;
    }
    candidates
        .iter()
        .map(|k| (edit_distance(word, k), *k))
        .filter(|&(d, k)| d > 0 && d <= 2 && d < k.len())
        .min()
        .map(|(_, k)| k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_swapped_pair_of_letters_is_one_edit() {
        assert_eq!(edit_distance("rwo", "row"), 1);
        assert_eq!(
            closest_keyword("crouse", STATEMENT_KEYWORDS),
            Some("course")
        );
    }

    #[test]
    fn nothing_is_suggested_beyond_two_edits_or_for_the_word_itself() {
        assert_eq!(closest_keyword("stitch", STATEMENT_KEYWORDS), None);
        assert_eq!(closest_keyword("row", STATEMENT_KEYWORDS), None);
        assert_eq!(closest_keyword("fornt", &["front", "back"]), Some("front"));
    }
}
