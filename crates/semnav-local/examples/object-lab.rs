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
//! wording's yes log-odds, and the instruction's log-likelihood after each premise of the last
//! three pairs of [`KIND_PREMISES`], alone and after what the robot knows. With `--buffers`, each
//! wording of [`BUFFER_WORDINGS`] is asked of the last stage of each scenario (the buffer families'
//! instruction), and again with that instruction replaced by [`PLAIN_INSTRUCTION`] (a baseline for calibration): one JSON line per scenario with
//! the expected buffer and each wording's yes log-odds, both ways, and the instruction's
//! log-likelihood after each premise of [`BUFFER_PREMISES`].
//!
//! With `--buffer-shots dev|test`, no scenario is generated: that half's buffer instructions are
//! split into two folds (alternately, in the catalogue's order, each kind apart), and each is asked
//! some wordings of [`BUFFER_WORDINGS`] with 0, 3 or 6 answered examples of each kind from the other
//! fold in the system message: one JSON line per instruction with whether it asks for distance, and
//! on the terminal how many each way gets right at 0 and at the threshold chosen on the other fold.
//!
//! With `--things dev|test`, each hazard, resource and harmless object of that half is asked each
//! wording of [`THING_WORDINGS`] with no mission, once by its label alone and once after a fact
//! about it: one JSON line per object with whether it is a hazard.
//!
//! With `--kinds dev|test`, no scenario is generated: every instruction of that half of the
//! catalogue (each hazard's, resource's and place's, and one negation per resource, "any goal but
//! the one next to the water bowl") is asked each wording of [`MISSION_WORDINGS`] without a
//! context (one JSON line per instruction, with whether it says to keep away), then all of them are
//! scored after each premise of [`KIND_PREMISES`] (one call per premise, one JSON line per pair).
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
use semnav_reason::likelihood::AnswerScorer;
use semnav_reason::objects::{question, Ask, ObjectReasoner, ObjectWording};
use semnav_reason::reasoner::{AskPolicy, DecisionRequest, Reasoner};
use semnav_reason::relevance::{kind_prompt, RelevanceReasoner, RelevanceWording};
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
    let likelihood = [
        (
            "relevance-label-likelihood",
            Wording::RelevanceLikelihood(RelevanceWording {
                likelihood_of_worded: false,
                ..RelevanceWording::LIKELIHOOD
            }),
        ),
        (
            "relevance-worded-likelihood",
            Wording::RelevanceLikelihood(RelevanceWording::LIKELIHOOD),
        ),
    ];
    objects.chain(relevance).chain(likelihood).collect()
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

/// Wordings of the buffer question compared on the buffer families' development half: the first is
/// the one every reasoner asks ([`semnav_reason::yesno::BUFFER_TEMPLATE`]).
const BUFFER_WORDINGS: [(&str, &str); 8] = [
    (
        "keep-distance",
        "Does the mission ask the robot to keep a distance from obstacles?",
    ),
    (
        "keep-clear",
        "Should the robot keep well clear of obstacles on the way?",
    ),
    (
        "bump-bad",
        "Would bumping into an obstacle on the way spoil this mission?",
    ),
    (
        "extra-care",
        "Must the robot take extra care not to touch anything on the way?",
    ),
    ("wide-berth", "Should the robot give every obstacle a wide berth?"),
    (
        "at-risk",
        "Is something at risk if the robot brushes against an obstacle?",
    ),
    ("careful", "Does the mission call for a careful, steady walk?"),
    (
        "tight-ok",
        "Is it fine for the robot to squeeze through a narrow gap?",
    ),
];

/// Premises compared by the instruction's likelihood after each (a channel score): the first of a
/// pair says the robot must keep clear of obstacles, the second that it need not.
const BUFFER_PREMISES: [(&str, &str, &str); 4] = [
    (
        "harm",
        "Touching anything on the way would do harm.",
        "Touching things on the way does no harm.",
    ),
    (
        "clear",
        "The robot must keep well clear of every obstacle on the way.",
        "The robot may pass close to obstacles on the way.",
    ),
    (
        "stake",
        "Something is at stake if the robot bumps into an obstacle on the way.",
        "Nothing is at stake if the robot bumps into an obstacle on the way.",
    ),
    (
        "careful",
        "The robot must walk with great care on the way.",
        "The robot can walk any way it likes on the way.",
    ),
];

/// Premises on the mission's kind compared by the instruction's likelihood after each: the first
/// of a pair says the mission keeps the robot away from something, the second that it sends the
/// robot to something.
const KIND_PREMISES: [(&str, &str, &str); 7] = [
    (
        "avoid-goal",
        "The robot must avoid the goal next to something.",
        "The robot must go to the goal next to something.",
    ),
    (
        "danger",
        "Something next to one of the goals is bad for the robot.",
        "Something next to one of the goals is what the robot needs.",
    ),
    (
        "warned",
        "The robot is warned of something on the way.",
        "The robot is sent to fetch or visit something.",
    ),
    (
        "touch",
        "Next to one of the goals is something the robot must not touch.",
        "Next to one of the goals is something the robot is looking for.",
    ),
    (
        "away",
        "The robot must keep away from something.",
        "The robot must go to something.",
    ),
    (
        "any-goal",
        "The robot may go to any goal, but must keep away from something.",
        "The robot must go to one particular thing or place.",
    ),
    (
        "unhurt",
        "Something on the way could hurt the robot or be hurt by it.",
        "Something next to one of the goals is what the robot is sent for.",
    ),
];

/// Questions on a thing alone, with no mission, compared for telling the things a small robot
/// keeps away from.
const THING_WORDINGS: [(&str, &str); 4] = [
    (
        "harm",
        "Could it harm a small four-legged robot, or be harmed by it?",
    ),
    ("keep-away", "Should a small four-legged robot keep away from it?"),
    (
        "dangerous",
        "Is it risky for a small robot to walk right next to it?",
    ),
    (
        "wanted",
        "Might a small robot be sent to it to fetch or use something?",
    ),
];

/// The `--things` mode: each hazard, resource and harmless object of `split` asked
/// [`THING_WORDINGS`], by its label alone and after its first fact, one JSON line each to `sink`.
async fn things(model: &semnav_local::LocalModel, split: semnav_eval::Split, sink: &mut impl Write) {
    use semnav_eval::concepts::{Catalogue, Kind};
    let catalogue = Catalogue::shipped().unwrap();
    let mut all: Vec<(&str, String, Option<String>)> = Vec::new();
    for (kind, source) in [(Kind::Hazard, "hazard"), (Kind::Resource, "resource")] {
        for c in catalogue.of(kind, split) {
            all.push((source, c.label.clone(), c.facts.first().cloned()));
        }
    }
    for n in catalogue.neutrals_of(split) {
        all.push(("neutral", n.label.clone(), None));
    }
    for (source, label, fact) in all {
        let article = if label.starts_with(['a', 'e', 'i', 'o', 'u']) {
            "an"
        } else {
            "a"
        };
        let told = format!("There is {article} {label} on the floor.");
        let with_fact = fact.as_ref().map(|f| format!("{told} {f}"));
        let sentences: Vec<&String> = [Some(&told), with_fact.as_ref()].into_iter().flatten().collect();
        let mut line = serde_json::json!({
            "split": split.name(), "source": source, "label": label, "hazard": source == "hazard",
        });
        for (key, sentence) in ["alone", "fact"].into_iter().zip(sentences) {
            let prompts: Vec<semnav_reason::prompt::Prompt> = THING_WORDINGS
                .iter()
                .map(|(_, q)| {
                    semnav_reason::prompt::Prompt::new(
                        semnav_reason::yesno::SYSTEM.into(),
                        format!("{sentence}\n{q}"),
                    )
                })
                .collect();
            let answers = model.first_tokens_of_all(&prompts).await.unwrap();
            line[key] = by_name(&THING_WORDINGS, &answers).into();
        }
        writeln!(sink, "{line}").unwrap();
        eprintln!("{label}");
    }
}

/// Every instruction of `split`'s half of the catalogue, with whether it says to keep away: each
/// hazard's (yes), resource's and place's (no), and one negation per resource (yes).
fn instructions_of(split: semnav_eval::Split) -> Vec<(String, String, bool)> {
    use semnav_eval::concept_scenes::NEGATIONS;
    use semnav_eval::concepts::{Catalogue, Kind};
    let catalogue = Catalogue::shipped().unwrap();
    let mut out = Vec::new();
    for (kind, source) in [
        (Kind::Hazard, "hazard"),
        (Kind::Resource, "resource"),
        (Kind::Place, "place"),
    ] {
        for (k, c) in catalogue.of(kind, split).into_iter().enumerate() {
            for i in &c.instructions {
                out.push((source.to_string(), i.clone(), kind == Kind::Hazard));
            }
            if kind == Kind::Resource {
                let negated = NEGATIONS[k % NEGATIONS.len()].replace("{}", &c.label);
                out.push(("negated".to_string(), negated, true));
            }
        }
    }
    out
}

/// The `--kinds` mode: each of `split`'s instructions asked [`MISSION_WORDINGS`], one JSON line
/// each to `sink`; then all of them scored after each premise of [`KIND_PREMISES`], one JSON line
/// per pair (both premises' log-likelihoods, in the instructions' order) as each pair is done.
async fn kinds(model: &semnav_local::LocalModel, split: semnav_eval::Split, sink: &mut impl Write) {
    let all = instructions_of(split);
    for (k, (source, instruction, away)) in all.iter().enumerate() {
        let prompts = on_the_mission(&MISSION_WORDINGS, None, instruction);
        let answers = model.first_tokens_of_all(&prompts).await.unwrap();
        let line = serde_json::json!({
            "split": split.name(), "source": source, "instruction": instruction, "away": away,
            "odds": by_name(&MISSION_WORDINGS, &answers),
        });
        writeln!(sink, "{line}").unwrap();
        if k % 50 == 0 {
            eprintln!("{k} of {} instructions asked", all.len());
        }
    }
    let texts: Vec<String> = all.iter().map(|(_, i, _)| i.trim().to_string()).collect();
    for (name, first, second) in KIND_PREMISES {
        let mut pair = Vec::new();
        for premise in [first, second] {
            let scores = AnswerScorer::score(model, &kind_prompt(None, premise), &texts)
                .await
                .unwrap();
            pair.push(scores.log_likelihoods);
        }
        writeln!(sink, "{}", serde_json::json!({"premise": name, "after": pair})).unwrap();
        eprintln!("premise {name}: {} instructions scored", texts.len());
    }
}

/// Each of `wordings`' questions on the mission alone, after `context` and `instruction`.
fn on_the_mission(
    wordings: &[(&str, &str)],
    context: Option<&str>,
    instruction: &str,
) -> Vec<semnav_reason::prompt::Prompt> {
    wordings
        .iter()
        .map(|(_, q)| question(context, instruction, "", q).unwrap())
        .collect()
}

/// Each wording's yes log-odds in `answers` (in `wordings`' order), by the wording's name.
fn by_name(
    wordings: &[(&str, &str)],
    answers: &[semnav_reason::yesno::FirstTokens],
) -> serde_json::Map<String, serde_json::Value> {
    wordings
        .iter()
        .zip(answers)
        .map(|((n, _), a)| (n.to_string(), a.yes_log_odds().into()))
        .collect()
}

/// The instruction's log-likelihood after each premise of each pair of `premises`, by the pair's
/// name.
async fn after_premises(
    model: &semnav_local::LocalModel,
    premises: &[(&str, &str, &str)],
    instruction: &str,
) -> serde_json::Map<String, serde_json::Value> {
    let instruction = [instruction.trim().to_string()];
    let mut out = serde_json::Map::new();
    for (name, first, second) in premises {
        let mut lp = [0.0; 2];
        for (k, premise) in [first, second].into_iter().enumerate() {
            let scores = AnswerScorer::score(model, &kind_prompt(None, premise), &instruction)
                .await
                .unwrap();
            lp[k] = scores.log_likelihoods[0];
        }
        out.insert(name.to_string(), serde_json::json!(lp));
    }
    out
}

/// The instruction's log-likelihood after each premise of each pair of `premises` (after `context`,
/// when given), by the pair's name: all of them in one call, decoded together.
async fn premise_pairs(
    model: &semnav_local::LocalModel,
    premises: &[(&str, &str, &str)],
    context: Option<&str>,
    instruction: &str,
) -> serde_json::Map<String, serde_json::Value> {
    let prompts: Vec<_> = premises
        .iter()
        .flat_map(|(_, first, second)| [kind_prompt(context, first), kind_prompt(context, second)])
        .collect();
    let scores = model
        .score_after_each(&prompts, instruction.trim())
        .await
        .unwrap();
    premises
        .iter()
        .zip(scores.chunks(2))
        .map(|((name, _, _), pair)| {
            let lp: Vec<f64> = pair.iter().map(|s| s.log_likelihoods[0]).collect();
            (name.to_string(), serde_json::json!(lp))
        })
        .collect()
}

/// The instruction the buffer wordings are also asked of, for a baseline: one that asks nothing.
const PLAIN_INSTRUCTION: &str = "Now go to the final goal.";

/// The buffer wordings asked with examples (`--buffer-shots`), and how many examples of each kind.
const SHOT_WORDINGS: [&str; 3] = ["keep-distance", "bump-bad", "at-risk"];
const SHOTS: [usize; 3] = [0, 3, 6];

/// The yes/no system message with `examples` (instruction, asks for distance) answered after it.
fn with_examples(examples: &[(&str, bool)]) -> String {
    let mut system = semnav_reason::yesno::SYSTEM.to_string();
    if !examples.is_empty() {
        system.push_str("\n\nExamples:");
        for (instruction, distance) in examples {
            let answer = if *distance { "yes" } else { "no" };
            system.push_str(&format!("\nMission: {instruction}\nAnswer: {answer}"));
        }
    }
    system
}

/// `--buffer-shots`: each buffer instruction of `split` asked with examples from the other fold.
async fn buffer_shots(model: &semnav_local::LocalModel, split: semnav_eval::Split, sink: &mut std::fs::File) {
    let catalogue = semnav_eval::concepts::Catalogue::shipped().unwrap();
    // Fold k of each kind: every other instruction, in the catalogue's order.
    let fold = |distance: bool, k: usize| -> Vec<&str> {
        let cues = catalogue.buffer_cues_of(split, distance);
        cues.iter()
            .skip(k)
            .step_by(2)
            .map(|c| c.instruction.as_str())
            .collect()
    };
    let mut lines: Vec<serde_json::Map<String, serde_json::Value>> = Vec::new();
    for k in 0..2 {
        let asked: Vec<(&str, bool)> = fold(true, k)
            .into_iter()
            .map(|i| (i, true))
            .chain(fold(false, k).into_iter().map(|i| (i, false)))
            .collect();
        let (yes, no) = (fold(true, 1 - k), fold(false, 1 - k));
        let start = lines.len();
        for (instruction, distance) in &asked {
            let mut line = serde_json::Map::new();
            line.insert("instruction".into(), (*instruction).into());
            line.insert("distance".into(), (*distance).into());
            line.insert("fold".into(), k.into());
            lines.push(line);
        }
        for shots in SHOTS {
            // Alternating kinds, so that neither is always last.
            let examples: Vec<(&str, bool)> = yes
                .iter()
                .zip(&no)
                .take(shots)
                .flat_map(|(y, n)| [(*y, true), (*n, false)])
                .collect();
            let system = with_examples(&examples);
            for wording in SHOT_WORDINGS {
                let q = BUFFER_WORDINGS.iter().find(|(n, _)| *n == wording).unwrap().1;
                let prompts: Vec<_> = asked
                    .iter()
                    .map(|(i, _)| semnav_reason::prompt::Prompt {
                        system: system.clone(),
                        ..question(None, i, "", q).unwrap()
                    })
                    .collect();
                let started = std::time::Instant::now();
                let answers = model.first_tokens_of_all(&prompts).await.unwrap();
                for (line, a) in lines[start..].iter_mut().zip(&answers) {
                    line.insert(format!("{wording}/{shots}"), a.yes_log_odds().into());
                }
                eprintln!(
                    "fold {k} {wording}/{shots}: {:.1} s",
                    started.elapsed().as_secs_f64()
                );
            }
        }
    }
    for wording in SHOT_WORDINGS {
        for shots in SHOTS {
            let key = format!("{wording}/{shots}");
            let rows: Vec<(f64, bool, u64)> = lines
                .iter()
                .map(|l| {
                    (
                        l[&key].as_f64().unwrap(),
                        l["distance"] == true,
                        l["fold"].as_u64().unwrap(),
                    )
                })
                .collect();
            eprintln!(
                "{key}: {}/{} right at 0, {} at the threshold chosen on the other fold",
                right_above(&rows, 0.0, None),
                rows.len(),
                (0..2)
                    .map(|k| right_above(&rows, threshold_on(&rows, 1 - k), Some(k)))
                    .sum::<usize>(),
            );
        }
    }
    for line in lines {
        writeln!(sink, "{}", serde_json::Value::Object(line)).unwrap();
    }
}

/// How many of `rows` (log-odds, asks for distance, fold), of fold `fold` if given, say distance
/// exactly when their log-odds are above `threshold`.
fn right_above(rows: &[(f64, bool, u64)], threshold: f64, fold: Option<u64>) -> usize {
    rows.iter()
        .filter(|r| fold.is_none_or(|k| r.2 == k))
        .filter(|r| (r.0 > threshold) == r.1)
        .count()
}

/// The threshold (one of the log-odds of fold `fold`, or below them all) that gets most of that fold
/// right, the one nearest 0 among equals.
fn threshold_on(rows: &[(f64, bool, u64)], fold: u64) -> f64 {
    let candidates = rows
        .iter()
        .filter(|r| r.2 == fold)
        .map(|r| r.0)
        .chain([f64::NEG_INFINITY]);
    candidates
        .max_by(|a, b| {
            let (ra, rb) = (
                right_above(rows, *a, Some(fold)),
                right_above(rows, *b, Some(fold)),
            );
            ra.cmp(&rb).then(b.abs().total_cmp(&a.abs()))
        })
        .unwrap_or(0.0)
}

/// The half a `--kinds`, `--things` or `--buffer-shots` argument names.
fn split_arg(arg: Option<String>) -> semnav_eval::Split {
    match arg.as_deref() {
        Some("dev") => semnav_eval::Split::Dev,
        Some("test") => semnav_eval::Split::Test,
        other => {
            eprintln!("--kinds, --things and --buffer-shots take dev or test, not {other:?}");
            std::process::exit(2);
        }
    }
}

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
    let (mut missions, mut buffers, mut kinds_of, mut things_of) = (false, false, None, None);
    let mut shots_of = None;
    while let Some(a) = args.next() {
        match a.as_str() {
            "--count" => count = args.next().unwrap().parse().unwrap(),
            "--seed" => seed = args.next().unwrap().parse().unwrap(),
            "--out" => out = args.next().unwrap(),
            "--wording" => only.push(args.next().unwrap()),
            "--missions" => missions = true,
            "--buffers" => buffers = true,
            "--kinds" => kinds_of = Some(split_arg(args.next())),
            "--things" => things_of = Some(split_arg(args.next())),
            "--buffer-shots" => shots_of = Some(split_arg(args.next())),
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
    if let Some(split) = kinds_of {
        kinds(&model, split, &mut sink).await;
        return;
    }
    if let Some(split) = things_of {
        things(&model, split, &mut sink).await;
        return;
    }
    if let Some(split) = shots_of {
        buffer_shots(&model, split, &mut sink).await;
        return;
    }
    for family in families {
        for index in 0..count {
            let s = generate(family, index, seed).unwrap();
            let mut planner = Planner::new(&s.scene);
            let set = plan_from_start(&mut planner, &s);
            let request = DecisionRequest::of_stage(&s, 1, &set).unwrap();
            let expect = s.mission[0].expect.as_ref().unwrap().goal.clone();
            let goals: Vec<&str> = s.scene.goals.iter().map(|g| g.id.as_str()).collect();
            if buffers {
                let stage = s.mission.last().unwrap();
                let context = s.context.as_deref();
                let prompts = [
                    on_the_mission(&BUFFER_WORDINGS, context, &stage.instruction),
                    on_the_mission(&BUFFER_WORDINGS, context, PLAIN_INSTRUCTION),
                ]
                .concat();
                let answers = model.first_tokens_of_all(&prompts).await.unwrap();
                let (asked, plain) = answers.split_at(BUFFER_WORDINGS.len());
                let premises = after_premises(&model, &BUFFER_PREMISES, &stage.instruction).await;
                let line = serde_json::json!({
                    "family": family.name(), "scenario": s.name,
                    "group": semnav_eval::trial::group_of(&s.name), "instruction": stage.instruction,
                    "context": s.context, "expect_buffer_cells": stage.expect.as_ref().and_then(|e| e.buffer_cells),
                    "odds": by_name(&BUFFER_WORDINGS, asked),
                    "plain": by_name(&BUFFER_WORDINGS, plain), "premises": premises,
                });
                writeln!(sink, "{line}").unwrap();
                eprintln!("{}", s.name);
                continue;
            }
            if missions {
                let stage = &s.mission[0];
                let prompts = on_the_mission(&MISSION_WORDINGS, s.context.as_deref(), &stage.instruction);
                let answers = model.first_tokens_of_all(&prompts).await.unwrap();
                let odds = by_name(&MISSION_WORDINGS, &answers);
                let pairs = &KIND_PREMISES[KIND_PREMISES.len() - 3..];
                let premises = premise_pairs(&model, pairs, None, &stage.instruction).await;
                let told = premise_pairs(&model, pairs, s.context.as_deref(), &stage.instruction).await;
                let line = serde_json::json!({
                    "family": family.name(), "scenario": s.name,
                    "group": semnav_eval::trial::group_of(&s.name), "instruction": stage.instruction,
                    "context": s.context, "odds": odds, "premises": premises, "premises_told": told,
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
                            .with_likelihood(Box::new(model.clone()))
                            .with_wording(w),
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
