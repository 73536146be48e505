//! Sparse Cholesky factorizations (faer, supernodal, sequential so the result is the same on
//! any number of threads): the LLᵀ factorization and solve that the exact Hessian uses
//! (`hessian.rs`), and the spring Laplacian of the local–global descent, solved by
//! `triangular` (every coordinate in one pass over its factor). A sparsity pattern depends
//! on the springs (and hinges) only, so its symbolic analysis (fill-reducing ordering,
//! supernodes) is done once per run and every later factorization only refills numbers.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymbolicCholeskyRaw,
    factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::traits::ComplexField;
use faer::{Conj, MatMut, Par, Side};

use super::Kernel;
use super::triangular::{self, Factor, Layout, Split};

/// A fabric whose z never moves: one lying in one plane z = const (a single-bed fabric: every
/// spring force lies in that plane), or one whose run holds x, y alone (a planar model).
pub(crate) fn is_flat<const D: usize>(positions: &[[f64; D]]) -> bool {
    D < 3 || positions.iter().all(|p| p[D - 1] == positions[0][D - 1])
}

/// The spring Laplacian's lower triangle, column by column: column i holds its diagonal, then
/// a row for every neighbour j > i, ascending.
struct LaplacianMatrix {
    pattern: SymbolicSparseColMat<u32>,
    symbolic: SymbolicCholesky<u32>,
    /// Where column i's entries start, for every mass.
    column_start: Vec<usize>,
    /// For every spring end (kernel order) from i to j > i: the rank of j among i's distinct
    /// upper neighbours; `u32::MAX` for ends with j ≤ i.
    end_rank: Vec<u32>,
    /// Distinct upper neighbours of every mass.
    upper: Vec<u32>,
    values: Vec<f64>,
    factor: Vec<f64>,
    buffer: MemBuffer,
}

impl LaplacianMatrix {
    /// The pattern, symbolic factorization and values of the spring Laplacian + shift·I.
    fn laplacian(kernel: &Kernel, shift: f64) -> Option<LaplacianMatrix> {
        let mut solver = LaplacianMatrix::new(kernel)?;
        solver.values.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..kernel.masses() {
            let column = solver.column_start[i];
            let mut diagonal = shift;
            for e in kernel.end_range(i) {
                let k = kernel.end_stiffness(e);
                diagonal += k;
                let rank = solver.end_rank[e];
                if rank != u32::MAX {
                    solver.values[column + 1 + rank as usize] -= k;
                }
            }
            solver.values[column] = diagonal;
        }
        Some(solver)
    }

    /// The pattern and its symbolic factorization; None when faer refuses (out of memory).
    fn new(kernel: &Kernel) -> Option<LaplacianMatrix> {
        let n = kernel.masses();
        let mut end_rank = vec![u32::MAX; kernel.ends()];
        let mut upper = Vec::with_capacity(n);
        let mut neighbours: Vec<(u32, usize)> = Vec::new();
        let mut distinct: Vec<u32> = Vec::new();
        let mut column_pointers = Vec::with_capacity(n + 1);
        let mut column_start = Vec::with_capacity(n);
        let mut rows = Vec::new();
        column_pointers.push(0u32);
        for i in 0..n {
            neighbours.clear();
            for e in kernel.end_range(i) {
                let j = kernel.end_other(e);
                if j as usize > i {
                    neighbours.push((j, e));
                }
            }
            neighbours.sort_unstable();
            distinct.clear();
            for &(j, e) in &neighbours {
                if distinct.last() != Some(&j) {
                    distinct.push(j);
                }
                end_rank[e] = (distinct.len() - 1) as u32;
            }
            upper.push(distinct.len() as u32);
            column_start.push(rows.len());
            rows.push(i as u32);
            rows.extend_from_slice(&distinct);
            column_pointers.push(u32::try_from(rows.len()).ok()?);
        }
        u32::try_from(n).ok()?;
        let pattern = SymbolicSparseColMat::new_checked(n, n, column_pointers, None, rows);
        // A Laplacian is solved by `triangular`, which reads the supernodal layout.
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
            ..Default::default()
        };
        let symbolic =
            factorize_symbolic_cholesky(pattern.as_ref(), Side::Lower, Default::default(), params)
                .ok()?;
        let buffer = scratch::<f64>(&symbolic)?;
        // The factor is allocated by the first factorization, after the caller has freed
        // what only the assembly needs.
        let values = vec![0.0; pattern.row_idx().len()];
        Some(LaplacianMatrix {
            pattern,
            symbolic,
            column_start,
            end_rank,
            upper,
            values,
            factor: Vec::new(),
            buffer,
        })
    }

    /// Factors the assembled `values`; false if they are not positive definite (or there is no
    /// memory for the factor).
    fn factor_values(&mut self) -> bool {
        factor_llt(
            &self.symbolic,
            self.pattern.as_ref(),
            &self.values,
            &mut self.factor,
            &mut self.buffer,
        )
    }

    /// Factors the assembled values and hands the factor over (the solver keeps none).
    fn factor_values_in_f64(&mut self) -> Option<Vec<f64>> {
        if self.buffer.is_empty() {
            self.buffer = scratch::<f64>(&self.symbolic)?;
        }
        self.factor_values()
            .then(|| std::mem::take(&mut self.factor))
    }

    /// Factors the assembled values with faer's f32 arithmetic: the factor and the scratch
    /// take half the memory of an f64 factorization, which is the peak of a run above
    /// `DescentParams::narrow_laplacian_above_masses` masses (the f64 matrix stays, for the fallback). None if f32
    /// does not keep it positive definite (then the caller factors in f64 and rounds).
    fn factor_values_in_f32(&mut self) -> Option<Numbers> {
        let values: Vec<f32> = self.values.iter().map(|&v| v as f32).collect();
        // The f64 scratch goes while the f32 one serves; an f64 factorization makes it again.
        self.buffer = MemBuffer::new(StackReq::EMPTY);
        let mut buffer = scratch::<f32>(&self.symbolic)?;
        let len = self.symbolic.len_val();
        let mut packed: Vec<f64> = Vec::new();
        packed.try_reserve_exact(len.div_ceil(2)).ok()?;
        packed.resize(len.div_ceil(2), 0.0);
        let numbers = &mut bytemuck::cast_slice_mut::<f64, f32>(&mut packed)[..len];
        let matrix = SparseColMatRef::new(self.pattern.as_ref(), &values);
        self.symbolic
            .factorize_numeric_llt::<f32>(
                numbers,
                matrix,
                Side::Lower,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut buffer),
                Default::default(),
            )
            .ok()?;
        numbers
            .iter()
            .all(|v| v.is_finite())
            .then_some(Numbers::Narrow { packed, len })
    }
}

/// Factors the lower triangle `values` (on `pattern`) into `factor`, sequentially so that the
/// numbers do not depend on the thread count; false if it is not positive definite, the factor
/// is not finite, or there is no memory for it.
pub(crate) fn factor_llt(
    symbolic: &SymbolicCholesky<u32>,
    pattern: SymbolicSparseColMatRef<'_, u32>,
    values: &[f64],
    factor: &mut Vec<f64>,
    buffer: &mut MemBuffer,
) -> bool {
    let len = symbolic.len_val();
    if factor.len() != len {
        if factor.try_reserve_exact(len).is_err() {
            return false;
        }
        factor.resize(len, 0.0);
    }
    let matrix = SparseColMatRef::new(pattern, values);
    let result = symbolic.factorize_numeric_llt::<f64>(
        factor,
        matrix,
        Side::Lower,
        LltRegularization::default(),
        Par::Seq,
        MemStack::new(buffer),
        Default::default(),
    );
    result.is_ok() && factor.iter().all(|v| v.is_finite())
}

/// Solves L·Lᵀ·x = `column` in place with a factor made by `factor_llt`.
pub(crate) fn solve_llt(
    symbolic: &SymbolicCholesky<u32>,
    factor: &[f64],
    column: &mut [f64],
    buffer: &mut MemBuffer,
) {
    let rows = column.len();
    let column = MatMut::from_column_major_slice_mut(column, rows, 1);
    LltRef::<'_, u32, f64>::new(symbolic, factor).solve_in_place_with_conj(
        Conj::No,
        column,
        Par::Seq,
        MemStack::new(buffer),
    );
}

/// Scratch for faer's factorization and for solving one column, in `T`.
fn scratch<T: ComplexField>(symbolic: &SymbolicCholesky<u32>) -> Option<MemBuffer> {
    let one_column = symbolic.solve_in_place_scratch::<T>(1, Par::Seq);
    let factorization = symbolic.factorize_numeric_llt_scratch::<T>(Par::Seq, Default::default());
    MemBuffer::try_new(factorization.or(one_column)).ok()
}

/// The spring Laplacian L + shift·I, L = Σ k·(e_i − e_j)(e_i − e_j)ᵀ over springs,
/// factored: it does not depend on the positions, so one factorization serves a whole
/// local–global descent (`anderson`). It keeps only what its solves read: the factor in
/// the compact layout of `triangular`, its order, and its elimination tree's split.
pub(crate) struct Laplacian {
    layout: Layout,
    split: Option<Split>,
    /// Row k of the factor is mass `order[k]`; mass i is row `place[i]`.
    order: Vec<u32>,
    place: Vec<u32>,
    numbers: Numbers,
    /// Right-hand sides in the factor's order, all coordinates of a mass together.
    permuted: Vec<[f64; 3]>,
    /// Each subtree's updates of the rows above it (`triangular::solve`).
    deltas: Vec<Vec<[f64; 3]>>,
}

/// How a Laplacian is factored.
#[derive(Clone, Copy, Debug)]
enum Arithmetic {
    F64,
    /// faer's f32 factorization.
    F32,
    /// f64, then the numbers rounded to f32.
    RoundedF64,
}

/// A factor's numbers: faer's f64, or f32 (faer's f32 factorization, or f64 rounded).
enum Numbers {
    Wide(Vec<f64>),
    /// `len` f32 numbers packed two to an f64.
    Narrow {
        packed: Vec<f64>,
        len: usize,
    },
}

impl Numbers {
    /// The numbers rounded to f32, written over the f64 ones in their own memory so that the
    /// two are never alive together: number k goes to bytes 4k..4k+4, which only numbers up
    /// to k/2 (already read) occupied.
    fn narrow(mut wide: Vec<f64>) -> Numbers {
        let len = wide.len();
        let bytes: &mut [u8] = bytemuck::cast_slice_mut(&mut wide[..]);
        for k in 0..len {
            let value = f64::from_ne_bytes(std::array::from_fn(|b| bytes[8 * k + b]));
            bytes[4 * k..4 * k + 4].copy_from_slice(&(value as f32).to_ne_bytes());
        }
        wide.truncate(len.div_ceil(2));
        wide.shrink_to_fit();
        Numbers::Narrow { packed: wide, len }
    }
}

impl Laplacian {
    /// Assembles and factors L + shift·I, its numbers kept in f32 if `narrow`. None when faer
    /// refuses (out of memory), the matrix is not positive definite, or the factor is not
    /// supernodal.
    pub fn new(kernel: &Kernel, shift: f64, narrow: bool) -> Option<Laplacian> {
        use Arithmetic::*;
        Laplacian::factored(
            kernel,
            shift,
            if narrow { &[F32, RoundedF64] } else { &[F64] },
        )
    }

    /// Assembles L + shift·I and factors it in the first of `arithmetics` that keeps it
    /// positive definite.
    fn factored(kernel: &Kernel, shift: f64, arithmetics: &[Arithmetic]) -> Option<Laplacian> {
        let mut solver = LaplacianMatrix::laplacian(kernel, shift)?;
        // What only the assembly needed goes before the factor is made (the peak), and what
        // only the solves need is made after.
        solver.end_rank = Vec::new();
        solver.upper = Vec::new();
        solver.column_start = Vec::new();
        let numbers = arithmetics.iter().find_map(|arithmetic| match arithmetic {
            Arithmetic::F64 => solver.factor_values_in_f64().map(Numbers::Wide),
            Arithmetic::F32 => solver.factor_values_in_f32(),
            Arithmetic::RoundedF64 => solver.factor_values_in_f64().map(Numbers::narrow),
        })?;
        let (SymbolicCholeskyRaw::Supernodal(symbolic), Some(perm)) =
            (solver.symbolic.raw(), solver.symbolic.perm())
        else {
            return None;
        };
        let layout = Layout::new(symbolic)?;
        let (order, place) = (perm.arrays().0.to_vec(), perm.arrays().1.to_vec());
        drop(solver);
        let split = Split::new(&layout);
        Some(Laplacian {
            layout,
            split,
            order,
            place,
            numbers,
            permuted: Vec::new(),
            deltas: Vec::new(),
        })
    }

    /// Solves (L + shift·I)·x = rhs for the first `D` coordinates of every mass, into `out`.
    pub fn solve_into<const D: usize, const P: usize>(
        &mut self,
        rhs: &[[f64; P]],
        out: &mut [[f64; D]],
    ) {
        self.solve_permuted::<D, P>(rhs);
        for (o, &row) in out.iter_mut().zip(&self.place) {
            o.copy_from_slice(&self.permuted[row as usize][..D]);
        }
    }

    /// Solves for the first `C` coordinates of `rhs` into `permuted`, in the factor's order:
    /// the supernodal factor is read once per sweep for all of them. The solve is bound by
    /// reading the factor (at 10⁶ masses 66 numbers per mass), so this is faster than one
    /// coordinate per thread, each reading all of it (measured in docs/performance.md).
    fn solve_permuted<const C: usize, const P: usize>(&mut self, rhs: &[[f64; P]]) {
        self.permuted.clear();
        self.permuted.extend(self.order.iter().map(|&mass| {
            let r = &rhs[mass as usize];
            std::array::from_fn(|c| if c < P { r[c] } else { 0.0 })
        }));
        let (split, permuted, deltas) = (self.split.as_ref(), &mut self.permuted, &mut self.deltas);
        match &self.numbers {
            Numbers::Wide(values) => {
                let factor = Factor::new(&self.layout, values);
                triangular::solve::<C, _>(factor, split, permuted, deltas);
            }
            Numbers::Narrow { packed, len } => {
                let values: &[f32] = bytemuck::cast_slice(packed);
                let factor = Factor::new(&self.layout, &values[..*len]);
                triangular::solve::<C, _>(factor, split, permuted, deltas);
            }
        }
    }
}

/// The spring Laplacian factored in f64, solved two ways for `benches/triangular.rs`: by
/// `triangular`'s sweeps (what the descent uses) and by faer's own supernodal solve with a
/// multi-column right-hand side. Not part of the relaxation.
#[doc(hidden)]
pub struct LaplacianSolves {
    own: Laplacian,
    faer: LaplacianMatrix,
    /// `own`'s two-coordinate result, reused.
    two: Vec<[f64; 2]>,
    columns: Vec<f64>,
    /// faer's scratch for three columns (enough for two).
    solve_buffer: MemBuffer,
}

impl LaplacianSolves {
    /// Factors L + shift·I twice (once in each layout); None where `Laplacian::new` is.
    pub fn new(kernel: &Kernel, shift: f64) -> Option<LaplacianSolves> {
        let own = Laplacian::factored(kernel, shift, &[Arithmetic::F64])?;
        let mut faer = LaplacianMatrix::laplacian(kernel, shift)?;
        faer.factor = faer.factor_values_in_f64()?;
        let need = faer.symbolic.solve_in_place_scratch::<f64>(3, Par::Seq);
        Some(LaplacianSolves {
            own,
            faer,
            two: Vec::new(),
            columns: Vec::new(),
            solve_buffer: MemBuffer::try_new(need).ok()?,
        })
    }

    /// `triangular`'s solve of the first `coordinates` (2 or 3) coordinates into `out`.
    pub fn own(&mut self, rhs: &[[f64; 3]], out: &mut [[f64; 3]], coordinates: usize) {
        if coordinates == 2 {
            self.two.resize(rhs.len(), [0.0; 2]);
            self.own.solve_into::<2, 3>(rhs, &mut self.two);
            for ((o, t), r) in out.iter_mut().zip(&self.two).zip(rhs) {
                *o = [t[0], t[1], r[2]];
            }
        } else {
            self.own.solve_into::<3, 3>(rhs, out);
        }
    }

    /// faer's solve of the first `coordinates` coordinates as one n × `coordinates`
    /// right-hand side (faer permutes it itself), into `out`.
    pub fn faer(&mut self, rhs: &[[f64; 3]], out: &mut [[f64; 3]], coordinates: usize) {
        let n = rhs.len();
        self.columns.clear();
        for c in 0..coordinates {
            self.columns.extend(rhs.iter().map(|r| r[c]));
        }
        let columns = MatMut::from_column_major_slice_mut(&mut self.columns, n, coordinates);
        LltRef::<'_, u32, f64>::new(&self.faer.symbolic, &self.faer.factor)
            .solve_in_place_with_conj(
                Conj::No,
                columns,
                Par::Seq,
                MemStack::new(&mut self.solve_buffer),
            );
        for (i, (o, r)) in out.iter_mut().zip(rhs).enumerate() {
            *o = *r;
            for (c, value) in o.iter_mut().enumerate().take(coordinates) {
                *value = self.columns[c * n + i];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::relax::test_support::model;

    #[test]
    fn the_laplacian_factor_solves_the_spring_laplacian() {
        // A small double-bed example, and a sheet wide enough that its elimination tree is
        // cut into subtrees solved in parallel; factored in f64, in f32, and in f64 rounded to
        // f32 (to within the rounding of its numbers).
        let sheet = "wales 60\nyarn a\nrepeat 30 {\n  row a front \"K\" * 60\n  row a front \"KKKT\" * 15\n}\n";
        for (text, parallel) in [
            (include_str!("../../examples/birdseye_jacquard.knit"), false),
            (sheet, true),
        ] {
            let model = model(text);
            let kernel = Kernel::new(&model);
            let shift = 1e-3;
            for (arithmetic, within) in [
                (Arithmetic::F64, 1e-9),
                // Measured: 1.4–1.7e-3 (f32 arithmetic), 2–3e-4 (rounded), 3e-12 (f64).
                (Arithmetic::F32, 1e-2),
                (Arithmetic::RoundedF64, 1e-3),
            ] {
                let mut laplacian = Laplacian::factored(&kernel, shift, &[arithmetic]).unwrap();
                let narrow = !matches!(arithmetic, Arithmetic::F64);
                assert_eq!(matches!(laplacian.numbers, Numbers::Narrow { .. }), narrow);
                if parallel {
                    assert!(laplacian.split.is_some());
                }
                let n = kernel.masses();
                let rhs: Vec<[f64; 3]> = (0..n)
                    .map(|i| [(i as f64).sin(), (i as f64).cos(), 0.5 - (i % 3) as f64])
                    .collect();
                let mut x = vec![[0.0; 3]; n];
                laplacian.solve_into::<3, 3>(&rhs, &mut x);
                let mut worst: f64 = 0.0;
                for i in 0..n {
                    // (L·x)_i = Σ over i's spring ends of k·(x_i − x_j).
                    let mut back = x[i].map(|v| shift * v);
                    for e in kernel.end_range(i) {
                        let j = kernel.end_other(e) as usize;
                        let k = kernel.end_stiffness(e);
                        for c in 0..3 {
                            back[c] += k * (x[i][c] - x[j][c]);
                        }
                    }
                    for c in 0..3 {
                        worst = worst.max((back[c] - rhs[i][c]).abs());
                    }
                }
                assert!(worst < within, "{arithmetic:?}: residual {worst}");
                if narrow {
                    assert!(worst > 1e-12, "an f32 factor cannot solve to {worst}");
                }
                // Two coordinates are the first two of three.
                let mut into = vec![[0.0; 2]; n];
                laplacian.solve_into::<2, 3>(&rhs, &mut into);
                assert!(into.iter().zip(&x).all(|(a, b)| a[..] == b[..2]));
                // The same numbers on one thread.
                let mut z = vec![[0.0; 3]; n];
                crate::relax::test_support::pool(1)
                    .install(|| laplacian.solve_into::<3, 3>(&rhs, &mut z));
                assert_eq!(z, x);
            }
        }
    }

    #[test]
    fn numbers_narrowed_in_place_are_the_f64_numbers_rounded() {
        for len in [0, 1, 2, 7, 1000] {
            let wide: Vec<f64> = (0..len).map(|k| (k as f64 * 0.7).sin() * 1e3).collect();
            let Numbers::Narrow { packed, len: kept } = Numbers::narrow(wide.clone()) else {
                unreachable!("narrow narrows")
            };
            assert_eq!(kept, len);
            assert_eq!(packed.len(), len.div_ceil(2));
            let narrow: &[f32] = bytemuck::cast_slice(&packed);
            let rounded: Vec<f32> = wide.iter().map(|&v| v as f32).collect();
            assert_eq!(&narrow[..len], &rounded[..]);
        }
    }

    #[test]
    fn the_own_and_faers_laplacian_solves_agree() {
        let model = model(
            "wales 12\nyarn a\nrepeat 6 {\n  row a front \"KKKT\" * 3\n  row a front \"K\" * 12\n}\n",
        );
        let kernel = Kernel::new(&model);
        let mut solves = LaplacianSolves::new(&kernel, 1e-3).unwrap();
        let rhs: Vec<[f64; 3]> = (0..model.masses.len())
            .map(|i| [(i as f64).sin(), (2.0 * i as f64).cos(), 0.5])
            .collect();
        for columns in [2, 3] {
            let (mut own, mut faer) = (vec![[0.0; 3]; rhs.len()], vec![[0.0; 3]; rhs.len()]);
            solves.own(&rhs, &mut own, columns);
            solves.faer(&rhs, &mut faer, columns);
            let largest = own.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            for (a, b) in own.iter().flatten().zip(faer.iter().flatten()) {
                assert!((a - b).abs() <= 1e-10 * largest, "{a} against {b}");
            }
            assert!(largest > 0.0);
        }
    }
}
