//! The bending hinges' energy, forces and Hessian (MODEL.md §3–4, version 2).
//!
//! A hinge (a, b, c) has the energy k·(1 − cos φ), φ = θ − θ₀, θ the signed in-plane turning
//! angle from e₁ = x_b − x_a to e₂ = x_c − x_b. cos φ and sin φ come from the edges' dot and
//! cross products and the stored cos θ₀, sin θ₀, so no trigonometric function is evaluated.
//! With perp(e) = (−e_y, e_x), ∂θ/∂x_a = perp(e₁)/|e₁|², ∂θ/∂x_c = perp(e₂)/|e₂|² and
//! ∂θ/∂x_b = −(∂θ/∂x_a + ∂θ/∂x_c); the force is −k·sin φ·∇θ and the Hessian
//! k·cos φ·∇θ∇θᵀ + k·sin φ·∇²θ. Hinges act on x and y only.

use rayon::prelude::*;

use crate::model::Model;

/// Hinges evaluated per chunk on rayon's threads above this many. Each hinge's terms are
/// computed on their own and every mass sums its hinges in hinge order, so the numbers do not
/// depend on the thread count.
const PARALLEL_HINGES: usize = 4_000;
const CHUNK: usize = 4096;

/// A hinge's force terms, one per mass (a, b, c): the gather adds its own term without a
/// branch on the mass's role.
pub(crate) type HingeTerms = [[f64; 2]; 3];

/// One hinge's in-plane gradient and its terms at some positions.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct HingeState {
    /// ∂θ/∂x_a and ∂θ/∂x_c (∂θ/∂x_b is minus their sum).
    pub grad_a: [f64; 2],
    pub grad_c: [f64; 2],
    pub sin: f64,
    pub cos: f64,
    pub e1: [f64; 2],
    pub e2: [f64; 2],
}

pub(crate) struct HingeKernel<'m> {
    /// The model's hinges, read in place: each hinge's masses a, b, c (one column per role)
    /// and stiffness.
    roles: [&'m [u32]; 3],
    k: &'m [f64],
    /// cos θ₀ and sin θ₀.
    rest: Vec<[f64; 2]>,
    /// Edges shorter than this leave the hinge without force (MODEL.md §4: 1e-12·p).
    tiny: f64,
    /// Every mass's hinges in hinge order: `incident[incident_start[i]..incident_start[i + 1]]`
    /// (hinge · 3 + role, role 0 for a, 1 for b, 2 for c: the index of its term).
    incident_start: Vec<u32>,
    incident: Vec<u32>,
    /// Per hinge, scratch for the forces' first pass: each mass's term.
    scratch: std::sync::Mutex<Vec<HingeTerms>>,
    /// Whether the processor has AVX2, for the terms four hinges at a time.
    #[cfg(target_arch = "x86_64")]
    avx2: bool,
}

impl<'m> HingeKernel<'m> {
    pub fn new(model: &'m Model) -> HingeKernel<'m> {
        let h = &model.hinges;
        let roles = [&h.a[..], &h.b[..], &h.c[..]];
        let (incident_start, incident) = incidences(roles, model.masses.len());
        HingeKernel {
            roles,
            k: &h.k,
            rest: h.angle.iter().map(|&t| [t.cos(), t.sin()]).collect(),
            tiny: 1e-12 * model.params.wale_pitch,
            incident_start,
            incident,
            scratch: std::sync::Mutex::new(Vec::new()),
            #[cfg(target_arch = "x86_64")]
            avx2: std::is_x86_feature_detected!("avx2"),
        }
    }

    pub fn len(&self) -> usize {
        self.k.len()
    }

    pub fn is_empty(&self) -> bool {
        self.k.is_empty()
    }

    /// Hinge `h`'s masses a, b, c.
    #[inline]
    pub fn masses(&self, h: usize) -> [u32; 3] {
        [self.roles[0][h], self.roles[1][h], self.roles[2][h]]
    }

    /// Hinge `h`'s state at `positions`; None when an edge is shorter than 1e-12·p (the
    /// angle is undefined: no force, no stiffness that step).
    pub fn state<const D: usize>(&self, h: usize, positions: &[[f64; D]]) -> Option<HingeState> {
        let [a, b, c] = self.masses(h).map(|m| positions[m as usize]);
        let e1 = [b[0] - a[0], b[1] - a[1]];
        let e2 = [c[0] - b[0], c[1] - b[1]];
        let l1 = e1[0] * e1[0] + e1[1] * e1[1];
        let l2 = e2[0] * e2[0] + e2[1] * e2[1];
        let tiny2 = self.tiny * self.tiny;
        if !(l1 >= tiny2 && l2 >= tiny2) {
            return None;
        }
        // Three reciprocals instead of six divisions (the divider bounds the hinges' terms).
        let (r1, r2) = (1.0 / l1, 1.0 / l2);
        let inverse_norm = (r1 * r2).sqrt();
        let (cos_t, sin_t) = (
            (e1[0] * e2[0] + e1[1] * e2[1]) * inverse_norm,
            (e1[0] * e2[1] - e1[1] * e2[0]) * inverse_norm,
        );
        let [c0, s0] = self.rest[h];
        Some(HingeState {
            grad_a: [-e1[1] * r1, e1[0] * r1],
            grad_c: [-e2[1] * r2, e2[0] * r2],
            sin: sin_t * c0 - cos_t * s0,
            cos: cos_t * c0 + sin_t * s0,
            e1,
            e2,
        })
    }

    /// k·(1 − cos φ) (0 for a collapsed hinge).
    fn energy_of<const D: usize>(&self, h: usize, positions: &[[f64; D]]) -> f64 {
        self.state(h, positions)
            .map_or(0.0, |s| self.k[h] * one_minus_cos(s.sin, s.cos))
    }

    /// The hinges' energy: each chunk of `CHUNK` hinges summed in hinge order, the chunks'
    /// sums then added in order, as `terms` sums it.
    pub fn energy<const D: usize>(&self, positions: &[[f64; D]]) -> f64 {
        let mut total = 0.0;
        for chunk in (0..self.len()).step_by(CHUNK) {
            let mut sum = 0.0;
            for h in chunk..(chunk + CHUNK).min(self.len()) {
                sum += self.energy_of(h, positions);
            }
            total += sum;
        }
        total
    }

    /// Adds every hinge's force to `forces` (x and y); returns the hinges skipped for a
    /// collapsed edge. (`ForceField::forces` does the same inside its one pass over the masses.)
    #[cfg(test)]
    pub fn add_forces(&self, positions: &[[f64; 3]], forces: &mut [[f64; 3]]) -> usize {
        let (terms, skipped, _) = self.terms::<false, 3>(positions);
        super::kernel::for_each_mass(forces, |i, force| self.gather(i, &terms, force));
        skipped
    }

    /// Every hinge's force terms (computed in parallel chunks, each on its own), the count
    /// of hinges skipped for a collapsed edge, and with `ENERGY` the hinges' energy (`energy`'s
    /// number), else 0. With g_a = k·sin φ·∂θ/∂x_a and g_c likewise, the terms are −g_a,
    /// g_a + g_c and −g_c: adding −g_a is subtracting g_a, bit for bit, so a mass that adds its
    /// terms gets the numbers of the hinge-by-hinge scatter.
    pub fn terms<const ENERGY: bool, const D: usize>(
        &self,
        positions: &[[f64; D]],
    ) -> (std::sync::MutexGuard<'_, Vec<HingeTerms>>, usize, f64) {
        let mut scratch = self.scratch.lock().unwrap_or_else(|e| e.into_inner());
        scratch.resize(self.len(), [[0.0; 2]; 3]);
        let fill = |(chunk, out): (usize, &mut [HingeTerms])| {
            let mut energy = 0.0;
            #[cfg(target_arch = "x86_64")]
            if self.avx2 {
                // SAFETY: the only obligation of a `#[target_feature]` call: the processor has
                // AVX2 (`HingeKernel::new` checked it at run time).
                let skipped = unsafe {
                    self.terms_avx2::<ENERGY, D>(chunk * CHUNK, positions, out, &mut energy)
                };
                return (skipped, energy);
            }
            let skipped = self.terms_of::<ENERGY, D>(chunk * CHUNK, positions, out, &mut energy);
            (skipped, energy)
        };
        let parts: Vec<(usize, f64)> = if self.len() < PARALLEL_HINGES {
            scratch.chunks_mut(CHUNK).enumerate().map(fill).collect()
        } else {
            scratch
                .par_chunks_mut(CHUNK)
                .enumerate()
                .map(fill)
                .collect()
        };
        let (mut skipped, mut energy) = (0, 0.0);
        for (chunk_skipped, chunk_energy) in parts {
            skipped += chunk_skipped;
            energy += chunk_energy;
        }
        (scratch, skipped, energy)
    }

    /// The terms of hinges `first..first + out.len()`, one at a time, adding their energies
    /// to `energy` in order with `ENERGY`; returns the hinges skipped for a collapsed edge.
    fn terms_of<const ENERGY: bool, const D: usize>(
        &self,
        first: usize,
        positions: &[[f64; D]],
        out: &mut [HingeTerms],
        energy: &mut f64,
    ) -> usize {
        let mut skipped = 0;
        for (h, o) in (first..).zip(out) {
            *o = match self.state(h, positions) {
                Some(s) => {
                    if ENERGY {
                        *energy += self.k[h] * one_minus_cos(s.sin, s.cos);
                    }
                    let t = self.k[h] * s.sin;
                    let ga = [t * s.grad_a[0], t * s.grad_a[1]];
                    let gc = [t * s.grad_c[0], t * s.grad_c[1]];
                    [
                        [-ga[0], -ga[1]],
                        [ga[0] + gc[0], ga[1] + gc[1]],
                        [-gc[0], -gc[1]],
                    ]
                }
                None => {
                    skipped += 1;
                    [[0.0; 2]; 3]
                }
            };
        }
        skipped
    }

    /// `terms_of` four hinges at a time in AVX2 registers: the same operations in the same
    /// order (no fused multiply-add), so the same numbers; the reciprocals and the square
    /// root, the costly part, run four to an instruction.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn terms_avx2<const ENERGY: bool, const D: usize>(
        &self,
        first: usize,
        positions: &[[f64; D]],
        out: &mut [HingeTerms],
        energy: &mut f64,
    ) -> usize {
        use std::arch::x86_64::*;
        const LANES: usize = 4;
        let tiny2 = _mm256_set1_pd(self.tiny * self.tiny);
        let full = out.len() - out.len() % LANES;
        let mut skipped = 0;
        for (group, out) in out[..full].chunks_exact_mut(LANES).enumerate() {
            let h = first + group * LANES;
            // Closures here would be compiled without AVX2 (and ran slower than scalar code):
            // the registers are filled straight from arrays.
            let [ia, ib, ic] = [
                &self.roles[0][h..h + LANES],
                &self.roles[1][h..h + LANES],
                &self.roles[2][h..h + LANES],
            ];
            let a = [ia[0], ia[1], ia[2], ia[3]].map(|i| positions[i as usize]);
            let b = [ib[0], ib[1], ib[2], ib[3]].map(|i| positions[i as usize]);
            let c = [ic[0], ic[1], ic[2], ic[3]].map(|i| positions[i as usize]);
            let ax = _mm256_set_pd(a[3][0], a[2][0], a[1][0], a[0][0]);
            let ay = _mm256_set_pd(a[3][1], a[2][1], a[1][1], a[0][1]);
            let bx = _mm256_set_pd(b[3][0], b[2][0], b[1][0], b[0][0]);
            let by = _mm256_set_pd(b[3][1], b[2][1], b[1][1], b[0][1]);
            let cx = _mm256_set_pd(c[3][0], c[2][0], c[1][0], c[0][0]);
            let cy = _mm256_set_pd(c[3][1], c[2][1], c[1][1], c[0][1]);
            let (e1x, e1y) = (_mm256_sub_pd(bx, ax), _mm256_sub_pd(by, ay));
            let (e2x, e2y) = (_mm256_sub_pd(cx, bx), _mm256_sub_pd(cy, by));
            let l1 = _mm256_add_pd(_mm256_mul_pd(e1x, e1x), _mm256_mul_pd(e1y, e1y));
            let l2 = _mm256_add_pd(_mm256_mul_pd(e2x, e2x), _mm256_mul_pd(e2y, e2y));
            let valid = _mm256_and_pd(
                _mm256_cmp_pd::<_CMP_GE_OQ>(l1, tiny2),
                _mm256_cmp_pd::<_CMP_GE_OQ>(l2, tiny2),
            );
            let one = _mm256_set1_pd(1.0);
            let (r1, r2) = (_mm256_div_pd(one, l1), _mm256_div_pd(one, l2));
            let inverse_norm = _mm256_sqrt_pd(_mm256_mul_pd(r1, r2));
            let cos_t = _mm256_mul_pd(
                _mm256_add_pd(_mm256_mul_pd(e1x, e2x), _mm256_mul_pd(e1y, e2y)),
                inverse_norm,
            );
            let sin_t = _mm256_mul_pd(
                _mm256_sub_pd(_mm256_mul_pd(e1x, e2y), _mm256_mul_pd(e1y, e2x)),
                inverse_norm,
            );
            let rest = &self.rest[h..h + LANES];
            let c0 = _mm256_set_pd(rest[3][0], rest[2][0], rest[1][0], rest[0][0]);
            let s0 = _mm256_set_pd(rest[3][1], rest[2][1], rest[1][1], rest[0][1]);
            let k = &self.k[h..h + LANES];
            let k = _mm256_set_pd(k[3], k[2], k[1], k[0]);
            let sin = _mm256_sub_pd(_mm256_mul_pd(sin_t, c0), _mm256_mul_pd(cos_t, s0));
            if ENERGY {
                // `one_minus_cos` in both of its branches, then the one it takes.
                let cos = _mm256_add_pd(_mm256_mul_pd(cos_t, c0), _mm256_mul_pd(sin_t, s0));
                let bent = _mm256_div_pd(_mm256_mul_pd(sin, sin), _mm256_add_pd(one, cos));
                let folded = _mm256_sub_pd(one, cos);
                let positive = _mm256_cmp_pd::<_CMP_GT_OQ>(cos, _mm256_setzero_pd());
                let one_minus_cos = _mm256_blendv_pd(folded, bent, positive);
                let energies: [f64; LANES] =
                    bytemuck::cast(_mm256_and_pd(valid, _mm256_mul_pd(k, one_minus_cos)));
                for e in energies {
                    *energy += e;
                }
            }
            let t = _mm256_mul_pd(k, sin);
            // Flipping the sign bit is the scalar code's negation, signed zeros included.
            let sign = _mm256_set1_pd(-0.0);
            let ga = [
                _mm256_mul_pd(t, _mm256_mul_pd(_mm256_xor_pd(e1y, sign), r1)),
                _mm256_mul_pd(t, _mm256_mul_pd(e1x, r1)),
            ];
            let gc = [
                _mm256_mul_pd(t, _mm256_mul_pd(_mm256_xor_pd(e2y, sign), r2)),
                _mm256_mul_pd(t, _mm256_mul_pd(e2x, r2)),
            ];
            let terms: [[f64; LANES]; 6] = [
                bytemuck::cast(_mm256_and_pd(valid, _mm256_xor_pd(ga[0], sign))),
                bytemuck::cast(_mm256_and_pd(valid, _mm256_xor_pd(ga[1], sign))),
                bytemuck::cast(_mm256_and_pd(valid, _mm256_add_pd(ga[0], gc[0]))),
                bytemuck::cast(_mm256_and_pd(valid, _mm256_add_pd(ga[1], gc[1]))),
                bytemuck::cast(_mm256_and_pd(valid, _mm256_xor_pd(gc[0], sign))),
                bytemuck::cast(_mm256_and_pd(valid, _mm256_xor_pd(gc[1], sign))),
            ];
            for (l, o) in out.iter_mut().enumerate() {
                *o = [
                    [terms[0][l], terms[1][l]],
                    [terms[2][l], terms[3][l]],
                    [terms[4][l], terms[5][l]],
                ];
            }
            skipped += LANES - (_mm256_movemask_pd(valid) as u32).count_ones() as usize;
        }
        skipped + self.terms_of::<ENERGY, D>(first + full, positions, &mut out[full..], energy)
    }

    /// Adds mass `i`'s hinges' `terms` to its force, in hinge order: the same additions in
    /// the same order as adding each hinge's terms to its three masses hinge after hinge, so
    /// the per-mass pass parallelises without a scatter and without changing a bit.
    #[inline]
    pub fn gather<const D: usize>(&self, i: usize, terms: &[HingeTerms], force: &mut [f64; D]) {
        let range = self.incident_start[i] as usize..self.incident_start[i + 1] as usize;
        let terms = terms.as_flattened();
        for &index in &self.incident[range] {
            let term = terms[index as usize];
            force[0] += term[0];
            force[1] += term[1];
        }
    }

    /// Hinge `h`'s Hessian as 2 × 2 blocks [aa, ab, ac, bb, bc, cc] (row mass first); None
    /// for a collapsed edge.
    pub fn hessian<const D: usize>(
        &self,
        h: usize,
        positions: &[[f64; D]],
    ) -> Option<[[[f64; 2]; 2]; 6]> {
        let s = self.state(h, positions)?;
        let k = self.k[h];
        let ga = s.grad_a;
        let gc = s.grad_c;
        let gb = [-ga[0] - gc[0], -ga[1] - gc[1]];
        let angle_hessian = |e: [f64; 2]| {
            let r2 = e[0] * e[0] + e[1] * e[1];
            let r4 = r2 * r2;
            let (xy, diff) = (2.0 * e[0] * e[1] / r4, (e[1] * e[1] - e[0] * e[0]) / r4);
            [[xy, diff], [diff, -xy]]
        };
        let a1 = angle_hessian(s.e1);
        let a2 = angle_hessian(s.e2);
        let outer =
            |u: [f64; 2], v: [f64; 2]| [[u[0] * v[0], u[0] * v[1]], [u[1] * v[0], u[1] * v[1]]];
        // ∇²θ: aa = −A₁, ab = A₁, ac = 0, bb = A₂ − A₁, bc = −A₂, cc = A₂.
        let second = [
            a1.map(|r| r.map(|v| -v)),
            a1,
            [[0.0; 2]; 2],
            [
                [a2[0][0] - a1[0][0], a2[0][1] - a1[0][1]],
                [a2[1][0] - a1[1][0], a2[1][1] - a1[1][1]],
            ],
            a2.map(|r| r.map(|v| -v)),
            a2,
        ];
        let pairs = [(ga, ga), (ga, gb), (ga, gc), (gb, gb), (gb, gc), (gc, gc)];
        let mut blocks = [[[0.0; 2]; 2]; 6];
        for (block, ((u, v), second)) in blocks.iter_mut().zip(pairs.iter().zip(&second)) {
            let g = outer(*u, *v);
            for r in 0..2 {
                for c in 0..2 {
                    block[r][c] = k * (s.cos * g[r][c] + s.sin * second[r][c]);
                }
            }
        }
        Some(blocks)
    }

    /// Adds to `bound[m]` a bound on the hinges' share of row m of the stiffness matrix, for
    /// the stable Δt: each hinge's Hessian scale k·(1/|e₁| + 1/|e₂|)², counted `margin` times
    /// for edges that shorten while relaxing (`VerletParams::hinge_margin`), and twice, as the
    /// springs' 2·k.
    pub fn add_stiffness_bound<const D: usize>(
        &self,
        positions: &[[f64; D]],
        margin: f64,
        bound: &mut [f64],
    ) {
        for h in 0..self.len() {
            let Some(s) = self.state(h, positions) else {
                continue;
            };
            let inverse = s.e1[0].hypot(s.e1[1]).recip() + s.e2[0].hypot(s.e2[1]).recip();
            let scale = 2.0 * margin * self.k[h] * inverse * inverse;
            for m in self.masses(h) {
                bound[m as usize] += scale;
            }
        }
    }
}

/// 1 − cos φ from sin φ and cos φ, as sin²φ/(1 + cos φ) where cos φ > 0 so that a nearly
/// straight hinge's energy keeps its digits.
#[inline(always)]
fn one_minus_cos(sin: f64, cos: f64) -> f64 {
    if cos > 0.0 {
        sin * sin / (1.0 + cos)
    } else {
        1.0 - cos
    }
}

/// Every mass's (hinge, role) codes in hinge order, as start offsets and one list.
fn incidences(roles: [&[u32]; 3], mass_count: usize) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; mass_count + 1];
    for role in roles {
        for &m in role {
            start[m as usize + 1] += 1;
        }
    }
    for i in 0..mass_count {
        start[i + 1] += start[i];
    }
    let mut next = start.clone();
    let mut incident = vec![0u32; start[mass_count] as usize];
    for h in 0..roles[0].len() {
        for (role, m) in roles.map(|r| r[h]).into_iter().enumerate() {
            incident[next[m as usize] as usize] = (3 * h + role) as u32;
            next[m as usize] += 1;
        }
    }
    (start, incident)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::relax::test_support;

    /// Central differences of the energy and of the forces against the kernel's forces and
    /// Hessian, at a perturbed state of a tucked fabric with hinges.
    #[test]
    fn forces_and_hessian_are_the_energys_derivatives() {
        let (model, positions) = test_support::bent_case();
        let kernel = HingeKernel::new(&model);
        assert!(kernel.len() > 20);
        let step = 1e-6;
        for h in (0..kernel.len()).step_by(7) {
            let blocks = kernel.hessian(h, &positions).unwrap();
            let masses = kernel.masses(h);
            for (col, &m) in masses.iter().enumerate() {
                for d in 0..2 {
                    let mut plus = positions.clone();
                    let mut minus = positions.clone();
                    plus[m as usize][d] += step;
                    minus[m as usize][d] -= step;
                    let slope =
                        (kernel.energy_of(h, &plus) - kernel.energy_of(h, &minus)) / (2.0 * step);
                    let mut fp = vec![[0.0; 3]; 3];
                    let mut fm = vec![[0.0; 3]; 3];
                    let local = |p: &[[f64; 3]]| masses.map(|x| p[x as usize]).to_vec();
                    let roles = [&[0][..], &[1][..], &[2][..]];
                    let (incident_start, incident) = incidences(roles, 3);
                    let single = HingeKernel {
                        roles,
                        k: &kernel.k[h..=h],
                        rest: vec![kernel.rest[h]],
                        tiny: kernel.tiny,
                        incident_start,
                        incident,
                        scratch: Default::default(),
                        #[cfg(target_arch = "x86_64")]
                        avx2: kernel.avx2,
                    };
                    single.add_forces(&local(&plus), &mut fp);
                    single.add_forces(&local(&minus), &mut fm);
                    let mut own = vec![[0.0; 3]; 3];
                    single.add_forces(&local(&positions), &mut own);
                    assert!((own[col][d] + slope).abs() < 1e-6, "force of hinge {h}");
                    for (row, _) in masses.iter().enumerate() {
                        for e in 0..2 {
                            let numeric = -(fp[row][e] - fm[row][e]) / (2.0 * step);
                            let (r, c) = (row.min(col), row.max(col));
                            let index = [[0, 1, 2], [1, 3, 4], [2, 4, 5]][r][c];
                            let analytic = if row <= col {
                                blocks[index][e][d]
                            } else {
                                blocks[index][d][e]
                            };
                            assert!(
                                (numeric - analytic).abs() < 1e-5 * (1.0 + analytic.abs()),
                                "hinge {h} block ({row},{col}) [{e}][{d}]: {numeric} vs {analytic}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_hinge_at_its_rest_angle_has_no_energy_or_force() {
        let (model, _) = test_support::bent_case();
        let kernel = HingeKernel::new(&model);
        assert!(kernel.energy(&model.positions).abs() < 1e-12);
        let mut forces = vec![[0.0; 3]; model.positions.len()];
        kernel.add_forces(&model.positions, &mut forces);
        assert!(forces.iter().flatten().all(|f| f.abs() < 1e-12));
    }

    /// The AVX2 terms against the portable ones, bit for bit, with a collapsed hinge and a
    /// hinge count that leaves a scalar remainder (a processor without AVX2 has only the
    /// portable terms, and the test says so).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn every_processor_gets_the_same_hinge_terms() {
        let (model, mut positions) = test_support::bent_case();
        let mut kernel = HingeKernel::new(&model);
        if !kernel.avx2 {
            eprintln!("no AVX2 here: only the portable terms ran");
            return;
        }
        let [a, b, _] = kernel.masses(5);
        positions[b as usize] = positions[a as usize];
        // A hinge folded past a right angle, so that the energy's other branch is taken.
        let [a, b, c] = kernel.masses(9).map(|m| m as usize);
        positions[c] = [
            positions[a][0] + 0.3 * (positions[b][0] - positions[a][0]),
            positions[a][1] + 0.3 * (positions[b][1] - positions[a][1]) + 0.05,
            positions[c][2],
        ];
        assert!(kernel.state(9, &positions).is_some_and(|s| s.cos < 0.0));
        if kernel.len().is_multiple_of(4) {
            let last = kernel.len() - 1;
            kernel.roles = kernel.roles.map(|role| &role[..last]);
            kernel.k = &kernel.k[..last];
        }
        let bits = |kernel: &HingeKernel| {
            let (terms, skipped, energy) = kernel.terms::<true, 3>(&positions);
            let mut bits: Vec<u64> = terms
                .as_flattened()
                .as_flattened()
                .iter()
                .map(|v| v.to_bits())
                .collect();
            bits.push(energy.to_bits());
            bits.push(skipped as u64);
            bits
        };
        let vector = bits(&kernel);
        assert!(vector.last().is_some_and(|&skipped| skipped >= 1));
        // The energy of the terms' pass is `energy`'s, which sums `energy_of` one by one.
        assert_eq!(
            vector[vector.len() - 2],
            kernel.energy(&positions).to_bits()
        );
        kernel.avx2 = false;
        assert_eq!(vector, bits(&kernel));
    }

    /// The per-mass gather adds the same terms in the same order as adding every hinge's
    /// terms to its three masses in hinge order: the forces are those bits, on 1 and 2 threads.
    #[test]
    fn the_gather_is_the_scatter_in_hinge_order() {
        let model = test_support::wide_tucks();
        let kernel = HingeKernel::new(&model);
        assert!(
            kernel.len() >= PARALLEL_HINGES,
            "the parallel paths are taken"
        );
        let positions = test_support::perturbed(&model);
        let mut scattered = vec![[0.5; 3]; positions.len()];
        for (h, [a, b, c]) in (0..kernel.len()).map(|h| (h, kernel.masses(h))) {
            let Some(s) = kernel.state(h, &positions) else {
                continue;
            };
            let t = kernel.k[h] * s.sin;
            let ga = [t * s.grad_a[0], t * s.grad_a[1]];
            let gc = [t * s.grad_c[0], t * s.grad_c[1]];
            for d in 0..2 {
                scattered[a as usize][d] -= ga[d];
                scattered[c as usize][d] -= gc[d];
                scattered[b as usize][d] += ga[d] + gc[d];
            }
        }
        for threads in [1, 2] {
            let pool = test_support::pool(threads);
            let mut gathered = vec![[0.5; 3]; positions.len()];
            pool.install(|| kernel.add_forces(&positions, &mut gathered));
            assert!(
                gathered
                    .iter()
                    .flatten()
                    .zip(scattered.iter().flatten())
                    .all(|(g, s)| g.to_bits() == s.to_bits()),
                "{threads} threads"
            );
        }
    }
}
