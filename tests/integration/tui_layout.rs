//! The editor at 80 × 24, the smallest usual terminal: every pane, the help (which scrolls)
//! and the questions (which wrap) fit, pinned by `TestBackend` screen snapshots.

use crossterm::event::KeyCode;
use knitc::tui::app::Overlay;
use knitc::tui::draw;
use ratatui::Terminal;
use ratatui::backend::TestBackend;

use super::tui::{ctrl, keys, open, press};

pub(crate) fn small_screen(app: &mut knitc::tui::App) -> String {
    let mut terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
    terminal.draw(|frame| draw(frame, app)).unwrap();
    terminal.backend().to_string()
}

#[test]
fn the_panes_fit_80_by_24_and_an_empty_diagnostics_pane_shrinks() {
    let mut app = open("examples/tuck_mesh.knit");
    let shown = small_screen(&mut app);
    insta::assert_snapshot!(shown);
    // "No problems." and the pane's two borders: three rows, not nine.
    let rows: Vec<&str> = shown.lines().collect();
    let at = rows
        .iter()
        .position(|r| r.contains("No problems."))
        .unwrap();
    assert!(rows[at - 1].contains("Diagnostics"), "{shown}");
    assert!(rows[at + 1].contains('└'), "{shown}");
}

#[test]
fn the_help_scrolls_at_80_by_24_to_its_last_line() {
    let mut app = open("examples/tiny_tuck.knit");
    press(&mut app, KeyCode::Char('?'));
    let first = small_screen(&mut app);
    insta::assert_snapshot!("help_80x24_top", first);
    assert!(first.contains("next / previous pane"), "{first}");
    assert!(
        first.contains("scroll"),
        "the frame says it scrolls: {first}"
    );
    let mut seen = first.clone();
    for _ in 0..60 {
        press(&mut app, KeyCode::Down);
        seen.push_str(&small_screen(&mut app));
    }
    assert!(matches!(app.overlay, Some(Overlay::Help { .. })));
    let last = small_screen(&mut app);
    insta::assert_snapshot!("help_80x24_end", last);
    for entry in [
        "set loop / tuck / float",
        "apply the fix of one marked [f]",
        "save as FILE, then edit it",
        "recovery: restore, delete, keep",
        "other keys close.",
    ] {
        assert!(seen.contains(entry), "{entry} is never shown");
    }
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.overlay, None);
}

/// The rows of the question box on a screen, its directory written DIR.
pub(crate) fn question_box(screen: &str, dir: &std::path::Path) -> String {
    let rows: Vec<&str> = screen.lines().collect();
    let top = rows.iter().position(|r| r.contains('╔')).unwrap();
    let bottom = rows.iter().position(|r| r.contains('╚')).unwrap();
    rows[top..=bottom]
        .join("\n")
        .replace(&dir.display().to_string(), "DIR")
}

#[test]
fn the_questions_wrap_at_80_by_24_and_show_every_answer() {
    // A name of fixed length, so the wrapped lines are the same on every run.
    let dir = std::env::temp_dir().join(format!("knitc-q-{:010}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("tuck.knit");
    std::fs::copy("examples/tiny_tuck.knit", &path).unwrap();
    let mut app = open(path.to_str().unwrap());
    keys(&mut app, "T");
    ctrl(&mut app, 'q');
    let quit = small_screen(&mut app);
    insta::assert_snapshot!("quit_80x24", question_box(&quit, &dir));
    assert!(quit.contains("[Esc] keep editing"), "{quit}");
    app.write_recovery().unwrap().unwrap();
    let mut again = open(path.to_str().unwrap());
    let recover = small_screen(&mut again);
    insta::assert_snapshot!("recover_80x24", question_box(&recover, &dir));
    // Every answer is shown, wrapped: the box's lines read as one text.
    let shown = question_box(&recover, &dir);
    let words: Vec<&str> = shown
        .lines()
        .flat_map(|line| line.trim_matches(['"', '║']).split_whitespace())
        .collect();
    assert!(
        words.join(" ").contains("[Esc] open the file as it is"),
        "{recover}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
