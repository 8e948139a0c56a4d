//! Little-endian primitives: a bounds-checked cursor over file bytes, and appends to an
//! output buffer. Every read checks the length first, so malformed input is an error.

use crate::math::Coord;
use crate::tree::Mask;

use super::error::{FileError, Result};

/// A read position in a byte slice that came from offset `base` of the file.
#[derive(Clone)]
pub(crate) struct Cursor<'a> {
    data: &'a [u8],
    pos: usize,
    base: u64,
}

impl<'a> Cursor<'a> {
    /// Reads `data`, which starts at byte `base` of the file.
    pub(crate) fn new(data: &'a [u8], base: u64) -> Self {
        Cursor { data, pos: 0, base }
    }

    /// The file offset of the next byte.
    pub(crate) fn offset(&self) -> u64 {
        self.base + self.pos as u64
    }

    /// Index of the next byte in the slice.
    pub(crate) fn pos(&self) -> usize {
        self.pos
    }

    /// A cursor over bytes `start..end` of the same slice (`start <= end <= len`).
    pub(crate) fn slice(&self, start: usize, end: usize) -> Cursor<'a> {
        Cursor::new(&self.data[start..end], self.base + start as u64)
    }

    /// Bytes left.
    pub(crate) fn remaining(&self) -> usize {
        self.data.len() - self.pos
    }

    /// The next `n` bytes.
    #[inline]
    pub(crate) fn take(&mut self, n: usize, what: &'static str) -> Result<&'a [u8]> {
        if n > self.remaining() {
            return Err(FileError::Truncated {
                what,
                offset: self.offset(),
            });
        }
        let s = &self.data[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    /// Skips `n` bytes.
    pub(crate) fn skip(&mut self, n: usize, what: &'static str) -> Result<()> {
        self.take(n, what).map(|_| ())
    }

    /// The next `N` bytes as an array.
    #[inline]
    pub(crate) fn array<const N: usize>(&mut self, what: &'static str) -> Result<[u8; N]> {
        let s = self.take(N, what)?;
        let mut a = [0u8; N];
        a.copy_from_slice(s);
        Ok(a)
    }

    pub(crate) fn u8(&mut self, what: &'static str) -> Result<u8> {
        Ok(self.array::<1>(what)?[0])
    }

    pub(crate) fn u32(&mut self, what: &'static str) -> Result<u32> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }

    pub(crate) fn i32(&mut self, what: &'static str) -> Result<i32> {
        Ok(i32::from_le_bytes(self.array(what)?))
    }

    pub(crate) fn i64(&mut self, what: &'static str) -> Result<i64> {
        Ok(i64::from_le_bytes(self.array(what)?))
    }

    pub(crate) fn f64(&mut self, what: &'static str) -> Result<f64> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }

    /// Three i32 (a `Coord`).
    pub(crate) fn coord(&mut self, what: &'static str) -> Result<Coord> {
        let b = self.array::<12>(what)?;
        let c = |i: usize| i32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
        Ok(Coord::new(c(0), c(4), c(8)))
    }

    /// A length-prefixed byte string (u32 length, then the bytes).
    pub(crate) fn bytes(&mut self, what: &'static str) -> Result<&'a [u8]> {
        let n = self.u32(what)? as usize;
        self.take(n, what)
    }

    /// A length-prefixed UTF-8 string (names and type names).
    pub(crate) fn string(&mut self, what: &'static str) -> Result<String> {
        let at = self.offset();
        let b = self.bytes(what)?;
        String::from_utf8(b.to_vec())
            .map_err(|_| FileError::corrupt(format!("{what} is not valid UTF-8"), at))
    }

    /// A node mask of `W` little-endian 64-bit words.
    pub(crate) fn mask<const W: usize>(&mut self, what: &'static str) -> Result<Mask<W>> {
        let b = self.take(W * 8, what)?;
        let mut m = Mask::<W>::OFF;
        for (w, chunk) in m.words_mut().iter_mut().zip(b.chunks_exact(8)) {
            *w = u64::from_le_bytes(chunk.try_into().unwrap_or([0; 8]));
        }
        Ok(m)
    }
}

/// Appends a u32.
pub(crate) fn put_u32(out: &mut Vec<u8>, v: u32) {
    out.extend_from_slice(&v.to_le_bytes());
}

/// Appends an i32.
pub(crate) fn put_i32(out: &mut Vec<u8>, v: i32) {
    out.extend_from_slice(&v.to_le_bytes());
}

/// Appends an i64.
pub(crate) fn put_i64(out: &mut Vec<u8>, v: i64) {
    out.extend_from_slice(&v.to_le_bytes());
}

/// Appends an f64.
pub(crate) fn put_f64(out: &mut Vec<u8>, v: f64) {
    out.extend_from_slice(&v.to_le_bytes());
}

/// Appends a `Coord` as three i32.
pub(crate) fn put_coord(out: &mut Vec<u8>, c: Coord) {
    put_i32(out, c.x);
    put_i32(out, c.y);
    put_i32(out, c.z);
}

/// Appends a length-prefixed byte string. The caller has checked that it fits a u32.
pub(crate) fn put_bytes(out: &mut Vec<u8>, b: &[u8]) {
    put_u32(out, b.len() as u32);
    out.extend_from_slice(b);
}

/// Appends the words of a mask.
pub(crate) fn put_mask<const W: usize>(out: &mut Vec<u8>, m: &Mask<W>) {
    for w in m.words() {
        out.extend_from_slice(&w.to_le_bytes());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_and_bounds() {
        let mut out = Vec::new();
        put_u32(&mut out, 7);
        put_bytes(&mut out, b"abc");
        put_coord(&mut out, Coord::new(-1, 2, -3));
        let mut c = Cursor::new(&out, 100);
        assert_eq!(c.u32("a").unwrap(), 7);
        assert_eq!(c.string("b").unwrap(), "abc");
        assert_eq!(c.coord("c").unwrap(), Coord::new(-1, 2, -3));
        assert_eq!(c.offset(), 100 + out.len() as u64);
        assert!(matches!(
            c.u8("d"),
            Err(FileError::Truncated { what: "d", .. })
        ));
        let huge = u32::MAX.to_le_bytes();
        assert!(Cursor::new(&huge, 0).bytes("e").is_err());
    }
}
