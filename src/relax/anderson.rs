//! Local–global descent with Anderson acceleration (`--solver anderson`, and `auto`'s middle
//! phase on flat fabrics).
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

use super::direct::{DirectSolver, is_flat};
use super::newton::dot;
use super::{Progress, Run, Solver, moved, no_higher};

/// Steps the Anderson mixing remembers. Measured on the generated 100 × 100 tuck pattern
/// (docs/performance.md): 6 takes it from ρ = 0.1 to 1e-6 in about a third of the steps that
/// plain local–global needs.
const HISTORY: usize = 6;
/// The Laplacian's shift, in units of k_y: a free fabric's Laplacian is singular (rigid
/// translations), and the forces have no net part, so the shift changes nothing else.
const LAPLACIAN_SHIFT: f64 = 1e-8;
/// Steps between progress reports.
const REPORT_EVERY: u64 = 16;

/// Plain positions g = x + f and the step f of one iteration, or their differences between
/// two iterations.
type Pair = (Vec<[f64; 3]>, Vec<[f64; 3]>);

/// How a descent ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Outcome {
    /// ρ below the run's tolerance.
    Converged,
    /// Out of steps, stalled, or stopped by the caller: the state is the best so far.
    Stopped,
    /// The Laplacian could not be factored, or a plain step raised the energy (which the
    /// local–global step cannot do, so the model is outside what it assumes).
    Failed,
}

/// Local–global descent with Anderson mixing from the run's state until ρ < tolerance. With
/// `stall = Some(n)` it stops when n steps in a row have not halved the least residual yet
/// seen: the descent creeps where the fabric buckles slowly (the Laplacian knows nothing of a
/// spring's lack of transverse stiffness), and `auto` is better off with Verlet there.
pub(crate) fn run(
    run: &mut Run,
    stall: Option<u64>,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Outcome {
    if !factor_laplacian(run) {
        return Outcome::Failed;
    }
    let mut laplacian = run.linear.laplacian.take().expect("factored just now");
    let outcome = descend(run, &mut laplacian, stall, progress);
    run.linear.laplacian = Some(laplacian);
    outcome
}

/// Factors the run's spring Laplacian unless it has it; false if it cannot be factored.
pub(crate) fn factor_laplacian(run: &mut Run) -> bool {
    if run.linear.laplacian.is_none() {
        let unit = run.kernel.residual(1.0).recip() / run.wale_pitch; // k_y
        run.factorizations += 1;
        run.linear.laplacian =
            DirectSolver::laplacian(run.kernel, LAPLACIAN_SHIFT * unit).map(Box::new);
    }
    run.linear.laplacian.is_some()
}

fn descend(
    run: &mut Run,
    laplacian: &mut DirectSolver,
    stall: Option<u64>,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Outcome {
    // A flat fabric's forces lie in its plane: its z coordinates never move.
    let coordinates = if is_flat(&run.positions) { 2 } else { 3 };
    let mut energy = run.kernel.energy(&run.positions);
    let mut mixer = Mixer::new();
    let mut last: Option<Pair> = None;
    let (mut least, mut least_at) = (run.residual(), run.steps);
    loop {
        let residual = run.residual();
        if !residual.is_finite() {
            run.fail("a force became non-finite");
            return Outcome::Failed;
        }
        if residual < 0.5 * least {
            (least, least_at) = (residual, run.steps);
        }
        if stall.is_some_and(|n| run.steps - least_at >= n) {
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
        // The plain step f = L⁻¹·F, to g = x + f.
        let mut step = run.forces.clone();
        laplacian.solve_coordinates(&mut step, coordinates);
        let plain = moved(&run.positions, &step);
        if let Some((last_plain, last_step)) = last.take() {
            mixer.push(
                difference(&plain, &last_plain),
                difference(&step, &last_step),
            );
        }
        let mixed = mixer.mix(&plain, &step).and_then(|mixed| {
            let mixed_energy = run.kernel.energy(&mixed);
            if no_higher(mixed_energy, energy) {
                Some((mixed, mixed_energy))
            } else {
                mixer.clear();
                None
            }
        });
        let (next, next_energy) = match mixed {
            Some(mixed) => mixed,
            None => {
                let plain_energy = run.kernel.energy(&plain);
                if !(plain_energy.is_finite() && no_higher(plain_energy, energy)) {
                    return Outcome::Failed;
                }
                (plain.clone(), plain_energy)
            }
        };
        last = Some((plain, step));
        run.positions = next;
        energy = next_energy;
        run.steps += 1;
        run.evaluate();
    }
}

/// The last few differences of plain positions g and steps f between iterations, and the
/// Gram matrix of the step differences, kept up to date one row per iteration.
struct Mixer {
    /// (Δg, Δf), oldest first.
    history: VecDeque<Pair>,
    /// ΔfₐᵀΔf_b, in the order of `history`.
    gram: VecDeque<VecDeque<f64>>,
}

impl Mixer {
    fn new() -> Mixer {
        Mixer {
            history: VecDeque::new(),
            gram: VecDeque::new(),
        }
    }

    fn clear(&mut self) {
        self.history.clear();
        self.gram.clear();
    }

    fn push(&mut self, plain_difference: Vec<[f64; 3]>, step_difference: Vec<[f64; 3]>) {
        if self.history.len() >= HISTORY {
            self.history.pop_front();
            self.gram.pop_front();
            for row in &mut self.gram {
                row.pop_front();
            }
        }
        let row: VecDeque<f64> = self
            .history
            .iter()
            .map(|(_, f)| dot(f, &step_difference))
            .collect();
        for (existing, &value) in self.gram.iter_mut().zip(&row) {
            existing.push_back(value);
        }
        let mut row = row;
        row.push_back(dot(&step_difference, &step_difference));
        self.gram.push_back(row);
        self.history.push_back((plain_difference, step_difference));
    }

    /// The Anderson mix of the plain step g = x + f: g − ΔG·γ with γ minimizing |f − ΔF·γ|;
    /// None without history or when the small least-squares system is singular.
    fn mix(&self, plain: &[[f64; 3]], step: &[[f64; 3]]) -> Option<Vec<[f64; 3]>> {
        let m = self.history.len();
        if m == 0 {
            return None;
        }
        let largest = (0..m).map(|a| self.gram[a][a]).fold(0.0, f64::max);
        let gram = nalgebra::DMatrix::from_fn(m, m, |a, b| {
            self.gram[a][b] + if a == b { 1e-12 * largest } else { 0.0 }
        });
        let right = nalgebra::DVector::from_fn(m, |a, _| dot(&self.history[a].1, step));
        let gamma = gram.cholesky()?.solve(&right);
        if gamma.iter().any(|g| !g.is_finite()) {
            return None;
        }
        let mut mixed = plain.to_vec();
        for ((plain_difference, _), g) in self.history.iter().zip(gamma.iter()) {
            for (x, d) in mixed.iter_mut().zip(plain_difference) {
                for c in 0..3 {
                    x[c] -= g * d[c];
                }
            }
        }
        Some(mixed)
    }
}

fn difference(a: &[[f64; 3]], b: &[[f64; 3]]) -> Vec<[f64; 3]> {
    a.iter()
        .zip(b)
        .map(|(p, q)| [p[0] - q[0], p[1] - q[1], p[2] - q[2]])
        .collect()
}

#[cfg(test)]
mod tests {
    use crate::relax::{RelaxOptions, Solver, relax};

    fn model(text: &str) -> crate::model::Model {
        let diagram = crate::compile("t.knit", text.as_bytes()).diagram.unwrap();
        crate::model::build(&diagram).model.unwrap()
    }

    fn descend(model: &crate::model::Model, steps: u64) -> crate::relax::Relaxed {
        let options = RelaxOptions {
            solver: Solver::Anderson,
            max_steps: Some(steps),
            estimate_error: false,
            ..RelaxOptions::default()
        };
        relax(model, &options)
    }

    #[test]
    fn no_step_raises_the_energy() {
        // The run is deterministic, so runs cut after 0, 1, 2, … steps retrace one path.
        let model = model(include_str!("../../examples/tuck_mesh.knit"));
        let energies: Vec<f64> = (0..40)
            .map(|steps| descend(&model, steps).stats.energy)
            .collect();
        for (step, pair) in energies.windows(2).enumerate() {
            assert!(
                pair[1] <= pair[0] * (1.0 + 1e-14),
                "step {step}: {} to {}",
                pair[0],
                pair[1]
            );
        }
        assert!(energies[39] < 0.5 * energies[0]);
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
        assert!(relaxed.stats.steps > super::HISTORY as u64);
    }
}
