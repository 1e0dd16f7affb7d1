//! Guards: the exact minimum complete deployment (O'Rourke's floor(n/4), `deploy`), the
//! classification of triangles and guards (SPEC §5, `classify`), and combinatorial steering
//! of deployments by zero triangles (`steer`).

pub mod classify;
pub mod deploy;
pub mod steer;
