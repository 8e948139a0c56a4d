//! Algorithms built on the tree, one file per family.

mod morphology;
mod sphere;

pub use morphology::{
    MorphNode, NearestNeighbors, TilePolicy, dilate_active_values, erode_active_values,
};
pub use sphere::narrow_band_sphere;
