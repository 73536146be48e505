//! Generated valid `.knit` files, with the rows and loops they were built with counted
//! independently of knitc.

use proptest::prelude::*;

/// A small valid pattern, built from parts whose rows and loops we count independently.
#[derive(Clone, Debug)]
enum Part {
    Row {
        yarn: usize,
        front: Option<String>,
        back: Option<String>,
    },
    Course(Vec<(usize, String)>),
    Repeat(u32, Vec<Part>),
    Xfer {
        bed_front: bool,
        first: u32,
        last: u32,
    },
    RackedXfer {
        rack: i32,
        needle: u32,
    },
}

fn chart(wales: u32) -> impl Strategy<Value = String> {
    prop::collection::vec(
        prop::sample::select(&['K', 'T', '-', 'K'][..]),
        wales as usize,
    )
    .prop_map(|c| c.into_iter().collect())
}

fn part(wales: u32, yarns: usize) -> impl Strategy<Value = Part> {
    let row = (
        0..yarns,
        prop::option::of(chart(wales)),
        prop::option::of(chart(wales)),
    )
        .prop_map(|(yarn, front, back)| {
            let front = if front.is_none() && back.is_none() {
                Some("K".repeat(front.map_or(0, |f| f.len()).max(1)))
            } else {
                front
            };
            Part::Row { yarn, front, back }
        });
    let course = prop::collection::vec((0..yarns, chart(wales)), 1..3).prop_map(Part::Course);
    let xfer = (any::<bool>(), 1..=wales, 1..=wales).prop_map(|(bed_front, a, b)| Part::Xfer {
        bed_front,
        first: a.min(b),
        last: a.max(b),
    });
    let racked = (-(wales as i32 - 1)..=(wales as i32 - 1), 1..=wales).prop_filter_map(
        "target on the bed",
        move |(rack, needle)| {
            let target = needle as i32 - rack;
            (1..=wales as i32)
                .contains(&target)
                .then_some(Part::RackedXfer { rack, needle })
        },
    );
    let leaf = prop_oneof![4 => row, 2 => course, 1 => xfer, 1 => racked];
    leaf.prop_recursive(2, 12, 4, |inner| {
        (1..4u32, prop::collection::vec(inner, 1..4)).prop_map(|(n, body)| Part::Repeat(n, body))
    })
}

fn write(part: &Part, wales: u32, out: &mut String, rows: &mut usize, loops: &mut usize) {
    let count = |chart: &str| chart.chars().filter(|c| *c != '-').count();
    match part {
        Part::Row { yarn, front, back } => {
            let yarn = (b'a' + *yarn as u8) as char;
            out.push_str(&format!("row y{yarn}"));
            for (bed, chart) in [("front", front), ("back", back)] {
                if let Some(chart) = chart {
                    let chart = if chart.len() == wales as usize {
                        chart.clone()
                    } else {
                        "K".repeat(wales as usize)
                    };
                    *loops += count(&chart);
                    out.push_str(&format!(" {bed} \"{chart}\""));
                }
            }
            out.push('\n');
            *rows += 1;
        }
        Part::Course(body) => {
            out.push_str("course {\n");
            for (yarn, chart) in body {
                let yarn = (b'a' + *yarn as u8) as char;
                out.push_str(&format!("  row y{yarn} front \"{chart}\"\n"));
                *rows += 1;
                *loops += count(chart);
            }
            out.push_str("}\n");
        }
        Part::Repeat(n, body) => {
            out.push_str(&format!("repeat {n} {{\n"));
            let (mut body_rows, mut body_loops) = (0, 0);
            let mut text = String::new();
            for p in body {
                write(p, wales, &mut text, &mut body_rows, &mut body_loops);
            }
            out.push_str(&text);
            out.push_str("}\n");
            *rows += body_rows * *n as usize;
            *loops += body_loops * *n as usize;
        }
        Part::Xfer {
            bed_front,
            first,
            last,
        } => {
            let (from, to) = if *bed_front {
                ('f', "back")
            } else {
                ('b', "front")
            };
            out.push_str(&format!("xfer {from}{first}..{from}{last} -> {to}\n"));
        }
        Part::RackedXfer { rack, needle } => {
            out.push_str(&format!("rack {rack}\nxfer f{needle} -> back\nrack 0\n"));
        }
    }
}

pub fn valid_file() -> impl Strategy<Value = (String, usize, usize)> {
    (1..8u32, 1..4usize)
        .prop_flat_map(|(wales, yarns)| {
            (
                Just(wales),
                Just(yarns),
                prop::collection::vec(part(wales, yarns), 1..8),
            )
        })
        .prop_map(|(wales, yarns, parts)| {
            let mut text = format!("pattern \"generated\"\nwales {wales}\n");
            for y in 0..yarns {
                text.push_str(&format!(
                    "yarn y{} color \"#10{y}0aa\"\n",
                    (b'a' + y as u8) as char
                ));
            }
            let (mut rows, mut loops) = (0, 0);
            for p in &parts {
                write(p, wales, &mut text, &mut rows, &mut loops);
            }
            (text, rows, loops)
        })
}
