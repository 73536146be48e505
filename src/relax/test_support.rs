//! Helpers shared by the relaxation stage's unit tests.

use crate::model::Model;

/// The version 1 model (no hinges, masses free in 3D) of a `.knit` text that is known to be
/// valid: the solvers written for version 1 are tested on it.
pub(crate) fn model(text: &str) -> Model {
    let mut diagram = crate::compile("t.knit", text.as_bytes()).diagram.unwrap();
    diagram.params.k_bend = 0.0;
    diagram.params.planar = false;
    crate::model::build(&diagram).model.unwrap()
}

/// A pool of `threads` threads, to show that a result does not depend on the thread count.
pub(crate) fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

/// Perturbed positions, so that every spring has a direction and a tension of its own.
pub(crate) fn perturbed(model: &Model) -> Vec<[f64; 3]> {
    model
        .positions
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let t = i as f64;
            [
                p[0] + 0.1 * t.sin(),
                p[1] + 0.1 * (2.0 * t).cos(),
                p[2] + 0.05 * (3.0 * t).sin(),
            ]
        })
        .collect()
}

/// A version 2 model (hinges, planar) of a tucked two-colour fabric, and perturbed in-plane
/// positions.
pub(crate) fn bent_case() -> (Model, Vec<[f64; 3]>) {
    let diagram = crate::compile("t.knit", TUCKS.as_bytes()).diagram.unwrap();
    let model = crate::model::build(&diagram).model.unwrap();
    let mut positions = perturbed(&model);
    for (p, q) in positions.iter_mut().zip(&model.positions) {
        p[2] = q[2];
    }
    (model, positions)
}

/// A version 2 model of a tucked fabric with more hinges than `PARALLEL_HINGES` (and masses
/// than `MAP_PARALLEL_THRESHOLD`), so that the parallel paths are taken.
pub(crate) fn wide_tucks() -> Model {
    let diagram = crate::compile("t.knit", WIDE_TUCKS.as_bytes())
        .diagram
        .unwrap();
    crate::model::build(&diagram).model.unwrap()
}

/// A version 2 model of a half milano rib: planar, in two layers joined by springs between the
/// beds.
pub(crate) fn half_milano() -> Model {
    let diagram = crate::compile("t.knit", HALF_MILANO.as_bytes())
        .diagram
        .unwrap();
    crate::model::build(&diagram).model.unwrap()
}

const HALF_MILANO: &str = "gating rib\nwales 8\nyarn a\nset bed_gap = 0.5\nrepeat 4 {\n  row a front \"K\" * 8 back \"K\" * 8\n  row a front \"K\" * 8\n}\n";

const WIDE_TUCKS: &str = "wales 96\nyarn a\nyarn b\nrepeat 24 {\n  row a front \"K\" * 96\n  row b front \"KKKT\" * 24\n}\n";

const TUCKS: &str = "wales 8\nyarn a\nyarn b\nrepeat 3 {\n  row a front \"KKKKKKKK\"\n  row a front \"KTKKKTKK\"\n  row b front \"KKKKKKKK\"\n}\nrow a front \"KKKKKKKK\"\n";
