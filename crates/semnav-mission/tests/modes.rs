//! Every example scenario in all three modes (astar, hybrid, raw), with the `shortest` baseline and with
//! the `replay` backend: a run's log replays through the real validation path to the same run, and the
//! outcome checks against `expect` hold or fail as they should.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use async_trait::async_trait;
use common::{example, run, EXAMPLES};
use semnav_core::scene::Scenario;
use semnav_mission::raw::{check_plan, ModelWaypointer, RawPolicy};
use semnav_mission::{score, JsonLines, MissionRun, Mode, NoLog, RawPlan, RawRequest, StageEnd, Waypointer};
use semnav_reason::baseline::Baseline;
use semnav_reason::decision::Decision;
use semnav_reason::prompt::{PromptError, PromptTemplates, DEFAULT_RAW_TEMPLATE};
use semnav_reason::reasoner::{
    AskPolicy, Attempt, DecisionRecord, DecisionRequest, Fallback, ModelReasoner, Reasoner,
};
use semnav_reason::replay::ReplayBackend;

/// Points as `(x, y)` pairs, metres.
type Xy = Vec<(f64, f64)>;

/// What two runs must share: per stage, the end, the path sent and where the robot walked (times differ
/// by the measured latencies).
fn outcome(run: &MissionRun) -> Vec<(StageEnd, Xy, Xy)> {
    run.stages
        .iter()
        .map(|s| {
            let track = s
                .execution
                .as_ref()
                .map_or(vec![], |e| e.track.iter().map(|p| (p.x_m, p.y_m)).collect());
            (
                s.end.clone(),
                s.path_m.iter().map(|p| (p.x, p.y)).collect(),
                track,
            )
        })
        .collect()
}

/// A test double that plays a perfect model: it answers what the scenario's `expect` wants (which no
/// real reasoner may see), in the answer formats a model must use, so that its log can be replayed.
struct Oracle<'s> {
    scenario: &'s Scenario,
    /// Send the robot to the wrong goal instead.
    wrong: bool,
}

impl Oracle<'_> {
    fn goal(&self, stage: usize, remaining: &[String]) -> String {
        let want = self.scenario.mission[stage - 1]
            .expect
            .as_ref()
            .map(|e| e.goal.clone())
            .unwrap_or_else(|| remaining[0].clone());
        if self.wrong {
            remaining.iter().find(|g| **g != want).cloned().unwrap()
        } else {
            want
        }
    }
}

#[async_trait]
impl Reasoner for Oracle<'_> {
    fn name(&self) -> &str {
        "oracle"
    }
    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let set = request.input.candidates;
        let stage = request.context.stage;
        let remaining: Vec<String> = set.candidates.iter().map(|c| c.goal_id.clone()).collect();
        let goal = self.goal(stage, &remaining);
        let buffer = self.scenario.mission[stage - 1]
            .expect
            .as_ref()
            .and_then(|e| e.buffer_cells)
            .unwrap_or(set.settings.buffers_cells[0]);
        let c = set
            .candidates
            .iter()
            .find(|c| c.goal_id == goal && c.buffer_cells == buffer)
            .or_else(|| set.candidates.iter().find(|c| c.goal_id == goal))
            .unwrap();
        let answer = |k: usize, b: u32| {
            Some(format!(
                r#"{{"mode":"candidate_selection","selected_candidate":{k},"buffer":{b}}}"#
            ))
        };
        // The first stage's first answer is out of range, so the re-ask is replayed too.
        let mut attempts = vec![];
        if stage == 1 {
            attempts.push(Attempt {
                raw_answer: answer(set.candidates.len(), buffer),
                error: Some("candidate out of range".into()),
                latency_s: 0.0,
                tokens: None,
            });
        }
        attempts.push(Attempt {
            raw_answer: answer(c.index, buffer),
            error: None,
            latency_s: 0.0,
            tokens: None,
        });
        Ok(DecisionRecord {
            scenario: request.context.scenario.into(),
            stage,
            backend: "oracle".into(),
            model: Some("oracle".into()),
            prompt: String::new(),
            attempts,
            decision: Some(Decision::new(c.index, buffer, None)),
            fallback: None,
            confidence: None,
            asked: None,
            latency_s: 0.0,
        })
    }
}

#[async_trait]
impl Waypointer for Oracle<'_> {
    fn name(&self) -> &str {
        "oracle"
    }
    /// Proposes the straight line to the goal; when the check rejects it, the planner's path at the
    /// largest buffer.
    async fn plan(&self, request: &RawRequest<'_>) -> Result<RawPlan, PromptError> {
        let set = request.candidates;
        let remaining: Vec<String> = request.goals.iter().map(|g| g.id.clone()).collect();
        let goal = self.goal(request.context.stage, &remaining);
        let target = request.goals.iter().find(|g| g.id == goal).unwrap().position;
        let answer = |w: &[semnav_core::geometry::Point2]| {
            let w: Vec<String> = w.iter().map(|p| format!("[{},{}]", p.x, p.y)).collect();
            format!(r#"{{"mode":"waypoint_plan","waypoints":[{}]}}"#, w.join(","))
        };
        let check = |w: &[semnav_core::geometry::Point2]| {
            check_plan(
                request.scene,
                request.from,
                request.goals,
                request.goal_tolerance_m,
                w,
                64,
            )
        };
        let mut attempts = vec![];
        let mut proposal = vec![target];
        if let Err(problem) = check(&proposal) {
            attempts.push(Attempt {
                raw_answer: Some(answer(&proposal)),
                error: Some(problem),
                latency_s: 0.0,
                tokens: None,
            });
            proposal = set
                .candidates
                .iter()
                .rfind(|c| c.goal_id == goal)
                .unwrap()
                .waypoints_m[1..]
                .to_vec();
        }
        let reached = check(&proposal).unwrap();
        attempts.push(Attempt {
            raw_answer: Some(answer(&proposal)),
            error: None,
            latency_s: 0.0,
            tokens: None,
        });
        Ok(RawPlan {
            scenario: request.context.scenario.into(),
            stage: request.context.stage,
            source: "oracle".into(),
            model: Some("oracle".into()),
            waypoints_m: Some(proposal),
            goal: Some(reached),
            attempts,
            latency_s: 0.0,
        })
    }
}

fn replayer(log: &[u8], s: &Scenario) -> ReplayBackend {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("run.jsonl");
    std::fs::write(&file, log).unwrap();
    ReplayBackend::new(&ReplayBackend::read_log(&file).unwrap(), Some(&s.name))
}

#[test]
fn every_example_in_all_three_modes_with_the_shortest_baseline() {
    // By design the nearer goal is the wrong one in these (toxic-spill's two goals tie on length).
    let shortest_fails = ["low-battery", "crowded-goal"];
    for name in EXAMPLES {
        let s = example(name);
        let astar = run(&s, Mode::Astar, &mut NoLog);
        let hybrid = run(&s, Mode::Hybrid(&Baseline::Shortest), &mut NoLog);
        let raw = run(&s, Mode::Raw(&Baseline::Shortest), &mut NoLog);
        assert_eq!(
            outcome(&astar),
            outcome(&hybrid),
            "{name}: astar is the shortest candidate"
        );
        assert_eq!(
            outcome(&astar),
            outcome(&raw),
            "{name}: the raw baseline sends that same path"
        );
        assert!(
            astar
                .stages
                .iter()
                .all(|st| st.record.is_none() && st.raw.is_none()),
            "{name}"
        );
        let success = score(&s, &astar).success;
        assert_eq!(success, !shortest_fails.contains(&name), "{name}");
        assert_eq!(success, score(&s, &hybrid).success, "{name}");
        assert_eq!(success, score(&s, &raw).success, "{name}");
    }
}

#[test]
fn every_example_replays_its_hybrid_and_raw_runs_through_validation() {
    for name in EXAMPLES {
        let s = example(name);
        let oracle = Oracle {
            scenario: &s,
            wrong: false,
        };
        for raw in [false, true] {
            let mut log = JsonLines::new(Vec::new());
            let first = if raw {
                run(&s, Mode::Raw(&oracle), &mut log)
            } else {
                run(&s, Mode::Hybrid(&oracle), &mut log)
            };
            assert!(
                score(&s, &first).success,
                "{name} (raw: {raw}): the expected choice works"
            );
            let log = log.into_inner();
            let backend = Box::new(replayer(&log, &s));
            let again = if raw {
                let w = ModelWaypointer {
                    backend,
                    template: DEFAULT_RAW_TEMPLATE.into(),
                    policy: RawPolicy {
                        max_waypoints: 64,
                        ..RawPolicy::default()
                    },
                };
                run(&s, Mode::Raw(&w), &mut NoLog)
            } else {
                let policy = AskPolicy {
                    fallback: Fallback::Stop,
                    ..AskPolicy::default()
                };
                let r = ModelReasoner::new(backend, PromptTemplates::default(), policy);
                run(&s, Mode::Hybrid(&r), &mut NoLog)
            };
            assert_eq!(outcome(&first), outcome(&again), "{name} (raw: {raw})");
            assert_eq!(again.decider, "replay");
            let calls = |m: &MissionRun| -> Vec<usize> {
                m.stages
                    .iter()
                    .map(|st| {
                        st.record.as_ref().map_or(0, |r| r.attempts.len())
                            + st.raw.as_ref().map_or(0, |r| r.attempts.len())
                    })
                    .collect()
            };
            assert_eq!(
                calls(&first),
                calls(&again),
                "{name}: rejected answers replay too"
            );
        }
    }
}

#[test]
fn a_wrong_goal_fails_its_stage_in_every_mode_that_can_choose() {
    for name in ["toxic-spill", "low-battery", "crowded-goal", "two-stage"] {
        let s = example(name);
        let oracle = Oracle {
            scenario: &s,
            wrong: true,
        };
        for run in [
            run(&s, Mode::Hybrid(&oracle), &mut NoLog),
            run(&s, Mode::Raw(&oracle), &mut NoLog),
        ] {
            let verdict = score(&s, &run);
            assert!(!verdict.stages[0].success, "{name} ({})", run.mode);
            assert!(!verdict.success);
        }
    }
}
