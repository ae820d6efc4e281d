//! The confidence gate: a reasoner with a fixed small margin makes the decision go to the operator,
//! whose goal is taken; with nobody to answer the fallback decides; a sure decision passes as it is.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use std::sync::{Arc, Mutex};

use async_trait::async_trait;

use common::{example, first_candidates, first_stage};
use semnav_reason::confirm::{ConfidenceGate, Operator, Question};
use semnav_reason::decision::Decision;
use semnav_reason::prompt::PromptError;
use semnav_reason::reasoner::{Confidence, DecisionRecord, DecisionRequest, Fallback, Reasoner};

/// Always goal A's tightest candidate, `probability` likely right.
struct Unsure {
    probability: f64,
}

#[async_trait]
impl Reasoner for Unsure {
    fn name(&self) -> &str {
        "unsure"
    }

    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let candidates = &request.input.candidates.candidates;
        let c = candidates.iter().find(|c| c.goal_id == "A").unwrap();
        Ok(DecisionRecord {
            scenario: request.context.scenario.into(),
            stage: request.context.stage,
            backend: "fixed".into(),
            model: None,
            prompt: String::new(),
            attempts: Vec::new(),
            decision: Some(Decision::new(c.index, 10, None)),
            fallback: None,
            confidence: Some(Confidence {
                margin_nat: 0.05,
                probability: self.probability,
            }),
            asked: None,
            latency_s: 0.0,
        })
    }
}

/// Answers `answer`, remembering each question's goals and proposal.
struct Scripted {
    answer: Option<&'static str>,
    asked: Log,
}

impl Operator for Scripted {
    fn pick(&self, q: &Question<'_>) -> Option<String> {
        let goals = q.goals.iter().map(|(id, _)| id.to_string()).collect();
        self.asked.lock().unwrap().push((goals, q.proposed.to_string()));
        self.answer.map(Into::into)
    }
}

/// The questions an operator was asked: the goals offered and the one proposed.
type Log = Arc<Mutex<Vec<(Vec<String>, String)>>>;

/// The gate over a reasoner `probability` likely right, at 0.9; with an operator answering `answer`
/// if `operator`, else none.
fn gate(
    probability: f64,
    operator: Option<Option<&'static str>>,
    fallback: Fallback,
) -> (ConfidenceGate, Log) {
    let asked = Log::default();
    let operator = operator.map(|answer| {
        Box::new(Scripted {
            answer,
            asked: asked.clone(),
        }) as Box<dyn Operator>
    });
    (
        ConfidenceGate::new(Box::new(Unsure { probability }), 0.9, operator, fallback),
        asked,
    )
}

/// The gate's record of the first stage of the toxic-spill example, and its candidates.
async fn decide(gate: &ConfidenceGate) -> (DecisionRecord, semnav_core::candidates::CandidateSet) {
    let s = example("toxic-spill.yaml");
    let set = first_candidates(&s);
    let record = gate.decide(&first_stage(&s, &set)).await.unwrap();
    (record, set)
}

#[tokio::test]
async fn an_unsure_decision_goes_to_the_operator_whose_goal_is_taken() {
    let (gate, asked) = gate(0.55, Some(Some("B")), Fallback::Stop);
    let (record, set) = decide(&gate).await;
    assert_eq!(
        *asked.lock().unwrap(),
        vec![(vec!["A".to_string(), "B".to_string()], "A".to_string())]
    );
    let d = record.decision.unwrap();
    let chosen = &set.candidates[d.candidate];
    assert_eq!(
        (chosen.goal_id.as_str(), chosen.buffer_cells),
        ("B", 10),
        "the reasoner's buffer kept"
    );
    assert_eq!(record.fallback, None);
    let a = record.asked.unwrap();
    assert_eq!((a.proposed_goal.as_str(), a.answer.as_deref()), ("A", Some("B")));
    assert_eq!((a.probability, a.min_probability), (0.55, 0.9));
}

#[tokio::test]
async fn with_nobody_to_answer_the_fallback_decides_and_the_record_says_so() {
    let (nobody, _) = gate(0.55, None, Fallback::Stop);
    let (record, _) = decide(&nobody).await;
    assert_eq!(record.decision, None, "stop");
    assert_eq!(record.fallback, Some(Fallback::Stop));
    assert_eq!(record.asked.unwrap().answer, None);
    // An operator who names no goal is nobody: the safest fallback then.
    let (wrong, asked) = gate(0.55, Some(Some("Z")), Fallback::Safest);
    let (record, set) = decide(&wrong).await;
    assert_eq!(asked.lock().unwrap().len(), 1);
    assert_eq!(record.fallback, Some(Fallback::Safest));
    assert_eq!(record.decision, Fallback::Safest.decide(&set));
}

#[tokio::test]
async fn a_sure_decision_passes_unasked() {
    let (sure, asked) = gate(0.95, Some(Some("B")), Fallback::Stop);
    let (record, set) = decide(&sure).await;
    assert!(asked.lock().unwrap().is_empty());
    assert_eq!(record.asked, None);
    assert_eq!(set.candidates[record.decision.unwrap().candidate].goal_id, "A");
}
