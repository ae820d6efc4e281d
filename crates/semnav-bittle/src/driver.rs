//! The path-following step without a link or a clock of its own: given the latest stamped pose and the
//! time, which command now. The body runs it in its control loop; a separate process (a ROS driver node
//! fed poses and paths from topics) can run the same step on its own timer and send what it says over
//! an [`crate::OpenCatLink`].

use std::time::Instant;

use semnav_core::geometry::Point2;
use semnav_mission::motion::{Command, PathController, Steer, SteerParams};

use crate::pose::StampedPose;
use crate::watchdog::{Freshness, Watchdog};

/// What the driver says for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DriveStep {
    /// Have the robot do this (a stop while waiting for the first pose).
    Drive(Command),
    /// The last waypoint is reached: stop, the path is done.
    Reached,
    /// The pose is too old to steer by: stop.
    Stale {
        /// Its age, seconds.
        age_s: f64,
    },
}

/// Follows one path by the simulator's [`PathController`], guarded by a pose-staleness [`Watchdog`].
#[derive(Debug, Clone, PartialEq)]
pub struct PathDriver {
    waypoints: Vec<Point2>,
    steer: SteerParams,
    watchdog: Watchdog,
    controller: Option<PathController>,
}

impl PathDriver {
    /// A driver for `waypoints` (after wherever the robot is at its first fresh pose), started `now`,
    /// that allows poses up to `stale_after_s` old.
    pub fn new(waypoints: Vec<Point2>, steer: SteerParams, stale_after_s: f64, now: Instant) -> Self {
        PathDriver {
            waypoints,
            steer,
            watchdog: Watchdog::new(stale_after_s, now),
            controller: None,
        }
    }

    /// The controller, once the first fresh pose has started it.
    pub fn controller(&self) -> Option<&PathController> {
        self.controller.as_ref()
    }

    /// The command for `latest` at `now`.
    pub fn step(&mut self, latest: Option<StampedPose>, now: Instant) -> DriveStep {
        match self.watchdog.check(latest, now) {
            Freshness::Stale { age_s } => DriveStep::Stale { age_s },
            Freshness::Waiting => DriveStep::Drive(Command::Stop),
            Freshness::Fresh(p) => {
                let controller = self.controller.get_or_insert_with(|| {
                    PathController::new(p.pose.position, std::mem::take(&mut self.waypoints), self.steer)
                });
                match controller.steer(p.pose) {
                    Steer::Drive(command) => DriveStep::Drive(command),
                    Steer::Reached => DriveStep::Reached,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::scene::Pose2;
    use std::time::Duration;

    #[test]
    fn waits_for_a_pose_steers_by_fresh_ones_and_reports_stale_ones() {
        let t0 = Instant::now();
        let ms = Duration::from_millis;
        let steer = SteerParams {
            reached_m: 0.02,
            heading_tolerance_rad: 0.05,
            lookahead_m: 0.05,
        };
        let mut d = PathDriver::new(vec![Point2::new(0.5, 0.0)], steer, 0.2, t0);
        assert_eq!(d.step(None, t0 + ms(50)), DriveStep::Drive(Command::Stop));
        let pose = |x: f64, heading_rad: f64, at: Instant| StampedPose {
            pose: Pose2 {
                position: Point2::new(x, 0.0),
                heading_rad,
            },
            measured_at: at,
        };
        assert_eq!(
            d.step(Some(pose(0.0, 1.0, t0 + ms(100))), t0 + ms(110)),
            DriveStep::Drive(Command::TurnRight)
        );
        assert_eq!(
            d.step(Some(pose(0.0, 0.0, t0 + ms(150))), t0 + ms(160)),
            DriveStep::Drive(Command::WalkForward)
        );
        assert!(matches!(
            d.step(Some(pose(0.2, 0.0, t0 + ms(150))), t0 + ms(400)),
            DriveStep::Stale { age_s } if (age_s - 0.25).abs() < 1e-9
        ));
        assert_eq!(
            d.step(Some(pose(0.49, 0.0, t0 + ms(500))), t0 + ms(510)),
            DriveStep::Reached
        );
        assert_eq!(d.controller().map(|c| c.target_index()), Some(1));
    }
}
