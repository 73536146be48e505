//! Diagram → knitout: every row one carriage pass, transfers and racks between them.

use std::fmt::Write as _;

use super::{NeedleMap, knitting_racking, racking_text};
use crate::diagram::directives::{Carriers, DEFAULT_CARRIERS};
use crate::diagram::{Bed, Diagram, Direction, DirectiveKind, EventKind, Needle, Op, Params};

/// The machine named in the header unless the file names one: a 15-gauge Shima Seiki
/// SWG091N2 with ten carriers is what knitout programs are most often written for, and what
/// knitout-interpreter simulates.
const MACHINE: &str = "SWG091N2";
const GAUGE: u32 = 15;
const POSITION: &str = "Keep";

/// Prefix of the comments that carry what knitout has no place for (pattern name, parameters,
/// exact yarn names and colours, courses); [`super::import`] reads them back.
pub(super) const META: &str = ";knitc ";

/// The knitout program for a diagram. Wale N is needle N on both beds; a yarn is its
/// `carrier` ([`crate::diagram::MachineSetup::carrier`]).
pub fn export(diagram: &Diagram) -> String {
    let mut out = String::new();
    header(diagram, &mut out);
    let mut writer = PassWriter {
        diagram,
        out,
        racking: 0.0,
        carriers: Carriers::new(diagram.yarns.len()),
        next_event: 0,
        next_directive: 0,
        stitches: diagram.machine.row_stitches(diagram.rows.len()),
        stitch: None,
    };
    for row in 0..diagram.rows.len() {
        writer.events(row);
        writer.row(row);
    }
    writer.events(diagram.rows.len());
    for (yarn, op) in writer.carriers.take_out() {
        let carrier = diagram.machine.carrier(yarn);
        let _ = writeln!(writer.out, "{} {carrier}", op.keyword());
    }
    let mut out = writer.out;
    take_off(diagram, &mut out);
    out
}

/// The take-off: every needle that still holds loops drops them, front bed then back, left
/// to right, so that the fabric leaves the machine as the program ends.
fn take_off(diagram: &Diagram, out: &mut String) {
    let mut held: Vec<Needle> = diagram
        .loops
        .iter()
        .filter(|l| l.knitted_off_by().is_none() && !l.dropped)
        .map(|l| l.held)
        .collect();
    held.sort();
    held.dedup();
    for needle in held {
        let _ = writeln!(out, "drop {}", knitout(needle));
    }
}

fn header(diagram: &Diagram, out: &mut String) {
    let setup = &diagram.machine;
    let _ = writeln!(out, ";!knitout-2");
    let machine = setup.machine.as_deref().unwrap_or(MACHINE);
    let _ = writeln!(out, ";;Machine: {machine}");
    let _ = writeln!(out, ";;Gauge: {}", setup.gauge.unwrap_or(GAUGE));
    if let Some(width) = setup.width {
        let _ = writeln!(out, ";;Width: {width}");
    }
    let position = setup.position.as_deref().unwrap_or(POSITION);
    let _ = writeln!(out, ";;Position: {position}");
    for (i, yarn) in diagram.yarns.iter().enumerate() {
        // knitout-interpreter reads this header as `COUNT-COUNT NAME`; knitc does not know the
        // yarn count, hence 0-0, and the name must be a plain identifier there.
        let plain: String = yarn
            .name
            .chars()
            .map(|c| if c == '-' { '_' } else { c })
            .collect();
        let carrier = setup.carrier(i as u32);
        let _ = writeln!(out, ";;Yarn-{carrier}: 0-0 {plain}");
    }
    let count = match setup.carriers {
        Some(n) => n as usize,
        None => diagram.yarns.len().max(DEFAULT_CARRIERS as usize),
    };
    let carriers = (1..=count)
        .map(|c| c.to_string())
        .collect::<Vec<_>>()
        .join(" ");
    let _ = writeln!(out, ";;Carriers: {carriers}");
    let _ = writeln!(out, "{META}pattern {}", quoted(&diagram.name));
    let _ = writeln!(out, "{META}wales {}", diagram.wales);
    for (i, yarn) in diagram.yarns.iter().enumerate() {
        let radius = yarn
            .radius
            .map_or(String::new(), |r| format!(" radius {r}"));
        let _ = writeln!(
            out,
            "{META}yarn {} {} color \"{}\"{radius}",
            setup.carrier(i as u32),
            yarn.name,
            yarn.color_hex()
        );
    }
    for (key, value) in changed_params(&diagram.params) {
        let _ = writeln!(out, "{META}set {key} = {value}");
    }
}

/// The parameters that differ from their defaults, as `set` would write them.
fn changed_params(params: &Params) -> Vec<(&'static str, String)> {
    let defaults = Params::default();
    let pairs = [
        ("wale_pitch", params.wale_pitch, defaults.wale_pitch),
        (
            "course_height",
            params.course_height,
            defaults.course_height,
        ),
        ("bed_gap", params.bed_gap, defaults.bed_gap),
        ("yarn_radius", params.yarn_radius, defaults.yarn_radius),
        ("k_yarn", params.k_yarn, defaults.k_yarn),
        ("k_wale", params.k_wale, defaults.k_wale),
        ("k_shear", params.k_shear, defaults.k_shear),
        ("mass", params.mass, defaults.mass),
        ("damping", params.damping, defaults.damping),
        ("dt", params.dt, defaults.dt),
        ("tolerance", params.tolerance, defaults.tolerance),
    ];
    let mut changed: Vec<(&'static str, String)> = pairs
        .into_iter()
        .filter(|(_, value, default)| value != default)
        .map(|(key, value, _)| (key, format!("{value:?}")))
        .collect();
    if params.max_steps != defaults.max_steps {
        changed.push(("max_steps", params.max_steps.to_string()));
    }
    changed
}

/// A string as a `.knit` string literal.
pub(super) fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('\\', "\\\\").replace('"', "\\\""))
}

struct PassWriter<'a> {
    diagram: &'a Diagram,
    out: String,
    /// The machine's racking.
    racking: f64,
    carriers: Carriers,
    /// The first event and directive not yet written.
    next_event: usize,
    next_directive: usize,
    /// Each row's stitch number, and the one last written.
    stitches: Vec<Option<u32>>,
    stitch: Option<u32>,
}

impl PassWriter<'_> {
    fn rack(&mut self, racking: f64) {
        if self.racking != racking {
            self.racking = racking;
            let _ = writeln!(self.out, "rack {}", racking_text(racking));
        }
    }

    /// The transfers, drops, racks and directives before a row, in diagram order.
    fn events(&mut self, row: usize) {
        let map = NeedleMap::IDENTITY;
        let diagram = self.diagram;
        let events = &diagram.events;
        while let Some(event) = events.get(self.next_event)
            && event.before_row as usize <= row
        {
            self.directives(row, self.next_event);
            self.next_event += 1;
            match event.kind {
                EventKind::Rack(r) => self.rack(map.knitout_racking(i64::from(r)) as f64),
                EventKind::Transfer {
                    from,
                    to,
                    racking,
                    from_slider,
                    to_slider,
                    ..
                } => {
                    self.rack(map.knitout_racking(i64::from(racking)) as f64);
                    let (from, to) = (holder(from, from_slider), holder(to, to_slider));
                    let _ = writeln!(self.out, "xfer {from} {to}");
                }
                EventKind::Drop { needle, .. } => {
                    let _ = writeln!(self.out, "drop {}", knitout(needle));
                }
            }
        }
        self.directives(row, usize::MAX);
    }

    /// The directives before `row` that stand before event `event`.
    fn directives(&mut self, row: usize, event: usize) {
        let diagram = self.diagram;
        let directives = &diagram.machine.directives;
        while let Some(directive) = directives.get(self.next_directive)
            && directive.before_row as usize <= row
            && directive.after_events as usize <= event
        {
            self.next_directive += 1;
            match &directive.kind {
                // Written before the first row knitted with it.
                DirectiveKind::Stitch(_) => {}
                DirectiveKind::Pause(None) => {
                    let _ = writeln!(self.out, "pause");
                }
                DirectiveKind::Pause(Some(message)) => {
                    let _ = writeln!(self.out, "pause {message}");
                }
                DirectiveKind::Knitout(line) => {
                    let _ = writeln!(self.out, "{line}");
                }
                DirectiveKind::Carrier { op, yarns } => {
                    // The lowering refused what the carriers cannot do.
                    let _ = self.carriers.apply(*op, yarns);
                    let carriers: Vec<String> = yarns
                        .iter()
                        .map(|&y| diagram.machine.carrier(y).to_string())
                        .collect();
                    let _ = writeln!(self.out, "{} {}", op.keyword(), carriers.join(" "));
                }
                DirectiveKind::Miss {
                    kick,
                    yarn,
                    direction,
                    needles,
                } => {
                    self.bring_in(*yarn, *direction);
                    let opcode = if *kick { "kick" } else { "miss" };
                    for needle in needles {
                        let (sign, carrier) = (sign(*direction), diagram.machine.carrier(*yarn));
                        let needle = knitout(*needle);
                        let _ = writeln!(self.out, "{opcode} {sign} {needle} {carrier}");
                    }
                }
            }
        }
    }

    /// Brings the carrier in for a pass when it is out.
    fn bring_in(&mut self, yarn: u32, direction: Direction) {
        if let Some(op) = self.carriers.bring_in(yarn, direction) {
            let carrier = self.diagram.machine.carrier(yarn);
            let _ = writeln!(self.out, "{} {carrier}", op.keyword());
        }
    }

    fn row(&mut self, r: usize) {
        let diagram = self.diagram;
        let row = &diagram.rows[r];
        let carrier = diagram.machine.carrier(row.yarn);
        let sign = sign(row.direction);
        let _ = writeln!(self.out, "{META}course {}", row.course);
        // A racked row racks for itself; the next row or transfer racks back.
        self.rack(row.rack.unwrap_or(knitting_racking(diagram.gating)));
        self.bring_in(row.yarn, row.direction);
        if self.stitches[r].is_some() && self.stitches[r] != self.stitch {
            self.stitch = self.stitches[r];
            let _ = writeln!(
                self.out,
                "x-stitch-number {}",
                self.stitches[r].unwrap_or(0)
            );
        }
        let stitches = stitches_in_pass_order(diagram, r);
        for (needle, op) in &stitches {
            let opcode = if *op == Op::Knit { "knit" } else { "tuck" };
            let _ = writeln!(self.out, "{opcode} {sign} {} {carrier}", knitout(*needle));
        }
        for needle in self.misses(r, &stitches) {
            let _ = writeln!(self.out, "miss {sign} {} {carrier}", knitout(needle));
        }
        if let Some(op) = self.carriers.after_row(row.yarn) {
            let _ = writeln!(self.out, "{} {carrier}", op.keyword());
        }
        // Back to the gating's racking after a racked row, unless the next row keeps it.
        let next = diagram.rows.get(r + 1).map(|n| n.rack);
        if row.rack.is_some() && next != Some(row.rack) {
            self.rack(knitting_racking(diagram.gating));
        }
    }

    /// A row of floats only carries its yarn across the whole bed. Any other carrier move is
    /// the file's `miss`: the machine takes a carrier to a pass's first needle by itself.
    fn misses(&self, r: usize, stitches: &[(Needle, Op)]) -> Vec<Needle> {
        let diagram = self.diagram;
        if !stitches.is_empty() {
            return Vec::new();
        }
        let ends = [1, diagram.wales].map(|index| Needle {
            bed: Bed::Front,
            index,
        });
        let mut ends = match diagram.rows[r].direction {
            Direction::Right => ends.to_vec(),
            Direction::Left => vec![ends[1], ends[0]],
        };
        ends.dedup();
        ends
    }
}

/// The loops and tucks of a row in the order the carriage meets them: the order its yarn
/// meets them rightward ([`Diagram::yarn_order`]: column order f1, b1, f2, b2, …, or a racked
/// row's order along the bed), reversed leftward. At rib racking column order is the needles'
/// order along the bed; at rack 0 a front needle and the back needle facing it stand together.
fn stitches_in_pass_order(diagram: &Diagram, r: usize) -> Vec<(Needle, Op)> {
    let mut stitches: Vec<(Needle, Op)> = diagram
        .yarn_order(r)
        .into_iter()
        .map(|id| {
            let needle = diagram.loops[id].formed;
            (needle, diagram.op(r, needle))
        })
        .collect();
    if diagram.rows[r].direction == Direction::Left {
        stitches.reverse();
    }
    stitches
}

fn sign(direction: Direction) -> char {
    match direction {
        Direction::Right => '+',
        Direction::Left => '-',
    }
}

/// A needle in knitout notation under the export numbering.
fn knitout(needle: Needle) -> String {
    let number = NeedleMap::IDENTITY.needle(needle.bed, i64::from(needle.index));
    format!("{}{number}", needle.bed.letter())
}

/// A transfer's end in knitout: the needle, or its slider (`bs3`), which stands with it.
fn holder(needle: Needle, slider: bool) -> String {
    if !slider {
        return knitout(needle);
    }
    let number = NeedleMap::IDENTITY.needle(needle.bed, i64::from(needle.index));
    format!("{}s{number}", needle.bed.letter())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn export_text(source: &str) -> String {
        let compiled = crate::compile("t.knit", source.as_bytes());
        export(&compiled.diagram.expect("test file compiles"))
    }

    fn body(program: &str) -> Vec<&str> {
        program.lines().filter(|l| !l.starts_with(';')).collect()
    }

    #[test]
    fn rows_are_passes_in_their_direction_and_carriers_come_and_go() {
        let program = export_text(
            "wales 3 yarn a\nrow a <- front \"KTK\"\nrow a front \"K-K\" back \"-K-\"\n",
        );
        assert!(program.starts_with(";!knitout-2\n;;Machine: SWG091N2\n;;Gauge: 15\n"));
        assert!(program.contains(";;Yarn-1: 0-0 a\n"));
        assert!(program.contains(";;Carriers: 1 2 3 4 5 6 7 8 9 10\n"));
        assert_eq!(
            body(&program),
            [
                "inhook 1",
                "knit - f3 1",
                "tuck - f2 1",
                "knit - f1 1",
                "releasehook 1",
                "knit + f1 1",
                "knit + b2 1",
                "knit + f3 1",
                "outhook 1",
                "drop f1",
                "drop f2",
                "drop f3",
                "drop b2",
            ]
        );
    }

    #[test]
    fn rib_knits_at_quarter_pitch_and_transfers_at_whole_racking() {
        let program = export_text(
            "gating rib wales 2 yarn a\nrow a front \"K-\" back \"-K\"\n\
             rack 1 xfer b1 -> front rack 0\nrow a front \"KK\"\n",
        );
        assert_eq!(
            body(&program),
            [
                "rack 0.25",
                "in 1",
                "knit + f1 1",
                "knit + b2 1",
                "rack 1",
                "xfer b1 f2",
                "rack 0",
                "rack 0.25",
                "knit - f2 1",
                "knit - f1 1",
                "out 1",
                "drop f1",
                "drop f2",
                "drop b2",
            ]
        );
    }

    #[test]
    fn only_a_row_of_floats_and_the_files_misses_move_a_carrier_without_stitching() {
        // A row of floats passes the whole bed; a row that ends short of where the next row of
        // its yarn starts writes no miss of its own (the machine carries the yarn there).
        let program = export_text(
            "wales 4 yarn a yarn b\nrow b front \"----\"\nrow a front \"KK--\"\n\
             row a front \"--KK\"\n",
        );
        assert_eq!(
            body(&program),
            [
                "in 2",
                "miss + f1 2",
                "miss + f4 2",
                "in 1",
                "knit + f1 1",
                "knit + f2 1",
                "knit - f4 1",
                "knit - f3 1",
                "out 1",
                "out 2",
                "drop f1",
                "drop f2",
                "drop f3",
                "drop f4",
            ]
        );
        let given = export_text(
            "wales 4 yarn a\nrow a front \"KK--\"\nmiss a -> f3..f4\nrow a front \"--KK\"\n",
        );
        let misses: Vec<&str> = body(&given)
            .into_iter()
            .filter(|l| l.starts_with("miss"))
            .collect();
        assert_eq!(misses, ["miss + f3 1", "miss + f4 1"]);
    }

    #[test]
    fn a_yarn_is_its_carrier() {
        let program = export_text(
            "wales 2 carriers 6 yarn a carrier 3 yarn b carrier 5\nrow a front \"KK\"\n\
             miss b <- f2\nrow b <- front \"KK\"\nout a\n",
        );
        assert!(
            program.contains(";;Yarn-3: 0-0 a\n;;Yarn-5: 0-0 b\n"),
            "{program}"
        );
        assert!(program.contains(";knitc yarn 3 a color"), "{program}");
        assert!(program.contains(";;Carriers: 1 2 3 4 5 6\n"), "{program}");
        assert_eq!(
            body(&program)[..9],
            [
                "in 3",
                "knit + f1 3",
                "knit + f2 3",
                "inhook 5",
                "miss - f2 5",
                "knit - f2 5",
                "knit - f1 5",
                "releasehook 5",
                "out 3",
            ]
        );
        assert_eq!(body(&program)[9], "outhook 5");
    }

    #[test]
    fn the_header_comments_carry_what_knitout_cannot() {
        let program = export_text(
            "pattern \"Say \\\"hi\\\"\" wales 1 yarn my-yarn color \"#102030\" radius 0.2\n\
             set bed_gap = 0.7 set max_steps = 10\nrow my-yarn front \"K\"\n",
        );
        assert!(program.contains(";;Yarn-1: 0-0 my_yarn\n"));
        assert!(program.contains(";knitc pattern \"Say \\\"hi\\\"\"\n"));
        assert!(program.contains(";knitc wales 1\n"));
        assert!(program.contains(";knitc yarn 1 my-yarn color \"#102030\" radius 0.2\n"));
        assert!(program.contains(";knitc set bed_gap = 0.7\n;knitc set max_steps = 10\n"));
        assert!(program.contains(";knitc course 0\n"));
    }

    #[test]
    fn the_machine_header_and_directives_are_written_where_they_stand() {
        let program = export_text(
            "wales 2 machine \"Kniterate\" gauge 7 position Right width 250 carriers 6\n\
             yarn a\nstitch 5\nrow a <- front \"KK\"\nstitch 3\nknitout \"x-speed-number 100\"\n\
             xfer f1 -> back\npause \"check\"\nrow a front \"-K\"\nmiss a -> f2\n\
             stitch 3\nrow a front \"KK\"\nouthook a\nrow a front \"KK\"\n",
        );
        assert!(program.starts_with(
            ";!knitout-2\n;;Machine: Kniterate\n;;Gauge: 7\n;;Width: 250\n;;Position: Right\n"
        ));
        assert!(program.contains(";;Carriers: 1 2 3 4 5 6\n"));
        assert_eq!(
            body(&program),
            [
                "inhook 1",
                "x-stitch-number 5",
                "knit - f2 1",
                "knit - f1 1",
                "releasehook 1",
                "x-speed-number 100",
                "xfer f1 b1",
                "pause check",
                // The stitch number is written before the first row knitted with it, once.
                "x-stitch-number 3",
                "knit + f2 1",
                "miss + f2 1",
                "knit - f2 1",
                "knit - f1 1",
                "outhook 1",
                // Out and in again: a rightward row brings it in without the hook.
                "in 1",
                "knit + f1 1",
                "knit + f2 1",
                "out 1",
                "drop f1",
                "drop f2",
                "drop b1",
            ]
        );
    }
}
