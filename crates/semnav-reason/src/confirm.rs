//! Stop and ask instead of acting on a coin flip: a reasoner whose decision is less likely to be right
//! than a threshold (by its record's [`Confidence`](crate::reasoner::Confidence)) hands the choice of
//! goal to an operator, and without one, or when the operator does not answer, applies the fallback. The record says what was
//! asked, the answer, and the fallback; so the run log and the ROS graph's `/decision` carry it.
//!
//! A decision without a confidence (a baseline, a single goal) is never gated.

use async_trait::async_trait;
use serde::{Deserialize, Serialize};

use semnav_core::candidates::CandidateSet;

use crate::decision::Decision;
use crate::prompt::PromptError;
use crate::reasoner::{DecisionRecord, DecisionRequest, Fallback, Reasoner};

/// What an operator is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct Question<'a> {
    /// The stage's instruction.
    pub instruction: &'a str,
    /// What the robot knows.
    pub context: Option<&'a str>,
    /// The goals to choose from: `(id, label)`.
    pub goals: Vec<(&'a str, Option<&'a str>)>,
    /// The goal the reasoner would have chosen.
    pub proposed: &'a str,
    /// How likely the reasoner's choice is right.
    pub probability: f64,
}

/// Someone who can choose a goal when the reasoner is unsure (a person at a terminal).
pub trait Operator: Send + Sync {
    /// The id of the goal to go to, or `None` when nobody answers.
    fn pick(&self, question: &Question<'_>) -> Option<String>;
}

/// What was asked of the operator and how it ended, in the decision record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Asked {
    /// The reasoner's probability of being right.
    pub probability: f64,
    /// The threshold it fell below.
    pub min_probability: f64,
    /// The goal the reasoner proposed.
    pub proposed_goal: String,
    /// The operator's goal, if one answered.
    pub answer: Option<String>,
}

/// A reasoner whose unsure decisions go to an operator, else to the fallback.
pub struct ConfidenceGate {
    inner: Box<dyn Reasoner>,
    min_probability: f64,
    operator: Option<Box<dyn Operator>>,
    fallback: Fallback,
}

impl ConfidenceGate {
    /// `inner`'s decisions, those less likely right than `min_probability` asked of `operator` (if
    /// any), else decided by `fallback`.
    pub fn new(
        inner: Box<dyn Reasoner>,
        min_probability: f64,
        operator: Option<Box<dyn Operator>>,
        fallback: Fallback,
    ) -> Self {
        ConfidenceGate {
            inner,
            min_probability,
            operator,
            fallback,
        }
    }
}

/// The candidate to `goal` at `buffer_cells` if there is one, else its tightest.
fn to_goal(set: &CandidateSet, goal: &str, buffer_cells: u32) -> Option<Decision> {
    let of_goal = || set.candidates.iter().filter(|c| c.goal_id == goal);
    of_goal()
        .find(|c| c.buffer_cells == buffer_cells)
        .or_else(|| of_goal().next())
        .map(|c| {
            Decision::new(
                c.index,
                c.buffer_cells,
                Some(format!("goal {goal}: the operator's choice")),
            )
        })
}

#[async_trait]
impl Reasoner for ConfidenceGate {
    fn name(&self) -> &str {
        self.inner.name()
    }

    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let mut record = self.inner.decide(request).await?;
        let set = request.input.candidates;
        let (Some(confidence), Some(decision)) = (record.confidence, record.decision.clone()) else {
            return Ok(record);
        };
        if confidence.probability >= self.min_probability {
            return Ok(record);
        }
        let proposed = set.candidates[decision.candidate].goal_id.clone();
        let goals = set
            .tightest_per_goal()
            .into_iter()
            .map(|c| (c.goal_id.as_str(), c.goal_label.as_deref()))
            .collect();
        let question = Question {
            instruction: request.input.instruction,
            context: request.input.context,
            goals,
            proposed: &proposed,
            probability: confidence.probability,
        };
        let answer = self
            .operator
            .as_ref()
            .and_then(|o| o.pick(&question))
            .filter(|goal| set.candidates.iter().any(|c| &c.goal_id == goal));
        record.decision = match &answer {
            Some(goal) => to_goal(set, goal, decision.buffer_cells),
            None => {
                record.fallback = Some(self.fallback);
                self.fallback.decide(set)
            }
        };
        record.asked = Some(Asked {
            probability: confidence.probability,
            min_probability: self.min_probability,
            proposed_goal: proposed,
            answer,
        });
        Ok(record)
    }
}
