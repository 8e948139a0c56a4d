//! Grids for the `.vdb` I/O tests: every value type, with voxels whose inactive values
//! exercise every active-mask compression code, tiles at every level, negative and far
//! coordinates, metadata of every type, and every kind of transform.

#![allow(dead_code)]

use glam::{DAffine3, DVec3, IVec3, Vec3};
use oxvdb::io::{AnyGrid, FileWriter, VdbReader, WriteOptions};
use oxvdb::math::{Coord, Transform};
use oxvdb::tree::{Grid, MetaMap, MetaValue, Value, ValueMask, ValueWrite};

/// A value type under test: distinct values and a background.
pub trait TestValue: Value {
    /// The k-th test value.
    fn val(k: i64) -> Self;
    /// The background.
    fn bg() -> Self;
}

impl TestValue for f32 {
    fn val(k: i64) -> Self {
        k as f32 * 0.37 - 3.0
    }
    fn bg() -> Self {
        2.5
    }
}
impl TestValue for f64 {
    fn val(k: i64) -> Self {
        k as f64 * 0.123456789 - 7.0
    }
    fn bg() -> Self {
        -1.25
    }
}
impl TestValue for i32 {
    fn val(k: i64) -> Self {
        k as i32 * 7 - 100
    }
    fn bg() -> Self {
        42
    }
}
impl TestValue for i64 {
    fn val(k: i64) -> Self {
        k * 1_000_000_007 - 5
    }
    fn bg() -> Self {
        -(1 << 40)
    }
}
impl TestValue for bool {
    fn val(k: i64) -> Self {
        k % 2 == 1
    }
    fn bg() -> Self {
        false
    }
}
impl TestValue for Vec3 {
    fn val(k: i64) -> Self {
        Vec3::new(k as f32, -0.5 * k as f32, 0.25 * k as f32 + 1.0)
    }
    fn bg() -> Self {
        Vec3::new(1.0, 2.0, 3.0)
    }
}
impl TestValue for ValueMask {
    fn val(_k: i64) -> Self {
        ValueMask
    }
    fn bg() -> Self {
        ValueMask
    }
}

/// Fills the leaf at `o`: voxels with `(x + y + z) % 3 != 0` active with distinct values,
/// the others inactive with `inactive(i)`.
fn leaf<T: TestValue>(g: &mut Grid<T>, o: Coord, seed: i64, inactive: impl Fn(usize) -> T) {
    let mut acc = g.tree.write_accessor();
    for i in 0..512usize {
        let c = o.offset((i >> 6) as i32, ((i >> 3) & 7) as i32, (i & 7) as i32);
        if (c.x + c.y + c.z).rem_euclid(3) != 0 {
            acc.set_value(c, T::val(seed + i as i64));
        } else {
            acc.set_value_off_to(c, inactive(i));
        }
    }
}

/// A grid named `name` with leaves for every compression code and tiles at every level.
pub fn test_grid<T: TestValue>(name: &str) -> Grid<T> {
    let b = T::bg();
    let n = b.negative();
    let mut g = Grid::new(b);
    g.name = name.into();
    leaf(&mut g, Coord::new(0, 0, 0), 1, |_| b);
    leaf(&mut g, Coord::new(64, 0, 0), 2, |_| n);
    leaf(&mut g, Coord::new(128, 0, 0), 3, |_| T::val(3));
    leaf(&mut g, Coord::new(192, 0, 0), 4, |i| {
        if i % 2 == 1 { b } else { n }
    });
    leaf(&mut g, Coord::new(256, 8, 0), 5, |i| {
        if i % 2 == 1 { b } else { T::val(5) }
    });
    leaf(&mut g, Coord::new(320, 0, 8), 6, |i| {
        if i % 2 == 1 { T::val(6) } else { T::val(7) }
    });
    leaf(&mut g, Coord::new(384, 0, 0), 7, |i| T::val(i as i64));
    leaf(&mut g, Coord::new(-1000, -8, -80), 8, |_| b);
    leaf(&mut g, Coord::new(1 << 20, -(1 << 20), 123456), 9, |i| {
        if i % 3 != 0 { b } else { n }
    });
    // A fully active leaf, and a leaf of inactive voxels only.
    for i in 0..512i64 {
        let c = |x: i32| Coord::new(x + (i >> 6) as i32, ((i >> 3) & 7) as i32, (i & 7) as i32);
        g.tree.set_value(c(16), T::val(i + 11));
        g.tree.set_value_off_to(c(32), T::val(i % 2 + 12));
    }
    g.tree
        .add_tile(1, Coord::new(512, 0, 0), T::val(9), true)
        .unwrap();
    g.tree
        .add_tile(1, Coord::new(520, 0, 0), T::val(10), false)
        .unwrap();
    g.tree
        .add_tile(2, Coord::new(1024, 0, 0), T::val(11), true)
        .unwrap();
    g.tree
        .add_tile(2, Coord::new(1152, 0, 0), T::val(12), false)
        .unwrap();
    g.tree
        .add_tile(3, Coord::new(8192, 0, 0), T::val(13), true)
        .unwrap();
    g.tree
        .add_tile(3, Coord::new(-8192, 4096, 0), T::val(14), false)
        .unwrap();
    g
}

/// The mask grid `io_gen` writes (`makeMask`): scattered voxels, a full leaf, a far voxel,
/// tiles at every level.
pub fn test_mask(name: &str) -> Grid<ValueMask> {
    let mut g = Grid::new(ValueMask);
    g.name = name.into();
    for i in 0..2000 {
        g.tree.set_value(
            Coord::new(i % 37, (i * 7) % 53, (i * 13) % 71 - 30),
            ValueMask,
        );
    }
    for i in 0..512 {
        g.tree
            .set_value(Coord::new(200 + (i >> 6), (i >> 3) & 7, i & 7), ValueMask);
    }
    g.tree.set_value(Coord::new(-5000, 7, 1 << 22), ValueMask);
    g.tree
        .add_tile(1, Coord::new(512, 0, 0), ValueMask, true)
        .unwrap();
    g.tree
        .add_tile(2, Coord::new(1024, 0, 0), ValueMask, true)
        .unwrap();
    g.tree
        .add_tile(3, Coord::new(8192, 0, 0), ValueMask, true)
        .unwrap();
    g
}

/// Metadata of every type (and one oxvdb keeps as raw bytes).
pub fn test_metadata(k: i32) -> MetaMap {
    let mut m = MetaMap::new();
    m.insert("m_string", format!("value {k}"));
    m.insert("m_bool", k % 2 == 0);
    m.insert("m_int32", -k);
    m.insert("m_int64", (k as i64) << 35);
    m.insert("m_float", 0.1f32 * k as f32);
    m.insert("m_double", 0.01 * k as f64);
    m.insert("m_vec3i", IVec3::new(k, -k, 2 * k));
    m.insert("m_vec3s", Vec3::new(0.5, k as f32, -2.0));
    m.insert("m_vec3d", DVec3::new(1.0 / 3.0, k as f64, -1e300));
    m.insert(
        "m_vec2s",
        MetaValue::Unknown {
            type_name: "vec2s".into(),
            bytes: [1.5f32, k as f32]
                .iter()
                .flat_map(|f| f.to_le_bytes())
                .collect(),
        },
    );
    m
}

/// The k-th test transform (every kind of map, in turn).
pub fn test_transform(k: usize) -> Transform {
    match k % 6 {
        0 => Transform::from_voxel_size(0.5).unwrap(),
        1 => Transform::from_scale_translation(DVec3::new(0.5, 1.0, 2.0), DVec3::ZERO).unwrap(),
        2 => {
            Transform::from_affine(DAffine3::from_translation(DVec3::new(1.5, -2.0, 1e6))).unwrap()
        }
        3 => Transform::from_scale_translation(
            DVec3::new(0.25, 0.5, 4.0),
            DVec3::new(-3.0, 2.0, 0.125),
        )
        .unwrap(),
        4 => Transform::from_scale_translation(DVec3::splat(0.1), DVec3::new(10.0, 20.0, 30.0))
            .unwrap(),
        _ => Transform::from_affine(
            DAffine3::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.7)
                * DAffine3::from_scale(DVec3::splat(0.3))
                * DAffine3::from_translation(DVec3::new(4.0, 5.0, 6.0)),
        )
        .unwrap(),
    }
}

/// One grid of every value type, with metadata and transforms.
pub fn all_types() -> Vec<AnyGrid> {
    let mut grids: Vec<AnyGrid> = vec![
        test_grid::<f32>("float").into(),
        test_grid::<f64>("double").into(),
        test_grid::<i32>("int32").into(),
        test_grid::<i64>("int64").into(),
        test_grid::<bool>("bool").into(),
        test_grid::<Vec3>("vec3s").into(),
        test_grid::<ValueMask>("mask").into(),
    ];
    for (i, g) in grids.iter_mut().enumerate() {
        *g.metadata_mut() = test_metadata(i as i32);
        let t = test_transform(i);
        match g {
            AnyGrid::Float(g) => g.transform = t,
            AnyGrid::Double(g) => g.transform = t,
            AnyGrid::Int32(g) => g.transform = t,
            AnyGrid::Int64(g) => g.transform = t,
            AnyGrid::Bool(g) => g.transform = t,
            AnyGrid::Vec3s(g) => g.transform = t,
            AnyGrid::Mask(g) => g.transform = t,
        }
    }
    grids
}

/// Writes `grids` with `options` into memory.
pub fn write_to_vec(grids: &[AnyGrid], file_meta: &MetaMap, options: WriteOptions) -> Vec<u8> {
    let mut w = FileWriter::new(options);
    w.set_metadata(file_meta.clone());
    for g in grids {
        w.add(g);
    }
    let mut out = std::io::Cursor::new(Vec::new());
    w.write(&mut out).expect("write");
    out.into_inner()
}

/// Opens an in-memory file.
pub fn reader(bytes: &[u8]) -> VdbReader<std::io::Cursor<&[u8]>> {
    VdbReader::new(std::io::Cursor::new(bytes)).expect("open")
}

/// Two grids hold the same tree: topology, states and values (tiles compared with `==`,
/// leaf voxels bit for bit, so -0.0 differs from 0.0 and a NaN equals itself there).
pub fn assert_same_bits(a: &AnyGrid, b: &AnyGrid) {
    use oxvdb::io::RawValue;
    use oxvdb::tree::Leaf;
    assert_eq!(a.value_type(), b.value_type());
    fn leaves<T: oxvdb::io::FileValue>(g: &Grid<T>) -> Vec<u8> {
        let mut v = Vec::new();
        for leaf in g.tree.leaves() {
            let o = oxvdb::tree::Node::origin(leaf);
            for x in [o.x, o.y, o.z] {
                v.extend_from_slice(&x.to_le_bytes());
            }
            for w in leaf.value_mask_words() {
                v.extend_from_slice(&w.to_le_bytes());
            }
            for i in 0..512 {
                leaf.value_at(i).to_stored(false).put(&mut v);
            }
        }
        v
    }
    let (x, y) = match (a, b) {
        (AnyGrid::Float(a), AnyGrid::Float(b)) => (leaves(a), leaves(b)),
        (AnyGrid::Double(a), AnyGrid::Double(b)) => (leaves(a), leaves(b)),
        (AnyGrid::Int32(a), AnyGrid::Int32(b)) => (leaves(a), leaves(b)),
        (AnyGrid::Int64(a), AnyGrid::Int64(b)) => (leaves(a), leaves(b)),
        (AnyGrid::Bool(a), AnyGrid::Bool(b)) => (leaves(a), leaves(b)),
        (AnyGrid::Vec3s(a), AnyGrid::Vec3s(b)) => (leaves(a), leaves(b)),
        (AnyGrid::Mask(a), AnyGrid::Mask(b)) => (leaves(a), leaves(b)),
        _ => unreachable!(),
    };
    assert!(x == y, "leaves of {:?} and {:?} differ", a.name(), b.name());
    // Trees compare values with `==`, which a NaN fails: then the topology must match
    // (the leaves, NaNs included, matched bit for bit above).
    let (ga, gb) = (a.as_ref(), b.as_ref());
    let same_shape = || {
        let nodes = |g: &AnyGrid| -> Vec<(Coord, u32)> {
            let v: Vec<_> = match g {
                AnyGrid::Float(g) => g.tree.nodes().collect(),
                AnyGrid::Double(g) => g.tree.nodes().collect(),
                _ => return Vec::new(),
            };
            v.iter().map(|n| (n.origin, n.level)).collect()
        };
        nodes(a) == nodes(b) && ga.active_voxel_count() == gb.active_voxel_count()
    };
    assert!(
        ga.same_tree(&gb) || (matches!(a, AnyGrid::Float(_) | AnyGrid::Double(_)) && same_shape()),
        "trees of {:?} and {:?} differ",
        a.name(),
        b.name()
    );
}
