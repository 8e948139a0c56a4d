//! Clipping a grid by a world-space box or by the active voxels of a mask (OpenVDB's
//! `tools::clip` of `tools/Clip.h`), node for node as OpenVDB 10 does it:
//!
//! 1. the grid's topology becomes a mask (its active voxels and active tiles; every leaf,
//!    even one without active voxels); for a level set, every voxel and tile inside
//!    (negative) is added, tiles by their value at their origin;
//! 2. that mask is intersected with the clip mask (keep the interior) or the clip mask is
//!    subtracted from it (keep the exterior);
//! 3. the output gets a leaf for every leaf of the mask, where the mask is on the input's
//!    value and state, elsewhere the inactive background; and its internal nodes' tiles
//!    whose origin the mask covers take the input's value there, inactive (as OpenVDB,
//!    which writes the value but not the state: active tiles come out inactive).
//!
//! The box is turned into index space by its 8 corners, and covers the voxels from
//! `floor` of the lowest corner to `floor` of the highest (OpenVDB's `calculateBounds`).
//! A mask grid with another transform than the grid's is refused: OpenVDB resamples it
//! first, which this module does not do.

use glam::DVec3;

use crate::math::{Coord, CoordBBox};
use crate::tree::{Grid, Leaf, Lower, Node, RootSlot, Tree, Upper, Value, ValueMask};

use super::flood_fill::SignedValue;
use super::topology::{topology_difference, topology_intersection, topology_union};

/// Why a clip was refused.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum ClipError {
    /// A world box corner is not finite, or min is above max.
    BadBox,
    /// The box in index space reaches beyond the 32-bit coordinate range.
    TooLarge,
    /// The mask's transform differs from the grid's.
    TransformMismatch,
}

impl std::fmt::Display for ClipError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ClipError::BadBox => f.write_str("the clip box must be finite with min at most max"),
            ClipError::TooLarge => f.write_str("the clip box is beyond the index range"),
            ClipError::TransformMismatch => {
                f.write_str("the clip mask's transform differs from the grid's")
            }
        }
    }
}

impl std::error::Error for ClipError {}

type MaskTree = Tree<Upper<ValueMask>>;

/// The index-space voxels of the world box `[min, max]` (OpenVDB's `calculateBounds`,
/// then `floor` of both corners).
pub fn world_box_to_index<T: Value>(
    grid: &Grid<T>,
    min: DVec3,
    max: DVec3,
) -> Result<CoordBBox, ClipError> {
    if !(min.is_finite() && max.is_finite() && min.cmple(max).all()) {
        return Err(ClipError::BadBox);
    }
    let corner = |i: usize| {
        DVec3::new(
            if i & 1 != 0 { max.x } else { min.x },
            if i & 2 != 0 { max.y } else { min.y },
            if i & 4 != 0 { max.z } else { min.z },
        )
    };
    let first = grid.transform.world_to_index(corner(0));
    let (mut lo, mut hi) = (first, first);
    for i in 1..8 {
        let p = grid.transform.world_to_index(corner(i));
        lo = lo.min(p);
        hi = hi.max(p);
    }
    let (lo, hi) = (lo.floor(), hi.floor());
    let range = i32::MIN as f64..=i32::MAX as f64;
    if !(lo.to_array().iter().chain(hi.to_array().iter())).all(|v| range.contains(v)) {
        return Err(ClipError::TooLarge);
    }
    Ok(CoordBBox {
        min: Coord::new(lo.x as i32, lo.y as i32, lo.z as i32),
        max: Coord::new(hi.x as i32, hi.y as i32, hi.z as i32),
    })
}

/// The part of `grid` inside (`keep_interior`) or outside the world box `[min, max]`, as
/// OpenVDB's `tools::clip(grid, bbox, keepInterior)`: a new grid with `grid`'s
/// transform, name and metadata (see the module docs for the rules).
pub fn clip_box<T: SignedValue>(
    grid: &Grid<T>,
    min: DVec3,
    max: DVec3,
    keep_interior: bool,
) -> Result<Grid<T>, ClipError> {
    let region = world_box_to_index(grid, min, max)?;
    let mut clip = MaskTree::new(ValueMask);
    clip.fill(&region, ValueMask, true)
        .map_err(|_| ClipError::TooLarge)?;
    Ok(clip_tree(grid, &clip, keep_interior))
}

/// The part of `grid` where `mask` is active (`keep_interior`) or not, as OpenVDB's
/// `tools::clip(grid, mask, keepInterior)` for a mask with the grid's transform.
pub fn clip_mask<T: SignedValue, M: Value>(
    grid: &Grid<T>,
    mask: &Grid<M>,
    keep_interior: bool,
) -> Result<Grid<T>, ClipError> {
    if mask.transform != grid.transform {
        return Err(ClipError::TransformMismatch);
    }
    let mut clip = MaskTree::new(ValueMask);
    topology_union(&mut clip, &mask.tree);
    Ok(clip_tree(grid, &clip, keep_interior))
}

/// OpenVDB's `clip_internal::doClip`.
fn clip_tree<T: SignedValue>(grid: &Grid<T>, clip: &MaskTree, keep_interior: bool) -> Grid<T> {
    let tree = &grid.tree;
    let mut mask = MaskTree::new(ValueMask);
    topology_union(&mut mask, tree);
    if grid.metadata.get_str("class") == Some("level set") {
        add_interior(&mut mask, tree);
    }
    if keep_interior {
        topology_intersection(&mut mask, clip);
    } else {
        topology_difference(&mut mask, clip);
    }

    let mut out = Tree::<Upper<T>>::new(tree.background());
    {
        let mut acc = tree.read_accessor();
        for m in mask.leaves() {
            let origin = m.origin();
            let leaf = out.touch_leaf(origin);
            let words = m.value_mask_words();
            match acc.probe_leaf(origin) {
                Some(r) => {
                    for i in 0..512 {
                        if words[i >> 6] >> (i & 63) & 1 != 0 {
                            leaf.set_value_at(i, r.value_at(i));
                            leaf.set_active_at(i, r.is_on_at(i));
                        }
                    }
                }
                None => {
                    let (v, on) = acc.probe_value(origin);
                    for i in 0..512 {
                        if words[i >> 6] >> (i & 63) & 1 != 0 {
                            leaf.set_value_at(i, v);
                            leaf.set_active_at(i, on);
                        }
                    }
                }
            }
        }
    }
    // The tiles of the output's internal nodes that the mask covers at their origin.
    let mut mask_acc = mask.read_accessor();
    for (_, slot) in out.root_mut().entries_mut() {
        let RootSlot::Child(upper) = slot else {
            continue;
        };
        for i in 0..Upper::<T>::SIZE {
            match upper.child_mut(i) {
                Some(lower) => {
                    for j in 0..Lower::<T>::SIZE {
                        if !lower.child_mask().is_on(j) {
                            let c = lower.offset_to_origin(j);
                            if mask_acc.is_value_on(c) {
                                lower.set_tile(j, tree.get_value(c), false);
                            }
                        }
                    }
                }
                None => {
                    let c = upper.offset_to_origin(i);
                    if mask_acc.is_value_on(c) {
                        upper.set_tile(i, tree.get_value(c), false);
                    }
                }
            }
        }
    }
    Grid {
        tree: out,
        transform: grid.transform,
        name: grid.name.clone(),
        metadata: grid.metadata.clone(),
    }
}

/// Step 1 for level sets (OpenVDB's `MaskInteriorVoxels` and the tile pass): inactive
/// voxels of the mask's leaves and every tile become active where the level set is
/// negative (tiles: at their origin), inactive elsewhere.
fn add_interior<T: SignedValue>(mask: &mut MaskTree, tree: &Tree<Upper<T>>) {
    for m in mask.leaves_mut() {
        if let Some(r) = tree.probe_leaf(m.origin()) {
            for i in 0..512 {
                if !m.is_on_at(i) {
                    m.set_active_at(i, r.value_at(i).is_negative());
                }
            }
        }
    }
    let negative = |c: Coord| tree.get_value(c).is_negative();
    for (key, slot) in mask.root_mut().entries_mut() {
        match slot {
            RootSlot::Tile { active, .. } => *active = negative(key),
            RootSlot::Child(upper) => {
                for i in 0..Upper::<ValueMask>::SIZE {
                    match upper.child_mut(i) {
                        Some(lower) => {
                            for j in 0..Lower::<ValueMask>::SIZE {
                                if !lower.child_mask().is_on(j) {
                                    let c = lower.offset_to_origin(j);
                                    lower.set_tile(j, ValueMask, negative(c));
                                }
                            }
                        }
                        None => {
                            let c = upper.offset_to_origin(i);
                            upper.set_tile(i, ValueMask, negative(c));
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tools::level_set_sphere;

    #[test]
    fn box_keeps_the_inside_or_the_outside() {
        let g = level_set_sphere::<f32>(6.0, [0.3, -0.2, 0.1], 0.5, 3.0).unwrap();
        let (lo, hi) = (DVec3::new(-2.0, -10.0, -10.0), DVec3::new(10.0, 10.0, 10.0));
        let inside = clip_box(&g, lo, hi, true).unwrap();
        let outside = clip_box(&g, lo, hi, false).unwrap();
        let region = world_box_to_index(&g, lo, hi).unwrap();
        assert_eq!(region.min, Coord::new(-4, -20, -20));
        for v in g.tree.iter_value_on() {
            let (a, b) = (
                inside.tree.is_value_on(v.coord),
                outside.tree.is_value_on(v.coord),
            );
            assert_eq!(a, region.contains(v.coord), "{v:?}");
            assert_eq!(b, !region.contains(v.coord), "{v:?}");
            assert_eq!(
                if a {
                    inside.tree.get_value(v.coord)
                } else {
                    outside.tree.get_value(v.coord)
                },
                v.value
            );
        }
        assert_eq!(inside.metadata, g.metadata);
        assert!(clip_box(&g, hi, lo, true).is_err());
    }

    #[test]
    fn mask_clips_by_its_active_voxels() {
        let g = level_set_sphere::<f64>(5.0, [0.0; 3], 0.5, 3.0).unwrap();
        let mut m = Grid::<bool>::new(false);
        m.transform = g.transform;
        let region = CoordBBox {
            min: Coord::new(0, -20, -20),
            max: Coord::new(20, 20, 20),
        };
        m.tree.fill(&region, true, true).unwrap();
        let kept = clip_mask(&g, &m, true).unwrap();
        for v in g.tree.iter_value_on() {
            assert_eq!(kept.tree.is_value_on(v.coord), v.coord.x >= 0);
        }
        let mut other = m.clone();
        other.transform = crate::math::Transform::from_voxel_size(1.0).unwrap();
        assert_eq!(
            clip_mask(&g, &other, true).err(),
            Some(ClipError::TransformMismatch)
        );
    }
}
