//! Algorithms built on the tree, one file per family.

mod sphere;

pub use sphere::narrow_band_sphere;
pub mod operators;
pub mod sampler;
