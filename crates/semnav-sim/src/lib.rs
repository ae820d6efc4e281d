//! semnav-sim: a simulated Petoi Bittle, honest enough that success rates mean something.
//!
//! The robot only has the discrete commands a Bittle has (walk forward, step-turn left or right, stop);
//! speeds come from a gait model, seeded noise perturbs speed and heading, and every step checks the
//! footprint against the scene's real obstacle shapes and the arena walls. A waypoint follower turns the
//! robot toward the next waypoint and walks, within reached and heading tolerances.
//!
//! The mission loop's `Body` trait (semnav-mission, next issue) will wrap [`follow`].

pub mod bittle;
pub mod follower;

pub use bittle::{Command, GaitModel, MotionNoise, SimBittle};
pub use follower::{follow, FollowOutcome, FollowParams, FollowResult, TrackPoint};
