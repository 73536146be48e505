//! The machine run: needle stacks, racking, transfers, rows and pattern courses.

use std::collections::{BTreeMap, HashMap, HashSet};

use super::check::Cost;
use super::directives::CarrierRun;
use super::header::Header;
use super::{LONG_FLOAT_NEEDLES, MAX_DIAGNOSTICS};
use crate::diagnostics::{Diagnostic, Span};
use crate::diagram::courses::{self, CourseFinder, ONE_COURSE};
use crate::diagram::*;
use crate::syntax::ast::{self, Block, Chart, NeedleRange, Statement, StatementKind};

/// The machine run: needle stacks, racking, pattern courses.
pub(super) struct Machine {
    pub(super) wales: u32,
    pub(super) racking: i64,
    pub(super) rack_span: Option<Span>,
    pub(super) stacks: [Vec<Vec<LoopId>>; 2],
    /// Loops held on sliders, by the slider's needle, with the transfer that put them there.
    pub(super) sliders: BTreeMap<Needle, (Vec<LoopId>, Span)>,
    pub(super) next_course: u32,
    /// The course of the `course` block being run, once it has a row.
    pub(super) block_course: Option<Option<u32>>,
    pub(super) next_direction: Vec<Direction>,
    /// Rows outside course blocks that a machine knits into one course.
    pub(super) courses: CourseFinder,
    /// Where each row statement stands, for the fix of [`ONE_COURSE`].
    pub(super) row_places: HashMap<Span, (u32, u32)>,
    pub(super) diagram: Diagram,
    /// The carriers' state, for the carrier directives.
    pub(super) carrier_run: CarrierRun,
    pub(super) diagnostics: Vec<Diagnostic>,
    pub(super) reported: HashSet<(&'static str, Span)>,
}

impl Machine {
    pub(super) fn new(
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
            sliders: BTreeMap::new(),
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
                machine: MachineSetup::default(),
            },
            carrier_run: CarrierRun::new(header.yarns.len()),
            diagnostics: Vec::new(),
            reported: HashSet::new(),
        }
    }

    /// Allocates once for the whole diagram (the cost is known before the run).
    pub(super) fn reserve(&mut self, cost: Cost) {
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
    pub(super) fn report(&mut self, diagnostic: Diagnostic) {
        if self.diagnostics.len() < MAX_DIAGNOSTICS
            && self.reported.insert((diagnostic.code, diagnostic.span))
        {
            self.diagnostics.push(diagnostic);
        }
    }

    pub(super) fn run(&mut self, statements: &[Statement]) {
        for statement in statements {
            self.statement(statement);
        }
    }

    pub(super) fn statement(&mut self, statement: &Statement) {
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
            StatementKind::Xfer {
                needles,
                target,
                to_slider,
            } => {
                let moves =
                    |r: &&NeedleRange| r.bed != target.bed && !(r.slider && to_slider.is_some());
                for range in needles.iter().filter(moves) {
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
                        let ends = Ends {
                            from_slider: range.slider,
                            to_slider: to_slider.is_some(),
                        };
                        self.transfer(from, ends, statement.span);
                    }
                }
            }
            StatementKind::Cable {
                first,
                over,
                second,
            } => self.cable(first, *over, second, statement.span),
            StatementKind::Machine(directive) => self.directive(directive, statement.span),
            StatementKind::Drop { needles } => {
                for range in needles.iter().filter(|r| !r.slider) {
                    let (Some(first), Some(last)) = (
                        range.first.value,
                        range.last.as_ref().map_or(range.first.value, |l| l.1.value),
                    ) else {
                        continue;
                    };
                    let on_bed = |n: i64| (1..=i64::from(self.wales)).contains(&n);
                    if !on_bed(first) || !on_bed(last) || first > last {
                        continue; // reported by the static checks
                    }
                    for index in first as u32..=last as u32 {
                        let needle = Needle {
                            bed: range.bed,
                            index,
                        };
                        self.drop(needle, statement.span);
                    }
                }
            }
            _ => {}
        }
    }

    pub(super) fn event(&mut self, span: Span, kind: EventKind) {
        let closed = self.courses.interrupt();
        self.one_course(closed);
        self.diagram.events.push(Event {
            before_row: self.diagram.rows.len() as u32,
            span,
            kind,
        });
    }

    /// Moves every loop of `from` (a needle, or its slider) to the needle or slider across at
    /// the current racking (knitout convention: at rack R, fn faces b(n-R)).
    pub(super) fn transfer(&mut self, from: Needle, ends: Ends, span: Span) {
        if from.index < 1 || from.index > self.wales {
            return; // reported by the static checks
        }
        let n = i64::from(from.index);
        let target = match from.bed {
            Bed::Front => n - self.racking,
            Bed::Back => n + self.racking,
        };
        let to_bed = from.bed.opposite();
        let from_name = place_name(from, ends.from_slider);
        if target < 1 || target > i64::from(self.wales) {
            let s = if ends.to_slider { "s" } else { "" };
            let mut d = Diagnostic::error(
                "knit::xfer_off_bed",
                format!(
                    "transfer target {l}{s}{target} is off the bed: at rack {}, {from_name} faces \
                     {l}{s}{target}",
                    self.racking,
                    l = to_bed.letter(),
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
        if ends.to_slider
            && let Some((_, filled)) = self.sliders.get(&to)
        {
            let filled = *filled;
            let to_name = place_name(to, true);
            self.report(
                Diagnostic::error(
                    "knit::slider_occupied",
                    format!("transfer onto slider {to_name}, which already holds loops"),
                    span,
                )
                .with_label(format!("{to_name} is taken here"))
                .with_related(filled, format!("{to_name} was filled here"))
                .with_help(format!(
                    "give {to_name}'s loops back to a needle first (`xfer {to_name} -> {}`), or \
                     use another slider",
                    from.bed.name()
                )),
            );
            return;
        }
        let moved = if ends.from_slider {
            self.sliders.remove(&from).map(|(loops, _)| loops)
        } else {
            Some(std::mem::take(
                &mut self.stacks[from.bed as usize][from.index as usize - 1],
            ))
        }
        .unwrap_or_default();
        if moved.is_empty() {
            self.report(
                Diagnostic::warning(
                    "knit::xfer_empty",
                    format!("transfer from {from_name}, which holds no loops"),
                    span,
                )
                .with_label(format!("{from_name} is empty here"))
                .with_help("knit a loop on it first, or leave it out of the transfer"),
            );
        }
        let loops = moved.len() as u32;
        if ends.to_slider {
            if !moved.is_empty() {
                self.sliders.insert(to, (moved, span));
            }
        } else {
            let stack = &mut self.stacks[to.bed as usize][to.index as usize - 1];
            if stack.is_empty() {
                *stack = moved;
            } else {
                stack.extend(moved);
            }
        }
        self.event(
            span,
            EventKind::Transfer {
                from,
                to,
                loops,
                racking: self.racking as i32,
                from_slider: ends.from_slider,
                to_slider: ends.to_slider,
            },
        );
    }

    /// Takes every loop off `needle`: they are held by nothing, and no later loop on the
    /// needle knits them off.
    pub(super) fn drop(&mut self, needle: Needle, span: Span) {
        let dropped =
            std::mem::take(&mut self.stacks[needle.bed as usize][needle.index as usize - 1]);
        for &id in &dropped {
            let l = &mut self.diagram.loops[id as usize];
            l.held = needle;
            l.dropped = true;
        }
        if dropped.is_empty() {
            self.report(
                Diagnostic::warning(
                    "knit::drop_empty",
                    format!("drop of {needle}, which holds no loops"),
                    span,
                )
                .with_label(format!("{needle} is empty here"))
                .with_help("leave it out of the drop"),
            );
        }
        let loops = dropped.len() as u32;
        self.event(span, EventKind::Drop { needle, loops });
    }

    /// `cable A over B`: both groups to the other bed, then each back, racked onto the
    /// other's needles. The group listed over is moved last so it lies on top.
    pub(super) fn cable(
        &mut self,
        first: &NeedleRange,
        over: bool,
        second: &NeedleRange,
        span: Span,
    ) {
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
            || first.slider
            || second.slider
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
            self.transfer(Needle { bed, index }, Ends::NEEDLES, span);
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
                self.transfer(Needle { bed: other, index }, Ends::NEEDLES, span);
            }
        }
        self.racking = 0;
        self.event(span, EventKind::Rack(0));
    }

    pub(super) fn row(&mut self, row: &ast::RowStmt, span: Span) {
        if let Some((&slider, &(_, filled))) = self.sliders.iter().next() {
            let name = place_name(slider, true);
            let count = self.sliders.len();
            let others = match count {
                1 => String::new(),
                n => format!(
                    " (and {} other slider{})",
                    n - 1,
                    if n == 2 { "" } else { "s" }
                ),
            };
            self.report(
                Diagnostic::error(
                    "knit::slider_held",
                    format!("row knitted while slider {name}{others} holds loops"),
                    span,
                )
                .with_label("the carriage knits while loops are on sliders")
                .with_related(filled, format!("put on {name} here"))
                .with_help(format!(
                    "give the loops back to a needle before the row (`xfer {name} -> {}`): \
                     sliders hold loops between transfers, never during a row",
                    slider.bed.opposite().name()
                )),
            );
        }
        // A racked row says its racking: the machine racks for it and back (docs/language.md).
        if self.racking != 0 && row.rack.is_none() {
            let mut d = Diagnostic::error(
                "knit::row_racked",
                format!(
                    "row at racking {}; rows are knitted at racking 0",
                    self.racking
                ),
                span,
            )
            .with_label("knitted while racked")
            .with_help(format!(
                "add `rack 0` before the row, or knit it at this racking: `row {} at rack {} …`",
                row.yarn.name, self.racking
            ));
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
        self.bring_in(yarn as u32, direction, span);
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
            rack: row.rack.as_ref().map(|r| r.value),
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
                    dropped: false,
                    knitted_off_by: NOT_KNITTED_OFF,
                });
            }
        }
        self.after_row(yarn as u32);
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
    pub(super) fn one_course(&mut self, group: Option<std::ops::Range<usize>>) {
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

    pub(super) fn finish(mut self, diagnostics: &mut Vec<Diagnostic>) -> Option<Diagram> {
        let closed = self.courses.interrupt();
        self.one_course(closed);
        // One error per statement that filled sliders never emptied.
        let mut left: Vec<(Span, Vec<String>, Bed)> = Vec::new();
        for (slider, (_, filled)) in std::mem::take(&mut self.sliders) {
            let name = place_name(slider, true);
            match left.iter_mut().find(|(span, ..)| *span == filled) {
                Some((_, names, _)) => names.push(name),
                None => left.push((filled, vec![name], slider.bed)),
            }
        }
        for (filled, names, bed) in left {
            let (plural, first) = (if names.len() == 1 { "" } else { "s" }, &names[0]);
            self.report(
                Diagnostic::error(
                    "knit::slider_left",
                    format!(
                        "loops left on slider{plural} {} when the knitting ends",
                        names.join(", ")
                    ),
                    filled,
                )
                .with_label(format!("put on slider{plural} here and never given back"))
                .with_help(format!(
                    "give them back to the needles (`xfer {first} -> {}`): a diagram ends with \
                     its loops on needles",
                    bed.opposite().name()
                )),
            );
        }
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
            if l.kind == StitchKind::Tuck && l.knitted_off_by().is_none() && !l.dropped {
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

/// Whether a transfer's source and target are sliders rather than needles.
#[derive(Clone, Copy)]
pub(super) struct Ends {
    pub(super) from_slider: bool,
    pub(super) to_slider: bool,
}

impl Ends {
    const NEEDLES: Ends = Ends {
        from_slider: false,
        to_slider: false,
    };
}

/// Writes a chart's ops into one bed's units. A chart of the wrong length (already reported)
/// fills what it can and stops at the end of the bed, however large its motif count.
pub(super) fn expand_chart(chart: &Chart, units: &mut [Op]) {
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
