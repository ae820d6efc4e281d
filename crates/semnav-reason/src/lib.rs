//! semnav-reason: the reasoner's side of the hybrid mode.
//!
//! A reasoner turns a stage instruction, the scene's context and the candidate paths into one admissible
//! [`decision::Decision`]: a candidate index and a buffer from the allowed set. This crate holds the answer
//! format (the paper's `{"mode":"candidate_selection","selected_candidate":i,"buffer":b}` and the raw
//! `{"mode":"waypoint_plan","waypoints":[[x,y],...]}`), its JSON schema, the parser that accepts what real
//! models emit and rejects what is wrong with a typed error, and the baselines that need no model.
//! Prompts are built from user-overridable templates ([`prompt`]); [`reasoner::decide`] asks a
//! [`reasoner::Backend`], validates, re-asks with the error, falls back and records. The reasoners that
//! ask a model a question per goal or per thing ([`yesno`], [`objects`], [`relevance`]) and the one that
//! weighs whole answers ([`likelihood`]) are here too, with the [`registry`] of reasoners by name. The
//! OpenAI-compatible server backend ([`openai`]) is behind the default feature `openai`, so crates that
//! only need the traits compile no HTTP client; the embedded model is `semnav-local`'s.
pub mod answer;
pub mod baseline;
pub mod confirm;
pub mod decision;
pub mod grammar;
pub mod grounding;
pub mod likelihood;
pub mod objects;
#[cfg(feature = "openai")]
pub mod openai;
pub mod prompt;
pub mod reasoner;
#[cfg(feature = "openai")]
pub mod redact;
pub mod registry;
pub mod relevance;
pub mod replay;
pub mod seconds;
pub mod things;
pub mod yesno;
