//! Transforms in a file: the map's type name, then its parameters as f64.
//!
//! | map                        | stored                                                   |
//! |----------------------------|----------------------------------------------------------|
//! | `TranslationMap`           | translation                                              |
//! | `ScaleMap`, `UniformScaleMap` | scale, voxel size, 1/scale, 1/scale², 1/(2 scale)     |
//! | `ScaleTranslateMap`, `UniformScaleTranslateMap` | translation, then as `ScaleMap`    |
//! | `AffineMap`                | 4x4 matrix, row-major, row vectors (translation in row 3) |
//!
//! Other maps (unitary, frustum, ...) are not read.

use glam::{DAffine3, DMat3, DVec3};

use crate::math::Transform;

use super::bytes::{Cursor, put_bytes, put_f64};
use super::error::{FileError, Result};

/// The kind of linear map a file stores a transform as (OpenVDB's map types).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
pub enum MapType {
    /// `AffineMap`: any invertible affine map.
    Affine,
    /// `ScaleMap`: per-axis voxel size.
    Scale,
    /// `UniformScaleMap`: one voxel size (OpenVDB's default for new grids).
    UniformScale,
    /// `TranslationMap`: unit voxels, moved.
    Translation,
    /// `ScaleTranslateMap`: per-axis voxel size, then a translation.
    ScaleTranslate,
    /// `UniformScaleTranslateMap`: one voxel size, then a translation.
    UniformScaleTranslate,
}

impl MapType {
    /// Every map type.
    pub const ALL: [MapType; 6] = [
        MapType::Affine,
        MapType::Scale,
        MapType::UniformScale,
        MapType::Translation,
        MapType::ScaleTranslate,
        MapType::UniformScaleTranslate,
    ];

    /// OpenVDB's name of the map type (`AffineMap`, `ScaleMap`, ...).
    pub fn name(self) -> &'static str {
        match self {
            MapType::Affine => "AffineMap",
            MapType::Scale => "ScaleMap",
            MapType::UniformScale => "UniformScaleMap",
            MapType::Translation => "TranslationMap",
            MapType::ScaleTranslate => "ScaleTranslateMap",
            MapType::UniformScaleTranslate => "UniformScaleTranslateMap",
        }
    }

    /// The map type of an OpenVDB name.
    pub fn from_name(name: &str) -> Option<MapType> {
        MapType::ALL.into_iter().find(|m| m.name() == name)
    }

    /// True if this map type can represent `t` exactly.
    pub fn fits(self, t: &Transform) -> bool {
        let a = t.affine();
        let m = a.matrix3;
        let diagonal = m.x_axis.y == 0.0
            && m.x_axis.z == 0.0
            && m.y_axis.x == 0.0
            && m.y_axis.z == 0.0
            && m.z_axis.x == 0.0
            && m.z_axis.y == 0.0;
        let uniform = m.x_axis.x == m.y_axis.y && m.y_axis.y == m.z_axis.z;
        let moved = a.translation != DVec3::ZERO;
        match self {
            MapType::Affine => true,
            MapType::Scale => diagonal && !moved,
            MapType::UniformScale => diagonal && uniform && !moved,
            MapType::Translation => m == DMat3::IDENTITY,
            MapType::ScaleTranslate => diagonal,
            MapType::UniformScaleTranslate => diagonal && uniform,
        }
    }

    /// The simplest map type for `t`, as OpenVDB builds them: a uniform or per-axis
    /// scale, with a translation if there is one, else an affine map.
    pub fn infer(t: &Transform) -> MapType {
        [
            MapType::UniformScale,
            MapType::Scale,
            MapType::UniformScaleTranslate,
            MapType::ScaleTranslate,
        ]
        .into_iter()
        .find(|m| m.fits(t))
        .unwrap_or(MapType::Affine)
    }
}

fn vec3d(cur: &mut Cursor<'_>, what: &'static str) -> Result<DVec3> {
    Ok(DVec3::new(cur.f64(what)?, cur.f64(what)?, cur.f64(what)?))
}

/// Reads a transform and the type of map it was stored as.
pub(crate) fn read_transform(cur: &mut Cursor<'_>) -> Result<(Transform, MapType)> {
    let at = cur.offset();
    let name = cur.string("transform map type")?;
    let map = MapType::from_name(&name).ok_or_else(|| {
        FileError::Unsupported(format!(
            "transform map {name:?} (only linear maps: affine, scale, translation)"
        ))
    })?;
    let read_scale = |cur: &mut Cursor<'_>| -> Result<DVec3> {
        let scale = vec3d(cur, "transform scale")?;
        for _ in 0..4 {
            vec3d(cur, "transform scale")?; // derived values, recomputed on writing
        }
        Ok(scale)
    };
    let affine = match map {
        MapType::Translation => DAffine3::from_translation(vec3d(cur, "transform translation")?),
        MapType::Scale | MapType::UniformScale => DAffine3::from_scale(read_scale(cur)?),
        MapType::ScaleTranslate | MapType::UniformScaleTranslate => {
            let t = vec3d(cur, "transform translation")?;
            DAffine3::from_mat3_translation(DMat3::from_diagonal(read_scale(cur)?), t)
        }
        MapType::Affine => {
            let mut m = [0f64; 16];
            for v in &mut m {
                *v = cur.f64("transform matrix")?;
            }
            if m[3] != 0.0 || m[7] != 0.0 || m[11] != 0.0 || m[15] != 1.0 {
                return Err(FileError::Unsupported(
                    "projective AffineMap (last column not 0, 0, 0, 1)".into(),
                ));
            }
            let row = |r: usize| DVec3::new(m[4 * r], m[4 * r + 1], m[4 * r + 2]);
            DAffine3::from_mat3_translation(DMat3::from_cols(row(0), row(1), row(2)), row(3))
        }
    };
    let t = Transform::from_affine(affine)
        .map_err(|_| FileError::corrupt(format!("{name} is singular or not finite"), at))?;
    Ok((t, map))
}

fn put_vec3d(out: &mut Vec<u8>, v: DVec3) {
    put_f64(out, v.x);
    put_f64(out, v.y);
    put_f64(out, v.z);
}

/// Appends `t` as map type `map` (which must fit it: see [`MapType::fits`]).
pub(crate) fn write_transform(out: &mut Vec<u8>, t: &Transform, map: MapType) {
    let a = t.affine();
    let m = a.matrix3;
    put_bytes(out, map.name().as_bytes());
    let put_scale = |out: &mut Vec<u8>| {
        let scale = DVec3::new(m.x_axis.x, m.y_axis.y, m.z_axis.z);
        let inverse = DVec3::ONE / scale;
        put_vec3d(out, scale);
        put_vec3d(out, scale.abs());
        put_vec3d(out, inverse);
        put_vec3d(out, inverse * inverse);
        put_vec3d(out, inverse / 2.0);
    };
    match map {
        MapType::Translation => put_vec3d(out, a.translation),
        MapType::Scale | MapType::UniformScale => put_scale(out),
        MapType::ScaleTranslate | MapType::UniformScaleTranslate => {
            put_vec3d(out, a.translation);
            put_scale(out);
        }
        MapType::Affine => {
            for col in [m.x_axis, m.y_axis, m.z_axis] {
                put_vec3d(out, col);
                put_f64(out, 0.0);
            }
            put_vec3d(out, a.translation);
            put_f64(out, 1.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_map_round_trips() {
        let scale =
            Transform::from_scale_translation(DVec3::new(0.5, 2.0, 1.0), DVec3::ZERO).unwrap();
        let uniform = Transform::from_voxel_size(0.1).unwrap();
        let moved = uniform.post_translate(DVec3::new(1.0, -2.0, 3.0)).unwrap();
        let shifted = Transform::from_affine(DAffine3::from_translation(DVec3::X)).unwrap();
        let general = Transform::from_affine(DAffine3::from_cols_array(&[
            1.0, 0.5, 0.0, 0.0, 2.0, 0.0, 0.3, 0.0, 1.5, 4.0, 5.0, 6.0,
        ]))
        .unwrap();
        assert_eq!(MapType::infer(&Transform::IDENTITY), MapType::UniformScale);
        assert_eq!(MapType::infer(&scale), MapType::Scale);
        assert_eq!(MapType::infer(&moved), MapType::UniformScaleTranslate);
        assert_eq!(MapType::infer(&general), MapType::Affine);
        for t in [scale, uniform, moved, shifted, general] {
            for map in MapType::ALL.into_iter().filter(|m| m.fits(&t)) {
                let mut out = Vec::new();
                write_transform(&mut out, &t, map);
                let (back, got) = read_transform(&mut Cursor::new(&out, 0)).unwrap();
                assert_eq!((back.affine(), got), (t.affine(), map));
            }
        }
        assert!(MapType::Translation.fits(&shifted) && !MapType::Translation.fits(&uniform));
    }

    #[test]
    fn unsupported_and_singular() {
        let mut out = Vec::new();
        put_bytes(&mut out, b"NonlinearFrustumMap");
        assert!(matches!(
            read_transform(&mut Cursor::new(&out, 0)),
            Err(FileError::Unsupported(_))
        ));
        let mut out = Vec::new();
        put_bytes(&mut out, b"ScaleMap");
        for _ in 0..15 {
            put_f64(&mut out, 0.0);
        }
        assert!(matches!(
            read_transform(&mut Cursor::new(&out, 0)),
            Err(FileError::Corrupt { .. })
        ));
    }
}
