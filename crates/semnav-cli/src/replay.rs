//! `semnav replay FILE.mcap`: a recorded run printed again, stage by stage with its decisions, as `semnav
//! run` printed it, with the recorded topics; `--png` draws it as `semnav run --png` does. The run is read
//! back from the recording's events and its scenario; a file that is not a complete recording is bad
//! input (exit status 2).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;
use clap::Args;
use semnav_core::scenario::{self, ParseOptions};
use semnav_mission::{read_run, score, RunSummary};
use semnav_ros::read_recording;

use crate::run::{picture, print};
use crate::terminal::shown_line;
use crate::BadInput;

/// Arguments of `semnav replay`.
#[derive(Args)]
pub struct ReplayArgs {
    /// The recording (`semnav run --record`, `semnav ros run --record`, `semnav eval --record`).
    recording: PathBuf,
    /// Draw the run (scene, candidates, paths, tracks) to this PNG file.
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// Print the run and its summary as JSON.
    #[arg(long)]
    json: bool,
}

/// Run `semnav replay`.
pub fn run(args: &ReplayArgs) -> anyhow::Result<ExitCode> {
    let file = args.recording.display().to_string();
    let bytes = std::fs::read(&args.recording)
        .with_context(|| format!("reading {file}"))
        .map_err(BadInput)?;
    let bad = |e: anyhow::Error| BadInput(e.context(file.clone()));
    let recording = read_recording(&bytes).map_err(|e| bad(e.into()))?;
    let s = scenario::parse(
        &recording.scenario_yaml,
        &file,
        "recorded",
        &ParseOptions::default(),
    )
    .map_err(|e| bad(anyhow::Error::from(e).context("its scenario")))?;
    let read = read_run(&recording.events).map_err(|e| bad(anyhow::Error::from(e).context("its events")))?;
    let summary = match read.summary {
        Some(summary) => summary,
        None => {
            eprintln!("note: the recording ends before the run's summary; scored from what it holds");
            RunSummary::new(&read.mission, &score(&s, &read.mission))
        }
    };
    if let Some(path) = &args.png {
        picture(&s, &read.mission, &read.candidates, &summary, path)?;
    }
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({ "run": read.mission, "summary": summary }))?
        );
        return Ok(ExitCode::SUCCESS);
    }
    let topics: Vec<String> = recording
        .topics
        .iter()
        .map(|(topic, _, n)| format!("{} ({n})", shown_line(topic)))
        .collect();
    let mut files = vec![format!("topics: {}", topics.join(", "))];
    if let Some(png) = &args.png {
        files.push(format!("picture: {}", shown_line(&png.display().to_string())));
    }
    print(
        &s,
        &read.mission,
        &summary,
        &format!("a recording ({})", shown_line(&file)),
        &files,
    );
    Ok(ExitCode::SUCCESS)
}
