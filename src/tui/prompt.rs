//! The prompts: the `:` command line and its commands, and the questions asked before
//! quitting with unsaved changes, when a recovery file is found and before an edit to a
//! repeated unit; the keys they take and
//! their drawing.

use std::time::Instant;

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, BorderType, Clear, Paragraph, Wrap};

use super::app::{App, MessageKind, Overlay};
use super::buffer::ChangeKind;
use super::help;

/// The text typed after `:`, with a cursor (a character index).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CommandLine {
    pub text: String,
    pub cursor: usize,
}

impl CommandLine {
    pub fn insert(&mut self, c: char) {
        let at = self.byte_offset();
        self.text.insert(at, c);
        self.cursor += 1;
    }

    /// Deletes the character before the cursor; false when there was none.
    pub fn backspace(&mut self) -> bool {
        if self.cursor == 0 {
            return false;
        }
        self.cursor -= 1;
        let at = self.byte_offset();
        self.text.remove(at);
        true
    }

    pub fn left(&mut self) {
        self.cursor = self.cursor.saturating_sub(1);
    }

    pub fn right(&mut self) {
        self.cursor = (self.cursor + 1).min(self.text.chars().count());
    }

    fn byte_offset(&self) -> usize {
        self.text
            .char_indices()
            .nth(self.cursor)
            .map_or(self.text.len(), |(i, _)| i)
    }
}

/// A command of the `:` line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Command {
    /// `:w`
    Save,
    /// `:w FILE`: save under a new name and go on editing that file.
    SaveAs(String),
    /// `:q` (asks when there are unsaved changes)
    Quit,
    /// `:q!`
    QuitDiscarding,
    /// `:wq` or `:x`
    SaveAndQuit,
    /// `:export OUT.obj|ply|json`
    Export(String),
    /// `:render OUT.png|svg`
    Render(String),
    /// `:help`
    Help,
}

/// Reads a command line; the error says what is accepted.
pub fn parse_command(line: &str) -> Result<Command, String> {
    let line = line.trim();
    let (word, rest) = line.split_once(char::is_whitespace).unwrap_or((line, ""));
    let rest = rest.trim();
    let path = |what: &str, formats: &str| {
        if rest.is_empty() {
            Err(format!(":{what} needs a file name: :{what} OUT.{formats}"))
        } else {
            Ok(rest.to_owned())
        }
    };
    let no_argument = |command: Command| {
        if rest.is_empty() {
            Ok(command)
        } else {
            Err(format!(":{word} takes no argument"))
        }
    };
    match word {
        "w" | "write" if rest.is_empty() => Ok(Command::Save),
        "w" | "write" => Ok(Command::SaveAs(rest.to_owned())),
        "q" | "quit" => no_argument(Command::Quit),
        "q!" | "quit!" => no_argument(Command::QuitDiscarding),
        "wq" | "x" => no_argument(Command::SaveAndQuit),
        "export" => path("export", "obj|ply|json").map(Command::Export),
        "render" => path("render", "png|svg").map(Command::Render),
        "help" | "h" => no_argument(Command::Help),
        "" => {
            Err("type a command: w, w FILE, q, q!, wq, export FILE, render FILE, help".to_owned())
        }
        other => Err(format!(
            "unknown command :{other} (w, w FILE, q, q!, wq, export FILE, render FILE, help)"
        )),
    }
}

impl App {
    pub(super) fn overlay_key(&mut self, key: KeyEvent, now: Instant) {
        let Some(overlay) = self.overlay.take() else {
            return;
        };
        let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
        match overlay {
            Overlay::Help { mut top } => {
                if help::key(&mut top, key) {
                    self.overlay = Some(Overlay::Help { top });
                }
            }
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
                    if self.request_save(None, true) {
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
                    self.source.cursor = 0;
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
                    format!(
                        "kept {} (offered again next time, unless an edit here replaces it)",
                        path.display()
                    ),
                ),
                _ => self.overlay = Some(Overlay::Recover { path, text }),
            },
            copies @ Overlay::Copies { .. } => self.copies_key(key, copies, now),
            Overlay::Overwrite {
                conflict,
                path,
                then_quit,
            } => match key.code {
                KeyCode::Char('y') => {
                    if self.write_file(&path) && then_quit {
                        self.quit = true;
                    }
                }
                KeyCode::Esc | KeyCode::Char('n') => self.say(
                    MessageKind::Warning,
                    format!("not saved: {} is as it was", path.display()),
                ),
                _ => {
                    self.overlay = Some(Overlay::Overwrite {
                        conflict,
                        path,
                        then_quit,
                    })
                }
            },
        }
    }
}

/// Draws the open prompt, if any: the command line over the status bar's message line,
/// questions as a box.
pub fn draw(frame: &mut Frame, app: &App, status_area: Rect) {
    match &app.overlay {
        Some(Overlay::Command(line)) => {
            let status_area = Rect {
                y: status_area.bottom().saturating_sub(1),
                height: 1.min(status_area.height),
                ..status_area
            };
            let text = Line::from(vec![
                Span::styled(":", Style::new().add_modifier(Modifier::BOLD)),
                Span::raw(line.text.clone()),
            ]);
            frame.render_widget(Clear, status_area);
            frame.render_widget(Paragraph::new(text), status_area);
            let column = u16::try_from(line.cursor).unwrap_or(u16::MAX);
            let x = status_area.x.saturating_add(1).saturating_add(column);
            frame
                .set_cursor_position((x.min(status_area.right().saturating_sub(1)), status_area.y));
        }
        Some(Overlay::Quit) => question_box(
            frame,
            " Unsaved changes ",
            &format!("{} has changes that are not saved.", app.name),
            "[s] save and quit   [d] discard them and quit   [Esc] keep editing",
        ),
        Some(Overlay::Recover { path, .. }) => question_box(
            frame,
            " Recovery file ",
            &format!(
                "{} holds unsaved work from an editor that stopped (a crash or a signal).",
                path.display()
            ),
            "[r] restore it (then Ctrl-S saves it)   [d] delete it   [Esc] open the file as it is",
        ),
        Some(Overlay::Overwrite { conflict, path, .. }) => question_box(
            frame,
            " Save? ",
            &conflict.question(&path.display().to_string()),
            "[y] save anyway   [n] [Esc] do not save",
        ),
        Some(Overlay::Copies {
            copies, question, ..
        }) => question_box(
            frame,
            " Repeated ",
            question,
            &format!("[a] change all {copies}   [o] only this one   [Esc] cancel"),
        ),
        Some(Overlay::Help { .. }) | None => {}
    }
}

/// A box in the middle of the screen with a question and its answers, as tall as its
/// wrapped text (up to the screen's height).
fn question_box(frame: &mut Frame, title: &str, text: &str, answers: &str) {
    let screen = frame.area();
    let width = screen.width.min(84);
    let block = Block::bordered()
        .border_type(BorderType::Double)
        .title(title)
        .style(Style::new().fg(Color::White).bg(Color::Black));
    let body = vec![
        Line::raw(text.to_owned()),
        Line::raw(""),
        Line::styled(answers.to_owned(), Style::new().fg(Color::Yellow)),
    ];
    let paragraph = Paragraph::new(body).wrap(Wrap { trim: true });
    let lines = paragraph.line_count(width.saturating_sub(2));
    let height = u16::try_from(lines + 2)
        .unwrap_or(u16::MAX)
        .min(screen.height);
    let area = Rect {
        x: screen.x + (screen.width - width) / 2,
        y: screen.y + (screen.height - height) / 2,
        width,
        height,
    };
    frame.render_widget(Clear, area);
    frame.render_widget(paragraph.block(block), area);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_are_read_with_their_file_names() {
        assert_eq!(parse_command("w"), Ok(Command::Save));
        assert_eq!(parse_command(" wq "), Ok(Command::SaveAndQuit));
        assert_eq!(
            parse_command("export out dir/a b.obj"),
            Ok(Command::Export("out dir/a b.obj".to_owned()))
        );
        assert_eq!(
            parse_command("render x.png"),
            Ok(Command::Render("x.png".to_owned()))
        );
        assert!(
            parse_command("export")
                .unwrap_err()
                .contains("needs a file name")
        );
        assert_eq!(
            parse_command("w copy.knit"),
            Ok(Command::SaveAs("copy.knit".to_owned()))
        );
        assert!(parse_command("q now").is_err());
        assert!(parse_command("frobnicate").unwrap_err().contains("unknown"));
    }

    #[test]
    fn the_command_line_edits_at_its_cursor() {
        let mut line = CommandLine::default();
        for c in "wé".chars() {
            line.insert(c);
        }
        line.left();
        line.insert('q');
        assert_eq!(line.text, "wqé");
        assert!(line.backspace());
        line.right();
        assert!(line.backspace());
        assert_eq!(line.text, "w");
    }
}
