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

/// Moves a planar state by the in-plane rotation and translation that fit it best onto
/// `reference` (least squares over the masses, in mass order). A planar model's energy does
/// not change under those motions, so each solver and each start ends somewhere along them
/// (0.06 pitches apart on tiny_cable, between a warm and a cold start); placed on the initial
/// state, every run of a text reports the same positions to the solvers' precision.
pub fn place_in_plane(positions: &mut [[f64; 3]], reference: &[[f64; 3]]) {
    let n = positions.len().min(reference.len());
    if n == 0 {
        return;
    }
    let centre = |s: &[[f64; 3]]| {
        let (x, y) = s[..n]
            .iter()
            .fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
        (x / n as f64, y / n as f64)
    };
    let ((px, py), (qx, qy)) = (centre(positions), centre(reference));
    let (mut cross, mut dot) = (0.0, 0.0);
    for (p, q) in positions[..n].iter().zip(&reference[..n]) {
        let (ax, ay, bx, by) = (p[0] - px, p[1] - py, q[0] - qx, q[1] - qy);
        cross += ax * by - ay * bx;
        dot += ax * bx + ay * by;
    }
    let (sin, cos) = cross.atan2(dot).sin_cos();
    for p in positions.iter_mut() {
        let (ax, ay) = (p[0] - px, p[1] - py);
        p[0] = cos * ax - sin * ay + qx;
        p[1] = sin * ax + cos * ay + qy;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rotated_and_shifted_state_is_placed_back_on_its_reference() {
        let reference: Vec<[f64; 3]> = (0..12)
            .map(|i| {
                [
                    f64::from(i % 4),
                    f64::from(i / 4) * 0.8,
                    0.5 * f64::from(i % 2),
                ]
            })
            .collect();
        let (sin, cos) = 0.3f64.sin_cos();
        let mut moved: Vec<[f64; 3]> = reference
            .iter()
            .map(|p| {
                [
                    cos * p[0] - sin * p[1] + 2.5,
                    sin * p[0] + cos * p[1] - 1.0,
                    p[2],
                ]
            })
            .collect();
        place_in_plane(&mut moved, &reference);
        for (p, q) in moved.iter().zip(&reference) {
            for c in 0..3 {
                assert!((p[c] - q[c]).abs() < 1e-12, "{p:?} {q:?}");
            }
        }
    }
}
