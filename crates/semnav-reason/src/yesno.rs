//! The decomposed yes/no reasoner: instead of asking a small model to pick an index from a list, ask
//! short questions per goal with that goal's surroundings in plain words, and compare the likelihoods of
//! "yes"; and one question on the buffer, for whichever goal wins. The decision is valid by construction
//! (only existing candidates can come out), and questions about one goal at a time cannot favour a list
//! position.
//!
//! Each goal is asked three questions; its score is the sum of their yes log-odds. One has the goal
//! last, next to the question ("does going to this goal satisfy the mission?"): it finds a goal by its
//! label. Two have what the robot knows last ("Given what the robot knows, can the robot do what the
//! mission asks at this goal?" and the same ending "... does going to this goal satisfy the mission?"):
//! they find the goal a description points to, which the first misses. Those two differ only in their
//! last words, so the second costs a dozen tokens more per goal when they are decoded together.
//!
//! A goal is "this goal", not "goal B", unless a goal has a label or the mission names a goal by its
//! id: a letter pulls a small model, and unnamed, the questions about two goals differ only in what they
//! say of each. A label is a sentence of its own naming the goal ("Goal B is the charging dock."), and
//! then every goal is named by its id.
//!
//! The buffer question asks only whether the mission asks for distance from obstacles. It does not
//! depend on the goal, so it is asked with the goal questions whenever some goal has a wider candidate
//! than its tightest, and its answer applies to the winner's. The questions are compact: no "Answer yes
//! or no." (the system message says it). How the questions were chosen, what they scored and what was
//! tried and not kept: `docs/yesno-reasoner.md`.
//!
//! Any [`FirstTokenScorer`] can answer (the OpenAI-compatible backend with `logprobs`, the embedded model
//! of `semnav-local`). The questions of a decision go to it in one call
//! ([`FirstTokenScorer::first_tokens_of_all`]): a server is asked them one after the other, in an order
//! where each shares the longest start with the one before; the embedded model decodes them together,
//! what they share once. Each question is one [`Attempt`] in the record (questions asked together share
//! the call's time equally), its raw answer the yes and no log probabilities.

use std::time::Instant;

use async_trait::async_trait;
use minijinja::context;

use semnav_core::candidates::{Candidate, CandidateSet};

use crate::decision::Decision;
use crate::prompt::{render_template, Prompt, PromptError};
use crate::reasoner::{
    call_together, AskPolicy, Attempt, BackendError, DecisionRecord, DecisionRequest, Reasoner, TokenUsage,
    Transcript,
};

/// The goal question's template.
pub const GOAL_TEMPLATE: &str = include_str!("../templates/yesno_goal.j2");
/// The goal question with what the robot knows last, next to the question.
pub const GOAL_KNOWLEDGE_TEMPLATE: &str = include_str!("../templates/yesno_goal_knowledge.j2");
/// The buffer question's template.
pub const BUFFER_TEMPLATE: &str = include_str!("../templates/yesno_buffer.j2");
/// The system message of every question.
pub const SYSTEM: &str =
    "You are the decision module of a small four-legged robot. Answer with one word: yes or no.";

/// The end of a goal question: does going to the goal satisfy the mission?
const SATISFY: &str = "does going to {{ name }} satisfy the mission?";
/// The end of a goal question: can the robot do at the goal what the mission asks?
const CAN_DO: &str = "can the robot do what the mission asks at {{ name }}?";

/// One question asked about each goal: its template (what it says in which order), how it ends (the
/// template's `question`, with the goal's `goal`), and how the record names it.
struct Question {
    template: &'static str,
    ending: &'static str,
    wording: &'static str,
}

/// The questions about each goal, in the order they are asked: the two with what the robot knows last,
/// which share all but their ends (one goal's after the other's), then the one with the goal last
/// (sharing what the robot knows and the mission with the buffer question after it).
const QUESTIONS: [Question; 3] = [
    Question {
        template: GOAL_KNOWLEDGE_TEMPLATE,
        ending: CAN_DO,
        wording: "is where the mission can be done, given what the robot knows",
    },
    Question {
        template: GOAL_KNOWLEDGE_TEMPLATE,
        ending: SATISFY,
        wording: "satisfies the mission (what the robot knows said last)",
    },
    Question {
        template: GOAL_TEMPLATE,
        ending: SATISFY,
        wording: "satisfies the mission (what the robot knows said first)",
    },
];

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
    /// The likeliest first tokens of the answers to each of `prompts`, in their order. By default one
    /// call after the other; a backend that can decode the prompts together, sharing what they have in
    /// common, does that instead.
    async fn first_tokens_of_all(&self, prompts: &[Prompt]) -> Result<Vec<FirstTokens>, BackendError> {
        let mut all = Vec::with_capacity(prompts.len());
        for prompt in prompts {
            all.push(self.first_tokens(prompt).await?);
        }
        Ok(all)
    }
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
}

/// Questions decoded together in one call at most (the embedded model's sequence limit).
const MAX_TOGETHER: usize = 16;

/// Ask yes/no questions [`MAX_TOGETHER`] at a time, each group in one call
/// ([`FirstTokenScorer::first_tokens_of_all`], [`call_together`]): their log-odds of yes, in order,
/// or `None` as soon as a group goes unanswered.
pub(crate) async fn ask_in_batches(
    scorer: &dyn FirstTokenScorer,
    policy: &AskPolicy,
    labels: &[String],
    prompts: &[Prompt],
    attempts: &mut Vec<Attempt>,
    model: &mut Option<String>,
) -> Option<Vec<f64>> {
    let mut odds = Vec::with_capacity(prompts.len());
    for (labels, prompts) in labels.chunks(MAX_TOGETHER).zip(prompts.chunks(MAX_TOGETHER)) {
        let all = call_together(
            policy,
            labels,
            attempts,
            || scorer.first_tokens_of_all(prompts),
            |first: &FirstTokens| {
                (
                    format!("yes/no log-odds {:.3}", first.yes_log_odds()),
                    first.tokens,
                )
            },
        )
        .await?;
        odds.extend(all.iter().map(FirstTokens::yes_log_odds));
        *model = all.first().map(|f| f.model.clone()).or(model.take());
    }
    Some(odds)
}

/// A yes/no question from its template, its start through the mission's line marked as shared
/// ([`Prompt::stem`]): every question of a decision says what the robot knows and the mission alike.
pub(crate) fn render(template: &str, values: minijinja::Value) -> Result<Prompt, PromptError> {
    let user = render_template("yesno", template, &values)?;
    let stem = through_mission(&user);
    Ok(Prompt::new(SYSTEM.to_string(), user).with_stem(stem))
}

/// The length of `user` through its first line that states the mission, 0 if none does.
fn through_mission(user: &str) -> usize {
    let mut start = 0;
    for line in user.split_inclusive('\n') {
        start += line.len();
        if line.starts_with("Mission: ") && line.ends_with('\n') {
            return start;
        }
    }
    0
}

/// The buffer question: does the mission ask for distance from obstacles? It opens as the goal
/// questions with the goal last do (what the robot knows, the mission), so that much is decoded once.
pub(crate) fn buffer_question(context: Option<&str>, instruction: &str) -> Result<Prompt, PromptError> {
    render(
        BUFFER_TEMPLATE,
        context! { context => context.map(str::trim), instruction => instruction.trim() },
    )
}

/// The widest candidate to `tight`'s goal, if it is wider than `tight`.
pub(crate) fn wider<'a>(set: &'a CandidateSet, tight: &Candidate) -> Option<&'a Candidate> {
    set.candidates
        .iter()
        .filter(|c| c.goal_id == tight.goal_id)
        .max_by_key(|c| c.buffer_cells)
        .filter(|w| w.buffer_cells > tight.buffer_cells)
}

/// The decision for goal `tight.goal_id`: its widest candidate if the buffer question's yes
/// log-odds `buffer_odds` are above 0 (the mission asks for distance), else `tight`.
pub(crate) fn buffered(
    set: &CandidateSet,
    tight: &Candidate,
    buffer_odds: Option<f64>,
    reason: String,
) -> Decision {
    let chosen = match (wider(set, tight), buffer_odds) {
        (Some(wide), Some(odds)) if odds > 0.0 => wide,
        _ => tight,
    };
    Decision::new(chosen.index, chosen.buffer_cells, Some(reason))
}

/// Whether any of `texts` names one of the goals `ids` ("goal B", any case, the id a whole word).
fn names_a_goal<'a>(
    texts: impl Iterator<Item = &'a str> + Clone,
    mut ids: impl Iterator<Item = &'a str>,
) -> bool {
    ids.any(|id| {
        let name = format!("goal {}", id.to_lowercase());
        texts.clone().any(|text| {
            let text = text.to_lowercase();
            text.match_indices(&name).any(|(at, _)| {
                let before = text[..at].chars().next_back();
                let after = text[at + name.len()..].chars().next();
                !before.is_some_and(char::is_alphanumeric) && !after.is_some_and(char::is_alphanumeric)
            })
        })
    })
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
        let goals = set.tightest_per_goal();
        let mut best: Option<(&Candidate, f64)> = None;
        let mut failed = false;
        if let [only] = goals[..] {
            // One goal: nothing to ask.
            best = Some((only, 0.0));
        }
        // The goal questions, each goal's score the sum of its questions' log-odds, and the buffer
        // question if a goal has a wider candidate than its tightest (it does not depend on the goal),
        // all asked in one call, in this order (a backend that asks one after the other then shares
        // the longest prefix with the question before).
        let mut scores = vec![0.0; goals.len()];
        let mut asked: Vec<usize> = Vec::new();
        let mut labels = Vec::new();
        let mut questions = Vec::new();
        // Questions of one template are asked goal by goal, so that each shares all it can with the one
        // before.
        let groups = QUESTIONS.chunk_by(|a, b| a.template == b.template);
        // Goals are named where the mission names one, or where one has a label (a label needs a name
        // to belong to: "This goal is the charging station." lost every labelled battery scenario of
        // the lab, "Goal A is the charging station." none); elsewhere each is "this goal".
        let named = goals.iter().any(|g| g.goal_label.is_some())
            || names_a_goal(
                [Some(instruction), request.input.context].into_iter().flatten(),
                goals.iter().map(|g| g.goal_id.as_str()),
            );
        for group in groups.filter(|_| goals.len() > 1) {
            for (k, c) in goals.iter().enumerate() {
                let name = if named {
                    format!("goal {}", c.goal_id)
                } else {
                    "this goal".to_string()
                };
                let values = context! {
                    context => request.input.context.map(str::trim),
                    instruction => instruction.trim(),
                    goal => c.goal_id.clone(),
                    name => name,
                    label => c.goal_label.clone(),
                    surroundings => surroundings(c),
                };
                for question in group {
                    let ending = render_template("yesno", question.ending, &values)?;
                    let values = context! { question => ending, ..values.clone() };
                    questions.push(render(question.template, values)?);
                    labels.push(format!("goal {} {}", c.goal_id, question.wording));
                    asked.push(k);
                }
            }
        }
        let ask_buffer = goals.iter().any(|g| wider(set, g).is_some());
        if ask_buffer {
            questions.push(buffer_question(request.input.context, instruction)?);
            labels.push("the mission asks for distance from obstacles (a wider buffer)".to_string());
        }
        let mut buffer_odds = None;
        if !questions.is_empty() {
            match ask_in_batches(
                self.scorer.as_ref(),
                &self.policy,
                &labels,
                &questions,
                &mut attempts,
                &mut model,
            )
            .await
            {
                Some(mut odds) => {
                    if ask_buffer {
                        buffer_odds = odds.pop();
                    }
                    for (k, o) in asked.iter().zip(odds) {
                        scores[*k] += o;
                    }
                }
                None => failed = true,
            }
        }
        prompts.extend(questions.into_iter().map(|q| q.user));
        for (c, score) in goals.iter().zip(scores).filter(|_| goals.len() > 1) {
            if best.is_none_or(|(_, b)| score > b) {
                best = Some((c, score));
            }
        }
        let mut decision = match (failed, best) {
            (false, Some((c, _))) => Some(Decision::new(c.index, c.buffer_cells, None)),
            _ => None,
        };
        if let Some(d) = decision.as_mut() {
            let tight = &set.candidates[d.candidate];
            *d = buffered(
                set,
                tight,
                buffer_odds,
                format!("goal {} by yes/no likelihood", tight.goal_id),
            );
        }
        let transcript = Transcript {
            prompt: Prompt::new(SYSTEM.into(), prompts.join("\n---\n")),
            attempts,
            model,
        };
        let decided = decision.map(|d| (d, None));
        let backend = self.scorer.name();
        Ok(transcript.record(&request.context, set, backend, &self.policy, decided, started))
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
    fn the_questions_of_a_decision_mark_what_the_robot_knows_and_the_mission_as_shared() {
        let buffer = buffer_question(Some(" The box is hot.\n"), "Keep away from it. ").unwrap();
        let stem = "What the robot knows: The box is hot.\nMission: Keep away from it.\n";
        assert_eq!(&buffer.user[..buffer.stem], stem);
        let thing =
            crate::objects::question(Some("The box is hot."), "Keep away from it.", "A box.", "Is it?")
                .unwrap();
        assert_eq!(&thing.user[..thing.stem], stem);
        assert!(thing.user.len() > thing.stem);
        let blind = buffer_question(None, "Go.").unwrap();
        assert_eq!(&blind.user[..blind.stem], "Mission: Go.\n");
        assert_eq!(through_mission("No mission here.\nMission: unfinished"), 0);
    }

    #[test]
    fn a_goal_is_named_only_where_the_mission_names_one() {
        let named = |texts: &[&str]| names_a_goal(texts.iter().copied(), ["A", "B"].into_iter());
        assert!(named(&["Go to goal B."]));
        assert!(named(&["Far from the spill.", "Goal a is the safe one"]));
        assert!(!named(&["Go to the goal that is far from the toxic spill."]));
        assert!(
            !named(&["Go to goal Bravo.", "the subgoal B"]),
            "the id a whole word"
        );
        assert!(!named(&["Go to goal C."]), "not one of these goals");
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
