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
//! result is the same on any number of threads. Each supernode's rows are copied into a dense
//! buffer, one coordinate after the other, so that every column is one loop over contiguous
//! numbers. The factor's numbers may be f32 (`Value`); the arithmetic is f64.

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

/// A supernodal factor's structure, compact: one record per supernode and 32-bit row
/// indices, read at every sweep (at 10⁶ masses there are 300 000 supernodes, of 3.4 columns
/// on average, and 3.8 million row indices).
pub(crate) struct Layout {
    /// The supernodes, then a sentinel beginning at the last row + 1 with no columns.
    supernodes: Vec<Supernode>,
    rows: Vec<u32>,
}

/// Where a supernode's columns begin, how many it has, where its rows below the diagonal
/// block are in `Layout::rows` and how many, and where its values begin.
#[derive(Clone, Copy)]
struct Supernode {
    first: u32,
    size: u32,
    rows: u32,
    below: u32,
    values: usize,
}

impl Layout {
    /// None when the factor has more row indices than u32 counts.
    pub fn new(symbolic: &SymbolicSupernodalCholesky<u32>) -> Option<Layout> {
        let count = symbolic.n_supernodes();
        let mut rows = Vec::new();
        let mut supernodes = Vec::with_capacity(count + 1);
        for s in 0..count {
            let first = symbolic.supernode_begin()[s];
            let size = (symbolic.supernode_end()[s] - first) as usize;
            let values = symbolic.col_ptr_for_val()[s] as usize;
            let below = (symbolic.col_ptr_for_val()[s + 1] as usize - values) / size - size;
            let at = symbolic.col_ptr_for_row_idx()[s] as usize;
            supernodes.push(Supernode {
                first,
                size: size as u32,
                rows: u32::try_from(rows.len()).ok()?,
                below: below as u32,
                values,
            });
            rows.extend_from_slice(&symbolic.row_idx()[at..at + below]);
        }
        supernodes.push(Supernode {
            first: symbolic.nrows() as u32,
            size: 0,
            rows: u32::try_from(rows.len()).ok()?,
            below: 0,
            values: symbolic.len_val(),
        });
        Some(Layout { supernodes, rows })
    }
}

/// The factor's supernodes: where each begins, its rows below the diagonal block, its values.
#[derive(Clone, Copy)]
pub(crate) struct Factor<'a, T> {
    layout: &'a Layout,
    values: &'a [T],
}

/// A factor's numbers: f64 as faer computed them, or f32 copies of them.
pub(crate) trait Value: Copy + Into<f64> + Send + Sync {}
impl Value for f64 {}
impl Value for f32 {}

impl Layout {
    fn len(&self) -> usize {
        self.supernodes.len() - 1
    }

    /// The factor's rows: where the sentinel supernode begins.
    fn nrows(&self) -> usize {
        self.supernodes[self.len()].first as usize
    }

    /// The first column, the number of columns and the rows below the diagonal block of
    /// supernode `s`.
    #[inline]
    fn columns(&self, s: usize) -> (usize, usize, &[u32]) {
        let node = self.supernodes[s];
        let rows = node.rows as usize;
        (
            node.first as usize,
            node.size as usize,
            &self.rows[rows..rows + node.below as usize],
        )
    }

    /// The number of values of supernode `s`: the work of sweeping it.
    fn work(&self, s: usize) -> usize {
        self.supernodes[s + 1].values - self.supernodes[s].values
    }
}

impl<'a, T: Value> Factor<'a, T> {
    pub fn new(layout: &'a Layout, values: &'a [T]) -> Self {
        Factor { layout, values }
    }

    fn len(&self) -> usize {
        self.layout.len()
    }

    /// The first column, the number of columns, the rows below the diagonal block, and the
    /// values (column-major, diagonal block on top) of supernode `s`.
    #[inline]
    fn supernode(&self, s: usize) -> (usize, usize, &'a [u32], &'a [T]) {
        let (first, size, below) = self.layout.columns(s);
        let values = self.layout.supernodes[s].values..self.layout.supernodes[s + 1].values;
        (first, size, below, &self.values[values])
    }
}

impl Split {
    /// Cuts the tree: the heaviest subtree is replaced by its children (its root joins the
    /// top) until none carries more than 1/`LARGEST_SHARE` of the factor. None when that
    /// leaves fewer than two subtrees.
    pub fn new(layout: &Layout) -> Option<Split> {
        let count = layout.len();
        let mut supernode_of_row = vec![0usize; layout.nrows()];
        for s in 0..count {
            let (start, size, _) = layout.columns(s);
            supernode_of_row[start..start + size].fill(s);
        }
        // Children have lower numbers than their parents: one pass in order sums subtrees.
        let mut work: Vec<usize> = (0..count).map(|s| layout.work(s)).collect();
        let mut first: Vec<usize> = (0..count).collect();
        let mut children = vec![Vec::new(); count + 1]; // the last entry: the roots
        for s in 0..count {
            let (_, _, below) = layout.columns(s);
            let parent = below
                .first()
                .map_or(count, |&r| supernode_of_row[r as usize]);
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
                let (start, _, _) = layout.columns(supernodes.start);
                let (last, size, _) = layout.columns(root);
                Subtree {
                    supernodes,
                    rows: start..last + size,
                }
            })
            .collect();
        let top_rows: Vec<usize> = top
            .iter()
            .flat_map(|&s| {
                let (start, size, _) = layout.columns(s);
                start..start + size
            })
            .collect();
        let mut top_slot = vec![u32::MAX; layout.nrows()];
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
pub(crate) fn solve<const C: usize, T: Value>(
    factor: Factor<T>,
    split: Option<&Split>,
    rows: &mut [[f64; 3]],
    scratch: &mut Vec<Vec<[f64; 3]>>,
) {
    let Some(split) = split else {
        forward::<C, _>(factor, 0..factor.len(), rows, 0, &[], &mut []);
        backward::<C, _>(factor, (0..factor.len()).rev(), rows, 0, &[], &[]);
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
            forward::<C, _>(factor, range, own, offset, &split.top_slot, deltas);
        });
    for deltas in deltas.iter() {
        for (d, &r) in deltas.iter().zip(&split.top_rows) {
            for c in 0..C {
                rows[r][c] += d[c];
            }
        }
    }
    forward::<C, _>(factor, split.top.iter().copied(), rows, 0, &[], &mut []);
    // Lᵀ·x = y: the top, then the subtrees in parallel, each reading the top's rows.
    backward::<C, _>(factor, split.top.iter().rev().copied(), rows, 0, &[], &[]);
    for (v, &r) in top_values.iter_mut().zip(&split.top_rows) {
        *v = rows[r];
    }
    let top_values = &*top_values;
    subtree_rows(rows, split)
        .into_par_iter()
        .zip(&split.subtrees)
        .for_each(|(own, subtree)| {
            let (range, offset) = (subtree.supernodes.clone().rev(), subtree.rows.start);
            backward::<C, _>(factor, range, own, offset, &split.top_slot, top_values);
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
/// Each supernode's rows are copied into a dense buffer (its own rows, then zeros for the rows
/// below it, which collect their updates), all `C` coordinates of a row together, so that its
/// columns are loops over contiguous rows that apply each number to every coordinate
/// (`forward_columns`); the updates are scattered once.
fn forward<const C: usize, T: Value>(
    factor: Factor<T>,
    supernodes: impl Iterator<Item = usize>,
    own: &mut [[f64; 3]],
    offset: usize,
    slot: &[u32],
    deltas: &mut [[f64; 3]],
) {
    let mut work: Vec<[f64; C]> = Vec::new();
    for s in supernodes {
        let (start, size, below, values) = factor.supernode(s);
        let stride = size + below.len();
        let block = &mut own[start - offset..start - offset + size];
        work.clear();
        work.extend(block.iter().map(first::<C>));
        work.resize(stride, [0.0; C]);
        forward_columns(values, size, stride, &mut work);
        for (row, w) in block.iter_mut().zip(&work) {
            row[..C].copy_from_slice(w);
        }
        for (&r, w) in below.iter().zip(&work[size..]) {
            let r = r as usize;
            let row = match own.get_mut(r - offset) {
                Some(row) => row,
                None => &mut deltas[slot[r] as usize],
            };
            for c in 0..C {
                row[c] += w[c];
            }
        }
    }
}

/// The first `C` coordinates of a row.
#[inline]
fn first<const C: usize>(row: &[f64; 3]) -> [f64; C] {
    std::array::from_fn(|c| row[c])
}

/// Lᵀ·x = y over `supernodes` (last first), whose columns lie in `own` (its first row is row
/// `offset`): a row beyond `own` is read from `values_outside`, at its place `slot[row]`.
/// Each supernode's rows and the rows below it are gathered into a dense buffer, all `C`
/// coordinates of a row together, so that its columns are dot products over contiguous rows
/// (`backward_columns`).
fn backward<const C: usize, T: Value>(
    factor: Factor<T>,
    supernodes: impl Iterator<Item = usize>,
    own: &mut [[f64; 3]],
    offset: usize,
    slot: &[u32],
    values_outside: &[[f64; 3]],
) {
    let mut work: Vec<[f64; C]> = Vec::new();
    for s in supernodes {
        let (start, size, below, values) = factor.supernode(s);
        let stride = size + below.len();
        let start = start - offset;
        work.clear();
        work.extend(own[start..start + size].iter().map(first::<C>));
        work.extend(below.iter().map(|&r| match own.get(r as usize - offset) {
            Some(row) => first::<C>(row),
            None => first::<C>(&values_outside[slot[r as usize] as usize]),
        }));
        backward_columns(values, size, stride, &mut work);
        for (row, w) in own[start..start + size].iter_mut().zip(&work) {
            row[..C].copy_from_slice(w);
        }
    }
}

/// Partial sums of a dot product: interleaved so that the additions do not wait on each
/// other (and can be vectorized), added in a fixed order.
const PARTIAL_SUMS: usize = 8;

/// The forward sweep of one supernode's columns over its dense buffer `work` (`stride` rows
/// of `C` coordinates), two columns at a time: each pass over the rows below applies both, to
/// every coordinate, so the buffer is read and written half as often.
#[inline]
fn forward_columns<const C: usize, T: Value>(
    values: &[T],
    size: usize,
    stride: usize,
    work: &mut [[f64; C]],
) {
    let mut j = 0;
    while j + 1 < size {
        let first = &values[j * stride..(j + 1) * stride];
        let second = &values[(j + 1) * stride..(j + 2) * stride];
        let (d0, l10, d1): (f64, f64, f64) =
            (first[j].into(), first[j + 1].into(), second[j + 1].into());
        let x0: [f64; C] = std::array::from_fn(|c| work[j][c] / d0);
        let x1: [f64; C] = std::array::from_fn(|c| (work[j + 1][c] - l10 * x0[c]) / d1);
        work[j] = x0;
        work[j + 1] = x1;
        for ((w, &a), &b) in work[j + 2..stride]
            .iter_mut()
            .zip(&first[j + 2..])
            .zip(&second[j + 2..])
        {
            let (a, b): (f64, f64) = (a.into(), b.into());
            for c in 0..C {
                w[c] = (w[c] - a * x0[c]) - b * x1[c];
            }
        }
        j += 2;
    }
    if j < size {
        let column = &values[j * stride..(j + 1) * stride];
        let diagonal: f64 = column[j].into();
        let x: [f64; C] = std::array::from_fn(|c| work[j][c] / diagonal);
        work[j] = x;
        for (w, &l) in work[j + 1..stride].iter_mut().zip(&column[j + 1..]) {
            let l: f64 = l.into();
            for c in 0..C {
                w[c] -= l * x[c];
            }
        }
    }
}

/// The backward sweep of one supernode's columns over its dense buffer `work`, last first,
/// two columns at a time: one pass over the rows below gives both columns' dot products with
/// every coordinate.
#[inline]
fn backward_columns<const C: usize, T: Value>(
    values: &[T],
    size: usize,
    stride: usize,
    work: &mut [[f64; C]],
) {
    let mut j = size;
    while j >= 2 {
        let (a, b) = (j - 2, j - 1);
        let first = &values[a * stride..(a + 1) * stride];
        let second = &values[b * stride..(b + 1) * stride];
        let (d0, l10, d1): (f64, f64, f64) = (first[a].into(), first[b].into(), second[b].into());
        let (upto, rest) = work.split_at_mut(j);
        let [sum0, sum1] = column_dots([&first[j..], &second[j..]], rest);
        let x1: [f64; C] = std::array::from_fn(|c| (upto[b][c] - sum1[c]) / d1);
        let x0: [f64; C] = std::array::from_fn(|c| (upto[a][c] - (sum0[c] + l10 * x1[c])) / d0);
        upto[b] = x1;
        upto[a] = x0;
        j -= 2;
    }
    if j == 1 {
        let column = &values[..stride];
        let diagonal: f64 = column[0].into();
        let (upto, rest) = work.split_at_mut(1);
        let [sum] = column_dots([&column[1..]], rest);
        upto[0] = std::array::from_fn(|c| (upto[0][c] - sum[c]) / diagonal);
    }
}

/// Σ column[k]·rows[k] for each of `K` columns and each coordinate, each in `PARTIAL_SUMS`
/// partial sums added in a fixed order.
#[inline]
fn column_dots<const K: usize, const C: usize, T: Value>(
    columns: [&[T]; K],
    rows: &[[f64; C]],
) -> [[f64; C]; K] {
    let mut partial = [[[0.0; PARTIAL_SUMS]; C]; K];
    let whole = rows.len() / PARTIAL_SUMS * PARTIAL_SUMS;
    for (chunk, ws) in rows[..whole].chunks_exact(PARTIAL_SUMS).enumerate() {
        for (partial, column) in partial.iter_mut().zip(&columns) {
            let ls = &column[chunk * PARTIAL_SUMS..(chunk + 1) * PARTIAL_SUMS];
            for q in 0..PARTIAL_SUMS {
                let l: f64 = ls[q].into();
                for c in 0..C {
                    partial[c][q] += l * ws[q][c];
                }
            }
        }
    }
    for (q, w) in rows[whole..].iter().enumerate() {
        for (partial, column) in partial.iter_mut().zip(&columns) {
            let l: f64 = column[whole + q].into();
            for c in 0..C {
                partial[c][q] += l * w[c];
            }
        }
    }
    partial.map(|columns| columns.map(add_partials))
}

/// The partial sums of a dot product added pairwise, in a fixed order.
fn add_partials(mut partial: [f64; PARTIAL_SUMS]) -> f64 {
    let mut width = PARTIAL_SUMS;
    while width > 1 {
        width /= 2;
        for q in 0..width {
            partial[q] += partial[q + width];
        }
    }
    partial[0]
}
