//! `semnav decide`: the decision of one stage of a scenario by a named reasoner, with its latency and the
//! chosen path's metrics. Stages before the one asked for are decided first, each starting where the
//! previous choice ends, with reached goals left out (nothing is executed: this is the decision step
//! alone). Every decision record can be appended to a JSON-lines log.

use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use anyhow::Context as _;
use clap::{Args, ValueEnum};
use semnav_core::candidates::{plan_candidates, CandidateSet};
use semnav_core::descriptor::format_length;
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::{Goal, Scenario};
use semnav_reason::baseline::Baseline;
use semnav_reason::openai::{OpenAiBackend, OpenAiConfig};
use semnav_reason::prompt::{PromptInput, PromptTemplates};
use semnav_reason::reasoner::{
    AskPolicy, Backend, DecisionContext, DecisionRecord, DecisionRequest, Fallback, ModelReasoner, Reasoner,
};
use semnav_reason::replay::ReplayBackend;

use crate::BadInput;

/// The fallback when no answer is valid.
#[derive(Clone, Copy, ValueEnum)]
enum FallbackArg {
    Stop,
    Safest,
}

/// Arguments of `semnav decide`.
#[derive(Args)]
pub struct DecideArgs {
    /// The scenario file.
    scenario: PathBuf,
    /// Who decides: `shortest`, `safest`, `random` (no model), `openai` (any OpenAI-compatible server) or
    /// `replay` (answers from a decision log, see --replay).
    #[arg(long, default_value = "shortest")]
    reasoner: String,
    /// The stage to decide, from 1.
    #[arg(long, default_value_t = 1)]
    stage: usize,
    /// Seed of the `random` reasoner.
    #[arg(long, default_value_t = 0)]
    seed: u64,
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
    /// The decision log the `replay` reasoner answers from.
    #[arg(long, value_name = "FILE")]
    replay: Option<PathBuf>,
    /// Append every decision record to this JSON-lines file.
    #[arg(long, value_name = "FILE")]
    log: Option<PathBuf>,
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
    /// Print the decision record and the chosen candidate as JSON.
    #[arg(long)]
    json: bool,
}

fn reasoner(
    args: &DecideArgs,
    templates: PromptTemplates,
    policy: AskPolicy,
) -> anyhow::Result<Box<dyn Reasoner>> {
    if let Some(b) = Baseline::from_name(&args.reasoner, args.seed) {
        return Ok(Box::new(b));
    }
    let backend: Box<dyn Backend> = match args.reasoner.as_str() {
        "openai" => {
            let mut config = match &args.config {
                Some(path) => OpenAiConfig::from_file(path).map_err(|e| BadInput(e.into()))?,
                None => OpenAiConfig::default(),
            }
            .with_env()
            .map_err(|e| BadInput(e.into()))?;
            if let Some(url) = &args.base_url {
                config.base_url = url.clone();
            }
            if let Some(model) = &args.model {
                config.model = model.clone();
            }
            config.temperature = args.temperature.unwrap_or(config.temperature);
            config.max_tokens = args.max_tokens.unwrap_or(config.max_tokens);
            config.timeout_s = args.timeout_s.unwrap_or(config.timeout_s);
            config.max_retries = args.retries.unwrap_or(config.max_retries);
            Box::new(OpenAiBackend::new(config)?)
        }
        "replay" => {
            let path = args
                .replay
                .as_ref()
                .ok_or_else(|| BadInput(anyhow::anyhow!("--reasoner replay needs --replay FILE")))?;
            let records = ReplayBackend::read_log(path).map_err(|e| BadInput(e.into()))?;
            Box::new(ReplayBackend::new(&records, None))
        }
        other => {
            return Err(BadInput(anyhow::anyhow!(
                "unknown reasoner `{other}`; available: shortest, safest, random, openai, replay"
            ))
            .into())
        }
    };
    Ok(Box::new(ModelReasoner::new(backend, templates, policy)))
}

/// Run `semnav decide`.
pub fn run(args: &DecideArgs) -> anyhow::Result<ExitCode> {
    let templates =
        PromptTemplates::from_files(args.system_template.as_deref(), args.user_template.as_deref())
            .map_err(|e| BadInput(e.into()))?;
    let policy = AskPolicy {
        max_attempts: args.tries,
        call_deadline: Duration::from_secs_f64(args.deadline_s),
        fallback: match args.fallback {
            FallbackArg::Stop => Fallback::Stop,
            FallbackArg::Safest => Fallback::Safest,
        },
        hash_prompt: args.hash_prompt,
    };
    let reasoner = reasoner(args, templates, policy)?;
    let scenario =
        scenario::load(&args.scenario, &ParseOptions::default()).map_err(|e| BadInput(e.into()))?;
    if args.stage == 0 || args.stage > scenario.mission.len() {
        return Err(BadInput(anyhow::anyhow!(
            "--stage {}: {} has {} stage(s)",
            args.stage,
            args.scenario.display(),
            scenario.mission.len()
        ))
        .into());
    }
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let mut planner = Planner::new(&scenario.scene);
    let mut from = scenario.scene.robot.pose.position;
    let mut reached: Vec<String> = Vec::new();
    for stage in 1..=args.stage {
        let goals: Vec<&Goal> = scenario
            .scene
            .goals
            .iter()
            .filter(|g| !reached.contains(&g.id))
            .collect();
        let set = plan_candidates(&mut planner, &scenario.scene, &scenario.planner, from, goals);
        let request = DecisionRequest {
            context: DecisionContext {
                scenario: &scenario.name,
                stage,
            },
            input: PromptInput {
                scene: &scenario.scene,
                context: scenario.context.as_deref(),
                instruction: &scenario.mission[stage - 1].instruction,
                candidates: &set,
            },
        };
        let record = runtime.block_on(reasoner.decide(&request))?;
        if let Some(log) = &args.log {
            append(log, &record)?;
        }
        let Some(decision) = record.decision.clone() else {
            let why = record
                .attempts
                .last()
                .and_then(|a| a.error.clone())
                .unwrap_or_else(|| "no candidate".into());
            anyhow::bail!("stage {stage}: no decision ({why}); fallback: stop");
        };
        let chosen = &set.candidates[decision.candidate];
        if stage == args.stage {
            print(args, &scenario, &record, &set)?;
        } else if !args.json {
            println!(
                "stage {stage}: {} chose candidate {} (goal {})",
                record.backend, decision.candidate, chosen.goal_id
            );
        }
        from = scenario.scene.goal(&chosen.goal_id).map_or(from, |g| g.position);
        reached.push(chosen.goal_id.clone());
    }
    Ok(ExitCode::SUCCESS)
}

fn append(log: &std::path::Path, record: &DecisionRecord) -> anyhow::Result<()> {
    let mut file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)
        .with_context(|| format!("opening {}", log.display()))?;
    writeln!(file, "{}", serde_json::to_string(record)?).with_context(|| format!("writing {}", log.display()))
}

fn print(
    args: &DecideArgs,
    scenario: &Scenario,
    record: &DecisionRecord,
    set: &CandidateSet,
) -> anyhow::Result<()> {
    let Some(decision) = &record.decision else {
        return Ok(());
    };
    let chosen = &set.candidates[decision.candidate];
    if args.json {
        let doc = serde_json::json!({ "record": record, "candidate": chosen });
        println!("{}", serde_json::to_string_pretty(&doc)?);
        return Ok(());
    }
    let stage = record.stage;
    println!(
        "stage {stage}: {}",
        scenario.mission[stage - 1].instruction.trim()
    );
    let who = match &record.model {
        Some(model) => format!("{} ({model})", record.backend),
        None => record.backend.clone(),
    };
    println!(
        "{who} chose candidate {} (goal {}) with buffer {} cells in {:.3} s, {} retries{}",
        decision.candidate,
        chosen.goal_id,
        decision.buffer_cells,
        record.latency_s,
        record.retries(),
        record
            .fallback
            .map_or(String::new(), |f| format!(", fallback {f:?}")),
    );
    if let Some(reason) = &decision.reason {
        println!("reason: {reason}");
    }
    let m = &chosen.metrics;
    println!(
        "path: {}, {} turns, min clearance {}, narrowest passage {}",
        format_length(m.length_m),
        m.turns,
        m.min_clearance_m.map_or("-".into(), format_length),
        m.narrowest_passage
            .map_or("-".into(), |p| format_length(p.width_m)),
    );
    println!("{}", chosen.descriptor);
    if let Some(log) = &args.log {
        println!("logged to {}", log.display());
    }
    Ok(())
}
