//! The stage limits on valid files that would otherwise run without end: a path longer than
//! the stage path limit is not executed, and a stage's robot time and pose samples are bounded.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use async_trait::async_trait;
use common::{parse, run};
use semnav_core::geometry::Point2;
use semnav_core::scene::Scenario;
use semnav_mission::limits::MAX_STAGE_TIME_S;
use semnav_mission::raw::{RawPlan, RawRequest, Waypointer};
use semnav_mission::{Event, EventSink, Mode, NoLog, StageEnd};
use semnav_reason::prompt::PromptError;

/// A square arena `size_m` on a side in cells of `resolution_m`, the robot (6 cm in radius) at `[x, y]`
/// facing +x, and one stage: go to the only goal, A, at `[goal_x, goal_y]`.
fn go_to_a(size_m: f64, resolution_m: f64, [x, y]: [f64; 2], [goal_x, goal_y]: [f64; 2]) -> Scenario {
    parse(&format!(
        "version: 1
arena: {{size_m: [{size_m}, {size_m}], resolution_m: {resolution_m}}}
robot: {{pose: [{x}, {y}, 0.0], footprint: {{circle: {{radius_m: 0.06}}}}}}
goals: [{{id: A, position: [{goal_x}, {goal_y}]}}]
mission: [{{instruction: go to A}}]
"
    ))
}

/// Counts the pose events of a run.
#[derive(Default)]
struct CountPoses(usize);

impl EventSink for CountPoses {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        if matches!(event, Event::Pose { .. }) {
            self.0 += 1;
        }
        Ok(())
    }
}

#[test]
fn a_1000_km_arena_times_out_within_the_stage_time_limit() {
    // Regression: 1 km cells over 1000 km; the walk was given three times 1414 km at 7 cm/s (490 days),
    // and its track ran the process to 2.3 GB before it aborted.
    let s = go_to_a(1.0e6, 1000.0, [1500.0, 1500.0], [998500.0, 998500.0]);
    let mut poses = CountPoses::default();
    let run = run(&s, Mode::Astar, &mut poses);
    assert_eq!(run.stages[0].end, StageEnd::Timeout);
    assert!(
        run.total_time_s <= MAX_STAGE_TIME_S + 1.0,
        "{} s",
        run.total_time_s
    );
    // One sample every 0.2 s of robot time, the first and last included.
    let track = run.stages[0].execution.as_ref().unwrap().track.len();
    assert!(track <= 18_002, "{track} pose samples kept");
    assert!(poses.0 <= 18_002, "{} pose events", poses.0);
}

/// Proposes a zig-zag across the arena, back and forth `legs` times, then the goal.
struct Zigzag {
    legs: usize,
}

#[async_trait]
impl Waypointer for Zigzag {
    fn name(&self) -> &str {
        "zigzag"
    }
    async fn plan(&self, request: &RawRequest<'_>) -> Result<RawPlan, PromptError> {
        let goal = request.goals[0];
        let mut waypoints: Vec<Point2> = (0..self.legs)
            .map(|i| Point2::new(if i % 2 == 0 { 0.9 } else { 0.1 }, 0.5))
            .collect();
        waypoints.push(goal.position);
        Ok(RawPlan {
            scenario: request.context.scenario.to_string(),
            stage: request.context.stage,
            source: "zigzag".into(),
            model: None,
            waypoints_m: Some(waypoints),
            goal: Some(goal.id.clone()),
            attempts: vec![],
            latency_s: 0.0,
        })
    }
}

#[test]
fn a_path_beyond_the_stage_path_limit_is_not_executed() {
    let s = go_to_a(1.0, 0.01, [0.1, 0.5], [0.9, 0.5]);
    // 27 legs of 0.8 m (26 turns, then the goal): 21.6 m, beyond 10 x (1 + 1) m.
    let too_long = run(&s, Mode::Raw(&Zigzag { legs: 26 }), &mut NoLog);
    let StageEnd::TooLong { length_m, limit_m } = too_long.stages[0].end else {
        panic!("{:?}", too_long.stages[0].end)
    };
    assert!(
        (length_m - 21.6).abs() < 1e-9 && limit_m == 20.0,
        "{length_m} {limit_m}"
    );
    assert!(too_long.stages[0].execution.is_none(), "nothing was walked");
    // 23 legs, 18.4 m, are walked.
    let walked = run(&s, Mode::Raw(&Zigzag { legs: 22 }), &mut NoLog);
    assert!(
        matches!(walked.stages[0].end, StageEnd::Reached { .. }),
        "{:?}",
        walked.stages[0].end
    );
}
