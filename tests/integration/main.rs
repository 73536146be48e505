//! Integration tests, in one binary (as ripgrep does): examples, the bad-input corpus, the
//! command line, and properties of the front end.

mod bad;
mod cli;
mod contract;
mod effects;
mod examples;
mod generate;
mod geometry;
mod knitout;
mod model;
mod properties;
mod relax;
mod tui;
mod well_posed;

use std::path::Path;

/// A path relative to the crate root, with `/` separators, for stable snapshot text.
pub fn relative(path: &Path) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    path.strip_prefix(root)
        .unwrap_or(path)
        .to_string_lossy()
        .replace('\\', "/")
}
