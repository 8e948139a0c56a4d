//! Morphology on the bits of 8x8x8 leaf masks: one dilation step of a leaf from the
//! masks of the 27 leaves around it, by word shifts only.
//!
//! A leaf mask is 8 `u64` words, x-major as OpenVDB lays out a leaf: word `x`, bit
//! `y * 8 + z`. A step along z is a one-bit shift inside each byte (masked so that no bit
//! crosses into the next row), along y an eight-bit shift of the word, along x a move to
//! the next word; the bits that fall off one leaf come in from the neighbour leaf on that
//! side. Erosion is the dual: the dilation of the complement, complemented.

/// The active voxels of one 8x8x8 leaf: word `x`, bit `y * 8 + z`.
pub(crate) type Words = [u64; 8];

/// A leaf with no active voxel.
pub(crate) const EMPTY: Words = [0; 8];
/// A leaf with every voxel active.
pub(crate) const FULL: Words = [!0; 8];

/// Voxels of the neighbourhood a voxel is connected to (OpenVDB's `NearestNeighbors`,
/// with the same numeric values).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum NearestNeighbors {
    /// The 6 voxels sharing a face (OpenVDB's `NN_FACE`).
    Face = 6,
    /// The 18 voxels sharing a face or an edge (`NN_FACE_EDGE`).
    FaceEdge = 18,
    /// The 26 voxels sharing a face, an edge or a corner (`NN_FACE_EDGE_VERTEX`).
    FaceEdgeVertex = 26,
}

impl NearestNeighbors {
    /// From the neighbour count: 6, 18 or 26.
    pub fn from_count(n: u32) -> Option<Self> {
        match n {
            6 => Some(NearestNeighbors::Face),
            18 => Some(NearestNeighbors::FaceEdge),
            26 => Some(NearestNeighbors::FaceEdgeVertex),
            _ => None,
        }
    }

    /// Whether the neighbour leaf at `(dx, dy, dz)` (each -1, 0 or 1, not all 0) can
    /// exchange voxels with the centre leaf under this connectivity.
    #[inline]
    pub(crate) fn reaches(self, dx: i32, dy: i32, dz: i32) -> bool {
        let axes = (dx != 0) as u32 + (dy != 0) as u32 + (dz != 0) as u32;
        match self {
            NearestNeighbors::Face => axes == 1,
            NearestNeighbors::FaceEdge => axes <= 2,
            NearestNeighbors::FaceEdgeVertex => true,
        }
    }
}

/// Index of the neighbour at `(dx, dy, dz)` (each -1, 0 or 1) in a 27-leaf neighbourhood.
#[inline(always)]
pub(crate) const fn nbr_index(dx: i32, dy: i32, dz: i32) -> usize {
    ((dx + 1) * 9 + (dy + 1) * 3 + (dz + 1)) as usize
}

const Z_LO: u64 = 0x0101_0101_0101_0101;
const Z_HI: u64 = 0x8080_8080_8080_8080;
const NOT_Z_LO: u64 = !Z_LO;
const NOT_Z_HI: u64 = !Z_HI;
const Y_LO: u64 = 0xFF;
const Y_HI: u64 = 0xFF << 56;

/// The bits of `m` on the boundary facing the neighbour at `(dx, dy, dz)`: non-zero iff a
/// dilation of `m` spills into that neighbour (face, edge or corner).
#[inline]
pub(crate) fn spills_towards(m: &Words, dx: i32, dy: i32, dz: i32) -> bool {
    let rows = match dy {
        -1 => Y_LO,
        1 => Y_HI,
        _ => !0,
    };
    let cols = match dz {
        -1 => Z_LO,
        1 => Z_HI,
        _ => !0,
    };
    let bits = rows & cols;
    match dx {
        -1 => m[0] & bits != 0,
        1 => m[7] & bits != 0,
        _ => m.iter().any(|w| w & bits != 0),
    }
}

/// z-dilation of one word: each voxel spreads to z-1 and z+1; `m` and `p` are the same
/// word of the -z and +z neighbour leaves.
#[inline(always)]
fn zdil(c: u64, m: u64, p: u64) -> u64 {
    c | ((c << 1) & NOT_Z_LO) | ((c >> 1) & NOT_Z_HI) | ((m >> 7) & Z_LO) | ((p << 7) & Z_HI)
}

/// y-dilation of one word; `m` and `p` are the same word of the -y and +y neighbours.
#[inline(always)]
fn ydil(c: u64, m: u64, p: u64) -> u64 {
    c | (c << 8) | (c >> 8) | (m >> 56) | (p << 56)
}

/// One dilation step of the centre leaf of `nbhd` (27 leaf masks, indexed by
/// [`nbr_index`]): the voxels of the centre leaf within one `nn`-step of an active
/// voxel of the neighbourhood. With `invert`, every mask is read complemented and the
/// result complemented: one erosion step (a voxel stays only if all its neighbours are on).
#[inline]
pub(crate) fn step(nbhd: &[&Words; 27], nn: NearestNeighbors, invert: bool) -> Words {
    let inv = if invert { !0u64 } else { 0 };
    // Layer l in 0..10 is x = l - 1 relative to the centre leaf: layer 0 is word 7 of
    // the -x neighbours, layer 9 word 0 of the +x neighbours.
    let word = |l: usize, dy: i32, dz: i32| -> u64 {
        let (dx, w) = match l {
            0 => (-1, 7),
            9 => (1, 0),
            _ => (0, l - 1),
        };
        nbhd[nbr_index(dx, dy, dz)][w] ^ inv
    };
    // Layers the result needs: the centre's 8 and one on each side.
    let cross = |l: usize| {
        let c = word(l, 0, 0);
        ydil(c, word(l, -1, 0), word(l, 1, 0)) | zdil(c, word(l, 0, -1), word(l, 0, 1))
    };
    let boxed = |l: usize| {
        let row = |dy: i32| zdil(word(l, dy, 0), word(l, dy, -1), word(l, dy, 1));
        ydil(row(0), row(-1), row(1))
    };
    let mut out = EMPTY;
    match nn {
        NearestNeighbors::Face => {
            let raw: [u64; 10] = std::array::from_fn(|l| word(l, 0, 0));
            for x in 0..8 {
                out[x] = cross(x + 1) | raw[x] | raw[x + 2];
            }
        }
        NearestNeighbors::FaceEdge => {
            let cr: [u64; 10] = std::array::from_fn(cross);
            for x in 0..8 {
                out[x] = boxed(x + 1) | cr[x] | cr[x + 2];
            }
        }
        NearestNeighbors::FaceEdgeVertex => {
            let bx: [u64; 10] = std::array::from_fn(boxed);
            for x in 0..8 {
                out[x] = bx[x] | bx[x + 1] | bx[x + 2];
            }
        }
    }
    if invert {
        for w in &mut out {
            *w = !*w;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bit(m: &Words, x: i32, y: i32, z: i32) -> bool {
        m[x as usize] >> (y * 8 + z) & 1 != 0
    }

    /// The same step by explicit neighbour loops over a 24^3 block of 27 leaves.
    fn brute(masks: &[Words; 27], nn: NearestNeighbors, invert: bool) -> Words {
        let on = |x: i32, y: i32, z: i32| -> bool {
            let (lx, ly, lz) = (x.div_euclid(8), y.div_euclid(8), z.div_euclid(8));
            let b = bit(
                &masks[nbr_index(lx, ly, lz)],
                x.rem_euclid(8),
                y.rem_euclid(8),
                z.rem_euclid(8),
            );
            b != invert
        };
        let mut out = EMPTY;
        for x in 0..8 {
            for y in 0..8 {
                for z in 0..8 {
                    let mut hit = false;
                    for dx in -1..=1 {
                        for dy in -1..=1 {
                            for dz in -1..=1 {
                                let axes = (dx != 0) as u32 + (dy != 0) as u32 + (dz != 0) as u32;
                                let within = match nn {
                                    NearestNeighbors::Face => axes <= 1,
                                    NearestNeighbors::FaceEdge => axes <= 2,
                                    NearestNeighbors::FaceEdgeVertex => true,
                                };
                                hit |= within && on(x + dx, y + dy, z + dz);
                            }
                        }
                    }
                    if hit != invert {
                        out[x as usize] |= 1 << (y * 8 + z);
                    }
                }
            }
        }
        out
    }

    #[test]
    fn step_matches_neighbour_loops() {
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut rnd = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for round in 0..40 {
            let masks: [Words; 27] = std::array::from_fn(|_| {
                std::array::from_fn(|_| {
                    // Sparse, dense and mixed leaves.
                    match round % 3 {
                        0 => rnd() & rnd() & rnd(),
                        1 => rnd() | rnd() | rnd(),
                        _ => rnd(),
                    }
                })
            });
            let refs: [&Words; 27] = std::array::from_fn(|i| &masks[i]);
            for nn in [
                NearestNeighbors::Face,
                NearestNeighbors::FaceEdge,
                NearestNeighbors::FaceEdgeVertex,
            ] {
                for invert in [false, true] {
                    assert_eq!(
                        step(&refs, nn, invert),
                        brute(&masks, nn, invert),
                        "{nn:?} invert {invert} round {round}"
                    );
                }
            }
        }
    }

    #[test]
    fn spill_directions() {
        let mut m = EMPTY;
        m[0] = 1; // voxel (0, 0, 0)
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let want = dx <= 0 && dy <= 0 && dz <= 0;
                    assert_eq!(spills_towards(&m, dx, dy, dz), want, "{dx} {dy} {dz}");
                }
            }
        }
        assert!(NearestNeighbors::Face.reaches(1, 0, 0));
        assert!(!NearestNeighbors::Face.reaches(1, 1, 0));
        assert!(NearestNeighbors::FaceEdge.reaches(1, 1, 0));
        assert!(!NearestNeighbors::FaceEdge.reaches(1, 1, -1));
    }
}
