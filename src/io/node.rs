//! Trees in a file: the topology (root table, internal-node masks and tile values, leaf
//! value masks), then the leaf buffers in the same depth-first order.
//!
//! Topology: an i32 buffer count (1), the background (full size), u32 tile and child
//! counts, each root tile (origin, value, active byte), each root child (origin, then
//! its topology). An internal node is its child mask, value mask and value array
//! ([`super::values`], child slots as zero), then its children's topologies in slot
//! order; a leaf is its value mask. Buffers, per leaf: for dense types the value mask
//! and the value array; for bool the value mask, the origin and the value bits; for
//! masks the value mask and the origin.

use std::sync::atomic::{AtomicU64, Ordering};

use rayon::prelude::*;

use crate::math::Coord;
use crate::tree::{InternalNode, Leaf, LeafNode, Mask, Node, RootSlot, Tree};

use super::bytes::{Cursor, put_coord, put_i32, put_mask, put_u32};
use super::error::{FileError, Result};
use super::value::{FileValue, LeafFormat, RawValue};
use super::values::{ValueCodec, read_values, skip_values, write_values};

/// How a tree's values are coded.
pub(crate) type Codec<T> = ValueCodec<<T as FileValue>::Stored>;

/// Leaves decoded or encoded between progress reports.
const LEAF_BATCH: usize = 1024;

/// A tree level that can be read from and written to a file.
pub(crate) trait NodeIo: Node<Value: FileValue, Leaf: LeafIo> {
    /// Appends the Log2 dimensions of this level and those below (`_5_4_3`).
    fn config(s: &mut String);
    /// Reads the topology of the node at `origin`.
    fn read_topology(
        cur: &mut Cursor<'_>,
        origin: Coord,
        codec: &Codec<Self::Value>,
    ) -> Result<Self>;
    /// Appends the node's topology.
    fn write_topology(&self, out: &mut Vec<u8>, codec: &Codec<Self::Value>);
}

/// A leaf whose buffer can be read from and written to a file.
pub(crate) trait LeafIo: Leaf<Value: FileValue> {
    /// Moves past this leaf's buffer.
    fn skip_buffer(&self, cur: &mut Cursor<'_>, codec: &Codec<Self::Value>) -> Result<()>;
    /// Reads this leaf's buffer; `scratch` is reused from leaf to leaf.
    fn read_buffer(
        &mut self,
        cur: &mut Cursor<'_>,
        codec: &Codec<Self::Value>,
        scratch: &mut Vec<u8>,
    ) -> Result<()>;
    /// Appends this leaf's buffer; `scratch` is reused from leaf to leaf.
    fn write_buffer(&self, out: &mut Vec<u8>, codec: &Codec<Self::Value>, scratch: &mut Vec<u8>);
}

impl<T: FileValue, const LOG2: u32, const SIZE: usize, const WORDS: usize> NodeIo
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    fn config(s: &mut String) {
        s.push_str(&format!("_{LOG2}"));
    }

    fn read_topology(cur: &mut Cursor<'_>, origin: Coord, codec: &Codec<T>) -> Result<Self> {
        let mask = cur.mask::<WORDS>("leaf value mask")?;
        let mut leaf = Self::new_filled(origin, T::from_stored(codec.background), false);
        *leaf.value_mask_mut() = mask;
        Ok(leaf)
    }

    fn write_topology(&self, out: &mut Vec<u8>, _codec: &Codec<T>) {
        put_mask(out, self.value_mask());
    }
}

impl<T: FileValue, const LOG2: u32, const SIZE: usize, const WORDS: usize>
    LeafNode<T, LOG2, SIZE, WORDS>
{
    fn check_origin(&self, cur: &mut Cursor<'_>) -> Result<()> {
        let at = cur.offset();
        let o = cur.coord("leaf origin")?;
        if o != self.origin() {
            return Err(FileError::corrupt(
                format!(
                    "leaf buffer for origin {o:?} where {:?} was expected",
                    self.origin()
                ),
                at,
            ));
        }
        Ok(())
    }
}

impl<T: FileValue, const LOG2: u32, const SIZE: usize, const WORDS: usize> LeafIo
    for LeafNode<T, LOG2, SIZE, WORDS>
{
    fn skip_buffer(&self, cur: &mut Cursor<'_>, codec: &Codec<T>) -> Result<()> {
        cur.skip(WORDS * 8, "leaf value mask")?;
        match T::LEAF {
            LeafFormat::Dense => skip_values(cur, SIZE, self.value_mask().words(), codec),
            LeafFormat::Bits => cur.skip(12 + WORDS * 8, "bool leaf values"),
            LeafFormat::MaskOnly => cur.skip(12, "leaf origin"),
        }
    }

    fn read_buffer(
        &mut self,
        cur: &mut Cursor<'_>,
        codec: &Codec<T>,
        scratch: &mut Vec<u8>,
    ) -> Result<()> {
        match T::LEAF {
            LeafFormat::Dense => {
                // Files keep the topology's copy of the mask; OpenVDB skips this one.
                cur.skip(WORDS * 8, "leaf value mask")?;
                let mask = *self.value_mask();
                match self.values_slice_mut().and_then(T::as_stored_mut) {
                    Some(values) => read_values(cur, values, mask.words(), codec, scratch)?,
                    None => {
                        let mut stored = [<T::Stored>::default(); SIZE];
                        read_values(cur, &mut stored, mask.words(), codec, scratch)?;
                        for (i, s) in stored.into_iter().enumerate() {
                            self.set_value_at(i, T::from_stored(s));
                        }
                    }
                }
            }
            LeafFormat::Bits => {
                *self.value_mask_mut() = cur.mask::<WORDS>("leaf value mask")?;
                self.check_origin(cur)?;
                let bits = cur.mask::<WORDS>("bool leaf values")?;
                for i in 0..SIZE {
                    self.set_value_at(i, T::from_stored(<T::Stored>::get(&[bits.is_on(i) as u8])));
                }
            }
            LeafFormat::MaskOnly => {
                *self.value_mask_mut() = cur.mask::<WORDS>("leaf value mask")?;
                self.check_origin(cur)?;
            }
        }
        Ok(())
    }

    fn write_buffer(&self, out: &mut Vec<u8>, codec: &Codec<T>, scratch: &mut Vec<u8>) {
        put_mask(out, self.value_mask());
        let mask = self.value_mask().words();
        match T::LEAF {
            LeafFormat::Dense => match self.values_slice().and_then(T::as_stored) {
                Some(values) => write_values(out, values, mask, None, codec, scratch),
                None => {
                    let stored: [T::Stored; SIZE] =
                        std::array::from_fn(|i| self.value_at(i).to_stored(false));
                    write_values(out, &stored, mask, None, codec, scratch);
                }
            },
            LeafFormat::Bits => {
                put_coord(out, self.origin());
                let mut bits = Mask::<WORDS>::OFF;
                for i in 0..SIZE {
                    let off = <T::Stored>::default();
                    bits.set(i, !self.value_at(i).to_stored(false).same_bits(off));
                }
                put_mask(out, &bits);
            }
            LeafFormat::MaskOnly => put_coord(out, self.origin()),
        }
    }
}

impl<C: NodeIo, const LOG2: u32, const WORDS: usize> NodeIo for InternalNode<C, LOG2, WORDS> {
    fn config(s: &mut String) {
        s.push_str(&format!("_{LOG2}"));
        C::config(s);
    }

    fn read_topology(
        cur: &mut Cursor<'_>,
        origin: Coord,
        codec: &Codec<Self::Value>,
    ) -> Result<Self> {
        let child_mask = cur.mask::<WORDS>("child mask")?;
        let value_mask = cur.mask::<WORDS>("value mask")?;
        let size = WORDS * 64;
        let mut stored = vec![<<C::Value as FileValue>::Stored>::default(); size];
        read_values(cur, &mut stored, value_mask.words(), codec, &mut Vec::new())?;
        let tiles: Vec<C::Value> = stored.into_iter().map(C::Value::from_stored).collect();
        let mut children = Vec::with_capacity(child_mask.count_on() as usize);
        let m = (1usize << LOG2) - 1;
        let c = C::TOTAL_LOG2;
        for i in child_mask.iter_on() {
            let o = origin.offset(
                ((i >> (2 * LOG2)) << c) as i32,
                (((i >> LOG2) & m) << c) as i32,
                ((i & m) << c) as i32,
            );
            children.push(Box::new(C::read_topology(cur, o, codec)?));
        }
        Ok(InternalNode::from_parts(
            origin, child_mask, value_mask, &tiles, children,
        ))
    }

    fn write_topology(&self, out: &mut Vec<u8>, codec: &Codec<Self::Value>) {
        let (cm, vm) = (self.child_mask(), self.value_mask());
        put_mask(out, cm);
        put_mask(out, vm);
        let stored: Vec<_> = (0..WORDS * 64)
            .map(|i| {
                if cm.is_on(i) {
                    Default::default()
                } else {
                    let (v, active) = self.tile(i);
                    v.to_stored(active)
                }
            })
            .collect();
        write_values(
            out,
            &stored,
            vm.words(),
            Some(cm.words()),
            codec,
            &mut Vec::new(),
        );
        for child in self.children() {
            child.write_topology(out, codec);
        }
    }
}

/// The tree type name of a tree with children `C`, e.g. `Tree_float_5_4_3`.
pub(crate) fn tree_type_name<C: NodeIo>() -> String {
    let mut s = format!("Tree_{}", <C::Value as crate::tree::Value>::TYPE_NAME);
    C::config(&mut s);
    s
}

/// Reads a tree's topology: leaves get the background value until their buffers are read.
/// Returns the tree and the codec its buffers are read with.
pub(crate) fn read_tree_topology<C: NodeIo>(
    cur: &mut Cursor<'_>,
    flags: u32,
    half: bool,
) -> Result<(Tree<C>, Codec<C::Value>)> {
    type S<C> = <<C as Node>::Value as FileValue>::Stored;
    cur.i32("tree buffer count")?; // always 1; OpenVDB ignores it too
    let background = S::<C>::get(cur.take(S::<C>::BYTES, "background")?);
    let codec = ValueCodec {
        flags,
        half,
        background,
    };
    let mut tree = Tree::<C>::new(C::Value::from_stored(background));
    let at = cur.offset();
    let tiles = cur.u32("root tile count")? as u64;
    let children = cur.u32("root child count")? as u64;
    let tile_bytes = 12 + S::<C>::BYTES as u64 + 1;
    if tiles * tile_bytes + children * 12 > cur.remaining() as u64 {
        return Err(FileError::corrupt(
            format!("{tiles} root tiles and {children} root children exceed the data"),
            at,
        ));
    }
    let root = tree.root_mut();
    let key_of = |cur: &mut Cursor<'_>| -> Result<Coord> {
        let at = cur.offset();
        let key = cur.coord("root key")?;
        if key != key.aligned(C::TOTAL_LOG2) {
            return Err(FileError::corrupt(
                format!("root key {key:?} is not a multiple of {}", C::DIM),
                at,
            ));
        }
        Ok(key)
    };
    let dup =
        |key: Coord, at: u64| FileError::corrupt(format!("root key {key:?} appears twice"), at);
    for _ in 0..tiles {
        let at = cur.offset();
        let key = key_of(cur)?;
        let value = S::<C>::get(cur.take(S::<C>::BYTES, "root tile value")?);
        let active = cur.u8("root tile state")? != 0;
        let slot = RootSlot::Tile {
            value: C::Value::from_stored(value),
            active,
        };
        if root.insert_slot(key, slot).is_some() {
            return Err(dup(key, at));
        }
    }
    for _ in 0..children {
        let at = cur.offset();
        let key = key_of(cur)?;
        let child = C::read_topology(cur, key, &codec)?;
        if root
            .insert_slot(key, RootSlot::Child(Box::new(child)))
            .is_some()
        {
            return Err(dup(key, at));
        }
    }
    Ok((tree, codec))
}

/// Reads every leaf buffer, decoding leaves in parallel; `progress` gets the number of
/// leaves done so far and the total, now and then.
pub(crate) fn read_tree_buffers<C: NodeIo>(
    cur: &mut Cursor<'_>,
    tree: &mut Tree<C>,
    codec: &Codec<C::Value>,
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Result<()> {
    let mut jobs: Vec<(&mut C::Leaf, Cursor<'_>)> = Vec::new();
    for leaf in tree.leaves_mut() {
        let start = cur.pos();
        leaf.skip_buffer(cur, codec)?;
        jobs.push((leaf, cur.slice(start, cur.pos())));
    }
    let total = jobs.len() as u64;
    progress(0, total);
    let done = AtomicU64::new(0);
    jobs.par_chunks_mut(LEAF_BATCH).try_for_each(|batch| {
        let mut scratch = Vec::new();
        for (leaf, part) in batch.iter_mut() {
            leaf.read_buffer(part, codec, &mut scratch)?;
        }
        let n = batch.len() as u64;
        progress(done.fetch_add(n, Ordering::Relaxed) + n, total);
        Ok(())
    })
}

/// Appends the topology of `tree` (whose background, for half-float grids, is written
/// rounded to half precision, as OpenVDB does).
pub(crate) fn write_tree_topology<C: NodeIo>(
    out: &mut Vec<u8>,
    tree: &Tree<C>,
    codec: &Codec<C::Value>,
) {
    put_i32(out, 1);
    let bg = codec.background;
    let bg = if codec.half { bg.truncate_half() } else { bg };
    bg.put(out);
    let entries = tree.root().entries();
    let tiles = entries
        .iter()
        .filter(|(_, s)| matches!(s, RootSlot::Tile { .. }))
        .count();
    put_u32(out, tiles as u32);
    put_u32(out, (entries.len() - tiles) as u32);
    for (key, slot) in &entries {
        if let RootSlot::Tile { value, active } = slot {
            put_coord(out, *key);
            value.to_stored(*active).put(out);
            out.push(*active as u8);
        }
    }
    for (key, slot) in &entries {
        if let RootSlot::Child(child) = slot {
            put_coord(out, *key);
            child.write_topology(out, codec);
        }
    }
}

/// Encodes every leaf buffer, in parallel batches handed to `sink` in order.
pub(crate) fn write_tree_buffers<
    C: NodeIo,
    E,
    F: FnMut(&[u8], u64) -> std::result::Result<(), E>,
>(
    tree: &Tree<C>,
    codec: &Codec<C::Value>,
    mut sink: F,
) -> std::result::Result<(), E> {
    let leaves: Vec<&C::Leaf> = tree.leaves().collect();
    let mut done = 0u64;
    // Encode a few batches at a time in parallel, so memory stays bounded.
    let group = LEAF_BATCH * rayon::current_num_threads().max(1) * 2;
    for leaves in leaves.chunks(group) {
        let parts: Vec<Vec<u8>> = leaves
            .par_chunks(LEAF_BATCH)
            .map(|batch| {
                let (mut buf, mut scratch) = (Vec::new(), Vec::new());
                for leaf in batch {
                    leaf.write_buffer(&mut buf, codec, &mut scratch);
                }
                buf
            })
            .collect();
        for (part, n) in parts.iter().zip(leaves.chunks(LEAF_BATCH)) {
            done += n.len() as u64;
            sink(part, done)?;
        }
    }
    Ok(())
}
