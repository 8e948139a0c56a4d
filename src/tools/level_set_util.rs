//! Level sets turned into other volumes (OpenVDB's `tools/LevelSetUtil.h`):
//!
//! - [`sdf_to_fog_volume`]: the interior of a signed distance field as a fog volume, a
//!   linear ramp from 0 at the surface to 1 at the cutoff distance inside, 1 in the
//!   interior tiles, 0 (inactive, the new background) outside, as `tools::sdfToFogVolume`;
//! - [`sdf_interior_mask`]: a bool grid, true and active where the field is below an
//!   isovalue, as `tools::sdfInteriorMask`.
//!
//! Both keep the nodes OpenVDB's versions keep (the fog rewrites them in place, the mask
//! builds a new tree), so that they agree with it node for node, quirks included:
//!
//! - a leaf survives only if it keeps an active voxel, an internal node only if a leaf
//!   under it survives;
//! - the tiles of the new internal nodes are decided by the input's value at the tile's
//!   origin (fog: with the input's leaves counted as inactive background, as OpenVDB
//!   reads the input after taking its leaves), so a lower node of tiles alone becomes one
//!   tile of the upper node, by the value at its first voxel;
//! - the fog keeps the input's negative root tiles (as active tiles of 1); the interior
//!   mask drops every root tile;
//! - the fog's cutoff is clamped to the most negative value of the band: the minimum over
//!   the lower nodes' tiles, and over the leaves' voxels (active or not) only if that
//!   minimum is positive.

use rayon::prelude::*;

use crate::tree::{Grid, Leaf, Leaf3, LeafBuffer, Lower, Node, RootSlot, Tree, Upper};

use super::level_set::LevelSetValue;

/// Floating-point values of a fog volume (f32, f64), with the largest finite value that
/// OpenVDB uses as the default cutoff (`lsutilGridMax`).
pub trait FogValue: LevelSetValue {
    /// The largest finite value of the type.
    const MAX: Self;
}

impl FogValue for f32 {
    const MAX: f32 = f32::MAX;
}

impl FogValue for f64 {
    const MAX: f64 = f64::MAX;
}

/// `std::min(a, b)` of C++: `b < a ? b : a`.
#[inline(always)]
fn cpp_min<T: PartialOrd>(a: T, b: T) -> T {
    if b < a { b } else { a }
}

/// The smallest tile value of the lower nodes of `tree` (OpenVDB's `FindMinTileValue`
/// over the first internal level), `T::MAX` if there is none.
fn min_lower_tile<T: FogValue>(lowers: &[&Lower<T>]) -> T {
    lowers
        .par_iter()
        .map(|lower| {
            let mut m = T::MAX;
            for i in 0..Lower::<T>::SIZE {
                if !lower.child_mask().is_on(i) {
                    m = cpp_min(m, lower.tile(i).0);
                }
            }
            m
        })
        .reduce(|| T::MAX, cpp_min)
}

/// The smallest voxel value, active or not, of every leaf of `lowers`.
fn min_voxel<T: FogValue>(lowers: &[&Lower<T>]) -> T {
    lowers
        .par_iter()
        .map(|lower| {
            let mut m = T::MAX;
            for leaf in lower.children() {
                for i in 0..Leaf3::<T>::SIZE {
                    m = cpp_min(m, leaf.value_at(i));
                }
            }
            m
        })
        .reduce(|| T::MAX, cpp_min)
}

/// The lower nodes of `tree`, in storage order.
fn lowers_of<T: FogValue>(tree: &Tree<Upper<T>>) -> Vec<&Lower<T>> {
    let mut v = Vec::new();
    for (_, slot) in tree.root().entries() {
        if let RootSlot::Child(upper) = slot {
            v.extend(upper.children());
        }
    }
    v
}

/// Turns the level-set leaf `leaf` into its fog leaf in place: `0` where the field is
/// positive, `phi * weight` elsewhere, active where that is positive. Returns whether a
/// voxel is active.
fn fog_leaf<T: FogValue>(leaf: &mut Leaf3<T>, weight: T) -> bool {
    let zero = T::default();
    let mut words = [0u64; 8];
    let values = leaf
        .buffer_mut()
        .as_mut_slice()
        .expect("float leaves store one value per voxel");
    for (word, chunk) in words.iter_mut().zip(values.chunks_exact_mut(64)) {
        for (bit, v) in chunk.iter_mut().enumerate() {
            let f = if *v > zero { zero } else { *v * weight };
            *v = f;
            *word |= u64::from(f > zero) << bit;
        }
    }
    *leaf.value_mask_mut().words_mut() = words;
    words.iter().any(|&w| w != 0)
}

/// The fog tile of a level-set tile (or a dropped node) of value `v`: active 1 inside,
/// inactive 0 elsewhere.
fn fog_tile<T: FogValue>(v: T) -> (T, bool) {
    if v < T::default() {
        (T::from_f32(1.0), true)
    } else {
        (T::default(), false)
    }
}

/// Turns `lower` into its fog node in place: leaves without an active voxel become the
/// tile of the background, tiles become [`fog_tile`]s. Returns `None` if a leaf survives,
/// else the input's value at the node's origin with its leaves taken (the background
/// where a leaf was), which decides the tile that replaces the node.
fn fog_lower<T: FogValue>(lower: &mut Lower<T>, weight: T, background: T) -> Option<T> {
    let origin_value = if lower.child_mask().is_on(0) {
        background
    } else {
        lower.tile(0).0
    };
    let mut any = false;
    for i in 0..Lower::<T>::SIZE {
        let value = match lower.child_mut(i) {
            Some(leaf) => {
                if fog_leaf(leaf, weight) {
                    any = true;
                    continue;
                }
                background
            }
            None => lower.tile(i).0,
        };
        let (v, on) = fog_tile(value);
        lower.set_tile(i, v, on);
    }
    (!any).then_some(origin_value)
}

/// Turns the level set `grid` into a fog volume in place, as OpenVDB's
/// `tools::sdfToFogVolume(grid, cutoff)`: the interior band becomes the linear ramp
/// `phi / -|cutoff|` (0 at the surface, 1 at `-|cutoff|`; beyond, where a given cutoff is
/// narrower than the band, above 1 as in OpenVDB), active where positive; the interior
/// tiles become active tiles of 1; everything else becomes inactive 0, the new
/// background. The cutoff is clamped to the band's most negative value, so
/// [`FogValue::MAX`] (OpenVDB's default) ramps across the whole interior band. The grid's
/// class becomes "fog volume"; transform, name and other metadata stay.
///
/// The leaves are rewritten where they are (OpenVDB moves them into a new tree); runs in
/// parallel over the lower nodes; the result is the same at any thread count.
pub fn sdf_to_fog_volume<T: FogValue>(grid: &mut Grid<T>, cutoff: T) {
    let zero = T::default();
    let background = grid.tree.background();
    let lowers = lowers_of(&grid.tree);
    let mut min = min_lower_tile(&lowers);
    if min > zero {
        min = cpp_min(min, min_voxel(&lowers));
    }
    drop(lowers);
    let mut cutoff = -cutoff.abs();
    if min > cutoff {
        cutoff = min;
    }
    let weight = T::from_f32(1.0) / cutoff;

    let root = grid.tree.root_mut();
    let mut gone = Vec::new();
    let mut uppers = Vec::new();
    for (key, slot) in root.entries_mut() {
        match slot {
            RootSlot::Tile { value, active } => {
                if *value < zero {
                    (*value, *active) = fog_tile(*value);
                } else {
                    gone.push(key);
                }
            }
            RootSlot::Child(upper) => uppers.push((key, &mut **upper)),
        }
    }
    let dropped: Vec<Option<T>> = uppers
        .iter_mut()
        .flat_map(|(_, upper)| upper.children_mut())
        .collect::<Vec<_>>()
        .into_par_iter()
        .map(|lower| fog_lower(lower, weight, background))
        .collect();
    let mut dropped = dropped.into_iter();
    for (key, upper) in uppers {
        let mut any = false;
        for i in 0..Upper::<T>::SIZE {
            let value = if upper.child_mask().is_on(i) {
                match dropped.next().expect("one result per lower node") {
                    None => {
                        any = true;
                        continue;
                    }
                    Some(origin_value) => origin_value,
                }
            } else {
                upper.tile(i).0
            };
            let (v, on) = fog_tile(value);
            upper.set_tile(i, v, on);
        }
        if !any {
            gone.push(key);
        }
    }
    for key in gone {
        root.remove_slot(key);
    }
    root.set_background_only(zero);
    grid.metadata.insert("class", "fog volume");
}

/// The mask leaf of `leaf`: true and active where its value (active or not) is below
/// `iso`, if anywhere.
fn mask_leaf<T: FogValue>(leaf: &Leaf3<T>, iso: T) -> Option<Box<Leaf3<bool>>> {
    let mut out = Box::new(Leaf3::<bool>::new_filled(leaf.origin(), false, false));
    let mut any = false;
    for i in 0..Leaf3::<T>::SIZE {
        if leaf.value_at(i) < iso {
            out.set_value_at(i, true);
            out.set_active_at(i, true);
            any = true;
        }
    }
    any.then_some(out)
}

/// The value of a lower node at its origin.
fn lower_origin_value<T: FogValue>(lower: &Lower<T>) -> T {
    match lower.child(0) {
        Some(leaf) => leaf.value_at(0),
        None => lower.tile(0).0,
    }
}

/// The mask lower node of `lower`, if one of its leaves has a voxel below `iso`.
fn mask_lower<T: FogValue>(lower: &Lower<T>, iso: T) -> Option<Box<Lower<bool>>> {
    let mut out = Box::new(Lower::<bool>::new_filled(lower.origin(), false, false));
    let mut any = false;
    for i in 0..Lower::<T>::SIZE {
        let value = match lower.child(i) {
            Some(leaf) => match mask_leaf(leaf, iso) {
                Some(m) => {
                    out.set_child(i, m);
                    any = true;
                    continue;
                }
                None => leaf.value_at(0),
            },
            None => lower.tile(i).0,
        };
        if value < iso {
            out.set_tile(i, true, true);
        }
    }
    any.then_some(out)
}

/// The interior of the level set `grid` as a bool grid, as OpenVDB's
/// `tools::sdfInteriorMask(grid, iso)`: true and active at every voxel (active or not)
/// below `iso` (clamped to `background - tolerance`, 1e-8 for float and 1e-15 for double,
/// so that the mask stays finite), and at the tiles of the internal nodes whose value at
/// their origin is below it; elsewhere false and inactive. Root tiles are dropped, as in
/// OpenVDB. The mask has the grid's transform, no name and no metadata.
///
/// Runs in parallel over the lower nodes; the result is the same at any thread count.
pub fn sdf_interior_mask<T: FogValue>(grid: &Grid<T>, iso: T) -> Grid<bool> {
    let tree = &grid.tree;
    // OpenVDB computes `background - tolerance` in the value type.
    let iso = cpp_min(iso, tree.background() - T::from_f64(T::TOLERANCE));
    let mut mask = Grid::<bool>::new(false);
    mask.transform = grid.transform;
    for (key, slot) in tree.root().entries() {
        let RootSlot::Child(upper) = slot else {
            continue;
        };
        let slots: Vec<usize> = (0..Upper::<T>::SIZE)
            .filter(|&i| upper.child_mask().is_on(i))
            .collect();
        let built: Vec<Option<Box<Lower<bool>>>> = slots
            .par_iter()
            .map(|&i| mask_lower(upper.child(i).unwrap(), iso))
            .collect();
        if built.iter().all(Option::is_none) {
            continue;
        }
        let mut out = Box::new(Upper::<bool>::new_filled(upper.origin(), false, false));
        let mut built = slots.into_iter().zip(built).peekable();
        for i in 0..Upper::<T>::SIZE {
            let value = match built.next_if(|(j, _)| *j == i) {
                Some((_, Some(lower))) => {
                    out.set_child(i, lower);
                    continue;
                }
                Some((_, None)) => lower_origin_value(upper.child(i).unwrap()),
                None => upper.tile(i).0,
            };
            if value < iso {
                out.set_tile(i, true, true);
            }
        }
        mask.tree.root_mut().insert_slot(key, RootSlot::Child(out));
    }
    mask
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Coord;
    use crate::tools::level_set_sphere;

    fn sphere<T: LevelSetValue>(r: f32) -> Grid<T> {
        level_set_sphere::<T>(r, [1.5, -2.0, 0.25], 0.5, 3.0).unwrap()
    }

    #[test]
    fn fog_ramps_across_the_interior_band() {
        let ls = sphere::<f32>(12.0);
        let mut fog = ls.clone();
        sdf_to_fog_volume(&mut fog, f32::MAX);
        assert_eq!(fog.metadata.get_str("class"), Some("fog volume"));
        assert_eq!(fog.tree.background(), 0.0);
        let min = ls
            .tree
            .iter_value_all()
            .map(|v| v.value)
            .fold(f32::MAX, f32::min);
        let mut max = 0.0f32;
        for v in fog.tree.iter_value_on() {
            let phi = ls.tree.get_value(v.coord);
            assert!(v.value > 0.0 && v.value <= 1.0, "{v:?}");
            if v.level == 0 {
                assert_eq!(v.value, phi * (1.0 / min));
            }
            max = max.max(v.value);
        }
        assert_eq!(max, 1.0);
        // The centre is inside: value 1 (in a voxel or a tile).
        assert_eq!(fog.tree.get_value(Coord::new(3, -4, 0)), 1.0);
        // Outside: 0, inactive.
        assert_eq!(fog.tree.probe_value(Coord::new(40, 0, 0)), (0.0, false));
    }

    #[test]
    fn fog_with_a_narrow_cutoff_goes_above_one() {
        let mut fog = sphere::<f64>(8.0);
        sdf_to_fog_volume(&mut fog, 0.5);
        let max = fog
            .tree
            .iter_value_on()
            .map(|v| v.value)
            .fold(0.0, f64::max);
        assert!(max > 1.0);
    }

    #[test]
    fn interior_mask_is_the_negative_voxels() {
        let ls = sphere::<f32>(10.0);
        let mask = sdf_interior_mask(&ls, 0.0);
        assert_eq!(mask.transform, ls.transform);
        for v in ls.tree.iter_value_all().filter(|v| v.level == 0) {
            let (m, on) = mask.tree.probe_value(v.coord);
            assert_eq!(m, v.value < 0.0, "{v:?}");
            assert_eq!(on, v.value < 0.0);
        }
        assert!(mask.tree.get_value(Coord::new(3, -4, 0)));
        assert!(!mask.tree.get_value(Coord::new(40, 0, 0)));
    }

    #[test]
    fn same_at_one_and_two_threads() {
        let ls = sphere::<f32>(20.0);
        let run = |n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
                .install(|| {
                    let mut fog = ls.clone();
                    sdf_to_fog_volume(&mut fog, f32::MAX);
                    (fog, sdf_interior_mask(&ls, 0.0))
                })
        };
        let (a, b) = (run(1), run(2));
        assert!(a.0.tree == b.0.tree && a.1.tree == b.1.tree);
    }
}
