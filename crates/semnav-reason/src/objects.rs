//! The object reasoner: judge the things next to the goals, not the goals' words.
//!
//! Asking a small model "does going to this goal satisfy the mission?" measures how much a goal's
//! words resemble the mission's, so a labelled hazard whose name echoes the mission reads as a match.
//! This reasoner asks about each thing instead (each obstacle near a goal, each goal's own label), with
//! what the robot knows and the mission before the question: does the mission say to avoid it, and is
//! (the goal next to) it where the mission sends the robot? Each answer's yes log-odds less the same
//! question's about a thing with no words of its own ("an obstacle", "a place") removes the model's
//! lean to yes. One more question, on the mission alone, says whether it is about staying away from
//! something; then a goal's score is the sum over its things of the avoid answers, negated, else of
//! the sent-to answers (the sent-to answers of hazards echo the mission's words, the avoid answers of
//! resources say little). The decision is the best goal's tightest candidate, widened when the buffer
//! question says the mission asks for distance ([`crate::yesno`]'s). Its confidence is the margin to
//! the runner-up, mapped to a probability by a logistic fitted on development scenarios
//! ([`MarginCalibration`]). The wording ([`ObjectWording`]) was chosen on the concept benchmark's
//! development half (`docs/reasoning.md`).
//!
//! All questions of a decision share their opening (system message, context, mission), so a backend
//! that decodes them together ([`FirstTokenScorer::first_tokens_of_all`]) decodes that once; each
//! question adds only its subject and ending.

use std::time::Instant;

use async_trait::async_trait;
use minijinja::context;

use semnav_core::candidates::{Candidate, CandidateSet};
use semnav_core::metrics::NearbyObstacle;
use semnav_core::scene::Scene;

use crate::decision::Decision;
use crate::grounding::Grounding;
use crate::prompt::{Prompt, PromptError};
use crate::reasoner::{
    AskPolicy, Attempt, Confidence, DecisionRecord, DecisionRequest, Reasoner, Transcript,
};
use crate::things::{obstacle_words, LabelledWords};
use crate::yesno::{ask_in_batches, buffer_question, buffered, render, wider, FirstTokenScorer, SYSTEM};

/// Every question's template: what the robot knows, the mission, the subject, the question.
pub const TEMPLATE: &str = include_str!("../templates/objects.j2");

/// How the object reasoner words its questions. `{it}` in an ending is the subject: "it", or with
/// [`ObjectWording::name_in_question`] the subject's name ("the wasp nest", "the round obstacle").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectWording {
    /// Say where in the arena a labelled obstacle is (an unlabelled one is always placed: a context may
    /// name it by where it is).
    pub place_of_labelled: bool,
    /// Say a labelled obstacle's outline and size too, as an unlabelled one's ("a broken glass, a
    /// square obstacle 8 x 8 cm"), so that the two differ in the label only.
    pub shape_of_labelled: bool,
    /// Name the subject in the question instead of "it".
    pub name_in_question: bool,
    /// The questions about an obstacle.
    pub obstacle: [(Ask, &'static str); 2],
    /// The questions about a goal's label.
    pub goal: [(Ask, &'static str); 2],
    /// A question about the mission alone, whose yes means it is about staying away from something,
    /// and the yes log-odds above which it counts as yes: then only the keep-away answers count,
    /// else only the sent-to ones (without the question, both).
    pub mission_avoids: Option<(&'static str, f64)>,
}

impl ObjectWording {
    /// The wording `local-objects` asks with, chosen on the concept benchmark's development half
    /// (`object-lab` example, `docs/reasoning.md`): things named in the questions, a labelled one
    /// without where it is, and the mission's kind asked, which picks the keep-away or the sent-to
    /// answers.
    pub const DEFAULT: ObjectWording = ObjectWording {
        place_of_labelled: false,
        shape_of_labelled: false,
        name_in_question: true,
        obstacle: [
            (
                Ask::KeepAway,
                "Given what the robot knows, does the mission say to avoid {it}?",
            ),
            (
                Ask::SentTo,
                "Is the goal next to {it} where the mission sends the robot?",
            ),
        ],
        goal: [
            (Ask::KeepAway, "Should the robot keep away from {it}?"),
            (Ask::SentTo, "Is {it} where the mission sends the robot?"),
        ],
        mission_avoids: Some((
            "Does the mission tell the robot to stay away from something?",
            0.15,
        )),
    };

    fn labelled(&self) -> LabelledWords {
        LabelledWords {
            place: self.place_of_labelled,
            shape: self.shape_of_labelled,
        }
    }

    fn questions(&self, kind: SubjectKind) -> &[(Ask, &'static str); 2] {
        match kind {
            SubjectKind::Obstacle => &self.obstacle,
            SubjectKind::Goal => &self.goal,
        }
    }
}

/// What a question asks of its subject.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ask {
    /// Should the robot keep away from it? Counts against its goal.
    KeepAway,
    /// Is it (the goal next to it) where the mission sends the robot? Counts for its goal.
    SentTo,
}

impl Ask {
    fn word(self) -> &'static str {
        match self {
            Ask::KeepAway => "keep away",
            Ask::SentTo => "sent to",
        }
    }
}

/// The logistic that maps a decision's margin to the probability of being right:
/// `1 / (1 + exp(-(intercept + slope * margin)))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarginCalibration {
    /// Log-odds of being right at margin 0.
    pub intercept: f64,
    /// Log-odds gained per nat of margin.
    pub slope: f64,
}

impl MarginCalibration {
    /// Fitted on the development half of the concept benchmark with the default model and wording
    /// (`scripts/concept-lab --fit`, `docs/reasoning.md`).
    pub const DEFAULT: MarginCalibration = MarginCalibration {
        intercept: 0.086,
        slope: 1.825,
    };

    /// The probability of being right at `margin_nat`.
    pub fn probability(&self, margin_nat: f64) -> f64 {
        1.0 / (1.0 + (-(self.intercept + self.slope * margin_nat)).exp())
    }

    /// The confidence of a decision with `margin_nat`.
    pub fn confidence(&self, margin_nat: f64) -> Confidence {
        Confidence {
            margin_nat,
            probability: self.probability(margin_nat),
        }
    }
}

/// What a subject is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SubjectKind {
    /// An obstacle next to a goal.
    Obstacle,
    /// A goal's label.
    Goal,
}

/// A thing a question is about.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Subject {
    /// How the record names it: `obstacle o2`, `goal A's label`.
    pub(crate) name: String,
    /// The sentence that introduces it.
    pub(crate) sentence: String,
    /// What a question naming it calls it: "the wasp nest".
    pub(crate) noun: String,
    /// The goals (indices) it counts for.
    pub(crate) goals: Vec<usize>,
    /// Obstacle or goal label.
    pub(crate) kind: SubjectKind,
    /// Whether it is named by a label (an obstacle's or a goal's), not only described.
    pub(crate) labelled: bool,
}

/// The object reasoner.
pub struct ObjectReasoner {
    name: String,
    scorer: Box<dyn FirstTokenScorer>,
    policy: AskPolicy,
    wording: ObjectWording,
    calibration: MarginCalibration,
}

impl ObjectReasoner {
    /// A reasoner called `name` asking `scorer`, with the default wording and margin calibration.
    pub fn new(name: &str, scorer: Box<dyn FirstTokenScorer>, policy: AskPolicy) -> Self {
        ObjectReasoner {
            name: name.to_string(),
            scorer,
            policy,
            wording: ObjectWording::DEFAULT,
            calibration: MarginCalibration::DEFAULT,
        }
    }

    /// The same, asking in `wording` (for measuring wordings on the development split).
    pub fn with_wording(mut self, wording: ObjectWording) -> Self {
        self.wording = wording;
        self
    }
}

/// The things next to the goals (each goal through its tightest candidate) and the goals' labels;
/// an unlabelled obstacle or goal that `grounding` names is asked about under that name.
pub(crate) fn subjects(
    scene: &Scene,
    goals: &[&Candidate],
    labelled: LabelledWords,
    grounding: &Grounding,
) -> Vec<Subject> {
    let mut out: Vec<Subject> = Vec::new();
    for (g, c) in goals.iter().enumerate() {
        let goal_label = c.goal_label.as_deref().or_else(|| grounding.goal(&c.goal_id));
        if let Some(label) = goal_label {
            out.push(Subject {
                name: format!("goal {}'s label", c.goal_id),
                sentence: format!("One of the goals is the {label}."),
                noun: format!("the {label}"),
                goals: vec![g],
                kind: SubjectKind::Goal,
                labelled: true,
            });
        }
        for o in &c.metrics.obstacles_near_goal {
            let name = format!("obstacle {}", o.id);
            match out.iter_mut().find(|s| s.name == name) {
                Some(s) => s.goals.push(g),
                None => {
                    let named = NearbyObstacle {
                        label: o
                            .label
                            .clone()
                            .or_else(|| grounding.obstacle(&o.id).map(Into::into)),
                        ..o.clone()
                    };
                    let (words, noun) = obstacle_words(scene, &named, labelled);
                    out.push(Subject {
                        name,
                        sentence: format!("Next to one of the goals there is {words}."),
                        noun,
                        goals: vec![g],
                        kind: SubjectKind::Obstacle,
                        labelled: named.label.is_some(),
                    })
                }
            }
        }
    }
    out
}

/// `things`, then the blank subject of each kind among them (a blank calibrates its kind's
/// questions).
pub(crate) fn with_blanks(things: &[Subject]) -> Vec<Subject> {
    let mut all = things.to_vec();
    all.extend(
        blanks()
            .into_iter()
            .filter(|b| things.iter().any(|t| t.kind == b.kind)),
    );
    all
}

/// The subjects with no words of their own that calibrate each kind of question.
fn blanks() -> [Subject; 2] {
    [
        Subject {
            name: "a plain obstacle".into(),
            sentence: "Next to one of the goals there is an obstacle.".into(),
            noun: "the obstacle".into(),
            goals: Vec::new(),
            kind: SubjectKind::Obstacle,
            labelled: false,
        },
        Subject {
            name: "a plain goal".into(),
            sentence: "One of the goals is a place.".into(),
            noun: "the place".into(),
            goals: Vec::new(),
            kind: SubjectKind::Goal,
            labelled: false,
        },
    ]
}

/// The prompt of one yes/no question: what the robot knows, the mission, a sentence on the subject
/// (empty for a question on the mission alone) and the question.
pub fn question(
    context: Option<&str>,
    instruction: &str,
    subject: &str,
    ending: &str,
) -> Result<Prompt, PromptError> {
    render(
        TEMPLATE,
        context! {
            context => context.map(str::trim),
            instruction => instruction.trim(),
            subject => subject,
            question => ending,
        },
    )
}

#[async_trait]
impl Reasoner for ObjectReasoner {
    fn name(&self) -> &str {
        &self.name
    }

    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let started = Instant::now();
        let set: &CandidateSet = request.input.candidates;
        let context = request.input.context;
        let instruction = request.input.instruction;
        let goals = set.tightest_per_goal();
        let mut labels = Vec::new();
        let mut prompts = Vec::new();
        // (subject index, ask) of each question; blanks after the subjects.
        let mut asked: Vec<(usize, Ask)> = Vec::new();
        let things = if goals.len() > 1 {
            subjects(
                request.input.scene,
                &goals,
                self.wording.labelled(),
                &Grounding::default(),
            )
        } else {
            Vec::new()
        };
        // The blank of each kind of subject there is.
        let all = with_blanks(&things);
        for (k, s) in all.iter().enumerate() {
            for (ask, ending) in self.wording.questions(s.kind) {
                let it = if self.wording.name_in_question {
                    s.noun.as_str()
                } else {
                    "it"
                };
                let ending = ending.replace("{it}", it);
                prompts.push(question(context, instruction, &s.sentence, &ending)?);
                labels.push(format!(
                    "{} [{}]: {}",
                    s.name,
                    goal_ids(&goals, &s.goals),
                    ask.word()
                ));
                asked.push((k, *ask));
            }
        }
        let ask_mission = self.wording.mission_avoids.filter(|_| !things.is_empty());
        if let Some((q, _)) = ask_mission {
            prompts.push(question(context, instruction, "", q)?);
            labels.push("the mission []: avoids".to_string());
        }
        let ask_buffer = goals.iter().any(|g| wider(set, g).is_some());
        if ask_buffer {
            prompts.push(buffer_question(context, instruction)?);
            labels.push("the mission asks for distance from obstacles (a wider buffer)".to_string());
        }
        let mut attempts = Vec::new();
        let mut model = None;
        let answered = ask_in_batches(
            self.scorer.as_ref(),
            &self.policy,
            &labels,
            &prompts,
            &mut attempts,
            &mut model,
        )
        .await;
        let failed = answered.is_none();
        let mut odds = answered.unwrap_or_default();
        let buffer_odds = if ask_buffer && !failed { odds.pop() } else { None };
        let avoids_odds = if ask_mission.is_some() && !failed {
            odds.pop()
        } else {
            None
        };
        let mut decided = None;
        if !failed {
            // Whether the mission is about staying away: the keep-away answers' weight.
            let avoid_weight = match (ask_mission, avoids_odds) {
                (Some((_, threshold)), Some(o)) => f64::from(u8::from(o > threshold)),
                _ => 0.5,
            };
            let (best, margin, why) = choose(&goals, &all, &asked, &odds, avoid_weight);
            decided = best.map(|c| {
                (
                    buffered(set, c, buffer_odds, why),
                    margin.map(|m| self.calibration.confidence(m)),
                )
            });
        }
        let asked = Questions {
            prompts,
            attempts,
            model,
        };
        Ok(asked.record(request, self.scorer.name(), &self.policy, decided, started))
    }
}

/// The questions of a decision asked one by one (yes/no or choices), and how they went.
#[derive(Debug, Default)]
pub(crate) struct Questions {
    /// Every question.
    pub(crate) prompts: Vec<Prompt>,
    /// Every call and its answer.
    pub(crate) attempts: Vec<Attempt>,
    /// The model that answered.
    pub(crate) model: Option<String>,
}

impl Questions {
    /// The record of the decision `decided` (with its confidence) made from these questions by
    /// `backend`, the questions joined in its prompt; without a decision, the policy's fallback
    /// decides.
    pub(crate) fn record(
        self,
        request: &DecisionRequest<'_>,
        backend: &str,
        policy: &AskPolicy,
        decided: Option<(Decision, Option<Confidence>)>,
        started: Instant,
    ) -> DecisionRecord {
        let user = self
            .prompts
            .into_iter()
            .map(|q| q.user)
            .collect::<Vec<_>>()
            .join("\n---\n");
        let transcript = Transcript {
            prompt: Prompt::new(SYSTEM.into(), user),
            attempts: self.attempts,
            model: self.model,
        };
        let set = request.input.candidates;
        transcript.record(&request.context, set, backend, policy, decided, started)
    }
}

/// The ids of `goals[indices]`, comma-separated.
pub(crate) fn goal_ids(goals: &[&Candidate], indices: &[usize]) -> String {
    indices
        .iter()
        .map(|&g| goals[g].goal_id.as_str())
        .collect::<Vec<_>>()
        .join(",")
}

/// The best goal's tightest candidate, its margin over the runner-up (with two goals or more), and
/// why, from each question's yes log-odds, keep-away answers weighed by `2 avoid_weight` and sent-to
/// ones by `2 (1 - avoid_weight)` (`avoid_weight` is 1 or 0 by the mission's kind, 0.5 when that is not
/// asked: both count once).
fn choose<'a>(
    goals: &[&'a Candidate],
    subjects: &[Subject],
    asked: &[(usize, Ask)],
    odds: &[f64],
    avoid_weight: f64,
) -> (Option<&'a Candidate>, Option<f64>, String) {
    if let [only] = goals {
        return (Some(only), None, format!("goal {}: the only goal", only.goal_id));
    }
    // The calibration of each (kind of subject, question): the blank subject's log-odds.
    let blank = |kind: SubjectKind, ask: Ask| {
        asked
            .iter()
            .zip(odds)
            .find(|((k, a), _)| subjects[*k].goals.is_empty() && *a == ask && subjects[*k].kind == kind)
            .map_or(0.0, |(_, o)| *o)
    };
    let mut scores = vec![0.0; goals.len()];
    let mut why: Vec<Vec<String>> = vec![Vec::new(); goals.len()];
    for ((k, ask), o) in asked.iter().zip(odds) {
        let s = &subjects[*k];
        let calibrated = o - blank(s.kind, *ask);
        let signed = match ask {
            Ask::SentTo => 2.0 * (1.0 - avoid_weight) * calibrated,
            Ask::KeepAway => -2.0 * avoid_weight * calibrated,
        };
        for &g in &s.goals {
            scores[g] += signed;
            why[g].push(format!("{} {} {calibrated:+.2}", s.name, ask.word()));
        }
    }
    let mut order: Vec<usize> = (0..goals.len()).collect();
    order.sort_by(|&a, &b| scores[b].total_cmp(&scores[a]));
    let (best, second) = (order[0], order[1]);
    let text = order
        .iter()
        .map(|&g| {
            let parts = if why[g].is_empty() {
                "nothing next to it".to_string()
            } else {
                why[g].join(", ")
            };
            format!("goal {} {:+.2} ({parts})", goals[g].goal_id, scores[g])
        })
        .collect::<Vec<_>>()
        .join("; ");
    (Some(goals[best]), Some(scores[best] - scores[second]), text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_calibration_is_a_logistic_of_the_margin() {
        let c = MarginCalibration {
            intercept: 0.5,
            slope: 2.0,
        };
        assert!((c.probability(0.0) - 1.0 / (1.0 + (-0.5f64).exp())).abs() < 1e-12);
        assert!(c.probability(3.0) > c.probability(1.0));
        assert!((c.probability(-0.25) - 0.5).abs() < 1e-12);
    }
}
