//! The `openai` backend: any OpenAI-compatible chat completions server (OpenAI, Azure OpenAI, Ollama's
//! `/v1`, llama.cpp's llama-server, vLLM).
//!
//! Built on `reqwest` with typed request and response structs rather than on `async-openai`: the retry
//! policy needs the HTTP status and the `Retry-After` header, and the structured-output fallback needs the
//! server's 400 body, which that crate does not expose.
//!
//! - Structured output: `response_format` `json_schema` (strict) first; when the server rejects it (a 4xx
//!   or 5xx naming `response_format` or `json_schema`), `json_object` (with the schema under `schema`,
//!   which llama-cpp-python enforces), then plain text. The working mode is kept for later calls.
//! - Retries with exponential backoff and jitter on 429, 5xx, timeouts and dropped connections, honouring
//!   `Retry-After` (seconds); no retry on other 4xx. A configuration the server refuses (401, 403, 404)
//!   is [`BackendError::Refused`], which no caller asks again; a base URL, header name or key that
//!   cannot make a request is refused by [`OpenAiBackend::new`], before any call.
//! - A response is read in chunks up to `max_response_bytes` ([`DEFAULT_MAX_RESPONSE_BYTES`]); a longer
//!   one stops with [`BackendError::ResponseTooLarge`].
//! - The API key comes from an environment variable only; it is never logged, printed or written, and
//!   every text from the server passes a [`Redactor`] of it (a server may echo the request's headers).

use std::sync::Mutex;
use std::time::Duration;

use async_trait::async_trait;
use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::prompt::Prompt;
use crate::reasoner::{Backend, BackendError, Reply, TokenUsage};
use crate::redact::Redactor;
use crate::seconds::{NonNegativeSeconds, PositiveSeconds};
use crate::yesno::{FirstTokenScorer, FirstTokens};

/// How the answer's format is requested.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutputMode {
    /// `response_format: {type: json_schema, json_schema: {strict: true, ...}}`.
    JsonSchema,
    /// `response_format: {type: json_object}`.
    JsonObject,
    /// No `response_format`: the prompt alone asks for JSON.
    Text,
}

impl OutputMode {
    fn weaker(self) -> Option<OutputMode> {
        match self {
            OutputMode::JsonSchema => Some(OutputMode::JsonObject),
            OutputMode::JsonObject => Some(OutputMode::Text),
            OutputMode::Text => None,
        }
    }
}

/// Settings of the `openai` backend (from a config file, flags and the environment; never the key).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OpenAiConfig {
    /// Base URL up to and including `/v1`, e.g. `http://127.0.0.1:8080/v1`.
    pub base_url: String,
    /// Model name as the server knows it.
    pub model: String,
    /// Sampling temperature.
    pub temperature: f32,
    /// Most tokens in an answer.
    pub max_tokens: u32,
    /// Deadline of one HTTP request, seconds.
    pub timeout_s: PositiveSeconds,
    /// Retries after the first request, for retryable failures.
    pub max_retries: u32,
    /// First backoff, seconds; doubles each retry, with jitter, up to `backoff_max_s`.
    pub backoff_s: NonNegativeSeconds,
    /// Longest wait between retries, seconds (also caps `Retry-After`).
    pub backoff_max_s: NonNegativeSeconds,
    /// Most bytes of one response body; a longer one is an error.
    pub max_response_bytes: u64,
    /// The environment variable holding the API key (none sent if it is unset).
    pub api_key_env: String,
    /// Send the key in this header instead of `Authorization: Bearer` (Azure OpenAI: `api-key`).
    pub api_key_header: Option<String>,
    /// The first output mode to try.
    pub output: OutputMode,
}

impl Default for OpenAiConfig {
    fn default() -> Self {
        OpenAiConfig {
            base_url: "https://api.openai.com/v1".into(),
            model: "gpt-4o".into(),
            temperature: 0.0,
            max_tokens: 200,
            timeout_s: const { PositiveSeconds::constant(60.0) },
            max_retries: 4,
            backoff_s: const { NonNegativeSeconds::constant(0.5) },
            backoff_max_s: const { NonNegativeSeconds::constant(30.0) },
            max_response_bytes: DEFAULT_MAX_RESPONSE_BYTES,
            api_key_env: "OPENAI_API_KEY".into(),
            api_key_header: None,
            output: OutputMode::JsonSchema,
        }
    }
}

/// The default of [`OpenAiConfig::max_response_bytes`]: 4 MiB, some thousand times a decision's answer.
pub const DEFAULT_MAX_RESPONSE_BYTES: u64 = 4 << 20;

/// A secret that never shows in `Debug` output.
struct ApiKey(String);

impl std::fmt::Debug for ApiKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ApiKey(***)")
    }
}

/// An OpenAI-compatible chat completions client.
#[derive(Debug)]
pub struct OpenAiBackend {
    config: OpenAiConfig,
    client: reqwest::Client,
    api_key: Option<ApiKey>,
    redactor: Redactor,
    mode: Mutex<OutputMode>,
}

#[derive(Serialize)]
struct Message<'a> {
    role: &'a str,
    content: &'a str,
}

#[derive(Deserialize)]
struct Completion {
    #[serde(default)]
    model: Option<String>,
    choices: Vec<Choice>,
    #[serde(default)]
    usage: Option<Usage>,
}

#[derive(Deserialize)]
struct Choice {
    message: AnswerMessage,
    #[serde(default)]
    logprobs: Option<ChoiceLogprobs>,
}

#[derive(Deserialize)]
struct ChoiceLogprobs {
    #[serde(default)]
    content: Vec<TokenLogprobs>,
}

#[derive(Deserialize)]
struct TokenLogprobs {
    #[serde(default)]
    top_logprobs: Vec<TokenLogprob>,
}

#[derive(Deserialize)]
struct TokenLogprob {
    token: String,
    logprob: f64,
}

#[derive(Deserialize)]
struct AnswerMessage {
    #[serde(default)]
    content: Option<String>,
}

#[derive(Deserialize)]
struct Usage {
    #[serde(default)]
    prompt_tokens: u32,
    #[serde(default)]
    completion_tokens: u32,
}

/// What one HTTP request came to.
enum Outcome {
    /// A successful response's parsed body.
    Answer(Completion),
    /// Worth another try, after at least this long (from `Retry-After`) if given.
    Retry(String, Option<Duration>),
    /// The server refused the output mode.
    ModeRejected(String),
    /// Not worth another try.
    Fail(String),
    /// The server refuses the request as configured (401, 403, 404): no caller should ask again.
    Refused(String),
    /// The body is longer than `max_response_bytes`.
    TooLarge,
}

impl OpenAiBackend {
    /// A client for `config`, reading the API key from `config.api_key_env` now. A base URL, key header
    /// or key that could not make a request is refused here, before any call.
    pub fn new(config: OpenAiConfig) -> Result<Self, ConfigError> {
        check_base_url(&config.base_url)?;
        let api_key = std::env::var(&config.api_key_env)
            .ok()
            .filter(|k| !k.is_empty())
            .map(ApiKey);
        if let Some(header) = &config.api_key_header {
            reqwest::header::HeaderName::from_bytes(header.as_bytes()).map_err(|_| ConfigError::Value {
                key: "api_key_header",
                message: format!("{header:?} is not a valid HTTP header name"),
            })?;
        }
        if let Some(key) = &api_key {
            // Never the key's text: only where it is wrong.
            if reqwest::header::HeaderValue::from_str(&key.0).is_err() {
                return Err(ConfigError::Value {
                    key: "api_key_env",
                    message: format!(
                        "the key in ${} holds a character an HTTP header cannot carry (a newline or other control character)",
                        config.api_key_env
                    ),
                });
            }
        }
        let client = reqwest::Client::builder()
            .timeout(config.timeout_s.duration())
            .build()
            .map_err(|e| ConfigError::Value {
                key: "timeout_s",
                message: format!("cannot build the HTTP client: {e}"),
            })?;
        let redactor = Redactor::new(api_key.as_ref().map(|k| k.0.as_str()));
        let mode = Mutex::new(config.output);
        Ok(OpenAiBackend {
            config,
            client,
            api_key,
            redactor,
            mode,
        })
    }

    /// The output mode the next call will use.
    pub fn output_mode(&self) -> OutputMode {
        self.mode.lock().map_or(OutputMode::Text, |m| *m)
    }

    fn body(&self, prompt: &Prompt, schema: &Value, mode: OutputMode) -> Value {
        let mut body = serde_json::json!({
            "model": self.config.model,
            "messages": [
                Message { role: "system", content: &prompt.system },
                Message { role: "user", content: &prompt.user },
            ],
            "temperature": self.config.temperature,
            "max_tokens": self.config.max_tokens,
        });
        let format = match mode {
            OutputMode::JsonSchema => Some(serde_json::json!({
                "type": "json_schema",
                "json_schema": {"name": "decision", "strict": true, "schema": schema},
            })),
            // `schema` is not OpenAI's, but llama-cpp-python constrains json_object output with it; a server
            // that refuses the key sends the request on to plain text.
            OutputMode::JsonObject => Some(serde_json::json!({"type": "json_object", "schema": schema})),
            OutputMode::Text => None,
        };
        if let (Some(format), Some(map)) = (format, body.as_object_mut()) {
            map.insert("response_format".into(), format);
        }
        body
    }

    async fn request(&self, body: &Value) -> Outcome {
        let url = format!("{}/chat/completions", self.config.base_url.trim_end_matches('/'));
        let mut request = self.client.post(&url).json(body);
        match (&self.api_key, &self.config.api_key_header) {
            (Some(key), Some(header)) => request = request.header(header.as_str(), key.0.as_str()),
            (Some(key), None) => request = request.bearer_auth(&key.0),
            (None, _) => {}
        }
        let mut response = match request.send().await {
            Ok(r) => r,
            Err(e) if e.is_timeout() => {
                return Outcome::Retry(format!("no answer within {} s", self.config.timeout_s), None)
            }
            Err(e) if e.is_builder() => {
                return Outcome::Refused(format!("cannot make the request: {}", without_url(e)))
            }
            Err(e) => return Outcome::Retry(format!("request failed: {}", without_url(e)), None),
        };
        let status = response.status();
        let retry_after = response
            .headers()
            .get(reqwest::header::RETRY_AFTER)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.trim().parse::<f64>().ok())
            .filter(|s| s.is_finite() && *s >= 0.0)
            .map(Duration::from_secs_f64);
        let text = match read_capped(&mut response, self.config.max_response_bytes).await {
            Ok(Some(t)) => t,
            Ok(None) => return Outcome::TooLarge,
            Err(e) if e.is_timeout() => {
                return Outcome::Retry(
                    format!("no whole answer within {} s", self.config.timeout_s),
                    None,
                )
            }
            Err(e) => return Outcome::Retry(format!("the response broke off: {}", without_url(e)), None),
        };
        let excerpt: String = text.chars().take(300).collect();
        if status.is_success() {
            return match serde_json::from_str::<Completion>(&text) {
                Ok(c) => Outcome::Answer(c),
                Err(e) => Outcome::Fail(format!("unreadable response ({e}): {excerpt}")),
            };
        }
        let message = format!("HTTP {}: {excerpt}", status.as_u16());
        // Servers word a refused output mode differently: OpenAI-style servers answer 400, llama-cpp-python
        // answers 500 with its request validation error; both name the field.
        let names_format = text.contains("response_format") || text.contains("json_schema");
        if status.as_u16() == 429 {
            Outcome::Retry(message, retry_after)
        } else if matches!(status.as_u16(), 401 | 403 | 404) {
            Outcome::Refused(format!(
                "{message} (the server refuses this configuration: check base_url, model and the API key)"
            ))
        } else if names_format && (status.is_client_error() || status.is_server_error()) {
            Outcome::ModeRejected(message)
        } else if status.is_server_error() {
            Outcome::Retry(message, retry_after)
        } else {
            Outcome::Fail(message)
        }
    }

    fn backoff(&self, retry: u32) -> Duration {
        let base = self.config.backoff_s.get() * 2f64.powi(retry.min(64) as i32);
        // Full jitter between half and all of the exponential step.
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let jitter = 0.5 + 0.5 * (nanos % 1000) as f64 / 1000.0;
        Duration::from_secs_f64((base * jitter).min(self.config.backoff_max_s.get()))
    }
}

/// The body of `response` as text, read in chunks; `None` as soon as it passes `limit_bytes`.
async fn read_capped(
    response: &mut reqwest::Response,
    limit_bytes: u64,
) -> Result<Option<String>, reqwest::Error> {
    if response.content_length().is_some_and(|n| n > limit_bytes) {
        return Ok(None);
    }
    let mut body = Vec::new();
    while let Some(chunk) = response.chunk().await? {
        if (body.len() + chunk.len()) as u64 > limit_bytes {
            return Ok(None);
        }
        body.extend_from_slice(&chunk);
    }
    Ok(Some(String::from_utf8_lossy(&body).into_owned()))
}

/// Why `url` cannot be a base URL: not an absolute `http` or `https` URL with a host.
fn check_base_url(url: &str) -> Result<(), ConfigError> {
    let bad = |reason: String| ConfigError::Value {
        key: "base_url",
        message: format!("{url:?} {reason}; expected e.g. http://127.0.0.1:8080/v1"),
    };
    let parsed = reqwest::Url::parse(url).map_err(|e| bad(format!("is not a URL ({e})")))?;
    if !matches!(parsed.scheme(), "http" | "https") {
        return Err(bad(format!(
            "has scheme `{}`, not http or https",
            parsed.scheme()
        )));
    }
    if parsed.host_str().is_none_or(str::is_empty) {
        return Err(bad("has no host".into()));
    }
    Ok(())
}

/// A reqwest error's words without its URL (which could carry credentials in some set-ups).
fn without_url(e: reqwest::Error) -> String {
    e.without_url().to_string()
}

#[async_trait]
impl Backend for OpenAiBackend {
    fn name(&self) -> &str {
        "openai"
    }

    async fn complete(&self, prompt: &Prompt, schema: &Value) -> Result<Reply, BackendError> {
        let c = self.send(|mode| self.body(prompt, schema, mode)).await?;
        let model = self.model_of(c.model);
        let tokens = c.usage.map(|u| TokenUsage {
            prompt: u.prompt_tokens,
            completion: u.completion_tokens,
        });
        match c.choices.into_iter().next().and_then(|ch| ch.message.content) {
            Some(text) => Ok(Reply {
                text: self.redactor.redact_owned(text),
                model,
                tokens,
            }),
            None => Err(BackendError::Failed("the response has no message content".into())),
        }
    }
}

impl OpenAiBackend {
    /// The `top` most likely first tokens of the answer to `prompt` (one token generated, at temperature
    /// 0, with the server's `logprobs`), with the same retries as [`Backend::complete`].
    pub async fn first_tokens(&self, prompt: &Prompt, top: u32) -> Result<FirstTokens, BackendError> {
        let c = self
            .send(|_| {
                serde_json::json!({
                    "model": self.config.model,
                    "messages": [
                        Message { role: "system", content: &prompt.system },
                        Message { role: "user", content: &prompt.user },
                    ],
                    "temperature": 0.0,
                    "max_tokens": 1,
                    "logprobs": true,
                    "top_logprobs": top,
                })
            })
            .await?;
        let top = c
            .choices
            .into_iter()
            .next()
            .and_then(|ch| ch.logprobs)
            .and_then(|l| l.content.into_iter().next())
            .map(|t| {
                t.top_logprobs
                    .into_iter()
                    .map(|p| (self.redactor.redact_owned(p.token), p.logprob))
                    .collect::<Vec<_>>()
            })
            .filter(|t| !t.is_empty())
            .ok_or_else(|| {
                BackendError::Failed(
                    "the response has no top_logprobs (does the server support logprobs?)".into(),
                )
            })?;
        Ok(FirstTokens {
            top,
            model: self.model_of(c.model),
            tokens: c.usage.map(|u| TokenUsage {
                prompt: u.prompt_tokens,
                completion: u.completion_tokens,
            }),
        })
    }

    /// The model the server names (redacted), else the configured one.
    fn model_of(&self, served: Option<String>) -> String {
        served.map_or_else(|| self.config.model.clone(), |m| self.redactor.redact_owned(m))
    }

    /// Send the body `make_body` builds for the current output mode, retrying on 429, 5xx, timeouts and
    /// dropped connections with backoff, and falling back to a weaker output mode when the server refuses
    /// one. Every message from the server is redacted.
    async fn send(&self, make_body: impl Fn(OutputMode) -> Value) -> Result<Completion, BackendError> {
        let redacted = |message: String| self.redactor.redact_owned(message);
        let mut retries = 0;
        loop {
            let mode = self.output_mode();
            match self.request(&make_body(mode)).await {
                Outcome::Answer(completion) => return Ok(completion),
                Outcome::Fail(message) => return Err(BackendError::Failed(redacted(message))),
                Outcome::Refused(message) => return Err(BackendError::Refused(redacted(message))),
                Outcome::TooLarge => {
                    return Err(BackendError::ResponseTooLarge {
                        limit_bytes: self.config.max_response_bytes,
                    })
                }
                Outcome::ModeRejected(message) => match mode.weaker() {
                    Some(weaker) => {
                        if let Ok(mut m) = self.mode.lock() {
                            *m = weaker;
                        }
                    }
                    None => return Err(BackendError::Failed(redacted(message))),
                },
                Outcome::Retry(message, retry_after) => {
                    if retries >= self.config.max_retries {
                        return Err(BackendError::Failed(redacted(format!(
                            "{message} (after {retries} retries)"
                        ))));
                    }
                    let cap = self.config.backoff_max_s.duration();
                    let wait = retry_after.map_or_else(|| self.backoff(retries), |d| d.min(cap));
                    tokio::time::sleep(wait).await;
                    retries += 1;
                }
            }
        }
    }
}

#[async_trait]
impl FirstTokenScorer for OpenAiBackend {
    fn name(&self) -> &str {
        "openai"
    }

    async fn first_tokens(&self, prompt: &Prompt) -> Result<FirstTokens, BackendError> {
        OpenAiBackend::first_tokens(self, prompt, 10).await
    }
}

/// Why the backend's settings could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The file is not a valid settings file (unknown key, wrong type).
    #[error("{file}: {message}")]
    Invalid {
        /// The file.
        file: String,
        /// What is wrong, with its line.
        message: String,
    },
    /// An environment variable holds a value of the wrong kind.
    #[error("environment variable {name}: {message}")]
    Env {
        /// The variable.
        name: &'static str,
        /// What is wrong.
        message: String,
    },
    /// A setting cannot make a request (a base URL that is not one, a header that cannot be sent).
    #[error("{key}: {message}")]
    Value {
        /// The setting's key.
        key: &'static str,
        /// What is wrong.
        message: String,
    },
}

impl OpenAiConfig {
    /// Settings from a YAML file with any of this struct's keys (the rest default).
    pub fn from_file(path: &std::path::Path) -> Result<Self, ConfigError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Io {
            file: file.clone(),
            source,
        })?;
        // The key a value was refused at leads the message: `timeout_s: NaN is not ...`.
        serde_path_to_error::deserialize(serde_norway::Deserializer::from_str(&text)).map_err(|e| {
            let key = e.path().to_string();
            let message = e.into_inner().to_string();
            ConfigError::Invalid {
                file,
                message: if key == "." {
                    message
                } else {
                    format!("{key}: {message}")
                },
            }
        })
    }

    /// Override with `SEMNAV_BASE_URL`, `SEMNAV_MODEL`, `SEMNAV_TEMPERATURE`, `SEMNAV_MAX_TOKENS`,
    /// `SEMNAV_TIMEOUT_S` and `SEMNAV_MAX_RETRIES` where they are set.
    pub fn with_env(mut self) -> Result<Self, ConfigError> {
        fn var(name: &'static str) -> Option<String> {
            std::env::var(name).ok().filter(|v| !v.trim().is_empty())
        }
        fn parsed<T: std::str::FromStr>(name: &'static str) -> Result<Option<T>, ConfigError>
        where
            T::Err: std::fmt::Display,
        {
            var(name)
                .map(|v| {
                    v.trim().parse::<T>().map_err(|e| ConfigError::Env {
                        name,
                        message: format!("cannot read `{v}`: {e}"),
                    })
                })
                .transpose()
        }
        if let Some(v) = var("SEMNAV_BASE_URL") {
            self.base_url = v;
        }
        if let Some(v) = var("SEMNAV_MODEL") {
            self.model = v;
        }
        if let Some(v) = parsed("SEMNAV_TEMPERATURE")? {
            self.temperature = v;
        }
        if let Some(v) = parsed("SEMNAV_MAX_TOKENS")? {
            self.max_tokens = v;
        }
        if let Some(v) = parsed("SEMNAV_TIMEOUT_S")? {
            self.timeout_s = v;
        }
        if let Some(v) = parsed("SEMNAV_MAX_RETRIES")? {
            self.max_retries = v;
        }
        Ok(self)
    }
}
