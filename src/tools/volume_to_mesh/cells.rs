//! The cells the surface crosses, with their corner signs and edge flags (OpenVDB's
//! `identifySurfaceIntersectingVoxels` and `computeAuxiliaryData`).
//!
//! A cell is the cube between voxel `(i, j, k)` (its corner 0) and `(i+1, j+1, k+1)`. An
//! edge between two voxels "crosses" where exactly one of them is inside (below the
//! isovalue); the cells around a crossing edge are the candidates, and those whose eight
//! corners do not all agree become surface cells. Which edges are looked at follows
//! OpenVDB exactly, leaf by leaf, quirks included, so the two libraries mesh the same
//! cells:
//!
//! - inside a leaf, an edge counts if one of its voxels is active;
//! - across the +x, +y, +z faces, against the neighbour leaf (one end active) or an
//!   inactive tile (the leaf's end active); against the +y neighbour the last row
//!   (`z = 7`) is skipped, as OpenVDB's face offsets skip it;
//! - when the -x, -y or -z neighbour is an inactive tile, every active voxel of the leaf
//!   but the last slice along that axis whose side differs from the tile's marks the edge
//!   to its -1 neighbour.

use std::collections::HashMap;
use std::hash::BuildHasherDefault;

use rayon::prelude::*;

use crate::math::Coord;
use crate::math::coord::CoordHasher;
use crate::math::operators::Neighbours;
use crate::tools::halo::Halo;
use crate::tools::level_set::LevelSetValue;
use crate::tree::{Grid, Leaf, Leaf3, Node, ReadAccessor, Upper};

use super::tables::{AMBIGUOUS_FACE, EDGE_GROUPS};

/// Corner signs (bit n: corner n inside).
pub(super) const SIGNS: u16 = 0xFF;
/// Corner 0 is inside.
pub(super) const INSIDE: u16 = 0x100;
/// The +x edge from corner 0 crosses the surface.
pub(super) const XEDGE: u16 = 0x200;
/// The +y edge from corner 0 crosses the surface.
pub(super) const YEDGE: u16 = 0x400;
/// The +z edge from corner 0 crosses the surface.
pub(super) const ZEDGE: u16 = 0x800;
/// Any of the three edges.
pub(super) const EDGES: u16 = XEDGE | YEDGE | ZEDGE;

/// Offsets of the corners 0..8 from the cell's voxel.
pub(super) const CORNERS: [(i32, i32, i32); 8] = [
    (0, 0, 0),
    (1, 0, 0),
    (1, 0, 1),
    (0, 0, 1),
    (0, 1, 0),
    (1, 1, 0),
    (1, 1, 1),
    (0, 1, 1),
];

/// A 512-bit leaf mask: word `x`, bit `8 y + z`.
pub(super) type Bits = [u64; 8];

/// Bits with `z < 7`.
const Z_LT7: u64 = 0x7F7F_7F7F_7F7F_7F7F;
/// Bits with `z == 0`.
const Z0: u64 = 0x0101_0101_0101_0101;
/// Bits with `y < 7`.
const Y_LT7: u64 = (1 << 56) - 1;

#[inline(always)]
pub(super) fn bit(m: &Bits, off: usize) -> bool {
    (m[off >> 6] >> (off & 63)) & 1 != 0
}

#[inline(always)]
pub(super) fn set_bit(m: &mut Bits, off: usize) {
    m[off >> 6] |= 1 << (off & 63);
}

/// The set offsets of `m`, ascending.
pub(super) fn ones(m: &Bits) -> impl Iterator<Item = usize> + '_ {
    m.iter().enumerate().flat_map(|(w, &word)| {
        let mut word = word;
        std::iter::from_fn(move || {
            (word != 0).then(|| {
                let b = word.trailing_zeros() as usize;
                word &= word - 1;
                w * 64 + b
            })
        })
    })
}

/// The local coordinate of a leaf offset.
#[inline(always)]
pub(super) fn local(off: usize) -> (i32, i32, i32) {
    ((off >> 6) as i32, ((off >> 3) & 7) as i32, (off & 7) as i32)
}

/// The leaf offset of a local coordinate.
#[inline(always)]
pub(super) fn offset_of(x: i32, y: i32, z: i32) -> usize {
    ((x as usize) << 6) | ((y as usize) << 3) | z as usize
}

/// Whether `v` is inside: below the isovalue (OpenVDB's `isInsideValue`).
#[inline(always)]
pub(super) fn inside<T: LevelSetValue>(v: T, iso: T) -> bool {
    v < iso
}

/// The accessor of an input tree.
pub(super) type Input<'a, T> = ReadAccessor<'a, Upper<T>>;

/// The eight corner values of the cell at leaf offset `off`, from its leaf's forward
/// halo.
#[inline]
pub(super) fn cell_values<T: LevelSetValue>(halo: &Halo<T>, off: usize) -> [T; 8] {
    let n = halo.at(off);
    CORNERS.map(|(dx, dy, dz)| n.at(dx, dy, dz))
}

/// The corner-sign configuration of eight corner values.
#[inline]
pub(super) fn signs_of<T: LevelSetValue>(values: &[T; 8], iso: T) -> u8 {
    let mut s = 0u8;
    for (n, &v) in values.iter().enumerate() {
        if inside(v, iso) {
            s |= 1 << n;
        }
    }
    s
}

/// The corner-sign configuration of the cell at `ijk`, read through the accessor.
fn signs_at<T: LevelSetValue>(acc: &mut Input<'_, T>, ijk: Coord, iso: T) -> u8 {
    let values = CORNERS.map(|(dx, dy, dz)| acc.get_value(ijk.offset(dx, dy, dz)));
    signs_of(&values, iso)
}

/// Resolves the ambiguous face of a cell against the neighbour that shares it: if the
/// neighbour sees the same face as ambiguous, the cell's signs are inverted (OpenVDB's
/// `correctCellSigns`).
fn correct_signs<T: LevelSetValue>(signs: u8, acc: &mut Input<'_, T>, ijk: Coord, iso: T) -> u8 {
    let (d, face) = match AMBIGUOUS_FACE[signs as usize] {
        1 => ((0, 0, -1), 3),
        2 => ((1, 0, 0), 4),
        3 => ((0, 0, 1), 1),
        4 => ((-1, 0, 0), 2),
        5 => ((0, -1, 0), 6),
        6 => ((0, 1, 0), 5),
        _ => return signs,
    };
    let n = signs_at(acc, ijk.offset(d.0, d.1, d.2), iso);
    if AMBIGUOUS_FACE[n as usize] == face {
        !signs
    } else {
        signs
    }
}

/// The inside mask of a leaf.
fn inside_bits<T: LevelSetValue>(leaf: &Leaf3<T>, iso: T) -> Bits {
    let mut m = [0u64; 8];
    match leaf.values_slice() {
        Some(values) => {
            for (w, chunk) in values.chunks_exact(64).enumerate() {
                let mut word = 0u64;
                for (b, &v) in chunk.iter().enumerate() {
                    word |= (inside(v, iso) as u64) << b;
                }
                m[w] = word;
            }
        }
        None => {
            for off in 0..512 {
                if inside(leaf.value_at(off), iso) {
                    set_bit(&mut m, off);
                }
            }
        }
    }
    m
}

fn active_bits<T: LevelSetValue>(leaf: &Leaf3<T>) -> Bits {
    let mut m = [0u64; 8];
    m.copy_from_slice(leaf.value_mask_words());
    m
}

/// All-ones if the inactive tile at `xyz` is inside, zero if outside, `None` where `xyz`
/// is in a leaf or an active tile.
fn inactive_tile<T: LevelSetValue>(acc: &mut Input<'_, T>, xyz: Coord, iso: T) -> Option<u64> {
    if acc.probe_leaf(xyz).is_some() {
        return None;
    }
    let (v, on) = acc.probe_value(xyz);
    (!on).then_some(if inside(v, iso) { !0 } else { 0 })
}

/// Masks per leaf offset `o` (bit 0: one leaf in -x, bit 1: -y, bit 2: -z).
type Spread = [Bits; 8];

/// `m` moved by -1 along `axis` (0 x, 1 y, 2 z): the part that stays in the leaf and the
/// part that spills into the neighbour leaf on the negative side.
fn shift_neg(m: &Bits, axis: usize) -> (Bits, Bits) {
    let mut stay = [0u64; 8];
    let mut spill = [0u64; 8];
    match axis {
        0 => {
            stay[..7].copy_from_slice(&m[1..]);
            spill[7] = m[0];
        }
        1 => {
            for x in 0..8 {
                stay[x] = m[x] >> 8;
                spill[x] = (m[x] & 0xFF) << 56;
            }
        }
        _ => {
            for x in 0..8 {
                stay[x] = (m[x] & !Z0) >> 1;
                spill[x] = (m[x] & Z0) << 7;
            }
        }
    }
    (stay, spill)
}

fn or_into(a: &mut Bits, b: &Bits) {
    for (x, y) in a.iter_mut().zip(b) {
        *x |= y;
    }
}

/// Adds to every mask its copy moved by -1 along `axis`.
fn spread(e: &mut Spread, axis: usize) {
    let axis_bit = 1 << axis;
    for o in 0..8 {
        if o & axis_bit == 0 {
            let (stay, spill) = shift_neg(&e[o], axis);
            or_into(&mut e[o], &stay);
            or_into(&mut e[o | axis_bit], &spill);
        }
    }
}

/// The candidate cells contributed by one input leaf, per leaf offset (OpenVDB's
/// `IdentifyIntersectingVoxels` on one leaf): the crossing edges found from this leaf,
/// each marking the four cells around it.
fn leaf_candidates<T: LevelSetValue>(
    leaf: &Leaf3<T>,
    acc: &mut Input<'_, T>,
    iso: T,
) -> Vec<(Coord, Bits)> {
    let origin = leaf.origin();
    let a = active_bits(leaf);
    let i = inside_bits(leaf, iso);
    // Edges from voxel p to p + axis, by the leaf that holds p.
    let mut ex: Spread = [[0; 8]; 8];
    let mut ey: Spread = [[0; 8]; 8];
    let mut ez: Spread = [[0; 8]; 8];
    for x in 0..8 {
        if x < 7 {
            ex[0][x] = (a[x] | a[x + 1]) & (i[x] ^ i[x + 1]);
        }
        ey[0][x] = (a[x] | a[x] >> 8) & (i[x] ^ i[x] >> 8) & Y_LT7;
        ez[0][x] = (a[x] | a[x] >> 1) & (i[x] ^ i[x] >> 1) & Z_LT7;
    }
    // The +x, +y, +z faces.
    let up = |acc: &mut Input<'_, T>, d: (i32, i32, i32)| -> Option<(Bits, Bits)> {
        let xyz = origin.offset(d.0, d.1, d.2);
        match acc.probe_leaf(xyz) {
            Some(n) => Some((active_bits(n), inside_bits(n, iso))),
            None => inactive_tile(acc, xyz, iso).map(|t| ([0; 8], [t; 8])),
        }
    };
    if let Some((na, ni)) = up(acc, (8, 0, 0)) {
        ex[0][7] |= (a[7] | na[0]) & (i[7] ^ ni[0]);
    }
    if let Some((na, ni)) = up(acc, (0, 8, 0)) {
        for x in 0..8 {
            ey[0][x] |= ((((a[x] >> 56) | na[x]) & ((i[x] >> 56) ^ ni[x])) & 0x7F) << 56;
        }
    }
    if let Some((na, ni)) = up(acc, (0, 0, 8)) {
        for x in 0..8 {
            ez[0][x] |= (((a[x] >> 7) | na[x]) & ((i[x] >> 7) ^ ni[x]) & Z0) << 7;
        }
    }
    // The -x, -y, -z faces, against inactive tiles only.
    if let Some(t) = inactive_tile(acc, origin.offset(-1, 0, 0), iso) {
        for x in 0..7 {
            let d = a[x] & (i[x] ^ t);
            if x == 0 {
                ex[1][7] |= d;
            } else {
                ex[0][x - 1] |= d;
            }
        }
    }
    if let Some(t) = inactive_tile(acc, origin.offset(0, -1, 0), iso) {
        for x in 0..8 {
            let d = a[x] & (i[x] ^ t) & Y_LT7;
            ey[0][x] |= d >> 8;
            ey[2][x] |= (d & 0xFF) << 56;
        }
    }
    if let Some(t) = inactive_tile(acc, origin.offset(0, 0, -1), iso) {
        for x in 0..8 {
            let d = a[x] & (i[x] ^ t) & Z_LT7;
            ez[0][x] |= (d & !Z0) >> 1;
            ez[4][x] |= (d & Z0) << 7;
        }
    }
    // An x edge at p marks the cells p, p - y, p - z, p - y - z; likewise for y and z.
    spread(&mut ex, 1);
    spread(&mut ex, 2);
    spread(&mut ey, 2);
    spread(&mut ey, 0);
    spread(&mut ez, 1);
    spread(&mut ez, 0);
    (0..8)
        .filter_map(|o| {
            let mut m = ex[o];
            or_into(&mut m, &ey[o]);
            or_into(&mut m, &ez[o]);
            m.iter().any(|&w| w != 0).then(|| {
                let d = |b: usize| if o & b != 0 { -8 } else { 0 };
                (origin.offset(d(1), d(2), d(4)), m)
            })
        })
        .collect()
}

/// The position of a leaf origin in OpenVDB's tree order (root keys lexicographic, then
/// the x-major offsets in the upper and lower internal nodes), which orders its leaf lists
/// and so the mesh.
pub(super) fn tree_order(o: Coord) -> (i32, i32, i32, u32) {
    let node = |v: i32, shift: u32, bits: u32| ((v >> shift) as u32) & ((1 << bits) - 1);
    let upper = (node(o.x, 7, 5) << 10) | (node(o.y, 7, 5) << 5) | node(o.z, 7, 5);
    let lower = (node(o.x, 3, 4) << 8) | (node(o.y, 3, 4) << 4) | node(o.z, 3, 4);
    (o.x & !4095, o.y & !4095, o.z & !4095, (upper << 12) | lower)
}

/// The surface cells of one leaf of cells.
pub(super) struct CellLeaf {
    /// The leaf origin.
    pub origin: Coord,
    /// The surface cells.
    pub mask: Bits,
    /// Per cell: [`SIGNS`] (after the ambiguity correction), [`INSIDE`] and the
    /// [`EDGES`] flags; 0 where the cell is not a surface cell.
    pub flags: [u16; 512],
}

/// The surface cells of a grid, leaf by leaf in tree order, with a lookup by origin.
pub(super) struct Cells {
    /// Boxed: gathering the threads' results then moves pointers, not 1 KiB leaves
    /// (measured: a third of the surface-cell pass at one thread).
    #[allow(clippy::vec_box)]
    pub leaves: Vec<Box<CellLeaf>>,
    lookup: HashMap<Coord, u32, BuildHasherDefault<CoordHasher>>,
}

impl Cells {
    /// Finds the surface cells of `grid` at isovalue `iso`.
    pub fn find<T: LevelSetValue>(grid: &Grid<T>, iso: T) -> Cells {
        let tree = &grid.tree;
        let mut candidates: Vec<(Coord, Bits)> = tree
            .par_leaves()
            .map_init(
                || tree.read_accessor(),
                |acc, leaf| leaf_candidates(leaf, acc, iso),
            )
            .flatten_iter()
            .collect();
        candidates.par_sort_unstable_by_key(|c| tree_order(c.0));
        let mut merged: Vec<(Coord, Bits)> = Vec::with_capacity(candidates.len());
        for (o, m) in candidates {
            match merged.last_mut() {
                Some((lo, lm)) if *lo == o => or_into(lm, &m),
                _ => merged.push((o, m)),
            }
        }
        let leaves: Vec<Box<CellLeaf>> = merged
            .par_iter()
            .map_init(
                || (tree.read_accessor(), Halo::forward(1)),
                |(acc, halo), (origin, m)| surface_leaf(acc, halo, *origin, m, iso),
            )
            .flatten_iter()
            .collect();
        let lookup = leaves
            .iter()
            .enumerate()
            .map(|(n, l)| (l.origin, n as u32))
            .collect();
        Cells { leaves, lookup }
    }

    /// The index of the leaf with origin `origin`.
    #[inline]
    pub fn leaf_index(&self, origin: Coord) -> Option<usize> {
        self.lookup.get(&origin).map(|&n| n as usize)
    }

    /// A cursor for lookups by cell coordinate.
    pub fn cursor(&self) -> Cursor<'_> {
        Cursor {
            cells: self,
            origin: Coord::MAX,
            leaf: None,
        }
    }
}

/// The flags of the candidate cells `m` of the leaf at `origin`, if any is a surface cell
/// (OpenVDB's `ComputeAuxiliaryData` on one leaf).
fn surface_leaf<T: LevelSetValue>(
    acc: &mut Input<'_, T>,
    halo: &mut Halo<T>,
    origin: Coord,
    m: &Bits,
    iso: T,
) -> Option<Box<CellLeaf>> {
    halo.load(acc, origin);
    let mut leaf = Box::new(CellLeaf {
        origin,
        mask: [0; 8],
        flags: [0; 512],
    });
    let mut any = false;
    for off in ones(m) {
        let (x, y, z) = local(off);
        let ijk = origin.offset(x, y, z);
        let values = cell_values(halo, off);
        let mut signs = signs_of(&values, iso);
        if signs == 0 || signs == 0xFF {
            continue;
        }
        let corner0 = signs & 1 != 0;
        let mut flags = if corner0 { INSIDE } else { 0 };
        if corner0 != (signs & 0x02 != 0) {
            flags |= XEDGE;
        }
        if corner0 != (signs & 0x10 != 0) {
            flags |= YEDGE;
        }
        if corner0 != (signs & 0x08 != 0) {
            flags |= ZEDGE;
        }
        signs = correct_signs(signs, acc, ijk, iso);
        leaf.flags[off] = flags | signs as u16;
        set_bit(&mut leaf.mask, off);
        any = true;
    }
    any.then_some(leaf)
}

/// Cached lookups of cells by coordinate.
pub(super) struct Cursor<'a> {
    cells: &'a Cells,
    origin: Coord,
    leaf: Option<usize>,
}

impl Cursor<'_> {
    /// The leaf index and offset of the cell at `ijk`, if its leaf has surface cells.
    #[inline]
    pub fn find(&mut self, ijk: Coord) -> Option<(usize, usize)> {
        let origin = ijk.aligned(3);
        if origin != self.origin {
            self.origin = origin;
            self.leaf = self.cells.leaf_index(origin);
        }
        self.leaf.map(|n| (n, Leaf3::<f32>::coord_to_offset(ijk)))
    }

    /// Whether the cell at `ijk` is a surface cell.
    #[inline]
    pub fn is_on(&mut self, ijk: Coord) -> bool {
        let cells = self.cells;
        self.find(ijk)
            .is_some_and(|(n, off)| bit(&cells.leaves[n].mask, off))
    }
}

/// The number of points a cell of configuration `signs` makes without merging.
#[inline(always)]
pub(super) fn point_count(signs: u8) -> u32 {
    EDGE_GROUPS[signs as usize][0] as u32
}
