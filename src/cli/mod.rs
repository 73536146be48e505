//! The `knitc` command line: argument parsing (clap) and a thin dispatch to one file per
//! command. This module and the editor are the only places that touch the terminal.

mod build;
mod check;
mod diagram;
mod edit;
mod export;
mod import;
mod knitout;
mod output;
mod relax;
mod render;
mod scene;

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

pub use output::Output;

/// Exit codes, as in ripgrep: 0 clean (or warnings only), 1 errors in the input, 2 usage; and
/// 130 (128 + SIGINT, as shells report) for a relaxation stopped by Ctrl-C, whose output holds
/// the state so far, so that a script does not take it for a converged result.
pub const EXIT_OK: u8 = 0;
pub const EXIT_ERRORS: u8 = 1;
pub const EXIT_USAGE: u8 = 2;
pub const EXIT_INTERRUPTED: u8 = 130;

#[derive(Parser, Debug)]
#[command(
    name = "knitc",
    version,
    about = "Compile weft-knitting diagrams (.knit) into yarn-level spring-mass models",
    after_help = "Examples:\n  knitc check examples/*.knit\n  knitc diagram examples/rib1x1.knit\n  knitc build examples/tuck_mesh.knit -o model.json\n\nExit status: 0 clean or warnings only, 1 errors in a file, 2 wrong usage."
)]
pub struct Cli {
    /// When to colour diagnostics (NO_COLOR is honoured under `auto`).
    #[arg(long, value_enum, default_value_t = ColorChoice::Auto, global = true)]
    pub color: ColorChoice,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ColorChoice {
    Auto,
    Always,
    Never,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Rendered diagnostics on stderr.
    Human,
    /// One JSON document on stdout.
    Json,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Check files for errors and warnings without building anything.
    #[command(
        after_help = "Examples:\n  knitc check examples/*.knit\n  knitc check --format json pattern.knit | jq '.files[].diagnostics[].message'\n  cat pattern.knit | knitc check -"
    )]
    Check {
        /// Files to check; `-` reads standard input.
        #[arg(required = true)]
        files: Vec<String>,
        /// How to report diagnostics.
        #[arg(long, value_enum, default_value_t = Format::Human)]
        format: Format,
    },
    /// Print the lowered knitting diagram as a text chart (top row first).
    #[command(
        after_help = "Examples:\n  knitc diagram examples/cable2x2.knit\n  knitc diagram --loops examples/tiny_tuck.knit"
    )]
    Diagram {
        /// The file; `-` reads standard input.
        file: String,
        /// Also list every loop: where it was formed, held and knitted off.
        #[arg(long)]
        loops: bool,
    },
    /// Relax the model to equilibrium and print a summary (or write the relaxed JSON).
    #[command(
        after_help = "Examples:\n  knitc relax examples/tuck_mesh.knit\n  knitc relax examples/cable2x2.knit -o relaxed.json --tolerance 1e-8\n  knitc relax examples/tiny_cable.knit --solver verlet\n  knitc relax examples/birdseye_jacquard.knit --dt 5 --strict   # refuse an unstable step\n  knitc relax examples/tuck_mesh.knit --solver anderson --against-verlet\n\nSolvers: auto (default: on version 2, Newton on the exact Hessian to a displacement error below 1e-6 pitches, after the local–global descent above 2 000 masses and with the descent alone above 300 000; on version 1, the paper's Verlet), verlet (the paper's damped Verlet), newton, fire, anderson (local–global descent with Anderson acceleration, from the initial state).\nCommand-line values override the file's `set` values. Ctrl-C stops and keeps the state so far (written with -o, marked not converged), and the exit code is then 130."
    )]
    Relax(relax::RelaxArgs),
    /// Compile a file into its yarn-level and stitch-level spring-mass model.
    #[command(
        after_help = "Examples:\n  knitc build examples/tuck_mesh.knit            # summary: counts per row and kind\n  knitc build examples/cable2x2.knit -o cable.json\n  knitc build examples/tiny_tuck.knit -o - | jq '.springs | length'\n  knitc build examples/tiny_cable.knit --snapshot  # the text form used for snapshot tests"
    )]
    Build(build::BuildArgs),
    /// Edit a file in the terminal: stitch grid, source, diagnostics and a live relaxed preview.
    #[command(
        after_help = "Examples:\n  knitc edit examples/tuck_mesh.knit\n  knitc edit new_pattern.knit   # a new file from a template\n\nPress ? in the editor for every key. Ctrl-S saves, Ctrl-Q quits. After a crash or a signal\nthe unsaved text is in FILE.recover, which the next knitc edit FILE offers to restore."
    )]
    Edit {
        /// The `.knit` file; started from a template when it does not exist.
        file: String,
    },
    /// Draw the yarns as a picture (SVG or PNG): relaxed, undeformed, or both side by side.
    #[command(
        after_help = "Examples:\n  knitc render examples/tuck_mesh.knit -o tuck.png --compare   # undeformed | relaxed\n  knitc render examples/cable2x2.knit -o cable.svg --undeformed # never relaxes\n  knitc render examples/rib1x1.knit -o rib_back.png --side back --size 800\n  knitc render examples/transfer_jacquard.knit -o corner.png --region 1-12,1-16 --timings\n\n--region takes 1-based WALES,ROWS ranges; either side may be left empty for all (,5-10)."
    )]
    Render(render::RenderArgs),
    /// Export the yarns as a tube mesh (OBJ with MTL, PLY) or as control points and curves (JSON).
    #[command(
        after_help = "Examples:\n  knitc export examples/cable3x3.knit -o cable.obj           # also writes cable.mtl\n  knitc export examples/tuck_mesh.knit -o tuck.ply --undeformed\n  knitc export examples/tiny_tuck.knit -o - | jq '.rows[0].control | length'\n  knitc export examples/birdseye_jacquard.knit -o corner.json --region 1-8,1-12 --timings"
    )]
    Export(export::ExportArgs),
    /// Write a file as a knitout program for a V-bed knitting machine.
    #[command(
        after_help = "Examples:\n  knitc knitout examples/rib1x1.knit -o rib.k\n  knitc knitout examples/tiny_cable.knit -o - | grep xfer\n\nWale N is knitout needle N on both beds; rib is knitted at rack 0.25 (docs/knitout.md)."
    )]
    Knitout {
        /// The `.knit` file; `-` reads standard input.
        file: String,
        /// The knitout program; `-` is standard output.
        #[arg(short, long, value_name = "OUT.k")]
        output: String,
    },
    /// Read a knitout program and write it as a `.knit` file.
    #[command(
        after_help = "Examples:\n  knitc import pattern.k -o pattern.knit\n  knitc import pattern.k -o - | knitc diagram -\n\nWhat a diagram cannot represent (split, sliders, plating, knitting both beds while racked) is an error at its line (docs/knitout.md)."
    )]
    Import {
        /// The knitout program; `-` reads standard input.
        file: String,
        /// The `.knit` file; `-` is standard output.
        #[arg(short, long, value_name = "OUT.knit")]
        output: String,
    },
}

/// Runs the command line and returns the process exit code.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(error) => {
            let _ = error.print();
            return ExitCode::from(if error.use_stderr() {
                EXIT_USAGE
            } else {
                EXIT_OK
            });
        }
    };
    let stdout = std::io::stdout();
    let stderr = std::io::stderr();
    let mut output = Output::new(stdout.lock(), stderr.lock(), cli.color);
    let code = run(cli.command, &mut output);
    let _ = output.flush();
    ExitCode::from(code)
}

/// Dispatches one command.
pub fn run<O: Write, E: Write>(command: Command, output: &mut Output<O, E>) -> u8 {
    match command {
        Command::Check { files, format } => check::run(&files, format, output),
        Command::Diagram { file, loops } => diagram::run(&file, loops, output),
        Command::Relax(args) => relax::run(&args, output),
        Command::Build(args) => build::run(&args, output),
        Command::Edit { file } => edit::run(&file, output),
        Command::Render(args) => render::run(&args, output),
        Command::Export(args) => export::run(&args, output),
        Command::Knitout { file, output: path } => knitout::run(&file, &path, output),
        Command::Import { file, output: path } => import::run(&file, &path, output),
    }
}

/// Reads a file, or standard input for `-`.
fn read_input(path: &str) -> std::io::Result<(String, Vec<u8>)> {
    if path == "-" {
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut std::io::stdin(), &mut bytes)?;
        Ok(("<stdin>".to_owned(), bytes))
    } else {
        Ok((path.to_owned(), std::fs::read(path)?))
    }
}

/// Reads and compiles a file, printing its diagnostics; the result when it has a diagram (no
/// errors), else the exit code to return.
fn compile_input<O: Write, E: Write>(
    path: &str,
    output: &mut Output<O, E>,
) -> Result<crate::Compiled, u8> {
    let (name, bytes) = read_input(path).map_err(|error| {
        let _ = writeln!(output.err, "error: cannot read {path}: {error}");
        EXIT_ERRORS
    })?;
    let compiled = crate::compile(&name, &bytes);
    output.diagnostics(&compiled.source, &compiled.diagnostics);
    if compiled.diagram.is_some() {
        Ok(compiled)
    } else {
        Err(EXIT_ERRORS)
    }
}

/// Builds the model of a compiled file, printing the model's diagnostics.
fn build_model<O: Write, E: Write>(
    compiled: &crate::Compiled,
    output: &mut Output<O, E>,
) -> Result<crate::model::Model, u8> {
    let diagram = compiled.diagram.as_ref().ok_or(EXIT_ERRORS)?;
    let built = crate::model::build(diagram);
    output.diagnostics(&compiled.source, &built.diagnostics);
    built
        .model
        .filter(|_| !crate::diagnostics::has_errors(&built.diagnostics))
        .ok_or(EXIT_ERRORS)
}
