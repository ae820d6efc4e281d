//! The likelihood-scoring reasoner (as in SayCan): instead of letting the model write an answer, write
//! every admissible answer (each candidate with each allowed buffer, in the layout the decision grammar
//! generates) and ask the model how likely it finds each after the decision prompt; the likeliest wins.
//! Valid by construction, and one call per decision.
//!
//! Small models are position-biased when scoring whole answers (the notes saw index 0 win almost
//! always); the record keeps every answer's score so that can be measured.

use std::time::Instant;

use async_trait::async_trait;

use semnav_core::candidates::CandidateSet;

use crate::decision::{Decision, DecisionSpace, MODE_CANDIDATE};
use crate::prompt::{render, Prompt, PromptError, PromptTemplates};
use crate::reasoner::{
    call_until_answered, AskPolicy, BackendError, DecisionRecord, DecisionRequest, Reasoner, TokenUsage,
    Transcript,
};

/// The log-likelihoods of some answers.
#[derive(Debug, Clone, PartialEq)]
pub struct Scores {
    /// One per answer, in the answers' order, natural log.
    pub log_likelihoods: Vec<f64>,
    /// The model that scored.
    pub model: String,
    /// Token usage, if reported.
    pub tokens: Option<TokenUsage>,
}

/// Anything that can score whole answers to a prompt.
#[async_trait]
pub trait AnswerScorer: Send + Sync {
    /// Short name for records.
    fn name(&self) -> &str;
    /// The log-likelihood of each of `answers` as the reply to `prompt`.
    async fn score(&self, prompt: &Prompt, answers: &[String]) -> Result<Scores, BackendError>;

    /// The log-likelihood of `answer` as the reply to each of `prompts`, in order (one answer's
    /// [`Scores`] each). By default one [`AnswerScorer::score`] call per prompt; a scorer that can
    /// decode prompts together does it in one.
    async fn score_after_each(&self, prompts: &[Prompt], answer: &str) -> Result<Vec<Scores>, BackendError> {
        let answer = [answer.to_string()];
        let mut all = Vec::with_capacity(prompts.len());
        for prompt in prompts {
            all.push(self.score(prompt, &answer).await?);
        }
        Ok(all)
    }
}

/// A decision as the decision grammar ([`crate::grammar::gbnf`] of the decision schema) writes it.
pub fn compact_answer(decision: &Decision) -> String {
    format!(
        r#"{{"mode": "{MODE_CANDIDATE}", "selected_candidate": {}, "buffer": {}}}"#,
        decision.candidate, decision.buffer_cells
    )
}

/// Every admissible decision of `space`, candidate by candidate, buffers ascending.
pub fn admissible(space: &DecisionSpace) -> Vec<Decision> {
    (0..space.candidates)
        .flat_map(|candidate| {
            space
                .buffers_cells
                .iter()
                .map(move |&buffer_cells| Decision::new(candidate, buffer_cells, None))
        })
        .collect()
}

/// The likelihood-scoring reasoner.
pub struct LikelihoodReasoner {
    name: String,
    scorer: Box<dyn AnswerScorer>,
    templates: PromptTemplates,
    policy: AskPolicy,
}

impl LikelihoodReasoner {
    /// A reasoner called `name` asking `scorer` with the decision prompt of `templates`.
    pub fn new(
        name: &str,
        scorer: Box<dyn AnswerScorer>,
        templates: PromptTemplates,
        policy: AskPolicy,
    ) -> Self {
        LikelihoodReasoner {
            name: name.to_string(),
            scorer,
            templates,
            policy,
        }
    }
}

#[async_trait]
impl Reasoner for LikelihoodReasoner {
    fn name(&self) -> &str {
        &self.name
    }

    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let started = Instant::now();
        let set: &CandidateSet = request.input.candidates;
        let prompt = render(&self.templates, &request.input)?;
        let options = admissible(&DecisionSpace::of(set));
        let answers: Vec<String> = options.iter().map(compact_answer).collect();
        let mut attempts = Vec::new();
        let scores = if options.is_empty() {
            None
        } else {
            call_until_answered(
                &self.policy,
                &format!("{} answers", answers.len()),
                &mut attempts,
                || self.scorer.score(&prompt, &answers),
                |s| (describe(&options, &s.log_likelihoods), s.tokens),
            )
            .await
        };
        let best = scores.as_ref().and_then(|s| {
            s.log_likelihoods
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))
                .map(|(k, _)| k)
        });
        let decided = best.map(|k| {
            let decision = Decision {
                reason: Some("the likeliest admissible answer".into()),
                ..options[k].clone()
            };
            (decision, None)
        });
        let transcript = Transcript {
            prompt,
            attempts,
            model: scores.map(|s| s.model),
        };
        let backend = self.scorer.name();
        Ok(transcript.record(&request.context, set, backend, &self.policy, decided, started))
    }
}

/// Every answer's log-likelihood, for the record: `candidate 0 buffer 0: -3.210; ...`.
fn describe(options: &[Decision], log_likelihoods: &[f64]) -> String {
    options
        .iter()
        .zip(log_likelihoods)
        .map(|(d, lp)| format!("candidate {} buffer {}: {lp:.3}", d.candidate, d.buffer_cells))
        .collect::<Vec<_>>()
        .join("; ")
}
