//! Stage 1: text → owned syntax tree ([`ast::File`]) plus diagnostics.
//!
//! The grammar lives in `grammar/knit.pest`. Parsing never fails as a whole: a line the grammar
//! cannot read becomes a diagnostic and the rest of the file is still read, so that one pass
//! reports every syntax error.

pub mod ast;
mod messages;
mod recovery;
pub mod rewrite;
mod tree;

use pest::Parser as _;

use crate::diagnostics::{Diagnostic, Span};
use ast::*;
pub(crate) use messages::edit_distance;
use messages::pest_error;
use tree::Builder;

/// Largest source accepted, so that every byte offset fits in a [`Span`].
pub const MAX_SOURCE_BYTES: usize = 256 << 20;
/// Deepest nesting of `{ }` blocks accepted (the parser and the lowering recurse per level).
pub const MAX_NESTING: usize = 64;
/// Invalid UTF-8 sequences reported one by one before the rest are summarised.
const MAX_UTF8_REPORTS: usize = 8;

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/knit.pest"]
struct KnitParser;

/// Decodes a file's bytes. Invalid UTF-8 becomes U+FFFD in the returned text, each with an
/// error pointing at it, so the rest of the file can still be checked.
pub fn decode(bytes: &[u8]) -> (String, Vec<Diagnostic>) {
    let mut diagnostics = Vec::new();
    if bytes.len() > MAX_SOURCE_BYTES {
        diagnostics.push(
            Diagnostic::error(
                "knit::file_too_large",
                format!(
                    "file is {} bytes, the limit is {} bytes",
                    bytes.len(),
                    MAX_SOURCE_BYTES
                ),
                Span::new(0, 0),
            )
            .with_label("file starts here")
            .with_help("use `repeat` and `\"MOTIF\" * N` to write large patterns compactly"),
        );
        return (String::new(), diagnostics);
    }
    let mut text = String::with_capacity(bytes.len());
    let mut invalid = 0usize;
    for chunk in bytes.utf8_chunks() {
        text.push_str(chunk.valid());
        if !chunk.invalid().is_empty() {
            let at = text.len();
            // A run of bad bytes split into several chunks is one problem.
            if chunk.valid().is_empty()
                && let Some(last) = diagnostics.last_mut()
                && last.span.end as usize == at
                && invalid <= MAX_UTF8_REPORTS
            {
                text.push(char::REPLACEMENT_CHARACTER);
                last.span.end = text.len() as u32;
                let extra: Vec<String> = chunk
                    .invalid()
                    .iter()
                    .map(|b| format!("{b:#04x}"))
                    .collect();
                last.message = format!(
                    "{} {})",
                    last.message.trim_end_matches(')'),
                    extra.join(" ")
                );
                continue;
            }
            text.push(char::REPLACEMENT_CHARACTER);
            invalid += 1;
            if invalid <= MAX_UTF8_REPORTS {
                let bytes_hex: Vec<String> = chunk
                    .invalid()
                    .iter()
                    .map(|b| format!("{b:#04x}"))
                    .collect();
                diagnostics.push(
                    Diagnostic::error(
                        "knit::invalid_utf8",
                        format!("invalid UTF-8 ({})", bytes_hex.join(" ")),
                        Span::new(at, text.len()),
                    )
                    .with_label("not UTF-8")
                    .with_help("save the file as UTF-8"),
                );
            }
        }
    }
    if invalid > MAX_UTF8_REPORTS {
        diagnostics.push(Diagnostic::error(
            "knit::invalid_utf8",
            format!(
                "{} more invalid UTF-8 sequences not shown",
                invalid - MAX_UTF8_REPORTS
            ),
            Span::new(text.len(), text.len()),
        ));
    }
    (text, diagnostics)
}

/// Parses a whole file. The tree holds every statement that could be read.
pub fn parse(text: &str) -> (File, Vec<Diagnostic>) {
    let mut diagnostics = Vec::new();
    if text.len() > MAX_SOURCE_BYTES {
        diagnostics.push(Diagnostic::error(
            "knit::file_too_large",
            format!(
                "file is {} bytes, the limit is {MAX_SOURCE_BYTES} bytes",
                text.len()
            ),
            Span::new(0, 0),
        ));
        return (File::default(), diagnostics);
    }
    if let Some(diagnostic) = check_nesting(text) {
        diagnostics.push(diagnostic);
        return (File::default(), diagnostics);
    }
    let pairs = match KnitParser::parse(Rule::file, text) {
        Ok(mut pairs) => pairs.next().map(|p| p.into_inner()),
        Err(error) => {
            diagnostics.push(pest_error(text, 0, error));
            None
        }
    };
    let mut builder = Builder {
        text,
        diagnostics: &mut diagnostics,
        unreadable: Vec::new(),
        junk_open_blocks: 0,
    };
    let statements = pairs.map_or_else(Vec::new, |pairs| builder.statements(pairs));
    let unreadable = builder.unreadable;
    (
        File {
            statements,
            unreadable,
        },
        diagnostics,
    )
}

/// Finds a block nested deeper than [`MAX_NESTING`] before the recursive parser sees it.
fn check_nesting(text: &str) -> Option<Diagnostic> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'#' => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
            }
            b'{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Some(
                        Diagnostic::error(
                            "knit::nesting_too_deep",
                            format!("blocks are nested more than {MAX_NESTING} deep"),
                            Span::new(i, i + 1),
                        )
                        .with_label(format!("block {depth} levels deep"))
                        .with_help("multiply repeat counts instead of nesting repeats"),
                    );
                }
            }
            b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_ok(text: &str) -> File {
        let (file, diagnostics) = parse(text);
        assert!(diagnostics.is_empty(), "{diagnostics:#?}");
        file
    }

    #[test]
    fn reads_the_language_md_example() {
        let file = parse_ok(
            "# 1x1 rib, 8 rows\npattern \"1x1 rib\"\ngating rib\nwales 8\nyarn main color \"#c8a96e\"\nset course_height = 0.8\n\nrepeat 8 {\n  row main front \"K-\" * 4 back \"-K\" * 4\n}\n",
        );
        assert_eq!(file.statements.len(), 6);
        let StatementKind::Repeat { count, block } = &file.statements[5].kind else {
            panic!("not a repeat")
        };
        assert_eq!(count.value, Some(8));
        assert!(block.closed);
        let StatementKind::Row(row) = &block.body[0].kind else {
            panic!("not a row")
        };
        assert_eq!(row.charts.len(), 2);
        assert_eq!(row.charts[0].1.terms[0].motif.value, "K-");
        assert_eq!(
            row.charts[0].1.terms[0].times.as_ref().unwrap().value,
            Some(4)
        );
    }

    #[test]
    fn spans_point_at_the_text() {
        let text = "wales 4\nrow a -> front \"KK-K\"\n";
        let file = parse_ok(text);
        let StatementKind::Row(row) = &file.statements[1].kind else {
            panic!()
        };
        assert_eq!(&text[row.yarn.span.range()], "a");
        assert_eq!(
            &text[row.charts[0].1.terms[0].motif.content.range()],
            "KK-K"
        );
        assert_eq!(row.direction.map(|d| d.0), Some(Direction::Right));
        assert_eq!(
            &text[file.statements[1].span.range()],
            "row a -> front \"KK-K\""
        );
    }

    #[test]
    fn statements_may_share_a_line_or_span_lines() {
        let file = parse_ok("wales 2 yarn a row a\n front\n \"KK\" rack 1 xfer f1..f2 b1 -> back");
        assert_eq!(file.statements.len(), 5);
        let StatementKind::Xfer {
            needles, target, ..
        } = &file.statements[4].kind
        else {
            panic!()
        };
        assert_eq!(needles.len(), 2);
        assert_eq!(needles[0].last.as_ref().unwrap().1.value, Some(2));
        assert_eq!(target.bed, Bed::Back);
    }

    #[test]
    fn drop_lists_needles_of_either_bed() {
        let file = parse_ok("wales 4 drop f1..f2 b4\ndrop b1");
        let StatementKind::Drop { needles } = &file.statements[1].kind else {
            panic!()
        };
        assert_eq!(needles.len(), 2);
        assert_eq!((needles[0].bed, needles[1].bed), (Bed::Front, Bed::Back));
        assert_eq!(needles[1].first.value, Some(4));
        assert_eq!(file.statements[2].kind.keyword(), "drop");
    }

    #[test]
    fn keywords_need_a_word_boundary() {
        let (_, diagnostics) = parse("rows 4\n");
        assert_eq!(diagnostics.len(), 1);
        assert_eq!(diagnostics[0].help.as_deref(), Some("did you mean `row`?"));
    }

    #[test]
    fn every_bad_line_is_reported_and_good_lines_still_read() {
        let (file, diagnostics) = parse("wales\nyarn a\nset k = \nrow a front \"K\"\n");
        assert_eq!(diagnostics.len(), 2, "{diagnostics:#?}");
        assert_eq!(file.statements.len(), 2);
        assert!(
            diagnostics[0].message.contains("expected an integer"),
            "{:?}",
            diagnostics[0]
        );
        assert!(
            diagnostics[1].message.contains("expected a number"),
            "{:?}",
            diagnostics[1]
        );
    }

    #[test]
    fn a_bad_tail_after_a_good_statement_is_explained_from_the_statement() {
        let (_, diagnostics) = parse("row a front \"KK\" back\n");
        assert_eq!(diagnostics.len(), 1);
        assert!(
            diagnostics[0].message.contains("a string in double quotes"),
            "{:?}",
            diagnostics[0]
        );
    }

    #[test]
    fn unterminated_strings_and_unclosed_blocks_are_located() {
        let text = "course {\n row a front \"KK\n";
        let (_, diagnostics) = parse(text);
        let codes: Vec<_> = diagnostics.iter().map(|d| d.code).collect();
        assert_eq!(codes, ["knit::unterminated_string", "knit::unclosed_block"]);
        assert_eq!(&text[diagnostics[1].span.range()], "{");
    }

    #[test]
    fn integer_overflow_is_a_diagnostic() {
        let (_, diagnostics) = parse("wales 99999999999999999999\n");
        assert_eq!(diagnostics[0].code, "knit::integer_overflow");
    }

    #[test]
    fn deep_nesting_is_refused_before_parsing() {
        let text = "repeat 1 {".repeat(1000);
        let (_, diagnostics) = parse(&text);
        assert_eq!(diagnostics[0].code, "knit::nesting_too_deep");
    }

    #[test]
    fn invalid_utf8_is_located_and_replaced() {
        let (text, diagnostics) = decode(b"wales 4\n# caf\xff\n");
        assert_eq!(diagnostics.len(), 1);
        assert_eq!(&text[diagnostics[0].span.range()], "\u{FFFD}");
    }

    #[test]
    fn string_escapes() {
        let file = parse_ok(r#"pattern "a \"b\" \\ c""#);
        let StatementKind::Pattern(s) = &file.statements[0].kind else {
            panic!()
        };
        assert_eq!(s.value, r#"a "b" \ c"#);
    }
}
