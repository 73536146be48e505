//! The knitout corpus (tests/corpus/, each folder with its licence): every program that
//! knitout-interpreter accepts is imported, except those `tests/corpus/manifest.txt` lists as
//! refused with the reason; every import survives export and import again with its drops,
//! stitch numbers and passes; knitout-interpreter runs every export.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::process::Command;

use knitc::diagnostics::has_errors;
use knitc::diagram::{Diagram, MachineSetup};

use crate::knitout::{Events, assert_same_diagram, for_knitout_interpreter};

const CORPUS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/corpus");

/// Every knitout program of the corpus, by its path under tests/corpus, sorted.
fn corpus() -> Vec<(String, String)> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "k" || e == "knitout") {
                out.push(path);
            }
        }
    }
    let mut paths = Vec::new();
    walk(Path::new(CORPUS), &mut paths);
    let mut programs: Vec<(String, String)> = paths
        .iter()
        .map(|p| {
            let name = p.strip_prefix(CORPUS).unwrap().to_string_lossy();
            (name.replace('\\', "/"), std::fs::read_to_string(p).unwrap())
        })
        .collect();
    programs.sort();
    programs
}

/// What the manifest says of a program that is not simply imported.
#[derive(Clone, Debug, PartialEq)]
enum Expected {
    /// knitout-interpreter refuses it (its export must run).
    Invalid,
    /// knitout-interpreter refuses it and its export.
    InvalidExport,
    /// Refused by knitc with this diagnostic code.
    Refused(String),
}

/// `PATH invalid REASON…`, `PATH invalid-export REASON…` or `PATH refused CODE REASON…`, one a
/// line; `#` starts a comment.
fn manifest() -> BTreeMap<String, (Expected, String)> {
    let text = std::fs::read_to_string(format!("{CORPUS}/manifest.txt")).unwrap();
    let mut entries = BTreeMap::new();
    for line in text.lines().map(str::trim) {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let words: Vec<&str> = line.split_whitespace().collect();
        let (expected, reason) = match words.as_slice() {
            [_, "invalid", reason @ ..] => (Expected::Invalid, reason.join(" ")),
            [_, "invalid-export", reason @ ..] => (Expected::InvalidExport, reason.join(" ")),
            [_, "refused", code, reason @ ..] => {
                (Expected::Refused(code.to_string()), reason.join(" "))
            }
            _ => panic!("manifest line not understood: {line}"),
        };
        assert!(!reason.is_empty(), "manifest: no reason given: {line}");
        entries.insert(words[0].to_owned(), (expected, reason));
    }
    entries
}

/// The imported `.knit` source and its diagram.
fn import(name: &str, program: &str) -> Result<(String, Diagram), &'static str> {
    let (source, diagnostics) = knitc::knitout::import(program);
    let Some(source) = source else {
        let error = diagnostics.iter().find(|d| d.is_error());
        return Err(error.map_or("no error", |d| d.code));
    };
    let compiled = knitc::compile(&format!("{name}.knit"), source.as_bytes());
    assert!(
        !has_errors(&compiled.diagnostics),
        "{name}: the import does not check:\n{:#?}",
        compiled.diagnostics
    );
    Ok((source, compiled.diagram.unwrap()))
}

#[test]
fn the_corpus_imports_as_its_manifest_says() {
    let manifest = manifest();
    let programs = corpus();
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    for (name, program) in &programs {
        let outcome = import(name, program);
        let expected = manifest.get(name).map(|(e, _)| e);
        match (expected, &outcome) {
            (None, Ok(_)) => *counts.entry("imported".into()).or_default() += 1,
            (Some(Expected::Refused(code)), Err(found)) => {
                assert_eq!(code, found, "{name}: refused for another reason");
                let reason = &manifest[name].1;
                *counts.entry(format!("refused: {reason}")).or_default() += 1;
            }
            (Some(Expected::Invalid | Expected::InvalidExport), _) => {
                let imported = if outcome.is_ok() {
                    "imported"
                } else {
                    "refused"
                };
                let key = format!("knitout-interpreter refuses, knitc {imported}");
                *counts.entry(key).or_default() += 1;
            }
            _ => panic!("{name}: the manifest says {expected:?}, the import {outcome:?}"),
        }
    }
    for name in manifest.keys() {
        assert!(
            programs.iter().any(|(n, _)| n == name),
            "manifest: no file {name}"
        );
    }
    eprintln!("knitout corpus, {} programs: {counts:?}", programs.len());
    assert!(counts["imported"] >= 73, "{counts:?}");
}

/// The header values and every directive with where it stands (not where in the `.knit`
/// text it was written).
fn directives(setup: &MachineSetup) -> impl PartialEq + std::fmt::Debug + '_ {
    let placed: Vec<_> = setup
        .directives
        .iter()
        .map(|d| (d.before_row, d.after_events, &d.kind))
        .collect();
    let header = (
        &setup.machine,
        setup.gauge,
        &setup.position,
        setup.width,
        setup.carriers,
        &setup.yarn_carriers,
    );
    (header, placed)
}

/// What a machine does with a program, counted: stitches (`knit` and `tuck` with yarn), the
/// stitch number in force at each, and the drops that take loops off a needle.
#[derive(Debug, Default, PartialEq)]
struct MachineTrace {
    stitches: usize,
    stitch_numbers: Vec<Option<u32>>,
    /// The carrier of each stitch, in order.
    carriers: Vec<String>,
    drops: usize,
    /// Needles still holding loops at the end.
    held_at_end: usize,
    misses: usize,
}

fn trace(program: &str) -> MachineTrace {
    let mut trace = MachineTrace::default();
    let mut loops: HashMap<String, u32> = HashMap::new();
    let mut stitch = None;
    for line in program.lines() {
        let code = line.split(';').next().unwrap_or("");
        let words: Vec<&str> = code.split_whitespace().collect();
        match words.as_slice() {
            ["knit" | "tuck", _, needle, carrier, ..] => {
                trace.stitches += 1;
                trace.stitch_numbers.push(stitch);
                trace.carriers.push(carrier.to_string());
                let held = loops.entry(needle.to_string()).or_default();
                *held = if words[0] == "knit" { 1 } else { *held + 1 };
            }
            ["knit", _, needle] | ["drop", needle] if loops.remove(*needle).unwrap_or(0) > 0 => {
                trace.drops += 1;
            }
            ["xfer", from, to] => {
                let moved = loops.remove(*from).unwrap_or(0);
                if moved > 0 {
                    *loops.entry(to.to_string()).or_default() += moved;
                }
            }
            ["miss", ..] => trace.misses += 1,
            ["x-stitch-number", n] => stitch = n.parse().ok(),
            _ => {}
        }
    }
    trace.held_at_end = loops.values().filter(|&&n| n > 0).count();
    trace
}

#[test]
fn every_import_survives_export_and_import_again_with_its_drops_stitch_numbers_and_passes() {
    let mut misses = (0, 0);
    for (name, program) in corpus() {
        let Ok((_, diagram)) = import(&name, &program) else {
            continue;
        };
        let exported = knitc::knitout::export(&diagram);
        let (again, diagnostics) = knitc::knitout::import(&exported);
        assert!(
            diagnostics.is_empty(),
            "{name}: the export imports with {diagnostics:#?}"
        );
        let again = knitc::compile("again.knit", again.unwrap().as_bytes());
        let again = again.diagram.expect("the export imports again");
        assert_same_diagram(&name, &diagram, &again, Events::Every);
        assert_eq!(
            directives(&diagram.machine),
            directives(&again.machine),
            "{name}: directives"
        );
        let (source, export) = (trace(&program), trace(&exported));
        assert_eq!(source.stitches, export.stitches, "{name}: stitches");
        assert_eq!(
            source.stitch_numbers, export.stitch_numbers,
            "{name}: stitch numbers"
        );
        // Every stitch on the source's carrier: a program on carriers 3 and 5 stays on them.
        assert_eq!(source.carriers, export.carriers, "{name}: carriers");
        // The export drops what the source dropped, and then takes off what it left on.
        assert_eq!(
            source.drops + source.held_at_end,
            export.drops,
            "{name}: drops"
        );
        // The source's misses, and no miss of the export's own.
        assert_eq!(source.misses, export.misses, "{name}: misses");
        misses.0 += source.misses;
        misses.1 += export.misses;
    }
    eprintln!(
        "misses: {} in the sources, {} in the exports",
        misses.0, misses.1
    );
}

/// Runs knitout-interpreter (KNITOUT_PYTHON, as in knitout.rs) on every program of the corpus
/// and on every export: it must refuse exactly the programs the manifest calls invalid, and
/// run every export.
#[test]
fn knitout_interpreter_refuses_only_the_invalid_programs_and_runs_every_export() {
    let Some(python) = std::env::var_os("KNITOUT_PYTHON") else {
        crate::missing_tool(
            "knitout-interpreter (KNITOUT_PYTHON is not set)",
            "the knitout corpus",
        );
        return;
    };
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("knitout-corpus");
    std::fs::create_dir_all(&dir).unwrap();
    let manifest = manifest();
    let expected = |name: &str| manifest.get(name).map(|(e, _)| e.clone());
    // (what, file, whether knitout-interpreter must run it)
    let mut runs: Vec<(String, PathBuf, Option<bool>)> = Vec::new();
    for (index, (name, program)) in corpus().iter().enumerate() {
        let out = dir.join(format!("{index}.k"));
        std::fs::write(&out, for_knitout_interpreter(program)).unwrap();
        let runs_original = match expected(name) {
            None => Some(true),
            Some(Expected::Invalid | Expected::InvalidExport) => Some(false),
            Some(Expected::Refused(_)) => None,
        };
        runs.push((name.clone(), out, runs_original));
        if let Ok((_, diagram)) = import(name, program) {
            let out = dir.join(format!("{index}-exported.k"));
            let exported = knitc::knitout::export(&diagram);
            std::fs::write(&out, for_knitout_interpreter(&exported)).unwrap();
            let runs_export = expected(name) != Some(Expected::InvalidExport);
            runs.push((format!("{name} (exported)"), out, Some(runs_export)));
        }
    }
    const SCRIPT: &str = "\
import sys, warnings
from knitout_interpreter.run_knitout import run_knitout
warnings.simplefilter('ignore')
for path in sys.argv[1:]:
    try:
        run_knitout(path)
        print('ok')
    except BaseException as error:
        print('FAILED', type(error).__name__, str(error).replace('\\n', ' ')[:200])
";
    // Two interpreters, each on a contiguous half of the files (the simulation is
    // single-threaded and most of the test's time); their verdicts are read back in order.
    let half = runs.len().div_ceil(2);
    let children: Vec<_> = runs
        .chunks(half.max(1))
        .map(|part| {
            Command::new(&python)
                .arg("-c")
                .arg(SCRIPT)
                .args(part.iter().map(|(_, path, _)| path))
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .expect("KNITOUT_PYTHON runs")
        })
        .collect();
    let mut stdout = String::new();
    let mut stderr = String::new();
    for child in children {
        let output = child.wait_with_output().expect("KNITOUT_PYTHON runs");
        stdout.push_str(&String::from_utf8_lossy(&output.stdout));
        stderr.push_str(&String::from_utf8_lossy(&output.stderr));
    }
    let verdicts: Vec<&str> = stdout.lines().collect();
    assert_eq!(verdicts.len(), runs.len(), "{stdout}\n{stderr}");
    let mut failures = Vec::new();
    let mut ran = 0;
    for ((name, _, expected), verdict) in runs.iter().zip(&verdicts) {
        let Some(expected) = expected else { continue };
        ran += usize::from(*verdict == "ok");
        if (*verdict == "ok") != *expected {
            failures.push(format!("{name}: {verdict}"));
        }
    }
    assert!(
        failures.is_empty(),
        "knitout-interpreter disagrees with the manifest:\n{}",
        failures.join("\n")
    );
    eprintln!(
        "knitout-interpreter ran {ran} of {} programs and exports",
        runs.len()
    );
}
