//! The semnav node: one ROS2 participant with the publishers and subscriptions of the graph, and the
//! latest pose and goals it has heard. Everything takes `&self`, so the mission's body and its event sink
//! can share one node.
//!
//! QoS: the map, keepout layer, plan, candidates, decision and goals are reliable and transient-local
//! with depth 1 (what RViz and Nav2 expect of a map; a late joiner gets the current value, after an
//! earlier one the writer may still send). The pose subscription is best-effort, depth 1, so it
//! matches any publisher.

use std::sync::Mutex;
use std::time::Instant;

use ros2_client::builtin_interfaces::Time;
use ros2_client::qos::{Durability, History, WhenFull};
use ros2_client::{
    Context, ContextOptions, Message, MessageTypeName, Name, Node, NodeName, NodeOptions, Publisher,
    QosProfile, Subscription,
};
use semnav_core::geometry::Point2;
use semnav_core::grid::OccupancyGrid;
use semnav_core::scene::{Goal, Pose2};

use crate::config::{ConfigError, RosConfig};
use crate::goals::{goals_json, parse_goals, GoalsError};
use crate::{convert, msg};

/// Something the node could not set up or send.
#[derive(Debug, thiserror::Error)]
pub enum RosError {
    /// The configuration cannot be used.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A name (node, namespace, topic) is not a valid ROS name.
    #[error("{what} {name:?} is not a valid ROS name: {message}")]
    Name {
        /// Which name.
        what: &'static str,
        /// The name.
        name: String,
        /// Why not.
        message: String,
    },
    /// The DDS participant, a topic, a publisher or a subscription could not be created.
    #[error("creating {what}: {message}")]
    Create {
        /// What.
        what: String,
        /// Why not.
        message: String,
    },
    /// A message could not be sent.
    #[error("publishing on {topic}: {message}")]
    Publish {
        /// The topic.
        topic: String,
        /// Why not.
        message: String,
    },
}

/// A pose as heard, with when it arrived (staleness is measured on this machine's clock).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeardPose {
    /// The pose, map frame.
    pub pose: Pose2,
    /// The message's own stamp.
    pub stamp: Time,
    /// When it was taken from the subscription.
    pub received: Instant,
}

/// What [`RosNode::latest_goals`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalsHeard {
    /// The latest valid goals, if any were heard.
    pub goals: Option<Vec<Goal>>,
    /// Whether they changed since the previous call.
    pub changed: bool,
    /// The last malformed goals message since the previous call, if any.
    pub rejected: Option<GoalsError>,
}

/// Latched: reliable, transient local, keep last 1.
pub(crate) fn latched() -> QosProfile {
    QosProfile::publisher_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
}

/// Best effort, volatile, keep last 1: matches any publisher.
pub(crate) fn latest_only() -> QosProfile {
    QosProfile::subscription_default()
}

pub(crate) fn topic_name(name: &str) -> Result<Name, RosError> {
    let (namespace, base) = match name.rsplit_once('/') {
        Some(("", base)) => ("/", base),
        Some((namespace, base)) => (namespace, base),
        None => ("", name),
    };
    Name::new(namespace, base).map_err(|e| RosError::Name {
        what: "topic",
        name: name.to_string(),
        message: format!("{e:?}"),
    })
}

/// The node.
pub struct RosNode {
    config: RosConfig,
    /// Held for the participant's lifetime: dropping it ends the node's discovery announcements.
    _node: Node,
    map: Publisher<msg::OccupancyGrid>,
    keepout: Publisher<msg::OccupancyGrid>,
    plan: Publisher<msg::Path>,
    candidates: Vec<Publisher<msg::Path>>,
    decision: Publisher<msg::StringMsg>,
    pose: Subscription<msg::PoseStamped>,
    goals: Subscription<msg::StringMsg>,
    heard: Mutex<Heard>,
    started: Instant,
}

/// What the subscriptions last delivered.
#[derive(Default)]
struct Heard {
    pose: Option<HeardPose>,
    goals: Option<Vec<Goal>>,
    goals_changed: bool,
}

impl RosNode {
    /// Join the domain (`config`'s, else `ROS_DOMAIN_ID`, else 0) and create every topic.
    pub fn new(config: RosConfig) -> Result<RosNode, RosError> {
        let mut node = join(&config, &config.node_name)?;
        let topics = &config.topics;
        let [map, keepout] = [&topics.map, &topics.keepout]
            .map(|topic| publisher(&mut node, topic, msg::type_names::occupancy_grid(), latched()));
        let (map, keepout) = (map?, keepout?);
        let plan = publisher(&mut node, &topics.plan, msg::type_names::path(), latched())?;
        let decision = publisher(&mut node, &topics.decision, msg::type_names::string(), latched())?;
        let candidates = (0..config.max_candidate_topics)
            .map(|k| {
                let name = format!("{}/c{k}", topics.candidates);
                publisher(&mut node, &name, msg::type_names::path(), latched())
            })
            .collect::<Result<Vec<_>, _>>()?;
        let pose_topic = node
            .create_topic(
                &topic_name(&topics.pose)?,
                msg::type_names::pose_stamped(),
                &latest_only(),
            )
            .map_err(creating(&format!("topic {}", topics.pose)))?;
        let pose = node
            .create_subscription(&pose_topic, None)
            .map_err(creating(&format!("the subscription to {}", topics.pose)))?;
        let goals_topic = node
            .create_topic(&topic_name(&topics.goals)?, msg::type_names::string(), &latched())
            .map_err(creating(&format!("topic {}", topics.goals)))?;
        let goals = node
            .create_subscription(&goals_topic, None)
            .map_err(creating(&format!("the subscription to {}", topics.goals)))?;
        Ok(RosNode {
            config,
            _node: node,
            map,
            keepout,
            plan,
            candidates,
            decision,
            pose,
            goals,
            heard: Mutex::new(Heard::default()),
            started: Instant::now(),
        })
    }

    /// The parameters it runs with.
    pub fn config(&self) -> &RosConfig {
        &self.config
    }

    /// Seconds since the node started.
    pub fn elapsed_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Publish the occupancy grid (latched).
    pub fn publish_map(&self, grid: &OccupancyGrid) -> Result<(), RosError> {
        let message = convert::map(grid, &self.config.frame_id, Time::now());
        send(&self.map, &self.config.topics.map, message)
    }

    /// Publish the keepout layer (latched): `mask`'s occupied cells are where the footprint must not
    /// go ([`semnav_core::planner::keepout_mask`]).
    pub fn publish_keepout(&self, mask: &OccupancyGrid) -> Result<(), RosError> {
        let message = convert::map(mask, &self.config.frame_id, Time::now());
        send(&self.keepout, &self.config.topics.keepout, message)
    }

    /// Publish the path to execute (latched); an empty path tells the driver to stop.
    pub fn publish_plan(&self, points_m: &[Point2]) -> Result<(), RosError> {
        let message = convert::path(points_m, &self.config.frame_id, Time::now());
        send(&self.plan, &self.config.topics.plan, message)
    }

    /// Publish the candidates' paths, candidate k on `<candidates>/c<k>`; the topics beyond get an empty
    /// path, so nothing stale stays latched. Returns how many were left out for want of topics.
    pub fn publish_candidates(&self, paths_m: &[&[Point2]]) -> Result<usize, RosError> {
        for (k, publisher) in self.candidates.iter().enumerate() {
            let points: &[Point2] = paths_m.get(k).copied().unwrap_or(&[]);
            let topic = format!("{}/c{k}", self.config.topics.candidates);
            send(
                publisher,
                &topic,
                convert::path(points, &self.config.frame_id, Time::now()),
            )?;
        }
        Ok(paths_m.len().saturating_sub(self.candidates.len()))
    }

    /// Publish a decision record (JSON text, latched).
    pub fn publish_decision(&self, json: String) -> Result<(), RosError> {
        send(
            &self.decision,
            &self.config.topics.decision,
            msg::StringMsg { data: json },
        )
    }

    /// Take what the subscriptions hold; the latest pose heard (this call's or an earlier one's).
    pub fn latest_pose(&self) -> Option<HeardPose> {
        let mut heard = self.lock();
        while let Ok(Some((message, _info))) = self.pose.take() {
            heard.pose = Some(HeardPose {
                pose: convert::pose2(&message.pose),
                stamp: message.header.stamp,
                received: Instant::now(),
            });
        }
        heard.pose
    }

    /// The latest valid goals heard, whether they changed since the last call, and the last malformed
    /// goals message since then (it was not taken: the previous goals stand).
    pub fn latest_goals(&self) -> GoalsHeard {
        let mut heard = self.lock();
        let mut rejected = None;
        while let Ok(Some((message, _info))) = self.goals.take() {
            match parse_goals(&message.data) {
                Ok(goals) => {
                    if heard.goals.as_ref() != Some(&goals) {
                        heard.goals = Some(goals);
                        heard.goals_changed = true;
                    }
                }
                Err(e) => rejected = Some(e),
            }
        }
        GoalsHeard {
            goals: heard.goals.clone(),
            changed: std::mem::take(&mut heard.goals_changed),
            rejected,
        }
    }

    /// The goals as this node would publish them (for tools and tests that play the other side).
    pub fn goals_message(goals: &[Goal]) -> String {
        goals_json(goals)
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Heard> {
        self.heard.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

fn publisher<M: Message>(
    node: &mut Node,
    name: &str,
    type_name: MessageTypeName,
    qos: QosProfile,
) -> Result<Publisher<M>, RosError> {
    let what = format!("the publisher of {name}");
    let topic = node
        .create_topic(&topic_name(name)?, type_name, &qos)
        .map_err(creating(&what))?;
    node.create_publisher(&topic, None).map_err(creating(&what))
}

/// A node named `node_name` in the config's namespace, in the config's domain (else `ROS_DOMAIN_ID`'s).
pub(crate) fn join(config: &RosConfig, node_name: &str) -> Result<Node, RosError> {
    config.check()?;
    let domain_id = config.domain(std::env::var("ROS_DOMAIN_ID").ok().as_deref())?;
    let context = Context::with_options(ContextOptions::new().domain_id(domain_id))
        .map_err(creating(&format!("the DDS participant in domain {domain_id}")))?;
    let name = NodeName::new(&config.namespace, node_name).map_err(|e| RosError::Name {
        what: "node",
        name: format!("{}/{node_name}", config.namespace),
        message: format!("{e:?}"),
    })?;
    context
        .new_node(name, NodeOptions::new().enable_rosout(false))
        .map_err(creating("the node"))
}

/// The error of creating `what`.
pub(crate) fn creating<E: std::fmt::Debug>(what: &str) -> impl FnOnce(E) -> RosError + '_ {
    move |e| RosError::Create {
        what: what.to_string(),
        message: format!("{e:?}"),
    }
}

pub(crate) fn send<M: Message + std::fmt::Debug>(
    publisher: &Publisher<M>,
    topic: &str,
    message: M,
) -> Result<(), RosError> {
    publisher.publish(message).map_err(|e| RosError::Publish {
        topic: topic.to_string(),
        message: format!("{e:?}"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn topic_names_split_into_namespace_and_base() {
        assert!(topic_name("/map").is_ok());
        assert!(topic_name("/candidates/c3").is_ok());
        assert!(topic_name("map").is_ok());
        let bad = topic_name("/candidates/3").map(|_| ()).map_err(|e| e.to_string());
        assert!(
            matches!(&bad, Err(text) if text.contains("/candidates/3")),
            "{bad:?}"
        );
    }
}
