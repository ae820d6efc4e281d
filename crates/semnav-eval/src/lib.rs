//! semnav-eval: the paper's experiments at scale, on any reasoner.
//!
//! [`generate`] writes seeded scenario families with `expect`; [`runner`] runs every scenario through
//! the mission loop on the simulated Bittle with each contender, in parallel, one JSON line per trial,
//! resumable; [`report`] turns those lines into the paper's tables (Markdown and CSV), a JSON summary and
//! charts; [`stats`] holds the interval and percentile arithmetic. Scoring uses `expect`; no contender
//! ever sees it (the mission loop gives reasoners the scene, the context and the instruction only).

pub mod concept_scenes;
pub mod concepts;
pub mod generate;
pub mod keepout_scenes;
pub mod report;
pub mod runner;
pub mod stats;
pub mod trial;

pub use concepts::Split;
pub use generate::{generate, ConceptFamily, Family, GenerateError};
pub use runner::{read_results, results_file, run_eval, EvalError, EvalOptions, Suite, TrialLog, TrialLogs};
pub use trial::{run_trial, Contender, SuiteMode, TrialError, TrialRecord, TrialSpec};
