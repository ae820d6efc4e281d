//! The Bittle driver against the simulated OpenCat device over a pseudo-terminal: the tokens a known
//! path sends, send-on-change, the acknowledgement timeout, a port vanishing mid-path and the stop
//! first once it is back, and the pose-staleness watchdog.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::time::{Duration, Instant};

use semnav_bittle::testing::{DeviceClock, DevicePoses, SimDevice, SimDeviceConfig};
use semnav_bittle::{BittleBody, BittleConfig, BittleError, OpenCatLink, StopReason};
use semnav_core::collision::Hit;
use semnav_core::geometry::{Point2, Shape};
use semnav_core::scene::{Arena, Footprint, Obstacle, Pose2, Robot, Scene};
use semnav_mission::motion::{Command, GaitModel, SteerParams};
use semnav_mission::{Body, Control};

type TestResult = Result<(), Box<dyn std::error::Error>>;

const ACK_TIMEOUT_S: f64 = 1.0;
const STALE_AFTER_S: f64 = 0.25;
/// Half a step of the per-pose clock beyond 0.02 m: where a leg walked in 5 mm steps ends is exact.
const REACHED_M: f64 = 0.0225;

fn pose(x: f64, y: f64, heading_deg: f64) -> Pose2 {
    Pose2 {
        position: Point2::new(x, y),
        heading_rad: heading_deg.to_radians(),
    }
}

/// An empty 3 m x 1 m arena.
fn scene() -> Scene {
    Scene {
        arena: Arena {
            size_m: [3.0, 1.0],
            resolution_m: 0.01,
        },
        robot: Robot {
            pose: pose(0.1, 0.1, 0.0),
            footprint: Footprint::Circle { radius_m: 0.03 },
        },
        obstacles: Vec::new(),
        goals: Vec::new(),
    }
}

/// Faster than a real Bittle, so the tests are short.
fn gait() -> GaitModel {
    GaitModel {
        walk_speed_mps: 0.25,
        turn_rate_radps: 90f64.to_radians(),
    }
}

fn config() -> BittleConfig {
    BittleConfig {
        steer: SteerParams {
            reached_m: REACHED_M,
            heading_tolerance_rad: 1f64.to_radians(),
            lookahead_m: 0.05,
        },
        gait: gait(),
        control_period_s: 0.005,
        pose_stale_after_s: STALE_AFTER_S,
        timeout_s: 10.0,
        sample_every_s: 0.05,
        monitor: false,
    }
}

/// A device at `start` and a body on its pseudo-terminal with its poses.
fn setup(
    start: Pose2,
    clock: DeviceClock,
    vanish_after_tokens: Option<usize>,
) -> Result<(SimDevice, BittleBody<DevicePoses>), BittleError> {
    setup_with(start, clock, vanish_after_tokens, config())
}

/// The same with the body's `config`.
fn setup_with(
    start: Pose2,
    clock: DeviceClock,
    vanish_after_tokens: Option<usize>,
    config: BittleConfig,
) -> Result<(SimDevice, BittleBody<DevicePoses>), BittleError> {
    let (device, port) = SimDevice::start(SimDeviceConfig {
        start,
        gait: gait(),
        ack_delay_s: 0.002,
        clock,
        vanish_after_tokens,
    })?;
    let link = OpenCatLink::new(Box::new(port), ACK_TIMEOUT_S);
    let body = BittleBody::new(link, device.poses(), config);
    Ok((device, body))
}

/// 1.8 degrees and 5 mm a pose: a quarter turn is 50 poses exactly, so no re-aim is ever needed.
const PER_POSE: DeviceClock = DeviceClock::PerPose { dt_s: 0.02 };

/// Left a quarter turn, 0.2 m up, right a quarter turn, 0.2 m along.
fn left_walk_right_walk() -> Vec<Point2> {
    // The first leg ends where it is reached, 0.0225 m short of (0.1, 0.3) in 5 mm steps, at y = 0.28.
    vec![Point2::new(0.1, 0.3), Point2::new(0.3, 0.28)]
}

fn strs(tokens: &[String]) -> Vec<&str> {
    tokens.iter().map(String::as_str).collect()
}

#[test]
fn a_known_path_sends_left_walk_right_walk_stop() -> TestResult {
    let (device, mut body) = setup(pose(0.1, 0.1, 0.0), PER_POSE, None)?;
    let mut samples = 0;
    let execution = body.follow(&scene(), &left_walk_right_walk(), 0.05, &mut |_| {
        samples += 1;
        Control::Continue
    })?;
    assert_eq!(
        strs(&device.tokens()),
        ["kvtL", "kwkF", "kvtR", "kwkF", "kbalance"]
    );
    assert!(
        execution.reached && !execution.stopped && execution.collision.is_none(),
        "{execution:?}"
    );
    let end = device.pose();
    assert!(end.position.distance(Point2::new(0.28, 0.28)) < 1e-6, "{end:?}");
    assert_eq!(device.command(), Command::Stop);
    assert_eq!(body.link().last_command(), Some(Command::Stop));
    // Two 0.18 m walks.
    assert!(
        (execution.distance_m - 0.36).abs() < 1e-6,
        "{}",
        execution.distance_m
    );
    assert_eq!(samples, execution.track.len(), "the watcher saw every sample");
    assert!(execution.track.len() >= 3);
    Ok(())
}

#[test]
fn a_long_straight_walk_sends_the_walk_once() -> TestResult {
    // Real time, facing the line of waypoints: nothing but the walk is needed all along.
    let (device, mut body) = setup(pose(0.1, 0.5, 0.0), DeviceClock::RealTime, None)?;
    let waypoints: Vec<Point2> = (1..=4).map(|i| Point2::new(0.1 + 0.15 * i as f64, 0.5)).collect();
    let execution = body.follow(&scene(), &waypoints, 0.05, &mut |_| Control::Continue)?;
    assert_eq!(strs(&device.tokens()), ["kwkF", "kbalance"]);
    assert!(execution.reached, "{execution:?}");
    assert!(device.pose().position.distance(Point2::new(0.7, 0.5)) <= REACHED_M + 0.01);

    // The link alone: the same command again is not sent.
    let link = body.link_mut();
    assert!(link.command(Command::TurnLeft)?);
    assert!(!link.command(Command::TurnLeft)?);
    assert!(!link.command(Command::TurnLeft)?);
    assert!(link.command(Command::Stop)?);
    assert_eq!(strs(&device.tokens()), ["kwkF", "kbalance", "kvtL", "kbalance"]);
    Ok(())
}

#[test]
fn a_silent_device_is_an_acknowledgement_timeout() -> TestResult {
    let (device, mut body) = setup(pose(0.1, 0.1, 0.0), PER_POSE, None)?;
    let port = body.link().port_name().to_string();
    device.set_silent(true);
    let started = Instant::now();
    let execution = body.execute(&scene(), &left_walk_right_walk(), 0.05, &mut |_| {
        Control::Continue
    });
    let waited = started.elapsed();
    match body.take_error() {
        Some(BittleError::AckTimeout {
            port: p,
            token,
            ack,
            timeout_s,
        }) => {
            assert_eq!((p.as_str(), token.as_str(), ack), (port.as_str(), "kvtL", 'k'));
            assert_eq!(timeout_s, ACK_TIMEOUT_S);
        }
        other => panic!("expected an acknowledgement timeout, got {other:?}"),
    }
    assert!(body.take_error().is_none(), "taken");
    assert!(execution.stopped && !execution.reached, "{execution:?}");
    assert_eq!(body.stop_reason(), Some(StopReason::LinkFailed));
    // It waited the timeout for the first token, and gave up then (the bound only catches a hang).
    assert!(waited >= Duration::from_secs_f64(ACK_TIMEOUT_S), "{waited:?}");
    assert!(waited < Duration::from_secs(5), "{waited:?}");
    assert_eq!(strs(&device.tokens()), ["kvtL"]);

    // The device speaks again: the next command is preceded by a stop.
    device.set_silent(false);
    assert!(body.link_mut().command(Command::WalkForward)?);
    assert_eq!(strs(&device.tokens()), ["kvtL", "kbalance", "kwkF"]);
    Ok(())
}

#[test]
fn a_port_vanishing_mid_path_is_link_lost_and_the_new_link_stops_first() -> TestResult {
    // The device closes its end once it has acknowledged the turn and the walk.
    let (device, mut body) = setup(pose(0.1, 0.1, 0.0), PER_POSE, Some(2))?;
    let port = body.link().port_name().to_string();
    let lost = body.follow(&scene(), &left_walk_right_walk(), 0.05, &mut |_| {
        Control::Continue
    });
    match lost {
        Err(BittleError::LinkLost { port: p, .. }) => assert_eq!(p, port),
        other => panic!("expected the link lost, got {other:?}"),
    }
    assert!(!body.link().is_connected());
    assert_eq!(strs(&device.tokens()), ["kvtL", "kwkF"]);
    assert_eq!(device.command(), Command::WalkForward, "nobody could stop it");
    // Until it is back, every command is refused by name.
    match body.link_mut().command(Command::Stop) {
        Err(BittleError::NotConnected { port: p }) => assert_eq!(p, port),
        other => panic!("expected not connected, got {other:?}"),
    }

    let fresh = device.relink()?;
    body.reconnect(Box::new(fresh))?;
    assert_eq!(
        strs(&device.tokens()),
        ["kvtL", "kwkF", "kbalance"],
        "the stop goes first"
    );
    assert_eq!(device.command(), Command::Stop);

    // And the body drives on over the new link: it walks on up, turns right, walks, stops.
    let execution = body.follow(&scene(), &left_walk_right_walk(), 0.05, &mut |_| {
        Control::Continue
    })?;
    assert!(execution.reached, "{execution:?}");
    assert_eq!(strs(&device.tokens()[3..]), ["kwkF", "kvtR", "kwkF", "kbalance"]);
    Ok(())
}

#[test]
fn stale_poses_stop_the_robot_within_the_allowed_age() -> TestResult {
    let (device, mut body) = setup(pose(0.1, 0.5, 0.0), DeviceClock::RealTime, None)?;
    let poses = device.poses();
    let mut samples = 0;
    // A 2.5 m walk: about 10 s unless something stops it.
    let execution = body.execute(&scene(), &[Point2::new(2.6, 0.5)], 0.05, &mut |_| {
        samples += 1;
        if samples == 3 {
            // The camera loses the robot.
            poses.pause();
        }
        Control::Continue
    });
    assert!(body.take_error().is_none());
    assert!(execution.stopped && !execution.reached, "{execution:?}");
    let Some(StopReason::PoseStale { age_s }) = body.stop_reason() else {
        panic!("expected a stale-pose stop, got {:?}", body.stop_reason());
    };
    assert!(age_s > STALE_AFTER_S, "{age_s}");
    assert_eq!(strs(&device.tokens()), ["kwkF", "kbalance"]);
    assert_eq!(device.command(), Command::Stop);
    let last_pose = poses.last_delivered().ok_or("a pose was delivered")?;
    let stop = device.received()[1].at;
    let blind = stop.duration_since(last_pose.measured_at).as_secs_f64();
    // Not before the poses were too old, and soon after: the allowed age and a generous margin for a
    // loaded machine (the control period is 5 ms).
    assert!(blind > STALE_AFTER_S, "stopped {blind} s after the last pose");
    assert!(
        blind < STALE_AFTER_S + 0.5,
        "stopped {blind} s after the last pose"
    );
    assert_eq!(samples, execution.track.len());
    Ok(())
}

#[test]
fn a_port_is_opened_by_its_path_and_a_missing_one_is_named() -> TestResult {
    let (device, host_end) = SimDevice::start(SimDeviceConfig::default())?;
    let path = serialport::SerialPort::name(&host_end).ok_or("a pseudo-terminal has a path")?;
    let mut link = OpenCatLink::open(&path, ACK_TIMEOUT_S)?;
    assert_eq!(link.port_name(), path);
    assert!(link.command(Command::WalkForward)?);
    assert!(link.command(Command::Stop)?);
    assert_eq!(strs(&device.tokens()), ["kwkF", "kbalance"]);
    match OpenCatLink::open("/dev/semnav-no-such-port", ACK_TIMEOUT_S) {
        Err(e @ BittleError::Open { .. }) => {
            assert!(e.to_string().contains("/dev/semnav-no-such-port"), "{e}")
        }
        other => panic!("expected an open error, got {other:?}"),
    }
    Ok(())
}

#[test]
fn the_watcher_and_a_touch_stop_the_robot() -> TestResult {
    // The watcher asks to stop at its third sample.
    let (device, mut body) = setup(pose(0.1, 0.5, 0.0), PER_POSE, None)?;
    let mut samples = 0;
    let execution = body.follow(&scene(), &[Point2::new(2.0, 0.5)], 0.05, &mut |_| {
        samples += 1;
        if samples >= 3 {
            Control::Stop
        } else {
            Control::Continue
        }
    })?;
    assert!(execution.stopped && !execution.reached, "{execution:?}");
    assert_eq!(body.stop_reason(), Some(StopReason::Watcher));
    assert_eq!(strs(&device.tokens()), ["kwkF", "kbalance"]);
    assert!(device.pose().position.x < 1.0, "{:?}", device.pose());

    // A block across the way: without the collision monitor, the measured footprint touches it, and
    // the robot is stopped there.
    let mut blocked = scene();
    blocked.obstacles.push(Obstacle {
        id: "block".into(),
        shape: Shape::Rect {
            center: Point2::new(0.6, 0.5),
            size: [0.1, 0.4],
            angle_rad: 0.0,
        },
        label: None,
        keepout_m: None,
    });
    let (device, mut body) = setup(pose(0.1, 0.5, 0.0), PER_POSE, None)?;
    let execution = body.follow(&blocked, &[Point2::new(1.0, 0.5)], 0.05, &mut |_| {
        Control::Continue
    })?;
    assert_eq!(execution.collision, Some(Hit::Obstacle { id: "block".into() }));
    assert!(!execution.reached && !execution.stopped);
    assert_eq!(strs(&device.tokens()), ["kwkF", "kbalance"]);
    // The block's near edge is at x = 0.55; a 3 cm disc touches it at 0.52, seen within a 5 mm step.
    let x = device.pose().position.x;
    assert!((0.52..0.53).contains(&x), "stopped at x = {x}");

    // With the monitor (over a 20 ms control period, the device's step per pose), the robot is
    // stopped short of the block, untouched.
    let monitored = BittleConfig {
        monitor: true,
        control_period_s: 0.02,
        ..config()
    };
    let (device, mut body) = setup_with(pose(0.1, 0.5, 0.0), PER_POSE, None, monitored)?;
    let execution = body.follow(&blocked, &[Point2::new(1.0, 0.5)], 0.05, &mut |_| {
        Control::Continue
    })?;
    assert_eq!(execution.blocked, Some(Hit::Obstacle { id: "block".into() }));
    assert_eq!(execution.collision, None);
    assert!(!execution.reached && !execution.stopped);
    assert_eq!(strs(&device.tokens()), ["kwkF", "kbalance"]);
    let x = device.pose().position.x;
    assert!((0.50..0.52).contains(&x), "stopped at x = {x}");
    Ok(())
}
