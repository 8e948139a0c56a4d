//! How each value type is stored in a file: its bytes, its 16-bit form, and how its
//! leaves are laid out.

use glam::Vec3;
use half::f16;

use crate::tree::{Value, ValueMask};

/// A value as it appears in a file's node arrays: fixed-size little-endian bytes.
pub trait RawValue: Copy + Default + Send + Sync + 'static {
    /// Bytes per value at full precision.
    const BYTES: usize;
    /// Bytes per value when the grid is saved as half floats (as `BYTES` for
    /// non-floating-point types, which are never converted).
    const HALF_BYTES: usize;
    /// True for floating-point types, which `_HalfFloat` grids store as 16-bit floats.
    const REAL: bool;

    /// Writes the value's bytes into `b`, exactly `BYTES` long.
    fn write(self, b: &mut [u8]);
    /// The value from exactly `BYTES` bytes.
    fn get(b: &[u8]) -> Self;
    /// Writes the value's 16-bit form (its full form for non-real types) into `b`,
    /// exactly `HALF_BYTES` long.
    #[inline]
    fn write_half(self, b: &mut [u8]) {
        self.write(b)
    }
    /// The value from exactly `HALF_BYTES` bytes.
    #[inline]
    fn get_half(b: &[u8]) -> Self {
        Self::get(b)
    }
    /// Appends the value's bytes.
    fn put(self, out: &mut Vec<u8>) {
        let at = out.len();
        out.resize(at + Self::BYTES, 0);
        self.write(&mut out[at..]);
    }
    /// Appends the value's 16-bit form (its full form for non-real types).
    fn put_half(self, out: &mut Vec<u8>) {
        let at = out.len();
        out.resize(at + Self::HALF_BYTES, 0);
        self.write_half(&mut out[at..]);
    }
    /// The value rounded to 16-bit precision and back (OpenVDB's `truncateRealToHalf`).
    #[inline]
    fn truncate_half(self) -> Self {
        self
    }
    /// Bit-for-bit equality (so -0.0 and 0.0 differ, and a NaN equals itself): what
    /// lossless active-mask compression must compare.
    fn same_bits(self, other: Self) -> bool;
    /// OpenVDB's `math::negative`: arithmetic negation, logical not for bool.
    fn negated(self) -> Self;
}

#[inline]
fn f16_write(v: f32, b: &mut [u8]) {
    b.copy_from_slice(&f16::from_f32(v).to_le_bytes());
}

#[inline]
fn f16_get(b: &[u8]) -> f32 {
    f16::from_le_bytes([b[0], b[1]]).to_f32()
}

#[inline]
fn le<const N: usize>(b: &[u8]) -> [u8; N] {
    let mut a = [0u8; N];
    a.copy_from_slice(&b[..N]);
    a
}

impl RawValue for f32 {
    const BYTES: usize = 4;
    const HALF_BYTES: usize = 2;
    const REAL: bool = true;
    #[inline]
    fn write(self, b: &mut [u8]) {
        b.copy_from_slice(&self.to_le_bytes());
    }
    #[inline]
    fn get(b: &[u8]) -> Self {
        f32::from_le_bytes(le(b))
    }
    #[inline]
    fn write_half(self, b: &mut [u8]) {
        f16_write(self, b);
    }
    #[inline]
    fn get_half(b: &[u8]) -> Self {
        f16_get(b)
    }
    #[inline]
    fn truncate_half(self) -> Self {
        f16::from_f32(self).to_f32()
    }
    #[inline]
    fn same_bits(self, other: Self) -> bool {
        self.to_bits() == other.to_bits()
    }
    #[inline]
    fn negated(self) -> Self {
        -self
    }
}

impl RawValue for f64 {
    const BYTES: usize = 8;
    const HALF_BYTES: usize = 2;
    const REAL: bool = true;
    #[inline]
    fn write(self, b: &mut [u8]) {
        b.copy_from_slice(&self.to_le_bytes());
    }
    #[inline]
    fn get(b: &[u8]) -> Self {
        f64::from_le_bytes(le(b))
    }
    // OpenVDB converts a double to half through float.
    #[inline]
    fn write_half(self, b: &mut [u8]) {
        f16_write(self as f32, b);
    }
    #[inline]
    fn get_half(b: &[u8]) -> Self {
        f16_get(b) as f64
    }
    #[inline]
    fn truncate_half(self) -> Self {
        f16::from_f32(self as f32).to_f32() as f64
    }
    #[inline]
    fn same_bits(self, other: Self) -> bool {
        self.to_bits() == other.to_bits()
    }
    #[inline]
    fn negated(self) -> Self {
        -self
    }
}

macro_rules! int_raw {
    ($t:ty, $n:literal) => {
        impl RawValue for $t {
            const BYTES: usize = $n;
            const HALF_BYTES: usize = $n;
            const REAL: bool = false;
            #[inline]
            fn write(self, b: &mut [u8]) {
                b.copy_from_slice(&self.to_le_bytes());
            }
            #[inline]
            fn get(b: &[u8]) -> Self {
                <$t>::from_le_bytes(le(b))
            }
            #[inline]
            fn same_bits(self, other: Self) -> bool {
                self == other
            }
            #[inline]
            fn negated(self) -> Self {
                self.wrapping_neg()
            }
        }
    };
}

int_raw!(i32, 4);
int_raw!(i64, 8);

impl RawValue for bool {
    const BYTES: usize = 1;
    const HALF_BYTES: usize = 1;
    const REAL: bool = false;
    #[inline]
    fn write(self, b: &mut [u8]) {
        b[0] = self as u8;
    }
    #[inline]
    fn get(b: &[u8]) -> Self {
        b[0] != 0
    }
    #[inline]
    fn same_bits(self, other: Self) -> bool {
        self == other
    }
    #[inline]
    fn negated(self) -> Self {
        !self
    }
}

impl RawValue for Vec3 {
    const BYTES: usize = 12;
    const HALF_BYTES: usize = 6;
    const REAL: bool = true;
    #[inline]
    fn write(self, b: &mut [u8]) {
        for (c, b) in self.to_array().into_iter().zip(b.chunks_exact_mut(4)) {
            c.write(b);
        }
    }
    #[inline]
    fn get(b: &[u8]) -> Self {
        Vec3::new(f32::get(&b[0..4]), f32::get(&b[4..8]), f32::get(&b[8..12]))
    }
    #[inline]
    fn write_half(self, b: &mut [u8]) {
        for (c, b) in self.to_array().into_iter().zip(b.chunks_exact_mut(2)) {
            f16_write(c, b);
        }
    }
    #[inline]
    fn get_half(b: &[u8]) -> Self {
        Vec3::new(f16_get(&b[0..2]), f16_get(&b[2..4]), f16_get(&b[4..6]))
    }
    #[inline]
    fn truncate_half(self) -> Self {
        Vec3::new(
            self.x.truncate_half(),
            self.y.truncate_half(),
            self.z.truncate_half(),
        )
    }
    #[inline]
    fn same_bits(self, other: Self) -> bool {
        self.x.same_bits(other.x) && self.y.same_bits(other.y) && self.z.same_bits(other.z)
    }
    #[inline]
    fn negated(self) -> Self {
        -self
    }
}

/// How a value type's leaves store their voxels in a file.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum LeafFormat {
    /// A dense value array, with the node's active-mask compression.
    Dense,
    /// Values as a bit mask after the value mask (OpenVDB's bool leaves).
    Bits,
    /// No values: the value mask is everything (OpenVDB's `ValueMask` leaves).
    MaskOnly,
}

/// A tree value type that `.vdb` files can hold: float, double, int32, int64, bool,
/// vec3s and mask.
pub trait FileValue: Value {
    /// What tiles and internal-node arrays store for this type (the type itself, except
    /// `bool` for [`ValueMask`], whose OpenVDB tiles carry a bool).
    type Stored: RawValue;
    /// How leaves store voxels.
    const LEAF: LeafFormat;
    /// The stored form of a tile value with state `active`.
    fn to_stored(self, active: bool) -> Self::Stored;
    /// The value from its stored form.
    fn from_stored(s: Self::Stored) -> Self;
    /// `values` as their stored forms, where the type is its own stored form (every
    /// [`LeafFormat::Dense`] type): leaf buffers are encoded straight from it.
    fn as_stored(values: &[Self]) -> Option<&[Self::Stored]>;
    /// `values` as their stored forms, mutable: leaf buffers are decoded straight into it.
    fn as_stored_mut(values: &mut [Self]) -> Option<&mut [Self::Stored]>;
}

macro_rules! plain_file_value {
    ($t:ty, $leaf:expr) => {
        impl FileValue for $t {
            type Stored = $t;
            const LEAF: LeafFormat = $leaf;
            #[inline(always)]
            fn to_stored(self, _active: bool) -> $t {
                self
            }
            #[inline(always)]
            fn from_stored(s: $t) -> Self {
                s
            }
            fn as_stored(values: &[$t]) -> Option<&[$t]> {
                Some(values)
            }
            fn as_stored_mut(values: &mut [$t]) -> Option<&mut [$t]> {
                Some(values)
            }
        }
    };
}

plain_file_value!(f32, LeafFormat::Dense);
plain_file_value!(f64, LeafFormat::Dense);
plain_file_value!(i32, LeafFormat::Dense);
plain_file_value!(i64, LeafFormat::Dense);
plain_file_value!(Vec3, LeafFormat::Dense);
plain_file_value!(bool, LeafFormat::Bits);

/// OpenVDB's mask grids keep a bool in each tile. oxvdb's [`ValueMask`] carries none, so
/// a tile is written with its active state as its value (OpenVDB's convention: a mask's
/// value is its state), and the stored bool is dropped on reading.
impl FileValue for ValueMask {
    type Stored = bool;
    const LEAF: LeafFormat = LeafFormat::MaskOnly;
    fn to_stored(self, active: bool) -> bool {
        active
    }
    fn from_stored(_s: bool) -> Self {
        ValueMask
    }
    fn as_stored(_values: &[Self]) -> Option<&[bool]> {
        None
    }
    fn as_stored_mut(_values: &mut [Self]) -> Option<&mut [bool]> {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        let mut out = Vec::new();
        1.5f32.put(&mut out);
        (-2.0f64).put_half(&mut out);
        Vec3::new(1.0, -0.5, 65504.0).put_half(&mut out);
        true.put(&mut out);
        assert_eq!(out.len(), 4 + 2 + 6 + 1);
        assert_eq!(f32::get(&out[0..4]), 1.5);
        assert_eq!(f64::get_half(&out[4..6]), -2.0);
        assert_eq!(Vec3::get_half(&out[6..12]), Vec3::new(1.0, -0.5, 65504.0));
        assert!(bool::get(&out[12..]));
        assert_eq!(0.1f32.truncate_half(), f16::from_f32(0.1).to_f32());
        assert!(!0.0f32.same_bits(-0.0));
        assert!(f32::NAN.same_bits(f32::NAN));
        assert_eq!(7i32.truncate_half(), 7);
        assert!(ValueMask.to_stored(true));
    }
}
