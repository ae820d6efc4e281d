//! One decision of the embedded default model with the default reasoner (`local`: yes/no questions on
//! the mission, the buffer and the things next to the goals judged so, decoded together, then the
//! mission's likelihood after each thing with a name, or where the mission says to keep away, those
//! things' yes/no questions) on the paper-size examples, and what reusing the cached prompt prefix
//! saves.
//!
//! Run with `cargo bench -p semnav-local --features local --bench decision` (the model file must be in
//! the user cache: `scripts/fetch-model`; `SEMNAV_MODEL` names another). Benchmarks:
//! - `toxic-spill/stage-1`: the two-goal toxic decision, each iteration after a different prompt (the
//!   cache holds nothing of it but the prompt openings, system turn and head of the user's turn,
//!   that the model keeps, as in a process that has decided before).
//! - `toxic-spill/stage-1-running`: the same decision right after another example's (`low-battery`), as
//!   in a process that has decided before: only the openings (the yes/no questions', the likelihood
//!   prompts') are reused. Its mission says to keep away, so the spill's yes/no question follows the
//!   mission's in a second call, which reuses the first's stem (what the robot knows, the mission).
//! - `toxic-spill/stage-1-running/goals` and `.../relevance`: the same with the per-goal reasoner
//!   (`local-goals`: three yes/no questions per goal and one on the buffer) and with the relevance
//!   reasoner asking yes/no of the goals' labels too (`local-relevance`), for the ratios in one run.
//!   Toxic-spill's mission keeps away, so `local` asks no likelihood there.
//! - `low-battery/stage-1-running` and `.../relevance`: the low-battery decision after toxic-spill's,
//!   whose labelled goal (the charging dock) `local` measures by likelihood; `.../one-by-one`: the same
//!   `local` decision with the likelihood prompts decoded one after another instead of together as a
//!   tree, for the ratio.
//! - `two-stage/stage-2-warm`: the second stage's decision right after the first stage's (as in a
//!   mission: the shared prefix is cached) against `two-stage/stage-2-cold`: the same decision after an
//!   unrelated prompt (the openings kept). Their ratio is what reusing the rest of the prefix
//!   saves.
#![cfg(feature = "local")]
#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)]

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};

#[path = "../tests/stages/mod.rs"]
mod stages;
use stages::{request, stage_sets as stages};

use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;
use semnav_local::catalog;
use semnav_local::LocalModel;
use semnav_reason::likelihood::{AnswerScorer, Scores};
use semnav_reason::prompt::Prompt;
use semnav_reason::reasoner::{AskPolicy, BackendError, DecisionRequest, Reasoner};
use semnav_reason::relevance::RelevanceReasoner;
use semnav_reason::yesno::{FirstTokenScorer, YesNoReasoner};

fn example(name: &str) -> Scenario {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../examples/{name}.yaml"));
    scenario::load(&file, &ParseOptions::default()).unwrap()
}

/// A prompt that shares nothing with the decisions', so the cache holds none of their prefix.
fn unrelated(k: u64) -> Prompt {
    Prompt::new(format!("Count {k}."), "Say yes.".into())
}

/// The model scoring one prompt at a time: [`AnswerScorer::score_after_each`]'s default, one call per
/// prompt, where the model's own decodes them together.
struct OneByOne(LocalModel);

#[async_trait::async_trait]
impl AnswerScorer for OneByOne {
    fn name(&self) -> &str {
        "local"
    }

    async fn score(&self, prompt: &Prompt, answers: &[String]) -> Result<Scores, BackendError> {
        self.0.score(prompt, answers).await
    }
}

/// The time `measured` takes over `iters` runs, each after `before(k)`, which is not timed.
fn timed_after(iters: u64, mut before: impl FnMut(u64), mut measured: impl FnMut()) -> Duration {
    let mut total = Duration::ZERO;
    for k in 0..iters {
        before(k);
        let started = Instant::now();
        measured();
        total += started.elapsed();
    }
    total
}

fn bench(c: &mut Criterion) {
    let file: PathBuf = match catalog::resolve(None) {
        Ok(f) if f.path.exists() => f.path,
        Ok(f) => {
            eprintln!("skipped: {} is missing; {}", f.path.display(), f.fetch_hint());
            return;
        }
        Err(e) => {
            eprintln!("skipped: {e}");
            return;
        }
    };
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let model = LocalModel::load(&file, threads).unwrap();
    let reasoner = RelevanceReasoner::new("local", Box::new(model.clone()), AskPolicy::default())
        .with_likelihood(Box::new(model.clone()));
    let per_goal = YesNoReasoner::new("local-goals", Box::new(model.clone()), AskPolicy::default());
    let relevance = RelevanceReasoner::new("local-relevance", Box::new(model.clone()), AskPolicy::default());
    let one_by_one = RelevanceReasoner::new("local", Box::new(model.clone()), AskPolicy::default())
        .with_likelihood(Box::new(OneByOne(model.clone())));
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let decide_by = |reasoner: &dyn Reasoner, r: &DecisionRequest<'_>| {
        let record = runtime.block_on(reasoner.decide(r)).unwrap();
        assert!(
            record.decision.is_some() && record.fallback.is_none(),
            "{record:?}"
        );
    };
    let decide = |r: &DecisionRequest<'_>| decide_by(&reasoner, r);
    let evict = |k: u64| {
        runtime.block_on(model.first_tokens(&unrelated(k))).unwrap();
    };

    let mut group = c.benchmark_group("decision");
    group.sample_size(10).measurement_time(Duration::from_secs(60));
    let toxic = example("toxic-spill");
    let toxic_sets = stages(&toxic);
    group.bench_function("toxic-spill/stage-1", |b| {
        b.iter_custom(|iters| timed_after(iters, evict, || decide(&request(&toxic, &toxic_sets, 0))));
    });
    let battery = example("low-battery");
    let battery_sets = stages(&battery);
    // Each decision (the first scene) right after another example's (the second): low-battery's goal
    // has a label, which `local` measures by likelihood; toxic-spill's have none.
    let (tox, bat) = ((&toxic, &toxic_sets), (&battery, &battery_sets));
    let running: [(&str, &dyn Reasoner, _, _); 6] = [
        ("toxic-spill/stage-1-running", &reasoner, tox, bat),
        ("toxic-spill/stage-1-running/goals", &per_goal, tox, bat),
        ("toxic-spill/stage-1-running/relevance", &relevance, tox, bat),
        ("low-battery/stage-1-running", &reasoner, bat, tox),
        ("low-battery/stage-1-running/relevance", &relevance, bat, tox),
        ("low-battery/stage-1-running/one-by-one", &one_by_one, bat, tox),
    ];
    for (name, by, (scene, sets), (before, before_sets)) in running {
        group.bench_function(name, |b| {
            b.iter_custom(|iters| {
                timed_after(
                    iters,
                    |_| decide_by(by, &request(before, before_sets, 0)),
                    || decide_by(by, &request(scene, sets, 0)),
                )
            });
        });
    }
    let two = example("two-stage");
    let two_sets = stages(&two);
    group.bench_function("two-stage/stage-2-warm", |b| {
        b.iter_custom(|iters| {
            timed_after(
                iters,
                |_| decide(&request(&two, &two_sets, 0)),
                || decide(&request(&two, &two_sets, 1)),
            )
        });
    });
    group.bench_function("two-stage/stage-2-cold", |b| {
        b.iter_custom(|iters| {
            timed_after(
                iters,
                |k| {
                    decide(&request(&two, &two_sets, 0));
                    evict(k);
                },
                || decide(&request(&two, &two_sets, 1)),
            )
        });
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
