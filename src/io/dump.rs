//! The canonical dump behind `oxvdb dump`: every detail of a file's grids as text, in a
//! form that a program built on OpenVDB prints identically (the round-trip tests diff
//! the two; capi-tests/io/io_check.cpp is that program).
//!
//! ```text
//! file grids=N
//! meta NAME TYPE HEX                      file metadata, by name; HEX = value bytes
//! grid K NAME TYPE half=0|1 tree=S        K = position (by name); S = first grid with its tree
//! transform MAP M00 .. M33                the 4x4 matrix (row vectors), f64 bits in hex
//! meta NAME TYPE HEX                      grid metadata, by name
//! background HEX
//! counts active=N leaves=N bbox=X Y Z X Y Z | bbox=empty
//! rtile X Y Z HEX 0|1                     root tiles and children, in key order
//! node LEVEL X Y Z cm=H vm=H tiles=H      depth first; H = FNV-1a 64 of the masks and of
//! leaf X Y Z vm=H values=H                the values of non-child slots / of the voxels
//! ```
//!
//! Values are in their stored form: little-endian bytes; a bool is one byte; a mask
//! grid's tile holds its active state and its leaves have no values (`values=-`).

use std::fmt::Write as _;

use super::{AnyGrid, FileValue, LeafFormat, RawValue, Result, VdbReader, encode_meta_value};
use crate::math::Coord;
use crate::tree::{Grid, InternalNode, Leaf, LeafNode, MetaMap, Node, RootSlot};

/// FNV-1a, 64 bits.
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    fn bytes(&mut self, b: &[u8]) {
        for &x in b {
            self.0 = (self.0 ^ x as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn words(&mut self, w: &[u64]) {
        for x in w {
            self.bytes(&x.to_le_bytes());
        }
    }
}

fn hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x}")).collect()
}

fn stored<T: FileValue>(v: T, active: bool) -> Vec<u8> {
    let mut out = Vec::new();
    v.to_stored(active).put(&mut out);
    out
}

/// Dumps the metadata map `m`.
fn dump_meta(out: &mut String, m: &MetaMap) {
    for (name, v) in m.iter() {
        let bytes = encode_meta_value(v);
        let _ = writeln!(out, "meta {name} {} {}", v.type_name(), hex(&bytes));
    }
}

trait DumpNode: Node<Value: FileValue> {
    fn dump(&self, out: &mut String);
}

impl<T: FileValue, const LOG2: u32, const SIZE: usize, const WORDS: usize> DumpNode
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    fn dump(&self, out: &mut String) {
        let o = self.origin();
        let mut vm = Fnv::new();
        vm.words(self.value_mask().words());
        let values = if T::LEAF == LeafFormat::MaskOnly {
            "-".to_owned()
        } else {
            let mut h = Fnv::new();
            for i in 0..SIZE {
                h.bytes(&stored(self.value_at(i), false));
            }
            format!("{:016x}", h.0)
        };
        let _ = writeln!(
            out,
            "leaf {} {} {} vm={:016x} values={values}",
            o.x, o.y, o.z, vm.0
        );
    }
}

impl<C: DumpNode, const LOG2: u32, const WORDS: usize> DumpNode for InternalNode<C, LOG2, WORDS> {
    fn dump(&self, out: &mut String) {
        let o = self.origin();
        let (mut cm, mut vm, mut tiles) = (Fnv::new(), Fnv::new(), Fnv::new());
        cm.words(self.child_mask().words());
        vm.words(self.value_mask().words());
        for i in 0..WORDS * 64 {
            if !self.child_mask().is_on(i) {
                let (v, active) = self.tile(i);
                tiles.bytes(&stored(v, active));
            }
        }
        let _ = writeln!(
            out,
            "node {} {} {} {} cm={:016x} vm={:016x} tiles={:016x}",
            Self::LEVEL,
            o.x,
            o.y,
            o.z,
            cm.0,
            vm.0,
            tiles.0
        );
        for child in self.children() {
            child.dump(out);
        }
    }
}

fn dump_tree<T: FileValue>(out: &mut String, g: &Grid<T>) {
    let t = &g.tree;
    let _ = writeln!(out, "background {}", hex(&stored(t.background(), false)));
    let bbox = match t.active_bbox() {
        Some(b) => format!(
            "{} {} {} {} {} {}",
            b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z
        ),
        None => "empty".into(),
    };
    let _ = writeln!(
        out,
        "counts active={} leaves={} bbox={bbox}",
        t.active_voxel_count(),
        t.leaf_count()
    );
    for (key, slot) in t.root().entries() {
        match slot {
            RootSlot::Tile { value, active } => {
                let Coord { x, y, z } = key;
                let _ = writeln!(
                    out,
                    "rtile {x} {y} {z} {} {}",
                    hex(&stored(*value, *active)),
                    *active as u8
                );
            }
            RootSlot::Child(child) => child.dump(out),
        }
    }
}

/// The transform's 4x4 matrix in OpenVDB's row-vector layout, -0.0 written as 0.0.
fn matrix_hex(t: &crate::math::Transform) -> String {
    let a = t.affine();
    let m = a.matrix3;
    let rows = [
        [m.x_axis.x, m.x_axis.y, m.x_axis.z, 0.0],
        [m.y_axis.x, m.y_axis.y, m.y_axis.z, 0.0],
        [m.z_axis.x, m.z_axis.y, m.z_axis.z, 0.0],
        [a.translation.x, a.translation.y, a.translation.z, 1.0],
    ];
    rows.iter()
        .flatten()
        .map(|&v| format!("{:016x}", if v == 0.0 { 0.0f64 } else { v }.to_bits()))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The canonical dump of every grid in the file `reader` reads. Grids are listed by
/// name, then in file order (the order OpenVDB's `io::File::getGrids` returns grids
/// of files with grid offsets).
pub fn dump<R: std::io::Read + std::io::Seek>(reader: &mut VdbReader<R>) -> Result<String> {
    let mut out = String::new();
    let _ = writeln!(out, "file grids={}", reader.grid_count());
    dump_meta(&mut out, reader.metadata());
    let grids = reader.read_grids()?;
    let mut order: Vec<usize> = (0..grids.len()).collect();
    order.sort_by(|&a, &b| grids[a].name().cmp(grids[b].name()));
    // The grid whose tree each grid holds (itself, or its instance parent).
    let owner: Vec<usize> = reader
        .grids()
        .iter()
        .enumerate()
        .map(|(i, d)| {
            reader
                .grids()
                .iter()
                .position(|p| d.is_instance() && p.unique_name == d.instance_parent)
                .unwrap_or(i)
        })
        .collect();
    for (k, &i) in order.iter().enumerate() {
        let grid = &grids[i];
        let info = reader.read_grid_info(i)?;
        // The first grid in dump order that holds the same tree.
        let tree = order
            .iter()
            .position(|&j| owner[j] == owner[i])
            .unwrap_or(k);
        let _ = writeln!(
            out,
            "grid {k} {} {} half={} tree={tree}",
            grid.name(),
            grid.value_type(),
            info.half_float as u8
        );
        let _ = writeln!(
            out,
            "transform {} {}",
            info.map_type.name(),
            matrix_hex(grid.transform())
        );
        dump_meta(&mut out, grid.metadata());
        match grid {
            AnyGrid::Float(g) => dump_tree(&mut out, g),
            AnyGrid::Double(g) => dump_tree(&mut out, g),
            AnyGrid::Int32(g) => dump_tree(&mut out, g),
            AnyGrid::Int64(g) => dump_tree(&mut out, g),
            AnyGrid::Bool(g) => dump_tree(&mut out, g),
            AnyGrid::Vec3s(g) => dump_tree(&mut out, g),
            AnyGrid::Mask(g) => dump_tree(&mut out, g),
        }
    }
    Ok(out)
}
