//! Lowering: header checks, static checks of every statement, then the machine run.

use std::collections::{HashMap, HashSet};

use super::courses::{self, CourseFinder, ONE_COURSE};
use super::params::{KEYS, SetOutcome};
use super::*;
use crate::diagnostics::{Diagnostic, Span, has_errors};
use crate::syntax::ast::{self, Block, Chart, IntLit, NeedleRange, Statement, StatementKind};

/// Most needle pairs a bed may have.
pub const MAX_WALES: u32 = 1_000_000;
/// Most stitches (`wales × rows` after expanding repeats) a diagram may have.
pub const MAX_STITCHES: u128 = 200_000_000;
/// Most single-needle transfers and racks after expanding repeats.
pub const MAX_TRANSFERS: u128 = 50_000_000;
/// Floats longer than this many needles get a warning: long floats snag.
pub const LONG_FLOAT_NEEDLES: u32 = 10;
/// Diagnostics reported before the rest are left out.
const MAX_DIAGNOSTICS: usize = 200;

const DEFAULT_COLORS: [[u8; 3]; 8] = [
    [0xc8, 0xa9, 0x6e],
    [0x3b, 0x5b, 0x92],
    [0xb8, 0x3a, 0x3a],
    [0x4e, 0x8a, 0x4e],
    [0x8e, 0x5a, 0x9b],
    [0xd9, 0x8c, 0x2b],
    [0x2f, 0x8f, 0x8f],
    [0x55, 0x55, 0x55],
];

/// The result of lowering: a diagram when the file has no errors, and every diagnostic.
#[derive(Debug)]
pub struct Lowered {
    pub diagram: Option<Diagram>,
    pub diagnostics: Vec<Diagnostic>,
}

/// Lowers a parsed file. `default_name` (the file stem) names a pattern without `pattern`.
pub fn lower(file: &ast::File, default_name: &str) -> Lowered {
    let mut diagnostics = Vec::new();
    let header = Header::collect(file, &mut diagnostics);
    let mut checker = Checker {
        header: &header,
        diagnostics: &mut diagnostics,
    };
    let cost = checker.check_body(&file.statements);
    let within_limits = header
        .wales
        .is_some_and(|wales| check_size(&file.statements, &header, wales, cost, &mut diagnostics));
    // The machine runs even after static errors (it skips what they make meaningless), so
    // that errors only the run can find (racking, transfer targets) are reported too.
    let diagram = match header.wales {
        Some(wales) if within_limits => {
            let places = courses::row_places(&file.statements);
            let mut machine = Machine::new(&header, wales, default_name, places);
            machine.reserve(cost);
            machine.run(&file.statements);
            machine.finish(&mut diagnostics)
        }
        _ => None,
    };
    diagnostics.truncate(MAX_DIAGNOSTICS);
    let diagram = diagram.filter(|_| !has_errors(&diagnostics));
    Lowered {
        diagram,
        diagnostics,
    }
}

/// Everything the header statements say.
struct Header {
    name: Option<String>,
    gating: Gating,
    wales: Option<u32>,
    yarns: Vec<Yarn>,
    params: Params,
    /// A `yarn` statement could not be read, so unknown yarns are not worth reporting.
    yarn_lost: bool,
}

impl Header {
    fn collect(file: &ast::File, diagnostics: &mut Vec<Diagnostic>) -> Header {
        let mut header = Header {
            name: None,
            gating: Gating::Interlock,
            wales: None,
            yarns: Vec::new(),
            params: Params::default(),
            yarn_lost: false,
        };
        let mut seen = Seen::default();
        let mut first_body: Option<Span> = None;
        for statement in &file.statements {
            if statement.kind.is_header() {
                if let Some(body) = first_body {
                    diagnostics.push(
                        Diagnostic::error(
                            "knit::header_after_body",
                            format!(
                                "`{}` is a header statement and must come before the first row, transfer or rack",
                                statement.kind.keyword()
                            ),
                            statement.span,
                        )
                        .with_label("header statement here")
                        .with_related(body, "the knitting starts here")
                        .with_help("move it above the first row"),
                    );
                }
                header.apply(statement, &mut seen, diagnostics);
            } else {
                first_body.get_or_insert(statement.span);
                header.collect_nested(statement, &mut seen, diagnostics);
            }
        }
        if header.wales.is_none() && !seen.wales_given && !file.lost("wales") {
            diagnostics.push(
                Diagnostic::error("knit::missing_wales", "missing `wales`", Span::new(0, 0))
                    .with_label("the file never says how many needles the bed has")
                    .with_help("add `wales N` (the number of needle pairs) to the header"),
            );
        }
        header.yarn_lost = file.lost("yarn");
        if header.yarns.is_empty() && !header.yarn_lost {
            diagnostics.push(
                Diagnostic::error("knit::no_yarn", "no yarn declared", Span::new(0, 0))
                    .with_label("the file declares no yarn")
                    .with_help("add `yarn main color \"#c8a96e\"` to the header"),
            );
        }
        header
    }

    /// Header statements inside blocks are errors; they are still applied so that the rest of
    /// the file is checked against them.
    fn collect_nested(
        &mut self,
        statement: &Statement,
        seen: &mut Seen,
        diagnostics: &mut Vec<Diagnostic>,
    ) {
        let body = match &statement.kind {
            StatementKind::Course(block) | StatementKind::Repeat { block, .. } => &block.body,
            _ => return,
        };
        for inner in body {
            if inner.kind.is_header() {
                diagnostics.push(
                    Diagnostic::error(
                        "knit::header_in_block",
                        format!(
                            "`{}` is a header statement and cannot stand inside a block",
                            inner.kind.keyword()
                        ),
                        inner.span,
                    )
                    .with_label("inside a block")
                    .with_help("move it to the header, before the first row"),
                );
                self.apply(inner, seen, diagnostics);
            } else {
                self.collect_nested(inner, seen, diagnostics);
            }
        }
    }

    fn apply(&mut self, statement: &Statement, seen: &mut Seen, diagnostics: &mut Vec<Diagnostic>) {
        let span = statement.span;
        let twice = |first: &mut Option<Span>, what: &str, diagnostics: &mut Vec<Diagnostic>| {
            if let Some(first) = *first {
                diagnostics.push(
                    Diagnostic::error("knit::duplicate", format!("`{what}` is given twice"), span)
                        .with_label("given again here")
                        .with_related(first, "first given here")
                        .with_help("keep one of them"),
                );
                true
            } else {
                *first = Some(span);
                false
            }
        };
        match &statement.kind {
            StatementKind::Pattern(name) if !twice(&mut seen.pattern, "pattern", diagnostics) => {
                self.name = Some(name.value.clone());
            }
            StatementKind::Gating(kind) => {
                if twice(&mut seen.gating, "gating", diagnostics) {
                    return;
                }
                match kind.name.as_str() {
                    "interlock" => self.gating = Gating::Interlock,
                    "rib" => self.gating = Gating::Rib,
                    other => diagnostics.push(
                        Diagnostic::error(
                            "knit::unknown_gating",
                            format!("unknown gating `{other}`"),
                            kind.span,
                        )
                        .with_label("not a needle gating")
                        .with_help("use `gating interlock` (needle-to-needle) or `gating rib` (needle-to-trick)"),
                    ),
                }
            }
            StatementKind::Wales(count) => {
                seen.wales_given = true;
                if twice(&mut seen.wales, "wales", diagnostics) {
                    return;
                }
                let Some(value) = count.value else { return };
                if value < 1 {
                    diagnostics.push(
                        Diagnostic::error(
                            "knit::wales_range",
                            format!("`wales` must be at least 1, found {value}"),
                            count.span,
                        )
                        .with_label("not a number of needles"),
                    );
                } else if value > i64::from(MAX_WALES) {
                    diagnostics.push(
                        Diagnostic::error(
                            "knit::limit",
                            format!("`wales` is {value}, the limit is {MAX_WALES} needles"),
                            count.span,
                        )
                        .with_label("too many needles"),
                    );
                } else {
                    self.wales = Some(value as u32);
                }
            }
            StatementKind::Yarn(decl) => self.yarn(decl, span, diagnostics),
            StatementKind::Set { key, value } => {
                if let Some(&first) = seen
                    .sets
                    .iter()
                    .find(|(k, _)| *k == key.name)
                    .map(|(_, s)| s)
                {
                    diagnostics.push(
                        Diagnostic::warning(
                            "knit::set_twice",
                            format!("`{}` is set twice; the last value wins", key.name),
                            span,
                        )
                        .with_label("set again here")
                        .with_related(first, "first set here"),
                    );
                }
                seen.sets.push((key.name.clone(), span));
                match self.params.set(&key.name, value.value) {
                    SetOutcome::Accepted => {}
                    SetOutcome::Warning(message) => diagnostics.push(
                        Diagnostic::warning("knit::parameter", message, value.span)
                            .with_label("this value")
                            .with_help("use a small positive damping such as 0.1"),
                    ),
                    SetOutcome::UnknownKey => {
                        let mut d = Diagnostic::error(
                            "knit::unknown_parameter",
                            format!("unknown parameter `{}`", key.name),
                            key.span,
                        )
                        .with_label("not a model or solver parameter");
                        d = match closest(&key.name, KEYS.iter().copied()) {
                            Some(k) => d.with_help(format!("did you mean `{k}`?")),
                            None => d.with_help(format!("parameters are {}", KEYS.join(", "))),
                        };
                        diagnostics.push(d);
                    }
                    SetOutcome::Invalid(message) => {
                        if value.value.is_finite() {
                            diagnostics.push(
                                Diagnostic::error("knit::parameter", message, value.span)
                                    .with_label("this value"),
                            );
                        }
                    }
                }
            }
            _ => {}
        }
    }

    fn yarn(&mut self, decl: &ast::YarnDecl, span: Span, diagnostics: &mut Vec<Diagnostic>) {
        if let Some(first) = self.yarns.iter().find(|y| y.name == decl.name.name) {
            diagnostics.push(
                Diagnostic::error(
                    "knit::duplicate_yarn",
                    format!("yarn `{}` is declared twice", decl.name.name),
                    decl.name.span,
                )
                .with_label("declared again here")
                .with_related(first.span, "first declared here")
                .with_help("give the second yarn another name"),
            );
            return;
        }
        let mut color = DEFAULT_COLORS[self.yarns.len() % DEFAULT_COLORS.len()];
        for (i, literal) in decl.colors.iter().enumerate() {
            if i > 0 {
                diagnostics.push(
                    Diagnostic::error("knit::duplicate", "`color` is given twice", literal.span)
                        .with_label("second colour")
                        .with_help("keep one colour"),
                );
            } else if let Some(parsed) = parse_color(&literal.value) {
                color = parsed;
            } else {
                diagnostics.push(
                    Diagnostic::error(
                        "knit::color",
                        format!("invalid color \"{}\"", literal.value),
                        literal.span,
                    )
                    .with_label("not a colour of the form \"#rrggbb\"")
                    .with_help("write six hexadecimal digits, for example \"#c8a96e\""),
                );
            }
        }
        let mut radius = None;
        for (i, literal) in decl.radii.iter().enumerate() {
            if i > 0 {
                diagnostics.push(
                    Diagnostic::error("knit::duplicate", "`radius` is given twice", literal.span)
                        .with_label("second radius")
                        .with_help("keep one radius"),
                );
            } else if literal.value.is_finite() && literal.value <= 0.0 {
                diagnostics.push(
                    Diagnostic::error(
                        "knit::radius",
                        format!("yarn radius must be positive, found {}", literal.value),
                        literal.span,
                    )
                    .with_label("not a radius"),
                );
            } else {
                radius = Some(literal.value);
            }
        }
        self.yarns.push(Yarn {
            name: decl.name.name.clone(),
            color,
            radius,
            span,
        });
    }

    fn yarn_index(&self, name: &str) -> Option<u32> {
        self.yarns
            .iter()
            .position(|y| y.name == name)
            .map(|i| i as u32)
    }
}

#[derive(Default)]
struct Seen {
    pattern: Option<Span>,
    gating: Option<Span>,
    wales: Option<Span>,
    wales_given: bool,
    sets: Vec<(String, Span)>,
}

fn parse_color(text: &str) -> Option<[u8; 3]> {
    let hex = text.strip_prefix('#')?;
    if hex.len() != 6 || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
    Some([byte(0)?, byte(2)?, byte(4)?])
}

/// The closest name within two edits (or differing only in case), for "did you mean".
fn closest<'a>(word: &str, names: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    names
        .into_iter()
        .map(|name| {
            let d = if name.eq_ignore_ascii_case(word) {
                0
            } else {
                crate::syntax::edit_distance(word, name)
            };
            (d, name)
        })
        .filter(|&(d, name)| d <= 2 && d < name.len())
        .min()
        .map(|(_, name)| name)
}

/// How much a statement expands to, for the size limits (saturating: repeat counts multiply).
#[derive(Clone, Copy, Default)]
struct Cost {
    rows: u128,
    transfers: u128,
}

impl Cost {
    fn add(self, other: Cost) -> Cost {
        Cost {
            rows: self.rows.saturating_add(other.rows),
            transfers: self.transfers.saturating_add(other.transfers),
        }
    }

    fn times(self, n: u128) -> Cost {
        Cost {
            rows: self.rows.saturating_mul(n),
            transfers: self.transfers.saturating_mul(n),
        }
    }
}

/// Static checks: every statement on its own, once, however often a repeat runs it.
struct Checker<'h, 'd> {
    header: &'h Header,
    diagnostics: &'d mut Vec<Diagnostic>,
}

impl Checker<'_, '_> {
    fn check_body(&mut self, statements: &[Statement]) -> Cost {
        self.check_list(statements, None)
    }

    fn check_list(&mut self, statements: &[Statement], course: Option<Span>) -> Cost {
        statements
            .iter()
            .map(|s| self.check(s, course))
            .fold(Cost::default(), Cost::add)
    }

    fn check(&mut self, statement: &Statement, course: Option<Span>) -> Cost {
        match &statement.kind {
            StatementKind::Row(row) => {
                self.check_row(row);
                Cost {
                    rows: 1,
                    transfers: 0,
                }
            }
            StatementKind::Course(block) => {
                if let Some(outer) = course {
                    self.diagnostics.push(
                        Diagnostic::error(
                            "knit::nested_course",
                            "`course` blocks cannot be nested",
                            keyword_span(statement),
                        )
                        .with_label("inner course")
                        .with_related(outer, "inside this course")
                        .with_help(
                            "close the outer course first: rows of one course share one height",
                        ),
                    );
                }
                if !contains_row(&block.body) {
                    self.diagnostics.push(
                        Diagnostic::warning(
                            "knit::empty_course",
                            "course block has no rows",
                            keyword_span(statement),
                        )
                        .with_label("no row inside")
                        .with_help(
                            "a course without rows adds no pattern course; remove the block",
                        ),
                    );
                }
                self.check_list(&block.body, Some(keyword_span(statement)))
            }
            StatementKind::Repeat { count, block } => {
                let body = self.check_list(&block.body, course);
                match count.value {
                    Some(n) if n < 1 => {
                        self.diagnostics.push(
                            Diagnostic::error(
                                "knit::repeat_count",
                                format!("repeat count must be at least 1, found {n}"),
                                count.span,
                            )
                            .with_label("not a number of repetitions")
                            .with_help("remove the block to knit nothing, or write `repeat 1`"),
                        );
                        Cost::default()
                    }
                    Some(n) => body.times(n as u128),
                    None => Cost::default(),
                }
            }
            StatementKind::Xfer { needles, target } => {
                let mut count = 0u128;
                for range in needles {
                    if let Some((first, last)) = self.needle_range(range) {
                        count += u128::from(last - first + 1);
                        if range.bed == target.bed {
                            self.diagnostics.push(
                                Diagnostic::error(
                                    "knit::xfer_same_bed",
                                    format!(
                                        "cannot transfer {} to the {} bed: it is already on it",
                                        &range_text(range),
                                        target.bed.name()
                                    ),
                                    range.span,
                                )
                                .with_label(format!("on the {} bed", range.bed.name()))
                                .with_related(target.span, "target bed")
                                .with_help(format!(
                                    "transfers go to the bed across: write `-> {}`, or list {}-bed needles",
                                    range.bed.opposite().name(),
                                    target.bed.opposite().name()
                                )),
                            );
                        }
                    }
                }
                Cost {
                    rows: 0,
                    transfers: count.max(1),
                }
            }
            StatementKind::Rack(amount) => {
                if let (Some(r), Some(wales)) = (amount.value, self.header.wales)
                    && r.unsigned_abs() >= u64::from(wales)
                    && r != 0
                {
                    self.diagnostics.push(
                        Diagnostic::error(
                            "knit::rack_range",
                            format!("racking {r} is beyond the bed: with {wales} wales no needle would face another"),
                            amount.span,
                        )
                        .with_label("too far")
                        .with_help(format!("rack between {} and {}", 1 - i64::from(wales), i64::from(wales) - 1)),
                    );
                }
                Cost {
                    rows: 0,
                    transfers: 1,
                }
            }
            StatementKind::Cable { first, second, .. } => {
                let a = self.needle_range(first);
                let b = self.needle_range(second);
                if let (Some(a), Some(b)) = (a, b) {
                    if first.bed != second.bed {
                        self.diagnostics.push(
                            Diagnostic::error(
                                "knit::cable",
                                "the two groups of a cable must be on one bed",
                                second.span,
                            )
                            .with_label(format!("on the {} bed", second.bed.name()))
                            .with_related(first.span, format!("on the {} bed", first.bed.name())),
                        );
                    } else if b.0 != a.1 + 1 {
                        self.diagnostics.push(
                            Diagnostic::error(
                                "knit::cable",
                                "the two groups of a cable must be side by side, left group first",
                                second.span,
                            )
                            .with_label(format!("starts at needle {}", b.0))
                            .with_related(first.span, format!("ends at needle {}", a.1))
                            .with_help(format!(
                                "the second group should start at needle {}",
                                a.1 + 1
                            )),
                        );
                    }
                }
                Cost {
                    rows: 0,
                    transfers: 2 * 16,
                }
            }
            _ => Cost::default(),
        }
    }

    fn check_row(&mut self, row: &ast::RowStmt) {
        if self.header.yarn_index(&row.yarn.name).is_none()
            && !self.header.yarns.is_empty()
            && !self.header.yarn_lost
        {
            let names: Vec<&str> = self.header.yarns.iter().map(|y| y.name.as_str()).collect();
            let help = match closest(&row.yarn.name, names.iter().copied()) {
                Some(name) => format!("did you mean `{name}`?"),
                None => format!(
                    "declared yarns: {}; or declare it with `yarn {}` in the header",
                    names.join(", "),
                    row.yarn.name
                ),
            };
            self.diagnostics.push(
                Diagnostic::error(
                    "knit::unknown_yarn",
                    format!("unknown yarn `{}`", row.yarn.name),
                    row.yarn.span,
                )
                .with_label("not declared")
                .with_help(help),
            );
        }
        let mut seen: [Option<Span>; 2] = [None, None];
        for (bed, chart) in &row.charts {
            let slot = &mut seen[bed.bed as usize];
            if let Some(first) = *slot {
                self.diagnostics.push(
                    Diagnostic::error(
                        "knit::duplicate_bed",
                        format!("`{}` is given twice in one row", bed.bed.name()),
                        bed.span,
                    )
                    .with_label("given again")
                    .with_related(first, "first given here")
                    .with_help("a row has at most one front chart and one back chart"),
                );
                continue;
            }
            *slot = Some(bed.span);
            self.check_chart(chart);
        }
    }

    fn check_chart(&mut self, chart: &Chart) {
        let mut total: u128 = 0;
        let mut symbols_ok = true;
        for term in &chart.terms {
            let motif = &term.motif;
            let mut len: u128 = 0;
            for (offset, c) in motif.value.char_indices() {
                match c {
                    'K' | 'T' | '-' => len += 1,
                    ' ' | '\t' => {}
                    // Invalid UTF-8, already reported.
                    char::REPLACEMENT_CHARACTER => symbols_ok = false,
                    other => {
                        symbols_ok = false;
                        let span = if motif.escaped {
                            motif.span
                        } else {
                            let at = motif.content.start as usize + offset;
                            Span::new(at, at + other.len_utf8())
                        };
                        let help = match other {
                            'k' | 't' => {
                                format!("symbols are upper case: `{}`", other.to_ascii_uppercase())
                            }
                            '.' | '_' => "a float is written `-`".to_owned(),
                            _ => "use K (loop), T (tuck) or - (float)".to_owned(),
                        };
                        self.diagnostics.push(
                            Diagnostic::error(
                                "knit::chart_symbol",
                                format!("unknown chart symbol `{}`", other.escape_debug()),
                                span,
                            )
                            .with_label("not K, T or -")
                            .with_help(help),
                        );
                    }
                }
            }
            let times = match &term.times {
                None => 1,
                Some(IntLit { value: None, .. }) => {
                    symbols_ok = false;
                    continue;
                }
                Some(IntLit {
                    value: Some(n),
                    span,
                }) => {
                    if *n < 1 {
                        symbols_ok = false;
                        self.diagnostics.push(
                            Diagnostic::error(
                                "knit::motif_count",
                                format!("motif repeat count must be at least 1, found {n}"),
                                *span,
                            )
                            .with_label("not a number of repetitions")
                            .with_help("leave the motif out, or write `* 1`"),
                        );
                        continue;
                    }
                    *n as u128
                }
            };
            total = total.saturating_add(len.saturating_mul(times));
        }
        let Some(wales) = self.header.wales else {
            return;
        };
        if symbols_ok && total != u128::from(wales) {
            let wales = u128::from(wales);
            let help = if total < wales {
                let n = wales - total;
                format!("add {n} symbol{}", if n == 1 { "" } else { "s" })
            } else {
                let n = total - wales;
                format!("remove {n} symbol{}", if n == 1 { "" } else { "s" })
            };
            self.diagnostics.push(
                Diagnostic::error(
                    "knit::chart_length",
                    format!("chart has {total} needles, wales is {wales}"),
                    chart.span,
                )
                .with_label(format!("{total} needles"))
                .with_help(help),
            );
        }
    }

    /// Checks a needle range against the bed; returns its first and last needle.
    fn needle_range(&mut self, range: &NeedleRange) -> Option<(u32, u32)> {
        let first = range.first.value?;
        let last = match &range.last {
            Some((bed, lit)) => {
                if *bed != range.bed {
                    self.diagnostics.push(
                        Diagnostic::error(
                            "knit::needle_range",
                            format!("needle range {} mixes beds", &range_text(range)),
                            range.span,
                        )
                        .with_label("both ends must be on one bed")
                        .with_help(format!(
                            "write {}{}..{}{}",
                            range.bed.letter(),
                            first,
                            range.bed.letter(),
                            lit.value.unwrap_or(first)
                        )),
                    );
                    return None;
                }
                lit.value?
            }
            None => first,
        };
        if last < first {
            self.diagnostics.push(
                Diagnostic::error(
                    "knit::needle_range",
                    format!("needle range {} is reversed", &range_text(range)),
                    range.span,
                )
                .with_label("the first needle is right of the last")
                .with_help(format!(
                    "write {b}{last}..{b}{first}",
                    b = range.bed.letter()
                )),
            );
            return None;
        }
        let wales = self.header.wales?;
        for (n, span) in [
            (first, range.first.span),
            (
                last,
                range.last.as_ref().map_or(range.first.span, |l| l.1.span),
            ),
        ] {
            if n < 1 || n > i64::from(wales) {
                self.diagnostics.push(
                    Diagnostic::error(
                        "knit::needle_off_bed",
                        format!("needle {}{n} does not exist", range.bed.letter()),
                        Span::new(span.start as usize - 1, span.end as usize),
                    )
                    .with_label(format!("needles are 1..{wales}")),
                );
                return None;
            }
        }
        Some((first as u32, last as u32))
    }
}

fn keyword_span(statement: &Statement) -> Span {
    let len = statement.kind.keyword().len();
    Span::new(
        statement.span.start as usize,
        statement.span.start as usize + len,
    )
}

fn contains_row(statements: &[Statement]) -> bool {
    statements.iter().any(|s| match &s.kind {
        StatementKind::Row(_) => true,
        StatementKind::Repeat { block, .. } | StatementKind::Course(block) => {
            contains_row(&block.body)
        }
        _ => false,
    })
}

fn range_text(range: &NeedleRange) -> String {
    let number = |lit: &IntLit| lit.value.map_or("?".to_owned(), |v| v.to_string());
    match &range.last {
        Some((bed, last)) => format!(
            "{}{}..{}{}",
            range.bed.letter(),
            number(&range.first),
            bed.letter(),
            number(last)
        ),
        None => format!("{}{}", range.bed.letter(), number(&range.first)),
    }
}

/// Refuses a file that expands beyond the limits, before anything is allocated for it.
fn check_size(
    statements: &[Statement],
    header: &Header,
    wales: u32,
    total: Cost,
    diagnostics: &mut Vec<Diagnostic>,
) -> bool {
    let stitches = total.rows.saturating_mul(u128::from(wales));
    if stitches <= MAX_STITCHES && total.transfers <= MAX_TRANSFERS {
        return true;
    }
    // Point at the top-level statement that crosses the limit.
    let mut scratch = Vec::new();
    let mut checker = Checker {
        header,
        diagnostics: &mut scratch,
    };
    let mut running = Cost::default();
    let mut culprit = statements.first().map_or(Span::new(0, 0), |s| s.span);
    for statement in statements {
        running = running.add(checker.check(statement, None));
        if running.rows.saturating_mul(u128::from(wales)) > MAX_STITCHES
            || running.transfers > MAX_TRANSFERS
        {
            culprit = keyword_span(statement);
            break;
        }
    }
    let message = if stitches > MAX_STITCHES {
        format!(
            "pattern expands to {} rows × {wales} wales = {} stitches, the limit is {MAX_STITCHES}",
            big(total.rows),
            big(stitches)
        )
    } else {
        format!(
            "pattern expands to {} transfers and racks, the limit is {MAX_TRANSFERS}",
            big(total.transfers)
        )
    };
    diagnostics.push(
        Diagnostic::error("knit::limit", message, culprit)
            .with_label("the limit is crossed here")
            .with_help("lower the repeat counts or the number of wales"),
    );
    false
}

fn big(n: u128) -> String {
    if n == u128::MAX {
        "more than 10^38".to_owned()
    } else {
        n.to_string()
    }
}

/// The machine run: needle stacks, racking, pattern courses.
struct Machine {
    wales: u32,
    racking: i64,
    rack_span: Option<Span>,
    stacks: [Vec<Vec<LoopId>>; 2],
    next_course: u32,
    /// The course of the `course` block being run, once it has a row.
    block_course: Option<Option<u32>>,
    next_direction: Vec<Direction>,
    /// Rows outside course blocks that a machine knits into one course.
    courses: CourseFinder,
    /// Where each row statement stands, for the fix of [`ONE_COURSE`].
    row_places: HashMap<Span, (u32, u32)>,
    diagram: Diagram,
    diagnostics: Vec<Diagnostic>,
    reported: HashSet<(&'static str, Span)>,
}

impl Machine {
    fn new(
        header: &Header,
        wales: u32,
        default_name: &str,
        row_places: HashMap<Span, (u32, u32)>,
    ) -> Machine {
        Machine {
            wales,
            racking: 0,
            rack_span: None,
            stacks: [
                vec![Vec::new(); wales as usize],
                vec![Vec::new(); wales as usize],
            ],
            next_course: 0,
            block_course: None,
            next_direction: vec![Direction::Right; header.yarns.len()],
            courses: CourseFinder::new(wales as usize),
            row_places,
            diagram: Diagram {
                name: header
                    .name
                    .clone()
                    .unwrap_or_else(|| default_name.to_owned()),
                gating: header.gating,
                wales,
                yarns: header.yarns.clone(),
                params: header.params,
                rows: Vec::new(),
                units: Vec::new(),
                loops: Vec::new(),
                events: Vec::new(),
                courses: 0,
            },
            diagnostics: Vec::new(),
            reported: HashSet::new(),
        }
    }

    /// Allocates once for the whole diagram (the cost is known before the run).
    fn reserve(&mut self, cost: Cost) {
        let rows = cost.rows.min(MAX_STITCHES) as usize;
        let stitches = rows * self.wales as usize;
        self.diagram.rows.reserve_exact(rows);
        self.diagram.units.reserve_exact(2 * stitches);
        self.diagram.loops.reserve(stitches);
        self.diagram
            .events
            .reserve(cost.transfers.min(MAX_TRANSFERS) as usize);
    }

    /// Reports a diagnostic once per statement, however often a repeat runs it.
    fn report(&mut self, diagnostic: Diagnostic) {
        if self.diagnostics.len() < MAX_DIAGNOSTICS
            && self.reported.insert((diagnostic.code, diagnostic.span))
        {
            self.diagnostics.push(diagnostic);
        }
    }

    fn run(&mut self, statements: &[Statement]) {
        for statement in statements {
            self.statement(statement);
        }
    }

    fn statement(&mut self, statement: &Statement) {
        match &statement.kind {
            StatementKind::Row(row) => self.row(row, statement.span),
            StatementKind::Course(Block { body, .. }) => {
                self.block_course = Some(None);
                self.run(body);
                self.block_course = None;
            }
            StatementKind::Repeat { count, block } => {
                for _ in 0..count.value.unwrap_or(0) {
                    self.run(&block.body);
                }
            }
            StatementKind::Rack(amount) => {
                let r = amount.value.unwrap_or(0);
                self.racking = r;
                self.rack_span = Some(statement.span);
                self.event(statement.span, EventKind::Rack(r as i32));
            }
            StatementKind::Xfer { needles, target } => {
                for range in needles.iter().filter(|r| r.bed != target.bed) {
                    let Some(first) = range.first.value else {
                        continue;
                    };
                    let last = range.last.as_ref().map_or(Some(first), |l| l.1.value);
                    let Some(last) = last else { continue };
                    let on_bed = |n: i64| (1..=i64::from(self.wales)).contains(&n);
                    if !on_bed(first) || !on_bed(last) {
                        continue; // reported by the static checks
                    }
                    for index in first as u32..=last as u32 {
                        let from = Needle {
                            bed: target.bed.opposite(),
                            index,
                        };
                        self.transfer(from, statement.span);
                    }
                }
            }
            StatementKind::Cable {
                first,
                over,
                second,
            } => self.cable(first, *over, second, statement.span),
            _ => {}
        }
    }

    fn event(&mut self, span: Span, kind: EventKind) {
        let closed = self.courses.interrupt();
        self.one_course(closed);
        self.diagram.events.push(Event {
            before_row: self.diagram.rows.len() as u32,
            span,
            kind,
        });
    }

    /// Moves every loop of `from` to the needle across at the current racking (knitout
    /// convention: at rack R, fn faces b(n-R)).
    fn transfer(&mut self, from: Needle, span: Span) {
        if from.index < 1 || from.index > self.wales {
            return; // reported by the static checks
        }
        let n = i64::from(from.index);
        let target = match from.bed {
            Bed::Front => n - self.racking,
            Bed::Back => n + self.racking,
        };
        let to_bed = from.bed.opposite();
        if target < 1 || target > i64::from(self.wales) {
            let mut d = Diagnostic::error(
                "knit::xfer_off_bed",
                format!(
                    "transfer target {}{target} is off the bed: at rack {}, {from} faces {}{target}",
                    to_bed.letter(),
                    self.racking,
                    to_bed.letter()
                ),
                span,
            )
            .with_label(format!("needles are 1..{}", self.wales))
            .with_help("change the racking, or transfer a needle whose partner is on the bed");
            if let Some(rack) = self.rack_span {
                d = d.with_related(rack, "racking set here");
            }
            self.report(d);
            return;
        }
        let to = Needle {
            bed: to_bed,
            index: target as u32,
        };
        let moved = std::mem::take(&mut self.stacks[from.bed as usize][from.index as usize - 1]);
        if moved.is_empty() {
            self.report(
                Diagnostic::warning(
                    "knit::xfer_empty",
                    format!("transfer from {from}, which holds no loops"),
                    span,
                )
                .with_label(format!("{from} is empty here"))
                .with_help("knit a loop on it first, or leave it out of the transfer"),
            );
        }
        let loops = moved.len() as u32;
        let stack = &mut self.stacks[to.bed as usize][to.index as usize - 1];
        if stack.is_empty() {
            *stack = moved;
        } else {
            stack.extend(moved);
        }
        self.event(
            span,
            EventKind::Transfer {
                from,
                to,
                loops,
                racking: self.racking as i32,
            },
        );
    }

    /// `cable A over B`: both groups to the other bed, then each back, racked onto the
    /// other's needles. The group listed over is moved last so it lies on top.
    fn cable(&mut self, first: &NeedleRange, over: bool, second: &NeedleRange, span: Span) {
        let bed = first.bed;
        let wales = i64::from(self.wales);
        let range = |r: &NeedleRange| {
            let a = r.first.value.unwrap_or(0).clamp(0, wales + 1) as u32;
            let b = r.last.as_ref().map_or(Some(i64::from(a)), |l| l.1.value);
            (a, b.unwrap_or(0).clamp(0, wales + 1) as u32)
        };
        let (a1, a2) = range(first);
        let (b1, b2) = range(second);
        if first.bed != second.bed
            || a2 < a1
            || b2 < b1
            || b1 != a2 + 1
            || a1 < 1
            || b2 > self.wales
        {
            return; // reported by the static checks
        }
        let (width_a, width_b) = (i64::from(a2 - a1 + 1), i64::from(b2 - b1 + 1));
        if self.racking != 0 {
            let mut d = Diagnostic::error(
                "knit::cable_racked",
                format!(
                    "cable at racking {}; a cable starts at racking 0",
                    self.racking
                ),
                span,
            )
            .with_label("racked here")
            .with_help("add `rack 0` before the cable");
            if let Some(rack) = self.rack_span {
                d = d.with_related(rack, "racking set here");
            }
            self.report(d);
            return;
        }
        let other = bed.opposite();
        for index in a1..=b2 {
            self.transfer(Needle { bed, index }, span);
        }
        // Racking that moves a loop from the other bed `shift` needles right onto `bed`.
        let rack_for = |shift: i64| if bed == Bed::Front { shift } else { -shift };
        let moves = [
            ((a1, a2), rack_for(width_b)),
            ((b1, b2), rack_for(-width_a)),
        ];
        let order: [usize; 2] = if over { [1, 0] } else { [0, 1] };
        for i in order {
            let ((start, end), rack) = moves[i];
            self.racking = rack;
            self.event(span, EventKind::Rack(rack as i32));
            for index in start..=end {
                self.transfer(Needle { bed: other, index }, span);
            }
        }
        self.racking = 0;
        self.event(span, EventKind::Rack(0));
    }

    fn row(&mut self, row: &ast::RowStmt, span: Span) {
        if self.racking != 0 {
            let mut d = Diagnostic::error(
                "knit::row_racked",
                format!(
                    "row at racking {}; rows are knitted at racking 0",
                    self.racking
                ),
                span,
            )
            .with_label("knitted while racked")
            .with_help("add `rack 0` before the row");
            if let Some(rack) = self.rack_span {
                d = d.with_related(rack, "racking set here");
            }
            self.report(d);
        }
        let Some(yarn) = self
            .diagram
            .yarns
            .iter()
            .position(|y| y.name == row.yarn.name)
        else {
            return;
        };
        let direction = match row.direction {
            Some((d, _)) => d,
            None => self.next_direction[yarn],
        };
        self.next_direction[yarn] = match direction {
            Direction::Right => Direction::Left,
            Direction::Left => Direction::Right,
        };
        let course = match &mut self.block_course {
            Some(Some(c)) => *c,
            Some(slot @ None) => {
                let c = self.next_course;
                self.next_course += 1;
                *slot = Some(c);
                c
            }
            None => {
                let c = self.next_course;
                self.next_course += 1;
                c
            }
        };
        let w = self.wales as usize;
        let row_index = self.diagram.rows.len() as u32;
        let start = self.diagram.units.len();
        self.diagram.units.resize(start + 2 * w, Op::Float);
        for (bed, chart) in &row.charts {
            let offset = start + if bed.bed == Bed::Back { w } else { 0 };
            expand_chart(chart, &mut self.diagram.units[offset..offset + w]);
        }
        self.diagram.rows.push(Row {
            yarn: yarn as u32,
            direction,
            course,
            span,
            first_loop: self.diagram.loops.len() as u32,
        });
        let closed = if self.block_course.is_some() {
            self.courses.interrupt()
        } else {
            let units = &self.diagram.units[start..start + 2 * w];
            self.courses
                .row(row_index as usize, &units[..w], &units[w..])
        };
        self.one_course(closed);
        let mut last_engaged: Option<u32> = None;
        let mut long_float: Option<(u32, u32)> = None;
        for index in 1..=self.wales {
            for bed in [Bed::Front, Bed::Back] {
                let at = start + if bed == Bed::Back { w } else { 0 } + index as usize - 1;
                let op = self.diagram.units[at];
                if op == Op::Float {
                    continue;
                }
                if let Some(last) = last_engaged
                    && index.saturating_sub(last + 1) > LONG_FLOAT_NEEDLES
                    && long_float.is_none()
                {
                    long_float = Some((last, index));
                }
                last_engaged = Some(index);
                let needle = Needle { bed, index };
                let id = self.diagram.loops.len() as LoopId;
                let stack = &mut self.stacks[bed as usize][index as usize - 1];
                let kind = if op == Op::Knit {
                    for &old in stack.iter() {
                        let old = &mut self.diagram.loops[old as usize];
                        old.knitted_off_by = id;
                        old.held = needle;
                    }
                    stack.clear();
                    StitchKind::Loop
                } else {
                    StitchKind::Tuck
                };
                stack.push(id);
                self.diagram.loops.push(Loop {
                    row: row_index,
                    formed: needle,
                    kind,
                    held: needle,
                    knitted_off_by: NOT_KNITTED_OFF,
                });
            }
        }
        if let Some((from, to)) = long_float {
            let chart = row.charts.first().map_or(span, |c| c.1.span);
            self.report(
                Diagnostic::warning(
                    "knit::long_float",
                    format!(
                        "float of {} needles (between needles {from} and {to}) is longer than {LONG_FLOAT_NEEDLES} needles",
                        to - from - 1
                    ),
                    chart,
                )
                .with_label("long float")
                .with_help("long floats snag; tuck or knit a needle in between"),
            );
        }
    }

    /// Warns of a group of rows that form one course, once per group of statements.
    fn one_course(&mut self, group: Option<std::ops::Range<usize>>) {
        let Some(group) = group else { return };
        let rows = &self.diagram.rows[group];
        if self
            .reported
            .contains(&(ONE_COURSE, courses::group_span(rows)))
        {
            return;
        }
        let warning = courses::warning(rows, &self.row_places);
        self.report(warning);
    }

    fn finish(mut self, diagnostics: &mut Vec<Diagnostic>) -> Option<Diagram> {
        let closed = self.courses.interrupt();
        self.one_course(closed);
        // Loops still on the needles: record where they ended.
        for bed in [Bed::Front, Bed::Back] {
            for (i, stack) in self.stacks[bed as usize].iter().enumerate() {
                for &id in stack {
                    self.diagram.loops[id as usize].held = Needle {
                        bed,
                        index: i as u32 + 1,
                    };
                }
            }
        }
        let mut tucks_by_row: Vec<(Span, u32, Needle)> = Vec::new();
        for l in &self.diagram.loops {
            if l.kind == StitchKind::Tuck && l.knitted_off_by().is_none() {
                let span = self.diagram.rows[l.row as usize].span;
                match tucks_by_row.iter_mut().find(|t| t.0 == span) {
                    Some(entry) => entry.1 += 1,
                    None => tucks_by_row.push((span, 1, l.formed)),
                }
            }
        }
        for (span, count, needle) in tucks_by_row {
            let message = if count == 1 {
                format!("tuck on {needle} is never knitted off")
            } else {
                format!("{count} tucks of this row (the first on {needle}) are never knitted off")
            };
            self.report(
                Diagnostic::warning("knit::tuck_never_knitted_off", message, span)
                    .with_label("tucked here")
                    .with_help(
                        "knit the needle in a later row (`K`), or the tuck gets a mass of its own",
                    ),
            );
        }
        self.diagram.courses = self.next_course;
        diagnostics.append(&mut self.diagnostics);
        Some(self.diagram)
    }
}

/// Writes a chart's ops into one bed's units. A chart of the wrong length (already reported)
/// fills what it can and stops at the end of the bed, however large its motif count.
fn expand_chart(chart: &Chart, units: &mut [Op]) {
    let mut slots = units.iter_mut();
    for term in &chart.terms {
        let times = term.times.as_ref().and_then(|t| t.value).unwrap_or(1);
        for _ in 0..times {
            for b in term.motif.value.bytes() {
                let op = match b {
                    b'K' => Op::Knit,
                    b'T' => Op::Tuck,
                    b'-' => Op::Float,
                    _ => continue,
                };
                match slots.next() {
                    Some(slot) => *slot = op,
                    None => return,
                }
            }
            if slots.len() == 0 {
                return;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostics::Severity;

    fn lowered(text: &str) -> Lowered {
        let (tree, diagnostics) = crate::syntax::parse(text);
        assert!(diagnostics.is_empty(), "{diagnostics:#?}");
        lower(&tree, "test")
    }

    fn diagram(text: &str) -> Diagram {
        let result = lowered(text);
        assert!(
            !has_errors(&result.diagnostics),
            "{:#?}",
            result.diagnostics
        );
        result.diagram.expect("no diagram")
    }

    fn codes(text: &str) -> Vec<&'static str> {
        lowered(text).diagnostics.iter().map(|d| d.code).collect()
    }

    fn f(index: u32) -> Needle {
        Needle {
            bed: Bed::Front,
            index,
        }
    }

    fn b(index: u32) -> Needle {
        Needle {
            bed: Bed::Back,
            index,
        }
    }

    #[test]
    fn a_knit_knits_off_what_the_needle_held() {
        let d = diagram("wales 2\nyarn a\nrow a front \"KK\"\nrow a front \"KK\"\n");
        assert_eq!(d.loops.len(), 4);
        let first = d.loop_at(0, f(1)).unwrap();
        let second = d.loop_at(1, f(1)).unwrap();
        assert_eq!(d.loops[first as usize].knitted_off_by(), Some(second));
        assert_eq!(d.loops[second as usize].knitted_off_by(), None);
        assert_eq!(d.loops[first as usize].held, f(1));
    }

    #[test]
    fn a_tuck_is_tied_to_the_next_loop_on_its_needle() {
        let d = diagram(
            "wales 3\nyarn a\nrow a front \"KKK\"\nrow a front \"KTK\"\nrow a front \"K-K\"\nrow a front \"KKK\"\n",
        );
        let tuck = d.loop_at(1, f(2)).unwrap();
        assert_eq!(d.loops[tuck as usize].kind, StitchKind::Tuck);
        // Row 3 floats past needle 2, so the tuck waits for row 4.
        let knit_off = d.loop_at(3, f(2)).unwrap();
        assert_eq!(d.loops[tuck as usize].knitted_off_by(), Some(knit_off));
        // The loop under the tuck is knitted off by the same loop: a stack of two.
        let under = d.loop_at(0, f(2)).unwrap();
        assert_eq!(d.loops[under as usize].knitted_off_by(), Some(knit_off));
        assert_eq!(d.loop_at(2, f(2)), None, "a float forms nothing");
    }

    #[test]
    fn a_tuck_never_knitted_off_is_a_warning() {
        let result = lowered("wales 2\nyarn a\nrow a front \"KK\"\nrow a front \"KT\"\n");
        assert_eq!(result.diagnostics.len(), 1);
        assert_eq!(result.diagnostics[0].severity, Severity::Warning);
        assert_eq!(result.diagnostics[0].code, "knit::tuck_never_knitted_off");
        assert!(result.diagram.is_some());
    }

    #[test]
    fn racking_follows_knitout_front_n_faces_back_n_minus_r() {
        let d = diagram(
            "wales 5\nyarn a\nrow a front \"KKKKK\"\nrack 2\nxfer f3 -> back\nrack -1\nxfer f4 -> back\nrack 0\n",
        );
        let transfers: Vec<(Needle, Needle)> = d
            .events
            .iter()
            .filter_map(|e| match e.kind {
                EventKind::Transfer { from, to, .. } => Some((from, to)),
                EventKind::Rack(_) => None,
            })
            .collect();
        assert_eq!(transfers, [(f(3), b(1)), (f(4), b(5))]);
        // Back to front: bN goes to f(N+R).
        let d =
            diagram("wales 5\nyarn a\nrow a back \"KKKKK\"\nrack 2\nxfer b1 -> front\nrack 0\n");
        assert!(matches!(
            d.events[1].kind,
            EventKind::Transfer { from, to, .. } if from == b(1) && to == f(3)
        ));
    }

    #[test]
    fn transferred_loops_stack_and_are_knitted_off_together() {
        let d = diagram(
            "wales 3\nyarn a\nrow a front \"KKK\"\nrow a back \"KKK\"\nxfer f2 -> back\nrow a back \"KKK\"\n",
        );
        let front_loop = d
            .loop_at(1, f(2))
            .unwrap_or_else(|| d.loop_at(0, f(2)).unwrap());
        let back_loop = d.loop_at(1, b(2)).unwrap();
        let knit_off = d.loop_at(2, b(2)).unwrap();
        assert_eq!(
            d.loops[front_loop as usize].knitted_off_by(),
            Some(knit_off)
        );
        assert_eq!(d.loops[front_loop as usize].held, b(2));
        assert_eq!(d.loops[back_loop as usize].knitted_off_by(), Some(knit_off));
        assert!(matches!(
            d.events[0].kind,
            EventKind::Transfer { loops: 1, .. }
        ));
    }

    #[test]
    fn a_racked_transfer_moves_the_loop_to_another_wale() {
        let d = diagram(
            "wales 4\nyarn a\nrow a front \"KKKK\"\nxfer f2 -> back\nrack 1\nxfer b2 -> front\nrack 0\nrow a front \"KKKK\"\n",
        );
        let moved = d.loop_at(0, f(2)).unwrap();
        let knit_off = d.loop_at(1, f(3)).unwrap();
        assert_eq!(d.loops[moved as usize].knitted_off_by(), Some(knit_off));
        assert_eq!(d.loops[moved as usize].held, f(3));
        assert_eq!(d.loops[moved as usize].formed, f(2));
    }

    #[test]
    fn the_cable_macro_crosses_two_groups() {
        let d = diagram(
            "wales 6\nyarn a\nrow a front \"KKKKKK\"\ncable f2..f3 over f4..f5\nrow a front \"KKKKKK\"\n",
        );
        for (from, to) in [(2, 4), (3, 5), (4, 2), (5, 3)] {
            let l = d.loop_at(0, f(from)).unwrap();
            assert_eq!(d.loops[l as usize].held, f(to), "loop from f{from}");
        }
        // The group written first is moved last, so it lies on top.
        let last_transfer = d
            .events
            .iter()
            .rev()
            .find_map(|e| match e.kind {
                EventKind::Transfer { from, .. } => Some(from),
                EventKind::Rack(_) => None,
            })
            .unwrap();
        assert_eq!(last_transfer, b(3));
    }

    #[test]
    fn rows_of_a_course_block_share_one_course() {
        let d = diagram(
            "wales 2\nyarn a\nyarn b\nrow a front \"KK\"\ncourse {\n row a front \"K-\"\n row b front \"-K\"\n}\nrepeat 2 { course { row a front \"KK\" row b back \"KK\" } }\n",
        );
        let courses: Vec<u32> = d.rows.iter().map(|r| r.course).collect();
        assert_eq!(courses, [0, 1, 1, 2, 2, 3, 3]);
        assert_eq!(d.courses, 4);
    }

    #[test]
    fn directions_alternate_per_yarn_unless_given() {
        let d = diagram(
            "wales 1\nyarn a\nyarn b\nrow a front \"K\"\nrow b front \"K\"\nrow a front \"K\"\nrow b <- front \"K\"\nrow b front \"K\"\n",
        );
        let dirs: Vec<Direction> = d.rows.iter().map(|r| r.direction).collect();
        use Direction::*;
        assert_eq!(dirs, [Right, Right, Left, Left, Right]);
    }

    #[test]
    fn a_row_while_racked_names_the_rack() {
        let result = lowered("wales 4\nyarn a\nrack 1\nrow a front \"KKKK\"\n");
        let d = &result.diagnostics[0];
        assert_eq!(d.code, "knit::row_racked");
        assert_eq!(d.related.len(), 1);
        assert!(result.diagram.is_none());
    }

    #[test]
    fn errors_inside_a_repeat_are_reported_once() {
        let result =
            lowered("wales 4\nyarn a\nrepeat 50 {\n rack 1\n row a front \"KKKK\"\n rack 0\n}\n");
        assert_eq!(result.diagnostics.len(), 1);
    }

    #[test]
    fn static_and_run_errors_are_reported_together() {
        let found = codes(
            "wales 4\nyarn a\nrow b front \"KKKK\"\nrow a front \"KKK\"\nrack 3\nxfer f1 -> back\nrack 0\n",
        );
        assert_eq!(
            found,
            [
                "knit::unknown_yarn",
                "knit::chart_length",
                "knit::xfer_off_bed"
            ]
        );
    }

    #[test]
    fn limits_are_checked_before_anything_is_allocated() {
        let found = codes(
            "wales 1000\nyarn a\nrepeat 1000000000 { repeat 1000000000 { row a front \"K\" * 1000 } }\n",
        );
        assert_eq!(found, ["knit::limit"]);
    }

    #[test]
    fn header_after_knitting_is_an_error_but_still_applied() {
        let found = codes("yarn a\nrow a front \"KK\"\nwales 2\n");
        assert_eq!(found, ["knit::header_after_body"]);
    }

    #[test]
    fn loops_are_stored_in_column_order() {
        let d = diagram("gating rib\nwales 3\nyarn a\nrow a front \"K-K\" back \"-KK\"\n");
        let columns: Vec<u32> = d.loops.iter().map(Loop::column).collect();
        assert_eq!(columns, [1, 4, 5, 6]);
        assert_eq!(d.gating, Gating::Rib);
    }
}
