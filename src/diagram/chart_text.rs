//! The readable text chart printed by `knitc diagram`: rows top to bottom as a knitter reads a
//! chart, the front and back unit of every needle, courses, and the transfers and racks
//! between rows.

use std::fmt::Write as _;

use super::*;

#[derive(Clone, Copy, Debug, Default)]
pub struct ChartOptions {
    /// Also list every loop: where it was formed, held and knitted off.
    pub loops: bool,
}

/// The whole diagram as text.
pub fn chart_text(diagram: &Diagram, options: &ChartOptions) -> String {
    let mut out = String::new();
    let w = diagram.wales as usize;
    let _ = writeln!(
        out,
        "pattern \"{}\" · gating {} · {} wales · {} rows · {} courses",
        diagram.name,
        diagram.gating.name(),
        diagram.wales,
        diagram.rows.len(),
        diagram.courses
    );
    for yarn in &diagram.yarns {
        let radius = yarn
            .radius
            .map_or(String::new(), |r| format!(" radius {r}"));
        let _ = writeln!(out, "yarn {} {}{radius}", yarn.name, yarn.color_hex());
    }
    let name_width = diagram
        .yarns
        .iter()
        .map(|y| y.name.chars().count())
        .max()
        .unwrap_or(4)
        .max(4);
    let multi_row_courses = diagram
        .rows
        .windows(2)
        .any(|pair| pair[0].course == pair[1].course);
    let prefix = format!(
        "{:>5} {:>6} {:<name_width$} {:<3}  ",
        "row", "course", "yarn", "dir"
    );
    let indent = " ".repeat(prefix.chars().count());
    // Needle numbers: a tens line when the bed is wider than 9.
    let digits = |f: fn(usize) -> char| (1..=w).map(f).collect::<String>();
    if w > 9 {
        let tens = digits(|n| {
            if n % 10 == 0 {
                char::from_digit((n / 10 % 10) as u32, 10).unwrap_or(' ')
            } else {
                ' '
            }
        });
        let _ = writeln!(out, "{indent}{tens}  {tens}");
    }
    let ones = digits(|n| char::from_digit((n % 10) as u32, 10).unwrap_or(' '));
    let _ = writeln!(out, "{indent}{:<w$}  {:<w$}", "front", "back");
    let _ = writeln!(out, "{prefix}{ones}  {ones}");
    for r in (0..diagram.rows.len()).rev() {
        let row = &diagram.rows[r];
        if multi_row_courses
            && r + 1 < diagram.rows.len()
            && diagram.rows[r + 1].course != row.course
        {
            let _ = writeln!(out, "{indent}{}  {}", "·".repeat(w), "·".repeat(w));
        }
        event_lines(
            &mut out,
            &indent,
            diagram.events_before(r + 1),
            r + 1 == diagram.rows.len(),
        );
        let front: String = diagram
            .row_ops(r, Bed::Front)
            .iter()
            .map(|o| o.symbol())
            .collect();
        let back: String = diagram
            .row_ops(r, Bed::Back)
            .iter()
            .map(|o| o.symbol())
            .collect();
        let arrow = match row.direction {
            Direction::Right => "->",
            Direction::Left => "<-",
        };
        let rack = row.rack.map_or(String::new(), |r| format!("  at rack {r}"));
        let _ = writeln!(
            out,
            "{:>5} {:>6} {:<name_width$} {:<3}  {front}  {back}{rack}",
            r + 1,
            row.course + 1,
            diagram.yarns[row.yarn as usize].name,
            arrow
        );
    }
    event_lines(&mut out, &indent, diagram.events_before(0), false);
    summary(&mut out, diagram);
    if options.loops {
        loop_lines(&mut out, diagram);
    }
    out
}

/// Transfers and racks, printed between the rows they separate (newest first).
fn event_lines(out: &mut String, indent: &str, events: &[Event], after_last: bool) {
    if events.is_empty() {
        return;
    }
    if after_last {
        let _ = writeln!(out, "{indent}after the last row:");
    }
    let mut lines: Vec<String> = Vec::new();
    let mut transfers: Vec<String> = Vec::new();
    let mut racking = 0;
    let flush = |transfers: &mut Vec<String>, lines: &mut Vec<String>, racking: i32| {
        if !transfers.is_empty() {
            lines.push(format!("xfer {} (rack {racking})", transfers.join(" ")));
            transfers.clear();
        }
    };
    for event in events {
        match event.kind {
            EventKind::Rack(r) => {
                flush(&mut transfers, &mut lines, racking);
                lines.push(format!("rack {r}"));
                racking = r;
            }
            EventKind::Transfer {
                from,
                to,
                loops,
                racking: r,
                from_slider,
                to_slider,
            } => {
                racking = r;
                let stack = if loops == 1 {
                    String::new()
                } else {
                    format!("[{loops}]")
                };
                let (from, to) = (place_name(from, from_slider), place_name(to, to_slider));
                transfers.push(format!("{from}>{to}{stack}"));
            }
            EventKind::Drop { needle, .. } => {
                flush(&mut transfers, &mut lines, racking);
                match lines.last_mut() {
                    Some(line) if line.starts_with("drop ") => {
                        line.push_str(&format!(" {needle}"));
                    }
                    _ => lines.push(format!("drop {needle}")),
                }
            }
        }
    }
    flush(&mut transfers, &mut lines, racking);
    for line in lines.iter().rev() {
        let _ = writeln!(out, "{indent}~ {line}");
    }
}

fn summary(out: &mut String, diagram: &Diagram) {
    let loops = diagram.loop_count();
    let tucks = diagram.loops.len() - loops;
    let moved = diagram.loops.iter().filter(|l| l.held != l.formed).count();
    let open_tucks = diagram
        .loops
        .iter()
        .filter(|l| l.kind == StitchKind::Tuck && l.knitted_off_by().is_none())
        .count();
    let on_needles = diagram
        .loops
        .iter()
        .filter(|l| l.kind == StitchKind::Loop && l.knitted_off_by().is_none())
        .count();
    let transfers = diagram
        .events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::Transfer { .. }))
        .count();
    let dropped = diagram.loops.iter().filter(|l| l.dropped).count();
    let dropped = match dropped {
        0 => String::new(),
        n => format!(", {n} dropped"),
    };
    let _ = writeln!(
        out,
        "{loops} loops, {tucks} tucks ({open_tucks} never knitted off), {moved} held on another needle than they were formed on, {on_needles} loops left on the needles, {transfers} transfers{dropped}"
    );
}

fn loop_lines(out: &mut String, diagram: &Diagram) {
    let _ = writeln!(out, "\nloops: id  row  formed  kind  held  knitted off by");
    for (id, l) in diagram.loops.iter().enumerate() {
        let kind = match l.kind {
            StitchKind::Loop => "loop",
            StitchKind::Tuck => "tuck",
        };
        let off = match l.knitted_off_by() {
            Some(by) => {
                let by_loop = &diagram.loops[by as usize];
                format!("#{by} (row {} {})", by_loop.row + 1, by_loop.formed)
            }
            None => "-".to_owned(),
        };
        let _ = writeln!(
            out,
            "  #{id:<5} {:>4}  {:<6}  {kind}  {:<5} {off}",
            l.row + 1,
            l.formed.to_string(),
            l.held.to_string()
        );
    }
}
