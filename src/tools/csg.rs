//! Hierarchical CSG on level sets: union, intersection and difference of two narrow-band
//! signed distance fields (OpenVDB's `csgUnion`, `csgIntersection`, `csgDifference` and
//! their `*Copy` forms).
//!
//! The trees are merged top-down, level by level. Where one operand holds a tile that
//! decides the result for the whole region (an inside tile in a union, an outside tile in
//! an intersection), the other operand's node there is dropped without being visited;
//! where one operand holds a tile the other's node improves on, that node is moved across
//! whole (negated for a difference). Only where both hold nodes does the merge descend,
//! and only where both hold leaves are voxels compared: `min(a, b)` for a union,
//! `max(a, b)` for an intersection, `max(a, -b)` for a difference, each voxel taking the
//! active state of the side it came from. Subtrees are merged in parallel (rayon), each
//! independently, so the result does not depend on the thread count. Afterwards the
//! result is pruned as a level set: every node left without active values becomes an
//! inactive tile of `-background` (inside) or `+background` (outside), by the sign of
//! its first value ([`prune_level_set`], OpenVDB's `pruneLevelSet`).
//!
//! These are the rules of OpenVDB 10's in-place CSG (tools/Merge.h), kept tile for tile:
//! root and internal tiles of either operand are normalised to `±background`, inactive
//! background root tiles are erased, and a stolen node's inactive `±background` values are
//! rewritten to the result's background. The second operand: the in-place forms consume
//! it (its nodes are moved into the result, as OpenVDB's `Steal` mode does, which leaves
//! OpenVDB's `b` gutted); the copy forms borrow both operands and copy only the nodes they
//! take. The copy forms return exactly what the in-place forms leave in `a`; OpenVDB's
//! `csg*Copy` instead builds the result from leaves alone and sign-fills it, which gives
//! the same active voxels and values but other tiles and, where leaves turned inactive,
//! other leaves.

use rayon::prelude::*;
use std::collections::{HashMap, HashSet};

use super::flood_fill::SignedValue;
use super::prune::{PruneNode, erase_background_tiles, prune_level_set};
use super::topology::{Entry, root_entries, set_root_tile};
use crate::math::Coord;
use crate::tree::{BitIter, InternalNode, Leaf, LeafNode, Mask, Node, RootNode, RootSlot, Tree};

/// The three CSG operations.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum CsgOp {
    /// Inside either operand: `min(a, b)`.
    Union,
    /// Inside both operands: `max(a, b)`.
    Intersection,
    /// Inside `a` and outside `b`: `max(a, -b)`.
    Difference,
}

/// Why a CSG operation was refused.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum CsgError {
    /// An operand's background is not positive, so it is no level set (OpenVDB throws a
    /// `ValueError` for the same reason): `"A"` or `"B"`.
    NotLevelSet(&'static str),
}

impl std::fmt::Display for CsgError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CsgError::NotLevelSet(which) => write!(
                f,
                "grid {which} is not a level set: its background (outside value) must be positive"
            ),
        }
    }
}

impl std::error::Error for CsgError {}

/// One operand's node during a merge: owned (its children may be moved into the result)
/// or borrowed (children are copied).
pub enum Src<'a, N> {
    /// A node the merge may take apart.
    Owned(Box<N>),
    /// A node the merge only reads.
    Borrowed(&'a N),
}

impl<N: Clone> Src<'_, N> {
    #[inline]
    pub(crate) fn get(&self) -> &N {
        match self {
            Src::Owned(n) => n,
            Src::Borrowed(n) => n,
        }
    }

    pub(crate) fn into_box(self) -> Box<N> {
        match self {
            Src::Owned(n) => n,
            Src::Borrowed(n) => Box::new(n.clone()),
        }
    }
}

impl<'a, C: Node, const LOG2: u32, const WORDS: usize> Src<'a, InternalNode<C, LOG2, WORDS>> {
    /// The child at slot `i` (taken out of an owned node, which keeps a tile there).
    pub(crate) fn child(&mut self, i: usize) -> Option<Src<'a, C>> {
        match self {
            Src::Owned(n) => n.take_child(i, C::Value::default(), false).map(Src::Owned),
            Src::Borrowed(n) => {
                let n: &'a InternalNode<C, LOG2, WORDS> = n;
                n.child(i).map(Src::Borrowed)
            }
        }
    }
}

/// What a merge needs to know besides the two nodes.
#[derive(Clone, Copy)]
pub struct CsgContext<T> {
    op: CsgOp,
    /// The result's (operand `a`'s) background.
    background: T,
    /// Operand `b`'s background, rewritten to `background` in nodes moved across.
    other_background: T,
}

impl<T: SignedValue> CsgContext<T> {
    /// For union and intersection: the value kind that decides a region by itself
    /// (inside for a union, outside for an intersection).
    #[inline]
    fn decisive(&self, v: T) -> bool {
        let zero = T::default();
        if self.op == CsgOp::Union {
            v < zero
        } else {
            v > zero
        }
    }

    /// For union and intersection: the value kind the other operand always improves on.
    #[inline]
    fn yielding(&self, v: T) -> bool {
        let zero = T::default();
        if self.op == CsgOp::Union {
            v > zero
        } else {
            v < zero
        }
    }

    /// The tile value of decisive regions (`-background` for a union, `+` otherwise).
    #[inline]
    fn decisive_tile(&self) -> T {
        if self.op == CsgOp::Union {
            self.background.negative()
        } else {
            self.background
        }
    }

    /// A node moved from `b` into the result: backgrounds rewritten, negated for a
    /// difference.
    fn adopt<N: CsgNode<T>>(&self, mut node: Box<N>) -> Box<N> {
        if self.other_background != self.background {
            node.reset_background(self.other_background, self.background);
        }
        if self.op == CsgOp::Difference {
            node.negate_values();
        }
        node
    }
}

/// A tree level that CSG merges: implemented for leaves and internal nodes of any
/// configuration whose values are a [`SignedValue`] (`f32` and `f64` are the level-set
/// types; integers work too). The result is pruned with [`prune_level_set`].
pub trait CsgNode<T: SignedValue>: PruneNode<Value = T> {
    /// Merges `other` (operand `b`'s node at this node's origin) into this one.
    fn csg_merge(&mut self, other: Src<'_, Self>, cx: &CsgContext<T>);

    /// Negates every value, tiles and voxels, active or not (OpenVDB's `negate`).
    fn negate_values(&mut self);
}

impl<T: SignedValue, const LOG2: u32, const SIZE: usize, const WORDS: usize> CsgNode<T>
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    fn csg_merge(&mut self, other: Src<'_, Self>, cx: &CsgContext<T>) {
        let b = other.get();
        match cx.op {
            CsgOp::Union => merge_leaf(self, b, |a, b| b < a, |b| b),
            CsgOp::Intersection => merge_leaf(self, b, |a, b| b > a, |b| b),
            CsgOp::Difference => merge_leaf(self, b, |a, b| a < b, |b: T| b.negative()),
        }
    }

    fn negate_values(&mut self) {
        match self.values_slice_mut() {
            Some(values) => values.iter_mut().for_each(|v| *v = v.negative()),
            None => (0..SIZE).for_each(|i| self.set_value_at(i, self.value_at(i).negative())),
        }
    }
}

/// Voxel by voxel: where `take(a, f(b))`, `a` gets `f(b)` and `b`'s active state.
#[inline(always)]
fn merge_leaf<L: Leaf>(
    a: &mut L,
    b: &L,
    take: impl Fn(L::Value, L::Value) -> bool,
    f: impl Fn(L::Value) -> L::Value,
) {
    let words = b.value_mask_words().len();
    for w in 0..words {
        let mut taken = 0u64;
        for k in 0..64 {
            let i = (w << 6) | k;
            let bv = f(b.value_at(i));
            if take(a.value_at(i), bv) {
                a.set_value_at(i, bv);
                taken |= 1 << k;
            }
        }
        let bw = b.value_mask_words()[w];
        let aw = &mut a.value_mask_words_mut()[w];
        *aw = (*aw & !taken) | (bw & taken);
    }
}

impl<T, C, const LOG2: u32, const WORDS: usize> CsgNode<T> for InternalNode<C, LOG2, WORDS>
where
    T: SignedValue,
    C: CsgNode<T>,
{
    fn csg_merge(&mut self, mut other: Src<'_, Self>, cx: &CsgContext<T>) {
        let pairs = match cx.op {
            CsgOp::Difference => merge_difference(self, &mut other, cx),
            _ => merge_union_or_intersection(self, &mut other, cx),
        };
        drop(other);
        merge_children(self, pairs, cx);
    }

    fn negate_values(&mut self) {
        let cm = *self.child_mask();
        for i in BitIter::new(WORDS, |w| !cm.words()[w]) {
            let (v, on) = self.tile(i);
            self.set_tile(i, v.negative(), on);
        }
        let children: Vec<&mut C> = self.children_mut().collect();
        children.into_par_iter().for_each(|c| c.negate_values());
    }
}

/// Children merged per rayon task (by CSG and composites): leaves are cheap, so several
/// go together.
pub(super) fn min_len<C: Node>() -> usize {
    if C::LEVEL == 0 { 8 } else { 1 }
}

/// Union or intersection at one node; returns the slots where both operands hold a
/// child, with `b`'s child, for the merge to descend into.
fn merge_union_or_intersection<
    'a,
    T: SignedValue,
    C: CsgNode<T>,
    const LOG2: u32,
    const WORDS: usize,
>(
    node: &mut InternalNode<C, LOG2, WORDS>,
    other: &mut Src<'a, InternalNode<C, LOG2, WORDS>>,
    cx: &CsgContext<T>,
) -> Vec<(usize, Src<'a, C>)> {
    let acm = *node.child_mask();
    let (mut decisive, mut yielding) = (Mask::<WORDS>::OFF, Mask::<WORDS>::OFF);
    for i in BitIter::new(WORDS, |w| !acm.words()[w]) {
        let v = node.tile(i).0;
        if cx.decisive(v) {
            decisive.set_on(i);
        } else if cx.yielding(v) {
            yielding.set_on(i);
        }
    }
    let b = other.get();
    let bcm = *b.child_mask();
    // b's decisive tiles win over whatever a holds there, unless a is decisive too.
    let decided = decisive;
    for i in BitIter::new(WORDS, |w| !(bcm.words()[w] | decided.words()[w])) {
        let (v, on) = b.tile(i);
        if cx.decisive(v) {
            node.set_tile(i, cx.decisive_tile(), on);
            decisive.set_on(i);
        }
    }
    // b's children: dropped under a's decisive tiles, moved over a's yielding ones.
    take_children(node, other, cx, &bcm, &acm, &decisive, &yielding)
}

/// Difference at one node; returns the slots to descend into, as above.
fn merge_difference<'a, T: SignedValue, C: CsgNode<T>, const LOG2: u32, const WORDS: usize>(
    node: &mut InternalNode<C, LOG2, WORDS>,
    other: &mut Src<'a, InternalNode<C, LOG2, WORDS>>,
    cx: &CsgContext<T>,
) -> Vec<(usize, Src<'a, C>)> {
    let zero = T::default();
    let acm = *node.child_mask();
    let mut inside = Mask::<WORDS>::OFF;
    for i in BitIter::new(WORDS, |w| !acm.words()[w]) {
        if node.tile(i).0 < zero {
            inside.set_on(i);
        }
    }
    let b = other.get();
    let bcm = *b.child_mask();
    // Inside b: a's inside tiles and children there become outside.
    for i in BitIter::new(WORDS, |w| {
        !bcm.words()[w] & (inside.words()[w] | acm.words()[w])
    }) {
        let (v, on) = b.tile(i);
        if v < zero {
            node.set_tile(i, cx.background, on);
        }
    }
    // b's children under a's inside tiles are carved out (negated); under a's outside
    // tiles they change nothing.
    take_children(node, other, cx, &bcm, &acm, &Mask::OFF, &inside)
}

/// Goes over `b`'s children (`bcm`): those under `dropped` slots of `node` are left, those
/// under `adopted` slots are moved into `node` ([`CsgContext::adopt`]), and those where
/// `node` holds a child too (`acm`) are returned, by ascending slot, to merge into it.
fn take_children<'a, T: SignedValue, C: CsgNode<T>, const LOG2: u32, const WORDS: usize>(
    node: &mut InternalNode<C, LOG2, WORDS>,
    other: &mut Src<'a, InternalNode<C, LOG2, WORDS>>,
    cx: &CsgContext<T>,
    bcm: &Mask<WORDS>,
    acm: &Mask<WORDS>,
    dropped: &Mask<WORDS>,
    adopted: &Mask<WORDS>,
) -> Vec<(usize, Src<'a, C>)> {
    let mut pairs = Vec::new();
    let slots: Vec<usize> = bcm.iter_on().collect();
    // A child moved in is one pointer write, so the order does not matter; this loop
    // goes from the highest slot down, hence the reversal of `pairs` at the end.
    for &i in slots.iter().rev() {
        if dropped.is_on(i) {
            continue;
        }
        if adopted.is_on(i) {
            if let Some(child) = other.child(i) {
                node.set_child(i, cx.adopt(child.into_box()));
            }
        } else if acm.is_on(i) {
            if let Some(child) = other.child(i) {
                pairs.push((i, child));
            }
        }
    }
    pairs.reverse();
    pairs
}

/// Merges `pairs` (ascending slots, each holding a child of `self`) in parallel.
fn merge_children<T: SignedValue, C: CsgNode<T>, const LOG2: u32, const WORDS: usize>(
    node: &mut InternalNode<C, LOG2, WORDS>,
    pairs: Vec<(usize, Src<'_, C>)>,
    cx: &CsgContext<T>,
) {
    if pairs.is_empty() {
        return;
    }
    let cm = *node.child_mask();
    let mut pairs = pairs.into_iter().peekable();
    let mut work = Vec::with_capacity(pairs.len());
    for (slot, child) in cm.iter_on().zip(node.children_mut()) {
        if pairs.peek().is_some_and(|p| p.0 == slot) {
            let (_, b) = pairs.next().expect("peeked");
            work.push((child, b));
        }
    }
    work.into_par_iter()
        .with_min_len(min_len::<C>())
        .for_each(|(a, b)| a.csg_merge(b, cx));
}

/// Operand `b`'s root: owned (children moved out of its table) or borrowed.
pub(crate) enum RootSrc<'a, C: Node> {
    Owned(RootNode<C>),
    Borrowed(&'a RootNode<C>, HashMap<Coord, &'a C>),
}

impl<'a, C: Node> RootSrc<'a, C> {
    pub(crate) fn get(&self) -> &RootNode<C> {
        match self {
            RootSrc::Owned(r) => r,
            RootSrc::Borrowed(r, _) => r,
        }
    }

    pub(crate) fn owned(mut tree: Tree<C>) -> Self {
        let background = tree.background();
        RootSrc::Owned(std::mem::replace(
            tree.root_mut(),
            RootNode::new(background),
        ))
    }

    pub(crate) fn borrowed(root: &'a RootNode<C>) -> Self {
        let children = root
            .entries()
            .into_iter()
            .filter_map(|(k, s)| match s {
                RootSlot::Child(c) => Some((k, &**c)),
                RootSlot::Tile { .. } => None,
            })
            .collect();
        RootSrc::Borrowed(root, children)
    }

    pub(crate) fn child(&mut self, key: Coord) -> Option<Src<'a, C>> {
        match self {
            RootSrc::Owned(r) => match r.remove_slot(key) {
                Some(RootSlot::Child(c)) => Some(Src::Owned(c)),
                _ => None,
            },
            RootSrc::Borrowed(_, children) => children.get(&key).map(|c| Src::Borrowed(*c)),
        }
    }
}

/// The root-level rules of a union or intersection; returns the keys where both operands
/// hold children, with `b`'s child.
fn root_union_or_intersection<'a, T: SignedValue, C: CsgNode<T>>(
    a: &mut RootNode<C>,
    b: &mut RootSrc<'a, C>,
    cx: &CsgContext<T>,
) -> Vec<(Coord, Src<'a, C>)> {
    let union = cx.op == CsgOp::Union;
    erase_background_tiles(a);
    let b_kinds = root_entries(b.get());
    if !union {
        // Outside b's table is outside b: a's entries there go.
        let gone: Vec<Coord> = a
            .entries()
            .into_iter()
            .map(|(k, _)| k)
            .filter(|k| !b_kinds.contains_key(k))
            .collect();
        for k in gone {
            a.remove_slot(k);
        }
    }
    let a_kinds = root_entries(a);
    // Tile verdicts: a's tiles, then b's where a has none or b's decides over a's.
    #[derive(Clone, Copy, PartialEq, Eq)]
    enum Kind {
        Decisive,
        Yielding,
        Zero,
    }
    let kind = |v: T| {
        if cx.decisive(v) {
            Kind::Decisive
        } else if cx.yielding(v) {
            Kind::Yielding
        } else {
            Kind::Zero
        }
    };
    let mut tiles: HashMap<Coord, (Kind, bool)> = HashMap::new();
    for (k, e) in &a_kinds {
        if let Entry::Tile(v, on) = *e {
            tiles.insert(*k, (kind(v), on));
        }
    }
    let mut b_keys: Vec<Coord> = b_kinds.keys().copied().collect();
    b_keys.sort_unstable();
    for k in &b_keys {
        if let Entry::Tile(v, on) = b_kinds[k] {
            let new = (kind(v), on);
            match tiles.get_mut(k) {
                None => {
                    tiles.insert(*k, new);
                }
                Some(old) => {
                    if old.0 == Kind::Yielding && new.0 == Kind::Decisive {
                        *old = new;
                    }
                }
            }
        }
    }
    let decisive_tile = cx.decisive_tile();
    for (k, (kd, on)) in &tiles {
        if *kd == Kind::Decisive && (union || a_kinds.contains_key(k)) {
            set_root_tile(a, *k, decisive_tile, *on);
        }
    }
    let mut children: HashSet<Coord> = a
        .entries()
        .into_iter()
        .filter(|(_, s)| matches!(s, RootSlot::Child(_)))
        .map(|(k, _)| k)
        .collect();
    let mut pairs = Vec::new();
    for k in &b_keys {
        if b_kinds[k] != Entry::Child || (!union && !a_kinds.contains_key(k)) {
            continue;
        }
        if children.contains(k) {
            if let Some(child) = b.child(*k) {
                pairs.push((*k, child));
            }
            continue;
        }
        // An inactive decisive tile of a keeps its region; anything else yields.
        if tiles.get(k) == Some(&(Kind::Decisive, false)) {
            continue;
        }
        if let Some(child) = b.child(*k) {
            a.insert_slot(*k, RootSlot::Child(cx.adopt(child.into_box())));
        }
        children.insert(*k);
    }
    let yielding_tile = decisive_tile.negative();
    for (k, (kd, on)) in &tiles {
        if *kd == Kind::Yielding && !children.contains(k) && (union || a_kinds.contains_key(k)) {
            set_root_tile(a, *k, yielding_tile, *on);
        }
    }
    erase_background_tiles(a);
    pairs
}

/// The root-level rules of a difference; returns the keys to descend into.
fn root_difference<'a, T: SignedValue, C: CsgNode<T>>(
    a: &mut RootNode<C>,
    b: &mut RootSrc<'a, C>,
    cx: &CsgContext<T>,
) -> Vec<(Coord, Src<'a, C>)> {
    let zero = T::default();
    erase_background_tiles(a);
    let a_kinds = root_entries(a);
    let b_kinds = root_entries(b.get());
    let mut b_keys: Vec<Coord> = b_kinds.keys().copied().collect();
    b_keys.sort_unstable();
    // a's inside tiles and children, the only entries b can change.
    let affected = |k: &Coord| match a_kinds.get(k) {
        Some(Entry::Child) => Some(true),
        Some(Entry::Tile(v, _)) if *v < zero => Some(false),
        _ => None,
    };
    let mut pairs = Vec::new();
    for k in &b_keys {
        match b_kinds[k] {
            Entry::Tile(v, on) => {
                if v < zero && affected(k).is_some() {
                    set_root_tile(a, *k, cx.background, on);
                }
            }
            Entry::Child => match affected(k) {
                Some(true) => {
                    if let Some(child) = b.child(*k) {
                        pairs.push((*k, child));
                    }
                }
                Some(false) => {
                    if let Some(child) = b.child(*k) {
                        a.insert_slot(*k, RootSlot::Child(cx.adopt(child.into_box())));
                    }
                }
                None => {}
            },
        }
    }
    erase_background_tiles(a);
    pairs
}

fn check_level_set<T: SignedValue>(bg: T, which: &'static str) -> Result<(), CsgError> {
    let zero = T::default();
    if bg > zero && bg.negative() < zero {
        Ok(())
    } else {
        Err(CsgError::NotLevelSet(which))
    }
}

/// The whole merge: root rules, parallel descent, level-set prune.
fn csg_tree<T: SignedValue, C: CsgNode<T>>(
    a: &mut Tree<C>,
    mut b: RootSrc<'_, C>,
    op: CsgOp,
) -> Result<(), CsgError> {
    check_level_set(a.background(), "A")?;
    check_level_set(b.get().background(), "B")?;
    let cx = CsgContext {
        op,
        background: a.background(),
        other_background: b.get().background(),
    };
    let root = a.root_mut();
    let pairs = match op {
        CsgOp::Difference => root_difference(root, &mut b, &cx),
        _ => root_union_or_intersection(root, &mut b, &cx),
    };
    drop(b);
    let mut pairs: HashMap<Coord, Src<'_, C>> = pairs.into_iter().collect();
    let work: Vec<(&mut C, Src<'_, C>)> = root
        .entries_mut()
        .into_iter()
        .filter_map(|(k, slot)| match slot {
            RootSlot::Child(child) => pairs.remove(&k).map(|b| (&mut **child, b)),
            RootSlot::Tile { .. } => None,
        })
        .collect();
    work.into_par_iter().for_each(|(a, b)| a.csg_merge(b, &cx));
    prune_level_set(a).expect("the background was checked to be positive");
    Ok(())
}

/// `a = a ∪ b` in place (OpenVDB's `csgUnion(a, b)` with pruning); `b` is consumed, its
/// nodes moved into `a` where they form the result.
pub fn csg_union<T: SignedValue, C: CsgNode<T>>(
    a: &mut Tree<C>,
    b: Tree<C>,
) -> Result<(), CsgError> {
    csg(a, b, CsgOp::Union)
}

/// `a = a ∩ b` in place (OpenVDB's `csgIntersection`); `b` is consumed.
pub fn csg_intersection<T: SignedValue, C: CsgNode<T>>(
    a: &mut Tree<C>,
    b: Tree<C>,
) -> Result<(), CsgError> {
    csg(a, b, CsgOp::Intersection)
}

/// `a = a - b` in place (OpenVDB's `csgDifference`); `b` is consumed.
pub fn csg_difference<T: SignedValue, C: CsgNode<T>>(
    a: &mut Tree<C>,
    b: Tree<C>,
) -> Result<(), CsgError> {
    csg(a, b, CsgOp::Difference)
}

/// `a = a op b` in place; `b` is consumed.
pub fn csg<T: SignedValue, C: CsgNode<T>>(
    a: &mut Tree<C>,
    b: Tree<C>,
    op: CsgOp,
) -> Result<(), CsgError> {
    csg_tree(a, RootSrc::owned(b), op)
}

/// `a = a op b` in place, moving `b`'s nodes into `a` and leaving `b` empty with its
/// background, as OpenVDB documents for `csgUnion` etc. (10.0.1 leaves the nodes it did
/// not take). On error (a background that is not positive) both trees are unchanged.
pub fn csg_steal<T: SignedValue, C: CsgNode<T>>(
    a: &mut Tree<C>,
    b: &mut Tree<C>,
    op: CsgOp,
) -> Result<(), CsgError> {
    check_level_set(a.background(), "A")?;
    check_level_set(b.background(), "B")?;
    let taken = std::mem::replace(b, Tree::new(b.background()));
    csg(a, taken, op)
}

/// `a = a op b` in place, reading `b` and copying only the nodes of `b` the result
/// takes.
pub fn csg_borrowed<T: SignedValue, C: CsgNode<T>>(
    a: &mut Tree<C>,
    b: &Tree<C>,
    op: CsgOp,
) -> Result<(), CsgError> {
    csg_tree(a, RootSrc::borrowed(b.root()), op)
}

/// `a op b` as a new tree; both operands are only read, and only the nodes of `a` and
/// `b` that end up in the result are copied. Equal to what [`csg`] leaves in `a`.
pub fn csg_copy<T: SignedValue, C: CsgNode<T>>(
    a: &Tree<C>,
    b: &Tree<C>,
    op: CsgOp,
) -> Result<Tree<C>, CsgError> {
    check_level_set(a.background(), "A")?;
    check_level_set(b.background(), "B")?;
    let mut out = a.clone();
    csg_borrowed(&mut out, b, op)?;
    Ok(out)
}

/// `a ∪ b` as a new tree (OpenVDB's `csgUnionCopy`; see the module notes on tiles).
pub fn csg_union_copy<T: SignedValue, C: CsgNode<T>>(
    a: &Tree<C>,
    b: &Tree<C>,
) -> Result<Tree<C>, CsgError> {
    csg_copy(a, b, CsgOp::Union)
}

/// `a ∩ b` as a new tree (OpenVDB's `csgIntersectionCopy`).
pub fn csg_intersection_copy<T: SignedValue, C: CsgNode<T>>(
    a: &Tree<C>,
    b: &Tree<C>,
) -> Result<Tree<C>, CsgError> {
    csg_copy(a, b, CsgOp::Intersection)
}

/// `a - b` as a new tree (OpenVDB's `csgDifferenceCopy`).
pub fn csg_difference_copy<T: SignedValue, C: CsgNode<T>>(
    a: &Tree<C>,
    b: &Tree<C>,
) -> Result<Tree<C>, CsgError> {
    csg_copy(a, b, CsgOp::Difference)
}
