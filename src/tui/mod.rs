//! The terminal editor (`knitc edit FILE`): the stitch grid, the source, the diagnostics and a
//! live preview of the relaxed model, with the pipeline on a worker thread.
//!
//! [`app`] holds the state and handles keys without touching the terminal; one file per
//! component draws it ([`grid`], [`source`], [`diagnostics`], [`preview`], [`status`],
//! [`help`], [`prompt`]); [`worker`] runs the model and the relaxation; [`file`] writes the
//! file and its recovery file; this module sets the terminal up, runs the event loop, and puts
//! the terminal back — also after a panic, a signal or a hangup, when the unsaved text is
//! written to `FILE.recover`.

pub mod app;
pub mod buffer;
pub mod commands;
pub mod copies;
pub mod diagnostics;
pub mod file;
pub mod grid;
pub mod grid_events;
pub mod grid_rows;
pub mod help;
pub mod locate;
pub mod preview;
pub mod prompt;
pub mod source;
pub mod status;
pub mod worker;
pub mod yarns;

use std::io::{IsTerminal, Stdout};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

use crossterm::event::{
    DisableBracketedPaste, DisableMouseCapture, EnableBracketedPaste, EnableMouseCapture,
};
use crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use ratatui::Frame;
use ratatui::Terminal;
use ratatui::backend::CrosstermBackend;
use ratatui::layout::{Constraint, Layout, Rect};
use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
use signal_hook::iterator::Signals;

pub use app::App;
use app::Overlay;
pub use worker::Pipeline;

/// Longest sleep of the event loop, so the pipeline's reports are shown promptly.
const IDLE: Duration = Duration::from_millis(50);

/// How often the watcher looks for a signal or a closed terminal.
const WATCH: Duration = Duration::from_millis(50);

/// The exit status after a signal or a hangup: 128 + the signal, as a shell reports it.
const EXIT_SIGNALLED: i32 = 128;

/// Draws the whole screen.
pub fn draw(frame: &mut Frame, app: &mut App) {
    let [main, status_area] =
        Layout::vertical([Constraint::Min(0), Constraint::Length(2)]).areas(frame.area());
    let [left, right] =
        Layout::horizontal([Constraint::Percentage(58), Constraint::Percentage(42)]).areas(main);
    // The diagnostics pane is as tall as its lines, up to 6 of them.
    let problems = app.diagnostic_count().clamp(1, 6) as u16;
    let [grid_area, diagnostics_area] =
        Layout::vertical([Constraint::Min(5), Constraint::Length(problems + 2)]).areas(left);
    let [source_area, preview_area] =
        Layout::vertical([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(right);
    if app.preview.full {
        // Only the preview: the other panes take no clicks.
        app.grid.area = Rect::default();
        app.source.area = Rect::default();
        app.diagnostics.area = Rect::default();
        preview::draw(frame, main, app);
    } else {
        grid::draw(frame, grid_area, app);
        source::draw(frame, source_area, app);
        diagnostics::draw(frame, diagnostics_area, app);
        preview::draw(frame, preview_area, app);
    }
    status::draw(frame, status_area, app);
    if let Some(Overlay::Help { top }) = &mut app.overlay {
        help::draw(frame, top);
    }
    prompt::draw(frame, app, status_area);
}

/// Runs the editor on `path` until the user quits; the error says what went wrong and where
/// the unsaved text went.
pub fn run(path: &Path) -> Result<(), String> {
    if !std::io::stdin().is_terminal() || !std::io::stdout().is_terminal() {
        return Err("knitc edit needs a terminal".to_owned());
    }
    let mut app = App::open(path, Pipeline::threaded(), Instant::now())?;
    let rescue = Arc::new(Mutex::new(Rescue::default()));
    watch(rescue.clone())?;
    let ui_thread = std::thread::current().id();
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        // Other threads report their panics to the editor instead of over the screen.
        if std::thread::current().id() == ui_thread {
            restore_terminal();
            default_hook(info);
        }
    }));
    let outcome = setup_terminal()
        .map_err(|e| e.to_string())
        .map(|mut terminal| {
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                event_loop(&mut terminal, &mut app, &rescue)
            }))
        });
    restore_terminal();
    drop(std::panic::take_hook());
    match outcome {
        Err(error) => Err(format!("cannot set up the terminal: {error}")),
        Ok(Ok(Ok(()))) => {
            app.forget_recovery();
            Ok(())
        }
        Ok(Ok(Err(error))) => Err(recovered(&app, &format!("terminal error: {error}"))),
        Ok(Err(panic)) => Err(recovered(
            &app,
            &format!(
                "the editor crashed (a bug): {}",
                worker::panic_message(panic.as_ref())
            ),
        )),
    }
}

/// Says where the unsaved text was written, if there was any.
fn recovered(app: &App, why: &str) -> String {
    match app.write_recovery() {
        None => format!("{why}; there were no unsaved changes"),
        Some(Ok(path)) => format!(
            "{why}; the unsaved text is in {} (knitc edit {} offers to restore it)",
            path.display(),
            app.name
        ),
        Some(Err(error)) => format!("{why}; the unsaved text could not be kept: {error}"),
    }
}

/// What the watcher writes when the editor must stop at once: the unsaved text (kept current
/// by the event loop), its recovery file and the file's name.
#[derive(Debug, Default)]
struct Rescue {
    /// The text's revision, whether it was unsaved, and the file, when last copied.
    revision: Option<(u64, bool, PathBuf)>,
    recovery: PathBuf,
    name: String,
    unsaved: Option<String>,
}

impl Rescue {
    /// Takes the app's unsaved text when it changed since the last call.
    fn update(&mut self, app: &App) {
        let revision = Some((
            app.buffer.revision(),
            app.buffer.is_modified(),
            app.path.clone(),
        ));
        if self.revision != revision {
            self.recovery = file::recovery_path(&app.path);
            self.name.clone_from(&app.name);
            self.unsaved = app.unsaved_text().map(str::to_owned);
            self.revision = revision;
        }
    }
}

/// Starts the watcher thread: on SIGHUP, SIGTERM, SIGINT or SIGQUIT, or when the terminal is
/// closed (its input at end: crossterm would then spin on reads of nothing), it writes the
/// recovery file, puts the terminal back and exits — whatever the event loop is doing.
fn watch(rescue: Arc<Mutex<Rescue>>) -> Result<(), String> {
    let mut signals = Signals::new([SIGHUP, SIGTERM, SIGINT, SIGQUIT])
        .map_err(|error| format!("cannot watch for signals: {error}"))?;
    std::thread::Builder::new()
        .name("knitc-watch".to_owned())
        .spawn(move || {
            loop {
                let stop = match signals.pending().next() {
                    Some(signal) => Some((signal_name(signal), signal)),
                    None => terminal_closed().then_some(("the terminal closed", SIGHUP)),
                };
                if let Some((why, signal)) = stop {
                    // A copy, so the event loop never waits for this thread.
                    let copy = {
                        let rescue = rescue.lock().unwrap_or_else(PoisonError::into_inner);
                        Rescue {
                            revision: None,
                            recovery: rescue.recovery.clone(),
                            name: rescue.name.clone(),
                            unsaved: rescue.unsaved.clone(),
                        }
                    };
                    rescue_and_exit(&copy, why, EXIT_SIGNALLED + signal);
                }
                std::thread::sleep(WATCH);
            }
        })
        .map(drop)
        .map_err(|error| format!("cannot start the signal watcher: {error}"))
}

fn signal_name(signal: i32) -> &'static str {
    match signal {
        SIGHUP => "hung up (SIGHUP)",
        SIGTERM => "stopped by SIGTERM",
        SIGINT => "interrupted (SIGINT)",
        _ => "stopped by SIGQUIT",
    }
}

/// True when standard input (the terminal) hung up or is closed.
fn terminal_closed() -> bool {
    let mut input = libc::pollfd {
        fd: libc::STDIN_FILENO,
        events: 0,
        revents: 0,
    };
    // SAFETY: `input` is one valid pollfd for the call's duration; a zero timeout never blocks.
    let ready = unsafe { libc::poll(&mut input, 1, 0) };
    ready > 0 && input.revents & (libc::POLLHUP | libc::POLLERR | libc::POLLNVAL) != 0
}

/// Writes the unsaved text to the recovery file, puts the terminal back, says so and exits.
fn rescue_and_exit(rescue: &Rescue, why: &str, code: i32) -> ! {
    let outcome = match &rescue.unsaved {
        None => format!("{why}; there were no unsaved changes"),
        Some(text) => match file::write_atomically(&rescue.recovery, text.as_bytes()) {
            Ok(()) => format!(
                "{why}; the unsaved text is in {} (knitc edit {} offers to restore it)",
                rescue.recovery.display(),
                rescue.name
            ),
            Err(error) => format!(
                "{why}; the unsaved text could not be kept: cannot write {}: {error}",
                rescue.recovery.display()
            ),
        },
    };
    // Straight to the file descriptors: the event loop may hold the lock of `std::io::stdout`
    // (a watcher that waited for it was seen to hang), and this thread must not wait.
    let _ = disable_raw_mode();
    let mut reset = Vec::new();
    let _ = crossterm::queue!(
        reset,
        DisableBracketedPaste,
        DisableMouseCapture,
        LeaveAlternateScreen,
        crossterm::cursor::Show
    );
    write_to(libc::STDOUT_FILENO, &reset);
    // The terminal may be gone: a message that cannot be written is no reason to stay.
    write_to(
        libc::STDERR_FILENO,
        format!("error: {outcome}\n").as_bytes(),
    );
    // SAFETY: `_exit` ends the process at once, without the exit handlers (which flush
    // `std::io::stdout` under its lock); the recovery file is already on disk.
    unsafe { libc::_exit(code) }
}

/// Writes `bytes` to a file descriptor without any of the standard library's locks; errors
/// are ignored (the terminal may be gone).
fn write_to(descriptor: i32, mut bytes: &[u8]) {
    while !bytes.is_empty() {
        // SAFETY: the pointer and length are of a live slice.
        let written = unsafe { libc::write(descriptor, bytes.as_ptr().cast(), bytes.len()) };
        if written <= 0 {
            return;
        }
        bytes = &bytes[written as usize..];
    }
}

fn setup_terminal() -> std::io::Result<Terminal<CrosstermBackend<Stdout>>> {
    enable_raw_mode()?;
    let mut stdout = std::io::stdout();
    crossterm::execute!(
        stdout,
        EnterAlternateScreen,
        EnableMouseCapture,
        EnableBracketedPaste
    )?;
    Terminal::new(CrosstermBackend::new(stdout))
}

/// Puts the terminal back as it was; safe to call more than once.
fn restore_terminal() {
    let _ = disable_raw_mode();
    let _ = crossterm::execute!(
        std::io::stdout(),
        DisableBracketedPaste,
        DisableMouseCapture,
        LeaveAlternateScreen,
        crossterm::cursor::Show
    );
}

fn event_loop(
    terminal: &mut Terminal<CrosstermBackend<Stdout>>,
    app: &mut App,
    rescue: &Mutex<Rescue>,
) -> std::io::Result<()> {
    let mut redraw = true;
    loop {
        rescue
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .update(app);
        if redraw {
            terminal.draw(|frame| draw(frame, app))?;
            redraw = false;
        }
        if app.should_quit() {
            return Ok(());
        }
        let now = Instant::now();
        let wait = app
            .next_deadline()
            .map_or(IDLE, |due| due.saturating_duration_since(now))
            .min(IDLE);
        if crossterm::event::poll(wait)? {
            // Take every waiting event before drawing again (key repeat, pastes).
            loop {
                let event = crossterm::event::read()?;
                app.handle_event(&event, Instant::now());
                redraw = true;
                if app.should_quit() || !crossterm::event::poll(Duration::ZERO)? {
                    break;
                }
            }
        }
        redraw |= app.tick(Instant::now());
    }
}
