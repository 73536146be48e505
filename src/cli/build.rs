//! `knitc build FILE [-o MODEL.json] [--summary] [--snapshot]`

use std::io::Write;

use super::{EXIT_ERRORS, EXIT_OK, Output, build_model, compile_input};
use crate::model::{self, Model, SpringKind};

#[derive(clap::Args, Debug)]
pub struct BuildArgs {
    /// The file; `-` reads standard input.
    pub file: String,
    /// Write the model as JSON (MODEL.md §6) to this file; `-` is standard output.
    #[arg(short, long, value_name = "MODEL.json")]
    pub output: Option<String>,
    /// Print counts per row and per kind (the default when nothing else is asked).
    #[arg(long)]
    pub summary: bool,
    /// Print the model in its stable text form, for snapshot tests.
    #[arg(long)]
    pub snapshot: bool,
}

pub fn run<O: Write, E: Write>(args: &BuildArgs, output: &mut Output<O, E>) -> u8 {
    let model = match compile_input(&args.file, output).and_then(|c| build_model(&c, output)) {
        Ok(model) => model,
        Err(code) => return code,
    };
    if let Some(path) = &args.output
        && let Err(error) = write_model(&model, path, output)
    {
        let _ = writeln!(output.err, "error: cannot write {path}: {error}");
        return EXIT_ERRORS;
    }
    if args.snapshot {
        let _ = output
            .out
            .write_all(model::snapshot_text(&model).as_bytes());
    }
    if args.summary || (args.output.is_none() && !args.snapshot) {
        let _ = output.out.write_all(summary(&model).as_bytes());
    }
    EXIT_OK
}

fn write_model<O: Write, E: Write>(
    model: &Model,
    path: &str,
    output: &mut Output<O, E>,
) -> std::io::Result<()> {
    if path == "-" {
        model::json::write_json(model, None, &mut output.out)?;
        writeln!(output.out)?;
        return Ok(());
    }
    let file = std::fs::File::create(path)?;
    let mut writer = std::io::BufWriter::new(file);
    model::json::write_json(model, None, &mut writer)?;
    writeln!(writer)?;
    writer.flush()
}

/// Counts per kind and per row, and the largest initial strain.
pub fn summary(model: &Model) -> String {
    use std::fmt::Write as _;
    let m = &model.masses;
    let s = &model.springs;
    let mut out = String::new();
    let front = m
        .bed
        .iter()
        .filter(|b| **b == crate::diagram::Bed::Front)
        .count();
    let count = |kind| s.kind.iter().filter(|&&k| k == kind).count();
    let _ = writeln!(
        out,
        "model \"{}\": {} masses (front {front}, back {}), {} springs (yarn {}, intermesh {}, shear {}), {} tuck{} tied",
        model.name,
        m.len(),
        m.len() - front,
        s.len(),
        count(SpringKind::Yarn),
        count(SpringKind::Intermesh),
        count(SpringKind::Shear),
        model.tucks_tied,
        if model.tucks_tied == 1 { "" } else { "s" }
    );
    let h = &model.hinges;
    let _ = writeln!(
        out,
        "model version {}: {} hinges (row {}, wale {}), k_bend {}, {}",
        model.version(),
        h.len(),
        h.count(model::ChainKind::Row),
        h.count(model::ChainKind::Wale),
        model.params.k_bend,
        if model.params.planar {
            "planar layers"
        } else {
            "masses free in 3D"
        }
    );
    let open_tucks = m
        .kind
        .iter()
        .filter(|k| **k == model::MassKind::Tuck)
        .count();
    if open_tucks > 0 {
        let _ = writeln!(
            out,
            "{open_tucks} tucks never knitted off have masses of their own"
        );
    }
    if let Some((spring, strain)) = model.largest_initial_strain() {
        let _ = writeln!(
            out,
            "largest initial strain {:.4} on spring {spring} ({} m{}-m{}, row {})",
            strain,
            s.kind[spring].name(),
            s.a[spring],
            s.b[spring],
            s.row[spring] + 1
        );
    }
    let rows = m.row.iter().copied().max().map_or(0, |r| r as usize + 1);
    let rows = rows.max(s.row.iter().copied().max().map_or(0, |r| r as usize + 1));
    let mut per_row = vec![[0usize; 5]; rows];
    for i in 0..m.len() {
        let slot = if m.bed[i] == crate::diagram::Bed::Front {
            0
        } else {
            1
        };
        per_row[m.row[i] as usize][slot] += 1;
    }
    for i in 0..s.len() {
        let slot = 2 + s.kind[i] as usize;
        per_row[s.row[i] as usize][slot] += 1;
    }
    let _ = writeln!(out, "  row  front  back  yarn  intermesh  shear");
    for (r, c) in per_row.iter().enumerate().rev() {
        let _ = writeln!(
            out,
            "{:>5}  {:>5}  {:>4}  {:>4}  {:>9}  {:>5}",
            r + 1,
            c[0],
            c[1],
            c[2],
            c[3],
            c[4]
        );
    }
    out
}
