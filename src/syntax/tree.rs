//! The syntax tree builder: pest's pairs → the owned [`ast`](super::ast) nodes, each with its
//! span, and the literal checks (unterminated strings, overflowing numbers, unclosed blocks).

use pest::iterators::Pair;

use super::Rule;
use super::ast::*;
use crate::diagnostics::{Diagnostic, Span};

pub(super) struct Builder<'t, 'd> {
    pub(super) text: &'t str,
    pub(super) diagnostics: &'d mut Vec<Diagnostic>,
    pub(super) unreadable: Vec<(Span, String)>,
    /// `{` in unreadable lines not yet closed, so their `}` is not reported again.
    pub(super) junk_open_blocks: usize,
}

pub(super) fn span_of(pair: &Pair<'_, Rule>) -> Span {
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
    pub(super) fn statements<'i>(
        &mut self,
        pairs: impl Iterator<Item = Pair<'i, Rule>>,
    ) -> Vec<Statement> {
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
                let mut carriers = Vec::new();
                for attribute in inner {
                    let rule = attribute.as_rule();
                    let value = attribute.into_inner().find(|p| !is_keyword(p.as_rule()))?;
                    match rule {
                        Rule::yarn_color => colors.push(self.string(value)),
                        Rule::yarn_carrier => carriers.push(self.number(value)),
                        _ => radii.push(self.number(value)),
                    }
                }
                StatementKind::Yarn(YarnDecl {
                    name,
                    colors,
                    radii,
                    carriers,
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
                let mut rack = None;
                let mut charts = Vec::new();
                for part in inner {
                    match part.as_rule() {
                        Rule::row_rack => rack = Some(self.number(part.into_inner().nth(2)?)),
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
                    rack,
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
                let mut to_slider = None;
                for part in inner {
                    match part.as_rule() {
                        Rule::needle_range => needles.push(self.needle_range(part)),
                        Rule::bed => target = Some(bed(part)),
                        Rule::kw_slider => to_slider = Some(span_of(&part)),
                        _ => {}
                    }
                }
                StatementKind::Xfer {
                    needles,
                    target: target?,
                    to_slider,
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
            Rule::machine_stmt => MachineStmt::Machine(self.string(inner.next()?)).into(),
            Rule::gauge_stmt => MachineStmt::Gauge(self.integer(inner.next()?)).into(),
            Rule::position_stmt => MachineStmt::Position(ident(inner.next()?)).into(),
            Rule::width_stmt => MachineStmt::Width(self.integer(inner.next()?)).into(),
            Rule::carriers_stmt => MachineStmt::Carriers(self.integer(inner.next()?)).into(),
            Rule::stitch_stmt => MachineStmt::Stitch(self.integer(inner.next()?)).into(),
            Rule::pause_stmt => MachineStmt::Pause(inner.next().map(|p| self.string(p))).into(),
            Rule::carrier_stmt => {
                let op = match inner.next()?.into_inner().next()?.as_rule() {
                    Rule::kw_inhook => CarrierOp::Inhook,
                    Rule::kw_releasehook => CarrierOp::Releasehook,
                    Rule::kw_outhook => CarrierOp::Outhook,
                    Rule::kw_in => CarrierOp::In,
                    _ => CarrierOp::Out,
                };
                let yarns = inner.map(ident).collect();
                MachineStmt::Carrier { op, yarns }.into()
            }
            Rule::miss_stmt => {
                let kick = inner.next()?.into_inner().next()?.as_rule() == Rule::kw_kick;
                let yarn = ident(inner.next()?);
                let part = inner.next()?;
                let dir = if part.as_str() == "->" {
                    Direction::Right
                } else {
                    Direction::Left
                };
                let direction = (dir, span_of(&part));
                let needles = inner.map(|part| self.needle_range(part)).collect();
                MachineStmt::Miss {
                    kick,
                    yarn,
                    direction,
                    needles,
                }
                .into()
            }
            Rule::knitout_stmt => MachineStmt::Knitout(self.string(inner.next()?)).into(),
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
                let slider = p.as_str()[1..].starts_with('s');
                let digits = if slider { 2 } else { 1 };
                let s = span_of(&p);
                let number = p.as_str()[digits..].parse::<i64>().ok();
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
                let number_span = Span::new(s.start as usize + digits, s.end as usize);
                let number = IntLit {
                    value: number,
                    span: number_span,
                };
                (bed, slider, number)
            })
            .collect::<Vec<_>>()
            .into_iter();
        let (bed, slider, mut first) =
            needles
                .next()
                .unwrap_or((Bed::Front, false, IntLit { value: None, span }));
        let last = needles.next();
        if let Some((_, last_slider, _)) = &last
            && *last_slider != slider
        {
            // Reported here; later stages skip a range without a first needle.
            first.value = None;
            self.diagnostics.push(
                Diagnostic::error(
                    "knit::needle_range",
                    "a needle range runs from a needle to a slider",
                    span,
                )
                .with_label("both ends must be needles, or both sliders")
                .with_help("write sliders as `bs2..bs5` and needles as `b2..b5`"),
            );
        }
        NeedleRange {
            bed,
            slider,
            first,
            last: last.map(|(bed, _, number)| (bed, number)),
            span,
        }
    }
}

impl From<MachineStmt> for StatementKind {
    fn from(directive: MachineStmt) -> StatementKind {
        StatementKind::Machine(directive)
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
            | Rule::kw_carrier
            | Rule::kw_set
            | Rule::kw_row
            | Rule::kw_course
            | Rule::kw_repeat
            | Rule::kw_xfer
            | Rule::kw_drop
            | Rule::kw_rack
            | Rule::kw_cable
            | Rule::kw_machine
            | Rule::kw_gauge
            | Rule::kw_position
            | Rule::kw_width
            | Rule::kw_carriers
            | Rule::kw_stitch
            | Rule::kw_pause
            | Rule::kw_miss
            | Rule::kw_kick
            | Rule::kw_knitout
    )
}
