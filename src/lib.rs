//! vigil: exact, certified verification of how diagonal guards keep an intruder in sight in a
//! simple polygon (Laguna, Zou, Bhattacharya, "Towards a Framework for Tracking Multiple
//! Targets: Hybrid Systems meets Computational Geometry"). See `ARCHITECTURE.md` for the
//! pipeline and where each concept of the paper lives.

#![forbid(unsafe_code)]

pub mod classify;
pub mod cli;
pub mod deploy;
pub mod error;
pub mod exact;
pub mod geodesic;
pub mod geom;
pub mod io;
pub mod limits;
pub mod output;
pub mod partition;
pub mod pipeline;
pub mod plan;
pub mod plan_rmax;
pub mod reach;
pub mod render;
pub mod report;
pub mod scene;
pub mod sim;
pub mod speed;
pub mod steer;
pub mod strategy;
pub mod verdict;

pub use error::{Error, Result};
#[doc(hidden)]
pub mod fuzzing;
pub mod gen;
#[doc(hidden)]
pub mod margins;
