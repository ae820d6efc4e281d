//! What the reasoner tests share: an example scenario, its first stage's candidates and the request
//! a reasoner gets for that stage.
#![allow(clippy::unwrap_used, dead_code)]

use std::path::Path;

use semnav_core::candidates::{plan_from_start, CandidateSet};
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;
use semnav_reason::reasoner::DecisionRequest;

/// `examples/NAME`, parsed.
pub fn example(name: &str) -> Scenario {
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name);
    scenario::load(&file, &ParseOptions::default()).unwrap()
}

/// The candidates of `s`'s first stage.
pub fn first_candidates(s: &Scenario) -> CandidateSet {
    let mut planner = Planner::new(&s.scene);
    plan_from_start(&mut planner, s)
}

/// The request of `s`'s first stage, choosing among `set`.
pub fn first_stage<'a>(s: &'a Scenario, set: &'a CandidateSet) -> DecisionRequest<'a> {
    DecisionRequest::of_stage(s, 1, set).unwrap()
}
