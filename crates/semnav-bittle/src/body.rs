//! The real Bittle as a mission [`Body`]: it follows a path by the simulator's controller (through a
//! [`PathDriver`]), steering by the poses of a pluggable [`PoseSource`] and talking OpenCat over an
//! [`OpenCatLink`]. A pose-staleness watchdog stops the robot when poses stop coming for longer than
//! [`BittleConfig::pose_stale_after_s`]; the measured footprint is checked against the scene, and a
//! touch stops the robot too.
//!
//! Errors: [`Body::execute`] returns an [`Execution`] and has no error channel, so the typed error is
//! kept for the caller two ways. [`BittleBody::follow`] is the same run returning
//! `Result<Execution, BittleError>`; [`Body::execute`] wraps it, and on an error returns the execution so
//! far marked `stopped` (not reached), with [`BittleBody::stop_reason`] saying
//! [`StopReason::LinkFailed`] and the error kept until [`BittleBody::take_error`]. A lost link cannot
//! tell the robot to stop: the caller reconnects ([`BittleBody::reconnect`]), which sends the stop token
//! before anything else.
//!
//! Time is the wall clock: [`Body::time_s`] is the time since the body was made, and [`Body::wait`]
//! does nothing, since the reasoner's latency it is told about has already passed for a real robot.

use std::time::Instant;

use serialport::SerialPort;
use tracing::{info, warn};

use semnav_core::collision::{footprint_hit, Hit};
use semnav_core::geometry::Point2;
use semnav_core::metrics::length_m;
use semnav_core::scene::{Pose2, Scene};
use semnav_mission::motion::{track_point, CollisionMonitor, Command, GaitModel, SteerParams};
use semnav_mission::{Body, Control, Execution, TrackPoint};

use crate::driver::{DriveStep, PathDriver};
use crate::error::BittleError;
use crate::link::{duration, OpenCatLink};
use crate::pose::{PoseSource, StampedPose};

/// The watcher of an execution, as [`Body::execute`] takes it: it sees every pose sample and may stop
/// the robot.
pub type Watch<'a> = dyn FnMut(&TrackPoint) -> Control + 'a;

/// How the body drives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BittleConfig {
    /// The controller's tolerances (the last waypoint's reached tolerance is at most the goal tolerance).
    pub steer: SteerParams,
    /// The gait, for the time a path is given: at least three times its walk at this speed.
    pub gait: GaitModel,
    /// How often the control loop runs, seconds.
    pub control_period_s: f64,
    /// A pose older than this stops the robot, seconds.
    pub pose_stale_after_s: f64,
    /// A path is given at least this long, seconds.
    pub timeout_s: f64,
    /// Keep a track point every this many seconds of measurements.
    pub sample_every_s: f64,
    /// Check each command before it is sent with the collision monitor, over a control period plus
    /// the age of the pose it steers by, and stop short of a touch.
    pub monitor: bool,
}

impl Default for BittleConfig {
    fn default() -> Self {
        BittleConfig {
            steer: SteerParams::default(),
            gait: GaitModel::default(),
            control_period_s: 0.02,
            pose_stale_after_s: 0.5,
            timeout_s: 120.0,
            sample_every_s: 0.2,
            monitor: true,
        }
    }
}

/// Why the last execution was stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StopReason {
    /// The watcher asked.
    Watcher,
    /// The poses stopped coming: the latest was this old, seconds.
    PoseStale {
        /// Its age, seconds.
        age_s: f64,
    },
    /// The link failed ([`BittleBody::take_error`] has the error).
    LinkFailed,
}

/// How a run ended, short of an error.
enum End {
    Reached,
    Stopped(StopReason),
    Collision(Hit),
    /// The collision monitor stopped the robot short of this.
    Blocked(Hit),
    Timeout,
}

/// What a run has seen so far.
struct Run {
    started: Instant,
    track: Vec<TrackPoint>,
    last_sample_at: Option<Instant>,
    last_seen: Option<StampedPose>,
    distance_m: f64,
}

/// A Bittle on a serial link with poses from `S`.
pub struct BittleBody<S: PoseSource> {
    link: OpenCatLink,
    poses: S,
    config: BittleConfig,
    clock_start: Instant,
    last_pose: Pose2,
    error: Option<BittleError>,
    stop_reason: Option<StopReason>,
}

impl<S: PoseSource> std::fmt::Debug for BittleBody<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BittleBody")
            .field("link", &self.link)
            .field("config", &self.config)
            .field("last_pose", &self.last_pose)
            .field("error", &self.error)
            .field("stop_reason", &self.stop_reason)
            .finish()
    }
}

impl<S: PoseSource> BittleBody<S> {
    /// A body on `link` with poses from `poses`; until the first pose it reports the origin.
    pub fn new(link: OpenCatLink, poses: S, config: BittleConfig) -> Self {
        let last_pose = poses.latest().map_or(
            Pose2 {
                position: Point2::new(0.0, 0.0),
                heading_rad: 0.0,
            },
            |p| p.pose,
        );
        BittleBody {
            link,
            poses,
            config,
            clock_start: Instant::now(),
            last_pose,
            error: None,
            stop_reason: None,
        }
    }

    /// The link.
    pub fn link(&self) -> &OpenCatLink {
        &self.link
    }

    /// The link, to send other tokens or reopen it.
    pub fn link_mut(&mut self) -> &mut OpenCatLink {
        &mut self.link
    }

    /// The pose source.
    pub fn poses(&self) -> &S {
        &self.poses
    }

    /// How it drives.
    pub fn config(&self) -> &BittleConfig {
        &self.config
    }

    /// The error that ended the last [`Body::execute`], taken (the next call returns `None`).
    pub fn take_error(&mut self) -> Option<BittleError> {
        self.error.take()
    }

    /// Why the last execution was stopped, if it was.
    pub fn stop_reason(&self) -> Option<StopReason> {
        self.stop_reason
    }

    /// Use `port` from now on and tell the robot to stop before anything else.
    pub fn reconnect(&mut self, port: Box<dyn SerialPort>) -> Result<(), BittleError> {
        self.link.reconnect(port)
    }

    /// Follow `waypoints` (after the current position) as [`Body::execute`] does, returning the link's
    /// error instead of keeping it.
    pub fn follow(
        &mut self,
        scene: &Scene,
        waypoints: &[Point2],
        goal_tolerance_m: f64,
        watch: &mut Watch<'_>,
    ) -> Result<Execution, BittleError> {
        let (execution, result) = self.run(scene, waypoints, goal_tolerance_m, watch);
        result.map(|()| execution)
    }

    fn run(
        &mut self,
        scene: &Scene,
        waypoints: &[Point2],
        goal_tolerance_m: f64,
        watch: &mut Watch<'_>,
    ) -> (Execution, Result<(), BittleError>) {
        self.stop_reason = None;
        let mut run = Run {
            started: Instant::now(),
            track: Vec::new(),
            last_sample_at: None,
            last_seen: None,
            distance_m: 0.0,
        };
        let result = self.drive(scene, waypoints, goal_tolerance_m, watch, &mut run);
        if let Some(p) = self.poses.latest() {
            if run.see(p) {
                self.last_pose = p.pose;
            }
            let last = track_point(self.body_time_s(p.measured_at), p.pose);
            if run.track.last() != Some(&last) {
                watch(&last);
                run.track.push(last);
            }
        }
        let end = match result {
            Ok(end) => end,
            Err(e) => {
                warn!(port = %self.link.port_name(), error = %e, "path not followed");
                self.stop_reason = Some(StopReason::LinkFailed);
                let execution = run.execution(End::Stopped(StopReason::LinkFailed));
                return (execution, Err(e));
            }
        };
        if let End::Stopped(reason) = end {
            self.stop_reason = Some(reason);
        }
        (run.execution(end), Ok(()))
    }

    fn drive(
        &mut self,
        scene: &Scene,
        waypoints: &[Point2],
        goal_tolerance_m: f64,
        watch: &mut Watch<'_>,
        run: &mut Run,
    ) -> Result<End, BittleError> {
        let steer = SteerParams {
            reached_m: self.config.steer.reached_m.min(goal_tolerance_m),
            ..self.config.steer
        };
        let walk_s = path_length_m(self.last_pose.position, waypoints) / self.config.gait.walk_speed_mps;
        let timeout = duration(self.config.timeout_s.max(3.0 * walk_s));
        let period = duration(self.config.control_period_s);
        let sample_every = duration(self.config.sample_every_s);
        let mut driver = PathDriver::new(
            waypoints.to_vec(),
            steer,
            self.config.pose_stale_after_s,
            run.started,
        );
        let mut stop_asked = false;
        loop {
            let now = Instant::now();
            let latest = self.poses.latest();
            if let Some(p) = latest.filter(|p| run.see(*p)) {
                self.last_pose = p.pose;
                let sample = track_point(self.body_time_s(p.measured_at), p.pose);
                if let Some(hit) = footprint_hit(scene, p.pose) {
                    watch(&sample);
                    run.track.push(sample);
                    self.link.command(Command::Stop)?;
                    return Ok(End::Collision(hit));
                }
                if run
                    .last_sample_at
                    .is_none_or(|t| p.measured_at >= t + sample_every)
                {
                    run.last_sample_at = Some(p.measured_at);
                    stop_asked |= watch(&sample) == Control::Stop;
                    run.track.push(sample);
                }
            }
            let command = match driver.step(latest, now) {
                DriveStep::Reached => {
                    self.link.command(Command::Stop)?;
                    return Ok(End::Reached);
                }
                DriveStep::Stale { age_s } => {
                    warn!(port = %self.link.port_name(), age_s, "poses stopped coming: stopping the robot");
                    self.link.command(Command::Stop)?;
                    return Ok(End::Stopped(StopReason::PoseStale { age_s }));
                }
                DriveStep::Drive(command) => command,
            };
            if stop_asked {
                self.link.command(Command::Stop)?;
                return Ok(End::Stopped(StopReason::Watcher));
            }
            if now.duration_since(run.started) >= timeout {
                info!(port = %self.link.port_name(), "out of time: stopping the robot");
                self.link.command(Command::Stop)?;
                return Ok(End::Timeout);
            }
            if let Some(hit) = self.monitor_blocks(scene, latest, command, now) {
                warn!(port = %self.link.port_name(), %hit, "the next command would touch: stopping the robot");
                self.link.command(Command::Stop)?;
                return Ok(End::Blocked(hit));
            }
            self.link.command(command)?;
            self.link.poll()?;
            std::thread::sleep(period.saturating_sub(now.elapsed()));
        }
    }

    /// What `command` would touch, by the collision monitor, from the pose `latest` measured (over a
    /// control period plus that pose's age at `now`); `None` with the monitor off or no pose yet.
    fn monitor_blocks(
        &self,
        scene: &Scene,
        latest: Option<StampedPose>,
        command: Command,
        now: Instant,
    ) -> Option<Hit> {
        let p = latest.filter(|_| self.config.monitor)?;
        let age_s = now.saturating_duration_since(p.measured_at).as_secs_f64();
        CollisionMonitor::over(self.config.control_period_s + age_s).blocks(
            scene,
            &self.config.gait,
            p.pose,
            command,
        )
    }

    /// Body time of `at`, seconds.
    fn body_time_s(&self, at: Instant) -> f64 {
        at.saturating_duration_since(self.clock_start).as_secs_f64()
    }
}

impl Run {
    /// Take `p` in if it is a new measurement; `true` if it was.
    fn see(&mut self, p: StampedPose) -> bool {
        if self.last_seen.is_some_and(|q| q.measured_at == p.measured_at) {
            return false;
        }
        if let Some(q) = self.last_seen {
            self.distance_m += q.pose.position.distance(p.pose.position);
        }
        self.last_seen = Some(p);
        true
    }

    fn execution(self, end: End) -> Execution {
        Execution {
            reached: matches!(end, End::Reached),
            stopped: matches!(end, End::Stopped(_)),
            collision: match &end {
                End::Collision(hit) => Some(hit.clone()),
                _ => None,
            },
            blocked: match end {
                End::Blocked(hit) => Some(hit),
                _ => None,
            },
            track: self.track,
            distance_m: self.distance_m,
            time_s: self.started.elapsed().as_secs_f64(),
        }
    }
}

/// The length of the polyline from `start` through `waypoints`, metres.
fn path_length_m(start: Point2, waypoints: &[Point2]) -> f64 {
    waypoints.first().map_or(0.0, |first| start.distance(*first)) + length_m(waypoints)
}

impl<S: PoseSource> Body for BittleBody<S> {
    fn pose(&self) -> Pose2 {
        self.poses.latest().map_or(self.last_pose, |p| p.pose)
    }

    fn time_s(&self) -> f64 {
        self.clock_start.elapsed().as_secs_f64()
    }

    fn wait(&mut self, _seconds: f64) {}

    fn execute(
        &mut self,
        scene: &Scene,
        waypoints: &[Point2],
        goal_tolerance_m: f64,
        watch: &mut Watch<'_>,
    ) -> Execution {
        let (execution, result) = self.run(scene, waypoints, goal_tolerance_m, watch);
        self.error = result.err();
        execution
    }
}
