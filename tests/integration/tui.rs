//! The terminal editor: screens drawn to a `TestBackend` and pinned by snapshots, with the
//! pipeline run synchronously; the unit-to-source mapping on every example; files (save,
//! recovery, a new file); and the real binary driven in tmux.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use crossterm::event::{
    Event, KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use knitc::diagram::{Bed, Op};
use knitc::tui::app::{MessageKind, Overlay, Pane, RelaxState};
use knitc::tui::locate::{Place, locate};
use knitc::tui::{App, Pipeline, draw};
use ratatui::Terminal;
use ratatui::backend::TestBackend;

/// Opens a file with the synchronous pipeline and runs the check and relaxation.
pub(crate) fn open(path: &str) -> App {
    let mut app = App::open(Path::new(path), Pipeline::inline(), Instant::now()).unwrap();
    app.settle();
    app
}

/// The screen at 120 × 40 as text, the yarns sampled for it (as the running editor samples
/// them again after a frame of another size).
pub(crate) fn screen(app: &mut App) -> String {
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|frame| draw(frame, app)).unwrap();
    app.settle();
    terminal.draw(|frame| draw(frame, app)).unwrap();
    terminal.backend().to_string()
}

pub(crate) fn press(app: &mut App, code: KeyCode) {
    let event = Event::Key(KeyEvent::new(code, KeyModifiers::NONE));
    app.handle_event(&event, Instant::now());
}

pub(crate) fn ctrl(app: &mut App, c: char) {
    let event = Event::Key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::CONTROL));
    app.handle_event(&event, Instant::now());
}

pub(crate) fn keys(app: &mut App, text: &str) {
    for c in text.chars() {
        press(app, KeyCode::Char(c));
    }
}

/// A fresh directory for files a test writes.
pub(crate) fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("knitc-tui-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The one byte where two texts of equal length differ.
pub(crate) fn single_difference(before: &str, after: &str) -> usize {
    assert_eq!(before.len(), after.len(), "the length changed");
    let differences: Vec<usize> = before
        .bytes()
        .zip(after.bytes())
        .enumerate()
        .filter(|(_, (a, b))| a != b)
        .map(|(i, _)| i)
        .collect();
    assert_eq!(differences.len(), 1, "{differences:?}");
    differences[0]
}

#[test]
fn opening_an_example_shows_grid_source_diagnostics_and_preview() {
    let mut app = open("examples/tiny_cable.knit");
    assert_eq!(app.relax, RelaxState::Done);
    insta::assert_snapshot!(screen(&mut app));
}

#[test]
fn moving_and_setting_a_stitch_rewrites_one_character_and_undoes() {
    let mut app = open("examples/tiny_cable.knit");
    let before = app.buffer.text().to_owned();
    // Row 4 (after the cable crossing, whose transfer line the cursor visits), needle 1,
    // front: a float.
    keys(&mut app, "kkkk");
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Left);
    // The row is one of 3 copies (`repeat 3`): asked, then all of them.
    keys(&mut app, "K");
    assert!(matches!(
        app.overlay,
        Some(Overlay::Copies { copies: 3, .. })
    ));
    assert_eq!(
        app.buffer.text(),
        before,
        "nothing changes before the answer"
    );
    keys(&mut app, "a");
    let at = single_difference(&before, app.buffer.text());
    let second_block = before.rfind("row main front \"-KK-\"").unwrap();
    assert_eq!(at, second_block + "row main front \"".len());
    assert_eq!(&app.buffer.text()[at..=at], "K");
    let message = app.message.clone().unwrap();
    assert_eq!(message.kind, MessageKind::Info, "{message:?}");
    assert!(message.text.contains("in all 3 copies"), "{message:?}");
    app.settle();
    insta::assert_snapshot!(screen(&mut app));
    // The relaxation after the edit is of the edited text.
    let preview = app.relaxed.as_ref().unwrap();
    assert_eq!(preview.generation, app.generation);
    press(&mut app, KeyCode::Char('u'));
    assert_eq!(app.buffer.text(), before);
    assert!(!app.buffer.is_modified());
    ctrl(&mut app, 'r');
    assert_eq!(app.buffer.text()[at..=at].to_owned(), "K");
    ctrl(&mut app, 'z');
    assert_eq!(app.buffer.text(), before);
}

#[test]
fn moving_the_text_cursor_onto_a_symbol_moves_the_grid_cursor() {
    let mut app = open("examples/tiny_cable.knit");
    // Enter finds the unit's symbol; Tab goes to the source, at it.
    press(&mut app, KeyCode::Enter);
    press(&mut app, KeyCode::Tab);
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Right);
    assert_eq!(
        (
            app.grid.cursor.row,
            app.grid.cursor.needle,
            app.grid.cursor.bed
        ),
        (0, 3, Bed::Front)
    );
    // The back chart of the same row.
    for _ in 0.."K-\" back \"K".len() {
        press(&mut app, KeyCode::Right);
    }
    assert_eq!(
        (app.grid.cursor.needle, app.grid.cursor.bed),
        (2, Bed::Back)
    );
}

#[test]
fn an_error_typed_in_the_source_appears_in_the_diagnostics() {
    let mut app = open("examples/tiny_cable.knit");
    // Enter finds the cursor unit's symbol in the source, Tab goes there; type a bad symbol.
    press(&mut app, KeyCode::Enter);
    press(&mut app, KeyCode::Tab);
    keys(&mut app, "x");
    app.settle();
    assert!(app.check.diagnostics.iter().any(|d| d.is_error()));
    assert_eq!(app.relax, RelaxState::Blocked);
    press(&mut app, KeyCode::Esc);
    press(&mut app, KeyCode::Tab);
    press(&mut app, KeyCode::Tab);
    insta::assert_snapshot!(screen(&mut app));
    // Enter on the diagnostic jumps to its place.
    press(&mut app, KeyCode::Enter);
    let (line, _) = app.buffer.position(app.source.cursor);
    assert_eq!(
        app.buffer.line(line).trim(),
        "row main front \"x-KK-\" back \"K--K\""
    );
}

#[test]
fn the_preview_draws_the_yarns_and_the_solver_state() {
    let mut app = open("examples/tuck_mesh.knit");
    let preview = app.relaxed.as_ref().unwrap();
    assert!(preview.stats.converged, "{:?}", preview.stats);
    insta::assert_snapshot!(screen(&mut app));
    // Tab to the preview; h switches to the displacement heat map.
    for _ in 0..3 {
        press(&mut app, KeyCode::Tab);
    }
    keys(&mut app, "h");
    insta::assert_snapshot!("heat_map", screen(&mut app));
}

#[test]
fn help_lists_every_key() {
    let mut app = open("examples/tiny_cable.knit");
    press(&mut app, KeyCode::Char('?'));
    assert_eq!(app.overlay, Some(Overlay::Help { top: 0 }));
    insta::assert_snapshot!(screen(&mut app));
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.overlay, None);
}

#[test]
fn quitting_with_unsaved_changes_asks_first() {
    let mut app = open("examples/tiny_cable.knit");
    keys(&mut app, "Ta");
    ctrl(&mut app, 'q');
    assert_eq!(app.overlay, Some(Overlay::Quit));
    assert!(!app.should_quit());
    insta::assert_snapshot!(screen(&mut app));
    press(&mut app, KeyCode::Esc);
    assert!(!app.should_quit());
    ctrl(&mut app, 'q');
    keys(&mut app, "d");
    assert!(app.should_quit());
    // Without changes, quitting does not ask.
    let mut clean = open("examples/tiny_cable.knit");
    ctrl(&mut clean, 'q');
    assert!(clean.should_quit());
}

#[test]
fn any_terminal_size_draws_without_panicking() {
    let mut app = open("examples/cable2x2.knit");
    press(&mut app, KeyCode::Char('?'));
    for (width, height) in [(1, 1), (10, 5), (30, 10), (80, 24), (250, 70)] {
        for _ in 0..2 {
            let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
            terminal.draw(|frame| draw(frame, &mut app)).unwrap();
            press(&mut app, KeyCode::Char('?'));
        }
    }
}

#[test]
fn every_unit_of_every_example_maps_to_its_symbol_in_the_source() {
    for entry in std::fs::read_dir("examples").unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let compiled = knitc::compile("x.knit", text.as_bytes());
        let diagram = compiled.diagram.unwrap();
        for row in 0..diagram.rows.len() {
            for bed in [Bed::Front, Bed::Back] {
                for needle in 1..=diagram.wales {
                    let op = diagram.row_ops(row, bed)[needle as usize - 1];
                    match locate(&compiled.syntax, &diagram, row, bed, needle) {
                        Some(Place::Symbol(symbol)) => assert_eq!(
                            text[symbol.offset..].chars().next(),
                            Some(op.symbol()),
                            "{path:?} row {row} {bed:?} {needle}"
                        ),
                        Some(Place::NoChart { .. }) => assert_eq!(op, Op::Float),
                        None => panic!("{path:?} row {row} {bed:?} {needle} not found"),
                    }
                }
            }
        }
    }
}

#[test]
fn a_stitch_on_a_bed_without_a_chart_adds_one() {
    let dir = scratch("chart");
    let path = dir.join("jersey.knit");
    std::fs::copy("examples/jersey.knit", &path).unwrap();
    let mut app = open(path.to_str().unwrap());
    press(&mut app, KeyCode::Char('b'));
    let before = app.buffer.text().to_owned();
    let with_chart = "row main front \"K\" * 24 back \"K-----------------------\"";
    // Every copy of the repeated row, or only this one (the repeat split around it).
    keys(&mut app, "Ka");
    assert!(
        app.buffer
            .text()
            .contains(&format!("repeat 30 {{\n  {with_chart}\n}}"))
    );
    app.settle();
    assert!(app.check.clean);
    ctrl(&mut app, 'z');
    keys(&mut app, "Ko");
    assert!(
        app.buffer.text().ends_with(&format!(
            "\n{with_chart}\nrepeat 29 {{\n  row main front \"K\" * 24\n}}\n"
        )),
        "{}",
        app.buffer.text()
    );
    app.settle();
    assert!(app.check.clean);
    ctrl(&mut app, 'z');
    assert_eq!(app.buffer.text(), before);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_click_places_the_grid_cursor_and_the_wheel_scrolls() {
    let mut app = open("examples/tuck_mesh.knit");
    screen(&mut app);
    let grid = app.grid.area;
    // Row 2 is the second line from the bottom of the rows; needle 3's back unit.
    let line = app.grid.row_display_line(1) - app.grid.view.top;
    let margin = 2 + 3;
    let x = grid.x + margin + 2 * 3 + 1;
    let y = grid.y + knitc::tui::grid::HEADER + line as u16;
    let click = MouseEvent {
        kind: MouseEventKind::Down(MouseButton::Left),
        column: x,
        row: y,
        modifiers: KeyModifiers::NONE,
    };
    app.handle_event(&Event::Mouse(click), Instant::now());
    assert_eq!(
        (
            app.grid.cursor.row,
            app.grid.cursor.needle,
            app.grid.cursor.bed
        ),
        (1, 3, Bed::Back)
    );
    let top = app.grid.view.top;
    let wheel = MouseEvent {
        kind: MouseEventKind::ScrollUp,
        ..click
    };
    app.handle_event(&Event::Mouse(wheel), Instant::now());
    assert_eq!(app.grid.view.top, top.saturating_sub(3));
}

#[test]
fn saving_is_atomic_and_a_recovery_file_is_offered_back() {
    let dir = scratch("save");
    let path = dir.join("cable.knit");
    std::fs::copy("examples/tiny_cable.knit", &path).unwrap();
    let original = std::fs::read_to_string(&path).unwrap();
    let mut app = open(path.to_str().unwrap());
    keys(&mut app, "Ka");
    let edited = app.buffer.text().to_owned();
    // A crash or a signal writes the buffer beside the file, which is left alone.
    let recovery = app.write_recovery().unwrap().unwrap();
    assert_eq!(recovery, dir.join("cable.knit.recover"));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), original);
    let mut again = open(path.to_str().unwrap());
    assert!(matches!(again.overlay, Some(Overlay::Recover { .. })));
    keys(&mut again, "r");
    assert_eq!(again.buffer.text(), edited);
    assert!(again.buffer.is_modified());
    ctrl(&mut again, 's');
    assert!(!again.buffer.is_modified());
    assert_eq!(std::fs::read_to_string(&path).unwrap(), edited);
    assert!(
        !recovery.exists(),
        "a restored recovery file is removed once saved"
    );
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "no temporary file is left: {names:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_file_that_does_not_exist_starts_from_a_clean_template() {
    let dir = scratch("new");
    let path = dir.join("fresh.knit");
    let mut app = open(path.to_str().unwrap());
    assert!(app.check.clean, "{:?}", app.check.diagnostics);
    assert!(app.check.diagnostics.is_empty());
    assert!(app.buffer.is_modified());
    assert!(app.buffer.text().contains("pattern \"fresh\""));
    assert!(!path.exists());
    ctrl(&mut app, 's');
    assert!(path.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn rows_that_form_one_course_are_wrapped_in_a_course_block_with_one_key() {
    let path = "tests/bad/warn_one_course_interlock.knit";
    let original = std::fs::read_to_string(path).unwrap();
    let rows =
        "  row a front \"K-\" * 4 back \"-K\" * 4\n  row a front \"-K\" * 4 back \"K-\" * 4\n";
    let wrapped = "  course {\n    row a front \"K-\" * 4 back \"-K\" * 4\n    \
                   row a front \"-K\" * 4 back \"K-\" * 4\n  }\n";
    assert!(original.contains(rows), "{original}");
    let mut app = open(path);
    assert_eq!(
        app.check.diagnostics.len(),
        1,
        "{:?}",
        app.check.diagnostics
    );
    assert_eq!(app.check.diagnostics[0].code, "knit::one_course");
    press(&mut app, KeyCode::Tab);
    press(&mut app, KeyCode::Tab);
    let shown = screen(&mut app);
    assert!(
        shown.contains("warning     7:3  [f] these 2 rows knit no needle twice"),
        "{shown}"
    );
    keys(&mut app, "f");
    assert_eq!(app.buffer.text(), original.replace(rows, wrapped));
    assert!(
        app.check.diagnostics.is_empty(),
        "{:?}",
        app.check.diagnostics
    );
    assert_eq!(
        app.message.as_ref().unwrap().text,
        "wrapped lines 7-8 in `course { }` (u undoes)"
    );
    // Nothing is left to fix, and u undoes the wrap in one step.
    let fixed = app.buffer.text().to_owned();
    keys(&mut app, "f");
    assert_eq!(app.buffer.text(), fixed);
    keys(&mut app, "u");
    assert_eq!(app.buffer.text(), original);
    assert_eq!(app.check.diagnostics.len(), 1);
    // A warning without a fix says so and changes nothing.
    let mut apart = open("tests/bad/warn_one_course_across_repeat.knit");
    let before = apart.buffer.text().to_owned();
    press(&mut apart, KeyCode::Tab);
    press(&mut apart, KeyCode::Tab);
    keys(&mut apart, "f");
    assert_eq!(apart.buffer.text(), before);
    assert!(apart.message.as_ref().unwrap().text.contains("no fix"));
}

#[test]
fn export_and_render_commands_write_the_relaxed_state() {
    let dir = scratch("export");
    let mut app = open("examples/tiny_tuck.knit");
    for (command, file) in [
        ("export", "out.obj"),
        ("render", "out.png"),
        ("export", "out.json"),
    ] {
        press(&mut app, KeyCode::Char(':'));
        keys(&mut app, &format!("{command} {}", dir.join(file).display()));
        press(&mut app, KeyCode::Enter);
        app.settle();
        let message = app.message.clone().unwrap();
        assert_eq!(message.kind, MessageKind::Info, "{message:?}");
        assert!(message.text.starts_with("wrote"), "{message:?}");
        assert!(dir.join(file).exists());
    }
    assert!(dir.join("out.mtl").exists());
    press(&mut app, KeyCode::Char(':'));
    keys(&mut app, "export out.stl");
    press(&mut app, KeyCode::Enter);
    assert_eq!(app.message.clone().unwrap().kind, MessageKind::Error);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// tmux, or a note that the test is skipped (a failure under `CI=true`).
pub(crate) fn tmux_available() -> bool {
    let available = Command::new("tmux")
        .arg("-V")
        .output()
        .is_ok_and(|o| o.status.success());
    if !available {
        crate::missing_tool("tmux", "the real editor in a terminal");
    }
    available
}

/// Starts `knitc edit FILE` in a detached tmux session `edit` of 120 × 40 on `socket`.
pub(crate) fn start_editor(socket: &str, path: &Path) {
    start_editor_sized(socket, path, (120, 40));
}

/// Starts `knitc edit FILE` in a detached tmux session `edit` of `size` (columns, lines).
pub(crate) fn start_editor_sized(socket: &str, path: &Path, size: (u16, u16)) {
    let (columns, lines) = (size.0.to_string(), size.1.to_string());
    let command = format!(
        "'{}' edit '{}'",
        env!("CARGO_BIN_EXE_knitc"),
        path.display()
    );
    let started = tmux(
        socket,
        &[
            "new-session",
            "-d",
            "-s",
            "edit",
            "-x",
            &columns,
            "-y",
            &lines,
            &command,
        ],
    );
    assert!(started.status.success(), "{started:?}");
}

/// Runs tmux on a private server.
pub(crate) fn tmux(socket: &str, args: &[&str]) -> std::process::Output {
    Command::new("tmux")
        .args(["-L", socket, "-f", "/dev/null"])
        .args(args)
        .output()
        .unwrap()
}

/// Waits until the pane shows `text`; the last screen when it never does.
pub(crate) fn wait_for_screen(socket: &str, text: &str) -> Result<String, String> {
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        let shown = tmux(socket, &["capture-pane", "-p", "-t", "edit"]);
        let shown = String::from_utf8_lossy(&shown.stdout).into_owned();
        if shown.contains(text) {
            return Ok(shown);
        }
        if Instant::now() > deadline {
            return Err(shown);
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

#[test]
fn the_real_editor_in_tmux_sets_a_float_to_a_loop_saves_and_quits() {
    if !tmux_available() {
        return;
    }
    let dir = scratch("tmux");
    let path = dir.join("cable.knit");
    std::fs::copy("examples/tiny_cable.knit", &path).unwrap();
    let before = std::fs::read_to_string(&path).unwrap();
    let socket = format!("knitc-test-{}", std::process::id());
    start_editor(&socket, &path);
    let steps = (|| {
        wait_for_screen(&socket, "row 1 · needle 1 · front")?;
        tmux(&socket, &["send-keys", "-t", "edit", "-l", "K"]);
        wait_for_screen(&socket, "[a] change all 3")?;
        tmux(&socket, &["send-keys", "-t", "edit", "-l", "a"]);
        wait_for_screen(&socket, "[+]")?;
        tmux(&socket, &["send-keys", "-t", "edit", "C-s"]);
        wait_for_screen(&socket, "saved")?;
        tmux(&socket, &["send-keys", "-t", "edit", "C-q"]);
        let deadline = Instant::now() + Duration::from_secs(20);
        while tmux(&socket, &["has-session", "-t", "edit"])
            .status
            .success()
        {
            if Instant::now() > deadline {
                return Err("the editor did not quit".to_owned());
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        Ok(())
    })();
    tmux(&socket, &["kill-server"]);
    if let Err(screen) = steps {
        panic!("the editor did not get there; the screen was:\n{screen}");
    }
    let after = std::fs::read_to_string(&path).unwrap();
    let at = single_difference(&before, &after);
    assert_eq!(at, before.find("\"-KK-\"").unwrap() + 1);
    assert_eq!(&after[at..=at], "K");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_real_editor_killed_by_a_signal_keeps_the_unsaved_text_for_next_time() {
    if !tmux_available() {
        return;
    }
    let dir = scratch("signal");
    let path = dir.join("cable.knit");
    std::fs::copy("examples/tiny_cable.knit", &path).unwrap();
    let before = std::fs::read_to_string(&path).unwrap();
    let socket = format!("knitc-signal-{}", std::process::id());
    start_editor(&socket, &path);
    let recovery = dir.join("cable.knit.recover");
    let steps = (|| {
        wait_for_screen(&socket, "row 1 · needle 1 · front")?;
        tmux(&socket, &["send-keys", "-t", "edit", "-l", "T"]);
        wait_for_screen(&socket, "[a] change all 3")?;
        tmux(&socket, &["send-keys", "-t", "edit", "-l", "a"]);
        wait_for_screen(&socket, "[+]")?;
        let pid = tmux(
            &socket,
            &["display-message", "-p", "-t", "edit", "#{pane_pid}"],
        );
        let pid = String::from_utf8_lossy(&pid.stdout).trim().to_owned();
        let killed = Command::new("kill").args(["-TERM", &pid]).status().unwrap();
        assert!(killed.success(), "kill {pid}");
        let deadline = Instant::now() + Duration::from_secs(20);
        while !recovery.exists() {
            if Instant::now() > deadline {
                return Err("no recovery file was written".to_owned());
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        Ok(())
    })();
    tmux(&socket, &["kill-server"]);
    if let Err(screen) = steps {
        panic!("the editor did not get there; the screen was:\n{screen}");
    }
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        before,
        "the file is untouched"
    );
    let recovered = std::fs::read_to_string(&recovery).unwrap();
    let at = single_difference(&before, &recovered);
    assert_eq!(&recovered[at..=at], "T");
    // The next editor offers it back.
    let again = open(path.to_str().unwrap());
    assert!(matches!(again.overlay, Some(Overlay::Recover { .. })));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn no_key_moves_the_focus_or_does_nothing_silently() {
    let mut app = open("examples/tiny_cable.knit");
    let before = app.buffer.text().to_owned();
    // Enter says where the unit is written and keeps the focus: the next K sets a stitch.
    press(&mut app, KeyCode::Enter);
    assert_eq!(app.focus, Pane::Grid);
    let message = app.message.clone().unwrap();
    assert!(message.text.starts_with("written on line "), "{message:?}");
    keys(&mut app, "Ka");
    assert_eq!(app.focus, Pane::Grid);
    assert_eq!(
        app.buffer.text().len(),
        before.len(),
        "a stitch, not a typed letter"
    );
    // A key of another pane says where it works.
    keys(&mut app, "v");
    let message = app.message.clone().unwrap();
    assert!(message.text.contains("preview"), "{message:?}");
    // The hint bar follows the focus.
    app.message = None;
    let grid_hint = screen(&mut app);
    assert!(grid_hint.contains("K T - set"), "{grid_hint}");
    press(&mut app, KeyCode::Tab);
    let source_hint = screen(&mut app);
    assert!(source_hint.contains("then : for commands"), "{source_hint}");
}

#[test]
fn the_preview_shows_the_back_mirrored_with_v() {
    let mut app = open("examples/tiny_cable.knit");
    for _ in 0..3 {
        press(&mut app, KeyCode::Tab);
    }
    assert_eq!(app.focus, Pane::Preview);
    let front = screen(&mut app);
    assert!(front.contains("· front ·"), "{front}");
    keys(&mut app, "v");
    assert!(app.preview.back);
    let back = screen(&mut app);
    assert!(back.contains("· back ·"), "{back}");
    insta::assert_snapshot!("preview_back", back);
    keys(&mut app, "v");
    assert_eq!(screen(&mut app), front);
}

#[test]
fn rows_are_added_duplicated_and_deleted_from_the_grid_as_whole_lines() {
    let mut app = open("examples/tiny_tuck.knit");
    let before = app.buffer.text().to_owned();
    let count = |app: &App, line: &str| app.buffer.text().matches(line).count();
    // Row 2 ("KTKK") duplicated: the copy is row 3, and the cursor is on it.
    keys(&mut app, "kY");
    app.settle();
    assert_eq!(count(&app, "row main front \"KTKK\"\n"), 3);
    assert_eq!(app.diagram.as_ref().unwrap().rows.len(), 5);
    assert_eq!(app.grid.cursor.row, 2);
    // Deleting it gives the text back, byte for byte.
    keys(&mut app, "D");
    assert_eq!(app.buffer.text(), before);
    assert_eq!(app.grid.cursor.row, 1);
    // A plain row above row 2.
    keys(&mut app, "o");
    app.settle();
    let diagram = app.diagram.clone().unwrap();
    assert_eq!(diagram.rows.len(), 5);
    assert!(
        diagram
            .row_ops(2, Bed::Front)
            .iter()
            .all(|&op| op == Op::Knit),
        "the new row 3 is all loops"
    );
    assert_eq!(count(&app, "row main front \"KKKK\"\n"), 3);
    let message = app.message.clone().unwrap();
    assert!(message.text.contains("added a row"), "{message:?}");
    press(&mut app, KeyCode::Char('u'));
    assert_eq!(app.buffer.text(), before);
}

#[test]
fn the_cursor_visits_the_transfer_lines_and_says_what_happens_there() {
    let mut app = open("examples/tiny_cable.knit");
    let diagram = app.diagram.clone().unwrap();
    let before = (1..=diagram.rows.len())
        .find(|&row| !diagram.events_before(row).is_empty())
        .expect("the tiny cable has transfers");
    for _ in 0..before {
        press(&mut app, KeyCode::Up);
    }
    assert_eq!(
        app.grid.events,
        Some(before),
        "stopped on the transfer line"
    );
    assert_eq!(app.grid.cursor.row, before - 1);
    let message = app.message.clone().unwrap();
    assert!(
        message
            .text
            .starts_with(&format!("before row {}: ", before + 1))
            && message.text.contains(" → "),
        "{message:?}"
    );
    insta::assert_snapshot!("transfer_line", screen(&mut app));
    let text = app.buffer.text().to_owned();
    keys(&mut app, "K");
    assert_eq!(app.buffer.text(), text, "no stitch on a transfer line");
    assert!(
        app.message
            .clone()
            .unwrap()
            .text
            .contains("transfers and racks")
    );
    press(&mut app, KeyCode::Enter);
    assert!(
        app.message
            .clone()
            .unwrap()
            .text
            .starts_with("written from line")
    );
    press(&mut app, KeyCode::Up);
    assert_eq!((app.grid.events, app.grid.cursor.row), (None, before));
    press(&mut app, KeyCode::Down);
    assert_eq!(app.grid.events, Some(before));
}

/// The editor names the front end's `knit::one_course` as the cause of a relaxation that
/// fails on a full cardigan written row by row, as `knitc relax` does.
#[test]
fn the_editor_names_rows_written_as_courses_of_their_own_as_the_cause() {
    let path = std::env::temp_dir().join(format!("knitc-tui-cardigan-{}.knit", std::process::id()));
    std::fs::write(&path, crate::cli::ROW_BY_ROW_CARDIGAN).unwrap();
    let app = open(path.to_str().unwrap());
    let codes: Vec<&str> = app.all_diagnostics().map(|d| d.code).collect();
    assert!(codes.contains(&"knit::one_course"), "{codes:?}");
    let failed = app
        .pipeline_diagnostics
        .iter()
        .find(|d| d.code == "knit::diverged" || d.code == "knit::not_converged")
        .unwrap_or_else(|| panic!("{:#?}", app.pipeline_diagnostics));
    let help = failed.help.as_deref().unwrap_or_default();
    assert!(
        help.starts_with("rows written as courses of their own"),
        "{help}"
    );
    let _ = std::fs::remove_file(path);
}
