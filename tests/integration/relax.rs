//! The relaxation of version 1 models (`set k_bend = 0`, `set planar = 0`): convergence,
//! agreement with the paper's Verlet, determinism across thread counts, and stability under
//! hostile parameters (each run converges or stops with a clear error, never a non-finite
//! number). Version 2 is tested in `well_posed.rs`.

use knitc::diagnostics::has_errors;
use knitc::model::{self, Model};
use knitc::relax::{self, RelaxOptions, Solver, rigid_distance};

fn model_of(text: &str) -> Model {
    let text = crate::model::version_1(text);
    let compiled = knitc::compile("relax.knit", text.as_bytes());
    assert!(
        !has_errors(&compiled.diagnostics),
        "{:#?}",
        compiled.diagnostics
    );
    model::build(&compiled.diagram.unwrap()).model.unwrap()
}

fn example(name: &str) -> Model {
    let path = format!("{}/examples/{name}", env!("CARGO_MANIFEST_DIR"));
    model_of(&std::fs::read_to_string(path).unwrap())
}

fn all_finite(positions: &[[f64; 3]]) -> bool {
    positions.iter().flatten().all(|c| c.is_finite())
}

const TUCKS: &str = "wales 12\nyarn a\nyarn b\nrepeat 3 { row a front \"K\" * 12 }\nrepeat 2 { row b front \"KKKT\" * 3 }\nrepeat 3 { row a front \"K\" * 12 }\n";

#[test]
fn verlet_converges_and_lowers_the_energy() {
    let model = model_of(TUCKS);
    let options = RelaxOptions::default();
    let relaxed = relax::relax(&model, &options);
    assert!(relaxed.stats.converged, "{:?}", relaxed.stats);
    assert!(relaxed.stats.residual < 1e-6);
    assert!(relaxed.diagnostics.is_empty(), "{:#?}", relaxed.diagnostics);
    let kernel = relax::Kernel::new(&model);
    assert!(kernel.energy(&relaxed.positions) < kernel.energy(&model.positions));
    assert!(relaxed.stats.displacement.0 > 0.01, "tucks move the loops");
    assert!(relaxed.stats.error_estimate < 1e-4);
    // The centre of mass never moves (no external forces, from rest).
    let centre = |p: &[[f64; 3]]| {
        let n = p.len() as f64;
        [0, 1, 2].map(|c| p.iter().map(|x| x[c]).sum::<f64>() / n)
    };
    let (a, b) = (centre(&model.positions), centre(&relaxed.positions));
    for c in 0..3 {
        assert!((a[c] - b[c]).abs() < 1e-9, "centre moved on axis {c}");
    }
}

#[test]
fn auto_reaches_the_converged_verlet_equilibrium_on_single_bed_and_cable_patterns() {
    for model in [
        model_of(TUCKS),
        example("tuck_mesh.knit"),
        example("tiny_cable.knit"),
    ] {
        let reference = relax::relax(
            &model,
            &RelaxOptions {
                tolerance: Some(1e-10),
                max_steps: Some(2_000_000),
                ..RelaxOptions::default()
            },
        );
        assert!(reference.stats.converged);
        let auto = relax::relax(
            &model,
            &RelaxOptions {
                solver: Solver::Auto,
                ..RelaxOptions::default()
            },
        );
        assert!(auto.stats.converged, "{:?}", auto.stats);
        let distance = rigid_distance(&auto.positions, &reference.positions, 1.0);
        assert!(
            distance < 1e-5,
            "auto ends {distance} pitches from Verlet's equilibrium"
        );
        // Stopping Verlet at the same residual is further away: the reason for `auto`.
        let verlet = relax::relax(&model, &RelaxOptions::default());
        let verlet_distance = rigid_distance(&verlet.positions, &reference.positions, 1.0);
        assert!(
            distance <= verlet_distance.max(1e-5),
            "{distance} vs {verlet_distance}"
        );
    }
}

/// The estimate of Verlet stopped early on a double-bed fabric is within a factor of 5 of the
/// distance. It is only as good as the Hessian its Newton step solved: there the exact one is
/// not positive definite (the fabric still folding), the clamped one is stiffer and its step
/// shorter than the distance, and the run says so.
#[test]
fn the_error_estimate_bounds_the_distance_to_the_equilibrium() {
    let model = example("tiny_cable.knit");
    let reference = relax::relax(
        &model,
        &RelaxOptions {
            solver: Solver::Verlet,
            tolerance: Some(1e-11),
            max_steps: Some(2_000_000),
            ..RelaxOptions::default()
        },
    );
    assert!(reference.stats.converged && reference.stats.error_estimate_exact);
    let early = relax::relax(
        &model,
        &RelaxOptions {
            solver: Solver::Verlet,
            tolerance: Some(1e-4),
            ..RelaxOptions::default()
        },
    );
    let distance = rigid_distance(&early.positions, &reference.positions, 1.0);
    let estimate = early.stats.error_estimate;
    assert!(
        estimate > 0.2 * distance && estimate < 5.0 * distance,
        "estimate {estimate} vs actual {distance}"
    );
    assert!(!early.stats.error_estimate_exact, "{:?}", early.stats);
    assert!(
        distance > estimate,
        "the clamped step {estimate} is shorter than the distance {distance}"
    );
    // `auto` polishes to where the exact Hessian is positive definite.
    let auto = relax::relax(&model, &RelaxOptions::default());
    assert!(auto.stats.error_estimate_exact, "{:?}", auto.stats);
    assert!(rigid_distance(&auto.positions, &reference.positions, 1.0) < 1e-5);
    // Not estimated: no claim either way.
    let unestimated = relax::relax(
        &model,
        &RelaxOptions {
            estimate_error: false,
            solver: Solver::Verlet,
            ..RelaxOptions::default()
        },
    );
    assert!(unestimated.stats.error_estimate.is_nan() && !unestimated.stats.error_estimate_exact);
}

#[test]
fn forces_do_not_depend_on_the_thread_count() {
    // Above the parallel threshold so that rayon splits the work.
    let text = "wales 200\nyarn a\nrepeat 75 { row a front \"K\" * 200\n row a front \"KKKT\" * 50 }\nrow a front \"K\" * 200\n";
    let model = model_of(text);
    assert!(model.masses.len() > relax::PARALLEL_THRESHOLD);
    // Verlet; the local–global descent (its Laplacian solves run one coordinate per thread);
    // `auto` through its first check into the descent.
    for options in [
        RelaxOptions {
            max_steps: Some(40),
            ..RelaxOptions::default()
        },
        RelaxOptions {
            solver: Solver::Anderson,
            max_steps: Some(20),
            ..RelaxOptions::default()
        },
        RelaxOptions {
            descent_distance: 0.0,
            max_steps: Some(140),
            ..RelaxOptions::default()
        },
    ] {
        let run = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| relax::relax(&model, &options))
        };
        let (one, two) = (run(1), run(2));
        assert_eq!(
            one.positions,
            two.positions,
            "{}: bitwise identical on 1 and 2 threads",
            options.solver.name()
        );
        assert_eq!(one.stats.residual, two.stats.residual);
        assert_eq!(one.stats.energy, two.stats.energy);
        if options.descent_distance == 0.0 {
            // The Laplacian was factored for the first check's estimate (by CG, above 20 000
            // masses) and the descent used it.
            assert_eq!(one.stats.factorizations, 1, "{:?}", one.stats);
            assert!(one.stats.hessian_products > 0, "{:?}", one.stats);
        }
    }
}

#[test]
fn a_model_whose_sums_stay_sequential_relaxes_the_same_on_any_thread_count() {
    // Between the two thresholds: forces, Hessian products and time steps run on rayon's
    // threads, energies and dot products in one sequential sum.
    let text =
        "wales 80\nyarn a\nrepeat 40 { row a front \"K\" * 80\n row a front \"KKKT\" * 20 }\n";
    let model = model_of(text);
    let masses = model.masses.len();
    assert!(masses > relax::MAP_PARALLEL_THRESHOLD && masses < relax::PARALLEL_THRESHOLD);
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| relax::relax(&model, &RelaxOptions::default()))
    };
    let (one, two) = (run(1), run(2));
    assert!(
        one.stats.converged && one.stats.factorizations > 0,
        "{:?}",
        one.stats
    );
    assert_eq!(one.positions, two.positions);
    assert_eq!(one.stats.steps, two.stats.steps);
    assert_eq!(one.stats.error_estimate, two.stats.error_estimate);
}

#[test]
fn time_steps_from_a_tenth_to_a_hundred_times_the_bound() {
    let model = example("tiny_cable.knit");
    let bound = relax::relax(&model, &RelaxOptions::default()).stats.dt;
    for factor in [0.1, 0.5, 1.0, 2.0, 10.0, 100.0] {
        let dt = bound * factor;
        let relaxed = relax::relax(
            &model,
            &RelaxOptions {
                dt: Some(dt),
                ..RelaxOptions::default()
            },
        );
        assert!(all_finite(&relaxed.positions));
        assert!(relaxed.stats.converged, "dt ×{factor}: {:?}", relaxed.stats);
        let clamped = relaxed
            .diagnostics
            .iter()
            .any(|d| d.code == "knit::dt_clamped");
        assert_eq!(
            clamped,
            factor > 1.0 / 0.9 + 1e-9 || (factor > 1.0 && dt > bound),
            "dt ×{factor}"
        );
        let strict = relax::relax(
            &model,
            &RelaxOptions {
                dt: Some(dt),
                strict: true,
                ..RelaxOptions::default()
            },
        );
        assert_eq!(
            has_errors(&strict.diagnostics),
            dt > bound,
            "strict dt ×{factor}"
        );
        assert!(all_finite(&strict.positions));
    }
}

#[test]
fn damping_zero_or_huge_never_writes_a_non_finite_number() {
    let model = example("tiny_cable.knit");
    for damping in [0.0, 1e-6, 1.0, 3.0, 10.0, 1e6] {
        let relaxed = relax::relax(
            &model,
            &RelaxOptions {
                damping: Some(damping),
                max_steps: Some(20_000),
                ..RelaxOptions::default()
            },
        );
        assert!(all_finite(&relaxed.positions), "damping {damping}");
        assert!(relaxed.stats.residual.is_finite());
        let diverged = relaxed
            .diagnostics
            .iter()
            .any(|d| d.code == "knit::diverged");
        if diverged {
            let d = relaxed
                .diagnostics
                .iter()
                .find(|d| d.code == "knit::diverged")
                .unwrap();
            assert!(d.message.contains("step"), "{}", d.message);
            assert!(d.help.is_some());
        } else {
            assert!(
                relaxed.stats.converged
                    || relaxed
                        .diagnostics
                        .iter()
                        .any(|d| d.code == "knit::not_converged"),
                "damping {damping}: {:?}",
                relaxed.stats
            );
        }
    }
}

#[test]
fn stiffness_ratios_from_1e_minus_4_to_1e4() {
    for ratio in [1e-4f64, 1e-2, 1.0, 1e2, 1e4] {
        let text = format!(
            "wales 6\nyarn a\nset k_shear = {ratio}\nset k_wale = {}\nrepeat 2 {{ row a front \"KKKKKK\" }}\nrow a front \"KTKTKK\"\nrepeat 2 {{ row a front \"KKKKKK\" }}\n",
            1.0 / ratio.sqrt()
        );
        let model = model_of(&text);
        let relaxed = relax::relax(
            &model,
            &RelaxOptions {
                max_steps: Some(400_000),
                ..RelaxOptions::default()
            },
        );
        assert!(all_finite(&relaxed.positions), "ratio {ratio}");
        assert!(
            relaxed.stats.converged
                || relaxed
                    .diagnostics
                    .iter()
                    .any(|d| d.code == "knit::not_converged" || d.code == "knit::diverged"),
            "ratio {ratio}"
        );
    }
}

#[test]
fn coincident_masses_and_zero_length_springs_are_counted_not_divided_by() {
    let mut model = example("tiny_tuck.knit");
    // Put a mass exactly on its yarn neighbour: a zero-length spring.
    let (a, b) = (model.springs.a[0] as usize, model.springs.b[0] as usize);
    model.positions[b] = model.positions[a];
    let relaxed = relax::relax(
        &model,
        &RelaxOptions {
            max_steps: Some(0),
            ..RelaxOptions::default()
        },
    );
    assert!(all_finite(&relaxed.positions));
    assert_eq!(
        relaxed.stats.zero_length_springs, 2,
        "both ends of the spring"
    );
    let relaxed = relax::relax(&model, &RelaxOptions::default());
    assert!(all_finite(&relaxed.positions));
}

#[test]
fn perturbing_the_initial_state_does_not_change_a_single_bed_equilibrium() {
    let model = model_of(TUCKS);
    let tight = RelaxOptions {
        tolerance: Some(1e-10),
        max_steps: Some(2_000_000),
        ..RelaxOptions::default()
    };
    let reference = relax::relax(&model, &tight);
    let mut seed = 12345u64;
    let mut noise = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.02
    };
    for _ in 0..3 {
        let start: Vec<[f64; 3]> = model
            .positions
            .iter()
            .map(|p| [p[0] + noise(), p[1] + noise(), p[2]])
            .collect();
        let relaxed = relax::relax_from(&model, &tight, &start, &mut |_| true);
        assert!(relaxed.stats.converged);
        let distance = rigid_distance(&relaxed.positions, &reference.positions, 1.0);
        assert!(
            distance < 1e-6,
            "perturbed start ends {distance} pitches away"
        );
    }
}

#[test]
fn a_million_mass_model_takes_steps_without_trouble() {
    let text = "wales 1000\nyarn a\nrepeat 500 { row a front \"K\" * 1000\n row a front \"KKKT\" * 250 }\nrow a front \"K\" * 1000\n";
    let model = model_of(text);
    assert!(model.masses.len() > 800_000);
    let relaxed = relax::relax(
        &model,
        &RelaxOptions {
            max_steps: Some(5),
            ..RelaxOptions::default()
        },
    );
    assert!(all_finite(&relaxed.positions));
    assert_eq!(relaxed.stats.steps, 5);
    assert!(!relaxed.stats.converged);
    // Too large to factor its Hessian: `auto` is Verlet to ρ = 0.1, with no CG-solved checks
    // on the way, then the local–global descent on one factorization of the Laplacian (no
    // displacement bound asked, so no CG-solved polish).
    let relaxed = relax::relax(
        &model,
        &RelaxOptions {
            tolerance: Some(0.05),
            max_steps: Some(1_000),
            estimate_error: false,
            displacement_tolerance: f64::INFINITY,
            ..RelaxOptions::default()
        },
    );
    assert!(relaxed.stats.converged, "{:?}", relaxed.stats);
    assert_eq!(relaxed.stats.hessian_products, 0);
    // The Laplacian, factored for the descent only.
    assert_eq!(relaxed.stats.factorizations, 1);
}

#[test]
fn a_cancelled_run_keeps_its_state() {
    let model = example("cable2x2.knit");
    let mut calls = 0;
    let relaxed = relax::relax_from(
        &model,
        &RelaxOptions::default(),
        &model.positions,
        &mut |_| {
            calls += 1;
            calls < 3
        },
    );
    assert!(relaxed.stats.cancelled);
    assert!(!relaxed.stats.converged);
    assert!(relaxed.stats.steps > 0);
    assert!(all_finite(&relaxed.positions));
    assert_ne!(relaxed.positions, model.positions);
}

#[test]
fn a_warm_start_from_the_equilibrium_needs_no_steps() {
    let model = model_of(TUCKS);
    let first = relax::relax(&model, &RelaxOptions::default());
    let again = relax::relax_from(
        &model,
        &RelaxOptions::default(),
        &first.positions,
        &mut |_| true,
    );
    assert!(again.stats.converged);
    assert_eq!(again.stats.steps, 0);
}

#[test]
fn every_solver_keeps_its_output_finite_under_hostile_parameters() {
    let model = example("tiny_cable.knit");
    for solver in Solver::ALL {
        for (damping, dt) in [(1e6, None), (0.0, Some(1e3)), (10.0, Some(0.01))] {
            let relaxed = relax::relax(
                &model,
                &RelaxOptions {
                    solver,
                    damping: Some(damping),
                    dt,
                    max_steps: Some(3_000),
                    ..RelaxOptions::default()
                },
            );
            assert!(
                all_finite(&relaxed.positions),
                "{} damping {damping}",
                solver.name()
            );
            assert!(
                relaxed.stats.residual.is_finite(),
                "{} damping {damping}",
                solver.name()
            );
        }
    }
}

/// A 32 × 32 single-bed tuck mesh written out row by row, with the unit at `edit`
/// (row, needle, both from 0) replaced.
fn mesh(edit: Option<(usize, usize, char)>) -> String {
    let mut text = String::from("wales 32\nyarn a\n");
    for row in 0..32 {
        let mut chart: Vec<char> = (0..32)
            .map(|i| {
                if row % 4 == 1 && row < 29 && i % 4 == 2 {
                    'T'
                } else {
                    'K'
                }
            })
            .collect();
        if let Some((r, n, symbol)) = edit
            && r == row
        {
            chart[n] = symbol;
        }
        text += &format!(
            "row a front \"{}\"\n",
            chart.into_iter().collect::<String>()
        );
    }
    text
}

#[test]
fn a_warm_start_after_an_edit_reaches_the_cold_equilibrium_in_a_few_factorizations() {
    let before = model_of(&mesh(None));
    let first = relax::relax(&before, &RelaxOptions::default());
    assert!(first.stats.converged);
    let after = model_of(&mesh(Some((15, 16, 'T'))));
    // Each mass starts where the mass of the same row, bed and needle ended.
    let ended: std::collections::HashMap<_, _> = (0..before.masses.len())
        .map(|i| {
            let m = &before.masses;
            ((m.row[i], m.bed[i], m.needle[i]), first.positions[i])
        })
        .collect();
    let start: Vec<[f64; 3]> = (0..after.masses.len())
        .map(|i| {
            let m = &after.masses;
            ended[&(m.row[i], m.bed[i], m.needle[i])]
        })
        .collect();
    let warm = relax::relax_from(
        &after,
        &RelaxOptions {
            warm: true,
            ..RelaxOptions::default()
        },
        &start,
        &mut |_| true,
    );
    assert!(warm.stats.converged, "{:?}", warm.stats);
    // Newton straight from the previous equilibrium: no Verlet steps, a handful of
    // factorizations (the chord steps reuse them).
    assert!(warm.stats.steps < 20, "{:?}", warm.stats);
    assert!(warm.stats.factorizations <= 6, "{:?}", warm.stats);
    let cold = relax::relax(
        &after,
        &RelaxOptions {
            solver: Solver::Verlet,
            tolerance: Some(1e-11),
            max_steps: Some(1_000_000),
            ..RelaxOptions::default()
        },
    );
    let distance = rigid_distance(&warm.positions, &cold.positions, 1.0);
    assert!(
        distance < 1e-6,
        "warm ends {distance} pitches from the cold equilibrium"
    );
}

#[test]
fn the_default_solver_ends_closer_to_the_converged_verlet_equilibrium_than_verlet() {
    let model = model_of(&mesh(None));
    let reference = relax::relax(
        &model,
        &RelaxOptions {
            solver: Solver::Verlet,
            tolerance: Some(1e-11),
            max_steps: Some(1_000_000),
            ..RelaxOptions::default()
        },
    );
    let verlet = relax::relax(
        &model,
        &RelaxOptions {
            solver: Solver::Verlet,
            ..RelaxOptions::default()
        },
    );
    let auto = relax::relax(&model, &RelaxOptions::default());
    assert_eq!(auto.stats.solver, Solver::Auto);
    assert!(auto.stats.converged && auto.stats.factorizations > 0);
    let verlet_error = rigid_distance(&verlet.positions, &reference.positions, 1.0);
    let auto_error = rigid_distance(&auto.positions, &reference.positions, 1.0);
    assert!(auto_error < 1e-6, "auto ends {auto_error} pitches away");
    assert!(
        auto_error < 0.5 * verlet_error,
        "{auto_error} vs Verlet's {verlet_error}"
    );
    // The run's own estimate bounds its error.
    assert!(auto.stats.error_estimate < 1e-6);
}

/// A single-bed pattern of `wales` needles (rounded down to whole repeats) and `rows` rows:
/// plain rows alternating with rows of `tuck_row` repeated.
fn tuck_rows(wales: usize, rows: usize, tuck_row: &str) -> Model {
    let repeats = wales / tuck_row.len();
    let wales = repeats * tuck_row.len();
    model_of(&format!(
        "wales {wales}\nyarn a\nyarn b\nrepeat {} {{\n  row a front \"K\" * {wales}\n  row b front \"{tuck_row}\" * {repeats}\n}}\nrow a front \"K\" * {wales}\n",
        rows / 2
    ))
}

/// The paper's Verlet converged to ρ < 1e-10: the equilibrium `auto` must reach.
fn converged_verlet(model: &Model) -> relax::Relaxed {
    relax::relax(
        model,
        &RelaxOptions {
            solver: Solver::Verlet,
            tolerance: Some(1e-10),
            max_steps: Some(3_000_000),
            ..RelaxOptions::default()
        },
    )
}

/// The handover rule of `auto` (a Newton step moving no spring's ends more than 0.15 pitches
/// relative to each other) and its saddle check, on 45 single-bed patterns: all land on the
/// equilibrium of Verlet converged to ρ < 1e-10. The 32 × 32 "KTTK" pattern is the one whose
/// Verlet passes by a saddle at ρ ≈ 1e-6 (5.7e-2 pitches from where it ends); without the
/// check `auto` stopped there.
#[test]
fn auto_reaches_verlet_on_generated_single_bed_patterns() {
    // Also with the local–global descent forced at the first check (by default it starts only
    // where masses still have pitches to go, on wider fabrics than these).
    let descending = RelaxOptions {
        descent_distance: 0.0,
        ..RelaxOptions::default()
    };
    let mut worst = (0.0f64, String::new());
    for side in [8, 12, 16, 24, 32, 48, 64] {
        for tuck_row in ["KKKT", "KT", "KKT", "KTTK", "KKKKKT", "TKKK"] {
            let model = tuck_rows(side, side, tuck_row);
            let reference = converged_verlet(&model);
            assert!(reference.stats.converged, "{side} {tuck_row}");
            for (options, how) in [
                (RelaxOptions::default(), ""),
                (descending.clone(), ", descending"),
            ] {
                let auto = relax::relax(&model, &options);
                assert!(
                    auto.stats.converged,
                    "{side} {tuck_row}{how}: {:?}",
                    auto.stats
                );
                let distance = rigid_distance(&auto.positions, &reference.positions, 1.0);
                if distance > worst.0 {
                    worst = (distance, format!("{side} × {side} {tuck_row}{how}"));
                }
            }
        }
    }
    assert!(
        worst.0 < 1e-5,
        "auto ends {} pitches from Verlet's equilibrium on {}",
        worst.0,
        worst.1
    );
}

/// `auto` on `threads` threads: on two its checks run beside a Verlet that goes on from the
/// checked state, on one the check runs first and Verlet after it.
fn auto_on(
    threads: usize,
    model: &Model,
    options: &RelaxOptions,
    progress: &mut (dyn FnMut(&relax::Progress) -> bool + Send),
) -> relax::Relaxed {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| relax::relax_from(model, options, &model.positions, progress))
}

/// The 32 × 32 "KTTK" pattern makes five checks that let Verlet go on before its handover
/// (and with `check_every` 60, periodic ones too, some of which try Newton): the run beside
/// Verlet takes over where Verlet got to with the check's work counted, so one and two
/// threads give the same bits and the same counts, and both land on Verlet's equilibrium.
#[test]
fn checks_beside_verlet_give_the_same_run_on_one_and_two_threads() {
    let model = tuck_rows(32, 32, "KTTK");
    let reference = converged_verlet(&model);
    let periodic = RelaxOptions {
        check_every: 60,
        ..RelaxOptions::default()
    };
    let mut runs = Vec::new();
    for options in [RelaxOptions::default(), periodic] {
        let one = auto_on(1, &model, &options, &mut |_| true);
        let two = auto_on(2, &model, &options, &mut |_| true);
        assert!(one.stats.converged, "{:?}", one.stats);
        assert!(
            one.positions == two.positions,
            "check_every {}: not the same bits",
            options.check_every
        );
        assert_eq!(one.stats.steps, two.stats.steps);
        assert_eq!(one.stats.force_evaluations, two.stats.force_evaluations);
        assert_eq!(one.stats.factorizations, two.stats.factorizations);
        assert_eq!(one.stats.hessian_products, two.stats.hessian_products);
        assert_eq!(one.stats.error_estimate, two.stats.error_estimate);
        let distance = rigid_distance(&one.positions, &reference.positions, 1.0);
        assert!(
            distance < 1e-6,
            "{distance} pitches from Verlet's equilibrium"
        );
        runs.push(one.stats);
    }
    // The counts of the run before the checks moved beside Verlet (each check, then Verlet
    // from the checked state): a check's work or Verlet's steps left out would change them.
    let (tenfold, periodic) = (&runs[0], &runs[1]);
    assert_eq!(
        (
            tenfold.steps,
            tenfold.force_evaluations,
            tenfold.factorizations
        ),
        (899, 900, 16)
    );
    // Measured with the periodic checks: 732 steps and 36 factorizations.
    assert!(
        periodic.factorizations > tenfold.factorizations + 5,
        "{runs:?}"
    );
    assert!(periodic.steps < tenfold.steps, "{runs:?}");
}

/// Stopped while Verlet runs beside a check (its first report, at step 128, comes after the
/// first check at step 121): the run keeps that Verlet's state, which is the paper's Verlet
/// stopped at the same step, the same on one and two threads.
#[test]
fn a_run_cancelled_beside_a_check_keeps_verlets_state() {
    let model = tuck_rows(32, 32, "KTTK");
    let stop_at_128 = |progress: &relax::Progress| progress.step < 128;
    let cancelled = |threads: usize| {
        auto_on(threads, &model, &RelaxOptions::default(), &mut |p| {
            stop_at_128(p)
        })
    };
    let (one, two) = (cancelled(1), cancelled(2));
    assert!(
        one.stats.cancelled && !one.stats.converged,
        "{:?}",
        one.stats
    );
    assert_eq!(one.stats.steps, 128, "{:?}", one.stats);
    assert!(one.stats.factorizations > 0, "{:?}", one.stats);
    assert!(all_finite(&one.positions));
    let verlet = relax::relax_from(
        &model,
        &RelaxOptions {
            solver: Solver::Verlet,
            ..RelaxOptions::default()
        },
        &model.positions,
        &mut |p| stop_at_128(p),
    );
    assert_eq!(verlet.stats.steps, 128);
    assert!(one.positions == verlet.positions, "not Verlet's state");
    assert!(one.positions == two.positions, "not the same bits");
    assert_eq!(
        (
            one.stats.steps,
            one.stats.force_evaluations,
            one.stats.factorizations
        ),
        (
            two.stats.steps,
            two.stats.force_evaluations,
            two.stats.factorizations
        )
    );
}

/// Periodic checks start after the first check at ρ = 0.1: a first leg cut after 10 steps
/// would start the descent (forced here by a descent distance of 0) before Verlet has picked
/// its equilibrium.
#[test]
fn no_periodic_check_comes_before_the_first() {
    let model = tuck_rows(32, 32, "KKKT");
    let descending = |check_every: u64| {
        relax::relax(
            &model,
            &RelaxOptions {
                descent_distance: 0.0,
                check_every,
                ..RelaxOptions::default()
            },
        )
    };
    let (often, never) = (descending(10), descending(u64::MAX));
    assert!(often.stats.converged, "{:?}", often.stats);
    assert!(often.positions == never.positions, "not the same run");
    assert_eq!(often.stats.steps, never.stats.steps);
}

/// At a loose tolerance a double-bed fabric is still far from any equilibrium and Newton
/// creeps in its nearly flat valleys on the clamped Hessian: `auto`'s polish gives up after a
/// few such steps and Verlet's own result stands (it took 108 factorizations before).
#[test]
fn a_loose_tolerance_on_a_double_bed_fabric_costs_auto_few_factorizations() {
    let model = example("cable2x2.knit");
    let options = RelaxOptions {
        tolerance: Some(1e-3),
        ..RelaxOptions::default()
    };
    let auto = relax::relax(&model, &options);
    let verlet = relax::relax(
        &model,
        &RelaxOptions {
            solver: Solver::Verlet,
            ..options.clone()
        },
    );
    assert!(auto.stats.converged && verlet.stats.converged);
    assert!(
        auto.stats.factorizations <= 20,
        "{} factorizations",
        auto.stats.factorizations
    );
    let distance = rigid_distance(&auto.positions, &verlet.positions, 1.0);
    assert!(distance < 1e-12, "{distance} pitches from Verlet's result");
}

/// `auto` as it is, and without the descent (Verlet to a later handover, then Newton).
fn with_and_without_descent(model: &Model) -> (relax::Relaxed, relax::Relaxed) {
    let without = RelaxOptions {
        descent_distance: f64::INFINITY,
        ..RelaxOptions::default()
    };
    (
        relax::relax(model, &RelaxOptions::default()),
        relax::relax(model, &without),
    )
}

/// On a wide fabric `auto`'s first check finds masses still pitches from the equilibrium (the
/// unfinished contraction Verlet is slowest at), and the local–global descent finishes it: the
/// same equilibrium as `auto` without the descent (Verlet to a later handover, then Newton), in
/// a fraction of the steps.
#[test]
fn auto_descends_on_a_wide_fabric_to_the_same_equilibrium() {
    let model = tuck_rows(152, 152, "KKKT");
    let (descending, verlet_longer) = with_and_without_descent(&model);
    assert!(descending.stats.converged && verlet_longer.stats.converged);
    let distance = rigid_distance(&descending.positions, &verlet_longer.positions, 1.0);
    assert!(distance < 1e-6, "{distance} pitches apart");
    assert!(
        2 * descending.stats.steps < verlet_longer.stats.steps,
        "{} steps against {}",
        descending.stats.steps,
        verlet_longer.stats.steps
    );
    assert!(descending.stats.error_estimate < 1e-6);
}

/// Where the fabric buckles as it contracts (floats: `K-KK` rows), the Anderson descent stalls;
/// `auto` starts it again from Verlet's paused state with momentum and lands on the same
/// equilibrium as `auto` without the descent (Verlet to a later handover, then Newton), with
/// the Laplacian as its only factor (477 steps). Before momentum, Verlet resumed from its pause
/// and the run took 1 772 steps and 15 factorizations.
#[test]
fn a_wide_fabric_with_floats_descends_with_momentum_to_the_same_equilibrium() {
    let model = tuck_rows(176, 176, "K-KK");
    let (descending, verlet_longer) = with_and_without_descent(&model);
    let (stats, longer) = (&descending.stats, &verlet_longer.stats);
    assert!(stats.converged && longer.converged, "{stats:?} {longer:?}");
    let distance = rigid_distance(&descending.positions, &verlet_longer.positions, 1.0);
    assert!(distance < 1e-6, "{distance} pitches apart");
    assert_eq!(stats.factorizations, 1, "{stats:?}");
    assert!(
        2 * stats.steps < longer.steps,
        "{} steps against {}",
        stats.steps,
        longer.steps
    );
    assert!(stats.error_estimate < 1e-6, "{stats:?}");

    // Stopped by the caller while momentum runs (from about step 270 to 477 here), the run
    // keeps that state: no Verlet resumes, no restart.
    let cancelled = relax::relax_from(
        &model,
        &RelaxOptions::default(),
        &model.positions,
        &mut |progress| progress.step < 400,
    );
    let stats = &cancelled.stats;
    assert!(stats.cancelled && !stats.converged, "{stats:?}");
    assert!((400..420).contains(&stats.steps), "{stats:?}");
    assert!(all_finite(&cancelled.positions));
    // Near the end (measured: 1.7e-3 pitches), not back at Verlet's pause (masses more than
    // 5 pitches from it).
    let distance = rigid_distance(&cancelled.positions, &descending.positions, 1.0);
    assert!(distance < 0.05, "{distance} pitches from the equilibrium");
}

#[test]
fn a_wide_fabric_decides_on_the_descent_without_factoring_its_hessian() {
    // From 20 000 masses the first check solves its Newton step by CG preconditioned with the
    // Laplacian the descent then uses, and the polish and its stability check are CG on that
    // Laplacian too: one factorization in all, where the check and the polish used to factor
    // the Hessian.
    let model = tuck_rows(160, 160, "KKKT");
    assert!(model.masses.len() >= 20_000);
    let relaxed = relax::relax(&model, &RelaxOptions::default());
    assert!(relaxed.stats.converged, "{:?}", relaxed.stats);
    assert_eq!(relaxed.stats.factorizations, 1, "{:?}", relaxed.stats);
    assert!(relaxed.stats.hessian_products > 0);
    assert!(relaxed.stats.error_estimate < 1e-6);
}

/// Asked for ρ < 1e-11, a wide fabric's descent (its Laplacian in f32) stops at ρ < 1e-9 and
/// the CG polish finishes: no Hessian factored, and no hand-back to Verlet (on the 340 × 340
/// pattern the descent crept at ρ ≈ 2e-11 until it stalled, and Verlet and Newton took 2 328
/// steps and 9 factorizations).
#[test]
fn a_tight_tolerance_on_a_wide_fabric_is_met_by_the_polish_after_the_descent() {
    // Narrower patterns (160² to 248²) descend to 1e-11 without creeping.
    let model = tuck_rows(340, 340, "KKKT");
    let options = RelaxOptions {
        tolerance: Some(1e-11),
        displacement_tolerance: 1e-10,
        ..RelaxOptions::default()
    };
    let relaxed = relax::relax(&model, &options);
    let stats = &relaxed.stats;
    assert!(stats.converged && stats.residual < 1e-11, "{stats:?}");
    assert_eq!(stats.factorizations, 1, "{stats:?}");
    assert!(stats.steps < 500, "{stats:?}");
    assert!(stats.error_estimate < 1e-10, "{stats:?}");
}
