//! Local–global descent, accelerated by Anderson mixing: the `anderson` solver, and `auto`'s
//! route above the direct solver's size limit.
//!
//! The local–global step of Liu et al. ("Fast simulation of mass-spring systems", 2013) for the
//! energy Σ ½·k·(|x_j − x_i| − L)²: fix every spring's direction, give it its rest length, and
//! solve for the positions that fit those springs best. That solve is the spring Laplacian
//! L = Σ k·(e_i − e_j)(e_i − e_j)ᵀ, which does not depend on the positions, and the step works
//! out as x ← x + L⁻¹·F(x): one sparse Cholesky factorization of an n × n matrix (a ninth of a
//! 3n × 3n Hessian's) serves the whole run, and every step lowers the energy. The Laplacian
//! carries the stiff yarn, so the step moves a wide fabric's unfinished contraction in one go,
//! where Verlet needs thousands of steps. Anderson acceleration (Walker & Ni 2011; Peng et al.
//! 2018 for this use) mixes the last few steps, and a mixed step that would raise the energy
//! is replaced by the plain one, so the energy still never rises.

use std::collections::VecDeque;

use super::direct::{Laplacian, is_flat};
use super::dots::{DotPair, dots};
use super::kernel::for_each_mass;
use super::{DescentParams, Kernel, Progress, Run, Solver, no_higher};

/// Steps between progress reports.
const REPORT_EVERY: u64 = 16;

/// Plain positions g = x + f and the step f of one iteration, or their differences between
/// two iterations, in the first `D` coordinates.
type Pair<const D: usize> = (Vec<[f64; D]>, Vec<[f64; D]>);

/// How a descent ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Outcome {
    /// ρ below the run's tolerance.
    Converged,
    /// Out of steps, stalled, or stopped by
    /// the caller: the state is where it stopped.
    Stopped,
    /// The Laplacian could not be factored, or a plain step raised the energy (which the
    /// local–global step cannot do, so the model is outside what it assumes).
    Failed,
}

/// Local–global descent from the run's state until ρ < tolerance, or until
/// `params.stall` steps in a row have not brought the residual below
/// `params.progress_fraction` of the least yet seen: Anderson
/// mixing creeps where the fabric buckles slowly (the Laplacian knows nothing of a spring's
/// lack of transverse stiffness).
pub(crate) fn run<const P: usize>(
    run: &mut Run<'_, P>,
    params: &DescentParams,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Outcome {
    run.ran.push(Solver::Anderson);
    let Some(mut laplacian) = spring_laplacian(run.kernel, run.wale_pitch, params) else {
        run.factorizations += 1;
        return Outcome::Failed;
    };
    run.factorizations += 1;
    // A flat fabric's forces lie in its plane: its z coordinates never move.
    if is_flat(&run.positions) {
        descend_in::<P, 2>(run, &mut laplacian, params, progress)
    } else {
        descend_in::<P, P>(run, &mut laplacian, params, progress)
    }
}

/// The factored spring Laplacian of the descent (in f32 above
/// `DescentParams::narrow_laplacian_above_masses`); it
/// depends on the springs only, not on the positions.
fn spring_laplacian(kernel: &Kernel, wale_pitch: f64, params: &DescentParams) -> Option<Laplacian> {
    let unit = kernel.k_yarn(wale_pitch);
    let narrow = kernel.masses() > params.narrow_laplacian_above_masses;
    Laplacian::new(kernel, params.laplacian_shift * unit, narrow)
}

/// The descent on the first `D` coordinates. Outside the Laplacian's solve a step is passes
/// over memory (forces, energy, the mixing's dot products and combinations: at 10⁶ masses
/// 0.24 s of a 0.53 s step before they were fused), so the mixing's are fused into one pass
/// each and its vectors are reused from step to step.
fn descend_in<const P: usize, const D: usize>(
    run: &mut Run<'_, P>,
    laplacian: &mut Laplacian,
    params: &DescentParams,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Outcome {
    let n = run.positions.len();
    let mut energy = run.energy(&run.positions);
    let mut mixer = Mixer::<D>::new(params.history, params.gram_regularization);
    // The plain step f = L⁻¹·F and positions g = x + f of this iteration and the last.
    let mut step = vec![[0.0; D]; n];
    let mut plain = vec![[0.0; D]; n];
    let mut last: Option<Pair<D>> = None;
    let mut trial = run.positions.clone();
    let (mut least, mut least_at) = (run.residual(), run.steps);
    loop {
        let residual = run.residual();
        if !residual.is_finite() {
            run.fail("a force became non-finite");
            return Outcome::Failed;
        }
        if residual < params.progress_fraction * least {
            (least, least_at) = (residual, run.steps);
        }
        if run.steps - least_at >= params.stall {
            return Outcome::Stopped;
        }
        if residual < run.tolerance {
            run.converged = true;
            return Outcome::Converged;
        }
        if run.steps >= run.max_steps {
            return Outcome::Stopped;
        }
        if run.steps.is_multiple_of(REPORT_EVERY) && !run.tell_progress(Solver::Anderson, progress)
        {
            return Outcome::Stopped;
        }
        laplacian.solve_into(&run.forces, &mut step);
        for ((g, x), f) in plain.iter_mut().zip(&run.positions).zip(&step) {
            for c in 0..D {
                g[c] = x[c] + f[c];
            }
        }
        let spare = last
            .take()
            .and_then(|(last_plain, last_step)| mixer.push(&plain, &step, last_plain, last_step));
        // The forces are taken at each trial state with its energy, in the same passes: an
        // accepted state then has its forces already (a refused mix costs one evaluation).
        let mixed = mixer.mix(&plain, &run.positions, &mut trial) && {
            let mixed_energy = run.evaluate_trial(&trial);
            if no_higher(mixed_energy, energy) {
                energy = mixed_energy;
                true
            } else {
                mixer.clear();
                false
            }
        };
        if !mixed {
            place(&plain, &run.positions, &mut trial);
            let plain_energy = run.evaluate_trial(&trial);
            if !(plain_energy.is_finite() && no_higher(plain_energy, energy)) {
                run.evaluate();
                return Outcome::Failed;
            }
            energy = plain_energy;
        }
        std::mem::swap(&mut run.positions, &mut trial);
        last = Some((plain, step));
        (plain, step) = spare.unwrap_or_else(|| (vec![[0.0; D]; n], vec![[0.0; D]; n]));
        run.steps += 1;
    }
}

/// Positions with their first `D` coordinates from `first`, the rest from `positions`.
fn place<const D: usize, const P: usize>(
    first: &[[f64; D]],
    positions: &[[f64; P]],
    out: &mut [[f64; P]],
) {
    for ((o, g), x) in out.iter_mut().zip(first).zip(positions) {
        *o = *x;
        o[..D].copy_from_slice(g);
    }
}

/// The last few differences of plain positions g and steps f between iterations, and the
/// Gram matrix of the step differences, kept up to date one row per iteration.
struct Mixer<const D: usize> {
    /// How many (Δg, Δf) it keeps.
    capacity: usize,
    /// `DescentParams::gram_regularization`.
    regularization: f64,
    /// (Δg, Δf), oldest first.
    history: VecDeque<Pair<D>>,
    /// ΔfₐᵀΔf_b, in the order of `history`.
    gram: VecDeque<VecDeque<f64>>,
    /// Δfₐᵀf for the step f of this iteration, in the order of `history`.
    right: Vec<f64>,
}

impl<const D: usize> Mixer<D> {
    fn new(capacity: usize, regularization: f64) -> Mixer<D> {
        Mixer {
            capacity,
            regularization,
            history: VecDeque::new(),
            gram: VecDeque::new(),
            right: Vec::new(),
        }
    }

    fn clear(&mut self) {
        self.history.clear();
        self.gram.clear();
    }

    /// Adds the differences of this iteration's `plain` and `step` from the last one's, which
    /// it overwrites to hold them; also takes every Δfₐᵀf. Returns the pair it forgot, if
    /// any, for reuse.
    fn push(
        &mut self,
        plain: &[[f64; D]],
        step: &[[f64; D]],
        mut last_plain: Vec<[f64; D]>,
        mut last_step: Vec<[f64; D]>,
    ) -> Option<Pair<D>> {
        let mut forgotten = None;
        if self.history.len() >= self.capacity {
            forgotten = self.history.pop_front();
            self.gram.pop_front();
            for row in &mut self.gram {
                row.pop_front();
            }
        }
        for (d, g) in last_plain.iter_mut().zip(plain) {
            for c in 0..D {
                d[c] = g[c] - d[c];
            }
        }
        for (d, f) in last_step.iter_mut().zip(step) {
            for c in 0..D {
                d[c] = f[c] - d[c];
            }
        }
        self.history.push_back((last_plain, last_step));
        // One pass: every Δf against the new Δf (the Gram matrix's new row) and against f.
        let m = self.history.len();
        let mut pairs: Vec<DotPair<D>> = Vec::with_capacity(2 * m);
        let newest = &self.history[m - 1].1;
        for (_, f) in &self.history {
            pairs.push((f, newest));
        }
        for (_, f) in &self.history {
            pairs.push((f, step));
        }
        let dots = dots(&pairs);
        let (row, right) = dots.split_at(m);
        for (existing, &value) in self.gram.iter_mut().zip(row) {
            existing.push_back(value);
        }
        self.gram.push_back(row.iter().copied().collect());
        self.right.clear();
        self.right.extend_from_slice(right);
        forgotten
    }

    /// The Anderson mix of the plain step g = x + f into `out` (the other coordinates from
    /// `positions`): g − ΔG·γ with γ minimizing |f − ΔF·γ| (from the dots `push` took);
    /// false without history or when the small least-squares system is singular.
    fn mix<const P: usize>(
        &mut self,
        plain: &[[f64; D]],
        positions: &[[f64; P]],
        out: &mut [[f64; P]],
    ) -> bool {
        let m = self.history.len();
        if m == 0 {
            return false;
        }
        // `push` took this step's dots with every Δf.
        debug_assert_eq!(self.right.len(), m);
        let largest = (0..m).map(|a| self.gram[a][a]).fold(0.0, f64::max);
        let gram = nalgebra::DMatrix::from_fn(m, m, |a, b| {
            self.gram[a][b]
                + if a == b {
                    self.regularization * largest
                } else {
                    0.0
                }
        });
        let right = nalgebra::DVector::from_fn(m, |a, _| self.right[a]);
        self.right.clear();
        let Some(cholesky) = gram.cholesky() else {
            return false;
        };
        let gamma = cholesky.solve(&right);
        if gamma.iter().any(|g| !g.is_finite()) {
            return false;
        }
        for_each_mass(out, |i, o| {
            let mut x = plain[i];
            for ((plain_difference, _), g) in self.history.iter().zip(gamma.iter()) {
                for c in 0..D {
                    x[c] -= g * plain_difference[i][c];
                }
            }
            *o = positions[i];
            o[..D].copy_from_slice(&x);
        });
        true
    }
}

#[cfg(test)]
mod tests {
    use crate::relax::test_support::model;
    use crate::relax::{DescentParams, RelaxOptions, Solver, relax};

    fn descend(model: &crate::model::Model, steps: u64) -> crate::relax::Relaxed {
        let options = RelaxOptions {
            solver: Solver::Anderson,
            max_steps: Some(steps),
            estimate_error: false,
            ..RelaxOptions::default()
        };
        relax(model, &options)
    }

    /// Energies of one path cut after 0, 1, 2, … steps: none above the one before (within
    /// rounding), and the last below half the first.
    fn never_rises_and_halves(energies: &[f64]) {
        for (step, pair) in energies.windows(2).enumerate() {
            assert!(
                pair[1] <= pair[0] * (1.0 + 1e-14),
                "step {step}: {} to {}",
                pair[0],
                pair[1]
            );
        }
        assert!(energies[energies.len() - 1] < 0.5 * energies[0]);
    }

    #[test]
    fn no_step_raises_the_energy() {
        // The run is deterministic, so runs cut after 0, 1, 2, … steps retrace one path.
        let model = model(include_str!("../../examples/tuck_mesh.knit"));
        let energies: Vec<f64> = (0..40)
            .map(|steps| descend(&model, steps).stats.energy)
            .collect();
        never_rises_and_halves(&energies);
    }

    #[test]
    fn it_converges_on_a_flat_fabric_in_fewer_steps_than_verlet() {
        let model = model(include_str!("../../examples/tuck_mesh.knit"));
        let descended = descend(&model, 100_000);
        assert!(descended.stats.converged, "{:?}", descended.stats);
        let verlet = relax(
            &model,
            &RelaxOptions {
                solver: Solver::Verlet,
                estimate_error: false,
                ..RelaxOptions::default()
            },
        );
        assert!(
            descended.stats.steps * 5 < verlet.stats.steps,
            "{} steps against Verlet's {}",
            descended.stats.steps,
            verlet.stats.steps
        );
    }

    #[test]
    fn a_stalled_descent_is_finished_by_verlet() {
        // A double-bed fabric: the Laplacian knows nothing of its folds and the descent
        // creeps; the run must still converge, by Verlet.
        let model = model(include_str!("../../examples/tiny_cable.knit"));
        let relaxed = descend(&model, 100_000);
        assert!(relaxed.stats.converged, "{:?}", relaxed.stats);
        assert!(relaxed.stats.steps > DescentParams::default().history as u64);
    }
}
