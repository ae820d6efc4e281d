//! The `Body` trait: what the mission loop drives. It executes a path, reports each pose sample as it
//! goes to a watcher, and stops when the watcher asks. The simulator (`semnav-sim`), the real Bittle
//! (`semnav-bittle`) and a ROS2 graph (`semnav-ros`) are bodies.

use serde::{Deserialize, Serialize};

use semnav_core::collision::Hit;
use semnav_core::geometry::Point2;
use semnav_core::scene::{Goal, Pose2, Scene};

/// A pose at a time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrackPoint {
    /// Body time, seconds.
    pub t_s: f64,
    /// x, metres.
    pub x_m: f64,
    /// y, metres.
    pub y_m: f64,
    /// Heading, radians.
    pub heading_rad: f64,
}

impl TrackPoint {
    /// The position.
    pub fn position(&self) -> Point2 {
        Point2::new(self.x_m, self.y_m)
    }
}

/// What the watcher of an execution wants after a pose sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Go on.
    Continue,
    /// Stop the robot now.
    Stop,
}

/// What executing a path did.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Execution {
    /// Whether the last waypoint was reached (within the goal tolerance).
    pub reached: bool,
    /// What the footprint touched, if anything (execution stops there).
    pub collision: Option<Hit>,
    /// What the collision monitor saw the next command would touch, if it stopped the robot short of
    /// it ([`crate::motion::CollisionMonitor`]; the mission re-plans from there).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub blocked: Option<Hit>,
    /// Whether the watcher stopped it.
    pub stopped: bool,
    /// Poses along the way, sampled.
    pub track: Vec<TrackPoint>,
    /// Distance moved, metres.
    pub distance_m: f64,
    /// Body time the execution took, seconds.
    pub time_s: f64,
}

/// A robot the mission loop can drive.
pub trait Body {
    /// Where the robot is now.
    fn pose(&self) -> Pose2;
    /// Body time so far (motion and waiting), seconds.
    fn time_s(&self) -> f64;
    /// Let time pass without motion: the reasoner's measured latency.
    fn wait(&mut self, seconds: f64);
    /// The goals as the body's world now has them, if it observes them (a perception stack, a ROS
    /// topic); the mission loop takes them at the start of each stage. `None`: the scenario's goals stand.
    fn observed_goals(&mut self) -> Option<Vec<Goal>> {
        None
    }
    /// Follow `waypoints` (after the current position) until the last is within `goal_tolerance_m`, a
    /// collision, the body's own timeout, or `watch`, which sees every pose sample as it is taken,
    /// returns [`Control::Stop`].
    fn execute(
        &mut self,
        scene: &Scene,
        waypoints: &[Point2],
        goal_tolerance_m: f64,
        watch: &mut dyn FnMut(&TrackPoint) -> Control,
    ) -> Execution;
}
