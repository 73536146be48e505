//! Forces in two passes, for models up to `TWO_PASS_MASSES` masses: first every spring's
//! tension once (its square root and division, the costly part of a force), then every mass's
//! sum over its ends in the lanes of `Kernel::force_on`. A spring's length is the same number
//! seen from either end (the squares of d and −d are equal), so the forces are the same bits
//! as the one-pass gather's, which computes each tension twice. Measured in
//! docs/performance.md.

use std::sync::{Mutex, MutexGuard, PoisonError};

use rayon::prelude::*;

use super::{End, ForceReport, Kernel, LANES, MAP_PARALLEL_THRESHOLD};

/// Largest model (masses) whose forces are made in two passes. The springs' table, each end's
/// spring and each spring's tension take about 120 bytes per mass; above this size (where
/// `auto` no longer factors the Hessian and a run takes under 1 KiB per mass) the one-pass
/// gather stays.
pub(super) const TWO_PASS_MASSES: usize = 300_000;
/// Springs per parallel task of the first pass.
const SPRING_CHUNK: usize = 4096;

/// A spring once: its masses, a ≤ b, and its kind.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Spring {
    a: u32,
    b: u32,
    kind: u32,
}

pub(super) struct Tensions {
    springs: Vec<Spring>,
    /// The spring of every end, in the kernel's order.
    end_spring: Vec<u32>,
    /// Every spring's k·(l − L)/l at the positions being evaluated (0 where l < `tiny`); behind
    /// a lock because the kernel is shared, though one evaluation runs at a time.
    scale: Mutex<Vec<f64>>,
}

/// The first pass's result, read by the second.
pub(super) struct Measured<'a> {
    scale: MutexGuard<'a, Vec<f64>>,
    end_spring: &'a [u32],
    /// Spring ends skipped for being shorter than `tiny` (both ends of a short spring).
    pub skipped: usize,
}

impl Tensions {
    /// Pairs the two ends of every spring: an end from i to j > i opens a spring, which waits
    /// at j for the end back to i of the same kind (a spring from a mass to itself has both
    /// ends at that mass). None if some end has no partner.
    pub(super) fn new(offsets: &[u32], ends: &[End]) -> Option<Tensions> {
        let n = offsets.len() - 1;
        let mut springs = Vec::with_capacity(ends.len() / 2);
        let mut end_spring = vec![0u32; ends.len()];
        let mut waiting: Vec<Vec<(u32, u32, u32)>> = vec![Vec::new(); n];
        for i in 0..n {
            for e in offsets[i] as usize..offsets[i + 1] as usize {
                let End { other, kind } = ends[e];
                let j = other as usize;
                let open = (j <= i)
                    .then(|| {
                        waiting[i]
                            .iter()
                            .position(|&(from, k, _)| from == other && k == kind)
                    })
                    .flatten();
                end_spring[e] = match open {
                    Some(place) => waiting[i].swap_remove(place).2,
                    None if j >= i => {
                        let spring = u32::try_from(springs.len()).ok()?;
                        springs.push(Spring {
                            a: i as u32,
                            b: other,
                            kind,
                        });
                        waiting[j].push((i as u32, kind, spring));
                        spring
                    }
                    None => return None,
                };
            }
        }
        waiting.iter().all(Vec::is_empty).then(|| Tensions {
            scale: Mutex::new(vec![0.0; springs.len()]),
            springs,
            end_spring,
        })
    }
}

impl Kernel {
    /// The first pass: every spring's tension at `positions`.
    pub(super) fn measure<'a>(
        &self,
        tensions: &'a Tensions,
        positions: &[[f64; 3]],
    ) -> Measured<'a> {
        let mut scale = tensions
            .scale
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        let measure = |(springs, scale): (&[Spring], &mut [f64])| {
            #[cfg(target_arch = "x86_64")]
            if self.avx2 {
                // SAFETY: the processor has AVX2 (checked in `Kernel::new`).
                return unsafe { self.measure_avx2(springs, positions, scale) };
            }
            self.measure_springs(springs, positions, scale)
        };
        let skipped = if self.masses() < MAP_PARALLEL_THRESHOLD {
            tensions
                .springs
                .chunks(SPRING_CHUNK)
                .zip(scale.chunks_mut(SPRING_CHUNK))
                .map(measure)
                .sum()
        } else {
            tensions
                .springs
                .par_chunks(SPRING_CHUNK)
                .zip(scale.par_chunks_mut(SPRING_CHUNK))
                .map(measure)
                .sum()
        };
        Measured {
            scale,
            end_spring: &tensions.end_spring,
            skipped,
        }
    }

    /// The first pass for `springs` into `scale`, one at a time; returns the ends skipped.
    fn measure_springs(
        &self,
        springs: &[Spring],
        positions: &[[f64; 3]],
        scale: &mut [f64],
    ) -> usize {
        let mut skipped = 0;
        for (spring, out) in springs.iter().zip(scale) {
            let (x, y) = (positions[spring.a as usize], positions[spring.b as usize]);
            let d = [y[0] - x[0], y[1] - x[1], y[2] - x[2]];
            let length = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            let kind = self.kinds[spring.kind as usize];
            let tension = kind.k * (length - kind.rest) / length;
            let short = length < self.tiny;
            *out = if short { 0.0 } else { tension };
            skipped += 2 * usize::from(short);
        }
        skipped
    }

    /// `measure_springs` four springs at a time in AVX2 registers, with the same numbers.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn measure_avx2(
        &self,
        springs: &[Spring],
        positions: &[[f64; 3]],
        scale: &mut [f64],
    ) -> usize {
        use std::arch::x86_64::*;
        let tiny = _mm256_set1_pd(self.tiny);
        let mut skipped = 0;
        let groups = springs.chunks_exact(LANES);
        let rest = groups.remainder();
        for (g, out) in groups.zip(scale.chunks_exact_mut(LANES)) {
            let a = [
                positions[g[0].a as usize],
                positions[g[1].a as usize],
                positions[g[2].a as usize],
                positions[g[3].a as usize],
            ];
            let b = [
                positions[g[0].b as usize],
                positions[g[1].b as usize],
                positions[g[2].b as usize],
                positions[g[3].b as usize],
            ];
            let kind = [
                self.kinds[g[0].kind as usize],
                self.kinds[g[1].kind as usize],
                self.kinds[g[2].kind as usize],
                self.kinds[g[3].kind as usize],
            ];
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
                    _mm256_set_pd(b[3][2], b[2][2], b[1][2], b[0][2]),
                    _mm256_set_pd(a[3][2], a[2][2], a[1][2], a[0][2]),
                ),
            ];
            let k = _mm256_set_pd(kind[3].k, kind[2].k, kind[1].k, kind[0].k);
            let rest_length = _mm256_set_pd(kind[3].rest, kind[2].rest, kind[1].rest, kind[0].rest);
            let length = _mm256_sqrt_pd(_mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(d[0], d[0]), _mm256_mul_pd(d[1], d[1])),
                _mm256_mul_pd(d[2], d[2]),
            ));
            let tension =
                _mm256_div_pd(_mm256_mul_pd(k, _mm256_sub_pd(length, rest_length)), length);
            let short = _mm256_cmp_pd::<_CMP_LT_OQ>(length, tiny);
            skipped += 2 * (_mm256_movemask_pd(short) as u32).count_ones() as usize;
            // SAFETY: `out` holds four doubles.
            unsafe { _mm256_storeu_pd(out.as_mut_ptr(), _mm256_andnot_pd(short, tension)) };
        }
        let done = springs.len() - rest.len();
        skipped + self.measure_springs(rest, positions, &mut scale[done..])
    }

    /// The second pass for masses `start..start + out.len()` (its report counts no skipped
    /// ends: the first pass did).
    pub(super) fn sum_tensions_in(
        &self,
        measured: &Measured,
        start: usize,
        positions: &[[f64; 3]],
        out: &mut [[f64; 3]],
    ) -> ForceReport {
        let mut report = ForceReport::default();
        for (offset, f) in out.iter_mut().enumerate() {
            let i = start + offset;
            *f = self.sum_on(measured, i, positions);
            report.note(i, *f, 0);
        }
        report
    }

    /// Mass i's force from its springs' tensions, in the lanes of `force_on`: the same terms
    /// summed in the same order. Lanes past the last end are left out: `force_on` adds +0
    /// there, which leaves a lane's sum as it is (a sum starting at +0 is never −0).
    #[inline(always)]
    fn sum_on(&self, measured: &Measured, i: usize, positions: &[[f64; 3]]) -> [f64; 3] {
        let x = positions[i];
        let range = self.end_range(i);
        let (ends, springs) = (&self.ends[range.clone()], &measured.end_spring[range]);
        let mut sums = [[0.0; 3]; LANES];
        let term = |end: &End, spring: u32, sum: &mut [f64; 3]| {
            let y = positions[end.other as usize];
            let scale = measured.scale[spring as usize];
            for c in 0..3 {
                sum[c] += scale * (y[c] - x[c]);
            }
        };
        let groups = ends.chunks_exact(LANES).zip(springs.chunks_exact(LANES));
        for (group, group_springs) in groups {
            for lane in 0..LANES {
                term(&group[lane], group_springs[lane], &mut sums[lane]);
            }
        }
        let rest = ends.len() - ends.len() % LANES;
        for (lane, (end, &spring)) in ends[rest..].iter().zip(&springs[rest..]).enumerate() {
            term(end, spring, &mut sums[lane]);
        }
        [0, 1, 2].map(|c| (sums[0][c] + sums[1][c]) + (sums[2][c] + sums[3][c]))
    }
}
