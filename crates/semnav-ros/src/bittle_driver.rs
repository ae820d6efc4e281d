//! The Bittle driver node: the robot end of the paper's laptop/robot split. It hears `/plan` and the
//! robot's pose (from the overhead camera's perception) and turns them into OpenCat commands over
//! serial with the Bittle crate's [`PathDriver`] (the simulator's steering, guarded by a pose-staleness
//! watchdog). An empty plan, a reached path or stale poses stop the robot. A failed link is reported
//! and reopened at most once a second; reopening tells the robot to stop first.

use std::time::{Duration, Instant};

use semnav_bittle::{BittleError, DriveStep, OpenCatLink, PathDriver, StampedPose};
use semnav_mission::motion::{Command, SteerParams};

use crate::node::RosError;
use crate::robot::RobotLink;

/// How the driver runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriverParams {
    /// Steering (the simulator's defaults).
    pub steer: SteerParams,
    /// Control period, seconds.
    pub period_s: f64,
    /// Poses older than this stop the robot, seconds.
    pub stale_after_s: f64,
    /// Stop after this long, real seconds (`None`: run until killed).
    pub run_for_s: Option<f64>,
}

/// Something the driver wants its operator to know; it goes on driving.
#[derive(Debug)]
pub enum DriverEvent {
    /// A new plan of this many points.
    Plan(usize),
    /// The plan's end is reached; the robot stands.
    Reached,
    /// Poses stopped arriving; the robot was told to stop.
    Stale {
        /// The last pose's age, seconds.
        age_s: f64,
    },
    /// The serial link failed; it will be reopened.
    LinkFailed(BittleError),
    /// The link is back; the robot was told to stop first.
    Reopened,
}

/// Drive the Bittle on `serial` by the plans and poses `graph` hears, until `params.run_for_s`.
pub fn run_bittle_driver(
    graph: &RobotLink,
    serial: &mut OpenCatLink,
    params: &DriverParams,
    report: &mut dyn FnMut(DriverEvent),
) -> Result<(), RosError> {
    let started = Instant::now();
    let period = Duration::from_secs_f64(params.period_s);
    let mut driver: Option<PathDriver> = None;
    let mut latest: Option<StampedPose> = None;
    let mut stale_reported = false;
    let mut retry_at: Option<Instant> = None;
    while params
        .run_for_s
        .is_none_or(|s| started.elapsed().as_secs_f64() < s)
    {
        let now = Instant::now();
        if let Some(pose) = graph.take_pose() {
            latest = Some(StampedPose {
                pose,
                measured_at: now,
            });
        }
        if let Some(plan) = graph.take_plan() {
            report(DriverEvent::Plan(plan.len()));
            driver =
                (!plan.is_empty()).then(|| PathDriver::new(plan, params.steer, params.stale_after_s, now));
            stale_reported = false;
        }
        if let Some(at) = retry_at {
            if now >= at {
                match serial.reopen() {
                    Ok(()) => {
                        retry_at = None;
                        report(DriverEvent::Reopened);
                    }
                    Err(e) => {
                        retry_at = Some(now + Duration::from_secs(1));
                        report(DriverEvent::LinkFailed(e));
                    }
                }
            }
            std::thread::sleep(period);
            continue;
        }
        let command = match driver.as_mut().map(|d| d.step(latest, now)) {
            None => Command::Stop,
            Some(DriveStep::Drive(command)) => command,
            Some(DriveStep::Reached) => {
                driver = None;
                report(DriverEvent::Reached);
                Command::Stop
            }
            Some(DriveStep::Stale { age_s }) => {
                if !stale_reported {
                    stale_reported = true;
                    report(DriverEvent::Stale { age_s });
                }
                Command::Stop
            }
        };
        if let Err(e) = serial.command(command) {
            report(DriverEvent::LinkFailed(e));
            retry_at = Some(now + Duration::from_secs(1));
        }
        std::thread::sleep(period);
    }
    serial.command(Command::Stop).map(|_| ()).or_else(|e| {
        report(DriverEvent::LinkFailed(e));
        Ok(())
    })
}
