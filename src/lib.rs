//! vigil: exact, certified verification of how diagonal guards keep an intruder in sight in a
//! simple polygon (Laguna, Zou, Bhattacharya, "Towards a Framework for Tracking Multiple
//! Targets: Hybrid Systems meets Computational Geometry"). See `ARCHITECTURE.md` for the
//! pipeline and where each concept of the paper lives.

#![forbid(unsafe_code)]

// The pipeline's stages, in order: input (io, scene, limits), geometry (geom, exact),
// guards (deploy, classify, steer), distance fields (geodesic), the law (law::strategy,
// law::sim), the verdict (verify: partition, reach, verdict), r_max (rmax), plans (plan),
// output (output: the JSON schema, render, report). `pipeline` strings them together; `cli`
// is the command line over it.
pub mod cli;
pub mod error;
pub mod exact;
pub mod geodesic;
pub mod geom;
pub mod guards;
pub mod io;
pub mod law;
pub mod limits;
pub mod output;
pub mod pipeline;
pub mod plan;
pub mod rmax;
pub mod scene;
pub mod verify;

pub use error::{Error, Result};
/// Generators and hooks for tests, fuzzing and benchmarks (`gen` is public; `fuzzing` and
/// `margins` are hidden entry points, not API).
pub mod testing;
