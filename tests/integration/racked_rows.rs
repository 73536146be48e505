//! Rows at their own racking (`row a at rack R …`, docs/language.md §Racked rows): the
//! diagnostics of misuse, the two public programs that knit so (CMU's J-30, knitout-tools'
//! jump_econ) imported, exported and imported again, and the half-gauge tube example.

use knitc::diagnostics::{Diagnostic, Severity};
use knitc::diagram::{Bed, Diagram};

use crate::knitout::{Events, assert_same_diagram};

fn check(source: &str) -> (Option<Diagram>, Vec<Diagnostic>) {
    let compiled = knitc::compile("t.knit", source.as_bytes());
    (compiled.diagram, compiled.diagnostics)
}

/// The one diagnostic of a file: its code, severity and the text its span covers.
fn only(source: &str) -> (&'static str, Severity, String) {
    let (_, diagnostics) = check(source);
    assert_eq!(diagnostics.len(), 1, "{source}\n{diagnostics:#?}");
    let d = &diagnostics[0];
    let text = source[d.span.start as usize..d.span.end as usize].to_owned();
    (d.code, d.severity, text)
}

const HEAD: &str = "wales 6\nyarn a\n";

#[test]
fn misused_rackings_are_located_at_the_racking() {
    let row = |rack: &str| format!("{HEAD}row a at rack {rack} front \"K-K-K-\" back \"-K-K-K\"\n");
    // Half a pitch is no knitting racking: the help names the two beside it.
    let (_, diagnostics) = check(&row("0.5"));
    assert_eq!(diagnostics.len(), 1, "{diagnostics:#?}");
    assert_eq!(diagnostics[0].code, "knit::row_rack_fraction");
    assert!(diagnostics[0].is_error());
    let help = diagnostics[0].help.as_deref().unwrap();
    assert!(
        help.contains("`at rack 0`") && help.contains("`at rack 0.25`"),
        "{help}"
    );
    assert_eq!(
        only(&row("-0.5")),
        ("knit::row_rack_fraction", Severity::Error, "-0.5".into())
    );
    assert_eq!(
        only(&row("2000000")),
        ("knit::row_rack_range", Severity::Error, "2000000".into())
    );
    // Racked past the whole bed is still a pass (no needle faces another): knitout allows it.
    let (_, diagnostics) = check(&row("6"));
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    // Where a plain row says the same: the gating's own racking, or one bed only.
    assert_eq!(
        only(&row("0")),
        ("knit::row_rack_plain", Severity::Warning, "0".into())
    );
    let rib = format!("gating rib\n{}", row("0.25"));
    assert_eq!(
        only(&rib),
        ("knit::row_rack_plain", Severity::Warning, "0.25".into())
    );
    let one_bed = format!("{HEAD}row a at rack 2 front \"KKKKKK\" back \"------\"\n");
    assert_eq!(
        only(&one_bed),
        ("knit::row_rack_one_bed", Severity::Warning, "2".into())
    );
    // Well used: no diagnostic, and the diagram keeps the racking.
    let (diagram, diagnostics) = check(&row("-0.75"));
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    assert_eq!(diagram.unwrap().rows[0].rack, Some(-0.75));
}

#[test]
fn a_plain_row_while_racked_stays_an_error_and_a_racked_row_keeps_the_transfers_racking() {
    let racked = format!("{HEAD}rack 1\nrow a front \"K-K-K-\" back \"-K-K-K\"\n");
    let (code, severity, text) = only(&racked);
    assert_eq!((code, severity), ("knit::row_racked", Severity::Error));
    assert!(text.starts_with("row a"), "{text}");
    let (_, diagnostics) = check(&racked);
    assert!(
        diagnostics[0]
            .help
            .as_deref()
            .unwrap()
            .contains("at rack 1")
    );
    // A racked row between transfers racks for itself: the transfer after it is still at 1.
    let between = format!(
        "{HEAD}row a front \"KKKKKK\"\nrack 1\nxfer f2 -> back\n\
         row a at rack -1 front \"K-K-K-\" back \"-K-K-K\"\nxfer f4 -> back\nrack 0\n\
         row a front \"KKKKKK\" back \"KKKKKK\"\n"
    );
    let (diagram, diagnostics) = check(&between);
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    let diagram = diagram.unwrap();
    let back_of = |needle: u32| {
        diagram
            .loops
            .iter()
            .find(|l| l.row == 0 && l.formed.index == needle)
            .unwrap()
            .held
    };
    // f4 went to b3 at rack 1, after the racked row, as f2 to b1 before it.
    for (front, back) in [(2, 1), (4, 3)] {
        let held = back_of(front);
        assert_eq!((held.bed, held.index), (Bed::Back, back), "{held:?}");
    }
}

fn corpus_import(program: &str) -> (String, Diagram) {
    let (source, diagnostics) = knitc::knitout::import(program);
    assert!(
        diagnostics.iter().all(|d| !d.is_error()),
        "{diagnostics:#?}"
    );
    let source = source.unwrap();
    let compiled = knitc::compile("imported.knit", source.as_bytes());
    assert!(
        compiled.diagnostics.iter().all(|d| !d.is_error()),
        "{:#?}",
        compiled.diagnostics
    );
    (source, compiled.diagram.unwrap())
}

/// Imports, exports and imports again, comparing the diagrams; returns the first import.
fn round_trip(name: &str, program: &str) -> (String, Diagram, String) {
    let (source, diagram) = corpus_import(program);
    let exported = knitc::knitout::export(&diagram);
    let (_, again) = corpus_import(&exported);
    assert_same_diagram(name, &diagram, &again, Events::Moving);
    (source, diagram, exported)
}

#[test]
fn cmus_j30_casts_on_at_rack_minus_two_in_a_racked_row() {
    let program = include_str!("../corpus/knitout-examples/generated/J-30.k");
    let (source, diagram, exported) = round_trip("J-30", program);
    let racked: Vec<usize> = (0..diagram.rows.len())
        .filter(|&r| diagram.rows[r].rack.is_some())
        .collect();
    // One pass at rack -2 knits both beds: the tuck cast-on, the first row.
    assert_eq!(racked, [0], "{source}");
    assert_eq!(diagram.rows[0].rack, Some(-2.0));
    // Its yarn meets the needles as the carriage does at rack -2: knitout's b61 (at 59)
    // between f58 and f60, so in the diagram (wale = knitout needle + 1) front wale 59,
    // back wale 62, front wale 61 follow one another.
    let order: Vec<String> = diagram
        .yarn_order(0)
        .into_iter()
        .map(|i| diagram.loops[i].formed.to_string())
        .collect();
    let at = order.iter().position(|n| n == "f59").unwrap();
    assert_eq!(&order[at..at + 3], ["f59", "b62", "f61"], "{order:?}");
    // The export racks for the cast-on and back for the tube.
    let lines: Vec<&str> = exported.lines().collect();
    let first_tuck = lines.iter().position(|l| l.starts_with("tuck")).unwrap();
    let racks: Vec<&&str> = lines[..first_tuck]
        .iter()
        .filter(|l| l.starts_with("rack"))
        .collect();
    assert_eq!(racks.last().map(|l| **l), Some("rack -2"));
    let first_knit = lines.iter().position(|l| l.starts_with("knit")).unwrap();
    assert!(lines[first_tuck..first_knit].contains(&"rack 0"));
    // The model builds with the racked row's springs.
    let built = knitc::model::build(&diagram);
    assert!(built.model.is_some(), "{:#?}", built.diagnostics);
}

#[test]
fn knitout_tools_jump_econ_knits_full_rib_rows_at_minus_three_quarters() {
    let program = include_str!("../corpus/knitout-tools/jump_econ.k");
    let (source, diagram, exported) = round_trip("jump_econ", program);
    assert_eq!(diagram.gating, knitc::diagram::Gating::Rib, "{source}");
    let racked: Vec<Option<f64>> = diagram
        .rows
        .iter()
        .filter(|r| r.rack.is_some())
        .map(|r| r.rack)
        .collect();
    assert_eq!(racked, [Some(-0.75), Some(-0.75)], "{source}");
    assert_eq!(
        exported.lines().filter(|l| *l == "rack -0.75").count(),
        2,
        "{exported}"
    );
    // At -0.75 each back needle stands half a pitch left of its front one (as drawn).
    let row = (0..diagram.rows.len())
        .find(|&r| diagram.rows[r].rack.is_some())
        .unwrap();
    let order = diagram.yarn_order(row);
    let beds: Vec<Bed> = order.iter().map(|&i| diagram.loops[i].formed.bed).collect();
    assert!(beds.windows(2).all(|p| p[0] != p[1]), "{beds:?}");
    let first = diagram.loops[order[0]].formed;
    let second = diagram.loops[order[1]].formed;
    assert_eq!(
        (first.bed, second.bed, first.index),
        (Bed::Back, Bed::Front, second.index)
    );
}

#[test]
fn the_half_gauge_tube_relaxes_and_its_export_racks_around_the_cast_on() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/halfgauge_tube.knit");
    let source = std::fs::read_to_string(path).unwrap();
    let (diagram, diagnostics) = check(&source);
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    let diagram = diagram.unwrap();
    let exported = knitc::knitout::export(&diagram);
    let racks: Vec<&str> = exported.lines().filter(|l| l.starts_with("rack")).collect();
    assert_eq!(racks, ["rack -2", "rack 0"]);
    let model = knitc::model::build(&diagram).model.unwrap();
    let relaxed = knitc::relax::relax(&model, &knitc::relax::RelaxOptions::default());
    assert!(relaxed.stats.converged, "{:?}", relaxed.stats);
    let folds = knitc::relax::fold_metrics(&model, &relaxed.positions);
    assert_eq!(
        (folds.inverted_wales, folds.layer_crossings),
        (0, 0),
        "{folds:?}"
    );
    assert!(relaxed.diagnostics.is_empty(), "{:#?}", relaxed.diagnostics);
    // The cast-on's springs bN -> f(N-1) point the way they were laid at rack -2 (right),
    // not as the needles stand at rack 0: the metric reads a racked row at its racking.
    assert_eq!(folds.row_flips, 0, "{folds:?}");
}
