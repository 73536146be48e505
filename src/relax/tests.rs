//! Runs on x, y alone against the same runs in 3D.

use super::test_support::{half_milano, wide_tucks};
use super::{RelaxOptions, Relaxed, Solver, relax_in};

/// A planar fabric relaxes on x, y alone: every solver's run there is its run in 3D (z held at
/// the layer's), step for step and bit for bit, on the small fabric `auto` takes Newton alone
/// on, on the wide one it descends first on, and on a fabric in two layers.
#[test]
fn a_run_on_x_y_is_the_run_in_3d() {
    let small = crate::model::build(
        &crate::compile(
            "t.knit",
            b"wales 12\nyarn a\nyarn b\nrepeat 4 {\n  row a front \"K\" * 12\n  row b front \"KKKT\" * 3\n}\n",
        )
        .diagram
        .unwrap(),
    )
    .model
    .unwrap();
    let (wide, rib) = (wide_tucks(), half_milano());
    let bits = |r: &Relaxed| {
        let mut bits: Vec<u64> = r.positions.iter().flatten().map(|v| v.to_bits()).collect();
        let s = &r.stats;
        bits.extend([s.steps, s.force_evaluations, s.factorizations]);
        bits.extend([s.residual, s.energy, s.error_estimate].map(f64::to_bits));
        bits
    };
    let runs = [
        (&small, Solver::Auto),
        (&small, Solver::Verlet),
        (&small, Solver::Fire),
        (&small, Solver::Newton),
        (&small, Solver::Anderson),
        (&wide, Solver::Auto),
        (&rib, Solver::Auto),
        (&rib, Solver::Verlet),
        (&rib, Solver::Anderson),
    ];
    for (model, solver) in runs {
        assert!(model.params.planar);
        let options = RelaxOptions {
            solver,
            ..RelaxOptions::default()
        };
        let start = &model.positions;
        let on_x_y = relax_in::<2>(model, &options, start, &mut |_| true);
        let in_3d = relax_in::<3>(model, &options, start, &mut |_| true);
        assert!(on_x_y.stats.converged, "{solver:?}");
        assert!(on_x_y.stats.steps > 0, "{solver:?}");
        assert_eq!(bits(&on_x_y), bits(&in_3d), "{solver:?}");
    }
}
