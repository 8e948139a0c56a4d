//! Surface shaders for level-set renders (OpenVDB's `DiffuseShader`, `MatteShader`,
//! `NormalShader` and `PositionShader` with a constant material colour, white by
//! default), computed as OpenVDB computes them: geometry in double precision, colours
//! in single.

use glam::DVec3;

use super::film::Rgba;
use crate::math::{CoordBBox, Transform};

/// Colours a surface hit; shared by all render threads.
pub trait Shader: Sync {
    /// The colour of the surface at world position `position` with unit world normal
    /// `normal`, seen along the unit world ray direction `dir`.
    fn shade(&self, position: DVec3, normal: DVec3, dir: DVec3) -> Rgba;
}

/// Lambertian shading lit from the camera, two-sided: `color * |normal . dir|`
/// (OpenVDB's `DiffuseShader`, vdb_render's default shader).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct DiffuseShader {
    /// The material colour.
    pub color: Rgba,
}

impl Default for DiffuseShader {
    fn default() -> Self {
        DiffuseShader { color: Rgba::WHITE }
    }
}

impl Shader for DiffuseShader {
    fn shade(&self, _: DVec3, normal: DVec3, dir: DVec3) -> Rgba {
        self.color * normal.dot(dir).abs() as f32
    }
}

/// A constant colour wherever the surface is hit (OpenVDB's `MatteShader`).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct MatteShader {
    /// The material colour.
    pub color: Rgba,
}

impl Default for MatteShader {
    fn default() -> Self {
        MatteShader { color: Rgba::WHITE }
    }
}

impl Shader for MatteShader {
    fn shade(&self, _: DVec3, _: DVec3, _: DVec3) -> Rgba {
        self.color
    }
}

/// The unit normal as a colour: `color / 2 * (normal + 1)` per channel (OpenVDB's
/// `NormalShader`).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct NormalShader {
    half: Rgba,
}

impl NormalShader {
    /// A normal shader of material colour `color`.
    pub fn new(color: Rgba) -> Self {
        NormalShader { half: color * 0.5 }
    }
}

impl Default for NormalShader {
    fn default() -> Self {
        NormalShader::new(Rgba::WHITE)
    }
}

impl Shader for NormalShader {
    fn shade(&self, _: DVec3, n: DVec3, _: DVec3) -> Rgba {
        self.half * Rgba::from_f64(n.x + 1.0, n.y + 1.0, n.z + 1.0)
    }
}

/// The position as a colour: `(position - min) / (max - min)` per channel in a world box,
/// times the material colour (OpenVDB's `PositionShader`).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct PositionShader {
    min: DVec3,
    inv_dim: DVec3,
    color: Rgba,
}

impl PositionShader {
    /// A position shader over the world box `min..max`.
    pub fn new(min: DVec3, max: DVec3, color: Rgba) -> Self {
        PositionShader {
            min,
            inv_dim: 1.0 / (max - min),
            color,
        }
    }

    /// A white position shader over the world box of the index box `bbox` (its corners'
    /// voxel centres) through `transform`, as vdb_render makes it from a grid's active
    /// voxel bounding box.
    pub fn from_index_bbox(bbox: &CoordBBox, transform: &Transform) -> Self {
        let (lo, hi) = (bbox.min.to_dvec3(), bbox.max.to_dvec3());
        let (mut min, mut max) = (DVec3::splat(f64::MAX), DVec3::splat(f64::MIN));
        for k in 0..8 {
            let corner = DVec3::new(
                if k & 1 == 0 { lo.x } else { hi.x },
                if k & 2 == 0 { lo.y } else { hi.y },
                if k & 4 == 0 { lo.z } else { hi.z },
            );
            let w = transform.index_to_world(corner);
            min = min.min(w);
            max = max.max(w);
        }
        PositionShader::new(min, max, Rgba::WHITE)
    }
}

impl Shader for PositionShader {
    fn shade(&self, p: DVec3, _: DVec3, _: DVec3) -> Rgba {
        let rgb = (p - self.min) * self.inv_dim;
        self.color * Rgba::from_f64(rgb.x, rgb.y, rgb.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Coord;

    #[test]
    fn diffuse_is_two_sided_cosine() {
        let s = DiffuseShader::default();
        let n = DVec3::new(0.0, 0.6, 0.8);
        assert_eq!(s.shade(DVec3::ZERO, n, DVec3::NEG_Z).r, 0.8);
        assert_eq!(s.shade(DVec3::ZERO, n, DVec3::Z).g, 0.8);
        assert_eq!(
            s.shade(DVec3::ZERO, n, DVec3::X),
            Rgba::new(0.0, 0.0, 0.0, 1.0)
        );
    }

    #[test]
    fn normal_maps_minus_one_to_one_onto_zero_to_one() {
        let s = NormalShader::default();
        let c = s.shade(DVec3::ZERO, DVec3::new(-1.0, 0.0, 1.0), DVec3::Z);
        assert_eq!(c, Rgba::new(0.0, 0.5, 1.0, 1.0));
        assert_eq!(
            MatteShader::default().shade(DVec3::ONE, DVec3::X, DVec3::Y),
            Rgba::WHITE
        );
    }

    #[test]
    fn position_spans_the_world_box() {
        let xf = Transform::from_voxel_size(0.5).unwrap();
        let b = CoordBBox::new(Coord::new(-4, 0, 2), Coord::new(4, 8, 10));
        let s = PositionShader::from_index_bbox(&b, &xf);
        let c = s.shade(DVec3::new(0.0, 1.0, 5.0), DVec3::X, DVec3::Y);
        assert_eq!(c, Rgba::new(0.5, 0.25, 1.0, 1.0));
    }
}
