//! Wavefront OBJ: read by `tobj`, written here.

use std::io::{self, Write};
use std::path::Path;

use super::{MeshIoError, open, push_polygon};
use crate::tools::PolygonMesh;

/// Every object and group of the OBJ file at `path` in one mesh, not validated. tobj
/// numbers each object's points in the order its faces first use them, so points that no
/// face uses are dropped and a point shared by two objects is repeated.
pub(super) fn read(path: &Path) -> Result<PolygonMesh, MeshIoError> {
    // tobj's optional features (merging, reordering) add fields: keep the update.
    #[allow(clippy::needless_update)]
    let options = tobj::LoadOptions {
        single_index: false,
        triangulate: false,
        ignore_points: true,
        ignore_lines: true,
        ..tobj::LoadOptions::default()
    };
    // Materials are of no use here: never open the .mtl files the OBJ names.
    let (models, _materials) = tobj::load_obj_buf(&mut open(path)?, &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| MeshIoError::Malformed {
        path: path.to_owned(),
        format: "OBJ",
        what: e.to_string(),
    })?;
    let mut mesh = PolygonMesh::default();
    for model in &models {
        let m = &model.mesh;
        let base = mesh.points.len() as u32;
        mesh.points.extend(
            m.positions
                .chunks_exact(3)
                .map(|p| glam::Vec3::new(p[0], p[1], p[2])),
        );
        let indices: Vec<u32> = m.indices.iter().map(|&i| base + i).collect();
        if m.face_arities.is_empty() {
            indices
                .chunks_exact(3)
                .for_each(|t| push_polygon(&mut mesh, t));
        } else {
            let mut start = 0;
            for &arity in &m.face_arities {
                let end = start + arity as usize;
                push_polygon(&mut mesh, &indices[start..end]);
                start = end;
            }
        }
    }
    Ok(mesh)
}

/// Writes `mesh` as OBJ: `v` lines (shortest round-trip decimals), then one `f` line per
/// triangle and per quad (1-based indices).
pub(super) fn write(out: &mut impl Write, mesh: &PolygonMesh) -> io::Result<()> {
    writeln!(out, "# oxvdb")?;
    for p in &mesh.points {
        writeln!(out, "v {} {} {}", p.x, p.y, p.z)?;
    }
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| u64::from(i) + 1);
        writeln!(out, "f {a} {b} {c}")?;
    }
    for q in &mesh.quads {
        let [a, b, c, d] = q.map(|i| u64::from(i) + 1);
        writeln!(out, "f {a} {b} {c} {d}")?;
    }
    Ok(())
}
