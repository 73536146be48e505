//! The parameters of a relaxation: which solver, the stopping rules, and every number of each
//! numerical method, each a documented field with its default (the style of rapier's
//! `IntegrationParameters`), so that no threshold of a method is written in its code.

use super::Solver;

/// How to relax; `None` fields fall back to the model's parameters (the file's `set` values).
#[derive(Clone, Debug, PartialEq)]
pub struct RelaxOptions {
    /// The solver (`auto`: the shortest route to the equilibrium, the module's doc).
    pub solver: Solver,
    /// The run converges when ρ = max |F| / (k_yarn·p) is below this (MODEL.md §4).
    pub tolerance: Option<f64>,
    /// Verlet's and FIRE's time step; 0 or `None` chooses the stable one
    /// (`VerletParams::stability_fraction` of the Gershgorin bound).
    pub dt: Option<f64>,
    /// Verlet's damping c, in x_{t+1} = x_t + (1 − c·Δt/m)·(x_t − x_{t−1}) + (F/m)·Δt².
    pub damping: Option<f64>,
    /// The budget of time steps plus Newton iterations, over every solver of the route.
    pub max_steps: Option<u64>,
    /// Refuse a `dt` above the stability bound instead of clamping it.
    pub strict: bool,
    /// `auto` and `newton` also stop only when the estimated displacement error is below
    /// this many wale pitches.
    pub displacement_tolerance: f64,
    /// Estimate the remaining displacement error at the end (one Newton step: about as much
    /// work as a few hundred time steps). A live preview turns it off.
    pub estimate_error: bool,
    /// Newton on the exact Hessian, the version 2 default.
    pub newton: NewtonParams,
    /// The local–global descent (`anderson`, and `auto` above
    /// `NewtonParams::max_direct_masses`).
    pub descent: DescentParams,
    /// The paper's damped Verlet: its automatic Δt (FIRE's too) and divergence test.
    pub verlet: VerletParams,
    /// FIRE's adaptive step and mixing.
    pub fire: FireParams,
}

/// The numbers of the paper's damped Verlet (`verlet.rs`) and of the Δt that Verlet and FIRE
/// take when none is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VerletParams {
    /// The automatic Δt is this fraction of 2·sqrt(m/λ̄), the Gershgorin bound beyond which
    /// Verlet's undamped step grows (MODEL.md §4): a margin for the stiffness that grows as
    /// springs stretch.
    pub stability_fraction: f64,
    /// The Δt bound counts each hinge's Hessian scale k·(1/|e₁| + 1/|e₂|)² this many times,
    /// as if both edges had shortened to a quarter of their initial length (16×, MODEL.md
    /// §4): hinges stiffen as their edges shorten, and with less Verlet diverged on the
    /// independent implementation's examples.
    pub hinge_margin: f64,
    /// An energy above this multiple of the starting energy (plus one unit) is a
    /// divergence: damped Verlet from rest never gains energy while stable, so such growth
    /// is the instability, caught long before a number overflows.
    pub energy_growth: f64,
}

impl Default for VerletParams {
    fn default() -> VerletParams {
        VerletParams {
            stability_fraction: 0.9,
            hinge_margin: 16.0,
            energy_growth: 1e3,
        }
    }
}

/// The numbers of FIRE (`verlet::fire`): the values of Bitzek et al., "Structural relaxation
/// made simple" (2006), with Δt bounded by multiples of the run's Δt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FireParams {
    /// The largest step, in units of the run's Δt: FIRE's inertia tolerates steps beyond
    /// Verlet's stable one while it goes downhill, and an uphill step cuts it again.
    pub dt_max: f64,
    /// The smallest step, in units of the run's Δt (FIRE 2.0's floor): repeated cuts stop
    /// there so the run keeps moving.
    pub dt_min: f64,
    /// The mixing α of the velocity towards the force after a reset (Bitzek's α_start).
    pub alpha_start: f64,
    /// Downhill steps in a row (power F·v > 0) before the step grows and α decays (N_min):
    /// the dynamics first settles on a direction.
    pub downhill_steps: u32,
    /// The step's growth on each further downhill step (f_inc).
    pub dt_growth: f64,
    /// α's decay on each further downhill step (f_α): ever more inertia along a good path.
    pub alpha_decay: f64,
    /// The step's cut when the power turns uphill (f_dec), the velocity reset to 0.
    pub dt_cut: f64,
}

impl Default for FireParams {
    fn default() -> FireParams {
        FireParams {
            dt_max: 4.0,
            dt_min: 0.02,
            alpha_start: 0.1,
            downhill_steps: 5,
            dt_growth: 1.1,
            alpha_decay: 0.99,
            dt_cut: 0.5,
        }
    }
}

/// The numbers of the local–global descent with Anderson mixing (`descent.rs`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DescentParams {
    /// Steps the Anderson mixing remembers: 3 to 6 take the generated tuck patterns from
    /// ρ = 0.1 to 1e-6 in about a third of plain local–global's steps (docs/performance.md);
    /// each costs 32 bytes per mass, at 10⁶ masses the descent's peak of memory.
    pub history: usize,
    /// The Laplacian's shift, in units of k_yarn: a free fabric's Laplacian is singular
    /// (rigid translations), and the forces have no net part, so the shift changes nothing
    /// else.
    pub laplacian_shift: f64,
    /// Steps in a row without progress (`progress_fraction`) after which the descent gives
    /// up (Newton or Verlet finishes): it creeps where a fabric buckles slowly.
    pub stall: u64,
    /// A residual below this fraction of the least yet seen is progress: a halving, so that
    /// the small ups and downs of a creeping descent do not count.
    pub progress_fraction: f64,
    /// The Anderson mixing's Gram matrix gets this fraction of its largest diagonal entry
    /// added to its diagonal (Tikhonov): two nearly parallel step differences make it
    /// singular to rounding, and its Cholesky factor would then mix by huge weights.
    pub gram_regularization: f64,
    /// Above this many masses the Laplacian is factored in f32: there its factor is the
    /// descent's peak of memory and reading it most of the descent's time, and the descent's
    /// fixed point does not depend on it (figures in docs/decisions.md, "Sparse factors").
    pub narrow_laplacian_above_masses: usize,
    /// Above this many masses `auto` descends first on a version 2 model, and Newton finishes
    /// from there (within `NewtonParams::max_direct_masses`): the descent's steps cost a pass over the
    /// masses and its one factorization a fraction of the Hessian's, where Newton's four or
    /// five factorizations grow as masses^1.5. On the generated tuck patterns the descent
    /// first is faster from 2 340 masses on; below, Newton alone is as fast and never meets
    /// the descent's saddles (docs/performance.md).
    pub auto_above_masses: usize,
}

impl Default for DescentParams {
    fn default() -> DescentParams {
        DescentParams {
            history: 3,
            laplacian_shift: 1e-8,
            stall: 100,
            progress_fraction: 0.5,
            gram_regularization: 1e-12,
            narrow_laplacian_above_masses: 20_000,
            auto_above_masses: 2_000,
        }
    }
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
    /// Each refusal of the line search multiplies the step by this (backtracking): halving
    /// reaches `smallest_fraction` in a few energy evaluations.
    pub backtracking: f64,
    /// The line search shortens the step down to this fraction of it before it raises the
    /// shift instead.
    pub smallest_fraction: f64,
    /// After a full step the next one is solved by conjugate gradients preconditioned with
    /// the factor held, for at most this many iterations (each a product with the new Hessian
    /// and a pair of triangular solves, together a fraction of a factorization); if it has
    /// not converged by then the Hessian is factored anew.
    pub preconditioned_iterations: usize,
    /// Those iterations stop when the residual of H·δ = F is this fraction of |F|: the step is
    /// then the Newton step to about that fraction, so it still bounds the displacement error.
    pub preconditioned_tolerance: f64,
    /// The largest model (masses) whose Hessian is factored; above it the factor would take
    /// gigabytes (about 1 KiB per mass at 10⁵ masses, growing as log n), and `auto` and
    /// `newton` take the local–global descent, and no error is estimated.
    pub max_direct_masses: usize,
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
            backtracking: 0.5,
            smallest_fraction: 1e-4,
            preconditioned_iterations: 4,
            preconditioned_tolerance: 1e-3,
            max_direct_masses: 300_000,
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
            estimate_error: true,
            newton: NewtonParams::default(),
            descent: DescentParams::default(),
            verlet: VerletParams::default(),
            fire: FireParams::default(),
        }
    }
}
