//! A run read back from its events: the run log's lines (or the same events out of a recording) turned
//! into the [`MissionRun`] they came from, each stage's candidates and the summary, so that a run can be
//! printed and drawn again after the fact. The execution's distance and motion time come from the
//! summary when the events have one, else from the pose samples.

use serde::Deserialize;

use semnav_core::candidates::CandidateSet;
use semnav_core::collision::Hit;
use semnav_core::geometry::Point2;
use semnav_reason::reasoner::DecisionRecord;

use crate::raw::RawPlan;
use crate::summary::RunSummary;
use crate::{Execution, MissionRun, StageEnd, StageRun, TrackPoint};

/// A run as its events tell it.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadRun {
    /// The run; its last stage has no end yet (it is [`StageEnd::Halted`]) when the events stop inside it.
    pub mission: MissionRun,
    /// The candidates offered at each stage's start, in stage order.
    pub candidates: Vec<CandidateSet>,
    /// The summary, if the events got that far.
    pub summary: Option<RunSummary>,
    /// The instructions, stage by stage, as the events have them.
    pub instructions: Vec<String>,
}

/// Events that are not a run's.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// An event is not one of the run log's, or is out of place.
    #[error("event {index} ({kind}): {message}")]
    Bad {
        /// Its position, from 0.
        index: usize,
        /// Its `event` field.
        kind: String,
        /// What is wrong.
        message: String,
    },
    /// The events do not start with the run's start.
    #[error("the events do not begin with a run_start event")]
    NoStart,
}

/// The run log's events as owned values (what [`crate::Event`] writes, read back).
#[derive(Deserialize)]
#[serde(tag = "event", rename_all = "snake_case")]
enum Line {
    RunStart {
        scenario: String,
        mode: String,
        decider: String,
    },
    StageStart {
        stage: usize,
        instruction: String,
    },
    Candidates {
        set: CandidateSet,
    },
    Decision {
        record: DecisionRecord,
    },
    RawPlan {
        record: RawPlan,
    },
    Replan {
        planned: bool,
    },
    Execute {
        goal: String,
        buffer_cells: Option<u32>,
        t_s: f64,
        path_m: Vec<Point2>,
    },
    Unsafe {},
    Blocked {
        hit: Hit,
    },
    Pose {
        #[serde(flatten)]
        pose: TrackPoint,
    },
    Collision {
        hit: Hit,
    },
    StageEnd {
        t_s: f64,
        #[serde(flatten)]
        end: StageEnd,
    },
    Summary {
        #[serde(flatten)]
        summary: RunSummary,
    },
}

/// The run `events` (the run log's lines as JSON values, in order) tell.
pub fn read_run(events: &[serde_json::Value]) -> Result<ReadRun, ReadError> {
    let mut read: Option<ReadRun> = None;
    let mut open: Option<(StageRun, f64)> = None;
    for (index, value) in events.iter().enumerate() {
        let bad = |message: String| ReadError::Bad {
            index,
            kind: value["event"].as_str().unwrap_or("?").to_string(),
            message,
        };
        let line = Line::deserialize(value).map_err(|e| bad(e.to_string()))?;
        let run = match (&mut read, &line) {
            (
                None,
                Line::RunStart {
                    scenario,
                    mode,
                    decider,
                },
            ) => {
                read = Some(ReadRun {
                    mission: MissionRun {
                        scenario: scenario.clone(),
                        mode: mode.clone(),
                        decider: decider.clone(),
                        stages: Vec::new(),
                        total_time_s: 0.0,
                    },
                    candidates: Vec::new(),
                    summary: None,
                    instructions: Vec::new(),
                });
                continue;
            }
            (None, _) => return Err(ReadError::NoStart),
            (Some(_), Line::RunStart { .. }) => return Err(bad("a second run_start".into())),
            (Some(run), _) => run,
        };
        match line {
            Line::RunStart { .. } => {}
            Line::StageStart { stage, instruction } => {
                if open.is_some() {
                    return Err(bad(format!("stage {stage} starts before the last one ended")));
                }
                run.instructions.push(instruction);
                open = Some((
                    StageRun {
                        end: StageEnd::Halted,
                        ..StageRun::new(stage)
                    },
                    0.0,
                ));
            }
            Line::Summary { summary } => run.summary = Some(summary),
            Line::StageEnd { t_s, end } => {
                let (mut stage, started_s) = open.take().ok_or_else(|| bad("outside a stage".into()))?;
                if let Some(e) = &mut stage.execution {
                    e.reached = matches!(end, StageEnd::Reached { .. });
                    e.stopped = matches!(end, StageEnd::Halted);
                    e.distance_m = walked_m(&e.track);
                    e.time_s = t_s - started_s;
                }
                stage.end = end;
                run.mission.total_time_s = t_s;
                run.mission.stages.push(stage);
            }
            line => {
                let Some((stage, started_s)) = open.as_mut() else {
                    return Err(bad("outside a stage".into()));
                };
                match line {
                    Line::Candidates { set } => run.candidates.push(set),
                    Line::Decision { record } => stage.record = Some(record),
                    Line::RawPlan { record } => stage.raw = Some(record),
                    Line::Replan { planned } => stage.replanned |= planned,
                    Line::Execute {
                        goal,
                        buffer_cells,
                        t_s,
                        path_m,
                    } => {
                        let execution = stage.execution.get_or_insert_with(|| {
                            *started_s = t_s;
                            Execution::default()
                        });
                        execution.blocked = None;
                        if stage.path_m.is_empty() {
                            stage.goal = Some(goal);
                            stage.buffer_cells = buffer_cells;
                            stage.path_m = path_m;
                        } else {
                            stage.monitor_paths_m.push(path_m);
                        }
                    }
                    Line::Pose { pose } => match &mut stage.execution {
                        Some(e) => e.track.push(pose),
                        None => return Err(bad("a pose sample before any path was executed".into())),
                    },
                    Line::Blocked { hit } => {
                        if let Some(e) = &mut stage.execution {
                            e.blocked = Some(hit);
                        }
                    }
                    Line::Collision { hit } => {
                        if let Some(e) = &mut stage.execution {
                            e.collision = Some(hit);
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    let mut read = read.ok_or(ReadError::NoStart)?;
    if let Some((mut stage, _)) = open {
        stage.end = StageEnd::Halted;
        read.mission.stages.push(stage);
    }
    if let Some(summary) = &read.summary {
        read.mission.total_time_s = summary.total_time_s;
        for (stage, s) in read.mission.stages.iter_mut().zip(&summary.stages) {
            if let Some(e) = &mut stage.execution {
                e.distance_m = s.walked_m.unwrap_or(e.distance_m);
                e.time_s = s.motion_time_s;
            }
        }
    }
    Ok(read)
}

/// The length of a track, metres.
fn walked_m(track: &[TrackPoint]) -> f64 {
    track
        .windows(2)
        .map(|w| w[0].position().distance(w[1].position()))
        .sum()
}
