//! Yarn curves: a centripetal Catmull–Rom spline through a row's control points, sampled
//! adaptively (each span is halved until it is within `tolerance` of its chord).

/// Deepest halving of one span: at most 2^6 = 64 pieces.
const MAX_DEPTH: u32 = 6;

/// Samples the centripetal Catmull–Rom curve through `points` into `out` (cleared first).
/// Consecutive points closer than `tiny` are merged; the ends are extended by reflecting the
/// neighbouring point, so the curve starts and ends at the first and last point.
pub fn sample(points: &[[f64; 3]], tolerance: f64, tiny: f64, out: &mut Vec<[f64; 3]>) {
    out.clear();
    let mut p: Vec<[f64; 3]> = Vec::with_capacity(points.len() + 2);
    for &q in points {
        if p.last().is_none_or(|&last| distance(last, q) > tiny) {
            p.push(q);
        }
    }
    match p.len() {
        0 => return,
        1 => {
            out.push(p[0]);
            return;
        }
        _ => {}
    }
    let n = p.len();
    let before = reflect(p[1], p[0]);
    let after = reflect(p[n - 2], p[n - 1]);
    out.push(p[0]);
    for i in 0..n - 1 {
        let p0 = if i == 0 { before } else { p[i - 1] };
        let p3 = if i + 2 < n { p[i + 2] } else { after };
        let span = Span::new(p0, p[i], p[i + 1], p3);
        span.subdivide(0.0, p[i], 1.0, p[i + 1], 0, tolerance, out);
    }
}

/// One span as a cubic polynomial a + b·u + c·u² + d·u³, u in [0, 1].
struct Span {
    coefficients: [[f64; 3]; 4],
}

impl Span {
    /// The centripetal (alpha = 1/2) Catmull–Rom span from p1 to p2, written as a Hermite
    /// cubic with the tangents of the non-uniform parametrisation.
    fn new(p0: [f64; 3], p1: [f64; 3], p2: [f64; 3], p3: [f64; 3]) -> Span {
        let dt0 = distance(p0, p1).sqrt().max(1e-12);
        let dt1 = distance(p1, p2).sqrt().max(1e-12);
        let dt2 = distance(p2, p3).sqrt().max(1e-12);
        let mut coefficients = [[0.0; 3]; 4];
        for k in 0..3 {
            let t1 = (p1[k] - p0[k]) / dt0 - (p2[k] - p0[k]) / (dt0 + dt1) + (p2[k] - p1[k]) / dt1;
            let t2 = (p2[k] - p1[k]) / dt1 - (p3[k] - p1[k]) / (dt1 + dt2) + (p3[k] - p2[k]) / dt2;
            let m1 = t1 * dt1;
            let m2 = t2 * dt1;
            coefficients[0][k] = p1[k];
            coefficients[1][k] = m1;
            coefficients[2][k] = -3.0 * p1[k] + 3.0 * p2[k] - 2.0 * m1 - m2;
            coefficients[3][k] = 2.0 * p1[k] - 2.0 * p2[k] + m1 + m2;
        }
        Span { coefficients }
    }

    fn at(&self, u: f64) -> [f64; 3] {
        let [a, b, c, d] = self.coefficients;
        std::array::from_fn(|k| a[k] + u * (b[k] + u * (c[k] + u * d[k])))
    }

    /// Pushes the points after `start` up to and including `end`, halving the interval until
    /// the curve at its thirds is within `tolerance` of the chord's (two probes, so an S-shaped
    /// piece is not taken for straight).
    #[allow(clippy::too_many_arguments)]
    fn subdivide(
        &self,
        u0: f64,
        start: [f64; 3],
        u1: f64,
        end: [f64; 3],
        depth: u32,
        tolerance: f64,
        out: &mut Vec<[f64; 3]>,
    ) {
        let flat = || {
            [1.0 / 3.0, 2.0 / 3.0].iter().all(|&f| {
                let on_curve = self.at(u0 + f * (u1 - u0));
                let on_chord = std::array::from_fn(|k| start[k] + f * (end[k] - start[k]));
                distance(on_curve, on_chord) <= tolerance
            })
        };
        if depth < MAX_DEPTH && !flat() {
            let um = 0.5 * (u0 + u1);
            let middle = self.at(um);
            self.subdivide(u0, start, um, middle, depth + 1, tolerance, out);
            self.subdivide(um, middle, u1, end, depth + 1, tolerance, out);
        } else {
            out.push(end);
        }
    }
}

/// `2·q - p`: p reflected through q.
fn reflect(p: [f64; 3], q: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| 2.0 * q[k] - p[k])
}

pub fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_through_every_control_point() {
        let points = [
            [0.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [2.0, 0.0, 0.5],
            [3.0, 1.0, 0.0],
        ];
        let mut out = Vec::new();
        sample(&points, 0.01, 1e-9, &mut out);
        for p in points {
            assert!(out.iter().any(|&q| distance(p, q) < 1e-12), "{p:?}");
        }
        assert_eq!(out[0], points[0]);
        assert_eq!(*out.last().unwrap(), points[3]);
    }

    #[test]
    fn a_straight_run_stays_straight_and_coarse() {
        let points = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        let mut out = Vec::new();
        sample(&points, 0.01, 1e-9, &mut out);
        assert_eq!(out.len(), 3, "one piece per span: {out:?}");
        assert!(out.iter().all(|p| p[1] == 0.0 && p[2] == 0.0));
    }

    #[test]
    fn duplicates_are_merged_and_tighter_tolerance_samples_more() {
        let points = [
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [1.0, 2.0, 0.0],
            [2.0, 0.0, 0.0],
        ];
        let mut coarse = Vec::new();
        let mut fine = Vec::new();
        sample(&points, 0.1, 1e-9, &mut coarse);
        sample(&points, 0.001, 1e-9, &mut fine);
        assert!(fine.len() > coarse.len());
        assert!(fine.iter().all(|p| p.iter().all(|c| c.is_finite())));
    }
}
