//! Cached accessors (paper section 3.2): one cached node per level, looked up bottom-up.
//!
//! A lookup first tries the cached leaf, then the cached lower and upper internal nodes,
//! and only then the root table; coherent access (neighbours, stencils, scan lines) thus
//! almost always stops at the leaf.
//!
//! # Why a cached node can never outlive its node
//!
//! In Rust the borrow checker does it: a [`ReadAccessor`] holds `&Tree`, a
//! [`WriteAccessor`] holds `&mut Tree`, so nothing can prune, clear or drop nodes while an
//! accessor exists, and accessor operations themselves only ever add nodes. The C API
//! cannot borrow: there each grid carries an epoch that every change to its tree
//! increments, and each C accessor remembers the epoch after its own last call. An
//! accessor call on a grid whose epoch has moved on (a change through the grid or another
//! accessor: it may have freed nodes, and an exclusive re-borrow of a node ends the
//! validity of pointers to it) first empties the cache ([`CacheChain::clear`]) and walks
//! from the root again, so a stale pointer is never dereferenced.

use std::marker::PhantomData;
use std::ptr::NonNull;

use crate::math::Coord;

use super::node::{Leaf, Node};
use super::root::RootNode;
use super::value::Value;
use super::write::ValueWrite;

/// The cache of the levels below a node: one [`Level`] per level, ending in [`CacheEnd`].
pub trait CacheChain: Default {
    /// The tree's value type.
    type Value: Value;
    /// The tree's leaf type.
    type Leaf: Leaf<Value = Self::Value>;

    /// Value and state at `xyz` from the deepest cached node that contains it, if any.
    ///
    /// # Safety
    /// Every node recorded in the chain is alive and not mutably borrowed.
    unsafe fn probe(&mut self, xyz: Coord) -> Option<(Self::Value, bool)>;

    /// Applies `f` at `xyz` through the deepest cached node that contains it; gives `f`
    /// back if no cached node does.
    ///
    /// # Safety
    /// Every node recorded in the chain was recorded with [`Level::record_mut`], is alive,
    /// and is not borrowed elsewhere.
    unsafe fn modify<F: FnOnce(&mut Self::Value, &mut bool)>(
        &mut self,
        xyz: Coord,
        f: F,
    ) -> Result<(), F>;

    /// The leaf containing `xyz`, created through the deepest cached node that contains it.
    ///
    /// # Safety
    /// As for [`CacheChain::modify`].
    unsafe fn touch_leaf(&mut self, xyz: Coord) -> Option<NonNull<Self::Leaf>>;

    /// `Some(leaf or None)` if a cached node contains `xyz`; `None` if none does.
    ///
    /// # Safety
    /// As for [`CacheChain::probe`].
    unsafe fn probe_leaf(&mut self, xyz: Coord) -> Option<Option<NonNull<Self::Leaf>>>;

    /// Forgets every cached node.
    fn clear(&mut self) {
        *self = Self::default();
    }
}

/// The end of a cache chain, below the leaf level: caches nothing.
pub struct CacheEnd<L>(PhantomData<fn() -> L>);

impl<L> Default for CacheEnd<L> {
    fn default() -> Self {
        CacheEnd(PhantomData)
    }
}

impl<L: Leaf> CacheChain for CacheEnd<L> {
    type Value = L::Value;
    type Leaf = L;
    #[inline(always)]
    unsafe fn probe(&mut self, _xyz: Coord) -> Option<(L::Value, bool)> {
        None
    }
    #[inline(always)]
    unsafe fn modify<F: FnOnce(&mut L::Value, &mut bool)>(
        &mut self,
        _xyz: Coord,
        f: F,
    ) -> Result<(), F> {
        Err(f)
    }
    #[inline(always)]
    unsafe fn touch_leaf(&mut self, _xyz: Coord) -> Option<NonNull<L>> {
        None
    }
    #[inline(always)]
    unsafe fn probe_leaf(&mut self, _xyz: Coord) -> Option<Option<NonNull<L>>> {
        None
    }
}

/// One cached node of type `N` (keyed by its origin) and the cache of the levels below it.
pub struct Level<N, B> {
    key: Coord,
    node: NonNull<N>,
    below: B,
}

impl<N: Node, B: Default> Default for Level<N, B> {
    fn default() -> Self {
        // An origin is aligned to `1 << N::TOTAL_LOG2 >= 4`, so (1, 1, 1) never matches.
        Level {
            key: Coord::splat(1),
            node: NonNull::dangling(),
            below: B::default(),
        }
    }
}

impl<N: Node, B> Level<N, B> {
    /// True if the cached node contains `xyz` (false while empty).
    #[inline(always)]
    pub(crate) fn hit(&self, xyz: Coord) -> bool {
        // One branch for the three axes (the empty key is unaligned, so never equal).
        let (a, k) = (xyz.aligned(N::TOTAL_LOG2), self.key);
        ((a.x ^ k.x) | (a.y ^ k.y) | (a.z ^ k.z)) == 0
    }

    /// Caches `node` for reading.
    #[inline(always)]
    pub(crate) fn record(&mut self, node: &N) {
        self.key = node.origin();
        self.node = NonNull::from(node);
    }

    /// Caches `node` for reading and writing.
    #[inline(always)]
    pub(crate) fn record_mut(&mut self, node: &mut N) {
        self.key = node.origin();
        self.node = NonNull::from(node);
    }

    /// The cache of the levels below.
    #[inline(always)]
    pub(crate) fn below_mut(&mut self) -> &mut B {
        &mut self.below
    }

    /// The cache of the levels below, shared.
    #[inline(always)]
    pub(crate) fn below(&self) -> &B {
        &self.below
    }

    /// The cached node's origin and pointer, if one is recorded (the C API shows its
    /// cached leaf to the header's inline functions).
    #[inline(always)]
    pub(crate) fn cached(&self) -> Option<(Coord, NonNull<N>)> {
        (self.key != Coord::splat(1)).then_some((self.key, self.node))
    }
}

impl<N: Node> CacheChain for Level<N, N::Below> {
    type Value = N::Value;
    type Leaf = N::Leaf;

    #[inline(always)]
    unsafe fn probe(&mut self, xyz: Coord) -> Option<(N::Value, bool)> {
        // SAFETY: the caller's guarantee covers the whole chain.
        if let Some(hit) = unsafe { self.below.probe(xyz) } {
            return Some(hit);
        }
        if !self.hit(xyz) {
            return None;
        }
        // SAFETY: a hit means `node` was recorded; the caller guarantees it is alive and
        // not mutably borrowed.
        let node = unsafe { self.node.as_ref() };
        Some(node.probe_cached(xyz, &mut self.below))
    }

    #[inline(always)]
    unsafe fn modify<F: FnOnce(&mut N::Value, &mut bool)>(
        &mut self,
        xyz: Coord,
        f: F,
    ) -> Result<(), F> {
        // SAFETY: the caller's guarantee covers the whole chain.
        let f = match unsafe { self.below.modify(xyz, f) } {
            Ok(()) => return Ok(()),
            Err(f) => f,
        };
        if !self.hit(xyz) {
            return Err(f);
        }
        // SAFETY: a hit means `node` was recorded through `record_mut`; the caller
        // guarantees it is alive and borrowed nowhere else.
        let node = unsafe { self.node.as_mut() };
        node.modify_cached(xyz, f, &mut self.below);
        Ok(())
    }

    #[inline(always)]
    unsafe fn touch_leaf(&mut self, xyz: Coord) -> Option<NonNull<N::Leaf>> {
        // SAFETY: the caller's guarantee covers the whole chain.
        if let Some(leaf) = unsafe { self.below.touch_leaf(xyz) } {
            return Some(leaf);
        }
        if !self.hit(xyz) {
            return None;
        }
        if N::LEVEL == 0 {
            // At level 0, `N` is its own leaf type (`Leaf: Node<Leaf = Self>`).
            return Some(self.node.cast());
        }
        // SAFETY: as in `modify`.
        let node = unsafe { self.node.as_mut() };
        node.touch_leaf_cached(xyz, &mut self.below);
        // SAFETY: as above; the leaf level now holds the leaf just touched.
        unsafe { self.below.touch_leaf(xyz) }
    }

    #[inline(always)]
    unsafe fn probe_leaf(&mut self, xyz: Coord) -> Option<Option<NonNull<N::Leaf>>> {
        // SAFETY: the caller's guarantee covers the whole chain.
        if let Some(found) = unsafe { self.below.probe_leaf(xyz) } {
            return Some(found);
        }
        if !self.hit(xyz) {
            return None;
        }
        if N::LEVEL == 0 {
            return Some(Some(self.node.cast()));
        }
        // SAFETY: as in `probe`.
        let node = unsafe { self.node.as_ref() };
        Some(
            node.probe_leaf_cached(xyz, &mut self.below)
                .map(NonNull::from),
        )
    }
}

/// The accessor cache of a tree whose root holds children `C`.
pub type TreeCache<C> = Level<C, <C as Node>::Below>;

/// A read-only cached accessor. Many may read one tree at once, one per thread (it is
/// neither `Send` nor `Sync`); the shared borrow keeps the tree unchanged meanwhile.
pub struct ReadAccessor<'a, C: Node> {
    root: &'a RootNode<C>,
    cache: TreeCache<C>,
}

impl<'a, C: Node> ReadAccessor<'a, C> {
    pub(crate) fn new(root: &'a RootNode<C>) -> Self {
        ReadAccessor {
            root,
            cache: TreeCache::<C>::default(),
        }
    }

    /// Value and active state at `xyz`.
    #[inline(always)]
    pub fn probe_value(&mut self, xyz: Coord) -> (C::Value, bool) {
        // SAFETY: every cached node was recorded from `self.root`, which is borrowed
        // shared for 'a: the nodes are alive and nothing mutates them.
        match unsafe { self.cache.probe(xyz) } {
            Some(hit) => hit,
            None => self.root.probe_cached(xyz, &mut self.cache),
        }
    }

    /// Value at `xyz` (the background where nothing is stored).
    #[inline(always)]
    pub fn get_value(&mut self, xyz: Coord) -> C::Value {
        self.probe_value(xyz).0
    }

    /// Whether the voxel at `xyz` is active.
    #[inline(always)]
    pub fn is_value_on(&mut self, xyz: Coord) -> bool {
        self.probe_value(xyz).1
    }

    /// The leaf containing `xyz`, if there is one.
    #[inline]
    pub fn probe_leaf(&mut self, xyz: Coord) -> Option<&'a C::Leaf> {
        // SAFETY: as in `probe_value`.
        match unsafe { self.cache.probe_leaf(xyz) } {
            // SAFETY: the leaf belongs to the tree borrowed shared for 'a.
            Some(found) => found.map(|p| unsafe { p.as_ref() }),
            None => self.root.probe_leaf_cached(xyz, &mut self.cache),
        }
    }

    /// Forgets every cached node.
    pub fn clear(&mut self) {
        self.cache.clear();
    }
}

/// A read-write cached accessor: holds the tree exclusively while it lives.
pub struct WriteAccessor<'a, C: Node> {
    root: &'a mut RootNode<C>,
    cache: TreeCache<C>,
}

impl<'a, C: Node> WriteAccessor<'a, C> {
    pub(crate) fn new(root: &'a mut RootNode<C>) -> Self {
        WriteAccessor {
            root,
            cache: TreeCache::<C>::default(),
        }
    }

    /// Value and active state at `xyz`.
    #[inline(always)]
    pub fn probe_value(&mut self, xyz: Coord) -> (C::Value, bool) {
        let mut out = (C::Value::default(), false);
        self.modify_value_and_state(xyz, |v, on| out = (*v, *on));
        out
    }

    /// Value at `xyz`.
    #[inline(always)]
    pub fn get_value(&mut self, xyz: Coord) -> C::Value {
        self.probe_value(xyz).0
    }

    /// Whether the voxel at `xyz` is active.
    #[inline(always)]
    pub fn is_value_on(&mut self, xyz: Coord) -> bool {
        self.probe_value(xyz).1
    }

    /// The leaf containing `xyz`, created if missing.
    #[inline]
    pub fn touch_leaf(&mut self, xyz: Coord) -> &mut C::Leaf {
        // SAFETY: every cached node was recorded with `record_mut` from `self.root`, held
        // exclusively for 'a, and accessor operations never free nodes.
        let mut leaf = match unsafe { self.cache.touch_leaf(xyz) } {
            Some(leaf) => leaf,
            None => {
                self.root.touch_leaf_cached(xyz, &mut self.cache);
                // SAFETY: as above; the walk just recorded the path to the leaf.
                match unsafe { self.cache.touch_leaf(xyz) } {
                    Some(leaf) => leaf,
                    None => unreachable!("touch_leaf_cached records the leaf it touched"),
                }
            }
        };
        // SAFETY: the leaf is alive; the returned borrow of `self` keeps every other use
        // of the tree out while it lives.
        unsafe { leaf.as_mut() }
    }

    /// The leaf containing `xyz`, if there is one, found from the root; the cache is
    /// emptied, not used. The walk reborrows the nodes on its path shared through their
    /// parents, which under the Tree Borrows aliasing model freezes the cache's pointers to
    /// them: a later write through one would be undefined behaviour (Miri reports it with
    /// `-Zmiri-tree-borrows`), so the next access walks from the root again.
    #[inline]
    pub fn probe_leaf(&mut self, xyz: Coord) -> Option<&C::Leaf> {
        self.cache.clear();
        self.root
            .probe_leaf_cached(xyz, &mut TreeCache::<C>::default())
    }

    /// Forgets every cached node.
    pub fn clear(&mut self) {
        self.cache.clear();
    }
}

impl<C: Node> ValueWrite for WriteAccessor<'_, C> {
    type Value = C::Value;

    #[inline(always)]
    fn modify_value_and_state<F: FnOnce(&mut C::Value, &mut bool)>(&mut self, xyz: Coord, f: F) {
        // SAFETY: as in `touch_leaf`: recorded with `record_mut`, held exclusively,
        // never freed while the accessor lives.
        if let Err(f) = unsafe { self.cache.modify(xyz, f) } {
            self.root.modify_cached(xyz, f, &mut self.cache);
        }
    }
}
