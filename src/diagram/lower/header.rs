//! The header statements: pattern, wales, gating, yarns and parameters.

use super::DEFAULT_COLORS;
use crate::diagnostics::{Diagnostic, Span};
use crate::diagram::params::{KEYS, SetOutcome};
use crate::diagram::*;
use crate::syntax::ast::{self, Statement, StatementKind};

/// Everything the header statements say.
pub(super) struct Header {
    pub(super) name: Option<String>,
    pub(super) gating: Gating,
    pub(super) wales: Option<u32>,
    pub(super) yarns: Vec<Yarn>,
    pub(super) params: Params,
    /// A `yarn` statement could not be read, so unknown yarns are not worth reporting.
    pub(super) yarn_lost: bool,
}

impl Header {
    pub(super) fn collect(file: &ast::File, diagnostics: &mut Vec<Diagnostic>) -> Header {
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
    pub(super) fn collect_nested(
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

    pub(super) fn apply(
        &mut self,
        statement: &Statement,
        seen: &mut Seen,
        diagnostics: &mut Vec<Diagnostic>,
    ) {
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

    pub(super) fn yarn(
        &mut self,
        decl: &ast::YarnDecl,
        span: Span,
        diagnostics: &mut Vec<Diagnostic>,
    ) {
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

    pub(super) fn yarn_index(&self, name: &str) -> Option<u32> {
        self.yarns
            .iter()
            .position(|y| y.name == name)
            .map(|i| i as u32)
    }
}

#[derive(Default)]
pub(super) struct Seen {
    pub(super) pattern: Option<Span>,
    pub(super) gating: Option<Span>,
    pub(super) wales: Option<Span>,
    pub(super) wales_given: bool,
    pub(super) sets: Vec<(String, Span)>,
}

pub(super) fn parse_color(text: &str) -> Option<[u8; 3]> {
    let hex = text.strip_prefix('#')?;
    if hex.len() != 6 || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
    Some([byte(0)?, byte(2)?, byte(4)?])
}

/// The closest name within two edits (or differing only in case), for "did you mean".
pub(super) fn closest<'a>(word: &str, names: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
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
