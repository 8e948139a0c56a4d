//! Per-grid compression settings and the framing of compressed chunks.
//!
//! A grid's node value arrays are written as chunks. Without zip or blosc a chunk is
//! the raw bytes. With either, it is an i64 size, then that many compressed bytes (a
//! zlib stream or a Blosc frame), or, if the size is zero or negative, minus that many
//! raw bytes (data that did not compress).

use std::fmt;
use std::io::Write;

use super::blosc;
use super::bytes::{Cursor, put_i64};
use super::error::{FileError, Result};

/// Flag: chunks are zlib streams (OpenVDB's `COMPRESS_ZIP`).
pub const COMPRESS_ZIP: u32 = 0x1;
/// Flag: nodes store only their active values and what rebuilds the inactive ones
/// (OpenVDB's `COMPRESS_ACTIVE_MASK`).
pub const COMPRESS_ACTIVE_MASK: u32 = 0x2;
/// Flag: chunks are Blosc frames (OpenVDB's `COMPRESS_BLOSC`).
pub const COMPRESS_BLOSC: u32 = 0x4;

/// The codec applied to node value arrays.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default, Hash)]
pub enum Compression {
    /// Raw values.
    None,
    /// zlib (deflate): small files, slow.
    Zip,
    /// Blosc with byte shuffle and LZ4: fast, nearly as small as zip. OpenVDB's default.
    #[default]
    Blosc,
}

impl Compression {
    /// The file's flag bits for this codec, with active-mask compression if `active_mask`.
    pub fn flags(self, active_mask: bool) -> u32 {
        let codec = match self {
            Compression::None => 0,
            Compression::Zip => COMPRESS_ZIP,
            Compression::Blosc => COMPRESS_BLOSC,
        };
        codec | if active_mask { COMPRESS_ACTIVE_MASK } else { 0 }
    }

    /// The codec that flag bits select (blosc wins over zip, as in OpenVDB).
    pub fn from_flags(flags: u32) -> Self {
        if flags & COMPRESS_BLOSC != 0 {
            Compression::Blosc
        } else if flags & COMPRESS_ZIP != 0 {
            Compression::Zip
        } else {
            Compression::None
        }
    }

    /// `none`, `zip` or `blosc`.
    pub fn name(self) -> &'static str {
        match self {
            Compression::None => "none",
            Compression::Zip => "zip",
            Compression::Blosc => "blosc",
        }
    }
}

impl fmt::Display for Compression {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Compression {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "none" => Ok(Compression::None),
            "zip" => Ok(Compression::Zip),
            "blosc" => Ok(Compression::Blosc),
            _ => Err(format!("unknown compression {s:?} (none, zip or blosc)")),
        }
    }
}

/// OpenVDB's description of flag bits (`compressionToString`), e.g. `blosc + active values`:
/// what its writer stores in a grid's `file_compression` metadata.
pub fn flags_to_string(flags: u32) -> String {
    if flags == 0 {
        return "none".into();
    }
    let mut parts = Vec::new();
    if flags & COMPRESS_ZIP != 0 {
        parts.push("zip");
    }
    if flags & COMPRESS_BLOSC != 0 {
        parts.push("blosc");
    }
    if flags & COMPRESS_ACTIVE_MASK != 0 {
        parts.push("active values");
    }
    parts.join(" + ")
}

/// Inflates the zlib stream `src`, which must hold exactly `out.len()` bytes.
pub(crate) fn zlib_decompress_into(src: &[u8], out: &mut [u8]) -> std::result::Result<(), String> {
    use flate2::{Decompress, FlushDecompress, Status};
    let mut z = Decompress::new(true);
    let status = z
        .decompress(src, out, FlushDecompress::Finish)
        .map_err(|e| e.to_string())?;
    let produced = z.total_out() as usize;
    if produced != out.len() {
        return Err(format!(
            "inflates to {produced} bytes where {} were expected",
            out.len()
        ));
    }
    if status != Status::StreamEnd {
        // The output is full: the stream must end here, without more data.
        let consumed = z.total_in() as usize;
        let mut extra = [0u8; 16];
        let status = z
            .decompress(
                &src[consumed.min(src.len())..],
                &mut extra,
                FlushDecompress::Finish,
            )
            .map_err(|e| e.to_string())?;
        if z.total_out() as usize != produced || status != Status::StreamEnd {
            return Err(format!("holds more than the expected {produced} bytes"));
        }
    }
    Ok(())
}

/// Deflates `data` into a zlib stream at the default level (as OpenVDB's `compress2`).
pub(crate) fn zlib_compress(data: &[u8]) -> Vec<u8> {
    let mut z = flate2::write::ZlibEncoder::new(
        Vec::with_capacity(data.len() / 2 + 16),
        flate2::Compression::default(),
    );
    // Writing into a Vec cannot fail.
    let _ = z.write_all(data);
    z.finish().unwrap_or_default()
}

/// Reads a chunk of exactly `nbytes` uncompressed bytes written with `flags`: borrowed
/// from the input where stored raw, else inflated into `scratch`.
pub(crate) fn read_chunk<'a: 's, 's>(
    cur: &mut Cursor<'a>,
    flags: u32,
    nbytes: usize,
    scratch: &'s mut Vec<u8>,
) -> Result<&'s [u8]> {
    if flags & (COMPRESS_BLOSC | COMPRESS_ZIP) == 0 {
        return cur.take(nbytes, "node values");
    }
    let at = cur.offset();
    let size = cur.i64("compressed chunk size")?;
    if size <= 0 {
        let raw = size.unsigned_abs();
        if raw != nbytes as u64 {
            return Err(FileError::corrupt(
                format!("uncompressed chunk of {raw} bytes where {nbytes} were expected"),
                at,
            ));
        }
        return cur.take(nbytes, "uncompressed chunk");
    }
    if size as u64 > cur.remaining() as u64 {
        return Err(FileError::Truncated {
            what: "compressed chunk",
            offset: at,
        });
    }
    let src = cur.take(size as usize, "compressed chunk")?;
    // Every byte is overwritten on success: only growth needs filling.
    scratch.resize(nbytes, 0);
    if flags & COMPRESS_BLOSC != 0 {
        blosc::decompress_into(src, scratch, at + 8)?;
    } else {
        zlib_decompress_into(src, scratch)
            .map_err(|e| FileError::corrupt(format!("zip chunk: {e}"), at + 8))?;
    }
    Ok(scratch)
}

/// Moves past a chunk of `nbytes` uncompressed bytes without decoding it.
pub(crate) fn skip_chunk(cur: &mut Cursor<'_>, flags: u32, nbytes: usize) -> Result<()> {
    if flags & (COMPRESS_BLOSC | COMPRESS_ZIP) == 0 {
        return cur.skip(nbytes, "node values");
    }
    let at = cur.offset();
    let size = cur.i64("compressed chunk size")?;
    if size <= 0 && size.unsigned_abs() != nbytes as u64 {
        return Err(FileError::corrupt(
            format!(
                "uncompressed chunk of {} bytes where {nbytes} were expected",
                size.unsigned_abs()
            ),
            at,
        ));
    }
    let n = size.unsigned_abs();
    if n > cur.remaining() as u64 {
        return Err(FileError::Truncated {
            what: "compressed chunk",
            offset: at,
        });
    }
    cur.skip(n as usize, "compressed chunk")
}

/// Appends `data` as a chunk under `flags`.
pub(crate) fn write_chunk(out: &mut Vec<u8>, flags: u32, data: &[u8]) {
    let packed = if flags & COMPRESS_BLOSC != 0 {
        blosc::compress(data, blosc::OPENVDB_TYPESIZE)
    } else if flags & COMPRESS_ZIP != 0 {
        Some(zlib_compress(data)).filter(|z| z.len() < data.len())
    } else {
        out.extend_from_slice(data);
        return;
    };
    match packed {
        Some(p) => {
            put_i64(out, p.len() as i64);
            out.extend_from_slice(&p);
        }
        None => {
            put_i64(out, -(data.len() as i64));
            out.extend_from_slice(data);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunks_round_trip() {
        let data: Vec<u8> = (0..4096u32).map(|i| (i % 3) as u8).collect();
        for flags in [
            0,
            COMPRESS_ZIP,
            COMPRESS_BLOSC,
            COMPRESS_ZIP | COMPRESS_ACTIVE_MASK,
        ] {
            for len in [0usize, 5, 4096] {
                let mut out = Vec::new();
                write_chunk(&mut out, flags, &data[..len]);
                let mut c = Cursor::new(&out, 0);
                assert_eq!(
                    read_chunk(&mut c, flags, len, &mut Vec::new()).unwrap(),
                    &data[..len]
                );
                assert_eq!(c.remaining(), 0);
                let mut c = Cursor::new(&out, 0);
                skip_chunk(&mut c, flags, len).unwrap();
                assert_eq!(c.remaining(), 0);
                if len > 0 {
                    let mut c = Cursor::new(&out, 0);
                    assert!(read_chunk(&mut c, flags, len + 1, &mut Vec::new()).is_err());
                }
            }
        }
        assert_eq!(
            flags_to_string(COMPRESS_BLOSC | COMPRESS_ACTIVE_MASK),
            "blosc + active values"
        );
        assert_eq!(flags_to_string(0), "none");
        assert_eq!("zip".parse::<Compression>(), Ok(Compression::Zip));
    }

    #[test]
    fn zlib_checks_sizes() {
        let z = zlib_compress(&[7u8; 100]);
        let mut out = [0u8; 100];
        zlib_decompress_into(&z, &mut out).unwrap();
        assert_eq!(out, [7u8; 100]);
        assert!(zlib_decompress_into(&z, &mut [0u8; 99]).is_err());
        assert!(zlib_decompress_into(&z, &mut [0u8; 101]).is_err());
        assert!(zlib_decompress_into(&z[..z.len() / 2], &mut out).is_err());
        assert!(zlib_decompress_into(b"garbage!", &mut out).is_err());
    }
}
