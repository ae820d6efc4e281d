//! The harness end to end on generated suites: an interrupted and resumed evaluation gives the same
//! tables as an uninterrupted one, and no reasoner is ever shown a scenario's `expect`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::sync::{Arc, Mutex};

use async_trait::async_trait;
use semnav_eval::report::markdown;
use semnav_eval::{generate, read_results, run_eval, Contender, EvalOptions, Family, Suite, SuiteMode};
use semnav_reason::baseline::Baseline;
use semnav_reason::prompt::{render, PromptError, PromptTemplates};
use semnav_reason::reasoner::{DecisionRecord, DecisionRequest, Reasoner};
use semnav_sim::MotionNoise;

fn suite(family: Family, count: usize, mode: SuiteMode) -> Suite {
    Suite {
        name: family.name().into(),
        mode,
        scenarios: (0..count).map(|k| generate(family, k, 3).unwrap()).collect(),
        trials: 2,
    }
}

fn baseline(b: Baseline) -> Contender {
    Contender::Reasoner {
        name: b.name().into(),
        hybrid: Arc::new(b),
        raw: Some(Arc::new(b)),
    }
}

fn options() -> EvalOptions {
    EvalOptions {
        seed: 11,
        jobs: 2,
        noise: MotionNoise::typical(),
    }
}

#[test]
fn an_interrupted_run_resumes_to_the_same_tables() {
    let suites = [
        suite(Family::Toxic, 6, SuiteMode::Hybrid),
        suite(Family::Sequential, 4, SuiteMode::Hybrid),
        suite(Family::Courses, 3, SuiteMode::Raw),
    ];
    let contenders = [
        Contender::Astar,
        baseline(Baseline::Shortest),
        baseline(Baseline::Random { seed: 5 }),
    ];
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole.jsonl");
    let all = run_eval(
        &suites,
        &contenders,
        &options(),
        &whole,
        false,
        None,
        &mut |_, _, _| {},
    )
    .unwrap();
    assert_eq!(all.len(), (6 + 4 + 3) * 2 * 3);
    // A hybrid trial keeps its decision records, stage by stage, and they read back as written; the
    // planner alone and the raw mode have none.
    let read = read_results(&whole).unwrap();
    assert_eq!(read, all);
    for t in &read {
        let stages: Vec<usize> = t.decisions.iter().map(|d| d.stage).collect();
        if t.mode == "hybrid" {
            assert_eq!(stages, (1..=stages.len()).collect::<Vec<_>>(), "{t:?}");
            assert!(!stages.is_empty() && stages.len() <= t.stages, "{t:?}");
            assert!(t.decisions.iter().all(|d| d.scenario == t.scenario), "{t:?}");
        } else {
            assert!(stages.is_empty(), "{t:?}");
        }
    }
    assert!(
        read.iter().any(|t| t.decisions.len() == 2),
        "a sequential mission's two stages"
    );

    // The same run killed after 20 trials, in the middle of writing the 21st line.
    let cut = dir.path().join("cut.jsonl");
    let text = std::fs::read_to_string(&whole).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let partial = format!(
        "{}\n{}",
        lines[..20].join("\n"),
        &lines[20][..lines[20].len() / 2]
    );
    std::fs::write(&cut, partial).unwrap();
    assert_eq!(read_results(&cut).unwrap().len(), 20, "the cut line is dropped");
    let err = run_eval(
        &suites,
        &contenders,
        &options(),
        &cut,
        false,
        None,
        &mut |_, _, _| {},
    )
    .unwrap_err();
    assert!(err.to_string().contains("exists: resume it"), "{err}");
    let mut ran = 0;
    let resumed = run_eval(
        &suites,
        &contenders,
        &options(),
        &cut,
        true,
        None,
        &mut |_, _, _| ran += 1,
    )
    .unwrap();
    assert_eq!(ran, all.len() - 20, "only the missing trials ran");
    assert_eq!(resumed.len(), all.len());
    assert_eq!(
        read_results(&cut).unwrap().len(),
        all.len(),
        "one line per trial, none twice"
    );
    assert_eq!(markdown(&resumed), markdown(&all));
    // Trials are reproducible: the resumed run's records are the uninterrupted run's (times aside,
    // which include measured wall-clock latencies).
    let strip = |mut r: Vec<semnav_eval::TrialRecord>| {
        r.sort_by_key(|t| t.key());
        r.into_iter()
            .map(|t| (t.key(), t.success, t.end, t.seed, t.stages_succeeded))
            .collect::<Vec<_>>()
    };
    assert_eq!(strip(resumed), strip(all));

    // A damaged line in the middle is an error naming it, not a silent loss.
    std::fs::write(&cut, format!("{}\n{{oops}}\n{}\n", lines[0], lines[1])).unwrap();
    let err = read_results(&cut).unwrap_err();
    assert!(err.to_string().contains(":2: not a trial record"), "{err}");
}

/// Fails the trial if it ever sees a value only the scenarios' `expect` holds.
struct Snoop {
    seen: Mutex<Vec<String>>,
    calls: Mutex<usize>,
}

const SENTINEL: &str = "0.0987654";

#[async_trait]
impl Reasoner for Snoop {
    fn name(&self) -> &str {
        "snoop"
    }
    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        *self.calls.lock().unwrap() += 1;
        let prompt = render(&PromptTemplates::default(), &request.input)?;
        for text in [format!("{request:?}"), prompt.system, prompt.user] {
            if text.contains(SENTINEL) {
                self.seen.lock().unwrap().push(text);
            }
        }
        Reasoner::decide(&Baseline::Shortest, request).await
    }
}

#[test]
fn the_harness_never_shows_expect_to_a_reasoner() {
    let mut toxic = suite(Family::Toxic, 4, SuiteMode::Hybrid);
    for s in &mut toxic.scenarios {
        let avoid = s.mission[0].expect.as_mut().unwrap().avoid.as_mut().unwrap();
        avoid.min_distance_m = SENTINEL.parse().unwrap();
    }
    // The sentinel is really in what the harness holds, so the check could fail.
    assert!(format!("{:?}", toxic.scenarios[0]).contains(SENTINEL));
    let snoop = Arc::new(Snoop {
        seen: Mutex::new(Vec::new()),
        calls: Mutex::new(0),
    });
    let contender = Contender::Reasoner {
        name: "snoop".into(),
        hybrid: snoop.clone(),
        raw: None,
    };
    let dir = tempfile::tempdir().unwrap();
    let records = run_eval(
        &[toxic],
        &[contender],
        &options(),
        &dir.path().join("t.jsonl"),
        false,
        None,
        &mut |_, _, _| {},
    )
    .unwrap();
    assert_eq!(records.len(), 8);
    assert_eq!(*snoop.calls.lock().unwrap(), 8, "every trial asked the reasoner");
    assert!(
        snoop.seen.lock().unwrap().is_empty(),
        "{:?}",
        snoop.seen.lock().unwrap()
    );
}

/// Keeps each trial's event kinds, by trial, once the trial's log is closed.
#[derive(Default)]
struct KeptLogs(Mutex<Vec<(String, usize, Vec<String>)>>);

struct KeptLog<'a> {
    logs: &'a KeptLogs,
    key: (String, usize),
    kinds: Vec<String>,
}

impl semnav_mission::EventSink for KeptLog<'_> {
    fn event(&mut self, event: &semnav_mission::Event<'_>) -> std::io::Result<()> {
        let value = serde_json::to_value(event)?;
        self.kinds.push(value["event"].as_str().unwrap().to_string());
        Ok(())
    }
}

impl semnav_eval::TrialLog for KeptLog<'_> {
    fn close(self: Box<Self>) -> std::io::Result<()> {
        let (scenario, trial) = self.key.clone();
        self.logs.0.lock().unwrap().push((scenario, trial, self.kinds));
        Ok(())
    }
}

impl semnav_eval::TrialLogs for KeptLogs {
    fn open<'a>(
        &'a self,
        _suite: &str,
        scenario: &'a semnav_core::scene::Scenario,
        _contender: &str,
        trial: usize,
    ) -> std::io::Result<Box<dyn semnav_eval::TrialLog + 'a>> {
        Ok(Box::new(KeptLog {
            logs: self,
            key: (scenario.name.clone(), trial),
            kinds: Vec::new(),
        }))
    }
}

#[test]
fn each_trial_gets_a_log_of_its_own_closed_after_its_summary() {
    let suites = [suite(Family::Sequential, 3, SuiteMode::Hybrid)];
    let logs = KeptLogs::default();
    let dir = tempfile::tempdir().unwrap();
    let records = run_eval(
        &suites,
        &[baseline(Baseline::Shortest)],
        &options(),
        &dir.path().join("t.jsonl"),
        false,
        Some(&logs),
        &mut |_, _, _| {},
    )
    .unwrap();
    let mut kept = logs.0.into_inner().unwrap();
    kept.sort();
    let mut keys: Vec<_> = records.iter().map(|r| (r.scenario.clone(), r.trial)).collect();
    keys.sort();
    assert_eq!(
        kept.iter().map(|(s, t, _)| (s.clone(), *t)).collect::<Vec<_>>(),
        keys
    );
    for (_, _, kinds) in &kept {
        assert_eq!(kinds.first().map(String::as_str), Some("run_start"));
        assert_eq!(kinds.last().map(String::as_str), Some("summary"));
        assert!(kinds.iter().any(|k| k == "execute") && kinds.iter().any(|k| k == "pose"));
    }
}
