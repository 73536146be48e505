//! The `:` commands: save, save as, quit, export and render (which wait for the relaxation of
//! the current text), help; and how a typed path is read.

use std::path::{Path, PathBuf};
use std::time::Instant;

use super::app::{App, MessageKind, Overlay, RelaxState};
use super::prompt::{Command, parse_command};
use super::worker::{ExportRequest, Format};

impl App {
    pub(super) fn command(&mut self, line: &str, now: Instant) {
        match parse_command(line) {
            Ok(Command::Save) => {
                self.save();
            }
            Ok(Command::Quit) => self.request_quit(),
            Ok(Command::QuitDiscarding) => self.quit = true,
            Ok(Command::SaveAs(path)) => {
                let path = self.resolve(&path);
                self.request_save(Some(path), false);
            }
            Ok(Command::SaveAndQuit) => {
                if self.request_save(None, true) {
                    self.quit = true;
                }
            }
            Ok(Command::Export(path)) => self.export(&path, false, now),
            Ok(Command::Render(path)) => self.export(&path, true, now),
            Ok(Command::Help) => self.overlay = Some(Overlay::Help { top: 0 }),
            Err(message) => self.say(MessageKind::Error, message),
        }
    }

    /// `:export` and `:render`: the file is written from the relaxed state of the current
    /// text, once its relaxation finishes; when the text has errors, from the last relaxed
    /// state, and the message says so.
    fn export(&mut self, typed: &str, picture: bool, now: Instant) {
        let Some(format) = Format::from_path(typed).filter(|f| f.is_picture() == picture) else {
            let names = if picture {
                ".png or .svg"
            } else {
                ".obj, .ply or .json"
            };
            self.say(
                MessageKind::Error,
                format!("cannot tell the format of {typed}: name it {names}"),
            );
            return;
        };
        let path = self.resolve(typed);
        self.tick(now);
        if self.relaxing() {
            self.say(
                MessageKind::Info,
                format!(
                    "{} is written when the relaxation of this text finishes",
                    path.display()
                ),
            );
            self.pending_export = Some((path, format));
        } else {
            self.write_export(path, format);
        }
    }

    /// True while the current text waits for its relaxation or is being relaxed.
    pub(super) fn relaxing(&self) -> bool {
        matches!(self.relax, RelaxState::Waiting | RelaxState::Running { .. })
    }

    pub(super) fn write_export(&mut self, path: PathBuf, format: Format) {
        let Some(preview) = &self.relaxed else {
            self.say(
                MessageKind::Error,
                format!(
                    "{} not written: no relaxation has finished (the text has errors)",
                    path.display()
                ),
            );
            return;
        };
        let note = if preview.generation == self.generation {
            String::new()
        } else {
            format!(
                " (of edit {} of this session, the last relaxed one: the current text cannot be relaxed)",
                preview.generation
            )
        };
        let request = ExportRequest {
            path: path.clone(),
            format,
            diagram: preview.diagram.clone(),
            model: preview.model.clone(),
            positions: preview.positions.clone(),
        };
        self.say(
            MessageKind::Info,
            format!("writing {}{note}…", path.display()),
        );
        self.pipeline.export(request);
    }

    /// A path typed in a command: relative ones are read from the edited file's directory
    /// (not the directory the editor was started in), made absolute to be shown.
    pub(super) fn resolve(&self, typed: &str) -> PathBuf {
        let typed = Path::new(typed);
        let joined = match self.path.parent() {
            Some(dir) if typed.is_relative() => dir.join(typed),
            _ => typed.to_path_buf(),
        };
        std::path::absolute(&joined).unwrap_or(joined)
    }
}
