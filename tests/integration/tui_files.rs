//! The editor and the file on disk: saves that ask before replacing a read-only file or one
//! changed by another program, keep the mode, and `:w FILE`; the autosaved recovery file; the
//! real binary hung up in tmux; and the preview as a function of the text (edit + undo gives
//! `knitc relax`'s result).

use std::os::unix::fs::PermissionsExt;
use std::process::Command;
use std::time::{Duration, Instant};

use crossterm::event::KeyCode;
use knitc::relax::{self, RelaxOptions};
use knitc::tui::app::{MessageKind, Overlay};
use knitc::tui::file::{AUTOSAVE, Conflict};

use super::tui::{
    ctrl, keys, open, press, scratch, single_difference, start_editor, tmux, tmux_available,
    wait_for_screen,
};

#[test]
fn a_save_asks_before_replacing_a_changed_or_read_only_file_and_keeps_its_mode() {
    let dir = scratch("conflict");
    let path = dir.join("cable.knit");
    std::fs::copy("examples/tiny_cable.knit", &path).unwrap();
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o640)).unwrap();
    let mut app = open(path.to_str().unwrap());
    keys(&mut app, "Ka");
    let edited = app.buffer.text().to_owned();
    std::fs::write(&path, "# another program's version\n").unwrap();
    ctrl(&mut app, 's');
    assert!(
        matches!(
            &app.overlay,
            Some(Overlay::Overwrite {
                conflict: Conflict::ChangedOnDisk,
                ..
            })
        ),
        "{:?}",
        app.overlay
    );
    press(&mut app, KeyCode::Esc);
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        "# another program's version\n"
    );
    assert!(app.buffer.is_modified());
    ctrl(&mut app, 's');
    keys(&mut app, "y");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), edited);
    let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o640, "{mode:o}");
    // A read-only file: asked again, and it stays read-only after the save.
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o444)).unwrap();
    keys(&mut app, "Ta");
    ctrl(&mut app, 's');
    assert!(matches!(
        &app.overlay,
        Some(Overlay::Overwrite {
            conflict: Conflict::ReadOnly,
            ..
        })
    ));
    keys(&mut app, "y");
    assert!(!app.buffer.is_modified());
    assert_eq!(std::fs::read_to_string(&path).unwrap(), app.buffer.text());
    let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o444, "{mode:o}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn save_as_writes_beside_the_file_and_goes_on_editing_the_copy() {
    let dir = scratch("save-as");
    let path = dir.join("cable.knit");
    std::fs::copy("examples/tiny_cable.knit", &path).unwrap();
    let original = std::fs::read_to_string(&path).unwrap();
    let mut app = open(path.to_str().unwrap());
    keys(&mut app, "Ka");
    press(&mut app, KeyCode::Char(':'));
    keys(&mut app, "w copy.knit");
    press(&mut app, KeyCode::Enter);
    let copy = std::path::absolute(dir.join("copy.knit")).unwrap();
    let message = app.message.clone().unwrap();
    assert!(
        message.text.contains(&copy.display().to_string()),
        "{message:?}"
    );
    assert_eq!(std::fs::read_to_string(&copy).unwrap(), app.buffer.text());
    assert_eq!(std::fs::read_to_string(&path).unwrap(), original);
    assert_eq!(app.path, copy);
    // Saving under the name of a file that exists asks first.
    press(&mut app, KeyCode::Char(':'));
    keys(&mut app, &format!("w {}", path.display()));
    press(&mut app, KeyCode::Enter);
    assert!(matches!(
        &app.overlay,
        Some(Overlay::Overwrite {
            conflict: Conflict::Exists,
            ..
        })
    ));
    press(&mut app, KeyCode::Esc);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), original);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn unsaved_text_is_autosaved_to_the_recovery_file_a_few_seconds_after_an_edit() {
    let dir = scratch("autosave");
    let path = dir.join("cable.knit");
    std::fs::copy("examples/tiny_cable.knit", &path).unwrap();
    let recovery = dir.join("cable.knit.recover");
    let mut app = open(path.to_str().unwrap());
    let edited_at = Instant::now();
    keys(&mut app, "Ka");
    app.settle();
    app.tick(edited_at + AUTOSAVE / 2);
    assert!(!recovery.exists(), "not before the quiet time");
    app.tick(edited_at + AUTOSAVE + Duration::from_millis(100));
    assert_eq!(
        std::fs::read_to_string(&recovery).unwrap(),
        app.buffer.text()
    );
    // Back to the saved text: the recovery file goes.
    ctrl(&mut app, 'z');
    app.tick(Instant::now() + AUTOSAVE + Duration::from_millis(100));
    assert!(!recovery.exists());
    keys(&mut app, "Ka");
    app.tick(Instant::now() + AUTOSAVE + Duration::from_millis(100));
    assert!(recovery.exists());
    ctrl(&mut app, 's');
    assert_eq!(app.message.clone().unwrap().kind, MessageKind::Info);
    assert!(!recovery.exists(), "a save removes it");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_edit_and_its_undo_give_the_relaxation_of_knitc_relax() {
    let text = std::fs::read_to_string("examples/tuck_mesh.knit").unwrap();
    let compiled = knitc::compile("examples/tuck_mesh.knit", text.as_bytes());
    let model = knitc::model::build(&compiled.diagram.unwrap())
        .model
        .unwrap();
    let cli = relax::relax(&model, &RelaxOptions::default());
    let mut app = open("examples/tuck_mesh.knit");
    assert_eq!(*app.relaxed.as_ref().unwrap().positions, cli.positions);
    // Row 9, needle 4: a tuck of the band becomes a loop (as in the issue: K, then Ctrl-Z).
    keys(&mut app, &"k".repeat(8));
    keys(&mut app, &"l".repeat(6));
    keys(&mut app, "Ka");
    app.settle();
    let edited = app.relaxed.clone().unwrap();
    assert_ne!(
        *edited.positions, cli.positions,
        "the edit changed the fabric"
    );
    ctrl(&mut app, 'z');
    app.settle();
    assert_eq!(app.buffer.text(), text);
    let undone = app.relaxed.as_ref().unwrap();
    assert_eq!(undone.generation, app.generation);
    // Relaxed from the edit's equilibrium, it ends where the command line's run from the
    // initial state ends (version 2 has one equilibrium, and both are placed on the initial
    // state), in fewer steps.
    let distance = undone
        .positions
        .iter()
        .zip(&cli.positions)
        .map(|(a, b)| {
            ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
        })
        .fold(0.0, f64::max)
        / model.params.wale_pitch;
    assert!(distance < 1e-6, "{distance} pitches");
    assert!(
        undone.stats.steps < cli.stats.steps,
        "{} ≥ {}",
        undone.stats.steps,
        cli.stats.steps
    );
}

#[test]
fn an_export_during_a_relaxation_waits_for_it_and_shows_the_full_path() {
    let dir = scratch("export-wait");
    let path = dir.join("tuck.knit");
    std::fs::copy("examples/tiny_tuck.knit", &path).unwrap();
    let mut app = open(path.to_str().unwrap());
    keys(&mut app, "T");
    // The edit's relaxation has not run yet (the synchronous pipeline runs it in `settle`).
    press(&mut app, KeyCode::Char(':'));
    keys(&mut app, "export out.json");
    press(&mut app, KeyCode::Enter);
    let out = std::path::absolute(dir.join("out.json")).unwrap();
    assert!(!out.exists());
    let waiting = app.message.clone().unwrap();
    assert!(waiting.text.contains("when the relaxation"), "{waiting:?}");
    app.settle();
    let message = app.message.clone().unwrap();
    assert_eq!(
        message.text.split(" (").next().unwrap(),
        format!("wrote {}", out.display()),
        "{message:?}"
    );
    assert_eq!(app.relaxed.as_ref().unwrap().generation, app.generation);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_real_editor_hung_up_in_tmux_keeps_the_text_and_offers_it_back() {
    if !tmux_available() {
        return;
    }
    let dir = scratch("hangup");
    let path = dir.join("cable.knit");
    std::fs::copy("examples/tiny_cable.knit", &path).unwrap();
    let before = std::fs::read_to_string(&path).unwrap();
    let socket = format!("knitc-hangup-{}", std::process::id());
    let recovery = dir.join("cable.knit.recover");
    start_editor(&socket, &path);
    let steps = (|| {
        wait_for_screen(&socket, "row 1 · needle 1 · front")?;
        let pid = tmux(
            &socket,
            &["display-message", "-p", "-t", "edit", "#{pane_pid}"],
        );
        let pid = String::from_utf8_lossy(&pid.stdout).trim().to_owned();
        tmux(&socket, &["send-keys", "-t", "edit", "-l", "T"]);
        wait_for_screen(&socket, "[a] change all 3")?;
        tmux(&socket, &["send-keys", "-t", "edit", "-l", "a"]);
        wait_for_screen(&socket, "[+]")?;
        // Closing the terminal: the editor gets SIGHUP and its input ends.
        tmux(&socket, &["kill-session", "-t", "edit"]);
        let deadline = Instant::now() + Duration::from_secs(20);
        while !recovery.exists()
            || Command::new("kill")
                .args(["-0", &pid])
                .status()
                .unwrap()
                .success()
        {
            if Instant::now() > deadline {
                return Err(format!(
                    "after the hangup: recovery file {}, editor {pid} still running",
                    recovery.exists()
                ));
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        // Opened again, it offers the text back; `r` restores it and Ctrl-S saves it.
        start_editor(&socket, &path);
        wait_for_screen(&socket, "Recovery file")?;
        tmux(&socket, &["send-keys", "-t", "edit", "-l", "r"]);
        wait_for_screen(&socket, "restored")?;
        tmux(&socket, &["send-keys", "-t", "edit", "C-s"]);
        wait_for_screen(&socket, "saved")?;
        Ok(())
    })();
    tmux(&socket, &["kill-server"]);
    if let Err(screen) = steps {
        panic!("the editor did not get there; the screen was:\n{screen}");
    }
    let after = std::fs::read_to_string(&path).unwrap();
    let at = single_difference(&before, &after);
    assert_eq!(&after[at..=at], "T");
    assert!(!recovery.exists(), "the saved recovery file is removed");
    std::fs::remove_dir_all(&dir).unwrap();
}
