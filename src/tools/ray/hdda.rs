//! The hierarchical DDA (Museth 2013, section 5.2): a ray walks the standard tree level
//! by level, a DDA at the size of each level's nodes, descending only into nodes that
//! exist and narrowing the ray's interval to each (OpenVDB's `math::LevelSetHDDA` and
//! `math::VolumeHDDA`, whose visiting order and time bookkeeping these follow exactly).
//!
//! Nodes are found by walking down from the parent the walk is in; a cell that rounding
//! puts just outside that parent is looked up from the root, as an accessor would.

use crate::math::{Coord, Dda, Ray, TimeSpan};
use crate::tree::{Leaf3, Lower, Node, RootNode, RootSlot, Upper, Value};

const UPPER_LOG2: u32 = 12;
const LOWER_LOG2: u32 = 7;
const LEAF_LOG2: u32 = 3;
const _: () = assert!(
    Upper::<f32>::TOTAL_LOG2 == UPPER_LOG2
        && Lower::<f32>::TOTAL_LOG2 == LOWER_LOG2
        && Leaf3::<f32>::TOTAL_LOG2 == LEAF_LOG2
);

/// The root of the standard tree.
pub(crate) type Root<T> = RootNode<Upper<T>>;

/// What covers a cell at one level: a node of that level, or a tile (with its state).
enum Cell<'a, N> {
    Node(&'a N),
    Tile(bool),
}

#[inline(always)]
fn upper_at<T: Value>(root: &Root<T>, xyz: Coord) -> Cell<'_, Upper<T>> {
    match root.slot(xyz) {
        Some(RootSlot::Child(upper)) => Cell::Node(upper),
        Some(RootSlot::Tile { active, .. }) => Cell::Tile(*active),
        None => Cell::Tile(false),
    }
}

#[inline(always)]
fn lower_at<'a, T: Value>(
    root: &'a Root<T>,
    upper: &'a Upper<T>,
    xyz: Coord,
) -> Cell<'a, Lower<T>> {
    let upper = if xyz.aligned(UPPER_LOG2) == upper.origin() {
        upper
    } else {
        match upper_at(root, xyz) {
            Cell::Node(u) => u,
            Cell::Tile(on) => return Cell::Tile(on),
        }
    };
    let i = Upper::<T>::coord_to_offset(xyz);
    match upper.child(i) {
        Some(lower) => Cell::Node(lower),
        None => Cell::Tile(upper.tile(i).1),
    }
}

#[inline(always)]
fn leaf_at<'a, T: Value>(root: &'a Root<T>, lower: &'a Lower<T>, xyz: Coord) -> Cell<'a, Leaf3<T>> {
    let lower = if xyz.aligned(LOWER_LOG2) == lower.origin() {
        lower
    } else {
        match upper_at(root, xyz) {
            Cell::Node(u) => match lower_at(root, u, xyz) {
                Cell::Node(l) => l,
                Cell::Tile(on) => return Cell::Tile(on),
            },
            Cell::Tile(on) => return Cell::Tile(on),
        }
    };
    let i = Lower::<T>::coord_to_offset(xyz);
    match lower.child(i) {
        Some(leaf) => Cell::Node(leaf),
        None => Cell::Tile(lower.tile(i).1),
    }
}

/// Whether the leaf-level cell at `xyz` is a leaf or an active tile, from the masks
/// alone (no child pointer is read).
#[inline(always)]
fn leaf_cell_active<T: Value>(root: &Root<T>, lower: &Lower<T>, xyz: Coord) -> bool {
    if xyz.aligned(LOWER_LOG2) == lower.origin() {
        let i = Lower::<T>::coord_to_offset(xyz);
        return lower.child_mask().is_on(i) || lower.value_mask().is_on(i);
    }
    !matches!(leaf_at(root, lower, xyz), Cell::Tile(false))
}

/// The voxel-level search a level-set walk runs inside each leaf it reaches (OpenVDB's
/// `LinearSearchImpl` as seen by `LevelSetHDDA`).
pub(crate) trait VoxelSearch<'a, T: Value> {
    /// The ray, in index space, with the interval of the node being walked.
    fn ray(&self) -> &Ray;
    /// Narrows the ray to the node the walk descends into.
    fn set_range(&mut self, t0: f64, t1: f64);
    /// Starts walking `leaf` at time `t0`.
    fn start(&mut self, t0: f64, leaf: &'a Leaf3<T>);
    /// Visits voxel `ijk`, which the ray leaves at `t1`; true stops the walk.
    fn visit(&mut self, ijk: Coord, t1: f64) -> bool;
}

/// Walks `search`'s ray through the leaves of the tree, in order; true as soon as the
/// search stops it (OpenVDB's `LevelSetHDDA<TreeT, 2>::test`).
pub(crate) fn level_set_walk<'a, T: Value, S: VoxelSearch<'a, T>>(
    root: &'a Root<T>,
    search: &mut S,
) -> bool {
    let mut dda = Dda::<UPPER_LOG2>::from_ray(search.ray());
    loop {
        if let Cell::Node(upper) = upper_at(root, dda.voxel()) {
            search.set_range(dda.time(), dda.next());
            if walk_upper(root, upper, search) {
                return true;
            }
        }
        if !dda.step() {
            return false;
        }
    }
}

fn walk_upper<'a, T: Value, S: VoxelSearch<'a, T>>(
    root: &'a Root<T>,
    upper: &'a Upper<T>,
    search: &mut S,
) -> bool {
    let mut dda = Dda::<LOWER_LOG2>::from_ray(search.ray());
    loop {
        if let Cell::Node(lower) = lower_at(root, upper, dda.voxel()) {
            search.set_range(dda.time(), dda.next());
            if walk_lower(root, lower, search) {
                return true;
            }
        }
        if !dda.step() {
            return false;
        }
    }
}

fn walk_lower<'a, T: Value, S: VoxelSearch<'a, T>>(
    root: &'a Root<T>,
    lower: &'a Lower<T>,
    search: &mut S,
) -> bool {
    let mut dda = Dda::<LEAF_LOG2>::from_ray(search.ray());
    loop {
        if let Cell::Node(leaf) = leaf_at(root, lower, dda.voxel()) {
            search.set_range(dda.time(), dda.next());
            if walk_voxels(leaf, search) {
                return true;
            }
        }
        if !dda.step() {
            return false;
        }
    }
}

fn walk_voxels<'a, T: Value, S: VoxelSearch<'a, T>>(leaf: &'a Leaf3<T>, search: &mut S) -> bool {
    let mut dda = Dda::<0>::from_ray(search.ray());
    search.start(dda.time(), leaf);
    loop {
        if search.visit(dda.voxel(), dda.next()) {
            return true;
        }
        if !dda.step() {
            return false;
        }
    }
}

/// Where the volume walk is: the span being grown, and where finished spans go.
struct Spans<'v> {
    open: TimeSpan,
    out: &'v mut Vec<TimeSpan>,
}

impl Spans<'_> {
    /// An active cell (leaf or active tile) entered at `t`.
    #[inline(always)]
    fn active(&mut self, t: f64) {
        if self.open.t0 < 0.0 {
            self.open.t0 = t;
        }
    }

    /// An inactive cell entered at `t`: closes the open span there.
    #[inline(always)]
    fn inactive(&mut self, t: f64) {
        if self.open.t0 >= 0.0 {
            self.open.t1 = t;
            if self.open.is_valid() {
                self.out.push(self.open);
            }
            self.open = TimeSpan::NONE;
        }
    }

    /// The end of a node's walk at `t_max`: an open span reaches at least there.
    #[inline(always)]
    fn end(&mut self, t_max: f64) {
        if self.open.t0 >= 0.0 {
            self.open.t1 = t_max;
        }
    }
}

/// Every span of `ray` (index space) over leaves and active tiles, in order, into `out`
/// (cleared first): OpenVDB's `VolumeHDDA<TreeT, RayT, 2>::hits`, which starts its DDA
/// at the upper internal nodes. Like OpenVDB's, the walk leaves `ray`'s interval set to
/// the last node it entered.
pub(crate) fn volume_hits<T: Value>(root: &Root<T>, ray: &mut Ray, out: &mut Vec<TimeSpan>) {
    out.clear();
    let mut spans = Spans {
        open: TimeSpan::NONE,
        out,
    };
    let mut dda = Dda::<UPPER_LOG2>::from_ray(ray);
    loop {
        match upper_at(root, dda.voxel()) {
            Cell::Node(upper) => {
                ray.set_times(dda.time(), dda.next());
                hits_upper(root, upper, ray, &mut spans);
            }
            Cell::Tile(true) => spans.active(dda.time()),
            Cell::Tile(false) => spans.inactive(dda.time()),
        }
        if !dda.step() {
            break;
        }
    }
    spans.end(dda.max_time());
    if spans.open.is_valid() {
        spans.out.push(spans.open);
    }
}

fn hits_upper<T: Value>(root: &Root<T>, upper: &Upper<T>, ray: &mut Ray, spans: &mut Spans<'_>) {
    let mut dda = Dda::<LOWER_LOG2>::from_ray(ray);
    loop {
        match lower_at(root, upper, dda.voxel()) {
            Cell::Node(lower) => {
                ray.set_times(dda.time(), dda.next());
                hits_lower(root, lower, ray, spans);
            }
            Cell::Tile(true) => spans.active(dda.time()),
            Cell::Tile(false) => spans.inactive(dda.time()),
        }
        if !dda.step() {
            break;
        }
    }
    spans.end(dda.max_time());
}

fn hits_lower<T: Value>(root: &Root<T>, lower: &Lower<T>, ray: &Ray, spans: &mut Spans<'_>) {
    let mut dda = Dda::<LEAF_LOG2>::from_ray(ray);
    loop {
        if leaf_cell_active(root, lower, dda.voxel()) {
            spans.active(dda.time());
        } else {
            spans.inactive(dda.time());
        }
        if !dda.step() {
            break;
        }
    }
    spans.end(dda.max_time());
}

/// The first span of `ray` over leaves and active tiles (OpenVDB's `VolumeHDDA::march`):
/// the walk stops at the first span that closes. Returned as OpenVDB does: the closed
/// span, or the one still open at the end of the walk, or [`TimeSpan::NONE`] (callers
/// test `is_valid`). Rays whose interval is at most 1e-5 long are not walked.
pub(crate) fn volume_march<T: Value>(root: &Root<T>, ray: &mut Ray) -> TimeSpan {
    const MIN_LENGTH: f64 = 1e-5; // OpenVDB's `Ray::valid()`: `Delta<float>`
    if !ray.is_well_formed() || ray.t1() - ray.t0() <= MIN_LENGTH {
        return TimeSpan::NONE;
    }
    let mut found = Vec::with_capacity(1);
    let mut spans = Spans {
        open: TimeSpan::NONE,
        out: &mut found,
    };
    let mut dda = Dda::<UPPER_LOG2>::from_ray(ray);
    loop {
        match upper_at(root, dda.voxel()) {
            Cell::Node(upper) => {
                ray.set_times(dda.time(), dda.next());
                if march_upper(root, upper, ray, &mut spans) {
                    break;
                }
            }
            Cell::Tile(true) => spans.active(dda.time()),
            Cell::Tile(false) => {
                spans.inactive(dda.time());
                if !spans.out.is_empty() {
                    break;
                }
            }
        }
        if !dda.step() {
            spans.end(dda.max_time());
            break;
        }
    }
    let open = spans.open;
    found.first().copied().unwrap_or(open)
}

fn march_upper<T: Value>(
    root: &Root<T>,
    upper: &Upper<T>,
    ray: &mut Ray,
    spans: &mut Spans<'_>,
) -> bool {
    let mut dda = Dda::<LOWER_LOG2>::from_ray(ray);
    loop {
        match lower_at(root, upper, dda.voxel()) {
            Cell::Node(lower) => {
                ray.set_times(dda.time(), dda.next());
                if march_lower(root, lower, ray, spans) {
                    return true;
                }
            }
            Cell::Tile(true) => spans.active(dda.time()),
            Cell::Tile(false) => {
                spans.inactive(dda.time());
                if !spans.out.is_empty() {
                    return true;
                }
            }
        }
        if !dda.step() {
            spans.end(dda.max_time());
            return false;
        }
    }
}

fn march_lower<T: Value>(
    root: &Root<T>,
    lower: &Lower<T>,
    ray: &Ray,
    spans: &mut Spans<'_>,
) -> bool {
    let mut dda = Dda::<LEAF_LOG2>::from_ray(ray);
    loop {
        if leaf_cell_active(root, lower, dda.voxel()) {
            spans.active(dda.time());
        } else {
            spans.inactive(dda.time());
            if !spans.out.is_empty() {
                return true;
            }
        }
        if !dda.step() {
            spans.end(dda.max_time());
            return false;
        }
    }
}
