//! The reasoner options `semnav decide` and `semnav run` share: which reasoner, the OpenAI-compatible
//! server's settings, the replay log, and how a model is asked (tries, deadline, fallback, templates).

use std::path::PathBuf;
use std::time::Duration;

use anyhow::Context as _;
use clap::{Args, ValueEnum};
use semnav_mission::raw::{ModelWaypointer, RawPolicy, Waypointer};
use semnav_reason::baseline::Baseline;
use semnav_reason::openai::{OpenAiBackend, OpenAiConfig};
use semnav_reason::prompt::{PromptTemplates, DEFAULT_RAW_TEMPLATE};
use semnav_reason::reasoner::{AskPolicy, Backend, Fallback, ModelReasoner, Reasoner};
use semnav_reason::replay::ReplayBackend;
use semnav_reason::yesno::YesNoReasoner;

use crate::BadInput;

/// Every reasoner name, for messages.
pub const REASONERS: &str = "shortest, safest, random, openai, yesno, local, replay";

/// The fallback when no answer is valid.
#[derive(Clone, Copy, ValueEnum)]
enum FallbackArg {
    Stop,
    Safest,
}

/// How to reach and ask a model.
#[derive(Args)]
pub struct ModelArgs {
    /// The seed: of the `random` reasoner, and of the motion noise where there is some.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Settings of the `openai` reasoner (YAML: base_url, model, temperature, max_tokens, timeout_s,
    /// max_retries, backoff_s, backoff_max_s, api_key_env, api_key_header, output); SEMNAV_* variables and the flags below
    /// override it. The API key is read from the variable named by api_key_env (OPENAI_API_KEY).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Server base URL, up to `/v1`.
    #[arg(long)]
    base_url: Option<String>,
    /// Model name.
    #[arg(long)]
    model: Option<String>,
    /// Sampling temperature.
    #[arg(long)]
    temperature: Option<f32>,
    /// Most tokens in an answer.
    #[arg(long)]
    max_tokens: Option<u32>,
    /// Deadline of one HTTP request, seconds.
    #[arg(long)]
    timeout_s: Option<f64>,
    /// HTTP retries on 429, 5xx, timeouts and dropped connections.
    #[arg(long)]
    retries: Option<u32>,
    /// The GGUF file of the `local` reasoner (default: $SEMNAV_MODEL, else Qwen2.5-Coder-1.5B in the
    /// user cache, as `scripts/fetch-model` puts it).
    #[arg(long, value_name = "FILE")]
    model_file: Option<PathBuf>,
    /// llama.cpp threads of the `local` reasoner (default: every core).
    #[arg(long)]
    threads: Option<usize>,
    /// The log the `replay` reasoner answers from (a decision log or a run log).
    #[arg(long, value_name = "FILE")]
    replay: Option<PathBuf>,
    /// Calls per decision at most, re-asks with the validation error included.
    #[arg(long, default_value_t = 3)]
    tries: u32,
    /// Deadline of one call, seconds.
    #[arg(long, default_value_t = 120.0)]
    deadline_s: f64,
    /// What to do when no answer is valid.
    #[arg(long, value_enum, default_value = "safest")]
    fallback: FallbackArg,
    /// Record the prompt's SHA-256 instead of its text.
    #[arg(long)]
    hash_prompt: bool,
    /// Own template for the system part of the prompt (minijinja).
    #[arg(long, value_name = "FILE")]
    system_template: Option<PathBuf>,
    /// Own template for the user part of the prompt (minijinja).
    #[arg(long, value_name = "FILE")]
    user_template: Option<PathBuf>,
}

/// The raw waypoint mode's options.
#[derive(Args)]
pub struct RawArgs {
    /// Most waypoints a raw-mode plan may have.
    #[arg(long, default_value_t = 12)]
    max_waypoints: usize,
    /// Own template of the raw mode's prompt (minijinja).
    #[arg(long, value_name = "FILE")]
    raw_template: Option<PathBuf>,
}

impl RawArgs {
    /// The raw mode's waypointer called `name`: a baseline sends its candidate's path, a model plans.
    pub fn waypointer(
        &self,
        models: &ModelArgs,
        name: &str,
        scenario: Option<&str>,
    ) -> anyhow::Result<Box<dyn Waypointer>> {
        Ok(match models.named(name, scenario)? {
            Named::Baseline(b) => Box::new(b),
            Named::Model(backend) => {
                let template = match &self.raw_template {
                    Some(path) => std::fs::read_to_string(path)
                        .with_context(|| format!("reading {}", path.display()))
                        .map_err(BadInput)?,
                    None => DEFAULT_RAW_TEMPLATE.to_string(),
                };
                Box::new(ModelWaypointer {
                    backend,
                    template,
                    policy: RawPolicy {
                        max_waypoints: self.max_waypoints,
                        max_tries: models.tries,
                        call_deadline: Duration::from_secs_f64(models.deadline_s),
                    },
                })
            }
        })
    }
}

/// A named reasoner: a model-free baseline, or a model backend.
pub enum Named {
    /// No model.
    Baseline(Baseline),
    /// A model.
    Model(Box<dyn Backend>),
}

impl ModelArgs {
    /// The reasoner called `name`; a replay log is read for `scenario` only when given.
    pub fn named(&self, name: &str, scenario: Option<&str>) -> anyhow::Result<Named> {
        if let Some(b) = Baseline::from_name(name, self.seed) {
            return Ok(Named::Baseline(b));
        }
        let backend: Box<dyn Backend> = match name {
            "openai" | "yesno" => Box::new(self.openai()?),
            "local" => {
                return Err(BadInput(anyhow::anyhow!(
                    "the local model decides among candidates (hybrid mode); it has no raw waypoint mode yet"
                ))
                .into())
            }
            "replay" => {
                let path = self
                    .replay
                    .as_ref()
                    .ok_or_else(|| BadInput(anyhow::anyhow!("--reasoner replay needs --replay FILE")))?;
                let records = ReplayBackend::read_log(path).map_err(|e| BadInput(e.into()))?;
                Box::new(ReplayBackend::new(&records, scenario))
            }
            other => {
                return Err(BadInput(anyhow::anyhow!(
                    "unknown reasoner `{other}`; available: {REASONERS}"
                ))
                .into())
            }
        };
        Ok(Named::Model(backend))
    }

    /// The OpenAI-compatible backend these settings describe.
    fn openai(&self) -> anyhow::Result<OpenAiBackend> {
        let mut config = match &self.config {
            Some(path) => OpenAiConfig::from_file(path).map_err(|e| BadInput(e.into()))?,
            None => OpenAiConfig::default(),
        }
        .with_env()
        .map_err(|e| BadInput(e.into()))?;
        if let Some(url) = &self.base_url {
            config.base_url = url.clone();
        }
        if let Some(model) = &self.model {
            config.model = model.clone();
        }
        config.temperature = self.temperature.unwrap_or(config.temperature);
        config.max_tokens = self.max_tokens.unwrap_or(config.max_tokens);
        config.timeout_s = self.timeout_s.unwrap_or(config.timeout_s);
        config.max_retries = self.retries.unwrap_or(config.max_retries);
        Ok(OpenAiBackend::new(config)?)
    }

    /// The hybrid mode's reasoner called `name`.
    pub fn reasoner(&self, name: &str, scenario: Option<&str>) -> anyhow::Result<Box<dyn Reasoner>> {
        if name == "yesno" {
            return Ok(Box::new(YesNoReasoner::new(
                name,
                Box::new(self.openai()?),
                self.policy(),
            )));
        }
        if name == "local" {
            return Ok(Box::new(YesNoReasoner::new(name, self.local()?, self.policy())));
        }
        Ok(match self.named(name, scenario)? {
            Named::Baseline(b) => Box::new(b),
            Named::Model(backend) => Box::new(ModelReasoner::new(backend, self.templates()?, self.policy())),
        })
    }

    /// The GGUF file of the `local` reasoner.
    fn model_file(&self) -> anyhow::Result<PathBuf> {
        if let Some(f) = self
            .model_file
            .clone()
            .or_else(|| std::env::var_os("SEMNAV_MODEL").map(PathBuf::from))
        {
            return Ok(f);
        }
        let cache = std::env::var_os("SEMNAV_CACHE")
            .map(PathBuf::from)
            .or_else(|| std::env::var_os("XDG_CACHE_HOME").map(|d| PathBuf::from(d).join("semnav")))
            .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache/semnav")))
            .ok_or_else(|| {
                BadInput(anyhow::anyhow!(
                    "no --model-file, SEMNAV_MODEL or HOME to find the model in"
                ))
            })?;
        Ok(cache.join("models/qwen2.5-coder-1.5b-instruct.gguf"))
    }

    #[cfg(feature = "local")]
    fn local(&self) -> anyhow::Result<Box<dyn semnav_reason::yesno::FirstTokenScorer>> {
        let file = self.model_file()?;
        if !file.exists() {
            return Err(BadInput(anyhow::anyhow!(
                "{}: no model file; `scripts/fetch-model qwen2.5-coder-1.5b` fetches the default one",
                file.display()
            ))
            .into());
        }
        let threads = self
            .threads
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, usize::from));
        Ok(Box::new(semnav_local::LocalModel::load(&file, threads)?))
    }

    #[cfg(not(feature = "local"))]
    fn local(&self) -> anyhow::Result<Box<dyn semnav_reason::yesno::FirstTokenScorer>> {
        let _ = (self.model_file()?, self.threads);
        Err(BadInput(anyhow::anyhow!(
            "this semnav was built without the embedded model: build it with `--features local` (needs cmake and libclang)"
        ))
        .into())
    }

    fn templates(&self) -> anyhow::Result<PromptTemplates> {
        Ok(
            PromptTemplates::from_files(self.system_template.as_deref(), self.user_template.as_deref())
                .map_err(|e| BadInput(e.into()))?,
        )
    }

    fn policy(&self) -> AskPolicy {
        AskPolicy {
            max_attempts: self.tries,
            call_deadline: Duration::from_secs_f64(self.deadline_s),
            fallback: match self.fallback {
                FallbackArg::Stop => Fallback::Stop,
                FallbackArg::Safest => Fallback::Safest,
            },
            hash_prompt: self.hash_prompt,
        }
    }
}
