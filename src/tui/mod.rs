//! The terminal editor (`knitc edit FILE`): the stitch grid, the source, the diagnostics and a
//! live preview of the relaxed model, with the pipeline on a worker thread.
//!
//! [`app`] holds the state and handles keys without touching the terminal; one file per
//! component draws it ([`grid`], [`source`], [`diagnostics`], [`preview`], [`status`],
//! [`help`], [`prompt`]); [`worker`] runs the model and the relaxation; this module sets the
//! terminal up, runs the event loop, and puts the terminal back — also after a panic or a
//! signal, when the unsaved text is written to `FILE.recover`.

pub mod app;
pub mod buffer;
pub mod diagnostics;
pub mod grid;
pub mod help;
pub mod locate;
pub mod preview;
pub mod prompt;
pub mod source;
pub mod status;
pub mod worker;

use std::io::{IsTerminal, Stdout};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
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
use ratatui::layout::{Constraint, Layout};

pub use app::App;
use app::Overlay;
pub use worker::Pipeline;

/// Longest sleep of the event loop, so the pipeline's reports are shown promptly.
const IDLE: Duration = Duration::from_millis(50);

/// Draws the whole screen.
pub fn draw(frame: &mut Frame, app: &mut App) {
    let [main, status_area] =
        Layout::vertical([Constraint::Min(0), Constraint::Length(2)]).areas(frame.area());
    let [left, right] =
        Layout::horizontal([Constraint::Percentage(58), Constraint::Percentage(42)]).areas(main);
    let [grid_area, diagnostics_area] =
        Layout::vertical([Constraint::Min(5), Constraint::Length(8)]).areas(left);
    let [source_area, preview_area] =
        Layout::vertical([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(right);
    grid::draw(frame, grid_area, app);
    source::draw(frame, source_area, app);
    diagnostics::draw(frame, diagnostics_area, app);
    preview::draw(frame, preview_area, app);
    status::draw(frame, status_area, app);
    if app.overlay == Some(Overlay::Help) {
        help::draw(frame);
    }
    prompt::draw(frame, app, status_area);
}

/// How the event loop ended.
enum End {
    Quit,
    Signal,
}

/// Runs the editor on `path` until the user quits; the error says what went wrong and where
/// the unsaved text went.
pub fn run(path: &Path) -> Result<(), String> {
    if !std::io::stdin().is_terminal() || !std::io::stdout().is_terminal() {
        return Err("knitc edit needs a terminal".to_owned());
    }
    let mut app = App::open(path, Pipeline::threaded(), Instant::now())?;
    let signalled = Arc::new(AtomicBool::new(false));
    let flag = signalled.clone();
    // SIGINT, SIGTERM and SIGHUP: the event loop sees the flag within IDLE.
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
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
                event_loop(&mut terminal, &mut app, &signalled)
            }))
        });
    restore_terminal();
    drop(std::panic::take_hook());
    match outcome {
        Err(error) => Err(format!("cannot set up the terminal: {error}")),
        Ok(Ok(Ok(End::Quit))) => Ok(()),
        Ok(Ok(Ok(End::Signal))) => Err(recovered(&app, "stopped by a signal")),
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
    signalled: &AtomicBool,
) -> std::io::Result<End> {
    let mut redraw = true;
    loop {
        if signalled.load(Ordering::SeqCst) {
            return Ok(End::Signal);
        }
        if redraw {
            terminal.draw(|frame| draw(frame, app))?;
            redraw = false;
        }
        if app.should_quit() {
            return Ok(End::Quit);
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
