//! The editor's state and its handling of keys, the mouse and the pipeline's reports. Nothing
//! here touches the terminal: it takes crossterm events and clock readings, changes the state,
//! and the components draw it; tests drive it with a `TestBackend`.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crossterm::event::{
    Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use ratatui::layout::Rect;

use super::buffer::{Applied, Buffer, ChangeKind, recovery_path, write_atomically};
use super::locate::{Place, Symbol, locate, new_chart, unit_at};
use super::prompt::{Command, CommandLine, parse_command};
use super::worker::{ExportRequest, Format, Job, Pipeline, Report};
use super::{diagnostics, grid, source};
use crate::diagnostics::{Diagnostic, SourceFile, has_errors};
use crate::diagram::{Bed, Diagram};
use crate::model::Model;
use crate::relax::RelaxStats;
use crate::syntax::ast;

/// Quiet time after typing before the file is checked and relaxed again.
pub const DEBOUNCE: Duration = Duration::from_millis(150);

/// The panes, in the order Tab visits them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pane {
    Grid,
    Source,
    Diagnostics,
    Preview,
}

impl Pane {
    const ORDER: [Pane; 4] = [Pane::Grid, Pane::Source, Pane::Diagnostics, Pane::Preview];

    fn next(self, step: isize) -> Pane {
        let at = Pane::ORDER.iter().position(|&p| p == self).unwrap_or(0) as isize;
        Pane::ORDER[(at + step).rem_euclid(Pane::ORDER.len() as isize) as usize]
    }
}

/// A unit of the grid: a 0-based diagram row, a 1-based needle, a bed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GridCursor {
    pub row: usize,
    pub needle: u32,
    pub bed: Bed,
}

/// A line of the grid, bottom to top: a knitting row, or the transfers and racks before one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GridLine {
    Row(usize),
    /// The events before this row (`rows.len()` for those after the last row).
    Events(usize),
}

/// What is drawn over the panes and takes the keys.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Overlay {
    Help,
    Command(CommandLine),
    /// Quitting with unsaved changes.
    Quit,
    /// A recovery file was found when the file was opened.
    Recover {
        path: PathBuf,
        text: String,
    },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MessageKind {
    Info,
    Warning,
    Error,
}

/// The status bar's message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Message {
    pub kind: MessageKind,
    pub text: String,
}

/// Where the relaxation of the current text stands.
#[derive(Clone, Debug, PartialEq)]
pub enum RelaxState {
    /// An edit waits for the quiet time.
    Waiting,
    /// The file has errors: nothing to relax.
    Blocked,
    Running {
        step: u64,
        max_steps: u64,
        residual: f64,
    },
    /// Finished; the preview holds the result.
    Done,
    /// The model could not be built, or the relaxation diverged (see the diagnostics).
    Failed,
    Crashed,
}

/// The relaxed state the preview draws and `:export` writes.
#[derive(Clone, Debug)]
pub struct Preview {
    pub generation: u64,
    pub diagram: Arc<Diagram>,
    pub model: Arc<Model>,
    pub positions: Arc<Vec<[f64; 3]>>,
    pub stats: RelaxStats,
    pub warm_masses: usize,
}

/// The last check of the text.
#[derive(Debug)]
pub struct Check {
    /// The edit it checked.
    pub generation: u64,
    pub source: SourceFile,
    pub syntax: ast::File,
    pub diagnostics: Vec<Diagnostic>,
    pub clean: bool,
}

/// Scroll position of the grid: the top display line and the first needle shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GridView {
    pub top: usize,
    pub left: u32,
    /// Scroll to the cursor at the next frame.
    pub follow: bool,
}

/// What the source pane scrolls to at the next frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Follow {
    Nothing,
    /// The text cursor.
    Cursor,
    /// The symbol of the grid cursor's unit.
    Unit,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SourceView {
    pub top: usize,
    pub left: usize,
    pub follow: Follow,
}

/// How the preview draws the relaxed state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PreviewMode {
    /// Every mass at its relaxed position over its nominal one.
    Masses,
    /// The displacement of the masses at their nominal places, shaded.
    HeatMap,
}

/// The panes' inner areas in the last frame, for the mouse.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Areas {
    pub grid: Rect,
    pub source: Rect,
    pub diagnostics: Rect,
    pub preview: Rect,
}

/// The whole editor.
pub struct App {
    pub path: PathBuf,
    /// The file name as given, shown and used in diagnostics.
    pub name: String,
    pub buffer: Buffer,
    pub focus: Pane,
    pub grid_cursor: GridCursor,
    pub grid_view: GridView,
    /// Byte offset of the text cursor.
    pub source_cursor: usize,
    /// The column Up and Down keep to.
    goal_column: Option<usize>,
    pub source_view: SourceView,
    pub selected_diagnostic: usize,
    pub diagnostics_top: usize,
    pub check: Check,
    /// The last clean diagram (of `diagram_generation`), drawn by the grid.
    pub diagram: Option<Arc<Diagram>>,
    pub diagram_generation: u64,
    /// Bottom to top.
    pub grid_lines: Vec<GridLine>,
    /// Index in `grid_lines` of each row.
    row_lines: Vec<usize>,
    /// Counts the edits; checks, jobs and previews carry the one they are of.
    pub generation: u64,
    check_due: Option<Instant>,
    relax_due: Option<Instant>,
    pipeline: Pipeline,
    pub relax: RelaxState,
    pub preview: Option<Preview>,
    pub preview_mode: PreviewMode,
    /// From building the model and relaxing it.
    pub pipeline_diagnostics: Vec<Diagnostic>,
    pub message: Option<Message>,
    pub overlay: Option<Overlay>,
    pub areas: Areas,
    /// The recovery file was restored into the buffer (a save then removes it).
    recovery_restored: bool,
    quit: bool,
}

/// The text a new file starts with.
pub fn template(pattern: &str) -> String {
    format!(
        "# {pattern}: a new pattern. Each row lists one symbol per needle, wale 1 first:\n\
         # K loop, T tuck, - float. Rows are knitted bottom to top (docs/language.md).\n\
         \n\
         pattern \"{pattern}\"\n\
         gating interlock\n\
         wales 8\n\
         yarn main color \"#c8a96e\"\n\
         \n\
         row main front \"KKKKKKKK\"\n\
         row main front \"KKKKKKKK\"\n\
         row main front \"KKKKKKKK\"\n\
         row main front \"KKKKKKKK\"\n\
         row main front \"KKKKKKKK\"\n\
         row main front \"KKKKKKKK\"\n"
    )
}

impl App {
    /// Opens `path` (a new file from the template when it does not exist), checks it and
    /// schedules its relaxation. A recovery file beside it is offered for restoring.
    pub fn open(path: &Path, pipeline: Pipeline, now: Instant) -> Result<App, String> {
        let name = path.display().to_string();
        let (text, saved, message) = match std::fs::read(path) {
            Ok(bytes) => match String::from_utf8(bytes) {
                Ok(text) => (text, true, None),
                Err(_) => {
                    return Err(format!(
                        "{name} is not UTF-8 text; the editor would change it, so it does not open it"
                    ));
                }
            },
            Err(error) if error.kind() == std::io::ErrorKind::NotFound => {
                let stem = path
                    .file_stem()
                    .map_or("pattern".into(), |s| s.to_string_lossy());
                let text = template(&stem);
                let message = Message {
                    kind: MessageKind::Info,
                    text: format!("new file {name}: Ctrl-S writes it"),
                };
                (text, false, Some(message))
            }
            Err(error) => return Err(format!("cannot read {name}: {error}")),
        };
        let recover = recovery_path(path);
        let overlay = std::fs::read(&recover)
            .ok()
            .and_then(|bytes| String::from_utf8(bytes).ok())
            .filter(|recovered| *recovered != text)
            .map(|recovered| Overlay::Recover {
                path: recover,
                text: recovered,
            });
        let check = Check {
            generation: 0,
            source: SourceFile::new(name.clone(), ""),
            syntax: ast::File::default(),
            diagnostics: Vec::new(),
            clean: false,
        };
        let mut app = App {
            path: path.to_path_buf(),
            name,
            buffer: Buffer::new(text, saved),
            focus: Pane::Grid,
            grid_cursor: GridCursor {
                row: 0,
                needle: 1,
                bed: Bed::Front,
            },
            grid_view: GridView {
                top: 0,
                left: 1,
                follow: true,
            },
            source_cursor: 0,
            goal_column: None,
            source_view: SourceView {
                top: 0,
                left: 0,
                follow: Follow::Unit,
            },
            selected_diagnostic: 0,
            diagnostics_top: 0,
            check,
            diagram: None,
            diagram_generation: 0,
            grid_lines: Vec::new(),
            row_lines: Vec::new(),
            generation: 0,
            check_due: None,
            relax_due: Some(now),
            pipeline,
            relax: RelaxState::Waiting,
            preview: None,
            preview_mode: PreviewMode::Masses,
            pipeline_diagnostics: Vec::new(),
            message,
            overlay,
            areas: Areas::default(),
            recovery_restored: false,
            quit: false,
        };
        app.run_check();
        Ok(app)
    }

    pub fn should_quit(&self) -> bool {
        self.quit
    }

    /// True when the grid's diagram is of the current text.
    pub fn diagram_is_current(&self) -> bool {
        self.diagram.is_some() && self.diagram_generation == self.generation
    }

    /// Where the grid cursor's unit is written, when the tree is of the current text.
    pub fn cursor_place(&self) -> Option<Place> {
        if !self.diagram_is_current() {
            return None;
        }
        let diagram = self.diagram.as_ref()?;
        let c = self.grid_cursor;
        locate(&self.check.syntax, diagram, c.row, c.bed, c.needle)
    }

    /// The file's diagnostics, then the pipeline's.
    pub fn all_diagnostics(&self) -> impl Iterator<Item = &Diagnostic> {
        self.check
            .diagnostics
            .iter()
            .chain(&self.pipeline_diagnostics)
    }

    pub fn diagnostic_count(&self) -> usize {
        self.check.diagnostics.len() + self.pipeline_diagnostics.len()
    }

    /// When the next debounced step is due, so the event loop can sleep until then.
    pub fn next_deadline(&self) -> Option<Instant> {
        match (self.check_due, self.relax_due) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// Runs what is due at `now` and takes in the pipeline's reports; true when something
    /// changed on screen.
    pub fn tick(&mut self, now: Instant) -> bool {
        let mut changed = false;
        if self.check_due.is_some_and(|due| due <= now) {
            self.run_check();
            changed = true;
        }
        if self.check_due.is_none() && self.relax_due.is_some_and(|due| due <= now) {
            self.relax_due = None;
            self.start_relaxation();
            changed = true;
        }
        while let Some(report) = self.pipeline.poll() {
            self.take_report(report);
            changed = true;
        }
        changed
    }

    /// Runs every pending step now (with the inline pipeline: to the end of the relaxation).
    pub fn settle(&mut self) {
        if self.check_due.is_some() {
            self.run_check();
        }
        if self.relax_due.take().is_some() {
            self.start_relaxation();
        }
        while let Some(report) = self.pipeline.poll() {
            self.take_report(report);
        }
    }

    /// Handles one terminal event.
    pub fn handle_event(&mut self, event: &Event, now: Instant) {
        match event {
            Event::Key(key) if key.kind != KeyEventKind::Release => self.key(*key, now),
            Event::Mouse(mouse) => self.mouse(*mouse),
            Event::Paste(text) if self.overlay.is_none() && self.focus == Pane::Source => {
                self.insert_text(&text.replace("\r\n", "\n").replace('\r', "\n"), now);
            }
            _ => {}
        }
    }

    fn key(&mut self, key: KeyEvent, now: Instant) {
        if self.overlay.is_some() {
            self.overlay_key(key, now);
            return;
        }
        // A message describes the last action only.
        self.message = None;
        if key.modifiers.contains(KeyModifiers::CONTROL) {
            match key.code {
                KeyCode::Char('s') => {
                    self.save();
                }
                KeyCode::Char('q') | KeyCode::Char('c') => self.request_quit(),
                KeyCode::Char('z') => self.undo(now),
                KeyCode::Char('y') | KeyCode::Char('r') => self.redo(now),
                _ => {}
            }
            return;
        }
        match key.code {
            KeyCode::Tab => self.focus(self.focus.next(1)),
            KeyCode::BackTab => self.focus(self.focus.next(-1)),
            KeyCode::F(1) => self.overlay = Some(Overlay::Help),
            _ if self.focus == Pane::Source => self.source_key(key, now),
            KeyCode::Char('?') => self.overlay = Some(Overlay::Help),
            KeyCode::Char(':') => self.overlay = Some(Overlay::Command(CommandLine::default())),
            KeyCode::Char('u') => self.undo(now),
            KeyCode::Char('q') => self.request_quit(),
            _ => match self.focus {
                Pane::Grid => self.grid_key(key, now),
                Pane::Diagnostics => self.diagnostics_key(key, now),
                Pane::Preview => {
                    if key.code == KeyCode::Char('m') {
                        self.preview_mode = match self.preview_mode {
                            PreviewMode::Masses => PreviewMode::HeatMap,
                            PreviewMode::HeatMap => PreviewMode::Masses,
                        };
                    }
                }
                Pane::Source => {}
            },
        }
    }

    fn focus(&mut self, pane: Pane) {
        self.focus = pane;
        self.buffer.seal();
        match pane {
            Pane::Source => self.source_view.follow = Follow::Cursor,
            Pane::Grid => self.grid_view.follow = true,
            Pane::Diagnostics | Pane::Preview => {}
        }
    }

    fn overlay_key(&mut self, key: KeyEvent, now: Instant) {
        let Some(overlay) = self.overlay.take() else {
            return;
        };
        let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
        match overlay {
            Overlay::Help => {}
            Overlay::Command(mut line) => match key.code {
                KeyCode::Enter => self.command(&line.text, now),
                KeyCode::Esc => {}
                KeyCode::Backspace => {
                    if line.backspace() {
                        self.overlay = Some(Overlay::Command(line));
                    }
                }
                KeyCode::Left => {
                    line.left();
                    self.overlay = Some(Overlay::Command(line));
                }
                KeyCode::Right => {
                    line.right();
                    self.overlay = Some(Overlay::Command(line));
                }
                KeyCode::Char(c) if !ctrl => {
                    line.insert(c);
                    self.overlay = Some(Overlay::Command(line));
                }
                _ => self.overlay = Some(Overlay::Command(line)),
            },
            Overlay::Quit => match key.code {
                KeyCode::Char('s') | KeyCode::Char('y') => {
                    if self.save() {
                        self.quit = true;
                    }
                }
                KeyCode::Char('d') | KeyCode::Char('n') => self.quit = true,
                KeyCode::Esc | KeyCode::Char('c') => {}
                _ => self.overlay = Some(Overlay::Quit),
            },
            Overlay::Recover { path, text } => match key.code {
                KeyCode::Char('r') | KeyCode::Char('y') => {
                    let end = self.buffer.text().len();
                    self.buffer.replace(0..end, &text, ChangeKind::Single, None);
                    self.recovery_restored = true;
                    self.source_cursor = 0;
                    self.say(
                        MessageKind::Info,
                        format!(
                            "restored {}: Ctrl-S saves it, Ctrl-Z goes back to the file",
                            path.display()
                        ),
                    );
                    self.edited(true, now);
                }
                KeyCode::Char('d') => match std::fs::remove_file(&path) {
                    Ok(()) => self.say(MessageKind::Info, format!("deleted {}", path.display())),
                    Err(error) => self.say(
                        MessageKind::Error,
                        format!("cannot delete {}: {error}", path.display()),
                    ),
                },
                KeyCode::Esc | KeyCode::Char('n') => self.say(
                    MessageKind::Warning,
                    format!("kept {} (offered again next time)", path.display()),
                ),
                _ => self.overlay = Some(Overlay::Recover { path, text }),
            },
        }
    }

    fn command(&mut self, line: &str, now: Instant) {
        match parse_command(line) {
            Ok(Command::Save) => {
                self.save();
            }
            Ok(Command::Quit) => self.request_quit(),
            Ok(Command::QuitDiscarding) => self.quit = true,
            Ok(Command::SaveAndQuit) => {
                if self.save() {
                    self.quit = true;
                }
            }
            Ok(Command::Export(path)) => self.export(&path, false, now),
            Ok(Command::Render(path)) => self.export(&path, true, now),
            Ok(Command::Help) => self.overlay = Some(Overlay::Help),
            Err(message) => self.say(MessageKind::Error, message),
        }
    }

    fn export(&mut self, path: &str, picture: bool, now: Instant) {
        let Some(format) = Format::from_path(path).filter(|f| f.is_picture() == picture) else {
            let names = if picture {
                ".png or .svg"
            } else {
                ".obj, .ply or .json"
            };
            self.say(
                MessageKind::Error,
                format!("cannot tell the format of {path}: name it {names}"),
            );
            return;
        };
        self.tick(now);
        let Some(preview) = &self.preview else {
            self.say(
                MessageKind::Error,
                "nothing to export yet: no relaxation has finished".to_owned(),
            );
            return;
        };
        let request = ExportRequest {
            path: PathBuf::from(path),
            format,
            diagram: preview.diagram.clone(),
            model: preview.model.clone(),
            positions: preview.positions.clone(),
        };
        let note = if preview.generation == self.generation {
            ""
        } else {
            " (the last relaxed state, of an earlier version of the text)"
        };
        self.say(MessageKind::Info, format!("writing {path}{note}…"));
        self.pipeline.export(request);
    }

    fn request_quit(&mut self) {
        if self.buffer.is_modified() {
            self.overlay = Some(Overlay::Quit);
        } else {
            self.quit = true;
        }
    }

    /// Writes the buffer to the file atomically; false (with a message) when it could not.
    pub fn save(&mut self) -> bool {
        let text = self.buffer.text();
        match write_atomically(&self.path, text.as_bytes()) {
            Ok(()) => {
                let bytes = text.len();
                self.buffer.mark_saved();
                if self.recovery_restored {
                    let _ = std::fs::remove_file(recovery_path(&self.path));
                    self.recovery_restored = false;
                }
                self.say(
                    MessageKind::Info,
                    format!("saved {} ({bytes} bytes)", self.name),
                );
                true
            }
            Err(error) => {
                self.say(
                    MessageKind::Error,
                    format!("cannot save {}: {error}", self.name),
                );
                false
            }
        }
    }

    /// Writes the buffer to the recovery file beside the file (after a panic or a signal);
    /// returns its path when the buffer had unsaved changes.
    pub fn write_recovery(&self) -> Option<Result<PathBuf, String>> {
        if !self.buffer.is_modified() {
            return None;
        }
        let path = recovery_path(&self.path);
        Some(
            write_atomically(&path, self.buffer.text().as_bytes())
                .map(|()| path.clone())
                .map_err(|error| format!("cannot write {}: {error}", path.display())),
        )
    }

    fn undo(&mut self, now: Instant) {
        match self.buffer.undo() {
            Some(applied) => self.restored(applied, "undone", now),
            None => self.say(MessageKind::Info, "nothing to undo".to_owned()),
        }
    }

    fn redo(&mut self, now: Instant) {
        match self.buffer.redo() {
            Some(applied) => self.restored(applied, "redone", now),
            None => self.say(MessageKind::Info, "nothing to redo".to_owned()),
        }
    }

    fn restored(&mut self, applied: Applied, what: &str, now: Instant) {
        self.source_cursor = applied.cursor.min(self.buffer.text().len());
        self.goal_column = None;
        if let Some(cursor) = applied.grid {
            self.grid_cursor = cursor;
            self.grid_view.follow = true;
            self.source_view.follow = Follow::Unit;
        } else {
            self.source_view.follow = Follow::Cursor;
        }
        self.say(MessageKind::Info, what.to_owned());
        self.edited(true, now);
    }

    /// After any change of the text: older relaxations stop; the check runs now or after the
    /// quiet time, the relaxation after it.
    fn edited(&mut self, check_now: bool, now: Instant) {
        self.generation += 1;
        self.pipeline.supersede(self.generation);
        if check_now {
            self.run_check();
        } else {
            self.check_due = Some(now + DEBOUNCE);
        }
        self.relax_due = Some(now + DEBOUNCE);
        self.relax = RelaxState::Waiting;
    }

    fn run_check(&mut self) {
        self.check_due = None;
        let compiled = crate::compile(&self.name, self.buffer.text().as_bytes());
        let clean = compiled.diagram.is_some();
        self.check = Check {
            generation: self.generation,
            source: compiled.source,
            syntax: compiled.syntax,
            diagnostics: compiled.diagnostics,
            clean,
        };
        if let Some(diagram) = compiled.diagram {
            self.set_diagram(Arc::new(diagram));
        } else {
            self.relax_due = None;
            self.relax = RelaxState::Blocked;
        }
        let count = self.diagnostic_count();
        self.selected_diagnostic = self.selected_diagnostic.min(count.saturating_sub(1));
    }

    fn set_diagram(&mut self, diagram: Arc<Diagram>) {
        let mut lines = Vec::with_capacity(diagram.rows.len() + diagram.events.len());
        let mut row_lines = Vec::with_capacity(diagram.rows.len());
        for row in 0..=diagram.rows.len() {
            if !diagram.events_before(row).is_empty() {
                lines.push(GridLine::Events(row));
            }
            if row < diagram.rows.len() {
                row_lines.push(lines.len());
                lines.push(GridLine::Row(row));
            }
        }
        self.grid_lines = lines;
        self.row_lines = row_lines;
        let cursor = &mut self.grid_cursor;
        cursor.row = cursor.row.min(diagram.rows.len().saturating_sub(1));
        cursor.needle = cursor.needle.clamp(1, diagram.wales.max(1));
        self.diagram = Some(diagram);
        self.diagram_generation = self.generation;
    }

    /// Display line (0 = top) of a row in the grid.
    pub fn row_display_line(&self, row: usize) -> usize {
        let line = self.row_lines.get(row).copied().unwrap_or(0);
        self.grid_lines.len().saturating_sub(1 + line)
    }

    fn start_relaxation(&mut self) {
        match (&self.diagram, self.check.clean && self.diagram_is_current()) {
            (Some(diagram), true) => {
                self.relax = RelaxState::Running {
                    step: 0,
                    max_steps: 0,
                    residual: f64::NAN,
                };
                let job = Job {
                    generation: self.generation,
                    diagram: diagram.clone(),
                };
                self.pipeline.submit(job);
            }
            _ => self.relax = RelaxState::Blocked,
        }
    }

    fn take_report(&mut self, report: Report) {
        match report {
            Report::Progress {
                generation,
                progress,
            } => {
                if generation == self.generation {
                    self.relax = RelaxState::Running {
                        step: progress.step,
                        max_steps: progress.max_steps,
                        residual: progress.residual,
                    };
                }
            }
            Report::Finished(finished) => {
                let current = finished.generation == self.generation;
                let failed = finished.model.is_none() || has_errors(&finished.diagnostics);
                if current {
                    self.pipeline_diagnostics = finished.diagnostics;
                    self.relax = if failed {
                        RelaxState::Failed
                    } else {
                        RelaxState::Done
                    };
                }
                if let (Some(model), Some(stats)) = (finished.model, finished.stats)
                    && (current || !stats.cancelled)
                {
                    self.preview = Some(Preview {
                        generation: finished.generation,
                        diagram: finished.diagram,
                        model,
                        positions: Arc::new(finished.positions),
                        stats,
                        warm_masses: finished.warm_masses,
                    });
                }
            }
            Report::Crashed(message) => {
                self.say(
                    MessageKind::Error,
                    format!("the relaxation failed (a bug): {message}; your text is safe"),
                );
                self.relax = RelaxState::Crashed;
            }
            Report::Exported { message, ok } => {
                let kind = if ok {
                    MessageKind::Info
                } else {
                    MessageKind::Error
                };
                self.say(kind, message);
            }
        }
    }

    fn say(&mut self, kind: MessageKind, text: String) {
        self.message = Some(Message { kind, text });
    }

    fn grid_key(&mut self, key: KeyEvent, now: Instant) {
        let Some(diagram) = self.diagram.clone() else {
            return;
        };
        let rows = diagram.rows.len();
        if rows == 0 {
            return;
        }
        let wales = diagram.wales;
        let page = (self.areas.grid.height as usize).saturating_sub(3).max(1);
        let mut cursor = self.grid_cursor;
        match key.code {
            KeyCode::Left | KeyCode::Char('h') => match cursor.bed {
                Bed::Back => cursor.bed = Bed::Front,
                Bed::Front if cursor.needle > 1 => {
                    cursor.needle -= 1;
                    cursor.bed = Bed::Back;
                }
                Bed::Front => {}
            },
            KeyCode::Right | KeyCode::Char('l') => match cursor.bed {
                Bed::Front => cursor.bed = Bed::Back,
                Bed::Back if cursor.needle < wales => {
                    cursor.needle += 1;
                    cursor.bed = Bed::Front;
                }
                Bed::Back => {}
            },
            KeyCode::Up | KeyCode::Char('k') => cursor.row = (cursor.row + 1).min(rows - 1),
            KeyCode::Down | KeyCode::Char('j') => cursor.row = cursor.row.saturating_sub(1),
            KeyCode::PageUp => cursor.row = (cursor.row + page).min(rows - 1),
            KeyCode::PageDown => cursor.row = cursor.row.saturating_sub(page),
            KeyCode::Char('g') => cursor.row = 0,
            KeyCode::Char('G') => cursor.row = rows - 1,
            KeyCode::Home | KeyCode::Char('0') => {
                cursor.needle = 1;
                cursor.bed = Bed::Front;
            }
            KeyCode::End | KeyCode::Char('$') => {
                cursor.needle = wales;
                cursor.bed = Bed::Back;
            }
            KeyCode::Char('b') => cursor.bed = cursor.bed.opposite(),
            KeyCode::Char(symbol @ ('K' | 'T' | '-')) => {
                self.set_stitch(symbol, now);
                return;
            }
            KeyCode::Enter => {
                self.jump_to_unit();
                return;
            }
            _ => return,
        }
        self.move_grid_cursor(cursor);
    }

    fn move_grid_cursor(&mut self, cursor: GridCursor) {
        self.grid_cursor = cursor;
        self.grid_view.follow = true;
        self.source_view.follow = Follow::Unit;
    }

    /// Puts the text cursor on the grid cursor's symbol and focuses the source.
    fn jump_to_unit(&mut self) {
        match self.cursor_place() {
            Some(Place::Symbol(symbol)) => self.source_cursor = symbol.offset,
            Some(Place::NoChart { insert_at, .. }) => self.source_cursor = insert_at,
            None => {
                self.say(
                    MessageKind::Warning,
                    "the grid is out of date: fix the errors first".to_owned(),
                );
                return;
            }
        }
        self.goal_column = None;
        self.focus(Pane::Source);
    }

    /// Sets the unit under the grid cursor to `symbol` by rewriting its one character.
    fn set_stitch(&mut self, symbol: char, now: Instant) {
        if self.check.generation != self.generation {
            self.run_check();
        }
        let (Some(diagram), true) = (self.diagram.clone(), self.diagram_is_current()) else {
            self.say(
                MessageKind::Warning,
                "the grid shows the last version without errors: fix the errors (Tab to the diagnostics) before editing stitches".to_owned(),
            );
            return;
        };
        let cursor = self.grid_cursor;
        let unit = format!(
            "row {} {}{}",
            cursor.row + 1,
            cursor.bed.letter(),
            cursor.needle
        );
        match self.cursor_place() {
            Some(Place::Symbol(place)) => {
                let at = place.offset;
                let current = self.buffer.text().get(at..).and_then(|t| t.chars().next());
                if !matches!(current, Some('K' | 'T' | '-')) {
                    self.say(
                        MessageKind::Error,
                        format!("cannot find the symbol of {unit} in the text"),
                    );
                    return;
                }
                if current == Some(symbol) {
                    self.say(MessageKind::Info, format!("{unit} is already {symbol}"));
                    return;
                }
                let mut text = [0u8; 4];
                let text = symbol.encode_utf8(&mut text);
                self.buffer
                    .replace(at..at + 1, text, ChangeKind::Single, Some(cursor));
                self.source_cursor = at;
                let message = self.describe_change(&unit, &place);
                self.message = Some(message);
            }
            Some(Place::NoChart { insert_at, repeats }) => {
                if symbol == '-' {
                    self.say(
                        MessageKind::Info,
                        format!(
                            "{unit} is already a float (the row has no {} chart)",
                            cursor.bed.name()
                        ),
                    );
                    return;
                }
                let chart = new_chart(cursor.bed, diagram.wales, cursor.needle, symbol);
                let line = self.buffer.position(insert_at).0 + 1;
                self.buffer.replace(
                    insert_at..insert_at,
                    &chart,
                    ChangeKind::Single,
                    Some(cursor),
                );
                self.source_cursor = insert_at + chart.len();
                let copies: i64 = repeats.iter().map(|r| r.count).product();
                if copies > 1 {
                    self.say(
                        MessageKind::Warning,
                        format!(
                            "added a {} chart to the row on line {line}, inside a repeat: all {copies} copies change",
                            cursor.bed.name()
                        ),
                    );
                } else {
                    self.say(
                        MessageKind::Info,
                        format!(
                            "added a {} chart to the row on line {line}",
                            cursor.bed.name()
                        ),
                    );
                }
            }
            None => {
                self.say(
                    MessageKind::Error,
                    format!("cannot find where {unit} is written"),
                );
                return;
            }
        }
        self.source_view.follow = Follow::Unit;
        self.edited(true, now);
    }

    /// The status message after a stitch was set: the line, and a warning when the one
    /// character stands for several units.
    fn describe_change(&self, unit: &str, place: &Symbol) -> Message {
        let text = self.buffer.text();
        let line = self.buffer.position(place.offset).0 + 1;
        let copies = place.copies();
        if copies <= 1 {
            return Message {
                kind: MessageKind::Info,
                text: format!("{unit} set (line {line})"),
            };
        }
        let mut sources = Vec::new();
        if place.motif_times > 1 {
            let term = text.get(place.term.range()).unwrap_or("");
            sources.push(format!("the motif {term}"));
        }
        for repeat in &place.repeats {
            let repeat_line = self.buffer.position(repeat.span.start as usize).0 + 1;
            sources.push(format!("repeat {} on line {repeat_line}", repeat.count));
        }
        Message {
            kind: MessageKind::Warning,
            text: format!(
                "{unit} comes from line {line}, through {}: all {copies} copies change",
                sources.join(" and ")
            ),
        }
    }

    fn source_key(&mut self, key: KeyEvent, now: Instant) {
        let text_len = self.buffer.text().len();
        let (line, column) = self.buffer.position(self.source_cursor);
        let page = (self.areas.source.height as usize).max(2) - 1;
        let goal = self.goal_column.unwrap_or(column);
        let mut vertical = false;
        match key.code {
            KeyCode::Esc => {
                self.focus(Pane::Grid);
                return;
            }
            KeyCode::Char(c) if !key.modifiers.contains(KeyModifiers::ALT) => {
                let mut bytes = [0u8; 4];
                self.replace_at_cursor(
                    self.source_cursor..self.source_cursor,
                    c.encode_utf8(&mut bytes),
                    ChangeKind::Typing,
                    now,
                );
                return;
            }
            KeyCode::Enter => {
                let indent: String = self
                    .buffer
                    .line(line)
                    .chars()
                    .take_while(|c| *c == ' ' || *c == '\t')
                    .collect();
                self.replace_at_cursor(
                    self.source_cursor..self.source_cursor,
                    &format!("\n{indent}"),
                    ChangeKind::Single,
                    now,
                );
                return;
            }
            KeyCode::Backspace if self.source_cursor > 0 => {
                let start = self.buffer.previous_boundary(self.source_cursor);
                self.replace_at_cursor(start..self.source_cursor, "", ChangeKind::Deleting, now);
                return;
            }
            KeyCode::Delete if self.source_cursor < text_len => {
                let end = self.buffer.next_boundary(self.source_cursor);
                self.replace_at_cursor(self.source_cursor..end, "", ChangeKind::Deleting, now);
                return;
            }
            KeyCode::Left => self.source_cursor = self.buffer.previous_boundary(self.source_cursor),
            KeyCode::Right => self.source_cursor = self.buffer.next_boundary(self.source_cursor),
            KeyCode::Up => {
                vertical = true;
                if line > 0 {
                    self.source_cursor = self.buffer.offset(line - 1, goal);
                }
            }
            KeyCode::Down => {
                vertical = true;
                if line + 1 < self.buffer.line_count() {
                    self.source_cursor = self.buffer.offset(line + 1, goal);
                }
            }
            KeyCode::PageUp => {
                vertical = true;
                self.source_cursor = self.buffer.offset(line.saturating_sub(page), goal);
            }
            KeyCode::PageDown => {
                vertical = true;
                self.source_cursor = self.buffer.offset(line + page, goal);
            }
            KeyCode::Home => self.source_cursor = self.buffer.line_range(line).start,
            KeyCode::End => self.source_cursor = self.buffer.line_range(line).end,
            _ => return,
        }
        self.goal_column = vertical.then_some(goal);
        self.buffer.seal();
        self.source_view.follow = Follow::Cursor;
        self.grid_follows_text_cursor();
    }

    /// Moves the grid cursor to the unit of the chart symbol under the text cursor, if any.
    fn grid_follows_text_cursor(&mut self) {
        let (Some(diagram), true) = (&self.diagram, self.diagram_is_current()) else {
            return;
        };
        if let Some((row, bed, needle)) = unit_at(&self.check.syntax, diagram, self.source_cursor) {
            self.grid_cursor = GridCursor { row, needle, bed };
            self.grid_view.follow = true;
        }
    }

    fn insert_text(&mut self, text: &str, now: Instant) {
        self.replace_at_cursor(
            self.source_cursor..self.source_cursor,
            text,
            ChangeKind::Single,
            now,
        );
    }

    fn replace_at_cursor(
        &mut self,
        range: std::ops::Range<usize>,
        text: &str,
        kind: ChangeKind,
        now: Instant,
    ) {
        let start = range.start;
        self.buffer.replace(range, text, kind, None);
        self.source_cursor = start + text.len();
        self.goal_column = None;
        self.source_view.follow = Follow::Cursor;
        self.edited(false, now);
    }

    fn diagnostics_key(&mut self, key: KeyEvent, now: Instant) {
        let count = self.diagnostic_count();
        if count == 0 {
            return;
        }
        let page = (self.areas.diagnostics.height as usize).max(1);
        let selected = &mut self.selected_diagnostic;
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => *selected = selected.saturating_sub(1),
            KeyCode::Down | KeyCode::Char('j') => *selected = (*selected + 1).min(count - 1),
            KeyCode::PageUp => *selected = selected.saturating_sub(page),
            KeyCode::PageDown => *selected = (*selected + page).min(count - 1),
            KeyCode::Home | KeyCode::Char('g') => *selected = 0,
            KeyCode::End | KeyCode::Char('G') => *selected = count - 1,
            KeyCode::Enter => self.jump_to_diagnostic(),
            KeyCode::Char('f') => self.apply_fix(now),
            _ => {}
        }
    }

    /// Applies the selected diagnostic's fix to the text, as one undoable edit.
    fn apply_fix(&mut self, now: Instant) {
        if self.check.generation != self.generation {
            self.run_check();
        }
        let fix = self
            .check
            .diagnostics
            .get(self.selected_diagnostic)
            .and_then(|d| d.fix);
        let Some((range, text)) = fix.and_then(|fix| fix.edit(self.buffer.text())) else {
            self.say(
                MessageKind::Info,
                "this diagnostic has no fix to apply (those that have one are marked [f])"
                    .to_owned(),
            );
            return;
        };
        let first = self.buffer.position(range.start).0 + 1;
        let last = self.buffer.position(range.end).0 + 1;
        self.buffer
            .replace(range.clone(), &text, ChangeKind::Single, None);
        self.source_cursor = range.start;
        self.goal_column = None;
        self.source_view.follow = Follow::Cursor;
        let lines = if first == last {
            format!("line {first}")
        } else {
            format!("lines {first}-{last}")
        };
        self.say(
            MessageKind::Info,
            format!("wrapped {lines} in `course {{ }}` (u undoes)"),
        );
        self.edited(true, now);
    }

    /// Puts the text cursor at the selected diagnostic's place and focuses the source.
    fn jump_to_diagnostic(&mut self) {
        let Some(diagnostic) = self.all_diagnostics().nth(self.selected_diagnostic) else {
            return;
        };
        let located = self.selected_diagnostic < self.check.diagnostics.len();
        let offset = diagnostic.span.start as usize;
        let help = diagnostic.help.clone();
        let fixable = diagnostic.fix.is_some();
        if located && self.check.generation == self.generation {
            let text = self.buffer.text();
            let mut offset = offset.min(text.len());
            while !text.is_char_boundary(offset) {
                offset -= 1;
            }
            self.source_cursor = offset;
            self.goal_column = None;
            self.focus(Pane::Source);
        }
        if let Some(help) = help {
            let key = match (fixable, self.focus) {
                (false, _) => "",
                (true, Pane::Diagnostics) => " (f applies the fix)",
                (true, _) => " (Tab back, then f applies the fix)",
            };
            self.say(MessageKind::Info, format!("help: {help}{key}"));
        }
    }

    fn mouse(&mut self, mouse: MouseEvent) {
        if self.overlay.is_some() {
            return;
        }
        let (x, y) = (mouse.column, mouse.row);
        let inside = |area: Rect| {
            x >= area.x.saturating_sub(1)
                && x <= area.right()
                && y >= area.y.saturating_sub(1)
                && y <= area.bottom()
        };
        let pane = [
            (Pane::Grid, self.areas.grid),
            (Pane::Source, self.areas.source),
            (Pane::Diagnostics, self.areas.diagnostics),
            (Pane::Preview, self.areas.preview),
        ]
        .into_iter()
        .find(|&(_, area)| inside(area))
        .map(|(pane, _)| pane);
        let Some(pane) = pane else {
            return;
        };
        match mouse.kind {
            MouseEventKind::Down(MouseButton::Left) => {
                self.focus(pane);
                match pane {
                    Pane::Grid => {
                        if let Some(cursor) = grid::unit_at(self, x, y) {
                            self.move_grid_cursor(cursor);
                        }
                    }
                    Pane::Source => {
                        if let Some(offset) = source::offset_at(self, x, y) {
                            self.source_cursor = offset;
                            self.goal_column = None;
                            self.source_view.follow = Follow::Nothing;
                            self.grid_follows_text_cursor();
                        }
                    }
                    Pane::Diagnostics => {
                        if let Some(index) = diagnostics::index_at(self, y) {
                            self.selected_diagnostic = index;
                            self.jump_to_diagnostic();
                        }
                    }
                    Pane::Preview => {}
                }
            }
            MouseEventKind::ScrollUp | MouseEventKind::ScrollDown => {
                let up = mouse.kind == MouseEventKind::ScrollUp;
                let scroll = |value: usize| {
                    if up {
                        value.saturating_sub(3)
                    } else {
                        value + 3
                    }
                };
                match pane {
                    Pane::Grid => {
                        self.grid_view.top = scroll(self.grid_view.top);
                        self.grid_view.follow = false;
                    }
                    Pane::Source => {
                        self.source_view.top = scroll(self.source_view.top);
                        self.source_view.follow = Follow::Nothing;
                    }
                    Pane::Diagnostics => self.diagnostics_top = scroll(self.diagnostics_top),
                    Pane::Preview => {}
                }
            }
            _ => {}
        }
    }
}
