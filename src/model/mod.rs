//! Stage 3: the yarn-level and two-layer stitch-level spring-mass models (MODEL.md §2, §3).
//!
//! One array of masses serves both levels: the yarn level joins them row by row with yarn
//! (transverse) springs, the stitch level adds intermesh (longitudinal) and shear (oblique)
//! springs between the front layer (odd columns) and the back layer (even columns). The data is
//! laid out for the relaxation, which evaluates every spring many times: positions as
//! `[f64; 3]`, springs as parallel arrays, and a CSR adjacency so forces can be gathered per
//! mass without atomics. docs/model.md describes the rules, the (R) choices and the layout.

mod build;
mod hinges;
pub mod json;
mod snapshot;

pub use build::{MAX_SPRINGS, build, build_limited};
pub use hinges::{ChainKind, Hinges, turning_angle};
pub use snapshot::snapshot_text;

use serde::Serialize;

use crate::diagnostics::Diagnostic;
use crate::diagram::{Bed, Gating, LoopId, Params};

/// Index into the masses.
pub type MassId = u32;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SpringKind {
    Yarn,
    Intermesh,
    Shear,
}

impl SpringKind {
    pub fn name(self) -> &'static str {
        match self {
            SpringKind::Yarn => "yarn",
            SpringKind::Intermesh => "intermesh",
            SpringKind::Shear => "shear",
        }
    }
}

/// What a mass stands for: a loop, or a tuck that was never knitted off.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MassKind {
    Loop,
    Tuck,
}

/// Where each mass came from, one entry per mass (struct of arrays).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Masses {
    /// 0-based knitting row that formed the loop.
    pub row: Vec<u32>,
    /// 0-based pattern course.
    pub course: Vec<u32>,
    /// 1-based needle it was formed on.
    pub needle: Vec<u32>,
    pub bed: Vec<Bed>,
    /// Index into the diagram's yarns.
    pub yarn: Vec<u32>,
    /// The diagram loop it stands for.
    pub source_loop: Vec<LoopId>,
    pub kind: Vec<MassKind>,
}

impl Masses {
    pub fn len(&self) -> usize {
        self.row.len()
    }

    pub fn is_empty(&self) -> bool {
        self.row.is_empty()
    }

    /// 1-based column: 2i-1 front, 2i back.
    pub fn column(&self, mass: MassId) -> u32 {
        let m = mass as usize;
        match self.bed[m] {
            Bed::Front => 2 * self.needle[m] - 1,
            Bed::Back => 2 * self.needle[m],
        }
    }
}

/// The springs, as parallel arrays.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Springs {
    pub a: Vec<MassId>,
    pub b: Vec<MassId>,
    pub rest: Vec<f64>,
    pub k: Vec<f64>,
    pub kind: Vec<SpringKind>,
    /// The knitting row whose yarn made the spring (for intermesh: the lower loop's row).
    pub row: Vec<u32>,
}

impl Springs {
    pub fn len(&self) -> usize {
        self.a.len()
    }

    pub fn is_empty(&self) -> bool {
        self.a.is_empty()
    }

    fn push(&mut self, a: MassId, b: MassId, rest: f64, k: f64, kind: SpringKind, row: u32) {
        self.a.push(a);
        self.b.push(b);
        self.rest.push(rest);
        self.k.push(k);
        self.kind.push(kind);
        self.row.push(row);
    }
}

/// Compressed sparse rows: the springs of mass `i` are `spring[offsets[i]..offsets[i + 1]]`,
/// with the mass at their other end in `other` at the same index.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Adjacency {
    pub offsets: Vec<u32>,
    pub other: Vec<MassId>,
    pub spring: Vec<u32>,
}

impl Adjacency {
    fn new(masses: usize, springs: &Springs) -> Adjacency {
        let mut degree = vec![0u32; masses + 1];
        for (&a, &b) in springs.a.iter().zip(&springs.b) {
            degree[a as usize + 1] += 1;
            degree[b as usize + 1] += 1;
        }
        for i in 1..=masses {
            degree[i] += degree[i - 1];
        }
        let offsets = degree;
        let mut fill = offsets.clone();
        let total = 2 * springs.len();
        let mut other = vec![0; total];
        let mut spring = vec![0; total];
        for (s, (&a, &b)) in springs.a.iter().zip(&springs.b).enumerate() {
            for (from, to) in [(a, b), (b, a)] {
                let at = fill[from as usize] as usize;
                other[at] = to;
                spring[at] = s as u32;
                fill[from as usize] += 1;
            }
        }
        Adjacency {
            offsets,
            other,
            spring,
        }
    }

    /// The springs at a mass, with the mass at each one's other end, in spring order.
    pub fn of(&self, mass: MassId) -> impl Iterator<Item = (u32, MassId)> + '_ {
        let range = self.offsets[mass as usize] as usize..self.offsets[mass as usize + 1] as usize;
        self.spring[range.clone()]
            .iter()
            .copied()
            .zip(self.other[range].iter().copied())
    }
}

/// The compiled spring-mass model of one diagram.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub name: String,
    pub gating: Gating,
    pub wales: u32,
    pub params: Params,
    /// Yarn names, colours and radii (from the diagram), indexed by `Masses::yarn`.
    pub yarns: Vec<crate::diagram::Yarn>,
    pub masses: Masses,
    /// Initial (undeformed) positions.
    pub positions: Vec<[f64; 3]>,
    pub springs: Springs,
    /// In-plane bending hinges (version 2; empty when `k_bend` is 0).
    pub hinges: Hinges,
    pub adjacency: Adjacency,
    /// For every diagram loop, the mass it is (a loop), or is tied to (a tuck knitted off).
    pub mass_of_loop: Vec<MassId>,
    /// Tucks tied to the mass of the loop that knitted them off.
    pub tucks_tied: usize,
    /// Yarn springs that would have joined a mass to itself (a tuck tied to its neighbour).
    pub self_springs_skipped: usize,
    /// Every diagram row's `at rack` racking: its yarn was laid in that layout, which the
    /// fold metrics compare its yarn springs with (docs/model.md, "Racked rows").
    pub row_racks: Vec<Option<f64>>,
}

/// The result of building a model: the model unless a limit was exceeded, and diagnostics.
#[derive(Debug)]
pub struct Built {
    pub model: Option<Model>,
    pub diagnostics: Vec<Diagnostic>,
}

impl Model {
    /// Length of spring `s` in the given positions.
    pub fn length(&self, positions: &[[f64; 3]], s: usize) -> f64 {
        let a = positions[self.springs.a[s] as usize];
        let b = positions[self.springs.b[s] as usize];
        ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt()
    }

    /// Net spring force on every mass (MODEL.md §4), gathered per mass over the adjacency so
    /// the sum's order is fixed. Springs shorter than 1e-12·p contribute nothing.
    pub fn forces(&self, positions: &[[f64; 3]]) -> Vec<[f64; 3]> {
        let tiny = 1e-12 * self.params.wale_pitch;
        (0..self.masses.len())
            .map(|i| {
                let x = positions[i];
                let mut f = [0.0; 3];
                for (s, j) in self.adjacency.of(i as MassId) {
                    let y = positions[j as usize];
                    let d = [y[0] - x[0], y[1] - x[1], y[2] - x[2]];
                    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                    if len < tiny {
                        continue;
                    }
                    let s = s as usize;
                    let scale = self.springs.k[s] * (len - self.springs.rest[s]) / len;
                    for c in 0..3 {
                        f[c] += scale * d[c];
                    }
                }
                f
            })
            .collect()
    }

    /// The largest |length - rest| / rest over all springs, and the spring, in the initial state.
    pub fn largest_initial_strain(&self) -> Option<(usize, f64)> {
        (0..self.springs.len())
            .map(|s| {
                let rest = self.springs.rest[s];
                (s, (self.length(&self.positions, s) - rest).abs() / rest)
            })
            .max_by(|x, y| x.1.total_cmp(&y.1))
    }

    /// Bytes held by the model's arrays, for the layout figures in docs/model.md.
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        let m = &self.masses;
        let s = &self.springs;
        let a = &self.adjacency;
        m.row.capacity() * 4
            + m.course.capacity() * 4
            + m.needle.capacity() * 4
            + m.bed.capacity() * size_of::<Bed>()
            + m.yarn.capacity() * 4
            + m.source_loop.capacity() * 4
            + m.kind.capacity() * size_of::<MassKind>()
            + self.positions.capacity() * 24
            + s.a.capacity() * 4
            + s.b.capacity() * 4
            + s.rest.capacity() * 8
            + s.k.capacity() * 8
            + s.kind.capacity() * size_of::<SpringKind>()
            + s.row.capacity() * 4
            + a.offsets.capacity() * 4
            + a.other.capacity() * 4
            + a.spring.capacity() * 4
            + self.mass_of_loop.capacity() * 4
            + self.hinges.a.capacity() * 12
            + self.hinges.angle.capacity() * 16
            + self.hinges.chain.capacity() * size_of::<ChainKind>()
    }

    /// The contract version the model follows (MODEL.md §6): 2 with hinges or planar layers.
    pub fn version(&self) -> u32 {
        if self.params.is_version_1() { 1 } else { 2 }
    }
}

#[cfg(test)]
mod tests;
