//! The object reasoner's wordings measured side by side on generated scenarios, for choosing one on
//! the concept benchmark's development half (never on its test half):
//!
//! ```sh
//! cargo run --release -p semnav-local --features local --example object-lab -- \
//!     --count 20 --seed 11 --out lab.jsonl [--wording NAME]... hazard-dev resource-dev place-dev mixed-dev
//! scripts/concept-lab --lab lab.jsonl
//! ```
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
use semnav_reason::objects::{Ask, ObjectReasoner, ObjectWording};
use semnav_reason::prompt::PromptInput;
use semnav_reason::reasoner::{AskPolicy, DecisionContext, DecisionRequest, Reasoner};

/// The wordings compared.
fn wordings() -> Vec<(&'static str, ObjectWording)> {
    let base = ObjectWording::DEFAULT;
    vec![
        ("default", base),
        (
            "unplaced",
            ObjectWording {
                place_of_labelled: false,
                ..base
            },
        ),
        (
            "unplaced-named",
            ObjectWording {
                place_of_labelled: false,
                name_in_question: true,
                ..base
            },
        ),
        (
            "unplaced-gated",
            ObjectWording {
                place_of_labelled: false,
                mission_avoids: Some((
                    "Does the mission tell the robot to stay away from something?",
                    0.15,
                )),
                ..base
            },
        ),
        (
            "unplaced-harm",
            ObjectWording {
                place_of_labelled: false,
                obstacle: [
                    (
                        Ask::KeepAway,
                        "Could going near {it} harm the robot or go against the mission?",
                    ),
                    (Ask::SentTo, "Does the mission send the robot to {it}?"),
                ],
                ..base
            },
        ),
        (
            "hurt",
            ObjectWording {
                place_of_labelled: false,
                obstacle: [
                    (Ask::KeepAway, "Could {it} hurt the robot, or the robot harm it?"),
                    base.obstacle[1],
                ],
                ..base
            },
        ),
        (
            "avoid-named",
            ObjectWording {
                place_of_labelled: false,
                name_in_question: true,
                obstacle: [
                    (
                        Ask::KeepAway,
                        "Given what the robot knows, does the mission say to avoid {it}?",
                    ),
                    base.obstacle[1],
                ],
                ..base
            },
        ),
        (
            "avoid-named-gated",
            ObjectWording {
                place_of_labelled: false,
                name_in_question: true,
                obstacle: [
                    (
                        Ask::KeepAway,
                        "Given what the robot knows, does the mission say to avoid {it}?",
                    ),
                    base.obstacle[1],
                ],
                mission_avoids: Some((
                    "Does the mission tell the robot to stay away from something?",
                    0.15,
                )),
                ..base
            },
        ),
        (
            "avoid-named-gated-shaped",
            ObjectWording {
                shape_of_labelled: true,
                ..base
            },
        ),
        (
            "danger-named",
            ObjectWording {
                place_of_labelled: false,
                name_in_question: true,
                obstacle: [
                    (
                        Ask::KeepAway,
                        "Is {it} dangerous for the robot, or something it must not disturb?",
                    ),
                    base.obstacle[1],
                ],
                ..base
            },
        ),
    ]
}

#[tokio::main(flavor = "current_thread")]
async fn main() {
    let mut args = std::env::args().skip(1);
    let (mut count, mut seed, mut out, mut families) = (10, 11, String::from("lab.jsonl"), Vec::new());
    let mut only: Vec<String> = Vec::new();
    while let Some(a) = args.next() {
        match a.as_str() {
            "--count" => count = args.next().unwrap().parse().unwrap(),
            "--seed" => seed = args.next().unwrap().parse().unwrap(),
            "--out" => out = args.next().unwrap(),
            "--wording" => only.push(args.next().unwrap()),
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
            let request = DecisionRequest {
                context: DecisionContext {
                    scenario: &s.name,
                    stage: 1,
                },
                input: PromptInput {
                    scene: &s.scene,
                    context: s.context.as_deref(),
                    instruction: &s.mission[0].instruction,
                    candidates: &set,
                },
            };
            let expect = s.mission[0].expect.as_ref().unwrap().goal.clone();
            let goals: Vec<&str> = s.scene.goals.iter().map(|g| g.id.as_str()).collect();
            let chosen = wordings()
                .into_iter()
                .filter(|(n, _)| only.is_empty() || only.iter().any(|o| o == n));
            for (name, wording) in chosen {
                let reasoner = ObjectReasoner::new(name, Box::new(model.clone()), AskPolicy::default())
                    .with_wording(wording);
                let record = reasoner.decide(&request).await.unwrap();
                let line = serde_json::json!({
                    "variant": name, "family": family.name(), "scenario": s.name,
                    "group": semnav_eval::trial::group_of(&s.name), "expect": expect, "goals": goals,
                    "record": record,
                });
                writeln!(sink, "{line}").unwrap();
                eprintln!("{} {name}: {:.1} s", s.name, record.latency_s);
            }
        }
    }
}
