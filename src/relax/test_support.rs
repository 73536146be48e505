//! Helpers shared by the relaxation stage's unit tests.

use crate::model::Model;

/// The model of a `.knit` text that is known to be valid.
pub(crate) fn model(text: &str) -> Model {
    let diagram = crate::compile("t.knit", text.as_bytes()).diagram.unwrap();
    crate::model::build(&diagram).model.unwrap()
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
