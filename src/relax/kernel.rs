//! The force kernel, on the model's adjacency (each mass's spring ends in one contiguous run:
//! the other mass and the spring), so the gather for one mass reads one run. Forces are
//! summed per mass, so each mass's sum has a fixed order and the result is the same on any
//! number of threads; they are made in two passes (`tensions`: each spring's tension once,
//! then each mass's sum). The first pass takes four springs at a time, in AVX2 registers where
//! the processor has them; the portable path computes the same lanes in the same order, so
//! either gives the same finite numbers on any processor.

use rayon::prelude::*;

use crate::model::{Model, Springs};

mod tensions;

/// Above this many masses the dot products run on rayon's threads. Their sums (and the
/// energy's) are taken in fixed chunks, so the split does not change a number.
pub const PARALLEL_THRESHOLD: usize = 20_000;
/// Above this many masses the per-mass loops (forces, time steps) run on
/// rayon's threads, in tasks of `MAP_CHUNK` masses. Each mass's result is computed the same
/// way wherever it runs, so these may be chosen for speed alone (docs/performance.md, "Force
/// kernel").
pub const MAP_PARALLEL_THRESHOLD: usize = 4_000;
const MAP_CHUNK: usize = 1024;

/// `update(i, &mut out[i])` for every mass i, on rayon's threads from `MAP_PARALLEL_THRESHOLD`
/// masses: each mass on its own, so the split cannot change a number.
pub(crate) fn for_each_mass<T: Send>(out: &mut [T], update: impl Fn(usize, &mut T) + Sync) {
    let chunk = |(c, out): (usize, &mut [T])| {
        for (k, o) in out.iter_mut().enumerate() {
            update(c * MAP_CHUNK + k, o);
        }
    };
    if out.len() < MAP_PARALLEL_THRESHOLD {
        out.chunks_mut(MAP_CHUNK).enumerate().for_each(chunk);
    } else {
        out.par_chunks_mut(MAP_CHUNK).enumerate().for_each(chunk);
    }
}

pub struct Kernel<'m> {
    /// The model's adjacency, read in place: where each mass's ends start, and each end's
    /// other mass and spring (8 bytes per end; the spring's stiffness and rest length are
    /// read only by the first pass, once per spring).
    offsets: &'m [u32],
    other: &'m [u32],
    end_spring: &'m [u32],
    /// Springs shorter than this exert no force (MODEL.md §4: 1e-12·p).
    tiny: f64,
    /// One unit of yarn tension, k_y·p, the residual's scale.
    unit_force: f64,
    /// Whether the processor has AVX2, for the forces' first pass and the Hessian product.
    #[cfg(target_arch = "x86_64")]
    avx2: bool,
    /// The model's springs, for the forces' first pass (`tensions`).
    springs: &'m Springs,
    /// Every mass's z in the model where its masses do not share one (a fabric in two layers):
    /// positions held as x, y are at these z, so a spring between the layers is longer by their
    /// gap. Empty on a fabric in one layer, whose z differences are 0.
    layer_z: Vec<f64>,
    /// Every spring's tension at the positions being evaluated (see `tensions`).
    scale: std::sync::Mutex<Vec<f64>>,
}

/// The lanes of the forces' sums, and springs at a time in their first pass: four doubles
/// fill an AVX2 register.
const LANES: usize = 4;

/// Forces and what was learned computing them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ForceReport {
    /// Largest |F_i| (|F_i|² in the reports of chunks being merged, see `ForceReport::note`).
    pub max_force: f64,
    /// The mass with the largest force.
    pub worst_mass: usize,
    /// Spring ends skipped for being shorter than 1e-12·p.
    pub zero_length: usize,
}

impl<'m> Kernel<'m> {
    pub fn new(model: &'m Model) -> Kernel<'m> {
        let adjacency = &model.adjacency;
        Kernel {
            offsets: &adjacency.offsets,
            other: &adjacency.other,
            end_spring: &adjacency.spring,
            tiny: 1e-12 * model.params.wale_pitch,
            unit_force: model.params.k_yarn * model.params.wale_pitch,
            #[cfg(target_arch = "x86_64")]
            avx2: std::is_x86_feature_detected!("avx2"),
            springs: &model.springs,
            layer_z: if !super::direct::is_flat(&model.positions) {
                model.positions.iter().map(|p| p[2]).collect()
            } else {
                Vec::new()
            },
            scale: std::sync::Mutex::new(vec![0.0; model.springs.k.len()]),
        }
    }

    pub fn masses(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Spring ends (twice the springs).
    pub fn ends(&self) -> usize {
        self.other.len()
    }

    /// ρ for a largest force: relative to one unit of yarn tension.
    pub fn residual(&self, max_force: f64) -> f64 {
        max_force / self.unit_force
    }

    /// k_y, the yarn's stiffness: the unit of the solvers' shifts, from the residual's unit
    /// k_y·p.
    pub fn k_yarn(&self, wale_pitch: f64) -> f64 {
        self.residual(1.0).recip() / wale_pitch
    }

    /// Σ_j 2·k_ij for every mass i: the Gershgorin bound on the stiffness matrix's largest
    /// eigenvalue is the largest of them.
    pub fn stiffness_rows(&self) -> Vec<f64> {
        (0..self.masses())
            .map(|i| {
                self.end_range(i)
                    .map(|e| 2.0 * self.end_stiffness(e))
                    .sum::<f64>()
            })
            .collect()
    }

    /// Net spring force on every mass, written into `forces`.
    pub fn forces<const D: usize>(
        &self,
        positions: &[[f64; D]],
        forces: &mut [[f64; D]],
    ) -> ForceReport {
        self.forces_then(positions, forces, &mut [], |_, _, _: &mut ()| {})
    }

    /// `forces`, and `then(i, force, &mut out[i])` for every mass in the same pass, after each
    /// chunk's forces (unless `out` is empty): Verlet's update of a mass needs only its own
    /// force, and one pass instead of two saves a sweep over memory and a round of rayon's
    /// threads every step.
    pub fn forces_then<T: Send, const D: usize>(
        &self,
        positions: &[[f64; D]],
        forces: &mut [[f64; D]],
        out: &mut [T],
        then: impl Fn(usize, &[f64; D], &mut T) + Sync,
    ) -> ForceReport {
        self.forces_adjusted_then::<false, T, D>(positions, forces, |_, _| {}, out, then)
            .0
    }

    /// `forces_then` with `adjust(i, &mut F_i)` applied to each mass's spring force before it
    /// is counted and handed to `then`: the other forces of a mass (its hinges, the planar
    /// projection) join in the same pass over the masses. With `ENERGY` it also returns the
    /// springs' energy at `positions` (`Kernel::energy`'s number), else 0.
    pub(crate) fn forces_adjusted_then<const ENERGY: bool, T: Send, const D: usize>(
        &self,
        positions: &[[f64; D]],
        forces: &mut [[f64; D]],
        adjust: impl Fn(usize, &mut [f64; D]) + Sync,
        out: &mut [T],
        then: impl Fn(usize, &[f64; D], &mut T) + Sync,
    ) -> (ForceReport, f64) {
        let n = self.masses();
        assert!(out.is_empty() || out.len() == n, "one output per mass");
        let merge = ForceReport::merge;
        let measured = self.measure::<ENERGY, D>(positions);
        let chunk = |start: usize, forces: &mut [[f64; D]], out: &mut [T]| {
            let report = self.sum_tensions_in(&measured, start, positions, forces, &adjust);
            for (k, o) in out.iter_mut().enumerate() {
                then(start + k, &forces[k], o);
            }
            report
        };
        let mut report = if n < MAP_PARALLEL_THRESHOLD {
            chunk(0, &mut forces[..n], out)
        } else if out.is_empty() {
            forces[..n]
                .par_chunks_mut(MAP_CHUNK)
                .enumerate()
                .map(|(c, f)| chunk(c * MAP_CHUNK, f, &mut []))
                .reduce(ForceReport::default, merge)
        } else {
            forces[..n]
                .par_chunks_mut(MAP_CHUNK)
                .zip(out[..n].par_chunks_mut(MAP_CHUNK))
                .enumerate()
                .map(|(c, (f, o))| chunk(c * MAP_CHUNK, f, o))
                .reduce(ForceReport::default, merge)
        };
        // The masses were compared by |F|² (see `ForceReport::note`).
        report.max_force = report.max_force.sqrt();
        report.zero_length = measured.skipped;
        (report, measured.energy)
    }

    /// Elastic energy Σ ½·k·(|d| − L)², each spring counted once, summed by the forces' first
    /// pass (so the same number a force evaluation with energy reports).
    pub fn energy<const D: usize>(&self, positions: &[[f64; D]]) -> f64 {
        self.measure::<true, D>(positions).energy
    }

    /// The largest relative move of the two ends of any spring under the displacement `step`
    /// (what can fold a fabric; a rigid translation moves no spring).
    pub fn largest_relative_move<const D: usize>(&self, step: &[[f64; D]]) -> f64 {
        let part = |range: std::ops::Range<usize>| -> f64 {
            let mut largest = 0.0f64;
            for i in range {
                let a = step[i];
                for e in self.end_range(i) {
                    let b = step[self.other[e] as usize];
                    let squared: f64 = (0..D).map(|c| (b[c] - a[c]) * (b[c] - a[c])).sum();
                    largest = largest.max(squared);
                }
            }
            largest
        };
        let n = self.masses();
        let squared = if n < MAP_PARALLEL_THRESHOLD {
            part(0..n)
        } else {
            // A maximum is exact: any chunking gives the same.
            (0..n.div_ceil(MAP_CHUNK))
                .into_par_iter()
                .map(|c| part(c * MAP_CHUNK..((c + 1) * MAP_CHUNK).min(n)))
                .reduce(|| 0.0, f64::max)
        };
        squared.sqrt()
    }

    /// The spring ends of mass `i`, as indices for `end_other` and `end_stiffness`.
    pub fn end_range(&self, i: usize) -> std::ops::Range<usize> {
        self.offsets[i] as usize..self.offsets[i + 1] as usize
    }

    /// The stiffness of the spring of end `e`.
    pub fn end_stiffness(&self, e: usize) -> f64 {
        self.springs.k[self.end_spring[e] as usize]
    }

    /// The mass at the other end of spring end `e`.
    pub fn end_other(&self, e: usize) -> u32 {
        self.other[e]
    }
}

impl ForceReport {
    /// Two chunks' reports, the earlier masses' first (largest |F|² kept as in `note`).
    fn merge(a: ForceReport, b: ForceReport) -> ForceReport {
        let later = worse(b.max_force, a.max_force);
        ForceReport {
            max_force: if later { b.max_force } else { a.max_force },
            worst_mass: if later { b.worst_mass } else { a.worst_mass },
            zero_length: a.zero_length + b.zero_length,
        }
    }

    /// Counts mass `i`'s force `value` in (the zero-length ends are counted by the forces'
    /// first pass). While the masses are counted, `max_force` holds the largest |F|²: the square
    /// root is taken once, at the end, not per mass. The square root never
    /// decreases, so the largest force is the same number either way; of two masses whose |F|
    /// round to the same number, the one with the larger |F|² is the worst.
    #[inline(always)]
    fn note<const D: usize>(&mut self, i: usize, value: [f64; D]) {
        let squared: f64 = value.iter().map(|v| v * v).sum();
        if worse(squared, self.max_force) {
            self.max_force = squared;
            self.worst_mass = i;
        }
    }
}

/// True when `candidate` should replace `current` as the largest force; a NaN always does, so
/// that a non-finite force is reported with its mass.
fn worse(candidate: f64, current: f64) -> bool {
    candidate.is_nan() || candidate > current
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::relax::test_support::{model, perturbed};

    /// A double-bed model with tucks and floats (every kind of spring) at perturbed positions,
    /// with one spring made zero-length.
    fn case() -> (Model, Vec<[f64; 3]>) {
        let model = model(include_str!("../../examples/birdseye_jacquard.knit"));
        let mut positions = perturbed(&model);
        let (a, b) = (model.springs.a[0] as usize, model.springs.b[0] as usize);
        positions[b] = positions[a];
        (model, positions)
    }

    /// Asserts that `forces` are, bit for bit, each end's own tension (as if the spring were
    /// seen from that end only) times its d, summed in four lanes of every fourth end, the
    /// lanes added pairwise, though the kernel computes each spring's tension once, from one of
    /// its ends. Returns the ends shorter than `tiny`.
    fn assert_lane_sums(kernel: &Kernel, positions: &[[f64; 3]], forces: &[[f64; 3]]) -> usize {
        let mut short = 0;
        for (i, f) in forces.iter().enumerate() {
            let x = positions[i];
            let mut lanes = [[0.0f64; 3]; LANES];
            for (n, e) in kernel.end_range(i).enumerate() {
                let y = positions[kernel.end_other(e) as usize];
                let d = [0, 1, 2].map(|c| y[c] - x[c]);
                let length = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                let spring = kernel.end_spring[e] as usize;
                let (k, rest) = (kernel.springs.k[spring], kernel.springs.rest[spring]);
                let tension = k * (length - rest) / length;
                let scale = if length < kernel.tiny { 0.0 } else { tension };
                short += usize::from(length < kernel.tiny);
                for c in 0..3 {
                    lanes[n % LANES][c] += scale * d[c];
                }
            }
            let expected =
                [0, 1, 2].map(|c| (lanes[0][c] + lanes[1][c]) + (lanes[2][c] + lanes[3][c]));
            assert_eq!(f.map(f64::to_bits), expected.map(f64::to_bits), "mass {i}");
        }
        short
    }

    /// Above the parallel threshold, with springs for several tasks of the first pass and a
    /// count that is not a multiple of four, the last spring zero-length (so in the scalar
    /// remainder): every chunk and the remainder are measured where they belong, on one and two
    /// threads, and an evaluation inside another's update gets the same numbers.
    #[test]
    fn the_first_pass_covers_every_chunk_and_the_remainder() {
        let model = model(
            "wales 81\nyarn a\nyarn b\nrepeat 30 {\n  row a front \"K\" * 81\n  row b front \"KKT\" * 27\n}\nrow a front \"K\" * 81\n",
        );
        let kernel = Kernel::new(&model);
        let springs = model.springs.k.len();
        assert!(kernel.masses() >= MAP_PARALLEL_THRESHOLD);
        assert!(springs > 2 * tensions::SPRING_CHUNK);
        assert_ne!(springs % LANES, 0, "a scalar remainder");
        let mut positions = perturbed(&model);
        let last = springs - 1;
        positions[model.springs.b[last] as usize] = positions[model.springs.a[last] as usize];
        for threads in [1, 2] {
            let pool = crate::relax::test_support::pool(threads);
            let mut forces = vec![[0.0; 3]; positions.len()];
            let report = pool.install(|| kernel.forces(&positions, &mut forces));
            let energy = pool.install(|| kernel.energy(&positions));
            assert_eq!(
                energy.to_bits(),
                chunked_energy(&model, &positions).to_bits()
            );
            let short = assert_lane_sums(&kernel, &positions, &forces);
            // Both ends of the last spring, and of any other between the same two masses.
            assert!(short >= 2);
            assert_eq!(report.zero_length, short, "{threads} threads");
        }
        // The kernel's buffer is held by the outer evaluation: the inner one makes its own.
        let mut outer = vec![[0.0; 3]; positions.len()];
        let mut inner = vec![[[0.0; 3]; 1]; positions.len()];
        kernel.forces_then(&positions, &mut outer, &mut inner, |i, _, inner| {
            if i == 0 {
                let mut all = vec![[0.0; 3]; positions.len()];
                kernel.forces(&positions, &mut all);
                inner[0] = all[positions.len() - 1];
            }
        });
        assert_eq!(inner[0][0], outer[positions.len() - 1]);
    }

    #[test]
    fn the_lanes_sum_every_end_once() {
        let (model, positions) = case();
        let kernel = Kernel::new(&model);
        let ends = |i: usize| kernel.end_range(i).len();
        // Masses with several groups of lanes, and with a last group not full.
        assert!((0..positions.len()).any(|i| ends(i) > LANES));
        assert!((0..positions.len()).any(|i| ends(i) % LANES != 0));
        let mut forces = vec![[0.0; 3]; positions.len()];
        let report = kernel.forces(&positions, &mut forces);
        assert_eq!(report.zero_length, 2, "both ends of the zero-length spring");
        assert_eq!(assert_lane_sums(&kernel, &positions, &forces), 2);
        let magnitude = |f: &[f64; 3]| (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
        assert_eq!(
            report.max_force,
            forces.iter().map(magnitude).fold(0.0, f64::max)
        );
        assert_eq!(magnitude(&forces[report.worst_mass]), report.max_force);
    }

    /// Σ ½·k·(l − L)² spring by spring, in chunks of the first pass's size added in order:
    /// what `Kernel::energy` must give on any thread count.
    fn chunked_energy(model: &Model, positions: &[[f64; 3]]) -> f64 {
        let springs = &model.springs;
        let mut total = 0.0;
        for chunk in (0..springs.k.len()).step_by(tensions::SPRING_CHUNK) {
            let mut sum = 0.0;
            for s in chunk..(chunk + tensions::SPRING_CHUNK).min(springs.k.len()) {
                let (x, y) = (
                    positions[springs.a[s] as usize],
                    positions[springs.b[s] as usize],
                );
                let d = [y[0] - x[0], y[1] - x[1], y[2] - x[2]];
                let stretch = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() - springs.rest[s];
                sum += (0.5 * springs.k[s]) * (stretch * stretch);
            }
            total += sum;
        }
        total
    }

    /// A force evaluation with energy gives the forces of one without, and `energy`'s number.
    #[test]
    fn the_forces_pass_sums_the_energy_of_the_springs() {
        let (model, positions) = case();
        let kernel = Kernel::new(&model);
        let mut plain = vec![[0.0; 3]; positions.len()];
        let report = kernel.forces(&positions, &mut plain);
        let mut with_energy = vec![[0.0; 3]; positions.len()];
        let (report_with, energy) = kernel.forces_adjusted_then::<true, (), 3>(
            &positions,
            &mut with_energy,
            |_, _| {},
            &mut [],
            |_, _, _| {},
        );
        assert_eq!(report, report_with);
        assert_eq!(plain, with_energy);
        assert_eq!(energy.to_bits(), kernel.energy(&positions).to_bits());
        assert_eq!(
            energy.to_bits(),
            chunked_energy(&model, &positions).to_bits()
        );
        assert!(energy > 0.0);
    }

    /// What each kernel computes on this processor, as bits.
    fn numbers<const D: usize>(kernel: &Kernel, positions: &[[f64; D]]) -> Vec<u64> {
        let n = positions.len();
        let mut forces = vec![[0.0; D]; n];
        let report = kernel.forces(positions, &mut forces);
        let mut numbers: Vec<f64> = forces.iter().flatten().copied().collect();
        numbers.push(report.max_force);
        numbers.push(report.zero_length as f64);
        numbers.push(kernel.energy(positions));
        numbers.iter().map(|c| c.to_bits()).collect()
    }

    /// The AVX2 lanes against the portable ones (a processor without AVX2 has only the latter,
    /// and the test says so), in 3D and on x, y of a fabric in two layers (each mass at its
    /// layer's z).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn every_processor_gets_the_same_numbers() {
        let (model, positions) = case();
        let mut kernel = Kernel::new(&model);
        if !kernel.avx2 {
            eprintln!("no AVX2 here: only the portable lanes ran");
            return;
        }
        let vector = numbers(&kernel, &positions);
        kernel.avx2 = false;
        assert_eq!(vector, numbers(&kernel, &positions));
        let rib = crate::relax::test_support::half_milano();
        let mut kernel = Kernel::new(&rib);
        assert!(!kernel.layer_z.is_empty());
        let on_x_y: Vec<[f64; 2]> = crate::relax::test_support::perturbed(&rib)
            .iter()
            .map(|p| [p[0], p[1]])
            .collect();
        let vector = numbers(&kernel, &on_x_y);
        kernel.avx2 = false;
        assert_eq!(vector, numbers(&kernel, &on_x_y));
    }
}
