//! Where the commands write: stdout for results, stderr for diagnostics, styled for the
//! terminal or plain.

use std::io::{IsTerminal, Write};

use super::ColorChoice;
use crate::diagnostics::{self, Diagnostic, Quoting, Setting, SourceFile, Style};

/// Diagnostics printed in full at most; the rest are counted, so that a file with thousands
/// of errors prints a few kilobytes.
const SHOWN: usize = 5;
/// Bytes of diagnostics printed at most, the first diagnostic always.
const SHOWN_BYTES: usize = 4096;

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
        self.diagnostics_quoting(file, list, Quoting::Context);
    }

    /// Diagnostics of a generated file: each quotes its own line (see [`Quoting::Brief`]).
    pub fn brief_diagnostics(&mut self, file: &SourceFile, list: &[Diagnostic]) {
        self.diagnostics_quoting(file, list, Quoting::Brief);
    }

    /// The first diagnostics in full, errors before warnings when not all are shown (the
    /// reason a file is refused comes first), then the count of the rest.
    fn diagnostics_quoting(&mut self, file: &SourceFile, list: &[Diagnostic], quoting: Quoting) {
        let list: Vec<Diagnostic> = list.iter().cloned().map(with_flag_advice).collect();
        let mut order: Vec<usize> = (0..list.len()).collect();
        if list.len() > SHOWN {
            order.sort_by_key(|&i| !list[i].is_error());
            order.truncate(SHOWN);
            order.sort_unstable();
        }
        let mut text = String::new();
        let mut shown = Vec::new();
        for i in order {
            let one = diagnostics::render_quoting(file, &list[i..=i], self.style, 100, quoting);
            if !shown.is_empty() && text.len() + one.len() > SHOWN_BYTES {
                break;
            }
            text.push_str(&one);
            shown.push(list[i].is_error());
        }
        if shown.len() < list.len() {
            let shown_errors = shown.iter().filter(|&&error| error).count();
            text.push_str(&left_out(&list, shown_errors, shown.len() - shown_errors));
        }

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

/// The line that counts the diagnostics not printed.
fn left_out(list: &[Diagnostic], shown_errors: usize, shown_warnings: usize) -> String {
    let (errors, warnings) = diagnostics::count(list);
    let (errors, warnings) = (errors - shown_errors, warnings - shown_warnings);
    let plural = |n: usize, word: &str| match n {
        1 => format!("1 more {word}"),
        n => format!("{n} more {word}s"),
    };
    let counts = match (errors, warnings) {
        (0, w) => plural(w, "warning"),
        (e, 0) => plural(e, "error"),
        (e, w) => format!("{} and {}", plural(e, "error"), plural(w, "warning")),
    };
    format!("… and {counts}, not shown\n")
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

    #[test]
    fn many_diagnostics_print_a_few_kilobytes_and_the_count_of_the_rest() {
        let text = "x\n".repeat(1000);
        let file = SourceFile::new("t.k", text.as_str());
        let mut list: Vec<Diagnostic> = (0..3)
            .map(|i| Diagnostic::warning("knit::w", "a warning", Span::new(2 * i, 2 * i + 1)))
            .collect();
        list.extend((0..997).map(|i| {
            let at = Span::new(2 * (i + 3), 2 * (i + 3) + 1);
            Diagnostic::error("knit::e", "an error", at).with_related(Span::new(0, 1), "cause")
        }));
        let mut output = Output::plain(Vec::new(), Vec::new());
        output.brief_diagnostics(&file, &list);
        let printed = String::from_utf8(output.err).unwrap();
        assert!(
            printed.len() <= SHOWN_BYTES + 100,
            "{} bytes",
            printed.len()
        );
        assert_eq!(printed.matches("an error").count(), SHOWN, "{printed}");
        assert!(
            !printed.contains("a warning"),
            "errors come first: {printed}"
        );
        assert!(
            printed.ends_with("… and 992 more errors and 3 more warnings, not shown\n"),
            "{printed}"
        );
    }

    #[test]
    fn a_few_diagnostics_are_all_printed_in_their_order() {
        let file = SourceFile::new("t.k", "a\nb\n");
        let list = [
            Diagnostic::warning("knit::w", "first", Span::new(0, 1)),
            Diagnostic::error("knit::e", "second", Span::new(2, 3)),
        ];
        let mut output = Output::plain(Vec::new(), Vec::new());
        output.diagnostics(&file, &list);
        let printed = String::from_utf8(output.err).unwrap();
        let (first, second) = (printed.find("first"), printed.find("second"));
        assert!(first.unwrap() < second.unwrap(), "{printed}");
        assert!(!printed.contains("not shown"), "{printed}");
    }
}
