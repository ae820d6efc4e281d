//! Running an evaluation: every (suite, scenario, contender, trial) once, on a bounded number of worker
//! threads, each trial's line appended to the results file (and flushed) as soon as it finishes, so that
//! an interrupted run loses nothing and a resumed one runs only what is missing.
//!
//! A trial's noise seed depends only on the evaluation's seed, the scenario's name and the trial
//! number, never on the contender or on the order trials finish in: contenders meet the same noise
//! (common random numbers), and a resumed run gives the trials it runs the seeds they would have had.

use std::collections::HashSet;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

use semnav_core::rng::{mix_str, splitmix64};
use semnav_core::scene::Scenario;
use semnav_mission::{EventSink, NoLog};
use semnav_sim::MotionNoise;

use crate::trial::{run_trial, Contender, SuiteMode, TrialError, TrialRecord, TrialSpec};

/// A named set of scenarios, each run `trials` times by every contender.
#[derive(Debug, Clone)]
pub struct Suite {
    /// Its name in the tables.
    pub name: String,
    /// How reasoners run it.
    pub mode: SuiteMode,
    /// The scenarios.
    pub scenarios: Vec<Scenario>,
    /// Trials per scenario and contender.
    pub trials: usize,
}

/// How to run.
#[derive(Debug, Clone, Copy)]
pub struct EvalOptions {
    /// The evaluation's seed.
    pub seed: u64,
    /// Trials run at once (worker threads); bounds the concurrent calls to a model server too.
    pub jobs: usize,
    /// Motion noise of the simulated robot.
    pub noise: MotionNoise,
}

/// Why an evaluation could not run or go on.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    /// The results file could not be read or written.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// A line of an existing results file is not a trial.
    #[error("{file}:{line}: not a trial record: {message}")]
    BadLine {
        /// The file.
        file: String,
        /// Line, from 1.
        line: usize,
        /// The parser's words.
        message: String,
    },
    /// A suite is run in the raw mode and a contender has none.
    #[error("{reasoner} has no raw waypoint mode, so it cannot run suite {suite}")]
    NoRawMode {
        /// The contender.
        reasoner: String,
        /// The suite.
        suite: String,
    },
    /// The results file exists and the run is not a resumption.
    #[error("{file} exists: resume it with --resume, or write elsewhere")]
    Exists {
        /// The file.
        file: String,
    },
    /// A trial could not run.
    #[error("{scenario}, {reasoner}, trial {trial}: {source}")]
    Trial {
        /// The scenario.
        scenario: String,
        /// The contender.
        reasoner: String,
        /// The trial.
        trial: usize,
        /// The cause.
        source: TrialError,
    },
}

/// Where each trial's events go, besides its line in the results (the CLI records each trial to a
/// file of its own). Called from the worker threads.
pub trait TrialLogs: Sync {
    /// The sink of trial `trial` of `scenario` in `suite` by the contender named `contender`.
    fn open<'a>(
        &'a self,
        suite: &str,
        scenario: &'a Scenario,
        contender: &str,
        trial: usize,
    ) -> std::io::Result<Box<dyn TrialLog + 'a>>;
}

/// One trial's sink: its events, then [`TrialLog::close`] once the trial is over.
pub trait TrialLog: EventSink {
    /// Finish the trial's log (a file is complete after this).
    fn close(self: Box<Self>) -> std::io::Result<()>;
}

/// One trial to run, by index into the suites and contenders.
#[derive(Debug, Clone, Copy)]
struct Job {
    suite: usize,
    scenario: usize,
    contender: usize,
    trial: usize,
    seed: u64,
}

/// The noise seed of trial `trial` of the scenario called `name`.
pub fn trial_seed(seed: u64, name: &str, trial: usize) -> u64 {
    splitmix64(seed ^ mix_str(0x00C0_FFEE, name) ^ splitmix64(trial as u64))
}

/// The trials of an existing results file. A last line cut short (the run was killed while writing it)
/// is dropped from the file; any other bad line is an error.
pub fn read_results(path: &Path) -> Result<Vec<TrialRecord>, EvalError> {
    let file = path.display().to_string();
    let io = |source| EvalError::Io {
        file: file.clone(),
        source,
    };
    let text = std::fs::read_to_string(path).map_err(io)?;
    let mut records = Vec::new();
    let mut kept_bytes = 0;
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    for (i, line) in lines.iter().enumerate() {
        let unfinished = i + 1 == lines.len() && !line.ends_with('\n');
        if line.trim().is_empty() {
            kept_bytes += line.len();
            continue;
        }
        match serde_json::from_str::<TrialRecord>(line) {
            Ok(r) if !unfinished => {
                records.push(r);
                kept_bytes += line.len();
            }
            Err(e) if !unfinished => {
                return Err(EvalError::BadLine {
                    file,
                    line: i + 1,
                    message: e.to_string(),
                })
            }
            // The unfinished last line of a killed run: dropped, its trial runs again.
            _ => break,
        }
    }
    if kept_bytes < text.len() {
        let f = std::fs::OpenOptions::new().write(true).open(path).map_err(io)?;
        f.set_len(kept_bytes as u64).map_err(io)?;
    }
    Ok(records)
}

/// Run every trial of `suites` with every contender that `results` (a JSON-lines file) does not hold
/// yet, appending each as it finishes; `progress(done, total, record)` is called after each; each
/// trial's events go to its sink from `logs`, if given. With `resume` false the file must not exist.
/// Returns every trial of the file, old and new.
pub fn run_eval(
    suites: &[Suite],
    contenders: &[Contender],
    options: &EvalOptions,
    results: &Path,
    resume: bool,
    logs: Option<&dyn TrialLogs>,
    progress: &mut dyn FnMut(usize, usize, &TrialRecord),
) -> Result<Vec<TrialRecord>, EvalError> {
    for suite in suites.iter().filter(|s| s.mode == SuiteMode::Raw) {
        if let Some(c) = contenders
            .iter()
            .find(|c| matches!(c, Contender::Reasoner { raw: None, .. }))
        {
            return Err(EvalError::NoRawMode {
                reasoner: c.name().to_string(),
                suite: suite.name.clone(),
            });
        }
    }
    let file = results.display().to_string();
    let mut records = if results.exists() {
        if !resume {
            return Err(EvalError::Exists { file });
        }
        read_results(results)?
    } else {
        Vec::new()
    };
    let done: HashSet<_> = records.iter().map(TrialRecord::key).collect();
    let mut jobs = Vec::new();
    for (si, suite) in suites.iter().enumerate() {
        for (ki, scenario) in suite.scenarios.iter().enumerate() {
            for trial in 0..suite.trials {
                for (ci, contender) in contenders.iter().enumerate() {
                    let key = (
                        suite.name.clone(),
                        scenario.name.clone(),
                        contender.name().to_string(),
                        trial,
                    );
                    if !done.contains(&key) {
                        jobs.push(Job {
                            suite: si,
                            scenario: ki,
                            contender: ci,
                            trial,
                            seed: trial_seed(options.seed, &scenario.name, trial),
                        });
                    }
                }
            }
        }
    }
    let total = records.len() + jobs.len();
    let mut out = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(results)
        .map_err(|source| EvalError::Io {
            file: file.clone(),
            source,
        })?;
    let next = AtomicUsize::new(0);
    let failed = AtomicBool::new(false);
    let (send, receive) = mpsc::channel::<Result<TrialRecord, EvalError>>();
    std::thread::scope(|scope| -> Result<(), EvalError> {
        for _ in 0..options.jobs.clamp(1, jobs.len().max(1)) {
            let send = send.clone();
            let (jobs, next, failed) = (&jobs, &next, &failed);
            scope.spawn(move || {
                let runtime = match tokio::runtime::Builder::new_current_thread().enable_all().build() {
                    Ok(r) => r,
                    Err(source) => {
                        let _ = send.send(Err(EvalError::Io {
                            file: "(async runtime)".into(),
                            source,
                        }));
                        return;
                    }
                };
                while !failed.load(Ordering::Relaxed) {
                    let Some(job) = jobs.get(next.fetch_add(1, Ordering::Relaxed)) else {
                        break;
                    };
                    let suite = &suites[job.suite];
                    let scenario = &suite.scenarios[job.scenario];
                    let contender = &contenders[job.contender];
                    let spec = TrialSpec {
                        suite: &suite.name,
                        mode: suite.mode,
                        trial: job.trial,
                        seed: job.seed,
                        noise: options.noise,
                    };
                    let result = run_logged(&runtime, logs, scenario, contender, spec).map_err(|source| {
                        EvalError::Trial {
                            scenario: scenario.name.clone(),
                            reasoner: contender.name().to_string(),
                            trial: job.trial,
                            source,
                        }
                    });
                    if send.send(result).is_err() {
                        break;
                    }
                }
            });
        }
        drop(send);
        for result in receive {
            let record = match result {
                Ok(r) => r,
                Err(e) => {
                    failed.store(true, Ordering::Relaxed);
                    return Err(e);
                }
            };
            let line = serde_json::to_string(&record).map_err(|e| EvalError::Io {
                file: file.clone(),
                source: e.into(),
            })?;
            writeln!(out, "{line}")
                .and_then(|()| out.flush())
                .map_err(|source| {
                    failed.store(true, Ordering::Relaxed);
                    EvalError::Io {
                        file: file.clone(),
                        source,
                    }
                })?;
            progress(records.len() + 1, total, &record);
            records.push(record);
        }
        Ok(())
    })?;
    Ok(records)
}

/// One trial on `runtime`, its events to its sink from `logs` (closed after it).
fn run_logged(
    runtime: &tokio::runtime::Runtime,
    logs: Option<&dyn TrialLogs>,
    scenario: &Scenario,
    contender: &Contender,
    spec: TrialSpec<'_>,
) -> Result<TrialRecord, TrialError> {
    let Some(logs) = logs else {
        return runtime.block_on(run_trial(scenario, contender, spec, &mut NoLog));
    };
    let mut log = logs
        .open(spec.suite, scenario, contender.name(), spec.trial)
        .map_err(|e| TrialError::Mission(e.into()))?;
    let record = runtime.block_on(run_trial(scenario, contender, spec, log.as_mut()))?;
    log.close().map_err(|e| TrialError::Mission(e.into()))?;
    Ok(record)
}

/// Where an evaluation's files go in `dir`.
pub fn results_file(dir: &Path) -> PathBuf {
    dir.join("trials.jsonl")
}
