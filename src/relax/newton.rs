//! Newton's method on the clamped (positive semi-definite) spring Hessian with
//! Levenberg–Marquardt damping, each step solved by block-Jacobi preconditioned conjugate
//! gradients, matrix-free. It converges quadratically near an equilibrium, which is what
//! bounds the displacement error instead of only the residual.

use super::{PARALLEL_THRESHOLD, Progress, Run, Solver};
use rayon::prelude::*;

/// Most CG iterations for one Newton step.
const MAX_CG: usize = 500;
/// Largest distance (in wale pitches) any mass moves in one Newton step.
const TRUST_RADIUS: f64 = 0.05;
/// Newton iterations without an accepted step before giving up.
const MAX_REJECTS: u32 = 30;

/// Newton–LM from the run's current state until ρ < ε and the last step moved no mass more
/// than the displacement tolerance.
pub(crate) fn run(run: &mut Run, progress: &mut dyn FnMut(&Progress) -> bool) {
    let unit = run.kernel.residual(1.0).recip(); // k_y·p
    let mut mu = 1e-3 * unit / run.wale_pitch;
    let mu_min = 1e-12 * unit / run.wale_pitch;
    let mut energy = run.kernel.energy(&run.positions);
    let mut rejects = 0;
    loop {
        let residual = run.residual();
        if !residual.is_finite() {
            run.fail("a force became non-finite");
            return;
        }
        if run.steps >= run.max_steps || rejects > MAX_REJECTS {
            return;
        }
        if !run.tell_progress(Solver::Newton, progress) {
            return;
        }
        let forcing = (residual.sqrt()).clamp(1e-10, 0.1);
        let mut step = solve(run, mu, forcing);
        let mut largest = step
            .iter()
            .map(|d| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
            .fold(0.0, f64::max)
            / run.wale_pitch;
        // A trust radius: along the soft valleys of a fabric without bending springs a full
        // Newton step can jump to another equilibrium; short steps follow the valley floor.
        if largest > TRUST_RADIUS {
            let scale = TRUST_RADIUS / largest;
            step.iter_mut().flatten().for_each(|c| *c *= scale);
            largest = TRUST_RADIUS;
        }
        let trial: Vec<[f64; 3]> = run
            .positions
            .iter()
            .zip(&step)
            .map(|(x, d)| [x[0] + d[0], x[1] + d[1], x[2] + d[2]])
            .collect();
        let trial_energy = run.kernel.energy(&trial);
        run.steps += 1;
        if trial_energy.is_finite() && trial_energy <= energy + 1e-14 * energy.abs().max(1.0) {
            run.positions = trial;
            energy = trial_energy;
            run.evaluate();
            mu = (mu / 4.0).max(mu_min);
            rejects = 0;
            if run.residual() < run.tolerance && largest < run.displacement_tolerance {
                run.converged = true;
                run.error_estimate = Some(largest);
                return;
            }
        } else {
            mu *= 8.0;
            rejects += 1;
        }
    }
}

/// One Newton step from the current state, with little damping: its length estimates how far
/// the state is from the equilibrium it is in, in wale pitches.
pub(crate) fn error_estimate(run: &mut Run) -> f64 {
    let unit = run.kernel.residual(1.0).recip();
    let step = solve(run, 1e-9 * unit / run.wale_pitch, 1e-8);
    step.iter()
        .map(|d| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
        .fold(0.0, f64::max)
        / run.wale_pitch
}

/// Solves (H + μI)·δ = F by preconditioned CG to a relative residual `forcing`.
fn solve(run: &mut Run, mu: f64, forcing: f64) -> Vec<[f64; 3]> {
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
