//! Tubes for meshes: a circle of the yarn radius swept along a sampled curve, with
//! rotation-minimising frames (double reflection) so the tube does not twist, and flat caps.

/// A mesh of quads (the tube walls, counter-clockwise seen from outside) and triangles (the
/// caps); normals are per vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub quads: Vec<[u32; 4]>,
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    pub fn clear(&mut self) {
        self.positions.clear();
        self.normals.clear();
        self.quads.clear();
        self.triangles.clear();
    }
}

/// Appends the tube of `radius` around `curve` (with `sides` ≥ 3 vertices per ring) to `mesh`.
/// A curve of fewer than two distinct points makes nothing.
pub fn tube(curve: &[[f64; 3]], radius: f64, sides: usize, mesh: &mut Mesh) {
    let sides = sides.max(3);
    let points: Vec<[f64; 3]> = dedupe(curve, radius * 1e-6);
    if points.len() < 2 {
        return;
    }
    let n = points.len();
    let tangents: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            let a = points[i.saturating_sub(1)];
            let b = points[(i + 1).min(n - 1)];
            normalize(sub(b, a)).unwrap_or([0.0, 1.0, 0.0])
        })
        .collect();
    let mut normal = perpendicular(tangents[0]);
    let first_ring = mesh.positions.len() as u32;
    let ring_angles: Vec<(f64, f64)> = (0..sides)
        .map(|k| (std::f64::consts::TAU * k as f64 / sides as f64).sin_cos())
        .collect();
    for i in 0..n {
        if i > 0 {
            normal = transport(
                points[i - 1],
                tangents[i - 1],
                normal,
                points[i],
                tangents[i],
            );
        }
        let binormal = cross(tangents[i], normal);
        for &(sin, cos) in &ring_angles {
            let direction: [f64; 3] = std::array::from_fn(|k| cos * normal[k] + sin * binormal[k]);
            mesh.positions.push(std::array::from_fn(|k| {
                (points[i][k] + radius * direction[k]) as f32
            }));
            mesh.normals.push(direction.map(|c| c as f32));
        }
    }
    let s = sides as u32;
    for i in 0..n as u32 - 1 {
        let ring = first_ring + i * s;
        let next = ring + s;
        for k in 0..s {
            let k1 = (k + 1) % s;
            mesh.quads.push([ring + k, ring + k1, next + k1, next + k]);
        }
    }
    cap(mesh, first_ring, s, points[0], tangents[0], true);
    let last_ring = first_ring + (n as u32 - 1) * s;
    cap(mesh, last_ring, s, points[n - 1], tangents[n - 1], false);
}

/// A flat cap: a centre vertex and a fan, with its own vertices so the normals are the axis.
fn cap(mesh: &mut Mesh, ring: u32, sides: u32, centre: [f64; 3], tangent: [f64; 3], start: bool) {
    let normal = if start { tangent.map(|c| -c) } else { tangent };
    let normal32 = normal.map(|c| c as f32);
    let base = mesh.positions.len() as u32;
    mesh.positions.push(centre.map(|c| c as f32));
    mesh.normals.push(normal32);
    for k in 0..sides {
        let p = mesh.positions[(ring + k) as usize];
        mesh.positions.push(p);
        mesh.normals.push(normal32);
    }
    for k in 0..sides {
        let a = base + 1 + k;
        let b = base + 1 + (k + 1) % sides;
        // Counter-clockwise seen from outside: the ring runs counter-clockwise about the
        // tangent, so the start cap (facing back along it) is wound the other way.
        mesh.triangles
            .push(if start { [base, b, a] } else { [base, a, b] });
    }
}

/// Double-reflection step (Wang, Jüttler, Zheng, Liu 2008): carries the frame's normal from
/// one sample to the next without twisting it.
fn transport(p0: [f64; 3], t0: [f64; 3], r0: [f64; 3], p1: [f64; 3], t1: [f64; 3]) -> [f64; 3] {
    let v1 = sub(p1, p0);
    let c1 = dot(v1, v1);
    if c1 <= 0.0 {
        return r0;
    }
    let r_l = sub(r0, scale(v1, 2.0 * dot(v1, r0) / c1));
    let t_l = sub(t0, scale(v1, 2.0 * dot(v1, t0) / c1));
    let v2 = sub(t1, t_l);
    let c2 = dot(v2, v2);
    let r1 = if c2 <= 0.0 {
        r_l
    } else {
        sub(r_l, scale(v2, 2.0 * dot(v2, r_l) / c2))
    };
    // Keep the frame orthonormal against rounding.
    normalize(sub(r1, scale(t1, dot(r1, t1)))).unwrap_or_else(|| perpendicular(t1))
}

fn dedupe(curve: &[[f64; 3]], tiny: f64) -> Vec<[f64; 3]> {
    let mut out: Vec<[f64; 3]> = Vec::with_capacity(curve.len());
    for &p in curve {
        if out.last().is_none_or(|&q| norm(sub(p, q)) > tiny) {
            out.push(p);
        }
    }
    out
}

/// Some unit vector perpendicular to the unit vector `t`.
fn perpendicular(t: [f64; 3]) -> [f64; 3] {
    let axis = if t[2].abs() < 0.9 {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    normalize(cross(t, axis)).unwrap_or([1.0, 0.0, 0.0])
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    a.map(|c| c * s)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

fn normalize(a: [f64; 3]) -> Option<[f64; 3]> {
    let n = norm(a);
    (n > 0.0 && n.is_finite()).then(|| scale(a, 1.0 / n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_tube_has_rings_of_the_radius_and_outward_normals() {
        let curve = [[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 2.0, 0.0]];
        let mut mesh = Mesh::default();
        tube(&curve, 0.1, 8, &mut mesh);
        // 3 rings of 8, two caps of 1 + 8.
        assert_eq!(mesh.positions.len(), 3 * 8 + 2 * 9);
        assert_eq!(mesh.quads.len(), 2 * 8);
        assert_eq!(mesh.triangles.len(), 2 * 8);
        for i in 0..24 {
            let [x, _, z] = mesh.positions[i];
            assert!(((x * x + z * z).sqrt() - 0.1).abs() < 1e-6);
            let [nx, ny, nz] = mesh.normals[i];
            assert!(ny.abs() < 1e-6 && ((nx * nx + nz * nz).sqrt() - 1.0).abs() < 1e-6);
            assert!(nx * x + nz * z > 0.0);
        }
        let count = mesh.positions.len() as u32;
        assert!(mesh.triangles.iter().flatten().all(|&i| i < count));
        assert!(mesh.quads.iter().flatten().all(|&i| i < count));
    }

    #[test]
    fn a_point_makes_no_tube() {
        let mut mesh = Mesh::default();
        tube(&[[1.0, 1.0, 1.0], [1.0, 1.0, 1.0]], 0.1, 8, &mut mesh);
        assert!(mesh.positions.is_empty());
    }
}
