//! The `replay` backend: answers a decision log recorded earlier, in order, for regression tests and
//! demos without a model. Each record's raw answers are replayed as they came (invalid ones included, so
//! the re-ask path replays too); a failed call replays as a failure.

use std::collections::VecDeque;
use std::path::Path;
use std::sync::Mutex;

use async_trait::async_trait;
use serde_json::Value;

use crate::prompt::Prompt;
use crate::reasoner::{Backend, BackendError, DecisionRecord, Reply};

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
    /// A line is not a decision record.
    #[error("{file}:{line}: not a decision record: {message}")]
    BadRecord {
        /// The file.
        file: String,
        /// Line, 1-based.
        line: usize,
        /// The parser's words.
        message: String,
    },
}

/// Replays the answers of a decision log.
#[derive(Debug)]
pub struct ReplayBackend {
    answers: Mutex<VecDeque<(Option<String>, Option<String>)>>,
}

impl ReplayBackend {
    /// The answers of `records` for `scenario` (all scenarios if `None`), in order.
    pub fn new(records: &[DecisionRecord], scenario: Option<&str>) -> Self {
        let answers = records
            .iter()
            .filter(|r| scenario.is_none_or(|s| r.scenario == s))
            .flat_map(|r| r.attempts.iter().map(|a| (a.raw_answer.clone(), a.error.clone())))
            .collect();
        ReplayBackend {
            answers: Mutex::new(answers),
        }
    }

    /// Read a decision log (one JSON record per line; blank lines skipped).
    pub fn read_log(path: &Path) -> Result<Vec<DecisionRecord>, ReplayError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ReplayError::Io {
            file: file.clone(),
            source,
        })?;
        text.lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
            .map(|(i, l)| {
                serde_json::from_str(l).map_err(|e| ReplayError::BadRecord {
                    file: file.clone(),
                    line: i + 1,
                    message: e.to_string(),
                })
            })
            .collect()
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
            None => Err(BackendError::Failed("the replay log has no more answers".into())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reasoner::{decide, AskPolicy, DecisionContext, Fallback};
    use semnav_core::candidates::plan_from_start;
    use semnav_core::planner::Planner;
    use semnav_core::scenario::{self, ParseOptions};

    #[tokio::test]
    async fn a_recorded_run_replays_to_the_same_decisions() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/low-battery.yaml");
        let s = scenario::load(&path, &ParseOptions::default()).unwrap();
        let mut planner = Planner::new(&s.scene);
        let set = plan_from_start(&mut planner, &s);
        let prompt = Prompt {
            system: "s".into(),
            user: "u".into(),
        };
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
    }
}
