//! Ray marching through the active regions of any grid (OpenVDB's
//! `tools::VolumeRayIntersector`): the spans of a ray that cross leaves and active tiles
//! of a topology copy of the grid, optionally dilated to cover interpolation kernels.

use glam::DVec3;

use crate::math::{Ray, TimeSpan};
use crate::tools::{NearestNeighbors, TilePolicy, TopologyNode, dilate_active_values};
use crate::tree::{Grid, RootSlot, Tree543, Upper, Value};

use super::RayError;
use super::hdda::{volume_hits, volume_march};

/// The shared part of volume ray marching: the grid's topology as a bool tree and its
/// box. Built once per grid; any number of threads query it, each through its own
/// [`VolumeRayQuery`].
#[derive(Clone)]
pub struct VolumeRayIntersector<'a, T: Value> {
    grid: &'a Grid<T>,
    topology: Tree543<bool>,
    /// The active nodes' box, one past its last voxel (OpenVDB pads it by one).
    bbox: (DVec3, DVec3),
}

impl<'a, T: Value> VolumeRayIntersector<'a, T> {
    /// An intersector over `grid`'s nodes and active tiles, its active voxels first
    /// dilated by `dilation` face-neighbour steps (tiles left alone), as OpenVDB's
    /// `VolumeRayIntersector(grid, dilationCount)`.
    pub fn new(grid: &'a Grid<T>, dilation: u32) -> Result<Self, RayError> {
        if !grid.transform.has_uniform_voxels() {
            return Err(RayError::NonUniformVoxels);
        }
        if grid.tree.root().table_len() == 0 {
            return Err(RayError::EmptyGrid);
        }
        let mut topology = Tree543::<bool>::new(false);
        for (key, slot) in grid.tree.root().entries() {
            let copy = match slot {
                RootSlot::Child(upper) => {
                    RootSlot::Child(Box::new(Upper::<bool>::topology_copy(upper, false)))
                }
                RootSlot::Tile { active, .. } => RootSlot::Tile {
                    value: false,
                    active: *active,
                },
            };
            topology.root_mut().insert_slot(key, copy);
        }
        dilate_active_values(
            &mut topology,
            dilation,
            NearestNeighbors::Face,
            TilePolicy::IgnoreTiles,
        );
        let bbox = topology.active_node_bbox().ok_or(RayError::EmptyGrid)?;
        let max = bbox.max.to_dvec3() + DVec3::ONE;
        Ok(VolumeRayIntersector {
            grid,
            topology,
            bbox: (bbox.min.to_dvec3(), max),
        })
    }

    /// The grid.
    pub fn grid(&self) -> &'a Grid<T> {
        self.grid
    }

    /// Per-thread query state.
    pub fn query(&self) -> VolumeRayQuery<'_, T> {
        VolumeRayQuery {
            int: self,
            ray: Ray::new(DVec3::ZERO, DVec3::X),
            t_max: 0.0,
        }
    }
}

/// One thread's ray: set it, then take its spans with [`hits`](Self::hits) or one by one
/// with [`march`](Self::march). Times are index-space times of the current ray.
pub struct VolumeRayQuery<'a, T: Value> {
    int: &'a VolumeRayIntersector<'a, T>,
    ray: Ray,
    t_max: f64,
}

impl<T: Value> VolumeRayQuery<'_, T> {
    /// Sets an index-space ray, clipped to the active box; false if it misses the box
    /// or is not well formed.
    pub fn set_index_ray(&mut self, ray: &Ray) -> bool {
        if !ray.is_well_formed() {
            return false;
        }
        self.ray = *ray;
        let (min, max) = self.int.bbox;
        let hit = self.ray.clip_box(min, max);
        if hit {
            self.t_max = self.ray.t1();
        }
        hit
    }

    /// Sets a world-space ray (in index space, with a unit direction); false if it misses.
    pub fn set_world_ray(&mut self, ray: &Ray) -> bool {
        ray.is_well_formed() && self.set_index_ray(&ray.world_to_index(&self.int.grid.transform))
    }

    /// Every span of the current ray over active regions, in order, into `out`
    /// (OpenVDB's `hits`).
    pub fn hits(&mut self, out: &mut Vec<TimeSpan>) {
        volume_hits(self.int.topology.root(), &mut self.ray, out);
    }

    /// The next span of the current ray, after which the ray starts past it (OpenVDB's
    /// `march`); `None` once there is none.
    pub fn march(&mut self) -> Option<TimeSpan> {
        let t = volume_march(self.int.topology.root(), &mut self.ray);
        if t.t1 > 0.0 {
            self.ray.set_times(t.t1 + TimeSpan::EPSILON, self.t_max);
        }
        t.is_valid().then_some(t)
    }

    /// The index-space point at time `t` of the current ray.
    pub fn index_pos(&self, t: f64) -> DVec3 {
        self.ray.at(t)
    }

    /// The world-space point at time `t` of the current ray.
    pub fn world_pos(&self, t: f64) -> DVec3 {
        self.int.grid.transform.index_to_world(self.ray.at(t))
    }

    /// The world-space length of index time `t` along the current ray.
    pub fn world_time(&self, t: f64) -> f64 {
        t * self
            .int
            .grid
            .transform
            .index_to_world_dir(self.ray.dir())
            .length()
    }
}
