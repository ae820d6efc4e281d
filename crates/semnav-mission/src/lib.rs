//! semnav-mission: one generic loop for every mission, no state machine.
//!
//! For each stage: take the robot's pose, plan the candidates to the goals not reached yet, get a path
//! by the run's [`Mode`] (the planner alone, a reasoner's choice re-planned with its buffer and the
//! keepouts it gives obstacles, or a model's own waypoints), check it with the footprint against the real shapes, execute it on the
//! [`Body`], and go on from where the robot actually stopped. A stage that cannot be completed ends the
//! mission with a typed [`StageEnd`]. Every step is an [`Event`] for the run log, from which the run
//! reads back ([`read_run`]). Scoring against a scenario's `expect` is separate ([`score`]) and never
//! visible to the reasoner. Each stage's path length and robot time are bounded ([`limits`]).

pub mod body;
pub mod limits;
pub mod log;
pub mod motion;
pub mod raw;
pub mod readback;
pub mod score;
pub mod summary;

use serde::{Deserialize, Serialize};

use semnav_core::candidates::{plan_candidates, CandidateSet};
use semnav_core::collision::{first_collision, Collision, Hit};
use semnav_core::geometry::Point2;
use semnav_core::planner::Planner;
use semnav_core::scene::{Goal, Pose2, Scenario, Scene};
use semnav_reason::baseline::Baseline;
use semnav_reason::decision::{Decision, Keepout};
use semnav_reason::prompt::{PromptError, PromptInput};
use semnav_reason::reasoner::{DecisionContext, DecisionRecord, DecisionRequest, Reasoner};

pub use body::{Body, Control, Execution, TrackPoint};
pub use log::{Event, EventSink, JsonLines, NoLog, Recorded};
pub use raw::{RawPlan, RawRequest, Waypointer};
pub use readback::{read_run, ReadError, ReadRun};
pub use score::{score, MissionScore, StageScore};
pub use summary::{RunSummary, StageSummary};

/// How a run gets its paths.
#[derive(Clone, Copy)]
pub enum Mode<'a> {
    /// Classical A*: the planner's shortest candidate at the smallest buffer; nobody is asked.
    Astar,
    /// The paper's hybrid: a reasoner picks a candidate and a buffer; the planner re-plans with it.
    Hybrid(&'a dyn Reasoner),
    /// The paper's first experiment: the waypoints come from the waypointer (a model plans the motion).
    Raw(&'a dyn Waypointer),
}

impl Mode<'_> {
    /// `astar`, `hybrid` or `raw`.
    pub fn name(&self) -> &'static str {
        match self {
            Mode::Astar => "astar",
            Mode::Hybrid(_) => "hybrid",
            Mode::Raw(_) => "raw",
        }
    }

    /// Who decides: `astar`, or the reasoner's or waypointer's name.
    pub fn decider(&self) -> &str {
        match self {
            Mode::Astar => "astar",
            Mode::Hybrid(r) => r.name(),
            Mode::Raw(w) => w.name(),
        }
    }
}

/// Why a run could not go on (as opposed to a stage that failed, which is a [`StageEnd`]).
#[derive(Debug, thiserror::Error)]
pub enum MissionError {
    /// A prompt could not be built.
    #[error(transparent)]
    Prompt(#[from] PromptError),
    /// The run log could not be written.
    #[error("writing the run log: {0}")]
    Log(#[from] std::io::Error),
}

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
    /// The raw mode got no plan that passed the check.
    NoPlan {
        /// Calls made.
        tries: usize,
        /// Why the last one failed.
        problem: String,
    },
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
    /// The path is longer than the stage path limit ([`limits::max_path_m`]); it was not executed.
    TooLong {
        /// The path's length, metres.
        length_m: f64,
        /// The limit, metres.
        limit_m: f64,
    },
    /// The body's collision monitor stopped the robot short of a touch, and re-planning from where it
    /// stood gave no way on (or the re-plans allowed, [`limits::MAX_MONITOR_REPLANS`], were used up).
    Blocked {
        /// What the next command would have touched.
        hit: Hit,
    },
    /// The body did not get there in time.
    Timeout,
    /// Stopped on request (the run's observer asked, see [`EventSink::stop_requested`]).
    Halted,
}

/// One stage of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageRun {
    /// Stage number, from 1.
    pub stage: usize,
    /// The hybrid mode's decision and how it came about (`None` in the other modes, or when there was
    /// nothing to decide).
    pub record: Option<DecisionRecord>,
    /// The raw mode's plan and how it came about.
    pub raw: Option<RawPlan>,
    /// The goal chosen, if any.
    pub goal: Option<String>,
    /// Buffer the executed path was planned with, cells.
    pub buffer_cells: Option<u32>,
    /// Whether the chosen candidate was re-planned with the chosen buffer.
    pub replanned: bool,
    /// The path executed (start included), if one was.
    pub path_m: Vec<Point2>,
    /// The paths re-planned from where the collision monitor stopped the robot, each executed after
    /// the one before (start included).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub monitor_paths_m: Vec<Vec<Point2>>,
    /// What the body did.
    pub execution: Option<Execution>,
    /// How the stage ended.
    pub end: StageEnd,
}

impl StageRun {
    /// Stage `stage` before anything happened in it (its end is a placeholder until it has one).
    pub fn new(stage: usize) -> StageRun {
        StageRun {
            stage,
            record: None,
            raw: None,
            goal: None,
            buffer_cells: None,
            replanned: false,
            path_m: Vec::new(),
            monitor_paths_m: Vec::new(),
            execution: None,
            end: StageEnd::NoCandidate,
        }
    }

    /// The keepouts the decision gave obstacles, where its re-planned path is the one executed.
    pub fn executed_keepouts(&self) -> &[Keepout] {
        match (&self.record, self.replanned) {
            (Some(r), true) => r.decision.as_ref().map_or(&[], |d| &d.keepouts[..]),
            _ => &[],
        }
    }

    /// The length of the paths executed, the first and each one re-planned after the collision
    /// monitor stopped the robot, metres (`None` when none was).
    pub fn path_length_m(&self) -> Option<f64> {
        (self.path_m.len() > 1).then(|| {
            std::iter::once(&self.path_m)
                .chain(&self.monitor_paths_m)
                .map(|p| limits::path_length_m(p))
                .sum()
        })
    }
}

/// A whole run of a mission.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MissionRun {
    /// Scenario name.
    pub scenario: String,
    /// [`Mode::name`].
    pub mode: String,
    /// [`Mode::decider`].
    pub decider: String,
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

/// A path to execute and how it was chosen.
struct Chosen {
    goal: String,
    path_m: Vec<Point2>,
    buffer_cells: Option<u32>,
}

/// `scene` with `keepouts` (each obstacle keeps the larger of the scene's and the decision's; an id
/// that names no obstacle gives nothing).
pub fn kept_out_scene(scene: &Scene, keepouts: &[Keepout]) -> Scene {
    let mut kept = scene.clone();
    for k in keepouts {
        if let Some(o) = kept.obstacles.iter_mut().find(|o| o.id == k.obstacle) {
            let m = f64::from(k.keepout_cells) * scene.arena.resolution_m;
            o.keepout_m = Some(o.keepout_m.map_or(m, |own| own.max(m)));
        }
    }
    kept
}

/// The candidate `decision` names, re-planned with the decision's buffer when it differs, and with
/// the keepouts it gives obstacles (if that leaves no way, the candidate's own path stands).
fn replanned(
    planner: &mut Planner,
    scenario: &Scenario,
    set: &CandidateSet,
    decision: &Decision,
    run: &mut StageRun,
    log: &mut dyn EventSink,
) -> std::io::Result<Chosen> {
    let chosen = &set.candidates[decision.candidate];
    let mut result = Chosen {
        goal: chosen.goal_id.clone(),
        path_m: chosen.waypoints_m.clone(),
        buffer_cells: Some(chosen.buffer_cells),
    };
    let kept = (!decision.keepouts.is_empty()).then(|| kept_out_scene(&scenario.scene, &decision.keepouts));
    if decision.buffer_cells != chosen.buffer_cells || kept.is_some() {
        let goal = scenario
            .scene
            .goal(&chosen.goal_id)
            .map_or(set.from_m, |g| g.position);
        let planned = match &kept {
            Some(scene) => Planner::new(scene).plan(set.from_m, goal, decision.buffer_cells),
            None => planner.plan(set.from_m, goal, decision.buffer_cells),
        }
        .ok();
        log.event(&Event::Replan {
            stage: run.stage,
            goal: &chosen.goal_id,
            from_buffer_cells: chosen.buffer_cells,
            buffer_cells: decision.buffer_cells,
            keepouts: &decision.keepouts,
            planned: planned.is_some(),
        })?;
        if let Some(p) = planned {
            run.replanned = true;
            result.path_m = p.waypoints_m;
            result.buffer_cells = Some(decision.buffer_cells);
        }
    }
    Ok(result)
}

/// The path of one stage by `mode`, or how the stage ends without one.
#[allow(clippy::too_many_arguments)]
async fn choose(
    mode: Mode<'_>,
    planner: &mut Planner,
    scenario: &Scenario,
    set: &CandidateSet,
    goals: &[&Goal],
    pose: Pose2,
    body: &mut dyn Body,
    run: &mut StageRun,
    log: &mut dyn EventSink,
) -> Result<Result<Chosen, StageEnd>, MissionError> {
    let stage = &scenario.mission[run.stage - 1];
    let context = DecisionContext {
        scenario: &scenario.name,
        stage: run.stage,
    };
    match mode {
        Mode::Astar => match Baseline::Shortest.decide(set, run.stage as u64) {
            Some(d) => Ok(Ok(replanned(planner, scenario, set, &d, run, log)?)),
            None => Ok(Err(StageEnd::NoCandidate)),
        },
        Mode::Hybrid(reasoner) => {
            if set.candidates.is_empty() {
                // Nothing to choose from: the reasoner is not asked.
                return Ok(Err(StageEnd::NoCandidate));
            }
            let request = DecisionRequest {
                context,
                input: PromptInput {
                    scene: &scenario.scene,
                    context: scenario.context.as_deref(),
                    instruction: &stage.instruction,
                    candidates: set,
                },
            };
            let record = reasoner.decide(&request).await?;
            body.wait(record.latency_s);
            log.event(&Event::Decision {
                stage: run.stage,
                record: &record,
            })?;
            let decision = record.decision.clone();
            run.record = Some(record);
            match decision {
                Some(d) => Ok(Ok(replanned(planner, scenario, set, &d, run, log)?)),
                None => Ok(Err(StageEnd::Stopped)),
            }
        }
        Mode::Raw(waypointer) => {
            if goals.is_empty() {
                return Ok(Err(StageEnd::NoCandidate));
            }
            let request = RawRequest {
                context,
                scene: &scenario.scene,
                from: pose,
                goals,
                scenario_context: scenario.context.as_deref(),
                instruction: &stage.instruction,
                goal_tolerance_m: scenario.planner.goal_tolerance_m,
                candidates: set,
            };
            let plan = waypointer.plan(&request).await?;
            body.wait(plan.latency_s);
            log.event(&Event::RawPlan {
                stage: run.stage,
                record: &plan,
            })?;
            let chosen = match (&plan.waypoints_m, &plan.goal) {
                (Some(w), Some(goal)) => Ok(Chosen {
                    goal: goal.clone(),
                    path_m: std::iter::once(pose.position).chain(w.iter().copied()).collect(),
                    buffer_cells: None,
                }),
                _ => Err(StageEnd::NoPlan {
                    tries: plan.attempts.len(),
                    problem: plan.last_error().unwrap_or("no plan was proposed").to_string(),
                }),
            };
            run.raw = Some(plan);
            Ok(chosen)
        }
    }
}

fn track_point(pose: Pose2, t_s: f64) -> TrackPoint {
    TrackPoint {
        t_s,
        x_m: pose.position.x,
        y_m: pose.position.y,
        heading_rad: pose.heading_rad,
    }
}

/// Run every stage of `scenario` on `body`, getting paths by `mode` and writing every step to `log`.
pub async fn run_mission(
    scenario: &Scenario,
    mode: Mode<'_>,
    body: &mut dyn Body,
    log: &mut dyn EventSink,
) -> Result<MissionRun, MissionError> {
    // The goals may change between stages (a body that perceives them says so); obstacles do not.
    let mut current = scenario.clone();
    let mut planner = Planner::new(&scenario.scene);
    let mut reached: Vec<String> = Vec::new();
    let mut stages = Vec::new();
    log.event(&Event::RunStart {
        scenario: &scenario.name,
        mode: mode.name(),
        decider: mode.decider(),
        stages: scenario.mission.len(),
    })?;
    for (k, stage) in scenario.mission.iter().enumerate() {
        let number = k + 1;
        let pose = body.pose();
        log.event(&Event::StageStart {
            stage: number,
            instruction: &stage.instruction,
            pose: track_point(pose, body.time_s()),
        })?;
        if let Some(observed) = body.observed_goals() {
            current.scene.goals = observed;
        }
        let (scenario, scene) = (&current, &current.scene);
        let goals: Vec<&Goal> = scene.goals.iter().filter(|g| !reached.contains(&g.id)).collect();
        let set = plan_candidates(
            &mut planner,
            scene,
            &scenario.planner,
            pose.position,
            goals.clone(),
        );
        log.event(&Event::Candidates {
            stage: number,
            set: &set,
        })?;
        let mut run = StageRun::new(number);
        let chosen = choose(
            mode,
            &mut planner,
            scenario,
            &set,
            &goals,
            pose,
            body,
            &mut run,
            log,
        )
        .await?;
        run.end = match chosen {
            Err(end) => end,
            Ok(chosen) => {
                run.goal = Some(chosen.goal.clone());
                run.buffer_cells = chosen.buffer_cells;
                run.path_m = chosen.path_m;
                let mut replan = monitor_replanner(&mut planner, scenario, &run, &chosen.goal);
                execute(scenario, body, &mut run, &chosen.goal, log, &mut replan)?
            }
        };
        log.event(&Event::StageEnd {
            stage: number,
            t_s: body.time_s(),
            end: &run.end,
        })?;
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
        mode: mode.name().to_string(),
        decider: mode.decider().to_string(),
        stages,
        total_time_s: body.time_s(),
    })
}

/// Within this clearance of an obstacle or wall, metres, a re-plan after a monitor stop first steps
/// away from it.
const ESCAPE_WITHIN_M: f64 = 0.01;
/// How far that step goes, metres: beyond the follower's reach of a waypoint (2 cm), so that it is
/// walked, not counted reached where the robot stands.
const ESCAPE_STEP_M: f64 = 0.05;
/// Directions tried for it.
const ESCAPE_DIRECTIONS: usize = 16;

/// The footprint's clearance at `p` from the obstacles' real shapes and the arena's walls, metres.
fn clearance_m(scene: &Scene, p: Point2) -> f64 {
    let [w, h] = scene.arena.size_m;
    let walls = p.x.min(p.y).min(w - p.x).min(h - p.y);
    scene
        .obstacles
        .iter()
        .map(|o| o.shape.distance_to_point(p))
        .fold(walls, f64::min)
        - scene.robot.footprint.inscribed_radius_m()
}

/// Where a robot stopped at `from` within [`ESCAPE_WITHIN_M`] of something steps to first: of
/// [`ESCAPE_DIRECTIONS`] points [`ESCAPE_STEP_M`] away, the one with the most clearance, if that is
/// more than `from`'s (`None` when `from` has room, or no step gains any).
fn escape(scene: &Scene, from: Point2) -> Option<Point2> {
    let own = clearance_m(scene, from);
    if own > ESCAPE_WITHIN_M {
        return None;
    }
    (0..ESCAPE_DIRECTIONS)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / ESCAPE_DIRECTIONS as f64;
            from.plus(Point2::new(a.cos(), a.sin()).scale(ESCAPE_STEP_M))
        })
        .map(|p| (clearance_m(scene, p), p))
        .filter(|(c, _)| *c > own)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, p)| p)
}

/// How the stage re-plans after the collision monitor stopped the robot: the chosen goal from where it
/// stands (after a short step away from what it nearly touched), with the stage's buffer (the smallest
/// for a raw plan) and the keepouts of a decision whose re-planned path was executed.
fn monitor_replanner<'p>(
    planner: &'p mut Planner,
    scenario: &Scenario,
    run: &StageRun,
    goal: &str,
) -> impl FnMut(Point2) -> Option<Vec<Point2>> + 'p {
    let to = scenario.scene.goal(goal).map(|g| g.position);
    let buffer = run
        .buffer_cells
        .or_else(|| scenario.planner.buffers_cells.first().copied())
        .unwrap_or(0);
    let keepouts = run.executed_keepouts();
    let mut kept = (!keepouts.is_empty()).then(|| Planner::new(&kept_out_scene(&scenario.scene, keepouts)));
    let scene = scenario.scene.clone();
    move |from| {
        let to = to?;
        let p = kept.as_mut().unwrap_or(planner);
        let step = escape(&scene, from);
        let planned = p.plan(step.unwrap_or(from), to, buffer).ok()?.waypoints_m;
        Some(
            std::iter::once(from)
                .chain(step)
                .chain(planned.into_iter().skip(1))
                .collect(),
        )
    }
}

/// `next`'s track, distance and time after `total`'s, its outcome in place of `total`'s.
fn extend(total: &mut Execution, next: Execution) {
    let skip = usize::from(total.track.last() == next.track.first());
    total.track.extend(next.track.into_iter().skip(skip));
    total.distance_m += next.distance_m;
    total.time_s += next.time_s;
    total.reached = next.reached;
    total.collision = next.collision;
    total.blocked = next.blocked;
    total.stopped = next.stopped;
}

/// Check `run.path_m` and execute it, and each path `replan` gives from where the collision monitor
/// stops the robot: how the stage ends.
fn execute(
    scenario: &Scenario,
    body: &mut dyn Body,
    run: &mut StageRun,
    goal: &str,
    log: &mut dyn EventSink,
    replan: &mut dyn FnMut(Point2) -> Option<Vec<Point2>>,
) -> std::io::Result<StageEnd> {
    let scene = &scenario.scene;
    let (length_m, limit_m) = (
        limits::path_length_m(&run.path_m),
        limits::max_path_m(&scene.arena),
    );
    // Checked first: the collision check's cost grows with the length too.
    if length_m > limit_m {
        return Ok(StageEnd::TooLong { length_m, limit_m });
    }
    let mut path_m = run.path_m.clone();
    let mut total: Option<Execution> = None;
    let end = loop {
        let from = path_m[0];
        if let Some(collision) = first_collision(scene, from, &path_m[1..], scene.arena.resolution_m) {
            log.event(&Event::Unsafe {
                stage: run.stage,
                collision: &collision,
            })?;
            break StageEnd::Unsafe { collision };
        }
        log.event(&Event::Execute {
            stage: run.stage,
            goal,
            buffer_cells: run.buffer_cells,
            t_s: body.time_s(),
            path_m: &path_m,
        })?;
        let execution = follow(scenario, body, run.stage, &path_m[1..], log)?;
        let blocked = execution.blocked.clone();
        let t = match total.take() {
            Some(mut t) => {
                extend(&mut t, execution);
                t
            }
            None => execution,
        };
        let t = total.insert(t);
        let Some(hit) = blocked.filter(|_| t.collision.is_none()) else {
            break ended(t, goal, from, body, run.stage, log)?;
        };
        let at = body.pose().position;
        let next = if run.monitor_paths_m.len() < limits::MAX_MONITOR_REPLANS {
            replan(at)
        } else {
            None
        };
        log.event(&Event::Blocked {
            stage: run.stage,
            hit: &hit,
            at_m: at,
            replanned: next.is_some(),
        })?;
        match next {
            Some(p) => {
                run.monitor_paths_m.push(p.clone());
                path_m = p;
            }
            None => break StageEnd::Blocked { hit },
        }
    };
    run.execution = total;
    Ok(end)
}

/// Execute `path` on `body`, its pose samples going to the log as they are taken; a log error or a stop
/// request stops the robot.
fn follow(
    scenario: &Scenario,
    body: &mut dyn Body,
    stage: usize,
    path: &[Point2],
    log: &mut dyn EventSink,
) -> std::io::Result<Execution> {
    let mut failed: Option<std::io::Error> = None;
    let execution = body.execute(
        &scenario.scene,
        path,
        scenario.planner.goal_tolerance_m,
        &mut |pose| {
            if failed.is_none() {
                failed = log.event(&Event::Pose { stage, pose: *pose }).err();
            }
            if failed.is_some() || log.stop_requested() {
                Control::Stop
            } else {
                Control::Continue
            }
        },
    );
    match failed {
        Some(e) => Err(e),
        None => Ok(execution),
    }
}

/// How a stage whose execution `e` (from `from`) was not stopped by the monitor ends.
fn ended(
    e: &Execution,
    goal: &str,
    from: Point2,
    body: &dyn Body,
    stage: usize,
    log: &mut dyn EventSink,
) -> std::io::Result<StageEnd> {
    Ok(match (&e.collision, e.reached) {
        (Some(hit), _) => {
            let at = e.track.last().copied();
            log.event(&Event::Collision {
                stage,
                t_s: at.map_or(body.time_s(), |p| p.t_s),
                hit,
                at_m: at.map_or(from, |p| p.position()),
            })?;
            StageEnd::Collided { hit: hit.clone() }
        }
        (None, true) => StageEnd::Reached {
            goal: goal.to_string(),
        },
        (None, false) if e.stopped => StageEnd::Halted,
        (None, false) => StageEnd::Timeout,
    })
}
