//! The forces of the whole model in one call: the springs' (`Kernel`), then the hinges', then
//! the planar projection (MODEL.md §4: a planar model drops the forces' z). Version 1 models
//! have no hinges and are not planar, so there it is the spring kernel alone. Every mass's sum
//! has a fixed order (springs in adjacency order, then its hinges in hinge order), so the
//! forces are the same bits on any number of threads.

use super::hinges::HingeKernel;
use super::kernel::{ForceReport, Kernel, update_forces};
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
        let springs = self.springs.forces(positions, forces);
        if self.springs_only() {
            return FieldReport {
                springs,
                collapsed_hinges: 0,
            };
        }
        // The hinges' terms, then one pass over the masses: each adds its hinges' terms,
        // drops z on a planar model and counts in the largest force.
        let (terms, collapsed_hinges) = self.hinges.terms(positions);
        let planar = self.planar;
        let mut report = update_forces(forces, |i, force| {
            self.hinges.gather(i, &terms, force);
            if planar {
                force[2] = 0.0;
            }
        });
        report.zero_length = springs.zero_length;
        FieldReport {
            springs: report,
            collapsed_hinges,
        }
    }
}
