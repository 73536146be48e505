//! `knitc check FILE...`

use std::io::Write;

use super::{EXIT_ERRORS, EXIT_OK, Format, Output, read_input};
use crate::diagnostics::{self, count};

pub fn run<O: Write, E: Write>(files: &[String], format: Format, output: &mut Output<O, E>) -> u8 {
    let mut total_errors = 0;
    let mut total_warnings = 0;
    let mut json_files = Vec::new();
    for path in files {
        let (name, bytes) = match read_input(path) {
            Ok(input) => input,
            Err(error) => {
                total_errors += 1;
                match format {
                    Format::Human => {
                        let _ = writeln!(output.err, "error: cannot read {path}: {error}");
                    }
                    Format::Json => json_files.push(serde_json::json!({
                        "file": path,
                        "errors": 1,
                        "warnings": 0,
                        "io_error": error.to_string(),
                        "diagnostics": [],
                    })),
                }
                continue;
            }
        };
        let compiled = crate::compile(&name, &bytes);
        let (errors, warnings) = count(&compiled.diagnostics);
        total_errors += errors;
        total_warnings += warnings;
        match format {
            Format::Human => output.diagnostics(&compiled.source, &compiled.diagnostics),
            Format::Json => {
                let list: Vec<_> = compiled
                    .diagnostics
                    .iter()
                    .map(|d| diagnostics::to_json(&compiled.source, d))
                    .collect();
                json_files.push(serde_json::json!({
                    "file": name,
                    "errors": errors,
                    "warnings": warnings,
                    "diagnostics": list,
                }));
            }
        }
    }
    match format {
        Format::Human => {
            let plural =
                |n: usize, word: &str| format!("{n} {word}{}", if n == 1 { "" } else { "s" });
            let _ = writeln!(
                output.err,
                "checked {}: {}, {}",
                plural(files.len(), "file"),
                plural(total_errors, "error"),
                plural(total_warnings, "warning")
            );
        }
        Format::Json => {
            let document = serde_json::json!({
                "files": json_files,
                "errors": total_errors,
                "warnings": total_warnings,
            });
            let _ = writeln!(output.out, "{document:#}");
        }
    }
    if total_errors > 0 {
        EXIT_ERRORS
    } else {
        EXIT_OK
    }
}
