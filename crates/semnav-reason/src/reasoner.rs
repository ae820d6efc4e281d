//! The decision step: ask a model backend, validate its answer, ask again with the error on an invalid
//! one (a bounded number of times), then apply the configured fallback, and record all of it.
//!
//! [`Reasoner`] is what the mission loop calls: [`ModelReasoner`] (a prompt and a [`Backend`]) or a
//! [`Baseline`]. [`Backend`] is the async interface every model server implements (the OpenAI-compatible
//! client, the embedded model, replay, scripted test backends). Each call runs under a deadline; a decision is
//! cancelled by dropping its future (every await is a cancellation point). Only [`parse_decision`] or a
//! baseline can produce the [`Decision`] that [`decide`] returns: an answer that failed validation is
//! recorded and never executed.

use std::time::{Duration, Instant};

use async_trait::async_trait;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use sha2::{Digest, Sha256};

use semnav_core::candidates::CandidateSet;
use semnav_core::scene::Scenario;

use crate::answer::parse_decision;
use crate::baseline::{call_of, Baseline};
use crate::decision::{decision_schema, Decision, DecisionSpace};
use crate::prompt::{render, Prompt, PromptError, PromptInput, PromptTemplates};

/// Tokens a call used, as the server reports them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct TokenUsage {
    /// Prompt tokens.
    pub prompt: u32,
    /// Completion tokens.
    pub completion: u32,
}

/// One model call's answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Reply {
    /// The raw text.
    pub text: String,
    /// The model that answered, as the backend names it.
    pub model: String,
    /// Token usage, if reported.
    pub tokens: Option<TokenUsage>,
}

/// A backend call that failed (after the backend's own retries, if it has any).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BackendError {
    /// The call did not answer within its deadline.
    #[error("no answer within {0:?}")]
    Timeout(Duration),
    /// Anything else the backend reports (HTTP status, connection, protocol), in its words.
    #[error("{0}")]
    Failed(String),
    /// A failure asking again cannot mend: the server refuses the request as configured (HTTP 401, 403,
    /// 404), or the backend has nothing to answer with (a replay log that does not match), in its words.
    #[error("{0}")]
    Refused(String),
    /// The response was longer than the backend's limit on response bytes.
    #[error(
        "the response is longer than {limit_bytes} bytes (max_response_bytes; raise it in the --config file)"
    )]
    ResponseTooLarge {
        /// The limit, bytes.
        limit_bytes: u64,
    },
}

impl BackendError {
    /// Whether asking again is pointless: the same call would fail the same way.
    pub fn is_permanent(&self) -> bool {
        matches!(
            self,
            BackendError::Refused(_) | BackendError::ResponseTooLarge { .. }
        )
    }
}

/// A model server: one prompt in, one answer out.
#[async_trait]
pub trait Backend: Send + Sync {
    /// Short name for records (`openai`, `local`, `replay`, ...).
    fn name(&self) -> &str;
    /// Answer `prompt`; `schema` is the JSON schema the answer must follow, for servers that can enforce it.
    async fn complete(&self, prompt: &Prompt, schema: &Value) -> Result<Reply, BackendError>;
}

/// What to do when no valid answer came.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fallback {
    /// No decision: the stage ends.
    Stop,
    /// The candidate with the largest minimum clearance.
    Safest,
}

impl Fallback {
    /// What this fallback decides on `set`.
    pub fn decide(self, set: &CandidateSet) -> Option<Decision> {
        match self {
            Fallback::Stop => None,
            Fallback::Safest => Baseline::Safest.decide(set, 0),
        }
    }
}

/// How [`decide`] asks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AskPolicy {
    /// Calls at most, the first included (at least 1).
    pub max_attempts: u32,
    /// Deadline of each call.
    pub call_deadline: Duration,
    /// What to do when every attempt failed.
    pub fallback: Fallback,
    /// Record the prompt's SHA-256 instead of its text.
    pub hash_prompt: bool,
}

impl Default for AskPolicy {
    fn default() -> Self {
        AskPolicy {
            max_attempts: 3,
            call_deadline: Duration::from_secs(60),
            fallback: Fallback::Safest,
            hash_prompt: false,
        }
    }
}

/// One call of a decision.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Attempt {
    /// The raw answer, if the call returned one.
    pub raw_answer: Option<String>,
    /// Why it was not accepted (validation or backend error), if it was not.
    pub error: Option<String>,
    /// Wall time of the call, seconds; of questions asked together in one call (the yes/no
    /// reasoner's), an equal share of it.
    pub latency_s: f64,
    /// Tokens, if reported.
    pub tokens: Option<TokenUsage>,
}

/// Everything about one decision, written as one JSON line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DecisionRecord {
    /// Scenario name.
    pub scenario: String,
    /// Stage number, from 1.
    pub stage: usize,
    /// Backend name.
    pub backend: String,
    /// Model that answered last, if any did.
    pub model: Option<String>,
    /// The prompt (system then user), or `sha256:<hex>` of it.
    pub prompt: String,
    /// The calls, in order.
    pub attempts: Vec<Attempt>,
    /// The decision taken (from a valid answer or the fallback); `None` means stop.
    pub decision: Option<Decision>,
    /// The fallback applied, if no answer was valid.
    pub fallback: Option<Fallback>,
    /// How sure the reasoner was, where it can say (absent from older records).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub confidence: Option<Confidence>,
    /// The operator was asked, the decision being too unsure ([`crate::confirm`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub asked: Option<crate::confirm::Asked>,
    /// Total wall time, seconds.
    pub latency_s: f64,
}

/// How sure a reasoner was of a decision: the margin between the chosen goal's score and the next
/// one's, and the probability of being right that the margin maps to (calibrated on development
/// scenarios).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Confidence {
    /// The chosen goal's score less the runner-up's, nats.
    pub margin_nat: f64,
    /// The probability that the choice is right, from the margin (and for the relevance reasoner,
    /// how sure the mission's kind is).
    pub probability: f64,
}

impl DecisionRecord {
    /// Re-asks after the first call.
    pub fn retries(&self) -> usize {
        self.attempts.len().saturating_sub(1)
    }
}

/// The follow-up that tells the model what was wrong with its answer.
pub fn correction(prompt: &Prompt, previous: &str, error: &str) -> Prompt {
    Prompt::new(
        prompt.system.clone(),
        format!(
            "{}\n\nYour previous answer was:\n{previous}\nIt was rejected: {error}.\nAnswer again with one JSON object that follows the schema.",
            prompt.user
        ),
    )
}

/// The prompt as a record keeps it: system, a blank line, user; or `sha256:<hex>` of that if `hash`.
pub(crate) fn prompt_text(prompt: &Prompt, hash: bool) -> String {
    let text = format!("{}\n\n{}", prompt.system, prompt.user);
    if hash {
        let digest = Sha256::digest(text.as_bytes());
        format!(
            "sha256:{}",
            digest.iter().map(|b| format!("{b:02x}")).collect::<String>()
        )
    } else {
        text
    }
}

/// One backend call under `deadline`, with its wall time in seconds.
pub async fn timed_call(
    backend: &dyn Backend,
    prompt: &Prompt,
    schema: &Value,
    deadline: Duration,
) -> (Result<Reply, BackendError>, f64) {
    let started = Instant::now();
    let reply = tokio::time::timeout(deadline, backend.complete(prompt, schema))
        .await
        .unwrap_or(Err(BackendError::Timeout(deadline)));
    (reply, started.elapsed().as_secs_f64())
}

/// Identifies a decision in its record.
#[derive(Debug, Clone, Copy)]
pub struct DecisionContext<'a> {
    /// Scenario name.
    pub scenario: &'a str,
    /// Stage number, from 1.
    pub stage: usize,
}

/// What [`ask_until_valid`] got: the accepted value, if any, and every call made for it.
#[derive(Debug, Clone, PartialEq)]
pub struct Asked<T> {
    /// The first answer `validate` accepted.
    pub value: Option<T>,
    /// The calls, in order.
    pub attempts: Vec<Attempt>,
    /// Model that answered last, if any did.
    pub model: Option<String>,
}

/// Call `call` until it answers, at most `policy.max_attempts` times (at least once), each under
/// `policy.call_deadline`: for scorers, whose answers need no validation. Every call is one [`Attempt`],
/// an answer recorded as `"{label}: "` and what `describe` says of it.
pub(crate) async fn call_until_answered<T, F, Fut>(
    policy: &AskPolicy,
    label: &str,
    attempts: &mut Vec<Attempt>,
    mut call: F,
    describe: impl Fn(&T) -> (String, Option<TokenUsage>),
) -> Option<T>
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = Result<T, BackendError>>,
{
    for _ in 0..policy.max_attempts.max(1) {
        let started = Instant::now();
        let answer = tokio::time::timeout(policy.call_deadline, call())
            .await
            .unwrap_or(Err(BackendError::Timeout(policy.call_deadline)));
        let latency_s = started.elapsed().as_secs_f64();
        match answer {
            Ok(value) => {
                let (text, tokens) = describe(&value);
                attempts.push(Attempt {
                    raw_answer: Some(format!("{label}: {text}")),
                    error: None,
                    latency_s,
                    tokens,
                });
                return Some(value);
            }
            Err(e) => {
                attempts.push(Attempt {
                    raw_answer: None,
                    error: Some(format!("{label}: {e}")),
                    latency_s,
                    tokens: None,
                });
                if e.is_permanent() {
                    break;
                }
            }
        }
    }
    None
}

/// Several questions answered by one call (`call`, retried whole on failure, each try under the
/// deadline of as many single calls): their answers, in order, if a call answered all `labels.len()`.
/// The failed calls go to `attempts` as they were, the answered one as one [`Attempt`] per question,
/// labelled `labels[i]` and described by `describe`, each with an equal share of the call's wall time.
pub(crate) async fn call_together<T, F, Fut>(
    policy: &AskPolicy,
    labels: &[String],
    attempts: &mut Vec<Attempt>,
    call: F,
    describe: impl Fn(&T) -> (String, Option<TokenUsage>),
) -> Option<Vec<T>>
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = Result<Vec<T>, BackendError>>,
{
    let count = u32::try_from(labels.len()).unwrap_or(u32::MAX).max(1);
    let policy = AskPolicy {
        call_deadline: policy.call_deadline.saturating_mul(count),
        ..*policy
    };
    let what = format!("{count} questions asked together");
    let all = call_until_answered(&policy, &what, attempts, call, |_| (String::new(), None)).await;
    // The answered call's own attempt is replaced by its questions'.
    let answered = all.as_ref().and_then(|_| attempts.pop());
    let (all, answered) = (all?, answered?);
    if all.len() != labels.len() {
        attempts.push(Attempt {
            raw_answer: None,
            error: Some(format!("{what}: {} answers", all.len())),
            ..answered
        });
        return None;
    }
    for (label, one) in labels.iter().zip(&all) {
        let (text, tokens) = describe(one);
        attempts.push(Attempt {
            raw_answer: Some(format!("{label}: {text}")),
            error: None,
            latency_s: answered.latency_s / f64::from(count),
            tokens,
        });
    }
    Some(all)
}

/// Ask `backend` with `prompt` until `validate` accepts an answer, at most `max_attempts` calls (at least
/// one), each under `deadline`. A rejected answer is followed by a [`correction`] naming the problem; a
/// failed call is simply tried again, unless its failure is permanent ([`BackendError::is_permanent`]).
pub async fn ask_until_valid<T>(
    backend: &dyn Backend,
    prompt: &Prompt,
    schema: &Value,
    max_attempts: u32,
    deadline: Duration,
    mut validate: impl FnMut(&str) -> Result<T, String>,
) -> Asked<T> {
    let mut asked = Asked {
        value: None,
        attempts: Vec::new(),
        model: None,
    };
    let mut current = prompt.clone();
    for _ in 0..max_attempts.max(1) {
        let (reply, latency_s) = timed_call(backend, &current, schema, deadline).await;
        let reply = match reply {
            Ok(reply) => reply,
            Err(e) => {
                asked.attempts.push(Attempt {
                    raw_answer: None,
                    error: Some(e.to_string()),
                    latency_s,
                    tokens: None,
                });
                if e.is_permanent() {
                    break;
                }
                continue;
            }
        };
        asked.model = Some(reply.model.clone());
        let verdict = validate(&reply.text);
        let error = verdict.as_ref().err().cloned();
        if let Some(problem) = &error {
            current = correction(prompt, &reply.text, problem);
        }
        asked.attempts.push(Attempt {
            raw_answer: Some(reply.text),
            error,
            latency_s,
            tokens: reply.tokens,
        });
        if let Ok(value) = verdict {
            asked.value = Some(value);
            break;
        }
    }
    asked
}

/// Ask `backend` to choose among `set` with `prompt`, under `policy`.
pub async fn decide(
    backend: &dyn Backend,
    prompt: &Prompt,
    set: &CandidateSet,
    policy: &AskPolicy,
    context: DecisionContext<'_>,
) -> DecisionRecord {
    let started = Instant::now();
    let space = DecisionSpace::of(set);
    let schema = decision_schema(&space);
    let Asked {
        value: decision,
        attempts,
        model,
    } = ask_until_valid(
        backend,
        prompt,
        &schema,
        policy.max_attempts,
        policy.call_deadline,
        |text| parse_decision(text, &space).map_err(|e| e.to_string()),
    )
    .await;
    let transcript = Transcript {
        prompt: prompt.clone(),
        attempts,
        model,
    };
    let decided = decision.map(|d| (d, None));
    transcript.record(&context, set, backend.name(), policy, decided, started)
}

/// What a reasoner asked and how it went: the parts of a decision's record besides the decision.
pub(crate) struct Transcript {
    /// What was asked (the questions of a reasoner that asks several, joined).
    pub(crate) prompt: Prompt,
    /// Every call and its answer.
    pub(crate) attempts: Vec<Attempt>,
    /// The model that answered.
    pub(crate) model: Option<String>,
}

impl Transcript {
    /// The record for `context` of `decided` (the decision with its confidence, if the reasoner has
    /// one) by `backend`; without a decision, the policy's fallback decides among `set`, and the
    /// record says so.
    pub(crate) fn record(
        self,
        context: &DecisionContext<'_>,
        set: &CandidateSet,
        backend: &str,
        policy: &AskPolicy,
        decided: Option<(Decision, Option<Confidence>)>,
        started: Instant,
    ) -> DecisionRecord {
        let (decision, fallback, confidence) = match decided {
            Some((d, confidence)) => (Some(d), None, confidence),
            None => (policy.fallback.decide(set), Some(policy.fallback), None),
        };
        DecisionRecord {
            scenario: context.scenario.to_string(),
            stage: context.stage,
            backend: backend.to_string(),
            model: self.model,
            prompt: prompt_text(&self.prompt, policy.hash_prompt),
            attempts: self.attempts,
            decision,
            fallback,
            confidence,
            asked: None,
            latency_s: started.elapsed().as_secs_f64(),
        }
    }
}

/// One stage's decision to make: what the reasoner may see (never how the stage is scored).
#[derive(Debug, Clone, Copy)]
pub struct DecisionRequest<'a> {
    /// Scenario name and stage number, for the record.
    pub context: DecisionContext<'a>,
    /// The world, the instruction and the candidates.
    pub input: PromptInput<'a>,
}

impl<'a> DecisionRequest<'a> {
    /// Stage `stage` (from 1) of `scenario`, choosing among `candidates`: its world, context and
    /// instruction (never its `expect`); `None` if the mission has no such stage.
    pub fn of_stage(scenario: &'a Scenario, stage: usize, candidates: &'a CandidateSet) -> Option<Self> {
        let st = scenario.mission.get(stage.checked_sub(1)?)?;
        Some(DecisionRequest {
            context: DecisionContext {
                scenario: &scenario.name,
                stage,
            },
            input: PromptInput {
                scene: &scenario.scene,
                context: scenario.context.as_deref(),
                instruction: &st.instruction,
                candidates,
            },
        })
    }
}

/// Anything that decides: a model behind a prompt, or a model-free baseline. Cancel a decision by
/// dropping its future; each model call has its own deadline ([`AskPolicy::call_deadline`]).
#[async_trait]
pub trait Reasoner: Send + Sync {
    /// Short name for records.
    fn name(&self) -> &str;
    /// Decide `request`; the record holds the decision (`None`: stop) and how it came about.
    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError>;
}

/// A model backend behind a prompt: render, ask, validate, re-ask, fall back.
pub struct ModelReasoner {
    backend: Box<dyn Backend>,
    templates: PromptTemplates,
    policy: AskPolicy,
}

impl ModelReasoner {
    /// A reasoner asking `backend` with prompts from `templates` under `policy`.
    pub fn new(backend: Box<dyn Backend>, templates: PromptTemplates, policy: AskPolicy) -> Self {
        ModelReasoner {
            backend,
            templates,
            policy,
        }
    }
}

#[async_trait]
impl Reasoner for ModelReasoner {
    fn name(&self) -> &str {
        self.backend.name()
    }

    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let prompt = render(&self.templates, &request.input)?;
        Ok(decide(
            self.backend.as_ref(),
            &prompt,
            request.input.candidates,
            &self.policy,
            request.context,
        )
        .await)
    }
}

#[async_trait]
impl Reasoner for Baseline {
    fn name(&self) -> &str {
        Baseline::name(self)
    }

    async fn decide(&self, request: &DecisionRequest<'_>) -> Result<DecisionRecord, PromptError> {
        let started = Instant::now();
        let call = call_of(request.context.scenario, request.context.stage);
        let decision = Baseline::decide(self, request.input.candidates, call);
        Ok(DecisionRecord {
            scenario: request.context.scenario.to_string(),
            stage: request.context.stage,
            backend: Baseline::name(self).to_string(),
            model: None,
            prompt: String::new(),
            attempts: Vec::new(),
            decision,
            fallback: None,
            confidence: None,
            asked: None,
            latency_s: started.elapsed().as_secs_f64(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::candidates::plan_from_start;
    use semnav_core::planner::Planner;
    use semnav_core::scenario::{self, ParseOptions};
    use std::sync::Mutex;

    /// Replies with the given texts in order (an `Err` for `None`), sleeping first if asked.
    struct Scripted {
        replies: Mutex<Vec<Option<String>>>,
        delay: Duration,
        prompts: Mutex<Vec<Prompt>>,
    }

    impl Scripted {
        fn new(replies: &[Option<&str>]) -> Self {
            Scripted {
                replies: Mutex::new(replies.iter().rev().map(|r| r.map(str::to_string)).collect()),
                delay: Duration::ZERO,
                prompts: Mutex::new(Vec::new()),
            }
        }
    }

    #[async_trait]
    impl Backend for Scripted {
        fn name(&self) -> &str {
            "scripted"
        }
        async fn complete(&self, prompt: &Prompt, _schema: &Value) -> Result<Reply, BackendError> {
            self.prompts.lock().unwrap().push(prompt.clone());
            tokio::time::sleep(self.delay).await;
            match self.replies.lock().unwrap().pop().flatten() {
                Some(text) => Ok(Reply {
                    text,
                    model: "test-model".into(),
                    tokens: Some(TokenUsage {
                        prompt: 10,
                        completion: 5,
                    }),
                }),
                None => Err(BackendError::Failed("HTTP 500".into())),
            }
        }
    }

    fn set() -> CandidateSet {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/toxic-spill.yaml");
        let s = scenario::load(&path, &ParseOptions::default()).unwrap();
        let mut planner = Planner::new(&s.scene);
        plan_from_start(&mut planner, &s)
    }

    fn prompt() -> Prompt {
        Prompt::new("system".into(), "user".into())
    }

    const CONTEXT: DecisionContext<'static> = DecisionContext {
        scenario: "t",
        stage: 1,
    };
    const VALID: &str = r#"{"mode":"candidate_selection","selected_candidate":2,"buffer":10}"#;

    #[tokio::test]
    async fn valid_first_answer() {
        let backend = Scripted::new(&[Some(VALID)]);
        let r = decide(&backend, &prompt(), &set(), &AskPolicy::default(), CONTEXT).await;
        assert_eq!(r.decision, Some(Decision::new(2, 10, None)));
        assert_eq!(
            (r.retries(), r.fallback, r.model.as_deref()),
            (0, None, Some("test-model"))
        );
        assert_eq!(
            r.attempts[0].tokens,
            Some(TokenUsage {
                prompt: 10,
                completion: 5
            })
        );
    }

    #[tokio::test]
    async fn invalid_answer_is_corrected_with_its_error() {
        let bad = r#"{"mode":"candidate_selection","selected_candidate":9,"buffer":10}"#;
        let backend = Scripted::new(&[Some(bad), Some(VALID)]);
        let r = decide(&backend, &prompt(), &set(), &AskPolicy::default(), CONTEXT).await;
        assert_eq!(r.decision.as_ref().map(|d| d.candidate), Some(2));
        assert_eq!(r.retries(), 1);
        assert!(r.attempts[0].error.as_deref().unwrap().contains("out of range"));
        let second = &backend.prompts.lock().unwrap()[1];
        assert!(
            second.user.contains(bad) && second.user.contains("selected_candidate 9 is out of range"),
            "{}",
            second.user
        );
    }

    #[tokio::test]
    async fn exhausted_tries_apply_the_fallback_and_say_so() {
        let bad = Some("no idea");
        let backend = Scripted::new(&[bad, None, bad]);
        let policy = AskPolicy {
            fallback: Fallback::Stop,
            ..AskPolicy::default()
        };
        let r = decide(&backend, &prompt(), &set(), &policy, CONTEXT).await;
        assert_eq!(
            (r.decision.clone(), r.fallback, r.attempts.len()),
            (None, Some(Fallback::Stop), 3)
        );
        assert_eq!(r.attempts[1].error.as_deref(), Some("HTTP 500"));

        let backend = Scripted::new(&[bad, bad, bad]);
        let set = set();
        let r = decide(&backend, &prompt(), &set, &AskPolicy::default(), CONTEXT).await;
        assert_eq!(r.fallback, Some(Fallback::Safest));
        assert_eq!(r.decision, Baseline::Safest.decide(&set, 0));
    }

    /// Fails permanently on every call, counting them.
    struct Refusing(Mutex<u32>);

    #[async_trait]
    impl Backend for Refusing {
        fn name(&self) -> &str {
            "refusing"
        }
        async fn complete(&self, _prompt: &Prompt, _schema: &Value) -> Result<Reply, BackendError> {
            *self.0.lock().unwrap() += 1;
            Err(BackendError::Refused("HTTP 401: bad key".into()))
        }
    }

    #[tokio::test]
    async fn a_permanent_failure_is_not_asked_again() {
        let backend = Refusing(Mutex::new(0));
        let r = decide(&backend, &prompt(), &set(), &AskPolicy::default(), CONTEXT).await;
        assert_eq!(*backend.0.lock().unwrap(), 1);
        assert_eq!(r.attempts.len(), 1);
        assert_eq!(r.fallback, Some(Fallback::Safest));
        assert_eq!(r.attempts[0].error.as_deref(), Some("HTTP 401: bad key"));
    }

    #[tokio::test]
    async fn a_slow_call_times_out() {
        let mut backend = Scripted::new(&[Some(VALID), Some(VALID)]);
        backend.delay = Duration::from_millis(200);
        let policy = AskPolicy {
            max_attempts: 1,
            call_deadline: Duration::from_millis(20),
            fallback: Fallback::Stop,
            hash_prompt: true,
        };
        let r = decide(&backend, &prompt(), &set(), &policy, CONTEXT).await;
        assert_eq!(r.decision, None);
        assert!(r.attempts[0]
            .error
            .as_deref()
            .unwrap()
            .starts_with("no answer within"));
        assert!(r.prompt.starts_with("sha256:") && r.prompt.len() == 7 + 64);
        let line = serde_json::to_string(&r).unwrap();
        let back: DecisionRecord = serde_json::from_str(&line).unwrap();
        assert_eq!(back, r);
    }
}
