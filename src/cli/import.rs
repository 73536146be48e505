//! `knitc import IN.k -o OUT.knit`

use std::io::Write;

use super::knitout::write_text;
use super::{EXIT_ERRORS, Output, read_input};
use crate::diagnostics::{SourceFile, has_errors};

pub fn run<O: Write, E: Write>(path: &str, out_path: &str, output: &mut Output<O, E>) -> u8 {
    let (name, bytes) = match read_input(path) {
        Ok(input) => input,
        Err(error) => {
            let _ = writeln!(output.err, "error: cannot read {path}: {error}");
            return EXIT_ERRORS;
        }
    };
    let (text, mut diagnostics) = crate::syntax::decode(&bytes);
    let (source, imported) = crate::knitout::import(&text);
    diagnostics.extend(imported);
    output.brief_diagnostics(&SourceFile::new(name, text), &diagnostics);
    match source {
        Some(source) if !has_errors(&diagnostics) => write_text(out_path, &source, output),
        _ => EXIT_ERRORS,
    }
}
