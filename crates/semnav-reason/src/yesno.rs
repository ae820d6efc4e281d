//! The decomposed yes/no reasoner: instead of asking a small model to pick an index from a list, ask
//! short questions per goal with that goal's surroundings in plain words, and compare the likelihoods of
//! "yes"; then one question on the buffer for the chosen goal. The decision is valid by construction
//! (only existing candidates can come out), and one question per goal cannot favour a list position.
//!
//! Each goal is asked twice, "does going to goal B satisfy the mission?" and "... go against the
//! mission?", and scored by the first log-odds of yes less the second's: a small model's leaning to
//! answer yes to a wording, or about a goal letter, cancels. Measured with Qwen2.5-Coder-1.5B on 60
//! generated two-goal scenarios (toxic, battery, crowded; labelled and described): 56/60 with the pair,
//! 51-53/60 with the first question alone. The buffer question asks only whether the mission asks for
//! distance from obstacles: 21/21 on sequential second stages, where a question about the path's
//! clearance and extra length was answered yes every time (11/21).
//!
//! The questions are compact: no "Answer yes or no." (the system message says it), and the buffer
//! question opens with what the robot knows and the mission, as the goal questions do, so the model's
//! cache holds that much of it. A goal's label is a sentence of its own ("Goal B is the charging
//! dock."). On `semnav eval semantic sequential --trials 20 --reasoner local --jobs 1 --seed 1`, in one
//! session: toxic 85 %, battery 75 % (label 10/10, description 5/10), crowded and sequential 100 %, buffer
//! agreement 100 %, latency p50 3.16 s on toxic; the compact wording with the label in brackets: battery
//! 70 % (9/10, 5/10), the rest the same; the longer wording before it: toxic 60 %, battery 75 %, crowded
//! and sequential 100 %, p50 4.07 s on toxic.
//!
//! Any [`FirstTokenScorer`] can answer (the OpenAI-compatible backend with `logprobs`; an embedded model
//! later). Each question is one [`Attempt`] in the record, its raw answer the yes and no log
//! probabilities.

use std::time::Instant;

use async_trait::async_trait;
use minijinja::context;

use semnav_core::candidates::{Candidate, CandidateSet};

use crate::decision::Decision;
use crate::prompt::{render_template, Prompt, PromptError};
use crate::reasoner::{
    call_until_answered, prompt_text, AskPolicy, Attempt, BackendError, DecisionRecord, DecisionRequest,
    Reasoner, TokenUsage,
};

/// The goal question's template.
pub const GOAL_TEMPLATE: &str = include_str!("../templates/yesno_goal.j2");
/// The goal question's negated twin.
pub const GOAL_AGAINST_TEMPLATE: &str = include_str!("../templates/yesno_goal_against.j2");
/// The buffer question's template.
pub const BUFFER_TEMPLATE: &str = include_str!("../templates/yesno_buffer.j2");
/// The system message of every question.
pub const SYSTEM: &str =
    "You are the decision module of a small four-legged robot. Answer with one word: yes or no.";

/// The most likely first tokens of an answer.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstTokens {
    /// `(token, log probability)`, most likely first.
    pub top: Vec<(String, f64)>,
    /// The model that answered.
    pub model: String,
    /// Token usage, if reported.
    pub tokens: Option<TokenUsage>,
}

impl FirstTokens {
    /// Log-odds of yes against no: the log-sum of the listed tokens that read `yes` (any case, spaces
    /// trimmed) less that of `no`. A word not listed counts as one nat below the least likely listed token.
    pub fn yes_log_odds(&self) -> f64 {
        let floor = self.top.iter().map(|(_, lp)| *lp).fold(f64::INFINITY, f64::min) - 1.0;
        let word = |w: &str| {
            let lps: Vec<f64> = self
                .top
                .iter()
                .filter(|(t, _)| t.trim().eq_ignore_ascii_case(w))
                .map(|(_, lp)| *lp)
                .collect();
            if lps.is_empty() {
                floor
            } else {
                let max = lps.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                max + lps.iter().map(|lp| (lp - max).exp()).sum::<f64>().ln()
            }
        };
        word("yes") - word("no")
    }
}

/// Anything that can report the likeliest first tokens of its answer to a prompt.
#[async_trait]
pub trait FirstTokenScorer: Send + Sync {
    /// Short name for records.
    fn name(&self) -> &str;
    /// The likeliest first tokens of the answer to `prompt`.
    async fn first_tokens(&self, prompt: &Prompt) -> Result<FirstTokens, BackendError>;
}

/// The yes/no reasoner.
pub struct YesNoReasoner {
    name: String,
    scorer: Box<dyn FirstTokenScorer>,
    policy: AskPolicy,
}

impl YesNoReasoner {
    /// A reasoner called `name` asking `scorer`, each question tried up to `policy.max_attempts` times.
    pub fn new(name: &str, scorer: Box<dyn FirstTokenScorer>, policy: AskPolicy) -> Self {
        YesNoReasoner {
            name: name.to_string(),
            scorer,
            policy,
        }
    }

    /// Ask one question (with retries on failed calls): its log-odds of yes, and the attempts.
    async fn ask(
        &self,
        label: &str,
        prompt: &Prompt,
        attempts: &mut Vec<Attempt>,
        model: &mut Option<String>,
    ) -> Option<f64> {
        let first = call_until_answered(
            &self.policy,
            label,
            attempts,
            || self.scorer.first_tokens(prompt),
            |f| (format!("yes/no log-odds {:.3}", f.yes_log_odds()), f.tokens),
        )
        .await?;
        *model = Some(first.model.clone());
        Some(first.yes_log_odds())
    }
}

fn render(template: &str, values: minijinja::Value) -> Result<Prompt, PromptError> {
    Ok(Prompt {
        system: SYSTEM.to_string(),
        user: render_template("yesno", template, &values)?,
    })
}

/// The buffer question: does the mission ask for distance from obstacles? It opens as the goal
/// questions do (what the robot knows, the mission), so that much of it is cached.
fn buffer_question(context: Option<&str>, instruction: &str) -> Result<Prompt, PromptError> {
    render(
        BUFFER_TEMPLATE,
        context! { context => context.map(str::trim), instruction => instruction.trim() },
    )
}

fn surroundings(c: &Candidate) -> &str {
    c.descriptor
        .split_once(": ")
        .map_or(c.descriptor.as_str(), |(_, rest)| rest)
}

#[async_trait]
impl Reasoner for YesNoReasoner {
    fn name(&self) -> &str {
        &self.name
    }

    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let started = Instant::now();
        let set: &CandidateSet = request.input.candidates;
        let instruction = request.input.instruction;
        let mut attempts = Vec::new();
        let mut model = None;
        let mut prompts = Vec::new();
        // Each goal is asked about through its tightest (first) candidate.
        let mut goals: Vec<&Candidate> = Vec::new();
        for c in &set.candidates {
            if !goals.iter().any(|g| g.goal_id == c.goal_id) {
                goals.push(c);
            }
        }
        let mut best: Option<(&Candidate, f64)> = None;
        let mut failed = false;
        if let [only] = goals[..] {
            // One goal: nothing to ask.
            best = Some((only, 0.0));
        }
        for c in goals.iter().filter(|_| goals.len() > 1) {
            let values = context! {
                context => request.input.context.map(str::trim),
                instruction => instruction.trim(),
                goal => c.goal_id.clone(),
                label => c.goal_label.clone(),
                surroundings => surroundings(c),
            };
            let mut score = 0.0;
            for (template, sign, wording) in [
                (GOAL_TEMPLATE, 1.0, "satisfies"),
                (GOAL_AGAINST_TEMPLATE, -1.0, "goes against"),
            ] {
                let prompt = render(template, values.clone())?;
                let label = format!("goal {} {wording} the mission", c.goal_id);
                match self.ask(&label, &prompt, &mut attempts, &mut model).await {
                    Some(o) => score += sign * o,
                    None => failed = true,
                }
                prompts.push(prompt.user);
            }
            if best.is_none_or(|(_, b)| score > b) {
                best = Some((c, score));
            }
        }
        let mut decision = match (failed, best) {
            (false, Some((c, _))) => Some(Decision {
                candidate: c.index,
                buffer_cells: c.buffer_cells,
                reason: None,
            }),
            _ => None,
        };
        // The buffer: the goal's widest candidate against its tightest.
        if let Some(d) = decision.as_mut() {
            let tight = &set.candidates[d.candidate];
            let wide = set
                .candidates
                .iter()
                .filter(|c| c.goal_id == tight.goal_id)
                .max_by_key(|c| c.buffer_cells);
            if let Some(wide) = wide.filter(|w| w.buffer_cells > tight.buffer_cells) {
                let prompt = buffer_question(request.input.context, instruction)?;
                let label = format!("buffer {} for goal {}", wide.buffer_cells, tight.goal_id);
                let odds = self.ask(&label, &prompt, &mut attempts, &mut model).await;
                prompts.push(prompt.user);
                match odds {
                    Some(o) if o > 0.0 => {
                        d.candidate = wide.index;
                        d.buffer_cells = wide.buffer_cells;
                    }
                    Some(_) => {}
                    None => failed = true,
                }
            }
            d.reason = Some(format!("goal {} by yes/no likelihood", tight.goal_id));
        }
        let fallback = (failed || decision.is_none()).then_some(self.policy.fallback);
        if let Some(f) = fallback {
            decision = f.decide(set);
        }
        Ok(DecisionRecord {
            scenario: request.context.scenario.to_string(),
            stage: request.context.stage,
            backend: self.scorer.name().to_string(),
            model,
            prompt: prompt_text(
                &Prompt {
                    system: SYSTEM.into(),
                    user: prompts.join("\n---\n"),
                },
                self.policy.hash_prompt,
            ),
            attempts,
            decision,
            fallback,
            latency_s: started.elapsed().as_secs_f64(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn first(top: &[(&str, f64)]) -> FirstTokens {
        FirstTokens {
            top: top.iter().map(|(t, l)| (t.to_string(), *l)).collect(),
            model: "m".into(),
            tokens: None,
        }
    }

    #[test]
    fn log_odds_sum_the_spellings_and_floor_a_missing_word() {
        // yes: ln(e^-0.1 + e^-3) = -0.1 + ln(1 + e^-2.9) = -0.04644; no: -2; odds 1.95356.
        let f = first(&[("Yes", -0.1), ("No", -2.0), ("yes", -3.0)]);
        assert!((f.yes_log_odds() - 1.95356).abs() < 1e-4, "{}", f.yes_log_odds());
        // No "no" listed: it counts as 1 nat below the least likely (-5): -6.
        let f = first(&[(" yes", -0.5), ("The", -5.0)]);
        assert!((f.yes_log_odds() - 5.5).abs() < 1e-12);
    }
}
