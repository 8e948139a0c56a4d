//! Index-space and world-space math: coordinates, boxes, transforms.

mod bbox;
pub(crate) mod coord;
pub mod operators;
pub mod stencil;
mod transform;

pub use bbox::CoordBBox;
pub use coord::Coord;
pub use transform::{Transform, TransformError};
