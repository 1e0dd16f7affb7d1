//! Geometry on exact coordinates: representations, the validated polygon, the simplicity
//! sweep, and the triangulation with its dual tree and fans.

pub mod arc;
pub(crate) mod bounds;
pub mod coords;
pub mod curve;
pub mod intersect;
pub mod polygon;
pub mod real_curve;
pub mod sweep_tree;
pub mod triangulate;
pub mod triangulation;
pub mod validate;

pub use polygon::{Orientation, Polygon};
pub use triangulation::Triangulation;
