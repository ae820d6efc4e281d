//! The collision monitor on the generated course where the noisy walk used to touch a wall: course 3
//! number 74 of seed 3, with the trial's noise seed, drifted into `wall-2` in
//! `semnav eval semantic sequential courses --trials 10000 --reasoner random --reasoner shortest
//! --seed 3` although its checked path is clear. With the monitor the robot is stopped short, untouched,
//! steps away from the wall and goes on to the goal.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use semnav_core::collision::Hit;
use semnav_eval::{generate, Family};
use semnav_mission::motion::GaitModel;
use semnav_mission::{run_mission, Mode, NoLog, StageEnd};
use semnav_sim::{FollowParams, MotionNoise, SimBittle, SimBody};

/// The trial's motion noise seed (its `seed` in `trials.jsonl`).
const NOISE_SEED: u64 = 138_168_306_362_804_392;

fn end_with(monitor: bool) -> StageEnd {
    let s = generate(Family::Courses, 74, 3).unwrap();
    let mut body = SimBody {
        robot: SimBittle::new(
            s.scene.robot.pose,
            GaitModel::default(),
            MotionNoise::typical(),
            NOISE_SEED,
        ),
        params: FollowParams {
            monitor,
            ..FollowParams::default()
        },
    };
    let run = tokio::runtime::Builder::new_current_thread()
        .build()
        .unwrap()
        .block_on(run_mission(&s, Mode::Astar, &mut body, &mut NoLog))
        .unwrap();
    run.stages[0].end.clone()
}

#[test]
fn the_walk_that_drifted_into_a_wall_is_stopped_short_by_the_monitor_and_goes_on() {
    let wall = Hit::Obstacle { id: "wall-2".into() };
    assert_eq!(end_with(false), StageEnd::Collided { hit: wall });
    // Stopped a fraction of a millimetre from the wall; the re-planned path first steps 5 cm away
    // from it (without that step, the walk's heading tolerance pointed the robot back in and every
    // re-plan was stopped at once), then reaches the goal.
    assert_eq!(end_with(true), StageEnd::Reached { goal: "G".into() });
}
