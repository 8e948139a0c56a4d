//! Hierarchical signed flood fill (OpenVDB's `tools::signedFloodFill`): the sign of the
//! active narrow band is propagated into every inactive voxel and tile, which become
//! `-|inside|` where the band says "inside" and `+|outside|` elsewhere.
//!
//! Bottom-up, each node after its children (children in parallel): a leaf scans its
//! voxels in x-major order carrying the sign of the last active voxel met along z (reset
//! at each y row from the row's first voxel, at each x plane from the plane's first); an
//! internal node does the same over its slots with each child's last value, writing
//! every tile slot at once; the root fills the gaps between children along z-scanlines
//! with inside tiles when both neighbours end inside. Exactly OpenVDB's scan order and
//! rules, so the results compare value for value.

use rayon::prelude::*;

use crate::math::Coord;
use crate::tree::{InternalNode, Leaf, LeafNode, RootSlot, Tree, Value};

use super::prune::PruneNode;

/// Signed value types (those a level set or signed distance field can hold).
pub trait SignedValue: Value + PartialOrd {
    /// |self|.
    fn abs(self) -> Self;
    /// `self < 0` (false for NaN), OpenVDB's `math::isNegative`.
    #[inline]
    fn is_negative(self) -> bool {
        self < Self::default()
    }
}

macro_rules! signed_value {
    ($($t:ty),*) => {$(
        impl SignedValue for $t {
            #[inline]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
        }
    )*};
}
signed_value!(f32, f64);

impl SignedValue for i32 {
    #[inline]
    fn abs(self) -> Self {
        self.wrapping_abs()
    }
}

impl SignedValue for i64 {
    #[inline]
    fn abs(self) -> Self {
        self.wrapping_abs()
    }
}

/// The per-level flood fill, implemented for leaves and internal nodes; see the module
/// documentation.
pub trait FloodFillNode: PruneNode<Value: SignedValue> {
    /// Writes `inside` or `outside` into every inactive value of this subtree (the tile
    /// slots of internal nodes: every slot without a child, whatever its state).
    fn signed_flood_fill(&mut self, outside: Self::Value, inside: Self::Value);
}

impl<T: SignedValue, const LOG2: u32, const SIZE: usize, const WORDS: usize> FloodFillNode
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    fn signed_flood_fill(&mut self, outside: T, inside: T) {
        let mask: [u64; WORDS] = self.value_mask_words().try_into().expect("WORDS words");
        let on = |i: usize| mask[i >> 6] >> (i & 63) & 1 != 0;
        let Some(first) = (0..WORDS)
            .find(|&w| mask[w] != 0)
            .map(|w| w * 64 + mask[w].trailing_zeros() as usize)
        else {
            let v = if self.value_at(0).is_negative() {
                inside
            } else {
                outside
            };
            for i in 0..SIZE {
                self.set_value_at(i, v);
            }
            return;
        };
        let dim = 1usize << LOG2;
        let mut x_in = self.value_at(first).is_negative();
        for x in 0..dim {
            let x00 = x << (2 * LOG2);
            if on(x00) {
                x_in = self.value_at(x00).is_negative();
            }
            let mut y_in = x_in;
            for y in 0..dim {
                let xy0 = x00 + (y << LOG2);
                if on(xy0) {
                    y_in = self.value_at(xy0).is_negative();
                }
                let mut z_in = y_in;
                for xyz in xy0..xy0 + dim {
                    if on(xyz) {
                        z_in = self.value_at(xyz).is_negative();
                    } else {
                        self.set_value_at(xyz, if z_in { inside } else { outside });
                    }
                }
            }
        }
    }
}

impl<C: FloodFillNode, const LOG2: u32, const WORDS: usize> FloodFillNode
    for InternalNode<C, LOG2, WORDS>
{
    fn signed_flood_fill(&mut self, outside: C::Value, inside: C::Value) {
        let children: Vec<&mut C> = self.children_mut().collect();
        children
            .into_par_iter()
            .for_each(|child| child.signed_flood_fill(outside, inside));
        let pick = |neg: bool| if neg { inside } else { outside };
        let Some(first) = self.child_mask().iter_on().next() else {
            let v = pick(self.tile(0).0.is_negative());
            for i in 0..Self::SIZE {
                let active = self.value_mask().is_on(i);
                self.set_tile(i, v, active);
            }
            return;
        };
        let last_neg = |node: &Self, i: usize| node.child(i).map(|c| c.last_value().is_negative());
        let dim = 1usize << LOG2;
        let mut x_in = self.child(first).map(|c| c.first_value().is_negative()) == Some(true);
        for x in 0..dim {
            let x00 = x << (2 * LOG2);
            if let Some(neg) = last_neg(self, x00) {
                x_in = neg;
            }
            let mut y_in = x_in;
            for y in 0..dim {
                let xy0 = x00 + (y << LOG2);
                if let Some(neg) = last_neg(self, xy0) {
                    y_in = neg;
                }
                let mut z_in = y_in;
                for xyz in xy0..xy0 + dim {
                    match last_neg(self, xyz) {
                        Some(neg) => z_in = neg,
                        None => {
                            let active = self.value_mask().is_on(xyz);
                            self.set_tile(xyz, pick(z_in), active);
                        }
                    }
                }
            }
        }
    }
}

/// Flood-fills `tree` with the signs of its active values: inactive values become
/// `-|background|` inside and `+|background|` outside, and the background `|background|`
/// (OpenVDB's `tools::signedFloodFill`). For closed narrow-band level sets.
pub fn signed_flood_fill<C: FloodFillNode>(tree: &mut Tree<C>) {
    let v = tree.background();
    signed_flood_fill_with_values(tree, v, v.negative());
}

/// [`signed_flood_fill`] writing `+|outside|` outside and `-|inside|` inside; the
/// background becomes `+|outside|` (OpenVDB's `tools::signedFloodFillWithValues`).
pub fn signed_flood_fill_with_values<C: FloodFillNode>(
    tree: &mut Tree<C>,
    outside: C::Value,
    inside: C::Value,
) {
    let (outside, inside) = (outside.abs(), inside.abs().negative());
    let root = tree.root_mut();
    let mut children: Vec<(Coord, &mut C)> = root
        .entries_mut()
        .into_iter()
        .filter_map(|(key, slot)| match slot {
            RootSlot::Child(child) => Some((key, &mut **child)),
            RootSlot::Tile { .. } => None,
        })
        .collect();
    children
        .par_iter_mut()
        .for_each(|(_, child)| child.signed_flood_fill(outside, inside));
    // Gaps between children on one z-scanline whose facing ends are both inside.
    let dim = C::DIM as i32;
    let mut gaps = Vec::new();
    for pair in children.windows(2) {
        let ((a, na), (b, nb)) = (&pair[0], &pair[1]);
        let d = *b - *a;
        if d.x != 0 || d.y != 0 || d.z == dim {
            continue;
        }
        if na.last_value().is_negative() && nb.first_value().is_negative() {
            gaps.push((*a, *b));
        }
    }
    drop(children);
    for (a, b) in gaps {
        let mut z = a.z as i64 + dim as i64;
        while z != b.z as i64 {
            let key = Coord::new(a.x, a.y, z as i32);
            root.insert_slot(
                key,
                RootSlot::Tile {
                    value: inside,
                    active: false,
                },
            );
            z += dim as i64;
        }
    }
    root.set_background_only(outside);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tools::narrow_band_sphere;

    #[test]
    fn every_inactive_interior_value_is_negative() {
        let (r, w) = (21.5f32, 3.0f32);
        let mut t = narrow_band_sphere(r, w);
        signed_flood_fill(&mut t);
        for item in t.iter_value_off() {
            let c = item.coord.to_dvec3() + glam::DVec3::splat(item.dim as f64 / 2.0 - 0.5);
            let inside = c.length() < r as f64;
            assert_eq!(item.value, if inside { -w } else { w }, "{:?}", item);
        }
        // Voxels deep inside, outside any leaf, read -background through tiles.
        assert_eq!(t.probe_value(Coord::new(0, 0, 0)), (-w, false));
        assert_eq!(t.probe_value(Coord::new(100, 0, 0)), (w, false));
    }

    #[test]
    fn root_gaps_between_inside_children_are_filled() {
        // Two upper nodes on one z-scanline, 3 regions apart, both ending inside.
        let mut t = crate::tree::Tree543::<f32>::new(1.0);
        use crate::tree::ValueWrite;
        t.set_value(Coord::new(0, 0, 4095), -0.5);
        t.set_value(Coord::new(0, 0, 4 * 4096), -0.5);
        signed_flood_fill(&mut t);
        assert_eq!(t.probe_value(Coord::new(0, 0, 2 * 4096 + 5)), (-1.0, false));
        assert_eq!(t.probe_value(Coord::new(0, 0, 3 * 4096 + 5)), (-1.0, false));
        assert_eq!(t.probe_value(Coord::new(0, 4096, 0)), (1.0, false));
    }
}
