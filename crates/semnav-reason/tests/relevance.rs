//! The relevance reasoner against a scripted scorer: each thing next to a goal is asked whether the
//! mission speaks of it, calibrated against a blank thing; the mission alone whether it says to avoid
//! something, less whether it sends the robot to something; the most relevant goal wins when the mission sends the robot, the least relevant when it says
//! to keep away; a failing scorer falls back and the record says so. An obstacle known only by its
//! outline is asked about by the name the context gives it. With per-object keepout, what the mission
//! says to keep away from gets the widest buffer as a keepout of its own, and nothing else does.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::{Arc, Mutex};

mod common;

use common::{
    asked_about_the_resource_and_a_blank_goal, collect_the_resource, example,
    falls_back_when_the_scorer_fails, first_candidates, first_stage, first_stage_goes_to, stop_after_two,
    Scripted,
};
use semnav_reason::reasoner::Reasoner;
use semnav_reason::relevance::{RelevanceReasoner, RelevanceWording};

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
    // Calibrated, the spill's relevance is +1.9 and the box's 0: a margin of 1.9 nat.
    let confidence = record.confidence.unwrap();
    assert!((confidence.margin_nat - 1.9).abs() < 1e-9, "{confidence:?}");
    let reason = d.reason.as_deref().unwrap();
    assert!(reason.contains("keep away from what it speaks of"), "{reason}");
    assert!(reason.contains("obstacle spill +1.90"), "{reason}");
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
