//! The ROS graph as a body of the mission loop: executing a path publishes it on `/plan` for a driver
//! (the Bittle driver node, a simulator, any robot stack) and follows the robot through the pose topic
//! until it is within the goal tolerance of the last waypoint. Each pose is checked with the footprint
//! against the scene, so a collision ends the execution as in the simulator. It ends, with an empty plan
//! published so the driver stops, on arrival, a collision, a stop request, poses older than the
//! configured timeout, or the path's time limit. Goals heard on the goals topic replace the scenario's at
//! the next stage.
//!
//! Time is the node's wall clock: a decision's latency has already passed while the robot stood.

use std::time::{Duration, Instant};

use semnav_core::collision::footprint_hit;
use semnav_core::geometry::Point2;
use semnav_core::scene::{Goal, Pose2, Scene};
use semnav_mission::{Body, Control, Execution, TrackPoint};

use crate::node::{RosError, RosNode};

/// How often the pose topic is read while a path executes.
const POLL: Duration = Duration::from_millis(5);

/// Why an execution ended early, beyond what [`Execution`] says.
#[derive(Debug, thiserror::Error)]
pub enum BodyError {
    /// No pose arrived for longer than the configured timeout.
    #[error("no pose on {topic} for {silent_s:.2} s (limit {limit_s} s): the robot was told to stop")]
    StalePose {
        /// The pose topic.
        topic: String,
        /// How long it was silent, seconds.
        silent_s: f64,
        /// The limit, seconds.
        limit_s: f64,
    },
    /// The plan or the stop could not be published.
    #[error(transparent)]
    Ros(#[from] RosError),
}

/// The mission loop's body on a ROS graph.
pub struct RosBody<'a> {
    node: &'a RosNode,
    /// The pose before any was heard (the scenario's start).
    assumed: Pose2,
    /// What ended the last execution early, if anything beyond the [`Execution`] itself.
    last_error: Option<BodyError>,
}

impl<'a> RosBody<'a> {
    /// A body on `node`; `assumed` stands for the pose until one is heard.
    pub fn new(node: &'a RosNode, assumed: Pose2) -> RosBody<'a> {
        RosBody {
            node,
            assumed,
            last_error: None,
        }
    }

    /// Wait up to `wait` for the first pose; whether one came.
    pub fn wait_for_pose(&self, wait: Duration) -> bool {
        let until = Instant::now() + wait;
        while self.node.latest_pose().is_none() {
            if Instant::now() >= until {
                return false;
            }
            std::thread::sleep(POLL);
        }
        true
    }

    /// What ended the last execution early beyond what its [`Execution`] says (stale poses, a failed
    /// publish), taken.
    pub fn take_error(&mut self) -> Option<BodyError> {
        self.last_error.take()
    }

    /// Tell the driver to stop; a failure to is kept for [`RosBody::take_error`].
    fn stop(&mut self) {
        if let Err(e) = self.node.publish_plan(&[]) {
            self.last_error.get_or_insert(BodyError::Ros(e));
        }
    }
}

fn track_point(t_s: f64, pose: Pose2) -> TrackPoint {
    TrackPoint {
        t_s,
        x_m: pose.position.x,
        y_m: pose.position.y,
        heading_rad: pose.heading_rad,
    }
}

impl Body for RosBody<'_> {
    fn pose(&self) -> Pose2 {
        self.node.latest_pose().map_or(self.assumed, |h| h.pose)
    }

    fn time_s(&self) -> f64 {
        self.node.elapsed_s()
    }

    fn wait(&mut self, _seconds: f64) {}

    fn observed_goals(&mut self) -> Option<Vec<Goal>> {
        self.node.latest_goals().goals
    }

    fn execute(
        &mut self,
        scene: &Scene,
        waypoints: &[Point2],
        goal_tolerance_m: f64,
        watch: &mut dyn FnMut(&TrackPoint) -> Control,
    ) -> Execution {
        self.last_error = None;
        let config = self.node.config().clone();
        let start = self.pose();
        let started_s = self.node.elapsed_s();
        let path: Vec<Point2> = std::iter::once(start.position)
            .chain(waypoints.iter().copied())
            .collect();
        let length_m: f64 = path.windows(2).map(|w| w[0].distance(w[1])).sum();
        let limit_s = config
            .execute_timeout_s
            .max(3.0 * length_m / config.walk_speed_mps);
        let mut execution = Execution {
            reached: false,
            collision: None,
            blocked: None,
            stopped: false,
            track: Vec::new(),
            distance_m: 0.0,
            time_s: 0.0,
        };
        let Some(&last) = waypoints.last() else {
            execution.reached = true;
            return execution;
        };
        if let Err(e) = self.node.publish_plan(&path) {
            self.last_error = Some(e.into());
            execution.stopped = true;
            return execution;
        }
        let mut previous = start.position;
        let mut last_heard = Instant::now();
        let mut seen = self.node.latest_pose().map(|h| h.received);
        loop {
            let heard = self.node.latest_pose();
            if let Some(h) = heard.filter(|h| Some(h.received) != seen) {
                seen = Some(h.received);
                last_heard = h.received;
                let point = track_point(self.node.elapsed_s(), h.pose);
                execution.distance_m += previous.distance(h.pose.position);
                previous = h.pose.position;
                execution.track.push(point);
                if let Some(hit) = footprint_hit(scene, h.pose) {
                    execution.collision = Some(hit);
                    break;
                }
                if watch(&point) == Control::Stop {
                    execution.stopped = true;
                    break;
                }
                if h.pose.position.distance(last) <= goal_tolerance_m {
                    execution.reached = true;
                    break;
                }
            }
            let silent_s = last_heard.elapsed().as_secs_f64();
            if silent_s > config.pose_timeout_s {
                self.last_error = Some(BodyError::StalePose {
                    topic: config.topics.pose.clone(),
                    silent_s,
                    limit_s: config.pose_timeout_s,
                });
                execution.stopped = true;
                break;
            }
            if self.node.elapsed_s() - started_s > limit_s {
                break;
            }
            std::thread::sleep(POLL);
        }
        self.stop();
        execution.time_s = self.node.elapsed_s() - started_s;
        execution
    }
}
