//! Stage 5: loop geometry (MODEL.md §5) — control points, yarn curves and tubes.
//!
//! Every stitch is drawn from the constant local matrix of its knitting type ([`shape`]),
//! placed by an isometry: the rotation taking the nominal loop axis (+y) to the current one
//! (from the stitch's root to the mass of the loop that knits it off, or from the loop below
//! when there is none above), then the translation to the root's current position (initial
//! plus displacement). The necks stay with the root; (R) the shoulders and head are carried
//! along the axis to the root of the loop above, so a held or transferred loop stays
//! interlocked however far its masses move. Feet between two neighbours move by the mean
//! displacement of both; floats run straight between the feet on either side. Each row's
//! points are joined by a centripetal Catmull–Rom curve ([`curve`]) and, for meshes, swept into
//! a tube ([`tube`]). docs/geometry.md describes the shapes and the (R) choices.

mod curve;
mod shape;
mod tube;

use std::collections::HashMap;
use std::ops::RangeInclusive;

use nalgebra::{IsometryMatrix3, Point3, Rotation3, Translation3, Vector3};

pub use curve::{distance, sample};
pub use shape::{BODY, LOWER, Matrices, Shape, UPPER};
pub use tube::{Mesh, tube};

pub use crate::diagram::{Bed, Direction};
use crate::diagram::{Diagram, Gating, LoopId, StitchKind};
use crate::model::{MassId, Model};

/// Which face the picture is seen from. A view from one side leaves out the bodies of the
/// stitches of the other layer that are hidden behind a knitted needle of this one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    Both,
    Front,
    Back,
}

/// A part of the pattern: 1-based wales (needle indices) and knitting rows, both inclusive.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Region {
    pub wales: RangeInclusive<u32>,
    pub rows: RangeInclusive<u32>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct GeometryOptions {
    /// Only the stitches in this region (all when `None`).
    pub region: Option<Region>,
    pub side: Side,
    /// Curve sampling tolerance as a fraction of the yarn radius.
    pub tolerance: f64,
}

impl Default for GeometryOptions {
    fn default() -> GeometryOptions {
        GeometryOptions {
            region: None,
            side: Side::Both,
            tolerance: 0.25,
        }
    }
}

/// A yarn's name, colour and radius (the pattern's `yarn_radius` unless the yarn sets one).
#[derive(Clone, Debug, PartialEq)]
pub struct YarnLook {
    pub name: String,
    pub color: [u8; 3],
    pub radius: f64,
}

/// One stitch's points in its row's control points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StitchPoints {
    /// The diagram loop or tuck.
    pub source: LoopId,
    pub shape: Shape,
    pub bed: Bed,
    pub needle: u32,
    /// Index of its first body point in [`YarnRow::control`].
    pub first: u32,
    /// [`BODY`], or 0 for a stitch hidden from the chosen side (only its feet are placed).
    pub count: u32,
}

/// The yarn of one knitting row.
#[derive(Clone, Debug, PartialEq)]
pub struct YarnRow {
    /// 0-based knitting row.
    pub row: u32,
    pub course: u32,
    /// Index into [`Geometry::yarns`].
    pub yarn: u32,
    /// Which way the carriage went; the points themselves are always left to right.
    pub direction: Direction,
    pub radius: f64,
    /// Feet, bodies and float points, left to right.
    pub control: Vec<[f64; 3]>,
    pub stitches: Vec<StitchPoints>,
    /// The sampled curve through `control` (empty until [`sample_curves`]).
    pub curve: Vec<[f64; 3]>,
}

/// The geometry of a diagram in one state of its model.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    pub name: String,
    pub yarns: Vec<YarnLook>,
    pub rows: Vec<YarnRow>,
    /// Stitches drawn with a body, by shape, and stitches reduced to their feet.
    pub loops: usize,
    pub tucks: usize,
    pub hidden: usize,
}

impl Geometry {
    /// The smallest box holding every curve sample (or control point, before sampling).
    pub fn bounds(&self) -> Option<([f64; 3], [f64; 3])> {
        let mut bounds: Option<([f64; 3], [f64; 3])> = None;
        for row in &self.rows {
            let points = if row.curve.is_empty() {
                &row.control
            } else {
                &row.curve
            };
            for p in points {
                let (lo, hi) = bounds.get_or_insert((*p, *p));
                for k in 0..3 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
        }
        bounds
    }

    pub fn control_point_count(&self) -> usize {
        self.rows.iter().map(|r| r.control.len()).sum()
    }

    pub fn sample_count(&self) -> usize {
        self.rows.iter().map(|r| r.curve.len()).sum()
    }
}

/// Control points and curves: [`control_points`] then [`sample_curves`].
pub fn build(
    diagram: &Diagram,
    model: &Model,
    positions: &[[f64; 3]],
    options: &GeometryOptions,
) -> Geometry {
    let mut geometry = control_points(diagram, model, positions, options);
    sample_curves(&mut geometry, options.tolerance);
    geometry
}

/// Samples every row's curve, `tolerance` being a fraction of the row's yarn radius.
pub fn sample_curves(geometry: &mut Geometry, tolerance: f64) {
    for row in &mut geometry.rows {
        let tiny = 1e-9 * row.radius;
        let mut out = std::mem::take(&mut row.curve);
        sample(&row.control, tolerance * row.radius, tiny, &mut out);
        row.curve = out;
    }
}

/// The control points of every stitch in the options' region, in the state `positions` (one
/// per mass of `model`, e.g. relaxed; `model.positions` gives the undeformed geometry).
pub fn control_points(
    diagram: &Diagram,
    model: &Model,
    positions: &[[f64; 3]],
    options: &GeometryOptions,
) -> Geometry {
    let params = model.params;
    let yarns: Vec<YarnLook> = diagram
        .yarns
        .iter()
        .map(|y| YarnLook {
            name: y.name.clone(),
            color: y.color,
            radius: y.radius.unwrap_or(params.yarn_radius),
        })
        .collect();
    let matrices: Vec<Matrices> = yarns
        .iter()
        .map(|y| Matrices::new(&params, y.radius))
        .collect();
    let (wales, rows) = match &options.region {
        Some(region) => (region.wales.clone(), region.rows.clone()),
        None => (1..=diagram.wales, 1..=diagram.rows.len() as u32),
    };
    let hidden = match options.side {
        Side::Both => None,
        Side::Front => Some(Coverage::new(diagram, Bed::Front, &rows)),
        Side::Back => Some(Coverage::new(diagram, Bed::Back, &rows)),
    };
    let placer = Placer {
        diagram,
        model,
        positions,
        below: loops_below_top(diagram, model),
        hidden,
    };
    let mut geometry = Geometry {
        name: diagram.name.clone(),
        yarns,
        rows: Vec::new(),
        loops: 0,
        tucks: 0,
        hidden: 0,
    };
    let first_row = rows.start().saturating_sub(1) as usize;
    let end_row = (*rows.end() as usize).min(diagram.rows.len());
    let mut placed = Vec::new();
    for r in first_row..end_row {
        let row = &diagram.rows[r];
        let m = &matrices[row.yarn as usize];
        placed.clear();
        for id in diagram.row_loops(r) {
            let needle = diagram.loops[id].formed.index;
            if wales.contains(&needle) {
                placed.push(placer.place(id as LoopId, m));
            }
        }
        if placed.is_empty() {
            continue;
        }
        let yarn_row = assemble(
            r as u32,
            row,
            geometry.yarns[row.yarn as usize].radius,
            &placed,
            m,
        );
        for s in &yarn_row.stitches {
            match (s.count, s.shape) {
                (0, _) => geometry.hidden += 1,
                (_, Shape::Loop) => geometry.loops += 1,
                (_, Shape::Tuck) => geometry.tucks += 1,
            }
        }
        geometry.rows.push(yarn_row);
    }
    geometry
}

/// A stitch placed in space: its nominal root, displacement, isometry and body.
struct Placed {
    source: LoopId,
    shape: Shape,
    bed: Bed,
    needle: u32,
    /// Nominal root (the mass's initial position; a tied tuck's own needle and course).
    root: [f64; 3],
    displacement: [f64; 3],
    isometry: IsometryMatrix3<f64>,
    body: Option<[[f64; 3]; BODY]>,
}

struct Placer<'a> {
    diagram: &'a Diagram,
    model: &'a Model,
    positions: &'a [[f64; 3]],
    /// For loops never knitted off: the latest loop they knitted off.
    below: HashMap<LoopId, MassId>,
    hidden: Option<Coverage>,
}

impl Placer<'_> {
    fn displacement(&self, mass: MassId) -> [f64; 3] {
        let now = self.positions[mass as usize];
        let then = self.model.positions[mass as usize];
        [now[0] - then[0], now[1] - then[1], now[2] - then[2]]
    }

    fn place(&self, id: LoopId, m: &Matrices) -> Placed {
        let d = self.diagram;
        let model = self.model;
        let stitch = &d.loops[id as usize];
        let row = &d.rows[stitch.row as usize];
        let needle = stitch.formed;
        let own_mass = match stitch.kind {
            StitchKind::Loop => Some(model.mass_of_loop[id as usize]),
            StitchKind::Tuck => stitch
                .knitted_off_by()
                .is_none()
                .then(|| model.mass_of_loop[id as usize]),
        };
        let upper = match stitch.kind {
            StitchKind::Loop => stitch
                .knitted_off_by()
                .map(|by| model.mass_of_loop[by as usize]),
            StitchKind::Tuck => own_mass.is_none().then(|| model.mass_of_loop[id as usize]),
        };
        let (root, displacement) = match own_mass {
            Some(mass) => (model.positions[mass as usize], self.displacement(mass)),
            None => (
                self.nominal_root(stitch.row, needle),
                self.tuck_displacement(id),
            ),
        };
        let now = add(root, displacement);
        let h = m.course_height;
        let (axis, reach, upper_bed, courses) = match upper {
            Some(u) => {
                let axis = sub(self.positions[u as usize], now);
                let courses = model.masses.course[u as usize].saturating_sub(row.course);
                (axis, norm(axis), model.masses.bed[u as usize], courses)
            }
            None => {
                let axis = match self.below.get(&id) {
                    Some(&b) => sub(now, self.positions[b as usize]),
                    None => [0.0, h, 0.0],
                };
                (axis, h, needle.bed, 1)
            }
        };
        let rotation = rotation_to(axis, 1e-12 * m.wale_pitch);
        let isometry =
            IsometryMatrix3::from_parts(Translation3::from(Vector3::from(now)), rotation);
        let shape = match stitch.kind {
            StitchKind::Loop => Shape::Loop,
            StitchKind::Tuck => Shape::Tuck,
        };
        let hidden = self
            .hidden
            .as_ref()
            .is_some_and(|c| c.hides(d, needle.bed, needle.index, row.course));
        let body = (!hidden).then(|| {
            let mut local = m.body(shape, needle.bed, upper_bed);
            // Upper points hang from the root of the loop above, `reach` along the axis.
            let lift = reach.max(0.3 * h)
                - match shape {
                    Shape::Loop => 0.0,
                    Shape::Tuck => m.tuck_drop(courses),
                };
            for i in UPPER {
                local[i][1] += lift;
            }
            local.map(|p| transform(&isometry, p))
        });
        Placed {
            source: id,
            shape,
            bed: needle.bed,
            needle: needle.index,
            root,
            displacement,
            isometry,
            body,
        }
    }

    /// Where a tied tuck would stand: its needle, its row's course height, its layer.
    fn nominal_root(&self, row: u32, needle: crate::diagram::Needle) -> [f64; 3] {
        let p = self.model.params;
        let offset = match (self.diagram.gating, needle.bed) {
            (Gating::Rib, Bed::Back) => p.wale_pitch / 2.0,
            _ => 0.0,
        };
        let course = self.diagram.rows[row as usize].course;
        [
            f64::from(needle.index - 1) * p.wale_pitch + offset,
            f64::from(course) * p.course_height,
            match needle.bed {
                Bed::Front => 0.0,
                Bed::Back => -p.bed_gap,
            },
        ]
    }

    /// A tied tuck has no mass: it moves with the mean of the nearest loops on either side in
    /// its row, or with the loop that knits it off when the row has no loop.
    fn tuck_displacement(&self, id: LoopId) -> [f64; 3] {
        let d = self.diagram;
        let range = d.row_loops(d.loops[id as usize].row as usize);
        let is_loop = |i: &usize| d.loops[*i].kind == StitchKind::Loop;
        let left = (range.start..id as usize).rev().find(is_loop);
        let right = (id as usize + 1..range.end).find(is_loop);
        let mass = |i: usize| self.model.mass_of_loop[i];
        match (left, right) {
            (Some(a), Some(b)) => mean(self.displacement(mass(a)), self.displacement(mass(b))),
            (Some(a), None) | (None, Some(a)) => self.displacement(mass(a)),
            (None, None) => self.displacement(self.model.mass_of_loop[id as usize]),
        }
    }
}

/// Joins a row's placed stitches: feet (shared between neighbours, or one per side of a
/// float), bodies, float points.
fn assemble(
    index: u32,
    row: &crate::diagram::Row,
    radius: f64,
    placed: &[Placed],
    m: &Matrices,
) -> YarnRow {
    let p = m.wale_pitch;
    let mut control = Vec::with_capacity(placed.len() * (BODY + 1) + 1);
    let mut stitches = Vec::with_capacity(placed.len());
    let foot = |s: &Placed, x: f64| transform(&s.isometry, [x, 0.0, m.foot_z(s.bed)]);
    control.push(foot(&placed[0], -m.foot_x));
    for (i, s) in placed.iter().enumerate() {
        let first = control.len() as u32;
        let count = match &s.body {
            Some(body) => {
                control.extend_from_slice(body);
                BODY as u32
            }
            None => 0,
        };
        stitches.push(StitchPoints {
            source: s.source,
            shape: s.shape,
            bed: s.bed,
            needle: s.needle,
            first,
            count,
        });
        let Some(t) = placed.get(i + 1) else {
            control.push(foot(s, m.foot_x));
            break;
        };
        let dx = (t.root[0] - s.root[0]).abs();
        if dx <= p * (1.0 + 1e-9) {
            // Neighbours: one foot on the sinker line between them, moved by the mean
            // displacement of the two.
            let nominal = mean(s.root, t.root);
            let z = 0.5 * (m.foot_z(s.bed) + m.foot_z(t.bed));
            let moved = mean(s.displacement, t.displacement);
            control.push(add(add(nominal, [0.0, 0.0, z]), moved));
        } else {
            let from = foot(s, m.foot_x);
            let to = foot(t, -m.foot_x);
            let between = (dx / p).round() as usize;
            control.push(from);
            for k in 1..between {
                let f = k as f64 / between as f64;
                control.push(std::array::from_fn(|c| from[c] + f * (to[c] - from[c])));
            }
            control.push(to);
        }
    }
    YarnRow {
        row: index,
        course: row.course,
        yarn: row.yarn,
        direction: row.direction,
        radius,
        control,
        stitches,
        curve: Vec::new(),
    }
}

/// The rotation taking +y to `axis`: identity for a vertical or vanishing axis, a half turn
/// about z for one pointing straight down.
fn rotation_to(axis: [f64; 3], tiny: f64) -> Rotation3<f64> {
    if norm(axis) <= tiny || (axis[0] == 0.0 && axis[2] == 0.0 && axis[1] > 0.0) {
        return Rotation3::identity();
    }
    Rotation3::rotation_between(&Vector3::y(), &Vector3::from(axis))
        .unwrap_or_else(|| Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI))
}

fn transform(isometry: &IsometryMatrix3<f64>, p: [f64; 3]) -> [f64; 3] {
    let q = isometry.transform_point(&Point3::from(p));
    [q.x, q.y, q.z]
}

/// For every loop that is never knitted off, the mass of the latest loop it knitted off.
fn loops_below_top(diagram: &Diagram, model: &Model) -> HashMap<LoopId, MassId> {
    let mut below = HashMap::new();
    for (id, l) in diagram.loops.iter().enumerate() {
        if l.kind != StitchKind::Loop {
            continue;
        }
        if let Some(by) = l.knitted_off_by()
            && diagram.loops[by as usize].knitted_off_by().is_none()
        {
            below.insert(by, model.mass_of_loop[id]);
        }
    }
    below
}

/// Which needles of one bed hold a knitted loop in which course, to tell what hides a stitch
/// of the other layer.
struct Coverage {
    bed: Bed,
    wales: usize,
    first_course: u32,
    courses: usize,
    bits: Vec<bool>,
}

impl Coverage {
    fn new(diagram: &Diagram, bed: Bed, rows: &RangeInclusive<u32>) -> Coverage {
        let course_of = |r: usize| diagram.rows.get(r).map_or(0, |row| row.course);
        let first = rows.start().saturating_sub(1) as usize;
        let last = (*rows.end() as usize).clamp(1, diagram.rows.len().max(1)) - 1;
        let first_course = course_of(first);
        let courses = (course_of(last) + 1).saturating_sub(first_course) as usize;
        let wales = diagram.wales as usize;
        let mut coverage = Coverage {
            bed,
            wales,
            first_course,
            courses,
            bits: vec![false; wales * courses],
        };
        for l in &diagram.loops {
            if l.kind != StitchKind::Loop || l.formed.bed != bed {
                continue;
            }
            let from = diagram.rows[l.row as usize].course;
            let to = l
                .knitted_off_by()
                .map_or(from + 1, |by| {
                    diagram.rows[diagram.loops[by as usize].row as usize].course
                })
                .max(from + 1);
            for course in from..to {
                coverage.set(l.formed.index, course);
            }
        }
        coverage
    }

    fn slot(&self, needle: u32, course: u32) -> Option<usize> {
        let c = course.checked_sub(self.first_course)? as usize;
        let n = (needle as usize).checked_sub(1)?;
        (c < self.courses && n < self.wales).then_some(c * self.wales + n)
    }

    fn set(&mut self, needle: u32, course: u32) {
        if let Some(i) = self.slot(needle, course) {
            self.bits[i] = true;
        }
    }

    fn covered(&self, needle: u32, course: u32) -> bool {
        self.slot(needle, course).is_some_and(|i| self.bits[i])
    }

    /// Whether a stitch of `bed` at a needle and course is hidden behind this bed's loops: under
    /// interlock gating by the needle straight across, under rib by both needles it lies between.
    fn hides(&self, diagram: &Diagram, bed: Bed, needle: u32, course: u32) -> bool {
        if bed == self.bed {
            return false;
        }
        match (diagram.gating, bed) {
            (Gating::Interlock, _) => self.covered(needle, course),
            (Gating::Rib, Bed::Back) => {
                self.covered(needle, course) && self.covered(needle + 1, course)
            }
            (Gating::Rib, Bed::Front) => {
                needle > 1 && self.covered(needle - 1, course) && self.covered(needle, course)
            }
        }
    }
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn mean(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        0.5 * (a[0] + b[0]),
        0.5 * (a[1] + b[1]),
        0.5 * (a[2] + b[2]),
    ]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

#[cfg(test)]
mod tests;
