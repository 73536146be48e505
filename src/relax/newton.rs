//! Newton's method on the clamped (positive semi-definite) spring Hessian with
//! Levenberg–Marquardt damping, each step solved by block-Jacobi preconditioned conjugate
//! gradients, matrix-free. It converges quadratically near an equilibrium, which is what
//! bounds the displacement error instead of only the residual.

use super::direct::{DirectSolver, MAX_DIRECT_MASSES};
use super::{PARALLEL_THRESHOLD, Progress, Run, Solver};
use rayon::prelude::*;

/// How a Newton step's linear system is solved: sparse Cholesky while the model is small
/// enough to factor, block-Jacobi CG above that.
pub(crate) enum Linear {
    Direct(Box<DirectSolver>),
    Iterative,
}

impl Linear {
    pub fn for_run(run: &Run) -> Linear {
        if run.positions.len() <= MAX_DIRECT_MASSES {
            if let Some(direct) = DirectSolver::new(run.kernel, &run.positions) {
                return Linear::Direct(Box::new(direct));
            }
        }
        Linear::Iterative
    }
}

/// Most CG iterations for one Newton step.
const MAX_CG: usize = 500;
/// Newton iterations without an accepted step before giving up.
const MAX_REJECTS: u32 = 30;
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
        let unit = run.kernel.residual(1.0).recip() / run.wale_pitch; // k_y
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

    /// Shortens `step` (a solution of (H + μI)·δ = F for forces `forces`) to the radius; returns
    /// its largest move in pitches and the energy decrease the quadratic model predicts.
    pub fn clamp(&self, step: &mut [[f64; 3]], forces: &[[f64; 3]], wale_pitch: f64) -> (f64, f64) {
        let largest = step.iter().map(|d| norm(*d)).fold(0.0, f64::max) / wale_pitch;
        let along: f64 = step
            .iter()
            .zip(forces)
            .map(|(d, f)| d[0] * f[0] + d[1] * f[1] + d[2] * f[2])
            .sum();
        let scale = if largest > self.radius {
            self.radius / largest
        } else {
            1.0
        };
        if scale < 1.0 {
            step.iter_mut().flatten().for_each(|c| *c *= scale);
        }
        // m(sδ) = s·Fᵀδ − ½·s²·δᵀ(H + μI)δ, and δᵀ(H + μI)δ = Fᵀδ for the full step.
        (largest * scale, (scale - 0.5 * scale * scale) * along)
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
/// than the displacement tolerance. With `exact_only` it gives up at the first state where the
/// exact Hessian is not positive definite: there it is not in the region of quadratic
/// convergence (what a speculative handover of `auto` needs to know cheaply).
pub(crate) fn run(run: &mut Run, exact_only: bool, progress: &mut dyn FnMut(&Progress) -> bool) {
    let mut energy = run.kernel.energy(&run.positions);
    let mut trust = TrustRegion::new(run);
    let mut linear = Linear::for_run(run);
    // Reuse the last factor while Newton converges fast (a chord step: one solve instead of
    // a factorization); a chord step that does not halve the residual is taken back.
    let mut reuse = false;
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
        let mut step = match (&mut linear, reuse) {
            (Linear::Direct(direct), true) => {
                let mut step = run.forces.clone();
                direct.solve(&mut step);
                step
            }
            _ => match solve(run, &mut linear, &trust, forcing, exact_only) {
                Some(step) => step,
                None => return,
            },
        };
        let (largest, predicted) = trust.clamp(&mut step, &run.forces, run.wale_pitch);
        let trial: Vec<[f64; 3]> = run
            .positions
            .iter()
            .zip(&step)
            .map(|(x, d)| [x[0] + d[0], x[1] + d[1], x[2] + d[2]])
            .collect();
        let trial_energy = run.kernel.energy(&trial);
        run.steps += 1;
        if trial_energy.is_finite() && trial_energy <= energy + 1e-14 * energy.abs().max(1.0) {
            let kept = std::mem::replace(&mut run.positions, trial);
            run.evaluate();
            if reuse && run.residual() > 0.5 * residual {
                run.positions = kept;
                run.evaluate();
                reuse = false;
                continue;
            }
            trust.accept(energy - trial_energy, predicted, largest);
            energy = trial_energy;
            reuse = matches!(linear, Linear::Direct(_)) && run.residual() < 0.25 * residual;
            if run.residual() < run.tolerance && largest < run.displacement_tolerance {
                run.converged = true;
                run.error_estimate = Some(largest);
                return;
            }
        } else if reuse {
            reuse = false;
        } else {
            trust.reject();
        }
    }
}

/// One Newton step from the current state, with little damping: its length estimates how far
/// the state is from the equilibrium it is in, in wale pitches.
pub(crate) fn error_estimate(run: &mut Run) -> f64 {
    let unit = run.kernel.residual(1.0).recip();
    let mut linear = Linear::for_run(run);
    let trust = TrustRegion {
        mu: 1e-9 * unit / run.wale_pitch,
        ..TrustRegion::new(run)
    };
    let step = solve(run, &mut linear, &trust, 1e-8, false).unwrap_or_default();
    step.iter()
        .map(|d| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
        .fold(0.0, f64::max)
        / run.wale_pitch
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
                direct.solve(&mut step);
                return Some(step);
            }
        }
    }
    Some(solve_iteratively(run, trust.mu, forcing))
}

/// Solves (H + μI)·δ = F by preconditioned CG to a relative residual `forcing`.
fn solve_iteratively(run: &mut Run, mu: f64, forcing: f64) -> Vec<[f64; 3]> {
    let n = run.positions.len();
    let blocks = run.kernel.block_jacobi(&run.positions, mu);
    let precondition = |r: &[[f64; 3]], z: &mut [[f64; 3]]| {
        for ((z, r), b) in z.iter_mut().zip(r).zip(&blocks) {
            for c in 0..3 {
                z[c] = b[c][0] * r[0] + b[c][1] * r[1] + b[c][2] * r[2];
            }
        }
    };
    let mut x = vec![[0.0; 3]; n];
    let mut r = run.forces.clone();
    let mut z = vec![[0.0; 3]; n];
    precondition(&r, &mut z);
    let mut p = z.clone();
    let mut ap = vec![[0.0; 3]; n];
    let mut rz = dot(&r, &z);
    let target = forcing * dot(&r, &r).sqrt();
    for _ in 0..MAX_CG.min(3 * n + 10) {
        run.kernel.hessian_times(&run.positions, &p, &mut ap);
        run.hessian_products += 1;
        for (a, q) in ap.iter_mut().zip(&p) {
            for c in 0..3 {
                a[c] += mu * q[c];
            }
        }
        let curvature = dot(&p, &ap);
        if curvature.is_nan() || curvature <= 0.0 {
            break;
        }
        let alpha = rz / curvature;
        for i in 0..n {
            for c in 0..3 {
                x[i][c] += alpha * p[i][c];
                r[i][c] -= alpha * ap[i][c];
            }
        }
        if dot(&r, &r).sqrt() <= target {
            break;
        }
        precondition(&r, &mut z);
        let rz_next = dot(&r, &z);
        let beta = rz_next / rz;
        rz = rz_next;
        for (q, zz) in p.iter_mut().zip(&z) {
            for c in 0..3 {
                q[c] = zz[c] + beta * q[c];
            }
        }
    }
    x
}

/// A dot product summed in fixed chunks, so it is the same on any number of threads.
fn dot(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    const CHUNK: usize = 4096;
    let part = |(x, y): (&[[f64; 3]], &[[f64; 3]])| -> f64 {
        x.iter()
            .zip(y)
            .map(|(u, v)| u[0] * v[0] + u[1] * v[1] + u[2] * v[2])
            .sum()
    };
    if a.len() < PARALLEL_THRESHOLD {
        return a.chunks(CHUNK).zip(b.chunks(CHUNK)).map(part).sum();
    }
    let partial: Vec<f64> = a
        .par_chunks(CHUNK)
        .zip(b.par_chunks(CHUNK))
        .map(part)
        .collect();
    partial.iter().sum()
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}
