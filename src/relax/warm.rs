//! A start for a model from another model's relaxed state: the editor's re-relaxation after an
//! edit. Only a version 2 model gets one. It has one equilibrium (docs/model.md), so a run from
//! a nearby state ends where the run from the initial state ends, and the preview stays a
//! function of the text. A version 1 model's equilibrium depends on the path taken, so its
//! runs start from the initial state.

use std::collections::HashMap;

use crate::diagram::Bed;
use crate::model::Model;

/// The masses of `model` placed where the same loops (the loop knitted in the same row on the
/// same needle and bed) sit in `relaxed`, the relaxed state of `previous`. A mass with no such
/// loop (the stitch edited) moves as far as its matched spring neighbours moved on average,
/// spreading out from them. None when `model` is version 1, or when fewer than half of its
/// masses are matched (an edit that renumbered the rows): then the initial state is as good a
/// start.
pub fn warm_start(model: &Model, previous: &Model, relaxed: &[[f64; 3]]) -> Option<Vec<[f64; 3]>> {
    if model.version() != 2 || relaxed.len() != previous.masses.len() {
        return None;
    }
    let key = |m: &Model, i: usize| -> (u32, u32, Bed) {
        (m.masses.row[i], m.masses.needle[i], m.masses.bed[i])
    };
    let mut earlier: HashMap<(u32, u32, Bed), usize> = HashMap::with_capacity(relaxed.len());
    for i in 0..previous.masses.len() {
        earlier.entry(key(previous, i)).or_insert(i);
    }
    let n = model.masses.len();
    let mut moved: Vec<Option<[f64; 3]>> = (0..n)
        .map(|i| {
            let &j = earlier.get(&key(model, i))?;
            let (now, before) = (relaxed[j], previous.positions[j]);
            Some([now[0] - before[0], now[1] - before[1], now[2] - before[2]])
        })
        .collect();
    let matched = moved.iter().filter(|m| m.is_some()).count();
    if 2 * matched < n || relaxed.iter().flatten().any(|c| !c.is_finite()) {
        return None;
    }
    spread(model, &mut moved);
    Some(
        model
            .positions
            .iter()
            .zip(&moved)
            .map(|(p, d)| {
                let d = d.unwrap_or([0.0; 3]);
                [p[0] + d[0], p[1] + d[1], p[2] + d[2]]
            })
            .collect(),
    )
}

/// Gives every unmatched mass the mean move of its neighbours that have one, in rounds (each
/// round reads only the moves known before it, so the result does not depend on mass order)
/// until no unmatched mass touches a matched one.
fn spread(model: &Model, moved: &mut [Option<[f64; 3]>]) {
    let adjacency = &model.adjacency;
    loop {
        let found: Vec<(usize, [f64; 3])> = (0..moved.len())
            .filter(|&i| moved[i].is_none())
            .filter_map(|i| {
                let ends = adjacency.offsets[i] as usize..adjacency.offsets[i + 1] as usize;
                let (mut sum, mut count) = ([0.0; 3], 0.0);
                for &other in &adjacency.other[ends] {
                    if let Some(d) = moved[other as usize] {
                        for c in 0..3 {
                            sum[c] += d[c];
                        }
                        count += 1.0;
                    }
                }
                (count > 0.0).then(|| (i, sum.map(|s| s / count)))
            })
            .collect();
        if found.is_empty() {
            return;
        }
        for (i, d) in found {
            moved[i] = Some(d);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::relax::{RelaxOptions, relax, relax_from, rigid_distance};

    fn model_of(text: &str) -> Model {
        let diagram = crate::compile("t.knit", text.as_bytes()).diagram.unwrap();
        crate::model::build(&diagram).model.unwrap()
    }

    /// 24 wales × 16 rows in two yarns, tucking every fourth needle every other row, and the
    /// same with one more tuck (row 9, needle 10).
    fn tucks(extra_tuck: bool) -> String {
        let mut text = "wales 24\nyarn a\nyarn b\n".to_owned();
        for row in 0..16 {
            let mut chart = if row % 2 == 1 { "KKKT" } else { "KKKK" }.repeat(6);
            if row == 8 && extra_tuck {
                chart.replace_range(9..=9, "T");
            }
            let yarn = if row < 8 { "a" } else { "b" };
            text.push_str(&format!("row {yarn} front \"{chart}\"\n"));
        }
        text
    }

    #[test]
    fn a_one_stitch_edit_starts_near_the_new_equilibrium_and_ends_at_it() {
        let (before, after) = (model_of(&tucks(false)), model_of(&tucks(true)));
        let options = RelaxOptions::default();
        let earlier = relax(&before, &options);
        let start = warm_start(&after, &before, &earlier.positions).expect("version 2");
        // The tucked loop has no mass of its own; every other mass found its loop.
        assert_eq!(after.masses.len() + 1, before.masses.len());
        let found = (0..after.masses.len())
            .filter(|&i| earlier.positions.contains(&start[i]))
            .count();
        assert_eq!(found, after.masses.len());
        let cold = relax(&after, &options);
        let warm = relax_from(&after, &options, &start, &mut |_| true);
        assert!(cold.stats.converged && warm.stats.converged);
        // The same equilibrium, to the solvers' precision, in fewer steps.
        let distance = rigid_distance(&warm.positions, &cold.positions, after.params.wale_pitch);
        assert!(distance < 1e-6, "{distance}");
        assert!(
            warm.stats.steps < cold.stats.steps,
            "{} ≥ {}",
            warm.stats.steps,
            cold.stats.steps
        );
        // And back: the loop knitted again has no earlier place, and moves with its neighbours.
        let back = warm_start(&before, &after, &warm.positions).expect("version 2");
        let unmatched: Vec<usize> = (0..before.masses.len())
            .filter(|&i| !warm.positions.contains(&back[i]))
            .collect();
        assert_eq!(unmatched.len(), 1);
        let lone = unmatched[0];
        let moved = |p: &[[f64; 3]], i: usize| p[i][1] - before.positions[i][1];
        assert!(moved(&back, lone) != 0.0, "moved with its neighbours");
        let undone = relax_from(&before, &options, &back, &mut |_| true);
        let distance = rigid_distance(&undone.positions, &earlier.positions, 1.0);
        assert!(undone.stats.converged && distance < 1e-6, "{distance}");
    }

    #[test]
    fn version_1_and_renumbered_rows_start_from_the_initial_state() {
        let before = model_of(&tucks(false));
        let relaxed = relax(&before, &RelaxOptions::default()).positions;
        let version_1 = crate::relax::test_support::model(&tucks(true));
        assert!(warm_start(&version_1, &before, &relaxed).is_none());
        let other = model_of("wales 8\nyarn a\nrow a back \"KKKKKKKK\"\n");
        assert!(warm_start(&other, &before, &relaxed).is_none());
        assert!(warm_start(&before, &before, &relaxed[1..]).is_none());
    }
}
