//! Tube meshes of the yarns: Wavefront OBJ (one object per row, one material per yarn, with
//! vertex normals; quad walls, triangle caps) with its MTL file, and binary little-endian PLY
//! with a colour per vertex.

use std::io::Write;

use super::{push_decimal, push_integer};
use crate::geometry::{Geometry, Mesh, tube};

/// Vertices around each tube ring.
pub const TUBE_SIDES: usize = 8;

/// Writes the OBJ mesh; `mtl` names the material library written beside it, if any.
pub fn write_obj(
    geometry: &Geometry,
    mtl: Option<&str>,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    writeln!(
        out,
        "# knitc tube mesh of \"{}\": one object per knitting row",
        geometry.name.replace(['\n', '\r'], " ")
    )?;
    if let Some(mtl) = mtl {
        writeln!(out, "mtllib {mtl}")?;
    }
    let mut mesh = Mesh::default();
    let mut line = Vec::with_capacity(1 << 16);
    let mut base = 1u64;
    for row in &geometry.rows {
        mesh.clear();
        tube(&row.curve, row.radius, TUBE_SIDES, &mut mesh);
        if mesh.positions.is_empty() {
            continue;
        }
        line.clear();
        let yarn = geometry.yarns.get(row.yarn as usize);
        let _ = writeln!(line, "o row_{}", row.row + 1);
        if let Some(yarn) = yarn {
            let _ = writeln!(line, "usemtl {}", material_name(yarn.name.as_str()));
        }
        for (tag, list) in [(&b"v "[..], &mesh.positions), (&b"vn "[..], &mesh.normals)] {
            for p in list {
                line.extend_from_slice(tag);
                for (k, c) in p.iter().enumerate() {
                    if k > 0 {
                        line.push(b' ');
                    }
                    push_decimal(&mut line, f64::from(*c), 4);
                }
                line.push(b'\n');
            }
        }
        let faces = mesh.quads.iter().map(|q| &q[..]);
        for face in faces.chain(mesh.triangles.iter().map(|t| &t[..])) {
            line.push(b'f');
            for &i in face {
                let index = base + u64::from(i);
                line.push(b' ');
                push_integer(&mut line, index);
                line.extend_from_slice(b"//");
                push_integer(&mut line, index);
            }
            line.push(b'\n');
        }
        out.write_all(&line)?;
        base += mesh.positions.len() as u64;
    }
    Ok(())
}

/// The material library: one diffuse colour per yarn.
pub fn write_mtl(geometry: &Geometry, out: &mut dyn Write) -> std::io::Result<()> {
    writeln!(
        out,
        "# knitc yarn colours of \"{}\"",
        geometry.name.replace(['\n', '\r'], " ")
    )?;
    for yarn in &geometry.yarns {
        let [r, g, b] = yarn.color.map(|c| f64::from(c) / 255.0);
        writeln!(
            out,
            "newmtl {}\nKa 0 0 0\nKd {r:.4} {g:.4} {b:.4}\nKs 0.05 0.05 0.05\nNs 10\nillum 2\n",
            material_name(&yarn.name)
        )?;
    }
    Ok(())
}

/// Writes every tube as one binary PLY mesh: position, normal and the yarn's colour per vertex.
pub fn write_ply(geometry: &Geometry, out: &mut dyn Write) -> std::io::Result<()> {
    let mut mesh = Mesh::default();
    let mut colors: Vec<[u8; 3]> = Vec::new();
    for row in &geometry.rows {
        let before = mesh.positions.len();
        tube(&row.curve, row.radius, TUBE_SIDES, &mut mesh);
        let color = geometry
            .yarns
            .get(row.yarn as usize)
            .map_or([200; 3], |y| y.color);
        colors.resize(colors.len() + mesh.positions.len() - before, color);
    }
    write!(
        out,
        "ply\nformat binary_little_endian 1.0\ncomment knitc tube mesh of \"{}\"\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face {}\nproperty list uchar uint vertex_indices\nend_header\n",
        geometry.name.replace(['\n', '\r', '"'], " "),
        mesh.positions.len(),
        mesh.quads.len() + mesh.triangles.len()
    )?;
    let mut bytes = Vec::with_capacity(
        mesh.positions.len() * 27 + mesh.quads.len() * 17 + mesh.triangles.len() * 13,
    );
    for ((p, n), c) in mesh.positions.iter().zip(&mesh.normals).zip(&colors) {
        for v in p.iter().chain(n) {
            bytes.extend_from_slice(&v.to_le_bytes());
        }
        bytes.extend_from_slice(c);
    }
    let faces = mesh.quads.iter().map(|q| &q[..]);
    for face in faces.chain(mesh.triangles.iter().map(|t| &t[..])) {
        bytes.push(face.len() as u8);
        for i in face {
            bytes.extend_from_slice(&i.to_le_bytes());
        }
    }
    out.write_all(&bytes)
}

/// A yarn name as an OBJ/MTL material name (no spaces).
fn material_name(name: &str) -> String {
    let clean: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("yarn_{clean}")
}
