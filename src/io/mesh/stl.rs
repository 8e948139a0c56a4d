//! STL (stereolithography), ascii or binary: read by `stl_io`.

use std::path::Path;

use super::{MeshIoError, describe, open};
use crate::tools::PolygonMesh;

/// The triangles of the STL file at `path` (ascii or binary, told apart by content), not
/// validated. `stl_io` merges vertices whose positions are bit-for-bit equal, so facets
/// that share corners share points; the facet normals are not used.
pub(super) fn read(path: &Path) -> Result<PolygonMesh, MeshIoError> {
    let malformed = |what: String| MeshIoError::Malformed {
        path: path.to_owned(),
        format: "STL",
        what,
    };
    let mesh = stl_io::read_stl(&mut open(path)?).map_err(|e| malformed(describe(&e)))?;
    if u32::try_from(mesh.vertices.len()).is_err() {
        return Err(malformed(format!(
            "{} vertices, more than 2^32",
            mesh.vertices.len()
        )));
    }
    Ok(PolygonMesh {
        points: mesh
            .vertices
            .iter()
            .map(|v| glam::Vec3::from_array(v.0))
            .collect(),
        // In range of u32: checked above.
        triangles: mesh
            .faces
            .iter()
            .map(|f| f.vertices.map(|i| i as u32))
            .collect(),
        quads: Vec::new(),
    })
}
