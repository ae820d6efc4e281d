//! The relevance reasoner: which thing the mission speaks of, and whether it says to go to it or to
//! keep away from it, asked apart.
//!
//! A small model asked whether the robot should avoid a thing, or go to it, answers with how much the
//! thing's words resemble the mission's: a labelled hazard whose name echoes "without getting your
//! feet wet" reads as the place to go. That resemblance is a good measure of something else: which of
//! the things next to the goals the mission is about. So this reasoner asks two separate things:
//! - for each thing next to a goal (each obstacle within `near_goal_m`, each goal's label): does the
//!   mission speak of it (an obstacle without a label: or of the goal next to it, since the context
//!   may name it by that goal), in any words? Its yes log-odds less the same
//!   question's about a thing with no words of its own ("an obstacle", "a place") is the thing's
//!   relevance; a goal's relevance is the sum over its things, and where several obstacles stand next
//!   to a goal, of them taken together ("4 obstacles close together": how crowded a goal is belongs
//!   to no single thing);
//! - of the mission alone: does it ask the robot to avoid something, and does it send the robot to
//!   something? The first's yes log-odds less the second's is the mission's keep-away score (either
//!   alone leans to yes on a mission that leaves the small model unsure, the two together less).
//!
//! With [`RelevanceReasoner::with_likelihood`], when the mission sends the robot somewhere, the
//! relevance of each thing with words of its own (a goal's label, an obstacle's label or the name
//! the context gives it) is measured instead by how likely the model finds the mission as written
//! for it (a channel score): the mission's log-likelihood after "The robot's goal is the gym. Write
//! its mission in one sentence." ("Next to the robot's goal there is a plunger. ...") less the same
//! after the blank thing's sentence, weighted by [`LIKELIHOOD_WEIGHT`]. A yes/no question measures
//! how much a thing's words resemble the mission's, so a hazard the mission names beside the
//! resource it wants reads as wanted too; a likelihood only asks the model to predict. The
//! obstacles without words (and their groups), the mission and the buffer stay yes/no questions (an
//! obstacle the mission does not speak of makes it less likely than a blank one does, so likelihood
//! would rank a crowded goal by its crowd), and so does everything when the mission says to keep
//! away (a place the mission does not speak of makes a keep-away mission less likely too, by more
//! than the obstacle it speaks of counts). The mission's kind is asked first, with the other yes/no
//! questions, so each thing with words is asked one way only: measured by likelihood, or when the
//! mission says to keep away, asked its yes/no question in a second call. With likelihood, where
//! the keep-away score is near its threshold, the kind is told instead by how much likelier the
//! mission is after "The robot may go to any goal, but must keep away from something." than after
//! "The robot must go to one particular thing or place." ([`KIND_PREMISES`]), asked in a call of
//! its own before the second.
//!
//! A thing the context names by its outline or place ("The round obstacle is a hornet nest.") is
//! first given that name, read without a model ([`crate::grounding`]), and asked about by it.
//!
//! Then the best goal is the most relevant one when the mission sends the robot somewhere, the least
//! relevant one when it says to keep away (the keep-away score above
//! [`RelevanceWording::keeps_away_above`], or the premises' above [`KindPremises::away_above`]).
//! The decision is the best goal's tightest candidate, widened when the buffer question
//! ([`crate::yesno`]'s) says the mission asks for distance; its confidence is the margin to the runner-up through a logistic fitted on development scenarios
//! ([`CALIBRATION`], with likelihood [`LIKELIHOOD_CALIBRATION`]), times how sure the mission's kind
//! is: the keep-away score's distance to its threshold through another ([`KIND_CALIBRATION`], or
//! with the premises [`KIND_PREMISE_CALIBRATION`]).
//!
//! With per-object keepout ([`RelevanceReasoner::with_keepouts`]) it also asks, of every obstacle
//! with words (a label, or a name the context gives it), anywhere in the arena, whether the mission
//! speaks of it; when the keep-away score is above [`RelevanceWording::keepout_away_above`] (where
//! the premises told the kind, when they say keep away), each one spoken of by more than
//! [`KEEPOUT_RELEVANCE`] gets the widest allowed buffer as a keepout of its own, and the path keeps
//! the tightest buffer from everything else (instead of the widest from everything).

use std::time::Instant;

use async_trait::async_trait;

use semnav_core::candidates::{Candidate, CandidateSet};
use semnav_core::scene::Scene;

use crate::decision::{Decision, Keepout};
use crate::grounding::Grounding;
use crate::likelihood::{AnswerScorer, Scores};
use crate::objects::{
    goal_ids, question, subjects, with_blanks, MarginCalibration, Questions, Subject, SubjectKind,
};
use crate::prompt::{Prompt, PromptError};
use crate::reasoner::{call_together, AskPolicy, Attempt, DecisionRecord, DecisionRequest, Reasoner};
use crate::things::{article, LabelledWords};
use crate::yesno::{ask_in_batches, buffer_question, buffered, wider, FirstTokenScorer};

/// The margin's calibration, fitted on the concept benchmark's development half with the default
/// model and wording (its decisions re-scored from recorded answers, `docs/reasoning.md`).
pub const CALIBRATION: MarginCalibration = MarginCalibration {
    intercept: 0.192,
    slope: 3.488,
};

/// The margin's calibration with likelihood ([`RelevanceReasoner::with_likelihood`]), fitted on 132
/// decisions of the concept benchmark's development half (`object-lab`, `docs/reasoning.md`).
pub const LIKELIHOOD_CALIBRATION: MarginCalibration = MarginCalibration {
    intercept: 1.373,
    slope: 0.715,
};

/// How sure the mission's kind is: the probability that the keep-away score read it right, from the
/// score's distance to [`RelevanceWording::keeps_away_above`] in nats, fitted on 200 missions of the
/// concept benchmark's development half (`object-lab --missions`, `docs/reasoning.md`). A decision's
/// confidence is this times its margin's.
pub const KIND_CALIBRATION: MarginCalibration = MarginCalibration {
    intercept: -0.187,
    slope: 7.535,
};

/// How sure the mission's kind is when the premises told it ([`RelevanceWording::kind_premises`]):
/// from the score's distance to [`KindPremises::away_above`] in nats, through the slope of the two
/// kinds' scores as normal distributions with a shared spread, fitted on 150 missions of the concept
/// benchmark's development half (`object-lab --missions`, `docs/reasoning.md`; too few on the wrong
/// side to fit a logistic to). 0.5 at the threshold, 0.95 at 3 nats.
pub const KIND_PREMISE_CALIBRATION: MarginCalibration = MarginCalibration {
    intercept: 0.0,
    slope: 0.972,
};

/// Two premises after which the mission's likelihood says which kind of mission it is, asked where
/// the yes/no kind questions leave it unsure: the mission's log-likelihood after `away` ("Write the
/// robot's next instruction in one sentence." after both), less the same after `sends`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KindPremises {
    /// What a mission that says to keep away from something is written after.
    pub away: &'static str,
    /// What a mission that sends the robot to something is written after.
    pub sends: &'static str,
    /// The score (nats) above which the mission says to keep away.
    pub away_above: f64,
    /// The premises are asked when the yes/no keep-away score is within this of
    /// [`RelevanceWording::keeps_away_above`] (nats), and then tell the kind.
    pub asked_within: f64,
}

/// The premises `local` tells the mission's kind by where the yes/no questions are unsure, chosen
/// on the concept benchmark's development half (`object-lab --missions`, `docs/reasoning.md`): a
/// mission that says to keep away leaves open which goal the robot goes to.
pub const KIND_PREMISES: KindPremises = KindPremises {
    away: "The robot may go to any goal, but must keep away from something.",
    sends: "The robot must go to one particular thing or place.",
    away_above: 2.52,
    asked_within: 0.25,
};

/// What a nat of the mission's log-likelihood after a thing's sentence counts for against a nat of
/// a yes/no question's log-odds, when things with words are measured by likelihood: chosen on the
/// concept benchmark's development half (`object-lab`, `docs/reasoning.md`).
pub const LIKELIHOOD_WEIGHT: f64 = 0.3;

/// The relevance (yes log-odds over the blank obstacle's) above which an obstacle the mission says to
/// keep away from gets a keepout: more spoken of than a plain obstacle. Not tuned; measured on the
/// keepout family's halves (`docs/keepout.md`).
pub const KEEPOUT_RELEVANCE: f64 = 0.0;

/// How the relevance reasoner words its questions. `{it}` is the subject's name ("the wasp nest",
/// "the round obstacle").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelevanceWording {
    /// How labelled obstacles are put in words.
    pub labelled: LabelledWords,
    /// The question on each obstacle next to a goal that has no label (the context may name it by
    /// the goal it stands next to).
    pub speaks_of_obstacle: &'static str,
    /// The question on each labelled obstacle next to a goal.
    pub speaks_of_labelled: &'static str,
    /// The question on each goal's label.
    pub speaks_of_goal: &'static str,
    /// The question on the mission alone, whose yes means it says to keep away from something.
    pub keeps_away: &'static str,
    /// A question on the mission alone whose yes means it sends the robot to something: when
    /// present, the mission's keep-away score is `keeps_away`'s yes log-odds less this one's (the
    /// two lean to yes together on missions that leave the model unsure).
    pub sends_to: Option<&'static str>,
    /// The keep-away score above which the least spoken-of goal wins (at or below it, the most
    /// spoken-of one).
    pub keeps_away_above: f64,
    /// The keep-away score above which the obstacles the mission speaks of get a keepout (with
    /// [`RelevanceReasoner::with_keepouts`]). Lower than `keeps_away_above`: a keepout the mission
    /// did not ask for costs a detour, a missing one passes the hazard close.
    pub keepout_away_above: f64,
    /// Name the unlabelled obstacles and goals a context sentence picks out by outline or place
    /// ([`crate::grounding`]), and ask about them under that name.
    pub grounds_context: bool,
    /// With `grounds_context`, ask with the context restated as if those things were labelled
    /// ([`Grounding::restated`]).
    pub restates_context: bool,
    /// With likelihood ([`RelevanceReasoner::with_likelihood`]), measure the obstacles with words
    /// of their own (a label, or a name the context gives them) by it too, not only the goals'
    /// labels (no effect without likelihood).
    pub likelihood_of_worded: bool,
    /// With likelihood, where the keep-away score is near its threshold, tell the mission's kind by
    /// the mission's likelihood after these premises instead (no effect without likelihood).
    pub kind_premises: Option<KindPremises>,
}

impl RelevanceWording {
    /// The wording `local-relevance` asks with, chosen on the concept benchmark's development half
    /// (`object-lab` example, `docs/reasoning.md`).
    pub const DEFAULT: RelevanceWording = RelevanceWording {
        labelled: LabelledWords {
            place: false,
            shape: false,
        },
        speaks_of_obstacle: "Does the mission speak of {it}, or of the goal next to it, in any words?",
        speaks_of_labelled: "Does the mission speak of {it}, in any words?",
        speaks_of_goal: "Does the mission speak of {it}, in any words?",
        keeps_away: "Does the mission ask the robot to avoid something?",
        sends_to: Some("Does the mission send the robot to something?"),
        keeps_away_above: 0.1,
        keepout_away_above: -0.1,
        grounds_context: true,
        restates_context: false,
        likelihood_of_worded: false,
        kind_premises: None,
    };

    /// The wording `local` asks with ([`RelevanceReasoner::with_likelihood`]): the default's, the
    /// obstacles with words measured by likelihood too, and the mission's kind, where the yes/no
    /// questions are unsure, told by [`KIND_PREMISES`].
    pub const LIKELIHOOD: RelevanceWording = RelevanceWording {
        likelihood_of_worded: true,
        kind_premises: Some(KIND_PREMISES),
        ..RelevanceWording::DEFAULT
    };
}

/// The relevance reasoner.
pub struct RelevanceReasoner {
    name: String,
    scorer: Box<dyn FirstTokenScorer>,
    policy: AskPolicy,
    wording: RelevanceWording,
    calibration: MarginCalibration,
    /// Give the obstacles the mission says to keep away from a keepout of their own.
    keepouts: bool,
    /// Measure each goal label's relevance by the mission's likelihood after its sentence, asking
    /// this model, instead of by a yes/no question.
    likelihood: Option<Box<dyn AnswerScorer>>,
}

impl RelevanceReasoner {
    /// A reasoner called `name` asking `scorer`, with the default wording and margin calibration.
    pub fn new(name: &str, scorer: Box<dyn FirstTokenScorer>, policy: AskPolicy) -> Self {
        RelevanceReasoner {
            name: name.to_string(),
            scorer,
            policy,
            wording: RelevanceWording::DEFAULT,
            calibration: CALIBRATION,
            keepouts: false,
            likelihood: None,
        }
    }

    /// The same, measuring the relevance of things with words by the likelihood `scorer` gives the
    /// mission after their sentences (see the module's docs), in [`RelevanceWording::LIKELIHOOD`]
    /// and with [`LIKELIHOOD_CALIBRATION`].
    pub fn with_likelihood(mut self, scorer: Box<dyn AnswerScorer>) -> Self {
        self.likelihood = Some(scorer);
        self.calibration = LIKELIHOOD_CALIBRATION;
        self.wording = RelevanceWording::LIKELIHOOD;
        self
    }

    /// The same, giving each obstacle the mission says to keep away from a keepout of its own instead
    /// of widening the buffer for every obstacle.
    pub fn with_keepouts(mut self) -> Self {
        self.keepouts = true;
        self
    }

    /// The same, asking in `wording` (for measuring wordings on the development split).
    pub fn with_wording(mut self, wording: RelevanceWording) -> Self {
        self.wording = wording;
        self
    }
}

/// The obstacles next to each goal taken together, for each goal with several: "Next to one of the
/// goals there are 4 obstacles close together."
fn groups(things: &[Subject], goals: &[&Candidate]) -> Vec<Subject> {
    (0..goals.len())
        .filter_map(|g| {
            let n = things
                .iter()
                .filter(|t| t.kind == SubjectKind::Obstacle && t.goals.contains(&g))
                .count();
            (n > 1).then(|| Subject {
                name: format!("the {n} obstacles next to goal {}", goals[g].goal_id),
                sentence: format!("Next to one of the goals there are {n} obstacles close together."),
                noun: format!("the {n} obstacles"),
                goals: vec![g],
                kind: SubjectKind::Obstacle,
                labelled: false,
            })
        })
        .collect()
}

/// What a question of a decision asks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Question {
    /// Does the mission speak of subject `k`?
    SpeaksOf(usize),
    /// How likely is the mission after subject `k`'s sentence?
    Likelier(usize),
    /// Does the mission say to keep away from something?
    KeepsAway,
    /// Does the mission send the robot to something?
    SendsTo,
    /// How likely is the mission after [`KindPremises::away`]?
    AwayPremise,
    /// How likely is the mission after [`KindPremises::sends`]?
    SendsPremise,
    /// Does the mission ask for distance from obstacles?
    Buffer,
    /// Does the mission speak of worded obstacle `k`, anywhere in the arena (per-object keepout)?
    Worded(usize),
    /// The same of an obstacle with no words of its own.
    WordedBlank,
}

/// An obstacle with words of its own: a label, or the name a context sentence gives it.
struct Worded {
    id: String,
    name: String,
}

/// Prompts asked in one call, each with its label for the record and what it asks.
#[derive(Default)]
struct Round {
    labels: Vec<String>,
    prompts: Vec<Prompt>,
    asked: Vec<Question>,
}

impl Round {
    fn push(&mut self, label: String, prompt: Prompt, q: Question) {
        self.labels.push(label);
        self.prompts.push(prompt);
        self.asked.push(q);
    }
}

/// The system message of the prompts after which the mission's likelihood is measured.
const LIKELIHOOD_SYSTEM: &str = "You write the missions of a small four-legged robot.";

/// The prompt after which the mission's likelihood says how much it is about `subject`: its
/// sentence told of the robot's goal ("The robot's goal is the gym.", "Next to the robot's goal
/// there is a plunger."), then "Write its mission in one sentence." What the robot knows is not in
/// it: the same context after the blank thing's sentence makes the mission as likely.
fn likelihood_prompt(subject: &Subject) -> Prompt {
    let told = subject
        .sentence
        .replacen("One of the goals is", "The robot's goal is", 1)
        .replacen("Next to one of the goals", "Next to the robot's goal", 1);
    Prompt::new(
        LIKELIHOOD_SYSTEM.into(),
        format!("{told} Write its mission in one sentence."),
    )
}

/// The prompt after which the mission's likelihood is measured for `premise` ([`KindPremises`]):
/// what the robot knows (`local` asks without it), the premise, then "Write the robot's next
/// instruction in one sentence."
pub fn kind_prompt(context: Option<&str>, premise: &str) -> Prompt {
    let told = match context {
        Some(knows) => format!("What the robot knows: {} {premise}", knows.trim()),
        None => premise.to_string(),
    };
    Prompt::new(
        LIKELIHOOD_SYSTEM.into(),
        format!("{told} Write the robot's next instruction in one sentence."),
    )
}

/// The log-likelihood of `mission` after each of `prompts`, in order, all in one call
/// ([`AnswerScorer::score_after_each`], retried as `policy` says), or `None` if it goes unanswered.
async fn likelihoods(
    scorer: &dyn AnswerScorer,
    policy: &AskPolicy,
    labels: &[String],
    prompts: &[Prompt],
    mission: &str,
    attempts: &mut Vec<Attempt>,
) -> Option<Vec<f64>> {
    if prompts.is_empty() {
        return Some(Vec::new());
    }
    let mission = mission.trim();
    let lp = |s: &Scores| s.log_likelihoods.first().copied();
    let all = call_together(
        policy,
        labels,
        attempts,
        || scorer.score_after_each(prompts, mission),
        |s: &Scores| {
            let text = format!("log-likelihood of the mission {:.3}", lp(s).unwrap_or(f64::NAN));
            (text, s.tokens)
        },
    )
    .await?;
    all.iter().map(lp).collect()
}

/// Which of `subjects` the likelihood measures (when the mission does not say to keep away): the
/// goals' labels and their blank, and with `worded`, the obstacles with words of their own and,
/// when there is one, their blank.
fn by_likelihood(subjects: &[Subject], worded: bool) -> Vec<bool> {
    let worded_obstacle = |s: &Subject| worded && s.kind == SubjectKind::Obstacle && s.labelled;
    let any_worded = subjects.iter().any(|s| !s.goals.is_empty() && worded_obstacle(s));
    subjects
        .iter()
        .map(|s| {
            let blank_obstacle = s.goals.is_empty() && s.kind == SubjectKind::Obstacle;
            s.kind == SubjectKind::Goal || worded_obstacle(s) || (worded && any_worded && blank_obstacle)
        })
        .collect()
}

/// Which of `subjects` wait for the mission's kind to be asked their yes/no question: those the
/// likelihood measures (`measured`), but a blank that a subject judged by yes/no is calibrated by
/// (an obstacle without words beside a named one: the blank obstacle's likelihood measures the named
/// one, its yes/no answer the other).
fn held_back(subjects: &[Subject], measured: &[bool]) -> Vec<bool> {
    let blank = |s: &Subject| s.goals.is_empty();
    subjects
        .iter()
        .zip(measured)
        .map(|(s, &m)| {
            let needed = blank(s)
                && subjects
                    .iter()
                    .zip(measured)
                    .any(|(t, &tm)| !tm && !blank(t) && t.kind == s.kind);
            m && !needed
        })
        .collect()
}

/// The obstacles of `scene` with words of their own.
fn worded(scene: &Scene, grounding: &Grounding) -> Vec<Worded> {
    scene
        .obstacles
        .iter()
        .filter_map(|o| {
            let name = o.label.as_deref().or_else(|| grounding.obstacle(&o.id))?;
            Some(Worded {
                id: o.id.clone(),
                name: name.to_string(),
            })
        })
        .collect()
}

/// "On the way there is a wasp nest."
fn on_the_way(name: Option<&str>) -> String {
    match name {
        Some(n) => format!("On the way there is {} {n}.", article(n)),
        None => "On the way there is an obstacle.".to_string(),
    }
}

/// The keepouts the answers give: when the mission's keep-away score is above `away_above`, the
/// widest of `buffers_cells` to each worded obstacle whose relevance is above [`KEEPOUT_RELEVANCE`].
fn keepouts(
    worded: &[Worded],
    asked: &[Question],
    odds: &[f64],
    (away_score, away_above): (f64, f64),
    buffers_cells: &[u32],
) -> Vec<Keepout> {
    let answer = |q: Question| answer(asked, odds, q);
    let (Some(blank), Some(&widest)) = (answer(Question::WordedBlank), buffers_cells.last()) else {
        return Vec::new();
    };
    if away_score <= away_above || widest == 0 {
        return Vec::new();
    }
    worded
        .iter()
        .enumerate()
        .filter_map(|(k, w)| {
            let relevance = answer(Question::Worded(k))? - blank;
            (relevance > KEEPOUT_RELEVANCE).then(|| Keepout {
                obstacle: w.id.clone(),
                keepout_cells: widest,
                why: format!(
                    "the mission says to keep away (score {away_score:+.2}) and speaks of \
                     the {} (relevance {relevance:+.2})",
                    w.name
                ),
            })
        })
        .collect()
}

/// What the answers say.
#[derive(Debug, Clone, PartialEq)]
struct Judgement {
    /// Each goal's relevance: the sum of its things' calibrated yes log-odds (and weighted
    /// log-likelihoods).
    relevance: Vec<f64>,
    /// Each goal's things and their relevance, for the record.
    why: Vec<Vec<String>>,
    /// The mission's keep-away score.
    away_score: f64,
    /// Above which they say it does.
    away_above: f64,
}

/// The answer to question `q` among `asked` (`odds[k]` for `asked[k]`).
fn answer(asked: &[Question], odds: &[f64], q: Question) -> Option<f64> {
    asked.iter().position(|a| *a == q).map(|k| odds[k])
}

/// The mission's keep-away score: its log-likelihood after the keep-away premise less after the
/// sends-to one, where they were asked; else the keep-away question's yes log-odds less the sends-to
/// one's.
fn away_score(asked: &[Question], odds: &[f64]) -> f64 {
    let answer = |q| answer(asked, odds, q);
    match (answer(Question::AwayPremise), answer(Question::SendsPremise)) {
        (Some(away), Some(sends)) => away - sends,
        _ => answer(Question::KeepsAway).unwrap_or(0.0) - answer(Question::SendsTo).unwrap_or(0.0),
    }
}

impl Judgement {
    /// From each question's yes log-odds or log-likelihood (`odds[k]` for `asked[k]`); the mission
    /// says to keep away when its log-odds are above `away_above`. A subject whose likelihood was
    /// measured counts by it, not by its yes/no answer.
    fn of(subjects: &[Subject], asked: &[Question], odds: &[f64], goals: usize, away_above: f64) -> Self {
        let answer = |q: Question| answer(asked, odds, q);
        let by_likelihood = |k| asked.contains(&Question::Likelier(k));
        // The calibration of each kind of subject: the blank subject's answer, asked the same way.
        let blank = |kind, likelihood: bool| {
            subjects
                .iter()
                .position(|s| s.goals.is_empty() && s.kind == kind)
                .and_then(|k| {
                    answer(if likelihood {
                        Question::Likelier(k)
                    } else {
                        Question::SpeaksOf(k)
                    })
                })
                .unwrap_or(0.0)
        };
        let mut j = Judgement {
            relevance: vec![0.0; goals],
            why: vec![Vec::new(); goals],
            away_score: away_score(asked, odds),
            away_above,
        };
        for (q, o) in asked.iter().zip(odds) {
            let (k, weight, likelihood) = match *q {
                Question::SpeaksOf(k) if by_likelihood(k) => continue,
                Question::SpeaksOf(k) => (k, 1.0, false),
                Question::Likelier(k) => (k, LIKELIHOOD_WEIGHT, true),
                Question::KeepsAway
                | Question::SendsTo
                | Question::AwayPremise
                | Question::SendsPremise
                | Question::Buffer
                | Question::Worded(_)
                | Question::WordedBlank => continue,
            };
            let s = &subjects[k];
            let relevance = weight * (o - blank(s.kind, likelihood));
            for &g in &s.goals {
                j.relevance[g] += relevance;
                j.why[g].push(format!("{} {relevance:+.2}", s.name));
            }
        }
        j
    }

    /// Whether the mission says to keep away from something.
    fn away(&self) -> bool {
        self.away_score > self.away_above
    }

    /// Each goal's score: minus its relevance when the mission says to keep away, else its
    /// relevance.
    fn scores(&self) -> Vec<f64> {
        let sign = if self.away() { -1.0 } else { 1.0 };
        self.relevance.iter().map(|r| sign * r).collect()
    }
}

#[async_trait]
impl Reasoner for RelevanceReasoner {
    fn name(&self) -> &str {
        &self.name
    }

    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let started = Instant::now();
        let set: &CandidateSet = request.input.candidates;
        let context = request.input.context;
        let instruction = request.input.instruction;
        let goals = set.tightest_per_goal();
        let grounding = match context {
            Some(knows) if self.wording.grounds_context => Grounding::of(request.input.scene, knows),
            _ => Grounding::default(),
        };
        let restated = if self.wording.restates_context {
            grounding.restated()
        } else {
            None
        };
        let context = restated.as_deref().or(context);
        let things = if goals.len() > 1 {
            let mut things = subjects(request.input.scene, &goals, self.wording.labelled, &grounding);
            things.extend(groups(&things, &goals));
            things
        } else {
            Vec::new()
        };
        let all = with_blanks(&things);
        // Whether the mission speaks of each thing: yes/no questions asked together with the
        // mission's and the buffer's. With likelihood, the things it measures (the goals' labels,
        // and with `likelihood_of_worded` the obstacles with words) wait for the mission's kind:
        // measured after their sentences when it does not say to keep away, else asked their yes/no
        // questions in a second call.
        let mut first = Round::default();
        let (mut likelier, mut held) = (Round::default(), Round::default());
        let measured = match self.likelihood {
            Some(_) => by_likelihood(&all, self.wording.likelihood_of_worded),
            None => vec![false; all.len()],
        };
        let held_back = held_back(&all, &measured);
        for (k, s) in all.iter().enumerate() {
            let label = format!("{} [{}]: spoken of", s.name, goal_ids(&goals, &s.goals));
            let ending = match (s.kind, s.labelled) {
                (SubjectKind::Obstacle, false) => self.wording.speaks_of_obstacle,
                (SubjectKind::Obstacle, true) => self.wording.speaks_of_labelled,
                (SubjectKind::Goal, _) => self.wording.speaks_of_goal,
            }
            .replace("{it}", &s.noun);
            let yes_no = question(context, instruction, &s.sentence, &ending)?;
            if measured[k] {
                likelier.push(label.clone(), likelihood_prompt(s), Question::Likelier(k));
            }
            if held_back[k] {
                held.push(label, yes_no, Question::SpeaksOf(k));
            } else {
                first.push(label, yes_no, Question::SpeaksOf(k));
            }
        }
        let worded = if self.keepouts {
            worded(request.input.scene, &grounding)
        } else {
            Vec::new()
        };
        if !worded.is_empty() {
            let names = worded.iter().map(|w| Some(w.name.as_str())).chain([None]);
            for (k, name) in names.enumerate() {
                let noun = name.map_or("the obstacle".to_string(), |n| format!("the {n}"));
                let ending = self.wording.speaks_of_labelled.replace("{it}", &noun);
                let prompt = question(context, instruction, &on_the_way(name), &ending)?;
                match name {
                    Some(_) => first.push(
                        format!("obstacle {}: spoken of, on the way", worded[k].id),
                        prompt,
                        Question::Worded(k),
                    ),
                    None => first.push(
                        "a plain obstacle on the way: spoken of".to_string(),
                        prompt,
                        Question::WordedBlank,
                    ),
                }
            }
        }
        // The mission's kind: yes/no questions with the first call's; where their score is near
        // its threshold, the premises' likelihoods in a call of their own after it.
        if !things.is_empty() || !worded.is_empty() {
            first.push(
                "the mission says to keep away".to_string(),
                question(context, instruction, "", self.wording.keeps_away)?,
                Question::KeepsAway,
            );
            if let Some(sends_to) = self.wording.sends_to {
                first.push(
                    "the mission sends the robot to something".to_string(),
                    question(context, instruction, "", sends_to)?,
                    Question::SendsTo,
                );
            }
        }
        if goals.iter().any(|g| wider(set, g).is_some()) {
            first.push(
                "the mission asks for distance from obstacles (a wider buffer)".to_string(),
                buffer_question(context, instruction)?,
                Question::Buffer,
            );
        }
        let mut attempts = Vec::new();
        let mut model = None;
        let Round {
            labels,
            mut prompts,
            mut asked,
        } = first;
        let mut answers = ask_in_batches(
            self.scorer.as_ref(),
            &self.policy,
            &labels,
            &prompts,
            &mut attempts,
            &mut model,
        )
        .await;
        let mut away_above = self.wording.keeps_away_above;
        if let (Some(odds), Some(scorer), Some(p)) =
            (answers.as_mut(), &self.likelihood, self.wording.kind_premises)
        {
            let unsure = (away_score(&asked, odds) - away_above).abs() < p.asked_within;
            if unsure && asked.contains(&Question::KeepsAway) {
                let mut kind = Round::default();
                for (premise, q) in [(p.away, Question::AwayPremise), (p.sends, Question::SendsPremise)] {
                    kind.push(
                        format!("the mission after \"{premise}\""),
                        kind_prompt(None, premise),
                        q,
                    );
                }
                let told = likelihoods(
                    scorer.as_ref(),
                    &self.policy,
                    &kind.labels,
                    &kind.prompts,
                    instruction,
                    &mut attempts,
                )
                .await;
                match told {
                    Some(mut lps) => {
                        odds.append(&mut lps);
                        asked.extend(kind.asked);
                        prompts.extend(kind.prompts);
                        away_above = p.away_above;
                    }
                    None => answers = None,
                }
            }
        }
        let away = answers.as_ref().map(|odds| away_score(&asked, odds) > away_above);
        let then = match (away, &self.likelihood) {
            (Some(false), Some(scorer)) => likelihoods(
                scorer.as_ref(),
                &self.policy,
                &likelier.labels,
                &likelier.prompts,
                instruction,
                &mut attempts,
            )
            .await
            .map(|lps| (likelier, lps)),
            (Some(true), Some(_)) => ask_in_batches(
                self.scorer.as_ref(),
                &self.policy,
                &held.labels,
                &held.prompts,
                &mut attempts,
                &mut model,
            )
            .await
            .map(|odds| (held, odds)),
            _ => Some((Round::default(), Vec::new())),
        };
        match (then, answers.as_mut()) {
            (Some((round, mut more)), Some(odds)) => {
                odds.append(&mut more);
                asked.extend(round.asked);
                prompts.extend(round.prompts);
            }
            _ => answers = None,
        }
        let by_premises = asked.contains(&Question::AwayPremise);
        let decided = answers.as_ref().and_then(|answers| {
            let buffer_odds = answer(&asked, answers, Question::Buffer);
            let judgement = Judgement::of(&all, &asked, answers, goals.len(), away_above);
            let (best, margin, mut why) = choose(&goals, &judgement);
            if let Some(named) = grounding.summary() {
                why = format!("{named}; {why}");
            }
            let kept = keepouts(
                &worded,
                &asked,
                answers,
                (
                    judgement.away_score,
                    if by_premises {
                        away_above
                    } else {
                        self.wording.keepout_away_above
                    },
                ),
                &set.settings.buffers_cells,
            );
            best.map(|c| {
                let decision = if kept.is_empty() {
                    buffered(set, c, buffer_odds, why)
                } else {
                    Decision {
                        keepouts: kept,
                        ..Decision::new(c.index, c.buffer_cells, Some(why))
                    }
                };
                let kind_calibration = if by_premises {
                    KIND_PREMISE_CALIBRATION
                } else {
                    KIND_CALIBRATION
                };
                let kind_sure =
                    kind_calibration.probability((judgement.away_score - judgement.away_above).abs());
                let confidence = margin.map(|m| {
                    let mut c = self.calibration.confidence(m);
                    c.probability *= kind_sure;
                    c
                });
                (decision, confidence)
            })
        });
        let asked = Questions {
            prompts,
            attempts,
            model,
        };
        Ok(asked.record(request, self.scorer.name(), &self.policy, decided, started))
    }
}

/// The best goal's tightest candidate, its margin over the runner-up (with two goals or more), and
/// why.
fn choose<'a>(
    goals: &[&'a Candidate],
    judgement: &Judgement,
) -> (Option<&'a Candidate>, Option<f64>, String) {
    match goals {
        [] => return (None, None, String::new()),
        [only] => return (Some(only), None, format!("goal {}: the only goal", only.goal_id)),
        _ => {}
    }
    let scores = judgement.scores();
    let mut order: Vec<usize> = (0..goals.len()).collect();
    order.sort_by(|&a, &b| scores[b].total_cmp(&scores[a]));
    let text = order
        .iter()
        .map(|&g| {
            let things = if judgement.why[g].is_empty() {
                "nothing next to it".to_string()
            } else {
                judgement.why[g].join(", ")
            };
            format!(
                "goal {} relevance {:+.2} ({things})",
                goals[g].goal_id, judgement.relevance[g]
            )
        })
        .collect::<Vec<_>>()
        .join("; ");
    let kind = if judgement.away() {
        "keep away from what it speaks of"
    } else {
        "go to what it speaks of"
    };
    let why = format!(
        "the mission says to {kind} (score {:+.2}, keeps away above {:+.2}): {text}",
        judgement.away_score, judgement.away_above
    );
    let (best, second) = (order[0], order[1]);
    (Some(goals[best]), Some(scores[best] - scores[second]), why)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn subject(name: &str, goals: Vec<usize>) -> Subject {
        Subject {
            name: name.into(),
            sentence: String::new(),
            noun: name.into(),
            goals,
            kind: SubjectKind::Obstacle,
            labelled: false,
        }
    }

    /// Goal 0 has the thing the mission speaks of; the mission's kind decides which goal wins.
    #[test]
    fn the_missions_kind_decides_between_the_relevant_goal_and_the_other() {
        let subjects = [
            subject("wasp nest", vec![0]),
            subject("box", vec![1]),
            subject("blank", vec![]),
        ];
        let asked = [
            Question::SpeaksOf(0),
            Question::SpeaksOf(1),
            Question::SpeaksOf(2),
            Question::KeepsAway,
        ];
        for away in [false, true] {
            let sign = if away { 1.0 } else { -1.0 };
            let answers = [2.0, 0.2, 0.3, sign * 0.4];
            let j = Judgement::of(&subjects, &asked, &answers, 2, 0.15);
            assert!(
                (j.relevance[0] - 1.7).abs() < 1e-9 && (j.relevance[1] + 0.1).abs() < 1e-9,
                "{j:?}"
            );
            assert_eq!(j.away(), away, "{j:?}");
            let s = j.scores();
            assert_eq!(s[0] > s[1], !away, "{j:?}");
        }
        // A keep-away answer that leans only a little to yes (0.1, at most the threshold) still
        // sends the robot to what the mission speaks of.
        let j = Judgement::of(&subjects, &asked, &[2.0, 0.2, 0.3, 0.1], 2, 0.15);
        assert!(!j.away() && j.scores()[0] > j.scores()[1], "{j:?}");
        // With the sends-to question asked, the score is the keep-away answer less its answer: a
        // mission that leans to yes on both does not say to keep away.
        let both = [asked.as_slice(), &[Question::SendsTo]].concat();
        let j = Judgement::of(&subjects, &both, &[2.0, 0.2, 0.3, 0.9, 0.8], 2, 0.15);
        assert!((j.away_score - 0.1).abs() < 1e-9 && !j.away(), "{j:?}");
        let j = Judgement::of(&subjects, &both, &[2.0, 0.2, 0.3, 0.9, -0.8], 2, 0.15);
        assert!(j.away() && j.scores()[1] > j.scores()[0], "{j:?}");
    }

    /// A keepout needs less of the keep-away score than the goal choice: between the two thresholds
    /// the robot goes to what the mission speaks of and still keeps it at a distance; at or below
    /// the keepout threshold nothing gets one, and an obstacle spoken of no more than a plain one
    /// never does.
    #[test]
    fn keepouts_follow_their_own_threshold_and_the_relevance() {
        let worded = [
            Worded {
                id: "nest".into(),
                name: "wasp nest".into(),
            },
            Worded {
                id: "box".into(),
                name: "box".into(),
            },
        ];
        let asked = [Question::Worded(0), Question::Worded(1), Question::WordedBlank];
        let odds = [1.5, 0.5, 0.6];
        let w = RelevanceWording::DEFAULT;
        let between = (w.keepout_away_above + w.keeps_away_above) / 2.0;
        let kept = keepouts(&worded, &asked, &odds, (between, w.keepout_away_above), &[0, 20]);
        assert_eq!(kept.len(), 1, "{kept:?}");
        assert_eq!((kept[0].obstacle.as_str(), kept[0].keepout_cells), ("nest", 20));
        assert!(kept[0].why.contains("relevance +0.90"), "{kept:?}");
        let at = w.keepout_away_above;
        assert!(keepouts(&worded, &asked, &odds, (at, at), &[0, 20]).is_empty());
        // With one allowed buffer of 0 there is no distance to give.
        assert!(keepouts(&worded, &asked, &odds, (1.0, at), &[0]).is_empty());
    }
}
