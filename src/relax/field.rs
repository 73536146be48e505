//! The forces of the whole model in one call: the springs' (`Kernel`), then the hinges', then
//! the planar projection (MODEL.md §4: a planar model drops the forces' z; positions held as
//! x, y, as the runs hold a planar model's, have no z to drop). Version 1 models
//! have no hinges and are not planar, so there it is the spring kernel alone. Every mass's sum
//! has a fixed order (springs in adjacency order, then its hinges in hinge order), so the
//! forces are the same bits on any number of threads.

use super::hinges::HingeKernel;
use super::kernel::{ForceReport, Kernel};
use crate::model::Model;

pub struct ForceField<'m> {
    springs: Kernel<'m>,
    hinges: HingeKernel<'m>,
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

    pub(crate) fn hinges(&self) -> &HingeKernel<'m> {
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
    pub fn forces<const D: usize>(
        &self,
        positions: &[[f64; D]],
        forces: &mut [[f64; D]],
    ) -> FieldReport {
        self.forces_then(positions, forces, &mut [], |_, _, _: &mut ()| {})
    }

    /// `forces`, and the energy of the springs and hinges at the same positions from the
    /// same passes (`energy`'s number): a solver that decides on a trial state by its energy
    /// and then steps on from it with its forces needs both.
    pub fn forces_and_energy<const D: usize>(
        &self,
        positions: &[[f64; D]],
        forces: &mut [[f64; D]],
    ) -> (FieldReport, f64) {
        self.evaluate::<true, (), D>(positions, forces, &mut [], |_, _, _| {})
    }

    /// The energy of the springs and hinges at `positions`.
    pub fn energy<const D: usize>(&self, positions: &[[f64; D]]) -> f64 {
        self.springs.energy(positions) + self.hinges.energy(positions)
    }

    /// `forces`, and `then(i, F_i, &mut out[i])` for every mass in the same pass (Verlet's
    /// update; see `Kernel::forces_then`).
    pub fn forces_then<T: Send, const D: usize>(
        &self,
        positions: &[[f64; D]],
        forces: &mut [[f64; D]],
        out: &mut [T],
        then: impl Fn(usize, &[f64; D], &mut T) + Sync,
    ) -> FieldReport {
        self.evaluate::<false, T, D>(positions, forces, out, then).0
    }

    fn evaluate<const ENERGY: bool, T: Send, const D: usize>(
        &self,
        positions: &[[f64; D]],
        forces: &mut [[f64; D]],
        out: &mut [T],
        then: impl Fn(usize, &[f64; D], &mut T) + Sync,
    ) -> (FieldReport, f64) {
        if self.springs_only() {
            let (springs, energy) = self.springs.forces_adjusted_then::<ENERGY, T, D>(
                positions,
                forces,
                |_, _| {},
                out,
                then,
            );
            let report = FieldReport {
                springs,
                collapsed_hinges: 0,
            };
            return (report, energy);
        }
        // The hinges' terms first; then one pass over the masses: each sums its springs, adds
        // its hinges' terms, drops z on a planar model held in 3D (runs hold it as x, y) and
        // counts in the largest force.
        let (terms, collapsed_hinges, hinge_energy) = self.hinges.terms::<ENERGY, D>(positions);
        let planar = self.planar;
        let (springs, spring_energy) = self.springs.forces_adjusted_then::<ENERGY, T, D>(
            positions,
            forces,
            |i, force| {
                self.hinges.gather(i, &terms, force);
                if planar && D == 3 {
                    force[D - 1] = 0.0;
                }
            },
            out,
            then,
        );
        let report = FieldReport {
            springs,
            collapsed_hinges,
        };
        (report, spring_energy + hinge_energy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::relax::test_support::{self, bent_case, half_milano, perturbed, wide_tucks};

    /// The forces that come with the energy are the forces alone, bit for bit, and the energy
    /// is `energy`'s, on one and two threads (above the hinges' parallel threshold).
    #[test]
    fn forces_with_energy_are_the_forces_and_the_energy() {
        let large = wide_tucks();
        let (small, small_positions) = bent_case();
        let large_positions = perturbed(&large);
        for (model, positions) in [(&small, &small_positions), (&large, &large_positions)] {
            let field = ForceField::new(model);
            assert!(!field.springs_only());
            let mut energies = Vec::new();
            for threads in [1, 2] {
                let pool = test_support::pool(threads);
                let mut alone = vec![[0.0; 3]; positions.len()];
                let report = pool.install(|| field.forces(positions, &mut alone));
                let mut with = vec![[0.0; 3]; positions.len()];
                let (report_with, energy) =
                    pool.install(|| field.forces_and_energy(positions, &mut with));
                assert_eq!(report, report_with);
                assert_eq!(alone, with);
                assert_eq!(energy.to_bits(), field.energy(positions).to_bits());
                energies.push(energy.to_bits());
            }
            assert_eq!(energies[0], energies[1]);
            let springs_and_hinges =
                field.springs().energy(positions) + field.hinges().energy(positions);
            assert_eq!(energies[0], springs_and_hinges.to_bits());
        }
    }

    /// A planar fabric held as x, y alone (what its runs hold) gets the x, y of its forces in
    /// 3D, the same report and the same energy, bit for bit, on one and two threads: in one
    /// layer, and in two (whose springs between the beds take their length across the gap).
    #[test]
    fn a_planar_fabric_on_x_y_gets_its_forces_in_3d() {
        let (large, rib) = (wide_tucks(), half_milano());
        let (small, small_positions) = bent_case();
        let in_plane = |model: &Model| {
            let mut positions = perturbed(model);
            for (p, q) in positions.iter_mut().zip(&model.positions) {
                p[2] = q[2];
            }
            positions
        };
        let (large_positions, rib_positions) = (in_plane(&large), in_plane(&rib));
        assert!(!crate::relax::direct::is_flat(&rib_positions));
        let cases = [
            (&small, &small_positions),
            (&large, &large_positions),
            (&rib, &rib_positions),
        ];
        for (model, positions) in cases {
            assert!(model.params.planar);
            let field = ForceField::new(model);
            let flat: Vec<[f64; 2]> = positions.iter().map(|p| [p[0], p[1]]).collect();
            for threads in [1, 2] {
                let pool = test_support::pool(threads);
                let mut in_3d = vec![[0.0; 3]; positions.len()];
                let (report_3d, energy_3d) =
                    pool.install(|| field.forces_and_energy(positions, &mut in_3d));
                let mut in_2d = vec![[0.0; 2]; positions.len()];
                let (report_2d, energy_2d) =
                    pool.install(|| field.forces_and_energy(&flat, &mut in_2d));
                assert_eq!(report_3d, report_2d);
                assert_eq!(energy_3d.to_bits(), energy_2d.to_bits());
                assert!(in_3d.iter().all(|f| f[2] == 0.0));
                let bits = |f: &[f64]| f[..2].iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                let x_y: Vec<_> = in_3d.iter().map(|f| bits(f)).collect();
                assert_eq!(x_y, in_2d.iter().map(|f| bits(f)).collect::<Vec<_>>());
                assert!(
                    in_2d.iter().flatten().any(|&f| f != 0.0),
                    "{threads} threads"
                );
            }
        }
    }
}
