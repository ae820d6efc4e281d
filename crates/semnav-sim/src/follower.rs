//! The waypoint follower: drives the simulated robot in fixed steps with the [`PathController`] (turn in
//! place toward the next waypoint, walk, re-aim when the heading error grows, take the next waypoint when
//! within reach). Before each step the collision monitor checks where the command would take the
//! footprint ([`CollisionMonitor`], on by default), and stops the robot short of a touch; after each
//! step the footprint is checked against the scene's real shapes, and a collision ends the run.

use serde::{Deserialize, Serialize};

use semnav_core::collision::{footprint_hit, Hit};
use semnav_core::geometry::Point2;
use semnav_core::scene::Scene;

use semnav_mission::motion::{track_point, CollisionMonitor, Command, PathController, Steer, SteerParams};
use semnav_mission::{Control, TrackPoint};

use crate::bittle::SimBittle;

/// How the follower drives.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FollowParams {
    /// A waypoint counts as reached this close, metres (the last one uses the scene's goal tolerance
    /// if the caller passes it here).
    pub reached_m: f64,
    /// Heading error allowed before walking, radians.
    pub heading_tolerance_rad: f64,
    /// Simulation step, seconds.
    pub dt_s: f64,
    /// Give up after this much simulated time, seconds.
    pub timeout_s: f64,
    /// Record a track point every this many seconds.
    pub sample_every_s: f64,
    /// The robot aims at the point this far ahead of its projection on the current leg, metres, so that
    /// drift across a long leg is corrected, not just the bearing to its end.
    pub lookahead_m: f64,
    /// Check each step before it is taken with the collision monitor (over one step, at
    /// [`CollisionMonitor::SPEED_MARGIN`] times the gait's speed) and stop short of a touch.
    #[serde(default = "monitor_on")]
    pub monitor: bool,
}

fn monitor_on() -> bool {
    true
}

impl Default for FollowParams {
    /// The controller's default steering, a 20 ms step, 2 minutes, a track point every 0.2 s.
    fn default() -> Self {
        let steer = SteerParams::default();
        FollowParams {
            reached_m: steer.reached_m,
            heading_tolerance_rad: steer.heading_tolerance_rad,
            dt_s: 0.02,
            timeout_s: 120.0,
            sample_every_s: 0.2,
            lookahead_m: steer.lookahead_m,
            monitor: monitor_on(),
        }
    }
}

impl FollowParams {
    /// The controller's part of these parameters.
    pub fn steering(&self) -> SteerParams {
        SteerParams {
            reached_m: self.reached_m,
            heading_tolerance_rad: self.heading_tolerance_rad,
            lookahead_m: self.lookahead_m,
        }
    }
}

/// How a follow ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "outcome", rename_all = "snake_case")]
pub enum FollowOutcome {
    /// The last waypoint was reached.
    Reached,
    /// The footprint touched something.
    Collision {
        /// What.
        hit: Hit,
        /// Where the robot was.
        at: TrackPoint,
    },
    /// The collision monitor stopped the robot: its next command would have touched something.
    Blocked {
        /// What.
        hit: Hit,
        /// Where the robot stopped.
        at: TrackPoint,
    },
    /// Out of time.
    Timeout,
    /// The watcher asked to stop.
    Stopped,
}

/// What a follow did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FollowResult {
    /// How it ended.
    pub outcome: FollowOutcome,
    /// Poses sampled along the way, the first and last included.
    pub track: Vec<TrackPoint>,
    /// Distance walked, metres.
    pub distance_m: f64,
    /// Simulated time taken, seconds.
    pub time_s: f64,
    /// The commands sent, each only when it changed (what a real Bittle would receive).
    pub commands: Vec<Command>,
}

/// Drive `robot` through `waypoints` in `scene`, showing `watch` every pose sample as it is taken (the
/// first included) and stopping when it returns [`Control::Stop`].
pub fn follow(
    robot: &mut SimBittle,
    scene: &Scene,
    waypoints: &[Point2],
    params: &FollowParams,
    watch: &mut dyn FnMut(&TrackPoint) -> Control,
) -> FollowResult {
    let started = robot.time_s();
    let first = track_point(started, robot.pose());
    let mut stop = watch(&first) == Control::Stop;
    let mut track = vec![first];
    let mut commands: Vec<Command> = Vec::new();
    let mut distance_m = 0.0;
    // Sample by step count, not by comparing clock values, so the track does not depend on the time
    // the follow starts at.
    let sample_steps = ((params.sample_every_s / params.dt_s).round() as usize).max(1);
    let mut steps = 0usize;
    let mut controller = PathController::new(robot.pose().position, waypoints.to_vec(), params.steering());
    let monitor = params.monitor.then(|| CollisionMonitor::over(params.dt_s));
    let outcome = loop {
        let pose = robot.pose();
        let Steer::Drive(command) = controller.steer(pose) else {
            break FollowOutcome::Reached;
        };
        if stop {
            break FollowOutcome::Stopped;
        }
        if steps as f64 * params.dt_s >= params.timeout_s {
            break FollowOutcome::Timeout;
        }
        if let Some(hit) = monitor.and_then(|m| m.blocks(scene, &robot.gait(), pose, command)) {
            break FollowOutcome::Blocked {
                hit,
                at: track_point(robot.time_s(), pose),
            };
        }
        if commands.last() != Some(&command) {
            commands.push(command);
        }
        let before = pose.position;
        let after = robot.step(command, params.dt_s);
        distance_m += before.distance(after.position);
        if let Some(hit) = footprint_hit(scene, after) {
            let at = track_point(robot.time_s(), after);
            watch(&at);
            track.push(at);
            break FollowOutcome::Collision { hit, at };
        }
        steps += 1;
        if steps % sample_steps == 0 {
            let sample = track_point(robot.time_s(), after);
            stop = watch(&sample) == Control::Stop;
            track.push(sample);
        }
    };
    if !matches!(outcome, FollowOutcome::Collision { .. }) {
        let last = track_point(robot.time_s(), robot.pose());
        if track.last() != Some(&last) {
            watch(&last);
            track.push(last);
        }
        commands.push(Command::Stop);
    }
    FollowResult {
        outcome,
        track,
        distance_m,
        time_s: robot.time_s() - started,
        commands,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bittle::MotionNoise;
    use semnav_core::candidates::plan_from_start;
    use semnav_core::planner::Planner;
    use semnav_core::scenario::{self, ParseOptions};
    use semnav_mission::motion::GaitModel;

    fn example(name: &str) -> semnav_core::scene::Scenario {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples")
            .join(name);
        scenario::load(&path, &ParseOptions::default()).unwrap()
    }

    /// The noiseless simulated Bittle at `s`'s start pose after following `waypoints` with `params`
    /// (never asked to stop), and what the following did.
    fn follow_from_the_start(
        s: &semnav_core::scene::Scenario,
        waypoints: &[Point2],
        params: &FollowParams,
    ) -> (SimBittle, FollowResult) {
        let mut robot = SimBittle::new(
            s.scene.robot.pose,
            GaitModel::default(),
            MotionNoise::default(),
            0,
        );
        let result = follow(&mut robot, &s.scene, waypoints, params, &mut |_| {
            Control::Continue
        });
        (robot, result)
    }

    #[test]
    fn follows_a_planned_path_to_the_goal_in_paper_time() {
        let s = example("course-1.yaml");
        let mut planner = Planner::new(&s.scene);
        let set = plan_from_start(&mut planner, &s);
        let path = &set.candidates[0].waypoints_m;
        let (robot, result) = follow_from_the_start(&s, &path[1..], &FollowParams::default());
        assert_eq!(result.outcome, FollowOutcome::Reached, "{result:?}");
        let goal = s.scene.goals[0].position;
        assert!(robot.pose().position.distance(goal) <= s.planner.goal_tolerance_m);
        // The paper's A* runs of a ~1 m course took 16-18 s.
        assert!((10.0..25.0).contains(&result.time_s), "{} s", result.time_s);
        assert!(
            result.commands.windows(2).all(|w| w[0] != w[1]),
            "commands only on change"
        );
        assert_eq!(result.commands.last(), Some(&Command::Stop));
    }

    #[test]
    fn deterministic_without_noise_reproducible_with_a_seed() {
        let s = example("course-2.yaml");
        let mut planner = Planner::new(&s.scene);
        let set = plan_from_start(&mut planner, &s);
        let path = set.candidates[0].waypoints_m[1..].to_vec();
        let run = |noise, seed| {
            let mut robot = SimBittle::new(s.scene.robot.pose, GaitModel::default(), noise, seed);
            follow(&mut robot, &s.scene, &path, &FollowParams::default(), &mut |_| {
                Control::Continue
            })
        };
        assert_eq!(
            run(MotionNoise::default(), 1),
            run(MotionNoise::default(), 2),
            "no noise: the seed is irrelevant"
        );
        assert_eq!(run(MotionNoise::typical(), 3), run(MotionNoise::typical(), 3));
        assert_ne!(
            run(MotionNoise::typical(), 3).track,
            run(MotionNoise::typical(), 4).track
        );
    }

    /// Straight through the block in the middle of course 1, with the monitor on or off.
    fn into_the_block(monitor: bool) -> FollowResult {
        let params = FollowParams {
            monitor,
            ..FollowParams::default()
        };
        let (_, result) = follow_from_the_start(&example("course-1.yaml"), &[Point2::new(0.9, 0.5)], &params);
        result
    }

    #[test]
    fn driving_into_an_obstacle_without_the_monitor_is_a_collision() {
        match into_the_block(false).outcome {
            FollowOutcome::Collision { hit, at } => {
                assert_eq!(hit, Hit::Obstacle { id: "block".into() });
                // The block's left edge is at x = 0.40; a 6 cm disc touches it when its centre is at 0.34.
                assert!((at.x_m - 0.34).abs() < 0.01, "{at:?}");
            }
            other => panic!("expected a collision, got {other:?}"),
        }
    }

    #[test]
    fn the_monitor_stops_the_robot_one_step_short_of_the_obstacle() {
        let result = into_the_block(true);
        match result.outcome {
            FollowOutcome::Blocked { hit, at } => {
                assert_eq!(hit, Hit::Obstacle { id: "block".into() });
                // One step (1.4 mm at the gait's speed) before the touch, and untouched.
                assert!((0.335..0.34).contains(&at.x_m), "{at:?}");
                let s = example("course-1.yaml");
                let pose = semnav_core::scene::Pose2 {
                    position: at.position(),
                    heading_rad: at.heading_rad,
                };
                assert_eq!(footprint_hit(&s.scene, pose), None);
            }
            other => panic!("expected the monitor to stop it, got {other:?}"),
        }
        assert_eq!(result.commands.last(), Some(&Command::Stop));
    }

    #[test]
    fn unreachable_waypoint_times_out() {
        let params = FollowParams {
            timeout_s: 2.0,
            ..FollowParams::default()
        };
        let (_, result) = follow_from_the_start(&example("course-1.yaml"), &[Point2::new(0.3, 0.5)], &params);
        assert_eq!(
            result.outcome,
            FollowOutcome::Timeout,
            "0.2 m at 0.07 m/s takes ~3 s"
        );
    }
}
