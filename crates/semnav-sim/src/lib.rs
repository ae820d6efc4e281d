//! semnav-sim: a simulated Petoi Bittle, honest enough that success rates mean something.
//!
//! The robot only has the discrete commands a Bittle has (walk forward, step-turn left or right, stop);
//! speeds come from a gait model, seeded noise perturbs speed and heading, and every step checks the
//! footprint against the scene's real obstacle shapes and the arena walls. A waypoint follower turns the
//! robot toward the next waypoint and walks, within reached and heading tolerances. The commands, the
//! gait model and the follower's decision step, the path controller, are the motion vocabulary of
//! [`semnav_mission::motion`], shared with the real Bittle's body.
//!
//! [`SimBody`] is the mission loop's [`semnav_mission::Body`] on top of [`follow`].

pub mod bittle;
pub mod follower;

pub use bittle::{MotionNoise, SimBittle};
pub use follower::{follow, FollowOutcome, FollowParams, FollowResult};

use semnav_core::geometry::Point2;
use semnav_core::scene::{Pose2, Scene};
use semnav_mission::limits::{execution_time_limit_s, path_length_m};
use semnav_mission::{Body, Control, Execution, TrackPoint};

/// The simulated Bittle as a mission body.
#[derive(Debug, Clone)]
pub struct SimBody {
    /// The robot.
    pub robot: SimBittle,
    /// How it follows paths (the reached tolerance of the last waypoint is the goal tolerance).
    pub params: FollowParams,
}

impl Body for SimBody {
    fn pose(&self) -> Pose2 {
        self.robot.pose()
    }
    fn time_s(&self) -> f64 {
        self.robot.time_s()
    }
    fn wait(&mut self, seconds: f64) {
        self.robot.wait(seconds);
    }
    fn execute(
        &mut self,
        scene: &Scene,
        waypoints: &[Point2],
        goal_tolerance_m: f64,
        watch: &mut dyn FnMut(&TrackPoint) -> Control,
    ) -> Execution {
        // Long paths get time in proportion to the walk, within the stage time limit.
        let at = self.robot.pose().position;
        let path: Vec<Point2> = std::iter::once(at).chain(waypoints.iter().copied()).collect();
        let timeout_s = execution_time_limit_s(
            self.params.timeout_s,
            path_length_m(&path),
            self.robot.gait().walk_speed_mps,
        );
        let params = FollowParams {
            reached_m: self.params.reached_m.min(goal_tolerance_m),
            timeout_s,
            ..self.params
        };
        let result = follow(&mut self.robot, scene, waypoints, &params, watch);
        Execution {
            reached: result.outcome == FollowOutcome::Reached,
            stopped: result.outcome == FollowOutcome::Stopped,
            collision: match &result.outcome {
                FollowOutcome::Collision { hit, .. } => Some(hit.clone()),
                _ => None,
            },
            blocked: match result.outcome {
                FollowOutcome::Blocked { hit, .. } => Some(hit),
                _ => None,
            },
            track: result.track,
            distance_m: result.distance_m,
            time_s: result.time_s,
        }
    }
}
