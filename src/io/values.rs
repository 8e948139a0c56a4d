//! A node's value array on disk, with active-mask compression (OpenVDB's
//! `readCompressedValues` / `writeCompressedValues`, file format 222 on).
//!
//! Each array starts with one code byte telling what rebuilds the inactive values:
//!
//! | code | stored after the code        | inactive values are                          |
//! |------|------------------------------|----------------------------------------------|
//! | 0    | nothing                      | all +background                              |
//! | 1    | nothing                      | all -background                              |
//! | 2    | one value `a`                | all `a`                                      |
//! | 3    | selection mask               | -background, or +background where the bit is on |
//! | 4    | `a`, selection mask          | `a`, or +background where the bit is on      |
//! | 5    | `a`, `b`, selection mask     | `a`, or `b` where the bit is on              |
//! | 6    | nothing                      | stored with the active ones (all values)     |
//!
//! The extra values are full-size even in half-float grids. Under active-mask
//! compression and a code other than 6, only the active values follow (in slot order),
//! else all of them, in one chunk ([`super::compression`]). Half-float grids store
//! floating-point values as 16-bit floats, and an empty half-float array as nothing.

use super::bytes::Cursor;
use super::compression::{
    COMPRESS_ACTIVE_MASK, COMPRESS_BLOSC, COMPRESS_ZIP, read_chunk, skip_chunk, write_chunk,
};
use super::error::Result;
use super::value::RawValue;

const NO_MASK_OR_INACTIVE_VALS: u8 = 0;
const NO_MASK_AND_MINUS_BG: u8 = 1;
const NO_MASK_AND_ONE_INACTIVE_VAL: u8 = 2;
const MASK_AND_NO_INACTIVE_VALS: u8 = 3;
const MASK_AND_ONE_INACTIVE_VAL: u8 = 4;
const MASK_AND_TWO_INACTIVE_VALS: u8 = 5;
const NO_MASK_AND_ALL_VALS: u8 = 6;

/// How a grid's value arrays are coded.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ValueCodec<T> {
    /// The grid's compression flags.
    pub flags: u32,
    /// Floating-point values are 16-bit floats.
    pub half: bool,
    /// The grid's background (as read from the file when reading).
    pub background: T,
}

impl<T: RawValue> ValueCodec<T> {
    /// Bytes per stored value.
    fn elem_bytes(&self) -> usize {
        if self.half { T::HALF_BYTES } else { T::BYTES }
    }

    /// True if `count` values take no chunk at all (an empty half-float array).
    fn no_chunk(&self, count: usize) -> bool {
        self.half && T::REAL && count == 0
    }
}

fn count_on(words: &[u64]) -> usize {
    words.iter().map(|w| w.count_ones() as usize).sum()
}

/// The indices of the on bits of `words`, in increasing order.
struct Ones<'a> {
    words: &'a [u64],
    next: usize,
    word: u64,
    base: usize,
}

impl<'a> Ones<'a> {
    fn new(words: &'a [u64]) -> Self {
        Ones {
            words,
            next: 0,
            word: 0,
            base: 0,
        }
    }
}

impl Iterator for Ones<'_> {
    type Item = usize;
    #[inline]
    fn next(&mut self) -> Option<usize> {
        while self.word == 0 {
            self.word = *self.words.get(self.next)?;
            self.base = self.next * 64;
            self.next += 1;
        }
        let bit = self.word.trailing_zeros() as usize;
        self.word &= self.word - 1;
        Some(self.base + bit)
    }
}

/// What follows the code byte, as read: the inactive values and selection mask (its
/// little-endian words, as stored).
struct Header<'a, T> {
    code: u8,
    inactive: [T; 2],
    selection: Option<&'a [u8]>,
}

fn read_header<'a, T: RawValue>(
    cur: &mut Cursor<'a>,
    n: usize,
    codec: &ValueCodec<T>,
) -> Result<Header<'a, T>> {
    let at = cur.offset();
    let code = cur.u8("value array code")?;
    if code > NO_MASK_AND_ALL_VALS {
        return Err(cur_err(
            at,
            format!("unknown active-mask compression code {code}"),
        ));
    }
    let bg = codec.background;
    let mut inactive = [
        if code == NO_MASK_OR_INACTIVE_VALS {
            bg
        } else {
            bg.negated()
        },
        bg,
    ];
    if matches!(
        code,
        NO_MASK_AND_ONE_INACTIVE_VAL | MASK_AND_ONE_INACTIVE_VAL | MASK_AND_TWO_INACTIVE_VALS
    ) {
        inactive[0] = T::get(cur.take(T::BYTES, "inactive value")?);
        if code == MASK_AND_TWO_INACTIVE_VALS {
            inactive[1] = T::get(cur.take(T::BYTES, "inactive value")?);
        }
    }
    let selection = if matches!(
        code,
        MASK_AND_NO_INACTIVE_VALS | MASK_AND_ONE_INACTIVE_VAL | MASK_AND_TWO_INACTIVE_VALS
    ) {
        Some(cur.take(n / 8, "selection mask")?)
    } else {
        None
    };
    Ok(Header {
        code,
        inactive,
        selection,
    })
}

fn cur_err(at: u64, what: String) -> super::error::FileError {
    super::error::FileError::corrupt(what, at)
}

/// The number of values stored after the header.
fn stored_count<T>(codec: &ValueCodec<T>, code: u8, n: usize, value_mask: &[u64]) -> usize {
    if codec.flags & COMPRESS_ACTIVE_MASK != 0 && code != NO_MASK_AND_ALL_VALS {
        count_on(value_mask)
    } else {
        n
    }
}

/// Decodes `bytes`, `dest.len()` values of `size` bytes each, with `get`.
#[inline(always)]
fn decode_all<T>(bytes: &[u8], size: usize, dest: &mut [T], get: impl Fn(&[u8]) -> T) {
    for (d, b) in dest.iter_mut().zip(bytes.chunks_exact(size)) {
        *d = get(b);
    }
}

/// Decodes `bytes`, values of `size` bytes each, into the slots of `dest` that
/// `value_mask` marks, in slot order.
#[inline(always)]
fn decode_active<T>(
    bytes: &[u8],
    size: usize,
    dest: &mut [T],
    value_mask: &[u64],
    get: impl Fn(&[u8]) -> T,
) {
    for (i, b) in Ones::new(value_mask).zip(bytes.chunks_exact(size)) {
        dest[i] = get(b);
    }
}

/// Reads a value array of `dest.len()` slots (a multiple of 64) whose active slots are
/// the bits of `value_mask` (`dest.len() / 64` words). A compressed chunk is inflated
/// into `scratch`. Sizes are checked once per array: the chunk must hold exactly the
/// values the header and mask call for.
pub(crate) fn read_values<T: RawValue>(
    cur: &mut Cursor<'_>,
    dest: &mut [T],
    value_mask: &[u64],
    codec: &ValueCodec<T>,
    scratch: &mut Vec<u8>,
) -> Result<()> {
    let n = dest.len();
    debug_assert_eq!(value_mask.len() * 64, n);
    let h = read_header(cur, n, codec)?;
    let count = stored_count(codec, h.code, n, value_mask);
    if codec.no_chunk(count) {
        fill_inactive(dest, &h);
        return Ok(());
    }
    let bytes = read_chunk(cur, codec.flags, count * codec.elem_bytes(), scratch)?;
    match (count == n, codec.half) {
        (true, false) => decode_all(bytes, T::BYTES, dest, T::get),
        (true, true) => decode_all(bytes, T::HALF_BYTES, dest, T::get_half),
        (false, half) => {
            fill_inactive(dest, &h);
            if half {
                decode_active(bytes, T::HALF_BYTES, dest, value_mask, T::get_half);
            } else {
                decode_active(bytes, T::BYTES, dest, value_mask, T::get);
            }
        }
    }
    Ok(())
}

/// Fills every slot with its inactive value (active slots are overwritten after).
fn fill_inactive<T: RawValue>(dest: &mut [T], h: &Header<'_, T>) {
    let [a, b] = h.inactive;
    match h.selection {
        None => dest.fill(a),
        Some(sel) => {
            for (slots, word) in dest.chunks_exact_mut(64).zip(sel.chunks_exact(8)) {
                let mut w = u64::from_le_bytes(word.try_into().unwrap_or([0; 8]));
                for d in slots {
                    *d = if w & 1 != 0 { b } else { a };
                    w >>= 1;
                }
            }
        }
    }
}

/// Moves past a value array of `n` slots without decoding it.
pub(crate) fn skip_values<T: RawValue>(
    cur: &mut Cursor<'_>,
    n: usize,
    value_mask: &[u64],
    codec: &ValueCodec<T>,
) -> Result<()> {
    let h = read_header(cur, n, codec)?;
    let count = stored_count(codec, h.code, n, value_mask);
    if codec.no_chunk(count) {
        return Ok(());
    }
    skip_chunk(cur, codec.flags, count * codec.elem_bytes())
}

/// Appends `src`'s values, `size` bytes each, written by `put`: all of them, or only
/// the slots `value_mask` marks.
#[inline(always)]
fn encode<T: Copy>(
    out: &mut Vec<u8>,
    size: usize,
    src: &[T],
    value_mask: Option<&[u64]>,
    put: impl Fn(T, &mut [u8]),
) {
    let at = out.len();
    match value_mask {
        None => {
            out.resize(at + src.len() * size, 0);
            for (b, &v) in out[at..].chunks_exact_mut(size).zip(src) {
                put(v, b);
            }
        }
        Some(mask) => {
            out.resize(at + count_on(mask) * size, 0);
            for (b, i) in out[at..].chunks_exact_mut(size).zip(Ones::new(mask)) {
                put(src[i], b);
            }
        }
    }
}

/// Appends the value array `src` (a multiple of 64 slots; `value_mask` marks active
/// slots, `child_mask` slots that hold children, whose values are ignored). Inactive
/// values are compared bit for bit, so every value reads back exactly. `scratch` holds
/// the values to be compressed (reused from array to array).
pub(crate) fn write_values<T: RawValue>(
    out: &mut Vec<u8>,
    src: &[T],
    value_mask: &[u64],
    child_mask: Option<&[u64]>,
    codec: &ValueCodec<T>,
    scratch: &mut Vec<u8>,
) {
    let n = src.len();
    debug_assert_eq!(value_mask.len() * 64, n);
    let (code, inactive) = if codec.flags & COMPRESS_ACTIVE_MASK != 0 {
        choose_code(src, value_mask, child_mask, codec.background)
    } else {
        (NO_MASK_AND_ALL_VALS, [codec.background; 2])
    };
    out.push(code);
    if matches!(
        code,
        NO_MASK_AND_ONE_INACTIVE_VAL | MASK_AND_ONE_INACTIVE_VAL | MASK_AND_TWO_INACTIVE_VALS
    ) {
        let t = |v: T| if codec.half { v.truncate_half() } else { v };
        t(inactive[0]).put(out);
        if code == MASK_AND_TWO_INACTIVE_VALS {
            t(inactive[1]).put(out);
        }
    }
    if code >= MASK_AND_NO_INACTIVE_VALS && code != NO_MASK_AND_ALL_VALS {
        for (slots, &on) in src.chunks_exact(64).zip(value_mask) {
            let mut word = 0u64;
            for (j, v) in slots.iter().enumerate() {
                word |= (v.same_bits(inactive[1]) as u64) << j;
            }
            out.extend_from_slice(&(word & !on).to_le_bytes());
        }
    }
    let active = (code != NO_MASK_AND_ALL_VALS).then_some(value_mask);
    let count = active.map_or(n, count_on);
    if codec.no_chunk(count) {
        return;
    }
    let raw = codec.flags & (COMPRESS_BLOSC | COMPRESS_ZIP) == 0;
    let data = if raw { &mut *out } else { &mut *scratch };
    if !raw {
        data.clear();
    }
    if codec.half {
        encode(data, T::HALF_BYTES, src, active, T::write_half);
    } else {
        encode(data, T::BYTES, src, active, T::write);
    }
    if !raw {
        write_chunk(out, codec.flags, scratch);
    }
}

/// OpenVDB's `MaskCompress`: the code for the inactive values of `src` (child slots
/// skipped) and the one or two values it stores.
fn choose_code<T: RawValue>(
    src: &[T],
    value_mask: &[u64],
    child_mask: Option<&[u64]>,
    bg: T,
) -> (u8, [T; 2]) {
    let mut vals = [bg; 2];
    let mut unique = 0;
    for (k, (slots, &on)) in src.chunks_exact(64).zip(value_mask).enumerate() {
        let mut inactive = !(on | child_mask.map_or(0, |c| c[k]));
        while inactive != 0 {
            let v = slots[inactive.trailing_zeros() as usize];
            inactive &= inactive - 1;
            let seen = (unique > 0 && v.same_bits(vals[0])) || (unique > 1 && v.same_bits(vals[1]));
            if !seen {
                if unique < 2 {
                    vals[unique] = v;
                }
                unique += 1;
                if unique > 2 {
                    return (NO_MASK_AND_ALL_VALS, vals);
                }
            }
        }
    }
    let neg = bg.negated();
    let code = match unique {
        0 => NO_MASK_OR_INACTIVE_VALS,
        1 if vals[0].same_bits(bg) => NO_MASK_OR_INACTIVE_VALS,
        1 if vals[0].same_bits(neg) => NO_MASK_AND_MINUS_BG,
        1 => NO_MASK_AND_ONE_INACTIVE_VAL,
        _ => {
            if !vals[0].same_bits(bg) && !vals[1].same_bits(bg) {
                MASK_AND_TWO_INACTIVE_VALS
            } else if vals[1].same_bits(bg) {
                if vals[0].same_bits(neg) {
                    MASK_AND_NO_INACTIVE_VALS
                } else {
                    MASK_AND_ONE_INACTIVE_VAL
                }
            } else {
                // vals[0] is the background: the other value goes first.
                vals.swap(0, 1);
                if vals[0].same_bits(neg) {
                    MASK_AND_NO_INACTIVE_VALS
                } else {
                    MASK_AND_ONE_INACTIVE_VAL
                }
            }
        }
    };
    (code, vals)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::compression::{COMPRESS_BLOSC, COMPRESS_ZIP};

    fn is_on(words: &[u64], i: usize) -> bool {
        words[i >> 6] >> (i & 63) & 1 != 0
    }

    fn round_trip(src: &[f32], mask: &[u64], flags: u32, half: bool) -> (Vec<f32>, u8) {
        let codec = ValueCodec {
            flags,
            half,
            background: 3.0f32,
        };
        let mut out = Vec::new();
        write_values(&mut out, src, mask, None, &codec, &mut Vec::new());
        let mut dest = vec![0f32; src.len()];
        let mut c = Cursor::new(&out, 0);
        read_values(&mut c, &mut dest, mask, &codec, &mut Vec::new()).unwrap();
        assert_eq!(c.remaining(), 0);
        let mut c = Cursor::new(&out, 0);
        skip_values(&mut c, src.len(), mask, &codec).unwrap();
        assert_eq!(c.remaining(), 0);
        (dest, out[0])
    }

    #[test]
    fn every_code_round_trips_exactly() {
        let mask = [0xffu64, 0, 0, 0, 0, 0, 0, 1 << 63];
        let base: Vec<f32> = (0..512).map(|i| i as f32 * 0.25).collect();
        let with = |f: &dyn Fn(usize) -> f32| -> Vec<f32> {
            (0..512)
                .map(|i| if is_on(&mask, i) { base[i] } else { f(i) })
                .collect()
        };
        let cases: Vec<(Vec<f32>, u8)> = vec![
            (with(&|_| 3.0), 0),
            (with(&|_| -3.0), 1),
            (with(&|_| 7.0), 2),
            (with(&|i| if i % 2 == 0 { -3.0 } else { 3.0 }), 3),
            (with(&|i| if i % 3 == 0 { 3.0 } else { 9.0 }), 4),
            (with(&|i| if i % 3 == 0 { -0.0 } else { 0.0 }), 5),
            (with(&|i| i as f32), 6),
            (with(&|i| if i % 2 == 0 { f32::NAN } else { 3.0 }), 4),
        ];
        for flags in [
            COMPRESS_ACTIVE_MASK,
            COMPRESS_ACTIVE_MASK | COMPRESS_ZIP,
            COMPRESS_ACTIVE_MASK | COMPRESS_BLOSC,
        ] {
            for (src, code) in &cases {
                let (got, c) = round_trip(src, &mask, flags, false);
                assert_eq!(c, *code);
                assert!(got.iter().zip(src).all(|(a, b)| a.to_bits() == b.to_bits()));
            }
        }
        let (got, c) = round_trip(&cases[6].0, &mask, COMPRESS_ZIP, false);
        assert_eq!(c, 6);
        assert_eq!(got, cases[6].0);
    }

    #[test]
    fn half_and_empty_arrays() {
        let mask = [0u64; 8];
        let src = vec![3.0f32; 512];
        let codec = ValueCodec {
            flags: COMPRESS_ACTIVE_MASK | COMPRESS_BLOSC,
            half: true,
            background: 3.0f32,
        };
        let mut out = Vec::new();
        write_values(&mut out, &src, &mask, None, &codec, &mut Vec::new());
        assert_eq!(out, [0], "an empty half array is only its code");
        let (got, _) = round_trip(&[0.1f32; 64], &[!0], COMPRESS_ZIP, true);
        assert_eq!(got[0], half::f16::from_f32(0.1).to_f32());
    }

    #[test]
    fn bad_codes_are_errors() {
        let codec = ValueCodec {
            flags: COMPRESS_ACTIVE_MASK,
            half: false,
            background: 0i32,
        };
        let mut dest = [0i32; 64];
        let inputs: [&[u8]; 3] = [&[9], &[5, 1], &[6, 0, 0]];
        for bytes in inputs {
            let mut cursor = Cursor::new(bytes, 0);
            let read = read_values(&mut cursor, &mut dest, &[0], &codec, &mut Vec::new());
            assert!(read.is_err(), "{bytes:?}");
        }
    }
}
