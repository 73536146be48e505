//! The help of the relaxation's diagnostics: each depends on the solvers that ran and on how
//! the run ended, and names only remedies that exist and that the run did not already take.

use crate::diagnostics::{Diagnostic, Setting};
use crate::model::{Model, SpringKind};

use super::{RelaxOptions, Solver};

/// How a run that did not converge ended, and what ran.
pub(crate) struct Ending<'a> {
    pub model: &'a Model,
    pub options: &'a RelaxOptions,
    /// The solvers that ran, in order (`auto`'s route may take several).
    pub ran: &'a [Solver],
    /// Newton found no downhill step even at its largest shift.
    pub newton_stalled: bool,
    /// The run used its whole step budget.
    pub out_of_steps: bool,
    /// The time step the run took: the one asked for, or the automatic one (also where the
    /// one asked for was above the bound and clamped to it).
    pub dt: f64,
}

impl Ending<'_> {
    fn ran(&self, solver: Solver) -> bool {
        self.ran.contains(&solver)
    }

    /// Newton is a remedy only where it did not run and the Hessian may be factored.
    fn newton_untried(&self) -> bool {
        !self.ran(Solver::Newton)
            && self.model.masses.len() <= self.options.newton.max_direct_masses
    }

    /// Whether `auto` would take another route than the solver asked for: on version 1 it is
    /// the paper's Verlet, on version 2 Newton (with Verlet after a stall).
    fn auto_differs(&self) -> bool {
        match self.options.solver {
            Solver::Auto => false,
            Solver::Verlet => self.model.version() == 2,
            Solver::Newton => self.model.version() == 1 || self.newton_stalled,
            Solver::Fire => true,
            // Above the direct solver's limit `auto` is the same descent, then Verlet.
            Solver::Anderson => {
                self.model.version() == 1
                    || self.model.masses.len() <= self.options.newton.max_direct_masses
            }
        }
    }

    /// `knit::diverged`'s help (None when no remedy is left) and the setting it suggests.
    pub fn diverged(&self) -> (Option<String>, Option<Setting>) {
        let mut help = Vec::new();
        if self.newton_stalled {
            help.push("Newton found no downhill step and the dynamics that took over diverged: the model may have no equilibrium near its initial state".to_owned());
        }
        if self.ran(Solver::Verlet) || self.ran(Solver::Fire) {
            // A dt asked for and clamped is the automatic one that diverged.
            let given = self
                .options
                .dt
                .is_some_and(|asked| asked > 0.0 && asked == self.dt);
            let mut remedy = if given {
                "lower dt (0 chooses the stable step)".to_owned()
            } else {
                "lower dt below the automatic one".to_owned()
            };
            // FIRE has no damping; Verlet's is the user's to raise.
            if self.ran(Solver::Verlet) {
                remedy.push_str(" or raise damping");
            }
            help.push(remedy);
        }
        let setting = self.newton_untried().then_some(Setting::Try {
            name: "solver",
            value: "newton",
        });
        ((!help.is_empty()).then(|| help.join("; ")), setting)
    }

    /// `knit::not_converged`'s help: None when nothing the run did not take would help.
    pub fn not_converged(&self) -> Option<String> {
        let auto = self.auto_differs();
        if self.out_of_steps {
            let help = if auto {
                "raise max_steps, or use the default solver (auto)"
            } else {
                "raise max_steps"
            };
            return Some(help.to_owned());
        }
        if self.newton_stalled {
            let mut help = "Newton found no step that lowers the energy, even at its largest shift, so more steps would not help".to_owned();
            if auto {
                help.push_str("; the default solver (auto) hands such a run to the paper's Verlet");
            }
            return Some(help);
        }
        None
    }
}

/// Whether some loop is knitted through three or more needles from its knitter (a 3 × 3
/// cable's crossed loops): such an intermesh spring, with the rest length of one course, pulls
/// its two loops almost level, so it can end a hair below its knitter (docs/model.md).
fn carries_three_needles(model: &Model) -> bool {
    let springs = &model.springs;
    (0..springs.kind.len()).any(|s| {
        springs.kind[s] == SpringKind::Intermesh
            && model.masses.needle[springs.a[s] as usize]
                .abs_diff(model.masses.needle[springs.b[s] as usize])
                >= 3
    })
}

/// `knit::folded`'s help on a version 2 model: the cause the model shows, and a route that
/// did not run and may end elsewhere (`ran`: the solvers of this run's route).
pub(crate) fn folded_help(model: &Model, ran: &[Solver]) -> String {
    let cause = if carries_three_needles(model) {
        "loops carried three or more needles from their knitters (a 3 × 3 cable) are pulled almost level with them and can end a hair above or below"
    } else {
        "nothing in this model holds its loops on one side of each other"
    };
    let dynamics = ran.contains(&Solver::Verlet) || ran.contains(&Solver::Fire);
    let other = if dynamics && !ran.contains(&Solver::Newton) {
        "Newton (`--solver newton`) may end in another of the equilibria"
    } else {
        "the paper's Verlet from the start (`--solver verlet`) may end in another of the equilibria"
    };
    format!("{cause}; {other}")
}

/// The label of a `knit::not_converged` whose run used its whole step budget: more steps may
/// finish it, so nothing else is blamed.
pub(crate) const OUT_OF_STEPS: &str = "out of steps";

/// Adds to a relaxation's `knit::diverged`, or to a `knit::not_converged` that stalled (not
/// one out of steps), the front end's warning that explains it, when the front end gave it:
/// rows written as courses of their own that a machine knits as one (`knit::one_course`)
/// leave the model no fabric to relax to (docs/model.md, "The hard cases").
pub fn point_at_front_end_causes(relaxation: &mut [Diagnostic], front_end: &[Diagnostic]) {
    if !front_end.iter().any(|d| d.code == "knit::one_course") {
        return;
    }
    let cause = "rows written as courses of their own that a machine knits as one (the warning knit::one_course) leave no fabric to relax to: wrap them in `course { … }`";
    for diagnostic in relaxation.iter_mut().filter(|d| {
        d.code == "knit::diverged" || (d.code == "knit::not_converged" && d.label != OUT_OF_STEPS)
    }) {
        diagnostic.help = Some(match diagnostic.help.take() {
            Some(help) => format!("{cause}; {help}"),
            None => cause.to_owned(),
        });
    }
}

#[cfg(test)]
mod tests {
    use crate::diagnostics::{Diagnostic, Span};
    use crate::model::Model;
    use crate::relax::{RelaxOptions, Solver, point_at_front_end_causes, relax};

    /// A version 2 model of a `.knit` text known to be valid.
    fn model(text: &str) -> Model {
        let diagram = crate::compile("t.knit", text.as_bytes()).diagram.unwrap();
        crate::model::build(&diagram).model.unwrap()
    }

    /// docs/model.md's hard case: a full cardigan written row by row, each row its own course
    /// (`knit::one_course`). Newton stalls on it, and the Verlet that takes over diverges.
    const ROW_BY_ROW_CARDIGAN: &str = "gating rib\nwales 12\nyarn a\nset course_height = 0.8\nset bed_gap = 0.5\nrepeat 16 {\n  row a front \"K\" * 12 back \"T\" * 12\n  row a front \"T\" * 12 back \"K\" * 12\n}\nrow a front \"K\" * 12 back \"K\" * 12\n";

    fn run(model: &Model, options: RelaxOptions) -> Vec<Diagnostic> {
        relax(model, &options).diagnostics
    }

    fn find<'d>(diagnostics: &'d [Diagnostic], code: &str) -> &'d Diagnostic {
        diagnostics
            .iter()
            .find(|d| d.code == code)
            .unwrap_or_else(|| panic!("no {code} in {diagnostics:#?}"))
    }

    #[test]
    fn an_auto_run_out_of_steps_is_not_told_to_use_auto() {
        let model = model(include_str!("../../examples/tuck_mesh.knit"));
        let options = |solver| RelaxOptions {
            solver,
            tolerance: Some(1e-16),
            max_steps: Some(300),
            estimate_error: false,
            ..RelaxOptions::default()
        };
        let auto = run(&model, options(Solver::Auto));
        let help = find(&auto, "knit::not_converged").help.as_deref();
        assert_eq!(help, Some("raise max_steps"));
        let fire = run(&model, options(Solver::Fire));
        let help = find(&fire, "knit::not_converged").help.as_deref().unwrap();
        assert!(help.contains("default solver (auto)"), "{help}");
    }

    #[test]
    fn a_stalled_newton_is_not_told_to_raise_max_steps() {
        let model = model(ROW_BY_ROW_CARDIGAN);
        let newton = relax(
            &model,
            &RelaxOptions {
                solver: Solver::Newton,
                ..RelaxOptions::default()
            },
        );
        assert!(newton.stats.steps < 1_000, "{:?}", newton.stats);
        let stalled = find(&newton.diagnostics, "knit::not_converged");
        assert!(stalled.message.contains("stalled"), "{}", stalled.message);
        let help = stalled.help.as_deref().unwrap();
        assert!(!help.contains("max_steps"), "{help}");
        assert!(help.contains("auto"), "{help}");
    }

    #[test]
    fn an_auto_run_that_ran_newton_is_not_told_to_use_newton() {
        let model = model(ROW_BY_ROW_CARDIGAN);
        let mut auto = run(&model, RelaxOptions::default());
        let diverged = find(&auto, "knit::diverged");
        assert_eq!(diverged.setting, None);
        let help = diverged.help.clone().unwrap();
        assert!(help.contains("Newton found no downhill step"), "{help}");
        assert!(help.contains("lower dt below the automatic one"), "{help}");
        // The front end's warning, when it gave one, is named as the cause.
        let one_course = Diagnostic::warning("knit::one_course", "one course", Span::new(0, 0));
        point_at_front_end_causes(&mut auto, &[one_course]);
        let help = find(&auto, "knit::diverged").help.as_deref().unwrap();
        assert!(
            help.starts_with("rows written as courses of their own"),
            "{help}"
        );
    }

    #[test]
    fn a_run_out_of_steps_is_not_blamed_on_the_front_ends_warning() {
        let model = model(include_str!("../../examples/tuck_mesh.knit"));
        let mut auto = run(
            &model,
            RelaxOptions {
                tolerance: Some(1e-16),
                max_steps: Some(300),
                estimate_error: false,
                ..RelaxOptions::default()
            },
        );
        let one_course = Diagnostic::warning("knit::one_course", "one course", Span::new(0, 0));
        point_at_front_end_causes(&mut auto, &[one_course]);
        let help = find(&auto, "knit::not_converged").help.as_deref();
        assert_eq!(help, Some("raise max_steps"));
    }

    /// An `Ending` of a run of `solver` on tuck_mesh that took time step `dt`.
    fn ending_help(
        options: &RelaxOptions,
        ran: &[Solver],
        dt: f64,
    ) -> (Option<String>, Option<String>) {
        let model = model(include_str!("../../examples/tuck_mesh.knit"));
        let ending = super::Ending {
            model: &model,
            options,
            ran,
            newton_stalled: false,
            out_of_steps: true,
            dt,
        };
        (ending.diverged().0, ending.not_converged())
    }

    #[test]
    fn a_dt_clamped_to_the_bound_is_not_told_to_go_back_to_the_bound() {
        let asked = RelaxOptions {
            solver: Solver::Verlet,
            dt: Some(100.0),
            ..RelaxOptions::default()
        };
        let (clamped, _) = ending_help(&asked, &[Solver::Verlet], 0.09);
        let clamped = clamped.unwrap();
        assert!(clamped.contains("below the automatic one"), "{clamped}");
        let (taken, _) = ending_help(&asked, &[Solver::Verlet], 100.0);
        assert!(taken.unwrap().contains("0 chooses the stable step"));
    }

    #[test]
    fn the_descent_above_the_direct_limit_is_not_told_to_use_auto() {
        let mut options = RelaxOptions {
            solver: Solver::Anderson,
            ..RelaxOptions::default()
        };
        let (_, below) = ending_help(&options, &[Solver::Anderson], 0.1);
        assert!(below.unwrap().contains("default solver (auto)"));
        // Above the limit `auto` takes the same descent, then Verlet.
        options.newton.max_direct_masses = 10;
        let (_, above) = ending_help(&options, &[Solver::Anderson], 0.1);
        assert_eq!(above.as_deref(), Some("raise max_steps"));
    }

    #[test]
    fn the_folded_help_blames_a_cable_only_where_loops_are_carried_three_needles() {
        let cable = model(include_str!("../../examples/cable3x3.knit"));
        let tucks = model(include_str!("../../examples/tuck_mesh.knit"));
        assert!(super::folded_help(&cable, &[Solver::Newton]).contains("3 × 3 cable"));
        let help = super::folded_help(&tucks, &[Solver::Newton]);
        assert!(!help.contains("cable"), "{help}");
        assert!(help.contains("Verlet from the start"), "{help}");
        // The descent that stalled and the Verlet that finished (`anderson`): Newton did not run.
        let help = super::folded_help(&tucks, &[Solver::Anderson, Solver::Verlet]);
        assert!(help.contains("`--solver newton`"), "{help}");
        // Newton that stalled and the Verlet that finished (`auto`): Verlet from the start.
        let help = super::folded_help(&tucks, &[Solver::Newton, Solver::Verlet]);
        assert!(help.contains("Verlet from the start"), "{help}");
    }
}
