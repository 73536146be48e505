//! Newton's method on the clamped (positive semi-definite) spring Hessian with
//! Levenberg–Marquardt damping, each step solved by block-Jacobi preconditioned conjugate
//! gradients, matrix-free. It converges quadratically near an equilibrium, which is what
//! bounds the displacement error instead of only the residual.

use super::direct::{DirectSolver, Laplacian, MAX_DIRECT_MASSES, is_flat};
use super::kernel::for_each_mass;
use super::{Kernel, PARALLEL_THRESHOLD, Progress, Run, Solver, moved, no_higher};
use rayon::prelude::*;

/// How a Newton step's linear system is solved: sparse Cholesky while the model is small
/// enough to factor, block-Jacobi CG above that.
pub(crate) enum Linear {
    Direct(Box<DirectSolver>),
    Iterative,
}

/// A run's linear solver, kept between its Newton runs and error estimates: the symbolic
/// analysis depends only on the adjacency (measured: 20 ms at 10⁴ masses, 0.26 s at 10⁵), and
/// the factor an estimate made is the first Newton step from the same state.
#[derive(Default)]
pub(crate) struct LinearCache {
    linear: Option<Linear>,
    /// The run's `force_evaluations` when the direct solver last factored the exact Hessian:
    /// while it is unchanged the state is the same and the factor is still exact.
    exact_at: Option<u64>,
    /// The factored spring Laplacian of a local–global descent: it does not depend on the
    /// state, and it preconditions CG where the Hessian is too large to factor.
    pub laplacian: Option<Box<Laplacian>>,
}

impl LinearCache {
    /// The state was put back or taken over from a copy of the run (a paused Verlet, or the
    /// one beside a check): the factor no longer belongs to it.
    pub fn forget_factor(&mut self) {
        self.exact_at = None;
    }

    /// The last factorization was of the exact Hessian (positive definite where it was made).
    pub fn last_factor_exact(&self) -> bool {
        self.exact_at.is_some()
    }

    /// Whether `linear` solves Newton's steps with a factor of the exact Hessian (its CG
    /// solves the clamped one).
    fn solves_exactly(&self, linear: &Linear) -> bool {
        matches!(linear, Linear::Direct(_)) && self.last_factor_exact()
    }

    /// Frees the Hessian's factor (keeping its symbolic analysis) while a local–global descent
    /// holds the Laplacian's: measured at 10⁵ masses, both alive took the peak from 2.8 to 3.9
    /// KiB per mass.
    pub fn release_hessian_factor(&mut self) {
        self.exact_at = None;
        if let Some(Linear::Direct(direct)) = self.linear.as_mut() {
            direct.release_numbers();
        }
    }
}

/// A copy of a run (a paused Verlet) starts with an empty cache: it is rebuilt when needed.
impl Clone for LinearCache {
    fn clone(&self) -> LinearCache {
        LinearCache::default()
    }
}

impl Linear {
    /// The run's cached solver, or a new one.
    fn take(run: &mut Run) -> Linear {
        match run.linear.linear.take() {
            Some(linear) => linear,
            None => Linear::for_run(run),
        }
    }

    fn put_back(self, run: &mut Run) {
        run.linear.linear = Some(self);
    }

    fn for_run(run: &Run) -> Linear {
        if run.positions.len() <= MAX_DIRECT_MASSES
            && let Some(direct) = DirectSolver::new(run.kernel, &run.positions)
        {
            return Linear::Direct(Box::new(direct));
        }
        Linear::Iterative
    }
}

/// Most CG iterations for one Newton step.
const MAX_CG: usize = 500;
/// Newton iterations without an accepted step before giving up.
const MAX_REJECTS: u32 = 30;
/// Relative rounding of the energy: a predicted decrease below this share of it cannot be
/// seen.
const ROUNDING: f64 = 1e-14;
/// Displacement error (pitches) accepted, whatever tolerance was asked, once the energy can no
/// longer resolve a step.
const DISPLACEMENT_FLOOR: f64 = 1e-8;
/// Least Levenberg–Marquardt shift of the exact Hessian, in units of k_y.
const EXACT_SHIFT: f64 = 1e-8;

/// The step control shared by the whole-model and the local Newton: a trust radius (the
/// largest distance, in wale pitches, any mass moves in one step) and a Levenberg–Marquardt
/// shift. The radius starts short: along the soft valleys of a fabric without bending
/// springs a long step can jump to another equilibrium, short steps follow the valley floor.
/// It grows while the energy falls as the quadratic model predicts, and shrinks when not.
pub(crate) struct TrustRegion {
    pub radius: f64,
    pub mu: f64,
    mu_min: f64,
    /// One unit of stiffness, k_y.
    k_yarn: f64,
    pub rejects: u32,
}

/// First trust radius, in wale pitches.
const FIRST_RADIUS: f64 = 0.05;
/// First trust radius from a warm start (already in the right valley).
const WARM_RADIUS: f64 = 0.5;
/// Largest trust radius, in wale pitches.
const MAX_RADIUS: f64 = 1.0;

impl TrustRegion {
    pub fn new(run: &Run) -> TrustRegion {
        let unit = run.kernel.k_yarn(run.wale_pitch);
        TrustRegion {
            radius: if run.warm { WARM_RADIUS } else { FIRST_RADIUS },
            mu: 1e-3 * unit,
            mu_min: 1e-12 * unit,
            k_yarn: unit,
            rejects: 0,
        }
    }

    pub fn stuck(&self) -> bool {
        self.rejects > MAX_REJECTS
    }

    /// Shortens `step` (a solution of (H + μI)·δ = F for forces `forces`) so that no spring's
    /// ends move more than the radius relative to each other; returns the largest move of any
    /// mass and of any spring (both in pitches) and the energy decrease the quadratic model
    /// predicts.
    pub fn clamp(
        &self,
        kernel: &Kernel,
        step: &mut [[f64; 3]],
        forces: &[[f64; 3]],
        wale_pitch: f64,
    ) -> (f64, f64, f64) {
        let largest = step.iter().map(|d| norm(*d)).fold(0.0, f64::max) / wale_pitch;
        let strain = kernel.largest_relative_move(step) / wale_pitch;
        let along: f64 = step
            .iter()
            .zip(forces)
            .map(|(d, f)| d[0] * f[0] + d[1] * f[1] + d[2] * f[2])
            .sum();
        let scale = if strain > self.radius {
            self.radius / strain
        } else {
            1.0
        };
        if scale < 1.0 {
            step.iter_mut().flatten().for_each(|c| *c *= scale);
        }
        // m(sδ) = s·Fᵀδ − ½·s²·δᵀ(H + μI)δ, and δᵀ(H + μI)δ = Fᵀδ for the full step.
        (
            largest * scale,
            strain * scale,
            (scale - 0.5 * scale * scale) * along,
        )
    }

    /// After a step that lowered the energy by `actual` where `predicted` was expected.
    pub fn accept(&mut self, actual: f64, predicted: f64, moved: f64) {
        let ratio = if predicted > 0.0 {
            actual / predicted
        } else {
            1.0
        };
        if ratio > 0.75 && moved >= 0.99 * self.radius {
            self.radius = (2.0 * self.radius).min(MAX_RADIUS);
        } else if ratio < 0.25 {
            self.radius = (self.radius / 4.0).max(1e-6);
        }
        self.mu = (self.mu / 4.0).max(self.mu_min);
        self.rejects = 0;
    }

    /// After a step that raised the energy (or a matrix that could not be factored).
    pub fn reject(&mut self) {
        self.mu *= 8.0;
        self.radius = (self.radius / 4.0).max(1e-6);
        self.rejects += 1;
    }

    /// The shift for the exact Hessian: a free fabric's exact Hessian is singular (rigid
    /// rotations) and rounding can tip it negative.
    pub fn exact_shift(&self) -> f64 {
        self.mu.max(EXACT_SHIFT * self.k_yarn)
    }
}

/// Newton–LM from the run's current state until ρ < ε and the last step moved no mass more
/// than the displacement tolerance. With `patience = Some(n)` it gives up after n steps in a
/// row on the clamped Hessian (where the exact one is not positive definite, outside the
/// region of quadratic convergence): `Some(0)` is what a speculative handover of `auto` needs
/// to know cheaply, a few steps what a polish in a nearly flat valley is worth.
pub(crate) fn run(
    run: &mut Run,
    patience: Option<u32>,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    let mut linear = Linear::take(run);
    iterate(run, &mut linear, patience, progress);
    linear.put_back(run);
}

fn iterate(
    run: &mut Run,
    linear: &mut Linear,
    patience: Option<u32>,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    let exact_only = patience == Some(0);
    let mut clamped_steps = 0u32;
    let mut energy = run.energy(&run.positions);
    let mut trust = TrustRegion::new(run);
    // Reuse the last factor while Newton converges fast (a chord step: one solve instead of
    // a factorization); a chord step that does not halve the residual is taken back. The
    // first step reuses the factor of an error estimate made at the same state.
    let mut reuse =
        matches!(linear, Linear::Direct(_)) && run.linear.exact_at == Some(run.force_evaluations);
    loop {
        let residual = run.residual();
        if !residual.is_finite() {
            run.fail("a force became non-finite");
            return;
        }
        if run.steps >= run.max_steps || trust.stuck() {
            return;
        }
        if !run.tell_progress(Solver::Newton, progress) {
            return;
        }
        let forcing = (residual.sqrt()).clamp(1e-10, 0.1);
        let mut step = match (&mut *linear, reuse) {
            (Linear::Direct(direct), true) => {
                let mut step = run.forces.clone();
                direct.solve(&mut step);
                step
            }
            _ => match solve(run, linear, &trust, forcing, exact_only) {
                Some(step) => {
                    clamped_steps = if run.linear.exact_at.is_some() {
                        0
                    } else {
                        clamped_steps + 1
                    };
                    if patience.is_some_and(|n| clamped_steps > n) {
                        return;
                    }
                    step
                }
                None => return,
            },
        };
        // The unclamped step's largest move, needed only once the residual criterion holds.
        let full_step = (residual < run.tolerance)
            .then(|| step.iter().map(|d| norm(*d)).fold(0.0, f64::max) / run.wale_pitch);
        let (largest, strain, predicted) =
            trust.clamp(run.kernel, &mut step, &run.forces, run.wale_pitch);
        if let Some(full_step) = full_step.filter(|&full| {
            predicted <= ROUNDING * energy.abs()
                && full >= run.displacement_tolerance
                && full < DISPLACEMENT_FLOOR
        }) {
            // Below the residual criterion, within `DISPLACEMENT_FLOOR` of the equilibrium, and
            // no step can lower the energy by more than its rounding: a displacement tolerance
            // below that is more than floating point resolves (measured: 10⁵ masses stop at
            // ρ = 3.5e-13 with steps of 5.5e-9 pitches). The Newton step is the estimate.
            run.converged = true;
            run.error_estimate = Some((full_step, run.linear.solves_exactly(linear)));
            return;
        }
        let trial = moved(&run.positions, &step);
        let trial_energy = run.energy(&trial);
        run.steps += 1;
        if trial_energy.is_finite() && no_higher(trial_energy, energy) {
            let kept = std::mem::replace(&mut run.positions, trial);
            run.evaluate();
            if reuse && run.residual() > 0.5 * residual {
                run.positions = kept;
                run.evaluate();
                reuse = false;
                continue;
            }
            trust.accept(energy - trial_energy, predicted, strain);
            energy = trial_energy;
            reuse = matches!(*linear, Linear::Direct(_)) && run.residual() < 0.25 * residual;
            if run.residual() < run.tolerance && largest < run.displacement_tolerance {
                run.converged = true;
                run.error_estimate = Some((largest, run.linear.solves_exactly(linear)));
                return;
            }
        } else if reuse {
            reuse = false;
        } else {
            trust.reject();
        }
    }
}

/// Newton steps solved by CG on the exact Hessian, preconditioned by the run's factored
/// Laplacian (left by a local–global descent), from a state at or near the residual criterion
/// (`DESCENT_FLOOR` in `auto`): the polish after the descent, which then needs no factor of
/// the Hessian. The first step is
/// solved loosely and always taken (`FIRST_POLISH_FORCING`); it stops converged once a later
/// step moves no mass more than the displacement tolerance (that step is the error estimate),
/// and gives up after `POLISH_STEPS` steps, at a step that raises the energy, or where CG
/// meets non-positive curvature (a saddle). Measured on the 100 × 100 and
/// 340 × 340 tuck patterns after the descent: 23–24 CG iterations to a relative residual of
/// 1e-2, and the step's length then within 1 % of the direct solve's.
pub(crate) fn polish_iteratively(
    run: &mut Run,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> bool {
    let unit = run.kernel.k_yarn(run.wale_pitch);
    let mut energy = run.energy(&run.positions);
    for polish in 0..POLISH_STEPS {
        if run.steps >= run.max_steps || !run.tell_progress(Solver::Newton, progress) {
            return false;
        }
        let first = polish == 0;
        let forcing = if first {
            FIRST_POLISH_FORCING
        } else {
            POLISH_FORCING
        };
        let (step, definite) = solve_iteratively(run, EXACT_SHIFT * unit, forcing, false);
        if !definite {
            // A saddle (or CG broke down): the caller decides with a factored Hessian.
            return false;
        }
        let largest = step.iter().map(|d| norm(*d)).fold(0.0, f64::max) / run.wale_pitch;
        if !first && largest < run.displacement_tolerance && run.residual() < run.tolerance {
            run.converged = true;
            // Solved by CG on the exact Hessian, which met no non-positive curvature.
            run.error_estimate = Some((largest, true));
            return true;
        }
        let trial = moved(&run.positions, &step);
        let trial_energy = run.energy(&trial);
        if !(trial_energy.is_finite() && no_higher(trial_energy, energy)) {
            return false;
        }
        run.positions = trial;
        energy = trial_energy;
        run.steps += 1;
        run.evaluate();
    }
    false
}

/// CG's relative residual for the first step of `polish_iteratively`, which only has to bring
/// the state closer (its length is not an estimate, so it is always taken): the error falls
/// about tenfold, for a third of the CG iterations. Measured at 10⁶ masses (docs/performance.md):
/// 39 Hessian products instead of 53, estimated error 5.7e-7 instead of 7.1e-8 pitches.
const FIRST_POLISH_FORCING: f64 = 1e-1;
/// Most Newton steps of `polish_iteratively`.
const POLISH_STEPS: u32 = 4;
/// CG's relative residual in `polish_iteratively` after its first step: enough for the step's
/// length to within 1 % (the error estimate). Measured at 10⁶ masses, when every step used it:
/// 51 Hessian products instead of 77 at 1e-3, estimated error 4.4e-8 instead of 6.7e-9
/// pitches.
const POLISH_FORCING: f64 = 1e-2;

/// Whether the exact Hessian at the current state is positive definite (with the least shift):
/// a stable equilibrium, not a saddle that Verlet would slide away from. Only the direct
/// solver can tell; without it every state counts as stable.
pub(crate) fn is_stable(run: &mut Run) -> bool {
    let mut linear = Linear::take(run);
    let stable = match &mut linear {
        Linear::Direct(direct) => {
            run.factorizations += 1;
            let shift = TrustRegion::new(run).exact_shift();
            let stable = direct.factor(run.kernel, &run.positions, shift, false);
            run.linear.exact_at = stable.then_some(run.force_evaluations);
            stable
        }
        Linear::Iterative => true,
    };
    linear.put_back(run);
    stable
}

/// Whether the exact Hessian looks positive definite, without factoring it: CG preconditioned
/// with the run's factored Laplacian, on a fixed pseudo-random right-hand side, for
/// `STABILITY_ITERATIONS` iterations. CG's curvatures are the pivots of the Lanczos matrix of
/// the Krylov space it has built, so a negative one means the Hessian has a direction of
/// negative curvature there: a saddle. No negative curvature within the iterations counts as
/// stable. It sees only that Krylov space, but with the least shift (1e-8·k_y), where
/// `is_stable` factors with the trust region's first one (1e-3·k_y); with that shift the
/// saddle below showed only at the 27th iteration.
pub(crate) fn is_stable_iteratively(run: &mut Run) -> bool {
    let unit = run.kernel.k_yarn(run.wale_pitch);
    let flat = is_flat(&run.positions);
    let rhs = (0..run.positions.len())
        .map(|i| {
            let t = i as f64;
            let z = if flat { 0.0 } else { (2.1 * t).sin() };
            [(1.3 * t).sin(), (0.7 * t + 1.0).cos(), z]
        })
        .collect();
    let (_, definite) = conjugate_gradients(
        run,
        rhs,
        EXACT_SHIFT * unit,
        0.0,
        false,
        STABILITY_ITERATIONS,
    );
    definite
}

/// CG iterations of `is_stable_iteratively`. Measured (docs/performance.md): on the 32 × 32
/// "KTTK" pattern, whose descent ends at a saddle, the negative curvature shows at the 19th;
/// on the stable equilibria of the 152² to 340² tuck patterns CG would need about 175 to
/// converge to 1e-12.
const STABILITY_ITERATIONS: usize = 30;

/// How far one Newton step from a state moves it, in wale pitches.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Estimate {
    /// The largest move of any mass: the displacement error of the state.
    pub largest: f64,
    /// The largest move of any spring's ends relative to each other (a long-wavelength error
    /// such as an unfinished contraction of a wide fabric moves masses far but springs little).
    pub relative: f64,
    /// The step solved the exact Hessian, positive definite at the state. Where it is not (a
    /// saddle, or a fold still on its way) the step solved the clamped Hessian, which is
    /// stiffer, and measures little: on the double-bed examples stopped at ρ = 1e-3 to 1e-5 it
    /// was 12–66 times shorter than the distance to Verlet's equilibrium (docs/performance.md).
    pub exact: bool,
}

impl Estimate {
    /// The estimate a Newton step `step` gives, solved with the exact Hessian if `exact`.
    fn of(run: &Run, step: &[[f64; 3]], exact: bool) -> Estimate {
        Estimate {
            exact,
            largest: step.iter().map(|d| norm(*d)).fold(0.0, f64::max) / run.wale_pitch,
            relative: run.kernel.largest_relative_move(step) / run.wale_pitch,
        }
    }
}

/// The little damping of an estimate's Newton step, 1e-9·k_y.
fn estimate_shift(run: &Run) -> f64 {
    1e-9 * run.kernel.k_yarn(run.wale_pitch)
}

/// An estimate's CG tolerance: with the Laplacian as preconditioner CG resolves the step's
/// length to 1 % at a relative residual of 1e-2 (see `polish_iteratively`); block Jacobi needs
/// it tight.
fn estimate_forcing(run: &Run) -> f64 {
    if run.linear.laplacian.is_some() {
        1e-2
    } else {
        1e-8
    }
}

/// One Newton step from the current state, with little damping: its length estimates how far
/// the state is from the equilibrium it is in.
pub(crate) fn error_estimate(run: &mut Run) -> Estimate {
    let mut linear = Linear::take(run);
    let trust = TrustRegion {
        mu: estimate_shift(run),
        ..TrustRegion::new(run)
    };
    let forcing = estimate_forcing(run);
    let (step, exact) = match linear {
        Linear::Direct(_) => {
            let step = solve(run, &mut linear, &trust, forcing, false).unwrap_or_default();
            (step, run.linear.last_factor_exact())
        }
        Linear::Iterative => solve_iteratively(run, trust.mu, forcing, false),
    };
    linear.put_back(run);
    Estimate::of(run, &step, exact)
}

/// `error_estimate` by CG preconditioned with the run's factored Laplacian, without factoring
/// the Hessian: `auto`'s first check on a wide flat fabric, where the descent that usually
/// follows needs the Laplacian anyway and the Hessian's factorization costs several times as
/// much (measured in docs/performance.md).
pub(crate) fn estimate_by_laplacian(run: &mut Run) -> Estimate {
    let (step, exact) = solve_iteratively(run, estimate_shift(run), estimate_forcing(run), false);
    Estimate::of(run, &step, exact)
}

/// Solves (H + μI)·δ = F: by the sparse Cholesky factor when there is one, else by CG. None
/// when `exact_only` and the exact Hessian is not positive definite.
fn solve(
    run: &mut Run,
    linear: &mut Linear,
    trust: &TrustRegion,
    forcing: f64,
    exact_only: bool,
) -> Option<Vec<[f64; 3]>> {
    if let Linear::Direct(direct) = linear {
        let mut step = run.forces.clone();
        // The exact Hessian where it is positive definite (quadratic convergence), else the
        // clamped one, which always is with a shift.
        for (clamped, shift) in [(false, trust.exact_shift()), (true, trust.mu)] {
            if clamped && exact_only {
                return None;
            }
            run.factorizations += 1;
            if direct.factor(run.kernel, &run.positions, shift, clamped) {
                run.linear.exact_at = (!clamped).then_some(run.force_evaluations);
                direct.solve(&mut step);
                return Some(step);
            }
            run.linear.exact_at = None;
        }
    }
    Some(solve_iteratively(run, trust.mu, forcing, true).0)
}

/// Solves (H + μI)·δ = F by preconditioned CG to a relative residual `forcing`, on the clamped
/// Hessian (a Newton step far from equilibrium) or the exact one (an error estimate: near a
/// stable equilibrium it is positive definite, and the clamped one, stiffer across compressed
/// springs, would underestimate the distance: measured 1.7e-6 instead of 1.7e-5 pitches on the
/// 100 × 100 tuck pattern). CG stops at the first direction of non-positive curvature.
/// The preconditioner is the run's factored Laplacian when a descent left one (the yarn's
/// stiffness, the part of the Hessian that spans decades, is all in it), else block Jacobi.
/// The flag is false when CG stopped at non-positive curvature: the matrix is not positive
/// definite (the exact Hessian at a saddle), or rounding broke CG down.
fn solve_iteratively(run: &mut Run, mu: f64, forcing: f64, clamped: bool) -> (Vec<[f64; 3]>, bool) {
    let forces = run.forces.clone();
    conjugate_gradients(run, forces, mu, forcing, clamped, MAX_CG)
}

/// (H + μI)·x = `rhs` by preconditioned CG, at most `iterations` of them (see
/// `solve_iteratively`).
fn conjugate_gradients(
    run: &mut Run,
    rhs: Vec<[f64; 3]>,
    mu: f64,
    forcing: f64,
    clamped: bool,
    iterations: usize,
) -> (Vec<[f64; 3]>, bool) {
    let n = run.positions.len();
    let mut laplacian = run.linear.laplacian.take();
    let coordinates = if is_flat(&run.positions) { 2 } else { 3 };
    let blocks = match laplacian {
        Some(_) => Vec::new(),
        None => run.kernel.block_jacobi(&run.positions, mu),
    };
    let mut precondition = |r: &[[f64; 3]], z: &mut [[f64; 3]]| match laplacian.as_mut() {
        Some(laplacian) => laplacian.solve_from(r, z, coordinates),
        None => {
            for ((z, r), b) in z.iter_mut().zip(r).zip(&blocks) {
                for c in 0..3 {
                    z[c] = b[c][0] * r[0] + b[c][1] * r[1] + b[c][2] * r[2];
                }
            }
        }
    };
    let mut x = vec![[0.0; 3]; n];
    let mut r = rhs;
    let mut z = vec![[0.0; 3]; n];
    precondition(&r, &mut z);
    let mut p = z.clone();
    let mut ap = vec![[0.0; 3]; n];
    let mut rz = dot(&r, &z);
    let target = forcing * dot(&r, &r).sqrt();
    let mut definite = true;
    for _ in 0..iterations.min(3 * n + 10) {
        run.kernel
            .hessian_times(&run.positions, &p, &mut ap, clamped);
        run.hessian_products += 1;
        for_each_mass(&mut ap, |i, a| {
            for c in 0..3 {
                a[c] += mu * p[i][c];
            }
        });
        let curvature = dot(&p, &ap);
        if curvature.is_nan() || curvature <= 0.0 {
            definite = false;
            break;
        }
        let alpha = rz / curvature;
        for_each_mass(&mut x, |i, x| {
            for c in 0..3 {
                x[c] += alpha * p[i][c];
            }
        });
        for_each_mass(&mut r, |i, r| {
            for c in 0..3 {
                r[c] -= alpha * ap[i][c];
            }
        });
        if dot(&r, &r).sqrt() <= target {
            break;
        }
        precondition(&r, &mut z);
        let rz_next = dot(&r, &z);
        let beta = rz_next / rz;
        rz = rz_next;
        for_each_mass(&mut p, |i, q| {
            for c in 0..3 {
                q[c] = z[i][c] + beta * q[c];
            }
        });
    }
    run.linear.laplacian = laplacian;
    (x, definite)
}

/// Masses per partial sum of a dot product: fixed, so that the sum is the same on any number
/// of threads.
const DOT_CHUNK: usize = 4096;

/// A dot product summed in fixed chunks, so it is the same on any number of threads.
pub(crate) fn dot(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    dots(&[(a, b)])[0]
}

/// Two vectors whose dot product is asked.
pub(crate) type DotPair<'a, const D: usize> = (&'a [[f64; D]], &'a [[f64; D]]);

/// Several dot products aᵀb in one pass over memory, each summed per mass, then in fixed
/// chunks of masses, in order: the same numbers on any number of threads.
pub(crate) fn dots<const D: usize>(pairs: &[DotPair<D>]) -> Vec<f64> {
    let Some(&(first, _)) = pairs.first() else {
        return Vec::new();
    };
    let n = first.len();
    let part = |chunk: usize| -> Vec<f64> {
        let range = chunk * DOT_CHUNK..((chunk + 1) * DOT_CHUNK).min(n);
        pairs
            .iter()
            .map(|(a, b)| {
                a[range.clone()]
                    .iter()
                    .zip(&b[range.clone()])
                    .map(|(u, v)| {
                        let mut sum = u[0] * v[0];
                        for c in 1..D {
                            sum += u[c] * v[c];
                        }
                        sum
                    })
                    .sum()
            })
            .collect()
    };
    let chunks = n.div_ceil(DOT_CHUNK);
    let partial: Vec<Vec<f64>> = if n < PARALLEL_THRESHOLD {
        (0..chunks).map(part).collect()
    } else {
        (0..chunks).into_par_iter().map(part).collect()
    };
    (0..pairs.len())
        .map(|k| partial.iter().map(|p| p[k]).sum())
        .collect()
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;
    use crate::relax::hinges::HingeKernel;
    use crate::relax::{DESCENT_STALL, RelaxOptions, descent, rigid_distance, verlet};

    /// The solvers here are version 1's.
    fn model_of(text: &[u8]) -> Model {
        crate::relax::test_support::model(std::str::from_utf8(text).unwrap())
    }

    /// Verlet to ρ = 0.1, then the descent to ρ < 1e-6, as `auto` runs them on a wide flat
    /// fabric; also a run at the start (for a reference) and the time step.
    fn verlet_then_descent<'a>(
        model: &'a Model,
        kernel: &'a Kernel<'a>,
        hinges: &'a HingeKernel,
    ) -> (Run<'a>, Run<'a>, f64) {
        let options = RelaxOptions {
            tolerance: Some(1e-6),
            ..RelaxOptions::default()
        };
        let mut run = Run::new(model, kernel, hinges, &options, &model.positions);
        let dt = run.time_step(&options, &mut Vec::new()).unwrap();
        let start = run.clone();
        run.tolerance = 0.1;
        verlet::run(&mut run, dt, &mut |_| true);
        run.tolerance = 1e-6;
        let acceleration = descent::Acceleration::Anderson;
        let outcome = descent::run(&mut run, acceleration, Some(DESCENT_STALL), &mut |_| true);
        assert_eq!(outcome, descent::Outcome::Converged);
        (run, start, dt)
    }

    /// The polish of a model too large to factor (CG on the exact Hessian, preconditioned by
    /// the descent's Laplacian), run on a small one as `auto` runs it from 20 000 masses:
    /// Verlet to ρ = 0.1, the descent to the tolerance, then the polish, which must end within
    /// the displacement tolerance of the equilibrium that direct Newton converges to. Measured:
    /// the descent ends 3.5e-6 pitches from it, the polish 3.9e-8 (its estimate 3.5e-8).
    #[test]
    fn the_iterative_polish_ends_within_the_displacement_tolerance() {
        let model = model_of(include_bytes!("../../examples/tuck_mesh.knit"));
        let kernel = Kernel::new(&model);
        let hinges = HingeKernel::new(&model);
        let (mut run, _, _) = verlet_then_descent(&model, &kernel, &hinges);
        let descended = run.positions.clone();

        let mut reference = run.clone();
        reference.tolerance = 1e-11;
        reference.displacement_tolerance = 1e-10;
        super::run(&mut reference, None, &mut |_| true);
        assert!(reference.converged);
        let pitch = model.params.wale_pitch;
        let before = rigid_distance(&descended, &reference.positions, pitch);

        assert!(
            run.linear.laplacian.is_some(),
            "the descent keeps its factor"
        );
        let steps = run.steps;
        assert!(polish_iteratively(&mut run, &mut |_| true));
        assert!(run.converged && run.steps > steps);
        assert!(run.hessian_products > 0 && run.factorizations == 1);
        let (estimate, exact) = run.error_estimate.unwrap();
        assert!(exact);
        let after = rigid_distance(&run.positions, &reference.positions, pitch);
        assert!(estimate < 1e-6, "estimate {estimate}");
        assert!(after < 1e-6, "{after} pitches from the equilibrium");
        assert!(
            before > 10.0 * after,
            "the descent ended {before}, the polish {after} pitches away"
        );
    }

    /// The 32 × 32 "KTTK" pattern's descent from Verlet at ρ = 0.1 ends at a saddle (Verlet
    /// goes on to an equilibrium 5.7e-2 pitches away): the polish converges there, and the
    /// CG check must say what the factorization says. At the stable equilibrium Verlet reaches
    /// it must say stable.
    #[test]
    fn the_iterative_stability_check_finds_the_saddle_a_descent_ends_at() {
        let text = "wales 32\nyarn a\nyarn b\nrepeat 16 {\n  row a front \"K\" * 32\n  row b front \"KTTK\" * 8\n}\nrow a front \"K\" * 32\n";
        let model = model_of(text.as_bytes());
        let kernel = Kernel::new(&model);
        let hinges = HingeKernel::new(&model);
        let (mut run, mut verlet_run, dt) = verlet_then_descent(&model, &kernel, &hinges);
        assert!(polish_iteratively(&mut run, &mut |_| true));
        assert!(
            !is_stable_iteratively(&mut run),
            "the saddle passes as stable"
        );
        let products = run.hessian_products;
        assert!(!is_stable(&mut run), "the factorization disagrees");

        verlet_run.tolerance = 1e-10;
        verlet_run.max_steps = 3_000_000;
        verlet::run(&mut verlet_run, dt, &mut |_| true);
        assert!(verlet_run.converged);
        let pitch = model.params.wale_pitch;
        let apart = rigid_distance(&run.positions, &verlet_run.positions, pitch);
        assert!(
            apart > 1e-2,
            "the saddle is {apart} pitches from Verlet's equilibrium"
        );
        run.positions = verlet_run.positions.clone();
        run.evaluate();
        assert!(is_stable_iteratively(&mut run));
        assert_eq!(run.hessian_products, products + STABILITY_ITERATIONS as u64);
    }
}
