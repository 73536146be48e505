//! A stable, diff-friendly text form of a model, for snapshot tests (the project's and users').

use std::fmt::Write as _;

use super::*;

/// Rounds to 6 decimals and drops trailing zeros, so that the text does not change with the
/// last bits of a float.
fn num(x: f64) -> String {
    let rounded = (x * 1e6).round() / 1e6;
    let rounded = if rounded == 0.0 { 0.0 } else { rounded };
    let text = format!("{rounded:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    text.to_owned()
}

/// The model as text: a header, one line per mass, per spring and per hinge, in model order.
pub fn snapshot_text(model: &Model) -> String {
    let mut out = String::new();
    let m = &model.masses;
    let s = &model.springs;
    let count = |kind| s.kind.iter().filter(|&&k| k == kind).count();
    let _ = writeln!(
        out,
        "model \"{}\" gating {} wales {}\nmasses {} · springs {} (yarn {}, intermesh {}, shear {}) · tucks tied {}",
        model.name,
        model.gating.name(),
        model.wales,
        m.len(),
        s.len(),
        count(SpringKind::Yarn),
        count(SpringKind::Intermesh),
        count(SpringKind::Shear),
        model.tucks_tied
    );
    let h = &model.hinges;
    if !h.is_empty() {
        let _ = writeln!(
            out,
            "hinges {} (row {}, wale {})",
            h.len(),
            h.count(ChainKind::Row),
            h.count(ChainKind::Wale)
        );
    }
    let p = &model.params;
    let _ = writeln!(
        out,
        "params p={} h={} g={} r={} k_yarn={} k_wale={} k_shear={}{}",
        num(p.wale_pitch),
        num(p.course_height),
        num(p.bed_gap),
        num(p.yarn_radius),
        num(p.k_yarn),
        num(p.k_wale),
        num(p.k_shear),
        // Version 1's text is what it was before version 2 existed, so its snapshots pin it.
        if model.version() == 1 {
            String::new()
        } else {
            format!(" k_bend={} planar={}", num(p.k_bend), u8::from(p.planar))
        }
    );
    for i in 0..m.len() {
        let [x, y, z] = model.positions[i];
        let kind = match m.kind[i] {
            MassKind::Loop => "",
            MassKind::Tuck => " tuck",
        };
        let _ = writeln!(
            out,
            "m{i} row {} course {} {}{} col {} {} ({}, {}, {}){kind}",
            m.row[i],
            m.course[i],
            m.bed[i].letter(),
            m.needle[i],
            m.column(i as MassId),
            model.yarns[m.yarn[i] as usize].name,
            num(x),
            num(y),
            num(z)
        );
    }
    for i in 0..s.len() {
        let _ = writeln!(
            out,
            "s{i} {} m{}-m{} rest {} k {}",
            s.kind[i].name(),
            s.a[i],
            s.b[i],
            num(s.rest[i]),
            num(s.k[i])
        );
    }
    for i in 0..h.len() {
        let _ = writeln!(
            out,
            "h{i} {} m{}-m{}-m{} angle {} k {}",
            h.chain[i].name(),
            h.a[i],
            h.b[i],
            h.c[i],
            num(h.angle[i]),
            num(h.k[i])
        );
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn numbers_are_rounded_and_trimmed() {
        assert_eq!(super::num(1.0), "1");
        assert_eq!(super::num(0.8), "0.8");
        assert_eq!(super::num(1.0 / 3.0), "0.333333");
        assert_eq!(super::num(-1e-9), "0");
        assert_eq!(super::num(-0.5), "-0.5");
    }
}
