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

use super::buffer::{Applied, Buffer};
use super::copies::GridEdit;
use super::diagnostics::DiagnosticsPane;
use super::file::{AUTOSAVE, Conflict, Known, recovery_path};
use super::grid::GridPane;
use super::locate::{Place, locate};
use super::preview::PreviewPane;
use super::prompt::CommandLine;
use super::source::{Follow, SourcePane};
use super::worker::{Format, Job, Pipeline, Report, Warm, YarnRequest};
use super::yarns::{DEFAULT_DOTS, Yarns};
use super::{diagnostics, grid, source};
use crate::diagnostics::{Diagnostic, SourceFile, has_errors};
use crate::diagram::Diagram;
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

/// What is drawn over the panes and takes the keys.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Overlay {
    /// The keys, scrolled to line `top`.
    Help {
        top: usize,
    },
    Command(CommandLine),
    /// Quitting with unsaved changes.
    Quit,
    /// A recovery file was found when the file was opened.
    Recover {
        path: PathBuf,
        text: String,
    },
    /// A grid edit to a unit or row that is one of several copies: all of them, or this one?
    Copies {
        edit: GridEdit,
        copies: i64,
        question: String,
    },
    /// A save would replace a read-only file, one changed on disk or an existing file.
    Overwrite {
        conflict: Conflict,
        path: PathBuf,
        then_quit: bool,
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
    /// The last progress report: the solver (`auto` runs several, each counting its own steps
    /// up to its own limit), its step and limit, the residual.
    Running {
        solver: &'static str,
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
    /// The yarns the preview draws (absent for a relaxation stopped by an edit).
    pub yarns: Option<Arc<Yarns>>,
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

/// The whole editor.
pub struct App {
    pub path: PathBuf,
    /// The file name as given, shown and used in diagnostics.
    pub name: String,
    pub buffer: Buffer,
    pub focus: Pane,
    pub grid: GridPane,
    pub source: SourcePane,
    pub diagnostics: DiagnosticsPane,
    pub preview: PreviewPane,
    pub check: Check,
    /// The last clean diagram (of `diagram_generation`), drawn by the grid.
    pub diagram: Option<Arc<Diagram>>,
    pub diagram_generation: u64,
    /// Counts the edits; checks, jobs and previews carry the one they are of.
    pub generation: u64,
    check_due: Option<Instant>,
    relax_due: Option<Instant>,
    pub(super) pipeline: Pipeline,
    pub relax: RelaxState,
    /// The relaxed state the preview draws and `:export` writes.
    pub relaxed: Option<Preview>,
    /// From building the model and relaxing it.
    pub pipeline_diagnostics: Vec<Diagnostic>,
    pub message: Option<Message>,
    pub overlay: Option<Overlay>,
    /// The yarns are being sampled again for the preview's size.
    pub(super) resampling: bool,
    /// An `:export` or `:render` waiting for the relaxation of the current text.
    pub(super) pending_export: Option<(PathBuf, Format)>,
    /// What the file held when it was read or last saved.
    pub(super) known: Known,
    /// When the recovery file is next written.
    pub(super) autosave_due: Option<Instant>,
    /// This editor wrote the recovery file (a save or a quit then removes it).
    pub(super) recovery_written: bool,
    /// The recovery file was restored into the buffer (a save then removes it).
    pub(super) recovery_restored: bool,
    pub(super) quit: bool,
}

/// The message for a key that does nothing where it was pressed (`pane`): where it works, if
/// somewhere else, so no key is silently ignored.
pub fn no_such_key(key: KeyEvent, pane: &str) -> String {
    let elsewhere = match key.code {
        KeyCode::Char('v') => " (it works in the preview: Tab there)",
        KeyCode::Char('f') => " (it applies a fix in the diagnostics: Tab there)",
        KeyCode::Char('K' | 'T' | '-') => " (it sets a stitch in the grid)",
        _ => "",
    };
    let name = match key.code {
        KeyCode::Char(c) => c.to_string(),
        other => format!("{other:?}"),
    };
    format!("{name} does nothing in {pane}{elsewhere}; ? lists the keys")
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
        let bytes = std::fs::read(path);
        let known = Known::of_bytes(bytes.as_ref().ok().map(Vec::as_slice));
        let (text, saved, message) = match bytes {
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
            grid: GridPane::default(),
            source: SourcePane::default(),
            diagnostics: DiagnosticsPane::default(),
            preview: PreviewPane::default(),
            check,
            diagram: None,
            diagram_generation: 0,
            generation: 0,
            check_due: None,
            relax_due: Some(now),
            pipeline,
            relax: RelaxState::Waiting,
            relaxed: None,
            pipeline_diagnostics: Vec::new(),
            message,
            overlay,
            resampling: false,
            pending_export: None,
            known,
            autosave_due: None,
            recovery_written: false,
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
        let c = self.grid.cursor;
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
        [self.check_due, self.relax_due, self.autosave_due]
            .into_iter()
            .flatten()
            .min()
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
        self.resample_yarns();
        if !self.relaxing()
            && let Some((path, format)) = self.pending_export.take()
        {
            self.write_export(path, format);
            changed = true;
        }
        self.autosave(now);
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
        self.resample_yarns();
        while let Some(report) = self.pipeline.poll() {
            self.take_report(report);
        }
        if let Some((path, format)) = self.pending_export.take() {
            self.write_export(path, format);
            while let Some(report) = self.pipeline.poll() {
                self.take_report(report);
            }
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
            KeyCode::F(1) => self.overlay = Some(Overlay::Help { top: 0 }),
            _ if self.focus == Pane::Source => self.source_key(key, now),
            KeyCode::Char('?') => self.overlay = Some(Overlay::Help { top: 0 }),
            KeyCode::Char(':') => self.overlay = Some(Overlay::Command(CommandLine::default())),
            KeyCode::Char('u') => self.undo(now),
            KeyCode::Char('q') => self.request_quit(),
            _ => match self.focus {
                Pane::Grid => self.grid_key(key, now),
                Pane::Diagnostics => self.diagnostics_key(key, now),
                Pane::Preview => {
                    if !self.preview.key(key) {
                        self.say(MessageKind::Info, no_such_key(key, "the preview"));
                    }
                }
                Pane::Source => {}
            },
        }
    }

    pub(super) fn focus(&mut self, pane: Pane) {
        self.focus = pane;
        // A full-screen preview gives the screen back to the panes it leaves for.
        self.preview.full &= pane == Pane::Preview;
        self.buffer.seal();
        match pane {
            Pane::Source => self.source.view.follow = Follow::Cursor,
            Pane::Grid => self.grid.view.follow = true,
            Pane::Diagnostics | Pane::Preview => {}
        }
    }

    pub(super) fn request_quit(&mut self) {
        if self.buffer.is_modified() {
            self.overlay = Some(Overlay::Quit);
        } else {
            self.quit = true;
        }
    }

    pub(super) fn undo(&mut self, now: Instant) {
        match self.buffer.undo() {
            Some(applied) => self.restored(applied, "undone", now),
            None => self.say(MessageKind::Info, "nothing to undo".to_owned()),
        }
    }

    pub(super) fn redo(&mut self, now: Instant) {
        match self.buffer.redo() {
            Some(applied) => self.restored(applied, "redone", now),
            None => self.say(MessageKind::Info, "nothing to redo".to_owned()),
        }
    }

    pub(super) fn restored(&mut self, applied: Applied, what: &str, now: Instant) {
        self.source.cursor = applied.cursor.min(self.buffer.text().len());
        self.source.goal_column = None;
        if let Some(cursor) = applied.grid {
            self.grid.cursor = cursor;
            self.grid.events = None;
            self.grid.view.follow = true;
            self.source.view.follow = Follow::Unit;
        } else {
            self.source.view.follow = Follow::Cursor;
        }
        self.say(MessageKind::Info, what.to_owned());
        self.edited(true, now);
    }

    /// After any change of the text: older relaxations stop; the check runs now or after the
    /// quiet time, the relaxation after it.
    pub(super) fn edited(&mut self, check_now: bool, now: Instant) {
        self.generation += 1;
        self.pipeline.supersede(self.generation);
        if check_now {
            self.run_check();
        } else {
            self.check_due = Some(now + DEBOUNCE);
        }
        self.relax_due = Some(now + DEBOUNCE);
        self.relax = RelaxState::Waiting;
        self.autosave_due = Some(now + AUTOSAVE);
    }

    pub(super) fn run_check(&mut self) {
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
            self.grid.set_diagram(&diagram);
            self.diagram = Some(Arc::new(diagram));
            self.diagram_generation = self.generation;
        } else {
            self.relax_due = None;
            self.relax = RelaxState::Blocked;
        }
        let count = self.diagnostic_count();
        self.diagnostics.selected = self.diagnostics.selected.min(count.saturating_sub(1));
    }

    fn start_relaxation(&mut self) {
        match (&self.diagram, self.check.clean && self.diagram_is_current()) {
            (Some(diagram), true) => {
                self.relax = RelaxState::Running {
                    solver: "",
                    step: 0,
                    max_steps: 0,
                    residual: f64::NAN,
                };
                let warm = self
                    .relaxed
                    .as_ref()
                    .filter(|p| p.stats.at_an_unfolded_minimum())
                    .map(|p| Warm {
                        model: p.model.clone(),
                        positions: p.positions.clone(),
                    });
                let job = Job {
                    generation: self.generation,
                    diagram: diagram.clone(),
                    dots: self.preview_dots().unwrap_or(DEFAULT_DOTS),
                    warm,
                };
                self.pipeline.submit(job);
            }
            _ => self.relax = RelaxState::Blocked,
        }
    }

    /// The Braille dots of the preview's picture in the last frame (none before the first).
    fn preview_dots(&self) -> Option<(u32, u32)> {
        let area = self.preview.area;
        (area.width > 0 && area.height > 2)
            .then(|| (2 * u32::from(area.width), 4 * u32::from(area.height - 2)))
    }

    /// Samples the shown yarns again when they were sampled for another preview size.
    fn resample_yarns(&mut self) {
        let (Some(dots), Some(preview)) = (self.preview_dots(), &self.relaxed) else {
            return;
        };
        if self.resampling || preview.yarns.as_ref().is_none_or(|y| y.dots == dots) {
            return;
        }
        self.resampling = true;
        let request = YarnRequest {
            generation: preview.generation,
            diagram: preview.diagram.clone(),
            model: preview.model.clone(),
            positions: preview.positions.clone(),
            dots,
        };
        self.pipeline.resample(request);
    }

    fn take_report(&mut self, report: Report) {
        match report {
            Report::Progress {
                generation,
                progress,
            } => {
                if generation == self.generation {
                    self.relax = RelaxState::Running {
                        solver: progress.solver.name(),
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
                    crate::relax::point_at_front_end_causes(
                        &mut self.pipeline_diagnostics,
                        &self.check.diagnostics,
                    );
                    self.relax = if failed {
                        RelaxState::Failed
                    } else {
                        RelaxState::Done
                    };
                }
                if let (Some(model), Some(stats)) = (finished.model, finished.stats)
                    && (current || !stats.cancelled)
                {
                    self.relaxed = Some(Preview {
                        generation: finished.generation,
                        diagram: finished.diagram,
                        model,
                        positions: Arc::new(finished.positions),
                        stats,
                        yarns: finished.yarns,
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
            Report::Yarns { generation, yarns } => {
                self.resampling = false;
                if let Some(preview) = self.relaxed.as_mut().filter(|p| p.generation == generation)
                {
                    preview.yarns = Some(yarns);
                }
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

    pub(super) fn say(&mut self, kind: MessageKind, text: String) {
        self.message = Some(Message { kind, text });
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
            (Pane::Grid, self.grid.area),
            (Pane::Source, self.source.area),
            (Pane::Diagnostics, self.diagnostics.area),
            (Pane::Preview, self.preview.area),
        ]
        .into_iter()
        .find(|&(_, area)| area.width > 0 && inside(area))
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
                            self.source.cursor = offset;
                            self.source.goal_column = None;
                            self.source.view.follow = Follow::Nothing;
                            self.grid_follows_text_cursor();
                        }
                    }
                    Pane::Diagnostics => {
                        if let Some(index) = diagnostics::index_at(self, y) {
                            self.diagnostics.selected = index;
                            self.jump_to_diagnostic();
                        }
                    }
                    Pane::Preview => {}
                }
            }
            MouseEventKind::ScrollUp | MouseEventKind::ScrollDown => {
                let up = mouse.kind == MouseEventKind::ScrollUp;
                match pane {
                    Pane::Grid => self.grid.scroll(up),
                    Pane::Source => self.source.scroll(up),
                    Pane::Diagnostics => self.diagnostics.scroll(up),
                    Pane::Preview => {}
                }
            }
            _ => {}
        }
    }
}
