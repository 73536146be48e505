//! Grid edits to a repeated unit ask first: every copy, or only this one — which rewrites the
//! source so that the compiled diagram differs from before in that one unit (or row), and which
//! one undo takes back to the text as it was, byte for byte.

use crossterm::event::KeyCode;
use knitc::diagram::{Bed, Diagram, Op};
use knitc::tui::App;
use knitc::tui::app::Overlay;
use knitc::tui::grid::GridCursor;

use super::tui::{ctrl, keys, open, press, scratch};
use super::tui_layout::{question_box, small_screen};

/// The units where two diagrams of the same size differ, as (row, bed, needle); the rows'
/// yarns, directions and courses and the events must be the same.
fn differences(before: &Diagram, after: &Diagram) -> Vec<(usize, Bed, u32)> {
    assert_eq!(before.rows.len(), after.rows.len(), "the row count changed");
    assert_eq!(before.wales, after.wales);
    let shape = |d: &Diagram| {
        d.rows
            .iter()
            .map(|r| (r.yarn, r.direction, r.course))
            .collect::<Vec<_>>()
    };
    assert_eq!(shape(before), shape(after), "rows changed");
    let events = |d: &Diagram| {
        d.events
            .iter()
            .map(|e| (e.before_row, e.kind))
            .collect::<Vec<_>>()
    };
    assert_eq!(events(before), events(after), "events changed");
    let mut out = Vec::new();
    for row in 0..before.rows.len() {
        for bed in [Bed::Front, Bed::Back] {
            let pairs = before.row_ops(row, bed).iter().zip(after.row_ops(row, bed));
            for (i, (a, b)) in pairs.enumerate() {
                if a != b {
                    out.push((row, bed, i as u32 + 1));
                }
            }
        }
    }
    out
}

fn diagram(app: &App) -> Diagram {
    assert!(app.diagram_is_current(), "{:?}", app.check.diagnostics);
    (**app.diagram.as_ref().unwrap()).clone()
}

/// Sets `symbol` at a unit of `app`'s file, answering `answer` to the question, which must
/// say `copies`; returns the diagram before and after.
fn edit_copies(app: &mut App, at: GridCursor, symbol: char, answer: char, copies: i64) -> Diagram {
    let before = diagram(app);
    app.grid.cursor = at;
    keys(app, &symbol.to_string());
    match &app.overlay {
        Some(Overlay::Copies {
            copies: asked,
            question,
            ..
        }) => {
            assert_eq!(*asked, copies, "{question}");
            assert!(
                question.contains(&format!("one of {copies} copies")),
                "{question}"
            );
        }
        other => panic!("no question, but {other:?} ({:?})", app.message),
    }
    keys(app, &answer.to_string());
    assert_eq!(app.overlay, None);
    app.settle();
    before
}

fn unit(row: usize, needle: u32, bed: Bed) -> GridCursor {
    GridCursor { row, needle, bed }
}

#[test]
fn only_this_one_on_the_tuck_mesh_changes_one_stitch_and_undoes_to_the_same_text() {
    let mut app = open("examples/tuck_mesh.knit");
    let text = app.buffer.text().to_owned();
    // Row 1, needle 5: inside `repeat 8` and the motif `"K" * 24`, 192 copies.
    let before = edit_copies(&mut app, unit(0, 5, Bed::Front), 'T', 'o', 192);
    let after = diagram(&app);
    assert_eq!(differences(&before, &after), vec![(0, Bed::Front, 5)]);
    assert_eq!(
        after.op(
            0,
            knitc::diagram::Needle {
                bed: Bed::Front,
                index: 5
            }
        ),
        Op::Tuck
    );
    // The lines outside the repeat are as they were.
    let edited = app.buffer.text().to_owned();
    let repeat = text.find("repeat 8 {").unwrap();
    assert_eq!(edited[..repeat], text[..repeat]);
    let tail = text.len() - text.find("\nrepeat 2 {").unwrap();
    assert_eq!(edited[edited.len() - tail..], text[text.len() - tail..]);
    assert!(
        edited.contains("repeat 7 {\n  row cream front \"K\" * 24\n}"),
        "{edited}"
    );
    // One undo gives the text back exactly.
    ctrl(&mut app, 'z');
    assert_eq!(app.buffer.text(), text);
    assert!(!app.buffer.is_modified());
    // "All" is the one-character edit: 192 stitches.
    let before = edit_copies(&mut app, unit(0, 5, Bed::Front), 'T', 'a', 192);
    assert_eq!(differences(&before, &diagram(&app)).len(), 192);
    super::tui::single_difference(&text, app.buffer.text());
}

#[test]
fn a_motif_is_split_at_its_first_middle_and_last_copy() {
    // Row 9 is `"KKKT" * 6` inside `repeat 2`: 12 copies of each symbol.
    for needle in [1, 14, 24] {
        let mut app = open("examples/tuck_mesh.knit");
        let text = app.buffer.text().to_owned();
        let symbol = if needle % 4 == 0 { 'K' } else { 'T' };
        let before = edit_copies(&mut app, unit(8, needle, Bed::Front), symbol, 'o', 12);
        assert_eq!(
            differences(&before, &diagram(&app)),
            vec![(8, Bed::Front, needle)],
            "{}",
            app.buffer.text()
        );
        ctrl(&mut app, 'z');
        assert_eq!(app.buffer.text(), text);
    }
}

#[test]
fn nested_repeats_and_a_row_edit_change_only_the_chosen_copy() {
    let dir = scratch("nested");
    let path = dir.join("nested.knit");
    let text = "pattern \"n\"\ngating interlock\nwales 4\nyarn a\nrow a front \"KKKK\"\nrepeat 2 {\n  row a front \"KKKK\"\n  repeat 3 {\n    row a front \"KTKT\"\n  }\n}\nrow a front \"KKKK\"\n";
    std::fs::write(&path, text).unwrap();
    let mut app = open(path.to_str().unwrap());
    // Diagram row 8 (index 7) is outer copy 1, inner copy 1 of the `KTKT` row.
    let before = edit_copies(&mut app, unit(7, 2, Bed::Front), 'K', 'o', 6);
    assert_eq!(
        differences(&before, &diagram(&app)),
        vec![(7, Bed::Front, 2)]
    );
    ctrl(&mut app, 'z');
    assert_eq!(app.buffer.text(), text);
    // Deleting one copy of a repeated row: one row fewer, the others as they were.
    let before = diagram(&app);
    app.grid.cursor = unit(7, 1, Bed::Front);
    keys(&mut app, "D");
    assert!(matches!(
        app.overlay,
        Some(Overlay::Copies { copies: 6, .. })
    ));
    keys(&mut app, "o");
    app.settle();
    let after = diagram(&app);
    assert_eq!(after.rows.len(), before.rows.len() - 1);
    let ops = |d: &Diagram, rows: std::ops::Range<usize>| {
        rows.map(|r| d.row_ops(r, Bed::Front).to_vec())
            .collect::<Vec<_>>()
    };
    assert_eq!(ops(&after, 0..7), ops(&before, 0..7));
    assert_eq!(ops(&after, 7..9), ops(&before, 8..10));
    ctrl(&mut app, 'z');
    assert_eq!(app.buffer.text(), text);
    // Esc changes nothing.
    keys(&mut app, "T");
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.buffer.text(), text);
    assert_eq!(app.message.as_ref().unwrap().text, "nothing changed");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_question_fits_80_by_24_and_names_the_copies() {
    let mut app = open("examples/tuck_mesh.knit");
    app.grid.cursor = unit(0, 5, Bed::Front);
    keys(&mut app, "T");
    let shown = small_screen(&mut app);
    let dir = std::path::Path::new("/nonexistent");
    let question = question_box(&shown, dir);
    insta::assert_snapshot!("repeated_80x24", question);
    assert!(question.contains("[Esc] cancel"), "{shown}");
}
