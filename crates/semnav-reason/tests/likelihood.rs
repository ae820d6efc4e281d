//! The likelihood-scoring reasoner with a scripted scorer: every admissible answer is scored once, the
//! likeliest wins, a failing scorer is retried and then falls back, and the record says so.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::Mutex;

use async_trait::async_trait;

mod common;

use common::{example, first_candidates, first_stage};
use semnav_reason::answer::parse_decision;
use semnav_reason::decision::DecisionSpace;
use semnav_reason::likelihood::{admissible, compact_answer, AnswerScorer, LikelihoodReasoner, Scores};
use semnav_reason::prompt::{Prompt, PromptTemplates};
use semnav_reason::reasoner::{AskPolicy, BackendError, Fallback, Reasoner};

/// Scores an answer by a fixed table of the substrings it contains; fails the first `failures` calls.
struct Table {
    favourite: String,
    failures: Mutex<u32>,
}

#[async_trait]
impl AnswerScorer for Table {
    fn name(&self) -> &str {
        "table"
    }

    async fn score(&self, _prompt: &Prompt, answers: &[String]) -> Result<Scores, BackendError> {
        let mut failures = self.failures.lock().unwrap();
        if *failures > 0 {
            *failures -= 1;
            return Err(BackendError::Failed("scripted failure".into()));
        }
        Ok(Scores {
            log_likelihoods: answers
                .iter()
                .map(|a| if *a == self.favourite { -1.0 } else { -5.0 })
                .collect(),
            model: "table-model".into(),
            tokens: None,
        })
    }
}

#[tokio::test]
async fn the_likeliest_admissible_answer_wins_and_failures_fall_back() {
    let s = example("toxic-spill.yaml");
    let set = first_candidates(&s);
    let space = DecisionSpace::of(&set);
    let options = admissible(&space);
    assert_eq!(options.len(), set.candidates.len() * space.buffers_cells.len());
    // Every admissible answer parses back to itself.
    for d in &options {
        assert_eq!(&parse_decision(&compact_answer(d), &space).unwrap(), d);
    }
    let request = first_stage(&s, &set);
    let favourite = options.last().unwrap().clone();
    let policy = AskPolicy {
        max_attempts: 2,
        fallback: Fallback::Stop,
        ..AskPolicy::default()
    };
    let scorer = Table {
        favourite: compact_answer(&favourite),
        failures: Mutex::new(1),
    };
    let reasoner =
        LikelihoodReasoner::new("likelihood", Box::new(scorer), PromptTemplates::default(), policy);
    let r = reasoner.decide(&request).await.unwrap();
    let d = r.decision.clone().unwrap();
    assert_eq!(
        (d.candidate, d.buffer_cells),
        (favourite.candidate, favourite.buffer_cells)
    );
    assert_eq!(r.attempts.len(), 2, "one failed call, one answer: {r:?}");
    assert!(r.attempts[0]
        .error
        .as_deref()
        .unwrap()
        .contains("scripted failure"));
    let scored = r.attempts[1].raw_answer.as_deref().unwrap();
    assert!(
        scored.contains(&format!(
            "candidate {} buffer {}: -1.000",
            favourite.candidate, favourite.buffer_cells
        )),
        "{scored}"
    );
    assert_eq!(
        (r.model.as_deref(), r.backend.as_str(), r.fallback),
        (Some("table-model"), "table", None)
    );
    assert!(r.prompt.contains(&s.mission[0].instruction));

    // A scorer that never answers: the fallback decides, and the record names it.
    let broken = Table {
        favourite: String::new(),
        failures: Mutex::new(u32::MAX),
    };
    let policy = AskPolicy {
        max_attempts: 3,
        fallback: Fallback::Safest,
        ..AskPolicy::default()
    };
    let r = LikelihoodReasoner::new("likelihood", Box::new(broken), PromptTemplates::default(), policy)
        .decide(&request)
        .await
        .unwrap();
    assert_eq!((r.attempts.len(), r.fallback), (3, Some(Fallback::Safest)));
    assert!(r.decision.is_some() && r.model.is_none());
}
