//! Writing an imported program as a readable `.knit` file: charts with motifs
//! (`"K-" * 12`), arrows only where the direction is not the default alternation, and
//! `repeat` blocks where consecutive statements repeat.

use std::collections::HashMap;
use std::fmt::Write as _;

use super::export::quoted;
use crate::diagram::directives::CarrierOp;
use crate::diagram::{Bed, Direction, Gating, Op};

/// A yarn declaration.
pub(super) struct YarnDecl {
    pub name: String,
    pub color: Option<[u8; 3]>,
    pub radius: Option<f64>,
    /// The knitout carrier, when it is not the yarn's place among the yarns.
    pub carrier: Option<u32>,
    /// Written as a comment after the declaration (where the yarn came from).
    pub note: String,
}

/// One statement of the body.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Item {
    Row {
        yarn: usize,
        direction: Direction,
        front: Vec<Op>,
        back: Vec<Op>,
        /// `at rack R` (diagram racking), for a both-bed pass at another racking.
        rack: Option<f64>,
    },
    /// Needles (wales) of one bed, in transfer order, each to the needle across; either end
    /// may be the needles' sliders.
    Xfer {
        from: Bed,
        wales: Vec<u32>,
        from_slider: bool,
        to_slider: bool,
    },
    Rack(i64),
    /// The needles of one bed whose loops are dropped.
    Drop {
        bed: Bed,
        wales: Vec<u32>,
    },
    Course(Vec<Item>),
    /// `stitch N`: the stitch number of the rows that follow.
    Stitch(u32),
    Pause(Option<String>),
    /// One operation on the carriers of these yarns (`inhook a b`).
    Carrier {
        op: CarrierOp,
        yarns: Vec<usize>,
    },
    /// The yarn's carrier moves past these needles (bed and wale), in this order (`kick`:
    /// knitout's `kick`).
    Miss {
        kick: bool,
        yarn: usize,
        direction: Direction,
        needles: Vec<(Bed, u32)>,
    },
    /// A knitout extension line.
    Knitout(String),
}

pub(super) struct KnitFile {
    pub comments: Vec<String>,
    pub pattern: Option<String>,
    pub gating: Gating,
    pub wales: u32,
    pub yarns: Vec<YarnDecl>,
    /// `set` statements as key and value text.
    pub params: Vec<(String, String)>,
    /// Machine header statements (`machine "Kniterate"`, `gauge 7`, …), as written.
    pub machine: Vec<String>,
    pub body: Vec<Item>,
}

/// Longest run of statements folded into a `repeat`: enough for a cable cross and its rows,
/// small enough that folding stays linear in practice.
const MAX_REPEAT_BODY: usize = 32;

pub(super) fn write(file: &KnitFile) -> String {
    let mut out = String::new();
    for comment in &file.comments {
        let _ = writeln!(out, "# {comment}");
    }
    if let Some(name) = &file.pattern {
        let _ = writeln!(out, "pattern {}", quoted(name));
    }
    if file.gating == Gating::Rib {
        let _ = writeln!(out, "gating rib");
    }
    let _ = writeln!(out, "wales {}", file.wales);
    for line in &file.machine {
        let _ = writeln!(out, "{line}");
    }
    for yarn in &file.yarns {
        let mut line = format!("yarn {}", yarn.name);
        if let Some([r, g, b]) = yarn.color {
            let _ = write!(line, " color \"#{r:02x}{g:02x}{b:02x}\"");
        }
        if let Some(radius) = yarn.radius {
            let _ = write!(line, " radius {radius:?}");
        }
        if let Some(carrier) = yarn.carrier {
            let _ = write!(line, " carrier {carrier}");
        }
        if !yarn.note.is_empty() {
            let _ = write!(line, "  # {}", yarn.note);
        }
        let _ = writeln!(out, "{line}");
    }
    for (key, value) in &file.params {
        let _ = writeln!(out, "set {key} = {value}");
    }
    out.push('\n');
    let mut defaults = vec![Direction::Right; file.yarns.len()];
    let rendered: Vec<Vec<String>> = file
        .body
        .iter()
        .map(|item| render(item, file, &mut defaults))
        .collect();
    let mut interner = Interner::default();
    let leaves: Vec<Node> = rendered
        .iter()
        .map(|lines| Node {
            id: interner.id(Key::Text(lines.join("\n"))),
            kind: NodeKind::Leaf(lines.clone()),
        })
        .collect();
    for node in fold(leaves, &mut interner) {
        emit(&node, 0, &mut out);
    }
    out
}

/// The lines of one statement. Arrows are decided on the flat sequence, so a `repeat` of
/// identical text expands back to the same rows.
fn render(item: &Item, file: &KnitFile, defaults: &mut [Direction]) -> Vec<String> {
    match item {
        Item::Row {
            yarn,
            direction,
            front,
            back,
            rack,
        } => {
            let mut line = format!("row {}", file.yarns[*yarn].name);
            if let Some(rack) = rack {
                let _ = write!(line, " at rack {}", super::racking_text(*rack));
            }
            if defaults[*yarn] != *direction {
                line.push_str(match direction {
                    Direction::Right => " ->",
                    Direction::Left => " <-",
                });
            }
            defaults[*yarn] = match direction {
                Direction::Right => Direction::Left,
                Direction::Left => Direction::Right,
            };
            let front_used = front.iter().any(|&op| op != Op::Float);
            let back_used = back.iter().any(|&op| op != Op::Float);
            if front_used || !back_used {
                let _ = write!(line, " front {}", chart(front));
            }
            if back_used {
                let _ = write!(line, " back {}", chart(back));
            }
            vec![line]
        }
        Item::Xfer {
            from,
            wales,
            from_slider,
            to_slider,
        } => {
            let needles = needle_list(*from, *from_slider, wales);
            let slider = if *to_slider { " slider" } else { "" };
            vec![format!(
                "xfer{needles} -> {}{slider}",
                from.opposite().name()
            )]
        }
        Item::Drop { bed, wales } => vec![format!("drop{}", needle_list(*bed, false, wales))],
        Item::Rack(r) => vec![format!("rack {r}")],
        Item::Stitch(n) => vec![format!("stitch {n}")],
        Item::Pause(None) => vec!["pause".to_owned()],
        Item::Pause(Some(message)) => vec![format!("pause {}", quoted(message))],
        Item::Carrier { op, yarns } => {
            let names: Vec<&str> = yarns.iter().map(|&y| file.yarns[y].name.as_str()).collect();
            vec![format!("{} {}", op.keyword(), names.join(" "))]
        }
        Item::Miss {
            kick,
            yarn,
            direction,
            needles,
        } => {
            let opcode = if *kick { "kick" } else { "miss" };
            let mut line = format!("{opcode} {}", file.yarns[*yarn].name);
            line.push_str(match direction {
                Direction::Right => " ->",
                Direction::Left => " <-",
            });
            for (bed, wale) in needles {
                let _ = write!(line, " {}{wale}", bed.letter());
            }
            vec![line]
        }
        Item::Knitout(text) => vec![format!("knitout {}", quoted(text))],
        Item::Course(items) => {
            let mut lines = vec!["course {".to_owned()];
            for inner in items {
                lines.extend(
                    render(inner, file, defaults)
                        .into_iter()
                        .map(|l| format!("  {l}")),
                );
            }
            lines.push("}".to_owned());
            lines
        }
    }
}

/// Needles of one bed as ` f1..f3 f5` (sliders ` fs1..fs3`): runs of neighbours as ranges.
fn needle_list(bed: Bed, sliders: bool, wales: &[u32]) -> String {
    let mut list = String::new();
    let letter = format!("{}{}", bed.letter(), if sliders { "s" } else { "" });
    let mut i = 0;
    while i < wales.len() {
        let mut j = i;
        while j + 1 < wales.len() && wales[j + 1] == wales[j] + 1 {
            j += 1;
        }
        if j == i {
            let _ = write!(list, " {letter}{}", wales[i]);
        } else {
            let _ = write!(list, " {letter}{}..{letter}{}", wales[i], wales[j]);
        }
        i = j + 1;
    }
    list
}

/// A chart as a string literal, as a motif times a count when it is one.
fn chart(ops: &[Op]) -> String {
    let symbols: String = ops.iter().map(|op| op.symbol()).collect();
    let n = symbols.len();
    let period = (1..=n / 2).filter(|p| n.is_multiple_of(*p)).find(|&p| {
        symbols
            .as_bytes()
            .chunks(p)
            .all(|c| c == &symbols.as_bytes()[..p])
    });
    match period {
        Some(p) => format!("\"{}\" * {}", &symbols[..p], n / p),
        None => format!("\"{symbols}\""),
    }
}

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum Key {
    Text(String),
    Repeat(u32, Vec<u32>),
}

#[derive(Default)]
struct Interner {
    ids: HashMap<Key, u32>,
}

impl Interner {
    fn id(&mut self, key: Key) -> u32 {
        let next = self.ids.len() as u32;
        *self.ids.entry(key).or_insert(next)
    }
}

#[derive(Clone, Debug)]
struct Node {
    /// Equal ids, equal text.
    id: u32,
    kind: NodeKind,
}

#[derive(Clone, Debug)]
enum NodeKind {
    Leaf(Vec<String>),
    Repeat(u32, Vec<Node>),
}

/// Folds runs of a repeated block into `repeat` nodes, shortest blocks first, so that a
/// repeated block may itself contain repeats (a cable cross followed by `repeat 6 { row }`).
fn fold(mut nodes: Vec<Node>, interner: &mut Interner) -> Vec<Node> {
    let mut length = 1;
    while length <= MAX_REPEAT_BODY && 2 * length <= nodes.len() {
        let mut i = 0;
        while i + 2 * length <= nodes.len() {
            let same = |a: usize, b: usize, nodes: &[Node]| {
                (0..length).all(|k| nodes[a + k].id == nodes[b + k].id)
            };
            let mut count = 1;
            while i + (count + 1) * length <= nodes.len() && same(i, i + count * length, &nodes) {
                count += 1;
            }
            if count > 1 {
                let body: Vec<Node> = nodes[i..i + length].to_vec();
                let key = Key::Repeat(count as u32, body.iter().map(|n| n.id).collect());
                let node = Node {
                    id: interner.id(key),
                    kind: NodeKind::Repeat(count as u32, body),
                };
                nodes.splice(i..i + count * length, [node]);
            }
            i += 1;
        }
        length += 1;
    }
    nodes
}

fn emit(node: &Node, depth: usize, out: &mut String) {
    let indent = "  ".repeat(depth);
    match &node.kind {
        NodeKind::Leaf(lines) => {
            for line in lines {
                let _ = writeln!(out, "{indent}{line}");
            }
        }
        NodeKind::Repeat(count, body) => {
            let _ = writeln!(out, "{indent}repeat {count} {{");
            for inner in body {
                emit(inner, depth + 1, out);
            }
            let _ = writeln!(out, "{indent}}}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ops(chart: &str) -> Vec<Op> {
        chart
            .chars()
            .map(|c| match c {
                'K' => Op::Knit,
                'T' => Op::Tuck,
                _ => Op::Float,
            })
            .collect()
    }

    fn row(direction: Direction, front: &str) -> Item {
        Item::Row {
            yarn: 0,
            direction,
            front: ops(front),
            back: ops(&"-".repeat(front.len())),
            rack: None,
        }
    }

    fn file(body: Vec<Item>) -> KnitFile {
        KnitFile {
            comments: vec!["made by a test".to_owned()],
            pattern: None,
            gating: Gating::Interlock,
            wales: 4,
            yarns: vec![YarnDecl {
                name: "a".to_owned(),
                color: None,
                radius: None,
                carrier: None,
                note: String::new(),
            }],
            params: Vec::new(),
            machine: Vec::new(),
            body,
        }
    }

    #[test]
    fn charts_are_written_as_motifs_when_they_repeat() {
        assert_eq!(chart(&ops("K-K-K-")), "\"K-\" * 3");
        assert_eq!(chart(&ops("KKKK")), "\"K\" * 4");
        assert_eq!(chart(&ops("KTK")), "\"KTK\"");
        assert_eq!(chart(&ops("K")), "\"K\"");
    }

    #[test]
    fn alternating_rows_fold_into_one_repeat_without_arrows() {
        let body = (0..6)
            .map(|i| {
                row(
                    if i % 2 == 0 {
                        Direction::Right
                    } else {
                        Direction::Left
                    },
                    "KKKK",
                )
            })
            .collect();
        let text = write(&file(body));
        assert!(
            text.ends_with("\nrepeat 6 {\n  row a front \"K\" * 4\n}\n"),
            "{text}"
        );
    }

    #[test]
    fn blocks_with_inner_repeats_fold_and_arrows_mark_broken_alternation() {
        let mut body = Vec::new();
        for _ in 0..3 {
            body.push(Item::Xfer {
                from: Bed::Front,
                wales: vec![2, 3, 4, 1],
                from_slider: false,
                to_slider: false,
            });
            body.push(Item::Rack(1));
            body.push(row(Direction::Left, "K-K-"));
            body.push(row(Direction::Left, "K-K-"));
            body.push(Item::Rack(0));
        }
        let text = write(&file(body));
        let expected = "repeat 3 {\n  xfer f2..f4 f1 -> back\n  rack 1\n  repeat 2 {\n    \
                        row a <- front \"K-\" * 2\n  }\n  rack 0\n}\n";
        assert!(text.ends_with(expected), "{text}");
        assert!(text.starts_with("# made by a test\nwales 4\nyarn a\n"));
    }

    #[test]
    fn courses_hold_their_rows_and_back_only_rows_name_one_bed() {
        let body = vec![Item::Course(vec![
            row(Direction::Right, "KKKK"),
            Item::Row {
                yarn: 0,
                direction: Direction::Left,
                front: ops("----"),
                back: ops("-T--"),
                rack: None,
            },
        ])];
        let text = write(&file(body));
        assert!(
            text.ends_with("course {\n  row a front \"K\" * 4\n  row a back \"-T--\"\n}\n"),
            "{text}"
        );
    }
}
