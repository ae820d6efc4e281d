//! semnav-core: the geometric half of semnav.
//!
//! Scenes and their file format, occupancy grids, the exact Euclidean distance transform, A* with
//! footprint and buffer inflation, path smoothing, candidate paths with metrics and descriptors, and
//! collision checking. No I/O beyond reading and writing files, no language model, no async.
pub mod astar;
pub mod candidates;
pub mod collision;
pub mod descriptor;
pub mod distance;
pub mod geometry;
pub mod grid;
pub mod inflation;
pub mod input;
pub mod limits;
pub mod map_server;
pub mod metrics;
pub mod movingai;
pub mod planner;
pub mod raster;
pub mod rng;
pub mod scenario;
pub mod scene;
pub mod smooth;
mod yaml_error;
