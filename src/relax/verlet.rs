//! Time-stepping solvers: the paper's damped position Verlet, and FIRE.

use super::kernel::for_each_mass;
use super::{FireParams, Progress, Run, Solver, VerletParams};

/// Steps between progress reports and energy checks.
const REPORT_EVERY: u64 = 128;

/// Damped position Verlet (MODEL.md §4):
/// x_{t+1} = x_t + (1 − c·Δt/m)·(x_t − x_{t−1}) + (F/m)·Δt², from rest.
pub(crate) fn run<const D: usize>(
    run: &mut Run<'_, D>,
    dt: f64,
    params: &VerletParams,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    run.ran.push(Solver::Verlet);
    let n = run.positions.len();
    let mut previous = run.positions.clone();
    let previous = &mut previous;
    let keep = 1.0 - run.damping * dt / run.mass;
    let push = dt * dt / run.mass;
    let start_energy = run.energy(&run.positions);
    // The next positions: from the run's forces for the first step, then from the pass that
    // computes each step's forces.
    let mut next = vec![[0.0; D]; n];
    let step = |x: &[f64; D], p: &[f64; D], f: &[f64; D], out: &mut [f64; D]| {
        for c in 0..D {
            out[c] = x[c] + keep * (x[c] - p[c]) + push * f[c];
        }
    };
    let (positions, before, forces) = (&run.positions, &previous[..], &run.forces);
    for_each_mass(&mut next, |i, out| {
        step(&positions[i], &before[i], &forces[i], out)
    });
    loop {
        if must_stop(run, previous) {
            return;
        }
        if run.steps.is_multiple_of(REPORT_EVERY) && run.steps > 0 {
            let energy = run.energy(&run.positions);
            if !energy.is_finite() || energy > params.energy_growth * (start_energy + 1.0) {
                run.fail(format!(
                    "the energy grew from {start_energy:.3e} to {energy:.3e}"
                ));
                run.positions.clone_from(previous);
                run.evaluate();
                return;
            }
            if !run.tell_progress(Solver::Verlet, progress) {
                return;
            }
        }
        // previous ← current ← next
        std::mem::swap(previous, &mut run.positions);
        std::mem::swap(&mut run.positions, &mut next);
        run.steps += 1;
        let before = &previous[..];
        run.evaluate_then(&mut next, |i, x, f, out| step(x, &before[i], f, out));
    }
}

/// The checks before every time step: a non-finite force stops the run as diverged and puts
/// back `last_finite`; the residual criterion and the step budget stop it too.
fn must_stop<const D: usize>(run: &mut Run<'_, D>, last_finite: &[[f64; D]]) -> bool {
    let residual = run.residual();
    if !residual.is_finite() {
        run.fail("a force became non-finite");
        run.positions.copy_from_slice(last_finite);
        run.evaluate();
        return true;
    }
    if residual < run.tolerance {
        run.converged = true;
        return true;
    }
    run.steps >= run.max_steps
}

/// FIRE (fast inertial relaxation engine, Bitzek et al. 2006, with the 2020 "FIRE 2.0"
/// half-step correction): dynamics whose velocity is steered along the force and reset when it
/// points uphill, with an adaptive time step (`FireParams`).
pub(crate) fn fire<const D: usize>(
    run: &mut Run<'_, D>,
    dt: f64,
    params: &FireParams,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    run.ran.push(Solver::Fire);
    let n = run.positions.len();
    let mut velocity = vec![[0.0f64; D]; n];
    let (dt_max, dt_min) = (params.dt_max * dt, params.dt_min * dt);
    let mut step_dt = dt;
    let mut alpha = params.alpha_start;
    let mut downhill = 0u32;
    let mut last_finite = run.positions.clone();
    loop {
        if must_stop(run, &last_finite) {
            return;
        }
        if run.steps.is_multiple_of(REPORT_EVERY) && run.steps > 0 {
            last_finite.clone_from(&run.positions);
            if !run.tell_progress(Solver::Fire, progress) {
                return;
            }
        }
        let power: f64 = run
            .forces
            .iter()
            .zip(&velocity)
            .map(|(f, v)| (0..D).map(|c| f[c] * v[c]).sum::<f64>())
            .sum();
        if power > 0.0 {
            downhill += 1;
            if downhill > params.downhill_steps {
                step_dt = (step_dt * params.dt_growth).min(dt_max);
                alpha *= params.alpha_decay;
            }
        } else {
            downhill = 0;
            step_dt = (step_dt * params.dt_cut).max(dt_min);
            alpha = params.alpha_start;
            for (x, v) in run.positions.iter_mut().zip(velocity.iter_mut()) {
                for c in 0..D {
                    // FIRE 2.0's correction: back half a step from where it went uphill.
                    x[c] -= 0.5 * step_dt * v[c];
                    v[c] = 0.0;
                }
            }
        }
        let norm = |s: &[[f64; D]]| s.iter().flatten().map(|c| c * c).sum::<f64>().sqrt();
        for (v, f) in velocity.iter_mut().zip(&run.forces) {
            for c in 0..D {
                v[c] += step_dt * f[c] / run.mass;
            }
        }
        if power > 0.0 {
            let (v_norm, f_norm) = (norm(&velocity), norm(&run.forces));
            if f_norm > 0.0 {
                for (v, f) in velocity.iter_mut().zip(&run.forces) {
                    for c in 0..D {
                        v[c] = (1.0 - alpha) * v[c] + alpha * v_norm * f[c] / f_norm;
                    }
                }
            }
        }
        for (x, v) in run.positions.iter_mut().zip(&velocity) {
            for c in 0..D {
                x[c] += step_dt * v[c];
            }
        }
        run.steps += 1;
        run.evaluate();
    }
}
