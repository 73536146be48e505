//! The owned syntax tree. Every node carries the byte span it was read from, so that later
//! stages can point their diagnostics at the text (and the editor can rewrite one character).

use crate::diagnostics::Span;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct File {
    pub statements: Vec<Statement>,
    /// Statements that could not be read (already reported), by the keyword they start with,
    /// so that later stages do not report what follows from their absence.
    pub unreadable: Vec<(Span, String)>,
}

impl File {
    /// True when a statement starting with `keyword` could not be read.
    pub fn lost(&self, keyword: &str) -> bool {
        self.unreadable.iter().any(|(_, k)| k == keyword)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Statement {
    pub kind: StatementKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum StatementKind {
    Pattern(StringLit),
    Gating(Ident),
    Wales(IntLit),
    Yarn(YarnDecl),
    Set {
        key: Ident,
        value: NumberLit,
    },
    Row(RowStmt),
    Course(Block),
    Repeat {
        count: IntLit,
        block: Block,
    },
    Xfer {
        needles: Vec<NeedleRange>,
        target: BedLit,
        /// Extension: `-> back slider` puts the loops on the sliders across, not the needles.
        to_slider: Option<Span>,
    },
    Rack(IntLit),
    /// Extension: `drop f3..f5` takes every loop off the needles (see docs/language.md).
    Drop {
        needles: Vec<NeedleRange>,
    },
    /// Extension: `cable f3..f4 over f5..f6` crosses two adjacent groups of needles by
    /// transfers and racking (see docs/language.md).
    Cable {
        first: NeedleRange,
        over: bool,
        second: NeedleRange,
    },
    /// Extension: what the machine is told besides the stitches (see docs/language.md
    /// §Machine directives).
    Machine(MachineStmt),
}

impl StatementKind {
    /// The keyword that starts the statement, for messages.
    pub fn keyword(&self) -> &'static str {
        match self {
            StatementKind::Pattern(_) => "pattern",
            StatementKind::Gating(_) => "gating",
            StatementKind::Wales(_) => "wales",
            StatementKind::Yarn(_) => "yarn",
            StatementKind::Set { .. } => "set",
            StatementKind::Row(_) => "row",
            StatementKind::Course(_) => "course",
            StatementKind::Repeat { .. } => "repeat",
            StatementKind::Xfer { .. } => "xfer",
            StatementKind::Rack(_) => "rack",
            StatementKind::Drop { .. } => "drop",
            StatementKind::Cable { .. } => "cable",
            StatementKind::Machine(directive) => directive.keyword(),
        }
    }

    /// Header statements describe the machine and the yarns; they must come first.
    pub fn is_header(&self) -> bool {
        matches!(
            self,
            StatementKind::Pattern(_)
                | StatementKind::Gating(_)
                | StatementKind::Wales(_)
                | StatementKind::Yarn(_)
                | StatementKind::Set { .. }
        ) || matches!(self, StatementKind::Machine(directive) if directive.is_header())
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

/// A string literal with escapes resolved. `content` spans the text between the quotes.
#[derive(Clone, Debug, PartialEq)]
pub struct StringLit {
    pub value: String,
    pub span: Span,
    pub content: Span,
    /// True when `value` differs from the source text (escapes), so character offsets inside
    /// `content` cannot be computed from `value`.
    pub escaped: bool,
}

/// An integer literal; `value` is `None` when it does not fit (already reported).
#[derive(Clone, Debug, PartialEq)]
pub struct IntLit {
    pub value: Option<i64>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct NumberLit {
    pub value: f64,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct YarnDecl {
    pub name: Ident,
    pub colors: Vec<StringLit>,
    pub radii: Vec<NumberLit>,
    /// `carrier N`: the yarn's knitout carrier (else its place among the yarns, from 1).
    pub carriers: Vec<NumberLit>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Direction {
    Right,
    Left,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Bed {
    Front,
    Back,
}

impl Bed {
    pub fn opposite(self) -> Bed {
        match self {
            Bed::Front => Bed::Back,
            Bed::Back => Bed::Front,
        }
    }

    pub fn letter(self) -> char {
        match self {
            Bed::Front => 'f',
            Bed::Back => 'b',
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Bed::Front => "front",
            Bed::Back => "back",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BedLit {
    pub bed: Bed,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct RowStmt {
    pub yarn: Ident,
    /// Extension: `at rack R`, the racking the row is knitted at (None: the gating's).
    pub rack: Option<NumberLit>,
    pub direction: Option<(Direction, Span)>,
    pub charts: Vec<(BedLit, Chart)>,
}

/// `"MOTIF" * N + "MOTIF" ...`: the terms are written one after the other.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    pub terms: Vec<ChartTerm>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ChartTerm {
    pub motif: StringLit,
    pub times: Option<IntLit>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    pub body: Vec<Statement>,
    /// The `{`.
    pub open: Span,
    pub closed: bool,
}

/// `f3` or `f2..f5`; `bs3` or `bs2..bs5` for sliders.
#[derive(Clone, Debug, PartialEq)]
pub struct NeedleRange {
    pub bed: Bed,
    /// Extension: the sliders of the needles (`fs3`, `bs2..bs5`; see docs/language.md).
    pub slider: bool,
    pub first: IntLit,
    /// Bed letter and number of the end of a range.
    pub last: Option<(Bed, IntLit)>,
    pub span: Span,
}

/// A machine directive: header values for the knitout header, and body statements that the
/// knitout export writes between the stitches; the model ignores them.
#[derive(Clone, Debug, PartialEq)]
pub enum MachineStmt {
    /// `machine "Kniterate"`: the `;;Machine:` header.
    Machine(StringLit),
    /// `gauge 7`: needles per inch, the `;;Gauge:` header.
    Gauge(IntLit),
    /// `position Keep`: where the machine places the needles, the `;;Position:` header.
    Position(Ident),
    /// `width 530`: the bed's width in needles, the `;;Width:` header.
    Width(IntLit),
    /// `carriers 6`: the machine's carriers are 1..N, the `;;Carriers:` header.
    Carriers(IntLit),
    /// `stitch 5`: the stitch number (loop size setting) of the rows that follow.
    Stitch(IntLit),
    /// `pause` or `pause "MESSAGE"`: the machine stops for the operator.
    Pause(Option<StringLit>),
    /// `inhook a`, `in a`, `releasehook a`, `out a`, `outhook a`.
    /// One operation on the carriers of one or more yarns (`inhook a b`).
    Carrier { op: CarrierOp, yarns: Vec<Ident> },
    /// `miss a -> f3 f9`: the carrier moves past needles without stitching; `kick a -> f3`,
    /// knitout's `kick`, the same move to get the carrier out of the way.
    Miss {
        kick: bool,
        yarn: Ident,
        direction: (Direction, Span),
        needles: Vec<NeedleRange>,
    },
    /// `knitout "x-speed-number 100"`: a knitout extension line written as it is.
    Knitout(StringLit),
}

impl MachineStmt {
    pub fn keyword(&self) -> &'static str {
        match self {
            MachineStmt::Machine(_) => "machine",
            MachineStmt::Gauge(_) => "gauge",
            MachineStmt::Position(_) => "position",
            MachineStmt::Width(_) => "width",
            MachineStmt::Carriers(_) => "carriers",
            MachineStmt::Stitch(_) => "stitch",
            MachineStmt::Pause(_) => "pause",
            MachineStmt::Carrier { op, .. } => op.keyword(),
            MachineStmt::Miss { kick: true, .. } => "kick",
            MachineStmt::Miss { .. } => "miss",
            MachineStmt::Knitout(_) => "knitout",
        }
    }

    /// The values of the knitout header.
    pub fn is_header(&self) -> bool {
        matches!(
            self,
            MachineStmt::Machine(_)
                | MachineStmt::Gauge(_)
                | MachineStmt::Position(_)
                | MachineStmt::Width(_)
                | MachineStmt::Carriers(_)
        )
    }
}

/// knitout's carrier operations, by the same names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CarrierOp {
    In,
    Inhook,
    Releasehook,
    Out,
    Outhook,
}

impl CarrierOp {
    pub fn keyword(self) -> &'static str {
        match self {
            CarrierOp::In => "in",
            CarrierOp::Inhook => "inhook",
            CarrierOp::Releasehook => "releasehook",
            CarrierOp::Out => "out",
            CarrierOp::Outhook => "outhook",
        }
    }
}
