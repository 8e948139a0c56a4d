//! PLY (Stanford polygon files): read and written by `ply-rs-bw`.

use std::io::{self, BufRead, Write};
use std::path::Path;

use glam::Vec3;
use ply_rs_bw::parser::Parser;
use ply_rs_bw::ply::{
    Addable, ElementDef, Encoding, Header, Property, PropertyAccess, PropertyDef, PropertyType,
    ScalarType,
};
use ply_rs_bw::writer::Writer;

use super::{MeshIoError, PlyPoints, describe, open, push_polygon};
use crate::tools::PolygonMesh;

/// How a PLY file is written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PlyEncoding {
    /// `binary_little_endian 1.0`: compact and fast, what most tools write.
    #[default]
    BinaryLittleEndian,
    /// `binary_big_endian 1.0`.
    BinaryBigEndian,
    /// `ascii 1.0`: readable, positions in shortest round-trip decimals.
    Ascii,
}

/// The names a face's index list goes by (the first is the standard one).
const FACE_LISTS: [&str; 2] = ["vertex_indices", "vertex_index"];

/// A scalar property as `f64`; `None` for a list.
fn scalar(p: &Property) -> Option<f64> {
    Some(match *p {
        Property::Char(v) => v.into(),
        Property::UChar(v) => v.into(),
        Property::Short(v) => v.into(),
        Property::UShort(v) => v.into(),
        Property::Int(v) => v.into(),
        Property::UInt(v) => v.into(),
        Property::Float(v) => v.into(),
        Property::Double(v) => v,
        _ => return None,
    })
}

/// A vertex as read: position, radius, pscale and velocity (of any scalar type).
struct VertexIn {
    position: [f32; 3],
    radius: Option<f32>,
    pscale: Option<f32>,
    /// vx, vy, vz, each where present.
    velocity: [Option<f32>; 3],
}

impl PropertyAccess for VertexIn {
    fn new() -> Self {
        VertexIn {
            position: [0.0; 3],
            radius: None,
            pscale: None,
            velocity: [None; 3],
        }
    }

    fn set_property(&mut self, name: &str, property: Property) {
        let Some(v) = scalar(&property) else { return };
        match name {
            "x" => self.position[0] = v as f32,
            "y" => self.position[1] = v as f32,
            "z" => self.position[2] = v as f32,
            "radius" => self.radius = Some(v as f32),
            "pscale" => self.pscale = Some(v as f32),
            "vx" => self.velocity[0] = Some(v as f32),
            "vy" => self.velocity[1] = Some(v as f32),
            "vz" => self.velocity[2] = Some(v as f32),
            _ => {}
        }
    }
}

/// A face as read: its indices, or the first negative one.
struct FaceIn {
    indices: Vec<u32>,
    negative: Option<i32>,
}

impl FaceIn {
    fn set_signed(&mut self, list: impl IntoIterator<Item = i32>) {
        for i in list {
            match u32::try_from(i) {
                Ok(i) => self.indices.push(i),
                Err(_) => self.negative = self.negative.or(Some(i)),
            }
        }
    }
}

impl PropertyAccess for FaceIn {
    fn new() -> Self {
        FaceIn {
            indices: Vec::new(),
            negative: None,
        }
    }

    fn set_property(&mut self, name: &str, property: Property) {
        if !FACE_LISTS.contains(&name) {
            return;
        }
        match property {
            Property::ListUChar(v) => self.indices = v.into_iter().map(u32::from).collect(),
            Property::ListUShort(v) => self.indices = v.into_iter().map(u32::from).collect(),
            Property::ListUInt(v) => self.indices = v,
            Property::ListChar(v) => self.set_signed(v.into_iter().map(i32::from)),
            Property::ListShort(v) => self.set_signed(v.into_iter().map(i32::from)),
            Property::ListInt(v) => self.set_signed(v),
            _ => {}
        }
    }
}

/// An element this reader does not use, read past and dropped.
struct Skip;

impl PropertyAccess for Skip {
    fn new() -> Self {
        Skip
    }
}

/// What a PLY file holds for a mesh or a point set.
struct Contents {
    vertices: Vec<VertexIn>,
    faces: Vec<FaceIn>,
}

/// Reads the header and every element of the PLY file at `path`, keeping the vertices
/// and, if `faces`, the faces.
fn read_contents(path: &Path, faces: bool) -> Result<Contents, MeshIoError> {
    let malformed = |what: String| MeshIoError::Malformed {
        path: path.to_owned(),
        format: "PLY",
        what,
    };
    let mut reader = open(path)?;
    let header = Parser::<Skip>::new()
        .read_header(&mut reader)
        .map_err(|e| malformed(format!("bad header: {}", describe(&e))))?;
    check_header(&header, faces).map_err(malformed)?;
    let mut contents = Contents {
        vertices: Vec::new(),
        faces: Vec::new(),
    };
    for (name, element) in &header.elements {
        let context = |e: io::Error| malformed(format!("element '{name}': {}", describe(&e)));
        match name.as_str() {
            "vertex" => {
                contents.vertices = read_element(&mut reader, element, &header).map_err(context)?
            }
            "face" if faces => {
                contents.faces = read_element(&mut reader, element, &header).map_err(context)?
            }
            _ => {
                read_element::<Skip>(&mut reader, element, &header).map_err(context)?;
            }
        }
    }
    Ok(contents)
}

fn read_element<E: PropertyAccess>(
    reader: &mut impl BufRead,
    element: &ElementDef,
    header: &Header,
) -> io::Result<Vec<E>> {
    Parser::<E>::new().read_payload_for_element(reader, element, header)
}

/// Checks that the header has a vertex element with x, y and z, and (if `faces`) that a
/// face element, if any, has an index list.
fn check_header(header: &Header, faces: bool) -> Result<(), String> {
    let vertex = header.elements.get("vertex").ok_or("no 'vertex' element")?;
    for axis in ["x", "y", "z"] {
        match vertex.properties.get(axis).map(|p| &p.data_type) {
            Some(PropertyType::Scalar(_)) => {}
            Some(PropertyType::List(..)) => {
                return Err(format!("vertex property '{axis}' is a list"));
            }
            None => return Err(format!("the vertex element has no '{axis}' property")),
        }
    }
    if let Some(face) = header.elements.get("face").filter(|_| faces) {
        match FACE_LISTS.iter().find_map(|n| face.properties.get(*n)) {
            Some(p) if matches!(p.data_type, PropertyType::List(..)) => {}
            _ => return Err("the face element has no 'vertex_indices' list".into()),
        }
    }
    Ok(())
}

/// The mesh of the PLY file at `path`, not validated (indices are checked here, to name
/// the file's face).
pub(super) fn read_mesh(path: &Path) -> Result<PolygonMesh, MeshIoError> {
    let contents = read_contents(path, true)?;
    let points = contents.vertices.len();
    let mut mesh = PolygonMesh {
        points: contents
            .vertices
            .iter()
            .map(|v| Vec3::from_array(v.position))
            .collect(),
        ..PolygonMesh::default()
    };
    for (k, face) in contents.faces.iter().enumerate() {
        let bad = face.negative.map(i64::from).or_else(|| {
            face.indices
                .iter()
                .find(|&&i| i as usize >= points)
                .map(|&i| i.into())
        });
        if let Some(index) = bad {
            return Err(MeshIoError::Malformed {
                path: path.to_owned(),
                format: "PLY",
                what: format!("face {k} refers to vertex {index}, but there are {points} vertices"),
            });
        }
        push_polygon(&mut mesh, &face.indices);
    }
    Ok(mesh)
}

/// The vertices of the PLY file at `path`, with radii from `radius` or else `pscale`,
/// and velocities from `vx`, `vy`, `vz` when the vertices have all three.
pub(super) fn read_points(path: &Path) -> Result<PlyPoints, MeshIoError> {
    let vertices = read_contents(path, false)?.vertices;
    let radius = vertices
        .first()
        .map(|v| (v.radius.is_some(), v.pscale.is_some()));
    let radii = match radius {
        Some((true, _)) => Some(vertices.iter().map(|v| v.radius.unwrap_or(0.0)).collect()),
        Some((false, true)) => Some(vertices.iter().map(|v| v.pscale.unwrap_or(0.0)).collect()),
        _ => None,
    };
    let moving = vertices
        .first()
        .is_some_and(|v| v.velocity.iter().all(Option::is_some));
    let velocities = moving.then(|| {
        vertices
            .iter()
            .map(|v| Vec3::from_array(v.velocity.map(|c| c.unwrap_or(0.0))))
            .collect()
    });
    Ok(PlyPoints {
        positions: vertices
            .iter()
            .map(|v| Vec3::from_array(v.position))
            .collect(),
        radii,
        velocities,
    })
}

/// A vertex as written: x, y, z as floats.
struct VertexOut([f32; 3]);

impl PropertyAccess for VertexOut {
    fn new() -> Self {
        VertexOut([0.0; 3])
    }

    fn get_float(&self, name: &str) -> Option<f32> {
        match name {
            "x" => Some(self.0[0]),
            "y" => Some(self.0[1]),
            "z" => Some(self.0[2]),
            _ => None,
        }
    }
}

/// A face as written: three or four indices.
struct FaceOut {
    indices: [u32; 4],
    len: usize,
}

impl PropertyAccess for FaceOut {
    fn new() -> Self {
        FaceOut {
            indices: [0; 4],
            len: 0,
        }
    }

    fn get_list_uint(&self, name: &str) -> Option<&[u32]> {
        (name == FACE_LISTS[0]).then_some(&self.indices[..self.len])
    }
}

/// Writes `mesh` as PLY: a `vertex` element of float x, y, z and a `face` element of
/// `vertex_indices` (uchar count, uint indices), triangles then quads.
pub(super) fn write(
    out: &mut impl Write,
    mesh: &PolygonMesh,
    encoding: PlyEncoding,
) -> io::Result<()> {
    let mut header = Header::new();
    header.encoding = match encoding {
        PlyEncoding::BinaryLittleEndian => Encoding::BinaryLittleEndian,
        PlyEncoding::BinaryBigEndian => Encoding::BinaryBigEndian,
        PlyEncoding::Ascii => Encoding::Ascii,
    };
    header.comments.push("oxvdb".into());
    let mut vertex = ElementDef::new("vertex".into());
    for axis in ["x", "y", "z"] {
        vertex.properties.add(PropertyDef::new(
            axis.into(),
            PropertyType::Scalar(ScalarType::Float),
        ));
    }
    vertex.count = mesh.points.len();
    let mut face = ElementDef::new("face".into());
    face.properties.add(PropertyDef::new(
        FACE_LISTS[0].into(),
        PropertyType::List(ScalarType::UChar, ScalarType::UInt),
    ));
    face.count = mesh.primitive_count();
    header.elements.add(vertex.clone());
    header.elements.add(face.clone());

    let vertices: Vec<VertexOut> = mesh
        .points
        .iter()
        .map(|p| VertexOut(p.to_array()))
        .collect();
    let faces: Vec<FaceOut> = mesh
        .triangles
        .iter()
        .map(|&[a, b, c]| FaceOut {
            indices: [a, b, c, 0],
            len: 3,
        })
        .chain(
            mesh.quads
                .iter()
                .map(|&indices| FaceOut { indices, len: 4 }),
        )
        .collect();
    let vertex_writer = Writer::<VertexOut>::new();
    vertex_writer.write_header(out, &header)?;
    vertex_writer.write_payload_of_element(out, &vertices, &vertex, &header)?;
    Writer::<FaceOut>::new().write_payload_of_element(out, &faces, &face, &header)?;
    Ok(())
}
