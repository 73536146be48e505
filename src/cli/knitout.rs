//! `knitc knitout FILE -o OUT.k`

use std::io::Write;

use super::{EXIT_ERRORS, EXIT_OK, Output, compile_input};

pub fn run<O: Write, E: Write>(path: &str, out_path: &str, output: &mut Output<O, E>) -> u8 {
    match compile_input(path, output) {
        Ok(compiled) => match &compiled.diagram {
            Some(diagram) => write_text(out_path, &crate::knitout::export(diagram), output),
            None => EXIT_ERRORS,
        },
        Err(code) => code,
    }
}

/// Writes a command's result to a file, or to standard output for `-`.
pub(super) fn write_text<O: Write, E: Write>(
    path: &str,
    text: &str,
    output: &mut Output<O, E>,
) -> u8 {
    let written = if path == "-" {
        output.out.write_all(text.as_bytes())
    } else {
        std::fs::write(path, text)
    };
    match written {
        Ok(()) => EXIT_OK,
        Err(error) => {
            let _ = writeln!(output.err, "error: cannot write {path}: {error}");
            EXIT_ERRORS
        }
    }
}
