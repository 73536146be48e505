//! Diagnostics shared by every stage: a stage returns its value plus a list of these, and only
//! the CLI and the editor decide how to show them (fancy, plain or JSON).

use std::fmt;
use std::ops::Range;
use std::sync::Arc;

use miette::{GraphicalReportHandler, GraphicalTheme, LabeledSpan, NamedSource, SourceCode};
use serde::Serialize;

/// A byte range in the source text. `u32` keeps AST nodes small; files are limited to
/// [`crate::syntax::MAX_SOURCE_BYTES`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct Span {
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(start: usize, end: usize) -> Span {
        Span {
            start: start as u32,
            end: end.max(start) as u32,
        }
    }

    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(self) -> bool {
        self.start == self.end
    }

    /// The smallest span covering both.
    pub fn join(self, other: Span) -> Span {
        Span {
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    pub fn range(self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    Error,
    Warning,
}

/// One problem found in a file, located by byte spans in that file's text.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Diagnostic {
    pub severity: Severity,
    /// Stable machine-readable code, e.g. `knit::chart_length`.
    pub code: &'static str,
    pub message: String,
    pub span: Span,
    pub label: String,
    pub help: Option<String>,
    /// Further places that explain the first one (where a block was opened, the first row...).
    pub related: Vec<(Span, String)>,
    /// A change of the text that resolves it, when one is certain.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fix: Option<Fix>,
    /// The run setting it speaks of, for a front end with a control for it to name that
    /// control; the text itself names no command-line flag, which the editor does not have.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub setting: Option<Setting>,
}

/// A run setting (a relaxation option) a diagnostic speaks of, by its option name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Setting {
    /// The problem is reported because this on/off setting is on, e.g. `strict`.
    On(&'static str),
    /// Setting `name` to `value` may avoid the problem, e.g. `solver` = `newton`.
    Try {
        name: &'static str,
        value: &'static str,
    },
}

/// A change of the text that resolves a diagnostic: the editor applies it with one key, the
/// rendered help shows the text it writes, and JSON gives both.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Fix {
    /// Wrap the statements at this span, consecutive statements of one block, in `course { }`.
    WrapInCourse(Span),
}

impl Fix {
    /// What the fix does to `text`: the byte range it replaces and the text it writes there;
    /// `None` when the span is not in the text (the text changed since it was checked).
    pub fn edit(&self, text: &str) -> Option<(Range<usize>, String)> {
        let Fix::WrapInCourse(span) = *self;
        let (start, end) = (span.start as usize, span.end as usize);
        text.get(start..end)?;
        let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = text[end..].find('\n').map_or(text.len(), |i| end + i);
        let before = &text[line_start..start];
        let after = text[end..line_end].trim_start();
        let own_lines = before.chars().all(|c| c == ' ' || c == '\t')
            && (after.is_empty() || after.starts_with('#'));
        if !own_lines {
            return Some((start..end, format!("course {{ {} }}", &text[start..end])));
        }
        let mut out = format!("{before}course {{\n");
        for line in text[line_start..line_end].split('\n') {
            if !line.trim().is_empty() {
                out.push_str("  ");
                out.push_str(line);
            }
            out.push('\n');
        }
        out.push_str(before);
        out.push('}');
        Some((line_start..line_end, out))
    }

    /// The text the fix writes, without its common indentation, as the help shows it.
    fn suggestion(&self, text: &str) -> Option<String> {
        let (_, replacement) = self.edit(text)?;
        let indent = replacement
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| l.len() - l.trim_start().len())
            .min()
            .unwrap_or(0);
        let lines: Vec<&str> = replacement
            .lines()
            .map(|l| l.get(indent..).unwrap_or(""))
            .collect();
        Some(lines.join("\n"))
    }
}

impl Diagnostic {
    pub fn error(code: &'static str, message: impl Into<String>, span: Span) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            code,
            message: message.into(),
            span,
            label: String::new(),
            help: None,
            related: Vec::new(),
            fix: None,
            setting: None,
        }
    }

    pub fn warning(code: &'static str, message: impl Into<String>, span: Span) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(code, message, span)
        }
    }

    pub fn with_label(mut self, label: impl Into<String>) -> Diagnostic {
        self.label = label.into();
        self
    }

    pub fn with_help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    pub fn with_related(mut self, span: Span, label: impl Into<String>) -> Diagnostic {
        self.related.push((span, label.into()));
        self
    }

    pub fn with_fix(mut self, fix: Fix) -> Diagnostic {
        self.fix = Some(fix);
        self
    }

    pub fn with_setting(mut self, setting: Setting) -> Diagnostic {
        self.setting = Some(setting);
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// Counts of errors and warnings in a list of diagnostics.
pub fn count(diagnostics: &[Diagnostic]) -> (usize, usize) {
    let errors = diagnostics.iter().filter(|d| d.is_error()).count();
    (errors, diagnostics.len() - errors)
}

pub fn has_errors(diagnostics: &[Diagnostic]) -> bool {
    diagnostics.iter().any(Diagnostic::is_error)
}

/// A source file by name, shared cheaply between diagnostics that point into it.
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub name: String,
    pub text: Arc<str>,
    line_starts: Arc<[u32]>,
}

impl SourceFile {
    pub fn new(name: impl Into<String>, text: impl Into<Arc<str>>) -> SourceFile {
        let text: Arc<str> = text.into();
        let line_starts = std::iter::once(0)
            .chain(
                text.bytes()
                    .enumerate()
                    .filter(|&(_, b)| b == b'\n')
                    .map(|(i, _)| i as u32 + 1),
            )
            .collect();
        SourceFile {
            name: name.into(),
            text,
            line_starts,
        }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_column(&self, offset: u32) -> (usize, usize) {
        let offset = offset.min(self.text.len() as u32);
        let line = self.line_starts.partition_point(|&s| s <= offset) - 1;
        let start = self.line_starts[line] as usize;
        let end = (offset as usize).max(start);
        let column = self
            .text
            .get(start..end)
            .map_or(end - start, |s| s.chars().count());
        (line + 1, column + 1)
    }
}

/// How diagnostics are shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Colours and unicode art, for a terminal.
    Fancy,
    /// Unicode art without colour: under `NO_COLOR`, in pipes and in snapshots.
    Plain,
}

/// How much source text a rendered diagnostic quotes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quoting {
    /// Each labelled line with one line of context either side, and every related span: a
    /// `.knit` file is read by its author, to whom the lines around help.
    Context,
    /// The labelled line alone and at most one related span: a generated program (knitout)
    /// has long runs of alike lines, and its errors can be many.
    Brief,
}

/// Renders diagnostics as miette reports, one after the other.
pub fn render(file: &SourceFile, diagnostics: &[Diagnostic], style: Style, width: usize) -> String {
    render_quoting(file, diagnostics, style, width, Quoting::Context)
}

/// Renders diagnostics as [`render`] does, quoting as much of the source as `quoting` says.
pub fn render_quoting(
    file: &SourceFile,
    diagnostics: &[Diagnostic],
    style: Style,
    width: usize,
    quoting: Quoting,
) -> String {
    let theme = match style {
        Style::Fancy => GraphicalTheme::unicode(),
        Style::Plain => GraphicalTheme::unicode_nocolor(),
    };
    let context_lines = match quoting {
        Quoting::Context => 1,
        Quoting::Brief => 0,
    };
    let handler = GraphicalReportHandler::new_themed(theme)
        .with_width(width)
        .with_links(false)
        .with_context_lines(context_lines);
    let source = NamedSource::new(file.name.clone(), file.text.clone());
    let mut out = String::new();
    for diagnostic in diagnostics {
        let suggestion = diagnostic.fix.and_then(|fix| fix.suggestion(&file.text));
        let help = match (&diagnostic.help, suggestion) {
            (Some(help), Some(suggestion)) => Some(format!("{help}:\n{suggestion}")),
            (help, suggestion) => help.clone().or(suggestion),
        };
        let report = Located {
            diagnostic,
            help,
            source: &source,
            file,
            related: match quoting {
                Quoting::Context => diagnostic.related.len(),
                Quoting::Brief => 1,
            },
        };
        if handler.render_report(&mut out, &report).is_err() {
            out.push_str(&report.to_string());
        }
        out.push('\n');
    }
    out
}

/// One diagnostic as a JSON object, with line and column computed from the file.
#[derive(Serialize)]
pub struct JsonDiagnostic<'a> {
    pub file: &'a str,
    pub severity: Severity,
    pub code: &'a str,
    pub message: &'a str,
    pub line: usize,
    pub column: usize,
    pub end_line: usize,
    pub end_column: usize,
    pub offset: u32,
    pub length: usize,
    pub label: &'a str,
    pub help: Option<&'a str>,
    pub related: Vec<JsonRelated<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fix: Option<JsonFix>,
}

/// A fix as an edit: replace `length` bytes at `offset` by `replacement`.
#[derive(Serialize)]
pub struct JsonFix {
    pub offset: usize,
    pub length: usize,
    pub replacement: String,
}

#[derive(Serialize)]
pub struct JsonRelated<'a> {
    pub line: usize,
    pub column: usize,
    pub offset: u32,
    pub length: usize,
    pub label: &'a str,
}

pub fn to_json<'a>(file: &'a SourceFile, diagnostic: &'a Diagnostic) -> JsonDiagnostic<'a> {
    let (line, column) = file.line_column(diagnostic.span.start);
    let (end_line, end_column) = file.line_column(diagnostic.span.end);
    JsonDiagnostic {
        file: &file.name,
        severity: diagnostic.severity,
        code: diagnostic.code,
        message: &diagnostic.message,
        line,
        column,
        end_line,
        end_column,
        offset: diagnostic.span.start,
        length: diagnostic.span.len(),
        label: &diagnostic.label,
        help: diagnostic.help.as_deref(),
        related: diagnostic
            .related
            .iter()
            .map(|(span, label)| {
                let (line, column) = file.line_column(span.start);
                JsonRelated {
                    line,
                    column,
                    offset: span.start,
                    length: span.len(),
                    label,
                }
            })
            .collect(),
        fix: diagnostic
            .fix
            .and_then(|fix| fix.edit(&file.text))
            .map(|(range, replacement)| JsonFix {
                offset: range.start,
                length: range.len(),
                replacement,
            }),
    }
}

/// A diagnostic together with its file, in the shape miette renders.
struct Located<'a> {
    diagnostic: &'a Diagnostic,
    /// The help, followed by the text of the fix when there is one.
    help: Option<String>,
    source: &'a NamedSource<Arc<str>>,
    file: &'a SourceFile,
    /// How many of the related spans are quoted.
    related: usize,
}

impl fmt::Debug for Located<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.diagnostic, f)
    }
}

impl fmt::Display for Located<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (line, column) = self.file.line_column(self.diagnostic.span.start);
        write!(
            f,
            "{}:{line}:{column}: {}",
            self.file.name, self.diagnostic.message
        )
    }
}

impl std::error::Error for Located<'_> {}

impl miette::Diagnostic for Located<'_> {
    fn code<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        Some(Box::new(self.diagnostic.code))
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(match self.diagnostic.severity {
            Severity::Error => miette::Severity::Error,
            Severity::Warning => miette::Severity::Warning,
        })
    }

    fn help<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        self.help
            .as_ref()
            .map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }

    fn source_code(&self) -> Option<&dyn SourceCode> {
        Some(self.source)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        let clamp = |span: Span| {
            let len = self.file.text.len();
            let start = (span.start as usize).min(len);
            (start, (span.end as usize).min(len) - start)
        };
        let (start, len) = clamp(self.diagnostic.span);
        let primary = LabeledSpan::new_primary_with_span(
            Some(self.diagnostic.label.clone()).filter(|l| !l.is_empty()),
            (start, len),
        );
        let related = self.diagnostic.related.iter().take(self.related);
        let related = related.map(move |(span, label)| {
            LabeledSpan::new_with_span(Some(label.clone()), clamp(*span))
        });
        Some(Box::new(std::iter::once(primary).chain(related)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_characters_from_one() {
        let file = SourceFile::new("t.knit", "ab\ncdé f\n");
        assert_eq!(file.line_column(0), (1, 1));
        assert_eq!(file.line_column(3), (2, 1));
        // 'f' comes after the two-byte 'é': byte 8, character column 5.
        assert_eq!(file.line_column(8), (2, 5));
        assert_eq!(file.line_column(100), (3, 1));
    }

    #[test]
    fn plain_rendering_names_file_line_and_help() {
        let file = SourceFile::new("t.knit", "wales 4\nrow a front \"KKK\"\n");
        let d = Diagnostic::error(
            "knit::test",
            "chart has 3 needles, wales is 4",
            Span::new(20, 25),
        )
        .with_label("3 needles")
        .with_help("add 1 symbol");
        let text = render(&file, &[d], Style::Plain, 80);
        assert!(text.contains("t.knit:2:13"), "{text}");
        assert!(text.contains("3 needles"), "{text}");
        assert!(text.contains("add 1 symbol"), "{text}");
        assert!(!text.contains('\u{1b}'), "plain output has no escape codes");
    }

    #[test]
    fn brief_quoting_shows_the_labelled_lines_and_one_related_span() {
        let text = "one\ntwo\nthree\nfour\nfive\nsix\nseven\n";
        let at = |word: &str| {
            let start = text.find(word).unwrap();
            Span::new(start, start + word.len())
        };
        let d = Diagnostic::error("knit::test", "problem", at("five"))
            .with_label("here")
            .with_related(at("two"), "first cause")
            .with_related(at("seven"), "second cause");
        let file = SourceFile::new("t.knit", text);
        let brief = render_quoting(
            &file,
            std::slice::from_ref(&d),
            Style::Plain,
            80,
            Quoting::Brief,
        );
        for shown in ["five", "two", "first cause"] {
            assert!(brief.contains(shown), "{brief}");
        }
        for hidden in ["one", "three", "four", "six", "seven", "second cause"] {
            assert!(!brief.contains(hidden), "{hidden} in {brief}");
        }
        let full = render(&file, &[d], Style::Plain, 80);
        for shown in ["four", "six", "seven", "second cause"] {
            assert!(full.contains(shown), "{full}");
        }
    }

    #[test]
    fn wrapping_in_a_course_indents_whole_lines_and_keeps_their_comments() {
        let text = "wales 2\nrepeat 2 {\n  row a front \"K-\"  # odd\n\n  row a front \"-K\"\n}\n";
        let start = text.find("row").unwrap();
        let end = text.rfind('"').unwrap() + 1;
        let fix = Fix::WrapInCourse(Span::new(start, end));
        let (range, with) = fix.edit(text).unwrap();
        let mut fixed = text.to_owned();
        fixed.replace_range(range, &with);
        assert_eq!(
            fixed,
            "wales 2\nrepeat 2 {\n  course {\n    row a front \"K-\"  # odd\n\n    row a front \"-K\"\n  }\n}\n"
        );
        assert_eq!(
            fix.suggestion(text).unwrap(),
            "course {\n  row a front \"K-\"  # odd\n\n  row a front \"-K\"\n}"
        );
        // Text beside the rows on their lines: wrapped where they stand.
        let inline = "repeat 2 { row a front \"K\" row b front \"K\" }";
        let fix = Fix::WrapInCourse(Span::new(11, 42));
        let (range, with) = fix.edit(inline).unwrap();
        assert_eq!(range, 11..42);
        assert_eq!(with, "course { row a front \"K\" row b front \"K\" }");
        // A span the text no longer has.
        assert_eq!(Fix::WrapInCourse(Span::new(40, 90)).edit("short"), None);
    }
}
