//! A reference renderer of level sets and fog volumes (OpenVDB's `tools/RayTracer.h`,
//! which vdb_render drives): a [`Film`] of RGBA pixels with 8-bit PNG and PPM output,
//! perspective and orthographic [`Camera`]s, four surface [`Shader`]s, the level-set ray
//! tracer [`render_level_set`] with jittered supersampling, and the single-scattering
//! [`VolumeRender`]. Rows render in parallel on rayon's pool.
//!
//! ```
//! use glam::DVec3;
//! use oxvdb::tools::level_set_sphere;
//! use oxvdb::tools::ray::LevelSetRayIntersector;
//! use oxvdb::tools::render::{Camera, DiffuseShader, PixelSamples, render_level_set_film};
//!
//! let sphere = level_set_sphere::<f32>(10.0, [0.0; 3], 0.5, 3.0).unwrap();
//! let intersector = LevelSetRayIntersector::new(&sphere, 0.0).unwrap();
//! let mut camera = Camera::perspective(64, 48, 50.0, 41.2136)
//!     .with_placement(DVec3::ZERO, DVec3::new(0.0, 0.0, 60.0));
//! camera.look_at(DVec3::ZERO, DVec3::Y);
//! let film = render_level_set_film(&intersector, &DiffuseShader::default(), &camera,
//!     &PixelSamples::one());
//! assert!(film.pixel(32, 24).r > 0.9); // the sphere faces the camera
//! assert_eq!(film.pixel(0, 0).r, 0.0); // background
//! ```

mod camera;
mod film;
mod level_set_render;
mod shader;
mod volume_render;

pub use camera::{Camera, Lens, field_of_view_to_focal_length, focal_length_to_field_of_view};
pub use film::{Film, ImageError, ImageFormat, Rgba, quantize};
pub use level_set_render::{PixelSamples, render_level_set, render_level_set_film};
pub use shader::{DiffuseShader, MatteShader, NormalShader, PositionShader, Shader};
pub use volume_render::{VolumeRender, VolumeRenderError};
