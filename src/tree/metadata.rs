//! Named, typed metadata of grids and files (OpenVDB's `MetaMap` of `Metadata`).

use std::collections::BTreeMap;

use glam::{DVec3, IVec3, Vec3};

/// One metadata value. The known types carry their value; any other type (from a file
/// written by another program) is kept as its type name and raw bytes, so that it is
/// written back unchanged.
#[derive(Clone, Debug, PartialEq)]
pub enum MetaValue {
    /// A UTF-8 string (OpenVDB `string`).
    String(String),
    /// A boolean (`bool`).
    Bool(bool),
    /// A 32-bit integer (`int32`).
    Int32(i32),
    /// A 64-bit integer (`int64`).
    Int64(i64),
    /// A 32-bit float (`float`).
    Float(f32),
    /// A 64-bit float (`double`).
    Double(f64),
    /// Three 32-bit integers (`vec3i`): OpenVDB's `file_bbox_min` and `file_bbox_max`.
    Vec3i(IVec3),
    /// Three 32-bit floats (`vec3s`).
    Vec3s(Vec3),
    /// Three 64-bit floats (`vec3d`).
    Vec3d(DVec3),
    /// A value of a type oxvdb does not interpret: its OpenVDB type name and the bytes
    /// of its value as stored in a file.
    Unknown {
        /// The type name as stored in the file (for example `mat4d`).
        type_name: String,
        /// The value's bytes, exactly as stored.
        bytes: Vec<u8>,
    },
}

impl MetaValue {
    /// The type name OpenVDB gives this value (`string`, `bool`, `int32`, `int64`,
    /// `float`, `double`, `vec3i`, `vec3s`, `vec3d`, or the stored name).
    pub fn type_name(&self) -> &str {
        match self {
            MetaValue::String(_) => "string",
            MetaValue::Bool(_) => "bool",
            MetaValue::Int32(_) => "int32",
            MetaValue::Int64(_) => "int64",
            MetaValue::Float(_) => "float",
            MetaValue::Double(_) => "double",
            MetaValue::Vec3i(_) => "vec3i",
            MetaValue::Vec3s(_) => "vec3s",
            MetaValue::Vec3d(_) => "vec3d",
            MetaValue::Unknown { type_name, .. } => type_name,
        }
    }

    /// The string, if this is a string value.
    pub fn as_str(&self) -> Option<&str> {
        match self {
            MetaValue::String(s) => Some(s),
            _ => None,
        }
    }

    /// The boolean, if this is a bool value.
    pub fn as_bool(&self) -> Option<bool> {
        match self {
            MetaValue::Bool(b) => Some(*b),
            _ => None,
        }
    }

    /// The value as an i64, if it is an `int32` or `int64`.
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            MetaValue::Int32(v) => Some(*v as i64),
            MetaValue::Int64(v) => Some(*v),
            _ => None,
        }
    }

    /// The value as an f64, if it is a `float` or `double`.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            MetaValue::Float(v) => Some(*v as f64),
            MetaValue::Double(v) => Some(*v),
            _ => None,
        }
    }
}

impl From<&str> for MetaValue {
    fn from(s: &str) -> Self {
        MetaValue::String(s.to_owned())
    }
}

impl From<String> for MetaValue {
    fn from(s: String) -> Self {
        MetaValue::String(s)
    }
}

impl From<bool> for MetaValue {
    fn from(v: bool) -> Self {
        MetaValue::Bool(v)
    }
}

impl From<i32> for MetaValue {
    fn from(v: i32) -> Self {
        MetaValue::Int32(v)
    }
}

impl From<i64> for MetaValue {
    fn from(v: i64) -> Self {
        MetaValue::Int64(v)
    }
}

impl From<f32> for MetaValue {
    fn from(v: f32) -> Self {
        MetaValue::Float(v)
    }
}

impl From<f64> for MetaValue {
    fn from(v: f64) -> Self {
        MetaValue::Double(v)
    }
}

impl From<IVec3> for MetaValue {
    fn from(v: IVec3) -> Self {
        MetaValue::Vec3i(v)
    }
}

impl From<Vec3> for MetaValue {
    fn from(v: Vec3) -> Self {
        MetaValue::Vec3s(v)
    }
}

impl From<DVec3> for MetaValue {
    fn from(v: DVec3) -> Self {
        MetaValue::Vec3d(v)
    }
}

/// Metadata by name, iterated in ascending byte order of the names, as OpenVDB's
/// `MetaMap` (a `std::map<std::string, ...>`) stores and writes it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MetaMap {
    entries: BTreeMap<String, MetaValue>,
}

impl MetaMap {
    /// An empty map.
    pub fn new() -> Self {
        MetaMap::default()
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// True if the map holds nothing.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The value named `name`.
    pub fn get(&self, name: &str) -> Option<&MetaValue> {
        self.entries.get(name)
    }

    /// True if a value is named `name`.
    pub fn contains(&self, name: &str) -> bool {
        self.entries.contains_key(name)
    }

    /// Sets `name` to `value`, returning the value it replaces.
    pub fn insert(
        &mut self,
        name: impl Into<String>,
        value: impl Into<MetaValue>,
    ) -> Option<MetaValue> {
        self.entries.insert(name.into(), value.into())
    }

    /// Removes and returns the value named `name`.
    pub fn remove(&mut self, name: &str) -> Option<MetaValue> {
        self.entries.remove(name)
    }

    /// Removes every entry.
    pub fn clear(&mut self) {
        self.entries.clear();
    }

    /// The entries in name order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = (&str, &MetaValue)> {
        self.entries.iter().map(|(k, v)| (k.as_str(), v))
    }

    /// The string named `name`, if there is one of type string.
    pub fn get_str(&self, name: &str) -> Option<&str> {
        self.get(name).and_then(MetaValue::as_str)
    }

    /// The boolean named `name`, if there is one of type bool.
    pub fn get_bool(&self, name: &str) -> Option<bool> {
        self.get(name).and_then(MetaValue::as_bool)
    }
}

impl<K: Into<String>, V: Into<MetaValue>> FromIterator<(K, V)> for MetaMap {
    fn from_iter<I: IntoIterator<Item = (K, V)>>(iter: I) -> Self {
        MetaMap {
            entries: iter
                .into_iter()
                .map(|(k, v)| (k.into(), v.into()))
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ordered_typed_entries() {
        let mut m = MetaMap::new();
        m.insert("zeta", 1i32);
        m.insert("alpha", "x");
        m.insert("Beta", true);
        assert_eq!(
            m.iter().map(|(k, _)| k).collect::<Vec<_>>(),
            ["Beta", "alpha", "zeta"]
        );
        assert_eq!(m.get_str("alpha"), Some("x"));
        assert_eq!(m.get_bool("Beta"), Some(true));
        assert_eq!(m.get("zeta").unwrap().type_name(), "int32");
        assert_eq!(m.insert("zeta", 2i64), Some(MetaValue::Int32(1)));
        assert_eq!(m.get("zeta").and_then(MetaValue::as_i64), Some(2));
        assert_eq!(m.remove("alpha"), Some(MetaValue::from("x")));
        assert_eq!(m.len(), 2);
        let u = MetaValue::Unknown {
            type_name: "mat4d".into(),
            bytes: vec![0; 128],
        };
        assert_eq!(u.type_name(), "mat4d");
    }
}
