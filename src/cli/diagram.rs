//! `knitc diagram FILE`

use std::io::Write;

use super::{EXIT_ERRORS, EXIT_OK, Output, read_input};
use crate::diagram::{ChartOptions, chart_text};

pub fn run<O: Write, E: Write>(path: &str, loops: bool, output: &mut Output<O, E>) -> u8 {
    let (name, bytes) = match read_input(path) {
        Ok(input) => input,
        Err(error) => {
            let _ = writeln!(output.err, "error: cannot read {path}: {error}");
            return EXIT_ERRORS;
        }
    };
    let compiled = crate::compile(&name, &bytes);
    output.diagnostics(&compiled.source, &compiled.diagnostics);
    match &compiled.diagram {
        Some(diagram) => {
            let text = chart_text(diagram, &ChartOptions { loops });
            let _ = output.out.write_all(text.as_bytes());
            EXIT_OK
        }
        None => EXIT_ERRORS,
    }
}
