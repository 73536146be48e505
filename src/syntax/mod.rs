//! Stage 1: text → owned syntax tree ([`ast::File`]) plus diagnostics.
//!
//! The grammar lives in `grammar/knit.pest`. Parsing never fails as a whole: a line the grammar
//! cannot read becomes a diagnostic and the rest of the file is still read, so that one pass
//! reports every syntax error.

pub mod ast;

use pest::Parser as _;
use pest::error::{ErrorVariant, InputLocation};
use pest::iterators::Pair;

use crate::diagnostics::{Diagnostic, Span};
use ast::*;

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

struct Builder<'t, 'd> {
    text: &'t str,
    diagnostics: &'d mut Vec<Diagnostic>,
    unreadable: Vec<(Span, String)>,
    /// `{` in unreadable lines not yet closed, so their `}` is not reported again.
    junk_open_blocks: usize,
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

fn span_of(pair: &Pair<'_, Rule>) -> Span {
    let span = pair.as_span();
    Span::new(span.start(), span.end())
}

/// A rule's span without the whitespace and comments pest's implicit skipping leaves at its
/// end: it ends where its last token ends.
fn trimmed_span_of(pair: &Pair<'_, Rule>) -> Span {
    let mut last = pair.clone();
    while let Some(child) = last.clone().into_inner().last() {
        last = child;
    }
    let start = pair.as_span().start();
    let end = last.as_span().end().max(start);
    let text = &pair.get_input()[start..end];
    Span::new(start, start + text.trim_end().len())
}

impl Builder<'_, '_> {
    /// Statements of one list (the file or a block body), with junk turned into diagnostics.
    fn statements<'i>(&mut self, pairs: impl Iterator<Item = Pair<'i, Rule>>) -> Vec<Statement> {
        let mut statements: Vec<Statement> = Vec::new();
        for pair in pairs {
            match pair.as_rule() {
                Rule::EOI => {}
                Rule::junk | Rule::block_junk => {
                    let span = span_of(&pair);
                    let previous = statements.last().map(|s| s.span);
                    if self.junk(span, previous) {
                        // The statement before ran into the junk: its meaning is unreliable.
                        if let Some(broken) = statements.pop() {
                            let keyword = broken.kind.keyword().to_owned();
                            self.unreadable.push((broken.span, keyword));
                        }
                    }
                }
                _ => {
                    if let Some(statement) = self.statement(pair) {
                        statements.push(statement);
                    }
                }
            }
        }
        statements
    }

    /// A span the grammar could not read. Re-parsing it strictly (from the start of the
    /// statement before it when that ends on the same line) gives pest's precise message.
    /// Returns true when the statement before is part of the error.
    fn junk(&mut self, span: Span, previous: Option<Span>) -> bool {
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

    fn statement(&mut self, pair: Pair<'_, Rule>) -> Option<Statement> {
        let span = trimmed_span_of(&pair);
        let rule = pair.as_rule();
        let mut inner = pair.into_inner().filter(|p| !is_keyword(p.as_rule()));
        let kind = match rule {
            Rule::pattern_stmt => StatementKind::Pattern(self.string(inner.next()?)),
            Rule::gating_stmt => StatementKind::Gating(ident(inner.next()?)),
            Rule::wales_stmt => StatementKind::Wales(self.integer(inner.next()?)),
            Rule::yarn_stmt => {
                let name = ident(inner.next()?);
                let mut colors = Vec::new();
                let mut radii = Vec::new();
                for attribute in inner {
                    let rule = attribute.as_rule();
                    let value = attribute.into_inner().find(|p| !is_keyword(p.as_rule()))?;
                    match rule {
                        Rule::yarn_color => colors.push(self.string(value)),
                        _ => radii.push(self.number(value)),
                    }
                }
                StatementKind::Yarn(YarnDecl {
                    name,
                    colors,
                    radii,
                })
            }
            Rule::set_stmt => {
                let key = ident(inner.next()?);
                let value = self.number(inner.find(|p| p.as_rule() == Rule::number)?);
                StatementKind::Set { key, value }
            }
            Rule::row_stmt => {
                let yarn = ident(inner.next()?);
                let mut direction = None;
                let mut charts = Vec::new();
                for part in inner {
                    match part.as_rule() {
                        Rule::direction => {
                            let dir = if part.as_str() == "->" {
                                Direction::Right
                            } else {
                                Direction::Left
                            };
                            direction = Some((dir, span_of(&part)));
                        }
                        _ => {
                            let mut parts = part.into_inner();
                            let bed = bed(parts.next()?);
                            charts.push((bed, self.chart(parts.next()?)));
                        }
                    }
                }
                StatementKind::Row(RowStmt {
                    yarn,
                    direction,
                    charts,
                })
            }
            Rule::course_block => StatementKind::Course(self.block(inner)?),
            Rule::repeat_block => {
                let count = self.integer(inner.next()?);
                StatementKind::Repeat {
                    count,
                    block: self.block(inner)?,
                }
            }
            Rule::xfer_stmt => {
                let mut needles = Vec::new();
                let mut target = None;
                for part in inner {
                    match part.as_rule() {
                        Rule::needle_range => needles.push(self.needle_range(part)),
                        Rule::bed => target = Some(bed(part)),
                        _ => {}
                    }
                }
                StatementKind::Xfer {
                    needles,
                    target: target?,
                }
            }
            Rule::drop_stmt => StatementKind::Drop {
                needles: inner
                    .filter(|part| part.as_rule() == Rule::needle_range)
                    .map(|part| self.needle_range(part))
                    .collect(),
            },
            Rule::rack_stmt => StatementKind::Rack(self.integer(inner.next()?)),
            Rule::cable_stmt => {
                let first = self.needle_range(inner.next()?);
                let over = inner.next()?.as_str() == "over";
                let second = self.needle_range(inner.next()?);
                StatementKind::Cable {
                    first,
                    over,
                    second,
                }
            }
            _ => return None,
        };
        Some(Statement { kind, span })
    }

    fn block<'i>(&mut self, mut inner: impl Iterator<Item = Pair<'i, Rule>>) -> Option<Block> {
        let open = span_of(&inner.next()?);
        let body = self.statements(inner.next()?.into_inner());
        let closed = inner.next().is_some();
        if !closed {
            self.diagnostics.push(
                Diagnostic::error("knit::unclosed_block", "block is never closed", open)
                    .with_label("this `{` has no matching `}`")
                    .with_help("add `}` after the block's last statement"),
            );
        }
        Some(Block { body, open, closed })
    }

    fn string(&mut self, pair: Pair<'_, Rule>) -> StringLit {
        let span = span_of(&pair);
        let mut parts = pair.into_inner();
        let raw = parts.next().map_or("", |p| p.as_str());
        let content = Span::new(span.start as usize + 1, span.start as usize + 1 + raw.len());
        if parts.next().is_none() {
            self.diagnostics.push(
                Diagnostic::error("knit::unterminated_string", "unterminated string", span)
                    .with_label("this string is not closed on its line")
                    .with_help("end the string with `\"` before the end of the line"),
            );
        }
        let escaped = raw.contains('\\');
        let value = if escaped {
            let mut value = String::with_capacity(raw.len());
            let mut chars = raw.chars();
            while let Some(c) = chars.next() {
                match c {
                    '\\' => match chars.next() {
                        Some(next @ ('"' | '\\')) => value.push(next),
                        Some(other) => {
                            value.push('\\');
                            value.push(other);
                        }
                        None => value.push('\\'),
                    },
                    c => value.push(c),
                }
            }
            value
        } else {
            raw.to_owned()
        };
        StringLit {
            value,
            span,
            content,
            escaped,
        }
    }

    fn integer(&mut self, pair: Pair<'_, Rule>) -> IntLit {
        let span = span_of(&pair);
        let value = pair.as_str().parse::<i64>().ok();
        if value.is_none() {
            self.diagnostics.push(
                Diagnostic::error(
                    "knit::integer_overflow",
                    format!("integer `{}` is too large", pair.as_str()),
                    span,
                )
                .with_label(format!(
                    "does not fit in a 64-bit integer (at most {})",
                    i64::MAX
                )),
            );
        }
        IntLit { value, span }
    }

    fn number(&mut self, pair: Pair<'_, Rule>) -> NumberLit {
        let span = span_of(&pair);
        let value = pair.as_str().parse::<f64>().unwrap_or(f64::INFINITY);
        if !value.is_finite() {
            self.diagnostics.push(
                Diagnostic::error(
                    "knit::number_overflow",
                    format!("number `{}` is too large", pair.as_str()),
                    span,
                )
                .with_label("not a finite 64-bit float"),
            );
        }
        NumberLit { value, span }
    }

    fn chart(&mut self, pair: Pair<'_, Rule>) -> Chart {
        let span = trimmed_span_of(&pair);
        let mut terms = Vec::new();
        for term in pair
            .into_inner()
            .filter(|p| p.as_rule() == Rule::chart_term)
        {
            let term_span = trimmed_span_of(&term);
            let mut parts = term.into_inner().filter(|p| p.as_rule() != Rule::star);
            let Some(motif) = parts.next() else { continue };
            let motif = self.string(motif);
            let times = parts.next().map(|p| self.integer(p));
            terms.push(ChartTerm {
                motif,
                times,
                span: term_span,
            });
        }
        Chart { terms, span }
    }

    fn needle_range(&mut self, pair: Pair<'_, Rule>) -> NeedleRange {
        let span = span_of(&pair);
        let mut needles = pair
            .into_inner()
            .filter(|p| p.as_rule() == Rule::needle)
            .map(|p| {
                let bed = if p.as_str().starts_with('f') {
                    Bed::Front
                } else {
                    Bed::Back
                };
                let s = span_of(&p);
                let number = p.as_str()[1..].parse::<i64>().ok();
                if number.is_none() {
                    self.diagnostics.push(
                        Diagnostic::error(
                            "knit::integer_overflow",
                            format!("needle number in `{}` is too large", p.as_str()),
                            s,
                        )
                        .with_label("does not fit in a 64-bit integer"),
                    );
                }
                let number_span = Span::new(s.start as usize + 1, s.end as usize);
                (
                    bed,
                    IntLit {
                        value: number,
                        span: number_span,
                    },
                )
            })
            .collect::<Vec<_>>()
            .into_iter();
        let (bed, first) = needles
            .next()
            .unwrap_or((Bed::Front, IntLit { value: None, span }));
        NeedleRange {
            bed,
            first,
            last: needles.next(),
            span,
        }
    }
}

fn ident(pair: Pair<'_, Rule>) -> Ident {
    Ident {
        name: pair.as_str().to_owned(),
        span: span_of(&pair),
    }
}

fn bed(pair: Pair<'_, Rule>) -> BedLit {
    BedLit {
        bed: if pair.as_str() == "front" {
            Bed::Front
        } else {
            Bed::Back
        },
        span: span_of(&pair),
    }
}

fn is_keyword(rule: Rule) -> bool {
    matches!(
        rule,
        Rule::kw_pattern
            | Rule::kw_gating
            | Rule::kw_wales
            | Rule::kw_yarn
            | Rule::kw_color
            | Rule::kw_radius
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

/// The statement keywords, for "did you mean" help.
const STATEMENT_KEYWORDS: &[&str] = &[
    "pattern", "gating", "wales", "yarn", "set", "row", "course", "repeat", "xfer", "drop", "rack",
    "cable",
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
        Rule::equals => "`=`",
        Rule::arrow => "`->`",
        Rule::star => "`*`",
        Rule::plus => "`+`",
        Rule::block_open => "`{`",
        Rule::block_close => "`}`",
        Rule::cross | Rule::kw_over | Rule::kw_under => "`over` or `under`",
        Rule::kw_color => "`color`",
        Rule::kw_radius => "`radius`",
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
fn pest_error(text: &str, offset: usize, error: pest::error::Error<Rule>) -> Diagnostic {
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
            "statements start with pattern, gating, wales, yarn, set, row, course, repeat, xfer, drop, rack or cable",
        );
    }
    diagnostic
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

fn closest_keyword(word: &str, candidates: &[&'static str]) -> Option<&'static str> {
    if word.is_empty() || word.len() > 12 {
        return None;
    }
    candidates
        .iter()
        .map(|k| (edit_distance(word, k), *k))
        .filter(|&(d, k)| d > 0 && d <= 2 && d < k.len())
        .min()
        .map(|(_, k)| k)
}

/// Levenshtein distance with adjacent transpositions, for short words.
pub(crate) fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            d[i][j] = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d[i][j] = d[i][j].min(d[i - 2][j - 2] + 1);
            }
        }
    }
    d[a.len()][b.len()]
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
        let StatementKind::Xfer { needles, target } = &file.statements[4].kind else {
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
