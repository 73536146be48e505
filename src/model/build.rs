//! Building the model from the diagram: masses, initial positions, then the yarn, intermesh
//! and shear springs, then the adjacency.

use super::hinges::HingeBuilder;
use super::*;
use crate::diagnostics::Span;
use crate::diagram::{Diagram, Needle, StitchKind, racked_position, racked_yarn_may_turn};

/// Most springs a model may have (about 12 million masses).
pub const MAX_SPRINGS: usize = 50_000_000;

const NO_MASS: MassId = MassId::MAX;

/// Builds the yarn-level and stitch-level model of a diagram.
pub fn build(diagram: &Diagram) -> Built {
    build_limited(diagram, MAX_SPRINGS)
}

/// [`build`] with another spring limit (the editor builds regions; tests use small limits).
pub fn build_limited(diagram: &Diagram, max_springs: usize) -> Built {
    let mut diagnostics = Vec::new();
    let bound = spring_bound(diagram);
    if bound > max_springs {
        diagnostics.push(
            Diagnostic::error(
                "knit::model_limit",
                format!(
                    "the model would have up to {bound} springs ({} loops and tucks), the limit is {max_springs}",
                    diagram.loops.len()
                ),
                diagram.rows.first().map_or(Span::new(0, 0), |r| r.span),
            )
            .with_label("the knitting starts here")
            .with_help("build a smaller region of the pattern: fewer wales or fewer repeats"),
        );
        return Built {
            model: None,
            diagnostics,
        };
    }
    diagnostics.extend(racked_crossings(diagram));
    let model = Builder::new(diagram).build();
    Built {
        model: Some(model),
        diagnostics,
    }
}

/// A warning for every racked row (once per statement) whose yarn, laid in the carriage's order
/// at its racking, may relax either way round between two of its loops
/// (`racked_yarn_may_turn`: a cast-on at rack -2 laying b3 left of f2, which stands right of it
/// at rack 0): where the loops are free to turn (at the row's ends) the fabric has an
/// equilibrium for each way (docs/model.md, "The hard cases").
fn racked_crossings(diagram: &Diagram) -> Vec<Diagnostic> {
    let gating = diagram.gating.row_racking();
    let mut warnings = Vec::new();
    let mut warned = std::collections::HashSet::new();
    for (r, row) in diagram.rows.iter().enumerate() {
        let Some(rack) = row.rack else { continue };
        // A row written once inside a repeat is warned of once.
        if warned.contains(&row.span) {
            continue;
        }
        let order = diagram.yarn_order(r);
        let crossings = order
            .windows(2)
            .filter(|pair| {
                let [u, v] = [pair[0], pair[1]].map(|i| diagram.loops[i].formed);
                racked_yarn_may_turn(u, v, rack, gating)
            })
            .count();
        if crossings == 0 {
            continue;
        }
        warned.insert(row.span);
        warnings.push(
            Diagnostic::warning(
                "knit::racked_crossing",
                format!(
                    "at rack {rack} this row joins {crossings} pairs of its loops otherwise than they stand at rack {gating}"
                ),
                row.span,
            )
            .with_label("its yarn doubles back across its loops")
            .with_help(
                "each such piece of yarn can relax either way round, so the fabric can have more \
                 than one equilibrium; `knitc relax` returns the one its solver reaches (its \
                 energy is in the summary) and another solver may reach another",
            ),
        );
    }
    warnings
}

/// An upper bound on the springs, counted without building: every row joins its visited units
/// in a chain, every loop has at most one intermesh spring, every yarn spring makes at most two
/// shear springs.
fn spring_bound(diagram: &Diagram) -> usize {
    let yarn: usize = (0..diagram.rows.len())
        .map(|r| diagram.row_loops(r).len().saturating_sub(1))
        .sum();
    let intermesh = diagram
        .loops
        .iter()
        .filter(|l| l.kind == StitchKind::Loop && l.knitted_off_by().is_some())
        .count();
    3 * yarn + intermesh
}

struct Builder<'d> {
    diagram: &'d Diagram,
    params: Params,
    offset: f64,
    masses: Masses,
    mass_of_loop: Vec<MassId>,
    /// For every mass, the mass of the loop that knits it off.
    up: Vec<MassId>,
    springs: Springs,
    tucks_tied: usize,
    self_springs_skipped: usize,
}

impl<'d> Builder<'d> {
    fn new(diagram: &'d Diagram) -> Builder<'d> {
        let params = diagram.params;
        let offset = match diagram.gating {
            Gating::Interlock => 0.0,
            Gating::Rib => params.wale_pitch / 2.0,
        };
        Builder {
            diagram,
            params,
            offset,
            masses: Masses::default(),
            mass_of_loop: vec![NO_MASS; diagram.loops.len()],
            up: Vec::new(),
            springs: Springs::default(),
            tucks_tied: 0,
            self_springs_skipped: 0,
        }
    }

    /// Nominal x of a needle's unit: (i - 1)·p, plus the gating offset on the back.
    fn x(&self, needle: Needle) -> f64 {
        let x = f64::from(needle.index - 1) * self.params.wale_pitch;
        match needle.bed {
            Bed::Front => x,
            Bed::Back => x + self.offset,
        }
    }

    /// z of a layer: 0 front, -g back.
    fn z(&self, bed: Bed) -> f64 {
        match bed {
            Bed::Front => 0.0,
            Bed::Back => -self.params.bed_gap,
        }
    }

    fn build(mut self) -> Model {
        self.masses();
        let positions = self.positions();
        self.springs();
        let hinges = self.hinges(&positions);
        let adjacency = Adjacency::new(self.masses.len(), &self.springs);
        let d = self.diagram;
        Model {
            name: d.name.clone(),
            gating: d.gating,
            wales: d.wales,
            params: self.params,
            yarns: d.yarns.clone(),
            masses: self.masses,
            positions,
            springs: self.springs,
            hinges,
            adjacency,
            mass_of_loop: self.mass_of_loop,
            tucks_tied: self.tucks_tied,
            self_springs_skipped: self.self_springs_skipped,
            row_racks: d.rows.iter().map(|r| r.rack).collect(),
        }
    }

    /// One mass per loop formed, and per tuck never knitted off; the other tucks are tied to
    /// the mass of the loop that knits them off.
    fn masses(&mut self) {
        let d = self.diagram;
        let count = d
            .loops
            .iter()
            .filter(|l| l.kind == StitchKind::Loop || l.knitted_off_by().is_none())
            .count();
        let m = &mut self.masses;
        for v in [
            &mut m.row,
            &mut m.course,
            &mut m.needle,
            &mut m.yarn,
            &mut m.source_loop,
        ] {
            v.reserve_exact(count);
        }
        m.bed.reserve_exact(count);
        m.kind.reserve_exact(count);
        for (id, l) in d.loops.iter().enumerate() {
            let kind = match (l.kind, l.knitted_off_by()) {
                (StitchKind::Loop, _) => MassKind::Loop,
                (StitchKind::Tuck, None) => MassKind::Tuck,
                (StitchKind::Tuck, Some(_)) => continue,
            };
            let row = &d.rows[l.row as usize];
            self.mass_of_loop[id] = m.row.len() as MassId;
            m.row.push(l.row);
            m.course.push(row.course);
            m.needle.push(l.formed.index);
            m.bed.push(l.formed.bed);
            m.yarn.push(row.yarn);
            m.source_loop.push(id as LoopId);
            m.kind.push(kind);
        }
        for (id, l) in d.loops.iter().enumerate() {
            if let (StitchKind::Tuck, Some(by)) = (l.kind, l.knitted_off_by()) {
                self.mass_of_loop[id] = self.mass_of_loop[by as usize];
                self.tucks_tied += 1;
            }
        }
        self.up = m
            .source_loop
            .iter()
            .map(|&l| {
                d.loops[l as usize]
                    .knitted_off_by()
                    .map_or(NO_MASS, |by| self.mass_of_loop[by as usize])
            })
            .collect();
    }

    /// The regular, upright structure. (R) n loops of one column in one course sit at
    /// y = h·(c + k/n), k in knitting order, so no two masses start at the same point.
    fn positions(&self) -> Vec<[f64; 3]> {
        let m = &self.masses;
        let h = self.params.course_height;
        let mut positions = Vec::with_capacity(m.len());
        let mut count = vec![0u32; 2 * self.diagram.wales as usize + 1];
        let mut seen = vec![0u32; count.len()];
        let mut start = 0;
        while start < m.len() {
            // Masses are in knitting order and courses never go down, so a course is a run.
            let course = m.course[start];
            let end = start + m.course[start..].partition_point(|&c| c == course);
            for i in start..end {
                count[m.column(i as MassId) as usize] += 1;
            }
            for i in start..end {
                let column = m.column(i as MassId) as usize;
                let needle = Needle {
                    bed: m.bed[i],
                    index: m.needle[i],
                };
                let n = count[column];
                let k = seen[column];
                seen[column] += 1;
                let y = h * (f64::from(course) + f64::from(k) / f64::from(n));
                positions.push([self.x(needle), y, self.z(m.bed[i])]);
            }
            for i in start..end {
                let column = m.column(i as MassId) as usize;
                count[column] = 0;
                seen[column] = 0;
            }
            start = end;
        }
        positions
    }

    fn springs(&mut self) {
        let d = self.diagram;
        let p = self.params;
        let bound = spring_bound(d);
        for v in [
            &mut self.springs.a,
            &mut self.springs.b,
            &mut self.springs.row,
        ] {
            v.reserve(bound);
        }
        self.springs.rest.reserve(bound);
        self.springs.k.reserve(bound);
        self.springs.kind.reserve(bound);
        // A mass without tucks tied to it appears once in all the rows' chains (as its own
        // loop), so a yarn pair can repeat only when one of its masses has tucks tied to it
        // (it stands in the chain once per tuck): only those pairs are looked up. Shear pairs
        // are all looked up.
        let mut tuck_target = vec![false; self.masses.len()];
        for (id, l) in d.loops.iter().enumerate() {
            if l.kind == StitchKind::Tuck && l.knitted_off_by().is_some() {
                tuck_target[self.mass_of_loop[id] as usize] = true;
            }
        }
        let mut yarn_pairs = PairIndex::new(self.masses.len(), 0);
        let mut shear_pairs = PairIndex::new(self.masses.len(), 2 * bound / 3);

        // Yarn springs: each row's visited units in the order its yarn meets them (column
        // order, or a racked row's order); a tuck stands for the mass it is tied to, its rest
        // length measured from its own needle; a racked row's measured at its racking.
        for r in 0..d.rows.len() {
            let order = d.yarn_order(r);
            let rack = d.rows[r].rack;
            for pair in order.windows(2) {
                let (u, v) = (pair[0], pair[1]);
                let (lu, lv) = (&d.loops[u], &d.loops[v]);
                let (a, b) = (self.mass_of_loop[u], self.mass_of_loop[v]);
                if a == b {
                    self.self_springs_skipped += 1;
                    continue;
                }
                if tuck_target[a as usize] || tuck_target[b as usize] {
                    if yarn_pairs.contains(&self.springs, a, b) {
                        continue;
                    }
                    yarn_pairs.add(self.springs.len(), a, b);
                }
                let dx = match rack {
                    Some(rack) => {
                        p.wale_pitch
                            * (racked_position(lv.formed, rack) - racked_position(lu.formed, rack))
                    }
                    None => self.x(lv.formed) - self.x(lu.formed),
                };
                let dz = self.z(lv.formed.bed) - self.z(lu.formed.bed);
                let rest = (dx * dx + dz * dz).sqrt();
                let k = p.k_yarn * p.wale_pitch / rest;
                self.springs.push(a, b, rest, k, SpringKind::Yarn, r as u32);
            }
        }
        let yarn_springs = self.springs.len();

        // Intermesh springs: every loop to the loop that knits it off.
        let h = p.course_height;
        for a in 0..self.masses.len() {
            let b = self.up[a];
            if b == NO_MASS {
                continue;
            }
            let dz = self.z(self.masses.bed[b as usize]) - self.z(self.masses.bed[a]);
            let rest = (h * h + dz * dz).sqrt();
            let k = p.k_wale * h / rest;
            let row = self.masses.row[a];
            self.springs
                .push(a as MassId, b, rest, k, SpringKind::Intermesh, row);
        }

        // Shear springs (R): for every yarn spring (a, b), a to the loop that knits b off and
        // b to the loop that knits a off, unless that is a or b or already an intermesh pair.
        let diagonal = (p.wale_pitch.powi(2) + h * h).sqrt();
        for s in 0..yarn_springs {
            let (a, b, row) = (self.springs.a[s], self.springs.b[s], self.springs.row[s]);
            for (from, via) in [(a, b), (b, a)] {
                let to = self.up[via as usize];
                if to == NO_MASS || to == a || to == b || self.intermeshed(from, to) {
                    continue;
                }
                if shear_pairs.contains(&self.springs, from, to) {
                    continue;
                }
                shear_pairs.add(self.springs.len(), from, to);
                let (nf, nt) = (self.needle_of(from), self.needle_of(to));
                let dx = self.x(nt) - self.x(nf);
                let dz = self.z(nt.bed) - self.z(nf.bed);
                let rest = (dx * dx + h * h + dz * dz).sqrt();
                let k = p.k_shear * diagonal / rest;
                self.springs.push(from, to, rest, k, SpringKind::Shear, row);
            }
        }
    }

    /// The bending hinges (MODEL.md §3, version 2): none when `k_bend` is 0.
    fn hinges(&self, positions: &[[f64; 3]]) -> Hinges {
        if self.params.k_bend == 0.0 {
            return Hinges::default();
        }
        let d = self.diagram;
        let mut repeatable = vec![false; self.masses.len()];
        for (id, l) in d.loops.iter().enumerate() {
            if l.kind == StitchKind::Tuck && l.knitted_off_by().is_some() {
                repeatable[self.mass_of_loop[id] as usize] = true;
            }
        }
        let mut builder = HingeBuilder::new(&self.params, positions);
        for r in 0..d.rows.len() {
            let chain: Vec<MassId> = d
                .yarn_order(r)
                .iter()
                .map(|&u| self.mass_of_loop[u])
                .collect();
            if d.rows[r].rack.is_none() {
                builder.row(chain.into_iter(), &repeatable);
                continue;
            }
            // (R) A racked row's yarn doubles back wherever it crosses to a needle that
            // stands on the other side at the gating: there its in-plane turning angle is ±π,
            // undefined, so it bends only along its runs that keep one direction.
            let x = |m: MassId| positions[m as usize][0];
            let mut start = 0;
            for i in 1..chain.len() {
                let reverses = i + 1 < chain.len()
                    && (x(chain[i]) - x(chain[i - 1])) * (x(chain[i + 1]) - x(chain[i])) < 0.0;
                if reverses || i + 1 == chain.len() {
                    builder.row(chain[start..=i].iter().copied(), &repeatable);
                    start = i;
                }
            }
        }
        for a in 0..self.masses.len() {
            builder.wale(a as MassId, &self.up, NO_MASS);
        }
        builder.finish()
    }

    fn intermeshed(&self, a: MassId, b: MassId) -> bool {
        self.up[a as usize] == b || self.up[b as usize] == a
    }

    fn needle_of(&self, mass: MassId) -> Needle {
        Needle {
            bed: self.masses.bed[mass as usize],
            index: self.masses.needle[mass as usize],
        }
    }
}

/// The springs of one kind at each mass as intrusive linked lists, to find whether a pair
/// already has one by walking a mass's few springs (no hashing of millions of pairs).
struct PairIndex {
    head: Vec<u32>,
    /// For spring s: the next spring at its `a` end and at its `b` end (springs of other kinds
    /// have unused entries).
    next: Vec<[u32; 2]>,
}

const END: u32 = u32::MAX;

impl PairIndex {
    fn new(masses: usize, springs: usize) -> PairIndex {
        PairIndex {
            head: vec![END; masses],
            next: Vec::with_capacity(springs),
        }
    }

    fn contains(&self, springs: &Springs, a: MassId, b: MassId) -> bool {
        let mut s = self.head[a as usize];
        while s != END {
            let i = s as usize;
            let at_a = springs.a[i] == a;
            let other = if at_a { springs.b[i] } else { springs.a[i] };
            if other == b {
                return true;
            }
            s = self.next[i][usize::from(!at_a)];
        }
        false
    }

    /// Records spring `s` (about to be pushed) between a and b.
    fn add(&mut self, s: usize, a: MassId, b: MassId) {
        if self.next.len() <= s {
            self.next.resize(s + 1, [END; 2]);
        }
        self.next[s] = [self.head[a as usize], self.head[b as usize]];
        self.head[a as usize] = s as u32;
        self.head[b as usize] = s as u32;
    }
}
