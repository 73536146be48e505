//! The `knitc` command line: argument parsing (clap) and a thin dispatch to one file per
//! command. This module and the editor are the only places that touch the terminal.

mod build;
mod check;
mod diagram;
mod import;
mod knitout;
mod output;
mod relax;

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

pub use output::Output;

/// Exit codes, as in ripgrep: 0 clean (or warnings only), 1 errors in the input, 2 usage.
pub const EXIT_OK: u8 = 0;
pub const EXIT_ERRORS: u8 = 1;
pub const EXIT_USAGE: u8 = 2;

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
        after_help = "Examples:\n  knitc relax examples/tuck_mesh.knit\n  knitc relax examples/cable2x2.knit -o relaxed.json --tolerance 1e-8\n  knitc relax examples/tiny_cable.knit --solver auto\n  knitc relax examples/birdseye_jacquard.knit --dt 5 --strict   # refuse an unstable step\n\nSolvers: verlet (the paper's damped Verlet, default), auto (Verlet, then Newton), newton, fire.\nCommand-line values override the file's `set` values. Ctrl-C stops and keeps the state so far."
    )]
    Relax {
        /// The file; `-` reads standard input.
        file: String,
        /// Write the model with `relaxed` positions and `stats` as JSON; `-` is standard output.
        #[arg(short, long, value_name = "RELAXED.json")]
        output: Option<String>,
        /// verlet, auto, newton or fire.
        #[arg(long, default_value = "verlet", value_parser = relax::parse_solver)]
        solver: crate::relax::Solver,
        /// Stop when the relative residual is below this.
        #[arg(long)]
        tolerance: Option<f64>,
        /// Time step (0 chooses it from the stability bound).
        #[arg(long)]
        dt: Option<f64>,
        /// Velocity damping coefficient.
        #[arg(long)]
        damping: Option<f64>,
        /// Give up after this many steps.
        #[arg(long)]
        max_steps: Option<u64>,
        /// Refuse a dt above the stability bound instead of clamping it.
        #[arg(long)]
        strict: bool,
    },
    /// Compile a file into its yarn-level and stitch-level spring-mass model.
    #[command(
        after_help = "Examples:\n  knitc build examples/tuck_mesh.knit            # summary: counts per row and kind\n  knitc build examples/cable2x2.knit -o cable.json\n  knitc build examples/tiny_tuck.knit -o - | jq '.springs | length'\n  knitc build examples/tiny_cable.knit --snapshot  # the text form used for snapshot tests"
    )]
    Build {
        /// The file; `-` reads standard input.
        file: String,
        /// Write the model as JSON (MODEL.md §6) to this file; `-` is standard output.
        #[arg(short, long, value_name = "MODEL.json")]
        output: Option<String>,
        /// Print counts per row and per kind (the default when nothing else is asked).
        #[arg(long)]
        summary: bool,
        /// Print the model in its stable text form, for snapshot tests.
        #[arg(long)]
        snapshot: bool,
    },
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
        Command::Knitout { file, output: path } => knitout::run(&file, &path, output),
        Command::Import { file, output: path } => import::run(&file, &path, output),
        Command::Check { files, format } => check::run(&files, format, output),
        Command::Diagram { file, loops } => diagram::run(&file, loops, output),
        Command::Relax {
            file,
            output: path,
            solver,
            tolerance,
            dt,
            damping,
            max_steps,
            strict,
        } => relax::run(
            &relax::RelaxArgs {
                file,
                output: path,
                options: crate::relax::RelaxOptions {
                    solver,
                    tolerance,
                    dt,
                    damping,
                    max_steps,
                    strict,
                    ..Default::default()
                },
            },
            output,
        ),
        Command::Build {
            file,
            output: path,
            summary,
            snapshot,
        } => build::run(
            &build::BuildArgs {
                file,
                output: path,
                summary,
                snapshot,
            },
            output,
        ),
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
