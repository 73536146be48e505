//! Lowering: header checks, static checks of every statement, then the machine run.

mod check;
mod directives;
mod header;
mod machine;
mod racked;

use super::courses;
use super::*;
use crate::diagnostics::{Diagnostic, has_errors};
use crate::syntax::ast;
use check::{Checker, check_size};
use header::Header;
use machine::Machine;

/// Most needle pairs a bed may have.
pub const MAX_WALES: u32 = 1_000_000;
/// Most stitches (`wales × rows` after expanding repeats) a diagram may have.
pub const MAX_STITCHES: u128 = 200_000_000;
/// Most single-needle transfers and racks after expanding repeats.
pub const MAX_TRANSFERS: u128 = 50_000_000;
/// Floats longer than this many needles get a warning: long floats snag.
pub const LONG_FLOAT_NEEDLES: u32 = 10;
/// Diagnostics reported before the rest are left out.
const MAX_DIAGNOSTICS: usize = 200;

const DEFAULT_COLORS: [[u8; 3]; 8] = [
    [0xc8, 0xa9, 0x6e],
    [0x3b, 0x5b, 0x92],
    [0xb8, 0x3a, 0x3a],
    [0x4e, 0x8a, 0x4e],
    [0x8e, 0x5a, 0x9b],
    [0xd9, 0x8c, 0x2b],
    [0x2f, 0x8f, 0x8f],
    [0x55, 0x55, 0x55],
];

/// The result of lowering: a diagram when the file has no errors, and every diagnostic.
#[derive(Debug)]
pub struct Lowered {
    pub diagram: Option<Diagram>,
    pub diagnostics: Vec<Diagnostic>,
}

/// Lowers a parsed file. `default_name` (the file stem) names a pattern without `pattern`.
pub fn lower(file: &ast::File, default_name: &str) -> Lowered {
    let mut diagnostics = Vec::new();
    let header = Header::collect(file, &mut diagnostics);
    let setup = directives::machine_header(&file.statements, &header, &mut diagnostics);
    let mut checker = Checker {
        header: &header,
        diagnostics: &mut diagnostics,
    };
    let cost = checker.check_body(&file.statements);
    let within_limits = header
        .wales
        .is_some_and(|wales| check_size(&file.statements, &header, wales, cost, &mut diagnostics));
    // The machine runs even after static errors (it skips what they make meaningless), so
    // that errors only the run can find (racking, transfer targets) are reported too.
    let diagram = match header.wales {
        Some(wales) if within_limits => {
            let places = courses::row_places(&file.statements);
            let mut machine = Machine::new(&header, wales, default_name, places);
            machine.diagram.machine = setup;
            machine.reserve(cost);
            machine.run(&file.statements);
            machine.finish(&mut diagnostics)
        }
        _ => None,
    };
    diagnostics.truncate(MAX_DIAGNOSTICS);
    let diagram = diagram.filter(|_| !has_errors(&diagnostics));
    Lowered {
        diagram,
        diagnostics,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostics::Severity;

    fn lowered(text: &str) -> Lowered {
        let (tree, diagnostics) = crate::syntax::parse(text);
        assert!(diagnostics.is_empty(), "{diagnostics:#?}");
        lower(&tree, "test")
    }

    fn diagram(text: &str) -> Diagram {
        let result = lowered(text);
        assert!(
            !has_errors(&result.diagnostics),
            "{:#?}",
            result.diagnostics
        );
        result.diagram.expect("no diagram")
    }

    fn codes(text: &str) -> Vec<&'static str> {
        lowered(text).diagnostics.iter().map(|d| d.code).collect()
    }

    fn f(index: u32) -> Needle {
        Needle {
            bed: Bed::Front,
            index,
        }
    }

    fn b(index: u32) -> Needle {
        Needle {
            bed: Bed::Back,
            index,
        }
    }

    #[test]
    fn a_knit_knits_off_what_the_needle_held() {
        let d = diagram("wales 2\nyarn a\nrow a front \"KK\"\nrow a front \"KK\"\n");
        assert_eq!(d.loops.len(), 4);
        let first = d.loop_at(0, f(1)).unwrap();
        let second = d.loop_at(1, f(1)).unwrap();
        assert_eq!(d.loops[first as usize].knitted_off_by(), Some(second));
        assert_eq!(d.loops[second as usize].knitted_off_by(), None);
        assert_eq!(d.loops[first as usize].held, f(1));
    }

    #[test]
    fn a_drop_takes_the_loops_off_and_the_next_knit_starts_anew() {
        let text = "wales 3\nyarn a\nrow a front \"KTK\"\nxfer f3 -> back\ndrop f2 b3\n\
                    row a front \"KKK\"\n";
        let d = diagram(text);
        let loop_on = |row, needle| &d.loops[d.loop_at(row, needle).unwrap() as usize];
        for (needle, held) in [(f(2), f(2)), (f(3), b(3))] {
            let l = loop_on(0, needle);
            assert!(l.dropped && l.knitted_off_by().is_none(), "{l:?}");
            assert_eq!(l.held, held);
        }
        let kept = loop_on(0, f(1));
        assert!(!kept.dropped);
        assert_eq!(kept.knitted_off_by(), d.loop_at(1, f(1)));
        let drops: Vec<(Needle, u32)> = d
            .events
            .iter()
            .filter_map(|e| match e.kind {
                EventKind::Drop { needle, loops } => Some((needle, loops)),
                _ => None,
            })
            .collect();
        assert_eq!(drops, [(f(2), 1), (b(3), 1)]);
        // A dropped tuck is not one never knitted off.
        assert_eq!(codes(text), Vec::<&str>::new());
    }

    #[test]
    fn a_drop_of_an_empty_needle_warns_and_one_off_the_bed_is_an_error() {
        let text = "wales 2\nyarn a\nrow a front \"K-\"\ndrop f2\n";
        assert_eq!(codes(text), ["knit::drop_empty"]);
        let text = "wales 2\nyarn a\nrow a front \"KK\"\ndrop f1..f3\n";
        assert_eq!(codes(text), ["knit::needle_off_bed"]);
    }

    /// The transfers of a diagram as `from>to` with sliders spelled `bs3`.
    fn moves(d: &Diagram) -> Vec<String> {
        d.events
            .iter()
            .filter_map(|e| match e.kind {
                EventKind::Transfer {
                    from,
                    to,
                    from_slider,
                    to_slider,
                    ..
                } => Some(format!(
                    "{}>{}",
                    place_name(from, from_slider),
                    place_name(to, to_slider)
                )),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn a_slider_holds_loops_apart_from_its_needle_and_gives_them_back() {
        // The icord shift of the public programs: f3's loop goes to the back slider while b3
        // holds its own loop, and comes back one needle left.
        let text = "wales 4\nyarn a\nrow a front \"KKKK\" back \"KKKK\"\n\
                    xfer f3 -> back slider\nrack -1\nxfer bs3 -> front\nrack 0\n\
                    row a front \"KKKK\" back \"KKKK\"\n";
        let d = diagram(text);
        assert_eq!(moves(&d), ["f3>bs3", "bs3>f2"]);
        let loop_on = |row, needle| d.loops[d.loop_at(row, needle).unwrap() as usize];
        let moved = loop_on(0, f(3));
        assert_eq!(moved.held, f(2));
        assert_eq!(moved.knitted_off_by(), d.loop_at(1, f(2)));
        // b3's loop stayed on b3, untouched by the slider's.
        assert_eq!(loop_on(0, b(3)).knitted_off_by(), d.loop_at(1, b(3)));
        // f2 knits off its own loop and the one that came back onto it.
        assert_eq!(loop_on(0, f(2)).knitted_off_by(), d.loop_at(1, f(2)));
        assert_eq!(codes(text), Vec::<&str>::new());
    }

    #[test]
    fn a_slider_cannot_be_filled_twice_nor_held_through_a_row_nor_left_at_the_end() {
        let head = "wales 3\nyarn a\nrow a front \"KKK\"\n";
        let occupied = format!("{head}xfer f2 -> back slider\nrack 1\nxfer f3 -> back slider\n");
        assert_eq!(
            codes(&occupied),
            ["knit::slider_occupied", "knit::slider_left"]
        );
        let held =
            format!("{head}xfer f2 -> back slider\nrow a front \"K-K\"\nxfer bs2 -> front\n");
        let result = lowered(&held);
        assert_eq!(codes(&held), ["knit::slider_held"]);
        let d = &result.diagnostics[0];
        assert_eq!(d.related.len(), 1, "points at the transfer that filled it");
        assert!(
            d.help.as_deref().unwrap().contains("xfer bs2 -> front"),
            "{d:?}"
        );
        let left = format!("{head}xfer f1..f2 -> back slider\n");
        let result = lowered(&left);
        assert_eq!(codes(&left), ["knit::slider_left"]);
        assert!(
            result.diagnostics[0].message.contains("bs1, bs2"),
            "{:?}",
            result.diagnostics
        );
        // An empty slider gives nothing back, with the empty-transfer warning.
        assert_eq!(
            codes(&format!("{head}xfer bs2 -> front\n")),
            ["knit::xfer_empty"]
        );
    }

    #[test]
    fn sliders_only_take_and_give_back_loops() {
        let head = "wales 3\nyarn a\nrow a front \"KKK\"\nxfer f2 -> back slider\n";
        for (statement, code) in [
            ("xfer bs2 -> front slider", "knit::slider_to_slider"),
            ("xfer bs2 -> back", "knit::xfer_same_bed"),
            ("drop bs2", "knit::slider_use"),
            ("cable bs1 over bs2", "knit::slider_use"),
            ("xfer bs2..b3 -> front", "knit::needle_range"),
            ("xfer bs4 -> front", "knit::needle_off_bed"),
        ] {
            let text = format!("{head}{statement}\nxfer bs2 -> front\n");
            let (tree, syntax) = crate::syntax::parse(&text);
            let mut found: Vec<&str> = syntax.iter().map(|d| d.code).collect();
            found.extend(lower(&tree, "test").diagnostics.iter().map(|d| d.code));
            assert!(found.contains(&code), "{statement}: {found:?}");
            assert!(
                found.iter().all(|c| *c == code || *c == "knit::slider_use"),
                "{statement}: {found:?}"
            );
        }
        // The slider's number is located with its letters.
        let text = format!("{head}xfer bs9 -> front\nxfer bs2 -> front\n");
        let d = &lowered(&text).diagnostics[0];
        assert_eq!(&text[d.span.start as usize..d.span.end as usize], "bs9");
    }

    #[test]
    fn a_tuck_is_tied_to_the_next_loop_on_its_needle() {
        let d = diagram(
            "wales 3\nyarn a\nrow a front \"KKK\"\nrow a front \"KTK\"\nrow a front \"K-K\"\nrow a front \"KKK\"\n",
        );
        let tuck = d.loop_at(1, f(2)).unwrap();
        assert_eq!(d.loops[tuck as usize].kind, StitchKind::Tuck);
        // Row 3 floats past needle 2, so the tuck waits for row 4.
        let knit_off = d.loop_at(3, f(2)).unwrap();
        assert_eq!(d.loops[tuck as usize].knitted_off_by(), Some(knit_off));
        // The loop under the tuck is knitted off by the same loop: a stack of two.
        let under = d.loop_at(0, f(2)).unwrap();
        assert_eq!(d.loops[under as usize].knitted_off_by(), Some(knit_off));
        assert_eq!(d.loop_at(2, f(2)), None, "a float forms nothing");
    }

    #[test]
    fn a_tuck_never_knitted_off_is_a_warning() {
        let result = lowered("wales 2\nyarn a\nrow a front \"KK\"\nrow a front \"KT\"\n");
        assert_eq!(result.diagnostics.len(), 1);
        assert_eq!(result.diagnostics[0].severity, Severity::Warning);
        assert_eq!(result.diagnostics[0].code, "knit::tuck_never_knitted_off");
        assert!(result.diagram.is_some());
    }

    #[test]
    fn racking_follows_knitout_front_n_faces_back_n_minus_r() {
        let d = diagram(
            "wales 5\nyarn a\nrow a front \"KKKKK\"\nrack 2\nxfer f3 -> back\nrack -1\nxfer f4 -> back\nrack 0\n",
        );
        let transfers: Vec<(Needle, Needle)> = d
            .events
            .iter()
            .filter_map(|e| match e.kind {
                EventKind::Transfer { from, to, .. } => Some((from, to)),
                EventKind::Rack(_) | EventKind::Drop { .. } => None,
            })
            .collect();
        assert_eq!(transfers, [(f(3), b(1)), (f(4), b(5))]);
        // Back to front: bN goes to f(N+R).
        let d =
            diagram("wales 5\nyarn a\nrow a back \"KKKKK\"\nrack 2\nxfer b1 -> front\nrack 0\n");
        assert!(matches!(
            d.events[1].kind,
            EventKind::Transfer { from, to, .. } if from == b(1) && to == f(3)
        ));
    }

    #[test]
    fn transferred_loops_stack_and_are_knitted_off_together() {
        let d = diagram(
            "wales 3\nyarn a\nrow a front \"KKK\"\nrow a back \"KKK\"\nxfer f2 -> back\nrow a back \"KKK\"\n",
        );
        let front_loop = d
            .loop_at(1, f(2))
            .unwrap_or_else(|| d.loop_at(0, f(2)).unwrap());
        let back_loop = d.loop_at(1, b(2)).unwrap();
        let knit_off = d.loop_at(2, b(2)).unwrap();
        assert_eq!(
            d.loops[front_loop as usize].knitted_off_by(),
            Some(knit_off)
        );
        assert_eq!(d.loops[front_loop as usize].held, b(2));
        assert_eq!(d.loops[back_loop as usize].knitted_off_by(), Some(knit_off));
        assert!(matches!(
            d.events[0].kind,
            EventKind::Transfer { loops: 1, .. }
        ));
    }

    #[test]
    fn a_racked_transfer_moves_the_loop_to_another_wale() {
        let d = diagram(
            "wales 4\nyarn a\nrow a front \"KKKK\"\nxfer f2 -> back\nrack 1\nxfer b2 -> front\nrack 0\nrow a front \"KKKK\"\n",
        );
        let moved = d.loop_at(0, f(2)).unwrap();
        let knit_off = d.loop_at(1, f(3)).unwrap();
        assert_eq!(d.loops[moved as usize].knitted_off_by(), Some(knit_off));
        assert_eq!(d.loops[moved as usize].held, f(3));
        assert_eq!(d.loops[moved as usize].formed, f(2));
    }

    #[test]
    fn the_cable_macro_crosses_two_groups() {
        let d = diagram(
            "wales 6\nyarn a\nrow a front \"KKKKKK\"\ncable f2..f3 over f4..f5\nrow a front \"KKKKKK\"\n",
        );
        for (from, to) in [(2, 4), (3, 5), (4, 2), (5, 3)] {
            let l = d.loop_at(0, f(from)).unwrap();
            assert_eq!(d.loops[l as usize].held, f(to), "loop from f{from}");
        }
        // The group written first is moved last, so it lies on top.
        let last_transfer = d
            .events
            .iter()
            .rev()
            .find_map(|e| match e.kind {
                EventKind::Transfer { from, .. } => Some(from),
                EventKind::Rack(_) | EventKind::Drop { .. } => None,
            })
            .unwrap();
        assert_eq!(last_transfer, b(3));
    }

    #[test]
    fn rows_of_a_course_block_share_one_course() {
        let d = diagram(
            "wales 2\nyarn a\nyarn b\nrow a front \"KK\"\ncourse {\n row a front \"K-\"\n row b front \"-K\"\n}\nrepeat 2 { course { row a front \"KK\" row b back \"KK\" } }\n",
        );
        let courses: Vec<u32> = d.rows.iter().map(|r| r.course).collect();
        assert_eq!(courses, [0, 1, 1, 2, 2, 3, 3]);
        assert_eq!(d.courses, 4);
    }

    #[test]
    fn directions_alternate_per_yarn_unless_given() {
        let d = diagram(
            "wales 1\nyarn a\nyarn b\nrow a front \"K\"\nrow b front \"K\"\nrow a front \"K\"\nrow b <- front \"K\"\nrow b front \"K\"\n",
        );
        let dirs: Vec<Direction> = d.rows.iter().map(|r| r.direction).collect();
        use Direction::*;
        assert_eq!(dirs, [Right, Right, Left, Left, Right]);
    }

    #[test]
    fn a_row_while_racked_names_the_rack() {
        let result = lowered("wales 4\nyarn a\nrack 1\nrow a front \"KKKK\"\n");
        let d = &result.diagnostics[0];
        assert_eq!(d.code, "knit::row_racked");
        assert_eq!(d.related.len(), 1);
        assert!(result.diagram.is_none());
    }

    #[test]
    fn errors_inside_a_repeat_are_reported_once() {
        let result =
            lowered("wales 4\nyarn a\nrepeat 50 {\n rack 1\n row a front \"KKKK\"\n rack 0\n}\n");
        assert_eq!(result.diagnostics.len(), 1);
    }

    #[test]
    fn static_and_run_errors_are_reported_together() {
        let found = codes(
            "wales 4\nyarn a\nrow b front \"KKKK\"\nrow a front \"KKK\"\nrack 3\nxfer f1 -> back\nrack 0\n",
        );
        assert_eq!(
            found,
            [
                "knit::unknown_yarn",
                "knit::chart_length",
                "knit::xfer_off_bed"
            ]
        );
    }

    #[test]
    fn limits_are_checked_before_anything_is_allocated() {
        let found = codes(
            "wales 1000\nyarn a\nrepeat 1000000000 { repeat 1000000000 { row a front \"K\" * 1000 } }\n",
        );
        assert_eq!(found, ["knit::limit"]);
    }

    #[test]
    fn header_after_knitting_is_an_error_but_still_applied() {
        let found = codes("yarn a\nrow a front \"KK\"\nwales 2\n");
        assert_eq!(found, ["knit::header_after_body"]);
    }

    #[test]
    fn loops_are_stored_in_column_order() {
        let d = diagram("gating rib\nwales 3\nyarn a\nrow a front \"K-K\" back \"-KK\"\n");
        let columns: Vec<u32> = d.loops.iter().map(Loop::column).collect();
        assert_eq!(columns, [1, 4, 5, 6]);
        assert_eq!(d.gating, Gating::Rib);
    }
}
