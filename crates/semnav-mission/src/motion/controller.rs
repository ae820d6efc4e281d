//! The path controller: given the latest pose, which Bittle command now. It is the decision step of the
//! waypoint follower, kept apart from any clock, robot or link so that the simulator's follower, the
//! real Bittle's body and a driver fed poses from elsewhere all steer the same way.
//!
//! Turn in place toward the next waypoint until the heading error is within tolerance, walk, re-aim
//! while walking if the error grows past twice the tolerance, and take the next waypoint once within the
//! reached tolerance. The heading is aimed at a point a little ahead on the current leg, so drift across a
//! long leg is corrected too.

use serde::{Deserialize, Serialize};

use super::{wrap, Command};
use crate::TrackPoint;
use semnav_core::geometry::Point2;
use semnav_core::scene::Pose2;

/// How the controller steers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SteerParams {
    /// A waypoint counts as reached this close, metres.
    pub reached_m: f64,
    /// Heading error allowed before walking, radians (twice this while walking).
    pub heading_tolerance_rad: f64,
    /// The robot aims at the point this far ahead of its projection on the current leg, metres.
    pub lookahead_m: f64,
}

impl Default for SteerParams {
    /// The simulator's follower's defaults: 2 cm reached, 2 degrees of heading, 5 cm look-ahead.
    fn default() -> Self {
        SteerParams {
            reached_m: 0.02,
            // A 20 cm leg walked 2 degrees off its bearing ends 7 mm off the line; planned paths keep
            // about 1 cm beyond the footprint at buffer 0, so the follower must aim that well.
            heading_tolerance_rad: 2f64.to_radians(),
            lookahead_m: 0.05,
        }
    }
}

/// What the controller says for a pose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Steer {
    /// Carry out this command (walk or turn).
    Drive(Command),
    /// The last waypoint is reached.
    Reached,
}

/// Steers along one path: the waypoints still to reach, the leg being walked, whether it is walking.
#[derive(Debug, Clone, PartialEq)]
pub struct PathController {
    waypoints: Vec<Point2>,
    params: SteerParams,
    target: usize,
    leg_start: Point2,
    walking: bool,
}

impl PathController {
    /// A controller for `waypoints` (after the robot's current position `start`).
    pub fn new(start: Point2, waypoints: Vec<Point2>, params: SteerParams) -> Self {
        PathController {
            waypoints,
            params,
            target: 0,
            leg_start: start,
            walking: false,
        }
    }

    /// The path.
    pub fn waypoints(&self) -> &[Point2] {
        &self.waypoints
    }

    /// The index of the waypoint being steered to (the path's length once all are reached).
    pub fn target_index(&self) -> usize {
        self.target
    }

    /// The command for the robot at `pose` now, taking every waypoint already within reach.
    pub fn steer(&mut self, pose: Pose2) -> Steer {
        let p = &self.params;
        while self.target < self.waypoints.len()
            && pose.position.distance(self.waypoints[self.target]) <= p.reached_m
        {
            self.target += 1;
            self.leg_start = pose.position;
            self.walking = false;
        }
        let Some(&next) = self.waypoints.get(self.target) else {
            return Steer::Reached;
        };
        let to = aim_point(self.leg_start, next, pose.position, p.lookahead_m).minus(pose.position);
        let error = wrap(to.y.atan2(to.x) - pose.heading_rad);
        let limit = if self.walking {
            2.0 * p.heading_tolerance_rad
        } else {
            p.heading_tolerance_rad
        };
        Steer::Drive(if error.abs() > limit {
            self.walking = false;
            if error > 0.0 {
                Command::TurnLeft
            } else {
                Command::TurnRight
            }
        } else {
            self.walking = true;
            Command::WalkForward
        })
    }
}

/// The point `lookahead_m` beyond `at`'s projection on the leg from `start` to `end`, not past `end`.
fn aim_point(start: Point2, end: Point2, at: Point2, lookahead_m: f64) -> Point2 {
    let leg = end.minus(start);
    let len = leg.norm();
    if len == 0.0 {
        return end;
    }
    let along = (at.minus(start).dot(leg) / len + lookahead_m).clamp(0.0, len);
    start.plus(leg.scale(along / len))
}

/// The track point of `pose` at body time `t_s`.
pub fn track_point(t_s: f64, pose: Pose2) -> TrackPoint {
    TrackPoint {
        t_s,
        x_m: pose.position.x,
        y_m: pose.position.y,
        heading_rad: pose.heading_rad,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(x: f64, y: f64, heading_deg: f64) -> Pose2 {
        Pose2 {
            position: Point2::new(x, y),
            heading_rad: heading_deg.to_radians(),
        }
    }

    #[test]
    fn turns_toward_the_waypoint_then_walks_then_reaches() {
        let mut c = PathController::new(
            Point2::new(0.0, 0.0),
            vec![Point2::new(0.0, 1.0)],
            SteerParams::default(),
        );
        assert_eq!(c.steer(pose(0.0, 0.0, 0.0)), Steer::Drive(Command::TurnLeft));
        assert_eq!(c.steer(pose(0.0, 0.0, 180.0)), Steer::Drive(Command::TurnRight));
        assert_eq!(c.steer(pose(0.0, 0.0, 89.0)), Steer::Drive(Command::WalkForward));
        // While walking the band is twice as wide: 3 degrees off goes on walking.
        assert_eq!(c.steer(pose(0.0, 0.5, 87.0)), Steer::Drive(Command::WalkForward));
        assert_eq!(c.target_index(), 0);
        assert_eq!(c.steer(pose(0.0, 0.99, 90.0)), Steer::Reached);
        assert_eq!(c.target_index(), 1);
    }
}
