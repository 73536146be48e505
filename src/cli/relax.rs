//! `knitc relax FILE [-o RELAXED.json] [--solver NAME] [--tolerance X] [--dt X] [--max-steps N]
//! [--against-verlet]`

use std::io::{IsTerminal, Write};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

use super::{EXIT_ERRORS, EXIT_INTERRUPTED, EXIT_OK, Output, build_model, compile_input};
use crate::diagnostics::has_errors;
use crate::model::{self, json::RelaxStats as JsonStats};
use crate::relax::{self, Progress, RelaxOptions, Relaxed, Solver};

#[derive(clap::Args, Debug)]
pub struct RelaxArgs {
    /// The file; `-` reads standard input.
    pub file: String,
    /// Write the model with `relaxed` positions and `stats` as JSON; `-` is standard output.
    #[arg(short, long, value_name = "RELAXED.json")]
    pub output: Option<String>,
    /// The solver (each is described below).
    #[arg(long, value_enum, default_value_t = Solver::Auto)]
    pub solver: Solver,
    /// Stop when the relative residual is below this.
    #[arg(long)]
    pub tolerance: Option<f64>,
    /// Time step (0 chooses it from the stability bound).
    #[arg(long)]
    pub dt: Option<f64>,
    /// Velocity damping coefficient.
    #[arg(long)]
    pub damping: Option<f64>,
    /// Give up after this many steps.
    #[arg(long)]
    pub max_steps: Option<u64>,
    /// Refuse a dt above the stability bound instead of clamping it.
    #[arg(long)]
    pub strict: bool,
    /// Also run the paper's Verlet from the same start to ρ < 1e-10 and print how far the
    /// result is from its equilibrium (rigid motion removed).
    #[arg(long)]
    pub against_verlet: bool,
}

impl RelaxArgs {
    /// The flags as the relaxation's options; what is not given comes from the file.
    fn options(&self) -> RelaxOptions {
        RelaxOptions {
            solver: self.solver,
            tolerance: self.tolerance,
            dt: self.dt,
            damping: self.damping,
            max_steps: self.max_steps,
            strict: self.strict,
            ..RelaxOptions::default()
        }
    }
}

/// `--solver` takes the solvers' own names.
impl clap::ValueEnum for Solver {
    fn value_variants<'a>() -> &'a [Solver] {
        &Solver::ALL
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.name()))
    }
}

/// Set by Ctrl-C: the run stops at its next progress report and keeps its state.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

pub fn run<O: Write, E: Write>(args: &RelaxArgs, output: &mut Output<O, E>) -> u8 {
    let mut compiled = match compile_input(&args.file, output) {
        Ok(compiled) => compiled,
        Err(code) => return code,
    };
    let model = match build_model(&compiled, output) {
        Ok(model) => model,
        Err(code) => return code,
    };
    // The model has what the rest needs; the diagram and syntax tree would only hold memory
    // through the relaxation (20–35 bytes per mass).
    compiled.diagram = None;
    compiled.syntax = Default::default();
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
    let options = args.options();
    let mut relaxed = relax_with_progress(&model, &options);
    relax::point_at_front_end_causes(&mut relaxed.diagnostics, &compiled.diagnostics);
    output.diagnostics(&compiled.source, &relaxed.diagnostics);
    if let Some(path) = &args.output {
        let stats = JsonStats {
            solver: relaxed.stats.solver.name().to_owned(),
            steps: relaxed.stats.steps,
            residual: relaxed.stats.residual,
            converged: relaxed.stats.converged,
            seconds: relaxed.stats.seconds,
            inverted_wales: relaxed.stats.folds.inverted_wales,
            row_flips: relaxed.stats.folds.row_flips,
            layer_crossings: relaxed.stats.folds.layer_crossings,
            zigzag_degrees: relaxed.stats.folds.zigzag_degrees,
            collapsed_hinges: relaxed.stats.collapsed_hinges,
        };
        let result = if path == "-" {
            model::json::write_json(&model, Some((&relaxed.positions, &stats)), &mut output.out)
                .map_err(std::io::Error::from)
                .and_then(|()| writeln!(output.out))
        } else {
            std::fs::File::create(path).and_then(|file| {
                let mut writer = std::io::BufWriter::new(file);
                model::json::write_json(&model, Some((&relaxed.positions, &stats)), &mut writer)?;
                writeln!(writer)?;
                writer.flush()
            })
        };
        if let Err(error) = result {
            let _ = writeln!(output.err, "error: cannot write {path}: {error}");
            return EXIT_ERRORS;
        }
    }
    let mut summary = summary(&relaxed);
    if args.against_verlet && !relaxed.stats.cancelled && !has_errors(&relaxed.diagnostics) {
        let verlet_options = relax::verlet_reference_options(&model, &options);
        let verlet = relax_with_progress(&model, &verlet_options);
        // Its summary line says whether it converged; only a divergence is worth a diagnostic.
        let errors: Vec<_> = verlet
            .diagnostics
            .into_iter()
            .filter(|d| d.is_error())
            .collect();
        output.diagnostics(&compiled.source, &errors);
        summary.push_str(&comparison(
            &relaxed,
            &verlet.positions,
            &verlet.stats,
            model.params.wale_pitch,
        ));
    }
    if args.output.as_deref() == Some("-") {
        let _ = output.err.write_all(summary.as_bytes());
    } else {
        let _ = output.out.write_all(summary.as_bytes());
    }
    if has_errors(&relaxed.diagnostics) {
        EXIT_ERRORS
    } else if relaxed.stats.cancelled {
        EXIT_INTERRUPTED
    } else {
        EXIT_OK
    }
}

/// Runs the relaxation with a progress bar on a terminal once it has taken a second.
fn relax_with_progress(model: &model::Model, options: &RelaxOptions) -> Relaxed {
    let started = Instant::now();
    let terminal = std::io::stderr().is_terminal();
    let bar: Arc<std::sync::Mutex<Option<ProgressBar>>> = Arc::default();
    let shared = bar.clone();
    let mut report = move |progress: &Progress| {
        if terminal && started.elapsed() > Duration::from_secs(1) {
            let mut slot = shared.lock().unwrap_or_else(|e| e.into_inner());
            let bar = slot.get_or_insert_with(|| {
                let bar = ProgressBar::new(progress.max_steps);
                bar.set_style(
                    ProgressStyle::with_template(
                        "{spinner} {msg} [{elapsed_precise}] step {pos}/{len}",
                    )
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
                );
                bar
            });
            bar.set_position(progress.step);
            bar.set_message(format!(
                "{} residual {:.2e} → {:.0e}",
                progress.solver.name(),
                progress.residual,
                progress.tolerance
            ));
        }
        !INTERRUPTED.load(Ordering::SeqCst)
    };
    let relaxed = relax::relax_from(model, options, &model.positions, &mut report);
    if let Some(bar) = bar.lock().unwrap_or_else(|e| e.into_inner()).take() {
        bar.finish_and_clear();
    }
    relaxed
}

/// The one-paragraph summary of a run.
pub fn summary(relaxed: &Relaxed) -> String {
    let s = &relaxed.stats;
    let state = if s.cancelled {
        "interrupted (state so far kept)"
    } else if s.converged {
        "converged"
    } else {
        "did not converge"
    };
    format!(
        "{solver}: {state} after {steps} steps ({forces} force evaluations, {factorizations} factorizations), residual {residual:.3e}, {error}; masses moved {low:.4}–{high:.4} pitches; {folds}; energy {energy:.6e}; dt {dt:.4}; {seconds:.3} s{zero}{collapsed}\n",
        solver = s.solver.name(),
        steps = s.steps,
        forces = s.force_evaluations,
        factorizations = s.factorizations,
        residual = s.residual,
        error = if s.error_estimate.is_nan() {
            "displacement error not estimated".to_owned()
        } else if s.error_estimate_exact {
            format!(
                "estimated displacement error {:.2e} pitches",
                s.error_estimate
            )
        } else {
            format!(
                "estimated displacement error {:.2e} pitches, likely far more (the exact Hessian is not positive definite there; a tighter --tolerance gets closer)",
                s.error_estimate
            )
        },
        folds = format_args!(
            "folds: {} inverted wales, {} row flips, {} layer crossings, zig-zag {:.2}°",
            s.folds.inverted_wales,
            s.folds.row_flips,
            s.folds.layer_crossings,
            s.folds.zigzag_degrees
        ),
        collapsed = if s.collapsed_hinges > 0 {
            format!(
                "; {} hinges with a collapsed edge skipped",
                s.collapsed_hinges
            )
        } else {
            String::new()
        },
        low = s.displacement.1,
        high = s.displacement.0,
        energy = s.energy,
        dt = s.dt,
        seconds = s.seconds,
        zero = if s.zero_length_springs > 0 {
            format!(
                "; {} zero-length spring ends skipped",
                s.zero_length_springs
            )
        } else {
            String::new()
        }
    )
}

/// The line `--against-verlet` adds: how far `relaxed` ended from the paper's Verlet run to
/// a tight residual from the same start.
pub fn comparison(
    relaxed: &Relaxed,
    verlet_positions: &[[f64; 3]],
    v: &relax::RelaxStats,
    wale_pitch: f64,
) -> String {
    let distance = relax::rigid_distance(&relaxed.positions, verlet_positions, wale_pitch);
    let how = if v.cancelled {
        format!("interrupted at residual {:.3e}", v.residual)
    } else if v.converged {
        format!("to residual {:.3e}", v.residual)
    } else {
        format!("not converged, residual {:.3e}", v.residual)
    };
    format!(
        "against verlet ({how} in {steps} steps, {seconds:.3} s): {distance:.2e} pitches from its {state}, rigid motion removed\n",
        steps = v.steps,
        seconds = v.seconds,
        state = if v.converged {
            "equilibrium"
        } else {
            "last state"
        },
    )
}
