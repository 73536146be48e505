//! Stage 2: the knitting diagram — the file run as a machine would run it (MODEL.md §1).
//!
//! [`lower`] walks the syntax tree with needle stacks, racking and a pattern-course counter and
//! produces a [`Diagram`]: for every knitting row its yarn, direction, course and the operation
//! on every front and back needle; for every loop (and tuck) where it was formed, which needle
//! held it when it was knitted off, and which loop knitted it off; the transfers and racks
//! between rows. Later stages read only this.

mod chart_text;
pub mod courses;
pub mod directives;
mod lower;
pub mod params;

pub use chart_text::{ChartOptions, chart_text};
pub use directives::{Directive, DirectiveKind, MachineSetup};
pub use lower::{LONG_FLOAT_NEEDLES, Lowered, MAX_STITCHES, MAX_TRANSFERS, MAX_WALES, lower};
pub use params::Params;

use crate::diagnostics::Span;
pub use crate::syntax::ast::{Bed, Direction};

/// What the yarn does at one needle in one row.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Op {
    /// `-`: the yarn passes the needle.
    Float,
    /// `K`: a new loop is formed; the needle's old loops and tucks are knitted off through it.
    Knit,
    /// `T`: the yarn is held on the needle without knitting off.
    Tuck,
}

impl Op {
    pub fn symbol(self) -> char {
        match self {
            Op::Float => '-',
            Op::Knit => 'K',
            Op::Tuck => 'T',
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Gating {
    /// Needle-to-needle: bN straight across fN.
    Interlock,
    /// Needle-to-trick: bN half a pitch right of fN.
    Rib,
}

impl Gating {
    pub fn name(self) -> &'static str {
        match self {
            Gating::Interlock => "interlock",
            Gating::Rib => "rib",
        }
    }

    /// The machine racking its plain rows are knitted at: needle to needle (0) for
    /// interlock, the quarter-pitch all-needle racking for rib, where `bN` stands between
    /// `fN` and `f(N+1)`.
    pub fn row_racking(self) -> f64 {
        match self {
            Gating::Interlock => 0.0,
            Gating::Rib => 0.25,
        }
    }
}

/// A needle on one bed; `index` is 1-based (1..=wales).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Needle {
    pub bed: Bed,
    pub index: u32,
}

impl std::fmt::Display for Needle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}{}", self.bed.letter(), self.index)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Yarn {
    pub name: String,
    pub color: [u8; 3],
    /// Overrides `yarn_radius` when given.
    pub radius: Option<f64>,
    pub span: Span,
}

impl Yarn {
    pub fn color_hex(&self) -> String {
        let [r, g, b] = self.color;
        format!("#{r:02x}{g:02x}{b:02x}")
    }
}

/// One pass of one yarn across the bed.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Index into [`Diagram::yarns`].
    pub yarn: u32,
    pub direction: Direction,
    /// 0-based pattern course.
    pub course: u32,
    /// The `row` statement (shared by every repetition of it).
    pub span: Span,
    /// Index of this row's first entry in [`Diagram::loops`]; a row's loops and tucks are
    /// stored in column order (f1, b1, f2, b2, ...).
    pub first_loop: u32,
    /// `at rack R`: the machine racking the row is knitted at (knitout's: `bN` stands at
    /// N + R), or None for the gating's own.
    pub rack: Option<f64>,
}

/// Where a needle stands along the bed while a row is knitted at racking `rack`, in wale
/// pitches from needle 1's front: the front bed fixed, the back bed shifted. The quarter-pitch
/// all-needle racking (R = k + 0.25) is drawn half a pitch over, as rib gating draws it, so
/// that a row at the gating's racking stands where its plain row stands (docs/model.md,
/// "Racked rows").
pub fn racked_position(needle: Needle, rack: f64) -> f64 {
    let at = f64::from(needle.index - 1);
    match needle.bed {
        Bed::Front => at,
        Bed::Back => at + rack.floor() + if rack.fract() == 0.0 { 0.0 } else { 0.5 },
    }
}

/// Whether the yarn of a row knitted at `rack` from needle `u` to needle `v` may relax either
/// way round: it is not laid the same strict way along the bed as the two needles stand at the
/// gating's racking `standing` (it runs back across them, or they stand together at one of the
/// two rackings and apart at the other). Such a piece can end on either side, so the fold
/// metrics do not count it as a flip and the model builder warns of the rows that have one.
pub fn racked_yarn_may_turn(u: Needle, v: Needle, rack: f64, standing: f64) -> bool {
    let laid = racked_position(v, rack) - racked_position(u, rack);
    let stands = racked_position(v, standing) - racked_position(u, standing);
    laid * stands <= 0.0 && (laid, stands) != (0.0, 0.0)
}

/// Whether a machine knits both beds at racking `rack`: a whole racking or the quarter-pitch
/// all-needle one beside it (k + 0.25).
pub fn knittable_racking(rack: f64) -> bool {
    rack.is_finite() && matches!(rack - rack.floor(), 0.0 | 0.25)
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum StitchKind {
    Loop,
    Tuck,
}

/// Index into [`Diagram::loops`].
pub type LoopId = u32;

/// A loop or a tuck, from where it was formed to where it was knitted off.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Loop {
    /// 0-based knitting row that formed it.
    pub row: u32,
    /// The needle it was formed on.
    pub formed: Needle,
    pub kind: StitchKind,
    /// The needle holding it when it was knitted off or dropped (after transfers), or at the
    /// end.
    pub held: Needle,
    /// Whether a `drop` took it off its needle: then no later loop knits it off.
    pub dropped: bool,
    knitted_off_by: LoopId,
}

const NOT_KNITTED_OFF: LoopId = LoopId::MAX;

impl Loop {
    /// The later loop that knitted this one off, if any.
    pub fn knitted_off_by(&self) -> Option<LoopId> {
        (self.knitted_off_by != NOT_KNITTED_OFF).then_some(self.knitted_off_by)
    }

    /// The column of the yarn-level model (MODEL.md §2): 2i-1 front, 2i back.
    pub fn column(&self) -> u32 {
        column(self.formed)
    }
}

/// Column of a needle's unit: 2i-1 for the front, 2i for the back.
pub fn column(needle: Needle) -> u32 {
    match needle.bed {
        Bed::Front => 2 * needle.index - 1,
        Bed::Back => 2 * needle.index,
    }
}

/// `f3`, or `fs3` for the slider of needle f3 (knitout's spelling).
pub fn place_name(needle: Needle, slider: bool) -> String {
    if slider {
        format!("{}s{}", needle.bed.letter(), needle.index)
    } else {
        needle.to_string()
    }
}

/// Something that happens between knitting rows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    /// The row this event happens before (`rows.len()` for events after the last row).
    pub before_row: u32,
    /// The statement that caused it (an `xfer`, `drop`, `rack` or `cable`).
    pub span: Span,
    pub kind: EventKind,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EventKind {
    Rack(i32),
    /// All loops of `from` moved onto `to` (stacking on what `to` held).
    Transfer {
        from: Needle,
        to: Needle,
        /// Loops and tucks moved.
        loops: u32,
        racking: i32,
        /// `from` is the needle's slider: the loops it held go back to a needle.
        from_slider: bool,
        /// `to` is the needle's slider: the loops are held there, apart from the needle's own.
        to_slider: bool,
    },
    /// The loops of `needle` left it (`loops` of them, possibly none).
    Drop {
        needle: Needle,
        loops: u32,
    },
}

/// The lowered file. Rows are in knitting order (row 0 is the bottom row).
#[derive(Clone, Debug, PartialEq)]
pub struct Diagram {
    pub name: String,
    pub gating: Gating,
    pub wales: u32,
    pub yarns: Vec<Yarn>,
    pub params: Params,
    pub rows: Vec<Row>,
    /// One op per unit, `rows × 2 × wales`, row by row, the front bed's needles then the back's.
    units: Vec<Op>,
    pub loops: Vec<Loop>,
    /// Sorted by `before_row`.
    pub events: Vec<Event>,
    /// Number of pattern courses.
    pub courses: u32,
    /// The machine header and the directives between the rows (the model ignores them).
    pub machine: MachineSetup,
}

impl Diagram {
    /// The ops of one bed in one row, needle 1 first.
    pub fn row_ops(&self, row: usize, bed: Bed) -> &[Op] {
        let w = self.wales as usize;
        let start = row * 2 * w + if bed == Bed::Back { w } else { 0 };
        &self.units[start..start + w]
    }

    /// The op at a needle (1-based) in a row.
    pub fn op(&self, row: usize, needle: Needle) -> Op {
        self.row_ops(row, needle.bed)[needle.index as usize - 1]
    }

    /// The loops and tucks formed in a row, in column order.
    pub fn row_loops(&self, row: usize) -> std::ops::Range<usize> {
        let start = self.rows[row].first_loop as usize;
        let end = self
            .rows
            .get(row + 1)
            .map_or(self.loops.len(), |r| r.first_loop as usize);
        start..end
    }

    /// The loops and tucks of a row in the order its yarn meets them: column order, or for a
    /// row at its own racking, the order of [`racked_position`] (a front needle before the
    /// back needle standing at its place, as in column order).
    pub fn yarn_order(&self, row: usize) -> Vec<usize> {
        let mut order: Vec<usize> = self.row_loops(row).collect();
        if let Some(rack) = self.rows[row].rack {
            // Positions are multiples of half a pitch: exact as integers of half pitches.
            let key = |&i: &usize| {
                let needle = self.loops[i].formed;
                (
                    (2.0 * racked_position(needle, rack)) as i64,
                    needle.bed as u8,
                )
            };
            order.sort_by_key(key);
        }
        order
    }

    /// The loop or tuck formed at a needle in a row, if the op there formed one.
    pub fn loop_at(&self, row: usize, needle: Needle) -> Option<LoopId> {
        let range = self.row_loops(row);
        let target = column(needle);
        let loops = &self.loops[range.clone()];
        loops
            .binary_search_by_key(&target, Loop::column)
            .ok()
            .map(|i| (range.start + i) as LoopId)
    }

    /// Events that happen just before a row.
    pub fn events_before(&self, row: usize) -> &[Event] {
        let start = self
            .events
            .partition_point(|e| (e.before_row as usize) < row);
        let end = self
            .events
            .partition_point(|e| (e.before_row as usize) <= row);
        &self.events[start..end]
    }

    /// Loops formed by `K` (not tucks).
    pub fn loop_count(&self) -> usize {
        self.loops
            .iter()
            .filter(|l| l.kind == StitchKind::Loop)
            .count()
    }
}
