//! What the reasoner tests share: an example scenario, its first stage's candidates, the request a
//! reasoner gets for that stage and the goal its decision goes to, a scripted yes/no scorer and its
//! answers on `two-stage.yaml` (whose goal labels must be asked about), and the check that a reasoner
//! whose scorer fails falls back.
#![allow(clippy::unwrap_used, dead_code)]

use std::path::Path;
use std::sync::{Arc, Mutex};

use async_trait::async_trait;

use semnav_core::candidates::{plan_from_start, CandidateSet};
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;
use semnav_reason::prompt::Prompt;
use semnav_reason::reasoner::{AskPolicy, BackendError, DecisionRecord, DecisionRequest, Fallback, Reasoner};
use semnav_reason::yesno::{FirstTokenScorer, FirstTokens};

/// `examples/NAME`, parsed.
pub fn example(name: &str) -> Scenario {
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name);
    scenario::load(&file, &ParseOptions::default()).unwrap()
}

/// The candidates of `s`'s first stage.
pub fn first_candidates(s: &Scenario) -> CandidateSet {
    let mut planner = Planner::new(&s.scene);
    plan_from_start(&mut planner, s)
}

/// The request of `s`'s first stage, choosing among `set`.
pub fn first_stage<'a>(s: &'a Scenario, set: &'a CandidateSet) -> DecisionRequest<'a> {
    DecisionRequest::of_stage(s, 1, set).unwrap()
}

/// `reasoner`'s record of `s`'s first stage, checked to have chosen a candidate to goal `goal`.
pub async fn first_stage_goes_to(reasoner: &dyn Reasoner, s: &Scenario, goal: &str) -> DecisionRecord {
    let set = first_candidates(s);
    let record = reasoner.decide(&first_stage(s, &set)).await.unwrap();
    let d = record.decision.as_ref().unwrap();
    assert_eq!(set.candidates[d.candidate].goal_id, goal, "{record:?}");
    record
}

/// The log-odds of yes to question `q` on `two-stage.yaml`'s first stage ("Collect the resource
/// first."): -1 that the mission says to stay away, 2 when `about_the_resource`, 0.4 for any other.
pub fn collect_the_resource(q: &str, about_the_resource: bool) -> Option<f64> {
    // The keep-away question: the object reasoner's, or the relevance reasoner's.
    let keep_away =
        q.ends_with("stay away from something?") || q.ends_with("ask the robot to avoid something?");
    Some(if keep_away {
        -1.0
    } else if about_the_resource {
        2.0
    } else {
        0.4
    })
}

/// Checks that the questions `seen` on `two-stage.yaml`'s first stage ask about the goal labelled
/// `resource` and, for calibration, about a blank goal.
pub fn asked_about_the_resource_and_a_blank_goal(seen: &[String]) {
    assert!(seen
        .iter()
        .any(|q| q.contains("One of the goals is the resource.\n")));
    assert!(
        seen.iter().any(|q| q.contains("One of the goals is a place.\n")),
        "the blank goal"
    );
}

/// Answers yes with log-odds `rule(prompt)`; remembers every prompt; fails when `rule` gives `None`.
pub struct Scripted {
    rule: fn(&str) -> Option<f64>,
    seen: Arc<Mutex<Vec<String>>>,
}

impl Scripted {
    /// A scorer answering by `rule`, and the prompts it will have seen.
    pub fn new(rule: fn(&str) -> Option<f64>) -> (Self, Arc<Mutex<Vec<String>>>) {
        let seen = Arc::new(Mutex::new(Vec::new()));
        (
            Scripted {
                rule,
                seen: seen.clone(),
            },
            seen,
        )
    }
}

#[async_trait]
impl FirstTokenScorer for Scripted {
    fn name(&self) -> &str {
        "scripted"
    }

    async fn first_tokens(&self, prompt: &Prompt) -> Result<FirstTokens, BackendError> {
        self.seen.lock().unwrap().push(prompt.user.clone());
        let odds = (self.rule)(&prompt.user).ok_or_else(|| BackendError::Failed("down".into()))?;
        Ok(FirstTokens {
            top: vec![("yes".into(), -0.1), ("no".into(), -0.1 - odds)],
            model: "scripted-model".into(),
            tokens: None,
        })
    }
}

/// Each call tried twice, then stop.
pub fn stop_after_two() -> AskPolicy {
    AskPolicy {
        max_attempts: 2,
        fallback: Fallback::Stop,
        ..AskPolicy::default()
    }
}

/// `reasoner`'s record of `toxic-spill.yaml`'s first stage when its scorer (built with
/// [`stop_after_two`]) always fails: no decision, no confidence, the `stop` fallback, two tries.
pub async fn falls_back_when_the_scorer_fails(reasoner: &dyn Reasoner) -> DecisionRecord {
    let s = example("toxic-spill.yaml");
    let set = first_candidates(&s);
    let record = reasoner.decide(&first_stage(&s, &set)).await.unwrap();
    assert_eq!(record.fallback, Some(Fallback::Stop));
    assert_eq!(record.decision, None);
    assert_eq!(record.confidence, None);
    assert_eq!(record.attempts.len(), 2, "tried twice");
    record
}
