//! knitout → `.knit`: runs the program on a model of the machine (carriers, the inserting
//! hook, racking, loops per needle), groups its stitches into carriage passes, and writes
//! every pass that carries yarn as a row and every transfer as an `xfer`. What a diagram
//! cannot say is an error at the line that says it.

use std::collections::{HashMap, HashSet};

use super::colors::{hex_color, named_color};
use super::export::META;
use super::knit_text::{self, Item, KnitFile, YarnDecl};
use super::{NeedleMap, facing, position, racking_text};
use crate::diagnostics::{Diagnostic, Span, has_errors};
use crate::diagram::courses::machine_courses;
use crate::diagram::params::SetOutcome;
use crate::diagram::{Bed, Direction, Gating, MAX_STITCHES, MAX_WALES, Op, Params};

/// Diagnostics kept per file, as for `.knit` files.
const MAX_DIAGNOSTICS: usize = 200;

/// Needle numbers beyond this are refused, so that needle and racking arithmetic stays far
/// from overflow; the wale limit refuses wide programs long before.
const MAX_NEEDLE_NUMBER: u64 = 1 << 40;

/// Reads a knitout program. Returns the `.knit` source when the program can be represented
/// (warnings may come with it), and every problem found.
pub fn import(text: &str) -> (Option<String>, Vec<Diagnostic>) {
    let mut reader = Reader::default();
    let mut offset = 0;
    for (index, raw) in text.split('\n').enumerate() {
        let start = offset;
        offset += raw.len() + 1;
        let line = raw.strip_suffix('\r').unwrap_or(raw);
        reader.line(index, line, start);
    }
    reader.end_pass();
    let mut diagnostics = std::mem::take(&mut reader.diagnostics);
    let source = if has_errors(&diagnostics) {
        None
    } else {
        build(&reader, &mut diagnostics)
    };
    diagnostics.truncate(MAX_DIAGNOSTICS);
    (source.filter(|_| !has_errors(&diagnostics)), diagnostics)
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct KnitoutNeedle {
    bed: Bed,
    number: i64,
}

impl std::fmt::Display for KnitoutNeedle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}{}", self.bed.letter(), self.number)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Stitch {
    Knit,
    Tuck,
    Miss,
}

#[derive(Clone, Debug)]
struct PassOp {
    needle: KnitoutNeedle,
    stitch: Stitch,
    span: Span,
}

/// One carriage pass of one carrier: stitches in one direction, each further along the bed.
#[derive(Clone, Debug)]
struct Pass {
    carrier: usize,
    direction: Direction,
    racking: f64,
    rack_span: Option<Span>,
    /// From a `;knitc course N` comment before the pass.
    course: Option<u32>,
    ops: Vec<PassOp>,
}

impl Pass {
    fn span(&self) -> Span {
        self.ops.first().map_or(Span::default(), |op| op.span)
    }

    fn stitches(&self) -> impl Iterator<Item = &PassOp> {
        self.ops.iter().filter(|op| op.stitch != Stitch::Miss)
    }

    /// Whether it stitches on both beds, so that the racking decides how the beds interleave.
    fn both_beds(&self) -> bool {
        let mut beds = self.stitches().map(|op| op.needle.bed);
        beds.next()
            .is_some_and(|first| self.stitches().any(|op| op.needle.bed != first))
    }

    /// Whether a stitch at `needle` continues this pass: the carriage only moves on, and a
    /// front and a back needle standing at one place may both be met.
    fn continues_to(&self, needle: KnitoutNeedle) -> bool {
        let at = |n: KnitoutNeedle| position(n.bed, n.number, self.racking);
        let Some(last) = self.ops.last() else {
            return true;
        };
        let (here, there) = (at(last.needle), at(needle));
        let onward = match self.direction {
            Direction::Right => there > here,
            Direction::Left => there < here,
        };
        let beside = there == here
            && needle.bed != last.needle.bed
            && self
                .ops
                .len()
                .checked_sub(2)
                .is_none_or(|i| at(self.ops[i].needle) != here);
        onward || beside
    }
}

#[derive(Clone, Debug)]
enum Step {
    Pass(Pass),
    Xfer {
        from: KnitoutNeedle,
        racking: i64,
        span: Span,
    },
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum CarrierState {
    Out,
    In,
}

#[derive(Clone, Debug)]
struct Carrier {
    name: String,
    state: CarrierState,
    /// Where it was last brought in.
    in_span: Span,
    /// The `;;Yarn-N` description.
    description: Option<String>,
    /// From `;knitc yarn N NAME …`.
    meta: Option<MetaYarn>,
}

#[derive(Clone, Debug)]
struct MetaYarn {
    name: String,
    color: Option<[u8; 3]>,
    radius: Option<f64>,
}

/// What `;knitc` comments say about the header.
#[derive(Clone, Debug, Default)]
struct Meta {
    pattern: Option<String>,
    wales: Option<(u32, Span)>,
    params: Vec<(String, String)>,
}

#[derive(Default)]
struct Reader {
    diagnostics: Vec<Diagnostic>,
    racking: f64,
    rack_span: Option<Span>,
    carriers: Vec<Carrier>,
    /// Carrier names from `;;Carriers:`, when given.
    declared: Option<Vec<String>>,
    /// Carriers on the yarn-inserting hook, and where they were hooked.
    hook: Vec<(usize, Span)>,
    /// Loops and tucks held per needle.
    loops: HashMap<KnitoutNeedle, u32>,
    /// Needles whose loops were dropped, where: the diagram cannot forget them.
    dropped: HashMap<KnitoutNeedle, Span>,
    steps: Vec<Step>,
    current: Option<Pass>,
    pending_course: Option<u32>,
    meta: Meta,
    /// Kinds of operation already reported as ignored or refused.
    noted: HashSet<String>,
    started: bool,
}

/// One whitespace-separated word of an instruction, with its span.
#[derive(Clone, Copy)]
struct Token<'t> {
    text: &'t str,
    span: Span,
}

fn tokens(code: &str, start: usize) -> Vec<Token<'_>> {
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

fn join(tokens: &[Token]) -> Span {
    match (tokens.first(), tokens.last()) {
        (Some(a), Some(b)) => a.span.join(b.span),
        _ => Span::default(),
    }
}

impl Reader {
    fn report(&mut self, diagnostic: Diagnostic) {
        if self.diagnostics.len() < MAX_DIAGNOSTICS {
            self.diagnostics.push(diagnostic);
        }
    }

    /// An error for something a diagram cannot represent, at its first occurrence only: one
    /// located reason is enough to refuse the file.
    fn refuse(&mut self, what: &'static str, diagnostic: Diagnostic) {
        if self.noted.insert(what.to_owned()) {
            self.report(diagnostic);
        }
    }

    /// A warning that an operation is ignored, once per kind of operation.
    fn ignored(&mut self, what: &str, message: String, span: Span) {
        if self.noted.insert(what.to_owned()) {
            self.report(
                Diagnostic::warning("knitout::ignored", message, span)
                    .with_label("ignored (and any like it later)"),
            );
        }
    }

    fn line(&mut self, index: usize, line: &str, start: usize) {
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
                    Span::new(start, start),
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

    fn header(&mut self, header: &str, start: usize, span: Span) {
        let Some((key, value)) = header.split_once(':') else {
            return; // a comment that happens to start with `;;`
        };
        let value = value.trim();
        if key == "Carriers" {
            let names: Vec<String> = value.split_whitespace().map(str::to_owned).collect();
            for name in &names {
                self.carrier_slot(name, span);
            }
            self.declared = Some(names);
        } else if let Some(carrier) = key.strip_prefix("Yarn-") {
            let slot = self.carrier_slot(carrier.trim(), Span::new(start, start + key.len()));
            self.carriers[slot].description = Some(value.to_owned());
        }
        // Machine, Gauge, Width, Position and others say nothing about the fabric.
    }

    /// The index of a carrier by name, creating its record.
    fn carrier_slot(&mut self, name: &str, span: Span) -> usize {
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
    fn carrier(&mut self, token: Token) -> Option<usize> {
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

    fn meta_comment(&mut self, meta: &str, start: usize, span: Span) {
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

    fn meta_yarn(&mut self, words: &[Token], span: Span) -> bool {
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

    fn instruction(&mut self, words: &[Token]) {
        let opcode = words[0];
        let args = &words[1..];
        let span = join(words);
        match opcode.text {
            "in" | "inhook" | "releasehook" | "out" | "outhook" => {
                self.end_pass();
                if args.is_empty() {
                    self.syntax(span, &format!("{} CARRIERS", opcode.text));
                }
                for token in args {
                    if let Some(carrier) = self.carrier(*token) {
                        self.carrier_op(opcode.text, carrier, span);
                    }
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
            "stitch" => self.ignored(
                "stitch",
                "`stitch` (loop size) is ignored: the model's loop size comes from \
                 `wale_pitch` and `course_height`"
                    .to_owned(),
                span,
            ),
            "pause" => self.ignored(
                "pause",
                "`pause` is ignored: a diagram has no machine stops".to_owned(),
                span,
            ),
            x if x.starts_with("x-") => self.ignored(
                x,
                format!("extension `{x}` is ignored: it sets the machine, not the fabric"),
                span,
            ),
            other => self.report(
                Diagnostic::error(
                    "knitout::unknown",
                    format!("unknown knitout operation `{other}`"),
                    opcode.span,
                )
                .with_label("not an operation of knitout v0.6")
                .with_help(
                    "operations: in inhook releasehook out outhook knit tuck miss split xfer \
                     drop amiss rack stitch pause, and x- extensions",
                ),
            ),
        }
    }

    fn syntax(&mut self, span: Span, usage: &str) {
        self.report(
            Diagnostic::error("knitout::syntax", format!("expected `{usage}`"), span)
                .with_label("wrong number of arguments"),
        );
    }

    fn direction(&mut self, token: Token) -> Option<Direction> {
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

    fn needle(&mut self, token: Token) -> Option<KnitoutNeedle> {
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
            (Some(bed), Ok(number)) if !slider => Some(KnitoutNeedle { bed, number }),
            (Some(_), Ok(_)) => {
                self.refuse(
                    "slider",
                    Diagnostic::error(
                        "knitout::slider",
                        format!(
                            "slider `{text}` cannot be represented: a diagram has needles only"
                        ),
                        token.span,
                    )
                    .with_label("the first slider (and any later ones)")
                    .with_help("knitc's bed is front and back needles; sliders hold loops aside"),
                );
                None
            }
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

    fn carrier_op(&mut self, opcode: &str, carrier: usize, span: Span) {
        let name = self.carriers[carrier].name.clone();
        let state = self.carriers[carrier].state;
        match opcode {
            "in" | "inhook" => {
                if state == CarrierState::In {
                    let at = self.carriers[carrier].in_span;
                    self.report(
                        Diagnostic::error(
                            "knitout::carrier",
                            format!("carrier {name} is already in"),
                            span,
                        )
                        .with_label("brought in again")
                        .with_related(at, "brought in here"),
                    );
                    return;
                }
                // Carriers hooked by this same instruction share the hook.
                if opcode == "inhook"
                    && let Some(&(held, at)) = self.hook.iter().find(|(_, at)| *at != span)
                {
                    let held_name = self.carriers[held].name.clone();
                    self.report(
                        Diagnostic::error(
                            "knitout::hook",
                            format!(
                                "`inhook {name}` while the yarn-inserting hook still holds \
                                 carrier {held_name}"
                            ),
                            span,
                        )
                        .with_label("the hook is in use")
                        .with_related(at, "hooked here")
                        .with_help(format!("release it first: `releasehook {held_name}`")),
                    );
                }
                // Read on as if it were in, so that one mistake is reported once.
                let record = &mut self.carriers[carrier];
                record.state = CarrierState::In;
                record.in_span = span;
                if opcode == "inhook" && self.hook.iter().all(|(_, at)| *at == span) {
                    self.hook.push((carrier, span));
                }
            }
            "releasehook" => match self.hook.iter().position(|&(c, _)| c == carrier) {
                Some(i) => {
                    self.hook.remove(i);
                }
                None => self.report(
                    Diagnostic::error(
                        "knitout::hook",
                        format!("`releasehook {name}`, but the hook does not hold carrier {name}"),
                        span,
                    )
                    .with_label("nothing to release")
                    .with_help(format!("bring the carrier in with `inhook {name}` first")),
                ),
            },
            _ => {
                if state == CarrierState::Out {
                    self.report(
                        Diagnostic::error(
                            "knitout::carrier",
                            format!("`{opcode} {name}`, but carrier {name} is not in"),
                            span,
                        )
                        .with_label("taken out while out"),
                    );
                    return;
                }
                self.carriers[carrier].state = CarrierState::Out;
                self.hook.retain(|&(c, _)| c != carrier);
            }
        }
    }

    fn stitch(
        &mut self,
        stitch: Stitch,
        direction: Direction,
        needle: KnitoutNeedle,
        carriers: &[Token],
        span: Span,
    ) {
        let carrier = match carriers {
            // Without yarn a knit is a drop and a tuck an amiss; a miss moves nothing.
            [] => {
                return match stitch {
                    Stitch::Knit => self.drop(needle, span),
                    Stitch::Tuck => {}
                    Stitch::Miss => self.syntax(span, "miss DIRECTION NEEDLE CARRIERS"),
                };
            }
            [one] => self.carrier(*one),
            [_, ..] => {
                self.end_pass();
                return self.refuse(
                    "plating",
                    Diagnostic::error(
                        "knitout::plating",
                        format!(
                            "{} carriers in one stitch (plating) cannot be represented: a row \
                             has one yarn",
                            carriers.len()
                        ),
                        join(carriers),
                    )
                    .with_label("the first plated stitch (and any later ones)")
                    .with_help("knit with one carrier per pass"),
                );
            }
        };
        let Some(carrier) = carrier else { return };
        if self.carriers[carrier].state == CarrierState::Out {
            let name = self.carriers[carrier].name.clone();
            return self.report(
                Diagnostic::error(
                    "knitout::carrier",
                    format!("carrier {name} is used while it is not in"),
                    span,
                )
                .with_label("carrier not in")
                .with_help(format!(
                    "bring it in first with `inhook {name}` (or `in {name}`)"
                )),
            );
        }
        if stitch != Stitch::Miss {
            self.use_needle(needle, span);
            let held = self.loops.entry(needle).or_insert(0);
            *held = if stitch == Stitch::Knit { 1 } else { *held + 1 };
        }
        let continues = self.current.as_ref().is_some_and(|pass| {
            pass.carrier == carrier && pass.direction == direction && pass.continues_to(needle)
        });
        if !continues {
            self.end_pass();
            self.current = Some(Pass {
                carrier,
                direction,
                racking: self.racking,
                rack_span: self.rack_span,
                course: self.pending_course.take(),
                ops: Vec::new(),
            });
        }
        if let Some(pass) = &mut self.current {
            pass.ops.push(PassOp {
                needle,
                stitch,
                span,
            });
        }
    }

    /// A needle whose loops were dropped still holds them in the diagram: using it again
    /// would knit them off or stack onto them.
    fn use_needle(&mut self, needle: KnitoutNeedle, span: Span) {
        if let Some(&at) = self.dropped.get(&needle) {
            self.report(
                Diagnostic::error(
                    "knitout::drop",
                    format!(
                        "{needle} is used after its loops were dropped: a diagram cannot drop \
                         loops"
                    ),
                    span,
                )
                .with_label("used again here")
                .with_related(at, "dropped here")
                .with_help("a diagram keeps every loop until a later loop knits it off"),
            );
            self.dropped.remove(&needle);
        }
    }

    fn xfer(&mut self, from: KnitoutNeedle, to: KnitoutNeedle, span: Span) {
        self.end_pass();
        if from.bed == to.bed {
            return self.report(
                Diagnostic::error(
                    "knitout::xfer",
                    format!("xfer {from} {to} stays on one bed"),
                    span,
                )
                .with_label("a transfer goes to the other bed"),
            );
        }
        if self.racking.fract() != 0.0 {
            let mut d = Diagnostic::error(
                "knitout::xfer",
                format!(
                    "xfer at racking {}: needles face each other only at a whole racking",
                    racking_text(self.racking)
                ),
                span,
            )
            .with_label("transfer at a fractional racking");
            if let Some(at) = self.rack_span {
                d = d.with_related(at, "racking set here");
            }
            return self.report(d);
        }
        let racking = self.racking as i64;
        let partner = facing(from.bed, from.number, racking);
        if partner != to.number {
            return self.report(
                Diagnostic::error(
                    "knitout::xfer",
                    format!(
                        "at racking {racking} {from} faces {}{partner}, not {to}",
                        to.bed.letter()
                    ),
                    span,
                )
                .with_label("these needles do not face each other")
                .with_help("at rack R, fN faces b(N-R)"),
            );
        }
        let moved = self.loops.remove(&from).unwrap_or(0);
        if moved == 0 {
            return; // nothing moves: a no-op on the machine and in the diagram
        }
        self.use_needle(to, span);
        *self.loops.entry(to).or_insert(0) += moved;
        self.steps.push(Step::Xfer {
            from,
            racking,
            span,
        });
    }

    fn drop(&mut self, needle: KnitoutNeedle, span: Span) {
        self.end_pass();
        if self.loops.remove(&needle).unwrap_or(0) > 0 {
            self.dropped.insert(needle, span);
        }
    }

    fn end_pass(&mut self) {
        if let Some(pass) = self.current.take()
            && !pass.ops.is_empty()
        {
            self.steps.push(Step::Pass(pass));
        }
    }
}

/// A `.knit` string literal's contents.
fn unquote(text: &str) -> Option<String> {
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

fn is_identifier(text: &str) -> bool {
    let mut chars = text.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

/// How the program's needles and rackings become the diagram's.
struct Layout {
    gating: Gating,
    map: NeedleMap,
    wales: u32,
}

/// Decides gating and numbering and writes the `.knit` file, or reports why it cannot.
fn build(reader: &Reader, diagnostics: &mut Vec<Diagnostic>) -> Option<String> {
    let passes: Vec<&Pass> = reader
        .steps
        .iter()
        .filter_map(|step| match step {
            Step::Pass(pass) => Some(pass),
            Step::Xfer { .. } => None,
        })
        .collect();
    let knits = passes.iter().any(|p| p.stitches().next().is_some());
    if !knits {
        diagnostics.push(
            Diagnostic::error(
                "knitout::empty",
                "the program knits nothing: a `.knit` file needs at least one loop or tuck",
                Span::new(0, 0),
            )
            .with_label("program starts here")
            .with_help("a pass of knit and tuck with a carrier becomes a row"),
        );
        return None;
    }
    let layout = layout(reader, &passes, diagnostics)?;
    let yarns = yarns(reader, &passes);
    let body = body(reader, &layout, &yarns);
    let mut comments = vec!["Imported from knitout by knitc.".to_owned()];
    let map = layout.map;
    comments.push(format!(
        "Knitout needle fN is wale {}, bN is wale {}.",
        offset_text(map.wale(Bed::Front, 0)),
        offset_text(map.wale(Bed::Back, 0))
    ));
    if layout.gating == Gating::Rib {
        comments.push("Both beds knit at an all-needle (fractional) racking: rib gating.".into());
    }
    let file = KnitFile {
        comments,
        pattern: reader.meta.pattern.clone(),
        gating: layout.gating,
        wales: layout.wales,
        yarns: yarn_decls(&reader.carriers, &yarns),
        params: reader.meta.params.clone(),
        body,
    };
    Some(knit_text::write(&file))
}

/// `N`, `N+2` or `N-1`: a wale as knitout needle N plus an offset.
fn offset_text(offset: i64) -> String {
    match offset {
        0 => "N".to_owned(),
        o if o > 0 => format!("N+{o}"),
        o => format!("N{o}"),
    }
}

/// Gating from the racking the beds are knitted at, the back-bed offset that puts the back
/// needles into their rib slots, and the shift that makes the leftmost needle wale 1.
fn layout(reader: &Reader, passes: &[&Pass], diagnostics: &mut Vec<Diagnostic>) -> Option<Layout> {
    let fractional = |p: &&&Pass| p.racking.fract() != 0.0;
    let reference = passes
        .iter()
        .filter(fractional)
        .find(|p| p.both_beds())
        .or_else(|| passes.iter().find(fractional));
    let (gating, back_offset) = match reference {
        Some(p) => (Gating::Rib, p.racking.floor() as i64),
        None => (Gating::Interlock, 0),
    };
    for pass in passes.iter().filter(|p| p.both_beds()) {
        let r = pass.racking;
        let readable = match gating {
            Gating::Interlock => r == 0.0,
            Gating::Rib if r.fract() != 0.0 => r.floor() as i64 == back_offset,
            Gating::Rib => (0..=1).contains(&(r as i64 - back_offset)),
        };
        if readable {
            continue;
        }
        let message = format!(
            "knitting on both beds at racking {} cannot be represented",
            racking_text(r)
        );
        let mut d = Diagnostic::error("knitout::racked_knitting", message, pass.span())
            .with_label("this pass stitches on both beds");
        if let Some(at) = pass.rack_span {
            d = d.with_related(at, "racking set here");
        }
        d = match reference {
            Some(first) => d
                .with_related(
                    first.span(),
                    "the all-needle knitting that sets the rib gating",
                )
                .with_help(format!(
                    "a diagram has one gating: this program knits both beds at racking {}, \
                     so only that racking and the whole rackings {} and {} beside it can be read",
                    racking_text(first.racking),
                    back_offset,
                    back_offset + 1
                )),
            None => d.with_help(
                "rows knit both beds at racking 0 (interlock) or at one all-needle racking \
                 such as 0.25 (rib); knitting while racked moves loops a diagram cannot follow",
            ),
        };
        diagnostics.push(d);
    }
    if has_errors(diagnostics) {
        return None;
    }
    let shifted = NeedleMap {
        base: 1,
        back_offset,
    };
    // The lowest and highest wale before the shift, and the needle that last widened them.
    let mut extent: Option<(i64, i64, Span)> = None;
    let mut include = |bed, number, span| {
        let w = shifted.wale(bed, number);
        extent = match extent {
            Some((low, high, at)) if (low..=high).contains(&w) => Some((low, high, at)),
            Some((low, high, _)) => Some((low.min(w), high.max(w), span)),
            None => Some((w, w, span)),
        };
    };
    for step in &reader.steps {
        match step {
            Step::Pass(pass) => {
                for op in pass.stitches() {
                    include(op.needle.bed, op.needle.number, op.span);
                }
            }
            Step::Xfer {
                from,
                racking,
                span,
            } => {
                include(from.bed, from.number, *span);
                let to = facing(from.bed, from.number, *racking);
                include(from.bed.opposite(), to, *span);
            }
        }
    }
    let (low, high, widest) = extent?;
    let span = i128::from(high) - i128::from(low) + 1;
    if span > i128::from(MAX_WALES) {
        diagnostics.push(
            Diagnostic::error(
                "knitout::limit",
                format!("the needles span {span} wales, the limit is {MAX_WALES}"),
                widest,
            )
            .with_label("this needle widens the bed past the limit"),
        );
        return None;
    }
    let stitches = span as u128 * passes.len() as u128;
    if stitches > MAX_STITCHES {
        diagnostics.push(
            Diagnostic::error(
                "knitout::limit",
                format!(
                    "{} rows of {span} wales are {stitches} stitches, the limit is {MAX_STITCHES}",
                    passes.len()
                ),
                Span::new(0, 0),
            )
            .with_label("program starts here"),
        );
        return None;
    }
    let (base, wales) = match reader.meta.wales {
        Some((w, _)) if low >= 1 && high <= i64::from(w) => (1, w),
        Some((w, at)) => {
            diagnostics.push(
                Diagnostic::warning(
                    "knitout::knitc_comment",
                    format!(
                        "the program's needles span wales {low}..{high}, outside the {w} wales \
                         this comment gives; the comment is ignored"
                    ),
                    at,
                )
                .with_label("wales from knitc's export"),
            );
            (low, span as u32)
        }
        None => (low, span as u32),
    };
    Some(Layout {
        gating,
        map: NeedleMap { base, back_offset },
        wales,
    })
}

/// The carriers that become yarns, in the machine's carrier order: those that knit and those
/// a `;knitc yarn` comment declares.
fn yarns(reader: &Reader, passes: &[&Pass]) -> Vec<usize> {
    let used: HashSet<usize> = passes.iter().map(|p| p.carrier).collect();
    let mut yarns: Vec<usize> = (0..reader.carriers.len())
        .filter(|c| used.contains(c) || reader.carriers[*c].meta.is_some())
        .collect();
    let order = |c: &usize| {
        let name = &reader.carriers[*c].name;
        let declared = reader
            .declared
            .as_ref()
            .and_then(|d| d.iter().position(|n| n == name));
        (declared.is_none(), declared, name.parse::<i64>().ok(), *c)
    };
    yarns.sort_by_key(order);
    yarns
}

/// The yarn declarations: names and colours from `;knitc yarn` comments, else from the
/// `;;Yarn-N` description (its last word that is a name, a colour word or `#rrggbb`), else
/// `cN` for carrier N and a palette colour.
fn yarn_decls(carriers: &[Carrier], yarns: &[usize]) -> Vec<YarnDecl> {
    let mut taken: HashSet<String> = yarns
        .iter()
        .filter_map(|&c| carriers[c].meta.as_ref().map(|m| m.name.clone()))
        .collect();
    let mut decls = Vec::new();
    for &c in yarns {
        let record = &carriers[c];
        let note = match &record.description {
            Some(description) => format!("carrier {}: {description}", record.name),
            None => format!("carrier {}", record.name),
        };
        if let Some(meta) = &record.meta {
            decls.push(YarnDecl {
                name: meta.name.clone(),
                color: meta.color,
                radius: meta.radius,
                note: format!("carrier {}", record.name),
            });
            continue;
        }
        let words: Vec<&str> = record
            .description
            .as_deref()
            .unwrap_or("")
            .split_whitespace()
            .collect();
        let color = words
            .iter()
            .find_map(|w| hex_color(w).or_else(|| named_color(w)));
        let plain: String = record
            .name
            .chars()
            .map(|ch| if ch.is_ascii_alphanumeric() { ch } else { '_' })
            .collect();
        let fallback = format!("c{plain}");
        let described = words.iter().rev().find(|w| is_identifier(w));
        let mut name = match described {
            Some(word) if !taken.contains(*word) => word.to_string(),
            _ => fallback.clone(),
        };
        let mut suffix = 2;
        while taken.contains(&name) {
            name = format!("{fallback}_{suffix}");
            suffix += 1;
        }
        taken.insert(name.clone());
        decls.push(YarnDecl {
            name,
            color,
            radius: None,
            note,
        });
    }
    decls
}

/// The body: rows, transfers and the racks they need, with `;knitc course` groups as courses.
fn body(reader: &Reader, layout: &Layout, yarns: &[usize]) -> Vec<Item> {
    let map = layout.map;
    let w = layout.wales as usize;
    let mut flat: Vec<(Item, Option<u32>)> = Vec::new();
    let mut racking = 0i64;
    for step in &reader.steps {
        match step {
            Step::Pass(pass) => {
                if racking != 0 {
                    racking = 0;
                    flat.push((Item::Rack(0), None));
                }
                let mut front = vec![Op::Float; w];
                let mut back = vec![Op::Float; w];
                for op in pass.stitches() {
                    let wale = map.wale(op.needle.bed, op.needle.number) as usize;
                    let chart = match op.needle.bed {
                        Bed::Front => &mut front,
                        Bed::Back => &mut back,
                    };
                    chart[wale - 1] = if op.stitch == Stitch::Knit {
                        Op::Knit
                    } else {
                        Op::Tuck
                    };
                }
                let yarn = yarns.iter().position(|&c| c == pass.carrier).unwrap_or(0);
                let row = Item::Row {
                    yarn,
                    direction: pass.direction,
                    front,
                    back,
                };
                flat.push((row, pass.course));
            }
            Step::Xfer {
                from, racking: r, ..
            } => {
                let needed = map.diagram_racking(*r as f64);
                if needed != racking {
                    racking = needed;
                    flat.push((Item::Rack(needed), None));
                }
                let wale = map.wale(from.bed, from.number) as u32;
                match flat.last_mut() {
                    Some((Item::Xfer { from: bed, wales }, _)) if *bed == from.bed => {
                        wales.push(wale)
                    }
                    _ => flat.push((
                        Item::Xfer {
                            from: from.bed,
                            wales: vec![wale],
                        },
                        None,
                    )),
                }
            }
        }
    }
    // Transfers at the very end leave the machine racked as the program left it.
    if matches!(reader.steps.last(), Some(Step::Xfer { .. })) && reader.racking.fract() == 0.0 {
        let last = map.diagram_racking(reader.racking);
        if last != racking && last.unsigned_abs() < layout.wales as u64 {
            flat.push((Item::Rack(last), None));
        }
    }
    group_courses(flat, w)
}

/// Rows tagged with one course, and what stands between them, become a `course { }` block; so
/// do untagged rows that a machine knits into one course (the diagram's rule, which `knitc
/// check` warns of in a hand-written file).
fn group_courses(flat: Vec<(Item, Option<u32>)>, wales: usize) -> Vec<Item> {
    let untagged = flat.iter().map(|(item, tag)| match (item, tag) {
        (Item::Row { front, back, .. }, None) => Some((front.as_slice(), back.as_slice())),
        _ => None,
    });
    let mut machine = machine_courses(untagged, wales).into_iter().peekable();
    let mut groups: Vec<(usize, usize)> = Vec::new();
    let mut i = 0;
    while i < flat.len() {
        let mut end = i + 1;
        if let (Item::Row { .. }, Some(course)) = &flat[i] {
            let mut rows = 1;
            for (j, (item, tag)) in flat.iter().enumerate().skip(i + 1) {
                if let Item::Row { .. } = item {
                    if *tag != Some(*course) {
                        break;
                    }
                    rows += 1;
                    end = j + 1;
                }
            }
            if rows < 2 {
                end = i + 1;
            }
        } else if let Some(group) = machine.next_if(|g| g.start == i) {
            end = group.end;
        }
        groups.push((i, end));
        i = end;
    }
    let mut items = flat.into_iter().map(|(item, _)| item);
    let mut out = Vec::new();
    for (start, end) in groups {
        if end - start == 1 {
            out.extend(items.next());
        } else {
            out.push(Item::Course(items.by_ref().take(end - start).collect()));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn imported(text: &str) -> String {
        let (source, diagnostics) = import(text);
        assert!(!has_errors(&diagnostics), "{diagnostics:#?}");
        let source = source.expect("imported");
        let compiled = crate::compile("t.knit", source.as_bytes());
        assert!(
            !has_errors(&compiled.diagnostics),
            "{source}\n{:#?}",
            compiled.diagnostics
        );
        source
    }

    fn body(text: &str) -> Vec<String> {
        imported(text)
            .lines()
            .filter(|l| !l.starts_with('#') && !l.is_empty())
            .map(str::to_owned)
            .collect()
    }

    /// The code and 1-based line of the first error.
    fn refused(text: &str) -> (&'static str, usize) {
        let (source, diagnostics) = import(text);
        assert!(source.is_none(), "{source:?}");
        let error = diagnostics.iter().find(|d| d.is_error()).expect("an error");
        let file = crate::diagnostics::SourceFile::new("t.k", text);
        (error.code, file.line_column(error.span.start).0)
    }

    const HEAD: &str = ";!knitout-2\n;;Carriers: 1 2 3\n";

    fn program(body: &str) -> String {
        format!("{HEAD}{body}")
    }

    #[test]
    fn passes_become_rows_on_needles_shifted_to_wale_one() {
        let text = program(
            "inhook 1\nknit - f2 1\nknit - f1 1\nknit - f0 1\nreleasehook 1\n\
             knit + f0 1\ntuck + f2 1\nouthook 1\n",
        );
        assert_eq!(
            body(&text),
            [
                "wales 3",
                "yarn c1  # carrier 1",
                "row c1 <- front \"K\" * 3",
                "row c1 front \"K-T\"",
            ]
        );
    }

    #[test]
    fn a_pass_ends_where_the_carriage_would_turn_or_the_racking_changes() {
        let text = program(
            "in 1\nknit + f1 1\nknit + f3 1\nknit + f2 1\nrack 0.25\nrack 0\nknit + f3 1\n",
        );
        // The first two passes knit no needle twice: one course (the third knits f3 again).
        assert_eq!(
            &body(&text)[2..],
            [
                "course {",
                "  row c1 front \"K-K\"",
                "  row c1 -> front \"-K-\"",
                "}",
                "row c1 -> front \"--K\""
            ]
        );
        // A racking set to what it already is changes nothing.
        let merged = program("in 1\nknit + f1 1\nrack 0\nknit + f2 1\n");
        assert_eq!(&body(&merged)[2..], ["row c1 front \"K\" * 2"]);
    }

    #[test]
    fn passes_that_knit_no_needle_twice_are_one_course_unless_knitc_said_otherwise() {
        let interlock = "in 1\nknit + f1 1\nknit + b2 1\nknit - f2 1\nknit - b1 1\n";
        assert_eq!(
            &body(&program(interlock))[2..],
            [
                "course {",
                "  row c1 front \"K-\" back \"-K\"",
                "  row c1 front \"-K\" back \"K-\"",
                "}"
            ]
        );
        // knitc's own export says which course each row is: two courses stay two.
        let tagged = "in 1\n;knitc course 0\nknit + f1 1\nknit + b2 1\n\
                      ;knitc course 1\nknit - f2 1\nknit - b1 1\n";
        assert_eq!(
            &body(&program(tagged))[2..],
            [
                "row c1 front \"K-\" back \"-K\"",
                "row c1 front \"-K\" back \"K-\""
            ]
        );
    }

    #[test]
    fn all_needle_racking_is_rib_gating_with_the_back_needles_in_their_slots() {
        // At rack -0.75, b(N+1) stands just right of fN: it is wale N's back needle.
        let text = program(
            "in 1\nrack -0.75\nknit + b1 1\nknit + f1 1\nknit + b2 1\nknit + f2 1\n\
             rack -1\nxfer b2 f1\n",
        );
        let lines = body(&text);
        assert_eq!(lines[0], "gating rib");
        assert_eq!(lines[1], "wales 3");
        assert_eq!(lines[3], "row c1 front \"-KK\" back \"KK-\"");
        // Knitout rack -1 faces b2 with f1 as the diagram's rack 0 faces wale 2 with wale 2.
        assert_eq!(lines[4], "xfer b2 -> front");
        assert!(imported(&text).contains("fN is wale N+1, bN is wale N."));
    }

    #[test]
    fn single_bed_knitting_while_racked_is_read_at_rack_zero() {
        let text = program(
            "in 1\nknit + f1 1\nknit + f2 1\nknit + f3 1\nrack 1\nknit - f3 1\n\
             xfer f3 b2\nknit + f1 1\n",
        );
        assert_eq!(
            &body(&text)[2..],
            [
                "row c1 front \"K\" * 3",
                "row c1 front \"--K\"",
                "rack 1",
                "xfer f3 -> back",
                "rack 0",
                "row c1 front \"K--\"",
            ]
        );
    }

    #[test]
    fn empty_transfers_are_skipped_and_drops_at_the_end_are_loops_left_on_the_needles() {
        let text = program("in 1\nknit + f1 1\nknit + f2 1\nxfer f3 b3\ndrop f1\ndrop f2\nout 1\n");
        assert_eq!(&body(&text)[2..], ["row c1 front \"K\" * 2"]);
    }

    #[test]
    fn yarns_take_names_and_colours_from_their_descriptions() {
        let text = ";!knitout-2\n;;Yarn-2: 50-50 Rust\n;;Yarn-3: #102030 Rust\n\
                    ;;Carriers: 1 2 3\nin 3\nin 2\nin 1\nknit + f1 1\nknit + f1 2\n\
                    knit + f1 3\n";
        let lines = body(text);
        assert_eq!(lines[1], "yarn c1  # carrier 1");
        assert_eq!(
            lines[2],
            "yarn Rust color \"#b7410e\"  # carrier 2: 50-50 Rust"
        );
        assert_eq!(
            lines[3],
            "yarn c3 color \"#102030\"  # carrier 3: #102030 Rust"
        );
    }

    #[test]
    fn what_a_diagram_cannot_say_is_refused_at_its_line() {
        let cases = [
            ("in 1\nknit + f1 1\nsplit + f1 b1 1\n", "knitout::split", 5),
            ("in 1\nknit + fs1 1\n", "knitout::slider", 4),
            ("in 1\nin 2\nknit + f1 1 2\n", "knitout::plating", 5),
            (
                "in 1\nrack 1\nknit + f1 1\nknit + b1 1\n",
                "knitout::racked_knitting",
                5,
            ),
            (
                "in 1\nrack 0.25\nknit + f1 1\nknit + b1 1\nrack -0.75\nknit - b2 1\n\
                 knit - f1 1\n",
                "knitout::racked_knitting",
                8,
            ),
            ("in 1\nknit + f1 1\nxfer f1 b2\n", "knitout::xfer", 5),
            (
                "in 1\nknit + f1 1\nrack 0.25\nxfer f1 b1\n",
                "knitout::xfer",
                6,
            ),
            (
                "in 1\nknit + f1 1\ndrop f1\nknit - f1 1\n",
                "knitout::drop",
                6,
            ),
            ("in 1\nknot + f1 1\n", "knitout::unknown", 4),
            ("knit + f1 1\n", "knitout::carrier", 3),
            ("in 4\n", "knitout::carrier", 3),
            ("inhook 1\ninhook 2\n", "knitout::hook", 4),
            ("in 1\nreleasehook 1\n", "knitout::hook", 4),
            ("in 1\nknit + g1 1\n", "knitout::syntax", 4),
            ("in 1\nknit +\n", "knitout::syntax", 4),
            ("in 1\nmiss + f1\n", "knitout::syntax", 4),
            ("rack two\n", "knitout::syntax", 3),
            ("rack 1e300\n", "knitout::limit", 3),
            ("in 1\nknit + f99999999999999 1\n", "knitout::limit", 4),
            (
                "in 1\nknit + f-1000000 1\nknit + f1000000 1\n",
                "knitout::limit",
                5,
            ),
            ("in 1\nout 1\n", "knitout::empty", 1),
        ];
        for (body, code, line) in cases {
            assert_eq!(refused(&program(body)), (code, line), "{body}");
        }
    }

    #[test]
    fn machine_settings_are_ignored_with_one_warning_each() {
        let text = program(
            "x-speed-number 100\nx-speed-number 200\nstitch 10 20\nin 1\nknit + f1 1\n\
             pause\npause\nout 1\n",
        );
        let (source, diagnostics) = import(&text);
        assert!(source.is_some());
        let ignored: Vec<&str> = diagnostics.iter().map(|d| d.code).collect();
        assert_eq!(ignored, ["knitout::ignored"; 3]);
    }

    #[test]
    fn a_missing_version_line_and_an_unreadable_knitc_comment_are_warnings() {
        let (source, diagnostics) = import(";knitc wales many\nin 1\nknit + f1 1\n");
        assert!(source.is_some());
        let codes: Vec<&str> = diagnostics.iter().map(|d| d.code).collect();
        assert_eq!(codes, ["knitout::version", "knitout::knitc_comment"]);
    }

    #[test]
    fn garbage_is_refused_without_a_panic() {
        for text in [
            "",
            "\n\n",
            "knit",
            "xfer f1",
            "rack",
            ";;Carriers:",
            ";!knitout-",
            "in 1\nknit + b-9223372036854775808 1",
            "in 1\nknit + f9223372036854775807 1\nknit - f-9223372036854775807 1",
            "in 1\nrack 999999\nxfer f1 b-999998\n",
            "in 1\nknit + f1 1\nrack -1000000\nxfer f1 b1000001\n",
            "\u{0}\u{1}\r\n;knitc course 99999999999\n;knitc yarn",
            "in 1\nmiss + f1 1\n",
        ] {
            let (source, diagnostics) = import(text);
            assert!(source.is_none(), "{text:?}");
            assert!(has_errors(&diagnostics), "{text:?}");
        }
    }
}
