//! Newton's method on the exact Hessian of the version 2 energy (springs and hinges), from the
//! run's state (the initial one, or where `auto`'s descent stopped): each step solves
//! (H + μ·I)·δ = F by sparse Cholesky and is shortened by a backtracking line search on the energy.
//! μ starts at a floor that only pins the rigid motions (H is singular along them) and is raised
//! tenfold while H + μ·I is not positive definite, so every step goes downhill; it falls back
//! towards the floor after every full step. Version 2 has one equilibrium, so the shortest route to
//! it is the right one, and near it the steps converge quadratically, which bounds the displacement
//! error. After a full step the factor is kept: the next step solves the new state's system by
//! conjugate gradients preconditioned with it, because near the equilibrium the Hessian barely
//! changes between steps, a few triangular solves cost less than a factorization, and the
//! factorization is what a step costs. When that does not converge in a few iterations (or meets
//! negative curvature) the Hessian is factored anew.

use super::direct::is_flat;
use super::hessian::ExactHessian;
use super::{NewtonParams, Progress, Run, Solver, moved, no_higher};

/// What one run of exact Newton ended with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Outcome {
    Converged,
    /// Stopped by the caller, the step budget or a failure.
    Stopped,
    /// No step lowered the energy, or the shift grew past its ceiling.
    Stalled,
}

/// The number of coordinates the Hessian has per mass.
fn dims<const P: usize>(run: &Run<'_, P>) -> usize {
    // A flat fabric's forces lie in its plane, so its z never moves either (version 1's
    // single-bed fabrics); factoring z there would only add directions without stiffness.
    if run.planar || is_flat(&run.positions) {
        2
    } else {
        3
    }
}

/// Largest |step_i| in wale pitches.
fn largest<const P: usize>(step: &[[f64; P]], wale_pitch: f64) -> f64 {
    step.iter()
        .map(|s| s.iter().map(|c| c * c).sum::<f64>().sqrt())
        .fold(0.0, f64::max)
        / wale_pitch
}

/// Factors H + μ·I at the run's state, raising μ from `shift` until it is positive definite;
/// the μ that worked, or None past the ceiling.
fn factor<const P: usize>(
    run: &mut Run<'_, P>,
    hessian: &mut ExactHessian,
    shift: f64,
    params: &NewtonParams,
) -> Option<f64> {
    let unit = run.kernel.k_yarn(run.wale_pitch);
    let mut shift = shift;
    loop {
        hessian.assemble(run.model, run.hinges, &run.positions, shift);
        run.factorizations += 1;
        if hessian.factor() {
            return Some(shift);
        }
        shift = (shift * params.shift_growth).max(params.first_raised_shift * unit);
        if shift > params.shift_ceiling * unit {
            return None;
        }
    }
}

/// The Newton step at the run's state, H·δ = F with H assembled there at the `floor` shift,
/// by conjugate gradients preconditioned with the factor held from an earlier state; None
/// when it meets a direction without positive curvature or has not reduced the residual to
/// `preconditioned_tolerance` of |F| in `preconditioned_iterations` (the matrix is then
/// factored anew). The sums run in a fixed order, so the step is the same on any thread count.
fn preconditioned_step<const P: usize>(
    run: &mut Run<'_, P>,
    hessian: &mut ExactHessian,
    floor: f64,
    params: &NewtonParams,
) -> Option<Vec<[f64; P]>> {
    let d = hessian.dims();
    hessian.assemble(run.model, run.hinges, &run.positions, floor);
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let mut residual: Vec<f64> = run
        .forces
        .iter()
        .flat_map(|f| f[..d].iter().copied())
        .collect();
    let goal = params.preconditioned_tolerance * dot(&residual, &residual).sqrt();
    let mut step = vec![0.0; residual.len()];
    let mut direction = residual.clone();
    hessian.solve_flat(&mut direction);
    let mut along = dot(&residual, &direction);
    let mut product = vec![0.0; residual.len()];
    for _ in 0..params.preconditioned_iterations {
        hessian.multiply(&direction, &mut product);
        let curvature = dot(&direction, &product);
        if !(curvature > 0.0 && along.is_finite()) {
            return None;
        }
        let alpha = along / curvature;
        for ((s, r), (p, q)) in step
            .iter_mut()
            .zip(residual.iter_mut())
            .zip(direction.iter().zip(&product))
        {
            *s += alpha * p;
            *r -= alpha * q;
        }
        if dot(&residual, &residual).sqrt() <= goal {
            return Some(hessian.per_mass(&step));
        }
        let mut preconditioned = residual.clone();
        hessian.solve_flat(&mut preconditioned);
        let next = dot(&residual, &preconditioned);
        let beta = next / along;
        along = next;
        for (p, z) in direction.iter_mut().zip(&preconditioned) {
            *p = z + beta * *p;
        }
    }
    None
}

/// Runs Newton from the run's state until ρ is below the tolerance and the last step
/// moved no mass more than the displacement tolerance (an exact step wherever the Hessian is
/// positive definite there); a stall is recorded on the run, for its diagnostics.
pub(crate) fn run<const P: usize>(
    run: &mut Run<'_, P>,
    params: &NewtonParams,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Outcome {
    run.ran.push(Solver::Newton);
    let outcome = iterate(run, params, progress);
    run.newton_stalled |= outcome == Outcome::Stalled;
    outcome
}

/// Newton's iterations (`run`).
fn iterate<const P: usize>(
    run: &mut Run<'_, P>,
    params: &NewtonParams,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Outcome {
    let Some(mut hessian) = ExactHessian::new(run.model, run.hinges, dims(run)) else {
        return Outcome::Stalled;
    };
    let unit = run.kernel.k_yarn(run.wale_pitch);
    let floor = params.shift_floor * unit;
    let mut shift = floor;
    let mut energy = run.energy(&run.positions);
    // True after a full step: the factor held may precondition the next step's solve.
    let mut held = false;
    loop {
        if !run.tell_progress(Solver::Newton, progress) || run.failure.is_some() {
            return Outcome::Stopped;
        }
        let preconditioned = std::mem::take(&mut held)
            .then(|| preconditioned_step(run, &mut hessian, floor, params))
            .flatten();
        let (mut step, length, used) = match preconditioned {
            Some(step) => {
                let length = largest(&step, run.wale_pitch);
                (step, length, floor)
            }
            None => {
                let Some(used) = factor(run, &mut hessian, shift, params) else {
                    return Outcome::Stalled;
                };
                let step = hessian.solve(&run.forces);
                let length = largest(&step, run.wale_pitch);
                (step, length, used)
            }
        };
        let exact = used <= floor;
        // Where the Hessian is not positive definite at the floor (version 1's nearly flat
        // valleys) the shifted step is shorter than the true distance: the run stops all the
        // same, and says so through the estimate's flag.
        if run.residual() < run.tolerance && length < run.displacement_tolerance {
            run.error_estimate = Some((length, exact));
            run.converged = true;
            return Outcome::Converged;
        }
        if run.steps >= run.max_steps {
            return Outcome::Stopped;
        }
        // A step that moves a spring's ends far relative to each other is shortened before
        // the line search: far from the equilibrium the quadratic model says little about
        // where a loop ends, and a long step could carry it through its neighbour. Moves of
        // the whole fabric (a wide fabric's contraction) are not limited.
        let limit = params.longest_step;
        let strain = run.kernel.largest_relative_move(&step) / run.wale_pitch;
        if strain > limit {
            let scale = limit / strain;
            step.iter_mut().flatten().for_each(|v| *v *= scale);
        }
        let slope: f64 = run
            .forces
            .iter()
            .zip(&step)
            .map(|(f, s)| f.iter().zip(s).map(|(f, s)| f * s).sum::<f64>())
            .sum();
        let mut t = 1.0;
        let accepted = loop {
            let trial: Vec<[f64; P]> = if t == 1.0 {
                moved(&run.positions, &step)
            } else {
                let scaled: Vec<[f64; P]> = step.iter().map(|s| s.map(|v| v * t)).collect();
                moved(&run.positions, &scaled)
            };
            // The forces at the trial state come with its energy, in the same passes.
            let trial_energy = run.evaluate_trial(&trial);
            let sufficient = trial_energy <= energy - params.armijo * t * slope;
            // Within an energy's rounding of the minimum a full step decides by the forces.
            if sufficient || (t == 1.0 && no_higher(trial_energy, energy)) {
                break Some((trial, trial_energy));
            }
            t *= params.backtracking;
            if t < params.smallest_fraction {
                break None;
            }
        };
        let Some((trial, trial_energy)) = accepted else {
            run.evaluate();
            if shift < params.shift_ceiling * unit {
                shift = (used * params.shift_growth).max(params.first_raised_shift * unit);
                continue;
            }
            return Outcome::Stalled;
        };
        run.positions = trial;
        run.steps += 1;
        energy = trial_energy;
        let full = t == 1.0 && strain <= limit;
        held = full;
        shift = if full {
            (used / params.shift_growth).max(floor)
        } else {
            used
        };
    }
}

/// The displacement error estimate at the run's state: the largest move of one Newton step
/// on the exact Hessian (pitches), and whether that Hessian was positive definite there.
pub(crate) fn estimate<const P: usize>(run: &mut Run<'_, P>, params: &NewtonParams) -> (f64, bool) {
    let Some(mut hessian) = ExactHessian::new(run.model, run.hinges, dims(run)) else {
        return (f64::NAN, false);
    };
    let floor = params.shift_floor * run.kernel.k_yarn(run.wale_pitch);
    match factor(run, &mut hessian, floor, params) {
        Some(used) => {
            let step = hessian.solve(&run.forces);
            (largest(&step, run.wale_pitch), used <= floor)
        }
        None => (f64::NAN, false),
    }
}
