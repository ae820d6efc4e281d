//! Interop with real, independent ROS2 peers installed from PyPI: rclpy on Fast DDS and Cyclone DDS
//! receive our `/map` with the right contents (a 1000 x 1000 map included, with its latency), rclpy
//! our `/keepout` layer of the scene and of a decision that gives an obstacle a keepout, and an
//! rclpy "robot" that publishes its pose and goals gets a `/plan` per stage that starts at its pose and
//! ends at its goals; the mission re-plans from wherever the peer says it is. The simulated robot node
//! walks a whole mission over the graph, and so does the Bittle driver node over a pty to a simulated
//! OpenCat device. Poses that stop coming stop the robot. The overhead camera's poses, read from
//! rendered frames, reach the mission node.
//!
//! DDS traffic must not leave the machine, so these run only where `scripts/ros-interop` sets them up: in
//! a network namespace with only loopback, with `SEMNAV_ROS_PEERS_PYTHON` naming the peers' Python.
//! Without it they skip (and fail with `SEMNAV_REQUIRE_ROS_PEERS=1`). Each test has its own domain id.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

mod record_peers;
use std::time::{Duration, Instant};

use serde_json::Value;
use sha2::{Digest, Sha256};

use semnav_bittle::testing::{SimDevice, SimDeviceConfig};
use semnav_bittle::{OpenCatLink, PoseSource};
use semnav_core::geometry::Point2;
use semnav_core::grid::{CellState, OccupancyGrid};
use semnav_core::planner::keepout_mask;
use semnav_core::raster::rasterize;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::{Goal, Scenario};
use semnav_mission::motion::GaitModel;
use semnav_mission::{
    kept_out_scene, run_mission, Body, Control, Event, EventSink, MissionRun, Mode, NoLog, StageEnd,
};
use semnav_reason::decision::Keepout;
use semnav_ros::bittle_driver::{run_bittle_driver, DriverParams};
use semnav_ros::sim_robot::{run_sim_robot, SimRobotParams};
use semnav_ros::{convert, BodyError, PosePublisher, RobotLink, RosBody, RosConfig, RosNode, RosSink};
use semnav_sim::{FollowParams, MotionNoise, SimBittle};

fn peers_python() -> Option<PathBuf> {
    record_peers::python_from(
        "SEMNAV_ROS_PEERS_PYTHON",
        "SEMNAV_REQUIRE_ROS_PEERS",
        "the ROS2 interop tests run in their own network namespace: scripts/ros-interop",
    )
}

fn peers_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/peers")
}

fn node(domain_id: u16) -> RosNode {
    RosNode::new(RosConfig {
        domain_id: Some(domain_id),
        pose_timeout_s: 5.0,
        ..RosConfig::default()
    })
    .unwrap()
}

/// Run a peer script in `domain_id`; its JSON lines, or a panic with its stderr.
fn peer(python: &Path, script: &str, domain_id: u16, args: &[&str]) -> std::process::Child {
    Command::new(python)
        .arg(peers_dir().join(script))
        .args(args)
        .env("ROS_DOMAIN_ID", domain_id.to_string())
        .env("FASTDDS_DEFAULT_PROFILES_FILE", peers_dir().join("fastdds.xml"))
        .env(
            "CYCLONEDDS_URI",
            format!("file://{}", peers_dir().join("cyclonedds.xml").display()),
        )
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn lines(child: std::process::Child) -> Vec<Value> {
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "peer failed ({}): {stderr}", out.status);
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("peer line {l:?}: {e}")))
        .collect()
}

fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../examples/{name}.yaml"));
    scenario::load(&path, &ParseOptions::default()).unwrap()
}

/// The mission node walks `scenario` in A* mode, following the robot by the poses `whose` publishes;
/// both stages must complete.
fn walk_through_the_graph(node: &RosNode, scenario: &Scenario, whose: &str) -> MissionRun {
    let mut body = RosBody::new(node, scenario.scene.robot.pose);
    assert!(
        body.wait_for_pose(Duration::from_secs(20)),
        "no pose from {whose}"
    );
    let mut log = NoLog;
    let mut sink = RosSink::new(node, &scenario.scene, &mut log);
    let run = tokio::runtime::Builder::new_current_thread()
        .build()
        .unwrap()
        .block_on(run_mission(scenario, Mode::Astar, &mut body, &mut sink))
        .unwrap();
    assert!(run.completed(2), "{run:?} {:?}", body.take_error());
    run
}

/// What a peer must report of `grid`.
fn check_map(report: &Value, grid: &OccupancyGrid) {
    let message = convert::map(grid, "map", ros2_client::builtin_interfaces::Time::ZERO);
    assert_eq!(report["frame_id"], "map");
    assert_eq!(report["width"], grid.width() as u64);
    assert_eq!(report["height"], grid.height() as u64);
    assert_eq!(
        report["resolution"].as_f64().unwrap() as f32,
        grid.resolution_m() as f32
    );
    assert_eq!(report["origin"][0].as_f64().unwrap(), grid.origin_m().x);
    assert_eq!(report["origin"][1].as_f64().unwrap(), grid.origin_m().y);
    let occupied = grid.cells().iter().filter(|&&c| c == CellState::Occupied).count();
    assert_eq!(report["occupied"], occupied as u64);
    let sha = format!("{:x}", Sha256::digest(&message.data));
    assert_eq!(report["data_sha256"], sha.as_str());
}

/// Publish `grid` on `/map` in `domain_id` and have the peer `script` describe what it received.
fn map_reaches(python: &Path, script: &str, domain_id: u16, grid: &OccupancyGrid) -> Value {
    let node = node(domain_id);
    node.publish_map(grid).unwrap();
    // Latched: the peer joins after the publish and still gets it.
    let report = lines(peer(python, script, domain_id, &["map", "--timeout", "30"]));
    assert_eq!(report.len(), 1, "{report:?}");
    check_map(&report[0], grid);
    report[0].clone()
}

#[test]
fn rclpy_receives_the_map() {
    let Some(python) = peers_python() else { return };
    let grid = rasterize(&example("two-stage").scene);
    map_reaches(&python, "rclpy_peer.py", 41, &grid);
}

#[test]
fn cyclone_dds_receives_the_map() {
    let Some(python) = peers_python() else { return };
    let grid = rasterize(&example("toxic-spill").scene);
    map_reaches(&python, "cyclone_peer.py", 42, &grid);
}

#[test]
fn a_million_cell_map_reaches_rclpy_and_its_latency_is_reported() {
    let Some(python) = peers_python() else { return };
    let mut grid = OccupancyGrid::new(1000, 1000, 0.05, Point2::new(-25.0, -25.0), CellState::Free);
    for k in (0..1_000_000).filter(|k| (k * 7919) % 13 == 0) {
        grid.set(k, CellState::Occupied);
    }
    grid.set(999_999, CellState::Unknown);
    let domain_id = 43;
    let node = node(domain_id);
    // The peer subscribes first, so the latency is the transfer's, not the peer's start-up.
    let child = peer(&python, "rclpy_peer.py", domain_id, &["map", "--timeout", "30"]);
    std::thread::sleep(Duration::from_secs(3));
    node.publish_map(&grid).unwrap();
    let report = lines(child);
    check_map(&report[0], &grid);
    let latency_ms = report[0]["latency_ms"].as_f64().unwrap();
    eprintln!("1000 x 1000 map to rclpy: {latency_ms:.1} ms from stamp to callback");
    assert!(latency_ms > 0.0, "{latency_ms}");
}

#[test]
fn rclpy_receives_the_keepout_layer_of_the_scene_and_then_of_a_decision() {
    let Some(python) = peers_python() else { return };
    let domain_id = 49;
    let mut scenario = example("toxic-spill");
    // The operator gives the spill 5 cm; then a decision gives the box 10 cells more.
    scenario.scene.obstacles[0].keepout_m = Some(0.05);
    let node = node(domain_id);
    let mut log = NoLog;
    let mut sink = RosSink::new(&node, &scenario.scene, &mut log);
    let receive = || {
        let report = lines(peer(
            &python,
            "rclpy_peer.py",
            domain_id,
            &["map", "--topic", "/keepout", "--settle", "1", "--timeout", "30"],
        ));
        assert_eq!(report.len(), 1, "{report:?}");
        report[0].clone()
    };
    sink.event(&Event::RunStart {
        scenario: &scenario.name,
        mode: "hybrid",
        decider: "test",
        stages: 1,
    })
    .unwrap();
    let scene_layer = keepout_mask(&scenario.scene);
    let first = receive();
    check_map(&first, &scene_layer);
    assert!(first["occupied"].as_u64().unwrap() > 0);
    let keepouts = [Keepout {
        obstacle: "box".into(),
        keepout_cells: 10,
        why: "test".into(),
    }];
    sink.event(&Event::Replan {
        stage: 1,
        goal: "B",
        from_buffer_cells: 0,
        buffer_cells: 0,
        keepouts: &keepouts,
        planned: true,
    })
    .unwrap();
    let decided = receive();
    eprintln!(
        "the late joiner heard {} value(s) of /keepout after the decision",
        decided["received"]
    );
    check_map(
        &decided,
        &keepout_mask(&kept_out_scene(&scenario.scene, &keepouts)),
    );
    assert!(decided["occupied"].as_u64() > first["occupied"].as_u64());
}

#[test]
fn a_peer_robots_pose_and_goals_drive_the_plans() {
    let Some(python) = peers_python() else { return };
    let domain_id = 44;
    let scenario = example("two-stage");
    // The peer's goals differ from the scenario's (ids kept, so the stages' instructions still apply).
    let goals: Vec<Goal> = scenario
        .scene
        .goals
        .iter()
        .map(|g| Goal {
            position: Point2::new(g.position.x - 0.03, g.position.y + 0.02),
            ..g.clone()
        })
        .collect();
    let start = Point2::new(
        scenario.scene.robot.pose.position.x + 0.02,
        scenario.scene.robot.pose.position.y,
    );
    let node = node(domain_id);
    node.publish_map(&rasterize(&scenario.scene)).unwrap();
    let goals_json = RosNode::goals_message(&goals);
    let (sx, sy) = (start.x.to_string(), start.y.to_string());
    let child = peer(
        &python,
        "rclpy_peer.py",
        domain_id,
        &[
            "robot",
            "--start",
            &sx,
            &sy,
            "0",
            "--goals",
            &goals_json,
            "--plans",
            "2",
            "--timeout",
            "90",
        ],
    );
    let mut body = RosBody::new(&node, scenario.scene.robot.pose);
    assert!(
        body.wait_for_pose(Duration::from_secs(30)),
        "no pose from the peer"
    );
    let until = Instant::now() + Duration::from_secs(10);
    while node.latest_goals().goals.is_none() && Instant::now() < until {
        std::thread::sleep(Duration::from_millis(20));
    }
    let mut log = NoLog;
    let mut sink = RosSink::new(&node, &scenario.scene, &mut log);
    let run = tokio::runtime::Builder::new_current_thread()
        .build()
        .unwrap()
        .block_on(run_mission(&scenario, Mode::Astar, &mut body, &mut sink))
        .unwrap();
    let plans = lines(child);
    assert_eq!(run.stages.len(), 2, "{run:?} {:?}", body.take_error());
    for (stage, plan) in run.stages.iter().zip(&plans) {
        assert!(
            matches!(stage.end, StageEnd::Reached { .. }),
            "{:?} {:?}",
            stage.end,
            body.take_error()
        );
        let goal = goals.iter().find(|g| Some(&g.id) == stage.goal.as_ref()).unwrap();
        let points: Vec<Point2> = plan["plan"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| Point2::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
            .collect();
        assert_eq!(points, stage.path_m, "the peer got the path that was executed");
        assert!(
            points.last().unwrap().distance(goal.position) < 1e-9,
            "ends at the peer's goal"
        );
    }
    // Stage 1 starts where the peer put the robot; stage 2 where the peer says stage 1 ended.
    assert!(run.stages[0].path_m[0].distance(start) < 1e-9);
    let first_end = *run.stages[0].path_m.last().unwrap();
    assert!(run.stages[1].path_m[0].distance(first_end) < 1e-9);
}

#[test]
fn the_simulated_robot_node_walks_the_mission_the_semnav_node_plans() {
    // Rust on both ends: no Python peer, but DDS all the same, so it runs where the others do.
    let Some(_python) = peers_python() else { return };
    let domain_id = 45;
    let scenario = example("two-stage");
    let node = node(domain_id);
    let config = RosConfig {
        domain_id: Some(domain_id),
        ..RosConfig::default()
    };
    let scene = scenario.scene.clone();
    // Detached: it stops by itself (run_for_s) after the test is done.
    let _robot = std::thread::spawn(move || {
        let link = RobotLink::publishing_pose(config, "sim_bittle").unwrap();
        let mut bittle = SimBittle::new(scene.robot.pose, GaitModel::default(), MotionNoise::default(), 1);
        let params = SimRobotParams {
            speedup: 20.0,
            run_for_s: Some(40.0),
            ..SimRobotParams::default()
        };
        run_sim_robot(&link, &scene, &mut bittle, &FollowParams::default(), &params).unwrap()
    });
    let run = walk_through_the_graph(&node, &scenario, "the simulated robot");
    // The track came over the pose topic: it ends at each stage's goal, within the tolerance.
    for stage in &run.stages {
        let execution = stage.execution.as_ref().unwrap();
        let goal = scenario.scene.goal(stage.goal.as_deref().unwrap()).unwrap();
        let last = execution.track.last().unwrap().position();
        assert!(
            last.distance(goal.position) <= scenario.planner.goal_tolerance_m,
            "{last:?}"
        );
        assert!(execution.track.len() > 10, "{} poses", execution.track.len());
    }
}

#[test]
fn the_bittle_driver_node_walks_the_mission_over_serial() {
    // The whole chain: semnav node -> /plan -> driver node -> OpenCat tokens over a pty -> simulated
    // Bittle -> its pose on /pose (standing in for the camera) -> semnav node.
    let Some(_python) = peers_python() else { return };
    let domain_id = 46;
    let scenario = example("two-stage");
    let node = node(domain_id);
    let config = RosConfig {
        domain_id: Some(domain_id),
        ..RosConfig::default()
    };
    // Three times the Bittle's speed, to keep the test short; the driver steers at 100 Hz to match.
    let gait = GaitModel {
        walk_speed_mps: 0.21,
        turn_rate_radps: 135f64.to_radians(),
    };
    let (device, port) = SimDevice::start(SimDeviceConfig {
        start: scenario.scene.robot.pose,
        gait,
        ..SimDeviceConfig::default()
    })
    .unwrap();
    let camera_config = config.clone();
    let device_poses = device.poses();
    let _camera = std::thread::spawn(move || {
        let camera = RobotLink::publishing_pose(camera_config, "camera").unwrap();
        let until = Instant::now() + Duration::from_secs(60);
        while Instant::now() < until {
            if let Some(p) = device_poses.latest() {
                camera.publish_pose(p.pose).unwrap();
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    });
    let _driver = std::thread::spawn(move || {
        let graph = RobotLink::hearing_pose(config, "bittle_driver").unwrap();
        let mut serial = OpenCatLink::new(Box::new(port), 1.0);
        let params = DriverParams {
            steer: FollowParams::default().steering(),
            period_s: 0.01,
            stale_after_s: 0.5,
            run_for_s: Some(60.0),
        };
        run_bittle_driver(&graph, &mut serial, &params, &mut |e| eprintln!("driver: {e:?}")).unwrap();
    });
    walk_through_the_graph(&node, &scenario, "the camera thread");
    let tokens = device.tokens();
    eprintln!("tokens: {tokens:?}");
    for token in ["kwkF", "kbalance"] {
        assert!(
            tokens.iter().any(|t| t == token),
            "{token} never sent: {tokens:?}"
        );
    }
    // Send on change: no token twice in a row.
    assert!(tokens.windows(2).all(|w| w[0] != w[1]), "{tokens:?}");
}

#[test]
fn poses_that_stop_coming_stop_the_robot() {
    let Some(_python) = peers_python() else { return };
    let domain_id = 47;
    let scenario = example("two-stage");
    let node = RosNode::new(RosConfig {
        domain_id: Some(domain_id),
        pose_timeout_s: 0.5,
        ..RosConfig::default()
    })
    .unwrap();
    let robot = RobotLink::publishing_pose(
        RosConfig {
            domain_id: Some(domain_id),
            ..RosConfig::default()
        },
        "falls_silent",
    )
    .unwrap();
    // The robot stands at its start and reports its pose for two seconds, then goes silent.
    let pose = scenario.scene.robot.pose;
    let (plans_tx, plans_rx) = std::sync::mpsc::channel();
    let _robot = std::thread::spawn(move || {
        let until = Instant::now() + Duration::from_secs(2);
        while Instant::now() < until {
            robot.publish_pose(pose).unwrap();
            std::thread::sleep(Duration::from_millis(20));
        }
        let until = Instant::now() + Duration::from_secs(10);
        while Instant::now() < until {
            if let Some(plan) = robot.take_plan() {
                plans_tx.send(plan).unwrap();
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    });
    let mut body = RosBody::new(&node, pose);
    assert!(body.wait_for_pose(Duration::from_secs(20)), "no pose");
    let goal = scenario.scene.goals[0].position;
    let started = Instant::now();
    let execution = body.execute(&scenario.scene, &[goal], 0.02, &mut |_| Control::Continue);
    assert!(execution.stopped && !execution.reached, "{execution:?}");
    assert!(matches!(body.take_error(), Some(BodyError::StalePose { .. })));
    assert!(
        started.elapsed() < Duration::from_secs(5),
        "{:?}",
        started.elapsed()
    );
    // The driver was told to stop: the latest plan it holds is empty.
    let mut last = None;
    while let Ok(plan) = plans_rx.recv_timeout(Duration::from_secs(3)) {
        last = Some(plan);
    }
    assert_eq!(last, Some(Vec::new()));
}

#[test]
fn the_cameras_poses_from_frames_reach_the_mission_node() {
    use semnav_core::scene::Pose2;
    use semnav_vision::camera::Intrinsics;
    use semnav_vision::frames::FileFrames;
    use semnav_vision::render::{render, RenderOptions};
    use semnav_vision::track::PoseStream;
    use semnav_vision::{Perceiver, VisionConfig};

    let Some(_python) = peers_python() else { return };
    let domain_id = 48;
    let scenario = example("two-stage");
    let mut vision = VisionConfig::for_arena(scenario.scene.arena.size_m);
    vision.intrinsics = Some(Intrinsics::centred(850.0, 1280, 720));
    // The robot seen at three places along its way.
    let truth: Vec<Pose2> = (0..3)
        .map(|k| Pose2 {
            position: Point2::new(0.2 + 0.15 * f64::from(k), 0.3 + 0.1 * f64::from(k)),
            heading_rad: 0.4 * f64::from(k),
        })
        .collect();
    let dir = tempfile::tempdir().unwrap();
    for (k, pose) in truth.iter().enumerate() {
        let mut scene = scenario.scene.clone();
        scene.robot.pose = *pose;
        let options = RenderOptions {
            seed: k as u64,
            ..RenderOptions::default()
        };
        render(&scene, &vision, &options)
            .image
            .save(dir.path().join(format!("frame-{k}.png")))
            .unwrap();
    }
    let mut stream = PoseStream::new(
        FileFrames::from_dir(dir.path()).unwrap(),
        Perceiver::new(vision).unwrap(),
    );
    let camera = PosePublisher::new(
        RosConfig {
            domain_id: Some(domain_id),
            ..RosConfig::default()
        },
        "overhead_camera",
    )
    .unwrap();
    let mission = node(domain_id);
    for (k, want) in truth.iter().enumerate() {
        let seen = stream.next_pose().unwrap().unwrap().pose.unwrap().pose;
        // Best effort: publish until the mission node has heard this frame's pose.
        let until = Instant::now() + Duration::from_secs(20);
        let heard = loop {
            camera.publish(seen).unwrap();
            std::thread::sleep(Duration::from_millis(50));
            match mission.latest_pose() {
                Some(h)
                    if h.pose.position.distance(seen.position) < 1e-9
                        && (h.pose.heading_rad - seen.heading_rad).abs() < 1e-9 =>
                {
                    break h.pose
                }
                _ if Instant::now() > until => panic!("frame {k}: the pose never arrived"),
                _ => {}
            }
        };
        let error_m = heard.position.distance(want.position);
        assert!(error_m < 0.002, "frame {k}: {error_m} m from the truth");
        assert!((heard.heading_rad - want.heading_rad).sin().abs() < 1f64.to_radians());
    }
    assert!(stream.next_pose().unwrap().is_none());
}
