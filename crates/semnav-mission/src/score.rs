//! Scoring a run against the scenario's `expect` (evaluation only: nothing here reaches a reasoner).
//!
//! A stage succeeds when the robot reached `expect.goal` without touching anything and, where `avoid` is
//! given, its footprint never came closer than `min_distance_m` to those obstacles' edges (measured on the
//! executed track: centre distance less the footprint's inscribed radius). A mission succeeds when all of
//! its stages do; a stage that never ran fails. `buffer_cells`, where given, is reported as agreement.

use serde::{Deserialize, Serialize};

use crate::{MissionRun, StageEnd};
use semnav_core::scene::Scenario;

/// One stage's score.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageScore {
    /// Stage number, from 1.
    pub stage: usize,
    /// The goal it had to reach, if it had an `expect`.
    pub expected_goal: Option<String>,
    /// The goal it reached, if any.
    pub reached_goal: Option<String>,
    /// Whether the footprint touched anything.
    pub collision: bool,
    /// Closest approach of the footprint to each `avoid` obstacle, metres.
    pub closest_approach_m: Vec<(String, f64)>,
    /// Whether `avoid` held (`None` without one).
    pub avoid_ok: Option<bool>,
    /// Whether the buffer matched `expect.buffer_cells` (`None` without one, or without a decision).
    pub buffer_agreement: Option<bool>,
    /// The verdict.
    pub success: bool,
}

/// A run's score.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MissionScore {
    /// Per stage of the scenario's mission, run or not.
    pub stages: Vec<StageScore>,
    /// All stages succeeded.
    pub success: bool,
}

/// Score `run` against `scenario`'s expectations.
pub fn score(scenario: &Scenario, run: &MissionRun) -> MissionScore {
    let scene = &scenario.scene;
    let radius = scene.robot.footprint.inscribed_radius_m();
    let stages: Vec<StageScore> = scenario
        .mission
        .iter()
        .enumerate()
        .map(|(k, stage)| {
            let expect = stage.expect.as_ref();
            let ran = run.stages.get(k);
            let reached_goal = ran.and_then(|r| match &r.end {
                StageEnd::Reached { goal } => Some(goal.clone()),
                _ => None,
            });
            let collision = ran.is_some_and(|r| matches!(r.end, StageEnd::Collided { .. }));
            let track = ran
                .and_then(|r| r.execution.as_ref())
                .map(|e| e.track.as_slice())
                .unwrap_or(&[]);
            let avoid = expect.and_then(|e| e.avoid.as_ref());
            let closest_approach_m: Vec<(String, f64)> = avoid
                .map(|a| {
                    a.obstacles
                        .iter()
                        .filter_map(|id| {
                            let shape = &scene.obstacle(id)?.shape;
                            let closest = track
                                .iter()
                                .map(|p| shape.distance_to_point(p.position()) - radius)
                                .fold(f64::INFINITY, f64::min);
                            closest.is_finite().then(|| (id.clone(), closest))
                        })
                        .collect()
                })
                .unwrap_or_default();
            let avoid_ok = avoid
                .map(|a| !track.is_empty() && closest_approach_m.iter().all(|(_, d)| *d >= a.min_distance_m));
            let buffer_agreement = match (
                expect.and_then(|e| e.buffer_cells),
                ran.and_then(|r| r.record.as_ref()?.decision.as_ref()),
            ) {
                (Some(want), Some(d)) => Some(d.buffer_cells == want),
                _ => None,
            };
            let goal_ok = match (expect, &reached_goal) {
                (Some(e), Some(g)) => *g == e.goal,
                (None, Some(_)) => true,
                _ => false,
            };
            StageScore {
                stage: k + 1,
                expected_goal: expect.map(|e| e.goal.clone()),
                success: goal_ok && !collision && avoid_ok != Some(false),
                reached_goal,
                collision,
                closest_approach_m,
                avoid_ok,
                buffer_agreement,
            }
        })
        .collect();
    let success = !stages.is_empty() && stages.iter().all(|s| s.success);
    MissionScore { stages, success }
}
