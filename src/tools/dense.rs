//! Copies between a sparse grid and a caller's dense array over a box of index space
//! (OpenVDB's `tools::Dense`, `copyToDense`, `copyFromDense` of `tools/Dense.h`).
//!
//! The array holds one value per voxel of the box, in one of two layouts:
//! [`DenseLayout::XMajor`] (x slowest, z fastest: OpenVDB's default `LayoutZYX`, the
//! order of a leaf's buffer) or [`DenseLayout::ZMajor`] (z slowest, x fastest: OpenVDB's
//! `LayoutXYZ`, the order of most image stacks).
//!
//! Copying in sparsifies as OpenVDB does: a value within `tolerance` of the background
//! becomes an inactive background voxel, others active; each leaf-aligned block of the
//! box is merged with the leaf (or tile) already there, and a block that ends up constant
//! within the tolerance becomes an active leaf-sized tile if active, and is left as it
//! was if inactive; then lower and upper nodes that are constant become tiles (the median
//! value, OpenVDB's `pruneTiles`) and inactive root tiles of the background go.

use rayon::prelude::*;

use crate::math::{Coord, CoordBBox};
use crate::tree::{Leaf, Leaf3, Node, RootSlot, Tree, Upper};

use super::level_set::LevelSetValue;

/// The order of a dense array's values.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum DenseLayout {
    /// x slowest, then y, z fastest: offset `(x * ny + y) * nz + z` (OpenVDB's default
    /// `LayoutZYX`).
    XMajor,
    /// z slowest, then y, x fastest: offset `(z * ny + y) * nx + x` (OpenVDB's
    /// `LayoutXYZ`).
    ZMajor,
}

/// Why a dense copy was refused.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum DenseError {
    /// The box's `min` exceeds its `max` on some axis.
    EmptyBox,
    /// The box has more voxels than the array holds (or than memory can address).
    TooSmall {
        /// Voxels in the box.
        needed: u128,
        /// Values in the array.
        len: usize,
    },
}

impl std::fmt::Display for DenseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DenseError::EmptyBox => f.write_str("the dense box is empty (min above max)"),
            DenseError::TooSmall { needed, len } => write!(
                f,
                "the dense box has {needed} voxels but the array holds {len} values"
            ),
        }
    }
}

impl std::error::Error for DenseError {}

/// The dimensions of `bbox` and the strides of `layout`, checked against `len`.
fn shape(bbox: &CoordBBox, layout: DenseLayout, len: usize) -> Result<Shape, DenseError> {
    if bbox.is_empty() {
        return Err(DenseError::EmptyBox);
    }
    let needed = bbox.volume();
    if needed > len as u128 {
        return Err(DenseError::TooSmall { needed, len });
    }
    let d = bbox.dim().map(|v| v as usize);
    let (strides, slow) = match layout {
        DenseLayout::XMajor => ([d[1] * d[2], d[2], 1], 0),
        DenseLayout::ZMajor => ([1, d[0], d[0] * d[1]], 2),
    };
    Ok(Shape {
        min: bbox.min,
        max: bbox.max,
        strides,
        slow,
    })
}

#[derive(Clone, Copy)]
struct Shape {
    min: Coord,
    max: Coord,
    strides: [usize; 3],
    slow: usize,
}

impl Shape {
    /// The leaf-aligned slabs `[a, b]` of the slow axis.
    fn slabs(&self) -> Vec<(i32, i32)> {
        leaf_ranges(ax(self.min, self.slow), ax(self.max, self.slow))
    }

    /// The leaf-aligned blocks of the box whose slow axis is `[a, b]`.
    fn blocks(&self, a: i32, b: i32) -> impl Iterator<Item = CoordBBox> + '_ {
        let axis_ranges = move |axis: usize| {
            if axis == self.slow {
                leaf_ranges(a, b)
            } else {
                leaf_ranges(ax(self.min, axis), ax(self.max, axis))
            }
        };
        let (xs, ys, zs) = (axis_ranges(0), axis_ranges(1), axis_ranges(2));
        xs.into_iter().flat_map(move |x| {
            let zs = zs.clone();
            ys.clone().into_iter().flat_map(move |y| {
                zs.clone().into_iter().map(move |z| CoordBBox {
                    min: Coord::new(x.0, y.0, z.0),
                    max: Coord::new(x.1, y.1, z.1),
                })
            })
        })
    }

    /// The offset of `c` in the chunk of the slab that starts at slow coordinate `a`.
    #[inline(always)]
    fn offset(&self, c: Coord, a: i32) -> usize {
        let mut o = 0;
        for axis in 0..3 {
            let base = if axis == self.slow {
                a
            } else {
                ax(self.min, axis)
            };
            o += (ax(c, axis) - base) as usize * self.strides[axis];
        }
        o
    }

    /// `data` split into the chunks of `slabs`.
    fn chunks<'d, T>(&self, slabs: &[(i32, i32)], mut data: &'d mut [T]) -> Vec<&'d mut [T]> {
        let s = self.strides[self.slow];
        let mut out = Vec::with_capacity(slabs.len());
        for &(a, b) in slabs {
            let (head, tail) = data.split_at_mut((b - a + 1) as usize * s);
            out.push(head);
            data = tail;
        }
        out
    }
}

/// Component `i` of `c`.
#[inline(always)]
fn ax(c: Coord, i: usize) -> i32 {
    match i {
        0 => c.x,
        1 => c.y,
        _ => c.z,
    }
}

/// Leaf buffer offset of `c`.
#[inline(always)]
fn leaf_offset(c: Coord) -> usize {
    (((c.x & 7) << 6) | ((c.y & 7) << 3) | (c.z & 7)) as usize
}

/// The leaf-aligned ranges `[s, e]` of `[lo, hi]`.
fn leaf_ranges(lo: i32, hi: i32) -> Vec<(i32, i32)> {
    let mut v = Vec::new();
    let mut s = lo;
    loop {
        let e = ((s as i64 & !7) + 7).min(hi as i64) as i32;
        v.push((s, e));
        if e >= hi {
            break;
        }
        s = e + 1;
    }
    v
}

/// Where the values of one block come from.
enum Source<'t, T: LevelSetValue> {
    Leaf(&'t Leaf3<T>),
    Tile(T),
}

/// Copies the value (active or not) of every voxel of `bbox` from `tree` into `out` in
/// `layout` (OpenVDB's `tools::copyToDense`). `out` may be longer than the box; the
/// values past it are left alone. Fails, writing nothing, if the box is empty or larger
/// than `out`.
///
/// Runs in parallel over leaf-thick slabs of the slowest axis. Each slab looks up its
/// blocks once, then writes its chunk of the array in memory order, a block-long run at
/// a time, so the stores stream.
pub fn copy_to_dense<T: LevelSetValue>(
    tree: &Tree<Upper<T>>,
    bbox: CoordBBox,
    layout: DenseLayout,
    out: &mut [T],
) -> Result<(), DenseError> {
    let sh = shape(&bbox, layout, out.len())?;
    let slabs = sh.slabs();
    let chunks = sh.chunks(&slabs, out);
    // The fast axis is the one of stride 1; the middle one is y for both layouts.
    let fast = 2 - sh.slow;
    let (mid_lo, mid_hi) = (sh.min.y, sh.max.y);
    let fast_lo = ax(sh.min, fast);
    let mids = leaf_ranges(mid_lo, mid_hi);
    let fasts = leaf_ranges(fast_lo, ax(sh.max, fast));
    let at = |slow: i32, mid: i32, f: i32| {
        let mut c = [0; 3];
        (c[sh.slow], c[1], c[fast]) = (slow, mid, f);
        Coord::new(c[0], c[1], c[2])
    };
    slabs.par_iter().zip(chunks).for_each(|(&(a, b), chunk)| {
        let mut acc = tree.read_accessor();
        let sources: Vec<Source<T>> = mids
            .iter()
            .flat_map(|m| fasts.iter().map(move |f| (m.0, f.0)))
            .map(|(m, f)| {
                let c = at(a, m, f);
                match acc.probe_leaf(c) {
                    Some(leaf) => Source::Leaf(leaf),
                    None => Source::Tile(acc.get_value(c)),
                }
            })
            .collect();
        for slow in a..=b {
            for mid in mid_lo..=mid_hi {
                let row = (slow - a) as usize * sh.strides[sh.slow]
                    + (mid - mid_lo) as usize * sh.strides[1];
                let block_row = ((mid >> 3) - (mid_lo >> 3)) as usize * fasts.len();
                for (j, &(f0, f1)) in fasts.iter().enumerate() {
                    let o = row + (f0 - fast_lo) as usize;
                    let dst = &mut chunk[o..=o + (f1 - f0) as usize];
                    match sources[block_row + j] {
                        Source::Tile(v) => dst.fill(v),
                        Source::Leaf(leaf) => {
                            let base = leaf_offset(at(slow, mid, f0));
                            match (layout, leaf.values_slice()) {
                                (DenseLayout::XMajor, Some(values)) => {
                                    dst.copy_from_slice(&values[base..base + dst.len()]);
                                }
                                _ => {
                                    // x is the leaf's slowest axis: a stride of 64.
                                    for (k, d) in dst.iter_mut().enumerate() {
                                        *d = leaf.value_at(base + 64 * k);
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    });
    Ok(())
}

/// `math::isApproxEqual(a, b, tolerance)`: `!(|a - b| > tolerance)`.
#[inline(always)]
fn within<T: LevelSetValue>(a: T, b: T, tolerance: T) -> bool {
    matches!(
        (a - b).abs().partial_cmp(&tolerance),
        Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal) | None
    )
}

/// What one block of the box becomes.
enum BlockResult<T: LevelSetValue> {
    Leaf(Box<Leaf3<T>>),
    ActiveTile(Coord, T),
    Unchanged,
}

/// Copies every voxel of `bbox` from `data` (in `layout`) into `tree`, sparsified with
/// `tolerance` as OpenVDB's `tools::copyFromDense` (see the module docs): values within
/// `tolerance` of the background become inactive background voxels, the others active.
/// Voxels outside the box keep their values. Fails, changing nothing, if the box is
/// empty or larger than `data`.
///
/// Runs in parallel over leaf-thick slabs of the slowest axis; the nodes are put in
/// place serially.
pub fn copy_from_dense<T: LevelSetValue>(
    tree: &mut Tree<Upper<T>>,
    bbox: CoordBBox,
    layout: DenseLayout,
    data: &[T],
    tolerance: T,
) -> Result<(), DenseError> {
    let sh = shape(&bbox, layout, data.len())?;
    let background = tree.background();
    let slabs = sh.slabs();
    let stride = sh.strides[sh.slow];
    let mut starts = Vec::with_capacity(slabs.len());
    let mut s = 0;
    for &(a, b) in &slabs {
        starts.push(s);
        s += (b - a + 1) as usize * stride;
    }
    let target: &Tree<Upper<T>> = tree;
    let results: Vec<BlockResult<T>> = slabs
        .par_iter()
        .zip(starts)
        .flat_map_iter(|(&(a, b), start)| {
            let chunk = &data[start..start + (b - a + 1) as usize * stride];
            let mut acc = target.read_accessor();
            sh.blocks(a, b)
                .map(|blk| {
                    let mut leaf = Box::new(match acc.probe_leaf(blk.min) {
                        Some(l) => l.clone(),
                        None => {
                            let (v, on) = acc.probe_value(blk.min);
                            Leaf3::<T>::new_filled(blk.min, v, on)
                        }
                    });
                    for z in blk.min.z..=blk.max.z {
                        for y in blk.min.y..=blk.max.y {
                            for x in blk.min.x..=blk.max.x {
                                let c = Coord::new(x, y, z);
                                let v = chunk[sh.offset(c, a)];
                                let i = leaf_offset(c);
                                if within(background, v, tolerance) {
                                    leaf.set_active_at(i, false);
                                    leaf.set_value_at(i, background);
                                } else {
                                    leaf.set_active_at(i, true);
                                    leaf.set_value_at(i, v);
                                }
                            }
                        }
                    }
                    match leaf_constant(&leaf, tolerance) {
                        None => BlockResult::Leaf(leaf),
                        Some((v, true)) => BlockResult::ActiveTile(blk.min, v),
                        Some((_, false)) => BlockResult::Unchanged,
                    }
                })
                .collect::<Vec<_>>()
        })
        .collect();
    for r in results {
        match r {
            BlockResult::Leaf(leaf) => {
                let origin = leaf.origin();
                *tree.touch_leaf(origin) = *leaf;
            }
            BlockResult::ActiveTile(c, v) => {
                tree.add_tile(1, c, v, true)
                    .expect("level 1 is below the root");
            }
            BlockResult::Unchanged => {}
        }
    }
    prune_tiles(tree, tolerance);
    Ok(())
}

/// OpenVDB's `LeafNode::isConstant(first, state, tolerance)`: one state, every value
/// within `tolerance` of the first.
fn leaf_constant<T: LevelSetValue>(leaf: &Leaf3<T>, tolerance: T) -> Option<(T, bool)> {
    let words = leaf.value_mask_words();
    let state = if words.iter().all(|w| *w == !0) {
        true
    } else if words.iter().all(|w| *w == 0) {
        false
    } else {
        return None;
    };
    let first = leaf.value_at(0);
    (1..Leaf3::<T>::SIZE)
        .all(|i| within(leaf.value_at(i), first, tolerance))
        .then_some((first, state))
}

/// OpenVDB's `tools::pruneTiles`: lower nodes of tiles alone that are constant within
/// `tolerance` become upper tiles, then such upper nodes root tiles (median values), and
/// inactive root tiles of the background go. Leaves are left alone.
fn prune_tiles<T: LevelSetValue>(tree: &mut Tree<Upper<T>>, tolerance: T) {
    let background = tree.background();
    let root = tree.root_mut();
    let mut uppers: Vec<&mut Box<Upper<T>>> = root
        .entries_mut()
        .into_iter()
        .filter_map(|(_, slot)| match slot {
            RootSlot::Child(u) => Some(u),
            RootSlot::Tile { .. } => None,
        })
        .collect();
    uppers.par_iter_mut().for_each(|upper| {
        for i in 0..Upper::<T>::SIZE {
            if let Some(lower) = upper.child(i)
                && let Some((v, on)) = lower.constant(tolerance)
            {
                upper.set_tile(i, v, on);
            }
        }
    });
    let mut gone = Vec::new();
    for (key, slot) in root.entries_mut() {
        if let RootSlot::Child(upper) = slot
            && let Some((value, active)) = upper.constant(tolerance)
        {
            *slot = RootSlot::Tile { value, active };
        }
        if let RootSlot::Tile { value, active } = slot
            && !*active
            && crate::tree::Value::is_approx_equal(*value, background)
        {
            gone.push(key);
        }
    }
    for key in gone {
        root.remove_slot(key);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tools::level_set_sphere;

    fn bbox(a: [i32; 3], b: [i32; 3]) -> CoordBBox {
        CoordBBox {
            min: Coord::new(a[0], a[1], a[2]),
            max: Coord::new(b[0], b[1], b[2]),
        }
    }

    #[test]
    fn copy_to_dense_reads_every_voxel_in_both_layouts() {
        let g = level_set_sphere::<f32>(6.0, [0.3, -0.2, 0.1], 0.5, 3.0).unwrap();
        let b = bbox([-17, -9, -13], [14, 20, 3]);
        let d = b.dim().map(|v| v as usize);
        for layout in [DenseLayout::XMajor, DenseLayout::ZMajor] {
            let mut out = vec![f32::NAN; d[0] * d[1] * d[2] + 3];
            copy_to_dense(&g.tree, b, layout, &mut out).unwrap();
            for x in b.min.x..=b.max.x {
                for y in b.min.y..=b.max.y {
                    for z in b.min.z..=b.max.z {
                        let (i, j, k) = (
                            (x - b.min.x) as usize,
                            (y - b.min.y) as usize,
                            (z - b.min.z) as usize,
                        );
                        let o = match layout {
                            DenseLayout::XMajor => (i * d[1] + j) * d[2] + k,
                            DenseLayout::ZMajor => (k * d[1] + j) * d[0] + i,
                        };
                        assert_eq!(out[o], g.tree.get_value(Coord::new(x, y, z)));
                    }
                }
            }
            assert!(out[out.len() - 3..].iter().all(|v| v.is_nan()));
        }
    }

    #[test]
    fn refusals() {
        let g = Tree::<Upper<f64>>::new(0.0);
        let mut out = vec![0.0; 7];
        assert_eq!(
            copy_to_dense(
                &g,
                bbox([0, 0, 0], [1, 1, 1]),
                DenseLayout::XMajor,
                &mut out
            ),
            Err(DenseError::TooSmall { needed: 8, len: 7 })
        );
        assert_eq!(
            copy_to_dense(
                &g,
                bbox([0, 0, 0], [-1, 1, 1]),
                DenseLayout::XMajor,
                &mut out
            ),
            Err(DenseError::EmptyBox)
        );
    }

    #[test]
    fn round_trip_sparsifies() {
        let g = level_set_sphere::<f64>(12.0, [0.3, -0.2, 0.1], 0.5, 3.0).unwrap();
        let b = g.tree.active_bbox().unwrap();
        let d = b.dim().map(|v| v as usize);
        for layout in [DenseLayout::XMajor, DenseLayout::ZMajor] {
            let mut out = vec![0.0; d[0] * d[1] * d[2]];
            copy_to_dense(&g.tree, b, layout, &mut out).unwrap();
            let mut t = Tree::<Upper<f64>>::new(g.tree.background());
            copy_from_dense(&mut t, b, layout, &out, 0.0).unwrap();
            // Every value the same; the background voxels inactive.
            for v in g.tree.iter_value_on() {
                assert_eq!(t.get_value(v.coord), v.value);
                assert!(t.is_value_on(v.coord));
            }
            assert_eq!(
                t.get_value(Coord::new(0, 0, 0)),
                g.tree.get_value(Coord::new(0, 0, 0))
            );
            // The interior is one value -background: active tiles, not leaves.
            assert!(t.leaf_count() <= g.tree.leaf_count());
            assert!(t.iter_value_on().any(|v| v.level == 1));
        }
    }
}
