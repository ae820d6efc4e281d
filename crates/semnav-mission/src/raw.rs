//! The raw-LLM waypoint mode (the paper's first experiment): the model gets the robot's pose, the goals
//! and the obstacles and returns the waypoints itself. The whole polyline is checked with the footprint
//! against the real shapes; on a problem the model is asked again with the problem named (the failing
//! segment and obstacle, a waypoint outside the arena, too many waypoints, a plan that stops short of a
//! goal), up to a bounded number of tries. Nothing that failed a check is ever returned for execution.
//!
//! A [`Waypointer`] is whatever proposes the waypoints: a model ([`ModelWaypointer`]) or a model-free
//! [`Baseline`], which hands in the path of the candidate it would choose (so the raw pipeline can run,
//! and be compared, without a model).

use std::time::{Duration, Instant};

use async_trait::async_trait;
use serde::{Deserialize, Serialize};

use semnav_core::candidates::CandidateSet;
use semnav_core::collision::{first_collision, Hit};
use semnav_core::geometry::Point2;
use semnav_core::scene::{Goal, Pose2, Scene};
use semnav_reason::answer::parse_waypoints;
use semnav_reason::baseline::{call_of, Baseline};
use semnav_reason::decision::waypoint_schema;
use semnav_reason::prompt::{render_raw, PromptError, RawInput};
use semnav_reason::reasoner::{ask_until_valid, Asked, Attempt, Backend, DecisionContext};

/// Limits of the raw mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RawPolicy {
    /// Most waypoints in a plan.
    pub max_waypoints: usize,
    /// Calls at most, the first included.
    pub max_tries: u32,
    /// Deadline of each call.
    pub call_deadline: Duration,
}

impl Default for RawPolicy {
    fn default() -> Self {
        RawPolicy {
            max_waypoints: 12,
            max_tries: 3,
            call_deadline: Duration::from_secs(120),
        }
    }
}

/// What the raw mode produced for one stage, written whole to the run log.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RawPlan {
    /// Scenario name.
    pub scenario: String,
    /// Stage number, from 1.
    pub stage: usize,
    /// Who proposed the waypoints (backend or baseline name).
    pub source: String,
    /// Model that answered last, if any did.
    pub model: Option<String>,
    /// The checked waypoints (after the robot's position), or `None` when every try failed.
    pub waypoints_m: Option<Vec<Point2>>,
    /// The goal the checked plan ends at.
    pub goal: Option<String>,
    /// The calls, in order (none for a baseline).
    pub attempts: Vec<Attempt>,
    /// Total wall time, seconds.
    pub latency_s: f64,
}

impl RawPlan {
    /// Why the last try failed, if it did.
    pub fn last_error(&self) -> Option<&str> {
        self.attempts.last().and_then(|a| a.error.as_deref())
    }
}

/// Check a proposed plan: the goal it ends at, or why it cannot run.
pub fn check_plan(
    scene: &Scene,
    from: Pose2,
    goals: &[&Goal],
    goal_tolerance_m: f64,
    waypoints: &[Point2],
    max_waypoints: usize,
) -> Result<String, String> {
    let Some(last) = waypoints.last() else {
        return Err("the plan has no waypoints".into());
    };
    if waypoints.len() > max_waypoints {
        return Err(format!(
            "the plan has {} waypoints; at most {max_waypoints} are allowed",
            waypoints.len()
        ));
    }
    if let Some((k, p)) = waypoints
        .iter()
        .enumerate()
        .find(|(_, p)| !scene.arena.contains(**p))
    {
        return Err(format!(
            "waypoint {k} ({:.3}, {:.3}) is outside the arena",
            p.x, p.y
        ));
    }
    let nearest = goals
        .iter()
        .min_by(|a, b| last.distance(a.position).total_cmp(&last.distance(b.position)))
        .ok_or("there is no goal to reach")?;
    let off_m = last.distance(nearest.position);
    if off_m > goal_tolerance_m {
        return Err(format!(
            "the last waypoint ({:.3}, {:.3}) is {off_m:.3} m from goal {}, the nearest; it must be within {goal_tolerance_m} m of a goal",
            last.x, last.y, nearest.id
        ));
    }
    match first_collision(scene, from.position, waypoints, scene.arena.resolution_m) {
        None => Ok(nearest.id.clone()),
        Some(c) => {
            let a = if c.segment == 0 {
                from.position
            } else {
                waypoints[c.segment - 1]
            };
            let b = waypoints[c.segment];
            let what = match &c.hit {
                Hit::Obstacle { id } => format!("obstacle {id}"),
                Hit::ArenaEdge => "the arena's edge".to_string(),
            };
            Err(format!(
                "segment {} from ({:.3}, {:.3}) to ({:.3}, {:.3}) makes the robot touch {what} at ({:.3}, {:.3})",
                c.segment, a.x, a.y, b.x, b.y, c.at_m.x, c.at_m.y
            ))
        }
    }
}

/// One stage's waypoints to propose: what a waypointer may see (never how the stage is scored).
#[derive(Debug, Clone, Copy)]
pub struct RawRequest<'a> {
    /// Scenario name and stage number, for the record.
    pub context: DecisionContext<'a>,
    /// The world.
    pub scene: &'a Scene,
    /// Where the robot is.
    pub from: Pose2,
    /// The goals not reached yet.
    pub goals: &'a [&'a Goal],
    /// The scenario's context.
    pub scenario_context: Option<&'a str>,
    /// This stage's instruction.
    pub instruction: &'a str,
    /// How close to a goal the last waypoint must be, metres.
    pub goal_tolerance_m: f64,
    /// The planner's candidates from `from`: for model-free waypointers only; a model in the raw mode
    /// is never shown them.
    pub candidates: &'a CandidateSet,
}

/// Whatever proposes the raw mode's waypoints.
#[async_trait]
pub trait Waypointer: Send + Sync {
    /// Short name for records.
    fn name(&self) -> &str;
    /// Propose and check waypoints for `request`.
    async fn plan(&self, request: &RawRequest<'_>) -> Result<RawPlan, PromptError>;
}

/// Ask `backend` for waypoints for `request` with the prompt `template` renders, checking every answer.
pub async fn plan_raw(
    backend: &dyn Backend,
    template: &str,
    request: &RawRequest<'_>,
    policy: &RawPolicy,
) -> Result<RawPlan, PromptError> {
    let started = Instant::now();
    let prompt = render_raw(
        template,
        &RawInput {
            scene: request.scene,
            from: request.from,
            goals: request.goals,
            context: request.scenario_context,
            instruction: request.instruction,
            max_waypoints: policy.max_waypoints,
        },
    )?;
    let schema = waypoint_schema(request.scene.arena.size_m, policy.max_waypoints);
    let Asked {
        value,
        attempts,
        model,
    } = ask_until_valid(
        backend,
        &prompt,
        &schema,
        policy.max_tries,
        policy.call_deadline,
        |text| {
            let plan = parse_waypoints(text).map_err(|e| e.to_string())?;
            let goal = check_plan(
                request.scene,
                request.from,
                request.goals,
                request.goal_tolerance_m,
                &plan.waypoints_m,
                policy.max_waypoints,
            )?;
            Ok((plan.waypoints_m, goal))
        },
    )
    .await;
    let (waypoints_m, goal) = value.unzip();
    Ok(RawPlan {
        scenario: request.context.scenario.to_string(),
        stage: request.context.stage,
        source: backend.name().to_string(),
        model,
        waypoints_m,
        goal,
        attempts,
        latency_s: started.elapsed().as_secs_f64(),
    })
}

/// A model asked for waypoints.
pub struct ModelWaypointer {
    /// The model.
    pub backend: Box<dyn Backend>,
    /// The prompt template ([`semnav_reason::prompt::DEFAULT_RAW_TEMPLATE`] by default).
    pub template: String,
    /// Limits.
    pub policy: RawPolicy,
}

#[async_trait]
impl Waypointer for ModelWaypointer {
    fn name(&self) -> &str {
        self.backend.name()
    }

    async fn plan(&self, request: &RawRequest<'_>) -> Result<RawPlan, PromptError> {
        plan_raw(self.backend.as_ref(), &self.template, request, &self.policy).await
    }
}

/// A baseline proposes the path of the candidate it would choose, checked like any plan (with no limit
/// on its number of waypoints, which is a limit for models).
#[async_trait]
impl Waypointer for Baseline {
    fn name(&self) -> &str {
        Baseline::name(self)
    }

    async fn plan(&self, request: &RawRequest<'_>) -> Result<RawPlan, PromptError> {
        let started = Instant::now();
        let call = call_of(request.context.scenario, request.context.stage);
        let checked = Baseline::decide(self, request.candidates, call)
            .map(|d| request.candidates.candidates[d.candidate].waypoints_m[1..].to_vec())
            .and_then(|w| {
                check_plan(
                    request.scene,
                    request.from,
                    request.goals,
                    request.goal_tolerance_m,
                    &w,
                    w.len(),
                )
                .ok()
                .map(|goal| (w, goal))
            });
        let (waypoints_m, goal) = checked.unzip();
        Ok(RawPlan {
            scenario: request.context.scenario.to_string(),
            stage: request.context.stage,
            source: Baseline::name(self).to_string(),
            model: None,
            waypoints_m,
            goal,
            attempts: Vec::new(),
            latency_s: started.elapsed().as_secs_f64(),
        })
    }
}
