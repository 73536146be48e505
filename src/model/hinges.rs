//! Bending hinges (MODEL.md §3, version 2): in-plane angle hinges on the row chains (three
//! consecutive masses of a row's yarn) and the wale chains (a loop, the loop that knits it off
//! and the loop that knits that one off).

use std::collections::HashSet;

use super::*;

/// Which chain a hinge bends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ChainKind {
    Row,
    Wale,
}

impl ChainKind {
    pub fn name(self) -> &'static str {
        match self {
            ChainKind::Row => "row",
            ChainKind::Wale => "wale",
        }
    }
}

/// The hinges, as parallel arrays: b is the middle mass, `angle` the initial signed turning
/// angle θ₀ in the x–y plane from b − a to c − b.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Hinges {
    pub a: Vec<MassId>,
    pub b: Vec<MassId>,
    pub c: Vec<MassId>,
    pub angle: Vec<f64>,
    pub k: Vec<f64>,
    pub chain: Vec<ChainKind>,
}

impl Hinges {
    pub fn len(&self) -> usize {
        self.a.len()
    }

    pub fn is_empty(&self) -> bool {
        self.a.is_empty()
    }

    pub fn count(&self, chain: ChainKind) -> usize {
        self.chain.iter().filter(|&&c| c == chain).count()
    }
}

/// The signed turning angle in the x–y plane from e₁ = b − a to e₂ = c − b, and the shorter
/// edge's in-plane length.
pub fn turning_angle(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> (f64, f64) {
    let e1 = [b[0] - a[0], b[1] - a[1]];
    let e2 = [c[0] - b[0], c[1] - b[1]];
    let cross = e1[0] * e2[1] - e1[1] * e2[0];
    let dot = e1[0] * e2[0] + e1[1] * e2[1];
    let shorter = e1[0].hypot(e1[1]).min(e2[0].hypot(e2[1]));
    (cross.atan2(dot), shorter)
}

/// Collects the hinges of a model being built.
pub(super) struct HingeBuilder<'p> {
    positions: &'p [[f64; 3]],
    /// A chain whose initial in-plane edge is shorter than this gets no hinge (the f–b yarn
    /// step of interlock gating, where the turning angle is undefined).
    shortest_edge: f64,
    k: f64,
    hinges: Hinges,
    /// Row chains already made (middle mass, the ends ordered): a chain through a mass with
    /// tucks tied to it can be met again in another row.
    seen: HashSet<(MassId, MassId, MassId)>,
}

impl<'p> HingeBuilder<'p> {
    pub fn new(params: &Params, positions: &'p [[f64; 3]]) -> HingeBuilder<'p> {
        HingeBuilder {
            positions,
            shortest_edge: params.wale_pitch / 4.0,
            k: params.k_bend * params.k_yarn * params.wale_pitch * params.wale_pitch,
            hinges: Hinges::default(),
            seen: HashSet::new(),
        }
    }

    /// The row chains of one row's yarn order (`visited`: the mass each visited unit stands
    /// for); `repeatable` says whether a mass can stand in more than one row's order (it has
    /// tucks tied to it), so only chains through such masses are looked up.
    pub fn row(&mut self, visited: impl Iterator<Item = MassId>, repeatable: &[bool]) {
        let mut chain: [MassId; 3] = [0; 3];
        let mut len = 0;
        for mass in visited {
            if len > 0 && chain[len.min(3) - 1] == mass {
                continue; // a run of nodes standing for one mass is one entry
            }
            if len == 3 {
                chain = [chain[1], chain[2], mass];
            } else {
                chain[len] = mass;
                len += 1;
            }
            if len == 3 {
                let [a, b, c] = chain;
                if a == c {
                    continue;
                }
                if chain.iter().any(|&m| repeatable[m as usize]) {
                    let key = (b, a.min(c), a.max(c));
                    if !self.seen.insert(key) {
                        continue;
                    }
                }
                self.push(a, b, c, ChainKind::Row);
            }
        }
    }

    /// The wale chain from loop `a` up (`up[m]`: the mass that knits m off).
    pub fn wale(&mut self, a: MassId, up: &[MassId], none: MassId) {
        let b = up[a as usize];
        if b == none {
            return;
        }
        let c = up[b as usize];
        if c == none || c == a {
            return;
        }
        self.push(a, b, c, ChainKind::Wale);
    }

    fn push(&mut self, a: MassId, b: MassId, c: MassId, chain: ChainKind) {
        let p = self.positions;
        let (angle, shorter) = turning_angle(p[a as usize], p[b as usize], p[c as usize]);
        if shorter < self.shortest_edge {
            return;
        }
        let h = &mut self.hinges;
        h.a.push(a);
        h.b.push(b);
        h.c.push(c);
        h.angle.push(angle);
        h.k.push(self.k);
        h.chain.push(chain);
    }

    /// The hinges, their columns cut to their length: grown by doubling, they would keep up
    /// to as much again unused for as long as the model lives.
    pub fn finish(mut self) -> Hinges {
        let h = &mut self.hinges;
        h.a.shrink_to_fit();
        h.b.shrink_to_fit();
        h.c.shrink_to_fit();
        h.angle.shrink_to_fit();
        h.k.shrink_to_fit();
        h.chain.shrink_to_fit();
        self.hinges
    }
}
