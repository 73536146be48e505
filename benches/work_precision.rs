//! Work against precision: every solver on the examples, compared (after removing rigid
//! motion) with the paper's Verlet run to ρ < 1e-10. Prints the table of docs/performance.md.
//! Run with `cargo bench --bench work_precision`; it takes a few minutes.

use knitc::relax::{RelaxOptions, Solver, relax, rigid_distance};

fn main() {
    // `cargo bench` passes `--bench`; anything else (e.g. `cargo test --benches`) only checks
    // that the program runs on the smallest example.
    let full = std::env::args().any(|a| a == "--bench");
    let names: &[&str] = if full {
        &[
            "tuck_mesh",
            "tiny_cable",
            "cable2x2",
            "birdseye_jacquard",
            "transfer_jacquard",
        ]
    } else {
        &["tiny_cable"]
    };
    println!(
        "| example (masses) | solver | steps | force evals | Hessian products | time | est. | distance to Verlet(1e-10) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for name in names {
        let path = format!("{}/examples/{name}.knit", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read(path).expect("example exists");
        let diagram = knitc::compile(name, &text)
            .diagram
            .expect("example is valid");
        let model = knitc::model::build(&diagram).model.expect("example builds");
        let reference = relax(
            &model,
            &RelaxOptions {
                tolerance: Some(1e-10),
                max_steps: Some(400_000),
                ..RelaxOptions::default()
            },
        );
        for solver in Solver::ALL {
            let run = relax(
                &model,
                &RelaxOptions {
                    solver,
                    ..RelaxOptions::default()
                },
            );
            let distance = rigid_distance(
                &run.positions,
                &reference.positions,
                model.params.wale_pitch,
            );
            println!(
                "| {name} ({}) | {} | {} | {} | {} | {:.3} s | {:.1e} | {:.2e} |",
                model.masses.len(),
                solver.name(),
                run.stats.steps,
                run.stats.force_evaluations,
                run.stats.hessian_products,
                run.stats.seconds,
                run.stats.error_estimate,
                distance
            );
        }
    }
}
