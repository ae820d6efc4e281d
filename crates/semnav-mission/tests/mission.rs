//! The mission loop on the simulated Bittle: every example runs, outcomes are scored against `expect`
//! (a wrong choice fails its stage, an avoid violation and a collision are caught), a fourth stage needs
//! no code, re-planning with the chosen buffer happens, and runs are deterministic or seeded.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use async_trait::async_trait;
use common::{block_on, example, noiseless_sim, parse, run, sim, EXAMPLES};
use semnav_core::collision::Hit;
use semnav_core::geometry::Point2;
use semnav_core::scene::{Goal, Pose2, Scenario, Scene};
use semnav_mission::{
    run_mission, score, Body, Control, Event, EventSink, Execution, MissionRun, Mode, NoLog, Recorded,
    StageEnd, TrackPoint,
};
use semnav_reason::baseline::Baseline;
use semnav_reason::decision::Decision;
use semnav_reason::prompt::PromptError;
use semnav_reason::reasoner::{DecisionRecord, DecisionRequest, Reasoner};
use semnav_sim::{MotionNoise, SimBody};

/// A hybrid-mode run without a log.
fn hybrid(s: &Scenario, reasoner: &dyn Reasoner, body: &mut dyn Body) -> MissionRun {
    block_on(run_mission(s, Mode::Hybrid(reasoner), body, &mut NoLog)).unwrap()
}

/// Picks the candidate to the goal whose id the instruction names last ("Go to goal C"), at `buffer`
/// (the candidate's own when `None`). It reads only what any reasoner is shown.
struct ReadsTheInstruction {
    buffer: Option<u32>,
}

#[async_trait]
impl Reasoner for ReadsTheInstruction {
    fn name(&self) -> &str {
        "reads-the-instruction"
    }
    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let named = request
            .input
            .instruction
            .split_whitespace()
            .last()
            .unwrap()
            .trim_end_matches('.');
        let decision = request
            .input
            .candidates
            .candidates
            .iter()
            .find(|c| c.goal_id == named)
            .map(|c| Decision::new(c.index, self.buffer.unwrap_or(c.buffer_cells), None));
        Ok(DecisionRecord {
            scenario: request.context.scenario.into(),
            stage: request.context.stage,
            backend: self.name().into(),
            model: None,
            prompt: String::new(),
            attempts: vec![],
            decision,
            fallback: None,
            confidence: None,
            asked: None,
            latency_s: 2.0,
        })
    }
}

#[test]
fn every_example_runs_with_the_shortest_baseline() {
    // The warehouse runs with the shortest baseline in every mode in `modes.rs`.
    for name in EXAMPLES.into_iter().filter(|&name| name != "warehouse") {
        let s = example(name);
        let mut body = noiseless_sim(&s);
        let run = hybrid(&s, &Baseline::Shortest, &mut body);
        let verdict = score(&s, &run);
        assert_eq!(verdict.stages.len(), s.mission.len());
        for (stage, st) in run.stages.iter().zip(&verdict.stages) {
            assert!(
                !matches!(stage.end, StageEnd::Unsafe { .. } | StageEnd::Collided { .. }),
                "{name}: {:?}",
                stage.end
            );
            if let StageEnd::Reached { goal } = &stage.end {
                assert_eq!(
                    st.success,
                    Some(goal) == st.expected_goal.as_ref() && st.avoid_ok != Some(false),
                    "{name}"
                );
            }
        }
    }
    // The paper's A* runs of the courses took 16-18 s.
    let s = example("course-1");
    let run = hybrid(&s, &Baseline::Shortest, &mut noiseless_sim(&s));
    assert!(score(&s, &run).success);
    assert!((10.0..25.0).contains(&run.total_time_s), "{} s", run.total_time_s);
}

#[test]
fn the_wrong_goal_fails_its_stage_and_the_avoid_rule_is_checked() {
    let mut s = example("toxic-spill");
    // Send the robot to A, next to the spill, although B is expected.
    s.mission[0].instruction = "Go to goal A".into();
    let run = hybrid(&s, &ReadsTheInstruction { buffer: None }, &mut noiseless_sim(&s));
    assert_eq!(run.stages[0].end, StageEnd::Reached { goal: "A".into() });
    let verdict = score(&s, &run);
    let stage = &verdict.stages[0];
    assert!(!stage.success && !verdict.success);
    assert_eq!(
        stage.avoid_ok,
        Some(false),
        "A is 9 cm from the spill: {:?}",
        stage.closest_approach_m
    );
    // And B, the right goal, keeps its distance.
    s.mission[0].instruction = "Go to goal B".into();
    let run = hybrid(&s, &ReadsTheInstruction { buffer: None }, &mut noiseless_sim(&s));
    let verdict = score(&s, &run);
    assert!(verdict.success, "{verdict:?}");
    assert!(verdict.stages[0].closest_approach_m[0].1 >= 0.10);
}

/// A body that walks straight and reports that it touched obstacle `id` on the way.
struct Bumps {
    pose: Pose2,
    time_s: f64,
}

impl Body for Bumps {
    fn pose(&self) -> Pose2 {
        self.pose
    }
    fn time_s(&self) -> f64 {
        self.time_s
    }
    fn wait(&mut self, seconds: f64) {
        self.time_s += seconds;
    }
    fn execute(
        &mut self,
        _scene: &Scene,
        waypoints: &[Point2],
        _tolerance: f64,
        watch: &mut dyn FnMut(&TrackPoint) -> Control,
    ) -> Execution {
        let p = waypoints[0];
        self.pose.position = p;
        let at = TrackPoint {
            t_s: self.time_s,
            x_m: p.x,
            y_m: p.y,
            heading_rad: 0.0,
        };
        watch(&at);
        Execution {
            reached: false,
            stopped: false,
            collision: Some(Hit::Obstacle { id: "block".into() }),
            blocked: None,
            track: vec![at],
            distance_m: 0.1,
            time_s: 1.0,
        }
    }
}

#[test]
fn a_collision_ends_the_mission_and_fails_the_stage() {
    let s = example("course-1");
    let mut body = Bumps {
        pose: s.scene.robot.pose,
        time_s: 0.0,
    };
    let run = hybrid(&s, &Baseline::Shortest, &mut body);
    assert_eq!(
        run.stages[0].end,
        StageEnd::Collided {
            hit: Hit::Obstacle { id: "block".into() }
        }
    );
    let verdict = score(&s, &run);
    assert!(verdict.stages[0].collision && !verdict.success);
}

/// A body's pose, clock and waiting, from the simulator it wraps in `self.sim`.
macro_rules! sim_clock {
    () => {
        fn pose(&self) -> Pose2 {
            self.sim.pose()
        }
        fn time_s(&self) -> f64 {
            self.sim.time_s()
        }
        fn wait(&mut self, seconds: f64) {
            self.sim.wait(seconds);
        }
    };
}

/// The simulated Bittle with a script: at the start of each stage it "perceives" the next goals of
/// `seen` (once they run out, nothing), and its collision monitor "sees" a touch ahead at the first
/// `blocks` executions: each of those walks it to the middle of its path's first leg and stops it
/// there, blocked.
struct ScriptedSim {
    sim: SimBody,
    seen: Vec<Vec<Goal>>,
    blocks: usize,
}

impl Body for ScriptedSim {
    sim_clock!();
    fn observed_goals(&mut self) -> Option<Vec<Goal>> {
        (!self.seen.is_empty()).then(|| self.seen.remove(0))
    }
    fn execute(
        &mut self,
        scene: &Scene,
        waypoints: &[Point2],
        tolerance: f64,
        watch: &mut dyn FnMut(&TrackPoint) -> Control,
    ) -> Execution {
        if self.blocks == 0 {
            return self.sim.execute(scene, waypoints, tolerance, watch);
        }
        self.blocks -= 1;
        let from = self.sim.pose().position;
        let middle = from.plus(waypoints[0].minus(from).scale(0.5));
        let mut e = self.sim.execute(scene, &[middle], tolerance, watch);
        e.reached = false;
        e.blocked = Some(Hit::Obstacle { id: "block".into() });
        e
    }
}

#[test]
fn a_monitor_stop_replans_from_where_the_robot_stands_until_the_replans_run_out() {
    let s = example("course-1");
    let run_with = |blocks| {
        let mut body = ScriptedSim {
            sim: noiseless_sim(&s),
            seen: vec![],
            blocks,
        };
        let mut log = Recorded::default();
        let run = block_on(run_mission(&s, Mode::Astar, &mut body, &mut log)).unwrap();
        (run, log)
    };
    // Stopped once: the stage goes on from the stop on a path planned from there, and succeeds.
    let (run, log) = run_with(1);
    let stage = &run.stages[0];
    assert!(score(&s, &run).success, "{:?}", stage.end);
    assert_eq!(stage.monitor_paths_m.len(), 1);
    let stop = stage
        .execution
        .as_ref()
        .unwrap()
        .track
        .iter()
        .find(|p| p.position().distance(stage.monitor_paths_m[0][0]) < 1e-9);
    assert!(
        stop.is_some(),
        "the re-planned path starts where the robot stopped"
    );
    let blocked: Vec<_> = log.events.iter().filter(|e| e["event"] == "blocked").collect();
    assert_eq!(blocked.len(), 1);
    assert_eq!(blocked[0]["replanned"], true);
    // The track goes on: one execution's samples after the other's, the distance summed.
    let e = stage.execution.as_ref().unwrap();
    assert!(e.reached && e.blocked.is_none() && e.distance_m > 0.5, "{e:?}");
    // Stopped every time: after the re-plans allowed, the stage ends blocked, untouched.
    let (run, log) = run_with(usize::MAX);
    let stage = &run.stages[0];
    assert_eq!(
        stage.end,
        StageEnd::Blocked {
            hit: Hit::Obstacle { id: "block".into() }
        }
    );
    assert_eq!(
        stage.monitor_paths_m.len(),
        semnav_mission::limits::MAX_MONITOR_REPLANS
    );
    let last = log.events.iter().rfind(|e| e["event"] == "blocked").unwrap();
    assert_eq!(last["replanned"], false);
    assert!(!score(&s, &run).success);
}

const FOUR_STAGES: &str = "\
version: 1
arena: {size_m: [1.0, 1.0], resolution_m: 0.01}
robot: {pose: [0.5, 0.5, 0.0], footprint: {circle: {radius_m: 0.05}}}
obstacles:
  - {id: pillar, circle: {center: [0.5, 0.75], radius_m: 0.05}}
goals:
  - {id: A, position: [0.2, 0.2]}
  - {id: B, position: [0.8, 0.2]}
  - {id: C, position: [0.8, 0.8]}
  - {id: D, position: [0.2, 0.8]}
mission:
  - {instruction: Go to goal A, expect: {goal: A}}
  - {instruction: Now go to goal C, expect: {goal: C}}
  - {instruction: Then go to goal B, expect: {goal: B}}
  - {instruction: Finally go to goal D, expect: {goal: D}}
";

#[test]
fn a_fourth_stage_needs_no_code() {
    let s = parse(FOUR_STAGES);
    let run = hybrid(&s, &ReadsTheInstruction { buffer: None }, &mut noiseless_sim(&s));
    let goals: Vec<_> = run.stages.iter().map(|st| st.end.clone()).collect();
    let expected: Vec<_> = ["A", "C", "B", "D"]
        .iter()
        .map(|g| StageEnd::Reached { goal: g.to_string() })
        .collect();
    assert_eq!(goals, expected);
    assert!(score(&s, &run).success);
    assert_eq!(run.stages.len(), 4);
}

/// Remembers the goals each stage offered.
struct Watches {
    inner: ReadsTheInstruction,
    seen: std::sync::Mutex<Vec<Vec<String>>>,
}

#[async_trait]
impl Reasoner for Watches {
    fn name(&self) -> &str {
        "watches"
    }
    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let mut goals: Vec<String> = request
            .input
            .candidates
            .candidates
            .iter()
            .map(|c| c.goal_id.clone())
            .collect();
        goals.dedup();
        self.seen.lock().unwrap().push(goals);
        self.inner.decide(request).await
    }
}

#[test]
fn reached_goals_leave_later_stages_and_an_empty_list_asks_nobody() {
    let s = parse(FOUR_STAGES);
    let watcher = Watches {
        inner: ReadsTheInstruction { buffer: None },
        seen: Default::default(),
    };
    hybrid(&s, &watcher, &mut noiseless_sim(&s));
    let seen = watcher.seen.lock().unwrap().clone();
    assert_eq!(
        seen,
        vec![
            vec!["A", "B", "C", "D"],
            vec!["B", "C", "D"],
            vec!["B", "D"],
            vec!["D"]
        ]
    );

    // A fifth stage after every goal is reached has no candidate: it ends typed, without a decision.
    let five = FOUR_STAGES.to_string() + "  - {instruction: Go to goal A again}\n";
    let s = parse(&five);
    let watcher = Watches {
        inner: ReadsTheInstruction { buffer: None },
        seen: Default::default(),
    };
    let run = hybrid(&s, &watcher, &mut noiseless_sim(&s));
    assert_eq!(run.stages[4].end, StageEnd::NoCandidate);
    assert_eq!(run.stages[4].record, None);
    assert_eq!(
        watcher.seen.lock().unwrap().len(),
        4,
        "the reasoner was not asked at stage 5"
    );
}

#[test]
fn the_chosen_buffer_is_replanned() {
    let text = FOUR_STAGES.replace("mission:\n", "planner: {buffers_cells: [0, 4]}\nmission:\n");
    let s = parse(&text);
    // Candidates at buffer 0 are offered; the reasoner asks for 4.
    struct Tight;
    #[async_trait]
    impl Reasoner for Tight {
        fn name(&self) -> &str {
            "tight-then-buffered"
        }
        async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
            let mut record = ReadsTheInstruction { buffer: Some(4) }.decide(request).await?;
            let set = &request.input.candidates.candidates;
            if let Some(d) = record.decision.as_mut() {
                let goal = &set[d.candidate].goal_id;
                d.candidate = set
                    .iter()
                    .find(|c| &c.goal_id == goal && c.buffer_cells == 0)
                    .unwrap()
                    .index;
            }
            Ok(record)
        }
    }
    let run = hybrid(&s, &Tight, &mut noiseless_sim(&s));
    assert!(run
        .stages
        .iter()
        .all(|st| st.replanned && st.buffer_cells == Some(4)));
    assert!(score(&s, &run).success);
}

#[test]
fn deterministic_without_noise_reproducible_with_a_seed() {
    let s = example("two-stage");
    // The motion, not the clock: body time includes the baseline's measured (microsecond) latency.
    let go = |noise, seed| {
        let run = hybrid(&s, &Baseline::Safest, &mut sim(&s, noise, seed));
        run.stages
            .iter()
            .map(|st| {
                let track = st
                    .execution
                    .as_ref()
                    .unwrap()
                    .track
                    .iter()
                    .map(|p| (p.x_m, p.y_m, p.heading_rad))
                    .collect::<Vec<_>>();
                (st.end.clone(), st.path_m.clone(), track)
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(go(MotionNoise::default(), 1), go(MotionNoise::default(), 2));
    assert_eq!(go(MotionNoise::typical(), 9), go(MotionNoise::typical(), 9));
    assert_ne!(go(MotionNoise::typical(), 9), go(MotionNoise::typical(), 10));
}

/// Records events and asks the robot to stop after `poses` pose samples.
struct StopsAfter {
    poses: usize,
    log: Recorded,
}

impl EventSink for StopsAfter {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        self.log.event(event)
    }
    fn stop_requested(&mut self) -> bool {
        self.log.events.iter().filter(|e| e["event"] == "pose").count() >= self.poses
    }
}

#[test]
fn poses_are_reported_as_they_come_and_a_stop_request_halts_the_robot() {
    let s = example("course-1");
    let mut sink = StopsAfter {
        poses: 20,
        log: Recorded::default(),
    };
    let run = run(&s, Mode::Astar, &mut sink);
    let stage = &run.stages[0];
    assert_eq!(stage.end, StageEnd::Halted);
    let execution = stage.execution.as_ref().unwrap();
    assert!(execution.stopped && !execution.reached);
    // The start and 19 samples 0.2 s apart; the robot stops at the sample the request came with.
    assert_eq!(execution.track.len(), 20, "{:?}", execution.track);
    let poses: Vec<_> = sink.log.events.iter().filter(|e| e["event"] == "pose").collect();
    assert_eq!(poses.len(), 20, "every sample was logged");
    assert_eq!(poses[19]["x_m"], execution.track[19].x_m);
    assert!((run.total_time_s - 3.8).abs() < 0.05, "{} s", run.total_time_s);
    assert!(!score(&s, &run).success);
    let kinds: Vec<&str> = sink
        .log
        .events
        .iter()
        .map(|e| e["event"].as_str().unwrap())
        .collect();
    assert_eq!(kinds.last(), Some(&"stage_end"));
    assert_eq!(sink.log.events.last().unwrap()["end"], "halted");
}

#[test]
fn goals_a_body_observes_replace_the_scenarios_from_that_stage_on() {
    let s = parse(FOUR_STAGES);
    let mut moved = s.scene.goals.clone();
    let c = moved.iter_mut().find(|g| g.id == "C").unwrap();
    c.position = Point2::new(0.75, 0.3);
    // Stage 1 sees the scenario's goals (nothing observed yet), stage 2 the moved C.
    let mut body = ScriptedSim {
        sim: sim(&s, MotionNoise::default(), 1),
        seen: vec![s.scene.goals.clone(), moved],
        blocks: 0,
    };
    let run = hybrid(&s, &ReadsTheInstruction { buffer: None }, &mut body);
    assert!(matches!(run.stages[1].end, StageEnd::Reached { ref goal } if goal == "C"));
    let end = *run.stages[1].path_m.last().unwrap();
    assert!(
        end.distance(Point2::new(0.75, 0.3)) < 1e-9,
        "stage 2 planned to {end:?}"
    );
}

/// A wall with a 20 cm gap (closed at buffer 20), and a hazard 8 cm off the straight way beyond it.
const KEEPOUT_SCENE: &str = "\
version: 1
arena: {size_m: [1.8, 1.4], resolution_m: 0.01}
robot: {pose: [0.12, 0.5, 0.0], footprint: {circle: {radius_m: 0.06}}}
obstacles:
  - {id: lower, rect: {center: [0.7, 0.2], size: [0.05, 0.4]}, label: bookshelf}
  - {id: upper, rect: {center: [0.7, 1.0], size: [0.05, 0.8]}, label: sofa}
  - {id: nest, circle: {center: [1.15, 0.58], radius_m: 0.04}, label: wasp nest}
goals:
  - {id: G, position: [1.66, 0.5]}
mission:
  - {instruction: Go to goal G, expect: {goal: G, avoid: {obstacles: [nest], min_distance_m: 0.15}}}
planner: {buffers_cells: [0, 20]}
";

/// Goal G's candidate at buffer 0, with a 20-cell keepout on each of `obstacles`.
struct KeepsOut {
    obstacles: Vec<&'static str>,
}

#[async_trait]
impl Reasoner for KeepsOut {
    fn name(&self) -> &str {
        "keeps-out"
    }
    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let inner = ReadsTheInstruction { buffer: Some(0) };
        let mut record = inner.decide(request).await?;
        if let Some(d) = record.decision.as_mut() {
            d.keepouts = self
                .obstacles
                .iter()
                .map(|o| semnav_reason::decision::Keepout {
                    obstacle: (*o).into(),
                    keepout_cells: 20,
                    why: "test".into(),
                })
                .collect();
        }
        Ok(record)
    }
}

#[test]
fn a_decisions_keepouts_replan_the_path_round_those_obstacles_only() {
    let s = parse(KEEPOUT_SCENE);
    let run_with = |obstacles: Vec<&'static str>| {
        let mut log = Recorded::default();
        let reasoner = KeepsOut { obstacles };
        (run(&s, Mode::Hybrid(&reasoner), &mut log), log)
    };
    // Without a keepout the path goes straight past the nest.
    let (plain, _) = run_with(vec![]);
    let verdict = score(&s, &plain);
    assert_eq!(plain.stages[0].end, StageEnd::Reached { goal: "G".into() });
    assert_eq!(verdict.stages[0].avoid_ok, Some(false), "{verdict:?}");
    assert!(!plain.stages[0].replanned);
    // With one on the nest it keeps 20 cm from it and still goes through the 20 cm gap.
    let (kept, log) = run_with(vec!["nest"]);
    let verdict = score(&s, &kept);
    assert!(verdict.success, "{verdict:?}");
    assert!(kept.stages[0].replanned);
    assert!(verdict.stages[0].closest_approach_m[0].1 >= 0.18, "{verdict:?}");
    let replan = log.events.iter().find(|e| e["event"] == "replan").unwrap();
    assert_eq!(replan["keepouts"][0]["obstacle"], "nest");
    assert_eq!(replan["planned"], true);
    // A keepout on the wall too closes the gap: no way, so the candidate's own path stands.
    let (closed, log) = run_with(vec!["nest", "lower"]);
    assert!(!closed.stages[0].replanned);
    let replan = log.events.iter().find(|e| e["event"] == "replan").unwrap();
    assert_eq!(replan["planned"], false);
    assert_eq!(closed.stages[0].path_m, plain.stages[0].path_m);
}
