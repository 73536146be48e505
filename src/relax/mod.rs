//! Stage 4: relaxation of the spring-mass model to equilibrium (MODEL.md §4).
//!
//! Solvers: the paper's damped position Verlet (`verlet`, the reference), FIRE (`fire`),
//! Newton on the exact Hessian of springs and hinges (`newton`, `exact_newton.rs`), and the
//! local–global descent with Anderson acceleration (`anderson`: one factorization of the
//! spring Laplacian for the whole run). `auto`, the default, is the shortest route to the
//! equilibrium: on a version 2 model (one equilibrium) Newton from the start (from where the
//! descent stopped above `DescentParams::auto_above_masses`), Verlet from where it stopped if
//! it stalls, and the descent alone above `NewtonParams::max_direct_masses`; on a version 1
//! model, whose equilibrium depends on the path taken (docs/model.md), the paper's Verlet.
//! Every converged run reports an estimate of its remaining displacement error: one Newton
//! step from the final state.

mod advice;
mod compare;
mod descent;
mod direct;
mod dots;
mod exact_newton;
mod field;
mod folds;
mod hessian;
mod hinges;
mod kernel;
mod params;
#[cfg(test)]
mod test_support;
#[cfg(test)]
mod tests;
mod triangular;
mod verlet;
mod warm;

use std::time::Instant;

use crate::diagnostics::{Diagnostic, Setting, Span};
use crate::model::Model;
pub use advice::point_at_front_end_causes;
#[doc(hidden)]
pub use compare::{
    VERLET_REFERENCE_TOLERANCE, place_in_plane, rigid_distance, verlet_reference_options,
};
pub use direct::LaplacianSolves;
pub use field::{FieldReport, ForceField};
pub use folds::{FoldMetrics, fold_metrics};
use hinges::HingeKernel;
pub use kernel::{ForceReport, Kernel, MAP_PARALLEL_THRESHOLD, PARALLEL_THRESHOLD};
pub use params::{DescentParams, FireParams, NewtonParams, RelaxOptions, VerletParams};
pub use warm::warm_start;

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
    /// Largest and smallest displacement from the initial state, in wale pitches (a planar
    /// run's state placed on it first: no in-plane rotation or translation is counted).
    pub displacement: (f64, f64),
    /// Hinges skipped in the last force evaluation for an edge shorter than 1e-12·p.
    pub collapsed_hinges: usize,
    /// How far the relaxed state folded (MODEL.md §4): all 0 on an unfolded fabric.
    pub folds: FoldMetrics,
}

impl RelaxStats {
    /// Converged, unfolded, at a strict minimum (Newton's last Hessian positive definite):
    /// on a version 2 model the one equilibrium, so a start for the next run that ends where
    /// a run from the initial state ends.
    pub fn at_an_unfolded_minimum(&self) -> bool {
        self.converged && self.error_estimate_exact && self.folds.unfolded()
    }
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
    // A planar fabric never moves in z: its runs hold x and y alone (its layers' z, which the
    // springs between layers need, stay with the model).
    if model.params.planar {
        relax_in::<2>(model, options, start, progress)
    } else {
        relax_in::<3>(model, options, start, progress)
    }
}

/// `relax_from` on `D` coordinates per mass.
fn relax_in<const D: usize>(
    model: &Model,
    options: &RelaxOptions,
    start: &[[f64; 3]],
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Relaxed {
    let clock = Instant::now();
    let field = ForceField::new(model);
    let mut run = Run::<D>::new(model, &field, options, start);
    let mut diagnostics = Vec::new();
    let dt = run.time_step(options, &mut diagnostics);
    if let Some(dt) = dt {
        route(&mut run, dt, options, progress);
    }
    run.finish(model, options, dt.unwrap_or(0.0), clock, diagnostics)
}

/// Runs the chosen solver. `auto` takes the shortest route to the equilibrium: on a version
/// 2 model (one equilibrium) Newton on the exact Hessian from the start (on a wide fabric
/// after the descent, `newton_after_descent`), and Verlet from where it stopped if it
/// stalls; on a version 1 model, whose equilibrium depends on the path
/// (docs/model.md), the paper's Verlet, so that `auto` returns the paper's result.
fn route<const D: usize>(
    run: &mut Run<'_, D>,
    dt: f64,
    options: &RelaxOptions,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    let newton_route = match options.solver {
        Solver::Verlet => return verlet::run(run, dt, &options.verlet, progress),
        Solver::Fire => return verlet::fire(run, dt, &options.fire, progress),
        Solver::Anderson => return descent_then_verlet(run, dt, options, progress),
        Solver::Auto if run.model.version() == 1 => {
            return verlet::run(run, dt, &options.verlet, progress);
        }
        Solver::Newton | Solver::Auto => options.solver,
    };
    if run.positions.len() > options.newton.max_direct_masses {
        // Too large to factor the Hessian: the local–global descent (its spring Laplacian
        // factored once; the forces and energy with the hinges).
        return descent_then_verlet(run, dt, options, progress);
    }
    let outcome = if newton_route == Solver::Auto
        && run.positions.len() > options.descent.auto_above_masses
    {
        newton_after_descent(run, options, progress)
    } else {
        exact_newton::run(run, &options.newton, progress)
    };
    if outcome == exact_newton::Outcome::Stalled && newton_route == Solver::Auto {
        verlet::run(run, dt, &options.verlet, progress);
    }
}

/// `auto`'s route on a wide version 2 fabric: the descent to the tolerance, then Newton, whose
/// first factorization finishes or confirms it (its step is the displacement error) and which
/// takes over where the descent stalls. Where Newton finds the Hessian there not positive
/// definite (the descent stopped at a saddle, or in another minimum's valley), Newton runs
/// again from the start, as on a small fabric.
fn newton_after_descent<const D: usize>(
    run: &mut Run<'_, D>,
    options: &RelaxOptions,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> exact_newton::Outcome {
    let start = run.positions.clone();
    descent::run(run, &options.descent, progress);
    if run.cancelled || run.failure.is_some() || run.steps >= run.max_steps {
        return exact_newton::Outcome::Stopped;
    }
    let outcome = exact_newton::run(run, &options.newton, progress);
    if outcome != exact_newton::Outcome::Converged || run.error_estimate.is_some_and(|e| e.1) {
        return outcome;
    }
    run.positions = start;
    run.evaluate();
    run.error_estimate = None;
    run.converged = false;
    exact_newton::run(run, &options.newton, progress)
}

/// The Anderson descent; if it stalls (a fabric that buckles slowly, every version 1
/// double-bed example) or meets what it does not assume, Verlet finishes from rest.
fn descent_then_verlet<const D: usize>(
    run: &mut Run<'_, D>,
    dt: f64,
    options: &RelaxOptions,
    progress: &mut dyn FnMut(&Progress) -> bool,
) {
    let outcome = descent::run(run, &options.descent, progress);
    if outcome != descent::Outcome::Converged
        && run.failure.is_none()
        && !run.cancelled
        && run.steps < run.max_steps
    {
        verlet::run(run, dt, &options.verlet, progress);
    }
}

/// A relaxation's state, `D` coordinates per mass (2 on a planar model, else 3).
pub(crate) struct Run<'a, const D: usize> {
    pub model: &'a Model,
    field: &'a ForceField<'a>,
    pub kernel: &'a Kernel<'a>,
    pub hinges: &'a HingeKernel<'a>,
    /// Every mass keeps its layer's z (MODEL.md §4: the forces' z is dropped).
    pub planar: bool,
    /// Hinges skipped in the last evaluation for a collapsed edge.
    pub collapsed_hinges: usize,
    pub positions: Vec<[f64; D]>,
    pub forces: Vec<[f64; D]>,
    pub report: ForceReport,
    pub tolerance: f64,
    pub max_steps: u64,
    pub mass: f64,
    pub damping: f64,
    pub wale_pitch: f64,
    pub displacement_tolerance: f64,
    pub steps: u64,
    pub force_evaluations: u64,
    pub factorizations: u64,
    pub converged: bool,
    pub cancelled: bool,
    /// A divergence: the step and the mass where it was seen, and what happened.
    pub failure: Option<(u64, usize, String)>,
    /// Pitches, and whether the Newton step solved the exact Hessian (`RelaxStats`).
    pub error_estimate: Option<(f64, bool)>,
    /// The solvers that ran, in order: the diagnostics' help names only the others.
    pub ran: Vec<Solver>,
    /// Newton found no downhill step even at its largest shift.
    pub newton_stalled: bool,
}

impl<'a, const D: usize> Run<'a, D> {
    fn new(
        model: &'a Model,
        field: &'a ForceField<'a>,
        options: &RelaxOptions,
        start: &[[f64; 3]],
    ) -> Run<'a, D> {
        let p = &model.params;
        let start = if start.len() != model.masses.len()
            || start.iter().flatten().any(|c| !c.is_finite())
        {
            &model.positions
        } else {
            start
        };
        let positions: Vec<[f64; D]> = start
            .iter()
            .zip(&model.positions)
            .map(|(x, initial)| {
                // A planar mass keeps its layer's z.
                let z = if p.planar { initial[2] } else { x[2] };
                std::array::from_fn(|c| if c < 2 { x[c] } else { z })
            })
            .collect();
        let mut run = Run {
            model,
            field,
            hinges: field.hinges(),
            planar: p.planar,
            collapsed_hinges: 0,
            kernel: field.springs(),
            forces: vec![[0.0; D]; positions.len()],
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
            factorizations: 0,
            converged: false,
            cancelled: false,
            failure: None,
            error_estimate: None,
            ran: Vec::new(),
            newton_stalled: false,
        };
        run.evaluate();
        run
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
        then: impl Fn(usize, &[f64; D], &[f64; D], &mut T) + Sync,
    ) {
        let positions = &self.positions;
        self.force_evaluations += 1;
        let report = self
            .field
            .forces_then(positions, &mut self.forces, out, |i, f, o| {
                then(i, &positions[i], f, o)
            });
        self.report = report.springs;
        self.collapsed_hinges = report.collapsed_hinges;
    }

    /// The energy of the springs and hinges at `positions`.
    pub fn energy(&self, positions: &[[f64; D]]) -> f64 {
        self.field.energy(positions)
    }

    /// Makes `trial` the forces' state without moving to it: the forces at `trial` (and the
    /// residual and collapsed hinges) replace the current ones, and its energy is returned
    /// from the same passes. The caller then either moves to `trial` or, refusing it,
    /// evaluates another state before using the forces again.
    pub fn evaluate_trial(&mut self, trial: &[[f64; D]]) -> f64 {
        self.force_evaluations += 1;
        let (report, energy) = self.field.forces_and_energy(trial, &mut self.forces);
        self.report = report.springs;
        self.collapsed_hinges = report.collapsed_hinges;
        energy
    }

    pub fn residual(&self) -> f64 {
        self.kernel.residual(self.report.max_force)
    }

    /// Δt: automatic from the Gershgorin bound, or the user's, clamped (or refused).
    fn time_step(&self, options: &RelaxOptions, diagnostics: &mut Vec<Diagnostic>) -> Option<f64> {
        let mut rows = self.kernel.stiffness_rows();
        let params = &options.verlet;
        self.hinges
            .add_stiffness_bound(&self.positions, params.hinge_margin, &mut rows);
        let lambda = rows.into_iter().fold(0.0, f64::max);
        if lambda <= 0.0 {
            return Some(1.0); // no springs: nothing moves
        }
        let fraction = params.stability_fraction;
        let bound = fraction * 2.0 * (self.mass / lambda).sqrt();
        let asked = options.dt.unwrap_or(0.0);
        if asked <= 0.0 {
            return Some(bound);
        }
        if asked <= bound {
            return Some(asked);
        }
        let message = format!(
            "dt = {asked} is above the stability bound {bound:.6} ({fraction}·2·sqrt(m/λ̄), λ̄ = {lambda:.6})"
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

    /// How the run ended, for the help of its diagnostics (`dt`: the time step it took).
    fn ending<'r>(
        &'r self,
        model: &'r Model,
        options: &'r RelaxOptions,
        out_of_steps: bool,
        dt: f64,
    ) -> advice::Ending<'r> {
        advice::Ending {
            model,
            options,
            ran: &self.ran,
            newton_stalled: self.newton_stalled,
            out_of_steps,
            dt,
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
            self.positions = model
                .positions
                .iter()
                .map(|x| std::array::from_fn(|c| x[c]))
                .collect();
            self.evaluate();
        }
        let out_of_steps = self.steps >= self.max_steps;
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
            let (help, setting) = self.ending(model, options, out_of_steps, dt).diverged();
            let mut diverged = Diagnostic::error(
                "knit::diverged",
                format!("relaxation diverged at step {step}{place}: {what}"),
                Span::new(0, 0),
            )
            .with_label("stopped; the last finite state is kept");
            diverged.help = help;
            diverged.setting = setting;
            diagnostics.push(diverged);
        } else if self.error_estimate.is_none()
            && options.estimate_error
            && !self.cancelled
            && self.residual() < self.tolerance
            && !crate::diagnostics::has_errors(&diagnostics)
        {
            // Estimated only for converged runs: far from equilibrium one Newton step says
            // little, and on a huge model it costs as much as many time steps.
            // Above the direct solver's limit the factor would not fit: not estimated.
            self.error_estimate = (model.masses.len() <= options.newton.max_direct_masses)
                .then(|| exact_newton::estimate(&mut self, &options.newton));
        }
        let converged = self.residual() < self.tolerance && !self.cancelled;
        if !converged && !self.cancelled && !crate::diagnostics::has_errors(&diagnostics) {
            let how = if out_of_steps { "stopped" } else { "stalled" };
            let mut not_converged = Diagnostic::warning(
                "knit::not_converged",
                format!(
                    "relaxation {how} after {} steps with residual {:.3e} (tolerance {:.1e})",
                    self.steps,
                    self.residual(),
                    self.tolerance
                ),
                Span::new(0, 0),
            )
            .with_label(if out_of_steps {
                advice::OUT_OF_STEPS
            } else {
                "not converged"
            });
            not_converged.help = self
                .ending(model, options, out_of_steps, dt)
                .not_converged();
            diagnostics.push(not_converged);
        }
        // Back in 3D, each mass of a run on x, y given its layer's z.
        let mut positions: Vec<[f64; 3]> = self
            .positions
            .iter()
            .zip(&model.positions)
            .map(|(x, initial)| std::array::from_fn(|c| if c < D { x[c] } else { initial[c] }))
            .collect();
        if self.planar {
            compare::place_in_plane(&mut positions, &model.positions);
        }
        let p = self.wale_pitch;
        let displacement = positions
            .iter()
            .zip(&model.positions)
            .map(|(a, b)| {
                ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt() / p
            })
            .fold((0.0f64, f64::INFINITY), |(hi, lo), d| {
                (hi.max(d), lo.min(d))
            });
        // In 3D the z differences of a one-layer fabric are 0, which changes no bit.
        let energy = self.field.energy(&positions);
        let folds = fold_metrics(model, &positions);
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
                .with_help(advice::folded_help(model, &self.ran)),
            );
        }
        Relaxed {
            stats: RelaxStats {
                solver: options.solver,
                steps: self.steps,
                force_evaluations: self.force_evaluations,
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
            positions,
            diagnostics,
        }
    }
}

/// The positions moved by `step`: a trial state of Newton or the descent.
pub(crate) fn moved<const D: usize>(positions: &[[f64; D]], step: &[[f64; D]]) -> Vec<[f64; D]> {
    positions
        .iter()
        .zip(step)
        .map(|(x, d)| std::array::from_fn(|c| x[c] + d[c]))
        .collect()
}

/// The rounding of an energy summed over a model's springs and hinges, relative to its size
/// (about 50 ulps): slack for comparing two sums, not a parameter of any method, which
/// would let the energy rise.
const ENERGY_ROUNDING: f64 = 1e-14;

/// Whether `energy` is no higher than `before`, within the rounding of an energy sum.
pub(crate) fn no_higher(energy: f64, before: f64) -> bool {
    energy <= before + ENERGY_ROUNDING * before.abs().max(1.0)
}
