//! `.vdb` write/read round trips inside oxvdb: every value type, compression, half
//! floats, instancing, several grids, metadata, transforms, partial reads.

mod io_common;

use glam::Vec3;
use io_common::*;
use oxvdb::io::{
    AnyGrid, COMPRESS_ACTIVE_MASK, COMPRESS_BLOSC, COMPRESS_ZIP, Compression, FileError, FileValue,
    FileWriter, GridRef, MapType, RawValue, VdbReader, WriteOptions,
};
use oxvdb::math::Coord;
use oxvdb::tree::{Grid, MetaMap, MetaValue, ValueWrite};
use proptest::prelude::*;

fn options(compression: Compression, active_mask: bool, half: bool) -> WriteOptions {
    WriteOptions {
        compression,
        active_mask,
        half,
        grid_stats: false,
    }
}

const CODECS: [Compression; 3] = [Compression::None, Compression::Zip, Compression::Blosc];

#[test]
fn every_type_and_compression_round_trips_exactly() {
    let grids = all_types();
    let mut file_meta = MetaMap::new();
    file_meta.insert("creator", "io_roundtrip");
    file_meta.insert("frame", 12i32);
    for codec in CODECS {
        for active_mask in [true, false] {
            let bytes = write_to_vec(&grids, &file_meta, options(codec, active_mask, false));
            let mut r = reader(&bytes);
            assert_eq!(r.metadata(), &file_meta);
            assert_eq!(r.grid_count(), grids.len());
            let back = r.read_grids().unwrap();
            for (i, (a, b)) in grids.iter().zip(&back).enumerate() {
                assert_same_bits(a, b);
                let mut want = a.metadata().clone();
                want.insert("name", a.name());
                assert_eq!(b.metadata(), &want);
                assert_eq!(b.name(), a.name());
                assert_eq!(b.transform(), a.transform());
                let info = r.read_grid_info(i).unwrap();
                assert_eq!(info.compression, codec.flags(active_mask));
                assert_eq!(info.map_type, MapType::infer(a.transform()));
                assert!(!info.half_float);
            }
        }
    }
}

#[test]
fn signed_zeros_and_nans_survive_mask_compression() {
    let mut g: Grid<f32> = Grid::new(0.0);
    for (i, v) in [0.0f32, -0.0, f32::NAN, -f32::NAN, 1.0].iter().enumerate() {
        g.tree.set_value_off_to(Coord::new(i as i32, 0, 0), *v);
    }
    g.tree.set_value(Coord::new(0, 1, 0), -0.0);
    // A leaf whose inactive values are only +0 and -0 (the background and its negative).
    g.tree.set_value_off_to(Coord::new(100, 0, 0), -0.0);
    let grids = vec![AnyGrid::from(g)];
    for codec in CODECS {
        let bytes = write_to_vec(&grids, &MetaMap::new(), options(codec, true, false));
        let back = reader(&bytes).read_grids().unwrap();
        assert_same_bits(&grids[0], &back[0]);
    }
}

/// `v` as OpenVDB stores it in a half-float grid.
fn halved<T: FileValue>(v: T) -> T {
    T::from_stored(v.to_stored(false).truncate_half())
}

#[test]
fn half_floats_store_16_bit_values() {
    let f = test_grid::<f32>("f");
    let d = test_grid::<f64>("d");
    let v = test_grid::<Vec3>("v");
    let i = test_grid::<i32>("i");
    let grids: Vec<AnyGrid> = vec![
        f.clone().into(),
        d.clone().into(),
        v.clone().into(),
        i.clone().into(),
    ];
    for codec in CODECS {
        let bytes = write_to_vec(&grids, &MetaMap::new(), options(codec, true, true));
        let mut r = reader(&bytes);
        assert!(r.grids()[0].half_float && r.grids()[2].half_float && !r.grids()[3].half_float);
        let back = r.read_grids().unwrap();
        fn check<T: FileValue + std::fmt::Debug>(a: &Grid<T>, b: &Grid<T>) {
            assert_eq!(b.tree.background(), halved(a.tree.background()));
            let root_tiles = |g: &Grid<T>| g.tree.iter_value_all().filter(|v| v.level == 3).count();
            assert_eq!(root_tiles(a), root_tiles(b));
            for (x, y) in a.tree.iter_value_all().zip(b.tree.iter_value_all()) {
                assert_eq!((x.coord, x.level, x.active), (y.coord, y.level, y.active));
                // Root tiles keep full precision; everything else is 16-bit.
                let want = if x.level == 3 {
                    x.value
                } else {
                    halved(x.value)
                };
                assert_eq!(y.value, want, "at {:?} level {}", x.coord, x.level);
            }
            assert_eq!(b.metadata.get_bool("is_saved_as_half_float"), Some(true));
        }
        let (AnyGrid::Float(bf), AnyGrid::Double(bd), AnyGrid::Vec3s(bv), AnyGrid::Int32(bi)) =
            (&back[0], &back[1], &back[2], &back[3])
        else {
            panic!("types")
        };
        check(&f, bf);
        check(&d, bd);
        check(&v, bv);
        assert!(bi.tree == i.tree);
        assert!(!bi.metadata.contains("is_saved_as_half_float"));
        // Writing a half grid back at full precision keeps the 16-bit values exactly.
        let again = write_to_vec(&back, &MetaMap::new(), options(codec, true, false));
        let twice = reader(&again).read_grids().unwrap();
        for (a, b) in back.iter().zip(&twice) {
            assert_same_bits(a, b);
        }
    }
}

#[test]
fn half_flag_from_metadata_and_per_grid() {
    let mut f = test_grid::<f32>("f");
    f.metadata.insert("is_saved_as_half_float", true);
    let g = test_grid::<f32>("g");
    let mut w = FileWriter::new(options(Compression::Blosc, true, false));
    w.add(&f);
    let k = w.add(&g);
    w.set_half(k, true).unwrap();
    let h = w.add(&f);
    w.set_half(h, false).unwrap();
    let mut out = std::io::Cursor::new(Vec::new());
    w.write(&mut out).unwrap();
    let bytes = out.into_inner();
    let r = reader(&bytes);
    let flags: Vec<bool> = r.grids().iter().map(|d| d.half_float).collect();
    assert_eq!(flags, [true, true, false]);
}

#[test]
fn instances_share_the_parent_tree() {
    let a = test_grid::<f32>("density");
    let mut b = a.clone();
    b.name = "copy".into();
    b.transform = test_transform(3);
    b.metadata.insert("note", "instance");
    let c = test_grid::<i32>("other");
    let mut w = FileWriter::new(WriteOptions::default());
    let pa = w.add(&a);
    w.add(&c);
    let ib = w.add_instance(&b, pa).unwrap();
    assert_eq!(ib, 2);
    assert!(w.add_instance(&c, pa).is_err(), "value types must match");
    assert!(
        w.add_instance(&b, ib).is_err(),
        "no instance of an instance"
    );
    assert!(w.add_instance(&b, 9).is_err());
    // An instance stored as half floats where its parent is not is written whole, with
    // a copy of the parent's tree (its own, empty here, is never read).
    let mut e = Grid::<f32>::new(0.0);
    e.name = "half copy".into();
    let ih = w.add_instance(&e, pa).unwrap();
    w.set_half(ih, true).unwrap();
    let mut out = std::io::Cursor::new(Vec::new());
    w.write(&mut out).unwrap();
    let bytes = out.into_inner();
    let mut r = reader(&bytes);
    assert_eq!(r.grids()[2].instance_parent, "density");
    assert!(r.grids()[2].block_pos == 0 && r.grids()[2].is_instance());
    let AnyGrid::Float(back) = r.read_grid(2).unwrap() else {
        panic!()
    };
    assert!(back.tree == a.tree);
    assert_eq!(back.name, "copy");
    assert_eq!(back.transform, b.transform);
    assert_eq!(back.metadata.get_str("note"), Some("instance"));
    assert!(
        !back.metadata.contains("file_bbox_min"),
        "instances carry no statistics"
    );
    let all = r.read_grids().unwrap();
    assert_eq!(all[2], AnyGrid::Float(back));
    // Topology-only reads of instances follow the parent too.
    let AnyGrid::Float(t) = r.read_grid_topology(2).unwrap() else {
        panic!()
    };
    assert_eq!(t.tree.active_voxel_count(), a.tree.active_voxel_count());
    assert!(!r.grids()[ih].is_instance() && r.grids()[ih].half_float);
    let AnyGrid::Float(h) = r.read_grid(ih).unwrap() else {
        panic!()
    };
    assert_eq!(h.name, "half copy");
    assert_eq!(h.tree.active_voxel_count(), a.tree.active_voxel_count());
    assert_eq!(
        h.metadata.get("file_voxel_count"),
        Some(&MetaValue::Int64(a.tree.active_voxel_count() as i64)),
        "statistics of the tree written"
    );
    for v in a.tree.iter_value_on().filter(|v| v.level == 0) {
        assert_eq!(h.tree.get_value(v.coord), v.value.truncate_half());
    }
}

#[test]
fn names_lookup_and_partial_reads() {
    let mut grids = vec![
        AnyGrid::from(test_grid::<f32>("dup")),
        AnyGrid::from(test_grid::<i64>("dup")),
        AnyGrid::from(test_grid::<bool>("")),
        AnyGrid::from(test_grid::<Vec3>("v")),
    ];
    grids[1].metadata_mut().insert("which", "second");
    let bytes = write_to_vec(&grids, &MetaMap::new(), WriteOptions::default());
    let mut r = reader(&bytes);
    let unique: Vec<&str> = r.grids().iter().map(|d| d.unique_name.as_str()).collect();
    assert_eq!(unique, ["dup\u{1e}0", "dup\u{1e}1", "\u{1e}0", "v"]);
    assert_eq!(r.find("dup"), Some(0));
    assert_eq!(r.find("dup[1]"), Some(1));
    assert_eq!(r.find("dup\u{1e}1"), Some(1));
    assert_eq!(r.find("nope"), None);
    assert!(matches!(
        r.read_grid_by_name("nope"),
        Err(FileError::GridNotFound(_))
    ));
    let g = r.read_grid_by_name("dup[1]").unwrap();
    assert_eq!(g.metadata().get_str("which"), Some("second"));
    assert!(matches!(
        r.read_grid_as::<f32>(1),
        Err(FileError::TypeMismatch { .. })
    ));
    let AnyGrid::Vec3s(v) = &grids[3] else {
        panic!()
    };
    assert!(r.read_grid_as::<Vec3>(3).unwrap().tree == v.tree);
    assert!(matches!(r.read_grid(4), Err(FileError::GridNotFound(_))));

    // Statistics metadata, written by default, agrees with the grids.
    let info = r.read_grid_info(3).unwrap();
    let v = grids[3].as_ref();
    let bbox = v.active_bbox().unwrap();
    assert_eq!(
        info.metadata.get("file_bbox_min"),
        Some(&oxvdb::tree::MetaValue::Vec3i(glam::IVec3::new(
            bbox.min.x, bbox.min.y, bbox.min.z
        )))
    );
    assert_eq!(
        info.metadata
            .get("file_voxel_count")
            .and_then(|m| m.as_i64()),
        Some(v.active_voxel_count() as i64)
    );
    assert_eq!(
        info.metadata.get_str("file_compression"),
        Some("blosc + active values")
    );

    // Topology only: nodes, tiles and states, leaf values left at the background.
    let t = r.read_grid_topology(3).unwrap();
    let tr = t.as_ref();
    assert_eq!(tr.active_voxel_count(), v.active_voxel_count());
    assert_eq!(tr.active_bbox(), v.active_bbox());
    assert_eq!(tr.leaf_count(), v.leaf_count());
    let AnyGrid::Vec3s(t) = t else { panic!() };
    assert!(
        t.tree
            .leaves()
            .all(|l| l.buffer().iter().all(|&x| x == t.tree.background()))
    );
}

#[test]
fn map_type_hints_are_kept_when_they_fit() {
    let mut g = test_grid::<f32>("g");
    g.transform = test_transform(1);
    let mut w = FileWriter::new(WriteOptions::default());
    let a = w.add(&g);
    let b = w.add(&g);
    w.set_map_type(a, MapType::Affine).unwrap();
    w.set_map_type(b, MapType::ScaleTranslate).unwrap();
    assert!(w.set_map_type(b, MapType::Translation).is_err());
    let mut out = std::io::Cursor::new(Vec::new());
    w.write(&mut out).unwrap();
    let bytes = out.into_inner();
    let mut r = reader(&bytes);
    assert_eq!(r.read_grid_info(0).unwrap().map_type, MapType::Affine);
    assert_eq!(
        r.read_grid_info(1).unwrap().map_type,
        MapType::ScaleTranslate
    );
    assert_eq!(r.read_grid_info(1).unwrap().transform, g.transform);
}

#[test]
fn per_grid_compression_flags() {
    let g = test_grid::<i32>("g");
    let mut w = FileWriter::new(WriteOptions::default());
    for flags in [
        0,
        COMPRESS_ZIP,
        COMPRESS_BLOSC | COMPRESS_ACTIVE_MASK,
        COMPRESS_ACTIVE_MASK,
    ] {
        let i = w.add(&g);
        w.set_compression_flags(i, flags | 0x100).unwrap();
    }
    let k = w.add(&g);
    w.set_compression(k, Compression::Zip, false).unwrap();
    let mut out = std::io::Cursor::new(Vec::new());
    w.write(&mut out).unwrap();
    let bytes = out.into_inner();
    let mut r = reader(&bytes);
    let got: Vec<u32> = (0..5)
        .map(|i| r.read_grid_info(i).unwrap().compression)
        .collect();
    assert_eq!(got, [0, 1, 6, 2, 1]);
    for i in 0..5 {
        assert!(r.read_grid_as::<i32>(i).unwrap().tree == g.tree);
    }
}

#[test]
fn files_on_disk() {
    let dir = std::env::temp_dir().join(format!("oxvdb-io-rt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("grids.vdb");
    let grids = all_types();
    oxvdb::io::write_grids(
        &path,
        grids.iter().map(GridRef::from),
        WriteOptions::default(),
    )
    .unwrap();
    let back = oxvdb::io::read_grids(&path).unwrap();
    for (a, b) in grids.iter().zip(&back) {
        assert_same_bits(a, b);
    }
    // Rewriting a file in place from its own grids works; nothing is left beside it.
    oxvdb::io::write_grids(
        &path,
        back.iter().map(GridRef::from),
        WriteOptions::default(),
    )
    .unwrap();
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    // A failed write leaves the old file alone.
    let mut bad = MetaMap::new();
    bad.insert("", 1i32);
    let mut w = FileWriter::new(WriteOptions::default());
    w.set_metadata(bad);
    assert!(matches!(
        w.write_file(&path),
        Err(FileError::InvalidArgument(_))
    ));
    assert_eq!(oxvdb::io::read_grids(&path).unwrap().len(), grids.len());
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    assert!(matches!(
        VdbReader::open(dir.join("missing.vdb")),
        Err(FileError::Io(_))
    ));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn empty_files_and_grids() {
    let bytes = write_to_vec(&[], &MetaMap::new(), WriteOptions::default());
    let mut r = reader(&bytes);
    assert_eq!(r.grid_count(), 0);
    assert!(r.read_grids().unwrap().is_empty());
    let g = AnyGrid::from(Grid::<f32>::new(1.0));
    let bytes = write_to_vec(
        std::slice::from_ref(&g),
        &MetaMap::new(),
        WriteOptions::default(),
    );
    let back = reader(&bytes).read_grids().unwrap();
    assert_same_bits(&g, &back[0]);
    assert_eq!(
        back[0]
            .metadata()
            .get("file_bbox_min")
            .map(|m| m.type_name()),
        Some("vec3i")
    );
}

#[test]
fn progress_is_reported() {
    use std::sync::Arc;
    use std::sync::atomic::{AtomicU64, Ordering};
    let g = test_grid::<f32>("g");
    let seen = Arc::new(AtomicU64::new(0));
    let s = seen.clone();
    let mut w = FileWriter::new(WriteOptions::default());
    w.add(&g);
    w.set_progress(Box::new(move |p| {
        s.fetch_max(p.leaves_done, Ordering::Relaxed);
        assert!(p.leaves_done <= p.leaves_total && p.grid_count == 1);
    }));
    let mut out = std::io::Cursor::new(Vec::new());
    w.write(&mut out).unwrap();
    assert_eq!(seen.load(Ordering::Relaxed), g.tree.leaf_count());
    let bytes = out.into_inner();
    let mut r = reader(&bytes);
    let s = Arc::new(AtomicU64::new(0));
    let s2 = s.clone();
    r.set_progress(Box::new(move |p| {
        s2.fetch_max(p.leaves_done, Ordering::Relaxed);
    }));
    r.read_grid(0).unwrap();
    assert_eq!(s.load(Ordering::Relaxed), g.tree.leaf_count());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Random voxels and tiles of a float grid round-trip exactly under every codec.
    #[test]
    fn random_float_grids(
        voxels in prop::collection::vec((-40i32..300, 0i32..300, 0i32..300, -4i32..4, any::<bool>()), 0..300),
        tiles in prop::collection::vec((0u32..4, 0i32..20000, -4i32..4, any::<bool>()), 0..3),
        codec in 0usize..3,
        active_mask in any::<bool>(),
    ) {
        let mut g: Grid<f32> = Grid::new(1.5);
        for (level, x, v, on) in tiles {
            g.tree.add_tile(level, Coord::new(x, -x, x / 2), v as f32, on).unwrap();
        }
        for (x, y, z, v, on) in voxels {
            let v = match v { -4 => 1.5, -3 => -1.5, _ => v as f32 * 0.5 };
            if on {
                g.tree.set_value(Coord::new(x, y, z), v);
            } else {
                g.tree.set_value_off_to(Coord::new(x, y, z), v);
            }
        }
        let grids = vec![AnyGrid::from(g)];
        let bytes = write_to_vec(&grids, &MetaMap::new(), options(CODECS[codec], active_mask, false));
        let back = reader(&bytes).read_grids().unwrap();
        assert_same_bits(&grids[0], &back[0]);
    }
}
