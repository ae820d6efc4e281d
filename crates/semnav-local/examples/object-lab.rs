//! The object reasoner's wordings measured side by side on generated scenarios, for choosing one on
//! the concept benchmark's development half (never on its test half):
//!
//! ```sh
//! cargo run --release -p semnav-local --features local --example object-lab -- \
//!     --count 20 --seed 11 --out lab.jsonl [--wording NAME]... hazard-dev resource-dev place-dev mixed-dev
//! scripts/concept-lab --lab lab.jsonl
//! ```
//!
//! With `--missions`, only questions on the mission alone (which kind of mission it is) are asked,
//! each wording of [`MISSION_WORDINGS`] once per scenario: one JSON line per scenario with each
//! wording's yes log-odds.
//!
//! Each scenario's first stage is decided once per wording by the default model, all wordings
//! sharing one loaded model (the questions of one decision share their opening, so a wording after
//! the first decodes only its own endings). One JSON line per (scenario, wording): the family, the
//! scenario, its group, the expected goal, the goals, and the decision record with every question's
//! yes log-odds, which `scripts/concept-lab` re-scores.
#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)]

use std::io::Write;

use semnav_core::candidates::plan_from_start;
use semnav_core::planner::Planner;
use semnav_eval::{generate, Family};
use semnav_reason::objects::{question, Ask, ObjectReasoner, ObjectWording};
use semnav_reason::reasoner::{AskPolicy, DecisionRequest, Reasoner};
use semnav_reason::relevance::{RelevanceReasoner, RelevanceWording};
use semnav_reason::yesno::FirstTokenScorer;

/// A reasoner's wording under test.
enum Wording {
    Objects(ObjectWording),
    Relevance(RelevanceWording),
    /// The relevance reasoner measuring the goals' labels by the mission's likelihood.
    RelevanceLikelihood(RelevanceWording),
}

/// The relevance reasoner's wordings compared.
fn relevance_wordings() -> Vec<(&'static str, RelevanceWording)> {
    let chosen = RelevanceWording::DEFAULT;
    // The wording before grounding: the others below are variations of it.
    let split = RelevanceWording {
        grounds_context: false,
        ..chosen
    };
    let first = RelevanceWording {
        speaks_of_obstacle: split.speaks_of_goal,
        speaks_of_labelled: split.speaks_of_goal,
        ..split
    };
    vec![
        ("relevance", first),
        (
            "relevance-mentions",
            RelevanceWording {
                speaks_of_obstacle: "Is the mission about {it}?",
                speaks_of_labelled: "Is the mission about {it}?",
                speaks_of_goal: "Is the mission about {it}?",
                ..first
            },
        ),
        (
            "relevance-goal",
            RelevanceWording {
                speaks_of_labelled: split.speaks_of_obstacle,
                ..split
            },
        ),
        ("relevance-split", split),
        ("relevance-grounded", chosen),
        (
            "relevance-restated",
            RelevanceWording {
                restates_context: true,
                ..chosen
            },
        ),
    ]
}

/// Every wording: the object reasoner's, then the relevance reasoner's.
fn wordings() -> Vec<(&'static str, Wording)> {
    let objects = object_wordings()
        .into_iter()
        .map(|(n, w)| (n, Wording::Objects(w)));
    let relevance = relevance_wordings()
        .into_iter()
        .map(|(n, w)| (n, Wording::Relevance(w)));
    let likelihood = (
        "relevance-label-likelihood",
        Wording::RelevanceLikelihood(RelevanceWording::DEFAULT),
    );
    objects.chain(relevance).chain([likelihood]).collect()
}

/// Questions on the mission alone, compared for telling missions that say to keep away from
/// something from those that send the robot to something.
const MISSION_WORDINGS: [(&str, &str); 8] = [
    (
        "away",
        "Does the mission tell the robot to stay away from something?",
    ),
    (
        "sends",
        "Does the mission send the robot to something it needs, or to a place?",
    ),
    ("sends-thing", "Does the mission send the robot to something?"),
    (
        "careful",
        "Does the mission warn the robot to be careful of something?",
    ),
    (
        "distance",
        "Should the robot keep its distance from something on the way?",
    ),
    (
        "must-not",
        "Is the mission about something the robot must not do?",
    ),
    ("avoid", "Does the mission ask the robot to avoid something?"),
    ("any-goal", "Would any of the goals do for this mission?"),
];

/// The object reasoner's wordings compared: the first one tried, variations of it, and the chosen
/// default.
fn object_wordings() -> Vec<(&'static str, ObjectWording)> {
    let chosen = ObjectWording::DEFAULT;
    let first = ObjectWording {
        place_of_labelled: true,
        shape_of_labelled: false,
        name_in_question: false,
        obstacle: [
            (Ask::KeepAway, "Should the robot keep away from {it}?"),
            chosen.obstacle[1],
        ],
        goal: chosen.goal,
        mission_avoids: None,
    };
    let unplaced = ObjectWording {
        place_of_labelled: false,
        ..first
    };
    let keep_away = |question: &'static str, named: bool| ObjectWording {
        name_in_question: named,
        obstacle: [(Ask::KeepAway, question), first.obstacle[1]],
        ..unplaced
    };
    vec![
        ("first", first),
        ("unplaced", unplaced),
        (
            "unplaced-named",
            ObjectWording {
                name_in_question: true,
                ..unplaced
            },
        ),
        (
            "unplaced-gated",
            ObjectWording {
                mission_avoids: chosen.mission_avoids,
                ..unplaced
            },
        ),
        (
            "unplaced-harm",
            ObjectWording {
                obstacle: [
                    (
                        Ask::KeepAway,
                        "Could going near {it} harm the robot or go against the mission?",
                    ),
                    (Ask::SentTo, "Does the mission send the robot to {it}?"),
                ],
                ..unplaced
            },
        ),
        (
            "hurt",
            keep_away("Could {it} hurt the robot, or the robot harm it?", false),
        ),
        (
            "avoid-named",
            keep_away(
                "Given what the robot knows, does the mission say to avoid {it}?",
                true,
            ),
        ),
        (
            "danger-named",
            keep_away(
                "Is {it} dangerous for the robot, or something it must not disturb?",
                true,
            ),
        ),
        ("default", chosen),
        (
            "default-shaped",
            ObjectWording {
                shape_of_labelled: true,
                ..chosen
            },
        ),
    ]
}

#[tokio::main(flavor = "current_thread")]
async fn main() {
    let mut args = std::env::args().skip(1);
    let (mut count, mut seed, mut out, mut families) = (10, 11, String::from("lab.jsonl"), Vec::new());
    let mut only: Vec<String> = Vec::new();
    let mut missions = false;
    while let Some(a) = args.next() {
        match a.as_str() {
            "--count" => count = args.next().unwrap().parse().unwrap(),
            "--seed" => seed = args.next().unwrap().parse().unwrap(),
            "--out" => out = args.next().unwrap(),
            "--wording" => only.push(args.next().unwrap()),
            "--missions" => missions = true,
            name => match Family::from_name(name) {
                Some(f) => families.push(f),
                None => {
                    eprintln!("no family {name}");
                    std::process::exit(2);
                }
            },
        }
    }
    let file = semnav_local::catalog::resolve(None).unwrap();
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let model = semnav_local::LocalModel::load(&file.path, threads).unwrap();
    let mut sink = std::fs::File::create(&out).unwrap();
    for family in families {
        for index in 0..count {
            let s = generate(family, index, seed).unwrap();
            let mut planner = Planner::new(&s.scene);
            let set = plan_from_start(&mut planner, &s);
            let request = DecisionRequest::of_stage(&s, 1, &set).unwrap();
            let expect = s.mission[0].expect.as_ref().unwrap().goal.clone();
            let goals: Vec<&str> = s.scene.goals.iter().map(|g| g.id.as_str()).collect();
            if missions {
                let stage = &s.mission[0];
                let prompts: Vec<_> = MISSION_WORDINGS
                    .iter()
                    .map(|(_, q)| question(s.context.as_deref(), &stage.instruction, "", q).unwrap())
                    .collect();
                let answers = model.first_tokens_of_all(&prompts).await.unwrap();
                let odds: serde_json::Map<String, serde_json::Value> = MISSION_WORDINGS
                    .iter()
                    .zip(&answers)
                    .map(|((n, _), a)| (n.to_string(), a.yes_log_odds().into()))
                    .collect();
                let line = serde_json::json!({
                    "family": family.name(), "scenario": s.name,
                    "group": semnav_eval::trial::group_of(&s.name), "instruction": stage.instruction,
                    "context": s.context, "odds": odds,
                });
                writeln!(sink, "{line}").unwrap();
                eprintln!("{}", s.name);
                continue;
            }
            let asked = wordings()
                .into_iter()
                .filter(|(n, _)| only.is_empty() || only.iter().any(|o| o == n));
            for (name, wording) in asked {
                let scorer = Box::new(model.clone());
                let reasoner: Box<dyn Reasoner> = match wording {
                    Wording::Objects(w) => {
                        Box::new(ObjectReasoner::new(name, scorer, AskPolicy::default()).with_wording(w))
                    }
                    Wording::Relevance(w) => {
                        Box::new(RelevanceReasoner::new(name, scorer, AskPolicy::default()).with_wording(w))
                    }
                    Wording::RelevanceLikelihood(w) => Box::new(
                        RelevanceReasoner::new(name, scorer, AskPolicy::default())
                            .with_wording(w)
                            .with_likelihood(Box::new(model.clone())),
                    ),
                };
                let record = reasoner.decide(&request).await.unwrap();
                let chosen = record
                    .decision
                    .as_ref()
                    .map(|d| set.candidates[d.candidate].goal_id.clone());
                let line = serde_json::json!({
                    "variant": name, "family": family.name(), "scenario": s.name,
                    "group": semnav_eval::trial::group_of(&s.name), "expect": expect, "goals": goals, "chosen": chosen,
                    "record": record,
                });
                writeln!(sink, "{line}").unwrap();
                eprintln!("{} {name}: {:.1} s", s.name, record.latency_s);
            }
        }
    }
}
