//! The forces of the whole model in one call: the springs' (`Kernel`), then the hinges', then
//! the planar projection (MODEL.md §4: a planar model drops the forces' z). Version 1 models
//! have no hinges and are not planar, so there it is the spring kernel alone. Every mass's sum
//! has a fixed order (springs in adjacency order, then its hinges in hinge order), so the
//! forces are the same bits on any number of threads.

use super::hinges::HingeKernel;
use super::kernel::{ForceReport, Kernel};
use crate::model::Model;

pub struct ForceField<'m> {
    springs: Kernel<'m>,
    hinges: HingeKernel,
    planar: bool,
}

/// What one evaluation found besides the forces.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FieldReport {
    /// The largest net force and its mass, and the springs skipped for a zero length.
    pub springs: ForceReport,
    /// Hinges skipped for an edge shorter than 1e-12 pitches.
    pub collapsed_hinges: usize,
}

impl<'m> ForceField<'m> {
    pub fn new(model: &'m Model) -> ForceField<'m> {
        ForceField {
            springs: Kernel::new(model),
            hinges: HingeKernel::new(model),
            planar: model.params.planar,
        }
    }

    pub fn springs(&self) -> &Kernel<'m> {
        &self.springs
    }

    pub(crate) fn hinges(&self) -> &HingeKernel {
        &self.hinges
    }

    /// True where the springs alone make the forces (version 1).
    pub fn springs_only(&self) -> bool {
        self.hinges.is_empty() && !self.planar
    }

    pub fn hinge_count(&self) -> usize {
        self.hinges.len()
    }

    /// Net force on every mass, written into `forces`.
    pub fn forces(&self, positions: &[[f64; 3]], forces: &mut [[f64; 3]]) -> FieldReport {
        self.forces_then(positions, forces, &mut [], |_, _, _: &mut ()| {})
    }

    /// `forces`, and `then(i, F_i, &mut out[i])` for every mass in the same pass (Verlet's
    /// update; see `Kernel::forces_then`).
    pub fn forces_then<T: Send>(
        &self,
        positions: &[[f64; 3]],
        forces: &mut [[f64; 3]],
        out: &mut [T],
        then: impl Fn(usize, &[f64; 3], &mut T) + Sync,
    ) -> FieldReport {
        if self.springs_only() {
            return FieldReport {
                springs: self.springs.forces_then(positions, forces, out, then),
                collapsed_hinges: 0,
            };
        }
        // The hinges' terms first; then one pass over the masses: each sums its springs, adds
        // its hinges' terms, drops z on a planar model and counts in the largest force.
        let (terms, collapsed_hinges) = self.hinges.terms(positions);
        let planar = self.planar;
        let springs = self.springs.forces_adjusted_then(
            positions,
            forces,
            |i, force| {
                self.hinges.gather(i, &terms, force);
                if planar {
                    force[2] = 0.0;
                }
            },
            out,
            then,
        );
        FieldReport {
            springs,
            collapsed_hinges,
        }
    }
}
