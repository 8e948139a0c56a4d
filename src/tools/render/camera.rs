//! Perspective and orthographic cameras, as OpenVDB's `BaseCamera`,
//! `PerspectiveCamera` and `OrthographicCamera` (both modelled on Houdini's camera).
//!
//! A camera is a screen-to-world affine map and a lens. In screen space the camera sits
//! at the origin looking down -z with +y up; the image plane spans `[-w, w]` in x and
//! `[-h, h]` in y with `w` half the frame width (perspective: `aperture / focal / 2` at
//! depth 1; orthographic: half the frame width in world units) and `h = w * height /
//! width`. Pixel `(i, j)` (column, row, row 0 at the top) with offsets `(u, v)` in
//! `[0, 1]` (0.5 the pixel centre) maps to screen `x = (2 (i + u) / width - 1) w`,
//! `y = (1 - 2 (j + v) / height) h`.
//!
//! Placement: OpenVDB rotates by `rotation.x` degrees about x, then `y` about y, then `z`
//! about z (right-handed), then translates; [`Camera::look_at`] replaces the rotation
//! with one whose -z points at a target and whose +y lies in the plane of the view
//! direction and an up vector. Near and far are depths along the view axis: a
//! perspective ray's times are scaled by `1 / cos` of its angle to the axis, so they
//! clip at planes, not spheres.

use glam::{DAffine3, DMat3, DVec3};

use crate::math::Ray;

/// The lens of a [`Camera`].
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Lens {
    /// A pinhole: focal length and horizontal aperture (frame width), both in mm.
    Perspective {
        /// Focal length in mm (OpenVDB's default 50, Houdini's default camera).
        focal: f64,
        /// Width of the frame in mm (OpenVDB's default 41.2136, Houdini's).
        aperture: f64,
    },
    /// Parallel rays through a frame `frame_width` world units wide.
    Orthographic {
        /// Width of the frame in world units.
        frame_width: f64,
    },
}

impl Lens {
    /// OpenVDB's default perspective lens: 50 mm focal length, 41.2136 mm aperture.
    pub const DEFAULT_PERSPECTIVE: Lens = Lens::Perspective {
        focal: 50.0,
        aperture: 41.2136,
    };

    /// Half the frame width in screen units (OpenVDB's `mScaleWidth`).
    fn half_width(self) -> f64 {
        match self {
            Lens::Perspective { focal, aperture } => 0.5 * aperture / focal,
            Lens::Orthographic { frame_width } => 0.5 * frame_width,
        }
    }
}

/// The horizontal field of view in degrees of a focal length and aperture in mm
/// (OpenVDB's `PerspectiveCamera::focalLengthToFieldOfView`).
pub fn focal_length_to_field_of_view(focal: f64, aperture: f64) -> f64 {
    360.0 / std::f64::consts::PI * (aperture / (2.0 * focal)).atan()
}

/// The focal length in mm of a horizontal field of view in degrees and an aperture in mm
/// (OpenVDB's `PerspectiveCamera::fieldOfViewToFocalLength`).
pub fn field_of_view_to_focal_length(fov: f64, aperture: f64) -> f64 {
    aperture / (2.0 * (fov * std::f64::consts::PI / 360.0).tan())
}

/// A camera for a `width x height` image; see the module documentation.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Camera {
    lens: Lens,
    width: usize,
    height: usize,
    half_width: f64,
    half_height: f64,
    screen_to_world: DAffine3,
    near: f64,
    far: f64,
}

impl Camera {
    /// A camera at the world origin looking down -z, near plane 1e-3, far plane
    /// `f64::MAX` (OpenVDB's defaults).
    ///
    /// # Panics
    /// If `width` or `height` is 0.
    pub fn new(width: usize, height: usize, lens: Lens) -> Camera {
        assert!(width > 0 && height > 0, "a camera needs a non-empty image");
        let half_width = lens.half_width();
        Camera {
            lens,
            width,
            height,
            half_width,
            half_height: half_width * height as f64 / width as f64,
            screen_to_world: DAffine3::IDENTITY,
            near: 1e-3,
            far: f64::MAX,
        }
    }

    /// A perspective camera at the origin (see [`Camera::new`]).
    pub fn perspective(width: usize, height: usize, focal: f64, aperture: f64) -> Camera {
        Camera::new(width, height, Lens::Perspective { focal, aperture })
    }

    /// An orthographic camera at the origin (see [`Camera::new`]).
    pub fn orthographic(width: usize, height: usize, frame_width: f64) -> Camera {
        Camera::new(width, height, Lens::Orthographic { frame_width })
    }

    /// The camera with its near and far clipping depths set.
    ///
    /// # Panics
    /// Unless `0 < near < far` (OpenVDB asserts the same).
    pub fn with_clip(mut self, near: f64, far: f64) -> Camera {
        assert!(near > 0.0 && far > near, "expected 0 < near < far");
        self.near = near;
        self.far = far;
        self
    }

    /// The camera placed as OpenVDB's constructors place it: rotated by `rotation`
    /// degrees about x, then y, then z, then translated by `translation` (replacing any
    /// earlier placement).
    pub fn with_placement(mut self, rotation: DVec3, translation: DVec3) -> Camera {
        let rad = |deg: f64| deg * std::f64::consts::PI / 180.0;
        let m = DMat3::from_rotation_z(rad(rotation.z))
            * DMat3::from_rotation_y(rad(rotation.y))
            * DMat3::from_rotation_x(rad(rotation.x));
        self.screen_to_world = DAffine3::from_mat3_translation(m, translation);
        self
    }

    /// Turns the camera, where it stands, so that its -z axis points at `target` and its
    /// +y axis lies in the plane of that direction and `up` (OpenVDB's
    /// `BaseCamera::lookAt`). Returns false, leaving the camera as it was (OpenVDB
    /// swallows the same failure), if the target is the camera's position or `up` is
    /// zero or parallel to the view direction.
    pub fn look_at(&mut self, target: DVec3, up: DVec3) -> bool {
        let unit = |v: DVec3| {
            let l = v.length();
            (l != 0.0 && l.is_finite()).then(|| v / l)
        };
        let eye = self.eye();
        let Some(forward) = unit(eye - target) else {
            return false;
        };
        let Some(horizontal) = unit(up).and_then(|u| unit(u.cross(forward))) else {
            return false;
        };
        let Some(vertical) = unit(forward.cross(horizontal)) else {
            return false;
        };
        self.screen_to_world =
            DAffine3::from_mat3_translation(DMat3::from_cols(horizontal, vertical, forward), eye);
        true
    }

    /// Image width in pixels.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Image height in pixels.
    pub fn height(&self) -> usize {
        self.height
    }

    /// The lens.
    pub fn lens(&self) -> Lens {
        self.lens
    }

    /// The camera's position in world space.
    pub fn eye(&self) -> DVec3 {
        self.screen_to_world.translation
    }

    /// The unit view direction in world space (the screen's -z axis).
    pub fn direction(&self) -> DVec3 {
        self.screen_to_world.transform_vector3(DVec3::NEG_Z)
    }

    /// The screen-to-world map.
    pub fn screen_to_world(&self) -> DAffine3 {
        self.screen_to_world
    }

    /// The near and far clipping depths.
    pub fn clip(&self) -> (f64, f64) {
        (self.near, self.far)
    }

    /// Pixel `(i, j)` plus offsets `(u, v)` on the image plane at screen depth `z`
    /// (OpenVDB's `rasterToScreen`).
    fn raster_to_screen(&self, x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(
            (2.0 * x / self.width as f64 - 1.0) * self.half_width,
            (1.0 - 2.0 * y / self.height as f64) * self.half_height,
            z,
        )
    }

    /// The world-space ray through pixel `(i, j)` at offsets `(u, v)` in `[0, 1]`
    /// (`(0.5, 0.5)` is the pixel centre), with a unit direction and times between the
    /// near and far planes (OpenVDB's `getRay`).
    pub fn ray(&self, i: usize, j: usize, u: f64, v: f64) -> Ray {
        let (x, y) = (i as f64 + u, j as f64 + v);
        match self.lens {
            Lens::Perspective { .. } => {
                let screen = self.raster_to_screen(x, y, -1.0);
                let dir = self.screen_to_world.transform_vector3(screen).normalize();
                let s = 1.0 / dir.dot(self.direction());
                Ray::with_times(self.eye(), dir, self.near * s, self.far * s)
            }
            Lens::Orthographic { .. } => {
                let eye = self
                    .screen_to_world
                    .transform_point3(self.raster_to_screen(x, y, 0.0));
                Ray::with_times(eye, self.direction(), self.near, self.far)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn default_perspective_centre_ray_looks_down_negative_z() {
        let c = Camera::new(64, 32, Lens::DEFAULT_PERSPECTIVE);
        let r = c.ray(32, 16, 0.0, 0.0);
        assert!(close(r.dir(), DVec3::NEG_Z));
        assert_eq!(r.eye(), DVec3::ZERO);
        assert!((r.t0() - 1e-3).abs() < 1e-15);
        // The left edge of the frame: x = -aperture / focal / 2 at depth 1.
        let left = c.ray(0, 16, 0.0, 0.0).dir();
        let w = 0.5 * 41.2136 / 50.0;
        assert!(close(left, DVec3::new(-w, 0.0, -1.0).normalize()));
        // Times scale so that the near plane is a plane.
        let corner = c.ray(0, 0, 0.0, 0.0);
        assert!((corner.at(corner.t0()).z + 1e-3).abs() < 1e-15);
    }

    #[test]
    fn field_of_view_matches_vdb_render_help() {
        // vdb_render -h: "perspective camera field of view in degrees (default: 44.8)".
        let fov = focal_length_to_field_of_view(50.0, 41.2136);
        assert!((fov - 44.8).abs() < 0.05, "{fov}");
        assert!((field_of_view_to_focal_length(fov, 41.2136) - 50.0).abs() < 1e-9);
    }

    #[test]
    fn placement_rotates_x_then_y_then_z_then_translates() {
        // 90 degrees about y turns -z into -x.
        let c = Camera::perspective(8, 8, 50.0, 41.2136)
            .with_placement(DVec3::new(0.0, 90.0, 0.0), DVec3::new(1.0, 2.0, 3.0));
        assert!(close(c.direction(), DVec3::NEG_X));
        assert_eq!(c.eye(), DVec3::new(1.0, 2.0, 3.0));
        // x first: 90 about x turns -z into +y, then 90 about z turns +y into -x.
        let c = Camera::perspective(8, 8, 50.0, 41.2136)
            .with_placement(DVec3::new(90.0, 0.0, 90.0), DVec3::ZERO);
        assert!(close(c.direction(), DVec3::NEG_X));
    }

    #[test]
    fn look_at_points_the_view_axis_at_the_target() {
        let mut c = Camera::perspective(16, 9, 50.0, 41.2136)
            .with_placement(DVec3::ZERO, DVec3::new(10.0, 0.0, 10.0));
        assert!(c.look_at(DVec3::ZERO, DVec3::Y));
        assert!(close(
            c.direction(),
            DVec3::new(-1.0, 0.0, -1.0).normalize()
        ));
        assert!(close(
            c.screen_to_world().transform_vector3(DVec3::Y),
            DVec3::Y
        ));
        // Degenerate requests leave the camera as it was.
        let before = c;
        assert!(!c.look_at(c.eye(), DVec3::Y));
        assert!(!c.look_at(DVec3::new(10.0, 5.0, 10.0), DVec3::Y));
        assert_eq!(c, before);
    }

    #[test]
    fn orthographic_rays_are_parallel_and_span_the_frame() {
        let c =
            Camera::orthographic(10, 5, 4.0).with_placement(DVec3::ZERO, DVec3::new(0.0, 0.0, 5.0));
        let a = c.ray(0, 0, 0.0, 0.0);
        let b = c.ray(9, 4, 1.0, 1.0);
        assert_eq!(a.dir(), DVec3::NEG_Z);
        assert_eq!(b.dir(), DVec3::NEG_Z);
        assert!(close(a.eye(), DVec3::new(-2.0, 1.0, 5.0)));
        assert!(close(b.eye(), DVec3::new(2.0, -1.0, 5.0)));
    }
}
