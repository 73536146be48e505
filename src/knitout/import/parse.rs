//! Reading knitout text: lines, headers, `;knitc` comments and instructions, each handed
//! to the machine with its span.

use super::MAX_NEEDLE_NUMBER;
use super::machine::{Carrier, CarrierState, KnitoutNeedle, MetaYarn, Reader, Step, Stitch};
use crate::diagnostics::{Diagnostic, Span};
use crate::diagram::directives::{CarrierOp, MAX_STITCH_NUMBER, is_extension};
use crate::diagram::params::SetOutcome;
use crate::diagram::{Bed, Direction, MAX_WALES, Params};
use crate::knitout::colors::hex_color;
use crate::knitout::export::{META, quoted};

/// One whitespace-separated word of an instruction, with its span.
#[derive(Clone, Copy)]
pub(super) struct Token<'t> {
    pub(super) text: &'t str,
    pub(super) span: Span,
}

pub(super) fn tokens(code: &str, start: usize) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    let mut word: Option<usize> = None;
    for (i, c) in code.char_indices().chain([(code.len(), ' ')]) {
        match (c.is_whitespace(), word) {
            (true, Some(w)) => {
                out.push(Token {
                    text: &code[w..i],
                    span: Span::new(start + w, start + i),
                });
                word = None;
            }
            (false, None) => word = Some(i),
            _ => {}
        }
    }
    out
}

pub(super) fn join(tokens: &[Token]) -> Span {
    match (tokens.first(), tokens.last()) {
        (Some(a), Some(b)) => a.span.join(b.span),
        _ => Span::default(),
    }
}

impl Reader {
    pub(super) fn line(&mut self, index: usize, line: &str, start: usize) {
        let span = Span::new(start, start + line.len());
        if index == 0 {
            if let Some(version) = line.strip_prefix(";!knitout-") {
                if version.trim() != "2" {
                    self.report(
                        Diagnostic::warning(
                            "knitout::version",
                            format!("knitout version `{}` is read as version 2", version.trim()),
                            span,
                        )
                        .with_label("version line")
                        .with_help("knitc reads knitout-2 (spec v0.6)"),
                    );
                }
                return;
            }
            self.report(
                Diagnostic::warning(
                    "knitout::version",
                    "no `;!knitout-2` line: read as knitout-2",
                    span,
                )
                .with_label("the first line of a knitout program names its version")
                .with_help("start the file with `;!knitout-2`"),
            );
        }
        if let Some(meta) = line.strip_prefix(META) {
            self.meta_comment(meta, start + META.len(), span);
            return;
        }
        if !self.started
            && let Some(header) = line.strip_prefix(";;")
        {
            self.header(header, start + 2, span);
            return;
        }
        let code = line.split(';').next().unwrap_or("");
        let words = tokens(code, start);
        if !words.is_empty() {
            self.started = true;
            self.instruction(&words);
        }
    }

    pub(super) fn header(&mut self, header: &str, start: usize, span: Span) {
        let Some((key, value)) = header.split_once(':') else {
            return; // a comment that happens to start with `;;`
        };
        let value = value.trim();
        if key == "Carriers" {
            let names: Vec<String> = value.split_whitespace().map(str::to_owned).collect();
            for name in &names {
                self.carrier_slot(name, span);
            }
            let numbered = names
                .iter()
                .enumerate()
                .all(|(i, n)| *n == (i + 1).to_string());
            if !numbered {
                self.ignored(
                    ";;Carriers:",
                    format!(
                        "the header `;;Carriers: {value}` is not kept: knitc's carriers are \
                         1..N"
                    ),
                    span,
                );
            } else if names.len() != 10 && !names.is_empty() {
                self.machine.lines.push(format!("carriers {}", names.len()));
            }
            self.declared = Some(names);
        } else if let Some(carrier) = key.strip_prefix("Yarn-") {
            let slot = self.carrier_slot(carrier.trim(), Span::new(start, start + key.len()));
            self.carriers[slot].description = Some(value.to_owned());
        } else {
            self.machine_header(key, value, span);
        }
    }

    /// `;;Machine:`, `;;Gauge:`, `;;Position:` and `;;Width:` become the `.knit` header
    /// statements that the export writes back (nothing when a value is the export's default);
    /// other headers, and values a `.knit` header cannot hold, are not kept, with a warning.
    fn machine_header(&mut self, key: &str, value: &str, span: Span) {
        let number = value.parse::<i64>().ok();
        let keyword = key.to_ascii_lowercase();
        let given = |lines: &[String]| lines.iter().any(|l| l.split(' ').next() == Some(&keyword));
        let line = match key {
            _ if given(&self.machine.lines) => {
                let what = format!(";;{key}:");
                let message = format!("a second `{what}` header is not kept");
                return self.ignored(&what, message, span);
            }
            "Machine" if !value.is_empty() && !value.contains(';') => {
                (value != "SWG091N2").then(|| format!("machine {}", quoted(value)))
            }
            "Gauge" if number.is_some_and(|g| (1..=100).contains(&g)) => {
                (value != "15").then(|| format!("gauge {value}"))
            }
            "Position" if ["Left", "Center", "Right", "Keep"].contains(&value) => {
                (value != "Keep").then(|| format!("position {value}"))
            }
            "Width" if number.is_some_and(|w| (1..=i64::from(MAX_WALES)).contains(&w)) => {
                Some(format!("width {value}"))
            }
            _ => {
                let what = format!(";;{key}:");
                return self.ignored(
                    &what,
                    format!("the header `{what} {value}` is not kept"),
                    span,
                );
            }
        };
        self.machine.lines.extend(line);
    }

    /// The index of a carrier by name, creating its record.
    pub(super) fn carrier_slot(&mut self, name: &str, span: Span) -> usize {
        if let Some(i) = self.carriers.iter().position(|c| c.name == name) {
            return i;
        }
        self.carriers.push(Carrier {
            name: name.to_owned(),
            state: CarrierState::Out,
            in_span: span,
            description: None,
            meta: None,
        });
        self.carriers.len() - 1
    }

    /// A carrier named by an instruction: it must be one of `;;Carriers:` when that is given.
    pub(super) fn carrier(&mut self, token: Token) -> Option<usize> {
        if let Some(declared) = &self.declared
            && !declared.iter().any(|d| d == token.text)
        {
            let list = declared.join(" ");
            self.report(
                Diagnostic::error(
                    "knitout::carrier",
                    format!(
                        "carrier `{}` is not one of the machine's carriers",
                        token.text
                    ),
                    token.span,
                )
                .with_label("unknown carrier")
                .with_help(format!("`;;Carriers:` lists {list}")),
            );
            return None;
        }
        Some(self.carrier_slot(token.text, token.span))
    }

    pub(super) fn meta_comment(&mut self, meta: &str, start: usize, span: Span) {
        let words = tokens(meta, start);
        let ok = match words.first().map(|t| t.text) {
            Some("pattern") => {
                let rest = meta
                    .trim_start()
                    .strip_prefix("pattern")
                    .unwrap_or("")
                    .trim();
                unquote(rest)
                    .map(|name| self.meta.pattern = Some(name))
                    .is_some()
            }
            Some("wales") => match words.get(1).and_then(|t| t.text.parse::<u32>().ok()) {
                Some(w) if w >= 1 && words.len() == 2 => {
                    self.meta.wales = Some((w, span));
                    true
                }
                _ => false,
            },
            Some("yarn") => self.meta_yarn(&words, span),
            Some("set") => match words.as_slice() {
                [_, key, equals, value] if equals.text == "=" => {
                    let value = value.text.parse::<f64>().ok().filter(|&v| {
                        matches!(
                            Params::default().set(key.text, v),
                            SetOutcome::Accepted | SetOutcome::Warning(_)
                        )
                    });
                    // Written back as `.knit` writes numbers, whatever the comment's spelling.
                    let text = value.map(|v| {
                        if v.fract() == 0.0 && v.abs() < 1e15 {
                            format!("{}", v as i64)
                        } else {
                            format!("{v:?}")
                        }
                    });
                    if let Some(text) = &text {
                        self.meta.params.push((key.text.to_owned(), text.clone()));
                    }
                    text.is_some()
                }
                _ => false,
            },
            Some("course") => match words.get(1).and_then(|t| t.text.parse::<u32>().ok()) {
                Some(course) if words.len() == 2 => {
                    self.end_pass();
                    self.pending_course = Some(course);
                    true
                }
                _ => false,
            },
            _ => false,
        };
        if !ok {
            self.report(
                Diagnostic::warning(
                    "knitout::knitc_comment",
                    "unreadable `;knitc` comment, ignored",
                    span,
                )
                .with_label("knitc writes these comments; this one is not one of its forms")
                .with_help(
                    "forms: `pattern \"NAME\"`, `wales N`, `yarn CARRIER NAME [color \"#rrggbb\"] \
                     [radius R]`, `set KEY = VALUE`, `course N`",
                ),
            );
        }
    }

    pub(super) fn meta_yarn(&mut self, words: &[Token], span: Span) -> bool {
        let [_, carrier, name, rest @ ..] = words else {
            return false;
        };
        if !is_identifier(name.text) {
            return false;
        }
        let mut yarn = MetaYarn {
            name: name.text.to_owned(),
            color: None,
            radius: None,
        };
        for pair in rest.chunks(2) {
            match pair {
                [key, value] if key.text == "color" => {
                    match unquote(value.text).as_deref().and_then(hex_color) {
                        Some(color) => yarn.color = Some(color),
                        None => return false,
                    }
                }
                [key, value] if key.text == "radius" => match value.text.parse::<f64>() {
                    Ok(r) if r.is_finite() && r > 0.0 => yarn.radius = Some(r),
                    _ => return false,
                },
                _ => return false,
            }
        }
        let slot = self.carrier_slot(carrier.text, span);
        self.carriers[slot].meta = Some(yarn);
        true
    }

    pub(super) fn instruction(&mut self, words: &[Token]) {
        let opcode = words[0];
        let args = &words[1..];
        let span = join(words);
        match opcode.text {
            "in" | "inhook" | "releasehook" | "out" | "outhook" => {
                self.end_pass();
                if args.is_empty() {
                    self.syntax(span, &format!("{} CARRIERS", opcode.text));
                }
                let mut accepted = Vec::new();
                for token in args {
                    if let Some(carrier) = self.carrier(*token)
                        && self.carrier_op(opcode.text, carrier, span)
                    {
                        accepted.push(carrier);
                    }
                }
                let op = match opcode.text {
                    "in" => CarrierOp::In,
                    "inhook" => CarrierOp::Inhook,
                    "releasehook" => CarrierOp::Releasehook,
                    "out" => CarrierOp::Out,
                    _ => CarrierOp::Outhook,
                };
                if !accepted.is_empty() {
                    self.steps.push(Step::Carrier {
                        op,
                        carriers: accepted,
                    });
                }
            }
            "knit" | "tuck" | "miss" => {
                let usage = format!("{} DIRECTION NEEDLE CARRIERS", opcode.text);
                let [direction, needle, carriers @ ..] = args else {
                    return self.syntax(span, &usage);
                };
                let (Some(direction), Some(needle)) =
                    (self.direction(*direction), self.needle(*needle))
                else {
                    return;
                };
                let stitch = match opcode.text {
                    "knit" => Stitch::Knit,
                    "tuck" => Stitch::Tuck,
                    _ => Stitch::Miss,
                };
                self.stitch(stitch, direction, needle, carriers, span);
            }
            "split" => {
                let [direction, from, to, carriers @ ..] = args else {
                    return self.syntax(span, "split DIRECTION NEEDLE NEEDLE CARRIERS");
                };
                let parsed = (
                    self.direction(*direction),
                    self.needle(*from),
                    self.needle(*to),
                );
                let (Some(_), Some(from), Some(to)) = parsed else {
                    return;
                };
                if carriers.is_empty() {
                    // Without yarn a split is a transfer.
                    return self.xfer(from, to, span);
                }
                self.end_pass();
                self.refuse(
                    "split",
                    Diagnostic::error(
                        "knitout::split",
                        "`split` cannot be represented: it pulls a new loop through the old \
                         ones and keeps them, moved to the other bed, so they are knitted \
                         through twice; a diagram knits a loop off once",
                        span,
                    )
                    .with_label("the first split (and any later ones)")
                    .with_help("use `xfer` and `knit` instead where the fabric allows"),
                );
            }
            "xfer" => {
                let [from, to] = args else {
                    return self.syntax(span, "xfer NEEDLE NEEDLE");
                };
                if let (Some(from), Some(to)) = (self.needle(*from), self.needle(*to)) {
                    self.xfer(from, to, span);
                }
            }
            "drop" | "amiss" => {
                let [needle] = args else {
                    return self.syntax(span, &format!("{} NEEDLE", opcode.text));
                };
                if let Some(needle) = self.needle(*needle)
                    && opcode.text == "drop"
                {
                    self.drop(needle, span);
                }
                // amiss raises a needle without yarn: nothing happens to the fabric.
            }
            "rack" => {
                let [value] = args else {
                    return self.syntax(span, "rack RACKING");
                };
                match value.text.parse::<f64>() {
                    Ok(r) if r.abs() > f64::from(MAX_WALES) => self.report(
                        Diagnostic::error(
                            "knitout::limit",
                            format!("racking {} is wider than any bed", value.text),
                            value.span,
                        )
                        .with_label(format!("the limit is {MAX_WALES} needles")),
                    ),
                    Ok(r) if r.is_finite() => {
                        if r != self.racking {
                            self.end_pass();
                            self.racking = r;
                            self.rack_span = Some(span);
                        }
                    }
                    _ => self.report(
                        Diagnostic::error(
                            "knitout::syntax",
                            format!("`{}` is not a racking", value.text),
                            value.span,
                        )
                        .with_label("expected a number such as 1, -2 or 0.25"),
                    ),
                }
            }
            // Loop length and tension: a machine setting the model has no use for, kept as it
            // is (docs/decisions.md, 2026-12-22).
            "stitch" if is_extension(&code_text(words)) => {
                let line = code_text(words);
                self.directive(Step::Extension(line), "stitch", span);
            }
            "stitch" => self.syntax(span, "stitch LENGTH TENSION"),
            "x-stitch-number"
                if args.len() == 1
                    && args[0]
                        .text
                        .parse::<i64>()
                        .is_ok_and(|n| (0..=MAX_STITCH_NUMBER).contains(&n)) =>
            {
                // A setting of the passes that follow; a `.knit` `stitch` before the row.
                self.stitch_number = args[0].text.parse().ok();
            }
            "kick" => {
                let [direction, needle, carriers @ ..] = args else {
                    return self.syntax(span, "kick DIRECTION NEEDLE CARRIERS");
                };
                let (Some(direction), Some(needle)) =
                    (self.direction(*direction), self.needle(*needle))
                else {
                    return;
                };
                match carriers {
                    [one] => {
                        if let Some(carrier) = self.carrier(*one) {
                            self.kick(carrier, direction, needle, span);
                        }
                    }
                    _ => self.ignored(
                        "kick",
                        format!(
                            "`kick` of {} carriers is not kept: a `.knit` `kick` moves one \
                             yarn's carrier",
                            carriers.len()
                        ),
                        span,
                    ),
                }
            }
            "pause" => {
                let message = code_text(&words[1..]);
                let message = (!message.is_empty()).then_some(message);
                self.directive(Step::Pause(message), "pause", span);
            }
            x if x.starts_with("x-") => {
                let line = code_text(words);
                if is_extension(&line) {
                    self.directive(Step::Extension(line), x, span);
                } else {
                    self.ignored(x, format!("extension `{x}` is not kept"), span);
                }
            }
            other => self.report(
                Diagnostic::error(
                    "knitout::unknown",
                    format!("unknown knitout operation `{other}`"),
                    opcode.span,
                )
                .with_label("not an operation of knitout v0.6")
                .with_help(
                    "operations: in inhook releasehook out outhook knit tuck miss split xfer \
                     drop amiss rack stitch pause kick, and x- extensions",
                ),
            ),
        }
    }

    pub(super) fn syntax(&mut self, span: Span, usage: &str) {
        self.report(
            Diagnostic::error("knitout::syntax", format!("expected `{usage}`"), span)
                .with_label("wrong number of arguments"),
        );
    }

    pub(super) fn direction(&mut self, token: Token) -> Option<Direction> {
        match token.text {
            "+" => Some(Direction::Right),
            "-" => Some(Direction::Left),
            other => {
                self.report(
                    Diagnostic::error(
                        "knitout::syntax",
                        format!("`{other}` is not a direction"),
                        token.span,
                    )
                    .with_label("expected `+` (rightward) or `-` (leftward)"),
                );
                None
            }
        }
    }

    pub(super) fn needle(&mut self, token: Token) -> Option<KnitoutNeedle> {
        let text = token.text;
        let (bed, rest) = match text.split_at_checked(1) {
            Some(("f", rest)) => (Some(Bed::Front), rest),
            Some(("b", rest)) => (Some(Bed::Back), rest),
            _ => (None, ""),
        };
        let (slider, number) = match rest.strip_prefix('s') {
            Some(number) => (true, number),
            None => (false, rest),
        };
        match (bed, number.parse::<i64>()) {
            (Some(_), Ok(number)) if number.unsigned_abs() > MAX_NEEDLE_NUMBER => {
                self.report(
                    Diagnostic::error(
                        "knitout::limit",
                        format!("needle number {number} is out of range"),
                        token.span,
                    )
                    .with_label(format!(
                        "needle numbers are limited to ±{MAX_NEEDLE_NUMBER}"
                    )),
                );
                None
            }
            (Some(bed), Ok(number)) => Some(KnitoutNeedle {
                bed,
                number,
                slider,
            }),
            _ => {
                self.report(
                    Diagnostic::error(
                        "knitout::syntax",
                        format!("`{text}` is not a needle"),
                        token.span,
                    )
                    .with_label("expected a needle such as f3 or b-1"),
                );
                None
            }
        }
    }
}

/// An instruction's words joined by single spaces.
fn code_text(words: &[Token]) -> String {
    words.iter().map(|t| t.text).collect::<Vec<_>>().join(" ")
}

/// A `.knit` string literal's contents.
pub(super) fn unquote(text: &str) -> Option<String> {
    let inner = text.strip_prefix('"')?.strip_suffix('"')?;
    let mut out = String::new();
    let mut chars = inner.chars();
    while let Some(c) = chars.next() {
        match c {
            '\\' => out.push(chars.next()?),
            '"' => return None,
            c => out.push(c),
        }
    }
    Some(out)
}

pub(super) fn is_identifier(text: &str) -> bool {
    let mut chars = text.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}
