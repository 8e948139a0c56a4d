//! Algorithms built on the tree, one file per family.

mod change_background;
mod clip;
mod composite;
mod csg;
mod dense;
mod fast_sweeping;
mod filter;
mod flood_fill;
mod halo;
mod level_set;
mod level_set_advection;
mod level_set_check;
mod level_set_filter;
mod level_set_measure;
mod level_set_rebuild;
mod level_set_tracker;
mod level_set_util;
mod mesh;
mod mesh_to_volume;
mod morphology;
mod particles_to_level_set;
mod prune;
mod resample;
mod statistics;
mod topology;
mod volume_to_mesh;

pub mod operators;
pub mod ray;
pub mod render;
pub mod sampler;
pub mod velocity_field;
// Public for its documentation: which mesh sign mode suits which mesh.
pub mod winding_number;

pub use change_background::{ChangeBackgroundNode, change_level_set_background};
pub use clip::{ClipError, clip_box, clip_mask, world_box_to_index};
pub use composite::{
    CompositeNode, CompositeOp, CompositeValue, comp_max, comp_min, comp_mul, comp_replace,
    comp_sum, composite, composite_borrowed,
};
pub use csg::{
    CsgContext, CsgError, CsgNode, CsgOp, Src, csg, csg_borrowed, csg_copy, csg_difference,
    csg_difference_copy, csg_intersection, csg_intersection_copy, csg_steal, csg_union,
    csg_union_copy,
};
pub use dense::{DenseError, DenseLayout, copy_from_dense, copy_to_dense};
pub use fast_sweeping::{
    ExtFn, ExtValue, FastSweeping, SweepDomain, SweepError, SweepInput, SweepOptions, SweepReport,
    SweepValue, dilate_sdf, fog_to_ext, fog_to_sdf, mask_sdf, sdf_and_ext, sdf_to_ext, sdf_to_sdf,
};
pub use filter::{Filter, FilterError, FilterMask};
pub use flood_fill::{
    FloodFillNode, SignedValue, signed_flood_fill, signed_flood_fill_with_values,
};
pub use level_set::{
    LevelSetError, LevelSetValue, level_set_box, level_set_platonic, level_set_sphere,
    narrow_band_sphere,
};
pub use level_set_advection::{AdvectionError, AdvectionOptions, LevelSetAdvection};
pub use level_set_check::{LEVEL_SET_HALF_WIDTH, LevelSetIssue, check_level_set};
pub use level_set_filter::{LevelSetFilter, MAX_OFFSET_STEPS};
pub use level_set_measure::{
    LevelSetMeasure, LevelSetMeasureError, LevelSetMeasures, level_set_area,
    level_set_euler_characteristic, level_set_genus, level_set_volume,
};
pub use level_set_rebuild::{RebuildError, level_set_rebuild};
pub use level_set_tracker::{
    LevelSetTracker, TemporalScheme, TrackerError, TrackerOptions, TrimMode,
};
pub use level_set_util::{FogValue, sdf_interior_mask, sdf_to_fog_volume};
pub use mesh::{MeshError, PolygonMesh};
pub use mesh_to_volume::{
    MeshToVolumeError, MeshToVolumeOptions, MeshVolume, SignMode, mesh_to_volume,
};
pub use morphology::{
    MorphNode, NearestNeighbors, TilePolicy, dilate_active_values, erode_active_values,
};
pub use particles_to_level_set::{
    ParticleError, ParticleReport, Particles, ParticlesOptions, Trails, particles_to_level_set,
};
pub use prune::{
    PruneError, PruneNode, prune_inactive, prune_inactive_with_value, prune_level_set,
    prune_level_set_with_values,
};
pub use resample::{ResampleError, SamplerKind, resample_grid, resample_to_match};
pub use statistics::{Histogram, HistogramError, StatValue, Stats, histogram, statistics};
pub use topology::{TopologyNode, topology_difference, topology_intersection, topology_union};
pub use volume_to_mesh::{
    VolumeToMeshError, VolumeToMeshOptions, volume_to_mesh, volume_to_mesh_any,
};
pub use winding_number::{DEFAULT_WINDING_BETA, WindingNumber};
