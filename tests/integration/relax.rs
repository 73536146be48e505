//! The relaxation of version 1 models (`set k_bend = 0`, `set planar = 0`): convergence,
//! agreement with the paper's Verlet, determinism across thread counts, and stability under
//! hostile parameters (each run converges or stops with a clear error, never a non-finite
//! number). Version 2 is tested in `well_posed.rs`.

use knitc::diagnostics::{Setting, has_errors};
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

/// On version 1 `auto` is the paper's Verlet (its equilibrium depends on the path, so no
/// shorter route can promise the paper's result): the same run bit for bit.
#[test]
fn auto_on_version_1_is_the_papers_verlet() {
    for model in [
        model_of(TUCKS),
        example("tuck_mesh.knit"),
        example("tiny_cable.knit"),
    ] {
        let auto = relax::relax(&model, &RelaxOptions::default());
        let verlet = relax::relax(
            &model,
            &RelaxOptions {
                solver: Solver::Verlet,
                ..RelaxOptions::default()
            },
        );
        assert!(auto.stats.converged, "{:?}", auto.stats);
        assert_eq!(auto.positions, verlet.positions);
        assert_eq!(auto.stats.steps, verlet.stats.steps);
        assert_eq!(auto.stats.solver, Solver::Auto);
    }
}

/// Newton on version 1 ends at an equilibrium (ρ below the tolerance, its exact Hessian
/// positive definite there), though not always the paper's Verlet's.
#[test]
fn newton_on_version_1_ends_at_a_stable_equilibrium() {
    for model in [model_of(TUCKS), example("tiny_cable.knit")] {
        let newton = relax::relax(
            &model,
            &RelaxOptions {
                solver: Solver::Newton,
                ..RelaxOptions::default()
            },
        );
        assert!(newton.stats.converged, "{:?}", newton.stats);
        assert!(newton.stats.error_estimate < 1e-6, "{:?}", newton.stats);
        assert!(newton.stats.factorizations > 0);
    }
}

/// The estimate of Verlet stopped early on a double-bed fabric is within a factor of 5 of the
/// distance. It is only as good as the Hessian its Newton step solved: there the exact one is
/// not positive definite (the fabric still folding), the shifted one is stiffer and its step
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
        "the shifted step {estimate} is shorter than the distance {distance}"
    );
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
    // Verlet, and the local–global descent (its Laplacian solves run one coordinate per
    // thread).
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
    }
}

#[test]
fn a_model_whose_sums_stay_sequential_relaxes_the_same_on_any_thread_count() {
    // Between the two thresholds: forces and time steps run on rayon's threads, energies and
    // dot products in one sequential sum.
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
        // Below the command line, diagnostics name settings, never a flag.
        for diagnostic in strict.diagnostics.iter().chain(&relaxed.diagnostics) {
            let text = format!(
                "{} {} {:?}",
                diagnostic.message, diagnostic.label, diagnostic.help
            );
            assert!(!text.contains("--"), "{text}");
        }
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
            assert!(d.help.as_ref().is_some_and(|help| !help.contains("--")));
            let newton = Setting::Try {
                name: "solver",
                value: "newton",
            };
            assert_eq!(d.setting, Some(newton));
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
    // Too large to factor its Hessian: Newton is the local–global descent, on one
    // factorization of the Laplacian.
    let relaxed = relax::relax(
        &model,
        &RelaxOptions {
            solver: Solver::Newton,
            tolerance: Some(0.05),
            max_steps: Some(1_000),
            estimate_error: false,
            ..RelaxOptions::default()
        },
    );
    assert!(relaxed.stats.converged, "{:?}", relaxed.stats);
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

/// FNV-1a over the bits of every coordinate, mass by mass: equal only for the same bits.
fn positions_checksum(positions: &[[f64; 3]]) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in positions
        .iter()
        .flatten()
        .flat_map(|c| c.to_bits().to_le_bytes())
    {
        hash = (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

/// Version 1's relaxation is pinned, not only its model: the default (the paper's Verlet)
/// on single- and double-bed examples ends after the same steps at the same residual, energy
/// and positions, bit for bit. Recorded on 2026-12-22 from this build; its steps, residual and
/// positions are bit for bit those of `knitc relax --solver verlet` at bd276e9, the last commit
/// before version 2, on the same files (as were those of all ten examples of then; the energy
/// agrees in every digit that build printed). A change here changes version 1's equilibrium
/// (docs/model.md: it depends on the path): say so in docs/decisions.md.
#[test]
fn version_1_relaxes_to_the_bits_it_did_before_version_2() {
    for (name, steps, residual, energy, checksum) in [
        (
            "tiny_tuck.knit",
            620,
            0x3eb0_8fb2_8db8_380c,
            0x3fad_2228_4067_03af,
            0x9990_7bad_ec0e_ac30,
        ),
        (
            "tuck_mesh.knit",
            719,
            0x3eb0_6659_bf83_bc85,
            0x4022_2500_2853_26ce,
            0xa544_623e_1793_58e5,
        ),
        (
            "tiny_cable.knit",
            2213,
            0x3eb0_c01d_4cbc_ddef,
            0x3f86_aa43_f313_7f4e,
            0x4956_ab58_1ff9_69af,
        ),
        (
            "cable3x3.knit",
            59672,
            0x3eb0_c6c0_51d8_397b,
            0x403a_0338_500f_1ceb,
            0xf0e0_a1d7_de50_f2b7,
        ),
    ] {
        let relaxed = relax::relax(&example(name), &RelaxOptions::default());
        let stats = &relaxed.stats;
        assert!(stats.converged, "{name}: {stats:?}");
        assert_eq!(stats.steps, steps, "{name}");
        assert_eq!(stats.residual.to_bits(), residual, "{name}: {stats:?}");
        assert_eq!(stats.energy.to_bits(), energy, "{name}: {stats:?}");
        assert_eq!(positions_checksum(&relaxed.positions), checksum, "{name}");
    }
}
