//! Version 2 of the model (MODEL.md): one equilibrium that every solver reaches, fold-free,
//! on every example and on generated fabrics of every family the language can write.

use knitc::diagnostics::has_errors;
use knitc::model::{self, Model};
use knitc::relax::{self, RelaxOptions, Relaxed, Solver, rigid_distance};

pub fn model_of(name: &str, text: &str) -> Model {
    let compiled = knitc::compile(name, text.as_bytes());
    assert!(
        !has_errors(&compiled.diagnostics),
        "{name}: {:#?}\n{text}",
        compiled.diagnostics
    );
    model::build(&compiled.diagram.unwrap()).model.unwrap()
}

pub fn example(name: &str) -> Model {
    let path = format!("{}/examples/{name}", env!("CARGO_MANIFEST_DIR"));
    model_of(name, &std::fs::read_to_string(path).unwrap())
}

/// A small deterministic generator (the patterns must not change between runs).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }

    fn chance(&mut self, percent: u64) -> bool {
        self.below(100) < percent
    }
}

/// A chart of `wales` symbols where each needle gets `mark` with the given chance, never
/// on a needle that `previous` marked (no stitch held for more than two rows) nor next to
/// another mark.
fn sprinkled(random: &mut Lcg, wales: usize, mark: char, percent: u64, previous: &str) -> String {
    let previous: Vec<char> = previous.chars().collect();
    let mut chart: Vec<char> = vec!['K'; wales];
    for i in 0..wales {
        let free = previous.get(i) != Some(&mark) && (i == 0 || chart[i - 1] != mark);
        if free && random.chance(percent) {
            chart[i] = mark;
        }
    }
    chart.into_iter().collect()
}

/// The families of generated fabrics: single-bed tucks, floats and single-bed jacquard (two
/// colours, the second's floats tied by tucks), rib with tucks, interlock with tucks, cables
/// (at least one cross), eyelets (at least one transfer to the neighbour, and a loop on the
/// emptied needle), and uneven courses (a birdseye back: three rows per course).
pub const FAMILIES: [&str; 8] = [
    "tucks",
    "floats",
    "single-bed jacquard",
    "rib with tucks",
    "interlock with tucks",
    "cables",
    "eyelets",
    "uneven courses",
];

/// Generated fabric number `seed`: its family is `FAMILIES[seed % 8]`.
pub fn generated(seed: u64) -> String {
    let mut random = Lcg(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ 0x5eed);
    let family = (seed % FAMILIES.len() as u64) as usize;
    let wales = 6 + random.below(9) as usize;
    let rows = 6 + random.below(7) as usize;
    let mut text = format!("pattern \"generated {seed}\"\n");
    let plain = "K".repeat(wales);
    match family {
        0..=2 => {
            text.push_str(&format!("wales {wales}\nyarn a\nyarn b\n"));
            let mut previous = String::new();
            for r in 0..rows {
                let yarn = if (r / 2) % 2 == 0 { "a" } else { "b" };
                let edge = r < 2 || r + 2 >= rows;
                if edge {
                    text.push_str(&format!("row {yarn} front \"{plain}\"\n"));
                    previous.clear();
                    continue;
                }
                match family {
                    0 => previous = sprinkled(&mut random, wales, 'T', 25, &previous),
                    1 => previous = sprinkled(&mut random, wales, '-', 25, &previous),
                    _ => {
                        let first = sprinkled(&mut random, wales, '-', 40, "");
                        // The second colour's long floats tied down by tucks on needles the
                        // first colour knitted (without them the fabric is at rest).
                        let ties = sprinkled(&mut random, wales, 'T', 30, &previous);
                        let second: String = first
                            .chars()
                            .zip(ties.chars())
                            .map(|(c, t)| match (c, t) {
                                ('-', _) => 'K',
                                (_, 'T') => 'T',
                                _ => '-',
                            })
                            .collect();
                        previous = ties;
                        text.push_str(&format!(
                            "course {{\n  row a front \"{first}\"\n  row b front \"{second}\"\n}}\n"
                        ));
                        continue;
                    }
                }
                text.push_str(&format!("row {yarn} front \"{previous}\"\n"));
            }
        }
        3 => {
            text.push_str(&format!("gating rib\nwales {wales}\nyarn a\n"));
            let back = "-K".repeat(wales / 2) + if wales % 2 == 1 { "-" } else { "" };
            let front_plain: String = (0..wales)
                .map(|i| if i % 2 == 0 { 'K' } else { '-' })
                .collect();
            let mut previous = String::new();
            for r in 0..rows {
                let front: String = if r < 2 || r + 2 >= rows {
                    front_plain.clone()
                } else {
                    let tucks = sprinkled(&mut random, wales, 'T', 30, &previous);
                    previous = tucks.clone();
                    front_plain
                        .chars()
                        .zip(tucks.chars())
                        .map(|(f, t)| if f == 'K' && t == 'T' { 'T' } else { f })
                        .collect()
                };
                text.push_str(&format!("row a front \"{front}\" back \"{back}\"\n"));
            }
        }
        4 => {
            text.push_str(&format!("gating interlock\nwales {wales}\nyarn a\n"));
            let half = |first: bool| -> String {
                (0..wales)
                    .map(|i| if (i % 2 == 0) == first { 'K' } else { '-' })
                    .collect()
            };
            let mut previous = String::new();
            for r in 0..rows {
                let mut front = half(true);
                if r >= 2 && r + 2 < rows {
                    let tucks = sprinkled(&mut random, wales, 'T', 30, &previous);
                    front = front
                        .chars()
                        .zip(tucks.chars())
                        .map(|(f, t)| if f == 'K' && t == 'T' { 'T' } else { f })
                        .collect();
                    previous = tucks;
                }
                text.push_str(&format!(
                    "course {{\n  row a front \"{front}\" back \"{}\"\n  row a front \"{}\" back \"{}\"\n}}\n",
                    half(false),
                    half(false),
                    half(true)
                ));
            }
        }
        5 => {
            let panels = 1 + random.below(3) as usize;
            let size = 1 + random.below(2) as usize; // 1×1 or 2×2 crosses
            let unit = 2 * size + 2;
            let wales = panels * unit;
            let front: String = "-".to_owned() + &"K".repeat(2 * size) + "-";
            let back: String = "K".to_owned() + &"-".repeat(2 * size) + "K";
            text.push_str(&format!("gating interlock\nwales {wales}\nyarn a\n"));
            let row = format!(
                "row a front \"{}\" back \"{}\"\n",
                front.repeat(panels),
                back.repeat(panels)
            );
            let mut crossed = false;
            for r in 0..rows {
                text.push_str(&row);
                // At least one cross: the last row that may have one has it if none did.
                if r >= 2 && r + 3 < rows && (random.chance(35) || (r + 4 == rows && !crossed)) {
                    crossed = true;
                    let needles = |from: usize, to: usize| -> Vec<usize> {
                        (0..panels)
                            .flat_map(|p| (from..to).map(move |k| p * unit + k))
                            .collect()
                    };
                    let names = |bed: char, list: &[usize]| -> String {
                        list.iter()
                            .map(|n| format!("{bed}{n}"))
                            .collect::<Vec<_>>()
                            .join(" ")
                    };
                    let left = needles(2, 2 + size);
                    let right = needles(2 + size, 2 + 2 * size);
                    let all: Vec<usize> = left.iter().chain(&right).copied().collect();
                    text.push_str(&format!(
                        "xfer {} -> back\nrack {size}\nxfer {} -> front\nrack -{size}\nxfer {} -> front\nrack 0\n",
                        names('f', &all),
                        names('b', &left),
                        names('b', &right)
                    ));
                }
            }
        }
        6 => {
            text.push_str(&format!("wales {wales}\nyarn a\n"));
            let mut transferred = false;
            for r in 0..rows {
                text.push_str(&format!("row a front \"{plain}\"\n"));
                // At least one eyelet: the last row that may have one has it if none did.
                if r >= 1 && r + 2 < rows && (random.chance(50) || (r + 3 == rows && !transferred))
                {
                    transferred = true;
                    // Needles 2..wales - 1, so that the neighbour either side is on the bed.
                    let needle = 2 + random.below(wales as u64 - 2) as usize;
                    let rack = if random.chance(50) { 1 } else { -1 };
                    text.push_str(&format!(
                        "xfer f{needle} -> back\nrack {rack}\nxfer b{needle} -> front\nrack 0\n"
                    ));
                }
            }
        }
        _ => {
            let wales = 2 * (wales / 2);
            text.push_str(&format!(
                "gating interlock\nwales {wales}\nyarn a\nyarn b\nyarn c\n"
            ));
            let birds = |first: bool| -> String {
                (0..wales)
                    .map(|i| if (i % 2 == 0) == first { 'K' } else { '-' })
                    .collect()
            };
            for r in 0..rows {
                let split = sprinkled(&mut random, wales, '-', 45, "");
                let other: String = split
                    .chars()
                    .map(|c| if c == 'K' { '-' } else { 'K' })
                    .collect();
                let flip = r % 2 == 0;
                text.push_str(&format!(
                    "course {{\n  row a front \"{split}\" back \"{}\"\n  row b front \"{other}\" back \"{}\"\n  row c back \"{}\"\n}}\n",
                    birds(flip),
                    birds(!flip),
                    birds(flip)
                ));
            }
        }
    }
    text
}

/// The paper's Verlet run to ρ < 1e-10 (its displacement error is then below 1e-7 pitches
/// on these fabrics), Newton on the exact Hessian, and the default.
pub fn three_routes(model: &Model) -> [Relaxed; 3] {
    let run = |solver, tolerance: Option<f64>| {
        relax::relax(
            model,
            &RelaxOptions {
                solver,
                tolerance,
                max_steps: Some(400_000),
                ..RelaxOptions::default()
            },
        )
    };
    [
        run(Solver::Verlet, Some(relax::VERLET_REFERENCE_TOLERANCE)),
        run(Solver::Newton, None),
        run(Solver::Auto, None),
    ]
}

/// What is wrong with the three routes' results, if anything: every route converged, to the
/// same equilibrium (rigid motion removed), unfolded. `flat_valley`: the equilibrium is known
/// to be a flat valley (tucked interlock: docs/model.md), where the routes must end at the same
/// energy but may stop at different points of it. Also returns the default's largest
/// displacement from the initial state, in wale pitches.
fn one_unfolded_equilibrium(name: &str, model: &Model, flat_valley: bool) -> (Vec<String>, f64) {
    let p = model.params.wale_pitch;
    let routes = three_routes(model);
    let mut problems = Vec::new();
    for r in &routes {
        let solver = r.stats.solver.name();
        if !r.stats.converged {
            problems.push(format!("{name}: {solver} did not converge: {:?}", r.stats));
        }
        let folds = r.stats.folds;
        if !folds.unfolded() || folds.zigzag_degrees > 5.0 {
            problems.push(format!("{name}: {solver} folded: {folds:?}"));
        }
    }
    let [verlet, newton, auto] = &routes;
    for (what, a, b) in [
        ("verlet–newton", verlet, newton),
        ("verlet–auto", verlet, auto),
        ("newton–auto", newton, auto),
    ] {
        let distance = rigid_distance(&a.positions, &b.positions, p);
        let (ea, eb) = (a.stats.energy, b.stats.energy);
        if flat_valley {
            if (ea - eb).abs() > 1e-8 * ea.abs().max(1.0) || distance > 0.25 {
                problems.push(format!(
                    "{name}: {what} energies {ea:.10e} and {eb:.10e}, {distance:.3e} pitches apart"
                ));
            }
        } else if distance >= 1e-6 {
            problems.push(format!("{name}: {what} {distance:.3e} pitches apart"));
        }
    }
    (problems, auto.stats.displacement.0)
}

#[test]
fn every_example_but_the_two_multistable_ones_has_one_unfolded_equilibrium() {
    for name in [
        "half_milano.knit",
        "full_cardigan.knit",
        "eyelet_lace.knit",
        "fully_fashioned.knit",
        "tuck_mesh.knit",
        "tiny_tuck.knit",
        "tiny_cable.knit",
        "cable2x2.knit",
        "birdseye_jacquard.knit",
        "transfer_jacquard.knit",
        "jersey.knit",
        "rib1x1.knit",
        "interlock.knit",
        "slider_cable.knit",
    ] {
        let (problems, _) = one_unfolded_equilibrium(name, &example(name), false);
        assert!(problems.is_empty(), "{problems:#?}");
    }
}

/// How far (wale pitches) the default must move some mass of a generated fabric held to
/// 1e-6 pitches: a thousand times that tolerance, so that agreeing within it says something,
/// and far from both a fabric at rest (0, or rounding near 1e-15) and the 0.13–1.5 pitches
/// that the held fabrics move.
const MOVED_PITCHES: f64 = 1e-3;

#[test]
fn generated_fabrics_of_every_family_have_one_unfolded_equilibrium() {
    let mut problems = Vec::new();
    // The distinct fabrics held to 1e-6 pitches (two seeds may write the same rows).
    let mut held = std::collections::BTreeSet::new();
    for seed in 0..56 {
        let text = generated(seed);
        let family = FAMILIES[seed as usize % FAMILIES.len()];
        let name = format!("generated {seed} ({family})");
        if matches!(family, "cables" | "eyelets") && !text.contains("xfer") {
            problems.push(format!("{name} has no transfer"));
        }
        let flat_valley = family == "interlock with tucks";
        let model = model_of(&name, &text);
        let (mut found, moved) = one_unfolded_equilibrium(&name, &model, flat_valley);
        if !flat_valley {
            if moved < MOVED_PITCHES {
                found.push(format!("{name}: at rest (moved {moved:.3e} pitches)"));
            }
            held.insert(text.lines().skip(1).collect::<Vec<_>>().join("\n"));
        }
        if !found.is_empty() {
            problems.extend(found);
            problems.push(text);
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    assert!(held.len() >= 40, "only {} fabrics held to 1e-6", held.len());
}

/// The 3 × 3 cable has two minima (docs/model.md): both routes converge, and the default says
/// that the state it returned is folded, with its energy.
#[test]
fn the_three_by_three_cable_is_reported_as_one_of_several_equilibria() {
    let model = example("cable3x3.knit");
    let [verlet, _, auto] = three_routes(&model);
    assert!(verlet.stats.converged && auto.stats.converged);
    assert!(!auto.stats.folds.unfolded(), "{:?}", auto.stats.folds);
    let folded: Vec<_> = auto
        .diagnostics
        .iter()
        .filter(|d| d.code == "knit::folded")
        .collect();
    assert_eq!(folded.len(), 1, "{:#?}", auto.diagnostics);
    assert!(
        folded[0]
            .message
            .contains(&format!("{:.6e}", auto.stats.energy))
    );
    assert!(rigid_distance(&verlet.positions, &auto.positions, 1.0) > 0.1);
}

/// The half-gauge tube's cast-on at rack -2 lays its yarn across six pairs of loops that
/// stand the other way round at rack 0 (docs/model.md, "The hard cases"): the model says so
/// where it is built, every route ends unfolded, and Verlet ends in another equilibrium, where
/// the two end crossings lie as laid too (energy 1.248 against the default's 1.347).
#[test]
fn the_half_gauge_tubes_crossed_cast_on_is_reported_as_one_of_several_equilibria() {
    let path = format!(
        "{}/examples/halfgauge_tube.knit",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).unwrap();
    let compiled = knitc::compile("halfgauge_tube.knit", text.as_bytes());
    let built = model::build(&compiled.diagram.unwrap());
    let codes: Vec<_> = built.diagnostics.iter().map(|d| d.code).collect();
    assert_eq!(codes, ["knit::racked_crossing"]);
    assert!(built.diagnostics[0].message.contains(" 6 pairs "));
    let [verlet, newton, auto] = three_routes(&built.model.unwrap());
    for route in [&verlet, &newton, &auto] {
        assert!(route.stats.converged, "{:?}", route.stats);
        assert!(route.stats.folds.unfolded(), "{:?}", route.stats.folds);
    }
    assert!(rigid_distance(&newton.positions, &auto.positions, 1.0) < 1e-6);
    assert!(verlet.stats.energy < 0.95 * auto.stats.energy);
    assert!(rigid_distance(&verlet.positions, &auto.positions, 1.0) > 0.1);
}

/// The hinges' forces are summed in hinge order whatever the thread count: a fabric with
/// more hinges than the kernel's parallel threshold relaxes to the same bits on one thread and
/// on two (Verlet's first 40 steps, then the default).
#[test]
fn a_bent_fabric_relaxes_to_the_same_bits_on_one_and_two_threads() {
    let text = "wales 160\nyarn a\nyarn b\nrepeat 40 {\n  row a front \"K\" * 160\n  row b front \"KKKT\" * 40\n}\nrow a front \"K\" * 160\n";
    let model = model_of("wide.knit", text);
    assert!(model.hinges.len() > 20_000);
    let runs = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            [Solver::Verlet, Solver::Auto].map(|solver| {
                let options = RelaxOptions {
                    solver,
                    max_steps: (solver == Solver::Verlet).then_some(40),
                    estimate_error: false,
                    ..RelaxOptions::default()
                };
                let r = relax::relax(&model, &options);
                (r.positions, r.stats.steps)
            })
        })
    };
    assert_eq!(runs(1), runs(2));
}

/// `auto` on a wide fabric: the descent, then Newton from where it stopped, ends where Newton
/// alone ends; and where the descent stops near a saddle (tiny_cable, with the descent asked
/// for on every size) Newton starts again from the initial state and still ends there, at a
/// strict minimum.
#[test]
fn the_descent_first_route_ends_where_newton_alone_ends() {
    let wide = model_of(
        "wide.knit",
        "wales 52\nyarn a\nyarn b\nrepeat 26 {\n  row a front \"K\" * 52\n  row b front \"KKKT\" * 13\n}\nrow a front \"K\" * 52\n",
    );
    let tiny = example("tiny_cable.knit");
    let always = relax::DescentParams {
        auto_above_masses: 0,
        ..relax::DescentParams::default()
    };
    for (model, descent) in [(&wide, relax::DescentParams::default()), (&tiny, always)] {
        assert!(model.masses.len() > descent.auto_above_masses);
        let auto = relax::relax(
            model,
            &RelaxOptions {
                descent,
                ..RelaxOptions::default()
            },
        );
        let newton = relax::relax(
            model,
            &RelaxOptions {
                solver: Solver::Newton,
                ..RelaxOptions::default()
            },
        );
        assert!(
            auto.stats.converged && auto.stats.error_estimate_exact,
            "{:?}",
            auto.stats
        );
        assert!(auto.stats.error_estimate < 1e-6, "{:?}", auto.stats);
        let distance = rigid_distance(&auto.positions, &newton.positions, model.params.wale_pitch);
        assert!(distance < 1e-6, "{distance} pitches");
    }
    // The wide fabric took the descent: many cheap steps, two factorizations.
    let route = relax::relax(&wide, &RelaxOptions::default()).stats;
    assert!(route.steps > 20 && route.factorizations <= 3, "{route:?}");
}

/// A hinge whose edge collapses (two masses of its chain at one point, the edge without a
/// direction) is counted and left without force, never a NaN (issue #22): in one evaluation,
/// in a run's statistics, and through a whole relaxation from there.
#[test]
fn a_collapsed_hinge_is_counted_and_every_number_stays_finite() {
    let mut model = example("tiny_tuck.knit");
    assert_eq!(model.version(), 2);
    let (a, b) = (model.hinges.a[0] as usize, model.hinges.b[0] as usize);
    model.positions[a] = model.positions[b];
    let field = relax::ForceField::new(&model);
    let mut forces = vec![[0.0; 3]; model.masses.len()];
    let report = field.forces(&model.positions, &mut forces);
    assert!(report.collapsed_hinges > 0);
    assert!(forces.iter().flatten().all(|f| f.is_finite()));
    assert!(field.energy(&model.positions).is_finite());
    // With no step allowed, the run's last evaluation is at the collapsed start.
    let stopped = relax::relax(
        &model,
        &RelaxOptions {
            max_steps: Some(0),
            estimate_error: false,
            ..RelaxOptions::default()
        },
    );
    assert!(stopped.stats.collapsed_hinges > 0, "{:?}", stopped.stats);
    assert!(stopped.stats.residual.is_finite() && stopped.stats.energy.is_finite());
    assert!(stopped.positions.iter().flatten().all(|c| c.is_finite()));
    let relaxed = relax::relax(&model, &RelaxOptions::default());
    assert!(relaxed.stats.residual.is_finite() && relaxed.stats.energy.is_finite());
    assert!(relaxed.positions.iter().flatten().all(|c| c.is_finite()));
}
