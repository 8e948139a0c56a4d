//! Polygon meshes in world space: the input of mesh-to-volume and the output of
//! volume-to-mesh.

use std::fmt;

use glam::Vec3;

/// A polygon mesh: points and triangle and quad faces indexing them.
///
/// A quad `[a, b, c, d]` stands for the triangles `(a, b, c)` and `(a, c, d)`, split
/// along `a`-`c` as in OpenVDB (which writes the second `(a, d, c)`: the same triangle,
/// which a distance does not orient; the winding number keeps the quad's orientation).
/// Primitive `i` is triangle `i` for `i < triangles.len()`, then the quads in
/// order: OpenVDB's polygon index numbers them the same way.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PolygonMesh {
    /// Vertex positions in world space.
    pub points: Vec<Vec3>,
    /// Triangles as three point indices.
    pub triangles: Vec<[u32; 3]>,
    /// Quads as four point indices.
    pub quads: Vec<[u32; 4]>,
}

/// Why a mesh cannot be used.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshError {
    /// The mesh has no triangles and no quads.
    NoFaces,
    /// A face refers to a point that does not exist.
    IndexOutOfRange {
        /// The primitive index (triangles first, then quads).
        primitive: usize,
        /// The offending point index.
        index: u32,
        /// The number of points.
        points: usize,
    },
    /// A point has a NaN or infinite coordinate.
    NonFinitePoint {
        /// The point's index.
        index: usize,
    },
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshError::NoFaces => write!(f, "the mesh has no faces"),
            MeshError::IndexOutOfRange {
                primitive,
                index,
                points,
            } => write!(
                f,
                "face {primitive} refers to point {index}, but the mesh has {points} points"
            ),
            MeshError::NonFinitePoint { index } => {
                write!(f, "point {index} has a NaN or infinite coordinate")
            }
        }
    }
}

impl std::error::Error for MeshError {}

impl PolygonMesh {
    /// The number of primitives: triangles plus quads.
    pub fn primitive_count(&self) -> usize {
        self.triangles.len() + self.quads.len()
    }

    /// Checks that the mesh has faces, that every index is in range and every point finite.
    pub fn validate(&self) -> Result<(), MeshError> {
        if self.primitive_count() == 0 {
            return Err(MeshError::NoFaces);
        }
        if let Some(index) = self.points.iter().position(|p| !p.is_finite()) {
            return Err(MeshError::NonFinitePoint { index });
        }
        let points = self.points.len();
        let faces = self
            .triangles
            .iter()
            .map(|t| t.as_slice())
            .chain(self.quads.iter().map(|q| q.as_slice()));
        for (primitive, face) in faces.enumerate() {
            if let Some(&index) = face.iter().find(|&&i| i as usize >= points) {
                return Err(MeshError::IndexOutOfRange {
                    primitive,
                    index,
                    points,
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetra() -> PolygonMesh {
        PolygonMesh {
            points: vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z],
            triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2]],
            quads: vec![[1, 2, 3, 3]],
        }
    }

    #[test]
    fn a_valid_mesh_passes() {
        assert_eq!(tetra().validate(), Ok(()));
        assert_eq!(tetra().primitive_count(), 4);
    }

    #[test]
    fn bad_meshes_are_named() {
        assert_eq!(PolygonMesh::default().validate(), Err(MeshError::NoFaces));
        let mut m = tetra();
        m.quads[0][2] = 4;
        assert_eq!(
            m.validate(),
            Err(MeshError::IndexOutOfRange {
                primitive: 3,
                index: 4,
                points: 4
            })
        );
        let mut m = tetra();
        m.points[2].y = f32::NAN;
        assert_eq!(m.validate(), Err(MeshError::NonFinitePoint { index: 2 }));
        assert!(m.validate().unwrap_err().to_string().contains("point 2"));
    }
}
