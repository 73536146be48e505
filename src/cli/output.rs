//! Where the commands write: stdout for results, stderr for diagnostics, styled for the
//! terminal or plain.

use std::io::{IsTerminal, Write};

use super::ColorChoice;
use crate::diagnostics::{self, Diagnostic, Setting, SourceFile, Style};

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
        let list: Vec<Diagnostic> = list.iter().cloned().map(with_flag_advice).collect();
        let text = diagnostics::render(file, &list, self.style, 100);
        let _ = self.err.write_all(text.as_bytes());
    }

    pub fn flush(&mut self) -> std::io::Result<()> {
        self.out.flush()?;
        self.err.flush()
    }
}

/// Names the command-line flag of the setting a diagnostic speaks of: the label says which flag
/// made it an error, the help which flag may avoid it.
fn with_flag_advice(mut diagnostic: Diagnostic) -> Diagnostic {
    let flag = |name: &str| format!("--{}", name.replace('_', "-"));
    match diagnostic.setting {
        Some(Setting::On(name)) => {
            diagnostic.label = format!("{} ({})", diagnostic.label, flag(name));
        }
        Some(Setting::Try { name, value }) => {
            let advice = format!("use {} {value}", flag(name));
            diagnostic.help = Some(match diagnostic.help.take() {
                Some(help) => format!("{help}, or {advice}"),
                None => advice,
            });
        }
        None => {}
    }
    diagnostic
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostics::Span;

    #[test]
    fn the_flag_of_a_setting_is_added_to_the_label_or_the_help() {
        let strict = Diagnostic::error("knit::dt_unstable", "dt", Span::new(0, 0))
            .with_label("refused in strict mode")
            .with_setting(Setting::On("strict"));
        assert_eq!(
            with_flag_advice(strict).label,
            "refused in strict mode (--strict)"
        );
        let solver = Setting::Try {
            name: "max_steps",
            value: "100",
        };
        let diverged = Diagnostic::error("knit::diverged", "d", Span::new(0, 0))
            .with_help("lower dt")
            .with_setting(solver);
        assert_eq!(
            with_flag_advice(diverged).help.as_deref(),
            Some("lower dt, or use --max-steps 100")
        );
        let plain = Diagnostic::error("knit::x", "x", Span::new(0, 0)).with_help("h");
        assert_eq!(with_flag_advice(plain.clone()), plain);
    }
}
