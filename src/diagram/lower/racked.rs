//! The static checks of a row knitted at its own racking (`row a at rack -2 …`,
//! docs/language.md §Racked rows).

use super::MAX_WALES;
use super::check::Checker;
use crate::diagnostics::Diagnostic;
use crate::diagram::knittable_racking;
use crate::syntax::ast::{self, NumberLit};

impl Checker<'_, '_> {
    /// A racking the machine can knit both beds at, within the bed; a warning where a plain
    /// row says the same (the gating's racking, or stitches on one bed only).
    pub(super) fn check_row_rack(&mut self, row: &ast::RowStmt, rack: &NumberLit) {
        let r = rack.value;
        if !knittable_racking(r) {
            let below = r.floor();
            self.diagnostics.push(
                Diagnostic::error(
                    "knit::row_rack_fraction",
                    format!("a row cannot be knitted at racking {r}"),
                    rack.span,
                )
                .with_label("not a knitting racking")
                .with_help(format!(
                    "a V-bed knits at whole rackings and at the quarter-pitch all-needle racking \
                     beside them: `at rack {below}` or `at rack {}`",
                    below + 0.25
                )),
            );
            return;
        }
        if r.abs() > f64::from(MAX_WALES) {
            self.diagnostics.push(
                Diagnostic::error(
                    "knit::row_rack_range",
                    format!("racking {r} is beyond the widest bed ({MAX_WALES} wales)"),
                    rack.span,
                )
                .with_label("racked too far")
                .with_help(format!("a row's racking R needs |R| ≤ {MAX_WALES}")),
            );
            return;
        }
        let gating = self.header.gating;
        if r == gating.row_racking() {
            self.diagnostics.push(
                Diagnostic::warning(
                    "knit::row_rack_plain",
                    format!(
                        "racking {r} is where {} gating knits every row",
                        gating.name()
                    ),
                    rack.span,
                )
                .with_label("a plain row")
                .with_help("leave out `at rack`: the row is the same without it"),
            );
            return;
        }
        let stitches_on = |bed| {
            row.charts.iter().any(|(b, chart)| {
                b.bed == bed
                    && chart
                        .terms
                        .iter()
                        .any(|t| t.motif.value.contains(['K', 'T']))
            })
        };
        if let Some(bed) = [ast::Bed::Front, ast::Bed::Back]
            .into_iter()
            .find(|&bed| !stitches_on(bed))
        {
            self.diagnostics.push(
                Diagnostic::warning(
                    "knit::row_rack_one_bed",
                    format!(
                        "a racked row that stitches nothing on the {} bed",
                        bed.name()
                    ),
                    rack.span,
                )
                .with_label("racking changes nothing here")
                .with_help(
                    "the racking only decides how the two beds' stitches interleave: leave out \
                     `at rack` (and `rack` around the row) for a row on one bed",
                ),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagram::{Bed, Needle, racked_position};

    #[test]
    fn the_back_bed_moves_by_the_racking_and_the_quarter_pitch_is_drawn_as_half() {
        let f = |index| Needle {
            bed: Bed::Front,
            index,
        };
        let b = |index| Needle {
            bed: Bed::Back,
            index,
        };
        assert_eq!(racked_position(f(8), -2.0), 7.0);
        assert_eq!(racked_position(b(9), -2.0), 6.0);
        assert_eq!(racked_position(b(3), 0.25), 2.5);
        assert_eq!(racked_position(b(3), -0.75), 1.5);
        assert_eq!(racked_position(b(3), 1.0), 3.0);
        for r in [0.0, 1.0, -2.0, 0.25, -0.75, 3.25] {
            assert!(knittable_racking(r), "{r}");
        }
        for r in [0.5, -0.5, 0.75, 0.1, f64::NAN] {
            assert!(!knittable_racking(r), "{r}");
        }
    }
}
