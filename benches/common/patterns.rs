//! Generated patterns shared by the benches, so that every figure in docs/performance.md about
//! "the 100 × 100 tuck pattern" is about the same fabric.

use knitc::model::Model;

/// A single-bed tuck pattern of about `wales × rows × 7/8` masses: plain rows alternating with
/// rows tucking every fourth needle, in two yarns.
pub fn tuck_pattern(wales: usize, rows: usize) -> Model {
    rows_pattern(wales, rows, "KKKT")
}

/// #22's 100 × 100 pattern as its text describes it: every fourth needle tucked every fourth
/// row, the rows in two yarns by turns (three plain rows, then a tucking one; `rows` a multiple
/// of 4, one plain row to close). Only the relax and peers benches time it.
#[allow(dead_code)]
pub fn tuck_every_fourth_row(wales: usize, rows: usize) -> Model {
    let text = format!(
        "wales {wales}\nyarn a\nyarn b\nrepeat {} {{\n  row a front \"K\" * {wales}\n  row b front \"K\" * {wales}\n  row a front \"K\" * {wales}\n  row b front \"KKKT\" * {}\n}}\nrow a front \"K\" * {wales}\n",
        rows / 4,
        wales / 4
    );
    built(&text)
}

/// Plain rows alternating with rows repeating `row` (wales a multiple of its length), in two
/// yarns: `"KT"` is the refolding pattern of docs/performance.md, whose Verlet passes by saddles
/// and creeps for thousands of steps.
pub fn rows_pattern(wales: usize, rows: usize, row: &str) -> Model {
    let text = format!(
        "wales {wales}\nyarn a\nyarn b\nrepeat {} {{\n  row a front \"K\" * {wales}\n  row b front \"{row}\" * {}\n}}\nrow a front \"K\" * {wales}\n",
        rows / 2,
        wales / row.len()
    );
    built(&text)
}

fn built(text: &str) -> Model {
    let diagram = knitc::compile("bench.knit", text.as_bytes())
        .diagram
        .expect("the bench pattern is valid");
    knitc::model::build(&diagram)
        .model
        .expect("the bench pattern builds")
}
