//! Metadata maps in a file: a u32 count, then per entry its name, its type name (both
//! length-prefixed strings) and its value as a u32 byte count and the bytes.

use glam::{DVec3, IVec3, Vec3};

use crate::tree::{MetaMap, MetaValue};

use super::bytes::{Cursor, put_bytes, put_u32};
use super::error::{FileError, Result};

/// The grid metadata OpenVDB's writer adds for its delayed loading; its contents are
/// only valid for the file they came from, so readers drop it (as OpenVDB does).
pub(crate) const DELAYED_LOAD: &str = "file_delayed_load";

fn fixed<const N: usize>(b: &[u8]) -> [u8; N] {
    let mut a = [0u8; N];
    a.copy_from_slice(b);
    a
}

fn f32s(b: &[u8]) -> Vec3 {
    Vec3::new(
        f32::from_le_bytes(fixed(&b[0..4])),
        f32::from_le_bytes(fixed(&b[4..8])),
        f32::from_le_bytes(fixed(&b[8..12])),
    )
}

/// The value of type `type_name` stored as `b`, or `None` for types kept as raw bytes.
fn decode_value(type_name: &str, b: &[u8]) -> std::result::Result<Option<MetaValue>, usize> {
    let want = |n: usize| if b.len() == n { Ok(()) } else { Err(n) };
    Ok(Some(match type_name {
        "string" => match std::str::from_utf8(b) {
            Ok(s) => MetaValue::String(s.to_owned()),
            Err(_) => return Ok(None),
        },
        "bool" => {
            want(1)?;
            MetaValue::Bool(b[0] != 0)
        }
        "int32" => {
            want(4)?;
            MetaValue::Int32(i32::from_le_bytes(fixed(b)))
        }
        "int64" => {
            want(8)?;
            MetaValue::Int64(i64::from_le_bytes(fixed(b)))
        }
        "float" => {
            want(4)?;
            MetaValue::Float(f32::from_le_bytes(fixed(b)))
        }
        "double" => {
            want(8)?;
            MetaValue::Double(f64::from_le_bytes(fixed(b)))
        }
        "vec3i" => {
            want(12)?;
            let i = |k: usize| i32::from_le_bytes(fixed(&b[k..k + 4]));
            MetaValue::Vec3i(IVec3::new(i(0), i(4), i(8)))
        }
        "vec3s" => {
            want(12)?;
            MetaValue::Vec3s(f32s(b))
        }
        "vec3d" => {
            want(24)?;
            let d = |k: usize| f64::from_le_bytes(fixed(&b[k..k + 8]));
            MetaValue::Vec3d(DVec3::new(d(0), d(8), d(16)))
        }
        _ => return Ok(None),
    }))
}

/// The bytes a metadata value is stored as in a file (after its u32 byte count).
pub fn encode_meta_value(v: &MetaValue) -> Vec<u8> {
    let mut out = Vec::new();
    match v {
        MetaValue::String(s) => out.extend_from_slice(s.as_bytes()),
        MetaValue::Bool(b) => out.push(*b as u8),
        MetaValue::Int32(i) => out.extend_from_slice(&i.to_le_bytes()),
        MetaValue::Int64(i) => out.extend_from_slice(&i.to_le_bytes()),
        MetaValue::Float(f) => out.extend_from_slice(&f.to_le_bytes()),
        MetaValue::Double(f) => out.extend_from_slice(&f.to_le_bytes()),
        MetaValue::Vec3i(v) => v
            .to_array()
            .iter()
            .for_each(|c| out.extend_from_slice(&c.to_le_bytes())),
        MetaValue::Vec3s(v) => v
            .to_array()
            .iter()
            .for_each(|c| out.extend_from_slice(&c.to_le_bytes())),
        MetaValue::Vec3d(v) => v
            .to_array()
            .iter()
            .for_each(|c| out.extend_from_slice(&c.to_le_bytes())),
        MetaValue::Unknown { bytes, .. } => out.extend_from_slice(bytes),
    }
    out
}

/// Reads a metadata map. Entries of unknown types whose name starts with `__` (OpenVDB's
/// temporary metadata) and, if `grid` is set, OpenVDB's delayed-load table are dropped,
/// as OpenVDB's reader drops them; a repeated name keeps the last value.
pub(crate) fn read_meta_map(cur: &mut Cursor<'_>, grid: bool) -> Result<MetaMap> {
    let at = cur.offset();
    let count = cur.u32("metadata count")? as usize;
    if count > cur.remaining() / 12 {
        return Err(FileError::corrupt(
            format!("metadata count {count} exceeds the data"),
            at,
        ));
    }
    let mut map = MetaMap::new();
    for _ in 0..count {
        let at = cur.offset();
        let name = cur.string("metadata name")?;
        let type_name = cur.string("metadata type name")?;
        let bytes = cur.bytes("metadata value")?;
        if name.is_empty() {
            return Err(FileError::corrupt("metadata with an empty name", at));
        }
        let value = match decode_value(&type_name, bytes) {
            Ok(Some(v)) => v,
            Ok(None) => {
                if type_name.starts_with("__") {
                    continue;
                }
                MetaValue::Unknown {
                    type_name,
                    bytes: bytes.to_vec(),
                }
            }
            Err(n) => {
                return Err(FileError::corrupt(
                    format!(
                        "metadata {name:?} of type {type_name} has {} bytes, not {n}",
                        bytes.len()
                    ),
                    at,
                ));
            }
        };
        if grid && name == DELAYED_LOAD {
            continue;
        }
        map.insert(name, value);
    }
    Ok(map)
}

/// Checks that a map can be written (non-empty names, sizes that fit the format).
pub(crate) fn check_meta_map(map: &MetaMap) -> Result<()> {
    for (name, v) in map.iter() {
        let size = match v {
            MetaValue::String(s) => s.len(),
            MetaValue::Unknown { type_name, bytes } => {
                if type_name.is_empty() || type_name.len() > u32::MAX as usize {
                    return Err(FileError::InvalidArgument(format!(
                        "metadata {name:?} has an unusable type name"
                    )));
                }
                bytes.len()
            }
            _ => 0,
        };
        if name.is_empty() || name.len() > u32::MAX as usize || size > u32::MAX as usize {
            return Err(FileError::InvalidArgument(format!(
                "metadata {name:?} has an empty or oversized name or value"
            )));
        }
    }
    Ok(())
}

/// Appends a metadata map (checked by [`check_meta_map`]).
pub(crate) fn write_meta_map(out: &mut Vec<u8>, map: &MetaMap) {
    put_u32(out, map.len() as u32);
    for (name, v) in map.iter() {
        put_bytes(out, name.as_bytes());
        put_bytes(out, v.type_name().as_bytes());
        put_bytes(out, &encode_meta_value(v));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_drops() {
        let mut m = MetaMap::new();
        m.insert("class", "level set");
        m.insert("b", true);
        m.insert("i", -4i32);
        m.insert("l", 1i64 << 40);
        m.insert("f", 0.5f32);
        m.insert("d", -0.25f64);
        m.insert("vi", IVec3::new(1, -2, 3));
        m.insert("vs", Vec3::new(1.0, 2.0, 3.0));
        m.insert("vd", DVec3::new(1.0, 2.0, 3.5));
        m.insert(
            "m",
            MetaValue::Unknown {
                type_name: "mat4d".into(),
                bytes: vec![1; 128],
            },
        );
        m.insert(
            DELAYED_LOAD,
            MetaValue::Unknown {
                type_name: "__delayedload".into(),
                bytes: vec![0; 3],
            },
        );
        m.insert(
            "latin1",
            MetaValue::Unknown {
                type_name: "string".into(),
                bytes: vec![0xe9],
            },
        );
        check_meta_map(&m).unwrap();
        let mut out = Vec::new();
        write_meta_map(&mut out, &m);
        let back = read_meta_map(&mut Cursor::new(&out, 0), true).unwrap();
        let mut want = m.clone();
        want.remove(DELAYED_LOAD);
        assert_eq!(back, want);
        // Truncations are errors.
        for cut in 0..out.len() {
            assert!(read_meta_map(&mut Cursor::new(&out[..cut], 0), true).is_err());
        }
    }

    #[test]
    fn bad_sizes_and_names() {
        let mut out = Vec::new();
        put_u32(&mut out, 1);
        put_bytes(&mut out, b"x");
        put_bytes(&mut out, b"int32");
        put_bytes(&mut out, &[1, 2]);
        assert!(read_meta_map(&mut Cursor::new(&out, 0), false).is_err());
        let mut m = MetaMap::new();
        m.insert("", 1i32);
        assert!(check_meta_map(&m).is_err());
    }
}
