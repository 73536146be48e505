//! The editor's pipeline off the UI thread: building the model of a clean diagram and relaxing
//! it, warm-started from the previous equilibrium, cancelled as soon as a newer edit exists;
//! and the `:export` / `:render` files. [`Pipeline::inline`] runs the same work synchronously
//! (tests, benchmarks).

use std::collections::{HashMap, VecDeque};
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, Sender, TryRecvError};

use crate::diagnostics::{Diagnostic, has_errors};
use crate::diagram::{Bed, Diagram};
use crate::export::{self, WriteOptions};
use crate::geometry::{self, GeometryOptions, Side};
use crate::model::Model;
use crate::relax::{self, Progress, RelaxOptions, RelaxStats};

use super::buffer::write_atomically;

/// Most time steps one preview relaxation takes, so the preview stays live on big patterns.
pub const MAX_PREVIEW_STEPS: u64 = 50_000;

/// A clean diagram to model and relax; `generation` numbers the edits.
#[derive(Clone, Debug)]
pub struct Job {
    pub generation: u64,
    pub diagram: Arc<Diagram>,
}

/// A relaxed state kept for the next warm start: each mass's position by (row, bed, needle).
#[derive(Clone, Debug, Default)]
pub struct Equilibrium {
    positions: HashMap<(u32, Bed, u32), [f64; 3]>,
}

impl Equilibrium {
    pub fn new(model: &Model, positions: &[[f64; 3]]) -> Equilibrium {
        let masses = &model.masses;
        let positions = (0..masses.len())
            .map(|i| {
                (
                    (masses.row[i], masses.bed[i], masses.needle[i]),
                    positions[i],
                )
            })
            .collect();
        Equilibrium { positions }
    }

    /// Start positions for `model`: the kept position of every mass with the same row, bed and
    /// needle, the initial position for the others; and how many were matched.
    pub fn start(&self, model: &Model) -> (Vec<[f64; 3]>, usize) {
        let masses = &model.masses;
        let mut matched = 0;
        let start = (0..masses.len())
            .map(|i| {
                let key = (masses.row[i], masses.bed[i], masses.needle[i]);
                match self.positions.get(&key) {
                    Some(&p) => {
                        matched += 1;
                        p
                    }
                    None => model.positions[i],
                }
            })
            .collect();
        (start, matched)
    }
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
    /// From building the model and from the relaxation.
    pub diagnostics: Vec<Diagnostic>,
    /// Masses started from the previous equilibrium (0 for a cold start).
    pub warm_masses: usize,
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
    /// An export finished: the message for the status bar, and whether it worked.
    Exported {
        message: String,
        ok: bool,
    },
}

/// Builds the model of `job` and relaxes it from `previous` (or cold), calling `keep_going`
/// with progress; it returns false to stop the relaxation (a newer edit exists).
pub fn process(
    job: &Job,
    previous: Option<&Equilibrium>,
    keep_going: &mut dyn FnMut(&Progress) -> bool,
) -> Finished {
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
                diagnostics,
                warm_masses: 0,
            };
        }
    };
    let (start, warm_masses) = match previous {
        Some(equilibrium) => equilibrium.start(&model),
        None => (model.positions.clone(), 0),
    };
    let options = RelaxOptions {
        max_steps: Some(model.params.max_steps.min(MAX_PREVIEW_STEPS)),
        // The preview needs the shape, not an accuracy figure: skip the closing Newton solve.
        estimate_error: false,
        ..RelaxOptions::default()
    };
    let relaxed = relax::relax_from(&model, &options, &start, keep_going);
    diagnostics.extend(relaxed.diagnostics);
    Finished {
        generation: job.generation,
        diagram: job.diagram.clone(),
        model: Some(Arc::new(model)),
        positions: relaxed.positions,
        stats: Some(relaxed.stats),
        diagnostics,
        warm_masses,
    }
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
        equilibrium: Option<Equilibrium>,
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
                equilibrium: None,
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
            Mode::Inline {
                equilibrium,
                reports,
            } => {
                let finished = process(&job, equilibrium.as_ref(), &mut |_| true);
                keep_equilibrium(equilibrium, &finished);
                reports.push_back(Report::Finished(Box::new(finished)));
            }
        }
    }

    pub fn export(&mut self, request: ExportRequest) {
        match &mut self.mode {
            Mode::Threaded { report_sender, .. } => {
                let sender = report_sender.clone();
                let spawned = std::thread::Builder::new()
                    .name("knitc-export".to_owned())
                    .spawn(move || {
                        let _ = sender.send(export_report(&request));
                    });
                if let Err(error) = spawned {
                    self.push(Report::Exported {
                        message: format!("cannot start the export: {error}"),
                        ok: false,
                    });
                }
            }
            Mode::Inline { reports, .. } => reports.push_back(export_report(&request)),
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
    let mut equilibrium: Option<Equilibrium> = None;
    while let Ok(mut job) = jobs.recv() {
        while let Ok(newer) = jobs.try_recv() {
            job = newer;
        }
        let generation = job.generation;
        let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            process(&job, equilibrium.as_ref(), &mut |progress| {
                let _ = reports.send(Report::Progress {
                    generation,
                    progress: *progress,
                });
                latest.load(Ordering::SeqCst) <= generation
            })
        }));
        let report = match run {
            Ok(finished) => {
                keep_equilibrium(&mut equilibrium, &finished);
                Report::Finished(Box::new(finished))
            }
            Err(panic) => Report::Crashed(panic_message(panic.as_ref())),
        };
        if reports.send(report).is_err() {
            return;
        }
    }
}

/// Keeps a finished relaxation's state for the next warm start, unless it failed.
fn keep_equilibrium(equilibrium: &mut Option<Equilibrium>, finished: &Finished) {
    if let (Some(model), Some(_)) = (&finished.model, &finished.stats)
        && !has_errors(&finished.diagnostics)
    {
        *equilibrium = Some(Equilibrium::new(model, &finished.positions));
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
        }
    }

    #[test]
    fn a_warm_start_keeps_matched_masses_and_starts_new_ones_cold() {
        let before = job(
            "wales 2\nyarn a\nrow a front \"KK\"\nrow a front \"KK\"\n",
            1,
        );
        let first = process(&before, None, &mut |_| true);
        assert_eq!(first.warm_masses, 0);
        let equilibrium = Equilibrium::new(first.model.as_ref().unwrap(), &first.positions);
        let after = job(
            "wales 2\nyarn a\nrow a front \"KK\"\nrow a front \"KK\"\nrow a front \"KK\"\n",
            2,
        );
        let second = process(&after, Some(&equilibrium), &mut |_| true);
        assert_eq!(second.warm_masses, 4);
        assert_eq!(second.model.unwrap().masses.len(), 6);
    }

    #[test]
    fn a_relaxation_stops_at_the_first_progress_report_that_says_so() {
        let text = include_str!("../../examples/tiny_cable.knit");
        let finished = process(&job(text, 1), None, &mut |_| false);
        let stats = finished.stats.unwrap();
        assert!(stats.cancelled && !stats.converged, "{stats:?}");
        // Newton reports before each step, Verlet every 128 steps.
        assert!(stats.steps <= 128, "{}", stats.steps);
    }
}
