//! The embedded model on a real GGUF file (feature `local`): first-token log probabilities are a
//! distribution, and what the KV cache held before does not change an answer.
//! Skips, saying how to get the model, when the file is missing.
#![cfg(feature = "local")]
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use semnav_local::LocalModel;
use semnav_reason::prompt::Prompt;
use semnav_reason::yesno::FirstTokenScorer;
use tokio::sync::MutexGuard;

fn question(goal: &str) -> Prompt {
    Prompt::new(
        "You are the decision module of a small four-legged robot. Answer with one word: yes or no.".into(),
        format!(
            "Mission: go to the charging station.\nGoal {goal}: the charging station.\nDoes going to goal {goal} satisfy the mission? Answer yes or no."
        ),
    )
}

/// The model on two threads, with the guard that keeps this binary's other model tests waiting (hold
/// it for the whole test); `None`, after saying how to get it, when the model file is missing.
async fn the_model() -> Option<(MutexGuard<'static, ()>, LocalModel)> {
    let cores = common::model_cores().await;
    let file = common::model_file()?;
    Some((cores, LocalModel::load(&file, 2).unwrap()))
}

#[tokio::test]
async fn first_tokens_are_a_distribution_and_the_cache_changes_nothing() {
    let Some((_cores, model)) = the_model().await else {
        return;
    };
    let a = model.first_tokens(&question("A")).await.unwrap();
    assert_eq!(a.top.len(), 10);
    assert!(a.top.windows(2).all(|w| w[0].1 >= w[1].1), "most likely first");
    let mass: f64 = a.top.iter().map(|(_, lp)| lp.exp()).sum();
    assert!(
        a.top.iter().all(|(_, lp)| *lp <= 0.0) && mass <= 1.0 + 1e-6,
        "{:?}",
        a.top
    );
    assert!(
        a.top.iter().any(|(t, _)| t.trim().eq_ignore_ascii_case("yes")),
        "{:?}",
        a.top
    );
    assert!(
        a.yes_log_odds() > 0.0,
        "the goal is the charging station: {:?}",
        a.top
    );
    assert_eq!(a.model, "qwen2.5-coder-1.5b-instruct");
    // B shares all but a few tokens with A; A again after B must give what A gave, to the bit: a
    // prompt's prefix is reused only as it was decoded for it, or put back and decoded anew so (its
    // opening from where it was kept, the rest of its whole lines in one batch). A corrupted cache would change the
    // answer entirely.
    let b = model.first_tokens(&question("B")).await.unwrap();
    assert!(b.yes_log_odds() > 0.0);
    let again = model.first_tokens(&question("A")).await.unwrap();
    assert_eq!(again, a);
}

#[tokio::test]
async fn whole_answers_are_scored_and_a_shared_start_changes_nothing() {
    use semnav_reason::likelihood::AnswerScorer;
    let Some((_cores, model)) = the_model().await else {
        return;
    };
    let prompt = Prompt::new(
        "Answer with one JSON object.".into(),
        r#"Write {"colour": "blue"} exactly."#.into(),
    );
    let answers: Vec<String> = [
        r#"{"colour": "blue"}"#,
        r#"{"colour": "green"}"#,
        r#"{"colour": "blue"} and more"#,
    ]
    .into_iter()
    .map(String::from)
    .collect();
    let first = model.score(&prompt, &answers).await.unwrap();
    assert_eq!(first.log_likelihoods.len(), 3);
    assert!(first.log_likelihoods.iter().all(|lp| *lp < 0.0), "{first:?}");
    let [blue, green, longer] = first.log_likelihoods[..] else {
        unreachable!()
    };
    assert!(blue > green && blue > longer, "{first:?}");
    // Scored alone (nothing reused from an answer before it), blue gets the same likelihood up to
    // llama.cpp's summation order.
    let alone = model.score(&prompt, &answers[..1]).await.unwrap();
    assert!(
        (alone.log_likelihoods[0] - blue).abs() < 0.2,
        "{alone:?} vs {first:?}"
    );
}

#[tokio::test]
async fn prompts_decoded_together_answer_as_alone_and_do_not_depend_on_the_cache() {
    let Some((_cores, model)) = the_model().await else {
        return;
    };
    // Three questions sharing the system message and most of the user message, one repeated.
    let prompts = [question("A"), question("B"), question("C"), question("A")];
    let together = model.first_tokens_of_all(&prompts).await.unwrap();
    assert_eq!(together.len(), 4);
    assert_eq!(together[0], together[3], "one prompt, one answer");
    // Each as a single prompt (its whole lines but the last decoded in one batch after its opening,
    // where together the batch ends at the last line the prompts share): the same answers up to
    // llama.cpp's summation order, which depends on how a prompt is split into batches and on the
    // kernels the build chose (measured when a single prompt reused any cached prefix: with AVX2
    // under 0.15 on the log-odds, with AVX-512 up to 0.20). A mixed-up sequence or cache would flip
    // answers.
    for (prompt, t) in prompts.iter().zip(&together) {
        let alone = model.first_tokens(prompt).await.unwrap();
        assert_eq!(t.top[0].0, alone.top[0].0);
        let drift = (t.yes_log_odds() - alone.yes_log_odds()).abs();
        assert!(drift < 0.3, "{drift}: {:?} vs {:?}", t.top, alone.top);
    }
    // Together again, after the cache was filled otherwise: with a prompt that shares nothing (a
    // system message of its own), then with one question alone. The common prefix is put back and
    // decoded as before (its opening from where it was kept, the rest in one batch), so the
    // answers are the same to the bit.
    let unrelated = Prompt::new("Count.".into(), "Say yes.".into());
    model.first_tokens(&unrelated).await.unwrap();
    model.first_tokens(&question("B")).await.unwrap();
    let again = model.first_tokens_of_all(&prompts).await.unwrap();
    assert_eq!(again, together);
    // And right after them too, the common prefix now reused from the cache.
    let once_more = model.first_tokens_of_all(&prompts).await.unwrap();
    assert_eq!(once_more, together);
}

#[tokio::test]
async fn an_answer_scored_after_prompts_together_scores_as_after_each_alone_and_again() {
    use semnav_reason::likelihood::{AnswerScorer, Scores};
    let Some((_cores, model)) = the_model().await else {
        return;
    };
    let told = |goal: &str| {
        Prompt::new(
            "You write the missions of a small four-legged robot.".into(),
            format!("The robot's goal is {goal}. Write its mission in one sentence."),
        )
    };
    let prompts = [told("the charging dock"), told("a place"), told("the kitchen")];
    let mission = "You are low on battery: go and charge.";
    let together = model.score_after_each(&prompts, mission).await.unwrap();
    let lp = |s: &Scores| s.log_likelihoods[0];
    assert_eq!(together.len(), 3);
    assert!(
        lp(&together[0]) > lp(&together[1]) && lp(&together[0]) > lp(&together[2]),
        "the dock makes the mission likeliest: {together:?}"
    );
    // One at a time (each decoded after the one before it): the same up to llama.cpp's summation
    // order (0.01-0.44 nat over the mission's 11 tokens, measured with AVX-512; other kernels sum
    // otherwise, hence the room; the bit-for-bit check below is the strict one).
    for (prompt, t) in prompts.iter().zip(&together) {
        let alone = model.score(prompt, &[mission.to_string()]).await.unwrap();
        let drift = (alone.log_likelihoods[0] - lp(t)).abs();
        assert!(drift < 1.0, "{drift}: {alone:?} vs {t:?}");
    }
    // Together again after other calls: the opening put back as it was decoded, the rest decoded as
    // before, the same to the bit.
    let again = model.score_after_each(&prompts, mission).await.unwrap();
    assert_eq!(again, together);
}

#[tokio::test]
async fn a_single_question_after_its_decisions_others_answers_as_asked_first() {
    let Some((_cores, model)) = the_model().await else {
        return;
    };
    let ask = |subject: &str, ending: &str| {
        semnav_reason::objects::question(
            Some("The round obstacle is a wasp nest."),
            "Stay unhurt and go to a goal.",
            subject,
            ending,
        )
        .unwrap()
    };
    let first = [
        ask("", "Does the mission ask the robot to keep away from something?"),
        ask("", "Does the mission send the robot to something?"),
    ];
    let single = ask(
        "Next to one of the goals is a wasp nest.",
        "Should the robot keep away from it?",
    );
    assert!(
        single.stem > 0
            && first
                .iter()
                .all(|p| p.user[..p.stem] == single.user[..single.stem])
    );
    // Asked first thing (after a prompt that shares nothing), then right after the decision's
    // other questions, whose stem (what the robot knows and the mission) it reuses from the cache:
    // the stem is decoded the same way whichever call asks it, so the answer is the same to the bit.
    let unrelated = Prompt::new("Count.".into(), "Say yes.".into());
    model.first_tokens(&unrelated).await.unwrap();
    let fresh = model.first_tokens(&single).await.unwrap();
    model.first_tokens_of_all(&first).await.unwrap();
    let after = model.first_tokens(&single).await.unwrap();
    assert_eq!(after, fresh);
    // And it is an answer to the question (an emptied cache answers "The" or "It").
    let first = fresh.top[0].0.trim().to_lowercase();
    assert!(first == "yes" || first == "no", "{:?}", fresh.top);
}
