//! Fold metrics (MODEL.md §4): counts that are 0 on any undeformed structure and say how far
//! a relaxed state has folded.

use serde::Serialize;

use crate::diagram::{Needle, racked_yarn_may_turn};
use crate::model::{Model, SpringKind, turning_angle};

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct FoldMetrics {
    /// Intermesh springs whose vector from the lower loop to the loop knitting it off points
    /// down or sideways (y ≤ 0).
    pub inverted_wales: usize,
    /// Yarn springs whose x direction reversed (springs starting with dx = 0 are skipped, and
    /// so are a racked row's springs laid at its racking the other way than they start).
    pub row_flips: usize,
    /// Springs between a front and a back mass whose z order reversed.
    pub layer_crossings: usize,
    /// Mean |θ − θ₀| over the wale chains (a loop, its knitter, that one's knitter; chains
    /// with an initial in-plane edge under p/4 skipped), in degrees.
    pub zigzag_degrees: f64,
}

impl FoldMetrics {
    /// No inverted wale, row flip or layer crossing.
    pub fn unfolded(&self) -> bool {
        self.inverted_wales == 0 && self.row_flips == 0 && self.layer_crossings == 0
    }
}

/// The fold metrics of `relaxed` against the model's initial positions.
pub fn fold_metrics(model: &Model, relaxed: &[[f64; 3]]) -> FoldMetrics {
    let initial = &model.positions;
    let s = &model.springs;
    let mut metrics = FoldMetrics::default();
    let mut up = vec![u32::MAX; model.masses.len()];
    for i in 0..s.len() {
        let (a, b) = (s.a[i] as usize, s.b[i] as usize);
        let mut before = [0, 1, 2].map(|c| initial[b][c] - initial[a][c]);
        // A racked row's yarn laid otherwise than its needles stand at the gating may relax
        // either way round: either is no fold.
        if s.kind[i] == SpringKind::Yarn
            && let Some(rack) = model.row_racks.get(s.row[i] as usize).copied().flatten()
        {
            let needle = |m: usize| Needle {
                bed: model.masses.bed[m],
                index: model.masses.needle[m],
            };
            if racked_yarn_may_turn(needle(a), needle(b), rack, model.gating.row_racking()) {
                before[0] = 0.0;
            }
        }
        let after = [0, 1, 2].map(|c| relaxed[b][c] - relaxed[a][c]);
        match s.kind[i] {
            SpringKind::Intermesh => {
                up[a] = b as u32;
                if after[1] <= 0.0 {
                    metrics.inverted_wales += 1;
                }
            }
            SpringKind::Yarn if before[0] != 0.0 && before[0] * after[0] < 0.0 => {
                metrics.row_flips += 1;
            }
            _ => {}
        }
        if model.masses.bed[a] != model.masses.bed[b] && before[2] * after[2] < 0.0 {
            metrics.layer_crossings += 1;
        }
    }
    let shortest = model.params.wale_pitch / 4.0;
    let (mut sum, mut chains) = (0.0, 0usize);
    for a in 0..up.len() {
        let b = up[a];
        if b == u32::MAX {
            continue;
        }
        let c = up[b as usize];
        if c == u32::MAX || c as usize == a {
            continue;
        }
        let (b, c) = (b as usize, c as usize);
        let (rest, edge) = turning_angle(initial[a], initial[b], initial[c]);
        if edge < shortest {
            continue;
        }
        let (now, _) = turning_angle(relaxed[a], relaxed[b], relaxed[c]);
        let mut turn = (now - rest).abs() % std::f64::consts::TAU;
        if turn > std::f64::consts::PI {
            turn = std::f64::consts::TAU - turn;
        }
        sum += turn;
        chains += 1;
    }
    if chains > 0 {
        metrics.zigzag_degrees = (sum / chains as f64).to_degrees();
    }
    metrics
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::relax::test_support;

    #[test]
    fn the_initial_state_has_no_folds() {
        let (model, _) = test_support::bent_case();
        let metrics = fold_metrics(&model, &model.positions);
        assert_eq!(metrics, FoldMetrics::default());
    }

    #[test]
    fn a_mirrored_fabric_counts_every_row_flip_and_an_upside_down_one_every_wale() {
        let (model, _) = test_support::bent_case();
        let mirrored: Vec<_> = model
            .positions
            .iter()
            .map(|p| [-p[0], p[1], p[2]])
            .collect();
        let metrics = fold_metrics(&model, &mirrored);
        let yarn = (0..model.springs.len())
            .filter(|&i| model.springs.kind[i] == SpringKind::Yarn)
            .filter(|&i| {
                let (a, b) = (model.springs.a[i] as usize, model.springs.b[i] as usize);
                model.positions[a][0] != model.positions[b][0]
            })
            .count();
        assert_eq!(metrics.row_flips, yarn);
        assert_eq!(metrics.inverted_wales, 0);
        let upside_down: Vec<_> = model
            .positions
            .iter()
            .map(|p| [p[0], -p[1], p[2]])
            .collect();
        let intermesh = model
            .springs
            .kind
            .iter()
            .filter(|&&k| k == SpringKind::Intermesh);
        assert_eq!(
            fold_metrics(&model, &upside_down).inverted_wales,
            intermesh.count()
        );
    }
}
