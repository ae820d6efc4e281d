//! semnav-local: the embedded local model, no server, no API key, no network.
//!
//! With the feature `local`, [`LocalModel`] loads a GGUF file with llama.cpp (through `llama-cpp-2`,
//! which compiles the bundled llama.cpp with cmake) and serves three kinds of call, always through the
//! model's own chat template: the first-token log probabilities the yes/no reasoner needs
//! ([`semnav_reason::yesno::FirstTokenScorer`]), generation under a GBNF grammar made from the answer
//! schema ([`semnav_reason::reasoner::Backend`], so the decision and raw modes get valid answers by
//! construction), and the log-likelihood of given answers ([`semnav_reason::likelihood::AnswerScorer`]). The model and its context live on one worker thread (llama.cpp contexts are not `Send`);
//! calls queue to it. First-token questions asked together (the yes/no reasoner's questions of a
//! decision), and one answer's likelihood after several prompts, are decoded in one pass as a tree of
//! tokens (module `prompt_tree`): what they share is decoded once, the stem a decision's questions
//! mark (what the robot knows, the mission) or else the whole lines they share is kept for the next
//! call that shares it, a system message is kept between calls and put back rather than decoded
//! again, and no answer depends on what was asked before.
//! Generation and whole-answer scoring reuse whatever prefix the cache holds. llama.cpp is compiled
//! for the building CPU (`.cargo/llama-host.cmake` in the workspace); [`build_info`] says which CPU
//! features it was built with.
//!
//! Without the feature the crate holds only the [`catalog`] of known models, so the workspace builds
//! without cmake.

#[cfg(feature = "local")]
pub mod build_info;
pub mod catalog;
#[cfg(feature = "local")]
mod model;
#[cfg(feature = "local")]
mod prompt_tree;

#[cfg(feature = "local")]
pub use model::{LocalError, LocalModel};
