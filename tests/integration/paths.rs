//! No test, bench or script reads a path outside the repository, so that a clone with nothing
//! beside it passes. .ci/run proves it by running the tests in such a clone; this scan catches a
//! new outside path in a plain `cargo test` too.

use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The code, the build files and the scripts; the data beside them (tests/bad, tests/corpus,
/// snapshots) holds no paths that are read.
const SCANNED: &[&str] = &[
    "Cargo.toml",
    "src",
    "grammar",
    "tests/integration",
    "benches",
    ".ci",
];

/// Directories that hold data only.
const DATA: &[&str] = &["snapshots"];

/// Scripts have no extension (`.ci/run`) or one of these.
const CODE: &[&str] = &["rs", "toml", "pest", "sh", "py"];

/// Machine-specific absolute folders, which a user's machine does not have.
const ABSOLUTE: &[&str] = &["/work/", "/home/", "/Users/"];

fn files(path: &Path, found: &mut Vec<PathBuf>) {
    if path.is_dir() {
        if DATA.iter().any(|d| path.ends_with(d)) {
            return;
        }
        for entry in std::fs::read_dir(path).unwrap() {
            files(&entry.unwrap().path(), found);
        }
    } else if path
        .extension()
        .is_none_or(|e| CODE.iter().any(|c| e == *c))
    {
        found.push(path.to_owned());
    }
}

/// Whether `line` of the file at `file` (relative to the root) names a path above the root: a
/// run of `..` components after a quote, a slash or a bracket climbs from the file's directory
/// (`include_str!`, `insta::glob!`, `dirname "$0"`), or from the root on a line that starts from
/// `CARGO_MANIFEST_DIR`.
fn leaves_the_repository(file: &Path, line: &str) -> bool {
    if ABSOLUTE.iter().any(|a| line.contains(a)) {
        return true;
    }
    let depth = if line.contains("CARGO_MANIFEST_DIR") {
        0
    } else {
        file.parent().map_or(0, |dir| dir.components().count())
    };
    let bytes = line.as_bytes();
    let mut at = 0;
    while let Some(found) = line[at..].find("..") {
        let start = at + found;
        let mut end = start;
        let mut climbs = 0;
        while line[end..].starts_with("..") {
            climbs += 1;
            end += 2;
            if line[end..].starts_with('/') {
                end += 1;
            }
        }
        let opened = matches!(
            start.checked_sub(1).map(|i| bytes[i]),
            Some(b'"' | b'/' | b'\'')
        );
        let closed =
            line[..end].ends_with('/') || matches!(bytes.get(end), Some(b'"' | b'\'') | None);
        let is_path = opened && closed;
        if is_path && climbs > depth {
            return true;
        }
        at = end;
    }
    false
}

#[test]
fn no_test_bench_or_script_reads_outside_the_repository() {
    let mut found = Vec::new();
    for path in SCANNED {
        files(&Path::new(ROOT).join(path), &mut found);
    }
    assert!(found.len() > 50, "the scan found the code: {found:?}");
    let mut outside = Vec::new();
    for path in found {
        let file = path.strip_prefix(ROOT).unwrap();
        // This file's own examples below are the paths it looks for.
        if file == Path::new(file!()) {
            continue;
        }
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        for (number, line) in text.lines().enumerate() {
            if leaves_the_repository(file, line) {
                outside.push(format!("{}:{}: {line}", file.display(), number + 1));
            }
        }
    }
    assert!(
        outside.is_empty(),
        "paths outside the repository:\n{}",
        outside.join("\n")
    );
}

#[test]
fn the_scan_finds_the_paths_that_leave() {
    let test = Path::new("tests/integration/knitout.rs");
    let leaves = |line: &str| leaves_the_repository(test, line);
    // The sibling folder's name is spliced in, so that this file names no outside path itself.
    let sibling = "shared";
    assert!(leaves(&format!(
        r#"concat!(env!("CARGO_MANIFEST_DIR"), "/../{sibling}/corpus/knitout")"#
    )));
    assert!(leaves(&format!(
        r#"insta::glob!("../../../{sibling}/corpus/knitout", "*.k", |path| {{"#
    )));
    assert!(leaves(&format!(
        r#"std::fs::read("/work/{sibling}/LANGUAGE.md")"#
    )));
    assert!(!leaves(
        r#"insta::glob!("../corpus/knitout", "*.k", |path| {"#
    ));
    assert!(!leaves(r#"include_str!("../../README.md")"#));
    assert!(!leaves("for i in 0..n { let s = &v[..2]; }"));
    let script = Path::new("docs/gallery/make.sh");
    assert!(!leaves_the_repository(
        script,
        r#"cd "$(dirname "$0")/../..""#
    ));
    assert!(leaves_the_repository(
        script,
        r#"cd "$(dirname "$0")/../../..""#
    ));
}
