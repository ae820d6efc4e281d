//! `semnav eval` and `semnav generate`: the paper's experiments at scale. Suites are generated families
//! (`courses`, `toxic`, `battery`, `crowded`, `sequential`; `semantic` and `all` for several; `paper`
//! for the paper's protocol) or directories of scenario files with `expect`. Every trial is one JSON
//! line in `OUT/trials.jsonl`, written as it finishes; `--resume` continues an interrupted run;
//! `--report DIR` rebuilds the tables and charts from those lines.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::Context as _;
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;
use semnav_eval::report::{self, paper_comparison};
use semnav_eval::{
    generate, read_results, results_file, run_eval, ConceptFamily, Contender, EvalError, EvalOptions, Family,
    Split, Suite, SuiteMode, TrialLogs,
};
use semnav_sim::MotionNoise;
use semnav_viz::{histogram_chart, interval_chart, save_png, RateBar};

use crate::models::{ModelArgs, RawArgs, DEFAULT_REASONER};
use crate::watch::TrialRecordings;
use crate::BadInput;

/// How reasoners run a directory suite.
#[derive(Clone, Copy, ValueEnum)]
enum ModeArg {
    Hybrid,
    Raw,
}

/// Arguments of `semnav eval`.
#[derive(Args)]
pub struct EvalArgs {
    /// Suites: courses, toxic, battery, crowded, sequential, semantic (the three two-goal families),
    /// all, paper (the paper's protocol: 5 trials per course, 10 per semantic family, 10 sequential);
    /// the concept benchmark's families of one half of its catalogue, hazard-dev, resource-dev,
    /// place-dev, mixed-dev, buffer-dev (and -test), concepts-dev and concepts-test (the first four of
    /// each half); keepout-dev and keepout-test (a hazard that wants 20 cm on a way a 20-cell buffer
    /// closes or lengthens); or directories of scenario files whose stages all have `expect`.
    suites: Vec<String>,
    /// Who is evaluated (repeat for several): `astar` (the planner alone), or any of `semnav run`'s
    /// reasoners but `replay`. Default: `semnav run`'s; `paper` adds `astar` for the courses.
    #[arg(long = "reasoner")]
    reasoners: Vec<String>,
    /// Trials: generated scenarios per family, or runs per scenario file of a directory.
    #[arg(long, default_value_t = 10)]
    trials: usize,
    /// Trials run at once (also the bound on concurrent model calls).
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Where the trials, tables and charts go.
    #[arg(long, value_name = "DIR", default_value = "eval-results")]
    out: PathBuf,
    /// Continue the run in --out: trials already there are not run again.
    #[arg(long)]
    resume: bool,
    /// Only rebuild the tables and charts from DIR/trials.jsonl.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["suites", "resume"])]
    report: Option<PathBuf>,
    /// How reasoners run a directory's scenarios.
    #[arg(long, value_enum, default_value = "hybrid")]
    mode: ModeArg,
    /// Run the robot without motion noise (it is on by default: 10 % speed, 3 deg/s heading drift).
    #[arg(long)]
    no_noise: bool,
    /// Print the summary as one JSON document instead of the Markdown tables.
    #[arg(long)]
    json: bool,
    /// Record every trial as a ROS2 bag (MCAP) in this directory (created), one file per trial:
    /// SUITE-SCENARIO-REASONER-TRIAL.mcap (`semnav replay` reads one back).
    #[arg(long, value_name = "DIR")]
    record: Option<PathBuf>,
    /// The raw mode's settings.
    #[command(flatten)]
    raw: RawArgs,
    /// The reasoners' settings (--seed is the evaluation's seed).
    #[command(flatten)]
    models: ModelArgs,
}

/// Arguments of `semnav generate`.
#[derive(Args)]
pub struct GenerateArgs {
    /// The family: courses, toxic, battery, crowded, sequential, or a concept family (hazard-dev,
    /// resource-test, mixed-dev, buffer-test, ...).
    family: String,
    /// Scenarios to write.
    #[arg(long, default_value_t = 10)]
    count: usize,
    /// The seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The directory to write them to (created).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

fn family(name: &str) -> anyhow::Result<Family> {
    Family::from_name(name).ok_or_else(|| {
        BadInput(anyhow::anyhow!(
            "unknown family `{name}`; available: courses, toxic, battery, crowded, sequential, and hazard, resource, place, mixed, buffer with -dev or -test"
        ))
        .into()
    })
}

/// Run `semnav generate`.
pub fn run_generate(args: &GenerateArgs) -> anyhow::Result<ExitCode> {
    let family = family(&args.family)?;
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    for index in 0..args.count {
        let s = generate(family, index, args.seed)?;
        scenario::save(&s, &args.out.join(format!("{}.yaml", s.name)))?;
    }
    println!(
        "wrote {} {} scenarios to {}",
        args.count,
        family.name(),
        args.out.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// A generated suite of `count` scenarios of `family`, written under `out`.
fn generated(family: Family, count: usize, seed: u64, out: &Path) -> anyhow::Result<Suite> {
    let dir = out.join("scenarios").join(family.name());
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let scenarios = (0..count)
        .map(|index| {
            let s = generate(family, index, seed)?;
            scenario::save(&s, &dir.join(format!("{}.yaml", s.name)))?;
            Ok(s)
        })
        .collect::<anyhow::Result<Vec<Scenario>>>()?;
    Ok(Suite {
        name: family.name().to_string(),
        mode: if family == Family::Courses {
            SuiteMode::Raw
        } else {
            SuiteMode::Hybrid
        },
        scenarios,
        trials: 1,
    })
}

/// The scenario files of `dir` (or the one file), each with `expect` on every stage.
fn directory(path: &Path, trials: usize, mode: ModeArg) -> anyhow::Result<Suite> {
    let mut files: Vec<PathBuf> = if path.is_dir() {
        std::fs::read_dir(path)
            .with_context(|| format!("reading {}", path.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "yaml" || e == "yml"))
            .collect()
    } else {
        vec![path.to_path_buf()]
    };
    files.sort();
    if files.is_empty() {
        return Err(BadInput(anyhow::anyhow!("{}: no scenario files (*.yaml)", path.display())).into());
    }
    let scenarios = files
        .iter()
        .map(|f| {
            let s = scenario::load(f, &ParseOptions::default()).map_err(|e| BadInput(e.into()))?;
            if let Some(k) = s.mission.iter().position(|st| st.expect.is_none()) {
                return Err(BadInput(anyhow::anyhow!(
                    "{}: stage {} has no expect, so it cannot be scored",
                    f.display(),
                    k + 1
                ))
                .into());
            }
            Ok(s)
        })
        .collect::<anyhow::Result<Vec<Scenario>>>()?;
    let name = path
        .file_stem()
        .map_or("scenarios".into(), |n| n.to_string_lossy().into_owned());
    Ok(Suite {
        name,
        mode: match mode {
            ModeArg::Hybrid => SuiteMode::Hybrid,
            ModeArg::Raw => SuiteMode::Raw,
        },
        scenarios,
        trials,
    })
}

fn suites(args: &EvalArgs) -> anyhow::Result<Vec<Suite>> {
    let seed = args.models.seed;
    let mut out = Vec::new();
    for name in &args.suites {
        let families: Vec<(Family, usize)> = match name.as_str() {
            "semantic" => [Family::Toxic, Family::Battery, Family::Crowded]
                .map(|f| (f, args.trials))
                .to_vec(),
            "all" => Family::ALL.map(|f| (f, args.trials)).to_vec(),
            "concepts-dev" | "concepts-test" => {
                let split = if name == "concepts-dev" {
                    Split::Dev
                } else {
                    Split::Test
                };
                Family::concepts(split)
                    .into_iter()
                    .filter(|f| !matches!(f, Family::Concept(ConceptFamily::Buffer, _)))
                    .map(|f| (f, args.trials))
                    .collect()
            }
            "paper" => vec![
                (Family::Courses, 15),
                (Family::Toxic, 10),
                (Family::Battery, 10),
                (Family::Crowded, 10),
                (Family::Sequential, 10),
            ],
            other => match Family::from_name(other) {
                Some(f) => vec![(f, args.trials)],
                None => {
                    out.push(directory(Path::new(other), args.trials, args.mode)?);
                    continue;
                }
            },
        };
        for (f, count) in families {
            out.push(generated(f, count, seed, &args.out)?);
        }
    }
    if out.is_empty() {
        return Err(BadInput(anyhow::anyhow!("no suite given (e.g. `semnav eval toxic`)")).into());
    }
    Ok(out)
}

fn contenders(args: &EvalArgs) -> anyhow::Result<Vec<Contender>> {
    let mut names = if args.reasoners.is_empty() {
        vec![DEFAULT_REASONER.to_string()]
    } else {
        args.reasoners.clone()
    };
    if args.suites.iter().any(|s| s == "paper") && !names.iter().any(|n| n == "astar") {
        names.insert(0, "astar".into());
    }
    let mut seen = std::collections::HashSet::new();
    names.retain(|n| seen.insert(n.clone()));
    names
        .iter()
        .map(|name| match name.as_str() {
            "astar" => Ok(Contender::Astar),
            "replay" => Err(BadInput(anyhow::anyhow!(
                "replay answers one recorded run in order; it is not an eval reasoner (available: astar, {} but replay)",
                semnav_reason::registry::names().join(", ")
            ))
            .into()),
            _ => Ok(Contender::Reasoner {
                name: name.clone(),
                hybrid: Arc::from(args.models.unattended_reasoner(name)?),
                raw: Some(Arc::from(args.raw.waypointer(&args.models, name, None)?)),
            }),
        })
        .collect()
}

/// Write the tables, the summary and the charts of `records` into `dir`; print the tables or the JSON.
fn write_report(
    dir: &Path,
    records: &[semnav_eval::TrialRecord],
    json: bool,
    paper: bool,
) -> anyhow::Result<()> {
    let md = report::markdown(records);
    let comparison = paper_comparison(records);
    let md_file = format!("{md}\n## Ours next to the paper's\n\n{comparison}");
    std::fs::write(dir.join("results.md"), &md_file).with_context(|| format!("writing {}", dir.display()))?;
    std::fs::write(dir.join("results.csv"), report::csv(records)?)?;
    let summary = report::json(records);
    std::fs::write(dir.join("summary.json"), serde_json::to_string_pretty(&summary)?)?;
    charts(dir, records)?;
    if json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        print!("{md}");
        if paper {
            println!("\n## Ours next to the paper's\n\n{comparison}");
        }
        println!(
            "\nwritten: {0}/trials.jsonl, results.md, results.csv, summary.json, success.png, latency.png",
            dir.display()
        );
    }
    Ok(())
}

fn charts(dir: &Path, records: &[semnav_eval::TrialRecord]) -> anyhow::Result<()> {
    let groups = report::aggregate(records, true);
    let mut categories: Vec<String> = groups.iter().filter_map(|g| g.group.clone()).collect();
    categories.dedup();
    let mut series: Vec<String> = groups.iter().map(|g| g.reasoner.clone()).collect();
    series.sort();
    series.dedup();
    let values: Vec<Vec<Option<RateBar>>> = categories
        .iter()
        .map(|c| {
            series
                .iter()
                .map(|r| {
                    groups
                        .iter()
                        .find(|g| g.group.as_ref() == Some(c) && &g.reasoner == r)
                        .map(|g| RateBar {
                            rate: g.success_rate,
                            low: g.ci95[0],
                            high: g.ci95[1],
                        })
                })
                .collect()
        })
        .collect();
    save_png(
        &interval_chart(
            "success rate, 95 % Wilson interval",
            &categories,
            &series,
            &values,
        )?,
        dir.join("success.png"),
    )?;
    let latencies: Vec<(String, Vec<f64>)> = series
        .iter()
        .map(|r| {
            let v = records
                .iter()
                .filter(|t| &t.reasoner == r)
                .flat_map(|t| t.decision_latencies_s.iter().copied())
                .collect();
            (r.clone(), v)
        })
        .collect();
    save_png(
        &histogram_chart("decision latency", &latencies, 20, "seconds")?,
        dir.join("latency.png"),
    )?;
    Ok(())
}

/// Run `semnav eval`.
pub fn run(args: &EvalArgs) -> anyhow::Result<ExitCode> {
    if let Some(dir) = &args.report {
        let file = results_file(dir);
        let records = read_results(&file).map_err(|e| BadInput(e.into()))?;
        write_report(dir, &records, args.json, true)?;
        return Ok(ExitCode::SUCCESS);
    }
    let file = results_file(&args.out);
    if file.exists() && !args.resume {
        return Err(BadInput(anyhow::anyhow!(
            "{} exists: resume it with --resume, or choose another --out",
            file.display()
        ))
        .into());
    }
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let contenders = contenders(args)?;
    let suites = suites(args)?;
    let options = EvalOptions {
        seed: args.models.seed,
        jobs: args.jobs.max(1),
        noise: if args.no_noise {
            MotionNoise::default()
        } else {
            MotionNoise::typical()
        },
    };
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} trials, {elapsed} ({eta} left) {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let recordings = match &args.record {
        Some(dir) => Some(TrialRecordings::new(dir)?),
        None => None,
    };
    let records = run_eval(
        &suites,
        &contenders,
        &options,
        &file,
        args.resume,
        recordings.as_ref().map(|r| r as &dyn TrialLogs),
        &mut |done, total, r| {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
            bar.set_message(format!(
                "{} {}: {}",
                r.scenario,
                r.reasoner,
                if r.success { "success" } else { "failure" }
            ));
        },
    )
    .map_err(|e| match e {
        // A corrupted results file to resume, or contenders that cannot run a suite, are bad input.
        EvalError::BadLine { .. } | EvalError::NoRawMode { .. } | EvalError::Exists { .. } => {
            anyhow::Error::from(BadInput(e.into()))
        }
        other => other.into(),
    })?;
    bar.finish_and_clear();
    if let Some(dir) = &args.record {
        eprintln!("recordings: {}", dir.display());
    }
    let paper = args.suites.iter().any(|s| s == "paper");
    write_report(&args.out, &records, args.json, paper)?;
    Ok(ExitCode::SUCCESS)
}
