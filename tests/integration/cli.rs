//! The real binary: exit codes, stdin, output formats, help.

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn knitc(args: &[&str], stdin: Option<&[u8]>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_knitc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env_remove("NO_COLOR")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(input) = stdin {
        child.stdin.take().unwrap().write_all(input).unwrap();
    }
    drop(child.stdin.take());
    child.wait_with_output().unwrap()
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn check_exit_codes() {
    let clean = knitc(
        &["check", "examples/jersey.knit", "examples/rib1x1.knit"],
        None,
    );
    assert_eq!(clean.status.code(), Some(0), "{}", text(&clean.stderr));
    assert!(text(&clean.stderr).contains("checked 2 files: 0 errors, 0 warnings"));

    let warnings = knitc(&["check", "tests/bad/warn_long_float.knit"], None);
    assert_eq!(warnings.status.code(), Some(0));
    assert!(text(&warnings.stderr).contains("1 warning"));

    let errors = knitc(
        &[
            "check",
            "examples/jersey.knit",
            "tests/bad/unknown_yarn.knit",
        ],
        None,
    );
    assert_eq!(errors.status.code(), Some(1));

    let usage = knitc(&["check"], None);
    assert_eq!(usage.status.code(), Some(2));
    let unknown = knitc(&["frobnicate"], None);
    assert_eq!(unknown.status.code(), Some(2));

    let missing = knitc(&["check", "no/such/file.knit"], None);
    assert_eq!(missing.status.code(), Some(1));
    assert!(text(&missing.stderr).contains("cannot read no/such/file.knit"));
}

#[test]
fn diagnostics_are_plain_when_not_a_terminal_and_name_the_place() {
    let out = knitc(&["check", "tests/bad/chart_too_short.knit"], None);
    let stderr = text(&out.stderr);
    assert!(!stderr.contains('\u{1b}'), "no colour in a pipe: {stderr}");
    assert!(
        stderr.contains("tests/bad/chart_too_short.knit:5:13"),
        "{stderr}"
    );
    assert!(stderr.contains("chart has 5 needles, wales is 6"));
    assert!(stderr.contains("help: add 1 symbol"));
    // --color always forces the fancy form even in a pipe.
    let fancy = knitc(
        &[
            "--color",
            "always",
            "check",
            "tests/bad/chart_too_short.knit",
        ],
        None,
    );
    assert!(text(&fancy.stderr).contains('\u{1b}'));
}

#[test]
fn check_reads_stdin() {
    let out = knitc(
        &["check", "-"],
        Some(b"wales 2\nyarn a\nrow a front \"K\"\n"),
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("<stdin>:3:13"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn check_json_is_one_document_with_line_and_column() {
    let out = knitc(
        &[
            "check",
            "--format",
            "json",
            "tests/bad/multi_errors.knit",
            "examples/jersey.knit",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let files = json["files"].as_array().unwrap();
    assert_eq!(files.len(), 2);
    let diagnostics = files[0]["diagnostics"].as_array().unwrap();
    assert!(diagnostics.len() >= 3);
    let first = &diagnostics[0];
    assert_eq!(first["severity"], "error");
    assert!(first["line"].as_u64().unwrap() >= 1);
    assert!(first["column"].as_u64().unwrap() >= 1);
    assert!(first["code"].as_str().unwrap().starts_with("knit::"));
    assert_eq!(files[1]["errors"], 0);
}

#[test]
fn diagram_prints_the_chart_top_row_first() {
    let out = knitc(&["diagram", "examples/tiny_tuck.knit"], None);
    assert_eq!(out.status.code(), Some(0));
    let stdout = text(&out.stdout);
    let rows: Vec<usize> = stdout
        .lines()
        .filter_map(|l| {
            let mut words = l.split_whitespace();
            let row = words.next()?.parse().ok()?;
            let _course: usize = words.next()?.parse().ok()?;
            Some(row)
        })
        .collect();
    assert_eq!(rows, [4, 3, 2, 1]);
    let loops = knitc(&["diagram", "--loops", "examples/tiny_tuck.knit"], None);
    assert!(text(&loops.stdout).contains("knitted off by"));
    let bad = knitc(&["diagram", "tests/bad/unknown_yarn.knit"], None);
    assert_eq!(bad.status.code(), Some(1));
    assert!(bad.stdout.is_empty());
}

#[test]
fn every_subcommand_has_help_with_examples() {
    for sub in ["check", "diagram", "build", "relax"] {
        let out = knitc(&[sub, "--help"], None);
        assert_eq!(out.status.code(), Some(0));
        assert!(text(&out.stdout).contains("Examples:"), "{sub}");
    }
}

#[test]
fn build_writes_json_summary_and_snapshot() {
    let out = knitc(&["build", "examples/tiny_tuck.knit"], None);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let summary = text(&out.stdout);
    assert!(
        summary.contains("14 masses (front 14, back 0)"),
        "{summary}"
    );
    assert!(summary.contains("2 tucks tied"), "{summary}");
    assert!(summary.contains("largest initial strain"), "{summary}");

    let json = knitc(&["build", "examples/tiny_tuck.knit", "-o", "-"], None);
    assert_eq!(json.status.code(), Some(0));
    let value: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(value["format"], "knitc-model");
    assert_eq!(value["masses"].as_array().unwrap().len(), 14);

    let dir = std::env::temp_dir().join(format!("knitc-build-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("model.json");
    let file = knitc(
        &[
            "build",
            "examples/tiny_tuck.knit",
            "-o",
            path.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(file.status.code(), Some(0));
    assert!(
        file.stdout.is_empty(),
        "nothing on stdout when writing a file"
    );
    let written: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    assert_eq!(written, value);
    std::fs::remove_dir_all(&dir).unwrap();

    let snapshot = knitc(&["build", "examples/tiny_tuck.knit", "--snapshot"], None);
    let snapshot = text(&snapshot.stdout);
    assert!(snapshot.starts_with("model \"Tiny tuck\""), "{snapshot}");
    assert_eq!(
        snapshot
            .lines()
            .filter(|l| l.starts_with('m') && l.contains(" row "))
            .count(),
        14
    );

    let bad = knitc(&["build", "tests/bad/unknown_yarn.knit", "-o", "-"], None);
    assert_eq!(bad.status.code(), Some(1));
    assert!(bad.stdout.is_empty());
}

/// Ctrl-C during `knitc relax`: the run stops at its next progress report, the JSON holds the
/// state so far (marked not converged), and the exit code (130) tells a script so.
#[cfg(unix)]
#[test]
fn an_interrupted_relaxation_keeps_its_state_and_exits_130() {
    let dir = std::env::temp_dir().join(format!("knitc-interrupt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("relaxed.json");
    // Verlet to a residual it needs minutes for: still running when the signal comes.
    let child = Command::new(env!("CARGO_BIN_EXE_knitc"))
        .args(["relax", "examples/cable2x2.knit", "--solver", "verlet"])
        .args(["--tolerance", "1e-14", "--max-steps", "100000000", "-o"])
        .arg(&json)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_secs(1));
    let signal = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(signal.success());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(130), "{}", text(&out.stderr));
    let summary = text(&out.stdout);
    assert!(
        summary.starts_with("verlet: interrupted (state so far kept) after"),
        "{summary}"
    );
    assert!(
        summary.contains("displacement error not estimated;"),
        "{summary}"
    );
    let value: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(value["stats"]["converged"], false);
    let steps = value["stats"]["steps"].as_u64().unwrap();
    assert!(steps > 0 && steps < 100_000_000, "{steps} steps");
    let relaxed = value["relaxed"].as_array().unwrap();
    assert_eq!(relaxed.len(), value["masses"].as_array().unwrap().len());
    // The state so far, finite.
    assert!(
        relaxed
            .iter()
            .flat_map(|p| p.as_array().unwrap())
            .all(|c| c.as_f64().unwrap().is_finite())
    );
    assert!(value["stats"]["residual"].as_f64().unwrap() < 1.0);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn relax_prints_a_summary_and_writes_relaxed_json() {
    let out = knitc(&["relax", "examples/tiny_tuck.knit"], None);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let summary = text(&out.stdout);
    assert!(summary.starts_with("auto: converged after"), "{summary}");
    assert!(
        summary.contains("estimated displacement error"),
        "{summary}"
    );
    assert!(!summary.contains("likely far more"), "{summary}");
    assert!(
        summary.contains("folds: 0 inverted wales, 0 row flips, 0 layer crossings, zig-zag"),
        "{summary}"
    );
    // Version 1 (from stdin): Verlet stopped early on a double-bed fabric, where the exact
    // Hessian is not positive definite and cannot measure the error.
    let version_1 = crate::model::version_1(include_str!("../../examples/tiny_cable.knit"));
    let early = knitc(
        &["relax", "-", "--solver", "verlet", "--tolerance", "1e-4"],
        Some(version_1.as_bytes()),
    );
    assert_eq!(early.status.code(), Some(0), "{}", text(&early.stderr));
    assert!(
        text(&early.stdout)
            .contains("pitches, likely far more (the exact Hessian is not positive definite there"),
        "{}",
        text(&early.stdout)
    );

    let json = knitc(
        &[
            "relax",
            "examples/tiny_tuck.knit",
            "-o",
            "-",
            "--solver",
            "auto",
            "--tolerance",
            "1e-9",
        ],
        None,
    );
    assert_eq!(json.status.code(), Some(0), "{}", text(&json.stderr));
    let value: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    let masses = value["masses"].as_array().unwrap().len();
    assert_eq!(value["relaxed"].as_array().unwrap().len(), masses);
    assert_eq!(value["stats"]["solver"], "auto");
    assert_eq!(value["stats"]["converged"], true);
    assert!(value["stats"]["residual"].as_f64().unwrap() < 1e-9);
    assert_eq!(value["version"], 2);
    for key in [
        "inverted_wales",
        "row_flips",
        "layer_crossings",
        "collapsed_hinges",
    ] {
        assert_eq!(value["stats"][key], 0, "{key}");
    }
    assert!(value["stats"]["zigzag_degrees"].as_f64().unwrap() < 5.0);
    assert!(
        text(&json.stderr).contains("auto: converged"),
        "summary goes to stderr with -o -"
    );

    let strict = knitc(
        &[
            "relax",
            "examples/tiny_tuck.knit",
            "--dt",
            "100",
            "--strict",
        ],
        None,
    );
    assert_eq!(strict.status.code(), Some(1));
    assert!(text(&strict.stderr).contains("above the stability bound"));
    // The library names the setting, the command line its flag.
    assert!(
        text(&strict.stderr).contains("refused in strict mode (--strict)"),
        "{}",
        text(&strict.stderr)
    );
    let clamped = knitc(&["relax", "examples/tiny_tuck.knit", "--dt", "100"], None);
    assert_eq!(clamped.status.code(), Some(0));
    assert!(text(&clamped.stderr).contains("clamped"));

    let unknown = knitc(
        &["relax", "examples/tiny_tuck.knit", "--solver", "magic"],
        None,
    );
    assert_eq!(unknown.status.code(), Some(2));
}

/// The distance from the paper's Verlet equilibrium, parsed from `--against-verlet`'s line.
fn distance_from_verlet(solver: &str, extra: &[&str]) -> (f64, String) {
    let mut args = vec![
        "relax",
        "examples/tuck_mesh.knit",
        "--solver",
        solver,
        "--against-verlet",
    ];
    args.extend_from_slice(extra);
    let out = knitc(&args, None);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let summary = text(&out.stdout);
    let line = summary
        .lines()
        .find(|l| l.starts_with("against verlet ("))
        .unwrap_or_else(|| panic!("no comparison in {summary}"))
        .to_owned();
    let distance = line
        .split("): ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|number| number.parse().ok())
        .unwrap_or_else(|| panic!("no distance in {line}"));
    (distance, line)
}

/// Version 2 has one equilibrium: every solver ends within its tolerance's reach of the
/// paper's Verlet run to ρ < 1e-10 from the same start, and `--against-verlet` says how far.
#[test]
fn relax_against_verlet_says_how_far_each_solver_ended_from_verlets_equilibrium() {
    let (auto, line) = distance_from_verlet("auto", &[]);
    assert!(auto < 1e-6, "{line}");
    assert!(line.contains("from its equilibrium"), "{line}");
    for solver in ["newton", "anderson", "fire"] {
        let (distance, line) = distance_from_verlet(solver, &[]);
        assert!(distance < 1e-3, "{solver}: {line}");
    }
    // Verlet itself at ρ < 1e-6 is close to where it is heading.
    let (verlet, line) = distance_from_verlet("verlet", &[]);
    assert!(verlet > 1e-12 && verlet < 1e-3, "{line}");
    // A step budget too small for the comparison's Verlet: the distance is to its last state.
    let (_, line) = distance_from_verlet("auto", &["--max-steps", "500"]);
    assert!(
        line.contains("not converged") && line.contains("from its last state"),
        "{line}"
    );
}

/// A full cardigan written row by row, each row a course of its own (docs/model.md, "The hard
/// cases"): `knitc check` warns `knit::one_course`, and no relaxation of it converges.
pub(crate) const ROW_BY_ROW_CARDIGAN: &str = "gating rib\nwales 12\nyarn a\nrepeat 16 {\n  row a front \"K\" * 12 back \"T\" * 12\n  row a front \"T\" * 12 back \"K\" * 12\n}\nrow a front \"K\" * 12 back \"K\" * 12\n";

/// The row-by-row cardigan: the relaxation of
/// `relax` and of `render` names the front end's `knit::one_course` as the cause.
#[test]
fn a_failed_relaxation_names_the_rows_written_as_courses_of_their_own() {
    let cardigan = ROW_BY_ROW_CARDIGAN.as_bytes();
    let svg = std::env::temp_dir().join(format!("knitc-cardigan-{}.svg", std::process::id()));
    let render = ["render", "-", "-o", svg.to_str().unwrap()];
    for args in [&["relax", "-"][..], &render[..]] {
        let run = knitc(args, Some(cardigan));
        let stderr = text(&run.stderr);
        assert!(stderr.contains("knit::one_course"), "{args:?}: {stderr}");
        assert!(
            stderr.contains("rows written as courses of their own"),
            "{args:?}: {stderr}"
        );
    }
    let _ = std::fs::remove_file(svg);
}
