//! oxvdb: VDB sparse volumes (Museth 2013) in Rust, shipped as a C library.
//!
//! A tree maps every coordinate of the signed 32-bit index space to a value and an
//! active state: a hash-map root over two levels of internal nodes and 8^3 leaves, with
//! tiles for uniform regions and cached accessors for coherent access.
//!
//! ```
//! use oxvdb::prelude::*;
//!
//! let mut grid: Grid<f32> = Grid::new(3.0);
//! grid.tree.set_value(Coord::new(-5, 10, 2_000_000_000), 1.5);
//! let mut acc = grid.tree.read_accessor();
//! assert_eq!(acc.get_value(Coord::new(-5, 10, 2_000_000_000)), 1.5);
//! assert_eq!(acc.get_value(Coord::ZERO), 3.0); // background
//! assert_eq!(grid.tree.active_voxel_count(), 1);
//! assert_eq!(grid.tree.leaf_count(), 1);
//! let sum: f32 = grid.tree.iter_value_on().map(|v| v.value).sum();
//! assert_eq!(sum, 1.5);
//! ```

pub mod capi;
// cbindgen reads the C API only: `make header` expands the crate with `--cfg cbindgen`,
// which marks every other module `cbindgen:ignore` (invisible to rustdoc and builds).
#[cfg_attr(cbindgen, doc = "cbindgen:ignore")]
pub mod io;
#[cfg_attr(cbindgen, doc = "cbindgen:ignore")]
pub mod math;
#[cfg_attr(cbindgen, doc = "cbindgen:ignore")]
pub mod tools;
#[cfg_attr(cbindgen, doc = "cbindgen:ignore")]
pub mod tree;

/// The types most programs need.
pub mod prelude {
    pub use crate::math::{Coord, CoordBBox, Transform};
    pub use crate::tree::{Grid, Leaf, Node, Tree, Tree543, ValueFilter, ValueMask, ValueWrite};
}

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
