//! The exported model (MODEL.md §6): `format` and `version` first, then the parameters, the
//! masses, the springs and (version 2) the hinges, streamed (no intermediate JSON tree) with floats at full precision.

use std::io::Write;

use serde::Serialize;
use serde::ser::{SerializeStruct, Serializer};

use super::*;

pub const FORMAT: &str = "knitc-model";

/// Relaxation results added to the export by `knitc relax`.
#[derive(Clone, Debug, Serialize)]
pub struct RelaxStats {
    pub solver: String,
    pub steps: u64,
    pub residual: f64,
    pub converged: bool,
    pub seconds: f64,
    pub inverted_wales: usize,
    pub row_flips: usize,
    pub layer_crossings: usize,
    pub zigzag_degrees: f64,
    /// Hinges left without force in the last evaluation for an edge shorter than 1e-12·p
    /// (MODEL.md §4): a nonzero count says the equilibrium has coincident masses.
    pub collapsed_hinges: usize,
}

/// Writes the model as JSON; `relaxed` adds the equilibrium positions and the run's stats.
pub fn write_json(
    model: &Model,
    relaxed: Option<(&[[f64; 3]], &RelaxStats)>,
    out: impl Write,
) -> serde_json::Result<()> {
    let mut serializer = serde_json::Serializer::new(out);
    Document { model, relaxed }.serialize(&mut serializer)
}

struct Document<'a> {
    model: &'a Model,
    relaxed: Option<(&'a [[f64; 3]], &'a RelaxStats)>,
}

#[derive(Serialize)]
struct YarnJson<'a> {
    name: &'a str,
    color: String,
    radius: f64,
}

#[derive(Serialize)]
struct MassJson<'a> {
    row: u32,
    course: u32,
    needle: u32,
    bed: &'static str,
    column: u32,
    yarn: &'a str,
    position: [f64; 3],
    kind: MassKind,
}

#[derive(Serialize)]
struct HingeJson {
    a: MassId,
    b: MassId,
    c: MassId,
    chain: ChainKind,
    angle: f64,
    k: f64,
}

#[derive(Serialize)]
struct SpringJson {
    a: MassId,
    b: MassId,
    kind: SpringKind,
    rest: f64,
    k: f64,
}

struct Seq<F>(F);

impl<I, T, F> Serialize for Seq<F>
where
    F: Fn() -> I,
    I: Iterator<Item = T>,
    T: Serialize,
{
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq((self.0)())
    }
}

impl Serialize for Document<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let model = self.model;
        let m = &model.masses;
        let s = &model.springs;
        let version = model.version();
        let mut doc = serializer.serialize_struct("Model", 12)?;
        doc.serialize_field("format", FORMAT)?;
        doc.serialize_field("version", &version)?;
        doc.serialize_field("params", &model.params)?;
        doc.serialize_field("pattern", &model.name)?;
        doc.serialize_field("gating", model.gating.name())?;
        doc.serialize_field("wales", &model.wales)?;
        let yarns = Seq(|| {
            model.yarns.iter().map(|y| YarnJson {
                name: &y.name,
                color: y.color_hex(),
                radius: y.radius.unwrap_or(model.params.yarn_radius),
            })
        });
        doc.serialize_field("yarns", &yarns)?;
        let masses = Seq(|| {
            (0..m.len()).map(|i| MassJson {
                row: m.row[i],
                course: m.course[i],
                needle: m.needle[i],
                bed: m.bed[i].name(),
                column: m.column(i as MassId),
                yarn: &model.yarns[m.yarn[i] as usize].name,
                position: model.positions[i],
                kind: m.kind[i],
            })
        });
        doc.serialize_field("masses", &masses)?;
        let springs = Seq(|| {
            (0..s.len()).map(|i| SpringJson {
                a: s.a[i],
                b: s.b[i],
                kind: s.kind[i],
                rest: s.rest[i],
                k: s.k[i],
            })
        });
        doc.serialize_field("springs", &springs)?;
        if version >= 2 {
            let h = &model.hinges;
            let hinges = Seq(|| {
                (0..h.len()).map(|i| HingeJson {
                    a: h.a[i],
                    b: h.b[i],
                    c: h.c[i],
                    chain: h.chain[i],
                    angle: h.angle[i],
                    k: h.k[i],
                })
            });
            doc.serialize_field("hinges", &hinges)?;
        }
        if let Some((positions, stats)) = self.relaxed {
            doc.serialize_field("relaxed", positions)?;
            doc.serialize_field("stats", stats)?;
        }
        doc.end()
    }
}
