//! A leaf's values with a halo of neighbour values around it, copied once so that
//! stencils at every voxel of the leaf read plain memory with no tree lookups (the
//! grid operators and the level-set numerics share it).

use crate::math::Coord;
use crate::math::operators::Neighbours;
use crate::tree::{Leaf, Leaf3, Node, ReadAccessor, Upper, Value};

/// Side of a leaf in voxels.
pub(crate) const DIM: usize = <Leaf3<f32> as Node>::DIM as usize;

/// A leaf's values with a halo of `back` voxels below and `front` voxels above it on
/// every axis, x-major (z fastest).
pub(crate) struct Halo<T> {
    back: usize,
    front: usize,
    p: usize,
    buf: Vec<T>,
}

impl<T: Value> Halo<T> {
    /// A halo of `r` voxels on every side.
    pub(crate) fn new(r: usize) -> Self {
        Self::sided(r, r)
    }

    /// A halo of `r` voxels above the leaf only: what a stencil reaching forward (a cell
    /// and its `+1` corners) reads.
    pub(crate) fn forward(r: usize) -> Self {
        Self::sided(0, r)
    }

    fn sided(back: usize, front: usize) -> Self {
        assert!(back <= DIM && front <= DIM, "a halo wider than a leaf");
        let p = DIM + back + front;
        Halo {
            back,
            front,
            p,
            buf: vec![T::default(); p * p * p],
        }
    }

    /// Index in `buf` of leaf-local coordinate `(x, y, z)` (each in `-back .. DIM +
    /// front`).
    #[inline(always)]
    fn idx(&self, x: i32, y: i32, z: i32) -> usize {
        let b = self.back as i32;
        (((x + b) as usize * self.p) + (y + b) as usize) * self.p + (z + b) as usize
    }

    /// The neighbourhood of the voxel at leaf offset `i` (x-major).
    #[inline(always)]
    pub(crate) fn at(&self, i: usize) -> At<'_, T> {
        let (x, y, z) = (i / (DIM * DIM), (i / DIM) % DIM, i % DIM);
        At {
            buf: &self.buf,
            base: self.idx(x as i32, y as i32, z as i32),
            p: self.p,
        }
    }

    /// Loads the leaf at `origin` and its halo: for each of the 27 leaf-sized blocks
    /// around it, the values of the block's leaf, or the tile or background value that
    /// covers the whole block when there is no leaf.
    pub(crate) fn load(&mut self, acc: &mut ReadAccessor<'_, Upper<T>>, origin: Coord) {
        self.load_blocks(acc, origin, false);
    }

    /// As [`Halo::load`], but only the leaf and its 6 face neighbours: what stencils on
    /// the axes (the 7-point gradient) read. The edge and corner parts of the halo keep
    /// whatever they held.
    pub(crate) fn load_faces(&mut self, acc: &mut ReadAccessor<'_, Upper<T>>, origin: Coord) {
        self.load_blocks(acc, origin, true);
    }

    fn load_blocks(&mut self, acc: &mut ReadAccessor<'_, Upper<T>>, origin: Coord, faces: bool) {
        let (b, f, d) = (self.back as i32, self.front as i32, DIM as i32);
        let ranges = [(-b, 0), (0, d), (d, d + f)];
        for (bx, &(x0, x1)) in ranges.iter().enumerate() {
            for (by, &(y0, y1)) in ranges.iter().enumerate() {
                for (bz, &(z0, z1)) in ranges.iter().enumerate() {
                    if x0 == x1 || y0 == y1 || z0 == z1 {
                        continue;
                    }
                    let off_axis = (bx != 1) as u32 + (by != 1) as u32 + (bz != 1) as u32;
                    if faces && off_axis > 1 {
                        continue;
                    }
                    let shift = [bx as i32 - 1, by as i32 - 1, bz as i32 - 1].map(|b| b * d);
                    let block = origin.offset(shift[0], shift[1], shift[2]);
                    match acc.probe_leaf(block) {
                        Some(leaf) => {
                            let values = leaf.values_slice();
                            let n = (z1 - z0) as usize;
                            for x in x0..x1 {
                                for y in y0..y1 {
                                    let dst = self.idx(x, y, z0);
                                    let src = Leaf3::<T>::coord_to_offset(Coord::new(
                                        x - shift[0],
                                        y - shift[1],
                                        z0 - shift[2],
                                    ));
                                    let out = &mut self.buf[dst..dst + n];
                                    match values {
                                        Some(values) => copy_row(out, &values[src..src + n]),
                                        None => {
                                            for (k, v) in out.iter_mut().enumerate() {
                                                *v = leaf.value_at(src + k);
                                            }
                                        }
                                    }
                                }
                            }
                        }
                        None => {
                            let v = acc.get_value(block);
                            for x in x0..x1 {
                                for y in y0..y1 {
                                    let dst = self.idx(x, y, z0);
                                    self.buf[dst..dst + (z1 - z0) as usize].fill(v);
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}

/// Copies a row of a leaf into a halo: a whole row and a single value as fixed-size
/// copies the compiler inlines (a call to memmove per short row costs more).
#[inline(always)]
fn copy_row<T: Copy>(out: &mut [T], row: &[T]) {
    match (out.len(), row.len()) {
        (1, 1) => out[0] = row[0],
        (DIM, DIM) => {
            let out: &mut [T; DIM] = out.try_into().expect("a row of DIM values");
            *out = row.try_into().expect("a row of DIM values");
        }
        _ => out.copy_from_slice(row),
    }
}

/// The neighbours of one voxel in a loaded [`Halo`].
pub(crate) struct At<'a, T> {
    buf: &'a [T],
    base: usize,
    p: usize,
}

impl<T: Copy> Neighbours<T> for At<'_, T> {
    #[inline(always)]
    fn at(&self, dx: i32, dy: i32, dz: i32) -> T {
        let d = (dx as isize * self.p as isize + dy as isize) * self.p as isize + dz as isize;
        self.buf[self.base.wrapping_add_signed(d)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::{Tree543, ValueWrite};

    #[test]
    fn halo_matches_tree_lookups() {
        let mut t = Tree543::<f32>::new(-2.0);
        for x in -9..18 {
            for y in -3..12 {
                for z in -12..4 {
                    t.set_value(Coord::new(x, y, z), (x * 1000 + y * 31 + z) as f32);
                }
            }
        }
        t.add_tile(1, Coord::new(16, 0, 0), 7.0, false).unwrap();
        let mut acc = t.read_accessor();
        for r in [1usize, 3] {
            let mut h = Halo::<f32>::new(r);
            for origin in [
                Coord::new(8, 0, -8),
                Coord::new(0, 8, 0),
                Coord::new(-8, -8, -16),
            ] {
                h.load(&mut acc, origin);
                let r = r as i32;
                let mut faces = Halo::<f32>::new(r as usize);
                faces.load_faces(&mut acc, origin);
                let mut forward = Halo::<f32>::forward(r as usize);
                forward.load(&mut acc, origin);
                for x in -r..8 + r {
                    for y in -r..8 + r {
                        for z in -r..8 + r {
                            let c = origin.offset(x, y, z);
                            assert_eq!(h.buf[h.idx(x, y, z)], t.get_value(c), "{c}");
                            let outside = [x, y, z].into_iter().filter(|v| !(0..8).contains(v));
                            if outside.count() <= 1 {
                                assert_eq!(faces.buf[faces.idx(x, y, z)], t.get_value(c), "{c}");
                            }
                            if x >= 0 && y >= 0 && z >= 0 {
                                assert_eq!(
                                    forward.buf[forward.idx(x, y, z)],
                                    t.get_value(c),
                                    "{c}"
                                );
                            }
                            if (0..8).contains(&x) && (0..8).contains(&y) && (0..8).contains(&z) {
                                let i = ((x * 8 + y) * 8 + z) as usize;
                                assert_eq!(h.at(i).at(1, -1, 0), t.get_value(c.offset(1, -1, 0)));
                            }
                        }
                    }
                }
            }
        }
    }
}
