//! The `.knit` file an imported program becomes: gating and needle numbering, yarns, rows,
//! transfers and courses.

use std::collections::HashSet;

use super::machine::{Carrier, Pass, PassOp, Reader, Step, Stitch};
use super::parse::is_identifier;
use crate::diagnostics::{Diagnostic, Span, has_errors};
use crate::diagram::courses::machine_courses;
use crate::diagram::directives::{CarrierOp, Carriers, DEFAULT_CARRIERS};
use crate::diagram::{Bed, Direction, Gating, MAX_STITCHES, MAX_WALES, Op, knittable_racking};
use crate::knitout::colors::{hex_color, named_color};
use crate::knitout::knit_text::{self, Item, KnitFile, YarnDecl};
use crate::knitout::{NeedleMap, facing, racking_text};

/// How the program's needles and rackings become the diagram's.
pub(super) struct Layout {
    pub(super) gating: Gating,
    pub(super) map: NeedleMap,
    pub(super) wales: u32,
}

/// Decides gating and numbering and writes the `.knit` file, or reports why it cannot.
pub(super) fn build(reader: &Reader, diagnostics: &mut Vec<Diagnostic>) -> Option<String> {
    let every_pass: Vec<&Pass> = reader
        .steps
        .iter()
        .filter_map(|step| match step {
            Step::Pass(pass) => Some(pass),
            _ => None,
        })
        .collect();
    let passes: Vec<&Pass> = every_pass.iter().copied().filter(|p| p.is_row()).collect();
    if !passes.iter().any(|p| p.stitches().next().is_some()) {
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
    let yarns = yarns(reader, &every_pass);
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
        machine: machine_lines(reader, &yarns),
        body,
    };
    Some(knit_text::write(&file))
}

/// The machine header statements, with `carriers N` raised to the highest carrier a yarn is
/// on when the machine's carriers (`;;Carriers:`, else ten or one per yarn) stop short of it.
fn machine_lines(reader: &Reader, yarns: &[usize]) -> Vec<String> {
    let mut lines = reader.machine.lines.clone();
    let given = lines.iter().position(|l| l.starts_with("carriers "));
    let count = given
        .and_then(|i| lines[i]["carriers ".len()..].parse::<u32>().ok())
        .unwrap_or((yarns.len() as u32).max(DEFAULT_CARRIERS));
    let highest = yarns
        .iter()
        .filter_map(|&c| reader.carriers[c].name.parse::<u32>().ok())
        .max()
        .unwrap_or(0);
    if highest > count {
        let line = format!("carriers {highest}");
        match given {
            Some(i) => lines[i] = line,
            None => lines.push(line),
        }
    }
    lines
}

/// `N`, `N+2` or `N-1`: a wale as knitout needle N plus an offset.
pub(super) fn offset_text(offset: i64) -> String {
    match offset {
        0 => "N".to_owned(),
        o if o > 0 => format!("N+{o}"),
        o => format!("N{o}"),
    }
}

/// Gating from the racking the beds are knitted at, the back-bed offset that puts the back
/// needles into their rib slots, and the shift that makes the leftmost needle wale 1.
pub(super) fn layout(
    reader: &Reader,
    passes: &[&Pass],
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<Layout> {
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
        if in_gating(gating, back_offset, r) || knittable_racking(r - back_offset as f64) {
            continue;
        }
        let message = format!(
            "knitting on both beds at racking {} cannot be represented",
            racking_text(r)
        );
        let diagram_racking = racking_text(r - back_offset as f64);
        let mut d = Diagnostic::error("knitout::racked_knitting", message, pass.span())
            .with_label(format!("a row at racking {diagram_racking} of the diagram"));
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
                    "a row is knitted at a whole racking or a quarter pitch right of one; \
                     this program's rib gating, from its knitting at racking {}, puts this \
                     pass at {diagram_racking}: two all-needle rackings a diagram cannot mix",
                    racking_text(first.racking),
                )),
            None => d.with_help(
                "a row is knitted at a whole racking or at the quarter-pitch all-needle racking \
                 beside it (such as 0.25 or -0.75)",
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
                for op in &pass.ops {
                    include(op.needle.bed, op.needle.number, op.span);
                }
            }
            Step::Xfer {
                from,
                racking,
                span,
                ..
            } => {
                include(from.bed, from.number, *span);
                let to = facing(from.bed, from.number, *racking);
                include(from.bed.opposite(), to, *span);
            }
            Step::Drop { needle, span } | Step::Kick { needle, span, .. } => {
                include(needle.bed, needle.number, *span)
            }
            Step::Carrier { .. } | Step::Pause(_) | Step::Extension(_) => {}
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

/// Whether a both-bed pass at knitout racking `r` is a plain row of the gating: interlock at
/// rack 0; rib at its all-needle racking and at the whole rackings `floor(R)` and
/// `floor(R)+1` beside it, where every back needle stands between the same two front needles
/// or level with one of them (the carriage meets them in column order).
fn in_gating(gating: Gating, back_offset: i64, r: f64) -> bool {
    match gating {
        Gating::Interlock => r == 0.0,
        Gating::Rib if r.fract() != 0.0 => r.floor() as i64 == back_offset,
        Gating::Rib => (0..=1).contains(&(r as i64 - back_offset)),
    }
}

/// The `at rack R` of a pass: none for a pass on one bed (the other bed's offset changes
/// nothing for it) or a plain row of the gating; otherwise its racking in the diagram's
/// terms (knitout's less the back needles' offset), where its yarn meets the needles.
fn row_rack(layout: &Layout, pass: &Pass) -> Option<f64> {
    let offset = layout.map.back_offset;
    (pass.both_beds() && !in_gating(layout.gating, offset, pass.racking))
        .then_some(pass.racking - offset as f64)
}

/// The carriers that become yarns, in the machine's carrier order: those that knit and those
/// a `;knitc yarn` comment declares.
pub(super) fn yarns(reader: &Reader, passes: &[&Pass]) -> Vec<usize> {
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
/// `cN` for carrier N and a palette colour; `carrier N` when the yarn's carrier is not its
/// place among the yarns.
pub(super) fn yarn_decls(carriers: &[Carrier], yarns: &[usize]) -> Vec<YarnDecl> {
    let mut taken: HashSet<String> = yarns
        .iter()
        .filter_map(|&c| carriers[c].meta.as_ref().map(|m| m.name.clone()))
        .collect();
    let mut decls = Vec::new();
    for (place, &c) in yarns.iter().enumerate() {
        let record = &carriers[c];
        let carrier = record
            .name
            .parse::<u32>()
            .ok()
            .filter(|&n| n != place as u32 + 1);
        let note = match &record.description {
            Some(description) => format!("carrier {}: {description}", record.name),
            None => format!("carrier {}", record.name),
        };
        if let Some(meta) = &record.meta {
            decls.push(YarnDecl {
                name: meta.name.clone(),
                color: meta.color,
                radius: meta.radius,
                carrier,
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
            carrier,
            note,
        });
    }
    decls
}

/// The body: rows, transfers, drops and the racks they need, misses, carrier operations,
/// stitch numbers, pauses and extensions, with `;knitc course` groups as courses. The drops
/// after the last stitch and transfer are the take-off, which the export writes for every
/// needle still holding loops: a diagram ends with its loops on the needles.
pub(super) fn body(reader: &Reader, layout: &Layout, yarns: &[usize]) -> Vec<Item> {
    let map = layout.map;
    let w = layout.wales as usize;
    let mut flat: Vec<(Item, Option<u32>)> = Vec::new();
    let mut racking = 0i64;
    let mut stitch: Option<u32> = None;
    let last_work = reader.steps.iter().rposition(|step| match step {
        Step::Pass(pass) => pass.is_row(),
        Step::Xfer { .. } => true,
        _ => false,
    });
    let yarn_of = |carrier: usize| yarns.iter().position(|&c| c == carrier);
    let needle = |op: &PassOp| {
        (
            op.needle.bed,
            map.wale(op.needle.bed, op.needle.number) as u32,
        )
    };
    let miss = |pass: &Pass, ops: &[PassOp]| Item::Miss {
        kick: false,
        yarn: yarn_of(pass.carrier).unwrap_or(0),
        direction: pass.direction,
        needles: ops.iter().map(needle).collect(),
    };
    for (index, step) in reader.steps.iter().enumerate() {
        let take_off = last_work.is_none_or(|last| index > last);
        match step {
            Step::Pass(pass) => {
                if !pass.is_row() {
                    flat.push((miss(pass, &pass.ops), None));
                    continue;
                }
                // A row of floats (knitc's own) has no misses of its own to keep.
                let ends = pass.ops.len().saturating_sub(1);
                let first = pass.ops.iter().position(|op| op.stitch != Stitch::Miss);
                let last = pass.ops.iter().rposition(|op| op.stitch != Stitch::Miss);
                let (first, last) = (first.unwrap_or(0), last.unwrap_or(ends));
                // A racked row racks for itself and leaves the transfers' racking as it was.
                let rack = row_rack(layout, pass);
                if racking != 0 && rack.is_none() {
                    racking = 0;
                    flat.push((Item::Rack(0), None));
                }
                if pass.stitch.is_some() && pass.stitch != stitch {
                    stitch = pass.stitch;
                    flat.push((Item::Stitch(stitch.unwrap_or(0)), None));
                }
                if first > 0 {
                    flat.push((miss(pass, &pass.ops[..first]), None));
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
                let row = Item::Row {
                    yarn: yarn_of(pass.carrier).unwrap_or(0),
                    direction: pass.direction,
                    front,
                    back,
                    rack,
                };
                flat.push((row, pass.course));
                if last + 1 < pass.ops.len() {
                    flat.push((miss(pass, &pass.ops[last + 1..]), None));
                }
            }
            Step::Xfer {
                from,
                racking: r,
                to_slider,
                ..
            } => {
                let needed = map.diagram_racking(*r as f64);
                if needed != racking {
                    racking = needed;
                    flat.push((Item::Rack(needed), None));
                }
                let wale = map.wale(from.bed, from.number) as u32;
                let ends = (from.slider, *to_slider);
                match flat.last_mut() {
                    Some((
                        Item::Xfer {
                            from: bed,
                            wales,
                            from_slider,
                            to_slider,
                        },
                        _,
                    )) if *bed == from.bed && (*from_slider, *to_slider) == ends => {
                        wales.push(wale)
                    }
                    _ => flat.push((
                        Item::Xfer {
                            from: from.bed,
                            wales: vec![wale],
                            from_slider: from.slider,
                            to_slider: *to_slider,
                        },
                        None,
                    )),
                }
            }
            Step::Drop { .. } if take_off => {}
            Step::Drop { needle, .. } => {
                let wale = map.wale(needle.bed, needle.number) as u32;
                match flat.last_mut() {
                    Some((Item::Drop { bed, wales }, _)) if *bed == needle.bed => wales.push(wale),
                    _ => flat.push((
                        Item::Drop {
                            bed: needle.bed,
                            wales: vec![wale],
                        },
                        None,
                    )),
                }
            }
            Step::Carrier { op, carriers } => {
                // A carrier that never knits or misses is not a yarn: its operations say
                // nothing of the fabric.
                let yarns: Vec<usize> = carriers.iter().filter_map(|&c| yarn_of(c)).collect();
                if !yarns.is_empty() {
                    flat.push((Item::Carrier { op: *op, yarns }, None));
                }
            }
            Step::Kick {
                carrier,
                direction,
                needle,
                ..
            } => {
                let Some(yarn) = yarn_of(*carrier) else {
                    continue;
                };
                let at = (needle.bed, map.wale(needle.bed, needle.number) as u32);
                match flat.last_mut() {
                    Some((
                        Item::Miss {
                            kick: true,
                            yarn: y,
                            direction: d,
                            needles,
                        },
                        _,
                    )) if *y == yarn && d == direction => needles.push(at),
                    _ => flat.push((
                        Item::Miss {
                            kick: true,
                            yarn,
                            direction: *direction,
                            needles: vec![at],
                        },
                        None,
                    )),
                }
            }
            Step::Pause(message) => flat.push((Item::Pause(message.clone()), None)),
            Step::Extension(line) => flat.push((Item::Knitout(line.clone()), None)),
        }
    }
    // Transfers at the very end leave the machine racked as the program left it.
    let ends_with_xfer = last_work.is_some_and(|i| matches!(reader.steps[i], Step::Xfer { .. }));
    if ends_with_xfer && reader.racking.fract() == 0.0 {
        let last = map.diagram_racking(reader.racking);
        if last != racking && last.unsigned_abs() < layout.wales as u64 {
            let at = flat
                .iter()
                .rposition(|(item, _)| matches!(item, Item::Xfer { .. }))
                .map_or(flat.len(), |i| i + 1);
            flat.insert(at, (Item::Rack(last), None));
        }
    }
    elide_carriers(&mut flat, yarns.len());
    group_courses(flat, w)
}

/// Leaves out the carrier operations that the export writes on its own (docs/knitout.md,
/// "Carriers"): `inhook` just before a yarn's leftward row with `releasehook` just after it,
/// `in` just before a rightward row, and at the end the `outhook` or `out` of the carriers
/// still in (the export takes them all out), each of one carrier. What is left, and every
/// operation on several carriers, stands where the source had it.
fn elide_carriers(flat: &mut Vec<(Item, Option<u32>)>, yarns: usize) {
    let carrier = |item: &Item| match item {
        Item::Carrier { op, yarns } if yarns.len() == 1 => Some((*op, yarns[0])),
        _ => None,
    };
    let closes = |item: &Item| {
        matches!(
            item,
            Item::Carrier {
                op: CarrierOp::Out | CarrierOp::Outhook,
                ..
            }
        )
    };
    let mut elided = vec![false; flat.len()];
    let mut i = 0;
    while i < flat.len() {
        let Some((op, yarn)) = carrier(&flat[i].0) else {
            i += 1;
            continue;
        };
        // The row after it, past stitch numbers (the export writes those after bringing in).
        let mut r = i + 1;
        while matches!(flat.get(r), Some((Item::Stitch(_), _))) {
            r += 1;
        }
        let row = match flat.get(r) {
            Some((
                Item::Row {
                    yarn: y, direction, ..
                },
                _,
            )) if *y == yarn => Some(*direction),
            _ => None,
        };
        let released = flat.get(r + 1).and_then(|(item, _)| carrier(item))
            == Some((CarrierOp::Releasehook, yarn));
        match (op, row) {
            (CarrierOp::In, Some(Direction::Right)) => elided[i] = true,
            (CarrierOp::Inhook, Some(Direction::Left)) if released => {
                elided[i] = true;
                elided[r + 1] = true;
            }
            _ => {}
        }
        i += 1;
    }
    // The carriers' state before the closing run of `out`s and `outhook`s.
    let closing = flat
        .iter()
        .rposition(|(item, _)| !closes(item))
        .map_or(0, |i| i + 1);
    let mut carriers = Carriers::new(yarns);
    for (item, _) in &flat[..closing] {
        match item {
            Item::Row {
                yarn, direction, ..
            } => {
                carriers.bring_in(*yarn as u32, *direction);
                carriers.after_row(*yarn as u32);
            }
            Item::Miss {
                yarn, direction, ..
            } => {
                carriers.bring_in(*yarn as u32, *direction);
            }
            Item::Carrier { op, yarns } => {
                let yarns: Vec<u32> = yarns.iter().map(|&y| y as u32).collect();
                let _ = carriers.apply(*op, &yarns);
            }
            _ => {}
        }
    }
    let outs: Vec<Option<(u32, CarrierOp)>> = flat[closing..]
        .iter()
        .map(|(item, _)| carrier(item).map(|(op, yarn)| (yarn as u32, op)))
        .collect();
    // The export takes out every carrier still in, so one the source left in goes out too.
    let closing_ops = carriers.take_out();
    if outs
        .iter()
        .all(|out| out.is_some_and(|out| closing_ops.contains(&out)))
    {
        elided[closing..].fill(true);
    }
    let mut keep = elided.into_iter().map(|e| !e);
    flat.retain(|_| keep.next().unwrap_or(true));
}

/// Rows tagged with one course, and what stands between them, become a `course { }` block; so
/// do untagged rows that a machine knits into one course (the diagram's rule, which `knitc
/// check` warns of in a hand-written file).
pub(super) fn group_courses(flat: Vec<(Item, Option<u32>)>, wales: usize) -> Vec<Item> {
    // Directives (carrier operations, misses, stitch numbers, pauses, extensions) do not end
    // a course, as in the lowering: the rule sees the other items only.
    let seen: Vec<usize> = (0..flat.len())
        .filter(|&i| !is_directive(&flat[i].0))
        .collect();
    let untagged = seen.iter().map(|&i| match &flat[i] {
        (Item::Row { front, back, .. }, None) => Some((front.as_slice(), back.as_slice())),
        _ => None,
    });
    let groups = machine_courses(untagged, wales)
        .into_iter()
        .map(|g| seen[g.start]..seen[g.end - 1] + 1);
    let mut machine = groups.peekable();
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

fn is_directive(item: &Item) -> bool {
    matches!(
        item,
        Item::Stitch(_)
            | Item::Pause(_)
            | Item::Carrier { .. }
            | Item::Miss { .. }
            | Item::Knitout(_)
    )
}
