//! Round trips, hand-written files of each format and malformed inputs.

use std::path::PathBuf;

use super::*;

/// A fresh scratch folder for one test.
fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("oxvdb-mesh-io-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A unit cube with two quads split into triangles: both face kinds, awkward decimals.
fn cube() -> PolygonMesh {
    let points = (0..8)
        .map(|i: u32| {
            Vec3::new(
                (i & 1) as f32 * 0.1,
                ((i >> 1) & 1) as f32 * 1.0e-7 - 3.5,
                ((i >> 2) & 1) as f32 * 12345.678,
            )
        })
        .collect();
    PolygonMesh {
        points,
        triangles: vec![[0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5]],
        quads: vec![[0, 1, 5, 4], [2, 6, 7, 3], [0, 2, 3, 1], [4, 5, 7, 6]],
    }
}

/// Each face as its list of positions: what survives any renumbering of the points.
fn faces(mesh: &PolygonMesh) -> Vec<Vec<Vec3>> {
    let p = |i: &u32| mesh.points[*i as usize];
    mesh.triangles
        .iter()
        .map(|t| t.iter().map(p).collect())
        .chain(mesh.quads.iter().map(|q| q.iter().map(p).collect()))
        .collect()
}

fn write_file(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

#[test]
fn ply_round_trips_in_every_encoding() {
    let dir = scratch("ply-rt");
    let mesh = cube();
    for (encoding, name) in [
        (PlyEncoding::BinaryLittleEndian, "le.ply"),
        (PlyEncoding::BinaryBigEndian, "be.PLY"),
        (PlyEncoding::Ascii, "ascii.ply"),
    ] {
        let path = dir.join(name);
        write_mesh_with(&path, &mesh, encoding).unwrap();
        let head = std::fs::read(&path).unwrap();
        let expected = match encoding {
            PlyEncoding::BinaryLittleEndian => "format binary_little_endian 1.0",
            PlyEncoding::BinaryBigEndian => "format binary_big_endian 1.0",
            PlyEncoding::Ascii => "format ascii 1.0",
        };
        assert!(String::from_utf8_lossy(&head[..60]).contains(expected));
        assert_eq!(read_mesh(&path).unwrap(), mesh, "{name}");
    }
    // The default is binary little endian.
    write_mesh(&dir.join("default.ply"), &mesh).unwrap();
    assert_eq!(
        std::fs::read(dir.join("default.ply")).unwrap(),
        std::fs::read(dir.join("le.ply")).unwrap()
    );
}

#[test]
fn obj_round_trips() {
    let dir = scratch("obj-rt");
    let mesh = cube();
    let path = dir.join("cube.Obj");
    write_mesh(&path, &mesh).unwrap();
    let back = read_mesh(&path).unwrap();
    // tobj numbers points by first use: the same faces, the same positions bit for bit.
    assert_eq!(faces(&back), faces(&mesh));
    assert_eq!(back.points.len(), mesh.points.len());
}

#[test]
fn hand_written_obj_keeps_quads_and_fans_larger_polygons() {
    let dir = scratch("obj-hand");
    let path = write_file(
        &dir,
        "shape.obj",
        "# a triangle, a quad, a pentagon (fan), a line (dropped), a relative index\n\
         mtllib missing.mtl\n\
         o shape\n\
         v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\n\
         vn 0 0 1\nvt 0 0\n\
         f 1 2 3\n\
         f 1/1/1 2/1/1 3/1/1 4/1/1\n\
         f 1 2 3 5 4\n\
         l 1 2\n\
         g other\n\
         f -3 -2 -1\n",
    );
    let mesh = read_mesh(&path).unwrap();
    let back = faces(&mesh);
    let v = |x: f32, y: f32| Vec3::new(x, y, 0.0);
    assert_eq!(mesh.quads.len(), 1);
    assert_eq!(mesh.triangles.len(), 1 + 3 + 1);
    assert_eq!(back[0], vec![v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0)]);
    // The pentagon's fan about its first vertex.
    assert_eq!(back[1], vec![v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0)]);
    assert_eq!(back[2], vec![v(0.0, 0.0), v(1.0, 1.0), v(0.5, 1.5)]);
    assert_eq!(back[3], vec![v(0.0, 0.0), v(0.5, 1.5), v(0.0, 1.0)]);
    // The second group, by relative indices.
    assert_eq!(back[4], vec![v(1.0, 1.0), v(0.0, 1.0), v(0.5, 1.5)]);
    assert_eq!(
        back[5],
        vec![v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)]
    );
}

#[test]
fn hand_written_ply_reads_any_index_type_and_skips_other_elements() {
    let dir = scratch("ply-hand");
    let path = write_file(
        &dir,
        "tet.ply",
        "ply\nformat ascii 1.0\ncomment hand-written\n\
         element vertex 4\nproperty double x\nproperty double y\nproperty double z\n\
         property uchar red\n\
         element face 2\nproperty list uchar int vertex_index\n\
         element edge 1\nproperty int vertex1\nproperty int vertex2\n\
         end_header\n\
         0 0 0 255\n1 0 0 0\n0 1 0 0\n0 0 1.5 0\n\
         3 0 2 1\n4 0 1 3 2\n\
         0 1\n",
    );
    let mesh = read_mesh(&path).unwrap();
    assert_eq!(mesh.points[3], Vec3::new(0.0, 0.0, 1.5));
    assert_eq!(mesh.triangles, vec![[0, 2, 1]]);
    assert_eq!(mesh.quads, vec![[0, 1, 3, 2]]);
}

#[test]
fn ply_points_with_and_without_radii() {
    let dir = scratch("ply-points");
    let header = |props: &str| {
        format!(
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n\
             property float z\n{props}end_header\n"
        )
    };
    let plain = write_file(&dir, "plain.ply", header("") + "1 2 3\n4 5 6\n");
    let points = read_ply_points(&plain).unwrap();
    assert_eq!(
        points.positions,
        vec![Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0)]
    );
    assert_eq!(points.radii, None);
    let pscale = write_file(
        &dir,
        "pscale.ply",
        header("property float pscale\n") + "1 2 3 0.5\n4 5 6 0.25\n",
    );
    assert_eq!(
        read_ply_points(&pscale).unwrap().radii,
        Some(vec![0.5, 0.25])
    );
    let both = write_file(
        &dir,
        "both.ply",
        header("property float pscale\nproperty double radius\n") + "1 2 3 9 0.5\n4 5 6 9 2\n",
    );
    assert_eq!(read_ply_points(&both).unwrap().radii, Some(vec![0.5, 2.0]));
    assert_eq!(points.velocities, None);
    let moving = write_file(
        &dir,
        "moving.ply",
        header("property float vx\nproperty float vy\nproperty double vz\n")
            + "1 2 3 0.5 0 -1\n4 5 6 0 2 0\n",
    );
    assert_eq!(
        read_ply_points(&moving).unwrap().velocities,
        Some(vec![Vec3::new(0.5, 0.0, -1.0), Vec3::new(0.0, 2.0, 0.0)])
    );
    // A binary point file as written for meshes reads back too (its faces skipped).
    let bin = dir.join("mesh.ply");
    write_mesh(&bin, &cube()).unwrap();
    assert_eq!(read_ply_points(&bin).unwrap().positions, cube().points);
    let nan = write_file(&dir, "nan.ply", header("") + "1 nan 3\n4 5 6\n");
    let err = read_ply_points(&nan).unwrap_err().to_string();
    assert!(
        err.contains("point 0") || err.contains("malformed"),
        "{err}"
    );
}

/// A binary STL of `triangles`, written here byte by byte.
fn binary_stl(triangles: &[[[f32; 3]; 3]]) -> Vec<u8> {
    let mut bytes = vec![0u8; 80];
    bytes[..12].copy_from_slice(b"oxvdb binary");
    bytes.extend((triangles.len() as u32).to_le_bytes());
    for t in triangles {
        bytes.extend([0f32; 3].iter().flat_map(|v| v.to_le_bytes()));
        bytes.extend(t.iter().flatten().flat_map(|v| v.to_le_bytes()));
        bytes.extend([0u8; 2]);
    }
    bytes
}

const TETRA: [[[f32; 3]; 3]; 4] = [
    [[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]],
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
    [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]],
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
];

#[test]
fn stl_binary_and_ascii_merge_equal_vertices() {
    let dir = scratch("stl");
    let bin = write_file(&dir, "tet.stl", binary_stl(&TETRA));
    let mesh = read_mesh(&bin).unwrap();
    assert_eq!(mesh.points.len(), 4, "12 corners, 4 distinct positions");
    assert_eq!(mesh.triangles.len(), 4);
    assert!(mesh.quads.is_empty());
    let positions: Vec<Vec<Vec3>> = TETRA
        .iter()
        .map(|t| t.iter().map(|&v| Vec3::from_array(v)).collect())
        .collect();
    assert_eq!(faces(&mesh), positions);

    let mut ascii = String::from("solid tet\n");
    for t in &TETRA {
        ascii += "  facet normal 0 0 0\n    outer loop\n";
        for v in t {
            ascii += &format!("      vertex {} {} {}\n", v[0], v[1], v[2]);
        }
        ascii += "    endloop\n  endfacet\n";
    }
    ascii += "endsolid tet\n";
    let text = write_file(&dir, "tet.STL", ascii);
    assert_eq!(read_mesh(&text).unwrap(), mesh);
}

#[test]
fn errors_are_one_clear_line() {
    let dir = scratch("errors");
    let check = |path: &Path, needle: &str| {
        let err = read_mesh(path).unwrap_err();
        let text = err.to_string();
        assert!(!text.contains('\n'), "{text}");
        assert!(text.contains(needle), "{text:?} lacks {needle:?}");
        assert!(text.starts_with(&path.display().to_string()), "{text}");
        err
    };
    // Missing file, unknown extension.
    let err = check(&dir.join("missing.obj"), "missing.obj");
    assert!(matches!(err, MeshIoError::Io { .. }));
    let err = check(
        &write_file(&dir, "mesh.off", "OFF\n"),
        "expected .obj, .ply or .stl",
    );
    assert!(matches!(err, MeshIoError::UnknownExtension { .. }));
    check(&dir.join("noextension"), "unknown mesh file extension");
    // Garbage.
    check(
        &write_file(&dir, "garbage.ply", "hello\x00\x01 world"),
        "malformed PLY",
    );
    check(&write_file(&dir, "garbage.stl", [7u8; 50]), "malformed STL");
    check(
        &write_file(&dir, "garbage.obj", b"v 1 2\nf 1 2 \xff\n"),
        "malformed OBJ",
    );
    check(
        &write_file(&dir, "badnum.obj", "v 1 x 3\nv 0 0 0\nv 1 1 1\nf 1 2 3\n"),
        "malformed OBJ",
    );
    // Truncated binary files.
    let mut stl = binary_stl(&TETRA);
    stl.truncate(stl.len() - 20);
    check(
        &write_file(&dir, "short.stl", stl),
        "malformed STL file: the file ends early",
    );
    let ply = dir.join("short.ply");
    write_mesh(&ply, &cube()).unwrap();
    let bytes = std::fs::read(&ply).unwrap();
    std::fs::write(&ply, &bytes[..bytes.len() - 7]).unwrap();
    check(
        &ply,
        "malformed PLY file: element 'face': the file ends early (truncated)",
    );
    // The faces take 120 bytes: this cut is inside the vertices.
    std::fs::write(&ply, &bytes[..bytes.len() - 125]).unwrap();
    check(&ply, "element 'vertex': the file ends early");
    let err = check(
        &write_file(&dir, "garbage2.ply", "hello\x00\x01 world"),
        "malformed PLY",
    );
    assert!(!err.to_string().contains('\x00'), "{err}");
    // Indices out of range.
    check(
        &write_file(&dir, "badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
        "out of bounds",
    );
    let ply_head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
                    property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
                    end_header\n0 0 0\n1 0 0\n0 1 0\n";
    check(
        &write_file(&dir, "badindex.ply", format!("{ply_head}3 0 1 3\n")),
        "face 0 refers to vertex 3, but there are 3 vertices",
    );
    check(
        &write_file(&dir, "negative.ply", format!("{ply_head}3 0 -1 2\n")),
        "refers to vertex -1",
    );
    // Files without faces.
    let err = check(
        &write_file(&dir, "points.obj", "v 0 0 0\nv 1 0 0\n"),
        "no faces",
    );
    assert!(matches!(
        err,
        MeshIoError::InvalidMesh {
            error: MeshError::NoFaces,
            ..
        }
    ));
    check(&write_file(&dir, "empty.stl", binary_stl(&[])), "no faces");
    check(
        &write_file(
            &dir,
            "noface.ply",
            ply_head.replace("element face 1", "element face 0"),
        ),
        "no faces",
    );
    check(
        &write_file(
            &dir,
            "noxyz.ply",
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n",
        ),
        "no 'y' property",
    );
}

#[test]
fn writing_refuses_bad_meshes_and_formats() {
    let dir = scratch("write-errors");
    let err = write_mesh(&dir.join("cube.stl"), &cube()).unwrap_err();
    assert!(err.to_string().contains("expected .obj or .ply"), "{err}");
    let err = write_mesh(&dir.join("empty.ply"), &PolygonMesh::default()).unwrap_err();
    assert!(err.to_string().ends_with("the mesh has no faces"), "{err}");
    assert!(!dir.join("empty.ply").exists());
    let err = write_mesh(&dir.join("no/such/folder.obj"), &cube()).unwrap_err();
    assert!(matches!(err, MeshIoError::Io { .. }), "{err}");
}
