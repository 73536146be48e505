//! Forward and backward substitution with a supernodal Cholesky factor (faer's layout) for
//! several right-hand sides at once, disjoint subtrees of the elimination tree on rayon's
//! threads.
//!
//! Why not faer's own solve: a local–global descent solves with the Laplacian's factor at every
//! step, and that solve is bound by reading the factor (66 numbers per mass at 10⁶ masses).
//! faer solves one coordinate at a time, so each coordinate reads it all; here every number
//! is read once per sweep for all coordinates. Disjoint subtrees of the elimination tree do
//! not touch each other's rows, so they are swept in parallel; what the forward sweep of a
//! subtree adds to rows outside it is kept apart and added afterwards in a fixed order, so the
//! result is the same on any number of threads.

use std::ops::Range;

use faer::sparse::linalg::cholesky::supernodal::SymbolicSupernodalCholesky;
use rayon::prelude::*;

/// The elimination tree cut into disjoint subtrees, each a range of supernodes (faer numbers
/// a subtree's supernodes contiguously, its root last), and the supernodes above them.
pub(crate) struct Split {
    subtrees: Vec<Subtree>,
    /// The supernodes in no subtree (ancestors of subtrees), ascending.
    top: Vec<usize>,
    /// Their rows, ascending: the only rows outside a subtree that it reaches.
    top_rows: Vec<usize>,
    /// Every row's place in `top_rows` (`u32::MAX` for the rest).
    top_slot: Vec<u32>,
}

struct Subtree {
    supernodes: Range<usize>,
    rows: Range<usize>,
}

/// The tree is cut until no subtree carries more than this share of the factor.
const LARGEST_SHARE: usize = 16;
/// Most subtrees of a cut.
const MOST_SUBTREES: usize = 256;

/// The factor's supernodes: where each begins, its rows below the diagonal block, its values.
#[derive(Clone, Copy)]
pub(crate) struct Factor<'a> {
    symbolic: &'a SymbolicSupernodalCholesky<usize>,
    values: &'a [f64],
}

impl<'a> Factor<'a> {
    pub fn new(symbolic: &'a SymbolicSupernodalCholesky<usize>, values: &'a [f64]) -> Self {
        Factor { symbolic, values }
    }

    fn len(&self) -> usize {
        self.symbolic.n_supernodes()
    }

    /// The first column, the number of columns, the rows below the diagonal block, and the
    /// values (column-major, diagonal block on top) of supernode `s`.
    #[inline]
    fn supernode(&self, s: usize) -> (usize, usize, &'a [usize], &'a [f64]) {
        let symbolic = self.symbolic;
        let start = symbolic.supernode_begin()[s];
        let size = symbolic.supernode_end()[s] - start;
        let values = &self.values[symbolic.col_ptr_for_val()[s]..symbolic.col_ptr_for_val()[s + 1]];
        let below = values.len() / size - size;
        let first = symbolic.col_ptr_for_row_idx()[s];
        (
            start,
            size,
            &symbolic.row_idx()[first..first + below],
            values,
        )
    }

    /// The number of values of supernode `s`: the work of sweeping it.
    fn work(&self, s: usize) -> usize {
        let pointers = self.symbolic.col_ptr_for_val();
        pointers[s + 1] - pointers[s]
    }
}

impl Split {
    /// Cuts the tree: the heaviest subtree is replaced by its children (its root joins the
    /// top) until none carries more than 1/`LARGEST_SHARE` of the factor. None when that
    /// leaves fewer than two subtrees.
    pub fn new(factor: Factor) -> Option<Split> {
        let count = factor.len();
        let mut supernode_of_row = vec![0usize; factor.symbolic.nrows()];
        for s in 0..count {
            let (start, size, _, _) = factor.supernode(s);
            supernode_of_row[start..start + size].fill(s);
        }
        // Children have lower numbers than their parents: one pass in order sums subtrees.
        let mut work: Vec<usize> = (0..count).map(|s| factor.work(s)).collect();
        let mut first: Vec<usize> = (0..count).collect();
        let mut children = vec![Vec::new(); count + 1]; // the last entry: the roots
        for s in 0..count {
            let (_, _, below, _) = factor.supernode(s);
            let parent = below.first().map_or(count, |&r| supernode_of_row[r]);
            if parent < count {
                work[parent] += work[s];
                first[parent] = first[parent].min(first[s]);
            }
            children[parent].push(s);
        }
        let mut roots = std::mem::take(&mut children[count]);
        let total: usize = roots.iter().map(|&r| work[r]).sum();
        let mut top = Vec::new();
        while roots.len() < MOST_SUBTREES {
            let Some((at, &heaviest)) = roots
                .iter()
                .enumerate()
                .max_by_key(|&(_, &s)| (work[s], std::cmp::Reverse(s)))
            else {
                break;
            };
            if work[heaviest] * LARGEST_SHARE <= total || children[heaviest].is_empty() {
                break;
            }
            roots.swap_remove(at);
            top.push(heaviest);
            roots.append(&mut children[heaviest]);
        }
        if roots.len() < 2 {
            return None;
        }
        roots.sort_unstable();
        top.sort_unstable();
        let subtrees = roots
            .into_iter()
            .map(|root| {
                let supernodes = first[root]..root + 1;
                let (start, _, _, _) = factor.supernode(supernodes.start);
                let (last, size, _, _) = factor.supernode(root);
                Subtree {
                    supernodes,
                    rows: start..last + size,
                }
            })
            .collect();
        let top_rows: Vec<usize> = top
            .iter()
            .flat_map(|&s| {
                let (start, size, _, _) = factor.supernode(s);
                start..start + size
            })
            .collect();
        let mut top_slot = vec![u32::MAX; factor.symbolic.nrows()];
        for (k, &r) in top_rows.iter().enumerate() {
            top_slot[r] = k as u32;
        }
        Some(Split {
            subtrees,
            top,
            top_rows,
            top_slot,
        })
    }
}

/// Solves L·Lᵀ·x = b in place for the first `C` coordinates of every row of `rows` (already in
/// the factor's order); `scratch` holds, for each subtree, its updates of the top's rows.
pub(crate) fn solve<const C: usize>(
    factor: Factor,
    split: Option<&Split>,
    rows: &mut [[f64; 3]],
    scratch: &mut Vec<Vec<[f64; 3]>>,
) {
    let Some(split) = split else {
        forward::<C>(factor, 0..factor.len(), rows, 0, &[], &mut []);
        backward::<C>(factor, (0..factor.len()).rev(), rows, 0, &[], &[]);
        return;
    };
    let top = split.top_rows.len();
    scratch.resize_with(split.subtrees.len() + 1, Vec::new);
    for deltas in scratch.iter_mut() {
        deltas.clear();
        deltas.resize(top, [0.0; 3]);
    }
    let (top_values, deltas) = scratch
        .split_last_mut()
        .expect("one more than the subtrees");
    // L·y = b: the subtrees in parallel, each collecting its updates of the top's rows; then
    // those updates in subtree order, then the top.
    subtree_rows(rows, split)
        .into_par_iter()
        .zip(deltas.par_iter_mut())
        .zip(&split.subtrees)
        .for_each(|((own, deltas), subtree)| {
            let (range, offset) = (subtree.supernodes.clone(), subtree.rows.start);
            forward::<C>(factor, range, own, offset, &split.top_slot, deltas);
        });
    for deltas in deltas.iter() {
        for (d, &r) in deltas.iter().zip(&split.top_rows) {
            for c in 0..C {
                rows[r][c] += d[c];
            }
        }
    }
    forward::<C>(factor, split.top.iter().copied(), rows, 0, &[], &mut []);
    // Lᵀ·x = y: the top, then the subtrees in parallel, each reading the top's rows.
    backward::<C>(factor, split.top.iter().rev().copied(), rows, 0, &[], &[]);
    for (v, &r) in top_values.iter_mut().zip(&split.top_rows) {
        *v = rows[r];
    }
    let top_values = &*top_values;
    subtree_rows(rows, split)
        .into_par_iter()
        .zip(&split.subtrees)
        .for_each(|(own, subtree)| {
            let (range, offset) = (subtree.supernodes.clone().rev(), subtree.rows.start);
            backward::<C>(factor, range, own, offset, &split.top_slot, top_values);
        });
}

/// Each subtree's rows, as disjoint mutable slices.
fn subtree_rows<'a>(rows: &'a mut [[f64; 3]], split: &Split) -> Vec<&'a mut [[f64; 3]]> {
    let mut pieces = Vec::with_capacity(split.subtrees.len());
    let mut rest = rows;
    let mut at = 0;
    for subtree in &split.subtrees {
        let (_, tail) = rest.split_at_mut(subtree.rows.start - at);
        let (own, tail) = tail.split_at_mut(subtree.rows.len());
        pieces.push(own);
        rest = tail;
        at = subtree.rows.end;
    }
    pieces
}

/// L·y = b over `supernodes` (in order), whose columns lie in `own` (its first row is row
/// `offset`): an update of a row beyond `own` goes to `deltas`, at its place `slot[row]`.
fn forward<const C: usize>(
    factor: Factor,
    supernodes: impl Iterator<Item = usize>,
    own: &mut [[f64; 3]],
    offset: usize,
    slot: &[u32],
    deltas: &mut [[f64; 3]],
) {
    for s in supernodes {
        let (start, size, below, values) = factor.supernode(s);
        let stride = size + below.len();
        let start = start - offset;
        for j in 0..size {
            let column = &values[j * stride..(j + 1) * stride];
            let mut x = own[start + j];
            for value in x.iter_mut().take(C) {
                *value /= column[j];
            }
            own[start + j] = x;
            for (i, &l) in column[j + 1..size].iter().enumerate() {
                let row = &mut own[start + j + 1 + i];
                for c in 0..C {
                    row[c] -= l * x[c];
                }
            }
            for (&r, &l) in below.iter().zip(&column[size..]) {
                let row = match own.get_mut(r - offset) {
                    Some(row) => row,
                    None => &mut deltas[slot[r] as usize],
                };
                for c in 0..C {
                    row[c] -= l * x[c];
                }
            }
        }
    }
}

/// Lᵀ·x = y over `supernodes` (last first), whose columns lie in `own` (its first row is row
/// `offset`): a row beyond `own` is read from `values_outside`, at its place `slot[row]`.
fn backward<const C: usize>(
    factor: Factor,
    supernodes: impl Iterator<Item = usize>,
    own: &mut [[f64; 3]],
    offset: usize,
    slot: &[u32],
    values_outside: &[[f64; 3]],
) {
    for s in supernodes {
        let (start, size, below, values) = factor.supernode(s);
        let stride = size + below.len();
        let start = start - offset;
        for j in (0..size).rev() {
            let column = &values[j * stride..(j + 1) * stride];
            let mut x = own[start + j];
            for (&r, &l) in below.iter().zip(&column[size..]) {
                let row = match own.get(r - offset) {
                    Some(row) => row,
                    None => &values_outside[slot[r] as usize],
                };
                for c in 0..C {
                    x[c] -= l * row[c];
                }
            }
            for (i, &l) in column[j + 1..size].iter().enumerate() {
                let row = own[start + j + 1 + i];
                for c in 0..C {
                    x[c] -= l * row[c];
                }
            }
            for value in x.iter_mut().take(C) {
                *value /= column[j];
            }
            own[start + j] = x;
        }
    }
}
