//! The motion vocabulary shared by the simulated and the real Bittle: the commands a Bittle has, how
//! fast its gaits move it, the path controller that picks a command for a pose, and the collision
//! monitor that checks a command before it is given.
//!
//! Both bodies steer with the same [`PathController`], so a path the simulator walks is walked the same
//! way by the robot. Default speeds are calibrated to the paper, not measured on a robot here: its A*
//! runs took 16-18 s on a ~1 m course with two or three turns, which a 0.07 m/s walk and a 45 deg/s
//! step-turn reproduce (about 14 s walking plus 2-4 s turning).

pub mod controller;
pub mod monitor;

pub use controller::{track_point, PathController, Steer, SteerParams};
pub use monitor::CollisionMonitor;

use serde::{Deserialize, Serialize};

use semnav_core::geometry::Point2;
use semnav_core::scene::Pose2;

/// What a Bittle can be told to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Command {
    /// Walk forward (`kwkF`).
    WalkForward,
    /// Step-turn in place to the left, counter-clockwise (`kvtL`).
    TurnLeft,
    /// Step-turn in place to the right, clockwise (`kvtR`).
    TurnRight,
    /// Stand still (`kbalance`).
    Stop,
}

impl Command {
    /// The OpenCat serial token.
    pub fn token(&self) -> &'static str {
        match self {
            Command::WalkForward => "kwkF",
            Command::TurnLeft => "kvtL",
            Command::TurnRight => "kvtR",
            Command::Stop => "kbalance",
        }
    }
}

/// How fast the gaits move the robot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GaitModel {
    /// Forward speed of the walk, m/s.
    pub walk_speed_mps: f64,
    /// Turn rate of the step-turn, rad/s.
    pub turn_rate_radps: f64,
}

impl Default for GaitModel {
    fn default() -> Self {
        GaitModel {
            walk_speed_mps: 0.07,
            turn_rate_radps: 45f64.to_radians(),
        }
    }
}

impl GaitModel {
    /// Where `command` carried out for `dt_s` seconds takes a robot at `pose` (unicycle kinematics).
    /// `speed_factor` scales the gait's speed (1 exactly); `drift_rad` turns the heading before a walk.
    pub fn moved(
        &self,
        pose: Pose2,
        command: Command,
        dt_s: f64,
        speed_factor: f64,
        drift_rad: f64,
    ) -> Pose2 {
        match command {
            Command::WalkForward => {
                let heading = pose.heading_rad + drift_rad;
                let distance = self.walk_speed_mps * speed_factor * dt_s;
                Pose2 {
                    position: pose
                        .position
                        .plus(Point2::new(heading.cos(), heading.sin()).scale(distance)),
                    heading_rad: wrap(heading),
                }
            }
            Command::TurnLeft | Command::TurnRight => {
                let sign = if command == Command::TurnLeft { 1.0 } else { -1.0 };
                let turn = sign * self.turn_rate_radps * speed_factor * dt_s;
                Pose2 {
                    heading_rad: wrap(pose.heading_rad + turn),
                    ..pose
                }
            }
            Command::Stop => pose,
        }
    }
}

/// An angle in `(-pi, pi]`.
pub fn wrap(angle_rad: f64) -> f64 {
    let a = angle_rad.rem_euclid(std::f64::consts::TAU);
    if a > std::f64::consts::PI {
        a - std::f64::consts::TAU
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_motion_walks_and_turns_at_the_gait_speeds() {
        let gait = GaitModel::default();
        let start = Pose2 {
            position: Point2::new(0.1, 0.1),
            heading_rad: 0.0,
        };
        let walked = gait.moved(start, Command::WalkForward, 10.0, 1.0, 0.0);
        assert!((walked.position.x - 0.8).abs() < 1e-12 && (walked.position.y - 0.1).abs() < 1e-12);
        let turned = gait.moved(walked, Command::TurnLeft, 2.0, 1.0, 0.0);
        assert!((turned.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert_eq!(turned.position, walked.position);
        assert_eq!(gait.moved(turned, Command::Stop, 5.0, 1.0, 0.0), turned);
        assert_eq!(Command::TurnRight.token(), "kvtR");
        assert!((wrap(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
    }
}
