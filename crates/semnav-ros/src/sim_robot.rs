//! A simulated Bittle as a ROS2 node: it publishes its pose and walks each `/plan` it receives with the
//! simulator's gait model and waypoint follower, in real time (or faster), so `semnav ros run` can be
//! tried, and tested, with no robot. A new plan (an empty one is a stop) interrupts the one being walked;
//! a collision leaves the robot where it touched.

use std::time::{Duration, Instant};

use semnav_core::scene::Scene;
use semnav_mission::Control;
use semnav_sim::{follow, FollowParams, SimBittle};

use crate::node::RosError;
use crate::robot::RobotLink;

/// How the simulated robot runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimRobotParams {
    /// Simulated seconds per real second (1: real time).
    pub speedup: f64,
    /// Pose publishing period while standing, seconds (while walking, every simulation step).
    pub idle_period_s: f64,
    /// Stop after this long, real seconds (`None`: run until killed).
    pub run_for_s: Option<f64>,
}

impl Default for SimRobotParams {
    fn default() -> Self {
        SimRobotParams {
            speedup: 1.0,
            idle_period_s: 0.05,
            run_for_s: None,
        }
    }
}

/// Run the simulated robot on `link` in `scene` until `params.run_for_s` has passed. Returns how many
/// plans it walked to their end.
pub fn run_sim_robot(
    link: &RobotLink,
    scene: &Scene,
    robot: &mut SimBittle,
    follow_params: &FollowParams,
    params: &SimRobotParams,
) -> Result<usize, RosError> {
    let started = Instant::now();
    let over = |now: Instant| {
        params
            .run_for_s
            .is_some_and(|s| (now - started).as_secs_f64() >= s)
    };
    // Publish every step while walking; sample every step too.
    let follow_params = FollowParams {
        sample_every_s: follow_params.dt_s,
        ..*follow_params
    };
    let step = Duration::from_secs_f64(follow_params.dt_s / params.speedup);
    let mut pending: Option<Vec<semnav_core::geometry::Point2>> = None;
    let mut walked = 0;
    loop {
        let now = Instant::now();
        if over(now) {
            return Ok(walked);
        }
        link.publish_pose(robot.pose())?;
        if let Some(plan) = pending.take().or_else(|| link.take_plan()) {
            if plan.is_empty() {
                continue;
            }
            let mut failed: Option<RosError> = None;
            let result = follow(robot, scene, &plan, &follow_params, &mut |at| {
                let pose = semnav_core::scene::Pose2 {
                    position: at.position(),
                    heading_rad: at.heading_rad,
                };
                if let Err(e) = link.publish_pose(pose) {
                    failed = Some(e);
                    return Control::Stop;
                }
                std::thread::sleep(step);
                if let Some(next) = link.take_plan() {
                    pending = Some(next);
                    return Control::Stop;
                }
                if over(Instant::now()) {
                    Control::Stop
                } else {
                    Control::Continue
                }
            });
            if let Some(e) = failed {
                return Err(e);
            }
            if result.outcome == semnav_sim::FollowOutcome::Reached {
                walked += 1;
            }
            link.publish_pose(robot.pose())?;
        }
        std::thread::sleep(Duration::from_secs_f64(params.idle_period_s));
    }
}
