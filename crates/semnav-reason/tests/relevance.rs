//! The relevance reasoner against a scripted scorer: each thing next to a goal is asked whether the
//! mission speaks of it, calibrated against a blank thing; the mission alone whether it says to avoid
//! something, less whether it sends the robot to something; the most relevant goal wins when the mission sends the robot, the least relevant when it says
//! to keep away; a failing scorer falls back and the record says so. An obstacle known only by its
//! outline is asked about by the name the context gives it. With per-object keepout, what the mission
//! says to keep away from gets the widest buffer as a keepout of its own, and nothing else does.
//! With likelihood, a goal's label's or a labelled obstacle's relevance is how much likelier it
//! makes the mission, when the mission sends the robot somewhere (when it says to keep away, the
//! yes/no answers judge), and where the yes/no kind questions are unsure, the mission's kind is how
//! much likelier the mission is after a keep-away premise than after a sends-to one.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::{Arc, Mutex};

mod common;

use common::{
    asked_about_the_resource_and_a_blank_goal, collect_the_resource, example,
    falls_back_when_the_scorer_fails, first_candidates, first_stage, first_stage_goes_to, stop_after_two,
    Scripted,
};
use semnav_reason::likelihood::{AnswerScorer, Scores};
use semnav_reason::prompt::Prompt;
use semnav_reason::reasoner::{BackendError, Fallback, Reasoner};
use semnav_reason::relevance::{
    RelevanceReasoner, RelevanceWording, CALIBRATION, KIND_CALIBRATION, KIND_PREMISES,
    KIND_PREMISE_CALIBRATION, LIKELIHOOD_CALIBRATION, LIKELIHOOD_WEIGHT,
};

fn reasoner(rule: fn(&str) -> Option<f64>) -> (RelevanceReasoner, Arc<Mutex<Vec<String>>>) {
    let (scorer, seen) = Scripted::new(rule);
    (
        RelevanceReasoner::new("relevance", Box::new(scorer), stop_after_two()),
        seen,
    )
}

/// The mission speaks of the spill (and the model says yes to everything a little); whether it says
/// to avoid something is `away`'s log-odds (less the 0.6 of every other question, whether it sends
/// the robot to something among them).
fn spill_rule(away: f64) -> impl Fn(&str) -> Option<f64> {
    move |q: &str| {
        Some(if q.ends_with("ask the robot to avoid something?") {
            away
        } else if q.contains("speak of the toxic spill") {
            2.5
        } else {
            0.6
        })
    }
}

#[tokio::test]
async fn the_goal_next_to_what_the_mission_speaks_of_loses_when_it_says_keep_away() {
    let (r, seen) = reasoner(|q| spill_rule(2.0)(q));
    let record = first_stage_goes_to(&r, &example("toxic-spill.yaml"), "B").await;
    let d = record.decision.as_ref().unwrap();
    assert_eq!(record.fallback, None);
    // The spill next to A, the box next to B, the blank obstacle, the mission twice (avoids
    // something, sends the robot to something), the buffer: six questions, each after what the
    // robot knows and the mission.
    let seen = seen.lock().unwrap();
    assert_eq!(seen.len(), 6, "{seen:#?}");
    assert!(seen
        .iter()
        .any(|q| q.ends_with("Does the mission send the robot to something?")));
    assert!(seen.iter().any(|q| q.contains(
        "Next to one of the goals there is a toxic spill.\nDoes the mission speak of the toxic spill, in any words?"
    )));
    // Calibrated, the spill's relevance is +1.9 and the box's 0: a margin of 1.9 nat. The
    // keep-away score (2.0 less 0.6) is 1.3 nat above its threshold: the kind is sure.
    let confidence = record.confidence.unwrap();
    assert!((confidence.margin_nat - 1.9).abs() < 1e-9, "{confidence:?}");
    let sure = CALIBRATION.probability(1.9) * KIND_CALIBRATION.probability(1.3);
    assert!((confidence.probability - sure).abs() < 1e-9, "{confidence:?}");
    assert!(KIND_CALIBRATION.probability(1.3) > 0.99);
    let reason = d.reason.as_deref().unwrap();
    assert!(reason.contains("keep away from what it speaks of"), "{reason}");
    assert!(reason.contains("obstacle spill +1.90"), "{reason}");
}

#[tokio::test]
async fn a_mission_whose_kind_is_a_coin_flip_makes_an_unsure_decision_however_wide_the_margin() {
    // The keep-away score is 0.15 (0.75 less 0.6), just above the 0.1 that says keep away.
    let (r, _) = reasoner(|q| spill_rule(0.75)(q));
    let record = first_stage_goes_to(&r, &example("toxic-spill.yaml"), "B").await;
    let confidence = record.confidence.unwrap();
    assert!((confidence.margin_nat - 1.9).abs() < 1e-9, "{confidence:?}");
    let kind_sure = KIND_CALIBRATION.probability(0.05);
    assert!(kind_sure < 0.6, "{kind_sure}");
    let expected = CALIBRATION.probability(1.9) * kind_sure;
    assert!((confidence.probability - expected).abs() < 1e-9, "{confidence:?}");
}

#[tokio::test]
async fn the_goal_next_to_what_the_mission_speaks_of_wins_when_it_sends_the_robot() {
    let (r, _) = reasoner(|q| spill_rule(-1.0)(q));
    let record = first_stage_goes_to(&r, &example("toxic-spill.yaml"), "A").await;
    let d = record.decision.as_ref().unwrap();
    assert!(d.reason.as_deref().unwrap().contains("go to what it speaks of"));
}

#[tokio::test]
async fn a_goal_label_counts_for_its_goal() {
    // Stage 1 of the two-stage mission: "Collect the resource first." between goals labelled
    // `resource` and `final goal`.
    let (r, seen) = reasoner(|q| collect_the_resource(q, q.contains("speak of the resource,")));
    first_stage_goes_to(&r, &example("two-stage.yaml"), "R").await;
    asked_about_the_resource_and_a_blank_goal(&seen.lock().unwrap());
}

#[tokio::test]
async fn a_scorer_that_fails_falls_back_and_the_record_says_so() {
    let (r, _) = reasoner(|_| None);
    falls_back_when_the_scorer_fails(&r).await;
}

/// toxic-spill with the spill's label taken off: only the context says what the long obstacle is.
fn described_spill() -> semnav_core::scene::Scenario {
    let mut s = example("toxic-spill.yaml");
    for o in &mut s.scene.obstacles {
        o.label = None;
    }
    s
}

#[tokio::test]
async fn an_obstacle_the_context_names_by_its_outline_is_asked_about_by_that_name() {
    let s = described_spill();
    let set = first_candidates(&s);
    let (r, seen) = reasoner(|q| spill_rule(2.0)(q));
    let record = r.decide(&first_stage(&s, &set)).await.unwrap();
    let d = record.decision.as_ref().unwrap();
    assert_eq!(set.candidates[d.candidate].goal_id, "B", "{record:?}");
    // "The long skinny obstacle is a toxic spill.": the long thin obstacle is the toxic spill.
    let asked = seen.lock().unwrap().clone();
    assert!(
        asked.iter().any(|q| q.ends_with(
            "Next to one of the goals there is a toxic spill.\nDoes the mission speak of the toxic spill, in any words?"
        )),
        "{asked:#?}"
    );
    assert!(
        d.reason
            .as_deref()
            .is_some_and(|r| r.starts_with("the context names obstacle spill the toxic spill; ")),
        "{d:?}"
    );
    // Without grounding, the same obstacle is asked about by its outline.
    let (plain, seen) = reasoner(|q| spill_rule(2.0)(q));
    let ungrounded = RelevanceWording {
        grounds_context: false,
        ..RelevanceWording::DEFAULT
    };
    let plain = plain.with_wording(ungrounded);
    plain.decide(&first_stage(&s, &set)).await.unwrap();
    assert!(
        !seen
            .lock()
            .unwrap()
            .iter()
            .any(|q| q.contains("there is a toxic spill")),
        "without grounding"
    );
}

#[tokio::test]
async fn with_keepouts_what_the_mission_says_to_keep_away_from_gets_the_widest_buffer_alone() {
    let s = example("toxic-spill.yaml");
    let set = first_candidates(&s);
    let widest = *set.settings.buffers_cells.last().unwrap();
    let away: fn(&str) -> Option<f64> = |q| spill_rule(2.0)(q);
    let towards: fn(&str) -> Option<f64> = |q| spill_rule(-1.0)(q);
    for (rule, kept) in [(away, true), (towards, false)] {
        let (scorer, seen) = Scripted::new(rule);
        let r = RelevanceReasoner::new("keepout", Box::new(scorer), stop_after_two()).with_keepouts();
        let record = r.decide(&first_stage(&s, &set)).await.unwrap();
        let d = record.decision.as_ref().unwrap();
        // The spill is the only obstacle with words: it and a blank obstacle are asked about on the
        // way, beside the six questions of the plain reasoner.
        let seen = seen.lock().unwrap();
        assert_eq!(seen.len(), 8, "{seen:#?}");
        assert!(seen.iter().any(|q| q.contains(
            "On the way there is a toxic spill.\nDoes the mission speak of the toxic spill, in any words?"
        )));
        if kept {
            assert_eq!(set.candidates[d.candidate].goal_id, "B", "{record:?}");
            assert_eq!(d.keepouts.len(), 1, "{d:?}");
            assert_eq!(d.keepouts[0].obstacle, "spill");
            assert_eq!(d.keepouts[0].keepout_cells, widest);
            assert!(d.keepouts[0].why.contains("relevance +1.90"), "{d:?}");
            // The distance goes to the spill; the path keeps the tightest buffer from the rest.
            assert_eq!(d.buffer_cells, set.settings.buffers_cells[0]);
        } else {
            assert!(d.keepouts.is_empty(), "{d:?}");
        }
    }
}

/// Each prompt a likelihood scorer was asked with, and the answers it was asked to score after it.
type Scored = Arc<Mutex<Vec<(String, Vec<String>)>>>;

/// Scores the mission after a prompt by `rule` (`None`: the call fails); remembers what it scored.
/// After the kind's premises, `rule` is asked "away" or "sends" for the premise.
struct ScriptedLikelihood {
    rule: fn(&str) -> Option<f64>,
    seen: Scored,
}

/// What a scripted likelihood rule is asked for a prompt: the kind's premise, or the prompt itself.
fn premise_or(q: &str) -> &str {
    if q.contains(KIND_PREMISES.away) {
        "away"
    } else if q.contains(KIND_PREMISES.sends) {
        "sends"
    } else {
        q
    }
}

/// The mission is 15 nats likelier after the sends-to premise than after the keep-away one (or the
/// reverse, `away`): far from the threshold.
fn kind_of(q: &str, away: bool) -> Option<f64> {
    match (q, away) {
        ("away", true) | ("sends", false) => Some(-5.0),
        ("away", false) | ("sends", true) => Some(-20.0),
        _ => None,
    }
}

#[async_trait::async_trait]
impl AnswerScorer for ScriptedLikelihood {
    fn name(&self) -> &str {
        "scripted-likelihood"
    }

    async fn score(&self, prompt: &Prompt, answers: &[String]) -> Result<Scores, BackendError> {
        self.seen
            .lock()
            .unwrap()
            .push((prompt.user.clone(), answers.to_vec()));
        let lp = (self.rule)(premise_or(&prompt.user)).ok_or_else(|| BackendError::Failed("down".into()))?;
        Ok(Scores {
            log_likelihoods: vec![lp; answers.len()],
            model: "scripted-model".into(),
            tokens: None,
        })
    }
}

/// The relevance reasoner measuring the goals' labels by likelihood as `rule` says; the yes/no
/// answers lean to yes a little on everything (0.6) and say the mission does not keep away, far
/// enough from the threshold that the kind's premises are not asked.
fn by_likelihood(rule: fn(&str) -> Option<f64>) -> (RelevanceReasoner, Arc<Mutex<Vec<String>>>, Scored) {
    by_likelihood_and(rule, |q| {
        Some(if q.ends_with("ask the robot to avoid something?") {
            -1.0
        } else {
            0.6
        })
    })
}

/// The same, the yes/no answers as `yes_no` says.
fn by_likelihood_and(
    rule: fn(&str) -> Option<f64>,
    yes_no: fn(&str) -> Option<f64>,
) -> (RelevanceReasoner, Arc<Mutex<Vec<String>>>, Scored) {
    let (scorer, yes_no) = Scripted::new(yes_no);
    let seen = Arc::new(Mutex::new(Vec::new()));
    let likelihood = ScriptedLikelihood {
        rule,
        seen: seen.clone(),
    };
    let r = RelevanceReasoner::new("relevance", Box::new(scorer), stop_after_two())
        .with_likelihood(Box::new(likelihood));
    (r, yes_no, seen)
}

/// The mission sends the robot, and is 3 nats likelier written for a goal that is a charging dock
/// than for a plain place.
fn dock_likelier(q: &str) -> Option<f64> {
    kind_of(q, false).or(Some(if q.contains("charging dock") { -7.0 } else { -10.0 }))
}

#[tokio::test]
async fn with_likelihood_a_goal_labels_relevance_is_how_much_likelier_it_makes_the_mission() {
    let s = example("low-battery.yaml");
    let (r, yes_no, seen) = by_likelihood(dock_likelier);
    // The dock is the far goal: only its label's likelihood sends the robot there.
    let record = first_stage_goes_to(&r, &s, "B").await;
    // The dock's label and a blank place, each told as the robot's goal, then the mission to score
    // after each (the yes/no kind questions are sure: no premise is asked).
    let seen = seen.lock().unwrap();
    let instruction = s.mission[0].instruction.trim().to_string();
    let told: Vec<&str> = seen.iter().map(|(q, _)| q.as_str()).collect();
    assert_eq!(
        told,
        [
            "The robot's goal is the charging dock. Write its mission in one sentence.",
            "The robot's goal is a place. Write its mission in one sentence."
        ]
    );
    assert!(seen
        .iter()
        .all(|(_, answers)| answers == std::slice::from_ref(&instruction)));
    // The obstacles stay yes/no questions; the label, measured by likelihood, is not asked that
    // way (the mission's kind is known before).
    let yes_no = yes_no.lock().unwrap();
    assert!(
        yes_no
            .iter()
            .any(|q| q.contains("Does the mission speak of the obstacle")),
        "{yes_no:#?}"
    );
    assert!(
        !yes_no.iter().any(|q| q.contains("charging dock, in any words")),
        "{yes_no:#?}"
    );
    // The label's relevance is 3 nats weighted, the obstacles' 0 (0.6 less the blank's 0.6).
    let relevance = 3.0 * LIKELIHOOD_WEIGHT;
    let confidence = record.confidence.unwrap();
    assert!((confidence.margin_nat - relevance).abs() < 1e-9, "{record:?}");
    // The keep-away score is -1.6 (-1.0 less 0.6), 1.7 nat below its threshold.
    let calibrated = LIKELIHOOD_CALIBRATION.probability(relevance) * KIND_CALIBRATION.probability(1.7);
    assert!((confidence.probability - calibrated).abs() < 1e-9, "{record:?}");
    assert!(record.attempts.iter().any(|a| a.raw_answer.as_deref()
        == Some("goal B's label [B]: spoken of: log-likelihood of the mission -7.000")));
    let reason = record.decision.unwrap().reason.unwrap();
    assert!(
        reason.contains(&format!("goal B's label {relevance:+.2}")),
        "{reason}"
    );
}

/// An obstacle with a label is measured by likelihood too when the mission sends the robot
/// somewhere; an obstacle without one stays a yes/no question, calibrated by the blank obstacle's.
#[tokio::test]
async fn with_likelihood_a_labelled_obstacle_is_measured_by_how_much_likelier_it_makes_the_mission() {
    let spill_likelier =
        |q: &str| kind_of(q, false).or(Some(if q.contains("toxic spill") { -7.0 } else { -10.0 }));
    let (r, _, seen) = by_likelihood(spill_likelier);
    let mut s = example("toxic-spill.yaml");
    s.mission[0].instruction = "Go and take a sample of the spilled chemicals.".into();
    s.mission[0].expect = None;
    // The spill is next to goal A: only its likelihood sends the robot there.
    let record = first_stage_goes_to(&r, &s, "A").await;
    let told: Vec<String> = seen.lock().unwrap().iter().map(|(q, _)| q.clone()).collect();
    assert_eq!(
        told,
        [
            "Next to the robot's goal there is a toxic spill. Write its mission in one sentence.",
            "Next to the robot's goal there is an obstacle. Write its mission in one sentence."
        ],
        "{record:?}"
    );
    let reason = record.decision.unwrap().reason.unwrap();
    assert!(
        reason.contains(&format!("obstacle spill {:+.2}", 3.0 * LIKELIHOOD_WEIGHT)),
        "{reason}"
    );
    // The box, without words, is judged by its yes/no answer less the blank obstacle's (both 0.6):
    // the blank is asked that way too, though its likelihood measures the spill.
    assert!(reason.contains("obstacle box +0.00"), "{reason}");
}

/// Where the yes/no kind questions are unsure (here they answer alike), the premises tell the
/// kind; when they say the mission keeps away, the labels' likelihood is not measured: their yes/no
/// questions, asked in a second yes/no call, judge them, and the goal the mission speaks of loses.
#[tokio::test]
async fn with_likelihood_a_mission_that_says_keep_away_judges_the_labels_by_yes_no() {
    let keep_away_from_the_dock = |q: &str| {
        Some(if q.contains("charging dock, in any words") {
            2.5
        } else {
            0.6
        })
    };
    let away_from_the_dock = |q: &str| kind_of(q, true);
    let (r, yes_no, seen) = by_likelihood_and(away_from_the_dock, keep_away_from_the_dock);
    let record = first_stage_goes_to(&r, &example("low-battery.yaml"), "A").await;
    // The kind's two premises only, without what the robot knows.
    let premise = |p: &str| format!("{p} Write the robot's next instruction in one sentence.");
    let told: Vec<String> = seen.lock().unwrap().iter().map(|(q, _)| q.clone()).collect();
    assert_eq!(
        told,
        [premise(KIND_PREMISES.away), premise(KIND_PREMISES.sends)],
        "{record:?}"
    );
    let yes_no = yes_no.lock().unwrap();
    assert!(
        yes_no.iter().any(|q| q.contains("charging dock, in any words")),
        "{yes_no:#?}"
    );
    let reason = record.decision.as_ref().unwrap().reason.clone().unwrap();
    assert!(reason.contains("goal B's label +1.90"), "{reason}");
    assert!(
        reason.contains("keep away from what it speaks of (score +15.00"),
        "{reason}"
    );
    // How sure the kind is comes from the premises' score, 12.48 nat above its threshold.
    let confidence = record.confidence.unwrap();
    let kind_sure = KIND_PREMISE_CALIBRATION.probability(15.0 - KIND_PREMISES.away_above);
    let margin = LIKELIHOOD_CALIBRATION.probability(confidence.margin_nat);
    assert!(
        (confidence.probability - margin * kind_sure).abs() < 1e-9,
        "{record:?}"
    );
}

#[tokio::test]
async fn with_likelihood_a_scorer_that_fails_falls_back_and_the_record_says_so() {
    let (r, _, _) = by_likelihood(|_| None);
    let s = example("low-battery.yaml");
    let set = first_candidates(&s);
    let record = r.decide(&first_stage(&s, &set)).await.unwrap();
    assert_eq!(record.fallback, Some(Fallback::Stop));
    assert_eq!(record.decision, None);
    // The yes/no questions answered in one call, then the first likelihood tried twice.
    let failed = record.attempts.iter().filter(|a| a.error.is_some()).count();
    assert_eq!(failed, 2, "{:#?}", record.attempts);
}
