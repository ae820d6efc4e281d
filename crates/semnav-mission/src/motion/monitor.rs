//! The collision monitor: before a body gives a command, the footprint where the command would take
//! the robot within a short horizon is checked against the scene's real shapes, as Nav2's collision
//! monitor checks its polygons, so that the robot stops short of what it would touch instead of
//! touching it. A checked path can still be walked into an obstacle: motion noise lets a walk drift
//! across the last millimetres of a narrow passage. The body that stops ends its execution `blocked`
//! and the mission loop re-plans from where the robot stands.
//!
//! The prediction is the gait's noise-free motion at `speed_margin` times its speed, sampled every
//! 2.5 mm of walk or 5 degrees of turn, so that a step faster than the gait's (noise, a late pose) is
//! still covered. A Bittle has no slower gait to fall back on, so the monitor only stops.

use serde::{Deserialize, Serialize};

use semnav_core::collision::{footprint_hit, Hit};
use semnav_core::scene::{Pose2, Scene};

use super::{Command, GaitModel};

/// Between two checked poses along the prediction, at most this far walked, metres.
const SAMPLE_M: f64 = 0.0025;
/// Or this far turned, radians.
const SAMPLE_RAD: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// How far ahead the monitor looks.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CollisionMonitor {
    /// The time the command is predicted for, seconds (a control step, plus a pose's age on a robot).
    pub horizon_s: f64,
    /// The gait's speed is taken this many times over.
    pub speed_margin: f64,
}

impl CollisionMonitor {
    /// The speed margin the bodies use: the simulated speed noise is 10 % of the gait's, one sigma.
    pub const SPEED_MARGIN: f64 = 1.5;

    /// A monitor over `horizon_s` at [`Self::SPEED_MARGIN`].
    pub fn over(horizon_s: f64) -> Self {
        CollisionMonitor {
            horizon_s,
            speed_margin: Self::SPEED_MARGIN,
        }
    }

    /// What the footprint would touch if `command` were carried out from `pose` for the horizon, if
    /// anything.
    pub fn blocks(&self, scene: &Scene, gait: &GaitModel, pose: Pose2, command: Command) -> Option<Hit> {
        let walk_m = gait.walk_speed_mps * self.speed_margin * self.horizon_s;
        let turn_rad = gait.turn_rate_radps * self.speed_margin * self.horizon_s;
        let samples = match command {
            Command::WalkForward => (walk_m / SAMPLE_M).ceil(),
            Command::TurnLeft | Command::TurnRight => (turn_rad / SAMPLE_RAD).ceil(),
            Command::Stop => return None,
        }
        .clamp(1.0, 1000.0) as usize;
        (1..=samples).find_map(|k| {
            let t_s = self.horizon_s * k as f64 / samples as f64;
            footprint_hit(scene, gait.moved(pose, command, t_s, self.speed_margin, 0.0))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::geometry::Point2;
    use semnav_core::scenario::{parse, ParseOptions};

    /// A 2 cm wall across x = 0.5 and a 5 cm disc robot.
    fn scene() -> Scene {
        let text = "version: 1
arena: {size_m: [1.0, 1.0], resolution_m: 0.01}
robot: {pose: [0.1, 0.5, 0.0], footprint: {circle: {radius_m: 0.05}}}
obstacles:
  - {id: wall, rect: {center: [0.5, 0.5], size: [0.02, 0.4]}}
goals:
  - {id: G, position: [0.9, 0.5]}
";
        parse(text, "monitor.yaml", "monitor", &ParseOptions::default())
            .unwrap()
            .scene
    }

    #[test]
    fn a_walk_that_would_reach_the_wall_within_the_horizon_is_blocked_and_a_turn_is_not() {
        let gait = GaitModel::default();
        // 0.1 s at 1.5 x 0.07 m/s: 10.5 mm ahead. The wall's face is at x = 0.49, so the disc touches
        // it with its centre at 0.44.
        let monitor = CollisionMonitor {
            horizon_s: 0.1,
            speed_margin: 1.5,
        };
        let at = |x: f64| Pose2 {
            position: Point2::new(x, 0.5),
            heading_rad: 0.0,
        };
        let s = scene();
        assert_eq!(
            monitor.blocks(&s, &gait, at(0.432), Command::WalkForward),
            Some(Hit::Obstacle { id: "wall".into() })
        );
        assert_eq!(monitor.blocks(&s, &gait, at(0.428), Command::WalkForward), None);
        assert_eq!(monitor.blocks(&s, &gait, at(0.432), Command::TurnLeft), None);
        assert_eq!(monitor.blocks(&s, &gait, at(0.432), Command::Stop), None);
        // Facing away, nothing ahead.
        let away = Pose2 {
            heading_rad: std::f64::consts::PI,
            ..at(0.432)
        };
        assert_eq!(monitor.blocks(&s, &gait, away, Command::WalkForward), None);
    }
}
