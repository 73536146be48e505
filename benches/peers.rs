//! Peers: the same version 2 model (springs, bending hinges, planar layers) relaxed by a plain
//! numpy/scipy script (`benches/peers/relax_peer.py`, damped Verlet and L-BFGS-B), the tool a
//! researcher would otherwise write, timed in the same run as knitc's default solver and its
//! Verlet. Prints the table of docs/performance.md ("Peers: numpy/scipy"); every distance is to
//! knitc's default (`auto`), rigid motion removed.
//!
//! `cargo bench --bench peers` finds Python in `PEER_PYTHON`, else `target/peervenv` (created
//! from `benches/peers/requirements.txt` when missing). Without `--bench` (`cargo test
//! --benches`, clippy) it only checks, on examples/tiny_cable.knit, that the peer's Verlet is
//! knitc's, and skips with a note when no Python with numpy and scipy is at hand; it never
//! creates the venv then.

use std::path::{Path, PathBuf};
use std::process::Command;

use knitc::model::Model;
use knitc::relax::{RelaxOptions, Relaxed, Solver, place_in_plane, relax, rigid_distance};
use serde_json::Value;

#[path = "common/patterns.rs"]
mod patterns;
use patterns::{tuck_every_fourth_row, tuck_pattern};

fn build(name: &str, text: &[u8]) -> Model {
    let diagram = knitc::compile(name, text)
        .diagram
        .expect("pattern is valid");
    knitc::model::build(&diagram).model.expect("pattern builds")
}

fn example(root: &Path, name: &str) -> Model {
    let text = std::fs::read(root.join(format!("examples/{name}.knit"))).expect("example exists");
    build(name, &text)
}

/// True when `python` imports numpy and scipy.
fn has_numpy(python: &Path) -> bool {
    Command::new(python)
        .args(["-c", "import numpy, scipy"])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// `PEER_PYTHON`, else the project's venv; with `create`, the venv is made (or brought to the
/// pinned versions) first.
fn find_python(root: &Path, create: bool) -> Option<PathBuf> {
    if let Some(python) = std::env::var_os("PEER_PYTHON") {
        let python = PathBuf::from(python);
        return has_numpy(&python).then_some(python);
    }
    let venv = root.join("target/peervenv");
    let python = venv.join("bin/python");
    if create {
        let run = |program: &Path, args: &[&str]| {
            let status = Command::new(program).args(args).status();
            assert!(
                status.is_ok_and(|s| s.success()),
                "`{} {}` failed",
                program.display(),
                args.join(" ")
            );
        };
        if !python.exists() {
            eprintln!("creating {}", venv.display());
            run(
                Path::new("python3"),
                &["-m", "venv", venv.to_str().expect("UTF-8 path")],
            );
        }
        // Quick when the pins are already installed; keeps an old venv at the pinned versions.
        let requirements = root.join("benches/peers/requirements.txt");
        run(
            &python,
            &[
                "-m",
                "pip",
                "install",
                "--quiet",
                "-r",
                requirements.to_str().expect("UTF-8 path"),
            ],
        );
    }
    has_numpy(&python).then_some(python)
}

/// One run of the peer: the method's JSON line and its final positions.
struct PeerRun {
    line: Value,
    positions: Vec<[f64; 3]>,
}

/// Writes the model JSON (as `knitc build -o` does) and runs the script on it. BLAS is held to
/// one thread, as knitc runs on one below 20 000 masses (on this 2-core machine OpenBLAS's
/// default threads made L-BFGS-B up to 60× slower on small models).
fn run_peer(
    python: &Path,
    root: &Path,
    name: &str,
    model: &Model,
    extra: &[&str],
) -> Vec<(String, PeerRun)> {
    let dir = root.join("target/peers");
    std::fs::create_dir_all(&dir).expect("target/peers");
    let model_path = dir.join(format!("{name}.json"));
    let prefix = dir.join(name);
    let file = std::fs::File::create(&model_path).expect("model file");
    let mut writer = std::io::BufWriter::new(file);
    knitc::model::json::write_json(model, None, &mut writer).expect("model JSON");
    drop(writer);
    let output = Command::new(python)
        .arg(root.join("benches/peers/relax_peer.py"))
        .arg(&model_path)
        .arg("--positions")
        .arg(&prefix)
        .args(extra)
        .env("OPENBLAS_NUM_THREADS", "1")
        .env("OMP_NUM_THREADS", "1")
        .env("MKL_NUM_THREADS", "1")
        .output()
        .expect("python runs");
    assert!(
        output.status.success(),
        "relax_peer.py failed on {name}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(|l| {
            let line: Value = serde_json::from_str(l).expect("one JSON object per line");
            let method = line["method"].as_str().expect("method").to_string();
            let positions = read_positions(&dir.join(format!("{name}.{method}.f64")));
            assert_eq!(positions.len(), model.masses.len(), "one position per mass");
            (method, PeerRun { line, positions })
        })
        .collect()
}

/// The peer's raw little-endian float64 positions (x, y, z per mass), read exactly.
fn read_positions(path: &Path) -> Vec<[f64; 3]> {
    let bytes = std::fs::read(path).expect("positions written");
    bytes
        .chunks_exact(24)
        .map(|mass| {
            std::array::from_fn(|c| {
                f64::from_le_bytes(mass[8 * c..8 * c + 8].try_into().expect("8 bytes"))
            })
        })
        .collect()
}

/// A peer's final state placed on the initial one, as knitc places every planar run's.
fn placed(positions: &[[f64; 3]], model: &Model) -> Vec<[f64; 3]> {
    let mut placed = positions.to_vec();
    place_in_plane(&mut placed, &model.positions);
    placed
}

/// Largest coordinate difference, without removing rigid motion.
fn max_difference(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The fastest of up to three runs (fewer when a run takes over 2 s), as the peer times itself.
fn relax_best_of_3(model: &Model, options: &RelaxOptions) -> Relaxed {
    let mut best = relax(model, options);
    for _ in 1..3 {
        if best.stats.seconds > 2.0 {
            break;
        }
        let again = relax(model, options);
        if again.stats.seconds < best.stats.seconds {
            best = again;
        }
    }
    best
}

fn verlet_options() -> RelaxOptions {
    RelaxOptions {
        solver: Solver::Verlet,
        ..RelaxOptions::default()
    }
}

/// The peer's Verlet must be knitc's on a version 2 model (hinges, planar): summed in knitc's
/// order it takes the same steps and lands on the same bits; summed the plain numpy way it
/// takes the same steps (±1) and lands within 1e-9, since version 2 has one equilibrium and
/// rounding differences do not grow.
fn check_same_model(python: &Path, root: &Path) {
    let model = example(root, "tiny_cable");
    assert_eq!(model.version(), 2, "the check is on the version 2 model");
    assert!(!model.hinges.is_empty(), "with hinges");
    let ours = relax(&model, &verlet_options());
    for (label, exact, extra) in [
        (
            "knitc's summation order",
            true,
            &["--methods", "verlet", "--knitc-order"][..],
        ),
        (
            "numpy's bincount order",
            false,
            &["--methods", "verlet"][..],
        ),
    ] {
        let peer = run_peer(python, root, "tiny_cable_check", &model, extra);
        let (_, run) = &peer[0];
        let steps = run.line["steps"].as_u64().expect("steps");
        // knitc reports a planar state placed on the initial one; the script's is where its
        // Verlet ended, so it is placed the same way before the bits are compared.
        let theirs = placed(&run.positions, &model);
        let difference = max_difference(&theirs, &ours.positions);
        println!(
            "tiny_cable (version 2, {} hinges): knitc Verlet {} steps, numpy Verlet ({label}) \
             {steps} steps, largest position difference {difference:.1e}",
            model.hinges.len(),
            ours.stats.steps
        );
        if exact {
            assert_eq!(steps, ours.stats.steps, "step counts differ");
            assert_eq!(theirs, ours.positions, "positions differ");
        } else {
            assert!(steps.abs_diff(ours.stats.steps) <= 1, "step counts differ");
            assert!(difference <= 1e-9, "positions differ by {difference:e}");
        }
    }
}

/// One line of the table.
struct Row {
    implementation: &'static str,
    method: String,
    steps: u64,
    evals: u64,
    seconds: f64,
    residual: f64,
    converged: bool,
    energy: f64,
    positions: Vec<[f64; 3]>,
}

fn knitc_row(method: &str, run: Relaxed) -> Row {
    let s = &run.stats;
    Row {
        implementation: "knitc",
        method: method.to_string(),
        steps: s.steps,
        evals: s.force_evaluations,
        seconds: s.seconds,
        residual: s.residual,
        converged: s.converged,
        energy: s.energy,
        positions: run.positions,
    }
}

fn peer_row(implementation: &'static str, method: &str, run: PeerRun) -> Row {
    let l = &run.line;
    Row {
        implementation,
        method: method.to_string(),
        steps: l["steps"].as_u64().expect("steps"),
        evals: l["force_evaluations"].as_u64().expect("force evaluations"),
        seconds: l["seconds"].as_f64().expect("seconds"),
        residual: l["residual"].as_f64().expect("residual"),
        converged: l["converged"].as_bool().expect("converged"),
        energy: l["energy"].as_f64().expect("energy"),
        positions: run.positions,
    }
}

/// Seconds to three decimals, in milliseconds below one second.
fn time(seconds: f64) -> String {
    if seconds < 1.0 {
        format!("{:.3} ms", seconds * 1e3)
    } else {
        format!("{seconds:.3} s")
    }
}

/// The 1-minute load average (Linux), to print beside the figures.
fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|l| l.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "unknown".to_string())
}

fn main() {
    let full = std::env::args().any(|a| a == "--bench");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let Some(python) = find_python(root, full) else {
        assert!(
            !full,
            "no Python with numpy and scipy (PEER_PYTHON or target/peervenv)"
        );
        println!(
            "peers: skipped, no Python with numpy and scipy (set PEER_PYTHON, or run `cargo bench --bench peers` once to create target/peervenv)"
        );
        return;
    };
    check_same_model(&python, root);
    if !full {
        return;
    }
    let patterns = [
        ("tuck_mesh", example(root, "tuck_mesh")),
        ("tiny_cable", example(root, "tiny_cable")),
        ("birdseye_jacquard", example(root, "birdseye_jacquard")),
        ("tucks_100x100", tuck_pattern(100, 100)),
        (
            "tucks_100x100_every_fourth_row",
            tuck_every_fourth_row(100, 100),
        ),
    ];
    let default_solver = RelaxOptions::default().solver;
    let mut versions = String::new();
    let mut notes = Vec::new();
    let mut loads = vec![load_average()];
    println!(
        "| pattern (masses, hinges) | implementation | method | steps | force evals | time | residual | energy | distance to knitc {0} (pitches) | time ÷ knitc verlet | time ÷ knitc {0} |",
        default_solver.name()
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for (name, model) in &patterns {
        assert_eq!(model.version(), 2, "{name} is a version 2 model");
        let mut rows = vec![
            knitc_row(
                default_solver.name(),
                relax_best_of_3(model, &RelaxOptions::default()),
            ),
            knitc_row(
                Solver::Verlet.name(),
                relax_best_of_3(model, &verlet_options()),
            ),
        ];
        // The peer makes no error estimate (one Newton step); knitc's Verlet without it too.
        let bare = RelaxOptions {
            estimate_error: false,
            ..verlet_options()
        };
        rows.push(knitc_row(
            "verlet, no error estimate",
            relax_best_of_3(model, &bare),
        ));
        let (reference, reference_seconds) = (rows[0].positions.clone(), rows[0].seconds);
        let (verlet, verlet_steps, verlet_seconds) =
            (rows[1].positions.clone(), rows[1].steps, rows[1].seconds);
        for (method, run) in run_peer(&python, root, name, model, &["--best-of", "3"]) {
            versions = format!(
                "numpy {}, scipy {}",
                run.line["numpy"].as_str().unwrap_or("?"),
                run.line["scipy"].as_str().unwrap_or("?")
            );
            if method == "verlet" {
                notes.push(format!(
                    "{name}: numpy Verlet {} steps against knitc's {verlet_steps}, largest coordinate difference to knitc's Verlet {:.1e} pitches (placed on the initial state as knitc places it); {:.0}× knitc {}'s time",
                    run.line["steps"],
                    max_difference(&placed(&run.positions, model), &verlet) / model.params.wale_pitch,
                    run.line["seconds"].as_f64().unwrap_or(f64::NAN) / reference_seconds,
                    default_solver.name(),
                ));
                rows.push(peer_row("numpy", &method, run));
            } else {
                notes.push(format!(
                    "{name}: L-BFGS-B stopped with {}",
                    run.line["message"]
                ));
                rows.push(peer_row("scipy", "L-BFGS-B", run));
            }
        }
        // The same Verlet, each mass's forces summed in knitc's order: the exactness check.
        let check = format!("{name}_knitc_order");
        let extra = ["--methods", "verlet", "--knitc-order"];
        for (_, run) in run_peer(&python, root, &check, model, &extra) {
            notes.push(format!(
                "{name}: numpy Verlet in knitc's summation order: {} steps, largest coordinate difference to knitc's Verlet {:.1e}",
                run.line["steps"],
                max_difference(&placed(&run.positions, model), &verlet),
            ));
            rows.push(peer_row("numpy", "verlet, knitc's summation order", run));
        }
        for (i, r) in rows.iter().enumerate() {
            println!(
                "| {} | {} | {} | {} | {} | {} | {:.2e}{} | {:.9} | {:.2e} | {:.2} | {:.2} |",
                if i == 0 {
                    format!("{name} ({}, {})", model.masses.len(), model.hinges.len())
                } else {
                    String::new()
                },
                r.implementation,
                r.method,
                r.steps,
                r.evals,
                time(r.seconds),
                r.residual,
                if r.converged { "" } else { " (not converged)" },
                r.energy,
                rigid_distance(&r.positions, &reference, model.params.wale_pitch),
                r.seconds / verlet_seconds,
                r.seconds / reference_seconds,
            );
        }
        loads.push(load_average());
    }
    println!();
    println!("Peer: {versions}, Python at {}", python.display());
    println!(
        "Load average (1 min) at the start and after each pattern: {}",
        loads.join(", ")
    );
    for note in notes {
        println!("- {note}");
    }
}
