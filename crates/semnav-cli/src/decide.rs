//! `semnav decide`: one decision on a scenario's first stage by a named reasoner, with its latency and the
//! chosen path's metrics. Only the model-free baselines exist so far.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::Args;
use semnav_core::candidates::plan_from_start;
use semnav_core::descriptor::format_length;
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_reason::baseline::Baseline;

use crate::BadInput;

/// Arguments of `semnav decide`.
#[derive(Args)]
pub struct DecideArgs {
    /// The scenario file.
    scenario: PathBuf,
    /// Who decides: `shortest`, `safest` or `random`.
    #[arg(long, default_value = "shortest")]
    reasoner: String,
    /// Seed of the `random` reasoner.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Print the decision and the chosen candidate as JSON.
    #[arg(long)]
    json: bool,
}

/// Run `semnav decide`.
pub fn run(args: &DecideArgs) -> anyhow::Result<ExitCode> {
    let baseline = Baseline::from_name(&args.reasoner, args.seed).ok_or_else(|| {
        BadInput(anyhow::anyhow!(
            "unknown reasoner `{}`; available: shortest, safest, random",
            args.reasoner
        ))
    })?;
    let scenario =
        scenario::load(&args.scenario, &ParseOptions::default()).map_err(|e| BadInput(e.into()))?;
    let mut planner = Planner::new(&scenario.scene);
    let set = plan_from_start(&mut planner, &scenario);
    let started = Instant::now();
    let decision = baseline.decide(&set, 0);
    let latency_s = started.elapsed().as_secs_f64();
    let Some(decision) = decision else {
        anyhow::bail!("{}: no candidate path to decide on", args.scenario.display());
    };
    let chosen = &set.candidates[decision.candidate];
    if args.json {
        let doc = serde_json::json!({
            "scenario": scenario.name,
            "stage": 1,
            "reasoner": baseline.name(),
            "decision": decision,
            "latency_s": latency_s,
            "candidate": chosen,
        });
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        if let Some(stage) = scenario.mission.first() {
            println!("stage 1: {}", stage.instruction.trim());
        }
        println!(
            "{} chose candidate {} (goal {}) with buffer {} cells in {:.1} us: {}",
            baseline.name(),
            decision.candidate,
            chosen.goal_id,
            decision.buffer_cells,
            latency_s * 1e6,
            decision.reason.as_deref().unwrap_or("-"),
        );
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
    }
    Ok(ExitCode::SUCCESS)
}
