//! Where the commands write: stdout for results, stderr for diagnostics, styled for the
//! terminal or plain.

use std::io::{IsTerminal, Write};

use super::ColorChoice;
use crate::diagnostics::{self, Diagnostic, SourceFile, Style};

pub struct Output<O: Write, E: Write> {
    pub out: O,
    pub err: E,
    pub style: Style,
}

impl<O: Write, E: Write> Output<O, E> {
    /// Fancy diagnostics only on a terminal, and never under `NO_COLOR`.
    pub fn new(out: O, err: E, color: ColorChoice) -> Self {
        let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
        let fancy = match color {
            ColorChoice::Always => true,
            ColorChoice::Never => false,
            ColorChoice::Auto => !no_color && std::io::stderr().is_terminal(),
        };
        Output {
            out,
            err,
            style: if fancy { Style::Fancy } else { Style::Plain },
        }
    }

    /// Output to buffers, plain: for tests.
    pub fn plain(out: O, err: E) -> Self {
        Output {
            out,
            err,
            style: Style::Plain,
        }
    }

    pub fn diagnostics(&mut self, file: &SourceFile, list: &[Diagnostic]) {
        if list.is_empty() {
            return;
        }
        let text = diagnostics::render(file, list, self.style, 100);
        let _ = self.err.write_all(text.as_bytes());
    }

    pub fn flush(&mut self) -> std::io::Result<()> {
        self.out.flush()?;
        self.err.flush()
    }
}
