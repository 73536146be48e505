//! `knitc diagram FILE`

use std::io::Write;

use super::{EXIT_OK, Output, compile_input};
use crate::diagram::{ChartOptions, chart_text};

pub fn run<O: Write, E: Write>(path: &str, loops: bool, output: &mut Output<O, E>) -> u8 {
    let compiled = match compile_input(path, output) {
        Ok(compiled) => compiled,
        Err(code) => return code,
    };
    if let Some(diagram) = &compiled.diagram {
        let text = chart_text(diagram, &ChartOptions { loops });
        let _ = output.out.write_all(text.as_bytes());
    }
    EXIT_OK
}
