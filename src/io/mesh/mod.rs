//! Mesh files: read OBJ, PLY (ascii, binary little and big endian) and STL (ascii and
//! binary) into a [`PolygonMesh`]; write OBJ and PLY. The format is chosen by the file's
//! extension (`.obj`, `.ply`, `.stl`, in any case).
//!
//! Parsing comes from well-kept, pure-Rust crates:
//! - OBJ: [`tobj`](https://crates.io/crates/tobj), the widely used OBJ loader (modelled on
//!   tinyobjloader, maintained, no C); it keeps polygons whole, so triangles and quads stay
//!   as they are and larger polygons are fan-triangulated here. Materials are not read.
//!   OBJ is written here directly: `v x y z` and `f a b c [d]` lines (tobj only reads).
//! - PLY: [`ply-rs-bw`](https://crates.io/crates/ply-rs-bw), the maintained fork of
//!   `ply-rs` (which is unmaintained since 2018): reads and writes ascii, binary little
//!   and binary big endian, with typed access to any vertex and face property. Version 3
//!   (not 4) keeps the crate's minimum Rust version.
//! - STL: [`stl_io`](https://crates.io/crates/stl_io), maintained, reads ascii and binary
//!   STL by content (not by header guesswork alone) and merges vertices of exactly the
//!   same position (bit for bit), so a closed STL becomes a connected mesh.
//!
//! Every failure is a [`MeshIoError`] whose `Display` is one line naming the file.

mod obj;
mod ply;
mod stl;

use std::fmt;
use std::path::{Path, PathBuf};

use glam::Vec3;

use crate::tools::{MeshError, PolygonMesh};

pub use ply::PlyEncoding;

/// Why a mesh file could not be read or written.
#[derive(Debug)]
pub enum MeshIoError {
    /// The file could not be opened, read or written (missing, a directory, no permission).
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The extension names no supported format.
    UnknownExtension {
        /// The file.
        path: PathBuf,
        /// The formats this operation supports, as ".obj, .ply or .stl".
        supported: &'static str,
    },
    /// The content is not a valid file of its format (garbage, truncated, a bad number or
    /// a bad index).
    Malformed {
        /// The file.
        path: PathBuf,
        /// The format: "OBJ", "PLY" or "STL".
        format: &'static str,
        /// What is wrong, on one line.
        what: String,
    },
    /// The file parsed but the mesh cannot be used: no faces, a face index out of range,
    /// a NaN or infinite coordinate ([`PolygonMesh::validate`]).
    InvalidMesh {
        /// The file.
        path: PathBuf,
        /// The mesh's error.
        error: MeshError,
    },
}

impl fmt::Display for MeshIoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshIoError::Io { path, source } => write!(f, "{}: {source}", path.display()),
            MeshIoError::UnknownExtension { path, supported } => write!(
                f,
                "{}: unknown mesh file extension (expected {supported})",
                path.display()
            ),
            MeshIoError::Malformed { path, format, what } => {
                write!(f, "{}: malformed {format} file: {what}", path.display())
            }
            MeshIoError::InvalidMesh { path, error } => write!(f, "{}: {error}", path.display()),
        }
    }
}

impl std::error::Error for MeshIoError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            MeshIoError::Io { source, .. } => Some(source),
            MeshIoError::InvalidMesh { error, .. } => Some(error),
            _ => None,
        }
    }
}

/// The mesh formats, by extension.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Format {
    Obj,
    Ply,
    Stl,
}

impl Format {
    fn of(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "obj" => Some(Format::Obj),
            "ply" => Some(Format::Ply),
            "stl" => Some(Format::Stl),
            _ => None,
        }
    }
}

/// Reads the mesh in `path`, choosing the format by its extension (`.obj`, `.ply` or
/// `.stl`, in any case), and validates it ([`PolygonMesh::validate`]).
///
/// OBJ: every object and group in one mesh; triangles and quads kept, larger polygons
/// fan-triangulated, points and lines ignored. PLY: the `vertex` element's `x`, `y`, `z`
/// and the `face` element's `vertex_indices` (or `vertex_index`) list of any integer
/// type, with the same rule for polygon sizes; other elements and properties are
/// skipped. STL: triangles, vertices of exactly the same position merged.
pub fn read_mesh(path: &Path) -> Result<PolygonMesh, MeshIoError> {
    let mesh = match Format::of(path) {
        Some(Format::Obj) => obj::read(path)?,
        Some(Format::Ply) => ply::read_mesh(path)?,
        Some(Format::Stl) => stl::read(path)?,
        None => {
            return Err(MeshIoError::UnknownExtension {
                path: path.to_owned(),
                supported: ".obj, .ply or .stl",
            });
        }
    };
    mesh.validate().map_err(|error| MeshIoError::InvalidMesh {
        path: path.to_owned(),
        error,
    })?;
    Ok(mesh)
}

/// Writes `mesh` to `path` as OBJ or PLY by the extension; PLY as binary little endian.
/// The mesh is validated first (nothing is written for an invalid one).
pub fn write_mesh(path: &Path, mesh: &PolygonMesh) -> Result<(), MeshIoError> {
    write_mesh_with(path, mesh, PlyEncoding::default())
}

/// [`write_mesh`] with the PLY encoding chosen (ignored for OBJ).
pub fn write_mesh_with(
    path: &Path,
    mesh: &PolygonMesh,
    encoding: PlyEncoding,
) -> Result<(), MeshIoError> {
    let format = Format::of(path)
        .filter(|&f| f != Format::Stl)
        .ok_or_else(|| MeshIoError::UnknownExtension {
            path: path.to_owned(),
            supported: ".obj or .ply",
        })?;
    mesh.validate().map_err(|error| MeshIoError::InvalidMesh {
        path: path.to_owned(),
        error,
    })?;
    let io = |source| MeshIoError::Io {
        path: path.to_owned(),
        source,
    };
    let file = std::fs::File::create(path).map_err(io)?;
    let mut out = std::io::BufWriter::new(file);
    match format {
        Format::Obj => obj::write(&mut out, mesh),
        _ => ply::write(&mut out, mesh, encoding),
    }
    .and_then(|()| std::io::Write::flush(&mut out))
    .map_err(io)
}

/// Points from a PLY file: the `vertex` element's positions and, when it has one, its
/// `radius` (or else `pscale`) property, as particles are stored.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlyPoints {
    /// The vertex positions.
    pub positions: Vec<Vec3>,
    /// Each vertex's `radius` (or `pscale`) when the file has that property.
    pub radii: Option<Vec<f32>>,
    /// Each vertex's velocity when the file has `vx`, `vy` and `vz` properties.
    pub velocities: Option<Vec<Vec3>>,
}

/// Reads the points of a PLY file (any encoding): x, y, z, an optional `radius` or
/// `pscale` vertex property (`radius` wins when both exist) and optional velocities
/// `vx`, `vy`, `vz`. Faces, if any, are skipped.
/// Fails on a missing or malformed file and on a NaN or infinite position.
pub fn read_ply_points(path: &Path) -> Result<PlyPoints, MeshIoError> {
    let points = ply::read_points(path)?;
    if let Some(index) = points.positions.iter().position(|p| !p.is_finite()) {
        return Err(MeshIoError::InvalidMesh {
            path: path.to_owned(),
            error: MeshError::NonFinitePoint { index },
        });
    }
    Ok(points)
}

/// Opens `path` for reading, buffered.
fn open(path: &Path) -> Result<std::io::BufReader<std::fs::File>, MeshIoError> {
    std::fs::File::open(path)
        .map(std::io::BufReader::new)
        .map_err(|source| MeshIoError::Io {
            path: path.to_owned(),
            source,
        })
}

/// Appends a polygon: a triangle or a quad as it is, a larger one as a fan of triangles
/// about its first vertex; fewer than three vertices (points, lines) are dropped.
fn push_polygon(mesh: &mut PolygonMesh, polygon: &[u32]) {
    match *polygon {
        [a, b, c] => mesh.triangles.push([a, b, c]),
        [a, b, c, d] => mesh.quads.push([a, b, c, d]),
        [a, ref rest @ ..] if rest.len() >= 4 => mesh
            .triangles
            .extend(rest.windows(2).map(|w| [a, w[0], w[1]])),
        _ => {}
    }
}

/// A parser's I/O error on one short line: "the file ends early" for an unexpected end,
/// else the message's first line (parsers append the offending text and their internal
/// error on further lines), control characters replaced, at most 160 characters.
fn describe(e: &std::io::Error) -> String {
    let text = e.to_string();
    if e.kind() == std::io::ErrorKind::UnexpectedEof || text.contains("UnexpectedEof") {
        return "the file ends early (truncated)".into();
    }
    let first = text.lines().next().unwrap_or_default().trim();
    let mut line: String = first
        .chars()
        .map(|c| if c.is_control() { '?' } else { c })
        .take(160)
        .collect();
    if first.chars().count() > 160 {
        line.push_str("...");
    }
    line
}

#[cfg(test)]
mod tests;
