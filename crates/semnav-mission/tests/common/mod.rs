//! What the mission tests share: the example scenarios, a scenario from YAML text, the simulated Bittle
//! at a scenario's start, and a whole mission run on it.
#![allow(clippy::unwrap_used, dead_code)]

use std::path::Path;

use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;
use semnav_mission::motion::GaitModel;
use semnav_mission::{run_mission, EventSink, MissionRun, Mode};
use semnav_sim::{FollowParams, MotionNoise, SimBittle, SimBody};

/// The names of the example scenarios in `examples/`.
pub const EXAMPLES: [&str; 8] = [
    "course-1",
    "course-2",
    "course-3",
    "toxic-spill",
    "low-battery",
    "crowded-goal",
    "two-stage",
    "warehouse",
];

/// `examples/NAME.yaml`, parsed.
pub fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(format!("{name}.yaml"));
    scenario::load(&path, &ParseOptions::default()).unwrap()
}

/// The scenario of YAML `text`.
pub fn parse(text: &str) -> Scenario {
    scenario::parse(text, "t.yaml", "t", &ParseOptions::default()).unwrap()
}

/// The simulated Bittle at `s`'s start pose, its motion noise `noise` drawn from `seed`.
pub fn sim(s: &Scenario, noise: MotionNoise, seed: u64) -> SimBody {
    SimBody {
        robot: SimBittle::new(s.scene.robot.pose, GaitModel::default(), noise, seed),
        params: FollowParams::default(),
    }
}

/// The simulated Bittle at `s`'s start pose, without motion noise.
pub fn noiseless_sim(s: &Scenario) -> SimBody {
    sim(s, MotionNoise::default(), 0)
}

/// Runs `f` to its end on a current-thread runtime.
pub fn block_on<F: std::future::Future>(f: F) -> F::Output {
    tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap()
        .block_on(f)
}

/// The mission of `s` in `mode` on the [`noiseless_sim`], its events to `log`.
pub fn run(s: &Scenario, mode: Mode<'_>, log: &mut dyn EventSink) -> MissionRun {
    block_on(run_mission(s, mode, &mut noiseless_sim(s), log)).unwrap()
}
