//! The editor at 80 × 24, the smallest usual terminal: every pane, the help (which scrolls)
//! and the questions (which wrap) fit, pinned by `TestBackend` screen snapshots, and the real
//! binary in an 80 × 24 tmux window.

use crossterm::event::KeyCode;
use knitc::tui::app::Overlay;
use knitc::tui::draw;
use ratatui::Terminal;
use ratatui::backend::TestBackend;

use super::tui::{
    ctrl, keys, open, press, scratch, start_editor_sized, tmux, tmux_available, wait_for_screen,
};

/// The screen at 80 × 24 as text, the yarns sampled for it.
pub(crate) fn small_screen(app: &mut knitc::tui::App) -> String {
    let mut terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
    terminal.draw(|frame| draw(frame, app)).unwrap();
    app.settle();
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

/// Every line of a captured 80 × 24 screen, checked: 24 lines, none wider than 80 columns.
fn lines_of(screen: &str) -> Vec<String> {
    let lines: Vec<String> = screen.lines().map(str::to_owned).collect();
    assert_eq!(lines.len(), 24, "{screen}");
    for line in &lines {
        assert!(line.chars().count() <= 80, "{line}");
    }
    lines
}

/// The line holding a box's bottom-left corner `corner`, below the line holding `top`.
fn box_closes(lines: &[String], top: char, corner: char) -> bool {
    let Some(first) = lines.iter().position(|l| l.contains(top)) else {
        return false;
    };
    lines[first + 1..].iter().any(|l| l.contains(corner))
}

#[test]
fn the_real_editor_at_80_by_24_shows_every_pane_the_help_and_the_questions_whole() {
    if !tmux_available() {
        return;
    }
    let dir = scratch("small");
    let path = dir.join("tuck.knit");
    std::fs::copy("examples/tuck_mesh.knit", &path).unwrap();
    let socket = format!("knitc-small-{}", std::process::id());
    start_editor_sized(&socket, &path, (80, 24));
    let mut seen = Vec::new();
    let steps = (|| {
        // The panes: the grid with its legend, the source, the diagnostics, the preview, and
        // the hint bar on the last line.
        let main = wait_for_screen(&socket, "converged")?;
        let lines = lines_of(&main);
        for pane in ["Grid", "Source", "Diagnostics", "Preview"] {
            if !main.contains(pane) {
                return Err(format!("no {pane} pane:\n{main}"));
            }
        }
        if !main.contains("f front b back")
            || !main.contains("┌│└ course")
            || !lines[23].contains("? help")
        {
            return Err(main);
        }
        seen.push(main);
        // The help: its frame says it scrolls, and its last line can be reached.
        tmux(&socket, &["send-keys", "-t", "edit", "?"]);
        let help = wait_for_screen(&socket, "Keys · knitc edit")?;
        if !help.contains("PgUp PgDn scroll") || !box_closes(&lines_of(&help), '╔', '╚') {
            return Err(help);
        }
        seen.push(help);
        tmux(&socket, &["send-keys", "-t", "edit", "End"]);
        let end = wait_for_screen(&socket, "other keys close.")?;
        if !box_closes(&lines_of(&end), '╔', '╚') {
            return Err(end);
        }
        seen.push(end);
        tmux(&socket, &["send-keys", "-t", "edit", "Escape"]);
        // The question before editing a repeated stitch: its answers and its bottom line.
        tmux(&socket, &["send-keys", "-t", "edit", "-l", "T"]);
        let asked = wait_for_screen(&socket, "[Esc] cancel")?;
        if !asked.contains("192 copies") || !box_closes(&lines_of(&asked), '╔', '╚') {
            return Err(asked);
        }
        seen.push(asked);
        tmux(&socket, &["send-keys", "-t", "edit", "-l", "o"]);
        wait_for_screen(&socket, "[+]")?;
        // Closing the terminal keeps the edit; the next editor asks about it, whole.
        tmux(&socket, &["kill-session", "-t", "edit"]);
        let recovery = dir.join("tuck.knit.recover");
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(20);
        while !recovery.exists() {
            if std::time::Instant::now() > deadline {
                return Err("no recovery file".to_owned());
            }
            std::thread::sleep(std::time::Duration::from_millis(100));
        }
        start_editor_sized(&socket, &path, (80, 24));
        let recover = wait_for_screen(&socket, "Recovery file")?;
        let lines = lines_of(&recover);
        let words: Vec<&str> = lines
            .iter()
            .flat_map(|l| l.split(['║']).nth(1).unwrap_or("").split_whitespace())
            .collect();
        if !words.join(" ").contains("[Esc] open the file as it is")
            || !box_closes(&lines, '╔', '╚')
        {
            return Err(recover);
        }
        seen.push(recover);
        Ok(())
    })();
    tmux(&socket, &["kill-server"]);
    if let Err(screen) = steps {
        panic!("the editor did not get there; the screen was:\n{screen}");
    }
    assert_eq!(seen.len(), 5);
    std::fs::remove_dir_all(&dir).unwrap();
}
