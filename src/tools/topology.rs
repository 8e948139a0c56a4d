//! Topology booleans: union, intersection and difference of the active sets of two trees
//! of the same configuration and any two value types (OpenVDB's `Tree::topologyUnion`,
//! `topologyIntersection`, `topologyDifference`).
//!
//! Only active states change; values are kept, and where a node or tile has to appear in
//! `a` it takes `a`'s value there (its tile's value, or the background). The rules, node
//! for node as OpenVDB 10:
//!
//! - Union: a child of `b` is copied into `a` as topology (`a`'s tile value or background
//!   everywhere, `b`'s active states) where `a` has a tile, and activated throughout where
//!   that tile was active; an active tile of `b` activates all of `a`'s child there, or
//!   `a`'s tile; leaves or their masks together.
//! - Intersection: `a`'s children where `b` is inactive (no entry, or an inactive tile)
//!   become inactive background tiles (root entries are removed); `a`'s active tiles where
//!   `b` is inactive turn inactive, and where `b` has a child become a topology copy of it
//!   with the tile's value; leaves and their masks.
//! - Difference: `a`'s children under an active tile of `b` become inactive background
//!   tiles (root entries are removed); `a`'s active tiles under an active tile of `b` turn
//!   inactive, and over a child of `b` become a child filled with the tile (active), from
//!   which `b`'s child is subtracted; leaves clear the bits `b` has on.
//!
//! Nothing is pruned afterwards (OpenVDB does not either). Children are processed in
//! parallel (rayon), each independently, so results do not depend on the thread count.

use std::collections::{HashMap, HashSet};

use rayon::prelude::*;

use crate::math::Coord;
use crate::tree::{InternalNode, LeafNode, Node, RootNode, RootSlot, Tree, Value};

/// A node whose topology can be combined with that of `O`, a node of the same level and
/// shape with another value type. Implemented for every leaf and internal node.
pub trait TopologyNode<O: Node>: Node {
    /// A node with `other`'s topology (children, active states) and `value` everywhere.
    fn topology_copy(other: &O, value: Self::Value) -> Self;

    /// Activates every voxel and tile (OpenVDB's `setValuesOn`).
    fn set_values_on(&mut self);

    /// Makes active what is active here or in `other`.
    fn topology_union(&mut self, other: &O);

    /// Keeps active only what is active here and in `other`.
    fn topology_intersection(&mut self, other: &O, background: Self::Value);

    /// Deactivates what is active in `other`.
    fn topology_difference(&mut self, other: &O, background: Self::Value);
}

impl<T, U, const LOG2: u32, const SIZE: usize, const WORDS: usize>
    TopologyNode<LeafNode<U, LOG2, SIZE, WORDS>> for LeafNode<T, LOG2, SIZE, WORDS>
where
    T: Value,
    U: Value,
{
    fn topology_copy(other: &LeafNode<U, LOG2, SIZE, WORDS>, value: T) -> Self {
        let mut leaf = Self::new_filled(other.origin(), value, false);
        *leaf.value_mask_mut().words_mut() = *other.value_mask().words();
        leaf
    }

    fn set_values_on(&mut self) {
        self.value_mask_mut().fill(true);
    }

    fn topology_union(&mut self, other: &LeafNode<U, LOG2, SIZE, WORDS>) {
        let b = other.value_mask().words();
        for (a, b) in self.value_mask_mut().words_mut().iter_mut().zip(b) {
            *a |= b;
        }
    }

    fn topology_intersection(&mut self, other: &LeafNode<U, LOG2, SIZE, WORDS>, _bg: T) {
        let b = other.value_mask().words();
        for (a, b) in self.value_mask_mut().words_mut().iter_mut().zip(b) {
            *a &= b;
        }
    }

    fn topology_difference(&mut self, other: &LeafNode<U, LOG2, SIZE, WORDS>, _bg: T) {
        let b = other.value_mask().words();
        for (a, b) in self.value_mask_mut().words_mut().iter_mut().zip(b) {
            *a &= !b;
        }
    }
}

/// Children handled per rayon task: leaves are cheap, so several go together.
fn min_len<C: Node>() -> usize {
    if C::LEVEL == 0 { 32 } else { 1 }
}

/// Applies `f` to each pair of `a`'s child and `b`'s child at `slots` (ascending, each
/// holding a child in both), in parallel.
fn each_pair<C, D, const LOG2: u32, const WORDS: usize>(
    a: &mut InternalNode<C, LOG2, WORDS>,
    b: &InternalNode<D, LOG2, WORDS>,
    slots: &[usize],
    f: impl Fn(&mut C, &D) + Sync,
) where
    C: Node,
    D: Node,
{
    if slots.is_empty() {
        return;
    }
    let cm = *a.child_mask();
    let mut want = slots.iter().peekable();
    let mut work = Vec::with_capacity(slots.len());
    for (slot, child) in cm.iter_on().zip(a.children_mut()) {
        if want.peek().is_some_and(|s| **s == slot) {
            want.next();
            work.push((child, b.child(slot).expect("slot holds a child in b")));
        }
    }
    work.into_par_iter()
        .with_min_len(min_len::<C>())
        .for_each(|(x, y)| f(x, y));
}

/// Topology copies of `b`'s children at `slots`, each with `a`'s tile value there,
/// activated throughout where `activate` says, made in parallel and put into `a`.
fn copy_children<C, D, const LOG2: u32, const WORDS: usize>(
    a: &mut InternalNode<C, LOG2, WORDS>,
    b: &InternalNode<D, LOG2, WORDS>,
    slots: &[usize],
    activate: impl Fn(usize) -> bool + Sync,
) where
    C: TopologyNode<D>,
    D: Node,
{
    let values: Vec<(usize, C::Value, bool)> = slots
        .iter()
        .map(|&i| {
            let (v, on) = a.tile(i);
            (i, v, on && activate(i))
        })
        .collect();
    let copies: Vec<(usize, Box<C>)> = values
        .into_par_iter()
        .with_min_len(min_len::<C>())
        .map(|(i, v, on)| {
            let mut c = C::topology_copy(b.child(i).expect("slot holds a child in b"), v);
            if on {
                c.set_values_on();
            }
            (i, Box::new(c))
        })
        .collect();
    for (i, c) in copies {
        a.set_child(i, c);
    }
}

impl<C, D, const LOG2: u32, const WORDS: usize> TopologyNode<InternalNode<D, LOG2, WORDS>>
    for InternalNode<C, LOG2, WORDS>
where
    C: TopologyNode<D>,
    D: Node,
{
    fn topology_copy(other: &InternalNode<D, LOG2, WORDS>, value: C::Value) -> Self {
        let mut node = Self::new_filled(other.origin(), value, false);
        for i in other.value_mask().iter_on() {
            node.set_tile(i, value, true);
        }
        let slots: Vec<usize> = other.child_mask().iter_on().collect();
        copy_children(&mut node, other, &slots, |_| false);
        node
    }

    fn set_values_on(&mut self) {
        let cm = *self.child_mask();
        for i in cm.iter_off() {
            let (v, _) = self.tile(i);
            self.set_tile(i, v, true);
        }
        let children: Vec<&mut C> = self.children_mut().collect();
        children
            .into_par_iter()
            .with_min_len(min_len::<C>())
            .for_each(|c| c.set_values_on());
    }

    fn topology_union(&mut self, other: &InternalNode<D, LOG2, WORDS>) {
        let (acm, avm) = (*self.child_mask(), *self.value_mask());
        let (bcm, bvm) = (*other.child_mask(), *other.value_mask());
        let both: Vec<usize> = bcm.iter_on().filter(|&i| acm.is_on(i)).collect();
        let copies: Vec<usize> = bcm.iter_on().filter(|&i| !acm.is_on(i)).collect();
        let activate: Vec<usize> = bvm.iter_on().filter(|&i| acm.is_on(i)).collect();
        each_pair(self, other, &both, |x, y| x.topology_union(y));
        copy_children(self, other, &copies, |i| avm.is_on(i));
        let cm = *self.child_mask();
        each_pair_mut(self, &activate, |c| c.set_values_on());
        // b's active tiles over a's tiles: active, a's value.
        for i in bvm.iter_on().filter(|&i| !cm.is_on(i)) {
            let (v, _) = self.tile(i);
            self.set_tile(i, v, true);
        }
    }

    fn topology_intersection(&mut self, other: &InternalNode<D, LOG2, WORDS>, bg: C::Value) {
        let (acm, avm) = (*self.child_mask(), *self.value_mask());
        let (bcm, bvm) = (*other.child_mask(), *other.value_mask());
        let both: Vec<usize> = acm.iter_on().filter(|&i| bcm.is_on(i)).collect();
        each_pair(self, other, &both, |x, y| x.topology_intersection(y, bg));
        // a's children where b is an inactive tile: inactive background.
        for i in acm.iter_on().filter(|&i| !bcm.is_on(i) && !bvm.is_on(i)) {
            self.set_tile(i, bg, false);
        }
        // a's active tiles: over b's children, copies of them with the tile's value;
        // over b's inactive tiles, inactive.
        let copies: Vec<usize> = avm.iter_on().filter(|&i| bcm.is_on(i)).collect();
        copy_children(self, other, &copies, |_| false);
        for i in avm.iter_on().filter(|&i| !bcm.is_on(i) && !bvm.is_on(i)) {
            let (v, _) = self.tile(i);
            self.set_tile(i, v, false);
        }
    }

    fn topology_difference(&mut self, other: &InternalNode<D, LOG2, WORDS>, bg: C::Value) {
        let (acm, avm) = (*self.child_mask(), *self.value_mask());
        let (bcm, bvm) = (*other.child_mask(), *other.value_mask());
        let both: Vec<usize> = acm.iter_on().filter(|&i| bcm.is_on(i)).collect();
        each_pair(self, other, &both, |x, y| x.topology_difference(y, bg));
        // a's children under b's active tiles: inactive background.
        for i in acm.iter_on().filter(|&i| bvm.is_on(i)) {
            self.set_tile(i, bg, false);
        }
        // a's active tiles: over b's children, filled children minus b's; under b's
        // active tiles, inactive.
        let split: Vec<usize> = avm.iter_on().filter(|&i| bcm.is_on(i)).collect();
        for &i in &split {
            let (v, _) = self.tile(i);
            self.set_child(
                i,
                Box::new(C::new_filled(self.offset_to_origin(i), v, true)),
            );
        }
        each_pair(self, other, &split, |x, y| x.topology_difference(y, bg));
        for i in avm.iter_on().filter(|&i| bvm.is_on(i)) {
            let (v, _) = self.tile(i);
            self.set_tile(i, v, false);
        }
    }
}

/// Applies `f` to `a`'s children at `slots` (ascending, each holding a child), in
/// parallel.
fn each_pair_mut<C: Node, const LOG2: u32, const WORDS: usize>(
    a: &mut InternalNode<C, LOG2, WORDS>,
    slots: &[usize],
    f: impl Fn(&mut C) + Sync,
) {
    if slots.is_empty() {
        return;
    }
    let cm = *a.child_mask();
    let mut want = slots.iter().peekable();
    let mut work = Vec::with_capacity(slots.len());
    for (slot, child) in cm.iter_on().zip(a.children_mut()) {
        if want.peek().is_some_and(|s| **s == slot) {
            want.next();
            work.push(child);
        }
    }
    work.into_par_iter()
        .with_min_len(min_len::<C>())
        .for_each(&f);
}

/// What a root entry of `b` is.
enum Other<'a, D> {
    Child(&'a D),
    Tile(bool),
}

fn other_entries<D: Node>(b: &Tree<D>) -> Vec<(Coord, Other<'_, D>)> {
    b.root()
        .entries()
        .into_iter()
        .map(|(k, s)| match s {
            RootSlot::Child(c) => (k, Other::Child(&**c)),
            RootSlot::Tile { active, .. } => (k, Other::Tile(*active)),
        })
        .collect()
}

/// Pairs `a`'s root children at `keys` with `b`'s and applies `f` in parallel.
fn each_root_pair<C: Node, D: Node>(
    a: &mut Tree<C>,
    pairs: Vec<(Coord, &D)>,
    f: impl Fn(&mut C, &D) + Sync,
) {
    let mut pairs: HashMap<Coord, &D> = pairs.into_iter().collect();
    let work: Vec<(&mut C, &D)> = a
        .root_mut()
        .entries_mut()
        .into_iter()
        .filter_map(|(k, slot)| match slot {
            RootSlot::Child(c) => pairs.remove(&k).map(|d| (&mut **c, d)),
            RootSlot::Tile { .. } => None,
        })
        .collect();
    work.into_par_iter().for_each(|(x, y)| f(x, y));
}

/// Makes active in `a` every voxel active in `a` or `b` (OpenVDB's `topologyUnion`).
pub fn topology_union<C: TopologyNode<D>, D: Node>(a: &mut Tree<C>, b: &Tree<D>) {
    let bg = a.background();
    let kinds = root_entries(a.root());
    let mut pairs = Vec::new();
    let mut activate = Vec::new();
    let mut copies = Vec::new();
    for (k, o) in other_entries(b) {
        let here = kinds.get(&k).copied();
        match o {
            Other::Child(d) => match here {
                Some(Entry::Child) => pairs.push((k, d)),
                Some(Entry::Tile(v, on)) => copies.push((k, d, v, on)),
                None => copies.push((k, d, bg, false)),
            },
            Other::Tile(true) => match here {
                Some(Entry::Child) => activate.push(k),
                Some(Entry::Tile(v, _)) => set_root_tile(a.root_mut(), k, v, true),
                None => set_root_tile(a.root_mut(), k, bg, true),
            },
            Other::Tile(false) => {}
        }
    }
    each_root_pair(a, pairs, |x, y| x.topology_union(y));
    let made: Vec<(Coord, Box<C>)> = copies
        .into_par_iter()
        .map(|(k, d, v, on)| {
            let mut c = C::topology_copy(d, v);
            if on {
                c.set_values_on();
            }
            (k, Box::new(c))
        })
        .collect();
    for (k, c) in made {
        a.root_mut().insert_slot(k, RootSlot::Child(c));
    }
    let keys: HashSet<Coord> = activate.into_iter().collect();
    let work: Vec<&mut C> = a
        .root_mut()
        .entries_mut()
        .into_iter()
        .filter_map(|(k, slot)| match slot {
            RootSlot::Child(c) if keys.contains(&k) => Some(&mut **c),
            _ => None,
        })
        .collect();
    work.into_par_iter().for_each(|c| c.set_values_on());
}

/// Keeps active in `a` only the voxels active in both `a` and `b` (OpenVDB's
/// `topologyIntersection`).
pub fn topology_intersection<C: TopologyNode<D>, D: Node>(a: &mut Tree<C>, b: &Tree<D>) {
    let bg = a.background();
    let theirs: HashMap<Coord, Other<'_, D>> = other_entries(b).into_iter().collect();
    let mut pairs = Vec::new();
    let mut copies = Vec::new();
    for (k, here) in root_entries(a.root()) {
        let there = theirs.get(&k);
        match here {
            Entry::Child => match there {
                None | Some(Other::Tile(false)) => {
                    a.root_mut().remove_slot(k);
                }
                Some(Other::Child(d)) => pairs.push((k, *d)),
                Some(Other::Tile(true)) => {}
            },
            Entry::Tile(v, true) => match there {
                None | Some(Other::Tile(false)) => set_root_tile(a.root_mut(), k, v, false),
                Some(Other::Child(d)) => copies.push((k, *d, v)),
                Some(Other::Tile(true)) => {}
            },
            Entry::Tile(_, false) => {}
        }
    }
    each_root_pair(a, pairs, |x, y| x.topology_intersection(y, bg));
    let made: Vec<(Coord, Box<C>)> = copies
        .into_par_iter()
        .map(|(k, d, v)| (k, Box::new(C::topology_copy(d, v))))
        .collect();
    for (k, c) in made {
        a.root_mut().insert_slot(k, RootSlot::Child(c));
    }
}

/// Deactivates in `a` every voxel active in `b` (OpenVDB's `topologyDifference`).
pub fn topology_difference<C: TopologyNode<D>, D: Node>(a: &mut Tree<C>, b: &Tree<D>) {
    let bg = a.background();
    let kinds = root_entries(a.root());
    let mut pairs = Vec::new();
    for (k, o) in other_entries(b) {
        let here = kinds.get(&k).copied();
        match o {
            Other::Child(d) => match here {
                Some(Entry::Child) => pairs.push((k, d)),
                Some(Entry::Tile(v, true)) => {
                    a.root_mut()
                        .insert_slot(k, RootSlot::Child(Box::new(C::new_filled(k, v, true))));
                    pairs.push((k, d));
                }
                _ => {}
            },
            Other::Tile(true) => match here {
                Some(Entry::Child) => {
                    a.root_mut().remove_slot(k);
                }
                Some(Entry::Tile(v, true)) => set_root_tile(a.root_mut(), k, v, false),
                _ => {}
            },
            Other::Tile(false) => {}
        }
    }
    each_root_pair(a, pairs, |x, y| x.topology_difference(y, bg));
}

/// What a root entry is, for the root-level rules of the two-grid tools (topology
/// booleans, CSG).
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Entry<T> {
    Child,
    Tile(T, bool),
}

/// Every entry of `root`, by key.
pub(super) fn root_entries<C: Node>(root: &RootNode<C>) -> HashMap<Coord, Entry<C::Value>> {
    root.entries()
        .into_iter()
        .map(|(k, s)| match s {
            RootSlot::Child(_) => (k, Entry::Child),
            RootSlot::Tile { value, active } => (k, Entry::Tile(*value, *active)),
        })
        .collect()
}

/// Puts a tile at `key` of `root`, replacing what is there.
pub(super) fn set_root_tile<C: Node>(
    root: &mut RootNode<C>,
    key: Coord,
    value: C::Value,
    active: bool,
) {
    root.insert_slot(key, RootSlot::Tile { value, active });
}
