//! The `openai` backend against a local mock server: structured output and its fallback, retries on 429
//! (honouring Retry-After), 5xx, timeouts and dropped connections, no retry on other 4xx, garbage bodies,
//! and the API key sent but never shown (nor echoed back); configuration errors refused before or at the
//! first call; a response that never ends cut at its byte limit.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::{Duration, Instant};

use serde_json::{json, Value};
use wiremock::matchers::{method, path};
use wiremock::{Mock, MockServer, ResponseTemplate};

use semnav_reason::openai::{ConfigError, OpenAiBackend, OpenAiConfig, OutputMode};
use semnav_reason::prompt::Prompt;
use semnav_reason::reasoner::{Backend, BackendError, Reply};
use semnav_reason::seconds::{NonNegativeSeconds, PositiveSeconds};

const ANSWER: &str = r#"{"mode":"candidate_selection","selected_candidate":1,"buffer":0}"#;

fn completion(content: &str) -> Value {
    json!({
        "model": "served-model",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}}],
        "usage": {"prompt_tokens": 120, "completion_tokens": 17},
    })
}

fn config(base: &str) -> OpenAiConfig {
    OpenAiConfig {
        base_url: format!("{base}/v1"),
        model: "test-model".into(),
        timeout_s: PositiveSeconds::constant(2.0),
        max_retries: 2,
        backoff_s: NonNegativeSeconds::constant(0.01),
        backoff_max_s: NonNegativeSeconds::constant(2.0),
        api_key_env: "SEMNAV_TEST_KEY_UNSET".into(),
        ..OpenAiConfig::default()
    }
}

fn prompt() -> Prompt {
    Prompt::new("You control a robot.".into(), "Choose.".into())
}

fn schema() -> Value {
    json!({"type": "object"})
}

async fn bodies(server: &MockServer) -> Vec<Value> {
    server
        .received_requests()
        .await
        .unwrap()
        .iter()
        .map(|r| r.body_json::<Value>().unwrap())
        .collect()
}

/// Answer chat completion requests with `response`, `times` times at most (then the next mock answers).
async fn mount(server: &MockServer, response: ResponseTemplate, times: Option<u64>) {
    let mock = Mock::given(method("POST"))
        .and(path("/v1/chat/completions"))
        .respond_with(response);
    match times {
        Some(n) => mock.up_to_n_times(n).mount(server).await,
        None => mock.mount(server).await,
    }
}

/// A 200 whose chat completion is [`ANSWER`].
fn answered() -> ResponseTemplate {
    ResponseTemplate::new(200).set_body_json(completion(ANSWER))
}

/// A mock server that answers chat completion requests with each response in turn, each `times` times
/// at most (see [`mount`]).
async fn serving(responses: Vec<(ResponseTemplate, Option<u64>)>) -> MockServer {
    let server = MockServer::start().await;
    for (response, times) in responses {
        mount(&server, response, times).await;
    }
    server
}

/// A mock server that answers every chat completion request with `response`.
async fn answering(response: ResponseTemplate) -> MockServer {
    serving(vec![(response, None)]).await
}

/// A mock server that answers the first `times` chat completion requests with `first`, then every one
/// with [`answered`].
async fn answering_after(first: ResponseTemplate, times: u64) -> MockServer {
    serving(vec![(first, Some(times)), (answered(), None)]).await
}

/// A backend with the test [`config`], asking `server`.
fn backend_for(server: &MockServer) -> OpenAiBackend {
    OpenAiBackend::new(config(&server.uri())).unwrap()
}

/// `backend`'s completion of the test prompt and schema.
async fn ask(backend: &OpenAiBackend) -> Result<Reply, BackendError> {
    backend.complete(&prompt(), &schema()).await
}

#[tokio::test]
async fn structured_output_request_and_reply() {
    let server = answering(answered()).await;
    let reply = ask(&backend_for(&server)).await.unwrap();
    assert_eq!(reply.text, ANSWER);
    assert_eq!(reply.model, "served-model");
    assert_eq!(reply.tokens.map(|t| (t.prompt, t.completion)), Some((120, 17)));
    let sent = &bodies(&server).await[0];
    assert_eq!(sent["model"], "test-model");
    assert_eq!(sent["messages"][0]["role"], "system");
    assert_eq!(sent["messages"][1]["content"], "Choose.");
    assert_eq!(sent["response_format"]["type"], "json_schema");
    assert_eq!(sent["response_format"]["json_schema"]["strict"], true);
    assert_eq!(sent["response_format"]["json_schema"]["schema"], schema());
}

#[tokio::test]
async fn a_server_that_rejects_json_schema_gets_json_object_then_text() {
    let rejection = json!({"error": {"message": "response_format json_schema is not supported"}});
    let server = answering_after(ResponseTemplate::new(400).set_body_json(rejection), 2).await;
    let backend = backend_for(&server);
    assert!(ask(&backend).await.is_ok());
    let sent = bodies(&server).await;
    assert_eq!(sent.len(), 3);
    assert_eq!(sent[0]["response_format"]["type"], "json_schema");
    assert_eq!(sent[1]["response_format"]["type"], "json_object");
    assert!(sent[2].get("response_format").is_none());
    assert_eq!(
        backend.output_mode(),
        OutputMode::Text,
        "the working mode is kept"
    );
}

#[tokio::test]
async fn a_500_that_names_the_output_mode_is_a_rejection_not_an_outage() {
    // What llama-cpp-python's server answers to json_schema.
    let refusal = r#"{"error":{"message":"1 validation error: ('body', 'response_format', 'type'): Input should be 'text' or 'json_object'"}}"#;
    let server = answering_after(ResponseTemplate::new(500).set_body_string(refusal), 1).await;
    let backend = backend_for(&server);
    assert!(ask(&backend).await.is_ok());
    let sent = bodies(&server).await;
    assert_eq!(sent.len(), 2, "no backoff retries of the refused mode");
    assert_eq!(sent[1]["response_format"]["type"], "json_object");
    assert_eq!(sent[1]["response_format"]["schema"], schema());
    assert_eq!(backend.output_mode(), OutputMode::JsonObject);
}

#[tokio::test]
async fn retry_after_is_honoured_on_429() {
    let too_many = ResponseTemplate::new(429).insert_header("Retry-After", "1");
    let server = answering_after(too_many, 1).await;
    let backend = backend_for(&server);
    let started = Instant::now();
    assert!(ask(&backend).await.is_ok());
    assert!(
        started.elapsed() >= Duration::from_millis(950),
        "waited {:?}",
        started.elapsed()
    );
    assert_eq!(bodies(&server).await.len(), 2);
}

#[tokio::test]
async fn server_errors_are_retried_then_reported() {
    let server = answering_after(ResponseTemplate::new(500).set_body_string("boom"), 1).await;
    assert!(ask(&backend_for(&server)).await.is_ok());

    let always = answering(ResponseTemplate::new(503).set_body_string("overloaded")).await;
    let e = ask(&backend_for(&always)).await.unwrap_err();
    assert_eq!(
        e,
        BackendError::Failed("HTTP 503: overloaded (after 2 retries)".into())
    );
    assert_eq!(bodies(&always).await.len(), 3);
}

#[tokio::test]
async fn other_client_errors_are_not_retried() {
    let server = answering(ResponseTemplate::new(400).set_body_string("bad request")).await;
    let e = ask(&backend_for(&server)).await.unwrap_err();
    assert_eq!(e, BackendError::Failed("HTTP 400: bad request".into()));
    assert!(!e.is_permanent());
    assert_eq!(bodies(&server).await.len(), 1);
}

#[tokio::test]
async fn a_refused_configuration_is_permanent() {
    for status in [401, 403, 404] {
        let server = answering(ResponseTemplate::new(status).set_body_string("no")).await;
        let e = ask(&backend_for(&server)).await.unwrap_err();
        let BackendError::Refused(message) = &e else {
            panic!("{status}: {e:?}")
        };
        assert!(message.starts_with(&format!("HTTP {status}: no")), "{message}");
        assert!(e.is_permanent());
        assert_eq!(bodies(&server).await.len(), 1, "{status} is not retried");
    }
}

#[test]
fn settings_that_cannot_make_a_request_are_refused_before_any_call() {
    let key = |e: ConfigError| match e {
        ConfigError::Value { key, .. } => key,
        other => panic!("{other:?}"),
    };
    for url in ["notaurl", "ftp://host/v1", "http://", "127.0.0.1:8080/v1"] {
        let e = OpenAiBackend::new(OpenAiConfig {
            base_url: url.into(),
            ..config("http://127.0.0.1:9")
        })
        .unwrap_err();
        assert!(e.to_string().contains(url), "{e}");
        assert_eq!(key(e), "base_url", "{url}");
    }
    let e = OpenAiBackend::new(OpenAiConfig {
        api_key_header: Some("api-key\nX-Injected: 1".into()),
        ..config("http://127.0.0.1:9")
    })
    .unwrap_err();
    assert_eq!(key(e), "api_key_header");
    // The variable name is unique to this test, so no other test reads it.
    std::env::set_var("SEMNAV_TEST_KEY_NEWLINE", "sk-line\nX-Injected: 1");
    let e = OpenAiBackend::new(OpenAiConfig {
        api_key_env: "SEMNAV_TEST_KEY_NEWLINE".into(),
        ..config("http://127.0.0.1:9")
    })
    .unwrap_err();
    assert!(!e.to_string().contains("sk-line"), "{e}");
    assert_eq!(key(e), "api_key_env");
}

/// A server on 127.0.0.1 that answers every request with a 200 whose chunked body never ends; returns its
/// port and the bytes it managed to send, once the client hangs up.
fn endless_server() -> (u16, std::thread::JoinHandle<u64>) {
    use std::io::{BufRead, BufReader, Write};
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    let sent = std::thread::spawn(move || {
        let (stream, _) = listener.accept().unwrap();
        let mut reader = BufReader::new(stream.try_clone().unwrap());
        let mut line = String::new();
        while reader.read_line(&mut line).unwrap() > 2 {
            line.clear();
        }
        let mut stream = stream;
        let head = "HTTP/1.1 200 OK\r\ncontent-type: application/json\r\ntransfer-encoding: chunked\r\n\r\n";
        stream.write_all(head.as_bytes()).unwrap();
        let chunk = format!("10000\r\n{}\r\n", " ".repeat(0x10000));
        let mut sent = 0u64;
        while stream.write_all(chunk.as_bytes()).is_ok() {
            sent += 0x10000;
            assert!(sent < 1 << 30, "the client read a gigabyte");
        }
        sent
    });
    (port, sent)
}

#[tokio::test]
async fn a_response_that_never_ends_stops_at_the_byte_limit() {
    let (port, sent) = endless_server();
    let backend = OpenAiBackend::new(OpenAiConfig {
        max_response_bytes: 1 << 20,
        timeout_s: PositiveSeconds::constant(30.0),
        ..config(&format!("http://127.0.0.1:{port}"))
    })
    .unwrap();
    let started = Instant::now();
    let e = ask(&backend).await.unwrap_err();
    assert_eq!(e, BackendError::ResponseTooLarge { limit_bytes: 1 << 20 });
    assert!(e.is_permanent());
    assert!(e.to_string().contains("max_response_bytes"), "{e}");
    drop(backend);
    // Joined off the runtime's thread, so that the runtime can run the connection's task, which
    // closes the socket (a blocking join here would keep the server writing for ever).
    let sent = tokio::task::spawn_blocking(move || sent.join().unwrap())
        .await
        .unwrap();
    // The client stopped reading at the limit; what is in flight (socket buffers) is the rest.
    assert!(sent < 64 << 20, "{sent} bytes sent");
    assert!(
        started.elapsed() < Duration::from_secs(10),
        "{:?}",
        started.elapsed()
    );
}

#[tokio::test]
async fn a_body_declared_longer_than_the_limit_is_not_read() {
    let server = answering(ResponseTemplate::new(200).set_body_string("x".repeat(5000))).await;
    let backend = OpenAiBackend::new(OpenAiConfig {
        max_response_bytes: 4096,
        ..config(&server.uri())
    })
    .unwrap();
    assert_eq!(
        ask(&backend).await.unwrap_err(),
        BackendError::ResponseTooLarge { limit_bytes: 4096 }
    );
    assert_eq!(bodies(&server).await.len(), 1, "not retried");
}

#[tokio::test]
async fn garbage_bodies_are_reported() {
    let server = answering(ResponseTemplate::new(200).set_body_string("<html>gateway</html>")).await;
    let BackendError::Failed(message) = ask(&backend_for(&server)).await.unwrap_err() else {
        panic!()
    };
    assert!(
        message.starts_with("unreadable response") && message.contains("<html>gateway"),
        "{message}"
    );
    let empty = answering(ResponseTemplate::new(200).set_body_json(json!({"choices": []}))).await;
    assert_eq!(
        ask(&backend_for(&empty)).await.unwrap_err(),
        BackendError::Failed("the response has no message content".into())
    );
}

#[tokio::test]
async fn slow_answers_time_out_and_are_retried() {
    let slow = answered().set_delay(Duration::from_millis(1500));
    let server = answering_after(slow, 1).await;
    let backend = OpenAiBackend::new(OpenAiConfig {
        timeout_s: PositiveSeconds::constant(0.3),
        ..config(&server.uri())
    })
    .unwrap();
    assert!(ask(&backend).await.is_ok());
    assert_eq!(bodies(&server).await.len(), 2);
}

#[tokio::test]
async fn dropped_connections_are_retried_then_reported() {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    let accepted = std::thread::spawn(move || {
        let mut count = 0;
        for stream in listener.incoming().take(3) {
            drop(stream.unwrap()); // hang up without a word
            count += 1;
        }
        count
    });
    let backend = OpenAiBackend::new(config(&format!("http://127.0.0.1:{port}"))).unwrap();
    let BackendError::Failed(message) = ask(&backend).await.unwrap_err() else {
        panic!()
    };
    assert!(message.contains("after 2 retries"), "{message}");
    assert_eq!(accepted.join().unwrap(), 3);
}

#[tokio::test]
async fn the_api_key_is_sent_but_never_shown() {
    let server = answering(answered()).await;
    // The variable name is unique to this test, so no other test reads it.
    std::env::set_var("SEMNAV_TEST_KEY_SET", "sk-test-secret");
    let backend = OpenAiBackend::new(OpenAiConfig {
        api_key_env: "SEMNAV_TEST_KEY_SET".into(),
        ..config(&server.uri())
    })
    .unwrap();
    ask(&backend).await.unwrap();
    let requests = server.received_requests().await.unwrap();
    let auth = requests[0]
        .headers
        .get("authorization")
        .unwrap()
        .to_str()
        .unwrap()
        .to_string();
    assert_eq!(auth, "Bearer sk-test-secret");
    assert!(!format!("{backend:?}").contains("sk-test-secret"));
    // Azure OpenAI style: the key in an `api-key` header.
    let azure = OpenAiConfig {
        api_key_env: "SEMNAV_TEST_KEY_SET".into(),
        api_key_header: Some("api-key".into()),
        ..config(&server.uri())
    };
    ask(&OpenAiBackend::new(azure).unwrap()).await.unwrap();
    let requests = server.received_requests().await.unwrap();
    assert_eq!(
        requests[1].headers.get("api-key").unwrap().to_str().unwrap(),
        "sk-test-secret"
    );
    assert!(requests[1].headers.get("authorization").is_none());
}

#[tokio::test]
async fn a_server_that_echoes_the_key_has_it_redacted() {
    // The variable name is unique to this test, so no other test reads it.
    std::env::set_var("SEMNAV_TEST_KEY_ECHO", "sk-echo-0123456789secret");
    let echoed = "headers: authorization: Bearer sk-echo-0123456789secret; api-key: sk-echo-0123456789secret";
    let echoing_reply = json!({
        "model": format!("m {echoed}"),
        "choices": [{"index": 0, "message": {"role": "assistant", "content": format!("{ANSWER} {echoed}")}}],
    });
    let server = serving(vec![
        (ResponseTemplate::new(200).set_body_json(echoing_reply), Some(1)),
        (ResponseTemplate::new(400).set_body_string(echoed), Some(1)),
    ])
    .await;
    let backend = OpenAiBackend::new(OpenAiConfig {
        api_key_env: "SEMNAV_TEST_KEY_ECHO".into(),
        ..config(&server.uri())
    })
    .unwrap();
    let reply = ask(&backend).await.unwrap();
    let error = ask(&backend).await.unwrap_err().to_string();
    for text in [&reply.text, &reply.model, &error] {
        assert!(!text.contains("0123456789secret"), "{text}");
        assert!(text.contains("Bearer [redacted]"), "{text}");
    }
    assert!(reply.text.starts_with(ANSWER), "{}", reply.text);
}
