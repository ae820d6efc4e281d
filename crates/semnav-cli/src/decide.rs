//! `semnav decide`: the decision of one stage of a scenario by a named reasoner, with its latency and the
//! chosen path's metrics. Stages before the one asked for are decided first, each starting where the
//! previous choice ends, with reached goals left out (nothing is executed: this is the decision step
//! alone). Every decision record can be appended to a JSON-lines log. A stage the fallback decided is
//! said on standard error and makes the exit status [`EXIT_FALLBACK`].

use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;
use clap::Args;
use semnav_core::candidates::{plan_candidates, CandidateSet};
use semnav_core::descriptor::format_length;
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::{Goal, Scenario};
use semnav_reason::reasoner::{DecisionRecord, DecisionRequest};

use crate::models::{ModelArgs, DEFAULT_REASONER};
use crate::terminal::{shown, shown_line};
use crate::{BadInput, EXIT_FALLBACK};

/// Arguments of `semnav decide`.
#[derive(Args)]
pub struct DecideArgs {
    /// The scenario file.
    scenario: PathBuf,
    /// Who decides: `local` (the embedded model: which thing next to a goal the mission speaks of,
    /// a thing with a name judged by how likely it makes the mission, and whether the mission says
    /// to go to it or keep away; the default where built with it, else `shortest`), `local-goals`
    /// (the embedded model, yes/no questions about each goal scored by likelihood), `local-objects`
    /// (yes/no questions about each thing next to a goal), `local-relevance` (`local` with yes/no
    /// questions only), `local-keepout` (`local-relevance` giving what the mission says to keep
    /// away from a keepout of its own), `local-grammar` (the embedded model writes the decision under
    /// a grammar), `local-likelihood` (it scores every admissible answer), `shortest`, `safest`,
    /// `random` (no model), `openai` (any OpenAI-compatible server), `yesno`, `objects`, `relevance`
    /// and `keepout` (the same server, `local-goals`', `local-objects`', `local-relevance`'s and
    /// `local-keepout`'s questions) or `replay` (answers from a decision log, see --replay).
    #[arg(long, default_value = DEFAULT_REASONER)]
    reasoner: String,
    /// The stage to decide, from 1.
    #[arg(long, default_value_t = 1)]
    stage: usize,
    /// Append every decision record to this JSON-lines file.
    #[arg(long, value_name = "FILE")]
    log: Option<PathBuf>,
    /// The reasoner's settings.
    #[command(flatten)]
    models: ModelArgs,
    /// Print the decision record and the chosen candidate as JSON.
    #[arg(long)]
    json: bool,
}

/// Run `semnav decide`.
pub fn run(args: &DecideArgs) -> anyhow::Result<ExitCode> {
    let scenario =
        scenario::load(&args.scenario, &ParseOptions::default()).map_err(|e| BadInput(e.into()))?;
    let reasoner = args.models.reasoner(&args.reasoner, Some(&scenario.name))?;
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
    let mut fallbacks = 0;
    for stage in 1..=args.stage {
        let goals: Vec<&Goal> = scenario
            .scene
            .goals
            .iter()
            .filter(|g| !reached.contains(&g.id))
            .collect();
        let set = plan_candidates(&mut planner, &scenario.scene, &scenario.planner, from, goals);
        let request = DecisionRequest::of_stage(&scenario, stage, &set)
            .ok_or_else(|| anyhow::anyhow!("the mission has no stage {stage}"))?;
        let record = runtime.block_on(reasoner.decide(&request))?;
        if let Some(log) = &args.log {
            append(log, &record)?;
        }
        let why = record
            .attempts
            .last()
            .and_then(|a| a.error.clone())
            .unwrap_or_else(|| "no candidate".into());
        if let Some(fallback) = record.fallback {
            fallbacks += 1;
            eprintln!(
                "note: stage {stage}: no valid answer from {} ({}); the fallback `{fallback:?}` decided",
                shown_line(&record.backend),
                shown_line(&why)
            );
        }
        let Some(decision) = record.decision.clone() else {
            if args.json {
                let doc = serde_json::json!({ "record": record, "candidate": null });
                println!("{}", serde_json::to_string_pretty(&doc)?);
            } else {
                println!("stage {stage}: no decision ({}); stopped", shown_line(&why));
            }
            args.models.refused()?;
            return Ok(if record.fallback.is_some() {
                ExitCode::from(EXIT_FALLBACK)
            } else {
                ExitCode::FAILURE
            });
        };
        let chosen = &set.candidates[decision.candidate];
        if stage == args.stage {
            print(args, &scenario, &record, &set)?;
        } else if !args.json {
            println!(
                "stage {stage}: {} chose candidate {} (goal {})",
                shown_line(&record.backend),
                decision.candidate,
                shown_line(&chosen.goal_id)
            );
        }
        from = scenario.scene.goal(&chosen.goal_id).map_or(from, |g| g.position);
        reached.push(chosen.goal_id.clone());
    }
    args.models.refused()?;
    Ok(if fallbacks > 0 {
        ExitCode::from(EXIT_FALLBACK)
    } else {
        ExitCode::SUCCESS
    })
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
        shown(scenario.mission[stage - 1].instruction.trim())
    );
    let who = match &record.model {
        Some(model) => format!("{} ({})", shown_line(&record.backend), shown_line(model)),
        None => shown_line(&record.backend).into_owned(),
    };
    println!(
        "{who} chose candidate {} (goal {}) with buffer {} cells in {:.3} s, {} call(s), {} failed or rejected{}",
        decision.candidate,
        shown_line(&chosen.goal_id),
        decision.buffer_cells,
        record.latency_s,
        record.attempts.len(),
        record.attempts.iter().filter(|a| a.error.is_some()).count(),
        record
            .fallback
            .map_or(String::new(), |f| format!(", fallback {f:?}")),
    );
    if let Some(reason) = &decision.reason {
        println!("reason: {}", shown(reason));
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
    println!("{}", shown(&chosen.descriptor));
    if let Some(log) = &args.log {
        println!("logged to {}", shown_line(&log.display().to_string()));
    }
    Ok(())
}
