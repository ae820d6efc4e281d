//! `semnav ros`: semnav as ROS2 (Humble) nodes with no ROS installation. `ros run` runs a mission as the
//! semnav node (map, candidates, plan and decisions out; pose and goals in) and `ros sim` is a simulated
//! Bittle that walks the plans and publishes its pose, so the laptop/robot split of the paper can be tried
//! on one machine; `ros bittle` drives a real Bittle over serial by the plans and the camera's poses. Parameters: the `ros:` section of the config file (`--ros-config`, else `semnav.yaml`
//! here if it exists) and `ROS_DOMAIN_ID`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use clap::{Args, Subcommand};
use semnav_bittle::OpenCatLink;
use semnav_core::raster::rasterize;
use semnav_core::scenario::{self, ParseOptions};
use semnav_mission::NoLog;
use semnav_ros::bittle_driver::{run_bittle_driver, DriverEvent, DriverParams};
use semnav_ros::sim_robot::{run_sim_robot, SimRobotParams};
use semnav_ros::{RobotLink, RosBody, RosConfig, RosNode, RosSink};
use semnav_sim::{FollowParams, GaitModel, MotionNoise, SimBittle};

use crate::run::{self, MissionArgs};
use crate::BadInput;

/// The config file used when `--config` is not given, if it exists.
const DEFAULT_CONFIG: &str = "semnav.yaml";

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

/// Run a `semnav ros` subcommand.
pub fn run(command: &RosCommand) -> anyhow::Result<ExitCode> {
    match command {
        RosCommand::Run(args) => run_mission_node(args),
        RosCommand::Sim(args) => run_sim(args),
        RosCommand::Bittle(args) => run_bittle(args),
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
    let mut sink = RosSink::new(&node, &mut log);
    let on = format!("the ROS2 graph (pose from {})", config.topics.pose);
    let code = run::run_on(&args.mission, &s, &mut body, Some(&mut sink), &on)?;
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
