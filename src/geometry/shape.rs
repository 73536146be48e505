//! The constant local control-point matrices of the knitting types (MODEL.md §5).
//!
//! A stitch's body is six points in yarn order, left to right: neck, shoulder, head, head,
//! shoulder, neck. The necks are held by the stitch's own root; the shoulders and heads by the
//! root of the loop that knits it off, which is why they are given relative to that root
//! (nominally one course, `h`, above). The feet are not in the matrix: they sit on the sinker
//! line between two neighbours and are placed from both (see `mod.rs`). Coordinates are in the
//! loop's frame: x across the wale, y up the nominal axis, z out of the front face.

use crate::diagram::{Bed, Params};

/// What a stitch is drawn as.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Shape {
    /// The eight-point loop, its legs on the face side of the layer.
    Loop,
    /// An open arc reaching up to the loop that knits it off, behind the loops around it.
    Tuck,
}

impl Shape {
    pub fn name(self) -> &'static str {
        match self {
            Shape::Loop => "loop",
            Shape::Tuck => "tuck",
        }
    }
}

/// Body points held by the stitch's own root (the necks).
pub const LOWER: [usize; 2] = [0, 5];
/// Body points held by the root of the loop above (shoulders and heads).
pub const UPPER: [usize; 4] = [1, 2, 3, 4];
/// Points in a stitch's body.
pub const BODY: usize = 6;

/// The matrices of one pattern, sized from its wale pitch, course height and yarn radius.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrices {
    /// Front-layer loop; the back layer mirrors z.
    pub front_loop: [[f64; 3]; BODY],
    pub front_tuck: [[f64; 3]; BODY],
    /// A foot: half a pitch out from the root on the sinker line, behind the legs.
    pub foot_x: f64,
    pub foot_z: f64,
    pub course_height: f64,
    pub wale_pitch: f64,
}

impl Matrices {
    /// `radius` is the yarn radius r; the legs lie 2r in front of the layer, heads and feet 2r
    /// behind it, so the legs of a loop pass over the head of the loop below and its head
    /// passes under the legs of the loop above.
    pub fn new(params: &Params, radius: f64) -> Matrices {
        let p = params.wale_pitch;
        let h = params.course_height;
        let d = 2.0 * radius;
        // Necks: where the legs pass through the head of the loop below. Shoulders: the widest
        // point, just above the root of the loop above. Heads: the arc hidden behind the legs
        // of the loop above (relative to its root).
        let neck = [0.13 * p, 0.28 * h, d];
        let shoulder = [0.39 * p, 0.06 * h, d];
        let head = [0.2 * p, 0.44 * h, -d];
        let front_loop = mirror_pairs(neck, shoulder, head);
        // A tuck is held on the needle, not pulled through: its legs and arc stay behind the
        // face of the loops around it, and its arc wraps the loop above a little below the head
        // of the loop held with it.
        let tuck_leg = [0.3 * p, 0.3 * h, -d];
        let tuck_shoulder = [0.36 * p, -0.1 * h, -d];
        let tuck_head = [0.22 * p, 0.3 * h, -1.25 * d];
        let front_tuck = mirror_pairs(tuck_leg, tuck_shoulder, tuck_head);
        Matrices {
            front_loop,
            front_tuck,
            foot_x: p / 2.0,
            foot_z: -d,
            course_height: h,
            wale_pitch: p,
        }
    }

    /// The body of a stitch: lower points mirrored for `bed`, upper points for `upper_bed` (the
    /// bed of the loop that holds them), as local coordinates.
    pub fn body(&self, shape: Shape, bed: Bed, upper_bed: Bed) -> [[f64; 3]; BODY] {
        let mut points = match shape {
            Shape::Loop => self.front_loop,
            Shape::Tuck => self.front_tuck,
        };
        for i in LOWER {
            points[i][2] *= side(bed);
        }
        for i in UPPER {
            points[i][2] *= side(upper_bed);
        }
        points
    }

    /// A tuck's arc drops a little for every course between it and the loop that knits it off,
    /// so tucks stacked on one needle do not lie on top of each other.
    pub fn tuck_drop(&self, courses: u32) -> f64 {
        0.1 * self.course_height * f64::from(courses.clamp(1, 3) - 1)
    }

    /// z of a foot relative to its layer.
    pub fn foot_z(&self, bed: Bed) -> f64 {
        self.foot_z * side(bed)
    }
}

/// +1 on the front layer, -1 on the back (seen from the front, a back loop shows its reverse).
pub fn side(bed: Bed) -> f64 {
    match bed {
        Bed::Front => 1.0,
        Bed::Back => -1.0,
    }
}

/// Left neck, shoulder, head, then the right ones in reverse order (x negated).
fn mirror_pairs(neck: [f64; 3], shoulder: [f64; 3], head: [f64; 3]) -> [[f64; 3]; BODY] {
    let left = |[x, y, z]: [f64; 3]| [-x, y, z];
    [left(neck), left(shoulder), left(head), head, shoulder, neck]
}
