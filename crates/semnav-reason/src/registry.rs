//! The reasoners by name: for each name, how it decides and which model it asks, and the reasoner
//! built from the models a program provides.
//!
//! The names are a user-facing contract (`--reasoner`, decision records, evaluation tables). The models
//! themselves live elsewhere (a server here, the embedded model in `semnav-local`, a replay log), so a
//! program passes a [`Models`] that makes the one a reasoner asks for, only when it is asked.

use crate::baseline::Baseline;
use crate::likelihood::{AnswerScorer, LikelihoodReasoner};
use crate::objects::ObjectReasoner;
use crate::prompt::PromptTemplates;
use crate::reasoner::{AskPolicy, Backend, ModelReasoner, Reasoner};
use crate::relevance::RelevanceReasoner;
use crate::yesno::{FirstTokenScorer, YesNoReasoner};

/// Where a reasoner's model is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// An OpenAI-compatible server.
    Server,
    /// The model embedded in the program (llama.cpp).
    Embedded,
    /// The answers of a recorded log.
    Replay,
}

/// How a reasoner decides.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The decision prompt, answered in the answer format (a grammar constrains the embedded model's).
    Prompted,
    /// A yes/no question per goal ([`YesNoReasoner`]).
    YesNo,
    /// Questions about the things next to the goals ([`ObjectReasoner`]).
    Objects,
    /// Which thing the mission speaks of, and whether to go to it or away ([`RelevanceReasoner`]).
    Relevance,
    /// The same, the things with words measured by the mission's likelihood after them
    /// ([`RelevanceReasoner::with_likelihood`]).
    RelevanceLikelihood,
    /// The relevance reasoner giving the obstacles the mission says to keep away from a keepout of
    /// their own ([`RelevanceReasoner::with_keepouts`]).
    Keepout,
    /// The likeliest of the admissible answers ([`LikelihoodReasoner`]).
    Likelihood,
}

/// A model-backed reasoner's name, method and source.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Entry {
    /// Its name.
    pub name: &'static str,
    /// How it decides.
    pub method: Method,
    /// Which model it asks.
    pub source: Source,
}

const fn entry(name: &'static str, method: Method, source: Source) -> Entry {
    Entry { name, method, source }
}

/// The model-backed reasoners.
pub const MODEL_REASONERS: &[Entry] = &[
    entry("openai", Method::Prompted, Source::Server),
    entry("yesno", Method::YesNo, Source::Server),
    entry("objects", Method::Objects, Source::Server),
    entry("relevance", Method::Relevance, Source::Server),
    entry("keepout", Method::Keepout, Source::Server),
    entry("local", Method::RelevanceLikelihood, Source::Embedded),
    entry("local-goals", Method::YesNo, Source::Embedded),
    entry("local-objects", Method::Objects, Source::Embedded),
    entry("local-relevance", Method::Relevance, Source::Embedded),
    entry("local-keepout", Method::Keepout, Source::Embedded),
    entry("local-grammar", Method::Prompted, Source::Embedded),
    entry("local-likelihood", Method::Likelihood, Source::Embedded),
    entry("replay", Method::Prompted, Source::Replay),
];

/// The model-free reasoners.
pub const BASELINES: &[&str] = &["shortest", "safest", "random"];

/// What a name stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Named {
    /// A model-free baseline.
    Baseline(Baseline),
    /// A reasoner that asks a model.
    Model(Entry),
}

/// A name that is no reasoner's.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown reasoner `{0}`; available: {names}", names = names().join(", "))]
pub struct UnknownReasoner(pub String);

/// Every reasoner's name, the baselines first.
pub fn names() -> Vec<&'static str> {
    BASELINES
        .iter()
        .copied()
        .chain(MODEL_REASONERS.iter().map(|e| e.name))
        .collect()
}

/// The reasoner called `name`; `seed` is the `random` baseline's.
pub fn lookup(name: &str, seed: u64) -> Result<Named, UnknownReasoner> {
    if let Some(b) = Baseline::from_name(name, seed) {
        return Ok(Named::Baseline(b));
    }
    MODEL_REASONERS
        .iter()
        .find(|e| e.name == name)
        .map(|e| Named::Model(*e))
        .ok_or_else(|| UnknownReasoner(name.to_string()))
}

/// The models a program can provide, each made when a reasoner needs it. A source the program cannot
/// provide (no server configured, no embedded model in this build) is an error of its own type.
pub trait Models {
    /// Why a model could not be made.
    type Error;
    /// The model at `source`, asked for whole answers.
    fn backend(&self, source: Source) -> Result<Box<dyn Backend>, Self::Error>;
    /// The model at `source`, asked for the log-odds of a yes.
    fn scorer(&self, source: Source) -> Result<Box<dyn FirstTokenScorer>, Self::Error>;
    /// The model at `source`, asked for the likelihood of whole answers.
    fn answer_scorer(&self, source: Source) -> Result<Box<dyn AnswerScorer>, Self::Error>;
    /// The decision prompt's templates.
    fn templates(&self) -> Result<PromptTemplates, Self::Error>;
}

/// The reasoner `named` stands for, asking the models `models` makes.
pub fn build<M: Models>(named: Named, models: &M, policy: AskPolicy) -> Result<Box<dyn Reasoner>, M::Error> {
    let entry = match named {
        Named::Baseline(b) => return Ok(Box::new(b)),
        Named::Model(entry) => entry,
    };
    let (name, source) = (entry.name, entry.source);
    Ok(match entry.method {
        Method::Prompted => Box::new(ModelReasoner::new(
            models.backend(source)?,
            models.templates()?,
            policy,
        )),
        Method::YesNo => Box::new(YesNoReasoner::new(name, models.scorer(source)?, policy)),
        Method::Objects => Box::new(ObjectReasoner::new(name, models.scorer(source)?, policy)),
        Method::Relevance => Box::new(RelevanceReasoner::new(name, models.scorer(source)?, policy)),
        Method::RelevanceLikelihood => Box::new(
            RelevanceReasoner::new(name, models.scorer(source)?, policy)
                .with_likelihood(models.answer_scorer(source)?),
        ),
        Method::Keepout => {
            Box::new(RelevanceReasoner::new(name, models.scorer(source)?, policy).with_keepouts())
        }
        Method::Likelihood => Box::new(LikelihoodReasoner::new(
            name,
            models.answer_scorer(source)?,
            models.templates()?,
            policy,
        )),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_is_found_and_unknown_ones_are_refused_with_the_list() {
        for name in names() {
            let named = lookup(name, 1).unwrap();
            let found = match named {
                Named::Baseline(b) => b.name(),
                Named::Model(e) => e.name,
            };
            assert_eq!(found, name);
        }
        let err = lookup("gpt", 1).unwrap_err().to_string();
        assert!(
            err.starts_with("unknown reasoner `gpt`; available: shortest, safest, random, openai"),
            "{err}"
        );
        assert_eq!(
            lookup("local", 0).unwrap(),
            Named::Model(entry("local", Method::RelevanceLikelihood, Source::Embedded))
        );
        assert_eq!(
            lookup("local-goals", 0).unwrap(),
            Named::Model(entry("local-goals", Method::YesNo, Source::Embedded))
        );
    }
}
