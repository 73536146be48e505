//! `knitc edit FILE`: the terminal editor (src/tui).

use std::io::Write;
use std::path::Path;

use super::{EXIT_ERRORS, EXIT_OK, Output};

pub fn run<O: Write, E: Write>(file: &str, output: &mut Output<O, E>) -> u8 {
    match crate::tui::run(Path::new(file)) {
        Ok(()) => EXIT_OK,
        Err(message) => {
            let _ = writeln!(output.err, "error: {message}");
            EXIT_ERRORS
        }
    }
}
