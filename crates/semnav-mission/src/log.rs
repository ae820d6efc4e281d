//! The run log: one JSON object per line per event, in the order things happened, so that a run can be
//! followed, plotted and replayed (`semnav run --reasoner replay --replay LOG` answers from its
//! `decision` and `raw_plan` events). Every line has an `event` field naming its kind.
//!
//! Pose samples are written as the body takes them, at its sampling rate (the simulator: every 0.2 s of
//! robot time). The sink is also the run's observer: [`EventSink::stop_requested`] stops the robot.

use std::io::Write;

use serde::Serialize;

use semnav_core::candidates::CandidateSet;
use semnav_core::collision::{Collision, Hit};
use semnav_core::geometry::Point2;
use semnav_reason::decision::Keepout;
use semnav_reason::reasoner::DecisionRecord;

use crate::raw::RawPlan;
use crate::summary::RunSummary;
use crate::{StageEnd, TrackPoint};

/// One thing that happened in a run.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "event", rename_all = "snake_case")]
pub enum Event<'a> {
    /// The run begins.
    RunStart {
        /// Scenario name.
        scenario: &'a str,
        /// `astar`, `hybrid` or `raw`.
        mode: &'a str,
        /// Who decides (reasoner or waypointer name; `astar` for the planner alone).
        decider: &'a str,
        /// Stages in the mission.
        stages: usize,
    },
    /// A stage begins at the robot's current pose.
    StageStart {
        /// Stage number, from 1.
        stage: usize,
        /// The instruction.
        instruction: &'a str,
        /// Where the robot is, and the body time.
        pose: TrackPoint,
    },
    /// The planner's candidates from that pose.
    Candidates {
        /// Stage number.
        stage: usize,
        /// The candidates and what could not be planned.
        set: &'a CandidateSet,
    },
    /// A reasoner's decision, with every call it made.
    Decision {
        /// Stage number.
        stage: usize,
        /// The record.
        record: &'a DecisionRecord,
    },
    /// The raw mode's waypoints, with every call made for them.
    RawPlan {
        /// Stage number.
        stage: usize,
        /// The plan.
        record: &'a RawPlan,
    },
    /// The chosen candidate was re-planned with the chosen buffer and keepouts.
    Replan {
        /// Stage number.
        stage: usize,
        /// The goal.
        goal: &'a str,
        /// The candidate's buffer, cells.
        from_buffer_cells: u32,
        /// The chosen buffer, cells.
        buffer_cells: u32,
        /// The obstacles the decision gives a keepout of their own.
        #[serde(skip_serializing_if = "<[Keepout]>::is_empty")]
        keepouts: &'a [Keepout],
        /// Whether a path exists with it (if not, the candidate's own path is kept).
        planned: bool,
    },
    /// A path passed the safety check and the body starts walking it: the stage's path, then each one
    /// re-planned after the collision monitor stopped the robot.
    Execute {
        /// Stage number.
        stage: usize,
        /// The goal it leads to.
        goal: &'a str,
        /// The buffer it was planned with, cells (`None` for a raw plan).
        buffer_cells: Option<u32>,
        /// Body time, seconds.
        t_s: f64,
        /// The path, start included.
        path_m: &'a [Point2],
    },
    /// The path about to be executed failed the safety check; it is not executed.
    Unsafe {
        /// Stage number.
        stage: usize,
        /// What the check found.
        collision: &'a Collision,
    },
    /// The body's collision monitor stopped the robot short of a touch.
    Blocked {
        /// Stage number.
        stage: usize,
        /// What the next command would have touched.
        hit: &'a Hit,
        /// Where the robot stood.
        at_m: Point2,
        /// Whether a path on from there was planned (it is executed next).
        replanned: bool,
    },
    /// A pose sample of the executing robot.
    Pose {
        /// Stage number.
        stage: usize,
        /// The sample.
        #[serde(flatten)]
        pose: TrackPoint,
    },
    /// The body touched something.
    Collision {
        /// Stage number.
        stage: usize,
        /// Body time, seconds.
        t_s: f64,
        /// What.
        hit: &'a Hit,
        /// Where the robot was.
        at_m: Point2,
    },
    /// A stage ended.
    StageEnd {
        /// Stage number.
        stage: usize,
        /// Body time, seconds.
        t_s: f64,
        /// How.
        #[serde(flatten)]
        end: &'a StageEnd,
    },
    /// The run's summary and score, the log's last line.
    Summary {
        /// The summary.
        #[serde(flatten)]
        summary: &'a RunSummary,
    },
}

/// Where events go.
pub trait EventSink {
    /// Take one event.
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()>;
    /// Asked after every pose sample: `true` stops the robot where it is and ends the stage
    /// [`crate::StageEnd::Halted`].
    fn stop_requested(&mut self) -> bool {
        false
    }
}

/// No log.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoLog;

impl EventSink for NoLog {
    fn event(&mut self, _event: &Event<'_>) -> std::io::Result<()> {
        Ok(())
    }
}

/// A JSON-lines log: each event one line, flushed, so a run cut short keeps what happened.
#[derive(Debug)]
pub struct JsonLines<W: Write> {
    out: W,
}

impl<W: Write> JsonLines<W> {
    /// A log writing to `out`.
    pub fn new(out: W) -> Self {
        JsonLines { out }
    }

    /// The writer back.
    pub fn into_inner(self) -> W {
        self.out
    }
}

impl<W: Write> EventSink for JsonLines<W> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        serde_json::to_writer(&mut self.out, event)?;
        self.out.write_all(b"\n")?;
        self.out.flush()
    }
}

/// Events kept as JSON values (tests, and callers that want to look at a run's events afterwards).
#[derive(Debug, Default, Clone)]
pub struct Recorded {
    /// The events, in order.
    pub events: Vec<serde_json::Value>,
}

impl EventSink for Recorded {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        self.events.push(serde_json::to_value(event)?);
        Ok(())
    }
}
