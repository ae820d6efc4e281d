//! `semnav ros`: semnav as ROS2 (Humble) nodes with no ROS installation. `ros run` runs a mission as the
//! semnav node (map, candidates, plan and decisions out; pose and goals in) and `ros sim` is a simulated
//! Bittle that walks the plans and publishes its pose, so the laptop/robot split of the paper can be tried
//! on one machine; `ros bittle` drives a real Bittle over serial by the plans and the camera's poses,
//! which `ros camera` publishes from overhead frames. Parameters: the `ros:` section of the config file
//! (`--ros-config`, else `semnav.yaml` here if it exists) and `ROS_DOMAIN_ID`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use clap::{Args, Subcommand};
use semnav_bittle::OpenCatLink;
use semnav_core::raster::rasterize;
use semnav_core::scenario::{self, ParseOptions};
use semnav_mission::motion::GaitModel;
use semnav_mission::NoLog;
use semnav_ros::bittle_driver::{run_bittle_driver, DriverEvent, DriverParams};
use semnav_ros::camera::{run_camera_node, CameraEvent};
use semnav_ros::sim_robot::{run_sim_robot, SimRobotParams};
use semnav_ros::{PosePublisher, RobotLink, RosBody, RosConfig, RosNode, RosSink};
use semnav_sim::{FollowParams, MotionNoise, SimBittle};
use semnav_vision::frames::{FileFrames, FrameSource, Prepended};
use semnav_vision::track::PoseStream;

use crate::run::{self, MissionArgs};
use crate::vision::VisionSetupArgs;
use crate::BadInput;

/// The config file used when `--config` is not given, if it exists.
const DEFAULT_CONFIG: &str = "semnav.yaml";
/// Frames per second published from image files when `--fps` is not given.
const FILE_FPS: f64 = 10.0;
/// The size asked of a V4L2 camera, pixels.
#[cfg(feature = "camera")]
const CAMERA_PX: (u32, u32) = (1280, 720);

/// `semnav ros` subcommands.
#[derive(Subcommand)]
pub enum RosCommand {
    /// Run a mission as a ROS2 node: publishes /map, the candidates (/candidates/c<k>), /plan and each
    /// decision (/decision, JSON); follows the robot on /pose; goals on /goals replace the scenario's.
    Run(Box<RosRunArgs>),
    /// A simulated Bittle as a ROS2 node: walks each /plan it receives and publishes /pose.
    Sim(SimArgs),
    /// The Bittle driver node: hears /plan and /pose, sends OpenCat commands over serial (the robot end
    /// of the laptop/robot split: only commands cross to the robot).
    Bittle(BittleArgs),
    /// The overhead camera node: finds the robot's tag in each frame (image files, or a V4L2 camera)
    /// and publishes its pose on /pose; a frame without it publishes nothing.
    Camera(Box<CameraArgs>),
}

/// Where the ROS parameters come from.
#[derive(Args)]
pub struct ConfigArgs {
    /// The config file (YAML) whose `ros:` section has the ROS parameters. Default: ./semnav.yaml if it
    /// exists.
    #[arg(long, value_name = "FILE")]
    ros_config: Option<PathBuf>,
}

impl ConfigArgs {
    fn load(&self) -> anyhow::Result<RosConfig> {
        let path = match &self.ros_config {
            Some(path) => path.clone(),
            None if Path::new(DEFAULT_CONFIG).exists() => PathBuf::from(DEFAULT_CONFIG),
            None => return Ok(RosConfig::default()),
        };
        Ok(RosConfig::load(&path).map_err(|e| BadInput(e.into()))?)
    }
}

/// Arguments of `semnav ros run`.
#[derive(Args)]
pub struct RosRunArgs {
    #[command(flatten)]
    mission: MissionArgs,
    #[command(flatten)]
    config: ConfigArgs,
}

/// Arguments of `semnav ros sim`.
#[derive(Args)]
pub struct SimArgs {
    /// The scenario whose robot (start pose, footprint) and obstacles are simulated.
    scenario: PathBuf,
    #[command(flatten)]
    config: ConfigArgs,
    /// Simulated seconds per real second.
    #[arg(long, default_value_t = 1.0)]
    speedup: f64,
    /// Simulate motion noise, seeded by --seed.
    #[arg(long)]
    noise: bool,
    /// Seed of the motion noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Stop after this many seconds (default: run until killed).
    #[arg(long, value_name = "SECONDS")]
    run_for_s: Option<f64>,
}

/// Arguments of `semnav ros bittle`.
#[derive(Args)]
pub struct BittleArgs {
    /// The serial port of the Bittle's board (115200 8N1).
    #[arg(long, value_name = "PATH")]
    port: String,
    #[command(flatten)]
    config: ConfigArgs,
    /// How long to wait for the firmware's acknowledgement of a command, seconds.
    #[arg(long, default_value_t = 1.0)]
    ack_timeout_s: f64,
    /// Stop the robot when the latest pose is older than this, seconds.
    #[arg(long, default_value_t = 0.5)]
    stale_after_s: f64,
    /// Stop after this many seconds (default: run until killed).
    #[arg(long, value_name = "SECONDS")]
    run_for_s: Option<f64>,
}

/// Arguments of `semnav ros camera`.
#[derive(Args)]
pub struct CameraArgs {
    /// A directory of frames (PNG or JPEG), read in name order.
    #[arg(
        long,
        value_name = "DIR",
        required_unless_present = "device",
        conflicts_with = "device"
    )]
    frames: Option<PathBuf>,
    /// A V4L2 camera such as /dev/video0, asked for 1280 x 720 (needs semnav built with the feature
    /// `camera`).
    #[arg(long, value_name = "PATH")]
    device: Option<PathBuf>,
    /// Frames per second to publish at (default: 10 for files; a camera at its own rate).
    #[arg(long)]
    fps: Option<f64>,
    /// The arena's size, metres, when no --config gives the set-up.
    #[arg(long, num_args = 2, value_names = ["X_M", "Y_M"], default_values_t = [1.0, 1.0], allow_negative_numbers = true)]
    arena_m: Vec<f64>,
    #[command(flatten)]
    setup: VisionSetupArgs,
    #[command(flatten)]
    config: ConfigArgs,
}

/// Run a `semnav ros` subcommand.
pub fn run(command: &RosCommand) -> anyhow::Result<ExitCode> {
    match command {
        RosCommand::Run(args) => run_mission_node(args),
        RosCommand::Sim(args) => run_sim(args),
        RosCommand::Bittle(args) => run_bittle(args),
        RosCommand::Camera(args) => run_camera(args),
    }
}

fn run_mission_node(args: &RosRunArgs) -> anyhow::Result<ExitCode> {
    let config = args.config.load()?;
    let s = run::load(&args.mission)?;
    let node = RosNode::new(config.clone())?;
    node.publish_map(&rasterize(&s.scene))?;
    let mut body = RosBody::new(&node, s.scene.robot.pose);
    eprintln!(
        "waiting up to {} s for the robot's pose on {}",
        config.first_pose_wait_s, config.topics.pose
    );
    if !body.wait_for_pose(Duration::from_secs_f64(config.first_pose_wait_s)) {
        anyhow::bail!(
            "no pose on {} within {} s: start the robot's driver, a localisation node, or `semnav ros sim {}`",
            config.topics.pose,
            config.first_pose_wait_s,
            args.mission.scenario().display()
        );
    }
    let mut log = NoLog;
    let mut sink = RosSink::new(&node, &s.scene, &mut log);
    let on = format!("the ROS2 graph (pose from {})", config.topics.pose);
    let code = run::run_on(&args.mission, &s, &mut body, Some(&mut sink), &on, &config)?;
    if let Some(e) = body.take_error() {
        eprintln!("note: {e}");
    }
    Ok(code)
}

fn run_sim(args: &SimArgs) -> anyhow::Result<ExitCode> {
    if !(args.speedup.is_finite() && args.speedup > 0.0) {
        return Err(BadInput(anyhow::anyhow!(
            "--speedup must be a positive number, not {}",
            args.speedup
        ))
        .into());
    }
    let config = args.config.load()?;
    let s = scenario::load(&args.scenario, &ParseOptions::default()).map_err(|e| BadInput(e.into()))?;
    let link = RobotLink::publishing_pose(config.clone(), "sim_bittle")?;
    let noise = if args.noise {
        MotionNoise::typical()
    } else {
        MotionNoise::default()
    };
    let mut robot = SimBittle::new(s.scene.robot.pose, GaitModel::default(), noise, args.seed);
    eprintln!(
        "simulated Bittle of {}: walking {} and publishing {}",
        s.name, config.topics.plan, config.topics.pose
    );
    let params = SimRobotParams {
        speedup: args.speedup,
        run_for_s: args.run_for_s,
        ..SimRobotParams::default()
    };
    let walked = run_sim_robot(&link, &s.scene, &mut robot, &FollowParams::default(), &params)?;
    println!("walked {walked} plan(s) to their end");
    Ok(ExitCode::SUCCESS)
}

fn run_bittle(args: &BittleArgs) -> anyhow::Result<ExitCode> {
    for (flag, seconds) in [
        ("--ack-timeout-s", args.ack_timeout_s),
        ("--stale-after-s", args.stale_after_s),
    ] {
        if !(seconds.is_finite() && seconds > 0.0) {
            return Err(BadInput(anyhow::anyhow!("{flag} must be a positive number, not {seconds}")).into());
        }
    }
    let config = args.config.load()?;
    let mut serial = OpenCatLink::open(&args.port, args.ack_timeout_s)?;
    let graph = RobotLink::hearing_pose(config.clone(), "bittle_driver")?;
    eprintln!(
        "Bittle on {}: following {} by the poses on {}",
        args.port, config.topics.plan, config.topics.pose
    );
    let params = DriverParams {
        steer: FollowParams::default().steering(),
        period_s: 0.02,
        stale_after_s: args.stale_after_s,
        run_for_s: args.run_for_s,
    };
    run_bittle_driver(&graph, &mut serial, &params, &mut |event| match event {
        DriverEvent::LinkFailed(e) => eprintln!("link: {e}"),
        other => eprintln!("{other:?}"),
    })?;
    Ok(ExitCode::SUCCESS)
}

/// The frames of `semnav ros camera`, named for messages, and the rate to publish them at.
fn camera_frames(args: &CameraArgs) -> anyhow::Result<(Box<dyn FrameSource>, String, Option<f64>)> {
    if let Some(dir) = &args.frames {
        let frames = FileFrames::from_dir(dir).map_err(|e| BadInput(e.into()))?;
        return Ok((
            Box::new(frames),
            dir.display().to_string(),
            Some(args.fps.unwrap_or(FILE_FPS)),
        ));
    }
    let Some(device) = &args.device else {
        return Err(BadInput(anyhow::anyhow!("give --frames DIR or --device PATH")).into());
    };
    open_camera(device).map(|camera| (camera, device.display().to_string(), args.fps))
}

#[cfg(feature = "camera")]
fn open_camera(device: &Path) -> anyhow::Result<Box<dyn FrameSource>> {
    let (width, height) = CAMERA_PX;
    Ok(Box::new(semnav_vision::v4l2::V4l2Camera::open(
        device, width, height,
    )?))
}

#[cfg(not(feature = "camera"))]
fn open_camera(device: &Path) -> anyhow::Result<Box<dyn FrameSource>> {
    Err(BadInput(anyhow::anyhow!(
        "--device {}: this semnav was built without the feature `camera` (V4L2): \
         cargo build --release -p semnav --features camera",
        device.display()
    ))
    .into())
}

fn run_camera(args: &CameraArgs) -> anyhow::Result<ExitCode> {
    if let Some(fps) = args.fps.filter(|f| !(f.is_finite() && *f > 0.0)) {
        return Err(BadInput(anyhow::anyhow!("--fps must be a positive number, not {fps}")).into());
    }
    let arena_m = [args.arena_m[0], args.arena_m[1]];
    if !arena_m.iter().all(|m| m.is_finite() && *m > 0.0) {
        return Err(BadInput(anyhow::anyhow!(
            "--arena-m must be two positive lengths, not {arena_m:?}"
        ))
        .into());
    }
    let config = args.config.load()?;
    let (mut frames, source, fps) = camera_frames(args)?;
    // The first frame's size sets the default intrinsics up.
    let Some(first) = frames.next_frame()? else {
        return Err(BadInput(anyhow::anyhow!("{source} gave no frame")).into());
    };
    let perceiver = args.setup.perceiver(arena_m, first.image.dimensions())?;
    let stream = PoseStream::new(Prepended::new(first, frames), perceiver);
    let publisher = PosePublisher::new(config.clone(), "overhead_camera")?;
    eprintln!(
        "overhead camera: frames from {source}{}, the robot's pose on {}",
        fps.map_or_else(String::new, |f| format!(" at {f} per second")),
        config.topics.pose
    );
    let period = fps.map(|f| Duration::from_secs_f64(1.0 / f));
    let counts = run_camera_node(stream, &publisher, period, &mut |event| match event {
        CameraEvent::Lost { source, error } => {
            eprintln!("{source}: no pose ({error}); nothing is published until the robot is seen again")
        }
        CameraEvent::SeenAgain { source } => eprintln!("{source}: the robot is seen again"),
    })?;
    println!(
        "published {} pose(s) from {} frame(s); {} without the robot",
        counts.published,
        counts.frames,
        counts.frames - counts.published
    );
    Ok(ExitCode::SUCCESS)
}
