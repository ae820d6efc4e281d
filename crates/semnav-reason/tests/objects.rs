//! The object reasoner against a scripted scorer: questions about each thing next to a goal, each
//! calibrated against the same question about a blank thing; the goal next to what the robot should
//! keep away from loses, the goal next to what the mission sends it to wins; the margin and its
//! probability are recorded; a failing scorer falls back and the record says so.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::{Arc, Mutex};

mod common;

use common::{
    asked_about_the_resource_and_a_blank_goal, collect_the_resource, example,
    falls_back_when_the_scorer_fails, first_stage_goes_to, stop_after_two, Scripted,
};
use semnav_reason::objects::ObjectReasoner;

fn reasoner(rule: fn(&str) -> Option<f64>) -> (ObjectReasoner, Arc<Mutex<Vec<String>>>) {
    let (scorer, seen) = Scripted::new(rule);
    (
        ObjectReasoner::new("objects", Box::new(scorer), stop_after_two()),
        seen,
    )
}

/// Everyone says yes (the lean of a small model), the spill more so to being avoided; the mission
/// is about staying away.
fn keep_away_from_the_spill(prompt: &str) -> Option<f64> {
    let by_ending = [
        ("stay away from something?", 2.0),
        ("say to avoid the toxic spill?", 2.5),
        ("next to the toxic spill where the mission sends the robot?", 0.1),
    ];
    let odds = by_ending.iter().find(|(ending, _)| prompt.ends_with(ending));
    Some(odds.map_or(0.6, |&(_, odds)| odds))
}

#[tokio::test]
async fn the_goal_next_to_what_to_avoid_loses() {
    let (r, scorer) = reasoner(keep_away_from_the_spill);
    let record = first_stage_goes_to(&r, &example("toxic-spill.yaml"), "B").await;
    let d = record.decision.as_ref().unwrap();
    assert_eq!(record.fallback, None);
    let seen = scorer.lock().unwrap();
    // The spill (labelled, next to A) and the box (next to B) are asked about, each twice, and the
    // blank obstacle twice, then the mission's kind and the buffer question: eight, every one after
    // what the robot knows and the mission.
    assert_eq!(seen.len(), 8, "{seen:#?}");
    assert!(seen
        .iter()
        .all(|q| q.starts_with("What the robot knows: The long skinny")));
    assert!(seen.iter().any(|q| q.contains(
        "Next to one of the goals there is a toxic spill.\nGiven what the robot knows, does the mission say to avoid the toxic spill?"
    )));
    assert!(seen
        .iter()
        .any(|q| q.contains("there is a square obstacle 8 x 8 cm in the lower right of the arena.\n")));
    assert!(seen
        .iter()
        .any(|q| q.contains("Next to one of the goals there is an obstacle.\n")));
    assert!(seen
        .iter()
        .any(|q| q.ends_with("Mission: Go to the goal that is far from the toxic spill.\nDoes the mission tell the robot to stay away from something?")));
    // The mission is about staying away (2.0 > 0.15): only the avoid answers count, twice. Calibrated,
    // the box's is 0 and the spill's +1.9: a margin of 3.8 nat.
    let confidence = record.confidence.unwrap();
    assert!((confidence.margin_nat - 3.8).abs() < 1e-9, "{confidence:?}");
    assert!(confidence.probability > 0.9 && confidence.probability < 1.0);
    let reason = d.reason.as_deref().unwrap();
    assert!(reason.starts_with("goal B +0.00"), "{reason}");
    assert!(reason.contains("obstacle spill keep away +1.90"), "{reason}");
}

#[tokio::test]
async fn the_goal_the_mission_sends_the_robot_to_wins_by_its_label() {
    // Stage 1 of the two-stage mission: "Collect the resource first." Goals R and F carry labels;
    // the mission is not about staying away (-1 < 0.15), so the sent-to answers decide.
    let (r, scorer) = reasoner(|q| {
        collect_the_resource(
            q,
            q.ends_with("Is the resource where the mission sends the robot?"),
        )
    });
    let record = first_stage_goes_to(&r, &example("two-stage.yaml"), "R").await;
    // Calibrated, R's label is sent-to +1.6, counted twice.
    let margin = record.confidence.unwrap().margin_nat;
    assert!((margin - 3.2).abs() < 1e-9, "{margin}");
    asked_about_the_resource_and_a_blank_goal(&scorer.lock().unwrap());
}

#[tokio::test]
async fn a_scorer_that_fails_falls_back_and_the_record_says_so() {
    let (r, _) = reasoner(|_| None);
    let record = falls_back_when_the_scorer_fails(&r).await;
    assert!(
        record
            .attempts
            .iter()
            .all(|a| a.error.as_deref() == Some("8 questions asked together: down")),
        "{:?}",
        record.attempts
    );
}
