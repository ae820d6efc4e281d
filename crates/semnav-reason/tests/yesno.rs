//! The yes/no reasoner against a mock OpenAI-compatible server that reports first-token log
//! probabilities: three questions per goal, the goal whose yes log-odds sum highest wins, then one
//! buffer question; a server without logprobs falls back and the record says so.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use serde_json::{json, Value};
use wiremock::matchers::{body_string_contains, method, path};
use wiremock::{Mock, MockServer, ResponseTemplate};

mod common;

use common::{example, first_candidates, first_stage};
use semnav_reason::openai::{OpenAiBackend, OpenAiConfig};
use semnav_reason::reasoner::{AskPolicy, Fallback, Reasoner};
use semnav_reason::yesno::YesNoReasoner;

fn logprobs(yes: f64, no: f64) -> Value {
    json!({
        "model": "served-model",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": "Yes"},
            "logprobs": {"content": [{"token": "Yes", "logprob": yes, "top_logprobs": [
                {"token": "Yes", "logprob": yes}, {"token": "No", "logprob": no}, {"token": "The", "logprob": -9.0}
            ]}]}}],
        "usage": {"prompt_tokens": 80, "completion_tokens": 1},
    })
}

fn reasoner(server: &MockServer, fallback: Fallback) -> YesNoReasoner {
    let config = OpenAiConfig {
        base_url: format!("{}/v1", server.uri()),
        model: "m".into(),
        max_retries: 0,
        api_key_env: "SEMNAV_TEST_KEY_UNSET".into(),
        ..OpenAiConfig::default()
    };
    let policy = AskPolicy {
        max_attempts: 1,
        fallback,
        ..AskPolicy::default()
    };
    YesNoReasoner::new("yesno", Box::new(OpenAiBackend::new(config).unwrap()), policy)
}

/// Answers the chat completion requests whose body contains every one of `phrases` with the first-token
/// log-probabilities `(yes, no)`, at wiremock `priority` (priority 1 is matched first).
async fn answer_when(server: &MockServer, phrases: &[&str], (yes, no): (f64, f64), priority: u8) {
    let mut mock = Mock::given(method("POST")).and(path("/v1/chat/completions"));
    for phrase in phrases {
        mock = mock.and(body_string_contains(*phrase));
    }
    mock.respond_with(ResponseTemplate::new(200).set_body_json(logprobs(yes, no)))
        .with_priority(priority)
        .mount(server)
        .await;
}

/// A mock server that answers every request with the first-token log-probabilities `(yes, no)`.
async fn answering_all((yes, no): (f64, f64)) -> MockServer {
    let server = MockServer::start().await;
    Mock::given(method("POST"))
        .respond_with(ResponseTemplate::new(200).set_body_json(logprobs(yes, no)))
        .mount(&server)
        .await;
    server
}

#[tokio::test]
async fn the_likeliest_yes_wins_and_the_buffer_question_applies_to_that_goal() {
    let s = example("toxic-spill.yaml");
    let set = first_candidates(&s);
    let server = MockServer::start().await;
    // The buffer question says yes; goal B's question a clear yes; goal A's a clear no.
    answer_when(&server, &["keep a distance from obstacles"], (-0.2, -1.8), 1).await;
    let goal_b = [
        "one compact obstacle (8 x 8 cm) 9 cm away",
        "going to this goal satisfy",
    ];
    answer_when(&server, &goal_b, (-0.1, -2.5), 2).await;
    answer_when(&server, &[], (-2.0, -0.2), 3).await;
    let request = first_stage(&s, &set);
    let r = reasoner(&server, Fallback::Stop).decide(&request).await.unwrap();
    let d = r.decision.clone().unwrap();
    let chosen = &set.candidates[d.candidate];
    assert_eq!((chosen.goal_id.as_str(), d.buffer_cells), ("B", 10), "{r:?}");
    assert_eq!(chosen.buffer_cells, d.buffer_cells, "a candidate that exists");
    assert_eq!(r.attempts.len(), 7, "three questions per goal, one on the buffer");
    let answers: Vec<&str> = r
        .attempts
        .iter()
        .map(|a| a.raw_answer.as_deref().unwrap())
        .collect();
    assert_eq!(
        answers,
        [
            "goal A is where the mission can be done, given what the robot knows: yes/no log-odds -1.800",
            "goal A satisfies the mission (what the robot knows said last): yes/no log-odds -1.800",
            "goal B is where the mission can be done, given what the robot knows: yes/no log-odds -1.800",
            "goal B satisfies the mission (what the robot knows said last): yes/no log-odds 2.400",
            "goal A satisfies the mission (what the robot knows said first): yes/no log-odds -1.800",
            "goal B satisfies the mission (what the robot knows said first): yes/no log-odds 2.400",
            "the mission asks for distance from obstacles (a wider buffer): yes/no log-odds 1.600",
        ]
    );
    assert_eq!(
        (r.model.as_deref(), r.backend.as_str(), r.fallback),
        (Some("served-model"), "openai", None)
    );
    assert!(r.prompt.contains(
        "Next to this goal there is one long skinny obstacle (30 x 3 cm, label 'toxic spill') 9 cm away."
    ));
    // The mission names no goal by its id, so no question names one: a letter cannot pull.
    assert!(
        !r.prompt.contains("goal A") && !r.prompt.contains("goal B"),
        "{}",
        r.prompt
    );
    // Every request asked for one token with logprobs at temperature 0.
    for req in server.received_requests().await.unwrap() {
        let body: Value = req.body_json().unwrap();
        assert_eq!(
            (body["max_tokens"].as_u64(), body["logprobs"].as_bool()),
            (Some(1), Some(true))
        );
    }

    // A server that reports no logprobs: no decision from the model, the fallback is applied and named.
    let bare = MockServer::start().await;
    Mock::given(method("POST"))
        .respond_with(ResponseTemplate::new(200).set_body_json(json!({
            "choices": [{"index": 0, "message": {"role": "assistant", "content": "Yes"}}]
        })))
        .mount(&bare)
        .await;
    let r = reasoner(&bare, Fallback::Safest).decide(&request).await.unwrap();
    assert_eq!(r.fallback, Some(Fallback::Safest));
    assert!(r.decision.is_some());
    assert!(
        r.attempts[0]
            .error
            .as_deref()
            .unwrap()
            .contains("no top_logprobs"),
        "{:?}",
        r.attempts[0]
    );
}

#[tokio::test]
async fn a_single_goal_is_not_asked_about_only_its_buffer_is() {
    let s = example("course-1.yaml");
    let set = first_candidates(&s);
    // The buffer question says no.
    let server = answering_all((-2.0, -0.2)).await;
    let request = first_stage(&s, &set);
    let r = reasoner(&server, Fallback::Stop).decide(&request).await.unwrap();
    assert_eq!(r.attempts.len(), 1, "{:?}", r.attempts);
    assert!(r.attempts[0]
        .raw_answer
        .as_deref()
        .unwrap()
        .starts_with("the mission asks for distance from obstacles"));
    let d = r.decision.unwrap();
    assert_eq!(
        (set.candidates[d.candidate].goal_id.as_str(), d.buffer_cells),
        ("G", 0)
    );
}

/// The questions of the first stage of the example `name` (its instruction replaced by `instruction`),
/// each answered the same.
async fn questions_of(name: &str, instruction: Option<&str>) -> String {
    let mut s = example(&format!("{name}.yaml"));
    if let Some(instruction) = instruction {
        s.mission[0].instruction = instruction.into();
    }
    let set = first_candidates(&s);
    let server = answering_all((-0.5, -1.0)).await;
    let r = reasoner(&server, Fallback::Stop)
        .decide(&first_stage(&s, &set))
        .await
        .unwrap();
    r.prompt
}

#[tokio::test]
async fn a_mission_that_names_a_goal_gets_questions_that_name_each_goal() {
    let prompt = questions_of("toxic-spill", Some("Go to goal B.")).await;
    assert!(!prompt.contains("this goal"), "{prompt}");
    for goal in ["A", "B"] {
        assert!(
            prompt.contains(&format!("Next to goal {goal} there is")),
            "{prompt}"
        );
    }
}

#[tokio::test]
async fn a_labelled_goal_gets_every_goal_named() {
    // low-battery: goal B is labelled 'charging dock', goal A is not, the mission names neither.
    let prompt = questions_of("low-battery", None).await;
    assert!(!prompt.contains("this goal"), "{prompt}");
    assert!(
        prompt.contains("Goal B is the charging dock. Next to goal B there is"),
        "{prompt}"
    );
    assert!(prompt.contains("Next to goal A there is no obstacle"), "{prompt}");
}
