//! Where a unit of the grid is written in the source: the `row` statement of a diagram row,
//! the chart of the bed in it, and the one symbol of a motif that produced the needle's op.

use crate::diagnostics::Span;
use crate::diagram::{Bed, Diagram};
use crate::syntax::ast::{Chart, ChartTerm, File, RowStmt, Statement, StatementKind};
use crate::syntax::rewrite::RepeatCopy;

/// The symbol of one unit in the source.
#[derive(Clone, Debug, PartialEq)]
pub struct Symbol {
    /// Byte offset of the symbol character.
    pub offset: usize,
    /// The whole chart of the bed (for highlighting).
    pub chart: Span,
    /// The `"..." * N` count of the term the symbol is in (1 without `*`).
    pub motif_times: i64,
    /// The motif term holding the symbol.
    pub term: ChartTerm,
    /// Which copy of the term's motif the unit is (0-based).
    pub term_copy: i64,
    /// `repeat` blocks around the row statement, outermost first, with the unit's copy.
    pub repeats: Vec<RepeatCopy>,
}

impl Symbol {
    /// How many units the one character stands for (motif count times the enclosing repeats).
    pub fn copies(&self) -> i64 {
        self.motif_times
            .saturating_mul(repeat_copies(&self.repeats))
    }
}

/// How many times the repeats run their bodies, together.
pub fn repeat_copies(repeats: &[RepeatCopy]) -> i64 {
    repeats.iter().fold(1, |n, r| n.saturating_mul(r.count))
}

/// What the grid can rewrite for a unit.
#[derive(Clone, Debug, PartialEq)]
pub enum Place {
    /// One character of a chart.
    Symbol(Symbol),
    /// The row names no chart for this bed (it is all float): a chart can be added at
    /// `insert_at`, the end of the row's last chart.
    NoChart {
        insert_at: usize,
        repeats: Vec<RepeatCopy>,
    },
}

impl Place {
    pub fn repeats(&self) -> &[RepeatCopy] {
        match self {
            Place::Symbol(symbol) => &symbol.repeats,
            Place::NoChart { repeats, .. } => repeats,
        }
    }
}

/// Finds where the unit (0-based diagram `row`, `bed`, 1-based `needle`) is written. `None`
/// when the tree does not match the diagram (a stale tree) or the motif has escapes.
pub fn locate(file: &File, diagram: &Diagram, row: usize, bed: Bed, needle: u32) -> Option<Place> {
    let span = diagram.rows.get(row)?.span;
    let mut repeats = Vec::new();
    let statement = find_row(&file.statements, span, &mut repeats)?;
    // Each run of the statement is one diagram row, inner repeats counting fastest.
    let mut run = diagram.rows[..row]
        .iter()
        .filter(|r| r.span == span)
        .count() as i64;
    for repeat in repeats.iter_mut().rev() {
        let count = repeat.count.max(1);
        repeat.copy = run % count;
        run /= count;
    }
    let Some((_, chart)) = statement.charts.iter().find(|(b, _)| b.bed == bed) else {
        let insert_at = statement.charts.last()?.1.span.end as usize;
        return Some(Place::NoChart { insert_at, repeats });
    };
    let (offset, term, term_copy) = symbol_offset(chart, needle)?;
    Some(Place::Symbol(Symbol {
        offset,
        chart: chart.span,
        motif_times: term.times.as_ref().map_or(Some(1), |t| t.value)?,
        term: term.clone(),
        term_copy,
        repeats,
    }))
}

/// The row statement with this span, and the repeats around it (their copy not yet known).
fn find_row<'a>(
    statements: &'a [Statement],
    span: Span,
    repeats: &mut Vec<RepeatCopy>,
) -> Option<&'a RowStmt> {
    for statement in statements {
        if statement.span.start > span.start || statement.span.end < span.end {
            continue;
        }
        match &statement.kind {
            StatementKind::Row(row) if statement.span == span => return Some(row),
            StatementKind::Course(block) => return find_row(&block.body, span, repeats),
            StatementKind::Repeat { block, .. } => {
                repeats.push(RepeatCopy::new(statement, 0)?);
                return find_row(&block.body, span, repeats);
            }
            _ => {}
        }
    }
    None
}

/// Byte offset of needle `needle`'s symbol in a chart, the term holding it, and which copy of
/// the term's motif it is.
fn symbol_offset(chart: &Chart, needle: u32) -> Option<(usize, &ChartTerm, i64)> {
    let mut index = u64::from(needle.checked_sub(1)?);
    for term in &chart.terms {
        let motif = &term.motif;
        if motif.escaped {
            return None;
        }
        let symbols = motif.value.chars().filter(|&c| c != ' ').count() as u64;
        let times = term.times.as_ref().map_or(Some(1), |t| t.value)?;
        let width = symbols.checked_mul(u64::try_from(times).ok()?)?;
        if index < width {
            let k = (index % symbols) as usize;
            let (at, _) = motif
                .value
                .char_indices()
                .filter(|&(_, c)| c != ' ')
                .nth(k)?;
            let copy = i64::try_from(index / symbols).ok()?;
            return Some((motif.content.start as usize + at, term, copy));
        }
        index -= width;
    }
    None
}

/// The unit whose symbol is at byte `offset` of the text (its first copy: the first diagram
/// row of the statement, the first repetition of the motif), if the offset is on a chart symbol.
pub fn unit_at(file: &File, diagram: &Diagram, offset: usize) -> Option<(usize, Bed, u32)> {
    let statement = statement_at(&file.statements, offset)?;
    let StatementKind::Row(row) = &statement.kind else {
        return None;
    };
    let (bed, chart) = row
        .charts
        .iter()
        .find(|(_, chart)| chart.span.range().contains(&offset))?;
    let mut needle = 1u64;
    for term in &chart.terms {
        let motif = &term.motif;
        let symbols = motif.value.chars().filter(|&c| c != ' ');
        if motif.content.range().contains(&offset) && !motif.escaped {
            let at = offset - motif.content.start as usize;
            let before = motif.value.get(..at)?.chars().filter(|&c| c != ' ').count();
            if motif.value[at..].starts_with(' ') {
                return None;
            }
            let index = diagram.rows.iter().position(|r| r.span == statement.span)?;
            return Some((index, bed.bed, u32::try_from(needle + before as u64).ok()?));
        }
        let times = term.times.as_ref().map_or(Some(1), |t| t.value)?;
        needle += symbols.count() as u64 * u64::try_from(times).ok()?;
    }
    None
}

/// The innermost statement whose span holds `offset`.
fn statement_at(statements: &[Statement], offset: usize) -> Option<&Statement> {
    let statement = statements
        .iter()
        .find(|s| s.span.range().contains(&offset))?;
    let inner = match &statement.kind {
        StatementKind::Course(block) | StatementKind::Repeat { block, .. } => {
            statement_at(&block.body, offset)
        }
        _ => None,
    };
    inner.or(Some(statement))
}

/// The chart text to add for a bed that had none: floats with `symbol` at `needle`, written
/// out for narrow beds and as motifs (`"-" * 9 + "K" + "-" * 14`) for wide ones.
pub fn new_chart(bed: Bed, wales: u32, needle: u32, symbol: char) -> String {
    let before = needle.saturating_sub(1);
    let after = wales.saturating_sub(needle);
    let chart = if wales <= 64 {
        let mut text: String = "-".repeat(before as usize);
        text.push(symbol);
        text.push_str(&"-".repeat(after as usize));
        format!("\"{text}\"")
    } else {
        let mut terms = Vec::new();
        if before > 0 {
            terms.push(format!("\"-\" * {before}"));
        }
        terms.push(format!("\"{symbol}\""));
        if after > 0 {
            terms.push(format!("\"-\" * {after}"));
        }
        terms.join(" + ")
    };
    format!(" {} {chart}", bed.name())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn place(text: &str, row: usize, bed: Bed, needle: u32) -> Option<Place> {
        let compiled = crate::compile("t.knit", text.as_bytes());
        let diagram = compiled.diagram.expect("valid");
        locate(&compiled.syntax, &diagram, row, bed, needle)
    }

    #[test]
    fn a_symbol_is_found_through_spaces_motifs_and_repeats() {
        let text =
            "wales 6\nyarn a\nrepeat 2 {\n  row a front \"K -\" * 2 + \"TK\" back \"KKKKKK\"\n}\n";
        let Some(Place::Symbol(symbol)) = place(text, 1, Bed::Front, 4) else {
            panic!("no symbol");
        };
        assert_eq!(&text[symbol.offset..=symbol.offset], "-");
        assert_eq!(symbol.offset, text.find("K -").unwrap() + 2);
        assert_eq!(symbol.motif_times, 2);
        assert_eq!(symbol.repeats.len(), 1);
        assert_eq!((symbol.repeats[0].copy, symbol.term_copy), (1, 1));
        assert_eq!(symbol.copies(), 4);
        let Some(Place::Symbol(symbol)) = place(text, 0, Bed::Front, 5) else {
            panic!("no symbol");
        };
        assert_eq!(symbol.offset, text.find("TK").unwrap());
        assert_eq!((symbol.repeats[0].copy, symbol.term_copy), (0, 0));
        assert_eq!(symbol.copies(), 2);
    }

    #[test]
    fn an_offset_on_a_symbol_names_its_first_unit() {
        let text =
            "wales 6\nyarn a\nrepeat 2 {\n  row a front \"K -\" * 2 + \"TK\" back \"KKKKKK\"\n}\n";
        let compiled = crate::compile("t.knit", text.as_bytes());
        let diagram = compiled.diagram.expect("valid");
        let tk = text.find("TK").unwrap();
        let dash = text.find("K -").unwrap() + 2;
        let unit = |offset| unit_at(&compiled.syntax, &diagram, offset);
        assert_eq!(unit(tk + 1), Some((0, Bed::Front, 6)));
        assert_eq!(unit(dash), Some((0, Bed::Front, 2)));
        assert_eq!(unit(dash - 1), None);
        assert_eq!(
            unit(text.find("KKKKKK").unwrap() + 2),
            Some((0, Bed::Back, 3))
        );
        assert_eq!(unit(text.find("repeat").unwrap()), None);
    }

    #[test]
    fn a_bed_without_a_chart_offers_one() {
        let text = "wales 3\nyarn a\ncourse { row a front \"KKK\" }\n";
        let Some(Place::NoChart { insert_at, repeats }) = place(text, 0, Bed::Back, 2) else {
            panic!("expected no chart");
        };
        assert_eq!(insert_at, text.find("\" }").unwrap() + 1);
        assert!(repeats.is_empty());
        assert_eq!(new_chart(Bed::Back, 3, 2, 'K'), " back \"-K-\"");
        assert_eq!(
            new_chart(Bed::Front, 100, 1, 'T'),
            " front \"T\" + \"-\" * 99"
        );
    }
}
