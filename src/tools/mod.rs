//! Algorithms built on the tree, one file per family.

mod composite;
mod csg;
mod sphere;
mod topology;

pub use composite::{
    CompositeNode, CompositeOp, CompositeValue, comp_max, comp_min, comp_mul, comp_replace,
    comp_sum, composite, composite_borrowed,
};
pub use csg::{
    CsgContext, CsgError, CsgNode, CsgOp, LevelSetValue, Src, csg, csg_borrowed, csg_copy,
    csg_difference, csg_difference_copy, csg_intersection, csg_intersection_copy, csg_union,
    csg_union_copy, prune_level_set,
};
pub use sphere::narrow_band_sphere;
pub use topology::{TopologyNode, topology_difference, topology_intersection, topology_union};
