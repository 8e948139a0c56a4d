//! A level set's background changed with its inactive values (OpenVDB's
//! `tools::changeLevelSetBackground` / `changeAsymmetricLevelSetBackground`): every
//! inactive voxel and every tile becomes `inside` if negative and `outside` otherwise,
//! as level-set tools do when they widen or narrow the band.

use rayon::prelude::*;

use crate::tree::{InternalNode, Leaf, LeafNode, Node, RootSlot, Tree};

use super::flood_fill::SignedValue;
use super::prune::PruneError;

/// The per-level rewrite, for leaves and internal nodes.
pub trait ChangeBackgroundNode: Node<Value: SignedValue> + Send {
    /// Rewrites by sign every inactive voxel of a leaf, every tile slot of an internal
    /// node (whatever its state, as OpenVDB), recursively.
    fn change_level_set_background(&mut self, outside: Self::Value, inside: Self::Value);
}

impl<T: SignedValue, const LOG2: u32, const SIZE: usize, const WORDS: usize> ChangeBackgroundNode
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    fn change_level_set_background(&mut self, outside: T, inside: T) {
        for i in 0..SIZE {
            if !self.value_mask().is_on(i) {
                let v = self.value_at(i);
                self.set_value_at(i, if v.is_negative() { inside } else { outside });
            }
        }
    }
}

impl<C: ChangeBackgroundNode, const LOG2: u32, const WORDS: usize> ChangeBackgroundNode
    for InternalNode<C, LOG2, WORDS>
{
    fn change_level_set_background(&mut self, outside: C::Value, inside: C::Value) {
        for i in 0..Self::SIZE {
            if !self.child_mask().is_on(i) {
                let (v, on) = self.tile(i);
                self.set_tile(i, if v.is_negative() { inside } else { outside }, on);
            }
        }
        let children: Vec<&mut C> = self.children_mut().collect();
        children
            .into_par_iter()
            .for_each(|c| c.change_level_set_background(outside, inside));
    }
}

/// Makes `outside` the background of the level set `tree` and rewrites its inactive
/// values and tiles: negative ones become `inside`, the others `outside`. Fails, changing
/// nothing, if `outside` is negative or `inside` is not.
pub fn change_level_set_background<C: ChangeBackgroundNode>(
    tree: &mut Tree<C>,
    outside: C::Value,
    inside: C::Value,
) -> Result<(), PruneError> {
    if outside.is_negative() {
        return Err(PruneError::NegativeOutside);
    }
    if !inside.is_negative() {
        return Err(PruneError::NonNegativeInside);
    }
    let root = tree.root_mut();
    let children: Vec<&mut C> = root
        .entries_mut()
        .into_iter()
        .filter_map(|(_, slot)| match slot {
            RootSlot::Child(child) => Some(&mut **child),
            RootSlot::Tile {
                value,
                active: false,
            } => {
                *value = if value.is_negative() { inside } else { outside };
                None
            }
            RootSlot::Tile { .. } => None,
        })
        .collect();
    children
        .into_par_iter()
        .for_each(|c| c.change_level_set_background(outside, inside));
    root.set_background_only(outside);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Coord;
    use crate::tools::level_set_sphere;

    #[test]
    fn inactive_values_and_tiles_follow_their_sign() {
        let mut g = level_set_sphere::<f32>(10.0, [0.0; 3], 1.0, 3.0).unwrap();
        let before: Vec<(Coord, f32)> =
            g.tree.iter_value_on().map(|v| (v.coord, v.value)).collect();
        change_level_set_background(&mut g.tree, 4.0, -4.0).unwrap();
        assert_eq!(g.tree.background(), 4.0);
        // Active values are untouched; inactive ones are +-4 by their old sign.
        for (c, v) in &before {
            assert_eq!(g.tree.probe_value(*c), (*v, true));
        }
        assert_eq!(g.tree.get_value(Coord::new(0, 0, 0)), -4.0);
        assert_eq!(g.tree.get_value(Coord::new(100, 0, 0)), 4.0);
        assert_eq!(g.tree.get_value(Coord::new(0, 14, 0)), 4.0);
        assert!(change_level_set_background(&mut g.tree, -1.0, -4.0).is_err());
        assert!(change_level_set_background(&mut g.tree, 1.0, 0.0).is_err());
    }
}
