//! Index-space and world-space math: coordinates, boxes, transforms.

mod bbox;
pub(crate) mod coord;
pub mod finite_difference;
pub mod operators;
mod ray;
pub mod stencil;
mod transform;

pub use bbox::CoordBBox;
pub use coord::Coord;
pub use ray::{Dda, Ray, TimeSpan};
pub use transform::{Transform, TransformError};
