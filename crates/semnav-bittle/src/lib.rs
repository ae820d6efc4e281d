//! semnav-bittle: a real Petoi Bittle for semnav, over its OpenCat serial protocol.
//!
//! - [`protocol`]: the tokens, their framing and acknowledgement.
//! - [`link`]: [`OpenCatLink`], send-on-change with acknowledgements, typed errors for a lost or silent
//!   port, a stop first when the link comes back.
//! - [`pose`]: [`PoseSource`], where poses come from (perception or ROS implement it).
//! - [`watchdog`]: the pose-staleness [`Watchdog`].
//! - [`driver`]: [`PathDriver`], the control step alone (pose and path in, command out), for a body or
//!   a separate driver process.
//! - [`body`]: [`BittleBody`], the mission loop's [`semnav_mission::Body`].
//! - `testing` (feature `sim-device`): a simulated OpenCat device on a pseudo-terminal; another
//!   crate's tests get it with `semnav-bittle = { workspace = true, features = ["sim-device"] }` among
//!   their dev-dependencies.
//!
//! The commands, their tokens and the path controller are the shared motion vocabulary
//! ([`semnav_mission::motion::Command`], [`semnav_mission::motion::PathController`]), so the simulated
//! and the real robot steer alike.

pub mod body;
pub mod driver;
pub mod error;
pub mod link;
pub mod pose;
pub mod protocol;
#[cfg(feature = "sim-device")]
pub mod testing;
pub mod watchdog;

pub use body::{BittleBody, BittleConfig, StopReason, Watch};
pub use driver::{DriveStep, PathDriver};
pub use error::BittleError;
pub use link::OpenCatLink;
pub use pose::{PoseSource, SharedPose, StampedPose};
pub use watchdog::{Freshness, Watchdog};
