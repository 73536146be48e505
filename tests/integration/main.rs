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
mod knitout_corpus;
mod knitout_milano;
mod model;
mod paths;
mod properties;
mod racked_rows;
mod relax;
mod sliders;
mod tui;
mod tui_copies;
mod tui_files;
mod tui_layout;
mod tui_preview;
mod well_posed;

use std::io::Write;
use std::path::Path;

/// A path relative to the crate root, with `/` separators, for stable snapshot text.
pub fn relative(path: &Path) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    path.strip_prefix(root)
        .unwrap_or(path)
        .to_string_lossy()
        .replace('\\', "/")
}

/// For a test that cannot run because an outside tool is missing: under CI (`CI` set and not
/// `false` or `0`, as insta reads it; .ci/run sets `CI=true` and installs every tool) the test
/// fails, so that a lost tool is not a silent pass; elsewhere it passes with a note written
/// straight to stderr, past the harness's capture of `eprintln!`, so that `cargo test` shows
/// what it did not check.
#[track_caller]
pub fn missing_tool(tool: &str, unchecked: &str) {
    if std::env::var("CI").is_ok_and(|v| !matches!(v.as_str(), "" | "0" | "false")) {
        panic!("{tool} is missing, so {unchecked} is not checked (CI requires it)");
    }
    // A note that cannot be written is no reason to fail the test.
    let _ = writeln!(
        std::io::stderr(),
        "note: {tool} is missing, so {unchecked} is not checked (.ci/run installs it)"
    );
}
