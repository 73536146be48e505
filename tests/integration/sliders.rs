//! Sliders: a real machine program that shifts loops through them, imported, checked,
//! exported and imported again; the slider cable example's model.

use knitc::diagram::{Bed, Diagram, EventKind, Needle, place_name};

/// Every transfer as `from>to` (sliders spelled `bs3`), with the row it comes before.
fn transfers(diagram: &Diagram) -> Vec<(u32, String)> {
    diagram
        .events
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::Transfer {
                from,
                to,
                from_slider,
                to_slider,
                ..
            } => Some((
                e.before_row,
                format!(
                    "{}>{}",
                    place_name(from, from_slider),
                    place_name(to, to_slider)
                ),
            )),
            _ => None,
        })
        .collect()
}

fn compiled(name: &str, source: &str) -> Diagram {
    let compiled = knitc::compile(name, source.as_bytes());
    assert!(
        compiled.diagnostics.is_empty(),
        "{name}:\n{source}\n{:#?}",
        compiled.diagnostics
    );
    compiled.diagram.unwrap()
}

/// CMU's i-cord bind-off (tests/corpus/knitout-examples/) shifts the cord one needle left 40
/// times through the sliders while the back needles beside them hold the cord's back loops.
#[test]
fn the_cmu_icord_bind_off_keeps_its_slider_transfers_through_import_and_export() {
    let program = include_str!("../corpus/knitout-examples/icord-bind-off.k");
    let (source, diagnostics) = knitc::knitout::import(program);
    assert!(
        diagnostics.iter().all(|d| !d.is_error()),
        "{diagnostics:#?}"
    );
    let source = source.unwrap();
    let diagram = compiled("icord.knit", &source);
    let moves = transfers(&diagram);
    let through_sliders = moves.iter().filter(|(_, m)| m.contains("s")).count();
    // Every one of the program's 320 slider transfers moves a loop.
    assert_eq!(through_sliders, 320);
    assert!(moves.iter().any(|(_, m)| m == "f21>bs21"), "{moves:?}");
    assert!(moves.iter().any(|(_, m)| m == "bs21>f20"), "{moves:?}");
    // The first shift: f21's loop waits on bs21 while b21 holds a loop of its own; the two
    // are knitted off apart, on f20 and (after the back's shift through fs21) on b20.
    let first_fill = diagram
        .events
        .iter()
        .position(|e| {
            matches!(
                e.kind,
                EventKind::Transfer {
                    to_slider: true,
                    ..
                }
            )
        })
        .unwrap();
    let row = diagram.events[first_fill].before_row as usize;
    let needle = |bed, index| Needle { bed, index };
    let knitter_of = |at: Needle| {
        let formed = (0..row)
            .rev()
            .find_map(|r| diagram.loop_at(r, at))
            .expect("knitted before the shift");
        let by = diagram.loops[formed as usize].knitted_off_by().unwrap();
        diagram.loops[by as usize].formed
    };
    assert_eq!(knitter_of(needle(Bed::Front, 21)), needle(Bed::Front, 20));
    assert_eq!(knitter_of(needle(Bed::Back, 21)), needle(Bed::Back, 20));

    let exported = knitc::knitout::export(&diagram);
    assert_eq!(
        exported
            .lines()
            .filter(|l| l.starts_with("xfer") && l.contains('s'))
            .count(),
        320
    );
    let again = knitc::knitout::import(&exported).0.unwrap();
    let diagram_again = compiled("icord-again.knit", &again);
    assert_eq!(transfers(&diagram_again), moves);
    assert_eq!(diagram_again.loops, diagram.loops);
    let built = knitc::model::build(&diagram);
    assert!(built.model.is_some(), "{:#?}", built.diagnostics);
}

/// The editor names the slider of a slider transfer where the cursor visits it.
#[test]
fn the_editor_names_the_sliders_of_the_slider_cable() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/slider_cable.knit");
    let diagram = compiled("slider_cable.knit", &std::fs::read_to_string(path).unwrap());
    let before = diagram
        .events
        .iter()
        .find(|e| {
            matches!(
                e.kind,
                EventKind::Transfer {
                    to_slider: true,
                    ..
                }
            )
        })
        .unwrap()
        .before_row as usize;
    let text = knitc::tui::grid_events::describe_events(&diagram, before);
    assert!(text.starts_with("before row 7: "), "{text}");
    for part in [
        "f4 → bs4 (1 loop)",
        "bs6 → f4 (1 loop)",
        "bs5 → f7 (1 loop)",
    ] {
        assert!(text.contains(part), "{text}");
    }
}
