//! The paper's effects, on the relaxed version 2 examples: each threshold is set from the
//! measured value with a margin (each test's comment gives the figures).

use knitc::diagram::Bed;
use knitc::model::{Model, SpringKind};
use knitc::relax::{self, RelaxOptions};

use crate::well_posed::example;

fn relaxed(model: &Model) -> Vec<[f64; 3]> {
    let r = relax::relax(model, &RelaxOptions::default());
    assert!(r.stats.converged, "{:?}", r.stats);
    r.positions
}

fn height(positions: &[[f64; 3]]) -> f64 {
    let (lo, hi) = positions
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p[1]), hi.max(p[1]))
        });
    hi - lo
}

/// Intermesh springs (lower loop, its knitter).
fn wales(model: &Model) -> impl Iterator<Item = (usize, usize)> + '_ {
    let s = &model.springs;
    (0..s.len())
        .filter(|&i| s.kind[i] == SpringKind::Intermesh)
        .map(|i| (s.a[i] as usize, s.b[i] as usize))
}

/// The amplitude of the component of `values` (one per needle, a straight trend removed)
/// with the given period, in needles.
fn amplitude(values: &[f64], period: f64) -> f64 {
    let n = values.len() as f64;
    let (mx, my) = ((n - 1.0) / 2.0, values.iter().sum::<f64>() / n);
    let slope = values
        .iter()
        .enumerate()
        .map(|(i, y)| (i as f64 - mx) * (y - my))
        .sum::<f64>()
        / values
            .iter()
            .enumerate()
            .map(|(i, _)| (i as f64 - mx).powi(2))
            .sum::<f64>();
    let (mut c, mut s) = (0.0, 0.0);
    for (i, y) in values.iter().enumerate() {
        let detrended = y - my - slope * (i as f64 - mx);
        let phase = std::f64::consts::TAU * i as f64 / period;
        c += detrended * phase.cos();
        s += detrended * phase.sin();
    }
    2.0 * (c * c + s * s).sqrt() / n
}

/// Tuck mesh (Figure 7(b)): the fabric contracts, and the colour boundary waves with the tuck
/// period: the last cream row below the band (its loops on every fourth needle held for three
/// courses) turns into a wave of period four needles. Measured: 14.3 % shorter; the wave's
/// amplitude 0.16 course heights, 4.5 times that of any other period of 3–12 needles (its
/// harmonic, period 2, is 0.074).
#[test]
fn the_tuck_mesh_contracts_and_its_colour_boundary_waves_at_the_tuck_period() {
    let model = example("tuck_mesh.knit");
    let after = relaxed(&model);
    let shrink = height(&after) / height(&model.positions);
    assert!(shrink < 0.9, "height ratio {shrink:.4}");
    let h = model.params.course_height;
    let m = &model.masses;
    let boundary = |positions: &[[f64; 3]]| -> Vec<f64> {
        // Away from the selvedges, which bend the row as a whole.
        let mut row: Vec<(u32, f64)> = (0..m.len())
            .filter(|&i| m.row[i] == 7 && (3..=22).contains(&m.needle[i]))
            .map(|i| (m.needle[i], positions[i][1] / h))
            .collect();
        row.sort_by_key(|&(n, _)| n);
        row.into_iter().map(|(_, y)| y).collect()
    };
    assert!(
        amplitude(&boundary(&model.positions), 4.0) < 1e-12,
        "straight before"
    );
    let wave = boundary(&after);
    let tuck_period = amplitude(&wave, 4.0);
    let others = [3.0, 5.0, 6.0, 8.0, 12.0].map(|p| amplitude(&wave, p));
    let strongest_other = others.iter().cloned().fold(0.0, f64::max);
    eprintln!("tuck mesh: height ratio {shrink:.4}, wave {tuck_period:.4} h, others {others:?}");
    assert!(tuck_period > 0.1, "wave amplitude {tuck_period:.4} h");
    assert!(
        tuck_period > 3.0 * strongest_other,
        "period 4: {tuck_period:.4} h, others {others:?}"
    );
}

/// 2 × 2 cable (Figure 7(c)): the crossed loops stay crossed (each leans the way the
/// transfer carried it) and inclined, closer to the horizontal than to the vertical.
#[test]
fn cable_loops_stay_crossed_and_inclined() {
    let model = example("cable2x2.knit");
    let after = relaxed(&model);
    let p = &model.positions;
    let (mut crossed, mut kept, mut angles) = (0, 0, Vec::new());
    for (a, b) in wales(&model) {
        let before = p[b][0] - p[a][0];
        if before.abs() < 0.5 {
            continue;
        }
        crossed += 1;
        let dx = after[b][0] - after[a][0];
        let dy = after[b][1] - after[a][1];
        if dx * before > 0.0 {
            kept += 1;
        }
        angles.push(dy.atan2(dx.abs()).to_degrees());
    }
    let mean = angles.iter().sum::<f64>() / angles.len() as f64;
    let steepest = angles.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    eprintln!(
        "cable: {crossed} crossed, {kept} kept, mean angle {mean:.2}, steepest {steepest:.2}"
    );
    // Measured: all 100 crossed loops keep their lean, 12.2° above the horizontal on average
    // (78° from the vertical), the steepest 15.6°.
    assert_eq!(crossed, 100);
    assert_eq!(kept, crossed, "crossed loops that uncrossed");
    assert!(
        steepest < 45.0 && mean > 0.0,
        "mean {mean:.2}°, steepest {steepest:.2}°"
    );
}

/// Birdseye jacquard (Figure 7(a)): front loops end taller than back loops.
#[test]
fn birdseye_front_loops_end_taller_than_back_loops() {
    let model = example("birdseye_jacquard.knit");
    let after = relaxed(&model);
    let h = model.params.course_height;
    let (mut front, mut back) = (Vec::new(), Vec::new());
    for (a, b) in wales(&model) {
        let length =
            ((after[b][0] - after[a][0]).powi(2) + (after[b][1] - after[a][1]).powi(2)).sqrt() / h;
        match model.masses.bed[a] {
            Bed::Front => front.push(length),
            Bed::Back => back.push(length),
        }
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (front, back) = (mean(&front), mean(&back));
    eprintln!("birdseye front {front:.4} h back {back:.4} h");
    // Measured: 1.168 h against 0.809 h (ratio 1.44); both start at 1 h.
    assert!(
        front > 1.1 && back < 0.9,
        "front {front:.4} h, back {back:.4} h"
    );
    assert!(front / back > 1.3, "front {front:.4} h, back {back:.4} h");
}

/// Transfer jacquard (Figure 7(e)): the ground courses bend round the transferred diamonds.
/// The diamonds' denser back stitch grows taller and pushes the ground courses below them down
/// and those above them up, more near the diamonds than between them. Measured on the three
/// courses below and above each diamond: 1.9–2.3 times the displacement between them.
#[test]
fn transfer_jacquard_ground_courses_bend_round_the_diamonds() {
    let model = example("transfer_jacquard.knit");
    let after = relaxed(&model);
    let h = model.params.course_height;
    let m = &model.masses;
    // The diamonds are centred on needles 8.5 and 24.5, in courses 7–12 (0-based), where the
    // front loops were transferred away.
    let near = |n: u32| (n as f64 - 8.5).abs() < 4.0 || (n as f64 - 24.5).abs() < 4.0;
    for c in [4, 5, 6, 13, 14, 15] {
        let moved = |side: &dyn Fn(u32) -> bool| {
            let v: Vec<f64> = (0..m.len())
                .filter(|&i| m.course[i] == c && m.bed[i] == Bed::Front && side(m.needle[i]))
                .map(|i| (after[i][1] - model.positions[i][1]) / h)
                .collect();
            v.iter().sum::<f64>() / v.len() as f64
        };
        let inside = moved(&|n| near(n));
        let between = moved(&|n| !near(n) && n > 2 && n < 31);
        eprintln!("course {c}: near the diamonds {inside:.4} h, between {between:.4} h");
        assert!(inside * between > 0.0, "course {c} moves one way");
        assert!(
            inside.abs() > 1.5 * between.abs(),
            "course {c}: {inside:.4} h near the diamonds, {between:.4} h between"
        );
    }
}
