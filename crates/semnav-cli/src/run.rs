//! `semnav run`: a whole mission on the simulated Bittle with a reasoner, each stage's outcome and the
//! score against the scenario's `expect`.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use semnav_core::descriptor::format_length;
use semnav_core::scenario::{self, ParseOptions};
use semnav_mission::{run_mission, score, StageEnd};
use semnav_reason::baseline::Baseline;
use semnav_sim::{FollowParams, GaitModel, MotionNoise, SimBittle, SimBody};

use crate::BadInput;

/// Arguments of `semnav run`.
#[derive(Args)]
pub struct RunArgs {
    /// The scenario file.
    scenario: PathBuf,
    /// Who decides: `shortest`, `safest` or `random` (the model reasoners come with `semnav decide`'s
    /// options in a later change).
    #[arg(long, default_value = "shortest")]
    reasoner: String,
    /// Seed of the motion noise and of the `random` reasoner.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Simulate motion noise (10 % speed spread, 3 deg/s heading drift); without it motion is exact.
    #[arg(long)]
    noise: bool,
    /// Print the whole run and its score as JSON.
    #[arg(long)]
    json: bool,
}

/// Run `semnav run`; exit status 1 when the mission does not succeed.
pub fn run(args: &RunArgs) -> anyhow::Result<ExitCode> {
    let baseline = Baseline::from_name(&args.reasoner, args.seed).ok_or_else(|| {
        BadInput(anyhow::anyhow!(
            "unknown reasoner `{}`; available: shortest, safest, random",
            args.reasoner
        ))
    })?;
    let s = scenario::load(&args.scenario, &ParseOptions::default()).map_err(|e| BadInput(e.into()))?;
    let noise = if args.noise {
        MotionNoise::typical()
    } else {
        MotionNoise::default()
    };
    let mut body = SimBody {
        robot: SimBittle::new(s.scene.robot.pose, GaitModel::default(), noise, args.seed),
        params: FollowParams::default(),
    };
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let mission = runtime.block_on(run_mission(&s, &baseline, &mut body))?;
    let verdict = score(&s, &mission);
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({ "run": mission, "score": verdict }))?
        );
    } else {
        println!(
            "{} with {} on the simulated Bittle{}",
            s.name,
            baseline.name(),
            if args.noise { " (noisy)" } else { "" }
        );
        for (stage, st) in mission.stages.iter().zip(&verdict.stages) {
            let end = match &stage.end {
                StageEnd::Reached { goal } => format!("reached {goal}"),
                other => format!("{other:?}"),
            };
            let exec = stage.execution.as_ref();
            println!(
                "stage {}: {end}; buffer {}; walked {} in {:.1} s{}; expected {}: {}",
                stage.stage,
                stage.buffer_cells.map_or("-".into(), |b| b.to_string()),
                exec.map_or("-".into(), |e| format_length(e.distance_m)),
                exec.map_or(0.0, |e| e.time_s),
                st.closest_approach_m
                    .iter()
                    .map(|(id, d)| format!(", {} from {id}", format_length(*d)))
                    .collect::<String>(),
                st.expected_goal.as_deref().unwrap_or("-"),
                if st.success { "success" } else { "failure" },
            );
        }
        println!(
            "mission: {} in {:.1} s of robot time",
            if verdict.success { "success" } else { "failure" },
            mission.total_time_s
        );
    }
    Ok(if verdict.success {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
