use glam::Vec3;

use super::*;
use crate::math::Coord;

/// A latitude-longitude sphere of quads (triangles at the poles).
fn sphere(radius: f32, rings: u32, segments: u32) -> PolygonMesh {
    let mut points = vec![Vec3::new(0.0, 0.0, radius)];
    for r in 1..rings {
        let theta = std::f32::consts::PI * r as f32 / rings as f32;
        for s in 0..segments {
            let phi = 2.0 * std::f32::consts::PI * s as f32 / segments as f32;
            points.push(
                radius
                    * Vec3::new(
                        theta.sin() * phi.cos(),
                        theta.sin() * phi.sin(),
                        theta.cos(),
                    ),
            );
        }
    }
    points.push(Vec3::new(0.0, 0.0, -radius));
    let south = points.len() as u32 - 1;
    let at = |r: u32, s: u32| 1 + (r - 1) * segments + s % segments;
    let mut triangles = Vec::new();
    let mut quads = Vec::new();
    for s in 0..segments {
        triangles.push([0, at(1, s), at(1, s + 1)]);
        triangles.push([south, at(rings - 1, s + 1), at(rings - 1, s)]);
        for r in 1..rings - 1 {
            quads.push([at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)]);
        }
    }
    PolygonMesh {
        points,
        triangles,
        quads,
    }
}

fn convert(mesh: &PolygonMesh, dx: f64, options: &MeshToVolumeOptions) -> MeshVolume<f32> {
    mesh_to_volume(mesh, &Transform::from_voxel_size(dx).unwrap(), options).unwrap()
}

fn values(grid: &Grid<f32>) -> Vec<(Coord, u32)> {
    let mut v: Vec<(Coord, u32)> = grid
        .tree
        .iter_value_on()
        .map(|item| (item.coord, item.value.to_bits()))
        .collect();
    v.sort_unstable_by_key(|(c, _)| c.to_array());
    v
}

#[test]
fn a_sphere_becomes_its_signed_distance() {
    let mesh = sphere(1.0, 48, 96);
    let dx = 0.05;
    let ls = convert(&mesh, dx, &MeshToVolumeOptions::default()).grid;
    assert_eq!(ls.metadata.get_str("class"), Some("level set"));
    assert_eq!(ls.tree.background(), 0.15f32);
    let mut n = 0;
    for item in ls.tree.iter_value_on() {
        let r = (item.coord.to_dvec3() * dx).length();
        // The polygons lie within 0.2% of the radius inside the sphere.
        assert!(
            (item.value as f64 - (r - 1.0)).abs() < 0.2 * dx,
            "{item:?} at r {r}"
        );
        assert!(item.value.abs() < 0.15 + 1e-6);
        n += 1;
    }
    assert!(n > 10_000);
    assert!(ls.tree.get_value(Coord::ZERO) < 0.0);
    assert!(ls.tree.get_value(Coord::new(30, 0, 0)) > 0.0);
}

#[test]
fn orientation_and_thread_count_do_not_matter() {
    let mesh = sphere(1.0, 24, 48);
    let options = MeshToVolumeOptions::default();
    let base = values(&convert(&mesh, 0.07, &options).grid);
    let mut flipped = mesh.clone();
    for t in &mut flipped.triangles {
        t.swap(1, 2);
    }
    for q in &mut flipped.quads {
        q.swap(1, 3);
    }
    assert_eq!(values(&convert(&flipped, 0.07, &options).grid), base);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let v = pool.install(|| values(&convert(&mesh, 0.07, &options).grid));
        assert_eq!(v, base, "{threads} threads");
    }
}

#[test]
fn unsigned_fields_and_index_grids() {
    let mesh = sphere(1.0, 24, 48);
    let options = MeshToVolumeOptions {
        unsigned_distance: true,
        index_grid: true,
        ..Default::default()
    };
    let out = convert(&mesh, 0.07, &options);
    assert_eq!(out.grid.metadata.get_str("class"), Some("unknown"));
    assert!(out.grid.tree.iter_value_on().all(|v| v.value >= 0.0));
    assert!(out.grid.tree.get_value(Coord::ZERO) > 0.0);
    let index = out.index_grid.expect("asked for");
    let count = mesh.primitive_count() as i32;
    assert!(index.tree.active_voxel_count() >= out.grid.tree.active_voxel_count());
    assert!(
        index
            .tree
            .iter_value_on()
            .all(|v| (0..count).contains(&v.value))
    );
}

#[test]
fn a_full_interior_reaches_the_centre() {
    let mesh = sphere(1.0, 24, 48);
    let options = MeshToVolumeOptions {
        interior_width: f32::INFINITY,
        ..Default::default()
    };
    let ls = convert(&mesh, 0.1, &options).grid;
    let (v, on) = ls.tree.probe_value(Coord::ZERO);
    assert!(on && (v + 1.0).abs() < 0.02, "{v}");
}

#[test]
fn the_winding_number_signs_a_mesh_with_a_hole() {
    let mut mesh = sphere(1.0, 24, 48);
    mesh.quads.remove(100);
    let dx = 0.05;
    let xform = Transform::from_voxel_size(dx).unwrap();
    let wrong = |ls: &Grid<f32>| {
        ls.tree
            .iter_value_on()
            .filter(|v| {
                let r = (v.coord.to_dvec3() * dx).length();
                (r - 1.0).abs() > dx && (v.value < 0.0) != (r < 1.0)
            })
            .count()
    };
    let sweep = MeshToVolumeOptions::default();
    let swept = mesh_to_volume::<f32>(&mesh, &xform, &sweep).unwrap().grid;
    assert!(wrong(&swept) > 1000, "the sweep leaks through the hole");
    let winding = MeshToVolumeOptions {
        sign: SignMode::Winding,
        ..sweep
    };
    let signed = mesh_to_volume::<f32>(&mesh, &xform, &winding).unwrap().grid;
    assert_eq!(wrong(&signed), 0);
    assert!(signed.tree.get_value(Coord::ZERO) < 0.0);
}

#[test]
fn on_a_closed_mesh_the_winding_number_agrees_with_the_sweep_either_way_round() {
    let mesh = sphere(1.0, 16, 32);
    let winding = MeshToVolumeOptions {
        sign: SignMode::Winding,
        ..Default::default()
    };
    let swept = convert(&mesh, 0.1, &MeshToVolumeOptions::default()).grid;
    // Each face turned round on the same diagonal: (a, d, c, b), (a, c, b).
    let mut flipped = mesh.clone();
    for q in &mut flipped.quads {
        q.swap(1, 3);
    }
    for t in &mut flipped.triangles {
        t.swap(1, 2);
    }
    for m in [&mesh, &flipped] {
        let signed = convert(m, 0.1, &winding).grid;
        assert!(signed.tree == swept.tree, "the two signs differ");
    }
}

#[test]
fn bad_input_is_named() {
    let mesh = sphere(1.0, 8, 8);
    let xform = Transform::from_voxel_size(0.1).unwrap();
    let run = |mesh: &PolygonMesh, options: &MeshToVolumeOptions| {
        mesh_to_volume::<f32>(mesh, &xform, options).map(|_| ())
    };
    let ok = MeshToVolumeOptions::default();
    assert_eq!(
        run(&PolygonMesh::default(), &ok),
        Err(MeshToVolumeError::Mesh(MeshError::NoFaces))
    );
    let bad = MeshToVolumeOptions {
        exterior_width: 0.0,
        ..ok
    };
    assert!(matches!(
        run(&mesh, &bad),
        Err(MeshToVolumeError::BandWidth { .. })
    ));
    let stretched = Transform::from_scale_translation(DVec3::new(1.0, 2.0, 1.0), DVec3::ZERO);
    if let Ok(stretched) = stretched {
        assert_eq!(
            mesh_to_volume::<f32>(&mesh, &stretched, &ok).map(|_| ()),
            Err(MeshToVolumeError::NonUniformVoxels)
        );
    }
}
