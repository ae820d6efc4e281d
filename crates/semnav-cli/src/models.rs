//! The reasoner options `semnav decide` and `semnav run` share: which reasoner, the OpenAI-compatible
//! server's settings, the replay log, and how a model is asked (tries, deadline, fallback, templates).

use std::io::{BufRead, IsTerminal, Write};
use std::path::PathBuf;

use anyhow::Context as _;
use clap::{Args, ValueEnum};
use semnav_mission::raw::{ModelWaypointer, RawPolicy, Waypointer};
use semnav_reason::confirm::{ConfidenceGate, Operator, Question};
use semnav_reason::likelihood::AnswerScorer;
use semnav_reason::openai::{OpenAiBackend, OpenAiConfig};
use semnav_reason::prompt::{PromptTemplates, DEFAULT_RAW_TEMPLATE};
use semnav_reason::reasoner::{AskPolicy, Backend, Fallback, Reasoner};
use semnav_reason::registry::{self, Models, Named, Source};
use semnav_reason::replay::ReplayBackend;
use semnav_reason::seconds::PositiveSeconds;
use semnav_reason::yesno::FirstTokenScorer;

use crate::refusal::{Refusal, Watched};
use crate::terminal::{shown, shown_line};
use crate::BadInput;

/// The reasoner when none is named: the embedded model where this build has it.
pub const DEFAULT_REASONER: &str = if cfg!(feature = "local") {
    "local"
} else {
    "shortest"
};

/// The fallback when no answer is valid.
#[derive(Clone, Copy, ValueEnum)]
enum FallbackArg {
    Stop,
    Safest,
}

/// The decision prompt's design.
#[derive(Clone, Copy, ValueEnum)]
enum PromptArg {
    Descriptors,
    Paper,
}

/// How to reach and ask a model.
#[derive(Args)]
pub struct ModelArgs {
    /// The seed: of the `random` reasoner, and of the motion noise where there is some.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Settings of the `openai` reasoner (YAML: base_url, model, temperature, max_tokens, timeout_s,
    /// max_retries, backoff_s, backoff_max_s, max_response_bytes, api_key_env, api_key_header, output);
    /// SEMNAV_* variables and the flags below override it. The API key is read from the variable named
    /// by api_key_env (OPENAI_API_KEY). Durations are seconds, at most 86400.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Server base URL, up to `/v1`.
    #[arg(long)]
    base_url: Option<String>,
    /// The model. For `openai` and `yesno`: the server's model name. For the `local` reasoners: `default`
    /// (Qwen2.5-Coder-1.5B), `fast` (Qwen2.5-Coder-0.5B) or the path of any GGUF file; default
    /// $SEMNAV_MODEL, else `default`. Known models are read from the user cache, where
    /// `scripts/fetch-model` puts them.
    #[arg(long)]
    model: Option<String>,
    /// Sampling temperature.
    #[arg(long)]
    temperature: Option<f32>,
    /// Most tokens in an answer.
    #[arg(long)]
    max_tokens: Option<u32>,
    /// Deadline of one HTTP request, seconds (above 0, at most 86400).
    #[arg(long)]
    timeout_s: Option<PositiveSeconds>,
    /// HTTP retries on 429, 5xx, timeouts and dropped connections.
    #[arg(long)]
    retries: Option<u32>,
    /// llama.cpp threads of the `local` reasoners (default: every core).
    #[arg(long)]
    threads: Option<usize>,
    /// The log the `replay` reasoner answers from (a decision log or a run log).
    #[arg(long, value_name = "FILE")]
    replay: Option<PathBuf>,
    /// Calls per decision at most, re-asks with the validation error included.
    #[arg(long, default_value_t = 3)]
    tries: u32,
    /// Deadline of one call, seconds (above 0, at most 86400).
    #[arg(long, default_value = "120")]
    deadline_s: PositiveSeconds,
    /// What to do when no answer is valid.
    #[arg(long, value_enum, default_value = "safest")]
    fallback: FallbackArg,
    /// Record the prompt's SHA-256 instead of its text.
    #[arg(long)]
    hash_prompt: bool,
    /// Act only on decisions at least this likely to be right (the record's calibrated confidence,
    /// 0 to 1): below it the stage stops and asks the operator to pick the goal at an interactive
    /// terminal, and where nobody can answer the fallback decides. Unset: every decision is acted on.
    #[arg(long, value_name = "P")]
    min_confidence: Option<f64>,
    /// The decision prompt of `openai`, `local-grammar` and `local-likelihood`: `descriptors` (each
    /// candidate says in plain words what lies around its goal) or `paper` (path metrics only, as the
    /// paper's prompt, for comparison). The template flags below replace either part.
    #[arg(long, value_enum, default_value = "descriptors")]
    prompt: PromptArg,
    /// Own template for the system part of the prompt (minijinja).
    #[arg(long, value_name = "FILE")]
    system_template: Option<PathBuf>,
    /// Own template for the user part of the prompt (minijinja).
    #[arg(long, value_name = "FILE")]
    user_template: Option<PathBuf>,
    /// The embedded model once loaded: every reasoner and waypointer of one command shares it.
    #[cfg(feature = "local")]
    #[arg(skip)]
    loaded: std::sync::OnceLock<semnav_local::LocalModel>,
    /// The first refusal of the configuration by the model server, if any.
    #[arg(skip)]
    refusal: Refusal,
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
        let provider = Provider {
            args: models,
            scenario,
        };
        Ok(match models.lookup(name)? {
            Named::Baseline(b) => Box::new(b),
            Named::Model(entry) => {
                let template = match &self.raw_template {
                    Some(path) => std::fs::read_to_string(path)
                        .with_context(|| format!("reading {}", path.display()))
                        .map_err(BadInput)?,
                    None => DEFAULT_RAW_TEMPLATE.to_string(),
                };
                Box::new(ModelWaypointer {
                    backend: provider.backend(entry.source)?,
                    template,
                    policy: RawPolicy {
                        max_waypoints: self.max_waypoints,
                        max_tries: models.tries,
                        call_deadline: models.deadline_s.duration(),
                    },
                })
            }
        })
    }
}

impl ModelArgs {
    /// What the reasoner called `name` is; an unknown name is bad input.
    fn lookup(&self, name: &str) -> anyhow::Result<Named> {
        Ok(registry::lookup(name, self.seed).map_err(|e| BadInput(e.into()))?)
    }

    /// The model server's refusal of the configuration (HTTP 401, 403, 404), as bad input, if a call
    /// of this command met one.
    pub fn refused(&self) -> anyhow::Result<()> {
        match self.refusal.get() {
            Some(words) => Err(BadInput(anyhow::anyhow!(
                "the model server refused the configuration: {words}"
            ))
            .into()),
            None => Ok(()),
        }
    }

    /// The OpenAI-compatible backend these settings describe, its refusals kept.
    fn openai(&self) -> anyhow::Result<Watched<OpenAiBackend>> {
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
            config.model.clone_from(model);
        }
        config.temperature = self.temperature.unwrap_or(config.temperature);
        config.max_tokens = self.max_tokens.unwrap_or(config.max_tokens);
        config.timeout_s = self.timeout_s.unwrap_or(config.timeout_s);
        config.max_retries = self.retries.unwrap_or(config.max_retries);
        let backend = OpenAiBackend::new(config).map_err(|e| BadInput(e.into()))?;
        Ok(self.refusal.watch(backend))
    }

    /// The hybrid mode's reasoner called `name`, its unsure decisions asked of the operator at this
    /// terminal (or decided by the fallback where there is none) when `--min-confidence` is set.
    pub fn reasoner(&self, name: &str, scenario: Option<&str>) -> anyhow::Result<Box<dyn Reasoner>> {
        let operator: Option<Box<dyn Operator>> = if std::io::stdin().is_terminal() {
            Some(Box::new(TerminalOperator))
        } else {
            None
        };
        self.gated(name, scenario, operator)
    }

    /// The same with nobody to ask: unsure decisions go to the fallback (evaluations, whose trials run
    /// on worker threads).
    pub fn unattended_reasoner(&self, name: &str) -> anyhow::Result<Box<dyn Reasoner>> {
        self.gated(name, None, None)
    }

    fn gated(
        &self,
        name: &str,
        scenario: Option<&str>,
        operator: Option<Box<dyn Operator>>,
    ) -> anyhow::Result<Box<dyn Reasoner>> {
        let inner = self.ungated(name, scenario)?;
        let Some(min) = self.min_confidence else {
            return Ok(inner);
        };
        if !(0.0..=1.0).contains(&min) {
            return Err(BadInput(anyhow::anyhow!(
                "--min-confidence must be between 0 and 1, got {min}"
            ))
            .into());
        }
        Ok(Box::new(ConfidenceGate::new(
            inner,
            min,
            operator,
            self.policy().fallback,
        )))
    }

    /// The hybrid mode's reasoner called `name`, every decision acted on.
    fn ungated(&self, name: &str, scenario: Option<&str>) -> anyhow::Result<Box<dyn Reasoner>> {
        let provider = Provider { args: self, scenario };
        registry::build(self.lookup(name)?, &provider, self.policy())
    }

    /// The embedded model `--model` names, loaded once.
    #[cfg(feature = "local")]
    fn local(&self) -> anyhow::Result<Box<dyn Embedded>> {
        if let Some(model) = self.loaded.get() {
            return Ok(Box::new(model.clone()));
        }
        let file = self.local_file()?;
        if !file.path.exists() {
            return Err(BadInput(anyhow::anyhow!(
                "{}: no model file; {}",
                file.path.display(),
                file.fetch_hint()
            ))
            .into());
        }
        let threads = self
            .threads
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, usize::from));
        let model = semnav_local::LocalModel::load(&file.path, threads)?;
        Ok(Box::new(self.loaded.get_or_init(|| model).clone()))
    }

    #[cfg(not(feature = "local"))]
    fn local(&self) -> anyhow::Result<Box<dyn Embedded>> {
        let _ = (self.local_file()?, self.threads);
        Err(BadInput(anyhow::anyhow!(
            "this semnav was built without the embedded model: build it with the feature `local` (needs cmake and libclang)"
        ))
        .into())
    }

    /// The GGUF file `--model` names for the `local` reasoners.
    fn local_file(&self) -> anyhow::Result<semnav_local::catalog::ModelFile> {
        Ok(semnav_local::catalog::resolve(self.model.as_deref()).map_err(|e| BadInput(e.into()))?)
    }

    fn templates(&self) -> anyhow::Result<PromptTemplates> {
        Ok(match self.prompt {
            PromptArg::Descriptors => PromptTemplates::default(),
            PromptArg::Paper => PromptTemplates::paper(),
        }
        .with_files(self.system_template.as_deref(), self.user_template.as_deref())
        .map_err(|e| BadInput(e.into()))?)
    }

    fn policy(&self) -> AskPolicy {
        AskPolicy {
            max_attempts: self.tries,
            call_deadline: self.deadline_s.duration(),
            fallback: match self.fallback {
                FallbackArg::Stop => Fallback::Stop,
                FallbackArg::Safest => Fallback::Safest,
            },
            hash_prompt: self.hash_prompt,
        }
    }
}

/// What the embedded model serves: whole answers, yes/no scores and the likelihood of answers.
trait Embedded: Backend + FirstTokenScorer + AnswerScorer {}

impl<T: Backend + FirstTokenScorer + AnswerScorer> Embedded for T {}

/// The models of these settings, for the reasoner registry: the server they configure, the embedded
/// model (loaded once), the replay log's answers for `scenario`.
struct Provider<'a> {
    args: &'a ModelArgs,
    scenario: Option<&'a str>,
}

impl Models for Provider<'_> {
    type Error = anyhow::Error;

    fn backend(&self, source: Source) -> anyhow::Result<Box<dyn Backend>> {
        Ok(match source {
            Source::Server => Box::new(self.args.openai()?),
            Source::Embedded => self.args.local()?,
            Source::Replay => {
                let path = self
                    .args
                    .replay
                    .as_ref()
                    .ok_or_else(|| BadInput(anyhow::anyhow!("--reasoner replay needs --replay FILE")))?;
                let records = ReplayBackend::read_log(path).map_err(|e| BadInput(e.into()))?;
                if let Some(name) = self
                    .scenario
                    .filter(|s| !records.iter().any(|r| r.scenario == *s))
                {
                    let mut held: Vec<&str> = records.iter().map(|r| r.scenario.as_str()).collect();
                    held.sort_unstable();
                    held.dedup();
                    return Err(BadInput(anyhow::anyhow!(
                        "{}: no decision of scenario `{}` to replay (the log holds: {})",
                        path.display(),
                        shown_line(name),
                        if held.is_empty() {
                            "nothing".into()
                        } else {
                            shown_line(&held.join(", ")).into_owned()
                        }
                    ))
                    .into());
                }
                Box::new(ReplayBackend::new(&records, self.scenario))
            }
        })
    }

    fn scorer(&self, source: Source) -> anyhow::Result<Box<dyn FirstTokenScorer>> {
        Ok(match source {
            Source::Server => Box::new(self.args.openai()?),
            Source::Embedded => self.args.local()?,
            Source::Replay => anyhow::bail!("a replay log has answers, not yes/no scores"),
        })
    }

    fn answer_scorer(&self, source: Source) -> anyhow::Result<Box<dyn AnswerScorer>> {
        Ok(match source {
            Source::Embedded => self.args.local()?,
            Source::Server | Source::Replay => {
                anyhow::bail!("only the embedded model scores whole answers")
            }
        })
    }

    fn templates(&self) -> anyhow::Result<PromptTemplates> {
        self.args.templates()
    }
}

/// The operator at this terminal: the question on standard error, the goal's id read from standard
/// input; an empty line, or one that names no goal, is no answer.
struct TerminalOperator;

impl Operator for TerminalOperator {
    fn pick(&self, question: &Question<'_>) -> Option<String> {
        let goals: Vec<String> = question
            .goals
            .iter()
            .map(|(id, label)| match label {
                Some(l) => format!("{} ({})", shown_line(id), shown_line(l)),
                None => shown_line(id).into_owned(),
            })
            .collect();
        let mut err = std::io::stderr().lock();
        let _ = writeln!(
            err,
            "not sure ({:.0} % likely right) which goal this means: {}",
            100.0 * question.probability,
            shown(question.instruction.trim())
        );
        if let Some(context) = question.context {
            let _ = writeln!(err, "what the robot knows: {}", shown(context.trim()));
        }
        let _ = write!(
            err,
            "goals: {}; the reasoner would go to {}. Which goal? (empty: the fallback decides) ",
            goals.join(", "),
            shown_line(question.proposed)
        );
        let _ = err.flush();
        let mut line = String::new();
        std::io::stdin().lock().read_line(&mut line).ok()?;
        let answer = line.trim();
        question
            .goals
            .iter()
            .find(|(id, _)| id.eq_ignore_ascii_case(answer))
            .map(|(id, _)| id.to_string())
    }
}
