//! The default model on the example scenarios: with the default reasoner (`local`) and the per-goal
//! questions (`local-goals`) it makes the expected choice in every stage of every example, goal and
//! buffer; under the decision grammar (`local-grammar`) every answer it writes is valid on the first
//! try. Skips, naming the command that fetches the model, when the file is missing.
#![cfg(feature = "local")]
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
mod stages;

use std::path::Path;

use semnav_core::candidates::CandidateSet;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;
use semnav_local::LocalModel;
use semnav_reason::prompt::PromptTemplates;
use semnav_reason::reasoner::{AskPolicy, DecisionRecord, Fallback, ModelReasoner, Reasoner};
use semnav_reason::relevance::RelevanceReasoner;
use semnav_reason::yesno::YesNoReasoner;

fn examples() -> Vec<Scenario> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut paths: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| scenario::load(p, &ParseOptions::default()).unwrap())
        .collect()
}

/// Every stage's decision by `reasoner`, each stage planned from the goal the previous one expects.
async fn decide_all(reasoner: &dyn Reasoner, s: &Scenario) -> Vec<(CandidateSet, DecisionRecord)> {
    let sets = stages::stage_sets(s);
    let mut records = Vec::new();
    for k in 0..sets.len() {
        records.push(reasoner.decide(&stages::request(s, &sets, k)).await.unwrap());
    }
    sets.into_iter().zip(records).collect()
}

/// No fallback, and a deadline far above any answer's time: these tests check the answers, not their
/// latency (the decision bench measures that). On a loaded CI machine the first, uncached warehouse
/// prompt (1010 tokens) took over the default 60 s, and the timeout counted as an invalid first try.
fn policy() -> AskPolicy {
    AskPolicy {
        fallback: Fallback::Stop,
        call_deadline: std::time::Duration::from_secs(600),
        ..AskPolicy::default()
    }
}

/// Every stage of every example decided by `reasoner`: the stages whose goal or buffer is not the
/// expected one. Each stage's answers are printed (`--nocapture`): the margins are thin. Decoding is
/// greedy on a fixed thread count: the same build gives the same logits; llama.cpp is built for the
/// building CPU (`.cargo/llama-host.cmake`), so another CPU may sum in another order.
async fn wrong_stages(reasoner: &dyn Reasoner) -> Vec<String> {
    let mut wrong = Vec::new();
    for s in examples() {
        for (k, (set, record)) in decide_all(reasoner, &s).await.into_iter().enumerate() {
            let expect = s.mission[k].expect.as_ref().unwrap();
            let d = record
                .decision
                .as_ref()
                .expect("no fallback with a working model");
            let chosen = &set.candidates[d.candidate];
            let answers: Vec<String> = record
                .attempts
                .iter()
                .filter_map(|a| a.raw_answer.clone())
                .collect();
            eprintln!(
                "{} {} stage {}: goal {} buffer {}; {}",
                reasoner.name(),
                s.name,
                k + 1,
                chosen.goal_id,
                d.buffer_cells,
                answers.join("; ")
            );
            let buffer_ok = expect.buffer_cells.is_none_or(|b| b == d.buffer_cells);
            if chosen.goal_id != expect.goal || !buffer_ok {
                wrong.push(format!(
                    "{} stage {}: chose goal {} buffer {}, expected {:?}; {answers:?}",
                    s.name,
                    k + 1,
                    chosen.goal_id,
                    d.buffer_cells,
                    expect,
                ));
            }
            if !record.attempts.is_empty() {
                assert_eq!(record.model.as_deref(), Some("qwen2.5-coder-1.5b-instruct"));
            }
        }
    }
    wrong
}

/// With the default model loaded (or skipped without it), the reasoner `make` builds on it gets every
/// stage of every example right.
async fn every_stage_as_expected(make: impl FnOnce(LocalModel) -> Box<dyn Reasoner>) {
    let _cores = common::model_cores().await;
    let Some(file) = common::model_file() else { return };
    let reasoner = make(LocalModel::load(&file, 2).unwrap());
    let wrong = wrong_stages(reasoner.as_ref()).await;
    assert!(wrong.is_empty(), "{wrong:#?}");
}

/// The default reasoner (`local`: the relevance reasoner, the goals' labels by likelihood).
#[tokio::test]
async fn the_default_reasoner_makes_the_expected_choice_in_every_stage_of_every_example() {
    every_stage_as_expected(|model| {
        Box::new(
            RelevanceReasoner::new("local", Box::new(model.clone()), policy())
                .with_likelihood(Box::new(model)),
        )
    })
    .await;
}

/// The per-goal questions (`local-goals`). Their margins were measured with three questions per goal
/// and the buffer question decoded together: between the goals' scores 0.58 nat at the closest,
/// low-battery; the buffer question's yes log-odds only 0.022 from 0 on warehouse, 0.038 on
/// course-1, 0.047 on course-2 and 0.073 on two-stage's first stage.
#[tokio::test]
async fn the_per_goal_reasoner_makes_the_expected_choice_in_every_stage_of_every_example() {
    every_stage_as_expected(|model| Box::new(YesNoReasoner::new("local-goals", Box::new(model), policy())))
        .await;
}

#[tokio::test]
async fn grammar_constrained_answers_are_valid_on_the_first_try_on_every_example() {
    let _cores = common::model_cores().await;
    let Some(file) = common::model_file() else { return };
    let model = LocalModel::load(&file, 2).unwrap();
    let reasoner = ModelReasoner::new(Box::new(model), PromptTemplates::default(), policy());
    for s in examples() {
        for (k, (_, record)) in decide_all(&reasoner, &s).await.into_iter().enumerate() {
            assert!(
                record.decision.is_some() && record.fallback.is_none(),
                "{} stage {}: {record:?}",
                s.name,
                k + 1
            );
            assert_eq!(
                record.attempts.len(),
                1,
                "{} stage {}: {:?}",
                s.name,
                k + 1,
                record.attempts
            );
            assert!(record.attempts[0].error.is_none());
        }
    }
}
