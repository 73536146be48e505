//! Stage 4: relaxation of the spring-mass model to equilibrium (MODEL.md §4).
//!
//! Solvers: the paper's damped position Verlet (`verlet`, the reference), FIRE (`fire`),
//! trust-region Levenberg–Marquardt Newton (`newton`: the exact spring Hessian where it is
//! positive definite, else the clamped one, factored by sparse Cholesky up to
//! `MAX_DIRECT_MASSES`, block-Jacobi CG above), the local–global descent with Anderson
//! acceleration (`anderson`: one factorization of the spring Laplacian for the whole run), and
//! `auto`, the default: from the initial state, Verlet until a Newton step says it is close
//! enough to the equilibrium it is heading to (a double-bed fabric without bending springs has
//! several; on a flat fabric what matters is how far springs still have to move relative to
//! each other), then Newton to a bounded displacement error. On a wide flat fabric whose first
//! check finds masses still pitches away (the contraction Verlet is slowest at), the descent
//! takes over from Verlet there, then Newton. From a warm start (a previous equilibrium after
//! an edit), Newton at once; above `MAX_DIRECT_MASSES`, Verlet on a double-bed fabric, and on a
//! flat one Verlet to ρ = 0.1, the descent, then CG-solved Newton. Measured on the examples
//! (docs/performance.md): it ends 10–10⁶ times closer to the equilibrium than Verlet stopped at
//! the same residual, in a fraction of Verlet's time from cold on single-bed fabrics, and in a
//! fourteenth of a cold run from a warm start. Every run reports an estimate of its remaining
//! displacement error: one Newton step from the final state.

mod descent;
mod direct;
mod exact_newton;
mod folds;
mod hessian;
mod hinges;
mod kernel;
mod newton;
#[cfg(test)]
mod test_support;
mod triangular;
mod verlet;

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use crate::diagnostics::{Diagnostic, Setting, Span};
use crate::model::Model;
#[doc(hidden)]
pub use direct::LaplacianSolves;
pub use folds::{FoldMetrics, fold_metrics};
use hinges::HingeKernel;
pub use kernel::{ForceReport, Kernel, MAP_PARALLEL_THRESHOLD, PARALLEL_THRESHOLD};

/// The solvers, by the names `--solver` takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Solver {
    Auto,
    Verlet,
    Fire,
    Newton,
    Anderson,
}

impl Solver {
    pub const ALL: [Solver; 5] = [
        Solver::Auto,
        Solver::Verlet,
        Solver::Fire,
        Solver::Newton,
        Solver::Anderson,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Solver::Auto => "auto",
            Solver::Verlet => "verlet",
            Solver::Fire => "fire",
            Solver::Newton => "newton",
            Solver::Anderson => "anderson",
        }
    }
}

/// How to relax; `None` fields fall back to the model's parameters (the file's `set` values).
#[derive(Clone, Debug, PartialEq)]
pub struct RelaxOptions {
    pub solver: Solver,
    pub tolerance: Option<f64>,
    pub dt: Option<f64>,
    pub damping: Option<f64>,
    pub max_steps: Option<u64>,
    /// Refuse a `dt` above the stability bound instead of clamping it.
    pub strict: bool,
    /// `auto` and `newton` also stop only when the estimated displacement error is below
    /// this many wale pitches.
    pub displacement_tolerance: f64,
    /// Residual at which `auto` first asks whether Verlet is close enough to hand over to
    /// Newton (and again at every tenfold fall, and on a flat fabric every `check_every`
    /// steps).
    pub switch_residual: f64,
    /// Verlet steps after which `auto` on a flat fabric asks again after its first check,
    /// whatever the residual (while the next check's residual is at or above the tolerance;
    /// 0 counts as 1): a refolding fabric's Verlet can creep for thousands of steps just
    /// above the residual of its next check where Newton would already finish (measured,
    /// docs/performance.md: 2 000 steps).
    pub check_every: u64,
    /// The start given to `relax_from` is a previous equilibrium (after an edit): `auto` goes
    /// straight to Newton, with long steps.
    pub warm: bool,
    /// `auto` on a flat fabric: when its first check finds that masses still have more than
    /// this many wale pitches to go (a wide fabric's unfinished contraction), the local–global
    /// descent takes over from Verlet (measured crossover, docs/performance.md: about 5
    /// pitches, a 150 × 150 tuck pattern).
    pub descent_distance: f64,
    /// Estimate the remaining displacement error at the end (one Newton step: about as much
    /// work as a few hundred time steps). A live preview turns it off.
    pub estimate_error: bool,
    /// Newton on the exact Hessian, the version 2 default.
    pub newton: NewtonParams,
}

/// The numbers of Newton on the exact Hessian (`exact_newton`), the default solver on a
/// version 2 model. Shifts are in units of k_yarn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonParams {
    /// The least shift μ of H + μ·I: it pins the rigid motions (translation and in-plane
    /// rotation, along which H is singular) and is far below any spring's stiffness, so a step
    /// at this shift is the exact Newton step.
    pub shift_floor: f64,
    /// The shift tried first when H itself is not positive definite (far from the
    /// equilibrium, where compressed springs and bent hinges make it indefinite).
    pub first_raised_shift: f64,
    /// The factor by which the shift rises after a failed factorization or line search, and
    /// falls after a full step.
    pub shift_growth: f64,
    /// A shift above this means no downhill step can be found: the run has stalled.
    pub shift_ceiling: f64,
    /// The largest move, in wale pitches, of any spring's two ends relative to each other in
    /// one iteration: far from the equilibrium the quadratic model says little about where a
    /// loop ends, and a longer step could carry it through its neighbour.
    pub longest_step: f64,
    /// The line search's sufficient decrease: the energy must fall by this fraction of the
    /// step's predicted first-order decrease (Armijo).
    pub armijo: f64,
    /// The line search halves the step down to this fraction of it before it raises the
    /// shift instead.
    pub smallest_fraction: f64,
}

impl Default for NewtonParams {
    fn default() -> NewtonParams {
        NewtonParams {
            shift_floor: 1e-9,
            first_raised_shift: 1e-4,
            shift_growth: 10.0,
            shift_ceiling: 1e8,
            longest_step: 0.5,
            armijo: 1e-4,
            smallest_fraction: 1e-4,
        }
    }
}

impl Default for RelaxOptions {
    fn default() -> RelaxOptions {
        RelaxOptions {
            solver: Solver::Auto,
            tolerance: None,
            dt: None,
            damping: None,
            max_steps: None,
            strict: false,
            displacement_tolerance: 1e-6,
            switch_residual: 1e-1,
            check_every: 2000,
            descent_distance: 5.0,
            warm: false,
            estimate_error: true,
            newton: NewtonParams::default(),
        }
    }
}

/// What the caller learns while a relaxation runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    pub solver: Solver,
    pub step: u64,
    pub max_steps: u64,
    pub residual: f64,
    pub tolerance: f64,
}

/// The end of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct RelaxStats {
    pub solver: Solver,
    /// Time steps (Verlet, FIRE) plus Newton iterations.
    pub steps: u64,
    pub force_evaluations: u64,
    /// Hessian-vector products (Newton's CG iterations).
    pub hessian_products: u64,
    /// Sparse Cholesky factorizations of the Hessian (Newton's direct solves).
    pub factorizations: u64,
    pub residual: f64,
    pub converged: bool,
    /// Stopped by the caller (Ctrl-C, a newer edit): the state is the last one reached.
    pub cancelled: bool,
    pub seconds: f64,
    pub dt: f64,
    pub energy: f64,
    /// Estimated distance to the equilibrium, in wale pitches (largest over masses, from one
    /// Newton step at the final state); NaN when the run did not converge.
    pub error_estimate: f64,
    /// The estimate's Newton step solved the exact Hessian, positive definite at the final
    /// state. When false it solved the clamped Hessian (the exact one is not positive definite
    /// there: a saddle, or a fold still on its way), and the true distance is usually far
    /// larger: 12–66 times on the double-bed examples stopped at ρ = 1e-3 to 1e-5
    /// (docs/performance.md).
    pub error_estimate_exact: bool,
    /// Spring ends skipped in the last force evaluation for being shorter than 1e-12·p.
    pub zero_length_springs: usize,
    /// Largest and smallest displacement from the initial state, in wale pitches.
    pub displacement: (f64, f64),
    /// Hinges skipped in the last force evaluation for an edge shorter than 1e-12·p.
    pub collapsed_hinges: usize,
    /// How far the relaxed state folded (MODEL.md §4): all 0 on an unfolded fabric.
    pub folds: FoldMetrics,
}

/// A finished relaxation: the positions (never non-finite), statistics and diagnostics
/// (clamped Δt, divergence, no convergence).
#[derive(Clone, Debug)]
pub struct Relaxed {
    pub positions: Vec<[f64; 3]>,
    pub stats: RelaxStats,
    pub diagnostics: Vec<Diagnostic>,
}

/// Relaxes from the initial positions without progress reports.
pub fn relax(model: &Model, options: &RelaxOptions) -> Relaxed {
    relax_from(model, options, &model.positions, &mut |_| true)
}

/// Relaxes from `start` (the initial positions, or a warm start from a previous equilibrium),
/// calling `progress` now and then; it returns false to stop (the state so far is kept).
pub fn relax_from(
    model: &Model,
    options: &RelaxOptions,
    start: &[[f64; 3]],
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Relaxed {
    let clock = Instant::now();
    let kernel = Kernel::new(model);
    let hinges = HingeKernel::new(model);
    let mut run = Run::new(model, &kernel, &hinges, options, start);
    let mut diagnostics = Vec::new();
    let dt = run.time_step(options, &mut diagnostics);
    if let Some(dt) = dt
        && model.version() == 2
    {
        well_posed(&mut run, dt, options, progress);
    } else if let Some(dt) = dt {
        match options.solver {
            Solver::Verlet => verlet::run(&mut run, dt, progress),
            Solver::Fire => verlet::fire(&mut run, dt, progress),
            Solver::Newton => newton::run(&mut run, None, progress),
            Solver::Anderson => descent_then_verlet(&mut run, dt, progress),
            Solver::Auto => auto(&mut run, dt, options, progress),
        }
    }
    run.finish(model, options, dt.unwrap_or(0.0), clock, diagnostics)
}

/// Version 2 (one equilibrium): `auto` and `newton` run Newton on the exact Hessian from the
/// start (the shortest route there; Verlet from where it stopped if it stalls), the others
/// are run as they are.
fn well_posed(
    run: &mut Run,
    dt: f64,
    options: &RelaxOptions,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    match options.solver {
        Solver::Verlet => verlet::run(run, dt, progress),
        Solver::Fire => verlet::fire(run, dt, progress),
        Solver::Anderson => descent_then_verlet(run, dt, progress),
        // Too large to factor the Hessian: the local–global descent (its spring Laplacian
        // factored once; the forces and energy with the hinges).
        Solver::Newton | Solver::Auto if run.positions.len() > direct::MAX_DIRECT_MASSES => {
            descent_then_verlet(run, dt, progress)
        }
        Solver::Newton | Solver::Auto => {
            if exact_newton::run(run, &options.newton, progress) == exact_newton::Outcome::Stalled
                && options.solver == Solver::Auto
            {
                run.previous = None;
                verlet::run(run, dt, progress);
            }
        }
    }
}

/// The Anderson descent; if it stalls (a fabric that buckles slowly, every version 1
/// double-bed example) or meets what it does not assume, Verlet finishes from rest.
fn descent_then_verlet(run: &mut Run, dt: f64, progress: &mut dyn FnMut(&Progress) -> bool) {
    let outcome = descent::run(
        run,
        descent::Acceleration::Anderson,
        Some(DESCENT_STALL),
        progress,
    );
    if outcome != descent::Outcome::Converged
        && run.failure.is_none()
        && !run.cancelled
        && run.steps < run.max_steps
    {
        verlet::run(run, dt, progress);
    }
}

/// When `auto` hands over from Verlet to Newton: when one Newton step says the state is
/// close enough to an equilibrium that Newton converges to the one Verlet is heading to.
/// A double-bed fabric has nearly flat valleys between folded equilibria, so its state must be
/// within `HANDOVER_ERROR` pitches of it. On a flat (single-bed) fabric what decides the
/// equilibrium is local (an in-plane fold), so the step's largest relative move of a spring's
/// two ends must be below `FLAT_HANDOVER_STRAIN` pitches, however far the masses still have to
/// go together (a wide fabric's unfinished contraction, which Verlet is slowest at). Measured
/// (docs/performance.md): plain Newton from a relative move of 0.29 sent a 32 × 32 tuck pattern
/// to another equilibrium, from 0.21–0.28 three others were not. What keeps `auto` on Verlet's
/// equilibrium is the take-back at the first indefinite exact Hessian (all 45 single-bed
/// patterns of the integration test pass even without this bound); the bound spares handovers
/// that would be taken back, and long Newton runs from far away.
const HANDOVER_ERROR: f64 = 1e-2;
const FLAT_HANDOVER_STRAIN: f64 = 0.15;
/// How far below the tolerance `auto` lets Verlet go on past a saddle (see `auto`).
const SADDLE_ESCAPE: f64 = 1e-4;
/// Steps in a row on the clamped Hessian that `auto`'s polish of a double-bed fabric may take.
/// Measured on the double-bed examples (docs/performance.md): 5 keeps cable2x2's polish at
/// ρ < 1e-6 (0.036 pitches from the reference, 0.39 with 0 or 2), and makes a polish at
/// ρ < 1e-3 that cannot finish cost 16 factorizations instead of 108.
const POLISH_PATIENCE: u32 = 5;
/// Most Newton iterations `auto` spends on one handover.
const NEWTON_BUDGET: u64 = 60;
/// Most steps `auto` gives the local–global descent.
const DESCENT_BUDGET: u64 = 1000;
/// From this many masses `auto` on a flat fabric factors the spring Laplacian beside Verlet's
/// first leg, its first check solves its Newton step by CG preconditioned with it (8–9
/// iterations) instead of factoring the Hessian, and after a descent the polish is CG on it
/// too (`descend_and_polish`): the descent that follows on a wide fabric needs that factor
/// anyway. Measured (docs/performance.md): the check 3–15 % faster on the 152² to 340² tuck
/// patterns, same steps and result; no gain at 128² and below, where the descent does not
/// follow.
const LAPLACIAN_ESTIMATE_MASSES: usize = 20_000;
/// The least residual `auto`'s descent is asked for; the polish after it goes below. Measured
/// on the 340 × 340 tuck pattern asked for ρ < 1e-11 (docs/performance.md): with its Laplacian
/// in f32 the descent creeps below ρ ≈ 2e-11 and stalls.
const DESCENT_FLOOR: f64 = 1e-9;
/// Steps without halving the residual after which the Anderson descent gives up (and `auto`'s
/// goes on with momentum). Measured: the 100 × 100 and 340 × 340 tuck patterns pass through a
/// plateau of 60–65 steps while the fabric buckles; the 64 × 64 "KT" pattern creeps for over
/// 800 steps at ρ ≈ 1.2e-3–2e-3.
const DESCENT_STALL: u64 = 100;
/// Steps without halving the residual after which `auto`'s descent gives up with momentum too,
/// and Verlet resumes where it paused. Measured on the float pattern (`K-KK` rows) at 200²,
/// 340² and 1076² (docs/performance.md): momentum escapes one nearly unstable state after
/// another, and the longest run of steps without halving was 120.
const MOMENTUM_STALL: u64 = 250;

/// `auto`: from a previous equilibrium (a warm start), Newton at once; from the initial
/// state, the paper's Verlet until a Newton step says the state is close enough to its
/// equilibrium (see `HANDOVER_ERROR`; checked at ρ = `switch_residual` and every tenfold fall
/// after it, on a flat fabric also every `check_every` steps, each check on another core
/// while Verlet goes on: `check_beside_verlet`), then Newton to a bounded displacement error. A handover whose Newton meets an
/// indefinite exact Hessian or does not converge within `NEWTON_BUDGET` iterations is taken
/// back and Verlet goes on to the next check; at the tolerance itself Newton polishes
/// Verlet's result within the same budget.
fn auto(
    run: &mut Run,
    dt: f64,
    options: &RelaxOptions,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    if run.residual() < run.tolerance {
        return;
    }
    if run.warm {
        newton_then_verlet(run, dt, progress);
        return;
    }
    let tolerance = run.tolerance;
    let flat = direct::is_flat(&run.positions);
    if run.positions.len() > direct::MAX_DIRECT_MASSES {
        large(run, dt, flat, options, progress);
        return;
    }
    let close_enough = |estimate: newton::Estimate| {
        if flat {
            estimate.relative < FLAT_HANDOVER_STRAIN
        } else {
            estimate.largest < HANDOVER_ERROR
        }
    };
    let mut handover = options.switch_residual.max(tolerance);
    let mut descended = false;
    let mut checked = false;
    // A wide flat fabric's first check uses the spring Laplacian: it is factored beside
    // Verlet's first leg.
    let mut factor_beside_verlet =
        flat && run.positions.len() >= LAPLACIAN_ESTIMATE_MASSES && handover > tolerance;
    // Measured (docs/performance.md): on double-bed fabrics no periodic check handed over
    // (cable2x2: 205 more factorizations in the same 166 951 steps).
    let check_every = if flat {
        options.check_every.max(1)
    } else {
        u64::MAX
    };
    // Set when the check's Verlet already ran the next leg.
    let mut leg_done = false;
    loop {
        if std::mem::take(&mut factor_beside_verlet) {
            verlet_factoring_laplacian(run, dt, handover, progress);
        } else if !std::mem::take(&mut leg_done) {
            // No periodic check before the first one, at `switch_residual`.
            let every = if checked { check_every } else { u64::MAX };
            leg(run, dt, handover, every, progress);
        }
        if run.failure.is_some() || run.cancelled || run.steps >= run.max_steps {
            return;
        }
        // Paused after `check_every` steps, above the residual of this check.
        let paused_early = run.residual() >= handover;
        if handover <= tolerance && !paused_early {
            // Verlet met the criterion itself: Newton polishes within its budget, and if it
            // cannot finish, Verlet's own result stands. In the nearly flat valleys of a
            // double-bed fabric Newton creeps on the clamped Hessian, so there it gets only
            // `POLISH_PATIENCE` such steps in a row. A flat fabric's Verlet can pass close by
            // a saddle, where the residual is small but the exact Hessian is indefinite and
            // Verlet slides on to another equilibrium: then it goes on from where it paused,
            // to a tenth of the residual, and is polished again.
            let paused = run.clone();
            let patience = if flat { None } else { Some(POLISH_PATIENCE) };
            let polished = newton_within_budget(run, patience, progress);
            if run.failure.is_some() || run.cancelled {
                return;
            }
            if !polished {
                run.resume(paused.clone());
            }
            if flat && handover > tolerance * SADDLE_ESCAPE && !newton::is_stable(run) {
                run.resume(paused);
            } else {
                return;
            }
            handover /= 10.0;
        } else {
            // Factored beside Verlet's first leg, unless that failed.
            let by_laplacian = !checked && run.linear.laplacian.is_some();
            let descent_distance = options.descent_distance;
            let next_check = if paused_early {
                handover
            } else {
                (handover / 10.0).max(tolerance)
            };
            let check = |run: &mut Run| {
                let estimate = if by_laplacian {
                    newton::estimate_by_laplacian(run)
                } else {
                    newton::error_estimate(run)
                };
                // The descent starts only at a tenfold fall, as from the first check, which
                // is where Verlet has picked its equilibrium.
                let verdict =
                    if flat && !descended && !paused_early && estimate.largest > descent_distance {
                        Verdict::Descend
                    } else if close_enough(estimate)
                        && (!paused_early || run.linear.last_factor_exact())
                    {
                        // A periodic check hands over only where the exact Hessian is positive
                        // definite: on a refolding fabric most are near a saddle, where Newton
                        // spent up to 47 factorizations before it gave up (docs/performance.md).
                        Verdict::HandOver
                    } else {
                        Verdict::GoOn
                    };
                (estimate, verdict)
            };
            let Some((estimate, verdict)) = check_beside_verlet(
                run,
                |ahead, progress| leg(ahead, dt, next_check, check_every, progress),
                check,
                progress,
            ) else {
                return;
            };
            if by_laplacian && estimate.largest <= descent_distance {
                // No descent: its factor goes.
                run.linear.laplacian = None;
            }
            checked = true;
            match verdict {
                Verdict::GoOn => leg_done = true,
                Verdict::Descend => {
                    // Verlet has gone far enough to pick its equilibrium, but the fabric
                    // still has far to contract, which is what Verlet is slowest at: the
                    // local–global descent finishes it, then Newton polishes. If the descent
                    // cannot finish, or ends where the exact Hessian is not positive definite
                    // (a saddle Verlet would slide away from), Verlet resumes where it paused.
                    descended = true;
                    let paused = run.clone();
                    // Verlet's velocity is kept in the paused copy only.
                    run.previous = None;
                    if descend_and_polish(run, &paused, progress)
                        || run.failure.is_some()
                        || run.cancelled
                    {
                        return;
                    }
                    run.resume(paused);
                }
                Verdict::HandOver => {
                    // A speculative handover: if Newton does not converge within its budget,
                    // Verlet resumes exactly where it paused, so its path (and equilibrium)
                    // is unchanged.
                    let paused = run.clone();
                    if newton_within_budget(run, Some(0), progress) {
                        return;
                    }
                    if run.failure.is_some() || run.cancelled {
                        return;
                    }
                    run.resume(paused);
                }
            }
            handover = next_check;
        }
    }
}

/// One leg of `auto`'s Verlet: to ρ = `residual`, or (while that is at or above the run's
/// tolerance) for `every` steps, whichever comes first.
fn leg(
    run: &mut Run,
    dt: f64,
    residual: f64,
    every: u64,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    let (tolerance, max_steps) = (run.tolerance, run.max_steps);
    run.tolerance = residual;
    if residual >= tolerance {
        run.max_steps = max_steps.min(run.steps.saturating_add(every));
    }
    verlet::run(run, dt, progress);
    run.tolerance = tolerance;
    run.max_steps = max_steps;
}

/// What `auto` does after a check.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Verdict {
    /// Verlet goes on to the next check.
    GoOn,
    /// The local–global descent from the checked state.
    Descend,
    /// Newton from the checked state.
    HandOver,
}

/// `auto`'s check as a task on one of rayon's threads, while Verlet runs its next `leg` on
/// this one from the same state on a copy of the run, as it will after a check whose verdict
/// is `GoOn`: a check's factorizations are sequential, so a check that says "go on" costs
/// Verlet only the second core instead of its time. Any other verdict halts that Verlet, and
/// the run stays where the check left it. With `GoOn` the run takes over where that Verlet got
/// to, with the check's work counted: the same state (Verlet's steps do not depend on the
/// thread count) and the same counts as on one thread, where the check runs first and the
/// leg after it on the run itself. None when the caller stopped the run during that leg (the
/// run keeps Verlet's state). The caller's progress callback may see reports of a leg that is
/// then not taken (their steps run ahead of the next phase's).
fn check_beside_verlet<'a>(
    run: &mut Run<'a>,
    leg: impl FnOnce(&mut Run<'a>, &mut dyn FnMut(&Progress) -> bool),
    check: impl Fn(&mut Run<'a>) -> (newton::Estimate, Verdict) + Sync,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Option<(newton::Estimate, Verdict)> {
    if rayon::current_num_threads() < 2 {
        let (estimate, verdict) = check(run);
        if verdict == Verdict::GoOn {
            leg(run, progress);
            if run.cancelled {
                return None;
            }
        }
        return Some((estimate, verdict));
    }
    let halt = Arc::new(AtomicBool::new(false));
    let mut ahead = run.clone();
    ahead.halt = Some(halt.clone());
    let counts = |run: &Run| {
        [
            run.steps,
            run.force_evaluations,
            run.hessian_products,
            run.factorizations,
        ]
    };
    let before = counts(run);
    // The check takes one of rayon's threads; Verlet's passes, sent to the same pool, run on
    // the others meanwhile, so no core is shared by two busy threads.
    let mut outcome = None;
    rayon::in_place_scope(|scope| {
        scope.spawn(|_| {
            let (estimate, verdict) = check(&mut *run);
            if verdict != Verdict::GoOn {
                halt.store(true, Ordering::Relaxed);
            }
            outcome = Some((estimate, verdict));
        });
        leg(&mut ahead, progress);
    });
    let (estimate, verdict) = outcome.expect("the scope waits for the check");
    if verdict != Verdict::GoOn {
        // That Verlet's steps are not taken, and a stop the caller asked for during them is
        // asked again by the next report (the descent's or Newton's), as on one thread.
        return Some((estimate, verdict));
    }
    let done = counts(&ahead);
    let [steps, evaluations, products, factorizations] = counts(run);
    run.steps = steps + done[0] - before[0];
    run.force_evaluations = evaluations + done[1] - before[1];
    run.hessian_products = products + done[2] - before[2];
    run.factorizations = factorizations + done[3] - before[3];
    run.cancelled = ahead.cancelled;
    run.failure = ahead.failure.take();
    if done[1] == before[1] {
        // No step (the checked state was already below the leg's residual): the estimate's
        // factor still belongs to the state, and Newton's first step reuses it.
        run.previous = ahead.previous;
    } else {
        run.resume(ahead);
    }
    if run.cancelled {
        return None;
    }
    Some((estimate, verdict))
}

/// Verlet to ρ = `residual` while a scoped thread factors the spring Laplacian into
/// `run.linear.laplacian`: it depends on the springs only, and its factorization is sequential,
/// so Verlet's steps use the other core meanwhile (a cancelled run waits for it). If the
/// system gives no thread, it is factored after Verlet, unless Verlet ended the run.
fn verlet_factoring_laplacian(
    run: &mut Run,
    dt: f64,
    residual: f64,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    let (kernel, wale_pitch, tolerance) = (run.kernel, run.wale_pitch, run.tolerance);
    let factored = std::thread::scope(|scope| {
        let factoring = std::thread::Builder::new()
            .spawn_scoped(scope, || descent::spring_laplacian(kernel, wale_pitch))
            .ok();
        run.tolerance = residual;
        verlet::run(run, dt, progress);
        run.tolerance = tolerance;
        factoring.map(|factoring| {
            factoring
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
        })
    });
    match factored {
        Some(laplacian) => {
            run.factorizations += 1;
            run.linear.laplacian = laplacian;
        }
        None if run.failure.is_none() && !run.cancelled && run.steps < run.max_steps => {
            descent::factor_laplacian(run);
        }
        None => {}
    }
}

/// `auto` on a model too large to factor its Hessian. Newton would solve by CG, which needs
/// hundreds of block-Jacobi products per step on these ill-conditioned Hessians (at 10⁶
/// masses its checks cost a third of Verlet's steps in the same 3 minutes), and checks cannot
/// be made cheaply. A double-bed fabric is Verlet. A flat one is Verlet to ρ =
/// `switch_residual` (its equilibrium picked, its contraction barely begun), then the
/// local–global descent, then Newton by CG preconditioned with the descent's Laplacian; if the
/// descent stalls, it starts again with momentum (`descend_within_budget`), and if that gives
/// up too, Verlet resumes where it paused.
fn large(
    run: &mut Run,
    dt: f64,
    flat: bool,
    options: &RelaxOptions,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    let tolerance = run.tolerance;
    if flat && options.switch_residual > tolerance {
        verlet_factoring_laplacian(run, dt, options.switch_residual, progress);
        if run.failure.is_some() || run.cancelled || run.steps >= run.max_steps {
            return;
        }
        if run.linear.laplacian.is_none() {
            verlet::run(run, dt, progress);
            return;
        }
        let paused = run.clone();
        // Verlet's velocity is kept in the paused copy only.
        run.previous = None;
        let outcome = descend_within_budget(run, &paused, progress);
        if run.failure.is_some() || run.cancelled {
            return;
        }
        if outcome == descent::Outcome::Converged {
            // Without a bounded displacement error the descent's own result stands, if it
            // meets the residual criterion.
            let descended = run.clone();
            if (run.displacement_tolerance.is_finite() || !run.converged)
                && !newton::polish_iteratively(run, progress)
                && !run.cancelled
            {
                run.resume(descended);
                run.converged = run.residual() < tolerance;
            }
            if run.converged || run.cancelled || run.failure.is_some() {
                return;
            }
            // Stopped at `DESCENT_FLOOR` and not polished below it: Verlet finishes from
            // there, from rest.
            run.linear.laplacian = None;
            verlet::run(run, dt, progress);
            return;
        }
        run.resume(paused);
    }
    run.linear.laplacian = None;
    verlet::run(run, dt, progress);
}

/// The local–global descent to the residual criterion within `DESCENT_BUDGET` steps, then
/// Newton; true if both converged to a stable equilibrium. From `LAPLACIAN_ESTIMATE_MASSES`
/// masses Newton is first solved by CG preconditioned with the descent's Laplacian (as on a
/// model too large to factor its Hessian), so that the run holds no other factor: measured on
/// the 152² to 340² tuck patterns (docs/performance.md), 620–700 bytes per mass instead of
/// 1.9–2.3 KiB, in about the same time; stability is then checked by CG too
/// (`newton::is_stable_iteratively`). Below that size, or if that polish cannot finish, Newton
/// on the factored Hessian, and the exact Hessian must be positive definite at its end
/// (Newton's last factorization was the exact Hessian, or a check says so).
fn descend_and_polish<'a>(
    run: &mut Run<'a>,
    paused: &Run<'a>,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> bool {
    // One factor at a time: the Hessian's goes while the Laplacian's serves the descent, and
    // the Laplacian's goes before Newton factors the Hessian again.
    run.linear.release_hessian_factor();
    let outcome = descend_within_budget(run, paused, progress);
    run.converged = false;
    if outcome == descent::Outcome::Converged && run.positions.len() >= LAPLACIAN_ESTIMATE_MASSES {
        let descended = run.clone();
        let polished = newton::polish_iteratively(run, progress);
        let stable = polished && !run.cancelled && newton::is_stable_iteratively(run);
        run.linear.laplacian = None;
        if polished || run.failure.is_some() || run.cancelled {
            // At a saddle Verlet resumes where it paused.
            return stable;
        }
        run.resume(descended);
    }
    run.linear.laplacian = None;
    outcome == descent::Outcome::Converged
        && newton_within_budget(run, None, progress)
        && (run.linear.last_factor_exact() || newton::is_stable(run))
}

/// The local–global descent from `paused` (the run's state, a paused Verlet) with at most
/// `DESCENT_BUDGET` steps, to the residual criterion or `DESCENT_FLOOR`, whichever is larger
/// (then it counts as converged though the run is not yet: the polish that follows finishes).
/// If the Anderson descent stalls, it starts again from `paused`, at rest, with momentum: from
/// where Anderson had wandered to, momentum landed 0.25 pitches from Verlet's equilibrium on
/// the 64 × 64 `KT` pattern (docs/performance.md).
fn descend_within_budget<'a>(
    run: &mut Run<'a>,
    paused: &Run<'a>,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> descent::Outcome {
    let (max_steps, tolerance) = (run.max_steps, run.tolerance);
    run.max_steps = max_steps.min(run.steps + DESCENT_BUDGET);
    run.tolerance = tolerance.max(DESCENT_FLOOR);
    let anderson = descent::Acceleration::Anderson;
    let mut outcome = descent::run(run, anderson, Some(DESCENT_STALL), progress);
    if outcome == descent::Outcome::Stopped && !run.cancelled && run.steps < run.max_steps {
        run.restart_at(paused);
        let momentum = descent::Acceleration::Momentum;
        outcome = descent::run(run, momentum, Some(MOMENTUM_STALL), progress);
    }
    run.max_steps = max_steps;
    run.tolerance = tolerance;
    run.converged = run.converged && run.residual() < tolerance;
    outcome
}

/// Newton with at most `NEWTON_BUDGET` iterations (and `patience`, see `newton::run`); true if
/// it converged.
fn newton_within_budget(
    run: &mut Run,
    patience: Option<u32>,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> bool {
    let max_steps = run.max_steps;
    run.max_steps = max_steps.min(run.steps + NEWTON_BUDGET);
    run.converged = false;
    newton::run(run, patience, progress);
    run.max_steps = max_steps;
    run.converged
}

/// Newton within its budget; if it cannot finish (the nearly flat valleys of a double-bed
/// fabric, where it creeps), Verlet finishes to the residual criterion from rest.
fn newton_then_verlet(run: &mut Run, dt: f64, progress: &mut dyn FnMut(&Progress) -> bool) {
    if newton_within_budget(run, None, progress) || run.failure.is_some() || run.cancelled {
        return;
    }
    if run.residual() >= run.tolerance {
        run.previous = None;
        verlet::run(run, dt, progress);
    }
}

/// The state of one run, shared by the solvers.
#[derive(Clone)]
pub(crate) struct Run<'a> {
    pub model: &'a Model,
    pub kernel: &'a Kernel<'a>,
    pub hinges: &'a HingeKernel,
    /// Every mass keeps its layer's z (MODEL.md §4: the forces' z is dropped).
    pub planar: bool,
    /// Hinges skipped in the last evaluation for a collapsed edge.
    pub collapsed_hinges: usize,
    pub positions: Vec<[f64; 3]>,
    pub forces: Vec<[f64; 3]>,
    pub report: ForceReport,
    pub tolerance: f64,
    pub max_steps: u64,
    pub mass: f64,
    pub damping: f64,
    pub wale_pitch: f64,
    pub displacement_tolerance: f64,
    pub steps: u64,
    pub force_evaluations: u64,
    pub hessian_products: u64,
    pub factorizations: u64,
    pub converged: bool,
    pub cancelled: bool,
    /// A divergence: the step and the mass where it was seen, and what happened.
    pub failure: Option<(u64, usize, String)>,
    /// Pitches, and whether the Newton step solved the exact Hessian (`RelaxStats`).
    pub error_estimate: Option<(f64, bool)>,
    /// Started from a previous equilibrium (`RelaxOptions::warm`): Newton may take long
    /// steps at once.
    pub warm: bool,
    /// Verlet's previous positions when it was paused (its velocity), to resume it.
    pub previous: Option<Vec<[f64; 3]>>,
    /// Newton's linear solver, kept for the whole run.
    pub linear: newton::LinearCache,
    /// Set by another thread to stop Verlet at its next step: a Verlet that went on beside a
    /// check whose verdict makes its steps unneeded (`check_beside_verlet`).
    pub halt: Option<Arc<AtomicBool>>,
}

impl<'a> Run<'a> {
    fn new(
        model: &'a Model,
        kernel: &'a Kernel<'a>,
        hinges: &'a HingeKernel,
        options: &RelaxOptions,
        start: &[[f64; 3]],
    ) -> Run<'a> {
        let p = &model.params;
        let mut positions = start.to_vec();
        if positions.len() != model.masses.len()
            || positions.iter().flatten().any(|c| !c.is_finite())
        {
            positions = model.positions.clone();
        }
        if p.planar {
            for (x, initial) in positions.iter_mut().zip(&model.positions) {
                x[2] = initial[2];
            }
        }
        let warm = options.warm && positions != model.positions;
        let mut run = Run {
            model,
            hinges,
            planar: p.planar,
            collapsed_hinges: 0,
            warm,
            previous: None,
            kernel,
            forces: vec![[0.0; 3]; positions.len()],
            positions,
            report: ForceReport::default(),
            tolerance: options.tolerance.unwrap_or(p.tolerance),
            max_steps: options.max_steps.unwrap_or(p.max_steps),
            mass: p.mass,
            damping: options.damping.unwrap_or(p.damping),
            wale_pitch: p.wale_pitch,
            displacement_tolerance: options.displacement_tolerance,
            steps: 0,
            force_evaluations: 0,
            hessian_products: 0,
            factorizations: 0,
            converged: false,
            cancelled: false,
            failure: None,
            error_estimate: None,
            linear: Default::default(),
            halt: None,
        };
        run.evaluate();
        run
    }

    /// Back to a paused Verlet state, keeping the counts of the work done since.
    fn resume(&mut self, paused: Run<'a>) {
        self.positions = paused.positions;
        self.forces = paused.forces;
        self.report = paused.report;
        self.previous = paused.previous;
        self.forget_result();
    }

    /// Back to a paused state's positions, at rest: where a second descent starts again.
    fn restart_at(&mut self, paused: &Run<'a>) {
        self.positions.clone_from(&paused.positions);
        self.forces.clone_from(&paused.forces);
        self.report = paused.report;
        self.previous = None;
        self.forget_result();
    }

    /// The state was put back without a step: no result or factor belongs to it.
    fn forget_result(&mut self) {
        self.converged = false;
        self.error_estimate = None;
        self.linear.forget_factor();
    }

    /// Tells the caller how far the run is; false (and the run marked cancelled) when the
    /// caller asks to stop.
    pub fn tell_progress(
        &mut self,
        solver: Solver,
        progress: &mut dyn FnMut(&Progress) -> bool,
    ) -> bool {
        let report = Progress {
            solver,
            step: self.steps,
            max_steps: self.max_steps,
            residual: self.residual(),
            tolerance: self.tolerance,
        };
        let go_on = progress(&report);
        self.cancelled |= !go_on;
        go_on
    }

    /// Stops the run as diverged at the current step, naming the mass with the largest force.
    pub fn fail(&mut self, what: impl Into<String>) {
        self.failure = Some((self.steps, self.report.worst_mass, what.into()));
    }

    /// Recomputes the forces at the current positions.
    pub fn evaluate(&mut self) -> f64 {
        self.evaluate_then(&mut [], |_, _, _, _: &mut ()| {});
        self.residual()
    }

    /// `evaluate`, and `then(i, x_i, F_i, &mut out[i])` for every mass in the same pass
    /// (`Kernel::forces_then`): Verlet's step.
    pub fn evaluate_then<T: Send>(
        &mut self,
        out: &mut [T],
        then: impl Fn(usize, &[f64; 3], &[f64; 3], &mut T) + Sync,
    ) {
        let positions = &self.positions;
        self.force_evaluations += 1;
        if self.hinges.is_empty() && !self.planar {
            self.report = self
                .kernel
                .forces_then(positions, &mut self.forces, out, |i, f, o| {
                    then(i, &positions[i], f, o)
                });
            return;
        }
        // Version 2: the springs' forces, the hinges', then the planar projection, before
        // any mass is updated.
        let springs = self.kernel.forces(positions, &mut self.forces);
        self.collapsed_hinges = self.hinges.add_forces(positions, &mut self.forces);
        if self.planar {
            self.forces.iter_mut().for_each(|f| f[2] = 0.0);
        }
        let mut report = ForceReport {
            zero_length: springs.zero_length,
            ..ForceReport::default()
        };
        for (i, f) in self.forces.iter().enumerate() {
            let size = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
            if size.is_nan() || size > report.max_force {
                report.max_force = size;
                report.worst_mass = i;
                if size.is_nan() {
                    break;
                }
            }
        }
        self.report = report;
        if !out.is_empty() {
            let forces = &self.forces;
            kernel::for_each_mass(out, |i, o| then(i, &positions[i], &forces[i], o));
        }
    }

    /// The energy of the springs and hinges at `positions`.
    pub fn energy(&self, positions: &[[f64; 3]]) -> f64 {
        let springs = self.kernel.energy(positions);
        if self.hinges.is_empty() {
            springs
        } else {
            springs + self.hinges.energy(positions)
        }
    }

    pub fn residual(&self) -> f64 {
        self.kernel.residual(self.report.max_force)
    }

    /// Δt: automatic from the Gershgorin bound, or the user's, clamped (or refused).
    fn time_step(&self, options: &RelaxOptions, diagnostics: &mut Vec<Diagnostic>) -> Option<f64> {
        let mut rows = self.kernel.stiffness_rows();
        self.hinges.add_stiffness_bound(&self.positions, &mut rows);
        let lambda = rows.into_iter().fold(0.0, f64::max);
        if lambda <= 0.0 {
            return Some(1.0); // no springs: nothing moves
        }
        let bound = 0.9 * 2.0 * (self.mass / lambda).sqrt();
        let asked = options.dt.unwrap_or(0.0);
        if asked <= 0.0 {
            return Some(bound);
        }
        if asked <= bound {
            return Some(asked);
        }
        let message = format!(
            "dt = {asked} is above the stability bound {bound:.6} (0.9·2·sqrt(m/λ̄), λ̄ = {lambda:.6})"
        );
        if options.strict {
            diagnostics.push(
                Diagnostic::error("knit::dt_unstable", message, Span::new(0, 0))
                    .with_label("refused in strict mode")
                    .with_setting(Setting::On("strict"))
                    .with_help(format!(
                        "use dt ≤ {bound:.6}, or 0 to choose it automatically"
                    )),
            );
            None
        } else {
            diagnostics.push(
                Diagnostic::warning(
                    "knit::dt_clamped",
                    format!("{message}; clamped to the bound"),
                    Span::new(0, 0),
                )
                .with_label("dt clamped")
                .with_help(format!(
                    "use dt ≤ {bound:.6}, or 0 to choose it automatically"
                )),
            );
            Some(bound)
        }
    }

    fn finish(
        mut self,
        model: &Model,
        options: &RelaxOptions,
        dt: f64,
        clock: Instant,
        mut diagnostics: Vec<Diagnostic>,
    ) -> Relaxed {
        // The last line of defence for "never a non-finite number in any output".
        if self.positions.iter().flatten().any(|c| !c.is_finite()) {
            if self.failure.is_none() {
                self.fail("a position became non-finite");
            }
            self.positions.clone_from(&model.positions);
            self.evaluate();
        }
        if let Some((step, mass, what)) = self.failure.take() {
            let m = &model.masses;
            let place = if mass < m.len() {
                format!(
                    " at mass {mass} (row {}, {}{})",
                    m.row[mass] + 1,
                    m.bed[mass].letter(),
                    m.needle[mass]
                )
            } else {
                String::new()
            };
            diagnostics.push(
                Diagnostic::error(
                    "knit::diverged",
                    format!("relaxation diverged at step {step}{place}: {what}"),
                    Span::new(0, 0),
                )
                .with_label("stopped; the last finite state is kept")
                .with_help("lower dt (0 chooses the stable step) or raise damping")
                .with_setting(Setting::Try {
                    name: "solver",
                    value: "newton",
                }),
            );
        } else if self.error_estimate.is_none()
            && options.estimate_error
            && !self.cancelled
            && self.residual() < self.tolerance
            && !crate::diagnostics::has_errors(&diagnostics)
        {
            // Estimated only for converged runs: far from equilibrium one Newton step says
            // little, and on a huge model it costs as much as many time steps.
            self.error_estimate = if model.version() == 2 {
                // Above the direct solver's limit the factor would not fit: not estimated.
                (model.masses.len() <= direct::MAX_DIRECT_MASSES)
                    .then(|| exact_newton::estimate(&mut self, &options.newton))
            } else {
                let estimate = newton::error_estimate(&mut self);
                Some((estimate.largest, estimate.exact))
            };
        }
        let converged = self.residual() < self.tolerance && !self.cancelled;
        if !converged && !self.cancelled && !crate::diagnostics::has_errors(&diagnostics) {
            diagnostics.push(
                Diagnostic::warning(
                    "knit::not_converged",
                    format!(
                        "relaxation stopped after {} steps with residual {:.3e} (tolerance {:.1e})",
                        self.steps,
                        self.residual(),
                        self.tolerance
                    ),
                    Span::new(0, 0),
                )
                .with_label("not converged")
                .with_help("raise max_steps, or use the default solver (auto)"),
            );
        }
        let p = self.wale_pitch;
        let displacement = self
            .positions
            .iter()
            .zip(&model.positions)
            .map(|(a, b)| {
                ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt() / p
            })
            .fold((0.0f64, f64::INFINITY), |(hi, lo), d| {
                (hi.max(d), lo.min(d))
            });
        let energy = self.energy(&self.positions);
        let folds = fold_metrics(model, &self.positions);
        if model.version() == 2 && converged && !folds.unfolded() {
            // Version 2 is built to have one unfolded equilibrium; a folded one means this
            // pattern has several (MODEL.md §4), and the one returned should be named.
            diagnostics.push(
                Diagnostic::warning(
                    "knit::folded",
                    format!(
                        "the relaxed fabric is folded ({} inverted wales, {} row flips, {} layer crossings): this pattern has more than one equilibrium, and this one has energy {energy:.6e}",
                        folds.inverted_wales, folds.row_flips, folds.layer_crossings
                    ),
                    Span::new(0, 0),
                )
                .with_label("one of several equilibria")
                .with_help(
                    "loops carried three or more needles from their knitters (a 3 × 3 cable) can settle on either side of each other; the paper's Verlet may end in another of the equilibria",
                ),
            );
        }
        Relaxed {
            stats: RelaxStats {
                solver: options.solver,
                steps: self.steps,
                force_evaluations: self.force_evaluations,
                hessian_products: self.hessian_products,
                factorizations: self.factorizations,
                residual: self.residual(),
                converged,
                cancelled: self.cancelled,
                seconds: clock.elapsed().as_secs_f64(),
                dt,
                energy,
                error_estimate: self.error_estimate.map_or(f64::NAN, |e| e.0),
                error_estimate_exact: self.error_estimate.is_some_and(|e| e.1),
                zero_length_springs: self.report.zero_length,
                displacement: if displacement.1.is_finite() {
                    displacement
                } else {
                    (0.0, 0.0)
                },
                collapsed_hinges: self.collapsed_hinges,
                folds,
            },
            positions: self.positions,
            diagnostics,
        }
    }
}

/// The positions moved by `step`: a trial state of Newton or the descent.
pub(crate) fn moved(positions: &[[f64; 3]], step: &[[f64; 3]]) -> Vec<[f64; 3]> {
    positions
        .iter()
        .zip(step)
        .map(|(x, d)| [x[0] + d[0], x[1] + d[1], x[2] + d[2]])
        .collect()
}

/// Whether `energy` is no higher than `before`, within the rounding of an energy sum.
pub(crate) fn no_higher(energy: f64, before: f64) -> bool {
    energy <= before + 1e-14 * before.abs().max(1.0)
}

/// The residual `verlet_reference_options` asks of Verlet: its displacement error is about
/// 10⁴·ρ pitches on the generated tuck patterns (docs/performance.md), so 1e-10 puts it within
/// 1e-6 of the equilibrium it is heading to on single-bed fabrics; on double-bed ones that
/// can take 10⁵–10⁶ steps.
pub const VERLET_REFERENCE_TOLERANCE: f64 = 1e-10;

/// Options for the paper's Verlet run that another run is compared with (`knitc relax
/// --against-verlet`): the same Δt, damping and step budget as `options`, to a residual of
/// `VERLET_REFERENCE_TOLERANCE` (or the run's own tolerance if tighter). The default solver
/// must reach that equilibrium; the others may settle in another one (MODEL.md §4).
pub fn verlet_reference_options(model: &Model, options: &RelaxOptions) -> RelaxOptions {
    let tolerance = options.tolerance.unwrap_or(model.params.tolerance);
    RelaxOptions {
        solver: Solver::Verlet,
        tolerance: Some(tolerance.min(VERLET_REFERENCE_TOLERANCE)),
        // The comparison needs its positions only (the estimate would factor a Hessian).
        estimate_error: false,
        ..options.clone()
    }
}

/// Largest distance between two states after removing the rigid motion between them
/// (Kabsch: best rotation and translation), in wale pitches.
pub fn rigid_distance(a: &[[f64; 3]], b: &[[f64; 3]], wale_pitch: f64) -> f64 {
    use nalgebra::{Matrix3, Vector3};
    let n = a.len().min(b.len());
    if n == 0 {
        return 0.0;
    }
    let centre = |s: &[[f64; 3]]| {
        s[..n]
            .iter()
            .fold(Vector3::zeros(), |acc, p| acc + Vector3::from(*p))
            / n as f64
    };
    let (ca, cb) = (centre(a), centre(b));
    let mut h = Matrix3::zeros();
    for i in 0..n {
        h += (Vector3::from(a[i]) - ca) * (Vector3::from(b[i]) - cb).transpose();
    }
    let svd = h.svd(true, true);
    let rotation = match (svd.u, svd.v_t) {
        (Some(u), Some(v_t)) => {
            let mut r = v_t.transpose() * u.transpose();
            if r.determinant() < 0.0 {
                let mut v = v_t.transpose();
                v.column_mut(2).neg_mut();
                r = v * u.transpose();
            }
            r
        }
        _ => Matrix3::identity(),
    };
    (0..n)
        .map(|i| (rotation * (Vector3::from(a[i]) - ca) - (Vector3::from(b[i]) - cb)).norm())
        .fold(0.0, f64::max)
        / wale_pitch
}
