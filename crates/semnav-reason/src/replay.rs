//! The `replay` backend: answers a log recorded earlier, in order, for regression tests and demos
//! without a model. The log is either a decision log (one [`DecisionRecord`](crate::reasoner::DecisionRecord) per line, as `semnav decide
//! --log` writes) or a run log (`semnav run --log`: its `decision` and `raw_plan` events carry the calls;
//! its other events are skipped). Each recorded answer is replayed as it came (invalid ones included, so
//! the re-ask path replays too); a failed call replays as a failure.

use std::collections::VecDeque;
use std::path::Path;
use std::sync::Mutex;

use async_trait::async_trait;
use serde::Deserialize;
use serde_json::Value;

use crate::prompt::Prompt;
use crate::reasoner::{Attempt, Backend, BackendError, Reply};

/// Why a decision log could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    /// The file could not be read.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// A line is neither a decision record nor a run log event.
    #[error("{file}:{line}: not a decision record or run log event: {message}")]
    BadRecord {
        /// The file.
        file: String,
        /// Line, 1-based.
        line: usize,
        /// The parser's words.
        message: String,
    },
}

/// The calls of one decision or raw plan, as a log holds them.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RecordedCalls {
    /// Scenario name.
    pub scenario: String,
    /// The calls, in order.
    pub attempts: Vec<Attempt>,
}

/// Replays the answers of a log.
#[derive(Debug)]
pub struct ReplayBackend {
    answers: Mutex<VecDeque<(Option<String>, Option<String>)>>,
}

impl ReplayBackend {
    /// The answers of `records` for `scenario` (all scenarios if `None`), in order.
    pub fn new(records: &[RecordedCalls], scenario: Option<&str>) -> Self {
        let answers = records
            .iter()
            .filter(|r| scenario.is_none_or(|s| r.scenario == s))
            .flat_map(|r| r.attempts.iter().map(|a| (a.raw_answer.clone(), a.error.clone())))
            .collect();
        ReplayBackend {
            answers: Mutex::new(answers),
        }
    }

    /// Read a decision log or a run log (blank lines skipped).
    pub fn read_log(path: &Path) -> Result<Vec<RecordedCalls>, ReplayError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ReplayError::Io {
            file: file.clone(),
            source,
        })?;
        let mut records = Vec::new();
        for (i, line) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
            let bad = |message: String| ReplayError::BadRecord {
                file: file.clone(),
                line: i + 1,
                message,
            };
            let mut value: Value = serde_json::from_str(line).map_err(|e| bad(e.to_string()))?;
            let calls = match value.get_mut("event") {
                // A run log event: only the ones with a record hold calls.
                Some(_) => match value.get_mut("record") {
                    Some(record) => record.take(),
                    None => continue,
                },
                None => value,
            };
            records.push(serde_json::from_value(calls).map_err(|e| bad(e.to_string()))?);
        }
        Ok(records)
    }
}

#[async_trait]
impl Backend for ReplayBackend {
    fn name(&self) -> &str {
        "replay"
    }

    async fn complete(&self, _prompt: &Prompt, _schema: &Value) -> Result<Reply, BackendError> {
        let next = self
            .answers
            .lock()
            .map_err(|_| BackendError::Failed("replay state poisoned".into()))?
            .pop_front();
        match next {
            Some((Some(text), _)) => Ok(Reply {
                text,
                model: "replay".into(),
                tokens: None,
            }),
            Some((None, error)) => Err(BackendError::Failed(
                error.unwrap_or_else(|| "recorded failure".into()),
            )),
            None => Err(BackendError::Refused("the replay log has no more answers".into())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reasoner::{decide, AskPolicy, DecisionContext, DecisionRecord, Fallback};
    use semnav_core::candidates::plan_from_start;
    use semnav_core::planner::Planner;
    use semnav_core::scenario::{self, ParseOptions};

    #[tokio::test]
    async fn a_recorded_run_replays_to_the_same_decisions() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/low-battery.yaml");
        let s = scenario::load(&path, &ParseOptions::default()).unwrap();
        let mut planner = Planner::new(&s.scene);
        let set = plan_from_start(&mut planner, &s);
        let prompt = Prompt::new("s".into(), "u".into());
        let context = DecisionContext {
            scenario: &s.name,
            stage: 1,
        };
        let policy = AskPolicy {
            fallback: Fallback::Stop,
            ..AskPolicy::default()
        };
        // A log as a model might have produced it: one rejected answer, then a valid one.
        let first = DecisionRecord {
            scenario: s.name.clone(),
            stage: 1,
            backend: "openai".into(),
            model: Some("m".into()),
            prompt: String::new(),
            attempts: vec![
                crate::reasoner::Attempt {
                    raw_answer: Some("dunno".into()),
                    error: Some("no JSON".into()),
                    latency_s: 1.0,
                    tokens: None,
                },
                crate::reasoner::Attempt {
                    raw_answer: Some(
                        r#"{"mode":"candidate_selection","selected_candidate":2,"buffer":0}"#.into(),
                    ),
                    error: None,
                    latency_s: 1.0,
                    tokens: None,
                },
            ],
            decision: None,
            fallback: None,
            confidence: None,
            asked: None,
            latency_s: 2.0,
        };
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("log.jsonl");
        std::fs::write(&file, format!("{}\n\n", serde_json::to_string(&first).unwrap())).unwrap();
        let records = ReplayBackend::read_log(&file).unwrap();
        let replay = ReplayBackend::new(&records, Some(&s.name));
        let r = decide(&replay, &prompt, &set, &policy, context).await;
        assert_eq!(r.decision.as_ref().map(|d| d.candidate), Some(2));
        assert_eq!(r.retries(), 1, "the rejected answer replays too");
        let again = decide(&replay, &prompt, &set, &policy, context).await;
        assert_eq!(
            (again.decision, again.fallback),
            (None, Some(Fallback::Stop)),
            "the log is used up"
        );

        std::fs::write(&file, "{not json}\n").unwrap();
        let e = ReplayBackend::read_log(&file).unwrap_err();
        assert!(e.to_string().contains(":1: not a decision record"), "{e}");
        std::fs::write(&file, "{\"scenario\": \"x\"}\n").unwrap();
        let e = ReplayBackend::read_log(&file).unwrap_err();
        assert!(
            e.to_string().contains(":1: not a decision record") && e.to_string().contains("attempts"),
            "{e}"
        );
    }

    #[test]
    fn a_run_log_replays_its_decision_and_raw_plan_calls_and_skips_the_rest() {
        let call = |answer: &str| {
            format!(r#"{{"raw_answer":"{answer}","error":null,"latency_s":1.0,"tokens":null}}"#)
        };
        let log = [
            r#"{"event":"stage_start","stage":1}"#.to_string(),
            format!(
                r#"{{"event":"decision","stage":1,"record":{{"scenario":"s","attempts":[{}]}}}}"#,
                call("a")
            ),
            r#"{"event":"pose","t_s":0.2,"x_m":0.1,"y_m":0.1,"heading_rad":0.0}"#.to_string(),
            format!(
                r#"{{"event":"raw_plan","stage":2,"record":{{"scenario":"s","attempts":[{},{}]}}}}"#,
                call("b"),
                call("c")
            ),
        ]
        .join("\n");
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("run.jsonl");
        std::fs::write(&file, log).unwrap();
        let records = ReplayBackend::read_log(&file).unwrap();
        let answers: Vec<_> = records
            .iter()
            .flat_map(|r| r.attempts.iter().map(|a| a.raw_answer.clone().unwrap()))
            .collect();
        assert_eq!(answers, ["a", "b", "c"]);
    }
}
