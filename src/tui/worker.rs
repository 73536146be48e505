//! The editor's pipeline off the UI thread: building the model of a clean diagram and relaxing
//! it as `knitc relax` does (the same options; a version 2 model from the last equilibrium
//! carried over, which ends where the run from the initial state ends, so the preview stays a
//! function of the text), cancelled as soon as a newer edit exists, then the yarn curves the
//! preview draws (sampled again when the preview changes size); and the `:export` / `:render`
//! files. [`Pipeline::inline`] runs the same work synchronously (tests, benchmarks).

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, Sender, TryRecvError};

use crate::diagnostics::{Diagnostic, has_errors};
use crate::diagram::Diagram;
use crate::export::{self, WriteOptions};
use crate::geometry::{self, GeometryOptions, Side};
use crate::model::Model;
use crate::relax::{self, Progress, RelaxOptions, RelaxStats};

use super::file::write_atomically;
use super::yarns::{Yarns, yarns};

/// A clean diagram to model and relax; `generation` numbers the edits.
#[derive(Clone, Debug)]
pub struct Job {
    pub generation: u64,
    pub diagram: Arc<Diagram>,
    /// The preview's size in Braille dots, which the yarns are sampled for.
    pub dots: (u32, u32),
    /// The last unfolded equilibrium, a start for a version 2 model (`relax::warm_start`).
    pub warm: Option<Warm>,
}

/// A relaxed state to start the next relaxation from.
#[derive(Clone, Debug)]
pub struct Warm {
    pub model: Arc<Model>,
    pub positions: Arc<Vec<[f64; 3]>>,
}

/// The result of one job.
#[derive(Clone, Debug)]
pub struct Finished {
    pub generation: u64,
    pub diagram: Arc<Diagram>,
    /// Absent when the model could not be built (a limit); see `diagnostics`.
    pub model: Option<Arc<Model>>,
    pub positions: Vec<[f64; 3]>,
    pub stats: Option<RelaxStats>,
    /// The yarns of the relaxed state (not drawn for a relaxation stopped by an edit).
    pub yarns: Option<Arc<Yarns>>,
    /// From building the model and from the relaxation.
    pub diagnostics: Vec<Diagnostic>,
}

/// What the pipeline tells the editor.
#[derive(Clone, Debug)]
pub enum Report {
    Progress {
        generation: u64,
        progress: Progress,
    },
    Finished(Box<Finished>),
    /// A job or an export failed in a way that is a bug (a panic), with its message.
    Crashed(String),
    /// The yarns of a relaxed state sampled again, for a preview of another size.
    Yarns {
        generation: u64,
        yarns: Arc<Yarns>,
    },
    /// An export finished: the message for the status bar, and whether it worked.
    Exported {
        message: String,
        ok: bool,
    },
}

/// Builds the model of `job` and relaxes it as `knitc relax` does, calling `keep_going` with
/// progress (it returns false to stop the relaxation: a newer edit exists), then the yarns the
/// preview draws.
pub fn process(job: &Job, keep_going: &mut dyn FnMut(&Progress) -> bool) -> Finished {
    let built = crate::model::build(&job.diagram);
    let mut diagnostics = built.diagnostics;
    let model = match built.model {
        Some(model) if !has_errors(&diagnostics) => model,
        _ => {
            return Finished {
                generation: job.generation,
                diagram: job.diagram.clone(),
                model: None,
                positions: Vec::new(),
                stats: None,
                yarns: None,
                diagnostics,
            };
        }
    };
    let relaxed = relax_as_knitc_relax(&model, job.warm.as_ref(), keep_going);
    diagnostics.extend(relaxed.diagnostics);
    let yarns = (!relaxed.stats.cancelled)
        .then(|| Arc::new(yarns(&job.diagram, &model, &relaxed.positions, job.dots)));
    Finished {
        generation: job.generation,
        diagram: job.diagram.clone(),
        model: Some(Arc::new(model)),
        positions: relaxed.positions,
        stats: Some(relaxed.stats),
        yarns,
        diagnostics,
    }
}

/// `knitc relax`'s defaults (the file's `set max_steps` included). A version 2 model starts
/// from the last equilibrium carried over, and is kept only if it converged unfolded to a strict
/// minimum (Newton's last Hessian positive definite); else (a saddle, or a pattern with several
/// equilibria, where a warm start could make the preview depend on the edit history) it
/// relaxes again from the initial state, as `knitc relax` does.
fn relax_as_knitc_relax(
    model: &Model,
    warm: Option<&Warm>,
    keep_going: &mut dyn FnMut(&Progress) -> bool,
) -> relax::Relaxed {
    let options = RelaxOptions::default();
    if let Some(start) = warm.and_then(|w| relax::warm_start(model, &w.model, &w.positions)) {
        let relaxed = relax::relax_from(model, &options, &start, keep_going);
        if relaxed.stats.cancelled || relaxed.stats.at_an_unfolded_minimum() {
            return relaxed;
        }
    }
    relax::relax_from(model, &options, &model.positions, keep_going)
}

pub use crate::export::Format;

/// A file to write from a relaxed state.
#[derive(Clone, Debug)]
pub struct ExportRequest {
    pub path: PathBuf,
    pub format: Format,
    pub diagram: Arc<Diagram>,
    pub model: Arc<Model>,
    pub positions: Arc<Vec<[f64; 3]>>,
}

/// A relaxed state whose yarns are wanted for a preview of `dots` Braille dots.
#[derive(Clone, Debug)]
pub struct YarnRequest {
    pub generation: u64,
    pub diagram: Arc<Diagram>,
    pub model: Arc<Model>,
    pub positions: Arc<Vec<[f64; 3]>>,
    pub dots: (u32, u32),
}

fn yarn_report(request: &YarnRequest) -> Report {
    let run = std::panic::catch_unwind(|| {
        yarns(
            &request.diagram,
            &request.model,
            &request.positions,
            request.dots,
        )
    });
    match run {
        Ok(yarns) => Report::Yarns {
            generation: request.generation,
            yarns: Arc::new(yarns),
        },
        Err(panic) => Report::Crashed(panic_message(panic.as_ref())),
    }
}

/// Writes the geometry of a state as the CLI's `export` and `render` do; the message says
/// what was written.
pub fn export(request: &ExportRequest) -> Result<String, String> {
    let geometry_options = GeometryOptions {
        side: if request.format.is_picture() {
            Side::Front
        } else {
            Side::Both
        },
        ..GeometryOptions::default()
    };
    let geometry = geometry::build(
        &request.diagram,
        &request.model,
        &request.positions,
        &geometry_options,
    );
    let path = &request.path;
    let shown = path.display();
    let fail = |error: &dyn std::fmt::Display| format!("cannot write {shown}: {error}");
    let library_path = path.with_extension("mtl");
    let library_name = library_path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned());
    let options = WriteOptions {
        state: "relaxed",
        library_name: library_name.as_deref(),
        ..WriteOptions::default()
    };
    let (mut bytes, mut library) = (Vec::new(), Vec::new());
    let has_library = request.format.has_library();
    let library_out = has_library.then_some(&mut library as &mut dyn std::io::Write);
    export::write(
        request.format,
        &[&geometry],
        &options,
        &mut bytes,
        library_out,
    )
    .map_err(|e| fail(&e))?;
    if has_library {
        write_atomically(&library_path, &library)
            .map_err(|e| format!("cannot write {}: {e}", library_path.display()))?;
    }
    write_atomically(path, &bytes).map_err(|e| fail(&e))?;
    Ok(format!("wrote {shown} ({} bytes)", bytes.len()))
}

/// Runs jobs and exports, on threads or inline, and hands back their reports.
pub struct Pipeline {
    mode: Mode,
    /// The newest edit; a relaxation of an older one stops at its next progress report.
    latest: Arc<AtomicU64>,
}

enum Mode {
    Threaded {
        jobs: Sender<Job>,
        reports: Receiver<Report>,
        /// For the export threads.
        report_sender: Sender<Report>,
    },
    Inline {
        reports: VecDeque<Report>,
    },
}

impl Pipeline {
    /// A worker thread for the jobs; exports get a thread each.
    pub fn threaded() -> Pipeline {
        let latest = Arc::new(AtomicU64::new(0));
        let (jobs, job_receiver) = mpsc::channel::<Job>();
        let (report_sender, reports) = mpsc::channel();
        let sender = report_sender.clone();
        let newest = latest.clone();
        let spawned = std::thread::Builder::new()
            .name("knitc-worker".to_owned())
            .spawn(move || work(&job_receiver, &sender, &newest));
        if let Err(error) = spawned {
            let _ = report_sender.send(Report::Crashed(format!(
                "cannot start the relaxation thread: {error}"
            )));
        }
        Pipeline {
            mode: Mode::Threaded {
                jobs,
                reports,
                report_sender,
            },
            latest,
        }
    }

    /// Everything runs in the calling thread when it is asked for.
    pub fn inline() -> Pipeline {
        Pipeline {
            mode: Mode::Inline {
                reports: VecDeque::new(),
            },
            latest: Arc::new(AtomicU64::new(0)),
        }
    }

    /// A newer edit exists: relaxations of older generations stop.
    pub fn supersede(&self, generation: u64) {
        self.latest.fetch_max(generation, Ordering::SeqCst);
    }

    pub fn submit(&mut self, job: Job) {
        self.supersede(job.generation);
        match &mut self.mode {
            Mode::Threaded { jobs, .. } => {
                if jobs.send(job).is_err() {
                    self.push(Report::Crashed(
                        "the relaxation thread has stopped".to_owned(),
                    ));
                }
            }
            Mode::Inline { reports } => {
                let finished = process(&job, &mut |_| true);
                reports.push_back(Report::Finished(Box::new(finished)));
            }
        }
    }

    pub fn export(&mut self, request: ExportRequest) {
        self.off_thread(
            "knitc-export",
            move || export_report(&request),
            |error| Report::Exported {
                message: format!("cannot start the export: {error}"),
                ok: false,
            },
        );
    }

    /// Samples the yarns of a relaxed state again (the preview changed size), on a thread of
    /// its own.
    pub fn resample(&mut self, request: YarnRequest) {
        self.off_thread(
            "knitc-yarns",
            move || yarn_report(&request),
            |error| Report::Crashed(format!("cannot start drawing the yarns: {error}")),
        );
    }

    /// `work`'s report, made on a thread of its own named `name` (inline, at once, in the
    /// inline mode); `failed` says why when the thread cannot start.
    fn off_thread(
        &mut self,
        name: &str,
        work: impl FnOnce() -> Report + Send + 'static,
        failed: impl FnOnce(std::io::Error) -> Report,
    ) {
        match &mut self.mode {
            Mode::Threaded { report_sender, .. } => {
                let sender = report_sender.clone();
                let spawned = std::thread::Builder::new()
                    .name(name.to_owned())
                    .spawn(move || {
                        let _ = sender.send(work());
                    });
                if let Err(error) = spawned {
                    self.push(failed(error));
                }
            }
            Mode::Inline { reports, .. } => reports.push_back(work()),
        }
    }

    /// The next report, if one is waiting.
    pub fn poll(&mut self) -> Option<Report> {
        match &mut self.mode {
            Mode::Threaded { reports, .. } => match reports.try_recv() {
                Ok(report) => Some(report),
                Err(TryRecvError::Empty) => None,
                Err(TryRecvError::Disconnected) => Some(Report::Crashed(
                    "the relaxation thread has stopped".to_owned(),
                )),
            },
            Mode::Inline { reports, .. } => reports.pop_front(),
        }
    }

    fn push(&mut self, report: Report) {
        match &mut self.mode {
            Mode::Threaded { report_sender, .. } => {
                let _ = report_sender.send(report);
            }
            Mode::Inline { reports, .. } => reports.push_back(report),
        }
    }
}

/// The worker thread: the newest job first, progress while relaxing, a panic reported and
/// survived.
fn work(jobs: &Receiver<Job>, reports: &Sender<Report>, latest: &AtomicU64) {
    while let Ok(mut job) = jobs.recv() {
        while let Ok(newer) = jobs.try_recv() {
            job = newer;
        }
        let generation = job.generation;
        let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            process(&job, &mut |progress| {
                let _ = reports.send(Report::Progress {
                    generation,
                    progress: *progress,
                });
                latest.load(Ordering::SeqCst) <= generation
            })
        }));
        let report = match run {
            Ok(finished) => Report::Finished(Box::new(finished)),
            Err(panic) => Report::Crashed(panic_message(panic.as_ref())),
        };
        if reports.send(report).is_err() {
            return;
        }
    }
}

fn export_report(request: &ExportRequest) -> Report {
    match std::panic::catch_unwind(|| export(request)) {
        Ok(Ok(message)) => Report::Exported { message, ok: true },
        Ok(Err(message)) => Report::Exported { message, ok: false },
        Err(panic) => Report::Exported {
            message: format!("export failed: {}", panic_message(panic.as_ref())),
            ok: false,
        },
    }
}

/// The text of a panic payload.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job(text: &str, generation: u64) -> Job {
        let compiled = crate::compile("t.knit", text.as_bytes());
        Job {
            generation,
            diagram: Arc::new(compiled.diagram.expect("valid")),
            dots: (80, 40),
            warm: None,
        }
    }

    #[test]
    fn the_preview_relaxes_as_knitc_relax_does() {
        let text = include_str!("../../examples/tiny_cable.knit");
        let finished = process(&job(text, 1), &mut |_| true);
        let model = finished.model.unwrap();
        let cli = relax::relax(&model, &RelaxOptions::default());
        assert_eq!(finished.positions, cli.positions);
        assert_eq!(finished.stats.unwrap().steps, cli.stats.steps);
        assert!(
            finished
                .yarns
                .unwrap()
                .front
                .raster
                .dots
                .iter()
                .any(|&d| d != 0)
        );
    }

    #[test]
    fn after_an_edit_the_preview_starts_from_the_last_equilibrium_and_ends_where_knitc_relax_does()
    {
        let rows = |tucked_at: Option<usize>| {
            let mut text = "wales 16\nyarn a\nyarn b\n".to_owned();
            for row in 0..12 {
                let mut chart = if row % 4 == 1 { "KKKT" } else { "KKKK" }.repeat(4);
                if row == 6
                    && let Some(at) = tucked_at
                {
                    chart.replace_range(at..=at, "T");
                }
                let yarn = if row < 6 { "a" } else { "b" };
                text.push_str(&format!("row {yarn} front \"{chart}\"\n"));
            }
            text
        };
        let first = process(&job(&rows(None), 1), &mut |_| true);
        let warm = Warm {
            model: first.model.clone().unwrap(),
            positions: Arc::new(first.positions.clone()),
        };
        let after = rows(Some(9));
        let edited = Job {
            warm: Some(warm),
            ..job(&after, 2)
        };
        let finished = process(&edited, &mut |_| true);
        let model = finished.model.unwrap();
        let cli = relax::relax(&model, &RelaxOptions::default());
        let stats = finished.stats.unwrap();
        assert!(stats.converged && stats.folds.unfolded(), "{stats:?}");
        assert!(
            stats.steps < cli.stats.steps,
            "{} ≥ {}",
            stats.steps,
            cli.stats.steps
        );
        let distance =
            relax::rigid_distance(&finished.positions, &cli.positions, model.params.wale_pitch);
        assert!(distance < 1e-6, "{distance}");
    }

    #[test]
    fn a_start_that_ends_folded_is_dropped_for_the_initial_state() {
        // The 3 × 3 cable's relaxation from its initial state ends in a folded equilibrium;
        // started there, the run converges at once, folded, and is done again from the start.
        let text = include_str!("../../examples/cable3x3.knit");
        let first = process(&job(text, 1), &mut |_| true);
        assert!(!first.stats.as_ref().unwrap().folds.unfolded());
        let again = Job {
            warm: Some(Warm {
                model: first.model.clone().unwrap(),
                positions: Arc::new(first.positions.clone()),
            }),
            ..job(text, 2)
        };
        let finished = process(&again, &mut |_| true);
        assert_eq!(finished.positions, first.positions);
        assert_eq!(finished.stats.unwrap().steps, first.stats.unwrap().steps);
    }

    #[test]
    fn a_relaxation_stops_at_the_first_progress_report_that_says_so() {
        let text = include_str!("../../examples/tiny_cable.knit");
        let finished = process(&job(text, 1), &mut |_| false);
        let stats = finished.stats.unwrap();
        assert!(stats.cancelled && !stats.converged, "{stats:?}");
        // Newton reports before each step, Verlet every 128 steps.
        assert!(stats.steps <= 128, "{}", stats.steps);
        assert!(
            finished.yarns.is_none(),
            "no yarns for a stopped relaxation"
        );
    }
}
