//! Scaling (issue #4): time and peak heap to ρ < 1e-6 on generated single-bed tuck patterns of
//! about 10^2 … 10^6 masses, for the default solver and the paper's Verlet. The paper found time
//! linear in loops; the aim is the default solver relaxing 10^6 masses in under a minute in at
//! most 1 KiB per mass. Prints a table and the log-log slope of time against masses, and writes
//! docs/perf/scaling.svg (target/scaling.svg when limited to smaller sizes).
//!
//! `cargo bench --bench scaling` runs every size; `cargo bench --bench scaling -- 1e5` stops at
//! 10^5 masses. Without `--bench` (`cargo test --benches`, clippy) it relaxes the smallest
//! pattern only and writes nothing.

use std::time::{Duration, Instant};

use knitc::relax::{RelaxOptions, RelaxStats, Solver, relax_from};
use plotters::prelude::*;

#[path = "common/counting.rs"]
mod counting;
#[path = "common/patterns.rs"]
mod patterns;
use patterns::tuck_pattern;

/// Pattern sides (wales = rows, a multiple of 4 for the tuck repeat) and the size they stand for.
const SIZES: [(usize, f64); 5] = [(12, 1e2), (36, 1e3), (108, 1e4), (340, 1e5), (1076, 1e6)];
const TOLERANCE: f64 = 1e-6;
/// Wall time after which a run is cancelled (checked whenever the solver reports progress:
/// every 128 Verlet steps, every Newton iteration) and marked capped. Solver-independent,
/// unlike a step count.
const CAP: Duration = Duration::from_secs(180);
const PLOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/perf/scaling.svg");
const PARTIAL_PLOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/target/scaling.svg");

/// One relaxation: its statistics and memory, per mass.
struct Row {
    masses: usize,
    solver: Solver,
    stats: RelaxStats,
    model_bytes: usize,
    relax_peak: usize,
}

impl Row {
    fn capped(&self) -> bool {
        !self.stats.converged
    }

    fn bytes_per_mass(&self) -> (usize, usize) {
        (
            self.model_bytes / self.masses,
            self.relax_peak / self.masses,
        )
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let full = args.iter().any(|a| a == "--bench");
    let largest = args
        .iter()
        .skip(1)
        .find_map(|a| a.parse::<f64>().ok())
        .unwrap_or(f64::INFINITY);
    let sizes: Vec<usize> = SIZES
        .iter()
        .filter(|&&(_, nominal)| nominal <= largest)
        .map(|&(side, _)| side)
        .take(if full { SIZES.len() } else { 1 })
        .collect();
    // The default solver, and Verlet as the paper's baseline (once if they are the same).
    let default = RelaxOptions::default().solver;
    let mut solvers = vec![default];
    if default != Solver::Verlet {
        solvers.push(Solver::Verlet);
    }

    println!(
        "| masses | solver | converged | steps | force evals | factorizations | time | µs per mass | model B/mass | relax peak B/mass | total B/mass |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    for side in sizes {
        let model = tuck_pattern(side, side);
        let masses = model.masses.len();
        for &solver in &solvers {
            let options = RelaxOptions {
                solver,
                tolerance: Some(TOLERANCE),
                // The time cap decides, whatever a solver's steps are.
                max_steps: Some(1_000_000_000),
                // Time to the residual only: the closing one-Newton-step estimate is not part
                // of reaching it.
                estimate_error: false,
                ..RelaxOptions::default()
            };
            let clock = Instant::now();
            let (relaxed, relax_peak) = counting::peak_during(|| {
                relax_from(&model, &options, &model.positions, &mut |_| {
                    clock.elapsed() < CAP
                })
            });
            let row = Row {
                masses,
                solver,
                relax_peak,
                stats: relaxed.stats,
                model_bytes: model.heap_bytes(),
            };
            drop(relaxed.positions);
            let s = &row.stats;
            let (model_b, relax_b) = row.bytes_per_mass();
            println!(
                "| {masses} | {} | {} | {} | {} | {} | {:.3} s | {:.2} | {model_b} | {relax_b} | {} |",
                label(solver),
                if row.capped() { "no (capped)" } else { "yes" },
                s.steps,
                s.force_evaluations,
                s.factorizations,
                s.seconds,
                s.seconds * 1e6 / masses as f64,
                model_b + relax_b,
            );
            rows.push(row);
        }
    }

    println!();
    for &solver in &solvers {
        let runs: Vec<&Row> = rows
            .iter()
            .filter(|r| r.solver == solver && !r.capped())
            .collect();
        if runs.len() < 2 {
            continue;
        }
        let time = slope(runs.iter().map(|r| (r.masses as f64, r.stats.seconds)));
        let steps = slope(runs.iter().map(|r| (r.masses as f64, r.stats.steps as f64)));
        println!(
            "{}: time ∝ masses^{time:.2}, steps ∝ masses^{steps:.2} (least squares over the {} converged sizes; the paper: time ∝ loops)",
            solver.name(),
            runs.len()
        );
    }

    let svg = plot(&rows, &solvers).expect("plot renders");
    if full {
        // A run limited to smaller sizes writes its plot to target/, so that it never replaces
        // the committed one of the full run.
        let path = if largest.is_finite() {
            PARTIAL_PLOT
        } else {
            PLOT
        };
        let folder = std::path::Path::new(path)
            .parent()
            .expect("the plot has a folder");
        std::fs::create_dir_all(folder).expect("the plot folder can be created");
        std::fs::write(path, svg).expect("plot can be written");
        println!("wrote {path}");
    }
}

/// The solver's name, marked when it is the default.
fn label(solver: Solver) -> String {
    if solver == RelaxOptions::default().solver {
        format!("{} (default)", solver.name())
    } else {
        solver.name().to_owned()
    }
}

/// The least-squares slope of ln y against ln x.
fn slope(points: impl Iterator<Item = (f64, f64)>) -> f64 {
    let logs: Vec<(f64, f64)> = points.map(|(x, y)| (x.ln(), y.ln())).collect();
    let n = logs.len() as f64;
    let (mx, my) = logs
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let (sxy, sxx) = logs.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    sxy / sxx
}

/// Time and memory per mass against masses, one line per solver; hollow markers are capped runs.
fn plot(rows: &[Row], solvers: &[Solver]) -> Result<String, Box<dyn std::error::Error>> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1200, 480)).into_drawing_area();
        root.fill(&WHITE)?;
        let panels = root.split_evenly((1, 2));
        let seconds = rows.iter().map(|r| r.stats.seconds);
        let (low, high) = seconds.fold((60.0f64, 60.0f64), |(lo, hi), s| (lo.min(s), hi.max(s)));
        let mut time = ChartBuilder::on(&panels[0])
            .caption(format!("time to ρ < {TOLERANCE:e}"), ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(
                (50f64..2e6).log_scale(),
                ((low / 2.0).max(1e-4)..high * 2.0).log_scale(),
            )?;
        time.configure_mesh()
            .x_desc("masses")
            .y_desc("wall time (s)")
            .x_label_formatter(&|m| format!("{m:e}"))
            .y_label_formatter(&|s| format!("{s:e}"))
            .label_style(("sans-serif", 14))
            .draw()?;
        let most_bytes = rows
            .iter()
            .map(|r| (r.model_bytes + r.relax_peak) / r.masses)
            .fold(1024, usize::max) as f64;
        let mut memory = ChartBuilder::on(&panels[1])
            .caption("heap per mass: model + relaxation peak", ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d((50f64..2e6).log_scale(), 0f64..most_bytes * 1.15)?;
        memory
            .configure_mesh()
            .x_desc("masses")
            .y_desc("bytes per mass")
            .x_label_formatter(&|m| format!("{m:e}"))
            .y_label_formatter(&|b| format!("{b:.0}"))
            .label_style(("sans-serif", 14))
            .draw()?;

        for (i, &solver) in solvers.iter().enumerate() {
            let colour = Palette99::pick(i).to_rgba();
            let mine: Vec<&Row> = rows.iter().filter(|r| r.solver == solver).collect();
            let name = label(solver);
            let marker = |r: &Row, y: f64| {
                let style = if r.capped() {
                    colour.stroke_width(2)
                } else {
                    colour.filled()
                };
                Circle::new((r.masses as f64, y), 5, style)
            };
            time.draw_series(LineSeries::new(
                mine.iter().map(|r| (r.masses as f64, r.stats.seconds)),
                colour.stroke_width(2),
            ))?
            .label(&name)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2)));
            time.draw_series(mine.iter().map(|r| marker(r, r.stats.seconds)))?;
            let total = |r: &Row| ((r.model_bytes + r.relax_peak) / r.masses) as f64;
            memory
                .draw_series(LineSeries::new(
                    mine.iter().map(|r| (r.masses as f64, total(r))),
                    colour.stroke_width(2),
                ))?
                .label(&name)
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            memory.draw_series(mine.iter().map(|r| marker(r, total(r))))?;
        }
        // The guides: time ∝ masses through the smallest default run, the aim at 10^6 masses,
        // and the memory aim.
        if let Some(first) = rows.first() {
            let per_mass = first.stats.seconds / first.masses as f64;
            time.draw_series(LineSeries::new(
                [1e2, 1e6].map(|m| (m, per_mass * m)),
                BLACK.mix(0.4).stroke_width(1),
            ))?
            .label("∝ masses")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.mix(0.4)));
        }
        time.draw_series([Cross::new((1e6, 60.0), 7, RED.stroke_width(2))])?
            .label("aim: 10⁶ masses in 60 s")
            .legend(|(x, y)| Cross::new((x + 10, y), 5, RED.stroke_width(2)));
        memory
            .draw_series(LineSeries::new(
                [(50.0, 1024.0), (2e6, 1024.0)],
                RED.stroke_width(1),
            ))?
            .label("aim: ≤ 1 KiB per mass")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED));
        time.configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        memory
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}
