//! What `knitc render` and `knitc export` share: compiling and building the model, relaxing it,
//! the `--region` argument and the `--timings` report (the columns of the paper's Table 1).

use std::io::Write;
use std::time::{Duration, Instant};

use super::{EXIT_ERRORS, Output, build_model, compile_input};
use crate::diagnostics::has_errors;
use crate::diagram::Diagram;
use crate::geometry::Region;
use crate::model::Model;

/// The arguments `render` and `export` share.
#[derive(clap::Args, Debug)]
pub struct SceneArgs {
    /// The file; `-` reads standard input.
    pub file: String,
    /// Use the initial (undeformed) structure; the model is not relaxed.
    #[arg(long)]
    pub undeformed: bool,
    /// Only these wales and rows, e.g. 1-12,1-20.
    #[arg(long, value_name = "WALES,ROWS", value_parser = parse_region)]
    pub region: Option<RegionArg>,
    /// Print the paper's Table 1 figures for this run.
    #[arg(long)]
    pub timings: bool,
}

/// A compiled file and its model.
pub struct Scene {
    pub diagram: Diagram,
    pub model: Model,
    pub source: crate::diagnostics::SourceFile,
    /// The front end's diagnostics (printed already), for the causes the relaxation's name.
    pub front_end: Vec<crate::diagnostics::Diagnostic>,
    pub model_time: Duration,
}

/// Reads, compiles and builds the model, printing diagnostics; `Err` holds the exit code.
pub fn load<O: Write, E: Write>(file: &str, output: &mut Output<O, E>) -> Result<Scene, u8> {
    let mut compiled = compile_input(file, output)?;
    let clock = Instant::now();
    let model = build_model(&compiled, output)?;
    let model_time = clock.elapsed();
    let diagram = compiled.diagram.take().ok_or(EXIT_ERRORS)?;
    Ok(Scene {
        diagram,
        model,
        source: compiled.source,
        front_end: compiled.diagnostics,
        model_time,
    })
}

/// What `render` and `export` both start with: the scene, the `--region` asked for, and the
/// relaxation unless `--undeformed` (which never relaxes).
pub fn prepare<O: Write, E: Write>(
    args: &SceneArgs,
    output: &mut Output<O, E>,
) -> Result<(Scene, Option<Region>, Option<Relaxation>), u8> {
    let scene = load(&args.file, output)?;
    let region = region(args.region.as_ref(), &scene.diagram).map_err(|message| {
        let _ = writeln!(output.err, "error: {message}");
        EXIT_ERRORS
    })?;
    let relaxation = if args.undeformed {
        None
    } else {
        Some(relax(&scene, output)?)
    };
    Ok((scene, region, relaxation))
}

/// The relaxation's result and how long it took.
pub struct Relaxation {
    pub positions: Vec<[f64; 3]>,
    pub time: Duration,
    pub steps: u64,
    pub solver: &'static str,
    /// The one-paragraph summary `knitc relax` prints.
    pub summary: String,
}

/// Relaxes with the default options, printing the relaxation's diagnostics.
pub fn relax<O: Write, E: Write>(
    scene: &Scene,
    output: &mut Output<O, E>,
) -> Result<Relaxation, u8> {
    let clock = Instant::now();
    let mut relaxed = crate::relax::relax(&scene.model, &crate::relax::RelaxOptions::default());
    let time = clock.elapsed();
    crate::relax::point_at_front_end_causes(&mut relaxed.diagnostics, &scene.front_end);
    output.diagnostics(&scene.source, &relaxed.diagnostics);
    if has_errors(&relaxed.diagnostics) {
        return Err(EXIT_ERRORS);
    }
    let summary = super::relax::summary(&relaxed);
    Ok(Relaxation {
        summary,
        positions: relaxed.positions,
        time,
        steps: relaxed.stats.steps,
        solver: relaxed.stats.solver.name(),
    })
}

/// `--region WALES,ROWS` as written: each side a 1-based range `A-B` (or `A..B`), one number,
/// or empty for all.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegionArg {
    pub wales: Option<(u32, u32)>,
    pub rows: Option<(u32, u32)>,
}

/// The clap parser of `--region`.
pub fn parse_region(text: &str) -> Result<RegionArg, String> {
    let Some((wales, rows)) = text.split_once(',') else {
        return Err(format!(
            "expected WALES,ROWS (for example 1-12,1-20 or ,5-10), found `{text}`"
        ));
    };
    Ok(RegionArg {
        wales: parse_range(wales, "wales")?,
        rows: parse_range(rows, "rows")?,
    })
}

fn parse_range(text: &str, what: &str) -> Result<Option<(u32, u32)>, String> {
    let text = text.trim();
    if text.is_empty() {
        return Ok(None);
    }
    let (from, to) = text
        .split_once("..")
        .or_else(|| text.split_once('-'))
        .unwrap_or((text, text));
    let number = |s: &str| {
        s.trim()
            .parse::<u32>()
            .ok()
            .filter(|&n| n >= 1)
            .ok_or_else(|| {
                format!("{what} `{text}`: expected a number from 1, or a range like 3-8")
            })
    };
    let (from, to) = (number(from)?, number(to)?);
    if from > to {
        return Err(format!("{what} `{text}`: the range ends before it starts"));
    }
    Ok(Some((from, to)))
}

/// The region inside the pattern, or a message saying what lies outside it.
pub fn region(arg: Option<&RegionArg>, diagram: &Diagram) -> Result<Option<Region>, String> {
    let Some(arg) = arg else {
        return Ok(None);
    };
    let rows = diagram.rows.len() as u32;
    let wales = arg.wales.unwrap_or((1, diagram.wales));
    let row_range = arg.rows.unwrap_or((1, rows));
    if wales.1 > diagram.wales {
        return Err(format!(
            "--region: wales {}-{} reach past the pattern's {} wales",
            wales.0, wales.1, diagram.wales
        ));
    }
    if row_range.1 > rows {
        return Err(format!(
            "--region: rows {}-{} reach past the pattern's {rows} rows",
            row_range.0, row_range.1
        ));
    }
    Ok(Some(Region {
        wales: wales.0..=wales.1,
        rows: row_range.0..=row_range.1,
    }))
}

/// The run's figures, as the paper's Table 1 lists them.
pub struct Timings {
    pub model: Duration,
    pub relaxation: Option<(Duration, u64, &'static str)>,
    pub control_points: Duration,
    pub drawing: Duration,
    /// What the drawing time covers, e.g. "curves 1 ms, SVG 2 ms".
    pub drawing_parts: String,
}

impl Timings {
    pub fn report(&self, scene: &Scene) -> String {
        let d = &scene.diagram;
        let tucks = d.loops.len() - d.loop_count();
        let spring_mass = self.model + self.relaxation.map_or(Duration::ZERO, |r| r.0);
        let relax_part = match self.relaxation {
            Some((time, steps, solver)) => {
                format!("relaxation {} ({solver}, {steps} steps)", seconds(time))
            }
            None => "not relaxed".to_owned(),
        };
        let memory = peak_memory().map_or("unknown".to_owned(), |bytes| {
            format!("{:.1} MiB", bytes as f64 / (1024.0 * 1024.0))
        });
        format!(
            "timings for \"{}\" ({} wales × {} rows)\n  loops                      {} ({tucks} tucks)\n  masses                     {}\n  spring-mass calculation    {} (model {}, {relax_part})\n  control-point calculation  {}\n  drawing and rendering      {} ({})\n  peak memory                {memory}\n",
            d.name,
            d.wales,
            d.rows.len(),
            d.loop_count(),
            scene.model.masses.len(),
            seconds(spring_mass),
            seconds(self.model),
            seconds(self.control_points),
            seconds(self.drawing),
            self.drawing_parts,
        )
    }
}

pub fn seconds(time: Duration) -> String {
    let s = time.as_secs_f64();
    if s >= 1.0 {
        format!("{s:.2} s")
    } else {
        format!("{:.2} ms", s * 1e3)
    }
}

/// The process's peak resident set (Linux `VmHWM`), in bytes.
fn peak_memory() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// Writes `bytes` to a file, or to standard output for `-`.
pub fn write_output<O: Write, E: Write>(
    path: &str,
    bytes: &[u8],
    output: &mut Output<O, E>,
) -> Result<(), u8> {
    let result = if path == "-" {
        output.out.write_all(bytes)
    } else {
        std::fs::write(path, bytes)
    };
    result.map_err(|error| {
        let _ = writeln!(output.err, "error: cannot write {path}: {error}");
        EXIT_ERRORS
    })
}
