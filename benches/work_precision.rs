//! Work against precision (issue #4), in the style of the SciML work-precision diagrams: every
//! solver of `Solver::ALL`, and Verlet at other time steps and dampings, each swept over
//! tolerances, on three examples and on generated single-bed tuck patterns of 10^4 and 10^5
//! masses. A run's precision is its displacement error: the largest distance of a mass from a
//! reference equilibrium (converged to ρ < 1e-12) after removing rigid motion
//! (`rigid_distance`), in wale pitches. Its work: wall time, and force evaluations.
//!
//! `cargo bench --bench work_precision` prints a markdown table and writes
//! target/work_precision.csv, docs/perf/work_precision_time.svg and
//! docs/perf/work_precision_work.svg; `-- NAME` runs only the patterns whose name contains
//! NAME and writes its plots to target/ instead. Without `--bench` (`cargo test --benches`,
//! clippy) it runs tiny_cable at one tolerance and writes nothing.

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use knitc::model::Model;
use knitc::relax::{RelaxOptions, RelaxStats, Solver, relax, relax_from, rigid_distance};
use plotters::coord::Shift;
use plotters::prelude::*;

#[path = "common/patterns.rs"]
mod patterns;
use patterns::tuck_pattern;

/// The reference's residual.
const REFERENCE: f64 = 1e-12;
/// Errors below this are drawn at it: the reference is not known more closely.
const ERROR_FLOOR: f64 = 1e-12;
const OUT: &str = env!("CARGO_MANIFEST_DIR");

/// One pattern and how hard to work on it.
struct Case {
    name: String,
    model: Model,
    tolerances: &'static [f64],
    /// Also sweep Verlet at other Δt and dampings (too slow on 10^5 masses for the budget).
    variants: bool,
    /// Wall time after which a run is cancelled and drawn as not converged. A time, not a step
    /// count, so that it bounds every solver alike; checked whenever a solver reports progress.
    cap: Duration,
    /// Verlet steps for the reference before it is handed to Newton polishing.
    reference_steps: u64,
}

/// One curve: a solver with fixed settings, run at every tolerance of its case.
struct Series {
    label: String,
    options: RelaxOptions,
    /// A Verlet variant (drawn thinner, with triangles).
    variant: bool,
}

/// One run of one series.
struct Point {
    series: usize,
    tolerance: f64,
    stats: RelaxStats,
    diverged: bool,
    error: f64,
}

impl Point {
    fn status(&self) -> &'static str {
        if self.stats.converged {
            "converged"
        } else if self.diverged {
            "diverged"
        } else {
            "capped"
        }
    }

    fn work(&self) -> u64 {
        self.stats.force_evaluations
    }
}

/// A finished case: its curves and the reference they were measured against.
struct Measured {
    case: Case,
    series: Vec<Series>,
    points: Vec<Point>,
    reference: String,
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let full = args.iter().any(|a| a == "--bench");
    let filter = args.iter().find(|a| !a.starts_with('-'));
    let cases = if full {
        full_cases(filter)
    } else {
        quick_case()
    };

    let clock = Instant::now();
    let mut csv = String::from(
        "pattern,masses,series,tolerance,status,steps,force_evaluations,factorizations,seconds,residual,error_pitches,reference\n",
    );
    println!(
        "| pattern (masses) | series | tolerance | status | steps | force evals | factorizations | time | residual | error (pitches) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let mut measured = Vec::new();
    for case in cases {
        let m = measure(case);
        let masses = m.case.model.masses.len();
        for p in &m.points {
            let s = &p.stats;
            let label = &m.series[p.series].label;
            println!(
                "| {} ({masses}) | {label} | {:.0e} | {} | {} | {} | {} | {:.3} s | {:.1e} | {:.2e} |",
                m.case.name,
                p.tolerance,
                p.status(),
                s.steps,
                s.force_evaluations,
                s.factorizations,
                s.seconds,
                s.residual,
                p.error
            );
            writeln!(
                csv,
                "{},{masses},{label},{:e},{},{},{},{},{:.6},{:e},{:e},\"{}\"",
                m.case.name,
                p.tolerance,
                p.status(),
                s.steps,
                s.force_evaluations,
                s.factorizations,
                s.seconds,
                s.residual,
                p.error,
                m.reference
            )
            .unwrap();
        }
        measured.push(m);
    }
    println!("\n| pattern | reference |\n|---|---|");
    for m in &measured {
        println!("| {} | {} |", m.case.name, m.reference);
    }
    println!("\ntotal {:.0} s", clock.elapsed().as_secs_f64());

    let time = plot(&measured, "wall time (s)", |p| p.stats.seconds).expect("plot renders");
    let work = plot(&measured, "force evaluations", |p| p.work() as f64).expect("plot renders");
    if full {
        std::fs::create_dir_all(format!("{OUT}/target")).expect("target/ can be created");
        let table = format!("{OUT}/target/work_precision.csv");
        std::fs::write(&table, csv).expect("target/ is writable");
        println!("wrote {table}");
        // A partial run's plots go to target/, so they never replace the committed ones.
        let folder = match filter {
            None => format!("{OUT}/docs/perf"),
            Some(_) => format!("{OUT}/target"),
        };
        std::fs::create_dir_all(&folder).expect("the plot folder can be created");
        for (name, svg) in [("time", time), ("work", work)] {
            let path = format!("{folder}/work_precision_{name}.svg");
            std::fs::write(&path, svg).expect("the plot folder is writable");
            println!("wrote {path}");
        }
    }
}

/// The examples and the generated 10^4- and 10^5-mass patterns (those whose name contains
/// `filter`). The caps keep the whole run under 20 minutes on two cores.
fn full_cases(filter: Option<&String>) -> Vec<Case> {
    const TOLERANCES: &[f64] = &[1e-3, 1e-4, 1e-5, 1e-6, 1e-8];
    let wanted = |name: &str| filter.is_none_or(|f| name.contains(f.as_str()));
    let mut cases = Vec::new();
    for name in ["tuck_mesh", "cable2x2", "birdseye_jacquard"] {
        if wanted(name) {
            cases.push(Case {
                name: name.to_owned(),
                model: example(name),
                tolerances: TOLERANCES,
                variants: true,
                cap: Duration::from_secs(5),
                reference_steps: 400_000,
            });
        }
    }
    if wanted("tucks_100x100") {
        cases.push(Case {
            name: "tucks_100x100".to_owned(),
            model: tuck_pattern(100, 100),
            tolerances: TOLERANCES,
            variants: true,
            cap: Duration::from_secs(15),
            reference_steps: 20_000,
        });
    }
    if wanted("tucks_340x340") {
        cases.push(Case {
            name: "tucks_340x340".to_owned(),
            model: tuck_pattern(340, 340),
            tolerances: &[1e-3, 1e-4, 1e-6, 1e-8],
            variants: false,
            cap: Duration::from_secs(30),
            reference_steps: 4_000,
        });
    }
    cases
}

fn quick_case() -> Vec<Case> {
    vec![Case {
        name: "tiny_cable".to_owned(),
        model: example("tiny_cable"),
        tolerances: &[1e-6],
        variants: true,
        cap: Duration::from_secs(5),
        reference_steps: 400_000,
    }]
}

fn example(name: &str) -> Model {
    let text = std::fs::read(format!("{OUT}/examples/{name}.knit")).expect("example exists");
    let diagram = knitc::compile(name, &text)
        .diagram
        .expect("example is valid");
    knitc::model::build(&diagram).model.expect("example builds")
}

/// Every solver with its defaults, then Verlet at a half and a quarter of the automatic Δt
/// bound and at dampings 0.05 and 0.3, one setting changed at a time (the full grid would
/// double the run for curves that tell the same story).
fn series(case: &Case) -> Vec<Series> {
    // Timing stops at the residual: the closing one-Newton-step estimate is not part of
    // reaching it (and the error is measured against the reference instead).
    let base = RelaxOptions {
        estimate_error: false,
        ..RelaxOptions::default()
    };
    let mut all: Vec<Series> = Solver::ALL
        .into_iter()
        .map(|solver| Series {
            label: solver.name().to_owned(),
            options: RelaxOptions {
                solver,
                ..base.clone()
            },
            variant: false,
        })
        .collect();
    if !case.variants {
        return all;
    }
    // A run of no steps reports the automatic Δt, the stability bound.
    let bound = relax(
        &case.model,
        &RelaxOptions {
            solver: Solver::Verlet,
            max_steps: Some(0),
            ..base.clone()
        },
    )
    .stats
    .dt;
    let damping = case.model.params.damping;
    let verlet = |dt: f64, c: f64, label: String| Series {
        label,
        options: RelaxOptions {
            solver: Solver::Verlet,
            dt: Some(dt),
            damping: Some(c),
            ..base.clone()
        },
        variant: true,
    };
    for fraction in [0.5, 0.25] {
        all.push(verlet(
            fraction * bound,
            damping,
            format!("verlet Δt = {fraction}·bound"),
        ));
    }
    for c in [0.05, 0.3].into_iter().filter(|&c| c != damping) {
        all.push(verlet(bound, c, format!("verlet c = {c}")));
    }
    all
}

/// The reference, then every series at every tolerance.
fn measure(case: Case) -> Measured {
    let (reference, described) = reference(&case);
    let series = series(&case);
    let mut points = Vec::new();
    for (index, s) in series.iter().enumerate() {
        for &tolerance in case.tolerances {
            let options = RelaxOptions {
                tolerance: Some(tolerance),
                // `auto` and `newton` also stop on their own step length: sweep it alike.
                displacement_tolerance: tolerance,
                ..s.options.clone()
            };
            let clock = Instant::now();
            let run = relax_from(&case.model, &options, &case.model.positions, &mut |_| {
                clock.elapsed() < case.cap
            });
            let converged = run.stats.converged;
            points.push(Point {
                series: index,
                tolerance,
                diverged: run.diagnostics.iter().any(|d| d.code == "knit::diverged"),
                error: rigid_distance(&run.positions, &reference, case.model.params.wale_pitch),
                stats: run.stats,
            });
            // A tighter tolerance follows the same path further: it would stop (or fail)
            // where this run did, after the same time.
            if !converged {
                break;
            }
        }
    }
    Measured {
        case,
        series,
        points,
        reference: described,
    }
}

/// The paper's Verlet to ρ < 1e-12; when that takes more than the case's step budget, `auto`
/// polishes Verlet's last state (its Newton phase converges where Verlet's slowest modes crawl).
fn reference(case: &Case) -> (Vec<[f64; 3]>, String) {
    let model = &case.model;
    let options = RelaxOptions {
        solver: Solver::Verlet,
        tolerance: Some(REFERENCE),
        displacement_tolerance: REFERENCE,
        max_steps: Some(case.reference_steps),
        estimate_error: false,
        ..RelaxOptions::default()
    };
    let verlet = relax(model, &options);
    let v = &verlet.stats;
    let first = format!(
        "verlet {} steps, ρ = {:.1e} ({:.1} s)",
        v.steps, v.residual, v.seconds
    );
    if v.converged {
        return (verlet.positions, first);
    }
    let budget = 4 * case.cap;
    let clock = Instant::now();
    let polish = relax_from(
        model,
        &RelaxOptions {
            solver: Solver::Auto,
            ..options
        },
        &verlet.positions,
        &mut |_| clock.elapsed() < budget,
    );
    let p = &polish.stats;
    let described = format!(
        "{first}, then auto: {} steps, {} factorizations, ρ = {:.1e} ({:.1} s){}",
        p.steps,
        p.factorizations,
        p.residual,
        p.seconds,
        if p.converged {
            ""
        } else {
            ", not converged (ρ and last step < 1e-12 not both reached)"
        }
    );
    (polish.positions, described)
}

/// One panel per pattern (y from `work`, x the displacement error, both logarithmic) and a
/// legend; filled markers converged, hollow ones did not (capped or diverged).
fn plot(
    measured: &[Measured],
    y_label: &str,
    work: impl Fn(&Point) -> f64,
) -> Result<String, Box<dyn std::error::Error>> {
    let mut svg = String::new();
    {
        let columns = 3;
        let rows = (measured.len() + 1).div_ceil(columns);
        let root = SVGBackend::with_string(&mut svg, (520 * columns as u32, 480 * rows as u32))
            .into_drawing_area();
        root.fill(&WHITE)?;
        let panels = root.split_evenly((rows, columns));
        for (m, panel) in measured.iter().zip(&panels) {
            draw_panel(m, panel, y_label, &work)?;
        }
        // Every case has the same series, some without the Verlet variants: the longest list
        // names them all.
        let most = measured.iter().max_by_key(|m| m.series.len());
        if let (Some(m), Some(area)) = (most, panels.get(measured.len())) {
            draw_legend(&m.series, area)?;
        }
        root.present()?;
    }
    Ok(svg)
}

/// A series' colour, the same in every panel.
fn colour(index: usize) -> RGBAColor {
    Palette99::pick(index).to_rgba()
}

fn draw_panel<DB: DrawingBackend>(
    m: &Measured,
    area: &DrawingArea<DB, Shift>,
    y_label: &str,
    work: &impl Fn(&Point) -> f64,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let x = |p: &Point| p.error.max(ERROR_FLOOR);
    let span = |values: &mut dyn Iterator<Item = f64>| {
        values.fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
    };
    let (x_lo, x_hi) = span(&mut m.points.iter().map(x));
    let (y_lo, y_hi) = span(&mut m.points.iter().map(work).filter(|&w| w > 0.0));
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!("{} ({} masses)", m.case.name, m.case.model.masses.len()),
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (x_lo / 3.0..x_hi * 3.0).log_scale(),
            (y_lo / 2.0..y_hi * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("displacement error (wale pitches)")
        .y_desc(y_label)
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .label_style(("sans-serif", 14))
        .draw()?;
    for (index, s) in m.series.iter().enumerate() {
        let c = colour(index);
        let mine: Vec<&Point> = m.points.iter().filter(|p| p.series == index).collect();
        let width = if s.variant { 1 } else { 2 };
        chart.draw_series(LineSeries::new(
            mine.iter().map(|p| (x(p), work(p).max(y_lo))),
            c.stroke_width(width),
        ))?;
        for p in mine {
            let at = (x(p), work(p).max(y_lo));
            let style = if p.stats.converged {
                c.filled()
            } else {
                c.stroke_width(2)
            };
            if s.variant {
                chart.draw_series([TriangleMarker::new(at, 5, style)])?;
            } else {
                chart.draw_series([Circle::new(at, 4, style)])?;
            }
        }
    }
    Ok(())
}

fn draw_legend<DB: DrawingBackend>(
    series: &[Series],
    area: &DrawingArea<DB, Shift>,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let font = ("sans-serif", 16).into_font();
    let mut y = 40;
    for (index, s) in series.iter().enumerate() {
        let c = colour(index);
        let width = if s.variant { 1 } else { 2 };
        area.draw(&PathElement::new([(30, y), (70, y)], c.stroke_width(width)))?;
        if s.variant {
            area.draw(&TriangleMarker::new((50, y), 5, c.filled()))?;
        } else {
            area.draw(&Circle::new((50, y), 4, c.filled()))?;
        }
        area.draw(&Text::new(s.label.clone(), (85, y - 8), font.clone()))?;
        y += 26;
    }
    for line in [
        "filled: converged to the tolerance",
        "hollow: capped or diverged (the curve ends there)",
        "one point per tolerance",
        "errors below 1e-12 drawn at 1e-12",
        "work plot: Cholesky factorizations not counted",
    ] {
        y += 22;
        area.draw(&Text::new(line, (30, y - 8), font.clone()))?;
    }
    Ok(())
}
