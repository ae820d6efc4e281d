//! semnav-mission: one generic loop for every mission, no state machine.
//!
//! For each stage: take the robot's pose, plan the candidates to the goals not reached yet, ask the
//! reasoner, re-plan the chosen candidate with the chosen buffer when it differs, check the path with the
//! footprint against the real shapes, execute it on the [`Body`], and go on from where the robot actually
//! stopped. A stage that cannot be completed ends the mission with a typed [`StageEnd`]. Scoring against
//! a scenario's `expect` is separate ([`score`]) and never visible to the reasoner.

pub mod body;
pub mod raw;
pub mod score;

use serde::{Deserialize, Serialize};

use semnav_core::candidates::plan_candidates;
use semnav_core::collision::{first_collision, Collision, Hit};
use semnav_core::geometry::Point2;
use semnav_core::planner::Planner;
use semnav_core::scene::{Goal, Scenario};
use semnav_reason::prompt::{PromptError, PromptInput};
use semnav_reason::reasoner::{DecisionContext, DecisionRecord, DecisionRequest, Reasoner};

pub use body::{Body, Execution, TrackPoint};
pub use score::{score, MissionScore, StageScore};

/// How a stage ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "end", rename_all = "snake_case")]
pub enum StageEnd {
    /// The robot reached the goal it was sent to.
    Reached {
        /// That goal.
        goal: String,
    },
    /// No goal could be planned.
    NoCandidate,
    /// The reasoner gave no decision (its fallback was to stop).
    Stopped,
    /// The path to execute failed the safety check; it was not executed.
    Unsafe {
        /// The first collision the check found.
        collision: Collision,
    },
    /// The body touched something while executing.
    Collided {
        /// What.
        hit: Hit,
    },
    /// The body did not get there in time.
    Timeout,
}

/// One stage of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageRun {
    /// Stage number, from 1.
    pub stage: usize,
    /// The decision and how it came about; `None` when there was nothing to decide.
    pub record: Option<DecisionRecord>,
    /// The goal chosen, if any.
    pub goal: Option<String>,
    /// Buffer the executed path was planned with, cells.
    pub buffer_cells: Option<u32>,
    /// Whether the chosen candidate was re-planned with the chosen buffer.
    pub replanned: bool,
    /// The path executed (start included), if one was.
    pub path_m: Vec<Point2>,
    /// What the body did.
    pub execution: Option<Execution>,
    /// How the stage ended.
    pub end: StageEnd,
}

/// A whole run of a mission.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MissionRun {
    /// Scenario name.
    pub scenario: String,
    /// The stages run, in order; the last one may have ended the mission early.
    pub stages: Vec<StageRun>,
    /// Body time at the end (motion plus reasoning), seconds.
    pub total_time_s: f64,
}

impl MissionRun {
    /// Whether every stage of `scenario` ran and reached its goal.
    pub fn completed(&self, stages_in_mission: usize) -> bool {
        self.stages.len() == stages_in_mission
            && self
                .stages
                .iter()
                .all(|s| matches!(s.end, StageEnd::Reached { .. }))
    }
}

/// Run every stage of `scenario` with `reasoner` on `body`.
pub async fn run_mission(
    scenario: &Scenario,
    reasoner: &dyn Reasoner,
    body: &mut dyn Body,
) -> Result<MissionRun, PromptError> {
    let scene = &scenario.scene;
    let mut planner = Planner::new(scene);
    let mut reached: Vec<String> = Vec::new();
    let mut stages = Vec::new();
    for (k, stage) in scenario.mission.iter().enumerate() {
        let number = k + 1;
        let from = body.pose().position;
        let goals: Vec<&Goal> = scene.goals.iter().filter(|g| !reached.contains(&g.id)).collect();
        let set = plan_candidates(&mut planner, scene, &scenario.planner, from, goals);
        let request = DecisionRequest {
            context: DecisionContext {
                scenario: &scenario.name,
                stage: number,
            },
            input: PromptInput {
                scene,
                context: scenario.context.as_deref(),
                instruction: &stage.instruction,
                candidates: &set,
            },
        };
        let mut run = StageRun {
            stage: number,
            record: None,
            goal: None,
            buffer_cells: None,
            replanned: false,
            path_m: Vec::new(),
            execution: None,
            end: StageEnd::NoCandidate,
        };
        if set.candidates.is_empty() {
            // Nothing to choose from: the reasoner is not asked.
            stages.push(run);
            break;
        }
        let record = reasoner.decide(&request).await?;
        body.wait(record.latency_s);
        run.record = Some(record.clone());
        let Some(decision) = record.decision else {
            run.end = StageEnd::Stopped;
            stages.push(run);
            break;
        };
        let chosen = &set.candidates[decision.candidate];
        run.goal = Some(chosen.goal_id.clone());
        let goal_position = scene.goal(&chosen.goal_id).map_or(from, |g| g.position);
        // Re-plan with the chosen buffer; if that buffer leaves no way, the candidate's own path stands.
        let (path, buffer) = if decision.buffer_cells != chosen.buffer_cells {
            match planner.plan(from, goal_position, decision.buffer_cells) {
                Ok(p) => {
                    run.replanned = true;
                    (p.waypoints_m, decision.buffer_cells)
                }
                Err(_) => (chosen.waypoints_m.clone(), chosen.buffer_cells),
            }
        } else {
            (chosen.waypoints_m.clone(), chosen.buffer_cells)
        };
        run.buffer_cells = Some(buffer);
        run.path_m = path.clone();
        if let Some(collision) = first_collision(scene, from, &path[1..], scene.arena.resolution_m) {
            run.end = StageEnd::Unsafe { collision };
            stages.push(run);
            break;
        }
        let execution = body.execute(scene, &path[1..], scenario.planner.goal_tolerance_m);
        run.end = match (&execution.collision, execution.reached) {
            (Some(hit), _) => StageEnd::Collided { hit: hit.clone() },
            (None, true) => StageEnd::Reached {
                goal: chosen.goal_id.clone(),
            },
            (None, false) => StageEnd::Timeout,
        };
        run.execution = Some(execution);
        let ended = !matches!(run.end, StageEnd::Reached { .. });
        if let StageEnd::Reached { goal } = &run.end {
            reached.push(goal.clone());
        }
        stages.push(run);
        if ended {
            break;
        }
    }
    Ok(MissionRun {
        scenario: scenario.name.clone(),
        stages,
        total_time_s: body.time_s(),
    })
}
