//! What the machine is told besides the stitches (docs/language.md §Machine directives): the
//! knitout header's machine, gauge, position, width and carriers, and between the rows the
//! stitch numbers, pauses, carrier operations, misses and knitout extensions. The model ignores
//! them; the knitout export writes them where they stand, so that import → edit → export keeps
//! what a machine needs.

use super::{Direction, Needle};
use crate::diagnostics::Span;
pub use crate::syntax::ast::CarrierOp;

/// Largest stitch number: three digits, as machines' stitch tables are numbered (Kniterate's
/// 0 to 9, Shima Seiki's 101, 102, …).
pub const MAX_STITCH_NUMBER: i64 = 999;

/// The carriers a machine has when the file does not say (`carriers`): ten, as on the Shima
/// Seiki SWG091N2 the export names by default, or one per yarn when there are more yarns.
pub const DEFAULT_CARRIERS: u32 = 10;

/// `x-NAME` and its arguments on one line, without a comment, or knitout's `stitch LENGTH
/// TENSION` (two whole numbers): what a `knitout` directive may carry.
pub fn is_extension(line: &str) -> bool {
    let words: Vec<&str> = line.split(' ').collect();
    if let ["stitch", length, tension] = words.as_slice() {
        return [length, tension]
            .iter()
            .all(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()));
    }
    let name = line.split_whitespace().next().unwrap_or("");
    let named = name.strip_prefix("x-").is_some_and(|rest| {
        !rest.is_empty()
            && rest
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
    });
    named && line == line.trim() && !line.contains([';', '\n', '\r'])
}

/// The knitout header's values (each `None` when the file does not set it: the export writes
/// its default) and the directives in program order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MachineSetup {
    pub machine: Option<String>,
    pub gauge: Option<u32>,
    pub position: Option<String>,
    pub width: Option<u32>,
    pub carriers: Option<u32>,
    /// Each yarn's knitout carrier (its `carrier N`, else its place among the yarns from 1);
    /// empty for a setup built without a file, which means the places.
    pub yarn_carriers: Vec<u32>,
    pub directives: Vec<Directive>,
}

/// One directive and where it stands among the rows and events.
#[derive(Clone, Debug, PartialEq)]
pub struct Directive {
    /// The row it comes before (`rows.len()` after the last row).
    pub before_row: u32,
    /// How many of the diagram's events come before it.
    pub after_events: u32,
    /// The statement (shared by every repetition of it).
    pub span: Span,
    pub kind: DirectiveKind,
}

#[derive(Clone, Debug, PartialEq)]
pub enum DirectiveKind {
    /// The stitch number of the rows that follow (`x-stitch-number`).
    Stitch(u32),
    /// The machine stops, with a message for the operator when given.
    Pause(Option<String>),
    /// A carrier operation on one or more yarns' carriers at once (indices into the diagram's
    /// yarns), as knitout's `inhook 1 2`.
    Carrier { op: CarrierOp, yarns: Vec<u32> },
    /// The yarn's carrier moves past these needles, in this order, without stitching; a
    /// `kick` (knitout's move of a carrier out of the way) when `kick`.
    Miss {
        kick: bool,
        yarn: u32,
        direction: Direction,
        needles: Vec<Needle>,
    },
    /// A knitout extension line (`x-…`), written as it is.
    Knitout(String),
}

impl MachineSetup {
    /// The knitout carrier of yarn `yarn` (0-based).
    pub fn carrier(&self, yarn: u32) -> u32 {
        self.yarn_carriers
            .get(yarn as usize)
            .copied()
            .unwrap_or(yarn + 1)
    }

    /// The stitch number each row is knitted with: the last `stitch` before it, if any.
    pub fn row_stitches(&self, rows: usize) -> Vec<Option<u32>> {
        let mut stitches = vec![None; rows];
        let mut current = None;
        let mut next = 0;
        for (row, slot) in stitches.iter_mut().enumerate() {
            while let Some(directive) = self.directives.get(next)
                && directive.before_row as usize <= row
            {
                if let DirectiveKind::Stitch(n) = directive.kind {
                    current = Some(n);
                }
                next += 1;
            }
            *slot = current;
        }
        stitches
    }
}

/// Where a yarn's carrier is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum CarrierState {
    Out,
    /// On the yarn-inserting hook; `auto` when knitc hooked it for a row, so that it also
    /// releases it after that row.
    Hooked {
        auto: bool,
    },
    /// In, and whether it came in on the hook (it goes out with `outhook` then).
    In {
        hooked: bool,
    },
}

/// Why a carrier operation cannot be done, and the yarn it cannot be done to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CarrierRefusal {
    AlreadyIn(u32),
    /// The hook holds this other yarn.
    HookBusy(u32),
    NotOnHook(u32),
    NotIn(u32),
}

/// The carriers as a program runs, by knitout's rules: a carrier is brought in once and taken
/// out once, the yarn-inserting hook holds the carriers of one `inhook` at a time. A row (or a miss) of a yarn
/// whose carrier is out brings it in: with `inhook` for a leftward pass (the hook brings a
/// carrier in from the right) when the hook is free, released after that row, else with `in`.
/// Lowering checks a file by it and the export writes by it, so they agree.
#[derive(Clone, Debug)]
pub struct Carriers {
    state: Vec<CarrierState>,
    /// The carriers on the hook (those of one `inhook`).
    hook: Vec<u32>,
}

impl Carriers {
    pub fn new(yarns: usize) -> Carriers {
        Carriers {
            state: vec![CarrierState::Out; yarns],
            hook: Vec::new(),
        }
    }

    /// What a pass of `yarn` going `direction` needs first: nothing when its carrier is in.
    pub fn bring_in(&mut self, yarn: u32, direction: Direction) -> Option<CarrierOp> {
        if self.state[yarn as usize] != CarrierState::Out {
            return None;
        }
        if direction == Direction::Left && self.hook.is_empty() {
            self.hook = vec![yarn];
            self.state[yarn as usize] = CarrierState::Hooked { auto: true };
            Some(CarrierOp::Inhook)
        } else {
            self.state[yarn as usize] = CarrierState::In { hooked: false };
            Some(CarrierOp::In)
        }
    }

    /// After a row of `yarn`: the hook is released when knitc hooked the carrier for it.
    pub fn after_row(&mut self, yarn: u32) -> Option<CarrierOp> {
        if self.state[yarn as usize] == (CarrierState::Hooked { auto: true }) {
            self.release(yarn);
            return Some(CarrierOp::Releasehook);
        }
        None
    }

    fn release(&mut self, yarn: u32) {
        self.hook.retain(|&y| y != yarn);
        self.state[yarn as usize] = CarrierState::In { hooked: true };
    }

    /// A carrier operation the file gives, on every yarn listed or (refused) on none.
    pub fn apply(&mut self, op: CarrierOp, yarns: &[u32]) -> Result<(), CarrierRefusal> {
        for &yarn in yarns {
            let state = self.state[yarn as usize];
            let refusal = match op {
                CarrierOp::In | CarrierOp::Inhook if state != CarrierState::Out => {
                    Some(CarrierRefusal::AlreadyIn(yarn))
                }
                CarrierOp::Inhook => self.hook.first().map(|&h| CarrierRefusal::HookBusy(h)),
                CarrierOp::Releasehook if !matches!(state, CarrierState::Hooked { .. }) => {
                    Some(CarrierRefusal::NotOnHook(yarn))
                }
                CarrierOp::Out | CarrierOp::Outhook if state == CarrierState::Out => {
                    Some(CarrierRefusal::NotIn(yarn))
                }
                _ => None,
            };
            if let Some(refusal) = refusal {
                return Err(refusal);
            }
        }
        for &yarn in yarns {
            let state = &mut self.state[yarn as usize];
            match op {
                CarrierOp::Inhook => {
                    self.hook.push(yarn);
                    *state = CarrierState::Hooked { auto: false };
                }
                CarrierOp::In => *state = CarrierState::In { hooked: false },
                CarrierOp::Releasehook => self.release(yarn),
                CarrierOp::Out | CarrierOp::Outhook => {
                    *state = CarrierState::Out;
                    self.hook.retain(|&y| y != yarn);
                }
            }
        }
        Ok(())
    }

    /// The operations that take out the carriers still in, in yarn order: `outhook` for one
    /// that came in on the hook, `out` for the others.
    pub fn take_out(&mut self) -> Vec<(u32, CarrierOp)> {
        let mut ops = Vec::new();
        for yarn in 0..self.state.len() as u32 {
            let op = match self.state[yarn as usize] {
                CarrierState::Out => continue,
                CarrierState::Hooked { .. } | CarrierState::In { hooked: true } => {
                    CarrierOp::Outhook
                }
                CarrierState::In { hooked: false } => CarrierOp::Out,
            };
            self.state[yarn as usize] = CarrierState::Out;
            ops.push((yarn, op));
        }
        self.hook.clear();
        ops
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_leftward_first_row_takes_the_hook_and_releases_it_after() {
        let mut carriers = Carriers::new(2);
        assert_eq!(
            carriers.bring_in(0, Direction::Left),
            Some(CarrierOp::Inhook)
        );
        assert_eq!(carriers.bring_in(0, Direction::Left), None);
        // The hook is busy: the second yarn comes in without it.
        assert_eq!(carriers.bring_in(1, Direction::Left), Some(CarrierOp::In));
        assert_eq!(carriers.after_row(1), None);
        assert_eq!(carriers.after_row(0), Some(CarrierOp::Releasehook));
        assert_eq!(carriers.after_row(0), None);
        assert_eq!(
            carriers.take_out(),
            [(0, CarrierOp::Outhook), (1, CarrierOp::Out)]
        );
    }

    #[test]
    fn explicit_operations_follow_knitouts_rules() {
        let mut carriers = Carriers::new(2);
        assert_eq!(carriers.apply(CarrierOp::Inhook, &[0]), Ok(()));
        assert_eq!(
            carriers.apply(CarrierOp::Inhook, &[1]),
            Err(CarrierRefusal::HookBusy(0))
        );
        assert_eq!(
            carriers.apply(CarrierOp::In, &[1, 0]),
            Err(CarrierRefusal::AlreadyIn(0))
        );
        // Refused as a whole: yarn 1 did not come in.
        assert_eq!(
            carriers.apply(CarrierOp::Out, &[1]),
            Err(CarrierRefusal::NotIn(1))
        );
        // Hooked by the file: a row does not release it.
        assert_eq!(carriers.after_row(0), None);
        assert_eq!(carriers.apply(CarrierOp::Releasehook, &[0]), Ok(()));
        assert_eq!(
            carriers.apply(CarrierOp::Releasehook, &[0]),
            Err(CarrierRefusal::NotOnHook(0))
        );
        assert_eq!(carriers.apply(CarrierOp::Outhook, &[0]), Ok(()));
        assert_eq!(carriers.take_out(), []);
        // One `inhook` of two carriers: both on the hook, released together or one by one.
        assert_eq!(carriers.apply(CarrierOp::Inhook, &[0, 1]), Ok(()));
        assert_eq!(carriers.apply(CarrierOp::Releasehook, &[1]), Ok(()));
        assert_eq!(
            carriers.apply(CarrierOp::Inhook, &[1]),
            Err(CarrierRefusal::AlreadyIn(1))
        );
        assert_eq!(carriers.apply(CarrierOp::Releasehook, &[0]), Ok(()));
        assert_eq!(carriers.apply(CarrierOp::Outhook, &[0, 1]), Ok(()));
        assert_eq!(carriers.take_out(), []);
    }

    #[test]
    fn each_row_has_the_stitch_number_set_before_it() {
        let stitch = |before_row, n| Directive {
            before_row,
            after_events: 0,
            span: Span::default(),
            kind: DirectiveKind::Stitch(n),
        };
        let setup = MachineSetup {
            directives: vec![stitch(1, 5), stitch(3, 3), stitch(3, 4)],
            ..MachineSetup::default()
        };
        assert_eq!(
            setup.row_stitches(5),
            [None, Some(5), Some(5), Some(4), Some(4)]
        );
    }
}
