//! Composites of two grids of one type: voxel-wise max, min, sum, product (OpenVDB's
//! `compMax`, `compMin`, `compSum`, `compMul`) and replacement (`compReplace`).
//!
//! Max, min, sum and product combine every value of `a` with `b`'s value at the same
//! place, tiles with tiles, nodes with tiles and nodes with nodes (OpenVDB's
//! `Tree::combineExtended` without pruning): a result is active where either input is, a
//! node of `b` under a tile of `a` is combined with the tile and moved into `a`, every
//! root key of either tree ends up in `a` (absent entries are inactive background tiles),
//! and the backgrounds combine too. Vectors compare by squared length for max and min
//! (ties by components), products are per component, integers wrap.
//!
//! Replace makes `a`'s active set the union of both and writes every active value of `b`
//! (its tiles as tiles) into `a`.
//!
//! The in-place forms consume `b` (its nodes move into `a` where they fit, as OpenVDB,
//! which leaves `b` empty); the `*_borrowed` forms only read `b` and copy what they take.
//! Children are combined in parallel (rayon), each independently, so the result does not
//! depend on the thread count.

use std::collections::{BTreeSet, HashMap};

use glam::Vec3;
use rayon::prelude::*;

use super::csg::{RootSrc, Src, min_len};
use super::topology::{TopologyNode, topology_union};
use crate::math::{Coord, CoordBBox};
use crate::tree::{
    Block, InternalNode, Leaf, LeafNode, Node, RootNode, RootSlot, Tree, Value, ValueFilter,
};

/// The composite operations that combine values.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum CompositeOp {
    /// The larger value (OpenVDB's `compMax`).
    Max,
    /// The smaller value (`compMin`).
    Min,
    /// The sum (`compSum`).
    Sum,
    /// The product (`compMul`).
    Mul,
}

/// A value type the composites work on.
pub trait CompositeValue: Value {
    /// The larger of two values (vectors: by squared length, then by components).
    fn comp_max(a: Self, b: Self) -> Self;
    /// The smaller of two values.
    fn comp_min(a: Self, b: Self) -> Self;
    /// The sum (integers wrap; for `bool`, or).
    fn comp_sum(a: Self, b: Self) -> Self;
    /// The product (vectors per component; integers wrap; for `bool`, and).
    fn comp_mul(a: Self, b: Self) -> Self;
}

macro_rules! float_composite {
    ($t:ty) => {
        impl CompositeValue for $t {
            #[inline(always)]
            fn comp_max(a: Self, b: Self) -> Self {
                // std::max: `a < b ? b : a`, NaN keeps `a`.
                if a < b { b } else { a }
            }
            #[inline(always)]
            fn comp_min(a: Self, b: Self) -> Self {
                if b < a { b } else { a }
            }
            #[inline(always)]
            fn comp_sum(a: Self, b: Self) -> Self {
                a + b
            }
            #[inline(always)]
            fn comp_mul(a: Self, b: Self) -> Self {
                a * b
            }
        }
    };
}

macro_rules! int_composite {
    ($t:ty) => {
        impl CompositeValue for $t {
            #[inline(always)]
            fn comp_max(a: Self, b: Self) -> Self {
                a.max(b)
            }
            #[inline(always)]
            fn comp_min(a: Self, b: Self) -> Self {
                a.min(b)
            }
            #[inline(always)]
            fn comp_sum(a: Self, b: Self) -> Self {
                a.wrapping_add(b)
            }
            #[inline(always)]
            fn comp_mul(a: Self, b: Self) -> Self {
                a.wrapping_mul(b)
            }
        }
    };
}

float_composite!(f32);
float_composite!(f64);
int_composite!(i32);
int_composite!(i64);

impl CompositeValue for bool {
    fn comp_max(a: Self, b: Self) -> Self {
        a | b
    }
    fn comp_min(a: Self, b: Self) -> Self {
        a & b
    }
    fn comp_sum(a: Self, b: Self) -> Self {
        a | b
    }
    fn comp_mul(a: Self, b: Self) -> Self {
        a & b
    }
}

/// OpenVDB's vector order for ties: component by component.
fn lexi_less(a: Vec3, b: Vec3) -> bool {
    (a.x, a.y, a.z) < (b.x, b.y, b.z)
}

impl CompositeValue for Vec3 {
    fn comp_max(a: Self, b: Self) -> Self {
        let (la, lb) = (a.length_squared(), b.length_squared());
        if la < lb {
            b
        } else if lb < la || !lexi_less(a, b) {
            a
        } else {
            b
        }
    }
    fn comp_min(a: Self, b: Self) -> Self {
        let (la, lb) = (a.length_squared(), b.length_squared());
        if la < lb {
            a
        } else if lb < la || lexi_less(b, a) {
            b
        } else {
            a
        }
    }
    fn comp_sum(a: Self, b: Self) -> Self {
        a + b
    }
    fn comp_mul(a: Self, b: Self) -> Self {
        a * b
    }
}

impl CompositeOp {
    #[inline(always)]
    fn apply<T: CompositeValue>(self, a: T, b: T) -> T {
        match self {
            CompositeOp::Max => T::comp_max(a, b),
            CompositeOp::Min => T::comp_min(a, b),
            CompositeOp::Sum => T::comp_sum(a, b),
            CompositeOp::Mul => T::comp_mul(a, b),
        }
    }
}

/// A tree level the composites combine; implemented for leaves and internal nodes.
pub trait CompositeNode<T: CompositeValue>: Node<Value = T> {
    /// Combines `other` (b's node at this origin) into this node: `op(a, b)`.
    fn composite(&mut self, other: Src<'_, Self>, op: CompositeOp);

    /// Combines every value with `value` (state `active`): `op(a, value)`, or
    /// `op(value, a)` where `swapped` (this node came from `b`).
    fn composite_value(&mut self, value: T, active: bool, op: CompositeOp, swapped: bool);
}

impl<T: CompositeValue, const LOG2: u32, const SIZE: usize, const WORDS: usize> CompositeNode<T>
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    fn composite(&mut self, other: Src<'_, Self>, op: CompositeOp) {
        let b = other.get();
        match (self.values_slice_mut(), b.values_slice()) {
            (Some(av), Some(bv)) => {
                for (x, y) in av.iter_mut().zip(bv) {
                    *x = op.apply(*x, *y);
                }
            }
            _ => (0..SIZE)
                .for_each(|i| self.set_value_at(i, op.apply(self.value_at(i), b.value_at(i)))),
        }
        let bm = b.value_mask().words();
        for (x, y) in self.value_mask_mut().words_mut().iter_mut().zip(bm) {
            *x |= y;
        }
    }

    fn composite_value(&mut self, value: T, active: bool, op: CompositeOp, swapped: bool) {
        let f = |x: T| {
            if swapped {
                op.apply(value, x)
            } else {
                op.apply(x, value)
            }
        };
        match self.values_slice_mut() {
            Some(av) => av.iter_mut().for_each(|x| *x = f(*x)),
            None => (0..SIZE).for_each(|i| self.set_value_at(i, f(self.value_at(i)))),
        }
        if active {
            self.value_mask_mut().fill(true);
        }
    }
}

impl<T, C, const LOG2: u32, const WORDS: usize> CompositeNode<T> for InternalNode<C, LOG2, WORDS>
where
    T: CompositeValue,
    C: CompositeNode<T>,
{
    fn composite(&mut self, mut other: Src<'_, Self>, op: CompositeOp) {
        let acm = *self.child_mask();
        let bcm = *other.get().child_mask();
        // Tiles with tiles.
        for i in crate::tree::BitIter::new(WORDS, |w| !(acm.words()[w] | bcm.words()[w])) {
            let ((av, aon), (bv, bon)) = (self.tile(i), other.get().tile(i));
            self.set_tile(i, op.apply(av, bv), aon || bon);
        }
        // b's children under a's tiles: combined with the tile, then moved into a.
        let mut moved = Vec::new();
        let mut pairs = HashMap::new();
        let slots: Vec<usize> = bcm.iter_on().collect();
        for &i in slots.iter().rev() {
            if let Some(child) = other.child(i) {
                if acm.is_on(i) {
                    pairs.insert(i, child);
                } else {
                    let (av, aon) = self.tile(i);
                    moved.push((i, child, av, aon));
                }
            }
        }
        let moved: Vec<(usize, Box<C>)> = moved
            .into_par_iter()
            .with_min_len(min_len::<C>())
            .map(|(i, child, av, aon)| {
                let mut c = child.into_box();
                c.composite_value(av, aon, op, true);
                (i, c)
            })
            .collect();
        // a's children: with b's child, or with b's tile.
        let cm = *self.child_mask();
        let mut work = Vec::new();
        for (i, child) in cm.iter_on().zip(self.children_mut()) {
            if acm.is_on(i) {
                let job = match pairs.remove(&i) {
                    Some(b) => Ok(b),
                    None => Err(other.get().tile(i)),
                };
                work.push((child, job));
            }
        }
        work.into_par_iter()
            .with_min_len(min_len::<C>())
            .for_each(|(a, job)| match job {
                Ok(b) => a.composite(b, op),
                Err((bv, bon)) => a.composite_value(bv, bon, op, false),
            });
        for (i, c) in moved {
            self.set_child(i, c);
        }
    }

    fn composite_value(&mut self, value: T, active: bool, op: CompositeOp, swapped: bool) {
        let cm = *self.child_mask();
        for i in cm.iter_off() {
            let (v, on) = self.tile(i);
            let r = if swapped {
                op.apply(value, v)
            } else {
                op.apply(v, value)
            };
            self.set_tile(i, r, on || active);
        }
        let children: Vec<&mut C> = self.children_mut().collect();
        children
            .into_par_iter()
            .with_min_len(min_len::<C>())
            .for_each(|c| c.composite_value(value, active, op, swapped));
    }
}

fn composite_tree<T: CompositeValue, C: CompositeNode<T>>(
    a: &mut Tree<C>,
    mut b: RootSrc<'_, C>,
    op: CompositeOp,
) {
    let (abg, bbg) = (a.background(), b.get().background());
    let root = a.root_mut();
    let a_entries: HashMap<Coord, Option<(T, bool)>> = root
        .entries()
        .into_iter()
        .map(|(k, s)| match s {
            RootSlot::Child(_) => (k, None),
            RootSlot::Tile { value, active } => (k, Some((*value, *active))),
        })
        .collect();
    let b_entries: HashMap<Coord, Option<(T, bool)>> = b
        .get()
        .entries()
        .into_iter()
        .map(|(k, s)| match s {
            RootSlot::Child(_) => (k, None),
            RootSlot::Tile { value, active } => (k, Some((*value, *active))),
        })
        .collect();
    let keys: BTreeSet<Coord> = a_entries.keys().chain(b_entries.keys()).copied().collect();
    let mut pairs = HashMap::new();
    let mut with_tile = HashMap::new();
    let mut moved = Vec::new();
    for k in keys {
        let here = a_entries.get(&k).copied().unwrap_or(Some((abg, false)));
        let there = b_entries.get(&k).copied().unwrap_or(Some((bbg, false)));
        match (here, there) {
            (Some((av, aon)), Some((bv, bon))) => {
                root.insert_slot(
                    k,
                    RootSlot::Tile {
                        value: op.apply(av, bv),
                        active: aon || bon,
                    },
                );
            }
            (None, Some(t)) => {
                with_tile.insert(k, t);
            }
            (Some(t), None) => {
                if let Some(child) = b.child(k) {
                    moved.push((k, child, t));
                }
            }
            (None, None) => {
                if let Some(child) = b.child(k) {
                    pairs.insert(k, child);
                }
            }
        }
    }
    drop(b);
    let moved: Vec<(Coord, Box<C>)> = moved
        .into_par_iter()
        .map(|(k, child, (av, aon))| {
            let mut c = child.into_box();
            c.composite_value(av, aon, op, true);
            (k, c)
        })
        .collect();
    let work: Vec<_> = root
        .entries_mut()
        .into_iter()
        .filter_map(|(k, slot)| match slot {
            RootSlot::Child(c) => match pairs.remove(&k) {
                Some(b) => Some((&mut **c, Ok(b))),
                None => with_tile.remove(&k).map(|t| (&mut **c, Err(t))),
            },
            RootSlot::Tile { .. } => None,
        })
        .collect();
    work.into_par_iter().for_each(|(a, job)| match job {
        Ok(b) => a.composite(b, op),
        Err((bv, bon)) => a.composite_value(bv, bon, op, false),
    });
    for (k, c) in moved {
        root.insert_slot(k, RootSlot::Child(c));
    }
    // The backgrounds combine too (OpenVDB sets the result without rewriting tiles).
    let background = op.apply(abg, bbg);
    if background != abg {
        let mut old = std::mem::replace(root, RootNode::new(background));
        let keys: Vec<Coord> = old.entries().into_iter().map(|(k, _)| k).collect();
        for k in keys {
            if let Some(slot) = old.remove_slot(k) {
                root.insert_slot(k, slot);
            }
        }
    }
}

/// `a = op(a, b)` voxel by voxel, in place; `b` is consumed (OpenVDB's `compMax`,
/// `compMin`, `compSum`, `compMul`).
pub fn composite<T: CompositeValue, C: CompositeNode<T>>(
    a: &mut Tree<C>,
    b: Tree<C>,
    op: CompositeOp,
) {
    composite_tree(a, RootSrc::owned(b), op);
}

/// As [`composite`], reading `b` and copying the nodes it takes.
pub fn composite_borrowed<T: CompositeValue, C: CompositeNode<T>>(
    a: &mut Tree<C>,
    b: &Tree<C>,
    op: CompositeOp,
) {
    composite_tree(a, RootSrc::borrowed(b.root()), op);
}

/// `a = max(a, b)` in place; `b` is consumed.
pub fn comp_max<T: CompositeValue, C: CompositeNode<T>>(a: &mut Tree<C>, b: Tree<C>) {
    composite(a, b, CompositeOp::Max);
}

/// `a = min(a, b)` in place; `b` is consumed.
pub fn comp_min<T: CompositeValue, C: CompositeNode<T>>(a: &mut Tree<C>, b: Tree<C>) {
    composite(a, b, CompositeOp::Min);
}

/// `a = a + b` in place; `b` is consumed.
pub fn comp_sum<T: CompositeValue, C: CompositeNode<T>>(a: &mut Tree<C>, b: Tree<C>) {
    composite(a, b, CompositeOp::Sum);
}

/// `a = a * b` in place; `b` is consumed.
pub fn comp_mul<T: CompositeValue, C: CompositeNode<T>>(a: &mut Tree<C>, b: Tree<C>) {
    composite(a, b, CompositeOp::Mul);
}

/// Copies `b`'s active values into `a` (OpenVDB's `compReplace`): `a`'s active set
/// becomes the union of both, `b`'s active tiles are filled into `a` as tiles, and `b`'s
/// active voxels overwrite `a`'s. `b` is only read.
pub fn comp_replace<C: TopologyNode<C>>(a: &mut Tree<C>, b: &Tree<C>) {
    topology_union(a, b);
    for block in b.root().blocks(Some(ValueFilter::On)) {
        if let Block::Tile(t) = block {
            let bbox = CoordBBox::from_origin_dim(t.coord, t.dim);
            a.fill(&bbox, t.value, true)
                .expect("a tile's box is one node's region");
        }
    }
    let theirs: HashMap<Coord, &C::Leaf> = b.leaves().map(|l| (l.origin(), l)).collect();
    a.par_leaves_mut().for_each(|leaf| {
        if let Some(src) = theirs.get(&leaf.origin()) {
            let words = src.value_mask_words();
            for i in crate::tree::BitIter::new(words.len(), |w| words[w]) {
                leaf.set_value_at(i, src.value_at(i));
            }
        }
    });
}
