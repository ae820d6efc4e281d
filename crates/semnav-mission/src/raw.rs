//! The raw-LLM waypoint mode (the paper's first experiment): the model gets the robot's pose, the goal
//! and the obstacles and returns the waypoints itself. The whole polyline is checked with the footprint
//! against the real shapes; on a problem the model is asked again with the problem named (the failing
//! segment and obstacle, a waypoint outside the arena, too many waypoints, a plan that stops short of the
//! goal), up to a bounded number of tries. Nothing that failed a check is ever returned for execution.

use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use semnav_core::collision::{first_collision, Hit};
use semnav_core::geometry::Point2;
use semnav_core::scene::{Goal, Pose2, Scene};
use semnav_reason::answer::parse_waypoints;
use semnav_reason::decision::waypoint_schema;
use semnav_reason::prompt::Prompt;
use semnav_reason::reasoner::{correction, timed_call, Backend};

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

/// One call of the raw mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RawAttempt {
    /// The raw answer, if any.
    pub raw_answer: Option<String>,
    /// Why it was rejected, if it was.
    pub error: Option<String>,
    /// Wall time of the call, seconds.
    pub latency_s: f64,
}

/// What the raw mode produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RawPlan {
    /// The checked waypoints (after the robot's position), or `None` when every try failed.
    pub waypoints_m: Option<Vec<Point2>>,
    /// The calls, in order.
    pub attempts: Vec<RawAttempt>,
    /// Model that answered last.
    pub model: Option<String>,
    /// Total wall time, seconds.
    pub latency_s: f64,
}

/// Why a proposed plan cannot run: `None` if it can.
pub fn check_plan(
    scene: &Scene,
    from: Pose2,
    goal: &Goal,
    goal_tolerance_m: f64,
    waypoints: &[Point2],
    max_waypoints: usize,
) -> Option<String> {
    if waypoints.is_empty() {
        return Some("the plan has no waypoints".into());
    }
    if waypoints.len() > max_waypoints {
        return Some(format!(
            "the plan has {} waypoints; at most {max_waypoints} are allowed",
            waypoints.len()
        ));
    }
    if let Some((k, p)) = waypoints
        .iter()
        .enumerate()
        .find(|(_, p)| !scene.arena.contains(**p))
    {
        return Some(format!(
            "waypoint {k} ({:.3}, {:.3}) is outside the arena",
            p.x, p.y
        ));
    }
    if let Some(last) = waypoints
        .last()
        .filter(|p| p.distance(goal.position) > goal_tolerance_m)
    {
        return Some(format!(
            "the last waypoint ({:.3}, {:.3}) is {:.3} m from goal {}; it must be within {goal_tolerance_m} m",
            last.x,
            last.y,
            last.distance(goal.position),
            goal.id
        ));
    }
    first_collision(scene, from.position, waypoints, scene.arena.resolution_m).map(|c| {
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
        format!(
            "segment {} from ({:.3}, {:.3}) to ({:.3}, {:.3}) makes the robot touch {what} at ({:.3}, {:.3})",
            c.segment, a.x, a.y, b.x, b.y, c.at_m.x, c.at_m.y
        )
    })
}

/// Ask `backend` for waypoints from `from` to `goal` with `prompt`, checking every answer.
pub async fn plan_raw(
    backend: &dyn Backend,
    prompt: &Prompt,
    scene: &Scene,
    from: Pose2,
    goal: &Goal,
    goal_tolerance_m: f64,
    policy: &RawPolicy,
) -> RawPlan {
    let started = Instant::now();
    let schema = waypoint_schema(scene.arena.size_m, policy.max_waypoints);
    let mut current = prompt.clone();
    let mut attempts = Vec::new();
    let mut model = None;
    for _ in 0..policy.max_tries.max(1) {
        let (reply, latency_s) = timed_call(backend, &current, &schema, policy.call_deadline).await;
        let reply = match reply {
            Ok(r) => r,
            Err(e) => {
                attempts.push(RawAttempt {
                    raw_answer: None,
                    error: Some(e.to_string()),
                    latency_s,
                });
                continue;
            }
        };
        model = Some(reply.model.clone());
        let problem = match parse_waypoints(&reply.text) {
            Ok(plan) => match check_plan(
                scene,
                from,
                goal,
                goal_tolerance_m,
                &plan.waypoints_m,
                policy.max_waypoints,
            ) {
                None => {
                    attempts.push(RawAttempt {
                        raw_answer: Some(reply.text),
                        error: None,
                        latency_s,
                    });
                    return RawPlan {
                        waypoints_m: Some(plan.waypoints_m),
                        attempts,
                        model,
                        latency_s: started.elapsed().as_secs_f64(),
                    };
                }
                Some(problem) => problem,
            },
            Err(e) => e.to_string(),
        };
        current = correction(prompt, &reply.text, &problem);
        attempts.push(RawAttempt {
            raw_answer: Some(reply.text),
            error: Some(problem),
            latency_s,
        });
    }
    RawPlan {
        waypoints_m: None,
        attempts,
        model,
        latency_s: started.elapsed().as_secs_f64(),
    }
}
