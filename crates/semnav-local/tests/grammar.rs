//! Constrained decoding never yields an invalid decision: llama.cpp's grammar sampler, under the grammar
//! generated from the decision schema, is driven by random logits (the most adversarial model there is)
//! over the decision spaces of every example scenario and of 100 random candidate lists, and every answer
//! it lets through must parse and validate. Needs only the model's vocabulary. Skips, naming the command
//! that fetches the model, when the file is missing.
#![cfg(feature = "local")]
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use llama_cpp_2::llama_backend::LlamaBackend;
use llama_cpp_2::model::params::LlamaModelParams;
use llama_cpp_2::model::LlamaModel;
use llama_cpp_2::sampling::LlamaSampler;
use llama_cpp_2::token::data::LlamaTokenData;
use llama_cpp_2::token::data_array::LlamaTokenDataArray;
use llama_cpp_2::token::LlamaToken;

use semnav_core::candidates::plan_from_start;
use semnav_core::planner::Planner;
use semnav_core::rng::SeededRng;
use semnav_core::scenario::{self, ParseOptions};
use semnav_reason::answer::parse_decision;
use semnav_reason::decision::{decision_schema, DecisionSpace};
use semnav_reason::grammar::gbnf;

/// Answers drawn per decision space (each token costs llama.cpp a grammar check of the whole 151k-token
/// vocabulary, ~30 ms).
const DRAWS: usize = 1;
/// Most tokens an answer may take before the test calls it runaway.
const MAX_TOKENS: usize = 64;

/// One answer sampled under `grammar` from uniformly random logits.
fn random_answer(model: &LlamaModel, grammar: &str, rng: &mut SeededRng) -> String {
    let vocab = model.vocab();
    let mut sampler = LlamaSampler::grammar(model, grammar, "root").unwrap();
    let mut text = Vec::new();
    for _ in 0..MAX_TOKENS {
        let mut data = LlamaTokenDataArray::from_iter(
            (0..model.n_vocab())
                .map(|i| LlamaTokenData::new(LlamaToken(i), (rng.next_f64() * 20.0) as f32, 0.0)),
            false,
        );
        data.apply_sampler(&mut sampler);
        // Of what the grammar leaves (the rest is at -inf), the highest random logit.
        let token = data
            .data
            .iter()
            .filter(|t| t.logit().is_finite())
            .max_by(|a, b| a.logit().total_cmp(&b.logit()))
            .map(LlamaTokenData::id)
            .expect("the grammar left no token");
        sampler.accept(token);
        if vocab.is_eog(token) {
            return String::from_utf8_lossy(&text).into_owned();
        }
        text.extend(vocab.token_to_piece(token, false, None));
    }
    panic!(
        "no end after {MAX_TOKENS} tokens: {}",
        String::from_utf8_lossy(&text)
    );
}

fn example_spaces() -> Vec<(String, DecisionSpace)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut spaces = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let s = scenario::load(&path, &ParseOptions::default()).unwrap();
        let mut planner = Planner::new(&s.scene);
        spaces.push((
            s.name.clone(),
            DecisionSpace::of(&plan_from_start(&mut planner, &s)),
        ));
    }
    assert!(spaces.len() >= 8, "every example");
    spaces
}

fn random_spaces(rng: &mut SeededRng, count: usize) -> Vec<(String, DecisionSpace)> {
    (0..count)
        .map(|k| {
            let candidates = 1 + (rng.next_u64() % 40) as usize;
            let mut buffers_cells: Vec<u32> = (0..=60).filter(|_| rng.next_f64() < 0.08).collect();
            if buffers_cells.is_empty() {
                buffers_cells.push((rng.next_u64() % 100) as u32);
            }
            (
                format!("random list {k}"),
                DecisionSpace {
                    candidates,
                    buffers_cells,
                },
            )
        })
        .collect()
}

#[test]
fn random_logits_under_the_decision_grammar_always_give_a_valid_decision() {
    let Some(file) = common::model_file() else { return };
    let backend = LlamaBackend::init().unwrap();
    let model = LlamaModel::load_from_file(
        &backend,
        &file,
        &LlamaModelParams::default().with_vocab_only(true),
    )
    .unwrap();
    let mut rng = SeededRng::new(7);
    let mut spaces = example_spaces();
    spaces.extend(random_spaces(&mut rng, 100));
    let mut seen_indices = std::collections::BTreeSet::new();
    for (name, space) in &spaces {
        let grammar = gbnf(&decision_schema(space)).unwrap();
        for _ in 0..DRAWS {
            let answer = random_answer(&model, &grammar, &mut rng);
            let decision = parse_decision(&answer, space)
                .unwrap_or_else(|e| panic!("{name}: {answer:?} was let through but is invalid: {e}"));
            assert!(
                decision.candidate < space.candidates && space.buffers_cells.contains(&decision.buffer_cells)
            );
            seen_indices.insert(decision.candidate);
        }
    }
    // The draws do explore: many different indices came out, two-digit ones among them (18 distinct with
    // this seed, one draw per space).
    assert!(
        seen_indices.len() >= 15 && seen_indices.iter().any(|&i| i >= 10),
        "{seen_indices:?}"
    );
}
