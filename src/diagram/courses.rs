//! Rows that a machine knits into one course (issue 27).
//!
//! Pattern courses decide the model (MODEL.md §2: y = h·course), and a row written outside a
//! `course { }` block is a course of its own. Interlock, a full cardigan, Milano's two one-bed
//! rows, jacquard colours and intarsia yarns are knitted in several rows that between them knit
//! each needle once: written row by row, every such row becomes a course, the loops of one bed
//! span two courses and the fabric cannot relax flat. The rule here finds those rows so that
//! `knitc check` can say so and `knitc import` can write them as one course. It never overrides
//! a course block: uneven density (a birdseye back knitted by three rows per course against
//! two on the front) is written with blocks and stays as written.
//!
//! The rule, greedy from the first row: a group of consecutive rows written outside course
//! blocks grows while the next row knits (`K`) at least one needle unit and none that the group
//! has already knitted. A row of a course block, a transfer or a rack, and a row that knits no
//! unit (tucks or floats only: it forms no loops of a course) end the group. Tucks do not count:
//! a cardigan's row knits one bed and tucks the other, and the next row knits those tucks off.
//! Only a group of two rows or more is one course written as several.

use std::collections::HashMap;
use std::ops::Range;

use super::{Op, Row};
use crate::diagnostics::{Diagnostic, Fix, Span};
use crate::syntax::ast::{Statement, StatementKind};

/// The diagnostic code of rows that form one course.
pub const ONE_COURSE: &str = "knit::one_course";

/// Finds the groups row by row, so the machine run needs no second pass over its rows.
pub struct CourseFinder {
    /// The units the open group has knitted, one bit each: front needles, then back needles.
    knitted: Vec<u64>,
    /// The units of the row being offered (kept to reuse its allocation).
    row: Vec<u64>,
    start: usize,
    last: usize,
    rows: usize,
}

impl CourseFinder {
    pub fn new(wales: usize) -> CourseFinder {
        let words = 2 * wales.div_ceil(64);
        CourseFinder {
            knitted: vec![0; words],
            row: vec![0; words],
            start: 0,
            last: 0,
            rows: 0,
        }
    }

    /// Offers row `index`, written outside a course block; returns the group it closes, if
    /// that group has two rows or more. Indices of one group must be consecutive.
    pub fn row(&mut self, index: usize, front: &[Op], back: &[Op]) -> Option<Range<usize>> {
        // Branch-free bits, 64 needles to a word: this runs on every row of the file.
        let (front_bits, back_bits) = self.row.split_at_mut(self.knitted.len() / 2);
        for (bits, ops) in [(front_bits, front), (back_bits, back)] {
            for (word, chunk) in bits.iter_mut().zip(ops.chunks(64)) {
                *word = chunk
                    .iter()
                    .enumerate()
                    .fold(0, |w, (i, &op)| w | (u64::from(op == Op::Knit) << i));
            }
        }
        if self.row.iter().all(|&w| w == 0) {
            return self.interrupt();
        }
        let again = self.knitted.iter().zip(&self.row).any(|(g, r)| g & r != 0);
        let closed = if again { self.interrupt() } else { None };
        if self.rows == 0 {
            self.start = index;
        }
        for (g, r) in self.knitted.iter_mut().zip(&self.row) {
            *g |= r;
        }
        self.last = index;
        self.rows += 1;
        closed
    }

    /// Something that ends the open group: a row of a course block, a transfer, a rack, the
    /// end of the file. Returns the group when it has two rows or more.
    pub fn interrupt(&mut self) -> Option<Range<usize>> {
        self.knitted.fill(0);
        let rows = std::mem::take(&mut self.rows);
        (rows >= 2).then_some(self.start..self.last + 1)
    }
}

/// The groups of rows that form one course, in a sequence of items: `Some((front, back))` is a
/// row written outside a course block, `None` anything else (a row whose course is given, a
/// transfer, a rack). The ranges are indices into the sequence.
pub fn machine_courses<'a>(
    items: impl IntoIterator<Item = Option<(&'a [Op], &'a [Op])>>,
    wales: usize,
) -> Vec<Range<usize>> {
    let mut finder = CourseFinder::new(wales);
    let mut groups = Vec::new();
    for (index, item) in items.into_iter().enumerate() {
        let closed = match item {
            Some((front, back)) => finder.row(index, front, back),
            None => finder.interrupt(),
        };
        groups.extend(closed);
    }
    groups.extend(finder.interrupt());
    groups
}

/// Where each `row` statement stands: which statement list (numbered as met) and its index
/// there. Rows of one group can be wrapped in a block when they are consecutive statements of
/// one list.
pub fn row_places(statements: &[Statement]) -> HashMap<Span, (u32, u32)> {
    fn walk(statements: &[Statement], lists: &mut u32, places: &mut HashMap<Span, (u32, u32)>) {
        let list = *lists;
        *lists += 1;
        for (index, statement) in statements.iter().enumerate() {
            match &statement.kind {
                StatementKind::Row(_) => {
                    places.insert(statement.span, (list, index as u32));
                }
                StatementKind::Course(block) | StatementKind::Repeat { block, .. } => {
                    walk(&block.body, lists, places)
                }
                _ => {}
            }
        }
    }
    let mut places = HashMap::new();
    walk(statements, &mut 0, &mut places);
    places
}

/// The span a group's warning points at: from its first row statement to its last.
pub fn group_span(rows: &[Row]) -> Span {
    rows.iter()
        .map(|r| r.span)
        .reduce(Span::join)
        .unwrap_or_default()
}

/// The warning for one group, with a fix when its rows are consecutive statements of one list
/// (not, say, the last row of a repeat's body and the first of its next pass).
pub fn warning(rows: &[Row], places: &HashMap<Span, (u32, u32)>) -> Diagnostic {
    let span = group_span(rows);
    let mut at = rows.iter().map(|r| places.get(&r.span).copied());
    let first = at.next().flatten();
    let wrappable = first.is_some_and(|(list, index)| {
        at.zip(1..)
            .all(|(place, k)| place == Some((list, index + k)))
    });
    let n = rows.len();
    let d = Diagnostic::warning(
        ONE_COURSE,
        format!("these {n} rows knit no needle twice: a machine knits them as one course, not {n}"),
        span,
    )
    .with_label(format!("one course, written as {n}"));
    if wrappable {
        d.with_help("wrap them in `course { … }` so that their loops share one height")
            .with_fix(Fix::WrapInCourse(span))
    } else {
        d.with_help(
            "write them as one `course { … }` block so that their loops share one height \
             (they are not side by side in one block, so they cannot simply be wrapped)",
        )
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

    /// Groups of rows given as `front/back` charts; `|` stands for a transfer or a block row.
    fn groups(rows: &[&str]) -> Vec<Range<usize>> {
        let charts: Vec<Option<(Vec<Op>, Vec<Op>)>> = rows
            .iter()
            .map(|r| {
                r.split_once('/')
                    .map(|(front, back)| (ops(front), ops(back)))
            })
            .collect();
        let wales = charts
            .iter()
            .flatten()
            .map(|c| c.0.len())
            .max()
            .unwrap_or(0);
        machine_courses(
            charts
                .iter()
                .map(|c| c.as_ref().map(|(f, b)| (f.as_slice(), b.as_slice()))),
            wales,
        )
    }

    #[test]
    fn interlock_and_cardigan_rows_pair_up() {
        let interlock = ["K-K-/-K-K", "-K-K/K-K-"];
        assert_eq!(groups(&interlock.repeat(3)), [0..2, 2..4, 4..6]);
        let cardigan = ["KKKK/TTTT", "TTTT/KKKK"];
        assert_eq!(groups(&cardigan.repeat(2)), [0..2, 2..4]);
    }

    #[test]
    fn jacquard_colours_and_intarsia_yarns_form_one_course() {
        // Three colours, each knitting its part of the face and every third back needle.
        let jacquard = ["KK----/K--K--", "--KK--/-K--K-", "----KK/--K--K"];
        assert_eq!(groups(&jacquard.repeat(2)), [0..3, 3..6]);
        let intarsia = ["KKK---/------", "---KKK/------"];
        assert_eq!(groups(&intarsia.repeat(2)), [0..2, 2..4]);
    }

    #[test]
    fn rows_that_knit_a_needle_again_are_courses_of_their_own() {
        let jersey = ["KKKK/----"; 4];
        assert!(groups(&jersey).is_empty());
        let rib = ["K-K-/-K-K"; 4];
        assert!(groups(&rib).is_empty());
        let tuck_mesh = ["KKKT/----", "KKKT/----", "KKKK/----", "KTKK/----"];
        assert!(groups(&tuck_mesh).is_empty());
        // Half milano: the front-only row knits the front needles the full row knitted.
        let half_milano = ["KKKK/KKKK", "KKKK/----"];
        assert!(groups(&half_milano.repeat(3)).is_empty());
    }

    #[test]
    fn milano_pairs_its_one_bed_rows_after_the_full_row() {
        let milano = ["KKKK/KKKK", "KKKK/----", "----/KKKK"];
        assert_eq!(groups(&milano.repeat(2)), [1..3, 4..6]);
    }

    #[test]
    fn transfers_block_rows_and_rows_without_loops_end_a_group() {
        assert!(groups(&["K-K-/-K-K", "|", "-K-K/K-K-"]).is_empty());
        assert!(groups(&["K-K-/-K-K", "T-T-/----", "-K-K/K-K-"]).is_empty());
        assert_eq!(
            groups(&["K-K-/-K-K", "-K-K/K-K-", "|", "K-K-/-K-K", "-K-K/K-K-"]),
            [0..2, 3..5]
        );
    }

    /// The `knit::one_course` warnings of a file: the text each points at, and its fix.
    fn warnings(text: &str) -> Vec<(String, Option<String>)> {
        let compiled = crate::compile("t.knit", text.as_bytes());
        assert!(compiled.diagram.is_some(), "{:#?}", compiled.diagnostics);
        compiled
            .diagnostics
            .iter()
            .filter(|d| d.code == ONE_COURSE)
            .map(|d| {
                let fixed = d.fix.and_then(|fix| fix.edit(text)).map(|(range, with)| {
                    let mut out = text.to_owned();
                    out.replace_range(range, &with);
                    out
                });
                (text[d.span.range()].to_owned(), fixed)
            })
            .collect()
    }

    const HEAD: &str = "wales 4\nyarn a\nyarn b\n";

    #[test]
    fn a_row_by_row_interlock_warns_once_and_its_fix_checks_clean() {
        let text = format!(
            "{HEAD}repeat 10 {{\n  row a front \"K-\" * 2 back \"-K\" * 2\n  row a front \"-K\" * 2 back \"K-\" * 2\n}}\n"
        );
        let found = warnings(&text);
        assert_eq!(found.len(), 1, "{found:#?}");
        let (at, fixed) = &found[0];
        assert!(
            at.starts_with("row a front \"K-\"") && at.ends_with("back \"K-\" * 2"),
            "{at}"
        );
        let fixed = fixed.as_ref().expect("a fix");
        assert!(
            fixed.contains("repeat 10 {\n  course {\n    row a front \"K-\""),
            "{fixed}"
        );
        let compiled = crate::compile("t.knit", fixed.as_bytes());
        assert!(
            compiled.diagnostics.is_empty(),
            "{fixed}\n{:#?}",
            compiled.diagnostics
        );
        assert_eq!(compiled.diagram.unwrap().courses, 10);
    }

    #[test]
    fn a_cardigan_and_two_jacquard_colours_warn() {
        let cardigan = format!(
            "{HEAD}row a front \"KKKK\" back \"TTTT\"\nrow a front \"TTTT\" back \"KKKK\"\n"
        );
        assert_eq!(warnings(&cardigan).len(), 1);
        let jacquard = format!(
            "{HEAD}row a front \"KK--\" back \"K-K-\"\nrow b front \"--KK\" back \"-K-K\"\n"
        );
        assert_eq!(warnings(&jacquard).len(), 1);
    }

    #[test]
    fn courses_written_out_and_rows_that_knit_a_needle_again_do_not_warn() {
        for body in [
            "course { row a front \"K-K-\" back \"-K-K\" row a front \"-K-K\" back \"K-K-\" }",
            "repeat 3 { row a front \"KKKK\" }",
            "row a front \"KKKK\"\nrow a front \"KTKT\"\nrow a front \"KKKK\"",
            "repeat 2 { row a front \"KKKK\" back \"KKKK\" row a front \"KKKK\" }",
            "row a front \"K-K-\" back \"-K-K\"\nxfer f1 -> back\nrow a front \"-K-K\" back \"K-K-\"",
        ] {
            assert!(warnings(&format!("{HEAD}{body}\n")).is_empty(), "{body}");
        }
    }

    #[test]
    fn rows_on_one_line_are_wrapped_in_place() {
        let text =
            format!("{HEAD}row a front \"K-K-\" row b front \"-K-K\"  row a front \"KKKK\"\n");
        let found = warnings(&text);
        let fixed = found[0].1.as_ref().unwrap();
        assert!(
            fixed.ends_with(
                "course { row a front \"K-K-\" row b front \"-K-K\" }  row a front \"KKKK\"\n"
            ),
            "{fixed}"
        );
    }

    #[test]
    fn a_group_across_a_repeat_boundary_warns_without_a_fix() {
        // The last row of one pass and the first of the next: not side by side in the text.
        let text = format!(
            "{HEAD}row a front \"K-K-\"\nrepeat 2 {{\n  row a front \"-K-K\"\n  row a front \"K-K-\" back \"KKKK\"\n}}\n"
        );
        let found = warnings(&text);
        assert!(found.iter().any(|(_, fix)| fix.is_none()), "{found:#?}");
    }
}
