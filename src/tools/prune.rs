//! Pruning variants beyond the tolerance prune of [`Tree::prune`]: nodes whose values are
//! all inactive become inactive tiles, of the background ([`prune_inactive`]), of a given
//! value ([`prune_inactive_with_value`]) or, for level sets, of +-background by the sign
//! of the node's first value ([`prune_level_set`]) — OpenVDB's `tools::pruneInactive`,
//! `pruneInactiveWithValue` and `pruneLevelSet`.
//!
//! Bottom-up as OpenVDB's node manager runs them: the children of a node are pruned (in
//! parallel) before the node looks at them, so a node whose children all became inactive
//! tiles is itself replaced. At the root, inactive tiles equal to the background are
//! dropped afterwards.

use rayon::prelude::*;

use crate::tree::{InternalNode, Leaf, LeafNode, Node, RootNode, RootSlot, Tree, Value};

use super::flood_fill::SignedValue;

/// The per-level operations of the pruning and flood-fill tools, implemented for leaves
/// and internal nodes of any branching; the root drives them.
pub trait PruneNode: Node {
    /// The value at the node's first offset (recursively through a child there), as
    /// OpenVDB's `getFirstValue`.
    fn first_value(&self) -> Self::Value;

    /// The value at the node's last offset (recursively), as OpenVDB's `getLastValue`.
    fn last_value(&self) -> Self::Value;

    /// True if the node has no children and no active value (OpenVDB's `isInactive`
    /// once its children have been pruned).
    fn is_empty_inactive(&self) -> bool;

    /// Replaces, bottom-up, every child with no active value by an inactive tile whose
    /// value `pick` chooses from the child's first value.
    fn prune_inactive_by<F: Fn(Self::Value) -> Self::Value + Sync>(&mut self, pick: &F);
}

impl<T: Value, const LOG2: u32, const SIZE: usize, const WORDS: usize> PruneNode
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    #[inline]
    fn first_value(&self) -> T {
        self.value_at(0)
    }

    #[inline]
    fn last_value(&self) -> T {
        self.value_at(SIZE - 1)
    }

    #[inline]
    fn is_empty_inactive(&self) -> bool {
        self.value_mask_words().iter().all(|&w| w == 0)
    }

    fn prune_inactive_by<F: Fn(T) -> T + Sync>(&mut self, _pick: &F) {}
}

impl<C: PruneNode, const LOG2: u32, const WORDS: usize> PruneNode for InternalNode<C, LOG2, WORDS> {
    fn first_value(&self) -> C::Value {
        match self.child(0) {
            Some(child) => child.first_value(),
            None => self.tile(0).0,
        }
    }

    fn last_value(&self) -> C::Value {
        let last = Self::SIZE - 1;
        match self.child(last) {
            Some(child) => child.last_value(),
            None => self.tile(last).0,
        }
    }

    fn is_empty_inactive(&self) -> bool {
        self.child_mask().is_all_off() && self.value_mask().is_all_off()
    }

    fn prune_inactive_by<F: Fn(C::Value) -> C::Value + Sync>(&mut self, pick: &F) {
        if C::LEVEL > 0 {
            let children: Vec<&mut C> = self.children_mut().collect();
            children
                .into_par_iter()
                .for_each(|child| child.prune_inactive_by(pick));
        }
        // Collected first (the children are borrowed while looked at), then each replaced
        // by its tile: one pointer cleared, nothing else moves.
        let empty: Vec<(usize, C::Value)> = self
            .child_mask()
            .iter_on()
            .filter_map(|i| {
                let child = self.child(i)?;
                child
                    .is_empty_inactive()
                    .then(|| (i, pick(child.first_value())))
            })
            .collect();
        for (i, value) in empty {
            self.set_tile(i, value, false);
        }
    }
}

/// Prunes the root's children with `pick`, then drops inactive background tiles.
fn prune_root<C: PruneNode, F: Fn(C::Value) -> C::Value + Sync>(tree: &mut Tree<C>, pick: &F) {
    let root = tree.root_mut();
    let mut emptied = Vec::new();
    {
        let children: Vec<(crate::math::Coord, &mut C)> = root
            .entries_mut()
            .into_iter()
            .filter_map(|(key, slot)| match slot {
                RootSlot::Child(child) => Some((key, &mut **child)),
                RootSlot::Tile { .. } => None,
            })
            .collect();
        emptied.par_extend(children.into_par_iter().filter_map(|(key, child)| {
            child.prune_inactive_by(pick);
            child
                .is_empty_inactive()
                .then(|| (key, pick(child.first_value())))
        }));
    }
    for (key, value) in emptied {
        root.insert_slot(
            key,
            RootSlot::Tile {
                value,
                active: false,
            },
        );
    }
    erase_background_tiles(root);
}

/// Drops the root's inactive tiles whose value equals the background (within OpenVDB's
/// tolerance), as `RootNode::eraseBackgroundTiles`.
pub(super) fn erase_background_tiles<C: Node>(root: &mut RootNode<C>) {
    let background = root.background();
    let keys: Vec<_> = root
        .entries()
        .into_iter()
        .filter(|(_, slot)| {
            matches!(slot, RootSlot::Tile { value, active: false } if value.is_approx_equal(background))
        })
        .map(|(key, _)| key)
        .collect();
    for key in keys {
        root.remove_slot(key);
    }
}

/// Replaces every node whose values are all inactive by an inactive background tile
/// (OpenVDB's `tools::pruneInactive`). Frees nodes.
pub fn prune_inactive<C: PruneNode>(tree: &mut Tree<C>) {
    let background = tree.background();
    prune_inactive_with_value(tree, background);
}

/// Replaces every node whose values are all inactive by an inactive tile of `value`
/// (OpenVDB's `tools::pruneInactiveWithValue`). Frees nodes.
pub fn prune_inactive_with_value<C: PruneNode>(tree: &mut Tree<C>, value: C::Value) {
    prune_root(tree, &|_| value);
}

/// Why a level-set prune was refused.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum PruneError {
    /// The outside value (by default the background) is negative.
    NegativeOutside,
    /// The inside value is not negative.
    NonNegativeInside,
}

impl std::fmt::Display for PruneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            PruneError::NegativeOutside => "the outside value (background) cannot be negative",
            PruneError::NonNegativeInside => "the inside value must be negative",
        })
    }
}

impl std::error::Error for PruneError {}

/// Replaces every node whose values are all inactive by an inactive tile of -background
/// if the node's first value is negative and +background otherwise (OpenVDB's
/// `tools::pruneLevelSet`): a flood-filled narrow band keeps only its band leaves.
/// Fails if the background is negative. Frees nodes.
pub fn prune_level_set<C>(tree: &mut Tree<C>) -> Result<(), PruneError>
where
    C: PruneNode,
    C::Value: SignedValue,
{
    let outside = tree.background();
    prune_level_set_with_values(tree, outside, outside.negative())
}

/// [`prune_level_set`] with explicit tile values: `outside` (not negative) for nodes whose
/// first value is not negative, `inside` (negative) for the others.
pub fn prune_level_set_with_values<C>(
    tree: &mut Tree<C>,
    outside: C::Value,
    inside: C::Value,
) -> Result<(), PruneError>
where
    C: PruneNode,
    C::Value: SignedValue,
{
    if outside.is_negative() {
        return Err(PruneError::NegativeOutside);
    }
    if !inside.is_negative() {
        return Err(PruneError::NonNegativeInside);
    }
    prune_root(tree, &|first: C::Value| {
        if first.is_negative() { inside } else { outside }
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Coord;
    use crate::tree::{Tree543, ValueWrite};

    #[test]
    fn inactive_nodes_become_tiles() {
        let mut t = Tree543::<f32>::new(2.0);
        t.set_value(Coord::new(1, 2, 3), 1.0);
        t.set_value_off_to(Coord::new(500, 0, 0), -7.0);
        t.set_value_off_to(Coord::new(9000, 0, 0), 5.0);
        prune_inactive(&mut t);
        assert_eq!(t.leaf_count(), 1);
        assert_eq!(t.probe_value(Coord::new(500, 0, 0)), (2.0, false));
        // The whole upper node at 8192 was inactive: its root tile was background, erased.
        assert_eq!(t.root().table_len(), 1);
        assert_eq!(t.probe_value(Coord::new(1, 2, 3)), (1.0, true));
    }

    #[test]
    fn level_set_tiles_take_the_first_sign() {
        let mut t = Tree543::<f32>::new(3.0);
        t.set_value_off_to(Coord::new(0, 0, 0), -3.0);
        t.set_value_off_to(Coord::new(200, 0, 0), 3.0);
        t.set_value(Coord::new(8, 8, 8), 0.5);
        prune_level_set(&mut t).unwrap();
        assert_eq!(t.leaf_count(), 1);
        assert_eq!(t.probe_value(Coord::new(1, 1, 1)), (-3.0, false));
        assert_eq!(t.probe_value(Coord::new(201, 0, 0)), (3.0, false));
        let mut bad = Tree543::<f32>::new(-1.0);
        assert_eq!(prune_level_set(&mut bad), Err(PruneError::NegativeOutside));
        assert_eq!(
            prune_level_set_with_values(&mut t, 1.0, 1.0),
            Err(PruneError::NonNegativeInside)
        );
    }
}
