//! Static checks of every statement and the size limits, before the machine runs.

use super::header::{Header, closest};
use super::{MAX_STITCHES, MAX_TRANSFERS};
use crate::diagnostics::{Diagnostic, Span};
use crate::syntax::ast::{self, Chart, IntLit, NeedleRange, Statement, StatementKind};

/// How much a statement expands to, for the size limits (saturating: repeat counts multiply).
#[derive(Clone, Copy, Default)]
pub(super) struct Cost {
    pub(super) rows: u128,
    pub(super) transfers: u128,
}

impl Cost {
    pub(super) fn add(self, other: Cost) -> Cost {
        Cost {
            rows: self.rows.saturating_add(other.rows),
            transfers: self.transfers.saturating_add(other.transfers),
        }
    }

    pub(super) fn times(self, n: u128) -> Cost {
        Cost {
            rows: self.rows.saturating_mul(n),
            transfers: self.transfers.saturating_mul(n),
        }
    }
}

/// Static checks: every statement on its own, once, however often a repeat runs it.
pub(super) struct Checker<'h, 'd> {
    pub(super) header: &'h Header,
    pub(super) diagnostics: &'d mut Vec<Diagnostic>,
}

impl Checker<'_, '_> {
    pub(super) fn check_body(&mut self, statements: &[Statement]) -> Cost {
        self.check_list(statements, None)
    }

    pub(super) fn check_list(&mut self, statements: &[Statement], course: Option<Span>) -> Cost {
        statements
            .iter()
            .map(|s| self.check(s, course))
            .fold(Cost::default(), Cost::add)
    }

    pub(super) fn check(&mut self, statement: &Statement, course: Option<Span>) -> Cost {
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
            StatementKind::Xfer {
                needles,
                target,
                to_slider,
            } => {
                let mut count = 0u128;
                for range in needles {
                    if let Some((first, last)) = self.needle_range(range) {
                        count += u128::from(last - first + 1);
                        if let (true, Some(slider)) = (range.slider, to_slider) {
                            self.diagnostics.push(
                                Diagnostic::error(
                                    "knit::slider_to_slider",
                                    format!(
                                        "cannot transfer {} to a slider: sliders give their loops \
                                         to needles",
                                        range_text(range)
                                    ),
                                    range.span,
                                )
                                .with_label("a slider")
                                .with_related(*slider, "target slider")
                                .with_help(format!(
                                    "write `-> {}` to give the loops to the needles across",
                                    target.bed.name()
                                )),
                            );
                        } else if range.bed == target.bed {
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
            StatementKind::Drop { needles } => {
                let mut count = 0u128;
                for range in needles {
                    if let Some((first, last)) = self.needle_range(range) {
                        count += u128::from(last - first + 1);
                        self.needles_only(range, "drop");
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
                // Both reported when both are sliders.
                let sliders =
                    self.needles_only(first, "cable") | self.needles_only(second, "cable");
                if let (Some(a), Some(b), false) = (a, b, sliders) {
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
            StatementKind::Machine(directive) => self.check_directive(directive),
            _ => Cost::default(),
        }
    }

    pub(super) fn check_row(&mut self, row: &ast::RowStmt) {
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
        if let Some(rack) = &row.rack {
            self.check_row_rack(row, rack);
        }
    }

    pub(super) fn check_chart(&mut self, chart: &Chart) {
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

    /// A slider in a statement that stitches or drops is an error: sliders only take loops
    /// by `xfer` and give them back. True when `range` is a slider range.
    pub(super) fn needles_only(&mut self, range: &NeedleRange, statement: &str) -> bool {
        if range.slider {
            self.diagnostics.push(
                Diagnostic::error(
                    "knit::slider_use",
                    format!(
                        "`{statement}` on slider {}: a slider only holds loops between transfers",
                        range_text(range)
                    ),
                    range.span,
                )
                .with_label("a slider, not a needle")
                .with_help(format!(
                    "`{statement}` the needle ({}), or move the slider's loops to a needle first \
                     with `xfer`",
                    range_text(&NeedleRange {
                        slider: false,
                        ..range.clone()
                    })
                )),
            );
        }
        range.slider
    }

    /// Checks a needle range against the bed; returns its first and last needle.
    pub(super) fn needle_range(&mut self, range: &NeedleRange) -> Option<(u32, u32)> {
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
                            "write {b}{first}..{b}{}",
                            lit.value.unwrap_or(first),
                            b = range_letters(range)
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
                    b = range_letters(range)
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
                        Span::new(
                            span.start as usize - 1 - usize::from(range.slider),
                            span.end as usize,
                        ),
                    )
                    .with_label(format!("needles are 1..{wales}")),
                );
                return None;
            }
        }
        Some((first as u32, last as u32))
    }
}

pub(super) fn keyword_span(statement: &Statement) -> Span {
    let len = statement.kind.keyword().len();
    Span::new(
        statement.span.start as usize,
        statement.span.start as usize + len,
    )
}

pub(super) fn contains_row(statements: &[Statement]) -> bool {
    statements.iter().any(|s| match &s.kind {
        StatementKind::Row(_) => true,
        StatementKind::Repeat { block, .. } | StatementKind::Course(block) => {
            contains_row(&block.body)
        }
        _ => false,
    })
}

/// `f`, `b`, `fs` or `bs`: how the range's needles are spelled before their numbers.
fn range_letters(range: &NeedleRange) -> String {
    let s = if range.slider { "s" } else { "" };
    format!("{}{s}", range.bed.letter())
}

pub(super) fn range_text(range: &NeedleRange) -> String {
    let number = |lit: &IntLit| lit.value.map_or("?".to_owned(), |v| v.to_string());
    let s = if range.slider { "s" } else { "" };
    match &range.last {
        Some((bed, last)) => format!(
            "{}{}..{}{s}{}",
            range_letters(range),
            number(&range.first),
            bed.letter(),
            number(last)
        ),
        None => format!("{}{}", range_letters(range), number(&range.first)),
    }
}

/// Refuses a file that expands beyond the limits, before anything is allocated for it.
pub(super) fn check_size(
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

pub(super) fn big(n: u128) -> String {
    if n == u128::MAX {
        "more than 10^38".to_owned()
    } else {
        n.to_string()
    }
}
