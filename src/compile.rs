//! The front end in one call: bytes → source file, syntax tree, diagram, diagnostics.
//! The CLI, the editor and the tests all enter the pipeline here.

use crate::diagnostics::{Diagnostic, SourceFile};
use crate::diagram::{self, Diagram};
use crate::syntax::{self, ast};

/// Everything the front end knows about one file.
#[derive(Debug)]
pub struct Compiled {
    pub source: SourceFile,
    pub syntax: ast::File,
    /// Present when the file has no errors.
    pub diagram: Option<Diagram>,
    /// Parse errors first (in file order), then the rest.
    pub diagnostics: Vec<Diagnostic>,
}

/// Reads, parses and lowers one file. `name` is shown in diagnostics; its stem names a
/// pattern that has no `pattern` statement.
pub fn compile(name: &str, bytes: &[u8]) -> Compiled {
    let (text, mut diagnostics) = syntax::decode(bytes);
    let (tree, parse_diagnostics) = syntax::parse(&text);
    diagnostics.extend(parse_diagnostics);
    let parse_failed = crate::diagnostics::has_errors(&diagnostics);
    let lowered = diagram::lower(&tree, stem(name));
    diagnostics.extend(lowered.diagnostics);
    Compiled {
        source: SourceFile::new(name, text),
        syntax: tree,
        diagram: lowered.diagram.filter(|_| !parse_failed),
        diagnostics,
    }
}

fn stem(name: &str) -> &str {
    std::path::Path::new(name)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or(name)
}
