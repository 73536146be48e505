//! Dot products summed in a fixed order: the same numbers on any number of threads.

use rayon::prelude::*;

use super::kernel::PARALLEL_THRESHOLD;

/// Masses per partial sum of a dot product: fixed, so that the sum is the same on any number
/// of threads.
const DOT_CHUNK: usize = 4096;

/// Two vectors whose dot product is asked.
pub(crate) type DotPair<'a, const D: usize> = (&'a [[f64; D]], &'a [[f64; D]]);

/// Several dot products aᵀb in one pass over memory, each summed per mass, then in fixed
/// chunks of masses, in order: the same numbers on any number of threads.
pub(crate) fn dots<const D: usize>(pairs: &[DotPair<D>]) -> Vec<f64> {
    let Some(&(first, _)) = pairs.first() else {
        return Vec::new();
    };
    let n = first.len();
    let part = |chunk: usize| -> Vec<f64> {
        let range = chunk * DOT_CHUNK..((chunk + 1) * DOT_CHUNK).min(n);
        pairs
            .iter()
            .map(|(a, b)| {
                a[range.clone()]
                    .iter()
                    .zip(&b[range.clone()])
                    .map(|(u, v)| {
                        let mut sum = u[0] * v[0];
                        for c in 1..D {
                            sum += u[c] * v[c];
                        }
                        sum
                    })
                    .sum()
            })
            .collect()
    };
    let chunks = n.div_ceil(DOT_CHUNK);
    let partial: Vec<Vec<f64>> = if n < PARALLEL_THRESHOLD {
        (0..chunks).map(part).collect()
    } else {
        (0..chunks).into_par_iter().map(part).collect()
    };
    (0..pairs.len())
        .map(|k| partial.iter().map(|p| p[k]).sum())
        .collect()
}
