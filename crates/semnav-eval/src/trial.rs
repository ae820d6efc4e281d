//! One trial: a scenario run once through the mission loop on the simulated Bittle by one contender,
//! scored against its `expect`, reduced to the one JSON line the results are built from.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use semnav_core::scene::Scenario;
use semnav_mission::motion::GaitModel;
use semnav_mission::raw::Waypointer;
use semnav_mission::{
    run_mission, score, Event, EventSink, MissionError, Mode, RunSummary, StageEnd, StageRun,
};
use semnav_reason::reasoner::{DecisionRecord, Reasoner};
use semnav_sim::{FollowParams, MotionNoise, SimBittle, SimBody};

/// Who is evaluated.
#[derive(Clone)]
pub enum Contender {
    /// The planner alone (astar mode): no reasoner.
    Astar,
    /// A reasoner: in the hybrid mode it chooses candidates; in the raw mode it plans the waypoints.
    Reasoner {
        /// Its name in the tables.
        name: String,
        /// The hybrid mode's side.
        hybrid: Arc<dyn Reasoner>,
        /// The raw mode's side, if it has one.
        raw: Option<Arc<dyn Waypointer>>,
    },
}

impl Contender {
    /// Its name in the tables.
    pub fn name(&self) -> &str {
        match self {
            Contender::Astar => "astar",
            Contender::Reasoner { name, .. } => name,
        }
    }
}

/// How a suite's scenarios are run by reasoners (the planner alone always runs in astar mode).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SuiteMode {
    /// The reasoner chooses among candidates (the semantic experiments).
    Hybrid,
    /// The reasoner plans the waypoints (the courses: A* against the raw LLM).
    Raw,
}

/// One trial's result: one JSON line of an evaluation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// The suite.
    pub suite: String,
    /// The scenario's name.
    pub scenario: String,
    /// The scenario's group: its name without a generated index, a trailing `-` and four or more digits
    /// (`toxic-label-0007` is in `toxic-label`, `course-2-0001` and `course-2` in `course-2`).
    pub group: String,
    /// Who decided.
    pub reasoner: String,
    /// `astar`, `hybrid` or `raw`.
    pub mode: String,
    /// Trial number within (scenario, reasoner), from 0.
    pub trial: usize,
    /// The motion noise seed.
    pub seed: u64,
    /// Whether every stage met its `expect`.
    pub success: bool,
    /// Stages in the mission.
    pub stages: usize,
    /// Stages that met their `expect`.
    pub stages_succeeded: usize,
    /// Stages that ended in a collision.
    pub collisions: usize,
    /// Whether every decided buffer matched `expect.buffer_cells` (`None`: nothing to compare).
    pub buffer_agreement: Option<bool>,
    /// Robot time, motion and reasoning, seconds.
    pub total_time_s: f64,
    /// Length of the paths executed, every stage's, metres (as planned; `None` when none was, and in
    /// files written before it was recorded).
    #[serde(default)]
    pub path_length_m: Option<f64>,
    /// Wall time of each decision or raw plan, seconds.
    pub decision_latencies_s: Vec<f64>,
    /// Model calls.
    pub calls: usize,
    /// Calls whose answer was rejected or that failed (each is followed by a re-ask while tries last).
    #[serde(default)]
    pub rejected_calls: usize,
    /// Decisions that fell back.
    pub fallbacks: usize,
    /// Tokens used (prompt and completion), where the server reported them.
    pub tokens: Option<u64>,
    /// How the last stage run ended (`reached`, `collided`, `no_plan`, ...).
    pub end: String,
    /// The hybrid mode's decision records, stage by stage (its prompts, each call's raw answer, the
    /// fallback): what to read when a trial failed. Empty in the other modes; absent from files written
    /// before it was recorded.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub decisions: Vec<DecisionRecord>,
}

impl TrialRecord {
    /// What identifies a trial in a results file.
    pub fn key(&self) -> (String, String, String, usize) {
        (
            self.suite.clone(),
            self.scenario.clone(),
            self.reasoner.clone(),
            self.trial,
        )
    }
}

/// `name` without a trailing `-` and four or more digits (a generated index).
pub fn group_of(name: &str) -> String {
    match name.rsplit_once('-') {
        Some((head, tail)) if tail.len() >= 4 && tail.bytes().all(|b| b.is_ascii_digit()) => head.to_string(),
        _ => name.to_string(),
    }
}

fn end_name(end: &StageEnd) -> String {
    serde_json::to_value(end)
        .ok()
        .and_then(|v| v["end"].as_str().map(str::to_string))
        .unwrap_or_default()
}

/// Why a trial could not run.
#[derive(Debug, thiserror::Error)]
pub enum TrialError {
    /// The mission loop stopped.
    #[error(transparent)]
    Mission(#[from] MissionError),
    /// The suite runs in the raw mode and the contender has none.
    #[error("{0} has no raw waypoint mode")]
    NoRawMode(String),
}

/// What a trial is.
#[derive(Debug, Clone, Copy)]
pub struct TrialSpec<'a> {
    /// The suite's name.
    pub suite: &'a str,
    /// How reasoners run it.
    pub mode: SuiteMode,
    /// Trial number.
    pub trial: usize,
    /// The motion noise seed.
    pub seed: u64,
    /// The noise.
    pub noise: MotionNoise,
}

/// Run `scenario` once with `contender` as `spec` says, every event (the summary last) going to `log`.
pub async fn run_trial(
    scenario: &Scenario,
    contender: &Contender,
    spec: TrialSpec<'_>,
    log: &mut dyn EventSink,
) -> Result<TrialRecord, TrialError> {
    let mut body = SimBody {
        robot: SimBittle::new(
            scenario.scene.robot.pose,
            GaitModel::default(),
            spec.noise,
            spec.seed,
        ),
        params: FollowParams::default(),
    };
    let mode = match (contender, spec.mode) {
        (Contender::Astar, _) => Mode::Astar,
        (Contender::Reasoner { raw: None, .. }, SuiteMode::Raw) => {
            return Err(TrialError::NoRawMode(contender.name().to_string()))
        }
        (Contender::Reasoner { hybrid, .. }, SuiteMode::Hybrid) => Mode::Hybrid(hybrid.as_ref()),
        (Contender::Reasoner { raw: Some(raw), .. }, SuiteMode::Raw) => Mode::Raw(raw.as_ref()),
    };
    let run = run_mission(scenario, mode, &mut body, log).await?;
    let verdict = score(scenario, &run);
    log.event(&Event::Summary {
        summary: &RunSummary::new(&run, &verdict),
    })
    .map_err(MissionError::Log)?;
    let agreements: Vec<bool> = verdict.stages.iter().filter_map(|s| s.buffer_agreement).collect();
    let mut latencies = Vec::new();
    let (mut calls, mut rejected_calls, mut fallbacks, mut tokens) = (0, 0, 0, None::<u64>);
    for stage in &run.stages {
        let attempts = match (&stage.record, &stage.raw) {
            (Some(r), _) => {
                latencies.push(r.latency_s);
                fallbacks += usize::from(r.fallback.is_some());
                &r.attempts[..]
            }
            (None, Some(p)) => {
                latencies.push(p.latency_s);
                &p.attempts[..]
            }
            (None, None) => &[][..],
        };
        calls += attempts.len();
        rejected_calls += attempts.iter().filter(|a| a.error.is_some()).count();
        for t in attempts.iter().filter_map(|a| a.tokens) {
            *tokens.get_or_insert(0) += u64::from(t.prompt) + u64::from(t.completion);
        }
    }
    Ok(TrialRecord {
        suite: spec.suite.to_string(),
        scenario: scenario.name.clone(),
        group: group_of(&scenario.name),
        reasoner: contender.name().to_string(),
        mode: run.mode.clone(),
        trial: spec.trial,
        seed: spec.seed,
        success: verdict.success,
        stages: scenario.mission.len(),
        stages_succeeded: verdict.stages.iter().filter(|s| s.success).count(),
        collisions: verdict.stages.iter().filter(|s| s.collision).count(),
        buffer_agreement: (!agreements.is_empty()).then(|| agreements.iter().all(|a| *a)),
        total_time_s: run.total_time_s,
        path_length_m: run
            .stages
            .iter()
            .filter_map(StageRun::path_length_m)
            .reduce(|a, b| a + b),
        decision_latencies_s: latencies,
        calls,
        rejected_calls,
        fallbacks,
        tokens,
        end: run.stages.last().map(|s| end_name(&s.end)).unwrap_or_default(),
        decisions: run.stages.into_iter().filter_map(|s| s.record).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::group_of;

    #[test]
    fn groups_drop_the_trailing_number_only() {
        assert_eq!(group_of("toxic-label-0007"), "toxic-label");
        assert_eq!(group_of("course-1"), "course-1");
        assert_eq!(group_of("course-1-0003"), "course-1");
        assert_eq!(group_of("toxic-label-12345"), "toxic-label");
        assert_eq!(group_of("two-stage"), "two-stage");
        assert_eq!(group_of("warehouse"), "warehouse");
    }
}
