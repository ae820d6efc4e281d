//! Results from trial records: aggregation per suite and reasoner and per scenario group, the paper's
//! tables in Markdown, the rows as CSV, a JSON summary, and the charts. Everything here is a function
//! of the records alone, so `semnav eval --report DIR` rebuilds it from the JSON lines, and an
//! interrupted and resumed run gives the same tables as an uninterrupted one.

use std::collections::{BTreeMap, HashSet};
use std::fmt::Write as _;

use serde::Serialize;

use crate::stats::{mean, percentile, wilson, Z95};
use crate::trial::TrialRecord;

/// The aggregate of some trials of one reasoner.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// The suite.
    pub suite: String,
    /// The scenario group, when aggregated per group.
    pub group: Option<String>,
    /// The reasoner.
    pub reasoner: String,
    /// Trials.
    pub trials: usize,
    /// Trials that succeeded.
    pub successes: usize,
    /// `successes / trials`.
    pub success_rate: f64,
    /// Wilson 95 % interval of the success rate.
    pub ci95: [f64; 2],
    /// Share of the trials with an expected buffer whose buffers all matched (`None`: no such trials).
    pub buffer_agreement: Option<f64>,
    /// Trials with an expected buffer.
    pub buffer_trials: usize,
    /// Stages that ended in a collision, over all trials.
    pub collisions: usize,
    /// Mean robot time of a trial, seconds.
    pub mean_time_s: Option<f64>,
    /// Median robot time of a trial, seconds.
    pub median_time_s: Option<f64>,
    /// Mean length of the paths a trial executed, over the trials that executed one, metres.
    pub mean_path_m: Option<f64>,
    /// Median decision latency, seconds.
    pub latency_p50_s: Option<f64>,
    /// 95th percentile of decision latency, seconds.
    pub latency_p95_s: Option<f64>,
    /// Calls rejected or failed, each followed by a re-ask while tries last.
    pub re_asks: usize,
    /// Decisions that fell back.
    pub fallbacks: usize,
    /// Tokens, where reported.
    pub tokens: Option<u64>,
}

/// Each trial once (the first record of a key), in a fixed order, so that the order lines were written
/// in does not matter.
fn unique(records: &[TrialRecord]) -> Vec<&TrialRecord> {
    let mut seen = HashSet::new();
    let mut out: Vec<&TrialRecord> = records.iter().filter(|r| seen.insert(r.key())).collect();
    out.sort_by_key(|r| r.key());
    out
}

fn summarize(suite: &str, group: Option<&str>, reasoner: &str, trials: &[&TrialRecord]) -> Summary {
    let successes = trials.iter().filter(|t| t.success).count();
    let with_buffer: Vec<bool> = trials.iter().filter_map(|t| t.buffer_agreement).collect();
    let times: Vec<f64> = trials.iter().map(|t| t.total_time_s).collect();
    let paths: Vec<f64> = trials.iter().filter_map(|t| t.path_length_m).collect();
    let latencies: Vec<f64> = trials
        .iter()
        .flat_map(|t| t.decision_latencies_s.iter().copied())
        .collect();
    let tokens: Vec<u64> = trials.iter().filter_map(|t| t.tokens).collect();
    Summary {
        suite: suite.to_string(),
        group: group.map(str::to_string),
        reasoner: reasoner.to_string(),
        trials: trials.len(),
        successes,
        success_rate: if trials.is_empty() {
            0.0
        } else {
            successes as f64 / trials.len() as f64
        },
        ci95: wilson(successes, trials.len(), Z95),
        buffer_agreement: (!with_buffer.is_empty())
            .then(|| with_buffer.iter().filter(|a| **a).count() as f64 / with_buffer.len() as f64),
        buffer_trials: with_buffer.len(),
        collisions: trials.iter().map(|t| t.collisions).sum(),
        mean_time_s: mean(&times),
        median_time_s: percentile(&times, 0.5),
        mean_path_m: mean(&paths),
        latency_p50_s: percentile(&latencies, 0.5),
        latency_p95_s: percentile(&latencies, 0.95),
        re_asks: trials.iter().map(|t| t.rejected_calls).sum(),
        fallbacks: trials.iter().map(|t| t.fallbacks).sum(),
        tokens: (!tokens.is_empty()).then(|| tokens.iter().sum()),
    }
}

/// Per suite and reasoner (`by_group` false) or per suite, scenario group and reasoner, sorted.
pub fn aggregate(records: &[TrialRecord], by_group: bool) -> Vec<Summary> {
    let mut buckets: BTreeMap<(String, String, String), Vec<&TrialRecord>> = BTreeMap::new();
    for r in unique(records) {
        let group = if by_group { r.group.clone() } else { String::new() };
        buckets
            .entry((r.suite.clone(), group, r.reasoner.clone()))
            .or_default()
            .push(r);
    }
    buckets
        .iter()
        .map(|((suite, group, reasoner), trials)| {
            summarize(suite, by_group.then_some(group.as_str()), reasoner, trials)
        })
        .collect()
}

/// "67 % (2/3)": the rate and its counts, so that 9,998 of 10,000 does not read as all.
fn success(s: &Summary) -> String {
    format!("{} ({}/{})", percent(s.success_rate), s.successes, s.trials)
}

fn percent(x: f64) -> String {
    format!("{:.0} %", 100.0 * x)
}

fn interval(ci: [f64; 2]) -> String {
    format!("[{:.0}, {:.0}]", 100.0 * ci[0], 100.0 * ci[1])
}

fn seconds(x: Option<f64>) -> String {
    x.map_or("-".into(), |s| format!("{s:.1}"))
}

fn seconds2(x: Option<f64>) -> String {
    x.map_or("-".into(), |s| format!("{s:.2}"))
}

/// What kind of table a scenario group belongs in.
fn kind(group: &str) -> &'static str {
    if group.starts_with("course-") {
        "courses"
    } else if ["toxic", "battery", "crowded"]
        .iter()
        .any(|f| group.starts_with(f))
    {
        "semantic"
    } else if group.starts_with("sequential") {
        "sequential"
    } else {
        "other"
    }
}

/// The Markdown report: per suite and reasoner, then the paper's tables (A* against the LLM on the
/// courses, semantic success per scenario, the sequential missions) and any other scenario groups.
pub fn markdown(records: &[TrialRecord]) -> String {
    let mut md = String::from("# semnav evaluation\n\n");
    let _ = writeln!(
        md,
        "Success rates with Wilson 95 % intervals; times are robot time (motion and reasoning) per trial; \
         latency is wall time per decision.\n"
    );
    md.push_str("## Per suite and reasoner\n\n");
    md.push_str("| suite | reasoner | trials | success | 95 % CI | buffer agreement | collisions | mean time (s) | median time (s) | mean path (m) | latency p50 (s) | latency p95 (s) | re-asks | fallbacks | tokens |\n");
    md.push_str("|---|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for s in aggregate(records, false) {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            s.suite,
            s.reasoner,
            s.trials,
            success(&s),
            interval(s.ci95),
            s.buffer_agreement.map_or("-".into(), percent),
            s.collisions,
            seconds(s.mean_time_s),
            seconds(s.median_time_s),
            seconds2(s.mean_path_m),
            seconds2(s.latency_p50_s),
            seconds2(s.latency_p95_s),
            s.re_asks,
            s.fallbacks,
            s.tokens.map_or("-".into(), |t| t.to_string()),
        );
    }
    md.push_str(&paired_paths(records));
    let groups = aggregate(records, true);
    let sections = [
        ("courses", "A* against the LLM on the courses (paper, table 1)"),
        ("semantic", "Semantic success per scenario (paper, table 2)"),
        ("sequential", "Sequential missions: resource, then the final goal"),
        ("other", "Other scenarios"),
    ];
    for (which, title) in sections {
        let rows: Vec<&Summary> = groups
            .iter()
            .filter(|s| kind(s.group.as_deref().unwrap_or("")) == which)
            .collect();
        if rows.is_empty() {
            continue;
        }
        let _ = writeln!(md, "\n## {title}\n");
        md.push_str("| scenario | reasoner | trials | success | 95 % CI | mean time (s) | buffer agreement | collisions | latency p50 (s) |\n");
        md.push_str("|---|---|---:|---:|---|---:|---:|---:|---:|\n");
        for s in rows {
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                s.group.as_deref().unwrap_or(""),
                s.reasoner,
                s.trials,
                success(s),
                interval(s.ci95),
                seconds(s.mean_time_s),
                s.buffer_agreement.map_or("-".into(), percent),
                s.collisions,
                seconds2(s.latency_p50_s),
            );
        }
    }
    md
}

/// Each pair of reasoners of a suite, on the trials (scenario and trial number) both succeeded in:
/// how many, the mean path length of each, and their ratio. A Markdown section, empty when no suite
/// has two reasoners with a common success.
fn paired_paths(records: &[TrialRecord]) -> String {
    /// Each successful trial's (scenario, trial number) and path length, metres.
    type Paths<'r> = BTreeMap<(&'r str, usize), f64>;
    let mut by_suite: BTreeMap<&str, BTreeMap<&str, Paths>> = BTreeMap::new();
    for r in unique(records) {
        if let (true, Some(m)) = (r.success, r.path_length_m) {
            by_suite
                .entry(&r.suite)
                .or_default()
                .entry(&r.reasoner)
                .or_default()
                .insert((&r.scenario, r.trial), m);
        }
    }
    let mut rows = String::new();
    for (suite, reasoners) in &by_suite {
        for (a, pa) in reasoners {
            for (b, pb) in
                reasoners.range::<&str, _>((std::ops::Bound::Excluded(a), std::ops::Bound::Unbounded))
            {
                let both: Vec<(f64, f64)> = pa
                    .iter()
                    .filter_map(|(k, x)| pb.get(k).map(|y| (*x, *y)))
                    .collect();
                if both.is_empty() {
                    continue;
                }
                let n = both.len() as f64;
                let (ma, mb) = (
                    both.iter().map(|p| p.0).sum::<f64>() / n,
                    both.iter().map(|p| p.1).sum::<f64>() / n,
                );
                let _ = writeln!(
                    rows,
                    "| {suite} | {a} | {b} | {} | {ma:.2} | {mb:.2} | {:.3} |",
                    both.len(),
                    ma / mb
                );
            }
        }
    }
    if rows.is_empty() {
        return rows;
    }
    format!(
        "\n## Path length where both succeed\n\n| suite | A | B | trials | A: mean path (m) | B: mean path (m) | A / B |\n|---|---|---|---:|---:|---:|---:|\n{rows}"
    )
}

/// The per-group rows as CSV.
pub fn csv(records: &[TrialRecord]) -> Result<String, csv::Error> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "suite",
        "group",
        "reasoner",
        "trials",
        "successes",
        "success_rate",
        "ci95_low",
        "ci95_high",
        "buffer_agreement",
        "collisions",
        "mean_time_s",
        "median_time_s",
        "mean_path_m",
        "latency_p50_s",
        "latency_p95_s",
        "re_asks",
        "fallbacks",
        "tokens",
    ])?;
    let opt = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v:.6}"));
    for s in aggregate(records, true) {
        w.write_record([
            s.suite.clone(),
            s.group.clone().unwrap_or_default(),
            s.reasoner.clone(),
            s.trials.to_string(),
            s.successes.to_string(),
            format!("{:.6}", s.success_rate),
            format!("{:.6}", s.ci95[0]),
            format!("{:.6}", s.ci95[1]),
            opt(s.buffer_agreement),
            s.collisions.to_string(),
            opt(s.mean_time_s),
            opt(s.median_time_s),
            opt(s.mean_path_m),
            opt(s.latency_p50_s),
            opt(s.latency_p95_s),
            s.re_asks.to_string(),
            s.fallbacks.to_string(),
            s.tokens.map_or(String::new(), |t| t.to_string()),
        ])?;
    }
    let bytes = w.into_inner().map_err(|e| e.into_error())?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// The JSON summary: per suite and reasoner, and per group.
pub fn json(records: &[TrialRecord]) -> serde_json::Value {
    serde_json::json!({
        "suites": aggregate(records, false),
        "groups": aggregate(records, true),
    })
}

/// The paper's published numbers (Barkley, George and Barati Farimani, 2025).
pub mod paper {
    /// A* on courses 1-3: success and mean time, seconds.
    pub const ASTAR: [(f64, f64); 3] = [(1.0, 16.4), (0.8, 16.7), (1.0, 18.0)];
    /// GPT-4 as the raw path planner on courses 1-3: success and mean time, seconds.
    pub const GPT4_RAW: [(f64, f64); 3] = [(0.6, 42.2), (0.6, 49.2), (0.8, 54.0)];
    /// GPT-4 in the hybrid on the semantic tasks and the two-stage mission: success.
    pub const SEMANTIC: [(&str, f64); 4] = [
        ("toxic", 1.0),
        ("battery", 0.9),
        ("crowded", 1.0),
        ("sequential", 1.0),
    ];
}

/// Ours next to the paper's: the courses (A* and each reasoner in the raw mode) and the semantic
/// families and sequential missions (each reasoner in the hybrid mode), success with interval and time.
pub fn paper_comparison(records: &[TrialRecord]) -> String {
    let groups = aggregate(records, true);
    let mut md = String::from(
        "| experiment | reasoner | trials | ours: success [95 % CI] | ours: mean time (s) | paper: success | paper: time (s) |\n|---|---|---:|---:|---:|---:|---:|\n",
    );
    let reasoners: Vec<String> = {
        let mut r: Vec<String> = groups.iter().map(|s| s.reasoner.clone()).collect();
        r.sort();
        r.dedup();
        r
    };
    for (k, course) in ["course-1", "course-2", "course-3"].iter().enumerate() {
        for reasoner in &reasoners {
            let Some(s) = groups
                .iter()
                .find(|s| s.group.as_deref() == Some(course) && &s.reasoner == reasoner)
            else {
                continue;
            };
            let (rate, time) = if reasoner == "astar" {
                (paper::ASTAR[k], "A*")
            } else {
                (paper::GPT4_RAW[k], "GPT-4 raw")
            };
            let _ = writeln!(
                md,
                "| {course} | {reasoner} | {} | {} {} | {} | {} ({time}) | {:.1} |",
                s.trials,
                success(s),
                interval(s.ci95),
                seconds(s.mean_time_s),
                percent(rate.0),
                rate.1
            );
        }
    }
    for (family, published) in paper::SEMANTIC {
        for reasoner in &reasoners {
            let trials: Vec<TrialRecord> = records
                .iter()
                .filter(|r| r.group.starts_with(family) && &r.reasoner == reasoner)
                .cloned()
                .collect();
            let Some(s) = aggregate(&trials, false).into_iter().next() else {
                continue;
            };
            let _ = writeln!(
                md,
                "| {family} | {reasoner} | {} | {} {} | {} | {} (GPT-4 hybrid) | - |",
                s.trials,
                success(&s),
                interval(s.ci95),
                seconds(s.mean_time_s),
                percent(published)
            );
        }
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(
        group: &str,
        reasoner: &str,
        trial: usize,
        success: bool,
        time: f64,
        lat: &[f64],
    ) -> TrialRecord {
        TrialRecord {
            suite: "s".into(),
            scenario: format!("{group}-{trial:04}"),
            group: group.into(),
            reasoner: reasoner.into(),
            mode: "hybrid".into(),
            trial: 0,
            seed: 0,
            success,
            stages: 1,
            stages_succeeded: usize::from(success),
            collisions: usize::from(!success),
            buffer_agreement: (trial % 2 == 0).then_some(success),
            total_time_s: time,
            path_length_m: success.then_some(time / 10.0),
            decision_latencies_s: lat.to_vec(),
            calls: lat.len() + 1,
            rejected_calls: 1,
            fallbacks: 0,
            tokens: Some(10),
            end: "reached".into(),
            decisions: Vec::new(),
        }
    }

    #[test]
    fn aggregation_by_hand() {
        let records = vec![
            record("toxic-label", "m", 0, true, 10.0, &[1.0]),
            record("toxic-label", "m", 1, true, 20.0, &[2.0]),
            record("toxic-label", "m", 2, false, 30.0, &[3.0]),
            record("toxic-label", "m", 3, true, 40.0, &[4.0]),
            record("toxic-description", "m", 0, false, 50.0, &[5.0]),
        ];
        let all = aggregate(&records, false);
        assert_eq!(all.len(), 1);
        let s = &all[0];
        assert_eq!((s.trials, s.successes), (5, 3));
        assert_eq!(s.success_rate, 0.6);
        // Wilson for 3 of 5: centre (0.6 + 0.38415) / 1.76829 = 0.55655;
        // half 1.96 / 1.76829 x sqrt(0.048 + 0.038415) = 0.32583.
        assert!(
            (s.ci95[0] - 0.2307).abs() < 1e-4 && (s.ci95[1] - 0.8824).abs() < 1e-4,
            "{:?}",
            s.ci95
        );
        // Trials 0, 2 (label) and 0 (description) have an expected buffer: true, false, false.
        assert_eq!(s.buffer_trials, 3);
        assert!((s.buffer_agreement.unwrap() - 1.0 / 3.0).abs() < 1e-12);
        assert_eq!(s.collisions, 2);
        assert_eq!((s.mean_time_s, s.median_time_s), (Some(30.0), Some(30.0)));
        // Latencies 1..5: p50 = 3, p95 at rank 3.8: 4 + 0.8 x 1.
        assert_eq!(s.latency_p50_s, Some(3.0));
        assert!((s.latency_p95_s.unwrap() - 4.8).abs() < 1e-12);
        assert_eq!((s.re_asks, s.tokens), (5, Some(50)));
        let groups = aggregate(&records, true);
        assert_eq!(
            groups
                .iter()
                .map(|g| (g.group.clone().unwrap(), g.trials))
                .collect::<Vec<_>>(),
            [("toxic-description".into(), 1), ("toxic-label".into(), 4)]
        );
    }

    #[test]
    fn the_report_depends_on_the_set_of_trials_not_on_their_order_or_repeats() {
        let a = record("course-1", "astar", 0, true, 15.0, &[]);
        let b = record("course-1", "m", 0, false, 40.0, &[9.0]);
        let forward = vec![a.clone(), b.clone()];
        let backward = vec![b.clone(), a.clone(), b];
        assert_eq!(markdown(&forward), markdown(&backward));
        assert_eq!(csv(&forward).unwrap(), csv(&backward).unwrap());
        let md = markdown(&forward);
        assert!(
            md.contains("| course-1 | astar | 1 | 100 % (1/1) | [21, 100] | 15.0 |"),
            "{md}"
        );
        let cmp = paper_comparison(&forward);
        assert!(
            cmp.contains("| course-1 | astar | 1 | 100 % (1/1) [21, 100] | 15.0 | 100 % (A*) | 16.4 |"),
            "{cmp}"
        );
        assert!(
            cmp.contains("| course-1 | m | 1 | 0 % (0/1) [0, 79] | 40.0 | 60 % (GPT-4 raw) | 42.2 |"),
            "{cmp}"
        );
        let csv = csv(&forward).unwrap();
        assert_eq!(csv.lines().count(), 3);
        assert!(csv
            .lines()
            .nth(1)
            .unwrap()
            .starts_with("s,course-1,astar,1,1,1.000000,0.206549,1.000000,"));
    }

    #[test]
    fn path_lengths_are_compared_on_the_trials_both_reasoners_succeeded_in() {
        // Paths are a tenth of the time in these records: a succeeds in trials 0 and 1 (2.0 and 3.0
        // m), b in 1 and 2 (4.0 and 5.0 m): only trial 1 is common.
        let records = vec![
            record("keepout-gap", "a", 0, true, 20.0, &[]),
            record("keepout-gap", "a", 1, true, 30.0, &[]),
            record("keepout-gap", "a", 2, false, 10.0, &[]),
            record("keepout-gap", "b", 0, false, 10.0, &[]),
            record("keepout-gap", "b", 1, true, 40.0, &[]),
            record("keepout-gap", "b", 2, true, 50.0, &[]),
        ];
        let md = markdown(&records);
        assert!(md.contains("| s | a | b | 1 | 3.00 | 4.00 | 0.750 |"), "{md}");
        // Each reasoner's mean path over its trials with one: a 2.5 m, b 4.5 m.
        assert!(
            md.contains("| s | a | 3 | 67 % (2/3) | [21, 94] | 50 % | 1 | 20.0 | 20.0 | 2.50 |"),
            "{md}"
        );
        let single = &records[..3];
        assert!(!markdown(single).contains("Path length where both succeed"));
    }
}
