//! The robot's side of the graph: it takes the latest `/plan` and publishes its pose. The simulated robot
//! node ([`crate::sim_robot`]) and a real robot's driver stand on it; only plans and poses cross between
//! the laptop that decides and the robot that walks.

use ros2_client::builtin_interfaces::Time;
use ros2_client::{Node, Publisher, Subscription};
use semnav_core::geometry::Point2;
use semnav_core::scene::Pose2;

use crate::config::RosConfig;
use crate::node::{creating, join, latched, latest_only, send, topic_name, RosError};
use crate::{convert, msg};

/// The robot's link to the graph.
pub struct RobotLink {
    config: RosConfig,
    /// Held for the participant's lifetime.
    _node: Node,
    pose: Publisher<msg::PoseStamped>,
    plan: Subscription<msg::Path>,
}

impl RobotLink {
    /// Join the domain as node `node_name` in the config's namespace.
    pub fn new(config: RosConfig, node_name: &str) -> Result<RobotLink, RosError> {
        let mut node = join(&config, node_name)?;
        let topics = &config.topics;
        let pose_topic = node
            .create_topic(
                &topic_name(&topics.pose)?,
                msg::type_names::pose_stamped(),
                &latest_only(),
            )
            .map_err(creating(&format!("topic {}", topics.pose)))?;
        let pose = node
            .create_publisher(&pose_topic, None)
            .map_err(creating(&format!("the publisher of {}", topics.pose)))?;
        let plan_topic = node
            .create_topic(&topic_name(&topics.plan)?, msg::type_names::path(), &latched())
            .map_err(creating(&format!("topic {}", topics.plan)))?;
        let plan = node
            .create_subscription(&plan_topic, None)
            .map_err(creating(&format!("the subscription to {}", topics.plan)))?;
        Ok(RobotLink {
            config,
            _node: node,
            pose,
            plan,
        })
    }

    /// Publish the robot's pose, stamped now.
    pub fn publish_pose(&self, pose: Pose2) -> Result<(), RosError> {
        let message = msg::PoseStamped {
            header: convert::header(&self.config.frame_id, Time::now()),
            pose: convert::pose(pose),
        };
        send(&self.pose, &self.config.topics.pose, message)
    }

    /// The newest plan since the last call, if one came (an empty one means stop).
    pub fn take_plan(&self) -> Option<Vec<Point2>> {
        let mut newest = None;
        while let Ok(Some((message, _info))) = self.plan.take() {
            newest = Some(convert::path_points_m(&message));
        }
        newest
    }
}
