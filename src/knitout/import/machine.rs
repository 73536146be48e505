//! The machine a knitout program runs on: carriers and the inserting hook, racking, loops
//! per needle, and the carriage passes its stitches form.

use std::collections::{BTreeMap, HashMap, HashSet};

use super::MAX_DIAGNOSTICS;
use super::parse::{Token, join};
use crate::diagnostics::{Diagnostic, Span};
use crate::diagram::directives::CarrierOp;
use crate::diagram::{Bed, Direction};
use crate::knitout::{facing, position, racking_text};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(super) struct KnitoutNeedle {
    pub(super) bed: Bed,
    pub(super) number: i64,
    /// The needle's slider (`fs3`, `bs3`), which holds loops between transfers.
    pub(super) slider: bool,
}

impl std::fmt::Display for KnitoutNeedle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = if self.slider { "s" } else { "" };
        write!(f, "{}{s}{}", self.bed.letter(), self.number)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Stitch {
    Knit,
    Tuck,
    Miss,
}

#[derive(Clone, Debug)]
pub(super) struct PassOp {
    pub(super) needle: KnitoutNeedle,
    pub(super) stitch: Stitch,
    pub(super) span: Span,
}

/// One carriage pass of one carrier: stitches in one direction, each further along the bed.
#[derive(Clone, Debug)]
pub(super) struct Pass {
    pub(super) carrier: usize,
    pub(super) direction: Direction,
    pub(super) racking: f64,
    pub(super) rack_span: Option<Span>,
    /// From a `;knitc course N` comment before the pass.
    pub(super) course: Option<u32>,
    /// The `x-stitch-number` in force when the pass started.
    pub(super) stitch: Option<u32>,
    pub(super) ops: Vec<PassOp>,
}

impl Pass {
    pub(super) fn span(&self) -> Span {
        self.ops.first().map_or(Span::default(), |op| op.span)
    }

    pub(super) fn stitches(&self) -> impl Iterator<Item = &PassOp> {
        self.ops.iter().filter(|op| op.stitch != Stitch::Miss)
    }

    /// Whether it is a row: it stitches, or knitc's export wrote it as a row of floats (a
    /// `;knitc course` comment before it). Other passes of misses only move a carrier.
    pub(super) fn is_row(&self) -> bool {
        self.course.is_some() || self.stitches().next().is_some()
    }

    /// Whether it stitches on both beds, so that the racking decides how the beds interleave.
    pub(super) fn both_beds(&self) -> bool {
        let mut beds = self.stitches().map(|op| op.needle.bed);
        beds.next()
            .is_some_and(|first| self.stitches().any(|op| op.needle.bed != first))
    }

    /// Whether a stitch at `needle` continues this pass: the carriage only moves on, and a
    /// front and a back needle standing at one place may both be met.
    pub(super) fn continues_to(&self, needle: KnitoutNeedle) -> bool {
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
pub(super) enum Step {
    Pass(Pass),
    Xfer {
        from: KnitoutNeedle,
        racking: i64,
        /// The loops go to the slider across, not the needle.
        to_slider: bool,
        span: Span,
    },
    /// A needle that held loops drops them.
    Drop {
        needle: KnitoutNeedle,
        span: Span,
    },
    /// A carrier operation the machine accepted, on the carriers of one instruction.
    Carrier {
        op: CarrierOp,
        carriers: Vec<usize>,
    },
    /// knitout's `kick`: a carrier moved past a needle to get it out of the way.
    Kick {
        carrier: usize,
        direction: Direction,
        needle: KnitoutNeedle,
        span: Span,
    },
    Pause(Option<String>),
    /// An `x-` extension line, kept as it is.
    Extension(String),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum CarrierState {
    Out,
    In,
}

#[derive(Clone, Debug)]
pub(super) struct Carrier {
    pub(super) name: String,
    pub(super) state: CarrierState,
    /// Where it was last brought in.
    pub(super) in_span: Span,
    /// The `;;Yarn-N` description.
    pub(super) description: Option<String>,
    /// From `;knitc yarn N NAME …`.
    pub(super) meta: Option<MetaYarn>,
}

#[derive(Clone, Debug)]
pub(super) struct MetaYarn {
    pub(super) name: String,
    pub(super) color: Option<[u8; 3]>,
    pub(super) radius: Option<f64>,
}

/// The machine headers kept (`;;Machine:`, `;;Gauge:`, `;;Position:`, `;;Width:`), as the
/// `.knit` header statements that say them.
#[derive(Clone, Debug, Default)]
pub(super) struct MachineHeader {
    pub(super) lines: Vec<String>,
}

/// What `;knitc` comments say about the header.
#[derive(Clone, Debug, Default)]
pub(super) struct Meta {
    pub(super) pattern: Option<String>,
    pub(super) wales: Option<(u32, Span)>,
    pub(super) params: Vec<(String, String)>,
}

#[derive(Default)]
pub(super) struct Reader {
    pub(super) diagnostics: Vec<Diagnostic>,
    pub(super) racking: f64,
    pub(super) rack_span: Option<Span>,
    pub(super) carriers: Vec<Carrier>,
    /// Carrier names from `;;Carriers:`, when given.
    pub(super) declared: Option<Vec<String>>,
    /// Carriers on the yarn-inserting hook, and where they were hooked.
    pub(super) hook: Vec<(usize, Span)>,
    /// Loops and tucks held per needle and slider.
    pub(super) loops: HashMap<KnitoutNeedle, u32>,
    /// The sliders that hold loops, and the transfer that put them there.
    pub(super) held_on_sliders: BTreeMap<KnitoutNeedle, Span>,
    pub(super) steps: Vec<Step>,
    pub(super) current: Option<Pass>,
    pub(super) pending_course: Option<u32>,
    pub(super) meta: Meta,
    pub(super) machine: MachineHeader,
    /// The `x-stitch-number` in force.
    pub(super) stitch_number: Option<u32>,
    /// Pauses and extensions met in the middle of a pass: kept after it if it ends there.
    pub(super) pending: Vec<(Step, String, Span)>,
    /// Kinds of operation already reported as ignored or refused.
    pub(super) noted: HashSet<String>,
    pub(super) started: bool,
}

impl Reader {
    pub(super) fn report(&mut self, diagnostic: Diagnostic) {
        if self.diagnostics.len() < MAX_DIAGNOSTICS {
            self.diagnostics.push(diagnostic);
        }
    }

    /// An error for something a diagram cannot represent, at its first occurrence only: one
    /// located reason is enough to refuse the file.
    pub(super) fn refuse(&mut self, what: &'static str, diagnostic: Diagnostic) {
        if self.noted.insert(what.to_owned()) {
            self.report(diagnostic);
        }
    }

    /// A warning that an operation is ignored, once per kind of operation.
    pub(super) fn ignored(&mut self, what: &str, message: String, span: Span) {
        if self.noted.insert(what.to_owned()) {
            self.report(
                Diagnostic::warning("knitout::ignored", message, span)
                    .with_label("ignored (and any like it later)"),
            );
        }
    }

    /// A carrier operation on one carrier of an instruction; whether the machine accepts it.
    pub(super) fn carrier_op(&mut self, opcode: &str, carrier: usize, span: Span) -> bool {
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
                    return false;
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
                true
            }
            "releasehook" => {
                match self.hook.iter().position(|&(c, _)| c == carrier) {
                    Some(i) => {
                        self.hook.remove(i);
                        true
                    }
                    None => {
                        self.report(
                    Diagnostic::error(
                        "knitout::hook",
                        format!("`releasehook {name}`, but the hook does not hold carrier {name}"),
                        span,
                    )
                    .with_label("nothing to release")
                    .with_help(format!("bring the carrier in with `inhook {name}` first")),
                    );
                        false
                    }
                }
            }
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
                    return false;
                }
                self.carriers[carrier].state = CarrierState::Out;
                self.hook.retain(|&(c, _)| c != carrier);
                true
            }
        }
    }

    pub(super) fn stitch(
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
        if needle.slider {
            return self.slider_stitch(stitch, needle, span);
        }
        if let Some((&slider, &filled)) = self.held_on_sliders.iter().next() {
            self.end_pass();
            return self.refuse(
                "slider_held",
                Diagnostic::error(
                    "knitout::slider",
                    format!(
                        "a stitch while slider {slider} holds loops cannot be represented: a \
                         diagram knits with its sliders empty"
                    ),
                    span,
                )
                .with_label("the first stitch with loops on a slider (and any later ones)")
                .with_related(filled, format!("put on {slider} here"))
                .with_help(
                    "transfer the sliders' loops back to needles before the next pass; the \
                     public programs with sliders all do",
                ),
            );
        }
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
            let held = self.loops.entry(needle).or_insert(0);
            *held = if stitch == Stitch::Knit { 1 } else { *held + 1 };
        }
        let continues = self.current.as_ref().is_some_and(|pass| {
            pass.carrier == carrier && pass.direction == direction && pass.continues_to(needle)
        });
        if continues {
            // A pause or extension between two stitches of one pass has no place in a row.
            for (_, name, at) in std::mem::take(&mut self.pending) {
                self.ignored(
                    &name,
                    format!("`{name}` in the middle of a carriage pass is not kept"),
                    at,
                );
            }
        } else {
            self.end_pass();
            self.current = Some(Pass {
                carrier,
                direction,
                racking: self.racking,
                rack_span: self.rack_span,
                course: self.pending_course.take(),
                stitch: None,
                ops: Vec::new(),
            });
        }
        if let Some(pass) = &mut self.current {
            // A pass is knitted at the stitch number in force at its first stitch.
            if stitch != Stitch::Miss && pass.stitches().next().is_none() {
                pass.stitch = self.stitch_number;
            }
            pass.ops.push(PassOp {
                needle,
                stitch,
                span,
            });
        }
    }

    /// knitout's `kick`: the carrier moves past the needle, as a miss, to get out of the way.
    pub(super) fn kick(
        &mut self,
        carrier: usize,
        direction: Direction,
        needle: KnitoutNeedle,
        span: Span,
    ) {
        self.end_pass();
        if needle.slider {
            return self.slider_stitch(Stitch::Miss, needle, span);
        }
        if self.carriers[carrier].state == CarrierState::Out {
            let name = self.carriers[carrier].name.clone();
            return self.report(
                Diagnostic::error(
                    "knitout::carrier",
                    format!("carrier {name} is kicked while it is not in"),
                    span,
                )
                .with_label("carrier not in")
                .with_help(format!("bring it in first with `in {name}`")),
            );
        }
        self.steps.push(Step::Kick {
            carrier,
            direction,
            needle,
            span,
        });
    }

    /// A slider holds loops but cannot form one.
    fn slider_stitch(&mut self, stitch: Stitch, needle: KnitoutNeedle, span: Span) {
        self.end_pass();
        let opcode = match stitch {
            Stitch::Knit => "knit",
            Stitch::Tuck => "tuck",
            Stitch::Miss => "miss",
        };
        self.report(
            Diagnostic::error(
                "knitout::slider",
                format!("`{opcode}` on slider {needle}: a slider holds loops but cannot stitch"),
                span,
            )
            .with_label("a slider, not a needle")
            .with_help(format!(
                "stitch on the needle ({}) instead; sliders take and give back loops by `xfer`",
                KnitoutNeedle {
                    slider: false,
                    ..needle
                }
            )),
        );
    }

    pub(super) fn xfer(&mut self, from: KnitoutNeedle, to: KnitoutNeedle, span: Span) {
        self.end_pass();
        if from.slider && to.slider {
            return self.report(
                Diagnostic::error(
                    "knitout::slider",
                    format!("xfer {from} {to} goes from a slider to a slider"),
                    span,
                )
                .with_label("a slider gives its loops to a needle")
                .with_help("transfer through a needle of the other bed"),
            );
        }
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
        if to.slider
            && let Some(&filled) = self.held_on_sliders.get(&to)
        {
            return self.report(
                Diagnostic::error(
                    "knitout::slider",
                    format!("xfer onto slider {to}, which already holds loops"),
                    span,
                )
                .with_label("the slider is taken")
                .with_related(filled, format!("put on {to} here")),
            );
        }
        let moved = self.loops.remove(&from).unwrap_or(0);
        if moved == 0 {
            return; // nothing moves: a no-op on the machine and in the diagram
        }
        self.held_on_sliders.remove(&from);
        if to.slider {
            self.held_on_sliders.insert(to, span);
        }
        *self.loops.entry(to).or_insert(0) += moved;
        self.steps.push(Step::Xfer {
            from,
            racking,
            to_slider: to.slider,
            span,
        });
    }

    /// Loops left on sliders at the end of the program: a diagram ends with its loops on
    /// needles.
    pub(super) fn sliders_left(&mut self) {
        let left = std::mem::take(&mut self.held_on_sliders);
        for (slider, filled) in left {
            self.report(
                Diagnostic::error(
                    "knitout::slider",
                    format!("loops are left on slider {slider} when the program ends"),
                    filled,
                )
                .with_label(format!("put on {slider} here and never given back"))
                .with_help("transfer them to a needle (and drop it) before the program ends"),
            );
        }
    }

    pub(super) fn drop(&mut self, needle: KnitoutNeedle, span: Span) {
        self.end_pass();
        if needle.slider {
            return self.report(
                Diagnostic::error(
                    "knitout::slider",
                    format!("drop of slider {needle} cannot be represented"),
                    span,
                )
                .with_label("a slider, not a needle")
                .with_help("transfer the slider's loops to a needle and drop that"),
            );
        }
        if self.loops.remove(&needle).unwrap_or(0) > 0 {
            self.steps.push(Step::Drop { needle, span });
        }
    }

    pub(super) fn end_pass(&mut self) {
        if let Some(pass) = self.current.take()
            && !pass.ops.is_empty()
        {
            self.steps.push(Step::Pass(pass));
        }
        let pending = std::mem::take(&mut self.pending);
        self.steps
            .extend(pending.into_iter().map(|(step, _, _)| step));
    }

    /// A pause or an extension: after the pass being read, unless that pass goes on.
    pub(super) fn directive(&mut self, step: Step, name: &str, span: Span) {
        if self.current.is_some() {
            self.pending.push((step, name.to_owned(), span));
        } else {
            self.steps.push(step);
        }
    }
}
