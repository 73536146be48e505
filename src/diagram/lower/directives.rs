//! The machine directives (docs/language.md §Machine directives): the header's values, the
//! static checks of the body's directives, and their run beside the rows, where the carriers'
//! state decides which carrier operations the machine can do.

use super::MAX_WALES;
use super::check::{Checker, Cost};
use super::header::{Header, closest};
use super::machine::Machine;
use crate::diagnostics::{Diagnostic, Span};
use crate::diagram::directives::{
    CarrierRefusal, Carriers, DEFAULT_CARRIERS, MAX_STITCH_NUMBER, is_extension,
};
use crate::diagram::*;
use crate::syntax::ast::{CarrierOp, Ident, IntLit, MachineStmt, Statement, StatementKind};

/// Largest gauge (needles per inch): machines are built from 3 to 18.
const MAX_GAUGE: i64 = 100;
/// Most carriers a machine may have.
const MAX_CARRIERS: i64 = 100;
/// knitout's `;;Position:` values.
const POSITIONS: [&str; 4] = ["Left", "Center", "Right", "Keep"];

/// The header's machine values. Header statements nested in blocks are errors reported with
/// the others (`knit::header_in_block`), so only the file's own list is read here.
pub(super) fn machine_header(
    statements: &[Statement],
    header: &Header,
    diagnostics: &mut Vec<Diagnostic>,
) -> MachineSetup {
    let mut setup = MachineSetup::default();
    let mut seen: Vec<(&'static str, Span)> = Vec::new();
    for statement in statements {
        let StatementKind::Machine(directive) = &statement.kind else {
            continue;
        };
        if !directive.is_header() {
            continue;
        }
        let keyword = directive.keyword();
        if let Some(&(_, first)) = seen.iter().find(|(k, _)| *k == keyword) {
            diagnostics.push(
                Diagnostic::error(
                    "knit::duplicate",
                    format!("`{keyword}` is given twice"),
                    statement.span,
                )
                .with_label("given again here")
                .with_related(first, "first given here")
                .with_help("keep one of them"),
            );
            continue;
        }
        seen.push((keyword, statement.span));
        match directive {
            MachineStmt::Machine(name) => {
                let value = name.value.trim();
                if value.is_empty() || value.contains(';') {
                    diagnostics.push(
                        Diagnostic::error(
                            "knit::machine",
                            format!("`{}` is not a machine name", name.value),
                            name.span,
                        )
                        .with_label("the `;;Machine:` header of the knitout export")
                        .with_help("name the machine, for example `machine \"Kniterate\"`"),
                    );
                } else {
                    setup.machine = Some(value.to_owned());
                }
            }
            MachineStmt::Gauge(value) => {
                setup.gauge = in_range(value, 1, MAX_GAUGE, diagnostics, |found| {
                    Diagnostic::error(
                        "knit::gauge",
                        format!("gauge {found} is not a machine gauge"),
                        value.span,
                    )
                    .with_label("needles per inch")
                    .with_help(format!(
                        "a gauge is a whole number of needles per inch from 1 to {MAX_GAUGE}, \
                         such as 15 (Shima Seiki SWG091N2) or 7 (Kniterate)"
                    ))
                });
            }
            MachineStmt::Position(name) => match POSITIONS.contains(&name.name.as_str()) {
                true => setup.position = Some(name.name.clone()),
                false => diagnostics.push(position_error(name)),
            },
            MachineStmt::Width(value) => {
                setup.width = in_range(value, 1, i64::from(MAX_WALES), diagnostics, |found| {
                    Diagnostic::error(
                        "knit::width",
                        format!("width {found} is not a bed width"),
                        value.span,
                    )
                    .with_label("needles on the machine's bed")
                    .with_help(format!(
                        "a width is a number of needles from 1 to {MAX_WALES}"
                    ))
                });
            }
            MachineStmt::Carriers(value) => {
                let yarns = header.yarns.len() as i64;
                let low = yarns.max(1);
                setup.carriers = in_range(value, low, MAX_CARRIERS, diagnostics, |found| {
                    let d = Diagnostic::error(
                        "knit::carriers",
                        format!("{found} carriers for {yarns} yarns"),
                        value.span,
                    )
                    .with_label("the machine's carriers are 1..N");
                    match found < low {
                        true => d.with_help(format!(
                            "each yarn has a carrier of its own: {yarns} yarns need at least \
                             {low} carriers"
                        )),
                        false => d.with_help(format!("machines have 1 to {MAX_CARRIERS} carriers")),
                    }
                });
            }
            _ => {}
        }
    }
    setup.yarn_carriers = yarn_carriers(statements, header, setup.carriers, diagnostics);
    setup
}

/// Each yarn's knitout carrier: its `carrier N`, else its place among the yarns (from 1). A
/// carrier must be one of the machine's (1 to `carriers`, by default ten or one per yarn), and
/// holds one yarn.
fn yarn_carriers(
    statements: &[Statement],
    header: &Header,
    carriers: Option<u32>,
    diagnostics: &mut Vec<Diagnostic>,
) -> Vec<u32> {
    let count = carriers.unwrap_or((header.yarns.len() as u32).max(DEFAULT_CARRIERS));
    let mut numbers: Vec<u32> = (1..=header.yarns.len() as u32).collect();
    // Where each yarn's carrier is given (its `carrier N`, or the yarn's name for its place).
    let mut given: Vec<Option<Span>> = vec![None; header.yarns.len()];
    for statement in statements {
        let StatementKind::Yarn(decl) = &statement.kind else {
            continue;
        };
        let Some(yarn) = header.yarn_index(&decl.name.name) else {
            continue;
        };
        // A second declaration of the name is reported by the header checks.
        if header.yarns[yarn as usize].span != statement.span {
            continue;
        }
        for (i, literal) in decl.carriers.iter().enumerate() {
            let value = literal.value;
            let d = if i > 0 {
                Diagnostic::error("knit::duplicate", "`carrier` is given twice", literal.span)
                    .with_label("second carrier")
                    .with_help("a yarn is on one carrier: keep one")
            } else if value.fract() != 0.0 || !value.is_finite() {
                Diagnostic::error(
                    "knit::yarn_carrier",
                    format!("carrier {value} is not a carrier number"),
                    literal.span,
                )
                .with_label("not a whole number")
                .with_help(format!(
                    "carriers are numbered 1 to {count}, as knitout's `;;Carriers:` lists them"
                ))
            } else if !(1.0..=f64::from(count)).contains(&value) {
                let help = match carriers {
                    Some(_) => format!("the machine's carriers are 1 to {count} (`carriers`)"),
                    None => format!(
                        "the machine has {count} carriers unless the header says `carriers N`"
                    ),
                };
                Diagnostic::error(
                    "knit::yarn_carrier",
                    format!("carrier {value} is not one of the machine's {count} carriers"),
                    literal.span,
                )
                .with_label("no such carrier")
                .with_help(help)
            } else {
                numbers[yarn as usize] = value as u32;
                given[yarn as usize] = Some(literal.span);
                continue;
            };
            diagnostics.push(d);
        }
    }
    for later in 0..numbers.len() {
        let Some(first) = (0..later).find(|&y| numbers[y] == numbers[later]) else {
            continue;
        };
        let at = |y: usize| given[y].unwrap_or(header.yarns[y].span);
        let (names, carrier) = (&header.yarns, numbers[later]);
        let place = |y: usize| match given[y] {
            Some(_) => String::new(),
            None => " (its place among the yarns: it names no `carrier`)".to_owned(),
        };
        diagnostics.push(
            Diagnostic::error(
                "knit::yarn_carrier",
                format!(
                    "yarns {} and {} are both on carrier {carrier}",
                    names[first].name, names[later].name
                ),
                at(later),
            )
            .with_label(format!(
                "yarn {} on carrier {carrier}{}",
                names[later].name,
                place(later)
            ))
            .with_related(
                at(first),
                format!(
                    "yarn {} on carrier {carrier}{}",
                    names[first].name,
                    place(first)
                ),
            )
            .with_help("a carrier holds one yarn: give each yarn its own `carrier N`"),
        );
    }
    numbers
}

/// `value` when it lies in `low..=high`, else the diagnostic `error` makes of it.
fn in_range(
    value: &IntLit,
    low: i64,
    high: i64,
    diagnostics: &mut Vec<Diagnostic>,
    error: impl FnOnce(i64) -> Diagnostic,
) -> Option<u32> {
    let found = value.value?;
    if (low..=high).contains(&found) {
        return Some(found as u32);
    }
    diagnostics.push(error(found));
    None
}

fn position_error(name: &Ident) -> Diagnostic {
    let d = Diagnostic::error(
        "knit::position",
        format!("unknown position `{}`", name.name),
        name.span,
    )
    .with_label("not a knitout position");
    match closest(&name.name, POSITIONS) {
        Some(p) => d.with_help(format!("did you mean `{p}`?")),
        None => d.with_help("positions are Left, Center, Right and Keep (knitout's `;;Position:`)"),
    }
}

impl Checker<'_, '_> {
    /// The checks a directive needs once, however often a repeat runs it. Body directives
    /// count with the transfers for the size limit (a miss once per needle).
    pub(super) fn check_directive(&mut self, directive: &MachineStmt) -> Cost {
        let mut cost = Cost {
            rows: 0,
            transfers: u128::from(!directive.is_header()),
        };
        match directive {
            MachineStmt::Stitch(value) => {
                if let Some(found) = value.value
                    && !(0..=MAX_STITCH_NUMBER).contains(&found)
                {
                    self.diagnostics.push(
                        Diagnostic::error(
                            "knit::stitch",
                            format!("stitch number {found} is out of range"),
                            value.span,
                        )
                        .with_label("not a stitch number")
                        .with_help(format!(
                            "a stitch number is the machine's loop-size setting \
                             (`x-stitch-number`), a whole number from 0 to {MAX_STITCH_NUMBER}"
                        )),
                    );
                }
            }
            MachineStmt::Carrier { yarns, .. } => {
                for (i, yarn) in yarns.iter().enumerate() {
                    self.check_yarn(yarn);
                    if let Some(first) = yarns[..i].iter().find(|y| y.name == yarn.name) {
                        self.diagnostics.push(
                            Diagnostic::error(
                                "knit::duplicate",
                                format!("yarn `{}` is named twice", yarn.name),
                                yarn.span,
                            )
                            .with_label("named again here")
                            .with_related(first.span, "first named here")
                            .with_help("name each yarn once"),
                        );
                    }
                }
            }
            MachineStmt::Miss { yarn, needles, .. } => {
                self.check_yarn(yarn);
                for range in needles {
                    if let Some((first, last)) = self.needle_range(range) {
                        cost.transfers += u128::from(last - first + 1);
                    }
                }
            }
            MachineStmt::Knitout(line) if !is_extension(&line.value) => {
                self.diagnostics.push(
                    Diagnostic::error(
                        "knit::knitout",
                        format!("`{}` is not a knitout extension line", line.value),
                        line.span,
                    )
                    .with_label("expected `x-NAME` and its arguments")
                    .with_help(
                        "`knitout` carries an `x-` extension such as \
                         \"x-speed-number 100\" or knitout's \"stitch 10 20\"; stitches, \
                         transfers and carriers are written from the diagram",
                    ),
                );
            }
            _ => {}
        }
        cost
    }

    fn check_yarn(&mut self, yarn: &Ident) {
        if self.header.yarn_index(&yarn.name).is_some()
            || self.header.yarns.is_empty()
            || self.header.yarn_lost
        {
            return;
        }
        let names = self.header.yarns.iter().map(|y| y.name.as_str());
        let help = match closest(&yarn.name, names) {
            Some(name) => format!("did you mean `{name}`?"),
            None => format!("declare it with `yarn {}` in the header", yarn.name),
        };
        self.diagnostics.push(
            Diagnostic::error(
                "knit::unknown_yarn",
                format!("unknown yarn `{}`", yarn.name),
                yarn.span,
            )
            .with_label("not declared")
            .with_help(help),
        );
    }
}

/// The carriers' state during the run, and where each yarn's carrier and the hook were taken.
pub(super) struct CarrierRun {
    carriers: Carriers,
    brought_in: Vec<Option<Span>>,
    hooked: Option<Span>,
}

impl CarrierRun {
    pub(super) fn new(yarns: usize) -> CarrierRun {
        CarrierRun {
            carriers: Carriers::new(yarns),
            brought_in: vec![None; yarns],
            hooked: None,
        }
    }
}

impl Machine {
    /// A body directive, placed after the rows and events so far.
    pub(super) fn directive(&mut self, directive: &MachineStmt, span: Span) {
        let yarn_of = |machine: &Machine, name: &Ident| {
            machine
                .diagram
                .yarns
                .iter()
                .position(|y| y.name == name.name)
                .map(|i| i as u32)
        };
        let kind = match directive {
            MachineStmt::Stitch(value) => match value.value {
                Some(n) if (0..=MAX_STITCH_NUMBER).contains(&n) => DirectiveKind::Stitch(n as u32),
                _ => return, // reported by the static checks
            },
            MachineStmt::Pause(message) => {
                DirectiveKind::Pause(message.as_ref().map(|m| m.value.clone()))
            }
            MachineStmt::Knitout(line) => DirectiveKind::Knitout(line.value.clone()),
            MachineStmt::Carrier { op, yarns } => {
                let Some(indices) = yarns.iter().map(|y| yarn_of(self, y)).collect() else {
                    return;
                };
                let indices: Vec<u32> = indices;
                let mut distinct = indices.clone();
                distinct.sort_unstable();
                distinct.dedup();
                if distinct.len() < indices.len() || !self.carrier_op(*op, &indices, span) {
                    return; // a yarn named twice is reported by the static checks
                }
                DirectiveKind::Carrier {
                    op: *op,
                    yarns: indices,
                }
            }
            MachineStmt::Miss {
                kick,
                yarn,
                direction,
                needles,
            } => {
                let Some(index) = yarn_of(self, yarn) else {
                    return;
                };
                let Some(needles) = self.miss_needles(needles, direction.0) else {
                    return;
                };
                self.bring_in(index, direction.0, span);
                DirectiveKind::Miss {
                    kick: *kick,
                    yarn: index,
                    direction: direction.0,
                    needles,
                }
            }
            _ => return, // header values
        };
        self.diagram.machine.directives.push(Directive {
            before_row: self.diagram.rows.len() as u32,
            after_events: self.diagram.events.len() as u32,
            span,
            kind,
        });
    }

    /// A miss's needles in the carriage's order: each range walked in its direction.
    fn miss_needles(
        &self,
        ranges: &[crate::syntax::ast::NeedleRange],
        direction: Direction,
    ) -> Option<Vec<Needle>> {
        let mut needles = Vec::new();
        for range in ranges {
            let first = range.first.value?;
            let last = range.last.as_ref().map_or(Some(first), |l| l.1.value)?;
            if first < 1 || last > i64::from(self.wales) || first > last {
                return None; // reported by the static checks
            }
            let mut run: Vec<Needle> = (first as u32..=last as u32)
                .map(|index| Needle {
                    bed: range.bed,
                    index,
                })
                .collect();
            if direction == Direction::Left {
                run.reverse();
            }
            needles.extend(run);
        }
        Some(needles)
    }

    /// A pass of `yarn` whose carrier is out brings it in, as the export will write it.
    pub(super) fn bring_in(&mut self, yarn: u32, direction: Direction, span: Span) {
        let run = &mut self.carrier_run;
        if let Some(op) = run.carriers.bring_in(yarn, direction) {
            run.brought_in[yarn as usize] = Some(span);
            if op == CarrierOp::Inhook {
                run.hooked = Some(span);
            }
        }
    }

    /// After a row: the hook knitc took for it is released.
    pub(super) fn after_row(&mut self, yarn: u32) {
        self.carrier_run.carriers.after_row(yarn);
    }

    /// An explicit carrier operation; false (with an error) when the machine cannot do it.
    fn carrier_op(&mut self, op: CarrierOp, yarns: &[u32], span: Span) -> bool {
        let run = &mut self.carrier_run;
        let refusal = match run.carriers.apply(op, yarns) {
            Ok(()) => {
                for &yarn in yarns {
                    if matches!(op, CarrierOp::In | CarrierOp::Inhook) {
                        run.brought_in[yarn as usize] = Some(span);
                    }
                }
                if op == CarrierOp::Inhook {
                    run.hooked = Some(span);
                }
                return true;
            }
            Err(refusal) => refusal,
        };
        let name = |yarn: u32| self.diagram.yarns[yarn as usize].name.clone();
        let names: Vec<String> = yarns.iter().map(|&y| name(y)).collect();
        let keyword = format!("{} {}", op.keyword(), names.join(" "));
        let d = match refusal {
            CarrierRefusal::AlreadyIn(yarn) => {
                let yarn_name = name(yarn);
                let d = Diagnostic::error(
                    "knit::carrier",
                    format!("`{keyword}`, but the carrier of yarn {yarn_name} is in"),
                    span,
                )
                .with_label("brought in again")
                .with_help(format!("take it out first with `out {yarn_name}`"));
                match self.carrier_run.brought_in[yarn as usize] {
                    Some(at) => d.with_related(at, "brought in here"),
                    None => d,
                }
            }
            CarrierRefusal::HookBusy(holder) => {
                let holder = name(holder);
                let d = Diagnostic::error(
                    "knit::carrier",
                    format!("`{keyword}` while the yarn-inserting hook holds yarn {holder}"),
                    span,
                )
                .with_label("the hook is in use")
                .with_help(format!("release it first: `releasehook {holder}`"));
                match self.carrier_run.hooked {
                    Some(at) => d.with_related(at, "hooked here"),
                    None => d,
                }
            }
            CarrierRefusal::NotOnHook(yarn) => {
                let yarn_name = name(yarn);
                Diagnostic::error(
                    "knit::carrier",
                    format!("`{keyword}`, but the hook does not hold yarn {yarn_name}"),
                    span,
                )
                .with_label("nothing to release")
                .with_help(format!(
                    "bring the carrier in with `inhook {yarn_name}` first"
                ))
            }
            CarrierRefusal::NotIn(yarn) => {
                let yarn_name = name(yarn);
                Diagnostic::error(
                    "knit::carrier",
                    format!("`{keyword}`, but the carrier of yarn {yarn_name} is not in"),
                    span,
                )
                .with_label("taken out while out")
                .with_help("leave this out, or bring the carrier in before it")
            }
        };
        self.report(d);
        false
    }
}

#[cfg(test)]
mod tests {
    use crate::diagnostics::has_errors;
    use crate::diagram::directives::CarrierOp;
    use crate::diagram::*;

    fn lowered(text: &str) -> super::super::Lowered {
        let (tree, diagnostics) = crate::syntax::parse(text);
        assert!(diagnostics.is_empty(), "{diagnostics:#?}");
        super::super::lower(&tree, "test")
    }

    #[test]
    fn directives_stand_between_the_rows_and_events_where_they_are_written() {
        let result = lowered(
            "wales 3 machine \"Kniterate\" gauge 7 position Right width 250 carriers 6\n\
             yarn a\nstitch 5\nrow a front \"KKK\"\nxfer f1 -> back\npause\n\
             knitout \"x-speed-number 100\"\nxfer f2 -> back\nrepeat 2 { miss a <- f2..f3 }\n\
             row a front \"KKK\"\nouthook a\n",
        );
        assert!(result.diagnostics.is_empty(), "{:#?}", result.diagnostics);
        let setup = result.diagram.unwrap().machine;
        assert_eq!(setup.machine.as_deref(), Some("Kniterate"));
        assert_eq!(
            (setup.gauge, setup.width, setup.carriers),
            (Some(7), Some(250), Some(6))
        );
        assert_eq!(setup.position.as_deref(), Some("Right"));
        let placed: Vec<(u32, u32, &DirectiveKind)> = setup
            .directives
            .iter()
            .map(|d| (d.before_row, d.after_events, &d.kind))
            .collect();
        let f = |index| Needle {
            bed: Bed::Front,
            index,
        };
        let miss = DirectiveKind::Miss {
            kick: false,
            yarn: 0,
            direction: Direction::Left,
            needles: vec![f(3), f(2)],
        };
        assert_eq!(
            placed,
            [
                (0, 0, &DirectiveKind::Stitch(5)),
                (1, 1, &DirectiveKind::Pause(None)),
                (
                    1,
                    1,
                    &DirectiveKind::Knitout("x-speed-number 100".to_owned())
                ),
                (1, 2, &miss),
                (1, 2, &miss),
                (
                    2,
                    2,
                    &DirectiveKind::Carrier {
                        op: CarrierOp::Outhook,
                        yarns: vec![0]
                    }
                ),
            ]
        );
    }

    #[test]
    fn a_row_brings_its_carrier_in_as_the_export_does() {
        // The first row goes leftward: knitc hooks the carrier and releases it after the row,
        // so the file cannot release it again; a rightward first row takes no hook.
        let codes = |text: &str| -> Vec<&'static str> {
            lowered(text).diagnostics.iter().map(|d| d.code).collect()
        };
        let head = "wales 2 yarn a yarn b\n";
        assert_eq!(
            codes(&format!("{head}row a <- front \"KK\"\nreleasehook a\n")),
            ["knit::carrier"]
        );
        assert_eq!(
            codes(&format!(
                "{head}row a front \"KK\"\nout a\nrow a <- front \"KK\"\n"
            )),
            Vec::<&str>::new()
        );
        assert_eq!(
            codes(&format!(
                "{head}inhook b\nrow a <- front \"KK\"\ninhook a\n"
            )),
            ["knit::carrier"]
        );
        let result = lowered(&format!("{head}out a\n"));
        assert!(has_errors(&result.diagnostics));
        assert!(result.diagnostics[0].message.contains("is not in"));
    }

    #[test]
    fn one_operation_takes_several_carriers_as_knitout_writes_it() {
        let head = "wales 2 yarn a yarn b yarn c\n";
        let result = lowered(&format!(
            "{head}inhook a b\nrow a <- front \"KK\"\nrow b <- front \"KK\"\n\
             releasehook a b\nrow c front \"KK\"\nouthook a b\n"
        ));
        assert!(result.diagnostics.is_empty(), "{:#?}", result.diagnostics);
        let ops: Vec<DirectiveKind> = result
            .diagram
            .unwrap()
            .machine
            .directives
            .into_iter()
            .map(|d| d.kind)
            .collect();
        let carrier = |op, yarns: &[u32]| DirectiveKind::Carrier {
            op,
            yarns: yarns.to_vec(),
        };
        assert_eq!(
            ops,
            [
                carrier(CarrierOp::Inhook, &[0, 1]),
                carrier(CarrierOp::Releasehook, &[0, 1]),
                carrier(CarrierOp::Outhook, &[0, 1]),
            ]
        );
        // The list ends at the next statement; a yarn named twice, or one already in, is an
        // error that names it.
        let messages = |text: &str| -> Vec<String> {
            lowered(&format!("{head}{text}\nrow a front \"KK\"\n"))
                .diagnostics
                .iter()
                .map(|d| d.message.clone())
                .collect()
        };
        assert_eq!(messages("in a a"), ["yarn `a` is named twice"]);
        assert_eq!(
            messages("in b\nin a b"),
            ["`in a b`, but the carrier of yarn b is in"]
        );
        assert_eq!(
            messages("inhook c\ninhook a b"),
            ["`inhook a b` while the yarn-inserting hook holds yarn c"]
        );
    }

    #[test]
    fn a_yarn_names_its_carrier_and_a_carrier_holds_one_yarn() {
        let result = lowered("wales 1 yarn a carrier 3 yarn b\nrow a front \"K\"\n");
        assert!(result.diagnostics.is_empty(), "{:#?}", result.diagnostics);
        assert_eq!(result.diagram.unwrap().machine.yarn_carriers, [3, 2]);
        // (code, message, label, related label) of each error.
        let errors = |text: &str| -> Vec<(&'static str, String, String, Vec<String>)> {
            lowered(&format!("{text}\nrow a front \"K\"\n"))
                .diagnostics
                .iter()
                .map(|d| {
                    let related = d.related.iter().map(|(_, label)| label.clone()).collect();
                    (d.code, d.message.clone(), d.label.clone(), related)
                })
                .collect()
        };
        let head = "wales 1 carriers 4 yarn a";
        let out_of_range = errors(&format!("{head} carrier 5"));
        assert_eq!(out_of_range.len(), 1);
        assert_eq!(
            out_of_range[0].1,
            "carrier 5 is not one of the machine's 4 carriers"
        );
        assert_eq!(
            errors("wales 1 yarn a carrier 11")[0].0,
            "knit::yarn_carrier"
        );
        assert_eq!(
            errors("wales 1 yarn a carrier 0")[0].0,
            "knit::yarn_carrier"
        );
        let fraction = errors(&format!("{head} carrier 2.5"));
        assert_eq!(fraction[0].1, "carrier 2.5 is not a carrier number");
        assert_eq!(fraction[0].2, "not a whole number");
        assert_eq!(
            errors(&format!("{head} carrier 2 carrier 3"))[0].0,
            "knit::duplicate"
        );
        // Two yarns on one carrier: both are labelled, the one without `carrier` by its place.
        let shared = errors(&format!("{head} carrier 2 yarn b"));
        assert_eq!(shared.len(), 1);
        assert_eq!(shared[0].1, "yarns a and b are both on carrier 2");
        assert_eq!(
            shared[0].2,
            "yarn b on carrier 2 (its place among the yarns: it names no `carrier`)"
        );
        assert_eq!(shared[0].3, ["yarn a on carrier 2"]);
        let both = errors(&format!("{head} carrier 4 yarn b carrier 4"));
        assert_eq!(both[0].2, "yarn b on carrier 4");
    }
}
