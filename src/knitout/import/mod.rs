//! knitout → `.knit`: runs the program on a model of the machine (carriers, the inserting
//! hook, racking, loops per needle), groups its stitches into carriage passes, and writes
//! every pass that carries yarn as a row and every transfer as an `xfer`. What a diagram
//! cannot say is an error at the line that says it.

use crate::diagnostics::{Diagnostic, has_errors};

mod machine;
mod parse;
mod write;

use machine::Reader;

/// Diagnostics kept per file, as for `.knit` files.
const MAX_DIAGNOSTICS: usize = 200;

/// Needle numbers beyond this are refused, so that needle and racking arithmetic stays far
/// from overflow; the wale limit refuses wide programs long before.
const MAX_NEEDLE_NUMBER: u64 = 1 << 40;

/// Reads a knitout program. Returns the `.knit` source when the program can be represented
/// (warnings may come with it), and every problem found.
pub fn import(text: &str) -> (Option<String>, Vec<Diagnostic>) {
    let mut reader = Reader::default();
    let mut offset = 0;
    for (index, raw) in text.split('\n').enumerate() {
        let start = offset;
        offset += raw.len() + 1;
        let line = raw.strip_suffix('\r').unwrap_or(raw);
        reader.line(index, line, start);
    }
    reader.end_pass();
    reader.sliders_left();
    let mut diagnostics = std::mem::take(&mut reader.diagnostics);
    let source = if has_errors(&diagnostics) {
        None
    } else {
        write::build(&reader, &mut diagnostics)
    };
    diagnostics.truncate(MAX_DIAGNOSTICS);
    (source.filter(|_| !has_errors(&diagnostics)), diagnostics)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn imported(text: &str) -> String {
        let (source, diagnostics) = import(text);
        assert!(!has_errors(&diagnostics), "{diagnostics:#?}");
        let source = source.expect("imported");
        let compiled = crate::compile("t.knit", source.as_bytes());
        assert!(
            !has_errors(&compiled.diagnostics),
            "{source}\n{:#?}",
            compiled.diagnostics
        );
        source
    }

    fn body(text: &str) -> Vec<String> {
        imported(text)
            .lines()
            .filter(|l| !l.starts_with('#') && !l.is_empty())
            .map(str::to_owned)
            .collect()
    }

    /// The code and 1-based line of the first error.
    fn refused(text: &str) -> (&'static str, usize) {
        let (source, diagnostics) = import(text);
        assert!(source.is_none(), "{source:?}");
        let error = diagnostics.iter().find(|d| d.is_error()).expect("an error");
        let file = crate::diagnostics::SourceFile::new("t.k", text);
        (error.code, file.line_column(error.span.start).0)
    }

    const HEAD: &str = ";!knitout-2\n;;Carriers: 1 2 3 4 5 6 7 8 9 10\n";

    fn program(body: &str) -> String {
        format!("{HEAD}{body}")
    }

    #[test]
    fn passes_become_rows_on_needles_shifted_to_wale_one() {
        let text = program(
            "inhook 1\nknit - f2 1\nknit - f1 1\nknit - f0 1\nreleasehook 1\n\
             knit + f0 1\ntuck + f2 1\nouthook 1\n",
        );
        assert_eq!(
            body(&text),
            [
                "wales 3",
                "yarn c1  # carrier 1",
                "row c1 <- front \"K\" * 3",
                "row c1 front \"K-T\"",
            ]
        );
    }

    #[test]
    fn a_pass_ends_where_the_carriage_would_turn_or_the_racking_changes() {
        let text = program(
            "in 1\nknit + f1 1\nknit + f3 1\nknit + f2 1\nrack 0.25\nrack 0\nknit + f3 1\n",
        );
        // The first two passes knit no needle twice: one course (the third knits f3 again).
        assert_eq!(
            &body(&text)[2..],
            [
                "course {",
                "  row c1 front \"K-K\"",
                "  row c1 -> front \"-K-\"",
                "}",
                "row c1 -> front \"--K\""
            ]
        );
        // A racking set to what it already is changes nothing.
        let merged = program("in 1\nknit + f1 1\nrack 0\nknit + f2 1\n");
        assert_eq!(&body(&merged)[2..], ["row c1 front \"K\" * 2"]);
    }

    #[test]
    fn passes_that_knit_no_needle_twice_are_one_course_unless_knitc_said_otherwise() {
        let interlock = "in 1\nknit + f1 1\nknit + b2 1\nknit - f2 1\nknit - b1 1\n";
        assert_eq!(
            &body(&program(interlock))[2..],
            [
                "course {",
                "  row c1 front \"K-\" back \"-K\"",
                "  row c1 front \"-K\" back \"K-\"",
                "}"
            ]
        );
        // knitc's own export says which course each row is: two courses stay two.
        let tagged = "in 1\n;knitc course 0\nknit + f1 1\nknit + b2 1\n\
                      ;knitc course 1\nknit - f2 1\nknit - b1 1\n";
        assert_eq!(
            &body(&program(tagged))[2..],
            [
                "row c1 front \"K-\" back \"-K\"",
                "row c1 front \"-K\" back \"K-\""
            ]
        );
    }

    #[test]
    fn all_needle_racking_is_rib_gating_with_the_back_needles_in_their_slots() {
        // At rack -0.75, b(N+1) stands just right of fN: it is wale N's back needle.
        let text = program(
            "in 1\nrack -0.75\nknit + b1 1\nknit + f1 1\nknit + b2 1\nknit + f2 1\n\
             rack -1\nxfer b2 f1\n",
        );
        let lines = body(&text);
        assert_eq!(lines[0], "gating rib");
        assert_eq!(lines[1], "wales 3");
        assert_eq!(lines[3], "row c1 front \"-KK\" back \"KK-\"");
        // Knitout rack -1 faces b2 with f1 as the diagram's rack 0 faces wale 2 with wale 2.
        assert_eq!(lines[4], "xfer b2 -> front");
        assert!(imported(&text).contains("fN is wale N+1, bN is wale N."));
    }

    #[test]
    fn single_bed_knitting_while_racked_is_read_at_rack_zero() {
        let text = program(
            "in 1\nknit + f1 1\nknit + f2 1\nknit + f3 1\nrack 1\nknit - f3 1\n\
             xfer f3 b2\nknit + f1 1\n",
        );
        assert_eq!(
            &body(&text)[2..],
            [
                "row c1 front \"K\" * 3",
                "row c1 front \"--K\"",
                "rack 1",
                "xfer f3 -> back",
                "rack 0",
                "row c1 front \"K--\"",
            ]
        );
    }

    #[test]
    fn empty_transfers_are_skipped_and_drops_at_the_end_are_loops_left_on_the_needles() {
        let text = program("in 1\nknit + f1 1\nknit + f2 1\nxfer f3 b3\ndrop f1\ndrop f2\nout 1\n");
        assert_eq!(&body(&text)[2..], ["row c1 front \"K\" * 2"]);
    }

    #[test]
    fn yarns_take_names_and_colours_from_their_descriptions() {
        let text = ";!knitout-2\n;;Yarn-2: 50-50 Rust\n;;Yarn-3: #102030 Rust\n\
                    ;;Carriers: 1 2 3\nin 3\nin 2\nin 1\nknit + f1 1\nknit + f1 2\n\
                    knit + f1 3\n";
        let lines = body(text);
        // The machine's three carriers are kept.
        assert_eq!(lines[1], "carriers 3");
        assert_eq!(lines[2], "yarn c1  # carrier 1");
        assert_eq!(
            lines[3],
            "yarn Rust color \"#b7410e\"  # carrier 2: 50-50 Rust"
        );
        assert_eq!(
            lines[4],
            "yarn c3 color \"#102030\"  # carrier 3: #102030 Rust"
        );
    }

    #[test]
    fn a_needle_dropped_and_used_again_is_a_drop_in_the_diagram() {
        let text = program(
            "in 1\nknit + f1 1\nknit + f2 1\nknit + f3 1\ndrop f2\ndrop f3\nknit - f2 1\n\
             drop f1\ndrop f2\nout 1\n",
        );
        assert_eq!(
            &body(&text)[2..],
            [
                "row c1 front \"K\" * 3",
                "drop f2..f3",
                "row c1 front \"-K-\""
            ]
        );
    }

    #[test]
    fn slider_transfers_become_slider_transfers_beside_the_needles_own_loops() {
        // The icord shift: f2, f3 to the back sliders while b2, b3 hold their own loops, back
        // one needle left at rack -1.
        let text = program(
            "in 1\nknit + f1 1\nknit + f2 1\nknit + f3 1\nknit - b3 1\nknit - b2 1\n\
             xfer f2 bs2\nxfer f3 bs3\nrack -1\nxfer bs2 f1\nxfer bs3 f2\nrack 0\n\
             knit + f1 1\nknit + f2 1\nknit - b3 1\nknit - b2 1\nout 1\n",
        );
        assert_eq!(
            &body(&text)[2..],
            [
                "course {",
                "  row c1 front \"K\" * 3",
                "  row c1 back \"-KK\"",
                "}",
                "xfer f2..f3 -> back slider",
                "rack -1",
                "xfer bs2..bs3 -> front",
                "rack 0",
                "course {",
                "  row c1 front \"KK-\"",
                "  row c1 back \"-KK\"",
                "}",
            ]
        );
    }

    /// The label of the first error.
    fn refusal_label(text: &str) -> String {
        let (_, diagnostics) = import(text);
        diagnostics
            .iter()
            .find(|d| d.is_error())
            .unwrap()
            .label
            .clone()
    }

    #[test]
    fn a_half_gauge_tube_cast_on_at_rack_minus_two_is_a_racked_row() {
        // CMU's J-30: front on even needles, back on odd ones, a zig-zag of tucks at rack -2,
        // then the tube at rack 0. At rack -2 b9 stands left of f8, so the carriage meets f8
        // then b9 leftwards: a row at its own racking; the rack-0 tube is plain rows.
        let mut text = program("inhook 3\nrack -2\n");
        for n in (1..=4).rev() {
            text += &format!("tuck - f{} 3\ntuck - b{} 3\n", 2 * n, 2 * n + 1);
        }
        text += "rack 0\n";
        for n in 1..=4 {
            text += &format!("knit + f{} 3\nknit + b{} 3\n", 2 * n, 2 * n + 1);
        }
        text += "releasehook 3\n";
        let lines = body(&text);
        assert_eq!(lines[0], "wales 8");
        let rows: Vec<&String> = lines.iter().filter(|l| l.starts_with("row")).collect();
        assert_eq!(rows.len(), 2, "{lines:?}");
        assert!(
            rows[0].starts_with("row c3 at rack -2 <- front \"T-\" * 4 back \"-T\" * 4"),
            "{}",
            rows[0]
        );
        assert!(!rows[1].contains("at rack"), "{}", rows[1]);
        // No `rack` statement: no transfer needs one, and the racked row racks for itself.
        assert!(!lines.iter().any(|l| l.starts_with("rack")), "{lines:?}");
    }

    #[test]
    fn full_rib_rows_at_minus_three_quarters_beside_a_cast_on_at_a_quarter_are_racked_rows() {
        // knitout-tools' jump_econ: a closed tube cast-on at 0.25 (bN right of fN), then full
        // rib rows at -0.75, where bN stands left of fN: the first sets the rib gating, the
        // second is a row at its own racking.
        let mut text = program("in 1\nrack 0.25\n");
        for n in 0..4 {
            text += &format!("knit + f{n} 1\nknit + b{n} 1\n");
        }
        text += "rack -0.75\n";
        for n in (0..4).rev() {
            text += &format!("knit - f{n} 1\nknit - b{n} 1\n");
        }
        let lines = body(&text);
        assert!(lines.contains(&"gating rib".to_owned()), "{lines:?}");
        let rows: Vec<&String> = lines.iter().filter(|l| l.starts_with("row")).collect();
        assert_eq!(rows.len(), 2, "{lines:?}");
        assert!(!rows[0].contains("at rack"), "{}", rows[0]);
        assert!(rows[1].contains(" at rack -0.75 "), "{}", rows[1]);
        // What the machine cannot knit at stays refused: rack 1.5 beside the rib gating's 0.25.
        let mixed = text.replace("rack -0.75", "rack 1.5");
        assert_eq!(refused(&mixed), ("knitout::racked_knitting", 15));
        assert_eq!(refusal_label(&mixed), "a row at racking 1.5 of the diagram");
    }

    #[test]
    fn what_a_diagram_cannot_say_is_refused_at_its_line() {
        let cases = [
            ("in 1\nknit + f1 1\nsplit + f1 b1 1\n", "knitout::split", 5),
            ("in 1\nknit + fs1 1\n", "knitout::slider", 4),
            (
                "in 1\nknit + f1 1\nxfer f1 bs1\nknit + f2 1\n",
                "knitout::slider",
                6,
            ),
            (
                "in 1\nknit + f1 1\nxfer f1 bs1\nxfer bs1 fs1\n",
                "knitout::slider",
                6,
            ),
            (
                "in 1\nknit + f1 1\nknit + f2 1\nxfer f1 bs1\nrack 1\nxfer f2 bs1\n",
                "knitout::slider",
                8,
            ),
            (
                "in 1\nknit + f1 1\nxfer f1 bs1\nout 1\n",
                "knitout::slider",
                5,
            ),
            (
                "in 1\nknit + f1 1\nxfer f1 bs1\ndrop bs1\n",
                "knitout::slider",
                6,
            ),
            ("in 1\nin 2\nknit + f1 1 2\n", "knitout::plating", 5),
            (
                "in 1\nrack 0.25\nknit + f1 1\nknit + b1 1\nrack 2.5\nknit - b2 1\n\
                 knit - f1 1\n",
                "knitout::racked_knitting",
                8,
            ),
            ("in 1\nknit + f1 1\nxfer f1 b2\n", "knitout::xfer", 5),
            (
                "in 1\nknit + f1 1\nrack 0.25\nxfer f1 b1\n",
                "knitout::xfer",
                6,
            ),
            ("in 1\nknot + f1 1\n", "knitout::unknown", 4),
            ("knit + f1 1\n", "knitout::carrier", 3),
            ("in 11\n", "knitout::carrier", 3),
            ("inhook 1\ninhook 2\n", "knitout::hook", 4),
            ("in 1\nreleasehook 1\n", "knitout::hook", 4),
            ("in 1\nknit + g1 1\n", "knitout::syntax", 4),
            ("in 1\nknit +\n", "knitout::syntax", 4),
            ("in 1\nmiss + f1\n", "knitout::syntax", 4),
            ("rack two\n", "knitout::syntax", 3),
            ("rack 1e300\n", "knitout::limit", 3),
            ("in 1\nknit + f99999999999999 1\n", "knitout::limit", 4),
            (
                "in 1\nknit + f-1000000 1\nknit + f1000000 1\n",
                "knitout::limit",
                5,
            ),
            ("in 1\nout 1\n", "knitout::empty", 1),
        ];
        for (body, code, line) in cases {
            assert_eq!(refused(&program(body)), (code, line), "{body}");
        }
    }

    #[test]
    fn pauses_extensions_kicks_and_stitch_settings_are_kept_and_what_is_not_is_warned_by_name() {
        let text = program(
            "x-speed-number 100\nstitch 10 20\nin 1\nknit + f1 1\nx-roller-advance 50\n\
             pause change yarn\npause\nknit - f1 1\nkick + f3 1\nkick - f0 1\nknit + f1 1\n\
             x-vis-color #ff0000 1\nknit + f2 1\nkick + f2 1 2\nout 1\n",
        );
        let (source, diagnostics) = import(&text);
        let messages: Vec<&str> = diagnostics.iter().map(|d| d.message.as_str()).collect();
        // Between two stitches of one pass an extension has no place: named, not kept.
        assert_eq!(
            messages,
            [
                "`x-vis-color` in the middle of a carriage pass is not kept",
                "`kick` of 2 carriers is not kept: a `.knit` `kick` moves one yarn's carrier",
            ]
        );
        assert!(diagnostics.iter().all(|d| d.code == "knitout::ignored"));
        let source = source.unwrap();
        let lines: Vec<&str> = source.lines().skip_while(|l| !l.is_empty()).collect();
        // The kicks' needles are renumbered with the others (f0 is wale 1).
        assert_eq!(
            lines[1..],
            [
                "knitout \"x-speed-number 100\"",
                "knitout \"stitch 10 20\"",
                "row c1 front \"-K--\"",
                "knitout \"x-roller-advance 50\"",
                "pause \"change yarn\"",
                "pause",
                "row c1 front \"-K--\"",
                "kick c1 -> f4",
                "kick c1 <- f1",
                "row c1 front \"-KK-\"",
            ]
        );
        // Exported, the kicks and the stitch setting are knitout's again, on the source's needles
        // shifted by one.
        let compiled = crate::compile("t.knit", source.as_bytes());
        let exported = crate::knitout::export(&compiled.diagram.unwrap());
        let kept: Vec<&str> = exported
            .lines()
            .filter(|l| l.starts_with("kick") || l.starts_with("stitch"))
            .collect();
        assert_eq!(kept, ["stitch 10 20", "kick + f4 1", "kick - f1 1"]);
    }

    #[test]
    fn machine_headers_are_kept_unless_they_are_the_exports_own() {
        let text = ";!knitout-2\n;;Machine: Kniterate\n;;Gauge: 7\n;;Width: 250\n\
                    ;;Position: Keep\n;;Gauge: 5\n;;Colour: blue\n;;Carriers: 1 2 3 4 5 6\n\
                    in 1\nknit + f1 1\n";
        let (source, diagnostics) = import(text);
        let lines: Vec<String> = source.unwrap().lines().map(str::to_owned).collect();
        let header: Vec<&str> = lines[2..7].iter().map(String::as_str).collect();
        assert_eq!(
            header,
            [
                "wales 1",
                "machine \"Kniterate\"",
                "gauge 7",
                "width 250",
                "carriers 6"
            ]
        );
        let messages: Vec<&str> = diagnostics.iter().map(|d| d.message.as_str()).collect();
        assert_eq!(
            messages,
            [
                "a second `;;Gauge:` header is not kept",
                "the header `;;Colour: blue` is not kept"
            ]
        );
    }

    #[test]
    fn stitch_numbers_are_written_where_they_change() {
        let text = program(
            "x-stitch-number 5\ninhook 1\nknit - f2 1\nknit - f1 1\nreleasehook 1\n\
             x-stitch-number 3\nknit + f1 1\nx-stitch-number 3\nknit + f2 1\n\
             x-stitch-number 4\nknit - f2 1\nx-stitch-number 3\nknit - f1 1\n",
        );
        // A change in the middle of a pass applies from the next one: there is none here.
        assert_eq!(
            &body(&text)[2..],
            [
                "stitch 5",
                "row c1 <- front \"K\" * 2",
                "stitch 3",
                "row c1 front \"K\" * 2",
                "stitch 4",
                "row c1 front \"K\" * 2",
            ]
        );
    }

    #[test]
    fn carriers_and_misses_stand_where_the_source_has_them() {
        // The hook is released after the second pass, carrier 2 goes out in the middle, and
        // carrier 1 is parked right of the fabric before a transfer.
        let text = program(
            "inhook 1\nknit - f2 1\nknit - f1 1\nknit + f1 1\nknit + f2 1\nmiss + f4 1\n\
             releasehook 1\nin 2\nknit + f1 2\nout 2\nmiss + f5 1\nxfer f1 b1\n\
             knit - f2 1\nouthook 1\n",
        );
        assert_eq!(
            &body(&text)[3..],
            [
                "inhook c1",
                "row c1 <- front \"KK---\"",
                "row c1 front \"KK---\"",
                "miss c1 -> f4",
                "releasehook c1",
                "row c2 front \"K----\"",
                "out c2",
                "miss c1 -> f5",
                "xfer f1 -> back",
                "row c1 front \"-K---\"",
            ]
        );
    }

    #[test]
    fn carriers_keep_their_numbers() {
        // Carriers 3 and 5 of six: the yarns say so; carrier 12 of a machine the header does
        // not describe raises the carriers past the ten of the default.
        let text = ";!knitout-2\n;;Carriers: 1 2 3 4 5 6\nin 5\nin 3\nknit + f1 3\n\
                    knit + f1 5\n";
        let lines = body(text);
        assert_eq!(
            lines[1..4],
            [
                "carriers 6",
                "yarn c3 carrier 3  # carrier 3",
                "yarn c5 carrier 5  # carrier 5"
            ]
        );
        let text = ";!knitout-2\nin 1\nin 12\nknit + f1 1\nknit + f1 12\n";
        let lines = body(text);
        assert_eq!(
            lines[1..4],
            [
                "carriers 12",
                "yarn c1  # carrier 1",
                "yarn c12 carrier 12  # carrier 12"
            ]
        );
    }

    #[test]
    fn an_operation_on_several_carriers_stays_one_statement() {
        let text = program(
            "inhook 1 2\nknit - f2 1\nknit - f1 1\nknit - f2 2\nknit - f1 2\n\
             releasehook 1 2\nknit + f1 1\nknit + f2 1\nouthook 1 2\n",
        );
        assert_eq!(
            &body(&text)[3..],
            [
                "inhook c1 c2",
                "row c1 <- front \"K\" * 2",
                "row c2 <- front \"K\" * 2",
                "releasehook c1 c2",
                "row c1 front \"K\" * 2",
                "outhook c1 c2",
            ]
        );
        let compiled = crate::compile("t.knit", imported(&text).as_bytes());
        let exported = crate::knitout::export(&compiled.diagram.unwrap());
        for line in ["inhook 1 2\n", "releasehook 1 2\n", "outhook 1 2\n"] {
            assert!(exported.contains(line), "{exported}");
        }
    }

    #[test]
    fn a_missing_version_line_and_an_unreadable_knitc_comment_are_warnings() {
        let (source, diagnostics) = import(";knitc wales many\nin 1\nknit + f1 1\n");
        assert!(source.is_some());
        let codes: Vec<&str> = diagnostics.iter().map(|d| d.code).collect();
        assert_eq!(codes, ["knitout::version", "knitout::knitc_comment"]);
    }

    #[test]
    fn garbage_is_refused_without_a_panic() {
        for text in [
            "",
            "\n\n",
            "knit",
            "xfer f1",
            "rack",
            ";;Carriers:",
            ";!knitout-",
            "in 1\nknit + b-9223372036854775808 1",
            "in 1\nknit + f9223372036854775807 1\nknit - f-9223372036854775807 1",
            "in 1\nrack 999999\nxfer f1 b-999998\n",
            "in 1\nknit + f1 1\nrack -1000000\nxfer f1 b1000001\n",
            "\u{0}\u{1}\r\n;knitc course 99999999999\n;knitc yarn",
            "in 1\nmiss + f1 1\n",
        ] {
            let (source, diagnostics) = import(text);
            assert!(source.is_none(), "{text:?}");
            assert!(has_errors(&diagnostics), "{text:?}");
        }
    }
}
