//! The run summary: per stage, what the score says (goal reached, collision, closest approach to each
//! `avoid` obstacle, buffer agreement) with the path length, the distance walked and the times; for the
//! run, the verdict and the total robot time. It is the run log's last line and what `semnav run --json`
//! prints.

use serde::{Deserialize, Serialize};

use crate::score::{MissionScore, StageScore};
use crate::{MissionRun, StageEnd};

/// One stage of a summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageSummary {
    /// The stage's score.
    #[serde(flatten)]
    pub score: StageScore,
    /// How it ended (`None`: it never ran, an earlier stage ended the mission).
    pub end: Option<StageEnd>,
    /// Length of the paths executed, metres (the re-planned ones after a monitor stop included).
    pub path_length_m: Option<f64>,
    /// Distance the robot walked, metres.
    pub walked_m: Option<f64>,
    /// Robot time spent moving, seconds.
    pub motion_time_s: f64,
    /// Time spent deciding (every call), seconds.
    pub reasoning_s: f64,
    /// Model calls made.
    pub calls: usize,
    /// Whether the decision was a fallback rather than an answer.
    pub fallback: bool,
}

/// A whole run, summarised.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSummary {
    /// Scenario name.
    pub scenario: String,
    /// `astar`, `hybrid` or `raw`.
    pub mode: String,
    /// Who decided.
    pub decider: String,
    /// Whether every stage succeeded.
    pub success: bool,
    /// Robot time at the end, motion and reasoning, seconds.
    pub total_time_s: f64,
    /// Per stage of the mission, run or not.
    pub stages: Vec<StageSummary>,
}

impl RunSummary {
    /// The summary of `run`, scored as `score`.
    pub fn new(run: &MissionRun, score: &MissionScore) -> Self {
        let stages = score
            .stages
            .iter()
            .map(|s| {
                let ran = run.stages.get(s.stage - 1);
                let execution = ran.and_then(|r| r.execution.as_ref());
                let record = ran.and_then(|r| r.record.as_ref());
                let raw = ran.and_then(|r| r.raw.as_ref());
                StageSummary {
                    score: s.clone(),
                    end: ran.map(|r| r.end.clone()),
                    path_length_m: ran.and_then(crate::StageRun::path_length_m),
                    walked_m: execution.map(|e| e.distance_m),
                    motion_time_s: execution.map_or(0.0, |e| e.time_s),
                    reasoning_s: record.map_or(0.0, |r| r.latency_s) + raw.map_or(0.0, |r| r.latency_s),
                    calls: record.map_or(0, |r| r.attempts.len()) + raw.map_or(0, |r| r.attempts.len()),
                    fallback: record.is_some_and(|r| r.fallback.is_some()),
                }
            })
            .collect();
        RunSummary {
            scenario: run.scenario.clone(),
            mode: run.mode.clone(),
            decider: run.decider.clone(),
            success: score.success,
            total_time_s: run.total_time_s,
            stages,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Execution;
    use semnav_core::geometry::Point2;

    #[test]
    fn a_summary_adds_lengths_and_times_and_reads_back() {
        let run = MissionRun {
            scenario: "s".into(),
            mode: "astar".into(),
            decider: "astar".into(),
            stages: vec![crate::StageRun {
                stage: 1,
                record: None,
                raw: None,
                goal: Some("A".into()),
                buffer_cells: Some(0),
                replanned: false,
                // A 3-4-5 triangle's legs: 7 m.
                path_m: vec![
                    Point2::new(0.0, 0.0),
                    Point2::new(3.0, 0.0),
                    Point2::new(3.0, 4.0),
                ],
                monitor_paths_m: Vec::new(),
                execution: Some(Execution {
                    reached: true,
                    collision: None,
                    blocked: None,
                    stopped: false,
                    track: Vec::new(),
                    distance_m: 7.25,
                    time_s: 100.0,
                }),
                end: StageEnd::Reached { goal: "A".into() },
            }],
            total_time_s: 100.0,
        };
        let score = MissionScore {
            stages: vec![
                StageScore {
                    stage: 1,
                    expected_goal: Some("A".into()),
                    reached_goal: Some("A".into()),
                    collision: false,
                    closest_approach_m: vec![],
                    avoid_ok: None,
                    buffer_agreement: None,
                    success: true,
                },
                StageScore {
                    stage: 2,
                    expected_goal: Some("B".into()),
                    reached_goal: None,
                    collision: false,
                    closest_approach_m: vec![],
                    avoid_ok: None,
                    buffer_agreement: None,
                    success: false,
                },
            ],
            success: false,
        };
        let summary = RunSummary::new(&run, &score);
        assert_eq!(summary.stages[0].path_length_m, Some(7.0));
        assert_eq!(summary.stages[0].walked_m, Some(7.25));
        assert_eq!(summary.stages[0].motion_time_s, 100.0);
        assert_eq!(summary.stages[1].end, None, "stage 2 never ran");
        assert!(!summary.success);
        let line = serde_json::to_string(&summary).unwrap();
        assert!(line.contains(r#""end":{"end":"reached","goal":"A"}"#), "{line}");
        let back: RunSummary = serde_json::from_str(&line).unwrap();
        assert_eq!(back, summary);
    }
}
