//! The forces in two passes: first every spring's tension once (its square root and
//! division, the costly part of a force), then every mass's sum over its ends, four lanes
//! each summing every fourth end in order, the lanes added pairwise at the end. A spring's
//! length is the same number seen from either end (the squares of d and −d are equal), so this
//! gives the same bits as gathering each end's tension on its own, with half the square roots
//! and divisions (measured in docs/performance.md). The tensions take 8 bytes per spring.
//! The first pass can also sum the springs' energy from the lengths it takes anyway: the
//! descent and Newton's line search need the energy of every state whose forces they then use,
//! and one pass instead of two saves a sweep over the springs and their masses.

use std::sync::{MutexGuard, TryLockError};

use rayon::prelude::*;

use super::{ForceReport, Kernel, LANES, MAP_PARALLEL_THRESHOLD};

/// Springs per parallel task of the first pass.
pub(super) const SPRING_CHUNK: usize = 4096;

/// The first pass's result, read by the second.
pub(super) struct Measured<'a> {
    scale: Scale<'a>,
    /// Spring ends skipped for being shorter than `tiny` (both ends of a short spring).
    pub skipped: usize,
    /// Σ ½·k·(l − L)² over the springs when the pass was asked for it, else 0: each chunk of
    /// `SPRING_CHUNK` springs summed in spring order, the chunks' sums then added in order, so
    /// the same number on any thread count.
    pub energy: f64,
}

/// Where the tensions are written: the kernel's own buffer, or, while another evaluation
/// holds it (one on another thread, or one inside `forces_then`'s update), a buffer of this
/// evaluation's own, so that evaluations never wait for each other.
enum Scale<'a> {
    Shared(MutexGuard<'a, Vec<f64>>),
    Own(Vec<f64>),
}

impl std::ops::Deref for Scale<'_> {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        match self {
            Scale::Shared(guard) => guard,
            Scale::Own(own) => own,
        }
    }
}

impl std::ops::DerefMut for Scale<'_> {
    fn deref_mut(&mut self) -> &mut [f64] {
        match self {
            Scale::Shared(guard) => guard,
            Scale::Own(own) => own,
        }
    }
}

impl Kernel<'_> {
    /// The first pass: every spring's k·(l − L)/l at `positions` (0 where l < `tiny`), and with
    /// `ENERGY` the springs' energy. A poisoned buffer serves as well: this pass writes every
    /// number before any is read.
    pub(super) fn measure<const ENERGY: bool, const D: usize>(
        &self,
        positions: &[[f64; D]],
    ) -> Measured<'_> {
        let mut scale = match self.scale.try_lock() {
            Ok(guard) => Scale::Shared(guard),
            Err(TryLockError::Poisoned(poisoned)) => Scale::Shared(poisoned.into_inner()),
            Err(TryLockError::WouldBlock) => Scale::Own(vec![0.0; self.springs.k.len()]),
        };
        let measure = |(first, scale): (usize, &mut [f64])| {
            let first = first * SPRING_CHUNK;
            let mut energy = 0.0;
            #[cfg(target_arch = "x86_64")]
            if self.avx2 {
                // SAFETY: the only obligation of a `#[target_feature]` call: the processor has
                // AVX2 (`Kernel::new` checked it at run time).
                let skipped =
                    unsafe { self.measure_avx2::<ENERGY, D>(first, positions, scale, &mut energy) };
                return (skipped, energy);
            }
            let skipped = self.measure_springs::<ENERGY, D>(first, positions, scale, &mut energy);
            (skipped, energy)
        };
        let parts: Vec<(usize, f64)> = if self.masses() < MAP_PARALLEL_THRESHOLD {
            scale
                .chunks_mut(SPRING_CHUNK)
                .enumerate()
                .map(measure)
                .collect()
        } else {
            scale
                .par_chunks_mut(SPRING_CHUNK)
                .enumerate()
                .map(measure)
                .collect()
        };
        let mut measured = Measured {
            scale,
            skipped: 0,
            energy: 0.0,
        };
        for (skipped, energy) in parts {
            measured.skipped += skipped;
            measured.energy += energy;
        }
        measured
    }

    /// The first pass for springs `first..first + scale.len()`, one at a time, adding their
    /// energies to `energy` in order with `ENERGY`; returns the ends skipped.
    fn measure_springs<const ENERGY: bool, const D: usize>(
        &self,
        first: usize,
        positions: &[[f64; D]],
        scale: &mut [f64],
        energy: &mut f64,
    ) -> usize {
        let springs = self.springs;
        let mut skipped = 0;
        for (s, out) in (first..).zip(scale) {
            let (ia, ib) = (springs.a[s], springs.b[s]);
            let (x, y) = (positions[ia as usize], positions[ib as usize]);
            let d = [
                y[0] - x[0],
                y[1] - x[1],
                self.z_of(&y, ib) - self.z_of(&x, ia),
            ];
            let length = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            let stretch = length - springs.rest[s];
            let tension = springs.k[s] * stretch / length;
            let short = length < self.tiny;
            *out = if short { 0.0 } else { tension };
            skipped += 2 * usize::from(short);
            if ENERGY {
                *energy += (0.5 * springs.k[s]) * (stretch * stretch);
            }
        }
        skipped
    }

    /// `measure_springs` four springs at a time in AVX2 registers, with the same numbers (the
    /// four energies added to `energy` one by one, in spring order). Safe code throughout: the
    /// intrinsics are safe inside an AVX2 function, and the registers are filled from and
    /// written to arrays by value.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn measure_avx2<const ENERGY: bool, const D: usize>(
        &self,
        first: usize,
        positions: &[[f64; D]],
        scale: &mut [f64],
        energy: &mut f64,
    ) -> usize {
        use std::arch::x86_64::*;
        let springs = self.springs;
        let tiny = _mm256_set1_pd(self.tiny);
        let half = _mm256_set1_pd(0.5);
        let mut skipped = 0;
        let full = scale.len() - scale.len() % LANES;
        for (group, out) in scale[..full].chunks_exact_mut(LANES).enumerate() {
            let s = first + group * LANES;
            let ia = &springs.a[s..s + LANES];
            let ib = &springs.b[s..s + LANES];
            let (a, b) = (
                [
                    positions[ia[0] as usize],
                    positions[ia[1] as usize],
                    positions[ia[2] as usize],
                    positions[ia[3] as usize],
                ],
                [
                    positions[ib[0] as usize],
                    positions[ib[1] as usize],
                    positions[ib[2] as usize],
                    positions[ib[3] as usize],
                ],
            );
            let d = [
                _mm256_sub_pd(
                    _mm256_set_pd(b[3][0], b[2][0], b[1][0], b[0][0]),
                    _mm256_set_pd(a[3][0], a[2][0], a[1][0], a[0][0]),
                ),
                _mm256_sub_pd(
                    _mm256_set_pd(b[3][1], b[2][1], b[1][1], b[0][1]),
                    _mm256_set_pd(a[3][1], a[2][1], a[1][1], a[0][1]),
                ),
                _mm256_sub_pd(
                    _mm256_set_pd(
                        self.z_of(&b[3], ib[3]),
                        self.z_of(&b[2], ib[2]),
                        self.z_of(&b[1], ib[1]),
                        self.z_of(&b[0], ib[0]),
                    ),
                    _mm256_set_pd(
                        self.z_of(&a[3], ia[3]),
                        self.z_of(&a[2], ia[2]),
                        self.z_of(&a[1], ia[1]),
                        self.z_of(&a[0], ia[0]),
                    ),
                ),
            ];
            let (k, rest) = (&springs.k[s..s + LANES], &springs.rest[s..s + LANES]);
            let k = _mm256_set_pd(k[3], k[2], k[1], k[0]);
            let rest = _mm256_set_pd(rest[3], rest[2], rest[1], rest[0]);
            let in_plane = _mm256_add_pd(_mm256_mul_pd(d[0], d[0]), _mm256_mul_pd(d[1], d[1]));
            // A fabric in one layer held as x, y has z differences of 0, and adding 0 changes
            // no bit.
            let length = if D == 3 || !self.layer_z.is_empty() {
                _mm256_sqrt_pd(_mm256_add_pd(in_plane, _mm256_mul_pd(d[2], d[2])))
            } else {
                _mm256_sqrt_pd(in_plane)
            };
            let stretch = _mm256_sub_pd(length, rest);
            let tension = _mm256_div_pd(_mm256_mul_pd(k, stretch), length);
            let short = _mm256_cmp_pd::<_CMP_LT_OQ>(length, tiny);
            skipped += 2 * (_mm256_movemask_pd(short) as u32).count_ones() as usize;
            let lanes: [f64; LANES] = bytemuck::cast(_mm256_andnot_pd(short, tension));
            out.copy_from_slice(&lanes);
            if ENERGY {
                let energies: [f64; LANES] = bytemuck::cast(_mm256_mul_pd(
                    _mm256_mul_pd(half, k),
                    _mm256_mul_pd(stretch, stretch),
                ));
                for e in energies {
                    *energy += e;
                }
            }
        }
        skipped
            + self.measure_springs::<ENERGY, D>(first + full, positions, &mut scale[full..], energy)
    }

    /// The second pass for masses `start..start + out.len()`, each mass's sum passed through
    /// `adjust` before it is counted (its report counts no skipped ends: the first pass does).
    pub(super) fn sum_tensions_in<const D: usize>(
        &self,
        measured: &Measured,
        start: usize,
        positions: &[[f64; D]],
        out: &mut [[f64; D]],
        adjust: &impl Fn(usize, &mut [f64; D]),
    ) -> ForceReport {
        let mut report = ForceReport::default();
        for (offset, f) in out.iter_mut().enumerate() {
            let i = start + offset;
            *f = self.sum_on(measured, i, positions);
            adjust(i, f);
            report.note(i, *f);
        }
        report
    }

    /// Mass i's force from its springs' tensions: lane l sums the terms tension·d of ends l,
    /// l + 4, … in order (d from mass i to the other end), and the lanes are added pairwise.
    /// (Scalar code: in AVX2 registers, assembling the four ends' coordinates cost more than
    /// the arithmetic it saved.)
    #[inline(always)]
    fn sum_on<const D: usize>(
        &self,
        measured: &Measured,
        i: usize,
        positions: &[[f64; D]],
    ) -> [f64; D] {
        let x = positions[i];
        let range = self.end_range(i);
        let (others, springs) = (&self.other[range.clone()], &self.end_spring[range]);
        let mut sums = [[0.0; D]; LANES];
        let term = |other: u32, spring: u32, sum: &mut [f64; D]| {
            let y = positions[other as usize];
            let scale = measured.scale[spring as usize];
            for c in 0..D {
                sum[c] += scale * (y[c] - x[c]);
            }
        };
        // Whole groups of four, then the rest: the lanes' sums stay in registers (a loop
        // indexing the lanes by n % 4 ran the two passes at 128–137 M ends/s against 172).
        let groups = others.chunks_exact(LANES).zip(springs.chunks_exact(LANES));
        for (group, group_springs) in groups {
            for lane in 0..LANES {
                term(group[lane], group_springs[lane], &mut sums[lane]);
            }
        }
        let rest = others.len() - others.len() % LANES;
        for (lane, (&other, &spring)) in others[rest..].iter().zip(&springs[rest..]).enumerate() {
            term(other, spring, &mut sums[lane]);
        }
        std::array::from_fn(|c| (sums[0][c] + sums[1][c]) + (sums[2][c] + sums[3][c]))
    }

    /// Mass `m`'s z at `point`: its third coordinate, or for a point held as x, y its layer's
    /// (0 on a fabric in one layer, whose z differences are 0 whatever its z).
    #[inline(always)]
    fn z_of<const D: usize>(&self, point: &[f64; D], m: u32) -> f64 {
        if D == 3 {
            point[D - 1]
        } else if self.layer_z.is_empty() {
            0.0
        } else {
            self.layer_z[m as usize]
        }
    }
}
