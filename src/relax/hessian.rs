//! The exact Hessian of the whole energy, springs and hinges (version 2), assembled as a
//! sparse matrix and factored by sparse Cholesky (faer, sequential: the same numbers on any
//! number of threads).
//!
//! A planar model has two coordinates per mass (its z never moves), any other three. The
//! pattern joins every pair of masses that share a spring or a hinge; its symbolic analysis
//! is made once per run and every factorization only refills the numbers. The fill-reducing
//! ordering is found on the masses' graph and each mass's coordinates kept together: the
//! coordinate graph is that graph with every node repeated d times, so minimum degree on the
//! masses' graph gives it a comparable fill, at a quarter (planar) of the ordering's work.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::perm::PermRef;
use faer::sparse::linalg::amd;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Par, Side};

use super::direct::{factor_llt, solve_llt};
use super::hinges::HingeKernel;
use crate::model::Model;

pub(crate) struct ExactHessian {
    dims: usize,
    pattern: SymbolicSparseColMat<u32>,
    symbolic: SymbolicCholesky<u32>,
    /// Every mass's distinct neighbours above it, sorted: `upper[upper_start[i]..upper_start[i + 1]]`.
    upper_start: Vec<u32>,
    upper: Vec<u32>,
    values: Vec<f64>,
    factor: Vec<f64>,
    right_side: Vec<f64>,
    buffer: MemBuffer,
}

impl ExactHessian {
    /// The pattern and its symbolic analysis; None if faer refuses (out of memory, in the
    /// ordering or the analysis, or more coordinates than u32 indexes).
    pub fn new(model: &Model, hinges: &HingeKernel, dims: usize) -> Option<ExactHessian> {
        let n = model.masses.len();
        let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(model.springs.len() + 3 * hinges.len());
        let mut pair = |p: u32, q: u32| {
            if p != q {
                pairs.push((p.min(q), p.max(q)));
            }
        };
        for (&a, &b) in model.springs.a.iter().zip(&model.springs.b) {
            pair(a, b);
        }
        for [a, b, c] in (0..hinges.len()).map(|h| hinges.masses(h)) {
            pair(a, b);
            pair(b, c);
            pair(a, c);
        }
        pairs.sort_unstable();
        pairs.dedup();
        let mut upper_start = Vec::with_capacity(n + 1);
        let upper: Vec<u32> = pairs.iter().map(|&(_, q)| q).collect();
        let mut at = 0;
        for i in 0..n as u32 {
            upper_start.push(at as u32);
            while at < pairs.len() && pairs[at].0 == i {
                at += 1;
            }
        }
        upper_start.push(at as u32);
        let size = dims * n;
        u32::try_from(size).ok()?;
        let mut column_pointers = Vec::with_capacity(size + 1);
        let mut rows = Vec::new();
        column_pointers.push(0u32);
        for i in 0..n {
            let neighbours = &upper[upper_start[i] as usize..upper_start[i + 1] as usize];
            for a in 0..dims {
                rows.extend((a..dims).map(|b| (dims * i + b) as u32));
                for &j in neighbours {
                    rows.extend((0..dims).map(|b| (dims * j as usize + b) as u32));
                }
                column_pointers.push(u32::try_from(rows.len()).ok()?);
            }
        }
        let pattern = SymbolicSparseColMat::new_checked(size, size, column_pointers, None, rows);
        let (forward, inverse) = block_ordering(&upper_start, &upper, dims)?;
        let symbolic = factorize_symbolic_cholesky(
            pattern.as_ref(),
            Side::Lower,
            SymmetricOrdering::Custom(PermRef::new_checked(&forward, &inverse, size)),
            CholeskySymbolicParams::default(),
        )
        .ok()?;
        let one_column = symbolic.solve_in_place_scratch::<f64>(1, Par::Seq);
        let factorization =
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
        let buffer = MemBuffer::try_new(factorization.or(one_column)).ok()?;
        Some(ExactHessian {
            dims,
            values: vec![0.0; pattern.row_idx().len()],
            pattern,
            symbolic,
            upper_start,
            upper,
            factor: Vec::new(),
            right_side: vec![0.0; size],
            buffer,
        })
    }

    /// Where column d·col + α's entries for mass `row` (≥ col) start in `values`, for α in
    /// 0..d: its diagonal block's lower part, or the d rows of a neighbour above.
    fn columns(&self, row: usize, col: usize) -> [usize; 3] {
        let d = self.dims;
        let pointers = self.pattern.col_ptr();
        let mut starts = [0; 3];
        if row == col {
            for (alpha, start) in starts.iter_mut().enumerate().take(d) {
                *start = pointers[d * col + alpha] as usize;
            }
            return starts;
        }
        let neighbours =
            &self.upper[self.upper_start[col] as usize..self.upper_start[col + 1] as usize];
        let rank = neighbours.partition_point(|&j| (j as usize) < row);
        for (alpha, start) in starts.iter_mut().enumerate().take(d) {
            *start = pointers[d * col + alpha] as usize + (d - alpha) + d * rank;
        }
        starts
    }

    /// Adds the block H_pq (rows of mass p, columns of mass q; its upper-left `size` ×
    /// `size` part) to the lower triangle.
    fn add(&mut self, p: usize, q: usize, block: &[[f64; 3]; 3], size: usize) {
        let starts = self.columns(p.max(q), p.min(q));
        for (beta, row) in block.iter().enumerate().take(size) {
            for (alpha, &v) in row.iter().enumerate().take(size) {
                // H[d·p + β][d·q + α]; above the diagonal it is stored as its mirror.
                let (r, c) = if p < q { (alpha, beta) } else { (beta, alpha) };
                if p == q {
                    if r >= c {
                        self.values[starts[c] + r - c] += v;
                    }
                } else {
                    self.values[starts[c] + r] += v;
                }
            }
        }
    }

    /// Assembles H(x) + shift·I, the exact Hessian of the springs and hinges at `positions`.
    pub fn assemble<const P: usize>(
        &mut self,
        model: &Model,
        hinges: &HingeKernel,
        positions: &[[f64; P]],
        shift: f64,
    ) {
        self.values.iter_mut().for_each(|v| *v = 0.0);
        let d = self.dims;
        let tiny = 1e-12 * model.params.wale_pitch;
        let s = &model.springs;
        for i in 0..s.len() {
            let (a, b) = (s.a[i] as usize, s.b[i] as usize);
            let (pa, pb) = (positions[a], positions[b]);
            // A point held as x, y is of a planar fabric: its z is its layer's.
            let z = |p: &[f64; P], m: usize| {
                if P == 3 {
                    p[P - 1]
                } else {
                    model.positions[m][2]
                }
            };
            let delta = [pb[0] - pa[0], pb[1] - pa[1], z(&pb, b) - z(&pa, a)];
            let length = (delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2]).sqrt();
            if length < tiny {
                continue;
            }
            // k·[(1 − L/l)·I + (L/l)·d̂d̂ᵀ]
            let ratio = s.rest[i] / length;
            let mut block = [[0.0; 3]; 3];
            for (r, row) in block.iter_mut().enumerate() {
                for (c, v) in row.iter_mut().enumerate() {
                    let identity = if r == c { 1.0 - ratio } else { 0.0 };
                    *v = s.k[i] * (identity + ratio * delta[r] * delta[c] / (length * length));
                }
            }
            let negative = block.map(|r| r.map(|v| -v));
            self.add(a, a, &block, d);
            self.add(b, b, &block, d);
            self.add(a.max(b), a.min(b), &negative, d);
        }
        for h in 0..hinges.len() {
            let Some(blocks) = hinges.hessian(h, positions) else {
                continue;
            };
            let [a, b, c] = hinges.masses(h).map(|m| m as usize);
            let order = [(a, a), (a, b), (a, c), (b, b), (b, c), (c, c)];
            for ((p, q), block) in order.into_iter().zip(&blocks) {
                let mut wide = [[0.0; 3]; 3];
                for r in 0..2 {
                    wide[r][..2].copy_from_slice(&block[r]);
                }
                self.add(p, q, &wide, 2);
            }
        }
        for i in 0..model.masses.len() {
            let starts = self.columns(i, i);
            for start in &starts[..d] {
                self.values[*start] += shift;
            }
        }
    }

    /// Factors the assembled matrix; false if it is not positive definite.
    pub fn factor(&mut self) -> bool {
        factor_llt(
            &self.symbolic,
            self.pattern.as_ref(),
            &self.values,
            &mut self.factor,
            &mut self.buffer,
        )
    }

    /// Coordinates per mass (2 on a planar model, else 3).
    pub fn dims(&self) -> usize {
        self.dims
    }

    /// y = A·x for the assembled matrix (stored as its lower triangle), in the flat order of
    /// the coordinates: column by column, so the sums have a fixed order.
    pub fn multiply(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        let pointers = self.pattern.col_ptr();
        let rows = self.pattern.row_idx();
        for (j, &xj) in x.iter().enumerate() {
            let range = pointers[j] as usize..pointers[j + 1] as usize;
            let mut mirror = 0.0;
            for (&r, &v) in rows[range.clone()].iter().zip(&self.values[range]) {
                let r = r as usize;
                y[r] += v * xj;
                if r != j {
                    mirror += v * x[r];
                }
            }
            y[j] += mirror;
        }
    }

    /// Solves the last factored system in place for a flat `column` (the held factor as a
    /// preconditioner, after the matrix was assembled anew).
    pub fn solve_flat(&mut self, column: &mut [f64]) {
        solve_llt(&self.symbolic, &self.factor, column, &mut self.buffer);
    }

    /// Solves the last factored system for `rhs` (forces, `P` ≥ the matrix's coordinates per
    /// mass), returning the step (z 0 where the matrix has none for a run in 3D).
    pub fn solve<const P: usize>(&mut self, rhs: &[[f64; P]]) -> Vec<[f64; P]> {
        let d = self.dims;
        debug_assert!(
            P >= d,
            "a run on x, y is planar, and a planar Hessian has x, y"
        );
        for (chunk, r) in self.right_side.chunks_exact_mut(d).zip(rhs) {
            chunk.copy_from_slice(&r[..d]);
        }
        solve_llt(
            &self.symbolic,
            &self.factor,
            &mut self.right_side,
            &mut self.buffer,
        );
        self.per_mass(&self.right_side)
    }

    /// A flat vector of this matrix's coordinates as one `P`-vector per mass (z = 0 where the
    /// matrix has two coordinates per mass and `P` is 3).
    pub fn per_mass<const P: usize>(&self, flat: &[f64]) -> Vec<[f64; P]> {
        let d = self.dims;
        flat.chunks_exact(d)
            .map(|c| {
                let mut v = [0.0; P];
                v[..d].copy_from_slice(c);
                v
            })
            .collect()
    }
}

/// The approximate minimum degree ordering of the masses' graph (each mass's neighbours above
/// it, `upper[upper_start[i]..upper_start[i + 1]]`), each mass expanded to its `dims`
/// coordinates in order: the forward and inverse permutations of the coordinates.
fn block_ordering(upper_start: &[u32], upper: &[u32], dims: usize) -> Option<(Vec<u32>, Vec<u32>)> {
    let n = upper_start.len() - 1;
    let graph = SymbolicSparseColMatRef::new_checked(n, n, upper_start, None, upper);
    let (mut masses, mut masses_inverse) = (vec![0u32; n], vec![0u32; n]);
    let mut buffer = MemBuffer::try_new(amd::order_scratch::<u32>(n, upper.len())).ok()?;
    amd::order(
        &mut masses,
        &mut masses_inverse,
        graph,
        amd::Control::default(),
        MemStack::new(&mut buffer),
    )
    .ok()?;
    let d = dims as u32;
    let forward: Vec<u32> = masses
        .iter()
        .flat_map(|&m| (0..d).map(move |alpha| d * m + alpha))
        .collect();
    let mut inverse = vec![0u32; forward.len()];
    for (k, &c) in forward.iter().enumerate() {
        inverse[c as usize] = k as u32;
    }
    Some((forward, inverse))
}
