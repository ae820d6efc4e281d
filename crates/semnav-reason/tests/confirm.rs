//! The confidence gate: a reasoner with a fixed small margin makes the decision go to the operator,
//! whose goal is taken; with nobody to answer the fallback decides; a sure decision passes as it is.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;
use std::sync::{Arc, Mutex};

use async_trait::async_trait;

use semnav_core::candidates::{plan_from_start, CandidateSet};
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;
use semnav_reason::confirm::{ConfidenceGate, Operator, Question};
use semnav_reason::decision::Decision;
use semnav_reason::prompt::{PromptError, PromptInput};
use semnav_reason::reasoner::{
    Confidence, DecisionContext, DecisionRecord, DecisionRequest, Fallback, Reasoner,
};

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
        let c = request
            .input
            .candidates
            .candidates
            .iter()
            .find(|c| c.goal_id == "A")
            .unwrap();
        Ok(DecisionRecord {
            scenario: request.context.scenario.into(),
            stage: request.context.stage,
            backend: "fixed".into(),
            model: None,
            prompt: String::new(),
            attempts: Vec::new(),
            decision: Some(Decision {
                candidate: c.index,
                buffer_cells: 10,
                reason: None,
            }),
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
    asked: Arc<Mutex<Vec<(Vec<String>, String)>>>,
}

impl Operator for Scripted {
    fn pick(&self, q: &Question<'_>) -> Option<String> {
        let goals = q.goals.iter().map(|(id, _)| id.to_string()).collect();
        self.asked.lock().unwrap().push((goals, q.proposed.to_string()));
        self.answer.map(Into::into)
    }
}

fn setup() -> (Scenario, CandidateSet) {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/toxic-spill.yaml");
    let s = scenario::load(&file, &ParseOptions::default()).unwrap();
    let mut planner = Planner::new(&s.scene);
    let set = plan_from_start(&mut planner, &s);
    (s, set)
}

async fn decide(gate: &ConfidenceGate, s: &Scenario, set: &CandidateSet) -> DecisionRecord {
    let request = DecisionRequest {
        context: DecisionContext {
            scenario: &s.name,
            stage: 1,
        },
        input: PromptInput {
            scene: &s.scene,
            context: s.context.as_deref(),
            instruction: &s.mission[0].instruction,
            candidates: set,
        },
    };
    gate.decide(&request).await.unwrap()
}

#[tokio::test]
async fn an_unsure_decision_goes_to_the_operator_whose_goal_is_taken() {
    let (s, set) = setup();
    let asked = Arc::new(Mutex::new(Vec::new()));
    let operator = Scripted {
        answer: Some("B"),
        asked: asked.clone(),
    };
    let gate = ConfidenceGate::new(
        Box::new(Unsure { probability: 0.55 }),
        0.9,
        Some(Box::new(operator)),
        Fallback::Stop,
    );
    let record = decide(&gate, &s, &set).await;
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
    let (s, set) = setup();
    let gate = ConfidenceGate::new(Box::new(Unsure { probability: 0.55 }), 0.9, None, Fallback::Stop);
    let record = decide(&gate, &s, &set).await;
    assert_eq!(record.decision, None, "stop");
    assert_eq!(record.fallback, Some(Fallback::Stop));
    assert_eq!(record.asked.unwrap().answer, None);
    // An operator who does not answer (or names no goal) is nobody: the safest fallback then.
    let operator = Scripted {
        answer: Some("Z"),
        asked: Arc::new(Mutex::new(Vec::new())),
    };
    let gate = ConfidenceGate::new(
        Box::new(Unsure { probability: 0.55 }),
        0.9,
        Some(Box::new(operator)),
        Fallback::Safest,
    );
    let record = decide(&gate, &s, &set).await;
    assert_eq!(record.fallback, Some(Fallback::Safest));
    assert_eq!(record.decision, Fallback::Safest.decide(&set));
}

#[tokio::test]
async fn a_sure_decision_passes_unasked() {
    let (s, set) = setup();
    let asked = Arc::new(Mutex::new(Vec::new()));
    let operator = Scripted {
        answer: Some("B"),
        asked: asked.clone(),
    };
    let gate = ConfidenceGate::new(
        Box::new(Unsure { probability: 0.95 }),
        0.9,
        Some(Box::new(operator)),
        Fallback::Stop,
    );
    let record = decide(&gate, &s, &set).await;
    assert!(asked.lock().unwrap().is_empty());
    assert_eq!(record.asked, None);
    assert_eq!(set.candidates[record.decision.unwrap().candidate].goal_id, "A");
}
