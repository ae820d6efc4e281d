//! semnav-ros: semnav as a ROS2 (Humble) graph on `ros2-client`, with no ROS installation.
//!
//! The semnav node publishes the occupancy grid on `/map`, the obstacles' keepout zones on `/keepout`
//! (a Nav2 keepout filter mask), the candidates as `nav_msgs/Path` topics, the chosen `/plan` and each
//! decision as JSON; it listens to the robot's pose (`geometry_msgs/PoseStamped`)
//! and to goals, so an external perception or localisation stack can replace ours. [`RosBody`] makes the
//! graph a body of the mission loop: executing a path publishes it and follows the robot through the pose
//! topic until it arrives. Message types are declared by hand in [`msg`]; parameters come from the
//! project's config file ([`RosConfig`]). The other nodes of the paper's graph are here too: a simulated
//! Bittle ([`sim_robot`]), the real Bittle's driver ([`bittle_driver`]) and, with the feature `camera`,
//! the overhead camera ([`camera`]). The same topics, as the nodes send them, make a run's recording
//! (MCAP, [`record`]) and, with the feature `live`, its live view over the Foxglove WebSocket protocol
//! (`live`): [`view`] turns the mission's events into what the topics show, [`channels`] into bytes.

pub mod bittle_driver;
pub mod body;
#[cfg(feature = "camera")]
pub mod camera;
pub mod channels;
pub mod config;
pub mod convert;
pub mod goals;
#[cfg(feature = "live")]
pub mod live;
mod mcap_write;
pub mod msg;
pub mod node;
pub mod record;
pub mod robot;
pub mod sim_robot;
pub mod sink;
pub mod view;

pub use body::{BodyError, RosBody};
pub use config::{ConfigError, RosConfig, Topics};
pub use goals::{goals_json, parse_goals, GoalSpec, GoalsError};
pub use node::{GoalsHeard, HeardPose, RosError, RosNode};
pub use record::{read_recording, McapRecorder, ReadError, RecordError, Recording};
pub use robot::{PosePublisher, RobotLink};
pub use sink::RosSink;
pub use view::{GraphView, Shown};

/// `examples/two-stage.yaml`'s scene, for the modules' tests.
#[cfg(test)]
pub(crate) fn two_stage_scene() -> semnav_core::scene::Scene {
    semnav_core::scenario::parse(
        include_str!("../../../examples/two-stage.yaml"),
        "two-stage.yaml",
        "example",
        &Default::default(),
    )
    .expect("the example parses")
    .scene
}
