//! knitout interop: [`export`] a diagram as a knitout program for a V-bed machine, and
//! [`import`] a knitout program as a `.knit` file (docs/knitout.md).
//!
//! Both directions share the needle and racking arithmetic below, so that a `.knit` file
//! exported and imported again lands on the same needles.

mod colors;
mod export;
mod import;
mod knit_text;

pub use export::export;
pub use import::import;

use crate::diagram::{Bed, Gating};

/// The racking at which rows are knitted. Interlock knits needle to needle (rack 0); rib knits
/// at the quarter-pitch all-needle racking, where `bN` sits a quarter pitch right of `fN`, i.e.
/// between `fN` and `f(N+1)` as rib gating says.
pub fn knitting_racking(gating: Gating) -> f64 {
    gating.row_racking()
}

/// Where a needle stands along the bed at a racking, in front-needle pitches: the front bed is
/// fixed, the back bed is shifted by the racking (at rack R, `fN` faces `b(N-R)`).
pub fn position(bed: Bed, needle: i64, racking: f64) -> f64 {
    match bed {
        Bed::Front => needle as f64,
        Bed::Back => needle as f64 + racking,
    }
}

/// The needle a transfer from `needle` lands on at an integer racking: `fN` goes to
/// `b(N-R)`, `bN` to `f(N+R)`.
pub fn facing(bed: Bed, needle: i64, racking: i64) -> i64 {
    match bed {
        Bed::Front => needle - racking,
        Bed::Back => needle + racking,
    }
}

/// How knitout needle numbers map to the diagram's 1-based wales, and knitout rackings to the
/// diagram's. `fN` is wale `N - base + 1`; `bN` is wale `N + back_offset - base + 1`, so that
/// the back needles knitted at an all-needle racking R land in the rib slot right of the front
/// needle they follow (`back_offset` = floor(R)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NeedleMap {
    /// The knitout number (after the back offset) that becomes wale 1.
    pub base: i64,
    pub back_offset: i64,
}

impl NeedleMap {
    /// What export writes: wale N is knitout needle N on both beds.
    pub const IDENTITY: NeedleMap = NeedleMap {
        base: 1,
        back_offset: 0,
    };

    /// The wale of a knitout needle (it may be out of 1..=wales; the caller checks).
    pub fn wale(self, bed: Bed, needle: i64) -> i64 {
        let shifted = match bed {
            Bed::Front => needle,
            Bed::Back => needle + self.back_offset,
        };
        shifted - self.base + 1
    }

    /// The knitout needle of a wale: the inverse of [`NeedleMap::wale`].
    pub fn needle(self, bed: Bed, wale: i64) -> i64 {
        let shifted = wale + self.base - 1;
        match bed {
            Bed::Front => shifted,
            Bed::Back => shifted - self.back_offset,
        }
    }

    /// The diagram racking of a knitout racking: transfers at integer racking R face the same
    /// needles as the diagram's `rack (R - back_offset)`.
    pub fn diagram_racking(self, racking: f64) -> i64 {
        racking.floor() as i64 - self.back_offset
    }

    /// The knitout racking of a diagram racking, the inverse for integer rackings.
    pub fn knitout_racking(self, racking: i64) -> i64 {
        racking + self.back_offset
    }
}

/// A racking as knitout writes it: `2`, `-1`, `0.25`.
fn racking_text(racking: f64) -> String {
    if racking.fract() == 0.0 {
        format!("{}", racking as i64)
    } else {
        format!("{racking}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_rack_r_front_n_faces_back_n_minus_r() {
        assert_eq!(facing(Bed::Front, 5, 2), 3);
        assert_eq!(facing(Bed::Back, 3, 2), 5);
        assert_eq!(facing(Bed::Front, 2, -2), 4);
        assert_eq!(facing(Bed::Back, 4, -2), 2);
        // Facing needles stand at the same place along the bed.
        for racking in -3..=3 {
            for n in -4..=4 {
                let back = facing(Bed::Front, n, racking);
                assert_eq!(
                    position(Bed::Front, n, racking as f64),
                    position(Bed::Back, back, racking as f64)
                );
                assert_eq!(facing(Bed::Back, back, racking), n);
            }
        }
    }

    #[test]
    fn rib_racking_puts_back_n_between_front_n_and_front_n_plus_one() {
        let r = knitting_racking(Gating::Rib);
        for n in 1..10 {
            let back = position(Bed::Back, n, r);
            assert!(position(Bed::Front, n, r) < back && back < position(Bed::Front, n + 1, r));
        }
        assert_eq!(knitting_racking(Gating::Interlock), 0.0);
    }

    #[test]
    fn export_numbering_is_the_identity() {
        let map = NeedleMap::IDENTITY;
        for wale in 1..=5 {
            for bed in [Bed::Front, Bed::Back] {
                assert_eq!(map.needle(bed, wale), wale);
                assert_eq!(map.wale(bed, wale), wale);
            }
        }
        assert_eq!(map.diagram_racking(0.25), 0);
        assert_eq!(map.diagram_racking(-2.0), -2);
    }

    #[test]
    fn import_numbering_shifts_and_inverts() {
        // A program knitting f0..f9 with b0..b9 at rack -0.75: b(N+1) follows fN.
        let map = NeedleMap {
            base: -1,
            back_offset: -1,
        };
        assert_eq!(map.wale(Bed::Back, 0), 1);
        assert_eq!(map.wale(Bed::Front, 0), 2);
        assert_eq!(map.wale(Bed::Back, 1), 2);
        assert_eq!(map.wale(Bed::Front, 9), 11);
        for wale in 1..=11 {
            for bed in [Bed::Front, Bed::Back] {
                assert_eq!(map.wale(bed, map.needle(bed, wale)), wale);
            }
        }
        // In the rib slot: b(N+1) stands between fN and f(N+1) at rack -0.75.
        for n in 0..9 {
            let back = position(Bed::Back, n + 1, -0.75);
            assert!(position(Bed::Front, n, -0.75) < back);
            assert!(back < position(Bed::Front, n + 1, -0.75));
        }
        // Rackings both ways: knitout rack -1 is the diagram's rack 0 here.
        assert_eq!(map.diagram_racking(-1.0), 0);
        assert_eq!(map.diagram_racking(-0.75), 0);
        assert_eq!(map.diagram_racking(1.0), 2);
        for r in -3..=3 {
            assert_eq!(map.diagram_racking(map.knitout_racking(r) as f64), r);
        }
        // A transfer keeps its partner: fN -> b(N-R) in knitout is wale w -> w - R' in the
        // diagram, R' the diagram racking.
        for r in -2..=2 {
            let front = 4;
            let back = facing(Bed::Front, front, r);
            let w = map.wale(Bed::Front, front);
            let dr = map.diagram_racking(r as f64);
            assert_eq!(map.wale(Bed::Back, back), facing(Bed::Front, w, dr));
        }
    }

    #[test]
    fn rackings_are_written_as_knitout_writes_them() {
        assert_eq!(racking_text(2.0), "2");
        assert_eq!(racking_text(-1.0), "-1");
        assert_eq!(racking_text(0.25), "0.25");
        assert_eq!(racking_text(-0.75), "-0.75");
        assert_eq!(racking_text(0.0), "0");
    }
}
