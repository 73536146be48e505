//! knitout interop: the outside corpus (programs written for knitout-interpreter, copied with
//! their licence into `tests/corpus/knitout/`) is imported or refused with a located reason;
//! every example survives `.knit` → knitout → `.knit`; the exported programs run in an
//! independent knitout implementation.

use std::path::Path;
use std::process::Command;

use knitc::diagnostics::{Diagnostic, Quoting, SourceFile, Style, has_errors, render_quoting};
use knitc::diagram::{Bed, Diagram, EventKind};
use knitc::relax::{RelaxOptions, relax};
use proptest::prelude::*;

use crate::generate::valid_file;

const CORPUS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/corpus/knitout");
const EXAMPLES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples");

fn file_name(path: &Path) -> String {
    path.file_name().unwrap().to_string_lossy().into_owned()
}

/// As `knitc import` quotes them: the labelled lines only.
fn rendered(name: &str, text: &str, diagnostics: &[Diagnostic]) -> String {
    render_quoting(
        &SourceFile::new(name, text),
        diagnostics,
        Style::Plain,
        100,
        Quoting::Brief,
    )
}

fn example_paths() -> Vec<std::path::PathBuf> {
    let mut paths: Vec<_> = std::fs::read_dir(EXAMPLES)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "knit"))
        .collect();
    paths.sort();
    paths
}

fn compile_example(path: &Path) -> Diagram {
    let compiled = knitc::compile(&file_name(path), &std::fs::read(path).unwrap());
    compiled.diagram.expect("examples compile")
}

#[test]
fn every_corpus_program_is_imported_checked_and_relaxed_or_refused_with_a_located_reason() {
    insta::glob!("../corpus/knitout", "*.k", |path| {
        let name = file_name(path);
        let text = std::fs::read_to_string(path).unwrap();
        let (source, diagnostics) = knitc::knitout::import(&text);
        let report = rendered(&name, &text, &diagnostics);
        let Some(source) = source else {
            let error = diagnostics
                .iter()
                .find(|d| d.is_error())
                .unwrap_or_else(|| panic!("{name}: refused without an error"));
            assert!(error.code.starts_with("knitout::"), "{name}: {error:?}");
            assert!(
                !error.span.is_empty() && error.span.end as usize <= text.len(),
                "{name}: the refusal points at the text: {error:?}"
            );
            assert!(report.contains(&format!("{name}:")), "{report}");
            insta::assert_snapshot!(report);
            return;
        };
        assert!(!has_errors(&diagnostics), "{name}: {report}");
        let knit_name = format!("{name}.knit");
        let compiled = knitc::compile(&knit_name, source.as_bytes());
        assert!(
            !has_errors(&compiled.diagnostics),
            "{name}: the imported file does not check:\n{source}\n{}",
            rendered(&knit_name, &source, &compiled.diagnostics)
        );
        let diagram = compiled
            .diagram
            .expect("a file without errors has a diagram");
        let built = knitc::model::build(&diagram);
        assert!(
            !has_errors(&built.diagnostics),
            "{name}: {:?}",
            built.diagnostics
        );
        let model = built.model.expect("a model");
        let relaxed = relax(&model, &RelaxOptions::default());
        assert!(
            !has_errors(&relaxed.diagnostics),
            "{name}: {:?}",
            relaxed.diagnostics
        );
        assert!(
            relaxed.positions.iter().flatten().all(|c| c.is_finite()),
            "{name}: relaxed positions are finite"
        );
        insta::assert_snapshot!(format!("{source}\n--- import diagnostics ---\n{report}"));
    });
}

#[test]
fn the_corpus_files_refused_are_the_malformed_ones_and_split() {
    let mut refused = Vec::new();
    for entry in std::fs::read_dir(CORPUS).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "k") {
            let (source, _) = knitc::knitout::import(&std::fs::read_to_string(&path).unwrap());
            if source.is_none() {
                refused.push(file_name(&path));
            }
        }
    }
    refused.sort();
    assert_eq!(refused, ["bad_ko.k", "bp_on_error.k", "split_pocket.k"]);
}

#[test]
fn bad_ko_is_refused_at_the_second_inhook() {
    let text = std::fs::read_to_string(format!("{CORPUS}/bad_ko.k")).unwrap();
    let (source, diagnostics) = knitc::knitout::import(&text);
    assert!(source.is_none());
    let error = diagnostics.iter().find(|d| d.is_error()).unwrap();
    assert_eq!(error.code, "knitout::hook");
    let file = SourceFile::new("bad_ko.k", text.as_str());
    assert_eq!(file.line_column(error.span.start), (8, 1));
    assert!(error.message.contains("still holds carrier 1"), "{error:?}");
}

/// Which events two diagrams must share.
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Events {
    Every,
    /// Transfers that move loops: a rack no transfer uses and a transfer from an empty
    /// needle change nothing, and import does not write them back.
    Moving,
}

/// Everything the diagram says except where in the source it was said.
pub(crate) fn assert_same_diagram(name: &str, a: &Diagram, b: &Diagram, compared: Events) {
    assert_eq!(a.name, b.name, "{name}: pattern name");
    assert_eq!(a.gating, b.gating, "{name}: gating");
    assert_eq!(a.wales, b.wales, "{name}: wales");
    assert_eq!(a.params, b.params, "{name}: parameters");
    assert_eq!(a.courses, b.courses, "{name}: courses");
    let yarns = |d: &Diagram| {
        d.yarns
            .iter()
            .map(|y| (y.name.clone(), y.color, y.radius))
            .collect::<Vec<_>>()
    };
    assert_eq!(yarns(a), yarns(b), "{name}: yarns");
    assert_eq!(a.rows.len(), b.rows.len(), "{name}: rows");
    for r in 0..a.rows.len() {
        let (x, y) = (&a.rows[r], &b.rows[r]);
        assert_eq!(
            (x.yarn, x.direction, x.course, x.rack),
            (y.yarn, y.direction, y.course, y.rack),
            "{name}: row {r}"
        );
        for bed in [Bed::Front, Bed::Back] {
            assert_eq!(
                a.row_ops(r, bed),
                b.row_ops(r, bed),
                "{name}: row {r} {bed:?}"
            );
        }
    }
    let events = |d: &Diagram| {
        d.events
            .iter()
            .filter(|e| {
                compared == Events::Every
                    || matches!(e.kind, EventKind::Transfer { loops, .. } if loops > 0)
            })
            .map(|e| (e.before_row, e.kind))
            .collect::<Vec<_>>()
    };
    assert_eq!(events(a), events(b), "{name}: transfers and racks");
    assert_eq!(a.loops, b.loops, "{name}: loops");
}

#[test]
fn every_example_survives_knitout_and_back() {
    for path in example_paths() {
        let name = file_name(&path);
        let original = compile_example(&path);
        let program = knitc::knitout::export(&original);
        let (source, diagnostics) = knitc::knitout::import(&program);
        assert!(
            diagnostics.is_empty(),
            "{name}: {}",
            rendered("exported.k", &program, &diagnostics)
        );
        let source = source.expect("an exported program imports");
        let compiled = knitc::compile(&name, source.as_bytes());
        assert!(
            compiled.diagnostics.is_empty(),
            "{name}:\n{source}\n{:#?}",
            compiled.diagnostics
        );
        assert_same_diagram(&name, &original, &compiled.diagram.unwrap(), Events::Every);
    }
}

#[test]
fn the_tiny_cable_program_is_pinned() {
    let diagram = compile_example(&Path::new(EXAMPLES).join("tiny_cable.knit"));
    insta::assert_snapshot!(knitc::knitout::export(&diagram));
}

/// An interlock as a knitout program from another tool writes it (the CMU textiles lab's
/// examples knit it so): two passes of one carrier per course, odd front and even back needles
/// leftwards, then the others rightwards, and no `;knitc course` comments.
fn interlock_program(needles: u32, courses: u32) -> String {
    let mut k =
        String::from(";!knitout-2\n;;Machine: SWGN2\n;;Gauge: 15\n;;Carriers: 1 2 3\ninhook 3\n");
    for course in 0..courses {
        for n in (1..=needles).rev() {
            let bed = if n % 2 == 1 { 'f' } else { 'b' };
            k.push_str(&format!("knit - {bed}{n} 3\n"));
        }
        if course == 0 {
            k.push_str("releasehook 3\n");
        }
        for n in 1..=needles {
            let bed = if n % 2 == 0 { 'f' } else { 'b' };
            k.push_str(&format!("knit + {bed}{n} 3\n"));
        }
    }
    k.push_str("outhook 3\n");
    k
}

#[test]
fn an_interlock_from_another_tool_imports_in_courses_and_is_at_rest() {
    let (source, diagnostics) = knitc::knitout::import(&interlock_program(12, 10));
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    let source = source.unwrap();
    assert!(
        source.contains(
            "repeat 9 {\n  course {\n    row c3 front \"K-\" * 6 back \"-K\" * 6\n    \
             row c3 front \"-K\" * 6 back \"K-\" * 6\n  }\n}\n"
        ),
        "{source}"
    );
    assert_at_rest(&source, 20, 10, true);
}

/// The imported `.knit` compiles (clean, or with warnings only), has `rows` rows in `courses`
/// courses, and its fabric is at rest from the start.
fn assert_at_rest(source: &str, rows: usize, courses: u32, clean: bool) {
    let compiled = knitc::compile("interlock.knit", source.as_bytes());
    let accepted = if clean {
        compiled.diagnostics.is_empty()
    } else {
        !knitc::diagnostics::has_errors(&compiled.diagnostics)
    };
    assert!(accepted, "{source}\n{:#?}", compiled.diagnostics);
    let diagram = compiled.diagram.unwrap();
    assert_eq!(
        (diagram.rows.len(), diagram.courses),
        (rows, courses),
        "{source}"
    );
    let model = knitc::model::build(&diagram).model.unwrap();
    let relaxed = relax(&model, &RelaxOptions::default());
    assert!(relaxed.stats.converged, "{:?}", relaxed.stats);
    assert_eq!(
        relaxed.stats.steps, 0,
        "at rest from the start: {:?}",
        relaxed.stats
    );
}

/// The CMU textiles lab's own interlock (tests/corpus/knitout-examples/): its 40 passes import
/// as 20 courses of two rows, and the fabric is at rest from the start.
#[test]
fn the_cmu_interlock_imports_in_courses_and_is_at_rest() {
    let program = include_str!("../corpus/knitout-examples/interlock.knitout");
    let (source, diagnostics) = knitc::knitout::import(program);
    assert!(
        diagnostics.iter().all(|d| !d.is_error()),
        "{diagnostics:#?}"
    );
    assert_at_rest(&source.unwrap(), 40, 20, false);
}

/// `drop` lines of a program or a `.knit` file, and the needles they name, in order.
fn drops(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|line| line.trim().strip_prefix("drop "))
        .flat_map(|needles| needles.split_whitespace().map(str::to_owned))
        .collect()
}

/// The CMU intarsia drops its yarn-tail anchors (f49..f54) and knits those needles again: the
/// drops stay drops in the diagram, and the export drops what the source dropped.
#[test]
fn the_cmu_intarsia_drops_loops_and_reuses_their_needles() {
    let program = include_str!("../corpus/knitout-examples/intarsia.knitout");
    let (source, diagnostics) = knitc::knitout::import(program);
    assert!(!has_errors(&diagnostics), "{diagnostics:#?}");
    let source = source.unwrap();
    assert_eq!(drops(&source), ["f50..f55"; 3], "{source}");
    let compiled = knitc::compile("intarsia.knit", source.as_bytes());
    assert!(
        !has_errors(&compiled.diagnostics),
        "{:#?}",
        compiled.diagnostics
    );
    let diagram = compiled.diagram.unwrap();
    let dropped = diagram.loops.iter().filter(|l| l.dropped).count();
    assert_eq!(dropped, 18, "six anchors dropped three times");
    let exported = knitc::knitout::export(&diagram);
    let mut source_drops = drops(program);
    let mut exported_drops = drops(&exported);
    assert_eq!(exported_drops.len(), 66);
    // The same needles (shifted by the import's wale numbering: f49 is wale 50), the take-off
    // in the export's order.
    let shifted = |n: &String| format!("f{}", n[1..].parse::<i64>().unwrap() + 1);
    source_drops.iter_mut().for_each(|n| *n = shifted(n));
    source_drops.sort();
    exported_drops.sort();
    assert_eq!(source_drops, exported_drops);
    let (again, _) = knitc::knitout::import(&exported);
    assert_eq!(drops(&again.unwrap()), drops(&source));
}

/// A program as knitout-interpreter 0.1.8 can read it: it refuses every `x-` extension line,
/// `;;Width:` and any machine but the Shima Seiki ones it simulates, which knitc's export
/// keeps from its source; so these lines are left out and the machine named SWG091N2.
pub(crate) fn for_knitout_interpreter(program: &str) -> String {
    let mut out = String::new();
    for line in program.lines() {
        if line.starts_with("x-") || line.starts_with(";;Width:") {
            continue;
        }
        out.push_str(if line.starts_with(";;Machine:") {
            ";;Machine: SWG091N2"
        } else {
            line
        });
        out.push('\n');
    }
    out
}

/// Runs every exported example through knitout-interpreter (PyPI), when KNITOUT_PYTHON names
/// a Python that has it; .ci/run sets that up in `target/kovenv`. Without it: a note, or a
/// failure under `CI=true`.
#[test]
fn exported_examples_run_in_knitout_interpreter() {
    let Some(python) = std::env::var_os("KNITOUT_PYTHON") else {
        crate::missing_tool(
            "knitout-interpreter (KNITOUT_PYTHON is not set)",
            "exported knitout",
        );
        return;
    };
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("knitout-export");
    std::fs::create_dir_all(&dir).unwrap();
    let mut programs = Vec::new();
    for path in example_paths() {
        let program = knitc::knitout::export(&compile_example(&path));
        let out = dir.join(file_name(&path).replace(".knit", ".k"));
        std::fs::write(&out, program).unwrap();
        programs.push(out);
    }
    // An imported program with drops in its middle, exported.
    let intarsia = include_str!("../corpus/knitout-examples/intarsia.knitout");
    let source = knitc::knitout::import(intarsia).0.unwrap();
    let diagram = knitc::compile("intarsia.knit", source.as_bytes())
        .diagram
        .unwrap();
    let out = dir.join("intarsia.k");
    let exported = knitc::knitout::export(&diagram);
    std::fs::write(&out, for_knitout_interpreter(&exported)).unwrap();
    programs.push(out);
    const SCRIPT: &str = "\
import sys, warnings
from knitout_interpreter.run_knitout import run_knitout
warnings.simplefilter('ignore')
failed = False
for path in sys.argv[1:]:
    try:
        run_knitout(path)
        print('ok', path)
    except Exception as error:
        failed = True
        print('FAILED', path, type(error).__name__, error)
sys.exit(1 if failed else 0)
";
    let output = Command::new(&python)
        .arg("-c")
        .arg(SCRIPT)
        .args(&programs)
        .output()
        .expect("KNITOUT_PYTHON runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "knitout-interpreter refused an exported program:\n{stdout}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(
        stdout.lines().filter(|l| l.starts_with("ok ")).count(),
        programs.len()
    );
}

fn knitc(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_knitc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap()
}

#[test]
fn the_knitout_and_import_commands() {
    let exported = knitc(&["knitout", "examples/tiny_cable.knit", "-o", "-"]);
    assert_eq!(exported.status.code(), Some(0));
    let program = String::from_utf8_lossy(&exported.stdout).into_owned();
    assert!(program.starts_with(";!knitout-2\n"), "{program}");

    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("knitout-cli");
    std::fs::create_dir_all(&dir).unwrap();
    let k = dir.join("tiny_cable.k");
    std::fs::write(&k, &program).unwrap();
    let knit = dir.join("tiny_cable.knit");
    let imported = knitc(&["import", k.to_str().unwrap(), "-o", knit.to_str().unwrap()]);
    assert_eq!(imported.status.code(), Some(0), "{imported:?}");
    let checked = knitc(&["check", knit.to_str().unwrap()]);
    assert_eq!(checked.status.code(), Some(0), "{checked:?}");

    let bad = format!("{CORPUS}/bad_ko.k");
    let refused = knitc(&["import", &bad, "-o", "-"]);
    assert_eq!(refused.status.code(), Some(1));
    assert!(refused.stdout.is_empty());
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(stderr.contains("bad_ko.k:8:1"), "{stderr}");

    for command in ["knitout", "import"] {
        let help = knitc(&[command, "--help"]);
        assert_eq!(help.status.code(), Some(0));
        assert!(String::from_utf8_lossy(&help.stdout).contains("Examples:"));
    }
}

/// One line of a random knitout program: mostly stitches on a few needles by two carriers,
/// with transfers to nearby needles, racks and an occasional drop or carrier operation.
fn knitout_line() -> impl Strategy<Value = String> {
    let bed = prop::sample::select(vec!["f", "b"]);
    let needle = (bed.clone(), -2i32..6).prop_map(|(b, n)| format!("{b}{n}"));
    let direction = prop::sample::select(vec!["+", "-"]);
    let carrier = prop::sample::select(vec!["1", "2"]);
    let racking = prop::sample::select(vec!["-1", "-0.75", "0", "0", "0.25", "1", "2"]);
    let stitch = prop::sample::select(vec!["knit", "knit", "tuck"]);
    let carrier_op = prop::sample::select(vec!["in", "inhook", "releasehook", "out", "outhook"]);
    prop_oneof![
        10 => (stitch, direction.clone(), needle.clone(), carrier.clone())
            .prop_map(|(op, d, n, c)| format!("{op} {d} {n} {c}")),
        1 => (direction, needle.clone(), carrier.clone())
            .prop_map(|(d, n, c)| format!("miss {d} {n} {c}")),
        3 => (bed, -2i32..6, -2i32..=2).prop_map(|(b, n, d)| {
            let other = if b == "f" { "b" } else { "f" };
            format!("xfer {b}{n} {other}{}", n + d)
        }),
        3 => racking.prop_map(|r| format!("rack {r}")),
        1 => needle.prop_map(|n| format!("drop {n}")),
        1 => (carrier_op, carrier).prop_map(|(op, c)| format!("{op} {c}")),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    /// Generated `.knit` files survive knitout and back: rows, courses, loops and every
    /// transfer that moves loops.
    #[test]
    fn generated_files_survive_knitout_and_back((text, _, _) in valid_file()) {
        let compiled = knitc::compile("generated.knit", text.as_bytes());
        let original = compiled.diagram.expect("generated files compile");
        prop_assume!(!original.loops.is_empty());
        let program = knitc::knitout::export(&original);
        let (source, diagnostics) = knitc::knitout::import(&program);
        prop_assert!(diagnostics.is_empty(), "{}\n{:#?}", program, diagnostics);
        let again = knitc::compile("generated.knit", source.expect("imports").as_bytes());
        let again = again.diagram.expect("a diagram");
        assert_same_diagram("generated file", &original, &again, Events::Moving);
    }

    /// Import never panics, its diagnostics point into the text, and whatever it accepts
    /// checks clean as a `.knit` file and survives export and import again.
    #[test]
    fn whatever_import_accepts_checks_clean_and_round_trips(
        lines in prop::collection::vec(knitout_line(), 0..40)
    ) {
        let text = format!(";!knitout-2\n;;Carriers: 1 2\nin 1\nin 2\n{}\n", lines.join("\n"));
        let (source, diagnostics) = knitc::knitout::import(&text);
        for d in &diagnostics {
            prop_assert!(d.span.end as usize <= text.len(), "{:?}", d);
        }
        if let Some(source) = source {
            let compiled = knitc::compile("imported.knit", source.as_bytes());
            prop_assert!(
                !has_errors(&compiled.diagnostics),
                "{}\n{}\n{}",
                text,
                source,
                rendered("imported.knit", &source, &compiled.diagnostics)
            );
            let diagram = compiled.diagram.expect("a diagram");
            let program = knitc::knitout::export(&diagram);
            let (again, diagnostics) = knitc::knitout::import(&program);
            prop_assert!(diagnostics.is_empty(), "{}\n{:#?}", program, diagnostics);
            let again = knitc::compile("imported.knit", again.expect("imports").as_bytes());
            let again = again.diagram.expect("a diagram");
            assert_same_diagram("random program", &diagram, &again, Events::Every);
        }
    }
}

#[test]
fn a_program_with_thousands_of_errors_prints_a_few_kilobytes_and_their_count() {
    let mut program = String::from(";!knitout-2\n;;Carriers: 1\n");
    for i in 0..3000 {
        program.push_str(&format!("xfer f{i} f{}\n", i + 1));
    }
    let scratch = std::env::temp_dir().join(format!("knitc-errors-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    let input = scratch.join("errors.k");
    std::fs::write(&input, &program).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_knitc"))
        .args(["import", "--color", "never"])
        .arg(&input)
        .args(["-o", "-"])
        .output()
        .unwrap();
    std::fs::remove_dir_all(&scratch).unwrap();
    let stderr = String::from_utf8(output.stderr).unwrap();
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(stderr.len() < 5000, "{} bytes:\n{stderr}", stderr.len());
    // The import keeps 200 diagnostics; five are shown, one line each.
    assert_eq!(stderr.matches("stays on one bed").count(), 5, "{stderr}");
    assert!(!stderr.contains("xfer f5 f6"), "{stderr}");
    assert!(
        stderr.ends_with("… and 195 more errors, not shown\n"),
        "{stderr}"
    );
}

/// The passes of a knitout program as (direction, carrier, stitch number in force) with the
/// count of their stitches: what a machine is told to knit and at which loop size.
fn passes_with_stitch_numbers(program: &str) -> Vec<(String, String, Option<String>, usize)> {
    let mut passes: Vec<(String, String, Option<String>, usize)> = Vec::new();
    let mut stitch = None;
    let mut open = false;
    for line in program.lines() {
        let words: Vec<&str> = line.split(';').next().unwrap().split_whitespace().collect();
        match words.as_slice() {
            ["x-stitch-number", n] => stitch = Some(n.to_string()),
            ["knit" | "tuck", d, _, c] => match passes.last_mut() {
                Some(last) if open && last.0 == *d && last.1 == *c => last.3 += 1,
                _ => {
                    passes.push((d.to_string(), c.to_string(), stitch.clone(), 1));
                    open = true;
                }
            },
            ["miss", ..] => {}
            _ => open = false,
        }
    }
    passes
}

/// A cast-on at stitch number 5 and a body at 3 (as a machine program sets them): imported,
/// the `.knit` says where they change, and the export sets them before the same passes.
#[test]
fn stitch_numbers_survive_import_and_export_before_the_same_passes() {
    let mut program = String::from(";!knitout-2\n;;Carriers: 1 2 3\nx-stitch-number 5\ninhook 3\n");
    for n in (1..=6).rev() {
        program.push_str(&format!("tuck - f{n} 3\n"));
    }
    program.push_str("releasehook 3\nx-stitch-number 3\n");
    for row in 0..4 {
        let needles: Vec<u32> = if row % 2 == 0 {
            (1..=6).collect()
        } else {
            (1..=6).rev().collect()
        };
        let d = if row % 2 == 0 { '+' } else { '-' };
        for n in needles {
            program.push_str(&format!("knit {d} f{n} 3\n"));
        }
    }
    program.push_str("outhook 3\n");
    let (source, diagnostics) = knitc::knitout::import(&program);
    assert!(diagnostics.is_empty(), "{diagnostics:#?}");
    let source = source.unwrap();
    let statements: Vec<&str> = source
        .lines()
        .skip_while(|l| !l.is_empty())
        .filter(|l| !l.is_empty())
        .collect();
    assert_eq!(
        statements,
        [
            // `inhook` before and `releasehook` after the first row: what the export writes.
            "stitch 5",
            "row c3 <- front \"T\" * 6",
            "stitch 3",
            "repeat 4 {",
            "  row c3 front \"K\" * 6",
            "}",
        ]
    );
    let diagram = knitc::compile("s.knit", source.as_bytes()).diagram.unwrap();
    let exported = knitc::knitout::export(&diagram);
    let five = Some("5".to_owned());
    let three = Some("3".to_owned());
    let expected: Vec<_> = [("-", five, 6)]
        .into_iter()
        .chain((0..4).map(|r| (if r % 2 == 0 { "+" } else { "-" }, three.clone(), 6)))
        .map(|(d, s, n)| (d.to_owned(), "3".to_owned(), s, n))
        .collect();
    assert_eq!(
        passes_with_stitch_numbers(&exported),
        expected,
        "{exported}"
    );
    // The source's passes, on the same carrier 3.
    assert_eq!(passes_with_stitch_numbers(&program), expected);
}

/// A gauge-7 Kniterate program (the Kniterate backend's small square) keeps its machine,
/// gauge, carriers, stitch number and extensions through import and export.
#[test]
fn a_kniterate_program_keeps_its_machine_gauge_and_extensions() {
    let program = include_str!("../corpus/knitout-backend-kniterate/small-square.k");
    let (source, diagnostics) = knitc::knitout::import(program);
    assert!(!has_errors(&diagnostics), "{diagnostics:#?}");
    let source = source.unwrap();
    for line in ["machine \"Kniterate\"", "gauge 7", "carriers 6", "stitch 5"] {
        assert!(source.lines().any(|l| l == line), "{line}:\n{source}");
    }
    let diagram = knitc::compile("square.knit", source.as_bytes())
        .diagram
        .unwrap();
    let exported = knitc::knitout::export(&diagram);
    assert!(
        exported.starts_with(";!knitout-2\n;;Machine: Kniterate\n;;Gauge: 7\n;;Position: Keep\n"),
        "{exported}"
    );
    assert!(
        exported.contains("\n;;Carriers: 1 2 3 4 5 6\n"),
        "{exported}"
    );
    let extensions = |text: &str| -> Vec<String> {
        text.lines()
            .filter(|l| l.starts_with("x-"))
            .map(|l| l.split(';').next().unwrap().trim().to_owned())
            .collect()
    };
    assert_eq!(extensions(program), extensions(&exported));
    assert_eq!(
        passes_with_stitch_numbers(program).len(),
        passes_with_stitch_numbers(&exported).len()
    );
}
