//! The robot's side of the graph: it takes the latest `/plan`, and either publishes its pose (the
//! simulated robot node, [`crate::sim_robot`], knows where it is) or hears it from the graph (the Bittle
//! driver node, [`crate::bittle_driver`], is told by the overhead camera's perception, a
//! [`PosePublisher`]). Only plans and poses cross between the laptop that decides and the robot that
//! walks.

use ros2_client::builtin_interfaces::Time;
use ros2_client::dds::rustdds::Topic;
use ros2_client::{Node, Publisher, Subscription};
use semnav_core::geometry::Point2;
use semnav_core::scene::Pose2;

use crate::config::RosConfig;
use crate::node::{creating, join, latched, latest_only, send, topic_name, RosError};
use crate::{convert, msg};

/// Whether the robot tells the graph its pose or hears it.
enum PoseRole {
    Publishes(Publisher<msg::PoseStamped>),
    Hears(Subscription<msg::PoseStamped>),
}

/// The pose topic (best effort, depth 1).
fn pose_topic(node: &mut Node, config: &RosConfig) -> Result<Topic, RosError> {
    let name = &config.topics.pose;
    node.create_topic(
        &topic_name(name)?,
        msg::type_names::pose_stamped(),
        &latest_only(),
    )
    .map_err(creating(&format!("topic {name}")))
}

fn pose_publisher(node: &mut Node, config: &RosConfig) -> Result<Publisher<msg::PoseStamped>, RosError> {
    let topic = pose_topic(node, config)?;
    node.create_publisher(&topic, None)
        .map_err(creating(&format!("the publisher of {}", config.topics.pose)))
}

/// Publish `pose` on the pose topic, stamped now.
fn send_pose(
    publisher: &Publisher<msg::PoseStamped>,
    config: &RosConfig,
    pose: Pose2,
) -> Result<(), RosError> {
    let message = msg::PoseStamped {
        header: convert::header(&config.frame_id, Time::now()),
        pose: convert::pose(pose),
    };
    send(publisher, &config.topics.pose, message)
}

/// A node that only tells the graph where the robot is: the overhead camera's (`semnav ros camera`), or
/// any localisation that is not the robot itself.
pub struct PosePublisher {
    config: RosConfig,
    /// Held for the participant's lifetime.
    _node: Node,
    publisher: Publisher<msg::PoseStamped>,
}

impl PosePublisher {
    /// A pose publisher as node `node_name` in the config's namespace.
    pub fn new(config: RosConfig, node_name: &str) -> Result<PosePublisher, RosError> {
        let mut node = join(&config, node_name)?;
        let publisher = pose_publisher(&mut node, &config)?;
        Ok(PosePublisher {
            config,
            _node: node,
            publisher,
        })
    }

    /// Publish the robot's pose (map frame), stamped now.
    pub fn publish(&self, pose: Pose2) -> Result<(), RosError> {
        send_pose(&self.publisher, &self.config, pose)
    }
}

/// The robot's link to the graph.
pub struct RobotLink {
    config: RosConfig,
    /// Held for the participant's lifetime.
    _node: Node,
    pose: PoseRole,
    plan: Subscription<msg::Path>,
}

impl RobotLink {
    /// A robot that publishes its own pose, as node `node_name` in the config's namespace.
    pub fn publishing_pose(config: RosConfig, node_name: &str) -> Result<RobotLink, RosError> {
        Self::new(config, node_name, true)
    }

    /// A robot that hears its pose from the graph, as node `node_name` in the config's namespace.
    pub fn hearing_pose(config: RosConfig, node_name: &str) -> Result<RobotLink, RosError> {
        Self::new(config, node_name, false)
    }

    fn new(config: RosConfig, node_name: &str, publishes: bool) -> Result<RobotLink, RosError> {
        let mut node = join(&config, node_name)?;
        let topics = &config.topics;
        let pose = if publishes {
            PoseRole::Publishes(pose_publisher(&mut node, &config)?)
        } else {
            let topic = pose_topic(&mut node, &config)?;
            PoseRole::Hears(
                node.create_subscription(&topic, None)
                    .map_err(creating(&format!("the subscription to {}", topics.pose)))?,
            )
        };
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

    /// Publish the robot's pose, stamped now (a link that hears its pose publishes nothing).
    pub fn publish_pose(&self, pose: Pose2) -> Result<(), RosError> {
        let PoseRole::Publishes(publisher) = &self.pose else {
            return Ok(());
        };
        send_pose(publisher, &self.config, pose)
    }

    /// The newest pose heard since the last call, if any (a link that publishes its pose hears none).
    pub fn take_pose(&self) -> Option<Pose2> {
        let PoseRole::Hears(subscription) = &self.pose else {
            return None;
        };
        let mut newest = None;
        while let Ok(Some((message, _info))) = subscription.take() {
            newest = Some(convert::pose2(&message.pose));
        }
        newest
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
