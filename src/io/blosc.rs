//! Blosc 1 frames, as OpenVDB writes them with `COMPRESS_BLOSC`: byte shuffle and LZ4.
//!
//! A frame is a 16-byte header (format version 2, codec format version, flags, type
//! size, uncompressed size, block size, frame size, all little-endian), then, unless the
//! data is stored as is (flag 0x02), one u32 start offset per block and, per block, one
//! or `typesize` compressed streams, each a u32 size and its bytes (a size equal to the
//! stream's uncompressed size means the bytes are stored as is). Flag 0x01 means the
//! block was byte-shuffled: byte `j` of every `typesize`-byte element stored together.
//! Flag 0x10 means streams were not split by byte position; bits 5-7 name the codec.

use super::compression::zlib_decompress_into;
use super::error::{FileError, Result};

const HEADER: usize = 16;
const VERSION_FORMAT: u8 = 2;
const LZ4_VERSION_FORMAT: u8 = 1;
const FLAG_SHUFFLE: u8 = 0x01;
const FLAG_MEMCPYED: u8 = 0x02;
const FLAG_BITSHUFFLE: u8 = 0x04;
const FLAG_RESERVED: u8 = 0x08;
const FLAG_DONT_SPLIT: u8 = 0x10;
const CODEC_LZ4: u8 = 1;
const CODEC_ZLIB: u8 = 3;
/// Blosc splits a block into per-byte streams only for at least this many elements.
const MIN_SPLIT_ELEMENTS: usize = 128;
const MAX_SPLITS: usize = 16;
/// The type size OpenVDB passes to Blosc for every value type.
pub(crate) const OPENVDB_TYPESIZE: usize = 4;

fn u32_at(b: &[u8], at: usize) -> Option<u32> {
    b.get(at..at.checked_add(4)?)
        .map(|s| u32::from_le_bytes([s[0], s[1], s[2], s[3]]))
}

/// Groups byte `j` of each `ts`-byte element together; trailing bytes stay in place.
pub(crate) fn shuffle(ts: usize, src: &[u8], dst: &mut [u8]) {
    let q = src.len() / ts;
    for j in 0..ts {
        for i in 0..q {
            dst[j * q + i] = src[i * ts + j];
        }
    }
    dst[q * ts..].copy_from_slice(&src[q * ts..]);
}

/// The inverse of [`shuffle`].
pub(crate) fn unshuffle(ts: usize, src: &[u8], dst: &mut [u8]) {
    let q = src.len() / ts;
    for j in 0..ts {
        for i in 0..q {
            dst[i * ts + j] = src[j * q + i];
        }
    }
    dst[q * ts..].copy_from_slice(&src[q * ts..]);
}

/// Decodes a frame that must hold exactly `out.len()` bytes into `out`. `at` is the
/// frame's file offset, for error messages.
pub(crate) fn decompress_into(frame: &[u8], out: &mut [u8], at: u64) -> Result<()> {
    let bad = |what: String| FileError::corrupt(format!("blosc chunk: {what}"), at);
    if frame.len() < HEADER {
        return Err(bad(format!(
            "{} bytes, shorter than its header",
            frame.len()
        )));
    }
    let (version, flags, typesize) = (frame[0], frame[2], frame[3] as usize);
    let nbytes = u32_at(frame, 4).unwrap_or(0) as usize;
    let blocksize = u32_at(frame, 8).unwrap_or(0) as usize;
    let cbytes = u32_at(frame, 12).unwrap_or(0) as usize;
    if version == 0 || version > VERSION_FORMAT {
        return Err(FileError::Unsupported(format!(
            "blosc format version {version}"
        )));
    }
    if flags & (FLAG_RESERVED | FLAG_BITSHUFFLE) != 0 {
        return Err(FileError::Unsupported(format!(
            "blosc flags {flags:#04x} (bit shuffle or reserved bits)"
        )));
    }
    if nbytes != out.len() {
        return Err(bad(format!(
            "holds {nbytes} bytes where {} were expected",
            out.len()
        )));
    }
    if cbytes > frame.len() || cbytes < HEADER {
        return Err(bad(format!(
            "frame size {cbytes} does not fit its {} bytes",
            frame.len()
        )));
    }
    if nbytes == 0 {
        return Ok(());
    }
    if typesize == 0 || blocksize == 0 {
        return Err(bad("zero type size or block size".into()));
    }
    let frame = &frame[..cbytes];
    if flags & FLAG_MEMCPYED != 0 {
        if cbytes != nbytes + HEADER {
            return Err(bad("stored frame has the wrong size".into()));
        }
        out.copy_from_slice(&frame[HEADER..]);
        return Ok(());
    }
    let codec = flags >> 5;
    if codec != CODEC_LZ4 && codec != CODEC_ZLIB {
        return Err(FileError::Unsupported(format!(
            "blosc codec {codec} (only LZ4 and zlib are read)"
        )));
    }
    let nblocks = nbytes.div_ceil(blocksize);
    let leftover = nbytes % blocksize;
    if nblocks > (cbytes - HEADER) / 4 {
        return Err(bad(format!("{nblocks} blocks do not fit the frame")));
    }
    let shuffled = flags & FLAG_SHUFFLE != 0 && typesize > 1;
    let mut tmp = if shuffled {
        vec![0u8; blocksize.min(nbytes)]
    } else {
        Vec::new()
    };
    for j in 0..nblocks {
        let last_partial = j == nblocks - 1 && leftover > 0;
        let bsize = if last_partial { leftover } else { blocksize };
        let dest = &mut out[j * blocksize..j * blocksize + bsize];
        let nsplits = if flags & FLAG_DONT_SPLIT == 0
            && typesize <= MAX_SPLITS
            && bsize / typesize >= MIN_SPLIT_ELEMENTS
            && !last_partial
        {
            typesize
        } else {
            1
        };
        let neblock = bsize / nsplits;
        if neblock * nsplits != bsize {
            return Err(bad(format!(
                "block of {bsize} bytes cannot split into {nsplits} streams"
            )));
        }
        let target: &mut [u8] = if shuffled { &mut tmp[..bsize] } else { dest };
        let mut pos = u32_at(frame, HEADER + 4 * j).unwrap_or(u32::MAX) as usize;
        for s in 0..nsplits {
            let csize = u32_at(frame, pos)
                .ok_or_else(|| bad(format!("block {j} starts outside the frame")))?
                as usize;
            pos += 4;
            let src = frame
                .get(pos..pos.saturating_add(csize))
                .ok_or_else(|| bad(format!("stream of block {j} overruns the frame")))?;
            let part = &mut target[s * neblock..(s + 1) * neblock];
            if csize == neblock {
                part.copy_from_slice(src);
            } else if codec == CODEC_LZ4 {
                let n = lz4_flex::block::decompress_into(src, part)
                    .map_err(|e| bad(format!("LZ4 stream of block {j}: {e}")))?;
                if n != neblock {
                    return Err(bad(format!(
                        "LZ4 stream of block {j} holds {n} bytes, not {neblock}"
                    )));
                }
            } else {
                zlib_decompress_into(src, part)
                    .map_err(|e| bad(format!("zlib stream of block {j}: {e}")))?;
            }
            pos += csize;
        }
        if shuffled {
            unshuffle(typesize, &tmp[..bsize], dest);
        }
    }
    Ok(())
}

/// Encodes `data` as one shuffled, LZ4-compressed frame with Blosc's type size `ts`
/// (OpenVDB always uses 4), splitting the block into per-byte streams where Blosc
/// would. `None` if the frame would not be smaller than the data stored as is.
pub(crate) fn compress(data: &[u8], ts: usize) -> Option<Vec<u8>> {
    let n = data.len();
    if n < MIN_SPLIT_ELEMENTS || n > i32::MAX as usize - HEADER {
        return None;
    }
    let split = n % ts == 0 && ts <= MAX_SPLITS && n / ts >= MIN_SPLIT_ELEMENTS;
    let nsplits = if split { ts } else { 1 };
    let neblock = n / nsplits;
    let mut shuffled = vec![0u8; n];
    shuffle(ts, data, &mut shuffled);
    let mut flags = FLAG_SHUFFLE | (CODEC_LZ4 << 5);
    if !split {
        flags |= FLAG_DONT_SPLIT;
    }
    let mut frame = Vec::with_capacity(n / 2 + HEADER + 4 + 4 * nsplits);
    frame.extend_from_slice(&[VERSION_FORMAT, LZ4_VERSION_FORMAT, flags, ts as u8]);
    frame.extend_from_slice(&(n as u32).to_le_bytes());
    frame.extend_from_slice(&(n as u32).to_le_bytes()); // one block
    frame.extend_from_slice(&[0; 4]); // frame size, below
    frame.extend_from_slice(&((HEADER + 4) as u32).to_le_bytes()); // block start
    for part in shuffled.chunks_exact(neblock) {
        let packed = lz4_flex::block::compress(part);
        let stored: &[u8] = if packed.len() < neblock {
            &packed
        } else {
            part
        };
        frame.extend_from_slice(&(stored.len() as u32).to_le_bytes());
        frame.extend_from_slice(stored);
        if frame.len() >= n + HEADER {
            return None;
        }
    }
    let total = frame.len() as u32;
    frame[12..16].copy_from_slice(&total.to_le_bytes());
    Some(frame)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shuffle_inverts() {
        let src: Vec<u8> = (0..23).collect();
        let mut a = vec![0; 23];
        let mut b = vec![0; 23];
        shuffle(4, &src, &mut a);
        assert_eq!(&a[..5], &[0, 4, 8, 12, 16]);
        assert_eq!(&a[20..], &[20, 21, 22]);
        unshuffle(4, &a, &mut b);
        assert_eq!(b, src);
    }

    #[test]
    fn frames_round_trip() {
        for n in [128usize, 130, 2048, 6144, 1026] {
            let data: Vec<u8> = (0..n).map(|i| ((i / 7) % 5) as u8).collect();
            let frame = compress(&data, 4).expect("compressible");
            let mut out = vec![0; n];
            decompress_into(&frame, &mut out, 0).unwrap();
            assert_eq!(out, data, "n = {n}");
            // Wrong expected size, truncation and garbage are errors, not panics.
            assert!(decompress_into(&frame, &mut vec![0; n + 1], 0).is_err());
            for cut in [0, 5, 16, 20, frame.len() - 1] {
                let _ = decompress_into(&frame[..cut], &mut out, 0);
            }
            let mut bad = frame.clone();
            for b in &mut bad[16..] {
                *b ^= 0x5a;
            }
            let _ = decompress_into(&bad, &mut out, 0);
        }
        assert!(compress(&[1, 2, 3], 4).is_none());
    }

    #[test]
    fn stored_frame() {
        let data: Vec<u8> = (0..40).collect();
        let mut frame = vec![2, 1, FLAG_MEMCPYED | FLAG_SHUFFLE, 4];
        frame.extend_from_slice(&40u32.to_le_bytes());
        frame.extend_from_slice(&40u32.to_le_bytes());
        frame.extend_from_slice(&56u32.to_le_bytes());
        frame.extend_from_slice(&data);
        let mut out = vec![0; 40];
        decompress_into(&frame, &mut out, 0).unwrap();
        assert_eq!(out, data);
    }
}
