//! Comparing relaxed states: the distance between two of them with rigid motion removed, and
//! the paper's Verlet run that another run is compared with.

use super::{RelaxOptions, Solver};
use crate::model::Model;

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
